//! numpy / Python sequences ↔ nalgebra, with the shape checks done here so that a wrong
//! argument is reported by name.
//!
//! Inputs: anything `numpy.asarray(x, dtype=float64)` accepts (lists, tuples, arrays of any
//! numeric dtype or memory order). Something that cannot be converted raises `TypeError`;
//! an array of the wrong shape raises `InvalidValueError`; both name the argument. Values
//! are passed on unchanged — NaN and infinity are the engine's to reject (`NonFiniteError`),
//! so that the message is the engine's.
//!
//! Numbers: a float argument accepts what Python's `float()` accepts of a number (int,
//! float, numpy scalars); one that does not fit a 64-bit float (an int such as `10**400`)
//! raises `InvalidValueError` naming the argument, not Python's `OverflowError` — in a
//! scalar argument ([`float`], the `from_py_with` extractors of [`float_arg`]) and in an
//! array-like.
//!
//! Outputs: new, writeable `numpy.float64` arrays (a copy; changing one changes nothing in
//! the engine).

use numpy::ndarray::Array2;
use numpy::prelude::*;
use numpy::{PyArray1, PyArray2, PyArrayDyn};
use pyo3::exceptions::{PyOverflowError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyString};

use dynbody::math::{Matrix3, Vector3};

use crate::errors::invalid_value;

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The elements of `obj` as f64 in row-major order, checked to have shape `shape`.
fn elements<const N: usize>(
    obj: &Bound<'_, PyAny>,
    shape: &[usize],
    what: &dyn Fn() -> String,
) -> PyResult<[f64; N]> {
    let expected = || format!("an array-like of numbers of shape {}", shape_text(shape));
    // numpy turns a string into a 0-d array of str, and `float64` then parses it; a string is
    // never a vector, so refuse it up front with a clear message.
    if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(PyTypeError::new_err(format!(
            "{} must be {}, not {}",
            what(),
            expected(),
            obj.get_type().name()?
        )));
    }
    let py = obj.py();
    let numpy = py.import("numpy")?;
    let float64 = numpy.getattr("float64")?;
    let array = numpy.getattr("asarray")?.call1((obj, float64)).map_err(|e| {
        if e.is_instance_of::<PyOverflowError>(py) {
            invalid_value(what(), TOO_LARGE.to_owned())
        } else {
            PyTypeError::new_err(format!("{} must be {}: {}", what(), expected(), e.value(py)))
        }
    })?;
    let array = array
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| PyTypeError::new_err(format!("{} must be {}", what(), expected())))?;
    let got = array.shape().to_vec();
    if got != shape {
        return Err(invalid_value(
            what(),
            format!(
                "must have shape {}, got shape {}",
                shape_text(shape),
                shape_text(&got)
            ),
        ));
    }
    let view = array
        .try_readonly()
        .map_err(|e| PyTypeError::new_err(format!("{}: cannot read the array: {e}", what())))?;
    let mut out = [0.0; N];
    // `iter` walks the logical (row-major) order whatever the memory layout.
    for (slot, value) in out.iter_mut().zip(view.as_array().iter()) {
        *slot = *value;
    }
    Ok(out)
}

/// The rule a number too large for a float breaks.
const TOO_LARGE: &str = "a number does not fit a 64-bit float (magnitude above 1.8e308)";

