//! `[simulation] conventions = "default" | "jeod"`: one switch for the choices in which JEOD
//! differs from dynbody's defaults (issue 15). Each choice stays settable on its own; an
//! explicit key wins over the convention. The table of choices (and of the measured sizes
//! of the differences) is `docs/conventions.md`, "Default and JEOD conventions".

use crate::env::{EarthRotationModel, EphemerisUpdate, EquationOfEquinoxes};
use crate::integ::AttitudeIntegration;
use crate::sim::EventTiming;
use crate::time::UtcBefore1972;

/// A set of conventions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Conventions {
    /// dynbody's defaults: timed events at their exact time, planets at every stage, the
    /// Earth by IAU 2006/2000A.
    #[default]
    Default,
    /// JEOD's choices: timed events on the step grid, planets held over a step, the Earth by
    /// IAU 1976/1980 (JEOD's RNP).
    Jeod,
}

crate::error::named_choices!(Conventions, "conventions", {
    Default => "default",
    Jeod => "jeod",
});

impl Conventions {
    /// How the Runge–Kutta methods integrate the attitude (both: on the rotation group).
    pub const fn attitude_integration(self) -> AttitudeIntegration {
        AttitudeIntegration::LieGroup
    }

    /// When timed events apply.
    pub const fn event_timing(self) -> EventTiming {
        match self {
            Conventions::Default => EventTiming::Exact,
            Conventions::Jeod => EventTiming::StepGrid,
        }
    }

    /// The Earth's orientation model when a scenario names none.
    pub const fn earth_rotation_model(self) -> EarthRotationModel {
        match self {
            Conventions::Default => EarthRotationModel::Iau2006,
            Conventions::Jeod => EarthRotationModel::Iau1976,
        }
    }

    /// The IAU 1976/1980 model's equation of the equinoxes when a scenario names none.
    pub const fn equation_of_equinoxes(self) -> EquationOfEquinoxes {
        match self {
            Conventions::Default => EquationOfEquinoxes::Iau1994,
            Conventions::Jeod => EquationOfEquinoxes::Iau1982,
        }
    }

    /// How a UTC epoch before 1972 is read.
    pub const fn utc_before_1972(self) -> UtcBefore1972 {
        match self {
            Conventions::Default => UtcBefore1972::Erfa,
            Conventions::Jeod => UtcBefore1972::Jeod,
        }
    }

    /// Whether the Earth uses the EOP table's celestial-pole offsets when a scenario does
    /// not say (JEOD's RNP has no nutation corrections: its EOP input is polar motion and
    /// UT1 only).
    pub const fn pole_offsets(self) -> bool {
        matches!(self, Conventions::Default)
    }

    /// When the stages see the planets move.
    pub const fn ephemeris_update(self) -> EphemerisUpdate {
        match self {
            Conventions::Default => EphemerisUpdate::PerStage,
            Conventions::Jeod => EphemerisUpdate::PerStep,
        }
    }
}
