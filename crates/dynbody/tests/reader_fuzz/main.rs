//! the data-file readers under damaged input.
//!
//! Each fuzz test mutates valid seed files (built here, or committed excerpts of the real
//! files, or the real files when their environment variables are set) with a deterministic
//! seeded mutator, at least [`MIN_CASES`] times, and requires of every case that the reader
//!
//! - returns `Ok` or `Err(Error::DataFile { path, .. })` with `path` the name it was given
//!   (so the message names the file), never another variant and never a panic (each case
//!   runs under `catch_unwind`);
//! - stays within the reader's memory bound while it parses (peak bytes allocated on the
//!   test's thread, measured by the counting allocator; a hard cap of [`HARD_CAP_BYTES`]
//!   stops a runaway before it takes the machine);
//! - returns, when it accepts the file, an object whose queries also answer with `Ok` or
//!   their documented error and never panic (nothing half-built is returned).
//!
//! A failing case is saved to `$CARGO_TARGET_TMPDIR/reader_fuzz/<reader>/` and reported
//! with its number; `DYNBODY_FUZZ_CASE=<n>` runs only that case. The inputs that crashed or
//! misbehaved before the readers were hardened are kept in `tests/data/fuzz/<reader>/` and
//! checked one by one in [`regressions`].

#[path = "../support/counting_allocator.rs"]
mod counting_allocator;
mod harness;
mod mutate;
mod regressions;
mod rng;
mod seeds;
mod spk_writer;

use std::path::Path;

use dynbody::env::{
    EarthOrientation, EarthRotationModel, EopTable, SphericalHarmonicField, SpkFile, TdbSeconds,
};
use dynbody::error::Error;
use dynbody::math::Vector3;

use harness::{fuzz, Reader};

/// Cases each reader must run, whatever the machine (the minimum).
pub const MIN_CASES: usize = 10_000;
/// A stray allocation above this (1 GiB) on a case's thread makes the allocator fail.
pub const HARD_CAP_BYTES: usize = 1 << 30;

/// Queries on an accepted SPK file: every body's chain to the barycentre and its state at
/// the ends and the middle of its coverage and just outside it, and one relative state.
fn exercise_spk(file: &SpkFile) -> Result<(), String> {
    let bodies = file.bodies();
    for &body in bodies.iter().take(8) {
        let Ok(chain) = file.chain_to_ssb(body) else {
            continue;
        };
        let (start, end) = file.chain_coverage(&chain);
        for t in [start, end, 0.5 * (start + end), start - 1.0, end + 1.0, f64::NAN] {
            match file.chain_state(&chain, TdbSeconds::new(t)) {
                Ok(_) | Err(Error::Ephemeris { .. }) => {}
                Err(other) => return Err(format!("chain_state of {body} at {t}: {other:?}")),
            }
        }
    }
    if let [a, b, ..] = bodies[..] {
        match file.state(a, b, TdbSeconds::new(0.0)) {
            Ok(_) | Err(Error::Ephemeris { .. }) => {}
            Err(other) => return Err(format!("state of {a} relative to {b}: {other:?}")),
        }
    }
    Ok(())
}

/// Queries on an accepted EOP table: both ends, the middle, outside, and the rotation
/// model's slow terms in the middle (every 16th case: the nutation series are slow).
fn exercise_eop(table: &EopTable, case: usize) -> Result<(), String> {
    let (first, last) = table.span_mjd();
    let middle = 0.5 * (first + last);
    for mjd in [first, last, middle, first - 1.0, last + 1.0] {
        match table.at_mjd_utc(mjd) {
            Ok(_) | Err(Error::Ephemeris { .. }) => {}
            Err(other) => return Err(format!("at_mjd_utc({mjd}): {other:?}")),
        }
    }
    if case % 16 == 0 {
        let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, Some(table.clone()));
        match orientation.slow_terms(2_400_000.5 + middle.floor(), 0.5) {
            Ok(_) | Err(Error::Ephemeris { .. }) => {}
            Err(other) => return Err(format!("slow_terms at MJD {middle}: {other:?}")),
        }
    }
    Ok(())
}

