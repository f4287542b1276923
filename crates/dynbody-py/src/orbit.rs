//! Keplerian orbital elements (`dynbody::orbit`): the full derived set of an orbit from a
//! state, JEOD's numbered element sets to and from a state, and Kepler's equation.
//!
//! Units are SI: lengths in m, speeds in m/s, angles in rad, times in s, the gravitational
//! parameter μ in m³/s². States are the position and velocity of the body relative to the
//! planet's centre, in the axes of one frame (the element angles are measured in those axes:
//! the inclination from its z axis, the node from its x axis).
//!
//! An element set is passed as its JEOD number and a dict of its six values keyed by the
//! engine's field names ([`ElementSetKind::field_names`]); the dict must have exactly those
//! keys (a missing or an extra key is an `InvalidValueError` naming it and listing the set's
//! keys).

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};

use dynbody::orbit::{Conic, ElementSet, ElementSetKind, OrbitalElements};

use crate::convert::{arg, vector3, vector_to_py};
use crate::environment::VectorPair;
use crate::errors::{invalid_value, IntoPyResult};

/// The WGS-84 equatorial radius (m), the default `planet_radius` of the element-set
/// functions (altitudes of sets 4, 5 and 11 are measured from it).
pub(crate) const DEFAULT_PLANET_RADIUS: f64 = dynbody::derived::WGS84_EQUATORIAL_RADIUS;

/// The valid set numbers, for messages.
const SET_NUMBERS: &str = "1, 2, 3, 4, 5, 6, 10, 11";

/// An element-set number: an int (not a bool or a float) naming one of JEOD's sets.
/// TypeError for anything else; InvalidValueError (the engine's, listing the numbers) for an
/// int that is not a set.
pub(crate) fn set_kind_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<ElementSetKind> {
    let type_error = || -> PyResult<PyErr> {
        Ok(PyTypeError::new_err(format!(
            "{what} must be an element set number (an int: {SET_NUMBERS}), not {}",
            obj.get_type().name()?
        )))
    };
    if obj.is_instance_of::<PyBool>() || obj.is_instance_of::<PyFloat>() {
        return Err(type_error()?);
    }
    // Any integer (Python's or numpy's, through __index__).
    let number: i64 = match obj.extract() {
        Ok(n) => n,
        Err(_) if obj.is_instance_of::<PyInt>() => i64::MAX,
        Err(_) => return Err(type_error()?),
    };
    match u8::try_from(number) {
        Ok(n) => ElementSetKind::from_number(n).py(),
        Err(_) => Err(invalid_value(
            "orbital element set number".into(),
            format!("must be one of {SET_NUMBERS} (got {obj})"),
        )),
    }
}

/// A number from a dict entry: a real number (Python's or numpy's float or int), not a bool
/// or a str. NaN and infinity pass (the engine rejects them with NonFiniteError).
pub(crate) fn number_value(what: &dyn Fn() -> String, value: &Bound<'_, PyAny>) -> PyResult<f64> {
    if value.is_instance_of::<PyString>() || value.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!(
            "{} must be a number, not {}",
            what(),
            value.get_type().name()?
        )));
    }
    crate::convert::float_or(value, &what(), || {
        PyTypeError::new_err(format!(
            "{} must be a number, not {}",
            what(),
            value.get_type().name().map(|n| n.to_string()).unwrap_or_default()
        ))
    })
}

