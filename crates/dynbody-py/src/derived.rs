//! Derived states (`dynbody::derived`): geodetic coordinates on a planet shape, NED and LVLH
//! frames — pure functions of states, nothing stored.
//!
//! A planet shape (argument `shape`) is given as `"wgs84"` (the WGS-84 ellipsoid,
//! a = 6378137 m, f = 1/298.257223563), a number (a sphere of that radius, m: geocentric
//! latitudes) or a dict `{"equatorial_radius": a, "flattening": f}` (an oblate ellipsoid,
//! 0 ≤ f < 1; f = 0 is a sphere).

use numpy::PyArray2;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};

use dynbody::derived::{Geodetic, PlanetShape};
use dynbody::Error;

use crate::convert::{arg, matrix_to_py, vector3, vector_to_py};
use crate::errors::{invalid_value, IntoPyResult};
use crate::frames::PyFrameState;
use crate::orbit::number_value;

/// The forms of a shape argument, for messages.
const SHAPE_FORMS: &str =
    "\"wgs84\", a sphere radius in m (a number) or a dict {\"equatorial_radius\": m, \"flattening\": f}";

/// A planet shape from its Python form (module doc), validated by the engine. `what` names
/// the argument in errors.
pub(crate) fn shape_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<PlanetShape> {
    if let Ok(s) = obj.cast::<PyString>() {
        let name = s.to_str()?;
        return match name.trim().to_ascii_lowercase().as_str() {
            "wgs84" | "wgs-84" => Ok(PlanetShape::wgs84()),
            _ => Err(invalid_value(
                what.to_string(),
                format!("'{name}' is not a planet shape (expected {SHAPE_FORMS})"),
            )),
        };
    }
    if obj.is_instance_of::<PyFloat>() || (obj.is_instance_of::<PyInt>() && !obj.is_instance_of::<PyBool>()) {
        let radius = number_value(&|| what.to_string(), obj)?;
        return PlanetShape::spherical(radius).py();
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut equatorial_radius = None;
        let mut flattening = None;
        for (key, value) in d.iter() {
            let key: String = key.extract().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{what}: the keys must be strings (equatorial_radius, flattening)"
                ))
            })?;
            let field = || format!("{what} '{key}'");
            match key.as_str() {
                "equatorial_radius" => equatorial_radius = Some(number_value(&field, &value)?),
                "flattening" => flattening = Some(number_value(&field, &value)?),
                _ => {
                    return Err(invalid_value(
                        what.to_string(),
                        format!("unknown key '{key}' (expected equatorial_radius, flattening)"),
                    ))
                }
            }
        }
        return match (equatorial_radius, flattening) {
            (Some(a), Some(f)) => PlanetShape::ellipsoid(a, f).py(),
            _ => Err(invalid_value(
                what.to_string(),
                "an ellipsoid needs both 'equatorial_radius' (m) and 'flattening'",
            )),
        };
    }
    // numpy scalars and other real numbers.
    if let Some(radius) = crate::convert::real_number(obj, what)? {
        return PlanetShape::spherical(radius).py();
    }
    Err(PyTypeError::new_err(format!(
        "{what} must be {SHAPE_FORMS}, not {}",
        obj.get_type().name()?
    )))
}

/// `"wgs84"`, the default shape.
fn default_shape<'py>(py: Python<'py>, shape: Option<&Bound<'py, PyAny>>) -> PyResult<Bound<'py, PyAny>> {
    Ok(match shape {
        Some(s) => s.clone(),
        None => PyString::new(py, "wgs84").into_any(),
    })
}

/// ``(latitude, longitude, altitude)`` (rad, rad, m) of the planet-fixed position
/// ``position`` (m; origin at the planet centre, z along the rotation axis, x through
/// latitude 0 and longitude 0) relative to ``shape`` (``"wgs84"`` — the default —, a sphere
/// radius in m, or ``{"equatorial_radius": m, "flattening": f}``). On an ellipsoid the
/// latitude is geodetic (the angle of the ellipsoid normal through the point) and the
/// altitude the signed distance along that normal; on a sphere the latitude is geocentric and
/// the altitude ``|r| − R``. East longitude in (−π, π] (0 on the polar axis). Solved to
/// round-off everywhere (a few ulp of max(|r|, a)).
///
/// Raises InvalidValueError (the planet centre, an invalid shape, a wrong shape of array),
/// NonFiniteError, TypeError.
#[pyfunction]
#[pyo3(signature = (position, shape=None), text_signature = "(position, shape=\"wgs84\")")]
pub fn geodetic_from_position<'py>(
    py: Python<'py>,
    position: &Bound<'py, PyAny>,
    shape: Option<&Bound<'py, PyAny>>,
) -> PyResult<(f64, f64, f64)> {
    let shape = shape_arg(&default_shape(py, shape)?, "argument 'shape'")?;
    let r = vector3(position, &arg("position"))?;
    let g = shape.position_to_geodetic(&r).py()?;
    Ok((g.latitude, g.longitude, g.altitude))
}

/// The planet-fixed position (m, float64 array of shape (3,)) of the point at ``latitude``
/// (rad, [−π/2, π/2]; geodetic on an ellipsoid, geocentric on a sphere), east ``longitude``
/// (rad) and ``altitude`` (m, along the normal) relative to ``shape`` (as
/// :func:`geodetic_from_position`): ``x = (N + h) cos φ cos λ``, ``y = (N + h) cos φ sin λ``,
/// ``z = (N (1 − e²) + h) sin φ`` with ``N = a / √(1 − e² sin² φ)``.
///
/// Raises InvalidValueError (a latitude outside [−π/2, π/2], an invalid shape),
/// NonFiniteError, TypeError.
#[pyfunction]
#[pyo3(signature = (latitude, longitude, altitude, shape=None), text_signature = "(latitude, longitude, altitude, shape=\"wgs84\")")]
pub fn position_from_geodetic<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::convert::float_arg::latitude)] latitude: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::longitude)] longitude: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::altitude)] altitude: f64,
    shape: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
    let shape = shape_arg(&default_shape(py, shape)?, "argument 'shape'")?;
    let r = shape
        .geodetic_to_position(&Geodetic::new(latitude, longitude, altitude))
        .py()?;
    Ok(vector_to_py(py, &r))
}

