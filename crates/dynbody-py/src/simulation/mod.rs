//! `Simulation`, `Recording` and `load_scenario`: runs of `dynbody::sim::Simulation` built
//! from TOML scenarios (`dynbody::scenario`).
//!
//! **The simulation's World.** The engine's `Simulation` owns its `World`. Here the World
//! lives in a Python `World` object (`Simulation.world`, always the same object), so that
//! Python can inspect and change it before (and between) runs with the whole `World` API.
//! `run()` borrows that object mutably, moves the World into the engine's `Simulation` for
//! the run (with the GIL released) and moves it back afterwards, on success, error or
//! panic. While a run is in progress, touching the World (or the Simulation) from another
//! Python thread raises `RuntimeError` ("Already mutably borrowed"): it can never observe the
//! placeholder.
//!
//! The handles of the schedule (events' loads and bodies, recorded frames) stay valid
//! whatever Python adds to the World. Removing a body that the schedule still refers to
//! (the recording, a pending event or trigger, an unfired frame switch) is refused by
//! `World.remove_body` (TopologyError naming what refers to it): the Simulation keeps the
//! World's `simulation_references` up to date after it is built, after every run and when
//! its frame switches change.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyImportError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use dynbody::frame::FrameId;
use dynbody::handles::BodyId;
use dynbody::scenario::call;
use dynbody::scenario::{EventSpec, FrameSwitchSpec, RecordingSpec, TriggerSpec};
use dynbody::sim::{Event, Probe, Simulation, SwitchSense};

use crate::errors::{invalid_value, to_py, IntoPyResult};
use crate::results::{PyFrameSwitch, PyTriggerState};
use crate::spec::{dict_or_kwargs, from_py};
use crate::world::{PyWorld, SimulationReference};

mod recording;
mod schedule;

pub use recording::*;
pub use schedule::*;