/// The element set `kind` from the dict `values` (exactly the set's field names; `ignore`
/// lists keys that the caller handles itself, e.g. `set`). `what` names the dict in errors.
pub(crate) fn element_set_from_dict(
    kind: ElementSetKind,
    values: &Bound<'_, PyAny>,
    what: &str,
    ignore: &[&str],
) -> PyResult<ElementSet> {
    let names = kind.field_names();
    let listed = names.join(", ");
    let dict = values.cast::<PyDict>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what} must be a dict of the values of element set {} ({listed}), not {}",
            kind.number(),
            values
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    let mut found: [Option<f64>; 6] = [None; 6];
    let mut extra = Vec::new();
    for (key, value) in dict.iter() {
        let key: String = key.extract().map_err(|_| {
            PyTypeError::new_err(format!("{what}: the keys must be strings (expected {listed})"))
        })?;
        if ignore.contains(&key.as_str()) {
            continue;
        }
        match names.iter().position(|n| *n == key) {
            Some(k) => {
                let field = || format!("{what} '{key}'");
                found[k] = Some(number_value(&field, &value)?);
            }
            None => extra.push(key),
        }
    }
    let missing: Vec<&str> = names
        .iter()
        .zip(found)
        .filter_map(|(name, v)| v.is_none().then_some(*name))
        .collect();
    if !missing.is_empty() || !extra.is_empty() {
        let mut problems = Vec::new();
        if !missing.is_empty() {
            problems.push(format!("missing {}", quoted(&missing)));
        }
        if !extra.is_empty() {
            let extra: Vec<&str> = extra.iter().map(String::as_str).collect();
            problems.push(format!("unknown {}", quoted(&extra)));
        }
        return Err(invalid_value(
            what.to_string(),
            format!(
                "{} (element set {} takes exactly {listed}; angles in rad)",
                problems.join(" and "),
                kind.number()
            ),
        ));
    }
    let mut array = [0.0; 6];
    for (slot, value) in array.iter_mut().zip(found) {
        *slot = value.unwrap_or(f64::NAN);
    }
    Ok(ElementSet::from_values(kind, array))
}

/// `'a', 'b'` (with "key"/"keys" before it).
fn quoted(names: &[&str]) -> String {
    let noun = if names.len() == 1 { "key" } else { "keys" };
    let list: Vec<String> = names.iter().map(|n| format!("'{n}'")).collect();
    format!("{noun} {}", list.join(", "))
}

/// The set's values as a dict keyed by its field names.
fn element_set_to_dict<'py>(py: Python<'py>, set: &ElementSet) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, value) in set.kind().field_names().iter().zip(set.values()) {
        d.set_item(*name, value)?;
    }
    Ok(d)
}

fn conic_name(conic: Conic) -> &'static str {
    match conic {
        Conic::Elliptic => "elliptic",
        Conic::Parabolic => "parabolic",
        Conic::Hyperbolic => "hyperbolic",
    }
}

/// Every Keplerian element and derived quantity of the two-body orbit through the state
/// ``position`` (m), ``velocity`` (m/s) of the body relative to the planet's centre (any
/// frame's axes; the angles are measured in them), under the gravitational parameter ``mu``
/// (m³/s²): JEOD's ``OrbitalElements`` (Vallado 4th ed. Algorithm 9, RV2COE, the in-plane
/// angles by atan2), as a dict:
///
/// - ``gravitational_parameter`` (m³/s²); ``conic``: ``"elliptic"``, ``"parabolic"``
///   (|e − 1| < 1e-11) or ``"hyperbolic"``;
/// - ``circular`` (e < 1e-11: ω set to 0, ν measured from the node) and ``equatorial`` (i
///   within 1e-11 rad of 0 or π: Ω set to 0, the x axis stands in for the node) — the
///   singular-case flags;
/// - ``semi_major_axis`` a (m; < 0 hyperbolic, inf parabolic), ``eccentricity`` e,
///   ``inclination`` i (rad, [0, π]), ``raan`` Ω, ``arg_periapsis`` ω (rad, [0, 2π)),
///   ``true_anomaly`` ν, ``mean_anomaly`` M, ``eccentric_anomaly`` (E, hyperbolic H or
///   parabolic D = tan(ν/2)) — elliptic in [0, 2π), open orbits signed (negative before
///   periapsis);
/// - ``semi_latus_rectum`` p, ``periapsis_radius``, ``apoapsis_radius`` (m; inf for open
///   orbits), ``mean_motion`` (rad/s), ``period`` (s; inf for open orbits),
///   ``time_since_periapsis`` (s; since the node, or the x axis, for singular orbits);
/// - ``arg_latitude`` u = ω + ν and ``true_longitude`` Ω + ω + ν (rad, [0, 2π));
/// - ``specific_energy`` (m²/s²), ``angular_momentum`` h = r × v (m²/s, shape (3,)),
///   ``angular_momentum_magnitude``, ``radius`` (m), ``radial_velocity`` (m/s, positive
///   outwards), ``speed`` (m/s).
///
/// All in-plane angles are measured in the direction of motion. Raises NonFiniteError,
/// InvalidValueError (mu ≤ 0, position zero, a rectilinear state), InvalidValueError /
/// TypeError for a wrong shape or type.
#[pyfunction]
pub fn orbital_elements<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::convert::float_arg::mu)] mu: f64,
    position: &Bound<'py, PyAny>,
    velocity: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let r = vector3(position, &arg("position"))?;
    let v = vector3(velocity, &arg("velocity"))?;
    let e = OrbitalElements::from_state(mu, r, v).py()?;
    let d = PyDict::new(py);
    d.set_item("gravitational_parameter", e.gravitational_parameter)?;
    d.set_item("conic", conic_name(e.conic))?;
    d.set_item("circular", e.circular)?;
    d.set_item("equatorial", e.equatorial)?;
    d.set_item("semi_major_axis", e.semi_major_axis)?;
    d.set_item("eccentricity", e.eccentricity)?;
    d.set_item("inclination", e.inclination)?;
    d.set_item("raan", e.raan)?;
    d.set_item("arg_periapsis", e.arg_periapsis)?;
    d.set_item("true_anomaly", e.true_anomaly)?;
    d.set_item("mean_anomaly", e.mean_anomaly)?;
    d.set_item("eccentric_anomaly", e.eccentric_anomaly)?;
    d.set_item("semi_latus_rectum", e.semi_latus_rectum)?;
    d.set_item("periapsis_radius", e.periapsis_radius)?;
    d.set_item("apoapsis_radius", e.apoapsis_radius)?;
    d.set_item("mean_motion", e.mean_motion)?;
    d.set_item("period", e.period)?;
    d.set_item("time_since_periapsis", e.time_since_periapsis)?;
    d.set_item("arg_latitude", e.arg_latitude)?;
    d.set_item("true_longitude", e.true_longitude)?;
    d.set_item("specific_energy", e.specific_energy)?;
    d.set_item("angular_momentum", vector_to_py(py, &e.angular_momentum))?;
    d.set_item("angular_momentum_magnitude", e.angular_momentum_magnitude)?;
    d.set_item("radius", e.radius)?;
    d.set_item("radial_velocity", e.radial_velocity)?;
    d.set_item("speed", e.speed)?;
    Ok(d)
}