/// The transformation matrix T_pfix_NED (shape (3, 3)) of the North–East–Down frame at
/// ``latitude`` and east ``longitude`` (rad): its rows are north
/// ``(−sin φ cos λ, −sin φ sin λ, cos φ)``, east ``(−sin λ, cos λ, 0)`` and down
/// ``(−cos φ cos λ, −cos φ sin λ, −sin φ)`` in planet-fixed components, so
/// ``v_NED = T @ v_pfix``. Down is the inward ellipsoid normal for a geodetic latitude (``−r̂``
/// for a geocentric one). Raises NonFiniteError.
#[pyfunction]
pub fn ned_transform<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::convert::float_arg::latitude)] latitude: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::longitude)] longitude: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    Error::check_finite(
        || "NED transform latitude and longitude".into(),
        &[latitude, longitude],
    )
    .py()?;
    Ok(matrix_to_py(
        py,
        &dynbody::derived::ned_transform(latitude, longitude),
    ))
}

/// The state (a :class:`FrameState`) of the NED frame of the site at ``latitude``,
/// ``longitude`` (rad) and ``altitude`` (m) on a planet of shape ``shape`` (as
/// :func:`geodetic_from_position`), relative to the planet-fixed frame: position of the site
/// (m, planet-fixed axes), zero velocity, attitude T_pfix_NED (:func:`ned_transform`), zero
/// angular velocity (the frame is fixed in the planet).
///
/// Raises InvalidValueError (latitude outside [−π/2, π/2], an invalid shape),
/// NonFiniteError, TypeError.
#[pyfunction]
#[pyo3(signature = (latitude, longitude, altitude, shape=None), text_signature = "(latitude, longitude, altitude, shape=\"wgs84\")")]
pub fn ned_frame_state<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::convert::float_arg::latitude)] latitude: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::longitude)] longitude: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::altitude)] altitude: f64,
    shape: Option<&Bound<'py, PyAny>>,
) -> PyResult<PyFrameState> {
    let shape = shape_arg(&default_shape(py, shape)?, "argument 'shape'")?;
    let site = Geodetic::new(latitude, longitude, altitude);
    Ok(dynbody::derived::ned_frame_state(&shape, &site).py()?.into())
}

/// The NED frame at the geodetic sub-point of the planet-fixed position ``position`` (m),
/// with its origin at that position (not on the surface): a :class:`FrameState` relative to
/// the planet-fixed frame with position ``position``, zero velocity, attitude T_pfix_NED at
/// the point's latitude and longitude on ``shape`` (as :func:`geodetic_from_position`), zero
/// angular velocity — the frame a vehicle's NED-derived state is expressed in. Raises
/// InvalidValueError (the planet centre, an invalid shape), NonFiniteError, TypeError.
#[pyfunction]
#[pyo3(signature = (position, shape=None), text_signature = "(position, shape=\"wgs84\")")]
pub fn ned_of_point<'py>(
    py: Python<'py>,
    position: &Bound<'py, PyAny>,
    shape: Option<&Bound<'py, PyAny>>,
) -> PyResult<PyFrameState> {
    let shape = shape_arg(&default_shape(py, shape)?, "argument 'shape'")?;
    let r = vector3(position, &arg("position"))?;
    Ok(dynbody::derived::ned_of_point(&shape, &r).py()?.into())
}

/// The state (a :class:`FrameState`) of JEOD's LVLH frame of a vehicle at ``position`` (m)
/// with ``velocity`` (m/s), both relative to the planet's inertial frame in its axes,
/// relative to that frame: origin at the vehicle (position and velocity as given), axes
/// ``ẑ = −r̂`` (towards the planet centre), ``ŷ = −ĥ`` (against the orbital angular momentum
/// h = r × v), ``x̂ = ŷ × ẑ`` (along v on a circular orbit) — the rows of the attitude
/// T_inertial_LVLH — and angular velocity, in LVLH axes, ``(0, −|h|/r², 0)`` rad/s
/// (Keplerian motion), or with ``acceleration`` (m/s², the derivative of ``velocity`` in the
/// same frame) the exact ``(0, −|h|/r², −r (a·ĥ)/|h|)``, whose z component is the precession
/// of the orbit plane under an out-of-plane acceleration.
///
/// Raises InvalidValueError (r = 0, or r × v = 0: no orbit plane), NonFiniteError,
/// TypeError.
#[pyfunction]
#[pyo3(signature = (position, velocity, acceleration=None))]
pub fn lvlh_frame_state(
    position: &Bound<'_, PyAny>,
    velocity: &Bound<'_, PyAny>,
    acceleration: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyFrameState> {
    let r = vector3(position, &arg("position"))?;
    let v = vector3(velocity, &arg("velocity"))?;
    let state = match acceleration {
        Some(a) => {
            let a = vector3(a, &arg("acceleration"))?;
            dynbody::derived::lvlh_frame_state_with_acceleration(&r, &v, &a)
        }
        None => dynbody::derived::lvlh_frame_state(&r, &v),
    };
    Ok(state.py()?.into())
}
