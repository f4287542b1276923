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
    PlanetRotation, PlanetSpec, SharedSpk, SphericalHarmonicField, SpkFile, TdbSeconds,
};
use dynbody::Error;

use crate::convert::{arg, matrix_to_py, vector3, vector_to_py};
use crate::errors::{invalid_value, to_py, unknown_name, IntoPyResult};
use crate::time::PyEpoch;

mod earth_orientation;
mod ephemeris;
mod gravity_field;
mod planets;

pub use earth_orientation::*;
pub use ephemeris::*;
pub use gravity_field::*;
pub(crate) use planets::*;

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