/// ``(position, velocity)`` (m, m/s; float64 arrays of shape (3,)) of the body relative to
/// the planet's centre, in the frame the angles are measured in, from JEOD's element set
/// ``set`` (1, 2, 3, 4, 5, 6, 10 or 11) with the values ``elements``, a dict with exactly the
/// set's keys (angles in rad, lengths in m, times in s, speeds in m/s):
///
/// - 1: ``semi_major_axis``, ``eccentricity``, ``inclination``, ``raan``, ``arg_periapsis``,
///   ``time_since_periapsis``;
/// - 2: as 1 with ``mean_anomaly`` instead of the time;
/// - 3: ``semi_latus_rectum``, ``eccentricity``, ``inclination``, ``raan``,
///   ``arg_periapsis``, ``true_anomaly`` (any conic, the parabola included);
/// - 4: ``inclination``, ``raan``, ``periapsis_altitude``, ``apoapsis_altitude``,
///   ``arg_periapsis``, ``true_anomaly`` (elliptic);
/// - 5: as 4 with ``time_since_periapsis`` instead of the true anomaly;
/// - 6: ``semi_major_axis``, ``inclination``, ``raan``, ``arg_latitude``, ``radius``,
///   ``radial_velocity``;
/// - 10: ``semi_major_axis``, ``eccentricity``, ``inclination``, ``true_anomaly``, ``raan``,
///   ``arg_periapsis``;
/// - 11: ``apoapsis_altitude``, ``periapsis_altitude``, ``inclination``, ``true_anomaly``,
///   ``raan``, ``arg_periapsis`` (elliptic).
///
/// ``mu``: gravitational parameter (m³/s²); ``planet_radius``: the radius (m) the altitudes
/// of sets 4, 5 and 11 are measured from (default the WGS-84 equatorial radius 6378137 m).
/// Semi-major axes are negative for hyperbolas.
///
/// Raises InvalidValueError (an unknown set number, missing or extra keys — named, with the
/// set's keys —, e < 0, a sign of a that does not match e, i outside [0, π], a hyperbolic ν
/// beyond the asymptotes, an apoapsis below the periapsis, ...), NonFiniteError (NaN or
/// infinity), TypeError.
#[pyfunction]
#[pyo3(signature = (set, elements, mu, planet_radius=DEFAULT_PLANET_RADIUS))]
pub fn state_from_elements<'py>(
    py: Python<'py>,
    set: &Bound<'py, PyAny>,
    elements: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::convert::float_arg::mu)] mu: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::planet_radius)] planet_radius: f64,
) -> PyResult<VectorPair<'py>> {
    let kind = set_kind_arg(set, "argument 'set'")?;
    let set = element_set_from_dict(kind, elements, "argument 'elements'", &[])?;
    let (r, v) = set.to_state(mu, planet_radius).py()?;
    Ok((vector_to_py(py, &r), vector_to_py(py, &v)))
}

