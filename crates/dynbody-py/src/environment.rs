//! The environment's data and models on their own: `Ephemeris` (JPL SPK files), `EopTable`
//! and `EarthOrientation` (ICRF → ITRF), `GravityField` (spherical harmonics), the NAIF
//! names, and the Earth/Moon orientation functions — wrappers of `dynbody::env`.
//!
//! Data files named by a relative path that does not exist are looked up in the directories
//! of the environment variable ``DYNBODY_DATA_PATH`` (as the scenario loader does; the Python
//! package fills it with the data directories of the installed data packages), so
//! ``Ephemeris("de421.bsp")`` works after ``import dynbody``.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyList, PyString};

use dynbody::env::{
    naif_id, naif_name, EarthOrientation, EarthRotationModel, EnvironmentSpec, EopTable, EphemerisSource,
    GravityControl, PlanetRotation, PlanetSpec, SharedSpk, SphericalHarmonicField, SpkFile, TdbSeconds,
};
use dynbody::Error;

use crate::convert::{arg, matrix_to_py, vector3, vector_to_py};
use crate::errors::{invalid_value, to_py, unknown_name, IntoPyResult};
use crate::time::PyEpoch;

/// Two float64 vectors of shape (3,) (a position and a velocity).
pub(crate) type VectorPair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);
/// A (3, 3) matrix and a (3,) vector (a transformation and an angular velocity).
pub(crate) type MatrixAndVector<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<f64>>);
/// A (3,) vector and a (3, 3) matrix (an acceleration and its gradient).
pub(crate) type VectorAndMatrix<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>);

/// `path` itself when it exists (or is absolute); else, for a relative path, the first
/// directory of `DYNBODY_DATA_PATH` holding it; else `path` unchanged (the engine then reports
/// the missing file under the name given).
pub(crate) fn data_file(path: &Path) -> PathBuf {
    if path.exists() || path.is_absolute() {
        return path.to_path_buf();
    }
    dynbody::scenario::data_path()
        .into_iter()
        .map(|dir| dir.join(path))
        .find(|candidate| candidate.is_file())
        .unwrap_or_else(|| path.to_path_buf())
}

/// A NAIF body given as an id (int) or a name (str).
fn body_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<i32> {
    if obj.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!(
            "argument '{what}' must be a NAIF id (int) or a body name (str), not bool"
        )));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        let name = s.to_str()?;
        return naif_id(name).ok_or_else(|| {
            to_py(Error::Ephemeris {
                what: format!("body '{name}'"),
                reason: "not a NAIF body name (e.g. Sun, Earth, Moon, EMB, Mars barycenter, SSB; \
                         or give the NAIF id)"
                    .into(),
            })
        });
    }
    // Any integer (Python's or numpy's, through __index__), but not a float.
    if !obj.is_instance_of::<PyFloat>() {
        if let Ok(id) = obj.extract::<i64>() {
            return i32::try_from(id).map_err(|_| {
                to_py(Error::Ephemeris {
                    what: format!("body {id}"),
                    reason: "a NAIF id must fit in 32 bits".into(),
                })
            });
        }
    }
    Err(PyTypeError::new_err(format!(
        "argument '{what}' must be a NAIF id (int) or a body name (str), not {}",
        obj.get_type().name()?
    )))
}

/// An epoch for ephemeris queries: an `Epoch` or epoch text (its TDB reading, ERFA's series,
/// rounded to the nanosecond: the TDB it was written in comes back exactly), or TDB seconds
/// past J2000.
fn tdb_arg(obj: &Bound<'_, PyAny>) -> PyResult<TdbSeconds> {
    let of_epoch = |epoch: &dynbody::time::Epoch| -> PyResult<TdbSeconds> {
        let reading = dynbody::time::reading(epoch, dynbody::time::Scale::Tdb, None).py()?;
        let (whole, fraction) = reading.seconds_since_j2000_split();
        Ok(TdbSeconds::from_parts(whole, fraction))
    };
    if let Ok(e) = obj.cast::<PyEpoch>() {
        return of_epoch(&e.get().inner);
    }
    if let Ok(s) = obj.cast::<PyString>() {
        let epoch = dynbody::time::parse_epoch(s.to_str()?).py()?;
        return of_epoch(&epoch);
    }
    // A real number (Python's or numpy's float or int), but not a bool.
    if let Some(seconds) = crate::convert::real_number(obj, "argument 'epoch' (TDB seconds past J2000)")? {
        Error::check_finite(|| "argument 'epoch' (TDB seconds past J2000)".into(), &[seconds]).py()?;
        return Ok(TdbSeconds::new(seconds));
    }
    Err(PyTypeError::new_err(format!(
        "argument 'epoch' must be an Epoch, epoch text or TDB seconds past J2000 (float), not {}",
        obj.get_type().name()?
    )))
}

