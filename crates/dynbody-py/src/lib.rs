//! `dynbody._core`: the Python bindings of the dynbody engine.
//!
//! Bindings only: every function converts its arguments, calls the engine, and converts the
//! result (or maps the engine error onto the Python exception hierarchy of [`errors`]).
//! There is no physics here. The Python package `dynbody` re-exports everything.
//!
//! - [`errors`]: exception classes and the engine-error mapping;
//! - [`convert`]: numpy / sequences ↔ nalgebra with shape checks;
//! - [`forms`]: the keyword-argument forms shared by several classes (inertia and body
//!   axes, mass points, poses, attitudes, frame states);
//! - [`frames`]: `FrameTree`, `FrameState`;
//! - [`mass`]: `MassTree`, `MassProperties`;
//! - [`world`]: `World` (frames, DynBodies, staged states, propagation, loads, time
//!   steps);
//! - [`simulation`]: `Simulation`, `Recording`, `load_scenario` (TOML scenario runs);
//! - [`environment`]: `Ephemeris`, `EopTable`, `EarthOrientation`, `GravityField`, the NAIF
//!   names and the Earth/Moon orientation functions (the planets of a World are installed
//!   with `World.set_environment`);
//! - [`orbit`]: orbital elements from a state, JEOD's element sets to and from a state,
//!   Kepler's equation;
//! - [`derived`]: geodetic coordinates on planet shapes, NED and LVLH frames;
//! - [`actions`]: the dicts of `World.apply_actions` / `World.initialize` (body actions,
//!   staged state initialization);
//! - [`math`]: quaternions, Euler sequences, inertia tensors;
//! - [`time`]: `Epoch`, `SimClock`.

use pyo3::prelude::*;

mod actions;
mod convert;
mod derived;
mod environment;
mod errors;
mod forms;
mod frames;
mod handles;
mod mass;
mod math;
mod orbit;
mod results;
mod simulation;
mod spec;
mod time;
mod world;

/// Rust core of dynbody (import ``dynbody`` instead).
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<frames::PyFrameTree>()?;
    m.add_class::<frames::PyFrameState>()?;
    m.add_class::<mass::PyMassTree>()?;
    m.add_class::<mass::PyMassProperties>()?;
    m.add_class::<world::PyWorld>()?;
    m.add_class::<handles::PyBody>()?;
    m.add_class::<handles::PyFrame>()?;
    m.add_class::<results::PyActionReport>()?;
    m.add_class::<results::PyLoad>()?;
    m.add_class::<results::PyGravityControl>()?;
    m.add_class::<results::PyFrameDerivatives>()?;
    m.add_class::<results::PyForceAndTorque>()?;
    m.add_class::<results::PyCollectedLoads>()?;
    m.add_class::<results::PyBodyOptions>()?;
    m.add_class::<results::PyFrameSwitch>()?;
    m.add_class::<results::PyTriggerState>()?;
    m.add_class::<simulation::PySimulation>()?;
    m.add_class::<simulation::PyRecording>()?;
    m.add_function(wrap_pyfunction!(simulation::load_scenario, m)?)?;
    m.add_class::<environment::PyEphemeris>()?;
    m.add_class::<environment::PyEopTable>()?;
    m.add_class::<environment::PyEarthOrientation>()?;
    m.add_class::<environment::PyGravityField>()?;
    m.add_function(wrap_pyfunction!(environment::py_naif_id, m)?)?;
    m.add_function(wrap_pyfunction!(environment::py_naif_name, m)?)?;
    m.add_function(wrap_pyfunction!(environment::earth_rotation_angle, m)?)?;
    m.add_function(wrap_pyfunction!(environment::gmst_2006, m)?)?;
    m.add_function(wrap_pyfunction!(environment::moon_iau_transform, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::orbital_elements, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::state_from_elements, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::elements_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::element_set_fields, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::true_from_mean, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::mean_from_true, m)?)?;
    m.add_function(wrap_pyfunction!(derived::geodetic_from_position, m)?)?;
    m.add_function(wrap_pyfunction!(derived::position_from_geodetic, m)?)?;
    m.add_function(wrap_pyfunction!(derived::ned_transform, m)?)?;
    m.add_function(wrap_pyfunction!(derived::ned_frame_state, m)?)?;
    m.add_function(wrap_pyfunction!(derived::ned_of_point, m)?)?;
    m.add_function(wrap_pyfunction!(derived::lvlh_frame_state, m)?)?;
    m.add_class::<time::PyEpoch>()?;
    m.add_class::<time::PySimClock>()?;
    m.add_function(wrap_pyfunction!(math::left_quaternion_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(math::matrix_from_left_quaternion, m)?)?;
    m.add_function(wrap_pyfunction!(math::left_quaternion_from_axis_angle, m)?)?;
    m.add_function(wrap_pyfunction!(math::left_quaternion_derivative, m)?)?;
    m.add_function(wrap_pyfunction!(math::euler_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(math::matrix_from_euler, m)?)?;
    m.add_function(wrap_pyfunction!(math::euler_sequences, m)?)?;
    m.add_function(wrap_pyfunction!(math::inertia_principal_moments, m)?)?;
    m.add_function(wrap_pyfunction!(math::inertia_in_axes, m)?)?;
    m.add_function(wrap_pyfunction!(math::inertia_shifted_from_center_of_mass, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("UNIT_NORM_TOLERANCE", dynbody::math::UNIT_NORM_TOLERANCE)?;
    m.add("ORTHONORMAL_TOLERANCE", dynbody::math::ORTHONORMAL_TOLERANCE)?;
    Ok(())
}
