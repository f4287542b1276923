//! JPL SPK ephemeris files (segment types 2 and 3), read by hand.
//!
//! [`SpkFile`] loads a binary SPK file (such as the JPL planetary ephemerides `de421.bsp` or
//! `de440.bsp`) into memory once; [`SpkFile::chain_to_ssb`] finds, once, the path of segments
//! from a body to the solar-system barycentre; [`SpkFile::chain_state`] then evaluates that
//! path at any epoch without allocating. Positions are returned in metres and velocities in
//! metres per second, along ICRF axes (the J2000 frame of the DE files is ICRF-aligned), at an
//! epoch given in TDB seconds past J2000 ([`TdbSeconds`]).
//!
//! # Why not the `anise` crate
//!
//! The reader is written here instead of depending on `anise` because:
//! - `anise` brings a large dependency tree and pins its own `hifitime` version, which would
//!   couple our time handling to its release cycle;
//! - evaluation runs inside the simulation's step loop, so it must not allocate and must
//!   return this crate's typed [`Error`](crate::error::Error)s, which calls through a foreign API cannot promise;
//! - only segment types 2 and 3 are needed: they are the types of the JPL DE files
//!   (de421, de440), and they take a few hundred lines.
//!
//! # File layout
//!
//! Written from the format descriptions in NAIF's *Double Precision Array Files (DAF)
//! Required Reading* (`daf.req`) and *SPK Required Reading* (`spk.req`), both in the SPICE
//! Toolkit documentation (<https://naif.jpl.nasa.gov/pub/naif/toolkit_docs/C/req/daf.html>,
//! <https://naif.jpl.nasa.gov/pub/naif/toolkit_docs/C/req/spk.html>).
//!
//! A DAF file is a sequence of 1024-byte records, numbered from 1. Numbers are 8-byte IEEE
//! doubles ("words", addressed from 1: word `w` occupies bytes `8(w−1) .. 8w`) and 4-byte
//! integers, all in the byte order named in the file record.
//!
//! - **File record** (record 1): bytes 0–7 `LOCIDW`, the identification word (`"DAF/SPK "`,
//!   or `"NAIF/DAF"` in older files); 8–11 `ND`, the number of doubles in a summary (2 for
//!   SPK); 12–15 `NI`, the number of integers in a summary (6 for SPK); 16–75 `LOCIFN`, the
//!   internal file name; 76–79 `FWARD`, the record number of the first summary record; 80–83
//!   `BWARD`, the last summary record; 84–87 `FREE`, the first free word address; 88–95
//!   `LOCFMT`, the binary format (`"LTL-IEEE"` little-endian or `"BIG-IEEE"` big-endian; any
//!   other is refused); 699–726 `FTPSTR`, a string of line-end and 8-bit characters that
//!   reveals a file damaged by a text-mode transfer (checked when present).
//! - **Comment records** follow, up to record `FWARD − 1` (not read here).
//! - **Summary records** form a doubly linked list starting at `FWARD`. Words 1–3 are `NEXT`
//!   (the next summary record, 0 at the end), `PREV` and `NSUM` (the number of summaries in
//!   this record); then come `NSUM` summaries of `SS = ND + (NI + 1)/2` words each (5 for
//!   SPK). Each summary record is followed by a name record (not read here).
//! - **SPK summary**: 2 doubles, the segment's start and end epoch (TDB seconds past J2000),
//!   then 6 integers packed two per word: target body, center body, frame (1 = J2000), data
//!   type, and the initial and final word addresses of the segment's data.
//! - **Type 2 and type 3 segment data** (Chebyshev position only / position and velocity):
//!   `N` records of `RSIZE` words, then a 4-word directory `INIT` (start of the first
//!   record, s), `INTLEN` (length of each record's interval, s), `RSIZE`, `N`. Each record is
//!   `MID`, `RADIUS` (the interval's midpoint and half-length, s) and then the Chebyshev
//!   coefficients of x, y, z (type 2) or x, y, z, vx, vy, vz (type 3), `(RSIZE − 2)/3` or
//!   `(RSIZE − 2)/6` of them per component. Positions are in km and velocities in km/s; the
//!   record covering `t` is `floor((t − INIT)/INTLEN)` (the last record for the segment end),
//!   and the polynomials are evaluated at `τ = (t − MID)/RADIUS ∈ [−1, 1]`. A type 2 velocity
//!   is the derivative of the position polynomial divided by `RADIUS`.
//!
//! When several segments for one (target, center) pair cover an epoch, the one that comes
//! last in the file wins (the SPK precedence rule).
//!
//! Everything structural is checked at load; the rule a corrupt file breaks is named in the
//! [`Error::DataFile`](crate::error::Error::DataFile) it produces.
//!
//! # Source files
//!
//! - `daf`: the DAF container: the file record, the chain of summary records, the segment
//!   summaries and the data blocks they name, read through bounds-checked accessors;
//!   [`SpkFile::load`] and [`SpkFile::from_bytes`] assemble them into a loaded file.
//! - `segment`: SPK segment types 2 and 3: the summary ([`SegmentInfo`]), the Chebyshev
//!   directory and records, and the evaluation of a record.
//! - `chain`: [`SpkFile`] and its queries: the [`Chain`] of segments from a body up the
//!   segment tree and the states composed along it, center to center.
//! - `epoch`: [`TdbSeconds`], the epoch the queries take.
//! - `names`: the NAIF ids and names of the bodies of the JPL DE files.

mod chain;
mod daf;
mod epoch;
mod names;
mod segment;
#[cfg(test)]
mod testing;

pub use chain::{Chain, SpkFile, MAX_CHAIN_LINKS, SOLAR_SYSTEM_BARYCENTER};
pub use epoch::TdbSeconds;
pub use names::{naif_id, naif_name};
pub use segment::{SegmentInfo, J2000_FRAME, MAX_CHEBYSHEV_DEGREE};