fn check_finite(what: &str, values: &[f64]) -> PyResult<()> {
    Error::check_finite(|| what.to_string(), values).py()
}

// -------------------------------------------------------------------------------------------
// Ephemeris
// -------------------------------------------------------------------------------------------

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
pub(crate) const EARTH_MODELS: &str = "\"iau2006\" or \"rotation_angle_only\"";

/// `"iau2006"` / `"rotation_angle_only"` → the model.
pub(crate) fn earth_model_arg(name: &str, what: &str) -> PyResult<EarthRotationModel> {
    match name {
        "iau2006" => Ok(EarthRotationModel::Iau2006),
        "rotation_angle_only" => Ok(EarthRotationModel::RotationAngleOnly),
        _ => Err(invalid_value(
            what.to_string(),
            format!("'{name}' is not an Earth rotation model (expected {EARTH_MODELS})"),
        )),
    }
}

fn earth_model_name(model: EarthRotationModel) -> &'static str {
    match model {
        EarthRotationModel::Iau2006 => "iau2006",
        EarthRotationModel::RotationAngleOnly => "rotation_angle_only",
    }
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
/// ``EarthOrientation(model="iau2006", eop=None)``:
///
/// - ``"iau2006"``: the CIO-based IAU 2006/2000A transformation of the IERS Conventions 2010,
///   ``T = W(x_p, y_p, s') · R3(ERA) · C(X + dX, Y + dY, s)``; with an EOP table, UT1, the
///   polar motion and the celestial-pole offsets dX, dY come from it (≈ 0.1 mas), without one
///   UT1 = UTC and there is no polar motion nor dX, dY (≈ 400 m at the surface);
/// - ``"rotation_angle_only"``: ``T = R3(ERA)`` (UT1 from the table when given).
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
    #[pyo3(signature = (model="iau2006", eop=None))]
    fn new(model: &str, eop: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let model = earth_model_arg(model, "argument 'model'")?;
        let eop = eop.map(|e| eop_arg(e, "argument 'eop'")).transpose()?;
        Ok(Self {
            inner: EarthOrientation::new(model, eop),
        })
    }

    /// The rotation model: ``"iau2006"`` or ``"rotation_angle_only"``.
    #[getter]
    fn model(&self) -> &'static str {
        earth_model_name(self.inner.model())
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
    /// ``rotation_rate`` (rad/s of TT: 7.292115146706979e-5 × (1 − LOD/86400)). Errors as
    /// ``matrix``.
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

/// The keys of a planet dict of `World.set_environment`.
const PLANET_KEYS: &str = "name, mu, gravity_field, rotation, eop, position";
/// The `(key, value)` pairs of `obj`, a dict with str keys (each one of `allowed`, a
/// comma-separated list); `what` names the dict in errors. None values count as absent.
fn dict_entries<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    allowed: &str,
) -> PyResult<Vec<(String, Bound<'py, PyAny>)>> {
    let dict = obj.cast::<PyDict>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what} must be a dict (keys {allowed}), not {}",
            obj.get_type().name().map(|n| n.to_string()).unwrap_or_default()
        ))
    })?;
    let mut out = Vec::with_capacity(dict.len());
    for (key, value) in dict.iter() {
        let key: String = key.extract().map_err(|_| {
            PyTypeError::new_err(format!("{what}: the keys must be strings (expected {allowed})"))
        })?;
        if !allowed.split(", ").any(|k| k == key) {
            return Err(invalid_value(
                what.to_string(),
                format!("unknown key '{key}' (expected {allowed})"),
            ));
        }
        if !value.is_none() {
            out.push((key, value));
        }
    }
    Ok(out)
}

fn type_error(what: &str, key: &str, expected: &str, got: &Bound<'_, PyAny>) -> PyErr {
    PyTypeError::new_err(format!(
        "{what} '{key}' must be {expected}, not {}",
        got.get_type().name().map(|n| n.to_string()).unwrap_or_default()
    ))
}

fn str_value(what: &str, key: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    match value.cast::<PyString>() {
        Ok(s) => Ok(s.to_str()?.to_owned()),
        Err(_) => Err(type_error(what, key, "a str", value)),
    }
}

fn float_value(what: &str, key: &str, value: &Bound<'_, PyAny>) -> PyResult<f64> {
    if value.is_instance_of::<PyString>() || value.is_instance_of::<PyBool>() {
        return Err(type_error(what, key, "a number", value));
    }
    crate::convert::float_or(value, &format!("{what} '{key}'"), || {
        type_error(what, key, "a number", value)
    })
}

/// The rotation names of a planet dict.
const ROTATIONS: &str = "\"iau2006\", \"rotation_angle_only\", \"iau_moon\" or \"none\"";

