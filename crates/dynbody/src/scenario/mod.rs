//! TOML scenarios (version 1): parsing with located errors, and building a ready-to-run
//! [`crate::sim::Simulation`] from them.
//!
//! A scenario is parsed with serde (`deny_unknown_fields` everywhere), so a misspelt key, a
//! wrong type or a missing field is an error with its line and column. It is then built
//! into a *new* World, so a scenario that fails anywhere leaves nothing half-applied.

mod build;
mod environment;
mod initializers;
mod schema;

pub use environment::{data_path, resolve_data_file};

pub use schema::*;

use crate::error::{Error, Result};
use crate::sim::Simulation;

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
            message: e.message().trim().to_string(),
        }
    })
}

/// Parses and builds a scenario.
pub fn load(text: &str, source: &str) -> Result<Simulation> {
    build::build(&parse(text, source)?, source)
}

/// 1-based line and column of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}
