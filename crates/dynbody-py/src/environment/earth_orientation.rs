//! `EopTable`, `EarthOrientation` (ICRF → ITRF) and the Earth and Moon orientation functions.

use super::*;

/// Daily IERS Earth-orientation parameters from a ``finals2000A`` file (``.all``, ``.data``,
/// ``.daily``; Bulletin A columns), interpolated linearly in MJD (UTC); UT1 − UTC is
/// interpolated as UT1 − TAI so that leap seconds do not smear it.
///
/// ``EopTable(path)`` (relative paths also looked up in ``DYNBODY_DATA_PATH``): raises
/// DataFileError naming the file (missing, unreadable, a malformed line — its number and
/// columns are named —, a leap second missing from the table).
#[pyclass(name = "EopTable", module = "dynbody", frozen)]
pub struct PyEopTable {
    pub(crate) inner: EopTable,
}

#[pymethods]
impl PyEopTable {
    #[new]
    fn new(path: PathBuf) -> PyResult<Self> {
        Ok(Self {
            inner: EopTable::load(&data_file(&path)).py()?,
        })
    }

    /// The file's name (its path as loaded).
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// ``(first, last)`` MJD (UTC) of the table's rows; queries are answered in between.
    #[getter]
    fn span_mjd(&self) -> (f64, f64) {
        self.inner.span_mjd()
    }

    /// The parameters at a UTC instant given as MJD (UTC): a dict with ``x_pole``,
    /// ``y_pole`` (rad, the CIP in the ITRS), ``ut1_minus_utc`` (s),
    /// ``length_of_day_excess`` (s; 0 where the table has none), ``dx``, ``dy`` (rad, the
    /// celestial-pole offsets w.r.t. IAU 2006/2000A; 0 where the table has none). Raises
    /// EphemerisError (outside the span), NonFiniteError.
    fn at_mjd_utc<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::convert::float_arg::mjd_utc)] mjd_utc: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let v = self.inner.at_mjd_utc(mjd_utc).py()?;
        let d = PyDict::new(py);
        d.set_item("x_pole", v.x_pole)?;
        d.set_item("y_pole", v.y_pole)?;
        d.set_item("ut1_minus_utc", v.ut1_minus_utc)?;
        d.set_item("length_of_day_excess", v.length_of_day_excess)?;
        d.set_item("dx", v.dx)?;
        d.set_item("dy", v.dy)?;
        Ok(d)
    }

    /// The number of daily rows.
    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __repr__(&self) -> String {
        let (first, last) = self.inner.span_mjd();
        format!(
            "EopTable('{}', {} rows, MJD {first:?} .. {last:?} UTC)",
            self.inner.name(),
            self.inner.len()
        )
    }
}

/// The Earth rotation model names accepted by `EarthOrientation` and `World.set_environment`.
pub(crate) const EARTH_MODELS: &str = "\"iau2006\", \"iau76_80\" or \"rotation_angle_only\"";

/// `"iau2006"` / `"iau76_80"` / `"rotation_angle_only"` → the model.
pub(crate) fn earth_model_arg(name: &str, what: &str) -> PyResult<EarthRotationModel> {
    EarthRotationModel::ALL
        .into_iter()
        .find(|m| m.name() == name)
        .ok_or_else(|| {
            invalid_value(
                what.to_string(),
                format!("'{name}' is not an Earth rotation model (expected {EARTH_MODELS})"),
            )
        })
}

fn earth_model_name(model: EarthRotationModel) -> &'static str {
    model.name()
}

/// `eop`: an `EopTable` or the path of a finals2000A file.
pub(crate) fn eop_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<EopTable> {
    if let Ok(t) = obj.cast::<PyEopTable>() {
        return Ok(t.get().inner.clone());
    }
    let path: PathBuf = obj.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what} must be an EopTable or the path of an IERS finals2000A file, not {}",
            obj.get_type().name().map(|n| n.to_string()).unwrap_or_default()
        ))
    })?;
    EopTable::load(&data_file(&path)).py()
}