/// One planet dict of `World.set_environment` (`index` in the list), checked: unknown keys,
/// types, the rotation name, `eop` only with an Earth rotation, `position` only without an
/// ephemeris. Data files are loaded here.
fn planet_spec(obj: &Bound<'_, PyAny>, index: usize, has_ephemeris: bool) -> PyResult<PlanetSpec> {
    let mut what = format!("planets[{index}]");
    let entries = dict_entries(obj, &what, PLANET_KEYS)?;
    let Some((_, name)) = entries.iter().find(|(k, _)| k == "name") else {
        return Err(invalid_value(what, "needs a 'name' (e.g. \"Earth\")"));
    };
    let name = str_value(&what, "name", name)?;
    what = format!("planets[{index}] '{name}'");
    let mut planet = PlanetSpec::new(&name);
    let mut rotation: Option<String> = None;
    let mut eop: Option<EopTable> = None;
    for (key, value) in &entries {
        match key.as_str() {
            "mu" => planet.mu = Some(float_value(&what, key, value)?),
            "gravity_field" => planet.field = Some(field_arg(value, &format!("{what} 'gravity_field'"))?),
            "rotation" => rotation = Some(str_value(&what, key, value)?),
            "eop" => eop = Some(eop_arg(value, &format!("{what} 'eop'"))?),
            "position" => {
                if has_ephemeris {
                    return Err(invalid_value(
                        format!("{what} 'position'"),
                        "is for planets without an ephemeris; the ephemeris gives it",
                    ));
                }
                planet.fixed_position = vector3(value, &|| format!("{what} 'position'"))?;
            }
            _ => {}
        }
    }
    let earth = |model: EarthRotationModel, eop: Option<EopTable>| {
        Some(PlanetRotation::Earth(EarthOrientation::new(model, eop)))
    };
    let has_eop = eop.is_some();
    planet.rotation = match rotation.as_deref() {
        None if has_eop => earth(EarthRotationModel::Iau2006, eop),
        None => None,
        Some(model @ ("iau2006" | "rotation_angle_only")) => earth(earth_model_arg(model, &what)?, eop),
        Some("iau_moon") => Some(PlanetRotation::MoonIau),
        Some("none") => Some(PlanetRotation::None),
        Some(other) => {
            return Err(invalid_value(
                format!("{what} 'rotation'"),
                format!("'{other}' is not a rotation (expected {ROTATIONS})"),
            ))
        }
    };
    if has_eop && !matches!(planet.rotation, Some(PlanetRotation::Earth(_))) {
        return Err(invalid_value(
            format!("{what} 'eop'"),
            "applies only to an Earth rotation model (rotation \"iau2006\" or \"rotation_angle_only\")",
        ));
    }
    Ok(planet)
}

/// `World.set_environment`'s arguments as the engine's spec.
pub(crate) fn environment_spec(
    planets: &Bound<'_, PyAny>,
    ephemeris: Option<&Bound<'_, PyAny>>,
) -> PyResult<EnvironmentSpec> {
    let ephemeris = match ephemeris {
        None => EphemerisSource::Fixed,
        Some(e) => match e.cast::<PyEphemeris>() {
            Ok(e) => EphemerisSource::Spk(SharedSpk(e.get().inner.clone())),
            Err(_) => {
                let path: PathBuf = e.extract().map_err(|_| {
                    PyTypeError::new_err(format!(
                        "argument 'ephemeris' must be an Ephemeris or the path of an SPK file, not {}",
                        e.get_type().name().map(|n| n.to_string()).unwrap_or_default()
                    ))
                })?;
                EphemerisSource::Spk(SharedSpk(Arc::new(SpkFile::load(&data_file(&path)).py()?)))
            }
        },
    };
    let has_ephemeris = matches!(ephemeris, EphemerisSource::Spk(_));
    if planets.is_instance_of::<PyString>() || planets.is_instance_of::<PyDict>() {
        return Err(PyTypeError::new_err(
            "argument 'planets' must be a list of planet dicts, not a single str or dict",
        ));
    }
    let iter = planets.try_iter().map_err(|_| {
        PyTypeError::new_err(format!(
            "argument 'planets' must be a list of planet dicts, not {}",
            planets
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    let mut specs = Vec::new();
    for (index, planet) in iter.enumerate() {
        specs.push(planet_spec(&planet?, index, has_ephemeris)?);
    }
    Ok(EnvironmentSpec {
        ephemeris,
        planets: specs,
    })
}

/// A gravity control as a dict (the keys of a `gravity` entry of `[[bodies]]`; degree and order None when
/// left to their defaults).
pub(crate) fn gravity_control_to_py<'py>(
    py: Python<'py>,
    c: &GravityControl,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("source", &c.source)?;
    d.set_item("active", c.active)?;
    d.set_item("spherical", c.spherical)?;
    d.set_item("degree", c.degree)?;
    d.set_item("order", c.order)?;
    d.set_item("gradient", c.gradient)?;
    Ok(d)
}
