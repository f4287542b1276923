//! Running a World: its time step, and [`Simulation`]s with timed events, condition
//! triggers, distance-triggered frame switches and recording.

mod simulation;
mod step;

pub use step::StepProgress;

pub use simulation::{
    Condition, Event, EventTiming, FrameSwitchTrigger, OnInvalidEvent, Origins, Probe, Recording, Simulation,
    SwitchSense, Trigger,
};
