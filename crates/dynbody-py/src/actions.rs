//! Body actions (`dynbody::actions`): the dicts of `World.apply_actions` and
//! `World.initialize` converted into the engine's `BodyAction` / `StateInit`.
//!
//! Every dict is checked completely (unknown keys named, types, shapes, attitude forms,
//! the combination of values) before anything is applied; the engine then applies the
//! actions on a copy of the World that replaces it only on success.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

use dynbody::actions::{ActionKind, ActionReport, BodyAction, Reference, StateInit, StateValues};
use dynbody::body::AttachGeometry;
use dynbody::body::OwnedGeometry;
use dynbody::derived::Geodetic;
use dynbody::math::{LeftQuaternion, Vector3};

use crate::convert::{array4, matrix3, vector3};
use crate::derived::shape_arg;
use crate::errors::{invalid_value, IntoPyResult};
use crate::forms::{euler_arg, PropertiesArgs};
use crate::orbit::{element_set_from_dict, number_value, set_kind_arg};
use crate::world::attach_geometry;

/// The keys of an action dict.
const ACTION_KEYS: &[&str] = &["name", "state", "attach", "mass"];
/// The keys of a state dict (a `"state"` action, `World.initialize`).
const STATE_KEYS: &[&str] = &[
    "body",
    "frame",
    "reference",
    "position",
    "velocity",
    "quaternion",
    "right_quaternion",
    "matrix",
    "euler",
    "ang_vel",
    "elements",
    "planet_radius",
];
/// The keys of an `"attach"` dict.
const ATTACH_KEYS: &[&str] = &[
    "child",
    "parent",
    "position",
    "matrix",
    "quaternion",
    "child_point",
    "parent_point",
];
/// The keys of a `"mass"` dict.
const MASS_KEYS: &[&str] = &[
    "body",
    "mass",
    "center_of_mass",
    "inertia",
    "principal_moments",
    "principal_axes",
    "inertia_about_structure_origin",
    "t_struct_body",
    "body_euler",
];
const LVLH_KEYS: &[&str] = &["vehicle", "planet"];
const NED_KEYS: &[&str] = &["planet", "latitude", "longitude", "altitude", "shape"];

/// The entries of a dict with str keys, each one of `allowed`; None values count as absent.
/// `what` names the dict in errors (TypeError for a non-dict or a non-str key,
/// InvalidValueError naming an unknown key).
struct Entries<'py> {
    what: String,
    entries: Vec<(String, Bound<'py, PyAny>)>,
}

impl<'py> Entries<'py> {
    fn new(obj: &Bound<'py, PyAny>, what: String, allowed: &[&str]) -> PyResult<Self> {
        let listed = allowed.join(", ");
        let dict = obj.cast::<PyDict>().map_err(|_| {
            PyTypeError::new_err(format!(
                "{what} must be a dict (keys {listed}), not {}",
                obj.get_type().name().map(|n| n.to_string()).unwrap_or_default()
            ))
        })?;
        let mut entries = Vec::with_capacity(dict.len());
        for (key, value) in dict.iter() {
            let key: String = key.extract().map_err(|_| {
                PyTypeError::new_err(format!("{what}: the keys must be strings (expected {listed})"))
            })?;
            if !allowed.contains(&key.as_str()) {
                return Err(invalid_value(
                    what,
                    format!("unknown key '{key}' (expected {listed})"),
                ));
            }
            if !value.is_none() {
                entries.push((key, value));
            }
        }
        Ok(Self { what, entries })
    }

