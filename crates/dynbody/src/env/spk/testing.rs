//! A little DAF/SPK writer for synthetic files and synthetic trajectories with exactly known
//! values, shared by the unit tests of the SPK reader.

use super::daf::{
    ByteOrder, FTP_VALIDATION, FTP_VALIDATION_OFFSET, MAX_SUMMARIES_PER_RECORD, RECORD_BYTES,
    SUMMARY_RECORD_CONTROL_WORDS, SUMMARY_WORDS, WORDS_PER_RECORD, WORD_BYTES,
};
use super::segment::J2000_FRAME;
use super::{SpkFile, TdbSeconds};
use crate::error::{Error, Result};
use crate::math::Vector3;

// -----------------------------------------------------------------------------------------
// A little DAF/SPK writer for synthetic files
// -----------------------------------------------------------------------------------------

pub(super) const ORDERS: [ByteOrder; 2] = [ByteOrder::Little, ByteOrder::Big];
pub(super) const DAY: f64 = 86_400.0;
/// Half of a one-day record.
pub(super) const RADIUS: f64 = DAY / 2.0;
/// Start of the synthetic data: 1e8 s TDB past J2000 (2003-03-03).
pub(super) const INIT: f64 = 1.0e8;
/// Word address of the first data word when there is one summary record (records 1 to 3
/// are the file, summary and name records).
pub(super) const FIRST_DATA_ADDRESS: usize = 3 * WORDS_PER_RECORD + 1;

fn put_f64(out: &mut Vec<u8>, order: ByteOrder, value: f64) {
    out.extend_from_slice(&match order {
        ByteOrder::Little => value.to_le_bytes(),
        ByteOrder::Big => value.to_be_bytes(),
    });
}

fn put_i32(out: &mut Vec<u8>, order: ByteOrder, value: i32) {
    out.extend_from_slice(&match order {
        ByteOrder::Little => value.to_le_bytes(),
        ByteOrder::Big => value.to_be_bytes(),
    });
}

fn format_word(order: ByteOrder) -> &'static [u8; 8] {
    match order {
        ByteOrder::Little => b"LTL-IEEE",
        ByteOrder::Big => b"BIG-IEEE",
    }
}

/// A segment to write: its summary and its data words (records, then the directory).
#[derive(Clone)]
pub(super) struct Written {
    pub(super) target: i32,
    pub(super) center: i32,
    pub(super) frame: i32,
    pub(super) data_type: i32,
    pub(super) start: f64,
    pub(super) end: f64,
    pub(super) words: Vec<f64>,
}

pub(super) fn build(order: ByteOrder, segments: &[Written]) -> Vec<u8> {
    build_with(order, b"DAF/SPK ", format_word(order), segments)
}