/// A float from a Python number: PyO3's `f64` extraction (a `TypeError` for what is not a
/// number), except that a number too large for a 64-bit float (Python's `OverflowError`) is
/// an `InvalidValueError` naming `what`.
pub fn float(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<f64> {
    obj.extract::<f64>().map_err(|e| {
        if !e.is_instance_of::<PyOverflowError>(obj.py()) {
            return e;
        }
        let text = obj.repr().map(|r| r.to_string()).unwrap_or_default();
        let shown: String = text.chars().take(24).collect();
        let shown = if shown.len() < text.len() {
            format!("{shown}... ({} characters)", text.chars().count())
        } else {
            shown
        };
        invalid_value(
            what.to_owned(),
            format!("{shown} does not fit a 64-bit float (magnitude above 1.8e308)"),
        )
    })
}

/// The numbers of a sequence ([`float`] each; `what[k]` names one that does not fit).
pub fn floats(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let items: Vec<Bound<'_, PyAny>> = obj.extract()?;
    items
        .iter()
        .enumerate()
        .map(|(k, item)| float(item, &format!("{what}[{k}]")))
        .collect()
}

/// [`float`], with `type_error` for what is not a number (instead of PyO3's `TypeError`).
pub fn float_or(obj: &Bound<'_, PyAny>, what: &str, type_error: impl FnOnce() -> PyErr) -> PyResult<f64> {
    float(obj, what).map_err(|e| {
        if e.is_instance_of::<PyTypeError>(obj.py()) {
            type_error()
        } else {
            e
        }
    })
}

/// A number that is not a bool: `Ok(None)` when `obj` is not one (a bool, a str, any
/// other object), [`float`]'s error when it does not fit a float.
pub fn real_number(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Option<f64>> {
    if obj.is_instance_of::<pyo3::types::PyBool>() {
        return Ok(None);
    }
    match float(obj, what) {
        Ok(x) => Ok(Some(x)),
        Err(e) if e.is_instance_of::<PyOverflowError>(obj.py()) => Err(e),
        Err(e) if e.is_instance_of::<PyTypeError>(obj.py()) => Ok(None),
        Err(e) => Err(e),
    }
}

/// `from_py_with` extractors of the bindings' float arguments, one per argument name
/// (`#[pyo3(from_py_with = crate::convert::float_arg::mass)] mass: f64`): [`float`] with
/// `argument '<name>'`; the `opt_` ones for `Option<f64>` arguments (None stays None), and
/// `initial` for a list of floats.
pub mod float_arg {
    use pyo3::prelude::*;

    macro_rules! extractors {
        ($($name:ident),* $(,)?) => {
            $(
                #[doc = concat!("The float argument `", stringify!($name), "`.")]
                pub fn $name(obj: &Bound<'_, PyAny>) -> PyResult<f64> {
                    super::float(obj, concat!("argument '", stringify!($name), "'"))
                }
            )*
        };
    }

    extractors!(
        altitude,
        angle,
        duration,
        eccentricity,
        latitude,
        longitude,
        mass,
        mean_anomaly,
        mjd_utc,
        mu,
        planet_radius,
        radius,
        seconds,
        step,
        step_seconds,
        tdb_jd1,
        tdb_jd2,
        true_anomaly,
        tt_jd1,
        tt_jd2,
        ut1_jd1,
        ut1_jd2,
    );

    /// The optional float argument `mu` (None: not given).
    pub fn opt_mu(obj: &Bound<'_, PyAny>) -> PyResult<Option<f64>> {
        if obj.is_none() {
            return Ok(None);
        }
        mu(obj).map(Some)
    }

    /// The list-of-floats argument `initial` (any sequence of numbers).
    pub fn initial(obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
        super::floats(obj, "argument 'initial'")
    }
}

/// A 3-vector (shape `(3,)`).
pub fn vector3(obj: &Bound<'_, PyAny>, what: &dyn Fn() -> String) -> PyResult<Vector3> {
    Ok(Vector3::from(elements::<3>(obj, &[3], what)?))
}

/// A quaternion or other 4-vector (shape `(4,)`), as given.
pub fn array4(obj: &Bound<'_, PyAny>, what: &dyn Fn() -> String) -> PyResult<[f64; 4]> {
    elements::<4>(obj, &[4], what)
}

/// A 3×3 matrix (shape `(3, 3)`, `m[i][j]` = row i, column j).
pub fn matrix3(obj: &Bound<'_, PyAny>, what: &dyn Fn() -> String) -> PyResult<Matrix3> {
    let e = elements::<9>(obj, &[3, 3], what)?;
    Ok(Matrix3::from_row_slice(&e))
}

/// An argument description for the engine's `what` closures: `argument 'name'`.
pub fn arg(name: &'static str) -> impl Fn() -> String {
    move || format!("argument '{name}'")
}

/// A new float64 array of shape `(N,)`.
pub fn to_array1<'py>(py: Python<'py>, values: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, values)
}

/// A new float64 array of shape `(3,)`.
pub fn vector_to_py<'py>(py: Python<'py>, v: &Vector3) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v.as_slice())
}

/// A new float64 array of shape `(3, 3)` (row-major, `out[i, j] = m[(i, j)]`).
pub fn matrix_to_py<'py>(py: Python<'py>, m: &Matrix3) -> Bound<'py, PyArray2<f64>> {
    let a = Array2::from_shape_fn((3, 3), |(i, j)| m[(i, j)]);
    PyArray2::from_owned_array(py, a)
}

/// `[x, y, z]` with each number in Rust's round-trip (`{:?}`) form, for `__repr__`.
pub fn fmt_vec(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
    format!("[{}]", parts.join(", "))
}