    fn get(&self, key: &str) -> Option<&Bound<'py, PyAny>> {
        self.entries.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }

    fn has(&self, key: &str) -> bool {
        self.get(key).is_some()
    }

    /// `<what> '<key>'`.
    fn field(&self, key: &str) -> String {
        format!("{} '{key}'", self.what)
    }

    fn required(&self, key: &str, hint: &str) -> PyResult<&Bound<'py, PyAny>> {
        self.get(key)
            .ok_or_else(|| invalid_value(self.what.clone(), format!("needs a '{key}' ({hint})")))
    }

    fn string(&self, key: &str, value: &Bound<'py, PyAny>) -> PyResult<String> {
        match value.cast::<PyString>() {
            Ok(s) => Ok(s.to_str()?.to_owned()),
            Err(_) => Err(PyTypeError::new_err(format!(
                "{} must be a str, not {}",
                self.field(key),
                value.get_type().name()?
            ))),
        }
    }

    fn required_string(&self, key: &str, hint: &str) -> PyResult<String> {
        let value = self.required(key, hint)?;
        self.string(key, value)
    }

    fn optional_string(&self, key: &str) -> PyResult<Option<String>> {
        self.get(key).map(|v| self.string(key, v)).transpose()
    }

    fn number(&self, key: &str, value: &Bound<'py, PyAny>) -> PyResult<f64> {
        number_value(&|| self.field(key), value)
    }

    fn vector(&self, key: &str) -> PyResult<Option<Vector3>> {
        self.get(key).map(|v| vector3(v, &|| self.field(key))).transpose()
    }
}

/// The attitude T_reference_subject of a state dict: at most one of `quaternion` (left,
/// [s, x, y, z]), `right_quaternion`, `matrix`, `euler` (`(sequence_name, angles_rad)`).
fn attitude(e: &Entries<'_>) -> PyResult<Option<LeftQuaternion>> {
    let forms = ["quaternion", "right_quaternion", "matrix", "euler"];
    let given: Vec<&str> = forms.into_iter().filter(|f| e.has(f)).collect();
    if given.len() > 1 {
        return Err(invalid_value(
            format!("{} attitude", e.what),
            format!(
                "give at most one of quaternion, right_quaternion, matrix, euler (got {})",
                given.join(" and ")
            ),
        ));
    }
    let Some(&form) = given.first() else {
        return Ok(None);
    };
    let Some(value) = e.get(form) else {
        return Ok(None);
    };
    let what = || e.field(form);
    Ok(Some(match form {
        "quaternion" => LeftQuaternion::from_scalar_first(array4(value, &what)?, what).py()?,
        "right_quaternion" => LeftQuaternion::from_right_scalar_first(array4(value, &what)?, what).py()?,
        "matrix" => LeftQuaternion::from_matrix(&matrix3(value, &what)?, what).py()?,
        _ => LeftQuaternion::from_matrix(&euler_arg(value, &what)?, what).py()?,
    }))
}

/// The `reference` of a state dict: a frame name, `{"lvlh": {"vehicle", "planet"}}` or
/// `{"ned": {"planet", "latitude", "longitude", "altitude", "shape"}}`.
fn reference(e: &Entries<'_>) -> PyResult<Reference> {
    let hint = "a frame name, {\"lvlh\": {\"vehicle\": .., \"planet\": ..}} or {\"ned\": {\"planet\": .., \
                \"latitude\": .., \"longitude\": .., \"altitude\": ..}}";
    let value = e.required("reference", hint)?;
    let what = e.field("reference");
    if let Ok(s) = value.cast::<PyString>() {
        return Ok(Reference::Frame(s.to_str()?.to_owned()));
    }
    let outer = Entries::new(value, what.clone(), &["lvlh", "ned"])?;
    match (outer.get("lvlh"), outer.get("ned")) {
        (Some(lvlh), None) => {
            let l = Entries::new(lvlh, format!("{what} 'lvlh'"), LVLH_KEYS)?;
            Ok(Reference::Lvlh {
                vehicle: l.required_string("vehicle", "the body whose LVLH frame it is")?,
                planet: l.required_string("planet", "the planet it orbits, e.g. \"Earth\"")?,
            })
        }
        (None, Some(ned)) => {
            let n = Entries::new(ned, format!("{what} 'ned'"), NED_KEYS)?;
            let planet = n.required_string("planet", "a planet with a planet-fixed frame, e.g. \"Earth\"")?;
            let latitude = n.number("latitude", n.required("latitude", "rad")?)?;
            let longitude = n.number("longitude", n.required("longitude", "rad, east")?)?;
            let altitude = match n.get("altitude") {
                Some(a) => n.number("altitude", a)?,
                None => 0.0,
            };
            let shape = n
                .get("shape")
                .map(|s| shape_arg(s, &n.field("shape")))
                .transpose()?;
            Ok(Reference::Ned {
                planet,
                site: Geodetic::new(latitude, longitude, altitude),
                shape,
            })
        }
        _ => Err(invalid_value(what, format!("must be {hint}"))),
    }
}

