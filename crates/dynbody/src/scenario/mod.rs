//! TOML scenarios (version 1): parsing with located errors, and building a ready-to-run
//! [`crate::sim::Simulation`] from them.
//!
//! A scenario is parsed with serde (`deny_unknown_fields` everywhere), so a misspelt key, a
//! wrong type or a missing field is an error with its line and column. It is then built
//! into a *new* World, so a scenario that fails anywhere leaves nothing half-applied.

mod build;
pub mod call;
mod conventions;
mod convert;
mod environment;
mod locate;
mod origin;
mod schema;

pub use conventions::Conventions;
pub use environment::{data_path, resolve_data_file};
pub use locate::{decode, read_file};

pub use schema::*;

use crate::error::{Error, Result};
use crate::sim::Simulation;
use locate::{line_column, Locator};

/// Parses scenario text; `source` names it in errors (a file name).
pub fn parse(text: &str, source: &str) -> Result<ScenarioFile> {
    toml::from_str::<ScenarioFile>(text).map_err(|e| {
        let (line, column) = match e.span() {
            Some(span) => line_column(text, span.start),
            None => (0, 0),
        };
        Error::Scenario {
            file: source.into(),
            line,
            column,
            message: serde_message(e.message()),
        }
    })
}

/// A message of serde's in the words of the scenario: Rust's integer types are named by
/// the numbers they take (`expected usize` → `expected an integer ≥ 0`).
pub fn serde_message(message: &str) -> String {
    message
        .trim()
        .replace("expected usize", "expected an integer ≥ 0")
        .replace("expected u8", "expected an integer from 0 to 255")
}

/// Parses and builds a scenario. Errors found while building are located at the line of
/// the entry they concern (e.g. the `[[events]]` header of `events[3]`), and the
/// simulation's events and triggers remember their entry and line for the errors they may
/// raise when they fire ([`Error::InEvent`]).
pub fn load(text: &str, source: &str) -> Result<Simulation> {
    let file = parse(text, source)?;
    build::build(&file, source, &Locator::new(text))
}