/// An evaluation of an accepted field at its full degree, with the gradient.
fn exercise_gravity(field: &SphericalHarmonicField) -> Result<(), String> {
    let degree = field.max_degree();
    let point = Vector3::new(7.0e6, 1.0e6, -5.0e5);
    field
        .evaluate(&point, degree, degree, true)
        .map(|_| ())
        .map_err(|error| format!("evaluate at degree {degree}: {error:?}"))
}

/// SPK: peak bytes ≤ 8 × input + 64 KiB. The reader keeps the segments' coefficients (at
/// most the file's words, 8 bytes each: 1 × the input) and per summary (40 bytes of the
/// file each, at most 25 per 1024-byte summary record) a summary, a layout, an order index
/// and at most one pair link, about 170 bytes: ≤ 25 × 170 / 1024 ≈ 4.2 × the input, plus
/// a visited flag per record; 8 × leaves room for the vectors' growth, and 64 KiB for the
/// messages and the queries' small vectors.
fn spk_bound(input: usize) -> usize {
    8 * input + (64 << 10)
}

/// IERS: peak bytes ≤ 4 × input + 64 KiB. A row (88 bytes) needs a line of at least 68
/// characters (the UT1 − UTC columns), so the rows take at most 1.3 × the input; the table
/// is cloned once for the rotation-model query (another 1.3 ×); 64 KiB for messages.
fn iers_bound(input: usize) -> usize {
    4 * input + (64 << 10)
}

/// Gravity: peak bytes ≤ 2 × input + 256 KiB. The coefficients are held in arrays of the
/// largest accepted degree (64: 2,145 coefficients, 3 arrays of 8 bytes, 51 KiB) whatever
/// the file, and the field's recursion tables for degree ≤ 66 (≈ 90 KiB); the per-line
/// field list is at most the line's length in pointers (2 × the input).
fn gravity_bound(input: usize) -> usize {
    2 * input + (256 << 10)
}

#[test]
fn item7_fuzz_spk_reader() {
    let seeds = seeds::spk_seeds();
    fuzz(Reader {
        name: "spk",
        file_name: "fuzz/damaged.bsp",
        seeds: &seeds,
        bound: spk_bound,
        // About 0.3 ms each (the DE421 excerpts are the largest seeds).
        cases: 40_000,
        mutate: &|rng, seed| mutate::mutate_daf(rng, seed),
        parse: &|bytes, name, _case| match SpkFile::from_bytes(bytes, name) {
            Ok(file) => exercise_spk(&file).map(|()| Ok(())),
            Err(error) => Ok(Err(error)),
        },
    });
}

#[test]
fn item7_fuzz_iers_reader() {
    let seeds = seeds::iers_seeds();
    let donors: Vec<&[u8]> = seeds.iter().map(|s| s.as_slice()).collect();
    fuzz(Reader {
        name: "iers",
        file_name: "fuzz/damaged_finals2000A.all",
        seeds: &seeds,
        bound: iers_bound,
        cases: 60_000,
        mutate: &|rng, seed| mutate::mutate_text(rng, seed, &donors),
        parse: &|bytes, name, case| match EopTable::from_bytes(bytes, name) {
            Ok(table) => exercise_eop(&table, case).map(|()| Ok(())),
            Err(error) => Ok(Err(error)),
        },
    });
}

#[test]
fn item7_fuzz_gravity_reader() {
    let seeds = seeds::gravity_seeds();
    let donors: Vec<&[u8]> = seeds.iter().map(|s| s.as_slice()).collect();
    fuzz(Reader {
        name: "gravity",
        file_name: "fuzz/damaged_field.gfc",
        seeds: &seeds,
        bound: gravity_bound,
        cases: 100_000,
        mutate: &|rng, seed| mutate::mutate_text(rng, seed, &donors),
        parse: &|bytes, name, _case| match SphericalHarmonicField::from_file_bytes(bytes, Path::new(name)) {
            Ok(field) => exercise_gravity(&field).map(|()| Ok(())),
            Err(error) => Ok(Err(error)),
        },
    });
}
