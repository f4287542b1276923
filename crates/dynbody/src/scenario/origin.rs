//! Where a spec came from, which decides the form of its errors: a scenario file (errors
//! are [`Error::Scenario`] naming the entry, located at its line afterwards) or a program's
//! call through the bindings (errors keep the engine's type, so a bad quaternion is still an
//! [`Error::NotUnitQuaternion`]; a broken rule of the spec itself is an
//! [`Error::InvalidValue`] naming the entry).

use crate::error::Error;

/// The origin of a spec.
#[derive(Debug, Clone, Copy)]
pub enum Origin<'a> {
    /// A scenario file, by the name used in errors.
    File(&'a str),
    /// A call from a program (Python's `World.apply_actions`, `Simulation.add_event`, …).
    Call,
}

impl Origin<'_> {
    /// An engine error `e` met while building the entry `at`.
    pub(crate) fn wrap(self, at: &str, e: Error) -> Error {
        match self {
            Origin::File(file) => Error::Scenario {
                file: file.into(),
                line: 0,
                column: 0,
                message: format!("{at}: {e}"),
            },
            Origin::Call => e,
        }
    }

    /// The entry `at` breaks `rule`.
    pub(crate) fn rule(self, at: &str, rule: &str) -> Error {
        match self {
            Origin::File(file) => Error::Scenario {
                file: file.into(),
                line: 0,
                column: 0,
                message: format!("{at}: {rule}"),
            },
            Origin::Call => Error::InvalidValue {
                what: at.to_string(),
                rule: rule.to_string(),
            },
        }
    }
}