/// File record, then for each group of 25 summaries a summary record and a name record,
/// then the segments' words, padded to whole records.
pub(super) fn build_with(
    order: ByteOrder,
    id_word: &[u8; 8],
    format: &[u8; 8],
    segments: &[Written],
) -> Vec<u8> {
    let groups: Vec<&[Written]> = if segments.is_empty() {
        vec![&[]]
    } else {
        segments.chunks(MAX_SUMMARIES_PER_RECORD).collect()
    };
    let mut address = (1 + 2 * groups.len()) * WORDS_PER_RECORD + 1;
    let mut addresses = Vec::new();
    for segment in segments {
        addresses.push((address, address + segment.words.len() - 1));
        address += segment.words.len();
    }
    let mut out = Vec::new();
    out.extend_from_slice(id_word);
    put_i32(&mut out, order, 2);
    put_i32(&mut out, order, 6);
    let mut internal_name = b"dynbody synthetic test file".to_vec();
    internal_name.resize(60, b' ');
    out.extend_from_slice(&internal_name);
    put_i32(&mut out, order, 2); // FWARD
    put_i32(&mut out, order, 2 * groups.len() as i32); // BWARD
    put_i32(&mut out, order, address as i32); // FREE
    out.extend_from_slice(format);
    out.resize(FTP_VALIDATION_OFFSET, 0);
    out.extend_from_slice(FTP_VALIDATION);
    out.resize(RECORD_BYTES, 0);
    let mut index = 0;
    for (group_number, group) in groups.iter().enumerate() {
        let record = 2 + 2 * group_number;
        let next = if group_number + 1 < groups.len() {
            record + 2
        } else {
            0
        };
        let previous = if group_number == 0 { 0 } else { record - 2 };
        put_f64(&mut out, order, next as f64);
        put_f64(&mut out, order, previous as f64);
        put_f64(&mut out, order, group.len() as f64);
        for segment in group.iter() {
            let (begin, end) = addresses[index];
            index += 1;
            put_f64(&mut out, order, segment.start);
            put_f64(&mut out, order, segment.end);
            for value in [
                segment.target,
                segment.center,
                segment.frame,
                segment.data_type,
                begin as i32,
                end as i32,
            ] {
                put_i32(&mut out, order, value);
            }
        }
        out.resize(record * RECORD_BYTES, 0);
        for segment in group.iter() {
            let mut name = format!("{} wrt {}", segment.target, segment.center).into_bytes();
            name.resize(SUMMARY_WORDS * WORD_BYTES, b' ');
            out.extend_from_slice(&name);
        }
        out.resize((record + 1) * RECORD_BYTES, 0);
    }
    for segment in segments {
        for &word in &segment.words {
            put_f64(&mut out, order, word);
        }
    }
    out.resize(out.len().div_ceil(RECORD_BYTES) * RECORD_BYTES, 0);
    out
}

pub(super) fn patch_i32(bytes: &mut [u8], order: ByteOrder, byte_offset: usize, value: i32) {
    let raw = match order {
        ByteOrder::Little => value.to_le_bytes(),
        ByteOrder::Big => value.to_be_bytes(),
    };
    bytes[byte_offset..byte_offset + 4].copy_from_slice(&raw);
}

pub(super) fn patch_word(bytes: &mut [u8], order: ByteOrder, address: usize, value: f64) {
    let raw = match order {
        ByteOrder::Little => value.to_le_bytes(),
        ByteOrder::Big => value.to_be_bytes(),
    };
    let offset = (address - 1) * WORD_BYTES;
    bytes[offset..offset + 8].copy_from_slice(&raw);
}

/// Byte offset of integer `integer` (0-based) of the first summary of a one-summary-record
/// file.
pub(super) fn first_summary_integer(integer: usize) -> usize {
    RECORD_BYTES + SUMMARY_RECORD_CONTROL_WORDS * WORD_BYTES + 2 * WORD_BYTES + 4 * integer
}

// -----------------------------------------------------------------------------------------
// Synthetic trajectories with exactly known values
// -----------------------------------------------------------------------------------------

/// `p(u) = a + b u + c u² + d u³` (km) with `u = t − MID` (s).
#[derive(Clone, Copy)]
struct Cubic {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

impl Cubic {
    fn value(&self, u: f64) -> f64 {
        self.a + u * (self.b + u * (self.c + u * self.d))
    }

    fn rate(&self, u: f64) -> f64 {
        self.b + u * (2.0 * self.c + 3.0 * self.d * u)
    }

    /// Chebyshev coefficients of `p(r τ)`, from the power form in τ with
    /// `τ² = (T₀ + T₂)/2` and `τ³ = (3T₁ + T₃)/4`.
    fn chebyshev(&self, r: f64) -> [f64; 4] {
        let (e0, e1, e2, e3) = (self.a, self.b * r, self.c * r * r, self.d * r * r * r);
        [e0 + e2 / 2.0, e1 + 0.75 * e3, e2 / 2.0, e3 / 4.0]
    }

