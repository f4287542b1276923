//! `Recording`: the samples of a simulation run.

use super::*;

/// Recorded samples of a run (a snapshot: later steps do not change it).
///
/// - ``times``: float64 array (n,), s from the start;
/// - ``columns``: the column names, ``"<variable>[k]"``;
/// - ``values``: float64 array (n, len(columns)), one row per time;
/// - ``variables``: the recorded variables (``"tug.composite_body.ang_vel"``...), in order;
/// - ``column(name)`` / ``variable(name)``: one column (n,), or a variable's block
///   (n, width) — width 4 for a quaternion (JEOD left quaternion, scalar first), else 3.
///
/// - ``reference_frames``: for each variable, the frame its values are relative to, as
///   ``[(from_time_s, frame_name), ...]``: a ``<frame>.<item>`` variable is relative to the
///   frame's parent at each sample (a body frame's current integration frame), so a frame
///   switch adds an entry; ``<frame>@<reference>.<item>`` keeps its reference. Variables
///   without a reference (accelerations) are absent.
///
/// ``to_csv(path)`` writes ``time`` and the columns (round-trip exact numbers);
/// ``to_dataframe()`` needs pandas (not a dependency of dynbody).
#[pyclass(name = "Recording", module = "dynbody", frozen)]
pub struct PyRecording {
    columns: Vec<String>,
    times: Vec<f64>,
    /// Row-major, `times.len() × columns.len()`.
    values: Vec<f64>,
    /// Each variable with its first column and width.
    variables: Vec<(String, usize, usize)>,
    /// `(variable index, from time, frame name)`, as in the engine's recording.
    reference_frames: Vec<(usize, f64, String)>,
}

impl PyRecording {
    pub(super) fn of(sim: &Simulation) -> Self {
        let mut first = 0;
        let variables = sim
            .probes
            .iter()
            .map(|(name, probe)| {
                let entry = (name.clone(), first, probe.width());
                first += probe.width();
                entry
            })
            .collect();
        Self {
            columns: sim.recording.columns.clone(),
            times: sim.recording.times.clone(),
            values: sim.recording.values.clone(),
            variables,
            reference_frames: sim.recording.reference_frames.clone(),
        }
    }

    /// Columns `first..first + width` as an (n, width) array.
    fn block<'py>(&self, py: Python<'py>, first: usize, width: usize) -> Bound<'py, PyArray2<f64>> {
        let stride = self.columns.len();
        let a = Array2::from_shape_fn((self.times.len(), width), |(i, k)| {
            self.values[i * stride + first + k]
        });
        PyArray2::from_owned_array(py, a)
    }

    fn unknown(kind: &'static str, name: &str) -> PyErr {
        to_py(dynbody::Error::UnknownName {
            kind,
            name: name.into(),
        })
    }
}

#[pymethods]
impl PyRecording {
    /// Sample times (s from the start), float64 array of shape (n,).
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.times)
    }

    /// Column names, ``"<variable>[k]"``.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.columns.clone()
    }

    /// The samples, float64 array of shape (n, len(columns)): row i is time ``times[i]``.
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.block(py, 0, self.columns.len())
    }

    /// For each variable with a reference frame, ``[(from_time_s, frame_name), ...]`` (see
    /// the class documentation).
    #[getter]
    fn reference_frames(&self) -> std::collections::HashMap<String, Vec<(f64, String)>> {
        let mut out: std::collections::HashMap<String, Vec<(f64, String)>> = std::collections::HashMap::new();
        for (index, time, frame) in &self.reference_frames {
            if let Some((name, ..)) = self.variables.get(*index) {
                out.entry(name.clone()).or_default().push((*time, frame.clone()));
            }
        }
        out
    }

    /// The recorded variable names, in recording order.
    #[getter]
    fn variables(&self) -> Vec<String> {
        self.variables.iter().map(|(n, ..)| n.clone()).collect()
    }

    /// The column ``name`` (e.g. ``"tug.composite_body.ang_vel[2]"``), float64 array of shape
    /// (n,). Raises UnknownNameError.
    fn column<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let c = self
            .columns
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| Self::unknown("recorded column", name))?;
        let stride = self.columns.len();
        let column: Vec<f64> = (0..self.times.len())
            .map(|i| self.values[i * stride + c])
            .collect();
        Ok(PyArray1::from_vec(py, column))
    }

    /// The block of the variable ``name`` (e.g. ``"tug.composite_body.ang_vel"``): float64
    /// array of shape (n, width), width 4 for a quaternion and 3 otherwise. Raises
    /// UnknownNameError.
    fn variable<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (_, first, width) = self
            .variables
            .iter()
            .find(|(n, ..)| n == name)
            .ok_or_else(|| Self::unknown("recorded variable", name))?;
        Ok(self.block(py, *first, *width))
    }

    /// A ``pandas.DataFrame`` of the samples: the columns, indexed by ``time`` (s). Raises
    /// ImportError if pandas is not installed (dynbody does not depend on it).
    fn to_dataframe<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas").map_err(|e| {
            let err = PyImportError::new_err(
                "Recording.to_dataframe needs pandas, which is not installed (pip install pandas); \
                 the arrays times, values and columns need nothing more than numpy",
            );
            err.set_cause(py, Some(e));
            err
        })?;
        let index_kwargs = PyDict::new(py);
        index_kwargs.set_item("name", "time")?;
        let index = pandas
            .getattr("Index")?
            .call((self.times(py),), Some(&index_kwargs))?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("columns", self.columns.clone())?;
        kwargs.set_item("index", index)?;
        pandas
            .getattr("DataFrame")?
            .call((self.values(py),), Some(&kwargs))
    }

    /// Writes the samples as CSV (stdlib ``csv``, UTF-8): a header ``time`` + the column
    /// names, then one row per sample, each number in Python's shortest round-trip form
    /// (``float(text)`` gives back the exact value). Raises OSError.
    fn to_csv(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let csv = py.import("csv")?;
        let open_kwargs = PyDict::new(py);
        open_kwargs.set_item("newline", "")?;
        open_kwargs.set_item("encoding", "utf-8")?;
        let file = py
            .import("builtins")?
            .getattr("open")?
            .call((path, "w"), Some(&open_kwargs))?;
        let write = || -> PyResult<()> {
            let writer = csv.getattr("writer")?.call1((&file,))?;
            let mut header = Vec::with_capacity(self.columns.len() + 1);
            header.push("time".to_string());
            header.extend(self.columns.iter().cloned());
            writer.call_method1("writerow", (header,))?;
            let stride = self.columns.len();
            let mut row = Vec::with_capacity(stride + 1);
            for (i, t) in self.times.iter().enumerate() {
                row.clear();
                row.push(*t);
                row.extend_from_slice(&self.values[i * stride..(i + 1) * stride]);
                writer.call_method1("writerow", (PyList::new(py, &row)?,))?;
            }
            Ok(())
        };
        let written = write();
        let closed = file.call_method0("close");
        written?;
        closed?;
        Ok(())
    }

    /// The number of samples.
    fn __len__(&self) -> usize {
        self.times.len()
    }

    fn __repr__(&self) -> String {
        let span = match (self.times.first(), self.times.last()) {
            (Some(a), Some(b)) => format!(", t = {a:?} .. {b:?} s"),
            _ => String::new(),
        };
        format!(
            "Recording({} samples of {} variables ({} columns){span})",
            self.times.len(),
            self.variables.len(),
            self.columns.len()
        )
    }
}
