//! Specs from Python: a dict (or keyword arguments) read into the engine's scenario types
//! (`dynbody::scenario`: body actions, initializers, events, triggers, loads, gravity
//! controls), the same serde types a TOML scenario is read into.
//!
//! The Python value is first converted into a TOML value (dict → table with str keys,
//! list / tuple / NumPy array → array, bool, int, float, str; a `None` value in a dict is
//! an absent key) and then deserialized by the same serde code as a scenario file. So a
//! spec has the scenario's names, defaults, units, types and messages, and a misspelt key
//! is refused the same way. The conversion is written here rather than taken from
//! `pythonize` because pythonize reads a bool as the value's truthiness (`active="no"`
//! would be `True`), which would be a silent wrong answer; here a bool is only a bool, as
//! in TOML.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde::de::DeserializeOwned;

use crate::errors::invalid_value;

/// `what` with the path of a value inside it (`actions[0].initialize.position`).
fn place(what: &str, path: &str) -> String {
    if path.is_empty() {
        what.to_string()
    } else if path.starts_with('[') {
        format!("{what}{path}")
    } else {
        format!("{what} {path}")
    }
}

/// The TOML value of a Python value; `path` locates it in errors (`[0].initialize.position`).
/// Integers beyond i64 become floats (a float field takes them, e.g. a GM in m³/s²);
/// `wide` collects their paths, so that one given where an integer is wanted is refused as
/// out of range rather than as a float.
fn toml_value(
    obj: &Bound<'_, PyAny>,
    what: &str,
    path: &str,
    wide: &mut Vec<String>,
) -> PyResult<toml::Value> {
    let here = || place(what, path);
    if obj.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(obj.extract()?));
    }
    if obj.is_instance_of::<PyInt>() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(toml::Value::Integer(i));
        }
        // Beyond i64: as a float, refused when even that overflows (10**400).
        return match obj.extract::<f64>() {
            Ok(x) => {
                wide.push(path.to_string());
                Ok(toml::Value::Float(x))
            }
            Err(_) => Err(invalid_value(here(), "the integer is too large for a float")),
        };
    }
    if obj.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(obj.extract()?));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_str()?.to_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut table = toml::Table::new();
        for (key, value) in d.iter() {
            let key: String = key
                .extract()
                .map_err(|_| PyTypeError::new_err(format!("{}: the keys of a dict must be str", here())))?;
            if value.is_none() {
                continue;
            }
            let inner = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            table.insert(key, toml_value(&value, what, &inner, wide)?);
        }
        return Ok(toml::Value::Table(table));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut array = Vec::new();
        for (k, item) in obj.try_iter()?.enumerate() {
            let item = item?;
            if item.is_none() {
                return Err(PyTypeError::new_err(format!(
                    "{}: None is not a value (leave the key out instead)",
                    place(what, &format!("{path}[{k}]"))
                )));
            }
            array.push(toml_value(&item, what, &format!("{path}[{k}]"), wide)?);
        }
        return Ok(toml::Value::Array(array));
    }
    // NumPy arrays and scalars: as the Python values they hold.
    if let Ok(module) = obj.get_type().module() {
        if module.to_str()?.starts_with("numpy") && obj.hasattr("tolist")? {
            return toml_value(&obj.call_method0("tolist")?, what, path, wide);
        }
    }
    Err(PyTypeError::new_err(format!(
        "{}: a value of type {} is not a spec value (expected a dict, list, tuple, NumPy array, str, int, float or bool)",
        here(),
        obj.get_type().name()?
    )))
}

/// Reads `obj` into the spec type `T` (see the module doc); `what` names it in errors: a
/// wrong type is a TypeError, any other broken rule (unknown or missing key, wrong
/// length, unknown choice) an InvalidValueError naming the key's path.
pub(crate) fn from_py<T: DeserializeOwned>(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<T> {
    let mut wide = Vec::new();
    let value = toml_value(obj, what, "", &mut wide)?;
    serde_path_to_error::deserialize::<_, T>(value).map_err(|e| {
        let path = e.path().to_string();
        let message = dynbody::scenario::serde_message(e.inner().message());
        let place = place(what, if path == "." { "" } else { &path });
        if wide.contains(&path) {
            invalid_value(place, "the integer is out of range")
        } else if is_shape_error(&message, &path) {
            invalid_value(place, format!("has the wrong shape ({message})"))
        } else if message.starts_with("invalid type") {
            PyTypeError::new_err(format!("{place}: {message}"))
        } else {
            invalid_value(place, message)
        }
    })
}

/// Whether serde's "invalid type" is a wrong shape of numbers (an InvalidValueError, as the
/// keyword arguments' arrays report it): a number where an array is wanted (a scalar for a
/// 3-vector), or an array inside an array where a number is wanted (a (3, 1) array for a
/// 3-vector). Other wrong types (a str for a number, a number for a str) are TypeErrors.
fn is_shape_error(message: &str, path: &str) -> bool {
    let Some(rest) = message.strip_prefix("invalid type: ") else {
        return false;
    };
    let (given, expected) = rest.split_once(", expected").unwrap_or((rest, ""));
    let number = given.starts_with("floating point") || given.starts_with("integer");
    (number && expected.contains("array")) || (given.starts_with("sequence") && path.ends_with(']'))
}

/// A spec given as a dict or as keyword arguments (not both).
pub(crate) fn dict_or_kwargs<T: DeserializeOwned>(
    py: Python<'_>,
    spec: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyDict>>,
    what: &str,
) -> PyResult<T> {
    match (spec, kwargs.filter(|k| !k.is_empty())) {
        (Some(spec), None) => from_py(spec, what),
        (None, Some(kwargs)) => from_py(kwargs.as_any(), what),
        (None, None) => from_py(PyDict::new(py).as_any(), what),
        (Some(_), Some(_)) => Err(PyTypeError::new_err(format!(
            "{what}: give a dict or keyword arguments, not both"
        ))),
    }
}
