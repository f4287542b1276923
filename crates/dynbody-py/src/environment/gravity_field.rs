//! `GravityField`: spherical-harmonic gravity fields (shipped tables, table and ICGEM files).

use super::*;

/// `"earth_egm2008_36x36", ...` for messages.
fn builtin_names() -> String {
    SphericalHarmonicField::BUILTIN.join(", ")
}

/// The shipped table `name`, or None when it is not one.
pub(crate) fn builtin_field(name: &str) -> Option<PyResult<SphericalHarmonicField>> {
    SphericalHarmonicField::builtin(name).map(IntoPyResult::py)
}

/// `gravity_field`: a `GravityField`, the name of a shipped table, or a table file's path.
pub(crate) fn field_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<SphericalHarmonicField> {
    if let Ok(f) = obj.cast::<PyGravityField>() {
        return Ok((*f.get().inner).clone());
    }
    if let Ok(s) = obj.cast::<PyString>() {
        if let Some(field) = builtin_field(s.to_str()?) {
            return field;
        }
    }
    let path: PathBuf = obj.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what} must be a GravityField, a shipped table name ({}) or a table file's path, not {}",
            builtin_names(),
            obj.get_type().name().map(|n| n.to_string()).unwrap_or_default()
        ))
    })?;
    let resolved = data_file(&path);
    let path_text = path.to_string_lossy();
    SphericalHarmonicField::load(&resolved)
        .map_err(|error| match error {
            // Not a file either: perhaps a mistyped shipped table.
            Error::DataFile { path, reason } if !resolved.exists() => Error::DataFile {
                path,
                reason: format!(
                    "{reason}; it is not a shipped table either: {}",
                    SphericalHarmonicField::shipped_tables_hint(&path_text)
                ),
            },
            other => other,
        })
        .py()
}

/// A spherical-harmonic gravity field with fully normalized coefficients C̄nm, S̄nm (4π
/// geodesy normalization, no Condon–Shortley phase), in its body's body-fixed frame:
///
/// ``U = μ/r Σ_n (R/r)^n Σ_m P̄nm(sin φ) (C̄nm cos mλ + S̄nm sin mλ)``, ``a = ∇U``.
///
/// Make one with ``GravityField.builtin(name)`` (the tables shipped in the library:
/// ``GravityField.BUILTIN``), ``GravityField.load(path)`` (a ``data/gravity`` table or an
/// ICGEM ``.gfc`` file), ``GravityField.from_table(text, name)`` or
/// ``GravityField.point_mass(mu, radius)``. Degrees up to 64.
#[pyclass(name = "GravityField", module = "dynbody", frozen)]
pub struct PyGravityField {
    pub(crate) inner: Arc<SphericalHarmonicField>,
}

impl PyGravityField {
    fn wrap(field: SphericalHarmonicField) -> Self {
        Self {
            inner: Arc::new(field),
        }
    }
}