/// The Earth's orientation: the left transformation from the ICRF (GCRS axes) to the ITRF
/// and the ITRF's angular velocity, as the environment's ``Earth.pfix`` frame uses it.
///
/// ``EarthOrientation(model="iau2006", eop=None, polar_motion=True, pole_offsets=True)``:
///
/// - ``"iau2006"``: the CIO-based IAU 2006/2000A transformation of the IERS Conventions 2010,
///   ``T = W(x_p, y_p, s') · R3(ERA) · C(X + dX, Y + dY, s)``; with an EOP table, UT1, the
///   polar motion and the celestial-pole offsets dX, dY come from it (≈ 0.1 mas), without one
///   UT1 = UTC and there is no polar motion nor dX, dY (≈ 400 m at the surface);
/// - ``"iau76_80"``: JEOD's default, the equinox-based IAU 1976 precession and IAU 1980
///   nutation with GAST (GMST 1982 + the IAU 1994 equation of the equinoxes),
///   ``T = W(x_p, y_p) · R3(GAST) · N · P`` (ERFA ``pnm80``, ``gst94``, ``pom00`` with
///   s' = 0); the table's dX, dY enter as ``dψ = dX / sin ε_A``, ``dε = dY``;
/// - ``"rotation_angle_only"``: ``T = R3(ERA)`` (UT1 from the table when given).
///
/// ``polar_motion`` / ``pole_offsets``: use the table's polar motion / celestial-pole
/// offsets (both by default; no effect without a table). ``equation_of_equinoxes`` (for
/// ``"iau76_80"``): ``"iau1994"`` (ERFA ``eqeq94``, with the complementary terms) or
/// ``"iau1982"`` (``Δψ cos ε`` with the true obliquity, as JEOD).
///
/// ``eop``: an :class:`EopTable` or the path of a ``finals2000A`` file. Dates are two-part
/// Julian dates (any split; the most precise is the JD of 0h plus the day fraction). Raises
/// InvalidValueError (model), DataFileError (eop file).
#[pyclass(name = "EarthOrientation", module = "dynbody", frozen)]
pub struct PyEarthOrientation {
    pub(crate) inner: EarthOrientation,
}

#[pymethods]
impl PyEarthOrientation {
    #[new]
    #[pyo3(signature = (model="iau2006", eop=None, polar_motion=true, pole_offsets=true, equation_of_equinoxes="iau1994"))]
    fn new(
        model: &str,
        eop: Option<&Bound<'_, PyAny>>,
        polar_motion: bool,
        pole_offsets: bool,
        equation_of_equinoxes: &str,
    ) -> PyResult<Self> {
        let equinoxes = dynbody::env::EquationOfEquinoxes::from_name(equation_of_equinoxes).py()?;
        let model = earth_model_arg(model, "argument 'model'")?;
        let eop = eop.map(|e| eop_arg(e, "argument 'eop'")).transpose()?;
        let eop_use = dynbody::env::EopUse {
            polar_motion,
            pole_offsets,
        };
        Ok(Self {
            inner: EarthOrientation::with_eop_use(model, eop, eop_use).with_equation_of_equinoxes(equinoxes),
        })
    }

    /// The rotation model: ``"iau2006"``, ``"iau76_80"`` or ``"rotation_angle_only"``.
    #[getter]
    fn model(&self) -> &'static str {
        earth_model_name(self.inner.model())
    }

    /// Whether the table's polar motion is used.
    #[getter]
    fn polar_motion(&self) -> bool {
        self.inner.eop_use().polar_motion
    }

    /// The ``"iau76_80"`` model's equation of the equinoxes: ``"iau1994"`` or ``"iau1982"``.
    #[getter]
    fn equation_of_equinoxes(&self) -> &'static str {
        self.inner.equation_of_equinoxes().name()
    }

    /// Whether the table's celestial-pole offsets are used.
    #[getter]
    fn pole_offsets(&self) -> bool {
        self.inner.eop_use().pole_offsets
    }

    /// The EOP table (a copy), or None.
    #[getter]
    fn eop(&self) -> Option<PyEopTable> {
        self.inner.eop().map(|t| PyEopTable { inner: t.clone() })
    }

    /// ``(T, omega)`` at TT ``tt_jd1 + tt_jd2`` (two-part Julian date): ``T`` (3, 3), the
    /// left transformation ICRF → ITRF (``v_ITRF = T @ v_ICRF``), and ``omega`` (3,), the
    /// angular velocity of the ITRF relative to the ICRF (rad/s, ITRF axes), with the slow
    /// terms (precession–nutation, polar motion, UT1 − TT) evaluated at the same date. UTC is
    /// TT − 32.184 s − (TAI − UTC) with hifitime's leap seconds; UT1 = TT + (UT1 − TT) is
    /// passed to the Earth rotation angle as (``tt_jd1``, ``tt_jd2`` + (UT1 − TT)/86400).
    /// Raises EphemerisError (a date outside the EOP table), NonFiniteError.
    fn matrix<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::convert::float_arg::tt_jd1)] tt_jd1: f64,
        #[pyo3(from_py_with = crate::convert::float_arg::tt_jd2)] tt_jd2: f64,
    ) -> PyResult<MatrixAndVector<'py>> {
        let slow = self.inner.slow_terms(tt_jd1, tt_jd2).py()?;
        let (t, omega) = self.inner.transform(&slow, tt_jd1, tt_jd2);
        Ok((matrix_to_py(py, &t), vector_to_py(py, &omega)))
    }

    /// The slowly varying terms at TT ``tt_jd1 + tt_jd2``: a dict with
    /// ``celestial_to_intermediate`` (3, 3; ``C``, v_CIRS = C @ v_ICRF),
    /// ``polar_motion`` (3, 3; ``W``, v_ITRF = W @ v_TIRS), ``ut1_minus_tt`` (s) and
    /// ``rotation_rate`` (rad/s of TT: 7.292115146706979e-5 × (1 − LOD/86400); for
    /// ``"iau76_80"`` the rate of GMST 1982) and ``equation_of_equinoxes`` (rad; ``"iau76_80"``
    /// only, else 0; ``C`` is then ``N · P``). Errors as ``matrix``.
    fn slow_terms<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::convert::float_arg::tt_jd1)] tt_jd1: f64,
        #[pyo3(from_py_with = crate::convert::float_arg::tt_jd2)] tt_jd2: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let slow = self.inner.slow_terms(tt_jd1, tt_jd2).py()?;
        let d = PyDict::new(py);
        d.set_item(
            "celestial_to_intermediate",
            matrix_to_py(py, &slow.celestial_to_intermediate),
        )?;
        d.set_item("polar_motion", matrix_to_py(py, &slow.polar_motion))?;
        d.set_item("ut1_minus_tt", slow.ut1_minus_tt)?;
        d.set_item("rotation_rate", slow.rotation_rate)?;
        d.set_item("equation_of_equinoxes", slow.equation_of_equinoxes)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        match self.inner.eop() {
            Some(t) => format!(
                "EarthOrientation(model='{}', eop='{}')",
                earth_model_name(self.inner.model()),
                t.name()
            ),
            None => format!(
                "EarthOrientation(model='{}')",
                earth_model_name(self.inner.model())
            ),
        }
    }
}

