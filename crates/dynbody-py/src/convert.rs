//! numpy / Python sequences ↔ nalgebra, with the shape checks done here so that a wrong
//! argument is reported by name.
//!
//! Inputs: anything `numpy.asarray(x, dtype=float64)` accepts (lists, tuples, arrays of any
//! numeric dtype or memory order). Something that cannot be converted raises `TypeError`;
//! an array of the wrong shape raises `InvalidValueError`; both name the argument. Values
//! are passed on unchanged — NaN and infinity are the engine's to reject (`NonFiniteError`),
//! so that the message is the engine's.
//!
//! Outputs: new, writeable `numpy.float64` arrays (a copy; changing one changes nothing in
//! the engine).

use numpy::ndarray::Array2;
use numpy::prelude::*;
use numpy::{PyArray1, PyArray2, PyArrayDyn};
use pyo3::exceptions::PyTypeError;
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
    let array = numpy
        .getattr("asarray")?
        .call1((obj, float64))
        .map_err(|e| PyTypeError::new_err(format!("{} must be {}: {}", what(), expected(), e.value(py))))?;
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