#[pymethods]
impl PyGravityField {
    /// The names of the tables shipped inside the library.
    #[classattr]
    #[allow(non_snake_case)]
    fn BUILTIN() -> Vec<&'static str> {
        SphericalHarmonicField::BUILTIN.to_vec()
    }

    /// A table shipped inside the library by name (``GravityField.BUILTIN``:
    /// ``"earth_egm2008_36x36"``, ``"earth_jgm3_36x36"``, ``"moon_grgm1200a_36x36"``).
    /// Raises UnknownNameError listing them.
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Self> {
        match builtin_field(name) {
            Some(field) => Ok(Self::wrap(field?)),
            None => Err(unknown_name(format!(
                "unknown built-in gravity field '{name}' (expected one of {})",
                builtin_names()
            ))),
        }
    }

    /// Reads a coefficient table (the ``data/gravity/*.txt`` format or an ICGEM ``.gfc``
    /// static field; relative paths also looked up in ``DYNBODY_DATA_PATH``); the field is
    /// named after the file stem. Raises UnknownNameError (no such file), InvalidValueError
    /// (unreadable or malformed: the message names the line).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        Ok(Self::wrap(SphericalHarmonicField::load(&data_file(&path)).py()?))
    }

    /// Parses the text of a coefficient table (formats as ``load``) as the field ``name``.
    /// Raises InvalidValueError naming ``name`` and the line.
    #[staticmethod]
    #[pyo3(signature = (text, name="<string>"))]
    fn from_table(text: &str, name: &str) -> PyResult<Self> {
        Ok(Self::wrap(SphericalHarmonicField::from_table(text, name).py()?))
    }

    /// A central point mass: gravitational parameter ``mu`` (m³/s²) and reference radius
    /// ``radius`` (m), degree 0. Raises InvalidValueError unless both are finite and > 0.
    #[staticmethod]
    fn point_mass(
        #[pyo3(from_py_with = crate::convert::float_arg::mu)] mu: f64,
        #[pyo3(from_py_with = crate::convert::float_arg::radius)] radius: f64,
    ) -> PyResult<Self> {
        if !(mu.is_finite() && mu > 0.0 && radius.is_finite() && radius > 0.0) {
            return Err(invalid_value(
                "point-mass gravity field".into(),
                format!("mu ({mu:?} m³/s²) and radius ({radius:?} m) must be finite and > 0"),
            ));
        }
        Ok(Self::wrap(SphericalHarmonicField::point_mass(mu, radius)))
    }

    /// The field's name (the shipped table's name, the file stem, or ``from_table``'s name).
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// Gravitational parameter μ (m³/s²).
    #[getter]
    fn mu(&self) -> f64 {
        self.inner.mu()
    }

    /// Reference radius R of the expansion (m).
    #[getter]
    fn radius(&self) -> f64 {
        self.inner.radius()
    }

    /// Highest degree of the coefficients held.
    #[getter]
    fn max_degree(&self) -> usize {
        self.inner.max_degree()
    }

    /// ``(C̄nm, S̄nm)``, the fully normalized coefficients of degree ``n`` and order ``m``
    /// (``(1, 0)`` for (0, 0); degree 1 is zero unless the table gives it; S̄n0 = 0). Raises
    /// InvalidValueError for ``m > n`` or ``n > max_degree``.
    fn coefficient(&self, n: usize, m: usize) -> PyResult<(f64, f64)> {
        self.inner.coefficient(n, m).ok_or_else(|| {
            invalid_value(
                format!("coefficient ({n}, {m}) of gravity field '{}'", self.inner.name()),
                format!("needs m ≤ n ≤ the maximum degree {}", self.inner.max_degree()),
            )
        })
    }

    /// The field at ``r`` (m, shape (3,): the point relative to the body's centre of mass,
    /// body-fixed axes), the series truncated at ``degree`` (default: ``max_degree``) and
    /// ``order`` (default: the degree). A dict with ``potential`` (m²/s², positive: ``U =
    /// μ/r + …``), ``acceleration`` (m/s², (3,), ``∇U``, body-fixed axes) and ``gradient``
    /// (1/s², (3, 3), the symmetric ``∂a/∂r``, when ``gradient=True``; else None).
    ///
    /// Raises InvalidValueError naming the field (``degree`` above ``max_degree``, ``order``
    /// above the degree, ``r`` at the origin, shape), NonFiniteError.
    #[pyo3(signature = (r, degree=None, order=None, gradient=false))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        r: &Bound<'py, PyAny>,
        degree: Option<usize>,
        order: Option<usize>,
        gradient: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let r = vector3(r, &arg("r"))?;
        let degree = degree.unwrap_or(self.inner.max_degree());
        let order = order.unwrap_or(degree);
        let sample = self.inner.evaluate(&r, degree, order, gradient).py()?;
        let d = PyDict::new(py);
        d.set_item("potential", sample.potential)?;
        d.set_item("acceleration", vector_to_py(py, &sample.acceleration))?;
        match &sample.gradient {
            Some(g) => d.set_item("gradient", matrix_to_py(py, g))?,
            None => d.set_item("gradient", py.None())?,
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "GravityField('{}', degree {}, mu {:?} m^3/s^2, radius {:?} m)",
            self.inner.name(),
            self.inner.max_degree(),
            self.inner.mu(),
            self.inner.radius()
        )
    }
}

// -------------------------------------------------------------------------------------------
// The arguments of World.set_environment and the gravity controls
// -------------------------------------------------------------------------------------------