/// A state initialization from its dict (`what` names the dict in errors).
pub(crate) fn state_init(obj: &Bound<'_, PyAny>, what: String) -> PyResult<StateInit> {
    let e = Entries::new(obj, what, STATE_KEYS)?;
    let body = e.required_string("body", "the body whose tree is set")?;
    let subject = e
        .optional_string("frame")?
        .unwrap_or_else(|| "composite_body".to_owned());
    let reference = reference(&e)?;
    let position = e.vector("position")?;
    let velocity = e.vector("velocity")?;
    let attitude = attitude(&e)?;
    let rate = e.vector("ang_vel")?;
    let elements = e.get("elements");
    let planet_radius = e
        .get("planet_radius")
        .map(|r| e.number("planet_radius", r))
        .transpose()?;
    if planet_radius.is_some() && elements.is_none() {
        return Err(invalid_value(
            e.field("planet_radius"),
            "is only used with 'elements' (the radius the altitudes of sets 4, 5 and 11 are measured from)",
        ));
    }
    let values = match (position, velocity, attitude, rate, elements) {
        (Some(position), Some(velocity), None, None, None) => {
            StateValues::Translational { position, velocity }
        }
        (None, None, Some(attitude), Some(rate), None) => StateValues::Rotational { attitude, rate },
        (Some(position), Some(velocity), Some(attitude), Some(rate), None) => StateValues::Full {
            position,
            velocity,
            attitude,
            rate,
        },
        (None, None, None, None, Some(elements)) => {
            let what = e.field("elements");
            // The set number first (its own key), then exactly the set's values.
            let dict = elements.cast::<PyDict>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{what} must be a dict {{\"set\": n, <the set's values>}}, not {}",
                    elements
                        .get_type()
                        .name()
                        .map(|n| n.to_string())
                        .unwrap_or_default()
                ))
            })?;
            let number = dict
                .get_item("set")?
                .ok_or_else(|| invalid_value(what.clone(), "needs a 'set' (1, 2, 3, 4, 5, 6, 10 or 11)"))?;
            let kind = set_kind_arg(&number, &format!("{what} 'set'"))?;
            if dict.contains("planet_radius")? {
                return Err(invalid_value(
                    what,
                    "unknown key 'planet_radius' (give planet_radius in the state dict, next to 'elements')",
                ));
            }
            StateValues::Elements {
                set: element_set_from_dict(kind, elements, &what, &["set"])?,
                planet_radius,
            }
        }
        _ => {
            let given: Vec<&str> = ["position", "velocity", "attitude", "ang_vel", "elements"]
                .into_iter()
                .zip([
                    position.is_some(),
                    velocity.is_some(),
                    attitude.is_some(),
                    rate.is_some(),
                    elements.is_some(),
                ])
                .filter_map(|(name, given)| given.then_some(name))
                .collect();
            let got = if given.is_empty() {
                "nothing was given".to_owned()
            } else {
                format!("got {}", given.join(", "))
            };
            return Err(invalid_value(
                e.what.clone(),
                format!(
                    "give position and velocity (translational), an attitude (quaternion, \
                     right_quaternion, matrix or euler) and ang_vel (rotational), all four (full), \
                     or elements ({got})"
                ),
            ));
        }
    };
    Ok(StateInit {
        body,
        subject,
        reference,
        values,
    })
}

