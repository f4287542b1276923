//! The World (JEOD's dynamics manager): the one owner of every frame, mass body and
//! DynBody, addressed by handles and, at the edge, by names; its time step; and runs with
//! timed events and recording.

mod environment;
mod simulation;
mod step;
mod user_states;
pub(crate) mod world;

pub use simulation::{
    Action, Condition, FrameSwitchTrigger, Origins, OwnedGeometry, Probe, Recording, Simulation, SwitchSense,
    Trigger,
};
pub use user_states::{UserStateDerivative, UserStates};
pub use world::World;
