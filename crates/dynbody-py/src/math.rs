//! Attitude and inertia functions: thin wrappers of `dynbody::math`.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use dynbody::math::{finite_vector, EulerSequence, InertiaTensor, LeftQuaternion};

use crate::convert::{arg, array4, matrix3, matrix_to_py, to_array1, vector3};
use crate::errors::IntoPyResult;

fn sequence(name: &str) -> PyResult<EulerSequence> {
    name.parse::<EulerSequence>().py()
}

/// The JEOD left transformation quaternion [s, x, y, z] (scalar first) of the transformation
/// matrix ``m`` = T_parent_this (v_this = T v_parent).
///
/// Raises InvalidMatrixError unless ``m`` is orthonormal within 1e-9 with determinant +1,
/// NonFiniteError for NaN/inf, InvalidValueError for a shape other than (3, 3).
#[pyfunction]
pub fn left_quaternion_from_matrix<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let t = matrix3(m, &arg("m"))?;
    let q = LeftQuaternion::from_matrix(&t, arg("m")).py()?;
    Ok(to_array1(py, &q.to_scalar_first()))
}

/// The transformation matrix T_parent_this (shape (3, 3)) of the left quaternion
/// ``q`` = [s, x, y, z]: its Hamilton rotation matrix.
///
/// Raises InvalidQuaternionError unless |‖q‖ − 1| ≤ 1e-9 (the quaternion is then normalized
/// exactly), NonFiniteError, InvalidValueError for a shape other than (4,).
#[pyfunction]
pub fn matrix_from_left_quaternion<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = LeftQuaternion::from_scalar_first(array4(q, &arg("q"))?, arg("q")).py()?;
    Ok(matrix_to_py(py, &q.matrix()))
}

/// Left quaternion of a frame rotated by ``angle`` (rad, right-hand rule) about ``axis``
/// (parent components; any non-zero length) relative to its parent:
/// Q = [cos(θ/2), −sin(θ/2)·û]. +90° about z gives [cos 45°, 0, 0, −sin 45°].
#[pyfunction]
pub fn left_quaternion_from_axis_angle<'py>(
    py: Python<'py>,
    axis: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::convert::float_arg::angle)] angle: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let axis = vector3(axis, &arg("axis"))?;
    let q = LeftQuaternion::from_axis_angle(axis, angle, || "axis-angle rotation".into()).py()?;
    Ok(to_array1(py, &q.to_scalar_first()))
}

/// Time derivative dQ/dt (1/s, shape (4,)) of the left quaternion ``q`` of a frame whose
/// angular velocity relative to its parent is ``ang_vel`` (rad/s, in the frame's own axes):
/// dQ/dt = [0, −ω/2] ⊗ Q.
#[pyfunction]
pub fn left_quaternion_derivative<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    ang_vel: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = LeftQuaternion::from_scalar_first(array4(q, &arg("q"))?, arg("q")).py()?;
    let w = vector3(ang_vel, &arg("ang_vel"))?;
    let w = finite_vector(arg("ang_vel"), w).py()?;
    Ok(to_array1(py, &q.derivative(&w)))
}

/// Angles (rad, shape (3,), in the order of the sequence) of the JEOD Euler transformation
/// ``sequence`` (e.g. "yaw_pitch_roll") that reproduce the transformation matrix
/// ``m`` = T_parent_this. For "yaw_pitch_roll", T = T_x(roll)·T_y(pitch)·T_z(yaw) and the
/// result is [yaw, pitch, roll]. Ranges: first and third in (−π, π]; second in [−π/2, π/2]
/// (Tait–Bryan) or [0, π] (symmetric sequences such as "yaw_roll_yaw"). At gimbal lock the
/// first angle is 0 and the third carries the rotation.
#[pyfunction]
pub fn euler_from_matrix<'py>(
    py: Python<'py>,
    sequence: &str,
    m: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let seq = self::sequence(sequence)?;
    let t = matrix3(m, &arg("m"))?;
    dynbody::math::validate_transformation_matrix(&t, arg("m")).py()?;
    Ok(to_array1(py, &seq.from_matrix(&t)))
}

/// The transformation matrix T_parent_this (shape (3, 3)) of the JEOD Euler transformation
/// ``sequence`` with ``angles`` (rad, in the order of the sequence):
/// T = T_k(θ3)·T_j(θ2)·T_i(θ1), where T_n(θ) is the elementary transformation of a frame
/// turned by +θ about its axis n (T_z(θ) = [[c, s, 0], [−s, c, 0], [0, 0, 1]]).
#[pyfunction]
pub fn matrix_from_euler<'py>(
    py: Python<'py>,
    sequence: &str,
    angles: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let seq = self::sequence(sequence)?;
    let a = vector3(angles, &arg("angles"))?;
    let t = seq.try_to_matrix([a.x, a.y, a.z], arg("angles")).py()?;
    Ok(matrix_to_py(py, &t))
}

/// The names of JEOD's twelve Euler transformation sequences, Tait–Bryan first
/// (roll = x, pitch = y, yaw = z; "yaw_pitch_roll" = z, then y, then x).
#[pyfunction]
pub fn euler_sequences() -> Vec<&'static str> {
    EulerSequence::ALL.iter().map(|s| s.name()).collect()
}

/// Principal moments (kg·m², ascending, shape (3,)) of the inertia tensor ``m`` (kg·m²,
/// tensor form: diagonal = moments, off-diagonal = negated products of inertia).
///
/// Raises InvalidInertiaError unless ``m`` is symmetric (relative 1e-10), positive definite
/// and satisfies the triangle inequality of its principal moments.
#[pyfunction]
pub fn inertia_principal_moments<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let i = InertiaTensor::new(matrix3(m, &arg("m"))?, arg("m")).py()?;
    Ok(to_array1(py, &i.principal_moments()))
}

/// The inertia tensor ``m`` (kg·m², validated as in inertia_principal_moments) expressed in
/// other axes: I_new = T·I_old·Tᵀ, where ``t_old_new`` (a rotation) maps old-axis components
/// to new-axis components. The reference point is unchanged.
#[pyfunction]
pub fn inertia_in_axes<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    t_old_new: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let i = InertiaTensor::new(matrix3(m, &arg("m"))?, arg("m")).py()?;
    let t = matrix3(t_old_new, &arg("t_old_new"))?;
    dynbody::math::validate_transformation_matrix(&t, arg("t_old_new")).py()?;
    Ok(matrix_to_py(py, i.in_axes(&t).matrix()))
}

/// Parallel-axis theorem: ``m`` (kg·m²) is about the centre of mass of a body of ``mass``
/// (kg, > 0); ``offset`` (m, same axes) is the vector between the centre of mass and a point
/// P (its sign does not matter). Returns the inertia about P:
/// I_P = I_cm + mass·(|d|²·E − d·dᵀ).
#[pyfunction]
pub fn inertia_shifted_from_center_of_mass<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::convert::float_arg::mass)] mass: f64,
    offset: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let i = InertiaTensor::new(matrix3(m, &arg("m"))?, arg("m")).py()?;
    let d = vector3(offset, &arg("offset"))?;
    let shifted = i
        .shifted_from_center_of_mass(mass, &d, || "argument".into())
        .py()?;
    Ok(matrix_to_py(py, shifted.matrix()))
}