/// The core mass properties of a `"mass"` dict (the keyword forms of `World.add_body`).
fn mass_action(obj: &Bound<'_, PyAny>, what: String) -> PyResult<ActionKind> {
    let e = Entries::new(obj, what, MASS_KEYS)?;
    let body = e.required_string("body", "the body whose core mass properties are set")?;
    let mass = e.number("mass", e.required("mass", "kg")?)?;
    let center_of_mass = e.required("center_of_mass", "m, structural frame")?;
    let properties = PropertiesArgs {
        mass,
        center_of_mass,
        inertia: e.get("inertia"),
        principal_moments: e.get("principal_moments"),
        principal_axes: e.get("principal_axes"),
        inertia_about_structure_origin: e.get("inertia_about_structure_origin"),
        t_struct_body: e.get("t_struct_body"),
        body_euler: e.get("body_euler"),
    }
    .build(&body)?;
    Ok(ActionKind::MassProperties { body, properties })
}

/// An initialization-time attachment of an `"attach"` dict (the geometry keywords of
/// `World.attach_at_initialization`).
fn attach_action(obj: &Bound<'_, PyAny>, what: String) -> PyResult<ActionKind> {
    let e = Entries::new(obj, what, ATTACH_KEYS)?;
    let child = e.required_string("child", "the body attached")?;
    let parent = e.required_string("parent", "the body it is attached to")?;
    let child_point = e.optional_string("child_point")?;
    let parent_point = e.optional_string("parent_point")?;
    let geometry = attach_geometry(
        &child,
        &parent,
        e.get("position"),
        e.get("matrix"),
        e.get("quaternion"),
        child_point.as_deref(),
        parent_point.as_deref(),
    )?;
    let geometry = match geometry {
        AttachGeometry::Pose(pose) => OwnedGeometry::Pose(pose),
        AttachGeometry::Points {
            child_point,
            parent_point,
        } => OwnedGeometry::Points {
            child_point: child_point.to_owned(),
            parent_point: parent_point.to_owned(),
        },
    };
    Ok(ActionKind::Attach {
        child,
        parent,
        geometry,
    })
}

/// One action dict (`index` in the list).
fn body_action(obj: &Bound<'_, PyAny>, index: usize) -> PyResult<BodyAction> {
    let what = format!("actions[{index}]");
    let e = Entries::new(obj, what, ACTION_KEYS)?;
    let name = e.required_string("name", "the action's name, used in errors and the report")?;
    let what = format!("actions[{index}] '{name}'");
    let kinds: Vec<&str> = ["state", "attach", "mass"]
        .into_iter()
        .filter(|k| e.has(k))
        .collect();
    let kind = match kinds.as_slice() {
        ["state"] => {
            let value = e.required("state", "")?;
            ActionKind::State(state_init(value, format!("{what} 'state'"))?)
        }
        ["attach"] => attach_action(e.required("attach", "")?, format!("{what} 'attach'"))?,
        ["mass"] => mass_action(e.required("mass", "")?, format!("{what} 'mass'"))?,
        _ => {
            let got = if kinds.is_empty() {
                "none was given".to_owned()
            } else {
                format!("got {}", kinds.join(" and "))
            };
            return Err(invalid_value(
                what,
                format!("give exactly one of 'state', 'attach', 'mass' ({got})"),
            ));
        }
    };
    Ok(BodyAction { name, kind })
}

/// The action list of `World.apply_actions`: a list (any iterable but a dict or str) of
/// action dicts.
pub(crate) fn body_actions(actions: &Bound<'_, PyAny>) -> PyResult<Vec<BodyAction>> {
    if actions.is_instance_of::<PyDict>() || actions.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(
            "argument 'actions' must be a list of action dicts, not a single dict or str",
        ));
    }
    let iter = actions.try_iter().map_err(|_| {
        PyTypeError::new_err(format!(
            "argument 'actions' must be a list of action dicts, not {}",
            actions
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    let mut out = Vec::new();
    for (index, action) in iter.enumerate() {
        out.push(body_action(&action?, index)?);
    }
    Ok(out)
}

/// The report of `World.apply_actions` as a dict: `applied` (the action names in the order
/// they applied) and `passes` (the passes the state initializations took).
pub(crate) fn report_to_py<'py>(py: Python<'py>, report: &ActionReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("applied", PyList::new(py, &report.applied)?)?;
    d.set_item("passes", report.passes)?;
    Ok(d)
}