/// Earth rotation angle (rad, in [0, 2π)) at UT1 ``ut1_jd1 + ut1_jd2`` (two-part Julian
/// date): IERS Conventions 2010 eq. 5.15, ``2π (0.7790572732640 + 1.00273781191135448
/// (JD_UT1 − 2451545))`` (SOFA ``era00``). Raises NonFiniteError.
#[pyfunction]
pub fn earth_rotation_angle(
    #[pyo3(from_py_with = crate::convert::float_arg::ut1_jd1)] ut1_jd1: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::ut1_jd2)] ut1_jd2: f64,
) -> PyResult<f64> {
    check_finite(
        "Earth rotation angle date (UT1 two-part Julian date)",
        &[ut1_jd1, ut1_jd2],
    )?;
    Ok(dynbody::env::earth_orientation::earth_rotation_angle(
        ut1_jd1, ut1_jd2,
    ))
}

/// Greenwich mean sidereal time, IAU 2006 (rad, in [0, 2π)): the Earth rotation angle at UT1
/// plus the IAU 2006 polynomial in TT (SOFA ``gmst06``); both dates are two-part Julian
/// dates. Raises NonFiniteError.
#[pyfunction]
pub fn gmst_2006(
    #[pyo3(from_py_with = crate::convert::float_arg::ut1_jd1)] ut1_jd1: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::ut1_jd2)] ut1_jd2: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::tt_jd1)] tt_jd1: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::tt_jd2)] tt_jd2: f64,
) -> PyResult<f64> {
    check_finite(
        "GMST dates (UT1 and TT two-part Julian dates)",
        &[ut1_jd1, ut1_jd2, tt_jd1, tt_jd2],
    )?;
    Ok(dynbody::env::earth_orientation::gmst_2006(
        ut1_jd1, ut1_jd2, tt_jd1, tt_jd2,
    ))
}

/// ``(T, omega)`` of the Moon's IAU body-fixed frame at TDB ``tdb_jd1 + tdb_jd2`` (two-part
/// Julian date; IAU WGCCRE 2009 rotation elements, NAIF ``IAU_MOON``): ``T`` (3, 3), the left
/// transformation ICRF → Moon (``v_Moon = T @ v_ICRF``, ``R3(W) R1(90° − δ0) R3(90° + α0)``),
/// and ``omega`` (3,), the Moon frame's angular velocity relative to the ICRF (rad/s, Moon
/// axes). Raises NonFiniteError.
#[pyfunction]
pub fn moon_iau_transform<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::convert::float_arg::tdb_jd1)] tdb_jd1: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::tdb_jd2)] tdb_jd2: f64,
) -> PyResult<MatrixAndVector<'py>> {
    check_finite(
        "Moon orientation date (TDB two-part Julian date)",
        &[tdb_jd1, tdb_jd2],
    )?;
    let (t, omega) = dynbody::env::moon_orientation::moon_iau_transform(tdb_jd1, tdb_jd2);
    Ok((matrix_to_py(py, &t), vector_to_py(py, &omega)))
}

// -------------------------------------------------------------------------------------------
// Gravity fields
// -------------------------------------------------------------------------------------------