/// The values of JEOD's element set ``set`` (1, 2, 3, 4, 5, 6, 10 or 11) describing the state
/// ``position`` (m), ``velocity`` (m/s) of the body relative to the planet's centre (any
/// frame's axes) under ``mu`` (m³/s²), with altitudes above ``planet_radius`` (m, default
/// 6378137): a dict with the set's keys (as :func:`state_from_elements` takes them). The
/// values are those of :func:`orbital_elements` (its ranges and singular-case conventions:
/// ω = 0 for a circular orbit, Ω = 0 for an equatorial one).
///
/// Raises the errors of :func:`orbital_elements`, and InvalidValueError for an unknown set
/// number, a negative ``planet_radius``, a parabolic state in a set that needs a (1, 2, 6,
/// 10) and an open state in an elliptic-only set (4, 5, 11).
#[pyfunction]
#[pyo3(signature = (set, mu, position, velocity, planet_radius=DEFAULT_PLANET_RADIUS))]
pub fn elements_from_state<'py>(
    py: Python<'py>,
    set: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::convert::float_arg::mu)] mu: f64,
    position: &Bound<'py, PyAny>,
    velocity: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::convert::float_arg::planet_radius)] planet_radius: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let kind = set_kind_arg(set, "argument 'set'")?;
    let r = vector3(position, &arg("position"))?;
    let v = vector3(velocity, &arg("velocity"))?;
    let set = ElementSet::from_state(kind, mu, planet_radius, r, v).py()?;
    element_set_to_dict(py, &set)
}

/// The keys of JEOD's element set ``set`` (1, 2, 3, 4, 5, 6, 10 or 11), in the set's order:
/// the dict keys :func:`state_from_elements` takes and :func:`elements_from_state` returns.
/// Raises InvalidValueError for another number.
#[pyfunction]
pub fn element_set_fields(set: &Bound<'_, PyAny>) -> PyResult<Vec<&'static str>> {
    Ok(set_kind_arg(set, "argument 'set'")?.field_names().to_vec())
}

/// The true anomaly ν (rad) from the mean anomaly ``mean_anomaly`` M (rad) for eccentricity
/// ``eccentricity`` e ≥ 0: Kepler's equation M = E − e sin E (e < 1; M reduced modulo 2π,
/// ν in [0, 2π)), Barker's equation M = D + D³/3 (e = 1, ν in (−π, π)) or the hyperbolic
/// M = e sinh H − H (e > 1, ν between the asymptotes), solved by Newton's method to round-off.
/// Raises InvalidValueError (e < 0, no convergence), NonFiniteError.
#[pyfunction]
pub fn true_from_mean(
    #[pyo3(from_py_with = crate::convert::float_arg::mean_anomaly)] mean_anomaly: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::eccentricity)] eccentricity: f64,
) -> PyResult<f64> {
    dynbody::orbit::kepler::true_from_mean(mean_anomaly, eccentricity).py()
}

/// The mean anomaly M (rad) from the true anomaly ``true_anomaly`` ν (rad) for eccentricity
/// ``eccentricity`` e ≥ 0 (the inverse of :func:`true_from_mean`): in [0, 2π) for e < 1,
/// signed (negative before periapsis) for e ≥ 1. Raises InvalidValueError (e < 0, ν on or
/// beyond the asymptotes of a hyperbola, ν = π on a parabola), NonFiniteError.
#[pyfunction]
pub fn mean_from_true(
    #[pyo3(from_py_with = crate::convert::float_arg::true_anomaly)] true_anomaly: f64,
    #[pyo3(from_py_with = crate::convert::float_arg::eccentricity)] eccentricity: f64,
) -> PyResult<f64> {
    dynbody::orbit::kepler::mean_from_true(true_anomaly, eccentricity).py()
}