    /// Chebyshev coefficients of `p'(r τ)` (km/s).
    fn rate_chebyshev(&self, r: f64) -> [f64; 4] {
        let (e0, e1, e2) = (self.b, 2.0 * self.c * r, 3.0 * self.d * r * r);
        [e0 + e2 / 2.0, e1, e2 / 2.0, 0.0]
    }
}

/// The cubic of `axis` in record `record` of the trajectory `seed`: each record and axis
/// differs, so that choosing the wrong record or segment is seen. Values stay below
/// 200 km + seed over a record.
fn cubic(seed: f64, axis: usize, record: usize) -> Cubic {
    let (i, k) = (axis as f64, record as f64);
    Cubic {
        a: seed + 10.0 * (i + 1.0) + 7.0 * k,
        b: 1e-3 * (1.0 + i) - 2e-4 * k,
        c: 1e-8 * (1.0 + 0.5 * i + 0.1 * k),
        d: -1e-13 * (1.0 + i + k),
    }
}

/// A type 2 or 3 segment of `records` one-day records from `init` following `seed`.
pub(super) fn segment(
    target: i32,
    center: i32,
    data_type: i32,
    seed: f64,
    init: f64,
    records: usize,
) -> Written {
    let mut words = Vec::new();
    for k in 0..records {
        words.push(init + (k as f64 + 0.5) * DAY);
        words.push(RADIUS);
        for axis in 0..3 {
            words.extend(cubic(seed, axis, k).chebyshev(RADIUS));
        }
        if data_type == 3 {
            for axis in 0..3 {
                words.extend(cubic(seed, axis, k).rate_chebyshev(RADIUS));
            }
        }
    }
    let record_size = if data_type == 3 { 26.0 } else { 14.0 };
    words.extend([init, DAY, record_size, records as f64]);
    Written {
        target,
        center,
        frame: J2000_FRAME,
        data_type,
        start: init,
        end: init + records as f64 * DAY,
        words,
    }
}

/// The exact state (m, m/s) of trajectory `seed` at `u` s after the middle of record `k`.
pub(super) fn expected(seed: f64, k: usize, u: f64) -> (Vector3, Vector3) {
    (
        Vector3::from_fn(|i, _| cubic(seed, i, k).value(u) * 1000.0),
        Vector3::from_fn(|i, _| cubic(seed, i, k).rate(u) * 1000.0),
    )
}

/// The epoch `u` s after the middle of record `k` of a segment starting at `init`.
pub(super) fn epoch(init: f64, k: usize, u: f64) -> TdbSeconds {
    TdbSeconds::from_parts(init + (k as f64 + 0.5) * DAY + u.trunc(), u.fract())
}

// Positions are below ~300 km = 3e5 m, whose double spacing is 5.8e-11 m; the Clenshaw sum,
// the test's coefficient conversion and its power-form evaluation each add a few such
// roundings, so 1e-9 m (~17 spacings) bounds them. Velocities are below ~5 m/s (spacing
// 8.9e-16 m/s); 1e-12 m/s bounds the same few roundings with margin for the 1/RADIUS scale.
const POSITION_TOLERANCE: f64 = 1e-9;
const VELOCITY_TOLERANCE: f64 = 1e-12;

pub(super) fn assert_state(
    actual: (Vector3, Vector3),
    wanted: (Vector3, Vector3),
    scale: f64,
    context: &str,
) {
    let position_error = (actual.0 - wanted.0).abs().max();
    let velocity_error = (actual.1 - wanted.1).abs().max();
    assert!(
        position_error <= scale * POSITION_TOLERANCE,
        "{context}: position off by {position_error:e} m ({:?} vs {:?})",
        actual.0,
        wanted.0
    );
    assert!(
        velocity_error <= scale * VELOCITY_TOLERANCE,
        "{context}: velocity off by {velocity_error:e} m/s"
    );
}

pub(super) fn data_file_error(result: Result<SpkFile>) -> (String, String) {
    match result {
        Err(Error::DataFile { path, reason }) => (path, reason),
        other => panic!("expected Error::DataFile, got {other:?}"),
    }
}

pub(super) fn ephemeris_error<T: std::fmt::Debug>(result: Result<T>) -> String {
    match result {
        Err(error @ Error::Ephemeris { .. }) => error.to_string(),
        other => panic!("expected Error::Ephemeris, got {other:?}"),
    }
}

pub(super) fn good_file(order: ByteOrder) -> Vec<u8> {
    build(
        order,
        &[segment(3, 0, 2, 0.0, INIT, 3), segment(301, 3, 2, 40.0, INIT, 3)],
    )
}
