//! `Ephemeris` (JPL SPK files) and the NAIF names.

use super::*;

/// A JPL SPK ephemeris file (segment types 2 and 3, e.g. ``de421.bsp``, ``de440.bsp``),
/// loaded into memory once and checked structurally.
///
/// ``Ephemeris(path)``: a relative path that does not exist is looked up in the directories
/// of ``DYNBODY_DATA_PATH`` (see :func:`data_path`). Raises DataFileError naming the file when
/// it is missing, unreadable or corrupt (the message names the broken rule).
///
/// Bodies are NAIF ids or names (:func:`naif_id`): 0 solar-system barycentre, 1–9 the
/// planetary-system barycentres (3 Earth–Moon), 10 Sun, 199 Mercury, 299 Venus, 301 Moon,
/// 399 Earth, 499 Mars, … Epochs are :class:`Epoch` objects, epoch text, or TDB seconds past
/// J2000 (2000-01-01T12:00:00 TDB) as a float. An :class:`Epoch` or text is read in TDB as
/// ``Epoch.tdb_seconds()`` does (ERFA's series, to the nanosecond), so TDB text comes back
/// exactly. (The World's step evaluates the ephemeris at its own, faster TDB model, within
/// 60 µs of this one: see the conventions page, *Time*.) States are along ICRF axes
/// (the J2000 frame of the DE files), in m and m/s.
#[pyclass(name = "Ephemeris", module = "dynbody", frozen)]
pub struct PyEphemeris {
    pub(crate) inner: Arc<SpkFile>,
}

#[pymethods]
impl PyEphemeris {
    #[new]
    fn new(path: PathBuf) -> PyResult<Self> {
        let file = SpkFile::load(&data_file(&path)).py()?;
        Ok(Self {
            inner: Arc::new(file),
        })
    }

    /// The file's name (its path as loaded).
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// The NAIF ids of every body the file has segments for (targets and centres), sorted.
    #[getter]
    fn bodies(&self) -> Vec<i32> {
        self.inner.bodies()
    }

    /// The segment summaries in file order: dicts with ``target``, ``center`` (NAIF ids),
    /// ``frame`` (NAIF frame id; 1 = J2000/ICRF), ``data_type`` (SPK type; 2 and 3 are
    /// evaluated), ``start`` and ``end`` (TDB seconds past J2000).
    #[getter]
    fn segments<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        for s in self.inner.segments() {
            let d = PyDict::new(py);
            d.set_item("target", s.target)?;
            d.set_item("center", s.center)?;
            d.set_item("frame", s.frame)?;
            d.set_item("data_type", s.data_type)?;
            d.set_item("start", s.start)?;
            d.set_item("end", s.end)?;
            out.append(d)?;
        }
        Ok(out)
    }

    /// ``(start, end)``, TDB seconds past J2000: the span over which the state of ``body``
    /// (id or name) relative to the solar-system barycentre is available — the intersection
    /// of the spans of the segments on its path to the barycentre (``(-inf, inf)`` for the
    /// barycentre itself). Raises EphemerisError (unknown body, no path to the barycentre).
    fn coverage(&self, body: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
        let id = body_arg(body, "body")?;
        let chain = self.inner.chain_to_ssb(id).py()?;
        Ok(self.inner.chain_coverage(&chain))
    }

    /// Position (m) and velocity (m/s) of ``target`` relative to ``center`` (NAIF ids or
    /// names), ICRF axes, at ``epoch`` (:class:`Epoch`, epoch text, or TDB seconds past J2000),
    /// as two float64 arrays of shape (3,). The pair is evaluated through its nearest common
    /// node in the file's segment tree (the Moon relative to the Earth is (Moon − EMB) −
    /// (Earth − EMB), not a difference of barycentric vectors). An :class:`Epoch` is read in
    /// TDB to the nanosecond (ERFA's series); a float is taken as given.
    ///
    /// Raises EphemerisError (an unknown body or name — the message lists the file's bodies —,
    /// bodies no segments connect, an epoch outside the data), NonFiniteError, TimeError
    /// (unparsable text), TypeError.
    fn state<'py>(
        &self,
        py: Python<'py>,
        target: &Bound<'py, PyAny>,
        center: &Bound<'py, PyAny>,
        epoch: &Bound<'py, PyAny>,
    ) -> PyResult<VectorPair<'py>> {
        let target = body_arg(target, "target")?;
        let center = body_arg(center, "center")?;
        let t = tdb_arg(epoch)?;
        let (position, velocity) = self.inner.state(target, center, t).py()?;
        Ok((vector_to_py(py, &position), vector_to_py(py, &velocity)))
    }

    fn __repr__(&self) -> String {
        format!(
            "Ephemeris('{}', {} segments, bodies {:?})",
            self.inner.name(),
            self.inner.segments().len(),
            self.inner.bodies()
        )
    }
}

/// The NAIF id of a body of the JPL DE files by name, case-insensitive (``-``, ``_`` and
/// spaces interchangeable; "barycentre" or "barycenter"): ``"SSB"`` 0, ``"Mercury
/// barycenter"`` 1 … ``"Pluto barycenter"`` 9, ``"EMB"``/``"EMBary"``/``"Earth-Moon
/// barycenter"`` 3, ``"Sun"`` 10, ``"Mercury"`` 199, ``"Venus"`` 299, ``"Moon"`` 301,
/// ``"Earth"`` 399, ``"Mars"`` 499, … ``"Pluto"`` 999. Raises UnknownNameError for another
/// name.
#[pyfunction(name = "naif_id")]
pub fn py_naif_id(name: &str) -> PyResult<i32> {
    naif_id(name).ok_or_else(|| {
        unknown_name(format!(
            "unknown NAIF body name '{name}' (a body of the JPL DE files: SSB, Sun, Mercury..Pluto, \
             Moon, EMB, '<planet> barycenter')"
        ))
    })
}

/// The canonical name of a NAIF id of the JPL DE files (e.g. ``"Earth-Moon barycenter"`` for
/// 3, ``"Earth"`` for 399). Raises UnknownNameError for another id.
#[pyfunction(name = "naif_name")]
pub fn py_naif_name(id: i64) -> PyResult<&'static str> {
    i32::try_from(id)
        .ok()
        .and_then(naif_name)
        .ok_or_else(|| unknown_name(format!("unknown NAIF id {id} (not a body of the JPL DE files)")))
}

// -------------------------------------------------------------------------------------------
// Earth orientation
// -------------------------------------------------------------------------------------------
