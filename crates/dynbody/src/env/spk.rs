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
//!   return this crate's typed [`Error`]s, which calls through a foreign API cannot promise;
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
//! [`Error::DataFile`] it produces.

use std::fmt;
use std::path::Path;

use super::data_file::number as shown;
use crate::error::{Error, Result};
use crate::math::Vector3;

/// Bytes in one DAF record.
const RECORD_BYTES: usize = 1024;
/// Bytes in one DAF word (an IEEE double).
const WORD_BYTES: usize = 8;
/// Words in one DAF record.
const WORDS_PER_RECORD: usize = RECORD_BYTES / WORD_BYTES;
/// `ND` of an SPK file: the doubles of a summary (start and end epoch).
const SPK_SUMMARY_DOUBLES: i32 = 2;
/// `NI` of an SPK file: the integers of a summary (target, center, frame, type, begin, end).
const SPK_SUMMARY_INTEGERS: i32 = 6;
/// `SS = ND + (NI + 1)/2`: words in one SPK summary.
const SUMMARY_WORDS: usize = 5;
/// Words at the start of a summary record before the summaries (`NEXT`, `PREV`, `NSUM`).
const SUMMARY_RECORD_CONTROL_WORDS: usize = 3;
/// The most summaries one summary record can hold.
const MAX_SUMMARIES_PER_RECORD: usize = (WORDS_PER_RECORD - SUMMARY_RECORD_CONTROL_WORDS) / SUMMARY_WORDS;
/// Byte offset of the FTP validation string in the file record.
const FTP_VALIDATION_OFFSET: usize = 699;
/// The FTP validation string: carriage returns, line feeds, a NUL and 8-bit characters that a
/// text-mode transfer would alter.
const FTP_VALIDATION: &[u8] = b"FTPSTR:\r:\n:\r\n:\r\x00:\x81:\x10\xce:ENDFTP";
/// Words in the directory at the end of a type 2 or 3 segment (`INIT`, `INTLEN`, `RSIZE`, `N`).
const CHEBYSHEV_DIRECTORY_WORDS: usize = 4;
/// Metres per kilometre: SPK files are in km and km/s.
const METRES_PER_KILOMETRE: f64 = 1000.0;
/// How far (s) a segment's summary span may reach past its records' span `[INIT, INIT +
/// N·INTLEN]` before the file is rejected: 1 ms, far above the rounding of epochs of a few
/// 1e9 s (ulp ≈ 5e-7 s) and far below any real record length.
const COVERAGE_SLACK_SECONDS: f64 = 1e-3;
/// The highest Chebyshev degree accepted in a type 2 or 3 segment. The JPL DE files use at
/// most degree 13 (14 coefficients per component, de421 and de440); 50 leaves room for any
/// other producer while keeping one evaluation's cost small.
pub const MAX_CHEBYSHEV_DEGREE: usize = 50;

/// NAIF id of the J2000 frame (ICRF-aligned in the JPL DE files): the only frame evaluated.
pub const J2000_FRAME: i32 = 1;
/// NAIF id of the solar-system barycentre, where the chains of [`SpkFile::chain_to_ssb`] end.
pub const SOLAR_SYSTEM_BARYCENTER: i32 = 0;
/// The most links a [`Chain`] holds.
pub const MAX_CHAIN_LINKS: usize = 8;

// ---------------------------------------------------------------------------------------------
// Time
// ---------------------------------------------------------------------------------------------

/// An epoch in TDB seconds past J2000 (2000-01-01T12:00:00 TDB), split into an integer-valued
/// `whole` and a `fraction` so that evaluation keeps sub-nanosecond precision for centuries.
///
/// The epoch is `whole + fraction` seconds. The constructors normalize it so that `whole` is
/// integer-valued and `|fraction| < 1` (the two may have opposite signs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TdbSeconds {
    /// Integer-valued TDB seconds past J2000.
    pub whole: f64,
    /// The rest, in seconds, with `|fraction| < 1`.
    pub fraction: f64,
}

impl TdbSeconds {
    /// The epoch `seconds` TDB seconds past J2000 (split into whole and fraction exactly).
    pub fn new(seconds: f64) -> Self {
        Self::from_parts(seconds, 0.0)
    }

    /// The epoch `whole + fraction` TDB seconds past J2000, normalized so that `whole` is
    /// integer-valued and `|fraction| < 1`. The integer parts move without rounding; only
    /// the two fractional parts are added (error below 1.2e-16 s when both are below 1 s).
    pub fn from_parts(whole: f64, fraction: f64) -> Self {
        let whole_integer = whole.trunc();
        // `x − trunc(x)` is exact in binary floating point.
        let fraction = fraction + (whole - whole_integer);
        let carry = fraction.trunc();
        Self {
            whole: whole_integer + carry,
            fraction: fraction - carry,
        }
    }

    /// The epoch of a hifitime [`hifitime::Epoch`], exactly: its TDB duration since J2000 in
    /// integer nanoseconds, split into whole seconds and a fraction.
    pub fn from_epoch(epoch: &hifitime::Epoch) -> Self {
        const NANOSECONDS_PER_SECOND: i128 = 1_000_000_000;
        let nanoseconds = epoch.to_tdb_duration().total_nanoseconds();
        let seconds = nanoseconds / NANOSECONDS_PER_SECOND;
        let remainder = nanoseconds % NANOSECONDS_PER_SECOND;
        // `seconds` is below 2^53 for any epoch hifitime represents (±32768 centuries is
        // ~1e14 s), so the conversion is exact; `remainder` has |remainder| < 1e9.
        Self::from_parts(seconds as f64, remainder as f64 / 1e9)
    }

    /// This epoch plus `dt` seconds; the integer part of `dt` is added to `whole` exactly.
    pub fn plus_seconds(self, dt: f64) -> Self {
        let dt_whole = dt.trunc();
        Self::from_parts(self.whole + dt_whole, self.fraction + (dt - dt_whole))
    }

    /// TDB seconds past J2000 as one `f64` (rounded to the double nearest `whole + fraction`).
    pub fn to_seconds(self) -> f64 {
        self.whole + self.fraction
    }

    /// `self − reference` in seconds, subtracting the integer parts first so that no
    /// precision is lost when `reference` is close to `self`.
    fn seconds_after(self, reference: f64) -> f64 {
        (self.whole - reference) + self.fraction
    }

    fn is_finite(self) -> bool {
        self.whole.is_finite() && self.fraction.is_finite()
    }
}

/// `seconds` (TDB past J2000) as a calendar date, for messages.
fn calendar_date(seconds: f64) -> String {
    // Limited to ±3000 years so that the conversion cannot saturate.
    if seconds.is_finite() && seconds.abs() < 1e11 {
        format!("{}", hifitime::Epoch::from_tdb_seconds(seconds))
    } else {
        "no calendar date".to_string()
    }
}

// ---------------------------------------------------------------------------------------------
// Public types
// ---------------------------------------------------------------------------------------------

/// One segment's summary, as listed in the file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentInfo {
    /// NAIF id of the body whose state the segment gives.
    pub target: i32,
    /// NAIF id of the body the state is relative to.
    pub center: i32,
    /// NAIF id of the frame of the state's axes (1 = J2000, ICRF-aligned in the DE files;
    /// only this frame is evaluated).
    pub frame: i32,
    /// SPK segment type (2 and 3 are evaluated; others are listed but not evaluated).
    pub data_type: i32,
    /// Start of the covered span, TDB seconds past J2000.
    pub start: f64,
    /// End of the covered span, TDB seconds past J2000.
    pub end: f64,
}

/// One link of a [`Chain`]: the segments of one (target, center) pair.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Link {
    target: i32,
    center: i32,
    /// Index into `SpkFile::order` of the pair's first segment (sorted by start).
    first: usize,
    /// Number of segments of the pair.
    count: usize,
    /// Earliest start of the pair's segments, TDB s past J2000.
    start: f64,
    /// Latest end of the pair's segments, TDB s past J2000.
    end: f64,
}

/// A path from a body up the segment tree (to the solar-system barycentre, NAIF 0, for
/// chains from [`SpkFile::chain_to_ssb`]), found once and evaluated many times without
/// allocating.
///
/// It is a fixed-capacity array of at most [`MAX_CHAIN_LINKS`] links; each link keeps the
/// range of segments of its (target, center) pair sorted by start time, so files with several
/// segments per body (like de440) work. A chain belongs to the [`SpkFile`] that built it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chain {
    body: i32,
    root: i32,
    length: usize,
    links: [Link; MAX_CHAIN_LINKS],
}

impl Chain {
    fn empty(body: i32) -> Self {
        Self {
            body,
            root: body,
            length: 0,
            links: [Link::default(); MAX_CHAIN_LINKS],
        }
    }

    fn links(&self) -> &[Link] {
        self.links.get(..self.length).unwrap_or(&[])
    }

    /// The NAIF id of the body whose state the chain gives.
    pub fn body(&self) -> i32 {
        self.body
    }

    /// The NAIF id of the body the chain ends at (0 for chains to the barycentre).
    pub fn root(&self) -> i32 {
        self.root
    }

    /// The number of links (segment pairs) in the chain.
    pub fn len(&self) -> usize {
        self.length
    }

    /// Whether the chain has no links (the body is its own root, e.g. the barycentre).
    pub fn is_empty(&self) -> bool {
        self.length == 0
    }

    /// The (target, center) NAIF ids of each link, from the body upward.
    pub fn pairs(&self) -> impl Iterator<Item = (i32, i32)> + '_ {
        self.links().iter().map(|link| (link.target, link.center))
    }

    /// The body at position `index` of the path: the chain's body at 0, then each link's
    /// center.
    fn node(&self, index: usize) -> Option<i32> {
        if index == 0 {
            Some(self.body)
        } else {
            self.links().get(index - 1).map(|link| link.center)
        }
    }
}

/// Where a type 2 or 3 segment's records are in [`SpkFile`]'s coefficient array.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ChebyshevLayout {
    /// Index of the first record's `MID` in `SpkFile::words`.
    offset: usize,
    /// `N`: number of records.
    records: usize,
    /// `RSIZE`: words per record.
    record_size: usize,
    /// Coefficients per component.
    coefficients: usize,
    /// `INIT`: start of the first record, TDB s past J2000.
    init: f64,
    /// `INTLEN`: length of each record's interval, s.
    interval: f64,
    /// Whether the segment is type 3 (velocity coefficients follow the position ones).
    with_velocity: bool,
}

/// An SPK file loaded into memory: its name, its segment summaries, and the coefficients of
/// all its type 2 and 3 segments, converted to native `f64` at load.
#[derive(Clone)]
pub struct SpkFile {
    name: String,
    segments: Vec<SegmentInfo>,
    /// Per segment (same index as `segments`): the layout of a type 2/3 segment, or `None`
    /// for types this reader does not evaluate.
    layouts: Vec<Option<ChebyshevLayout>>,
    /// Segment indices sorted by (target, center, start, file position).
    order: Vec<usize>,
    /// The distinct (target, center) pairs as links, sorted by (target, center).
    pairs: Vec<Link>,
    /// The records (`MID`, `RADIUS`, coefficients) of every type 2/3 segment, km and s.
    words: Vec<f64>,
}

impl fmt::Debug for SpkFile {
    // Summarizes instead of printing millions of coefficients.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SpkFile")
            .field("name", &self.name)
            .field("segments", &self.segments)
            .field("coefficient_words", &self.words.len())
            .finish()
    }
}

// ---------------------------------------------------------------------------------------------
// Reading bytes
// ---------------------------------------------------------------------------------------------

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ByteOrder {
    Little,
    Big,
}

/// Bounds-checked reads of a DAF file's bytes in its byte order.
struct DafBytes<'a> {
    bytes: &'a [u8],
    order: ByteOrder,
    name: &'a str,
}

impl DafBytes<'_> {
    fn corrupt(&self, reason: String) -> Error {
        Error::DataFile {
            path: self.name.to_string(),
            reason,
        }
    }

    fn array<const N: usize>(&self, byte_offset: usize, what: &str) -> Result<[u8; N]> {
        byte_offset
            .checked_add(N)
            .and_then(|end| self.bytes.get(byte_offset..end))
            .and_then(|slice| <[u8; N]>::try_from(slice).ok())
            .ok_or_else(|| {
                self.corrupt(format!(
                    "truncated: {what} at byte {byte_offset} lies beyond the end of the file ({} bytes)",
                    self.bytes.len()
                ))
            })
    }

    fn i32_at(&self, byte_offset: usize, what: &str) -> Result<i32> {
        let raw = self.array::<4>(byte_offset, what)?;
        Ok(match self.order {
            ByteOrder::Little => i32::from_le_bytes(raw),
            ByteOrder::Big => i32::from_be_bytes(raw),
        })
    }

    fn f64_at(&self, byte_offset: usize, what: &str) -> Result<f64> {
        let raw = self.array::<8>(byte_offset, what)?;
        Ok(decode_f64(raw, self.order))
    }

    /// The double at 1-based word address `address`.
    fn word(&self, address: usize, what: &str) -> Result<f64> {
        let byte_offset = address
            .checked_sub(1)
            .and_then(|index| index.checked_mul(WORD_BYTES))
            .ok_or_else(|| self.corrupt(format!("{what} has the invalid word address {address}")))?;
        self.f64_at(byte_offset, what)
    }

    /// A double that must be a finite integer in `minimum..=maximum`.
    fn integral(&self, value: f64, minimum: f64, maximum: f64, what: &str) -> Result<usize> {
        if value.is_finite() && value.fract() == 0.0 && value >= minimum && value <= maximum {
            // Non-negative integer no larger than `maximum` (a file size): exact conversion.
            Ok(value as usize)
        } else {
            Err(self.corrupt(format!(
                "{what} is {}, which is not an integer in {minimum}..={maximum}",
                shown(value)
            )))
        }
    }
}

fn decode_f64(raw: [u8; 8], order: ByteOrder) -> f64 {
    match order {
        ByteOrder::Little => f64::from_le_bytes(raw),
        ByteOrder::Big => f64::from_be_bytes(raw),
    }
}

/// Bytes shown in a message: printable ASCII as is, others as `\xNN`.
fn printable(bytes: &[u8]) -> String {
    bytes
        .iter()
        .map(|&b| {
            if b.is_ascii_graphic() || b == b' ' {
                char::from(b).to_string()
            } else {
                format!("\\x{b:02x}")
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Loading
// ---------------------------------------------------------------------------------------------

/// Where a summary is in the file, for messages and for reading it.
#[derive(Debug, Clone, Copy)]
struct SummaryPlace {
    /// 1-based number of the segment in file order.
    number: usize,
    /// The summary record holding it.
    record: usize,
    /// 1-based position of the summary in its record.
    position: usize,
    /// Byte offset of the summary.
    offset: usize,
}

/// The directory of a type 2 or 3 segment, checked against the segment's length.
#[derive(Debug, Clone, Copy)]
struct Directory {
    records: usize,
    record_size: usize,
    coefficients: usize,
    init: f64,
    interval: f64,
    with_velocity: bool,
}

/// A segment's summary, read and checked before any data is copied.
#[derive(Debug, Clone, Copy)]
struct Descriptor {
    place: SummaryPlace,
    info: SegmentInfo,
    /// Word addresses of the segment's data, `1 ≤ begin ≤ finish ≤` the file's words.
    begin: usize,
    finish: usize,
    /// `Some` for types 2 and 3.
    directory: Option<Directory>,
}

/// `"segment 3 (summary 3 of summary record 2: 301 relative to 3, type 2)"`, for messages.
fn segment_label(place: &SummaryPlace, info: &SegmentInfo) -> String {
    format!(
        "segment {} (summary {} of summary record {}: {} relative to {}, type {})",
        place.number, place.position, place.record, info.target, info.center, info.data_type
    )
}

impl Descriptor {
    fn label(&self) -> String {
        segment_label(&self.place, &self.info)
    }
}

/// A block of data words named by one or more summaries (summaries naming the same words
/// share one copy).
#[derive(Debug, Clone, Copy)]
struct DataBlock {
    begin: usize,
    finish: usize,
    /// The segment (index into the descriptors) whose directory the block is copied with:
    /// the first of type 2 or 3 naming it, else the first naming it.
    segment: usize,
    /// Index of the block's first record in `SpkFile::words` (blocks that are copied).
    offset: usize,
}

/// One summary record of the chain: its number and how many summaries it holds.
#[derive(Debug, Clone, Copy)]
struct SummaryRecord {
    record: usize,
    summaries: usize,
}

impl DafBytes<'_> {
    /// The summary records, following the `NEXT` links from `first` (FWARD), and which
    /// records are structure (the file record, the summary records and their name records).
    ///
    /// Each record is read at most once (a link back to a record already read is a loop),
    /// so there are at most as many summary records as records in the file and at most 25
    /// summaries in each: the number of segments is bounded by the file's size (25 per
    /// 1024 bytes).
    fn summary_records(&self, first: i32, record_count: usize) -> Result<(Vec<SummaryRecord>, Vec<bool>)> {
        // structure[r]: record r (1-based; index 0 unused) is the file record, a summary
        // record or a name record; for summary records it is also the "already read" mark.
        let mut structure = vec![false; record_count + 2];
        let mut summary = vec![false; record_count + 1];
        structure[1] = true;
        let mut chain = Vec::new();
        let mut record = usize::try_from(first).unwrap_or(0);
        let mut link = format!("file record: FWARD = {first}");
        if record < 2 {
            return Err(self.corrupt(format!(
                "{link}: the first summary record must come after the file record (record 1)"
            )));
        }
        while record != 0 {
            if record < 2 || record > record_count {
                return Err(self.corrupt(format!(
                    "truncated or bad link: {link} names summary record {record}, but the file has \
                     records 1 to {record_count} (1024 bytes each) and record 1 is the file record"
                )));
            }
            if summary[record] {
                return Err(self.corrupt(format!(
                    "{link} points back to summary record {record}, which was already read: the \
                     summary records' NEXT links form a loop"
                )));
            }
            summary[record] = true;
            structure[record] = true;
            structure[record + 1] = true; // its name record
            let base = (record - 1) * RECORD_BYTES;
            let what = format!("summary record {record}");
            let next = self.f64_at(base, &what)?;
            let count = self.f64_at(base + 2 * WORD_BYTES, &what)?;
            let next = self.integral(next, 0.0, record_count as f64, &format!("{what} NEXT"))?;
            let summaries = self.integral(
                count,
                0.0,
                MAX_SUMMARIES_PER_RECORD as f64,
                &format!("{what} NSUM"),
            )?;
            chain.push(SummaryRecord { record, summaries });
            link = format!("summary record {record}: NEXT = {next}");
            record = next;
        }
        Ok((chain, structure))
    }

    /// Reads and checks the summary at `place` (and, for types 2 and 3, the directory of its
    /// data) without copying the data.
    fn descriptor(&self, place: SummaryPlace) -> Result<Descriptor> {
        let at = |index: usize| place.offset + index;
        let what = format!(
            "segment {} summary (summary record {})",
            place.number, place.record
        );
        let start = self.f64_at(at(0), &what)?;
        let end = self.f64_at(at(WORD_BYTES), &what)?;
        let mut integers = [0_i32; 6];
        for (index, value) in integers.iter_mut().enumerate() {
            *value = self.i32_at(at(2 * WORD_BYTES + 4 * index), &what)?;
        }
        let [target, center, frame, data_type, begin, finish] = integers;
        let info = SegmentInfo {
            target,
            center,
            frame,
            data_type,
            start,
            end,
        };
        let label = || segment_label(&place, &info);
        if !start.is_finite() || !end.is_finite() || start > end {
            return Err(self.corrupt(format!(
                "{}: the span [{}, {}] is not a finite interval (start <= end)",
                label(),
                shown(start),
                shown(end)
            )));
        }
        let total_words = self.bytes.len() / WORD_BYTES;
        let (begin, finish) = match (usize::try_from(begin), usize::try_from(finish)) {
            (Ok(b), Ok(f)) if b >= 1 && f >= b => (b, f),
            _ => {
                return Err(self.corrupt(format!(
                    "{}: the addresses {begin}..{finish} are not a valid word range (1 <= \
                     initial <= final)",
                    label()
                )))
            }
        };
        if finish > total_words {
            return Err(self.corrupt(format!(
                "truncated or bad address: {} ends at word {finish}, beyond the end of the \
                 file ({total_words} words)",
                label()
            )));
        }
        let directory = match data_type {
            2 | 3 => Some(self.directory(&label(), begin, finish, start, end, data_type == 3)?),
            _ => None,
        };
        Ok(Descriptor {
            place,
            info,
            begin,
            finish,
            directory,
        })
    }

    /// Checks the directory of a type 2/3 segment at words `begin..=finish`: `INIT`
    /// finite, `INTLEN` finite and positive, `RSIZE` and `N` integers with `RSIZE × N + 4`
    /// the segment's length, a Chebyshev degree of at most [`MAX_CHEBYSHEV_DEGREE`], and
    /// the summary's span inside the records' span.
    fn directory(
        &self,
        label: &str,
        begin: usize,
        finish: usize,
        start: f64,
        end: f64,
        with_velocity: bool,
    ) -> Result<Directory> {
        // begin <= finish, both within the file (a file size fits usize with room).
        let length = finish - begin + 1;
        if length < CHEBYSHEV_DIRECTORY_WORDS + 1 {
            return Err(self.corrupt(format!(
                "{label}: {length} words cannot hold a record and the 4-word directory"
            )));
        }
        let directory = format!("{label} directory");
        let init = self.word(finish - 3, &directory)?;
        let interval = self.word(finish - 2, &directory)?;
        let record_size = self.word(finish - 1, &directory)?;
        let records = self.word(finish, &directory)?;
        if !init.is_finite() || !interval.is_finite() || interval <= 0.0 {
            return Err(self.corrupt(format!(
                "{label}: INIT = {} and INTLEN = {} must be finite with INTLEN > 0",
                shown(init),
                shown(interval)
            )));
        }
        let components = if with_velocity { 6 } else { 3 };
        let record_size = self.integral(
            record_size,
            2.0 + components as f64,
            length as f64,
            &format!("{label} RSIZE"),
        )?;
        let records = self.integral(records, 1.0, length as f64, &format!("{label} N"))?;
        if (record_size - 2) % components != 0 {
            return Err(self.corrupt(format!(
                "{label}: RSIZE = {record_size} minus MID and RADIUS is not a multiple of the \
                 {components} components"
            )));
        }
        let coefficients = (record_size - 2) / components;
        if coefficients > MAX_CHEBYSHEV_DEGREE + 1 {
            return Err(self.corrupt(format!(
                "{label}: RSIZE = {record_size} gives {coefficients} Chebyshev coefficients per \
                 component (degree {}), above the accepted degree {MAX_CHEBYSHEV_DEGREE}",
                coefficients - 1
            )));
        }
        // RSIZE and N are each at most the segment length (a file size), so the product is
        // checked rather than assumed to fit.
        let described = records
            .checked_mul(record_size)
            .and_then(|words| words.checked_add(CHEBYSHEV_DIRECTORY_WORDS));
        if described != Some(length) {
            return Err(self.corrupt(format!(
                "{label}: RSIZE × N + 4 = {record_size} × {records} + 4 = {} words, but the \
                 segment has {length} words",
                described.map_or_else(|| "too many".to_string(), |words| words.to_string())
            )));
        }
        let records_end = init + records as f64 * interval;
        if !records_end.is_finite() {
            return Err(self.corrupt(format!(
                "{label}: the records' span INIT + N × INTLEN = {} + {records} × {} is not finite",
                shown(init),
                shown(interval)
            )));
        }
        if start < init - COVERAGE_SLACK_SECONDS || end > records_end + COVERAGE_SLACK_SECONDS {
            return Err(self.corrupt(format!(
                "{label}: the span [{}, {}] reaches outside the records' span [{}, {}]",
                shown(start),
                shown(end),
                shown(init),
                shown(records_end)
            )));
        }
        Ok(Directory {
            records,
            record_size,
            coefficients,
            init,
            interval,
            with_velocity,
        })
    }

    /// The distinct data blocks of the segments, sorted by address. Summaries naming
    /// exactly the same words share a block (for types 2 and 3 they then read the same
    /// directory); blocks that overlap otherwise, and blocks reaching into the file record,
    /// a summary record or a name record, are refused. The blocks are therefore disjoint,
    /// and copying them copies each word of the file at most once.
    fn data_blocks(&self, descriptors: &[Descriptor], structure: &[bool]) -> Result<Vec<DataBlock>> {
        let mut sorted: Vec<usize> = (0..descriptors.len()).collect();
        let range = |index: usize| descriptors.get(index).map_or((0, 0), |d| (d.begin, d.finish));
        sorted.sort_unstable_by_key(|&index| (range(index), index));
        let mut blocks: Vec<DataBlock> = Vec::new();
        for index in sorted {
            let Some(descriptor) = descriptors.get(index) else {
                continue;
            };
            let (begin, finish) = (descriptor.begin, descriptor.finish);
            match blocks.last_mut() {
                Some(last) if (last.begin, last.finish) == (begin, finish) => {
                    // The block is copied (once) if any of its segments is of type 2 or 3.
                    let copied = descriptors
                        .get(last.segment)
                        .is_some_and(|d| d.directory.is_some());
                    if !copied && descriptor.directory.is_some() {
                        last.segment = index;
                    }
                    continue;
                }
                Some(last) if begin <= last.finish => {
                    let other = descriptors
                        .get(last.segment)
                        .map(Descriptor::label)
                        .unwrap_or_default();
                    return Err(self.corrupt(format!(
                        "{}: its data (words {begin}..{finish}) overlap the data of {other} \
                         (words {}..{}); segments may share the same words but not overlap",
                        descriptor.label(),
                        last.begin,
                        last.finish
                    )));
                }
                _ => {}
            }
            let first_record = (begin - 1) / WORDS_PER_RECORD + 1;
            let last_record = (finish - 1) / WORDS_PER_RECORD + 1;
            if let Some(record) =
                (first_record..=last_record).find(|&r| structure.get(r).copied().unwrap_or(false))
            {
                let kind = if record == 1 {
                    "the file record"
                } else {
                    "a summary or name record"
                };
                return Err(self.corrupt(format!(
                    "{}: its data (words {begin}..{finish}) reach into record {record}, {kind}",
                    descriptor.label()
                )));
            }
            blocks.push(DataBlock {
                begin,
                finish,
                segment: index,
                offset: 0,
            });
        }
        Ok(blocks)
    }

    /// Appends the records of a type 2/3 block (words `block.begin ..= block.finish − 4`)
    /// to `words`, checking that every word is finite and every `RADIUS` positive; `words`
    /// has the capacity already.
    fn copy_records(
        &self,
        descriptor: &Descriptor,
        directory: &Directory,
        block: &DataBlock,
        words: &mut Vec<f64>,
    ) -> Result<()> {
        let data_bytes = (block.begin - 1)
            .checked_mul(WORD_BYTES)
            .zip((block.finish - CHEBYSHEV_DIRECTORY_WORDS).checked_mul(WORD_BYTES))
            .and_then(|(first, last)| self.bytes.get(first..last))
            .ok_or_else(|| {
                self.corrupt(format!(
                    "truncated: {} lies beyond the end of the file",
                    descriptor.label()
                ))
            })?;
        let record_size = directory.record_size;
        for (index, chunk) in data_bytes.chunks_exact(WORD_BYTES).enumerate() {
            let mut raw = [0_u8; WORD_BYTES];
            raw.copy_from_slice(chunk);
            let value = decode_f64(raw, self.order);
            if !value.is_finite() {
                return Err(self.corrupt(format!(
                    "{}: word {} (record {}, word {} of the record) is {value}, not a finite number",
                    descriptor.label(),
                    block.begin + index,
                    index / record_size + 1,
                    index % record_size + 1
                )));
            }
            // Word 2 of each record is RADIUS, which divides τ.
            if index % record_size == 1 && value <= 0.0 {
                return Err(self.corrupt(format!(
                    "{}: record {} has RADIUS = {}, which is not positive",
                    descriptor.label(),
                    index / record_size + 1,
                    shown(value)
                )));
            }
            words.push(value);
        }
        Ok(())
    }
}

impl SpkFile {
    /// Reads and validates the SPK file at `path`.
    ///
    /// Errors ([`Error::DataFile`] naming the path): the file is missing (the message says
    /// which Python package ships the usual DE files) or unreadable, or it breaks one of the
    /// structural rules of [`SpkFile::from_bytes`].
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = super::data_file::read(path)?;
        Self::from_bytes(&bytes, &path.display().to_string())
    }

    /// Parses and validates the SPK file held in `bytes`; `name` (usually the path) names the
    /// file in messages.
    ///
    /// Errors ([`Error::DataFile`] naming `name`, the record or segment, and the rule): a
    /// wrong identification word, a byte order other than `LTL-IEEE`/`BIG-IEEE`, a damaged
    /// FTP validation string, `ND`/`NI` other than 2/6, truncation, a summary-record link
    /// outside the file or back to a record already read (a loop), a summary span that is
    /// not a finite interval, segment addresses outside the file, a type 2/3 directory
    /// (`INIT`, `INTLEN`, `RSIZE`, `N`) inconsistent with the segment's length, a Chebyshev
    /// degree above [`MAX_CHEBYSHEV_DEGREE`], a record radius that is not positive, a
    /// NaN/infinite number, segments whose data overlap each other (summaries naming
    /// exactly the same words share one copy) or reach into the file's structure records.
    ///
    /// Memory: each data word is copied at most once (at most the file's size in all), and
    /// the per-segment tables hold at most 25 entries per 1024-byte summary record, all
    /// reserved exactly, so a load allocates at most a small multiple of `bytes.len()`
    /// ([`SpkFile::heap_bytes`] reports what the result holds).
    pub fn from_bytes(bytes: &[u8], name: &str) -> Result<Self> {
        let corrupt = |reason: String| Error::DataFile {
            path: name.to_string(),
            reason,
        };
        if bytes.len() < RECORD_BYTES {
            return Err(corrupt(format!(
                "truncated: {} bytes, shorter than the {RECORD_BYTES}-byte file record",
                bytes.len()
            )));
        }
        let field = |start: usize, length: usize| bytes.get(start..start + length).unwrap_or(&[]);
        let id_word = field(0, 8);
        if id_word != b"DAF/SPK " && id_word != b"NAIF/DAF" {
            return Err(corrupt(format!(
                "file record: identification word '{}' is not 'DAF/SPK ' (or 'NAIF/DAF'): not an SPK file",
                printable(id_word)
            )));
        }
        let format_word = field(88, 8);
        let order = match format_word {
            b"LTL-IEEE" => ByteOrder::Little,
            b"BIG-IEEE" => ByteOrder::Big,
            other => {
                return Err(corrupt(format!(
                    "file record: binary format '{}' is neither 'LTL-IEEE' nor 'BIG-IEEE'",
                    printable(other)
                )))
            }
        };
        let ftp = field(FTP_VALIDATION_OFFSET, FTP_VALIDATION.len());
        if ftp.starts_with(b"FTPSTR:") && ftp != FTP_VALIDATION {
            return Err(corrupt(
                "file record: the FTP validation string is damaged: the file was probably \
                 transferred in text (ASCII) mode"
                    .to_string(),
            ));
        }
        let daf = DafBytes { bytes, order, name };
        let summary_doubles = daf.i32_at(8, "ND")?;
        let summary_integers = daf.i32_at(12, "NI")?;
        if summary_doubles != SPK_SUMMARY_DOUBLES || summary_integers != SPK_SUMMARY_INTEGERS {
            return Err(corrupt(format!(
                "file record: summary format ND = {summary_doubles}, NI = {summary_integers} is \
                 not the SPK format ND = {SPK_SUMMARY_DOUBLES}, NI = {SPK_SUMMARY_INTEGERS}"
            )));
        }
        let first_summary = daf.i32_at(76, "FWARD")?;
        let record_count = bytes.len().div_ceil(RECORD_BYTES);

        let (chain, structure) = daf.summary_records(first_summary, record_count)?;
        // At most 25 per record of the file.
        let summaries: usize = chain.iter().map(|record| record.summaries).sum();
        let mut descriptors = Vec::with_capacity(summaries);
        for record in &chain {
            let base = (record.record - 1) * RECORD_BYTES;
            for position in 0..record.summaries {
                descriptors.push(daf.descriptor(SummaryPlace {
                    number: descriptors.len() + 1,
                    record: record.record,
                    position: position + 1,
                    offset: base + (SUMMARY_RECORD_CONTROL_WORDS + position * SUMMARY_WORDS) * WORD_BYTES,
                })?);
            }
        }
        drop(chain);
        let mut blocks = daf.data_blocks(&descriptors, &structure)?;
        drop(structure);

        // The blocks are disjoint, so their words together are at most the file's words.
        let copied = |block: &DataBlock| {
            descriptors
                .get(block.segment)
                .and_then(|descriptor| descriptor.directory.map(|directory| (descriptor, directory)))
        };
        let data_words: usize = blocks
            .iter()
            .filter(|block| copied(block).is_some())
            .map(|block| block.finish - block.begin + 1 - CHEBYSHEV_DIRECTORY_WORDS)
            .sum();
        let mut words = Vec::with_capacity(data_words);
        for block in &mut blocks {
            block.offset = words.len();
            if let Some((descriptor, directory)) = copied(block) {
                daf.copy_records(descriptor, &directory, block, &mut words)?;
            }
        }

        let mut segments = Vec::with_capacity(descriptors.len());
        let mut layouts = Vec::with_capacity(descriptors.len());
        for descriptor in &descriptors {
            let layout = match &descriptor.directory {
                Some(directory) => {
                    let block = blocks
                        .binary_search_by(|block| {
                            (block.begin, block.finish).cmp(&(descriptor.begin, descriptor.finish))
                        })
                        .ok()
                        .and_then(|index| blocks.get(index))
                        .ok_or_else(|| {
                            corrupt(format!("{}: its data block was not read", descriptor.label()))
                        })?;
                    Some(ChebyshevLayout {
                        offset: block.offset,
                        records: directory.records,
                        record_size: directory.record_size,
                        coefficients: directory.coefficients,
                        init: directory.init,
                        interval: directory.interval,
                        with_velocity: directory.with_velocity,
                    })
                }
                None => None,
            };
            segments.push(descriptor.info);
            layouts.push(layout);
        }
        drop(descriptors);
        drop(blocks);
        let mut file = SpkFile {
            name: name.to_string(),
            segments,
            layouts,
            order: Vec::new(),
            pairs: Vec::new(),
            words,
        };
        file.index();
        Ok(file)
    }

    /// The heap bytes the loaded file holds (coefficients and per-segment tables, by
    /// capacity): at most a small multiple of the file's size, and far less for real files
    /// (about the file's size for DE421, which is nearly all coefficients).
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.name.capacity()
            + self.segments.capacity() * size_of::<SegmentInfo>()
            + self.layouts.capacity() * size_of::<Option<ChebyshevLayout>>()
            + self.order.capacity() * size_of::<usize>()
            + self.pairs.capacity() * size_of::<Link>()
            + self.words.capacity() * size_of::<f64>()
    }
}

impl SpkFile {
    /// Builds `order` and `pairs` from `segments`.
    fn index(&mut self) {
        let segments = &self.segments;
        let mut order: Vec<usize> = (0..segments.len()).collect();
        order.sort_by(|&a, &b| match (segments.get(a), segments.get(b)) {
            (Some(x), Some(y)) => (x.target, x.center)
                .cmp(&(y.target, y.center))
                .then(x.start.total_cmp(&y.start))
                .then(a.cmp(&b)),
            _ => a.cmp(&b),
        });
        let mut pairs: Vec<Link> = Vec::new();
        for (position, &index) in order.iter().enumerate() {
            let Some(info) = segments.get(index) else {
                continue;
            };
            match pairs.last_mut() {
                Some(link) if link.target == info.target && link.center == info.center => {
                    link.count += 1;
                    link.start = link.start.min(info.start);
                    link.end = link.end.max(info.end);
                }
                _ => pairs.push(Link {
                    target: info.target,
                    center: info.center,
                    first: position,
                    count: 1,
                    start: info.start,
                    end: info.end,
                }),
            }
        }
        self.order = order;
        self.pairs = pairs;
    }
}

// ---------------------------------------------------------------------------------------------
// Queries
// ---------------------------------------------------------------------------------------------

/// `id` with its name, e.g. `"399 (Earth)"`.
fn describe_body(id: i32) -> String {
    match naif_name(id) {
        Some(name) => format!("{id} ({name})"),
        None => id.to_string(),
    }
}

/// The bodies of a chain's path, e.g. `"301 (Moon) -> 3 (Earth-Moon barycenter)"`.
fn chain_path(chain: &Chain) -> String {
    (0..=chain.length)
        .filter_map(|index| chain.node(index))
        .map(describe_body)
        .collect::<Vec<_>>()
        .join(" -> ")
}

fn describe_span(start: f64, end: f64) -> String {
    format!(
        "[{start}, {end}] s TDB past J2000 ({} to {})",
        calendar_date(start),
        calendar_date(end)
    )
}

impl SpkFile {
    /// The file's name (the path it was loaded from, or the name given to
    /// [`SpkFile::from_bytes`]).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Every segment's summary, in file order (epochs in TDB seconds past J2000).
    pub fn segments(&self) -> &[SegmentInfo] {
        &self.segments
    }

    /// The NAIF id of every target and center in the file, sorted and deduplicated.
    pub fn bodies(&self) -> Vec<i32> {
        let mut bodies: Vec<i32> = self
            .segments
            .iter()
            .flat_map(|segment| [segment.target, segment.center])
            .collect();
        bodies.sort_unstable();
        bodies.dedup();
        bodies
    }

    fn has_body(&self, body: i32) -> bool {
        body == SOLAR_SYSTEM_BARYCENTER
            || self
                .segments
                .iter()
                .any(|segment| segment.target == body || segment.center == body)
    }

    fn unknown_body(&self, body: i32) -> Error {
        let listed: Vec<String> = self.bodies().into_iter().map(describe_body).collect();
        Error::Ephemeris {
            what: format!("body {} in '{}'", describe_body(body), self.name),
            reason: format!(
                "the file has no segment for this body; its bodies are: {}",
                if listed.is_empty() {
                    "none".to_string()
                } else {
                    listed.join(", ")
                }
            ),
        }
    }

    /// The pair (as a link) to follow upward from `target`: among the pairs with this target,
    /// the one holding the segment that comes last in the file (the SPK precedence rule).
    fn pair_above(&self, target: i32) -> Option<Link> {
        let first = self.pairs.partition_point(|link| link.target < target);
        let candidates = self.pairs.get(first..)?;
        candidates
            .iter()
            .take_while(|link| link.target == target)
            .max_by_key(|link| {
                self.order
                    .get(link.first..link.first + link.count)
                    .and_then(|indices| indices.iter().max().copied())
                    .unwrap_or(0)
            })
            .copied()
    }

    /// The path from `body` upward until a body that is no segment's target (or the
    /// barycentre).
    fn walk_up(&self, body: i32) -> Result<Chain> {
        let mut chain = Chain::empty(body);
        let mut current = body;
        while current != SOLAR_SYSTEM_BARYCENTER {
            let Some(link) = self.pair_above(current) else {
                break;
            };
            let problem = if (0..=chain.length).any(|index| chain.node(index) == Some(link.center)) {
                Some(format!(
                    "the segments form a cycle: {} -> {}",
                    chain_path(&chain),
                    link.center
                ))
            } else if chain.length >= MAX_CHAIN_LINKS {
                Some(format!(
                    "the path {} -> {} needs more than {MAX_CHAIN_LINKS} links",
                    chain_path(&chain),
                    link.center
                ))
            } else {
                None
            };
            if let Some(reason) = problem {
                return Err(Error::Ephemeris {
                    what: format!("body {} in '{}'", describe_body(body), self.name),
                    reason,
                });
            }
            if let Some(slot) = chain.links.get_mut(chain.length) {
                *slot = link;
                chain.length += 1;
            }
            current = link.center;
        }
        chain.root = current;
        Ok(chain)
    }

    /// The chain of segments from `body` (NAIF id) to the solar-system barycentre (NAIF 0).
    /// Body 0 gives an empty chain.
    ///
    /// Errors ([`Error::Ephemeris`]): the file has no segment for `body` (the message lists
    /// the bodies it has), the segments from `body` do not reach the barycentre, or they form
    /// a cycle or a path longer than [`MAX_CHAIN_LINKS`].
    pub fn chain_to_ssb(&self, body: i32) -> Result<Chain> {
        if body == SOLAR_SYSTEM_BARYCENTER {
            return Ok(Chain::empty(body));
        }
        if !self.has_body(body) {
            return Err(self.unknown_body(body));
        }
        let chain = self.walk_up(body)?;
        if chain.root != SOLAR_SYSTEM_BARYCENTER {
            return Err(Error::Ephemeris {
                what: format!("body {} in '{}'", describe_body(body), self.name),
                reason: format!(
                    "no chain of segments reaches the solar-system barycentre (0): the path {} \
                     ends there",
                    chain_path(&chain)
                ),
            });
        }
        Ok(chain)
    }

    /// The span (TDB seconds past J2000, `(start, end)`) over which every link of `chain` has
    /// data: the intersection of the links' spans (each link's span runs from its earliest
    /// segment start to its latest segment end; a gap between a pair's segments is reported
    /// when evaluated). An empty chain covers `(−∞, +∞)`.
    pub fn chain_coverage(&self, chain: &Chain) -> (f64, f64) {
        chain
            .links()
            .iter()
            .fold((f64::NEG_INFINITY, f64::INFINITY), |(start, end), link| {
                (start.max(link.start), end.min(link.end))
            })
    }

    /// Position (m) and velocity (m/s) of the chain's body relative to the solar-system
    /// barycentre (relative to the chain's root in general), along ICRF axes, at `t`.
    /// Allocation-free unless it fails.
    ///
    /// Errors ([`Error::Ephemeris`], naming the body, the epoch in seconds and as a calendar
    /// date, and the covered span): `t` is not finite or is outside the data; a segment on
    /// the path is of a frame other than J2000 or a type other than 2 or 3; the chain was
    /// built by another file.
    pub fn chain_state(&self, chain: &Chain, t: TdbSeconds) -> Result<(Vector3, Vector3)> {
        self.partial_state(chain, chain.length, t)
    }

    /// The state of `chain.body` relative to the body at node `links` of its path (the sum
    /// of its first `links` links).
    fn partial_state(&self, chain: &Chain, links: usize, t: TdbSeconds) -> Result<(Vector3, Vector3)> {
        let mut position = Vector3::zeros();
        let mut velocity = Vector3::zeros();
        let used = chain.links().get(..links).unwrap_or(&[]);
        if used.is_empty() {
            return Ok((position, velocity));
        }
        if !t.is_finite() {
            return Err(self.epoch_error(chain, t, "the epoch is not finite".to_string()));
        }
        for link in used {
            let index = self.select_segment(chain, link, t)?;
            let (link_position, link_velocity) = self.evaluate(chain, index, t)?;
            position += link_position;
            velocity += link_velocity;
        }
        Ok((position, velocity))
    }

    fn epoch_error(&self, chain: &Chain, t: TdbSeconds, reason: String) -> Error {
        Error::Ephemeris {
            what: format!(
                "state of body {} in '{}' at {} s TDB past J2000 ({})",
                describe_body(chain.body),
                self.name,
                t.to_seconds(),
                calendar_date(t.to_seconds())
            ),
            reason,
        }
    }

    fn foreign_chain(&self, chain: &Chain) -> Error {
        Error::Ephemeris {
            what: format!("chain of body {}", describe_body(chain.body)),
            reason: format!("the chain was not built by '{}'", self.name),
        }
    }

    /// The segment of `link`'s pair covering `t`; the latest in the file when several do.
    fn select_segment(&self, chain: &Chain, link: &Link, t: TdbSeconds) -> Result<usize> {
        let indices = link
            .first
            .checked_add(link.count)
            .and_then(|end| self.order.get(link.first..end))
            .ok_or_else(|| self.foreign_chain(chain))?;
        let mut best: Option<usize> = None;
        for &index in indices {
            let info = self
                .segments
                .get(index)
                .ok_or_else(|| self.foreign_chain(chain))?;
            if info.target != link.target || info.center != link.center {
                return Err(self.foreign_chain(chain));
            }
            if t.seconds_after(info.start) < 0.0 {
                break; // sorted by start: no later segment covers t
            }
            if t.seconds_after(info.end) <= 0.0 && best.is_none_or(|b| index > b) {
                best = Some(index);
            }
        }
        best.ok_or_else(|| {
            let spans: Vec<String> = indices
                .iter()
                .filter_map(|&index| self.segments.get(index))
                .map(|info| format!("[{}, {}]", info.start, info.end))
                .collect();
            self.epoch_error(
                chain,
                t,
                format!(
                    "no segment of {} relative to {} covers the epoch: they cover {} (segment \
                     spans {} s)",
                    describe_body(link.target),
                    describe_body(link.center),
                    describe_span(link.start, link.end),
                    spans.join(", ")
                ),
            )
        })
    }

    /// Position (m) and velocity (m/s) from segment `index` at `t` (inside its span).
    fn evaluate(&self, chain: &Chain, index: usize, t: TdbSeconds) -> Result<(Vector3, Vector3)> {
        let info = self
            .segments
            .get(index)
            .ok_or_else(|| self.foreign_chain(chain))?;
        let unsupported = |reason: String| {
            self.epoch_error(
                chain,
                t,
                format!(
                    "segment {} ({} relative to {}) {reason}",
                    index + 1,
                    describe_body(info.target),
                    describe_body(info.center)
                ),
            )
        };
        let layout = match self.layouts.get(index) {
            Some(Some(layout)) => layout,
            Some(None) => {
                return Err(unsupported(format!(
                    "is of SPK type {}; only types 2 and 3 are supported",
                    info.data_type
                )))
            }
            None => return Err(self.foreign_chain(chain)),
        };
        if info.frame != J2000_FRAME {
            return Err(unsupported(format!(
                "is in frame {}; only frame {J2000_FRAME} (J2000) is supported",
                info.frame
            )));
        }
        // Record selection, clamped so that the segment's end falls in the last record.
        let last = (layout.records - 1) as f64;
        let record = (t.seconds_after(layout.init) / layout.interval)
            .floor()
            .clamp(0.0, last) as usize;
        let begin = layout.offset + record * layout.record_size;
        let words = self
            .words
            .get(begin..begin + layout.record_size)
            .ok_or_else(|| self.foreign_chain(chain))?;
        let (middle, radius, coefficients) = match words {
            [middle, radius, coefficients @ ..] => (*middle, *radius, coefficients),
            _ => return Err(self.foreign_chain(chain)),
        };
        // (whole − MID) first: exact-ish for nearby epochs, then the fraction.
        let tau = t.seconds_after(middle) / radius;
        let n = layout.coefficients;
        let (position_sets, velocity_sets) = coefficients
            .split_at_checked(3 * n)
            .ok_or_else(|| self.foreign_chain(chain))?;
        let (position, velocity) = if layout.with_velocity {
            let position = chebyshev_axes(position_sets, n, tau);
            let velocity = chebyshev_axes(velocity_sets, n, tau);
            (position * METRES_PER_KILOMETRE, velocity * METRES_PER_KILOMETRE)
        } else {
            let (position, derivative) = chebyshev_axes_with_derivative(position_sets, n, tau);
            (
                position * METRES_PER_KILOMETRE,
                derivative * (METRES_PER_KILOMETRE / radius),
            )
        };
        Ok((position, velocity))
    }

    /// Position (m) and velocity (m/s) of `target` relative to `center` (NAIF ids), ICRF
    /// axes, at `t`, through their nearest common ancestor in the segment tree: e.g. the
    /// Moon relative to the Earth is (Moon wrt EMB) − (Earth wrt EMB), not a difference of
    /// two large barycentric vectors. Allocation-free unless it fails.
    ///
    /// Errors ([`Error::Ephemeris`]): an unknown body (listing the file's bodies), bodies no
    /// segments connect, or the failures of [`SpkFile::chain_state`].
    pub fn state(&self, target: i32, center: i32, t: TdbSeconds) -> Result<(Vector3, Vector3)> {
        for body in [target, center] {
            if !self.has_body(body) {
                return Err(self.unknown_body(body));
            }
        }
        let up_from_target = self.walk_up(target)?;
        let up_from_center = self.walk_up(center)?;
        for target_links in 0..=up_from_target.length {
            let node = up_from_target.node(target_links);
            let common = (0..=up_from_center.length).find(|&j| up_from_center.node(j) == node);
            if let Some(center_links) = common {
                let (target_position, target_velocity) =
                    self.partial_state(&up_from_target, target_links, t)?;
                let (center_position, center_velocity) =
                    self.partial_state(&up_from_center, center_links, t)?;
                return Ok((
                    target_position - center_position,
                    target_velocity - center_velocity,
                ));
            }
        }
        Err(Error::Ephemeris {
            what: format!(
                "state of {} relative to {} in '{}'",
                describe_body(target),
                describe_body(center),
                self.name
            ),
            reason: format!(
                "no chain of segments connects them: {} leads up to {}, {} to {}",
                target, up_from_target.root, center, up_from_center.root
            ),
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Chebyshev series
// ---------------------------------------------------------------------------------------------

/// The three Chebyshev series `Σ c_k T_k(τ)` with coefficients `sets[0..n]`, `sets[n..2n]`,
/// `sets[2n..3n]` (x, y, z), by Clenshaw's recurrence `b_k = c_k + 2τ b_{k+1} − b_{k+2}`
/// (from `k = n − 1` down to 1), `f = c_0 + τ b_1 − b_2`. The three independent
/// recurrences run in one loop so that they overlap. Zero when `sets` is short or `n = 0`.
fn chebyshev_axes(sets: &[f64], n: usize, tau: f64) -> Vector3 {
    let (Some(x), Some(y), Some(z)) = (sets.get(..n), sets.get(n..2 * n), sets.get(2 * n..3 * n)) else {
        return Vector3::zeros();
    };
    let (Some((&x0, x)), Some((&y0, y)), Some((&z0, z))) =
        (x.split_first(), y.split_first(), z.split_first())
    else {
        return Vector3::zeros();
    };
    let two_tau = 2.0 * tau;
    let (mut b1, mut b2) = ([0.0; 3], [0.0; 3]);
    for ((&cx, &cy), &cz) in x.iter().rev().zip(y.iter().rev()).zip(z.iter().rev()) {
        let b0 = [
            cx + two_tau * b1[0] - b2[0],
            cy + two_tau * b1[1] - b2[1],
            cz + two_tau * b1[2] - b2[2],
        ];
        b2 = b1;
        b1 = b0;
    }
    Vector3::new(
        x0 + tau * b1[0] - b2[0],
        y0 + tau * b1[1] - b2[1],
        z0 + tau * b1[2] - b2[2],
    )
}

/// [`chebyshev_axes`] and the derivatives `Σ c_k T_k'(τ)` with respect to τ, from the
/// derivative of Clenshaw's recurrence: `d_k = 2 b_{k+1} + 2τ d_{k+1} − d_{k+2}`,
/// `f' = b_1 + τ d_1 − d_2`.
fn chebyshev_axes_with_derivative(sets: &[f64], n: usize, tau: f64) -> (Vector3, Vector3) {
    let (Some(x), Some(y), Some(z)) = (sets.get(..n), sets.get(n..2 * n), sets.get(2 * n..3 * n)) else {
        return (Vector3::zeros(), Vector3::zeros());
    };
    let (Some((&x0, x)), Some((&y0, y)), Some((&z0, z))) =
        (x.split_first(), y.split_first(), z.split_first())
    else {
        return (Vector3::zeros(), Vector3::zeros());
    };
    let two_tau = 2.0 * tau;
    let (mut b1, mut b2, mut d1, mut d2) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    for ((&cx, &cy), &cz) in x.iter().rev().zip(y.iter().rev()).zip(z.iter().rev()) {
        let c = [cx, cy, cz];
        let mut b0 = [0.0; 3];
        let mut d0 = [0.0; 3];
        for axis in 0..3 {
            b0[axis] = c[axis] + two_tau * b1[axis] - b2[axis];
            d0[axis] = 2.0 * b1[axis] + two_tau * d1[axis] - d2[axis];
        }
        b2 = b1;
        b1 = b0;
        d2 = d1;
        d1 = d0;
    }
    let first = [x0, y0, z0];
    (
        Vector3::from_fn(|axis, _| first[axis] + tau * b1[axis] - b2[axis]),
        Vector3::from_fn(|axis, _| b1[axis] + tau * d1[axis] - d2[axis]),
    )
}

// ---------------------------------------------------------------------------------------------
// NAIF names
// ---------------------------------------------------------------------------------------------

/// Canonical names of the bodies of the JPL DE files, by NAIF id.
const NAIF_NAMES: [(i32, &str); 21] = [
    (0, "Solar system barycenter"),
    (1, "Mercury barycenter"),
    (2, "Venus barycenter"),
    (3, "Earth-Moon barycenter"),
    (4, "Mars barycenter"),
    (5, "Jupiter barycenter"),
    (6, "Saturn barycenter"),
    (7, "Uranus barycenter"),
    (8, "Neptune barycenter"),
    (9, "Pluto barycenter"),
    (10, "Sun"),
    (199, "Mercury"),
    (299, "Venus"),
    (301, "Moon"),
    (399, "Earth"),
    (499, "Mars"),
    (599, "Jupiter"),
    (699, "Saturn"),
    (799, "Uranus"),
    (899, "Neptune"),
    (999, "Pluto"),
];

/// Other accepted names (after normalization: lower case, `-`/`_` as spaces, single spaces,
/// "barycentre" spelled "barycenter").
const NAIF_ALIASES: [(&str, i32); 4] = [("ssb", 0), ("emb", 3), ("embary", 3), ("earth barycenter", 3)];

fn normalize_name(name: &str) -> String {
    name.to_lowercase()
        .replace(['-', '_'], " ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// The NAIF id of a body of the JPL DE files by name, case-insensitive (`-`, `_` and spaces
/// are interchangeable): "SSB"/"Solar system barycenter" 0, "Mercury barycenter" 1, …,
/// "Pluto barycenter" 9, "EMB"/"EMBary"/"Earth-Moon barycenter" 3, "Sun" 10, "Mercury" 199,
/// "Venus" 299, "Earth" 399, "Moon" 301, "Mars" 499, "Jupiter" 599, "Saturn" 699,
/// "Uranus" 799, "Neptune" 899, "Pluto" 999. `None` for other names.
pub fn naif_id(name: &str) -> Option<i32> {
    let wanted = normalize_name(name);
    let barycentre = wanted
        .strip_suffix(" barycentre")
        .map(|stem| format!("{stem} barycenter"));
    let wanted = barycentre.unwrap_or(wanted);
    NAIF_NAMES
        .iter()
        .find(|(_, canonical)| normalize_name(canonical) == wanted)
        .map(|&(id, _)| id)
        .or_else(|| {
            NAIF_ALIASES
                .iter()
                .find(|(alias, _)| *alias == wanted)
                .map(|&(_, id)| id)
        })
}

/// The canonical name of a body of the JPL DE files by NAIF id (see [`naif_id`]), e.g.
/// `"Earth-Moon barycenter"` for 3; `None` for other ids.
pub fn naif_name(id: i32) -> Option<&'static str> {
    NAIF_NAMES
        .iter()
        .find(|&&(known, _)| known == id)
        .map(|&(_, name)| name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use hifitime::{Duration, Epoch, TimeScale};

    // -----------------------------------------------------------------------------------------
    // A little DAF/SPK writer for synthetic files
    // -----------------------------------------------------------------------------------------

    const ORDERS: [ByteOrder; 2] = [ByteOrder::Little, ByteOrder::Big];
    const DAY: f64 = 86_400.0;
    /// Half of a one-day record.
    const RADIUS: f64 = DAY / 2.0;
    /// Start of the synthetic data: 1e8 s TDB past J2000 (2003-03-03).
    const INIT: f64 = 1.0e8;
    /// Word address of the first data word when there is one summary record (records 1 to 3
    /// are the file, summary and name records).
    const FIRST_DATA_ADDRESS: usize = 3 * WORDS_PER_RECORD + 1;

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
    struct Written {
        target: i32,
        center: i32,
        frame: i32,
        data_type: i32,
        start: f64,
        end: f64,
        words: Vec<f64>,
    }

    fn build(order: ByteOrder, segments: &[Written]) -> Vec<u8> {
        build_with(order, b"DAF/SPK ", format_word(order), segments)
    }

    /// File record, then for each group of 25 summaries a summary record and a name record,
    /// then the segments' words, padded to whole records.
    fn build_with(order: ByteOrder, id_word: &[u8; 8], format: &[u8; 8], segments: &[Written]) -> Vec<u8> {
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

    fn patch_i32(bytes: &mut [u8], order: ByteOrder, byte_offset: usize, value: i32) {
        let raw = match order {
            ByteOrder::Little => value.to_le_bytes(),
            ByteOrder::Big => value.to_be_bytes(),
        };
        bytes[byte_offset..byte_offset + 4].copy_from_slice(&raw);
    }

    fn patch_word(bytes: &mut [u8], order: ByteOrder, address: usize, value: f64) {
        let raw = match order {
            ByteOrder::Little => value.to_le_bytes(),
            ByteOrder::Big => value.to_be_bytes(),
        };
        let offset = (address - 1) * WORD_BYTES;
        bytes[offset..offset + 8].copy_from_slice(&raw);
    }

    /// Byte offset of integer `integer` (0-based) of the first summary of a one-summary-record
    /// file.
    fn first_summary_integer(integer: usize) -> usize {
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
    fn segment(target: i32, center: i32, data_type: i32, seed: f64, init: f64, records: usize) -> Written {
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
    fn expected(seed: f64, k: usize, u: f64) -> (Vector3, Vector3) {
        (
            Vector3::from_fn(|i, _| cubic(seed, i, k).value(u) * 1000.0),
            Vector3::from_fn(|i, _| cubic(seed, i, k).rate(u) * 1000.0),
        )
    }

    /// The epoch `u` s after the middle of record `k` of a segment starting at `init`.
    fn epoch(init: f64, k: usize, u: f64) -> TdbSeconds {
        TdbSeconds::from_parts(init + (k as f64 + 0.5) * DAY + u.trunc(), u.fract())
    }

    // Positions are below ~300 km = 3e5 m, whose double spacing is 5.8e-11 m; the Clenshaw sum,
    // the test's coefficient conversion and its power-form evaluation each add a few such
    // roundings, so 1e-9 m (~17 spacings) bounds them. Velocities are below ~5 m/s (spacing
    // 8.9e-16 m/s); 1e-12 m/s bounds the same few roundings with margin for the 1/RADIUS scale.
    const POSITION_TOLERANCE: f64 = 1e-9;
    const VELOCITY_TOLERANCE: f64 = 1e-12;

    fn assert_state(actual: (Vector3, Vector3), wanted: (Vector3, Vector3), scale: f64, context: &str) {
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

    fn data_file_error(result: Result<SpkFile>) -> (String, String) {
        match result {
            Err(Error::DataFile { path, reason }) => (path, reason),
            other => panic!("expected Error::DataFile, got {other:?}"),
        }
    }

    fn ephemeris_error<T: std::fmt::Debug>(result: Result<T>) -> String {
        match result {
            Err(error @ Error::Ephemeris { .. }) => error.to_string(),
            other => panic!("expected Error::Ephemeris, got {other:?}"),
        }
    }

    // -----------------------------------------------------------------------------------------
    // Evaluation
    // -----------------------------------------------------------------------------------------

    #[test]
    fn types_2_and_3_match_the_polynomials_in_both_byte_orders() {
        for data_type in [2, 3] {
            let mut by_order = Vec::new();
            for order in ORDERS {
                let bytes = build(order, &[segment(1000, 0, data_type, 0.0, INIT, 4)]);
                let file = SpkFile::from_bytes(&bytes, "synthetic.bsp").unwrap();
                assert_eq!(
                    file.segments(),
                    &[SegmentInfo {
                        target: 1000,
                        center: 0,
                        frame: 1,
                        data_type,
                        start: INIT,
                        end: INIT + 4.0 * DAY
                    }]
                );
                let chain = file.chain_to_ssb(1000).unwrap();
                let mut states = Vec::new();
                for k in 0..4 {
                    for u in [-RADIUS, -12_345.678, 0.0, 0.25, 30_000.5, RADIUS - 1e-3] {
                        let t = epoch(INIT, k, u);
                        let state = file.chain_state(&chain, t).unwrap();
                        let context = format!("type {data_type}, {order:?}, record {k}, u = {u}");
                        assert_state(state, expected(0.0, k, u), 1.0, &context);
                        assert_eq!(file.state(1000, 0, t).unwrap(), state, "{context}");
                        states.push(state);
                    }
                }
                by_order.push(states);
            }
            // The two byte orders hold the same doubles, so the results are identical.
            assert_eq!(by_order[0], by_order[1]);
        }
    }

    #[test]
    fn record_boundaries_select_the_record_that_starts_there() {
        let file = SpkFile::from_bytes(
            &build(ByteOrder::Little, &[segment(1000, 0, 2, 0.0, INIT, 4)]),
            "s",
        )
        .unwrap();
        let chain = file.chain_to_ssb(1000).unwrap();
        // The records' polynomials differ by kilometres at a shared boundary, so a wrong
        // choice could not pass the 1e-9 m check.
        let gap = (expected(0.0, 2, -RADIUS).0 - expected(0.0, 1, RADIUS).0).norm();
        assert!(gap > 1000.0, "boundary discontinuity {gap} m");
        // Exactly at INIT + 2 days: record 2 (index 2, at τ = −1).
        let at = file
            .chain_state(&chain, TdbSeconds::new(INIT + 2.0 * DAY))
            .unwrap();
        assert_state(at, expected(0.0, 2, -RADIUS), 1.0, "at the boundary");
        // A microsecond earlier: record 1, at τ just below +1.
        let before = TdbSeconds::from_parts(INIT + 2.0 * DAY - 1.0, 1.0 - 1e-6);
        let state = file.chain_state(&chain, before).unwrap();
        assert_state(
            state,
            expected(0.0, 1, (RADIUS - 1.0) + (1.0 - 1e-6)),
            1.0,
            "just before",
        );
        // Segment start and end: first record at τ = −1, last (clamped) at τ = +1.
        let first = file.chain_state(&chain, TdbSeconds::new(INIT)).unwrap();
        assert_state(first, expected(0.0, 0, -RADIUS), 1.0, "segment start");
        let last = file
            .chain_state(&chain, TdbSeconds::new(INIT + 4.0 * DAY))
            .unwrap();
        assert_state(last, expected(0.0, 3, RADIUS), 1.0, "segment end");
    }

    #[test]
    fn two_segments_for_one_pair_are_chosen_by_time_and_file_order() {
        let early = segment(1000, 0, 2, 0.0, INIT, 2);
        let late = segment(1000, 0, 3, 50.0, INIT + 2.0 * DAY, 3);
        for (written, boundary_seed, boundary_record, boundary_u) in [
            (vec![early.clone(), late.clone()], 50.0, 0, -RADIUS),
            (vec![late.clone(), early.clone()], 0.0, 1, RADIUS),
        ] {
            let file = SpkFile::from_bytes(&build(ByteOrder::Big, &written), "two.bsp").unwrap();
            let chain = file.chain_to_ssb(1000).unwrap();
            assert_eq!(chain.len(), 1);
            assert_eq!(file.chain_coverage(&chain), (INIT, INIT + 5.0 * DAY));
            let inside_early = file.chain_state(&chain, epoch(INIT, 1, -100.5)).unwrap();
            assert_state(inside_early, expected(0.0, 1, -100.5), 1.0, "early segment");
            let inside_late = file
                .chain_state(&chain, epoch(INIT + 2.0 * DAY, 2, 777.125))
                .unwrap();
            assert_state(inside_late, expected(50.0, 2, 777.125), 1.0, "late segment");
            // Both cover the shared boundary: the one later in the file wins.
            let shared = file
                .chain_state(&chain, TdbSeconds::new(INIT + 2.0 * DAY))
                .unwrap();
            assert_state(
                shared,
                expected(boundary_seed, boundary_record, boundary_u),
                1.0,
                "shared boundary",
            );
        }
    }

    #[test]
    fn many_segments_per_pair_across_linked_summary_records_with_a_gap() {
        // 30 one-day segments minus day 17, written out of order: 29 summaries need two
        // linked summary records (25 + 4).
        let written: Vec<Written> = (0..30)
            .map(|j| (j * 7) % 30)
            .filter(|&day| day != 17)
            .map(|day| segment(1000, 0, 2, 3.0 * day as f64, INIT + day as f64 * DAY, 1))
            .collect();
        let bytes = build(ByteOrder::Little, &written);
        let file = SpkFile::from_bytes(&bytes, "many.bsp").unwrap();
        assert_eq!(file.segments().len(), 29);
        let chain = file.chain_to_ssb(1000).unwrap();
        assert_eq!(file.chain_coverage(&chain), (INIT, INIT + 30.0 * DAY));
        for day in (0..30).filter(|&day| day != 17) {
            let init = INIT + day as f64 * DAY;
            let state = file.chain_state(&chain, epoch(init, 0, 1234.5)).unwrap();
            assert_state(
                state,
                expected(3.0 * day as f64, 0, 1234.5),
                1.0,
                &format!("day {day}"),
            );
        }
        let message = ephemeris_error(file.chain_state(&chain, epoch(INIT + 17.0 * DAY, 0, 0.0)));
        assert!(message.contains("no segment of 1000 relative to 0"), "{message}");
        assert!(message.contains("many.bsp"), "{message}");
    }

    #[test]
    fn chains_pass_through_the_intermediate_body() {
        let written = [
            segment(3, 0, 2, 0.0, INIT, 3),
            segment(301, 3, 2, 40.0, INIT + DAY, 2),
            segment(399, 3, 3, 80.0, INIT, 3),
            segment(10, 0, 3, 120.0, INIT, 3),
        ];
        for order in ORDERS {
            let file = SpkFile::from_bytes(&build(order, &written), "tree.bsp").unwrap();
            assert_eq!(file.bodies(), vec![0, 3, 10, 301, 399]);
            let moon = file.chain_to_ssb(301).unwrap();
            assert_eq!(moon.pairs().collect::<Vec<_>>(), vec![(301, 3), (3, 0)]);
            assert_eq!((moon.body(), moon.root(), moon.len()), (301, 0, 2));
            assert_eq!(file.chain_coverage(&moon), (INIT + DAY, INIT + 3.0 * DAY));

            // Record 2 of the EMB and Earth segments is record 1 of the Moon segment.
            let u = 1000.25;
            let t = epoch(INIT, 2, u);
            let emb = expected(0.0, 2, u);
            let moon_wrt_emb = expected(40.0, 1, u);
            let earth_wrt_emb = expected(80.0, 2, u);
            let sun = expected(120.0, 2, u);
            // Two links: each contributes the roundings bounded above, hence scale 2.
            let moon_ssb = file.chain_state(&moon, t).unwrap();
            assert_state(
                moon_ssb,
                (emb.0 + moon_wrt_emb.0, emb.1 + moon_wrt_emb.1),
                2.0,
                "Moon wrt SSB",
            );
            let moon_earth = file.state(301, 399, t).unwrap();
            assert_state(
                moon_earth,
                (moon_wrt_emb.0 - earth_wrt_emb.0, moon_wrt_emb.1 - earth_wrt_emb.1),
                2.0,
                "Moon wrt Earth",
            );
            // Through the common ancestor (EMB): exactly the difference of the EMB-relative
            // states, never touching the EMB's own segment.
            let moon_3 = file.state(301, 3, t).unwrap();
            let earth_3 = file.state(399, 3, t).unwrap();
            assert_eq!(moon_earth, (moon_3.0 - earth_3.0, moon_3.1 - earth_3.1));
            let earth_moon = file.state(399, 301, t).unwrap();
            assert_eq!(earth_moon, (-moon_earth.0, -moon_earth.1));
            // Sun relative to the Moon goes through the SSB.
            let sun_moon = file.state(10, 301, t).unwrap();
            assert_state(
                sun_moon,
                (sun.0 - emb.0 - moon_wrt_emb.0, sun.1 - emb.1 - moon_wrt_emb.1),
                3.0,
                "Sun wrt Moon",
            );
            // The barycentre: an empty chain, zero state; a body relative to itself: zero.
            let ssb = file.chain_to_ssb(0).unwrap();
            assert!(ssb.is_empty());
            assert_eq!(file.chain_coverage(&ssb), (f64::NEG_INFINITY, f64::INFINITY));
            assert_eq!(
                file.chain_state(&ssb, t).unwrap(),
                (Vector3::zeros(), Vector3::zeros())
            );
            assert_eq!(file.state(3, 3, t).unwrap(), (Vector3::zeros(), Vector3::zeros()));
            let earth = file.chain_to_ssb(399).unwrap();
            assert_eq!(
                file.state(399, 0, t).unwrap(),
                file.chain_state(&earth, t).unwrap()
            );
        }
    }

    #[test]
    fn a_chain_that_stops_short_of_the_barycentre_still_gives_relative_states() {
        let file = SpkFile::from_bytes(
            &build(ByteOrder::Little, &[segment(301, 399, 2, 0.0, INIT, 2)]),
            "moon_only.bsp",
        )
        .unwrap();
        let message = ephemeris_error(file.chain_to_ssb(301));
        assert!(message.contains("301 (Moon) -> 399 (Earth)"), "{message}");
        let state = file.state(301, 399, epoch(INIT, 1, 5.5)).unwrap();
        assert_state(state, expected(0.0, 1, 5.5), 1.0, "Moon wrt Earth only");
        let message = ephemeris_error(file.state(301, 0, epoch(INIT, 1, 5.5)));
        assert!(
            message.contains("no chain of segments connects them"),
            "{message}"
        );
    }

    #[test]
    fn unsupported_frames_and_types_are_listed_but_not_evaluated() {
        let mut other_frame = segment(1000, 0, 2, 0.0, INIT, 1);
        other_frame.frame = 17;
        let other_type = Written {
            target: 2000,
            center: 0,
            frame: 1,
            data_type: 9,
            start: INIT,
            end: INIT + DAY,
            words: vec![0.0; 10],
        };
        let file =
            SpkFile::from_bytes(&build(ByteOrder::Little, &[other_frame, other_type]), "odd.bsp").unwrap();
        assert_eq!(file.segments().len(), 2);
        assert_eq!(file.segments()[0].frame, 17);
        assert_eq!(file.segments()[1].data_type, 9);
        let t = epoch(INIT, 0, 0.0);
        let chain = file.chain_to_ssb(1000).unwrap();
        let message = ephemeris_error(file.chain_state(&chain, t));
        assert!(message.contains("frame 17"), "{message}");
        let chain = file.chain_to_ssb(2000).unwrap();
        let message = ephemeris_error(file.chain_state(&chain, t));
        assert!(message.contains("type 9"), "{message}");
    }

    #[test]
    fn a_chain_from_another_file_is_refused() {
        let big = SpkFile::from_bytes(
            &build(
                ByteOrder::Little,
                &[segment(3, 0, 2, 0.0, INIT, 1), segment(301, 3, 2, 0.0, INIT, 1)],
            ),
            "big.bsp",
        )
        .unwrap();
        let small = SpkFile::from_bytes(
            &build(ByteOrder::Little, &[segment(3, 0, 2, 0.0, INIT, 1)]),
            "small.bsp",
        )
        .unwrap();
        let chain = big.chain_to_ssb(301).unwrap();
        let message = ephemeris_error(small.chain_state(&chain, epoch(INIT, 0, 0.0)));
        assert!(message.contains("not built by 'small.bsp'"), "{message}");
    }

    #[test]
    fn chebyshev_sums_match_the_trigonometric_definition() {
        // T_k(cos θ) = cos kθ and T_k'(cos θ) = k sin kθ / sin θ, an independent definition.
        for &tau in &[-0.97, -0.5, -0.1, 0.0, 0.3, 0.77, 0.99] {
            let theta: f64 = f64::acos(tau);
            for degree in 0..=12 {
                // x = T_k, y = 1 + T_k/2 (or 1.5 T_0 for k = 0), z = −T_k.
                let n = degree + 1;
                let mut sets = vec![0.0; 3 * n];
                sets[degree] = 1.0;
                sets[n] += 1.0;
                sets[n + degree] += 0.5;
                sets[2 * n + degree] = -1.0;
                let k = degree as f64;
                let value = (k * theta).cos();
                let derivative = k * (k * theta).sin() / theta.sin();
                let (v, d) = chebyshev_axes_with_derivative(&sets, n, tau);
                assert_eq!(v, chebyshev_axes(&sets, n, tau));
                let wanted_value = Vector3::new(value, 1.0 + 0.5 * value, -value);
                let wanted_derivative = Vector3::new(derivative, 0.5 * derivative, -derivative);
                // |T_k| ≤ 1 and |T_k'| ≤ k²: the recurrence and the trigonometric reference
                // each lose about k² roundings (2.2e-16), so 1e-13·(1 + k²) bounds both.
                let tolerance = 1e-13 * (1.0 + k * k);
                assert!((v - wanted_value).abs().max() <= tolerance, "T_{degree}({tau})");
                assert!(
                    (d - wanted_derivative).abs().max() <= tolerance,
                    "T_{degree}'({tau})"
                );
            }
        }
        assert_eq!(chebyshev_axes(&[], 0, 0.5), Vector3::zeros());
        assert_eq!(
            chebyshev_axes_with_derivative(&[1.0, 2.0], 1, 0.5),
            (Vector3::zeros(), Vector3::zeros())
        );
    }

    // -----------------------------------------------------------------------------------------
    // Errors
    // -----------------------------------------------------------------------------------------

    fn good_file(order: ByteOrder) -> Vec<u8> {
        build(
            order,
            &[segment(3, 0, 2, 0.0, INIT, 3), segment(301, 3, 2, 40.0, INIT, 3)],
        )
    }

    #[test]
    fn a_missing_file_is_a_data_file_error_naming_it() {
        let path = Path::new("/nonexistent/dynbody/de999.bsp");
        let (named, reason) = data_file_error(SpkFile::load(path));
        assert_eq!(named, "/nonexistent/dynbody/de999.bsp");
        assert!(reason.contains("not found"), "{reason}");
    }

    #[test]
    fn a_file_on_disk_loads_like_its_bytes() {
        let bytes = good_file(ByteOrder::Big);
        let path = std::env::temp_dir().join(format!("dynbody_spk_test_{}.bsp", std::process::id()));
        std::fs::write(&path, &bytes).unwrap();
        let loaded = SpkFile::load(&path);
        std::fs::remove_file(&path).unwrap();
        let loaded = loaded.unwrap();
        assert_eq!(loaded.name(), path.display().to_string());
        let parsed = SpkFile::from_bytes(&bytes, "x").unwrap();
        assert_eq!(loaded.segments(), parsed.segments());
        assert_eq!(loaded.words, parsed.words);
    }

    #[test]
    fn truncated_files_are_refused() {
        let bytes = good_file(ByteOrder::Little);
        let data_end = FIRST_DATA_ADDRESS * WORD_BYTES + 100;
        for (length, rule) in [
            (1000, "shorter than the 1024-byte file record"),
            (1500, "truncated"),
            (data_end, "beyond the end of the file"),
        ] {
            let (path, reason) = data_file_error(SpkFile::from_bytes(&bytes[..length], "cut.bsp"));
            assert_eq!(path, "cut.bsp");
            assert!(reason.contains("truncated"), "{length}: {reason}");
            assert!(reason.contains(rule), "{length}: {reason}");
        }
    }

    #[test]
    fn a_wrong_identification_word_is_refused() {
        let bytes = build_with(
            ByteOrder::Little,
            b"DAF/PCK ",
            b"LTL-IEEE",
            &[segment(3, 0, 2, 0.0, INIT, 1)],
        );
        let (path, reason) = data_file_error(SpkFile::from_bytes(&bytes, "pck.bpc"));
        assert_eq!(path, "pck.bpc");
        assert!(reason.contains("identification word 'DAF/PCK '"), "{reason}");
        // The older identification word is accepted.
        let old = build_with(
            ByteOrder::Little,
            b"NAIF/DAF",
            b"LTL-IEEE",
            &[segment(3, 0, 2, 0.0, INIT, 1)],
        );
        assert_eq!(SpkFile::from_bytes(&old, "old.bsp").unwrap().segments().len(), 1);
    }

    #[test]
    fn an_unknown_byte_order_is_refused() {
        let bytes = build_with(
            ByteOrder::Little,
            b"DAF/SPK ",
            b"VAX-GFLT",
            &[segment(3, 0, 2, 0.0, INIT, 1)],
        );
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "vax.bsp"));
        assert!(
            reason.contains("'VAX-GFLT'") && reason.contains("LTL-IEEE"),
            "{reason}"
        );
    }

    #[test]
    fn a_damaged_ftp_string_is_refused() {
        let mut bytes = good_file(ByteOrder::Little);
        // A text-mode transfer turns the CR LF pair into a bare LF.
        bytes[FTP_VALIDATION_OFFSET + 11] = b'\n';
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "ftp.bsp"));
        assert!(reason.contains("FTP validation string"), "{reason}");
    }

    #[test]
    fn addresses_outside_the_file_are_refused() {
        for order in ORDERS {
            let mut bytes = good_file(order);
            patch_i32(&mut bytes, order, first_summary_integer(5), 1_000_000);
            let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "far.bsp"));
            assert!(
                reason.contains("ends at word 1000000, beyond the end of the file"),
                "{reason}"
            );
            let mut bytes = good_file(order);
            patch_i32(&mut bytes, order, first_summary_integer(4), 0);
            let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "zero.bsp"));
            assert!(reason.contains("not a valid word range"), "{reason}");
        }
    }

    #[test]
    fn inconsistent_directories_are_refused() {
        let order = ByteOrder::Little;
        let words = segment(3, 0, 2, 0.0, INIT, 3).words.len();
        let last = FIRST_DATA_ADDRESS + words - 1;
        // N one too many.
        let mut bytes = good_file(order);
        patch_word(&mut bytes, order, last, 4.0);
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "n.bsp"));
        assert!(
            reason.contains("RSIZE × N + 4 = 14 × 4 + 4 = 60 words, but the segment has 46"),
            "{reason}"
        );
        // RSIZE that does not split into three components.
        let mut bytes = good_file(order);
        patch_word(&mut bytes, order, last - 1, 15.0);
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "rsize.bsp"));
        assert!(reason.contains("not a multiple of the 3 components"), "{reason}");
        // N not an integer.
        let mut bytes = good_file(order);
        patch_word(&mut bytes, order, last, 2.5);
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "half.bsp"));
        assert!(reason.contains(" N is 2.5"), "{reason}");
        // INTLEN zero.
        let mut bytes = good_file(order);
        patch_word(&mut bytes, order, last - 2, 0.0);
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "intlen.bsp"));
        assert!(reason.contains("INTLEN > 0"), "{reason}");
        // A summary span beyond the records.
        let mut bytes = good_file(order);
        patch_word(
            &mut bytes,
            order,
            (RECORD_BYTES / WORD_BYTES) + 5,
            INIT + 4.0 * DAY,
        );
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "span.bsp"));
        assert!(reason.contains("reaches outside the records' span"), "{reason}");
    }

    #[test]
    fn item7_summaries_naming_the_same_words_share_one_copy() {
        // A type 9 summary (listed, not evaluated) and a type 2 summary name the same words:
        // they are copied once, with the type 2 directory, whichever comes first.
        let evaluated = segment(1000, 0, 2, 0.0, INIT, 3);
        let listed = Written {
            target: 2000,
            data_type: 9,
            ..evaluated.clone()
        };
        for written in [
            vec![listed.clone(), evaluated.clone()],
            vec![evaluated.clone(), listed.clone()],
        ] {
            let mut bytes = build(ByteOrder::Little, &written);
            // Point the second summary at the first one's words.
            for integer in [4, 5] {
                let first = first_summary_integer(integer);
                let value = i32::from_le_bytes(bytes[first..first + 4].try_into().unwrap());
                patch_i32(
                    &mut bytes,
                    ByteOrder::Little,
                    first + SUMMARY_WORDS * WORD_BYTES,
                    value,
                );
            }
            let file = SpkFile::from_bytes(&bytes, "shared.bsp").unwrap();
            assert_eq!(file.segments().len(), 2);
            assert_eq!(
                file.words.len(),
                evaluated.words.len() - CHEBYSHEV_DIRECTORY_WORDS
            );
            let chain = file.chain_to_ssb(1000).unwrap();
            let state = file.chain_state(&chain, epoch(INIT, 1, 100.0)).unwrap();
            assert_state(state, expected(0.0, 1, 100.0), 1.0, "shared words");
        }
    }

    #[test]
    fn item7_directory_limits() {
        // Degree 51 (52 coefficients per component) is above MAX_CHEBYSHEV_DEGREE.
        let coefficients = MAX_CHEBYSHEV_DEGREE + 2;
        let record_size = 2 + 3 * coefficients;
        let mut words = vec![INIT + RADIUS, RADIUS];
        words.extend(std::iter::repeat_n(1.0, 3 * coefficients));
        words.extend([INIT, DAY, record_size as f64, 1.0]);
        let high = Written {
            target: 1000,
            center: 0,
            frame: J2000_FRAME,
            data_type: 2,
            start: INIT,
            end: INIT + DAY,
            words,
        };
        let (_, reason) = data_file_error(SpkFile::from_bytes(&build(ByteOrder::Big, &[high]), "high.bsp"));
        assert!(
            reason.contains(
                "52 Chebyshev coefficients per component (degree 51), above the accepted degree 50"
            ),
            "{reason}"
        );
        // INIT + N × INTLEN overflows.
        let mut huge = segment(1000, 0, 2, 0.0, INIT, 3);
        let directory = huge.words.len() - 4;
        huge.words[directory + 1] = f64::MAX;
        let (_, reason) = data_file_error(SpkFile::from_bytes(
            &build(ByteOrder::Little, &[huge]),
            "huge.bsp",
        ));
        assert!(
            reason.contains("INIT + N × INTLEN = 100000000 + 3 × 1.7976931348623157e308 is not finite"),
            "{reason}"
        );
        // FWARD beyond the file.
        let mut bytes = good_file(ByteOrder::Little);
        patch_i32(&mut bytes, ByteOrder::Little, 76, 99);
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "fward.bsp"));
        assert!(
            reason.contains("truncated or bad link: file record: FWARD = 99 names summary record 99, but the file has records 1 to 4"),
            "{reason}"
        );
    }

    #[test]
    fn non_finite_numbers_are_refused() {
        for (value, word) in [(f64::NAN, 5), (f64::INFINITY, 20), (f64::NEG_INFINITY, 1)] {
            let mut bytes = good_file(ByteOrder::Big);
            patch_word(&mut bytes, ByteOrder::Big, FIRST_DATA_ADDRESS + word - 1, value);
            let (path, reason) = data_file_error(SpkFile::from_bytes(&bytes, "nan.bsp"));
            assert_eq!(path, "nan.bsp");
            assert!(reason.contains("not a finite number"), "{reason}");
            assert!(
                reason.contains(&format!("word {}", FIRST_DATA_ADDRESS + word - 1)),
                "{reason}"
            );
        }
        // A non-positive RADIUS (word 2 of a record) is refused too.
        let mut bytes = good_file(ByteOrder::Big);
        patch_word(&mut bytes, ByteOrder::Big, FIRST_DATA_ADDRESS + 1, 0.0);
        let (_, reason) = data_file_error(SpkFile::from_bytes(&bytes, "radius.bsp"));
        assert!(reason.contains("RADIUS = 0"), "{reason}");
    }

    #[test]
    fn unknown_bodies_are_named_with_the_file_and_its_bodies() {
        let file = SpkFile::from_bytes(&good_file(ByteOrder::Little), "two_bodies.bsp").unwrap();
        for message in [
            ephemeris_error(file.chain_to_ssb(499)),
            ephemeris_error(file.state(499, 3, TdbSeconds::new(INIT))),
            ephemeris_error(file.state(3, 499, TdbSeconds::new(INIT))),
        ] {
            assert!(message.contains("499 (Mars)"), "{message}");
            assert!(message.contains("two_bodies.bsp"), "{message}");
            assert!(
                message.contains("0 (Solar system barycenter), 3 (Earth-Moon barycenter), 301 (Moon)"),
                "{message}"
            );
        }
    }

    #[test]
    fn epochs_outside_the_coverage_are_refused() {
        let file = SpkFile::from_bytes(&good_file(ByteOrder::Little), "span.bsp").unwrap();
        let moon = file.chain_to_ssb(301).unwrap();
        let (start, end) = file.chain_coverage(&moon);
        assert_eq!((start, end), (INIT, INIT + 3.0 * DAY));
        for t in [
            TdbSeconds::from_parts(start - 1.0, 0.999_999),
            TdbSeconds::from_parts(end, 1e-6),
            TdbSeconds::new(-4.0e9),
        ] {
            let message = ephemeris_error(file.chain_state(&moon, t));
            assert!(message.contains("301 (Moon)"), "{message}");
            assert!(message.contains("span.bsp"), "{message}");
            assert!(
                message.contains(&format!("at {} s TDB", t.to_seconds())),
                "{message}"
            );
            assert!(
                message.contains(&format!("[{start}, {end}] s TDB past J2000")),
                "{message}"
            );
            assert!(
                message.contains("2003-03-03"),
                "calendar date of the span: {message}"
            );
        }
        let message = ephemeris_error(file.chain_state(&moon, TdbSeconds::new(f64::NAN)));
        assert!(message.contains("not finite"), "{message}");
        // Exactly at both ends is inside.
        assert!(file.chain_state(&moon, TdbSeconds::new(start)).is_ok());
        assert!(file.chain_state(&moon, TdbSeconds::new(end)).is_ok());
    }

    // -----------------------------------------------------------------------------------------
    // Time and names
    // -----------------------------------------------------------------------------------------

    #[test]
    fn tdb_seconds_split_and_normalize() {
        let t = TdbSeconds::new(1.75e9 + 0.125);
        assert_eq!((t.whole, t.fraction), (1.75e9, 0.125));
        assert_eq!(t.to_seconds(), 1.75e9 + 0.125);
        let t = TdbSeconds::from_parts(10.5, 0.75);
        assert_eq!((t.whole, t.fraction), (11.0, 0.25));
        let t = TdbSeconds::from_parts(-3.25, 0.5);
        assert_eq!((t.whole, t.fraction), (-3.0, 0.25));
        let t = TdbSeconds::from_parts(7.0, -2.5);
        assert_eq!((t.whole, t.fraction), (5.0, -0.5));
        // Adding a nanosecond at 1e9 s keeps it: the integer part of dt goes to `whole`.
        let t = TdbSeconds::new(1.0e9).plus_seconds(86_400.000_000_001);
        assert_eq!(t.whole, 1.0e9 + 86_400.0);
        // dt itself is stored with a spacing of 1.5e-11 s near 86400 s, hence 2e-11 s.
        assert!((t.fraction - 1e-9).abs() < 2e-11, "{}", t.fraction);
        let t = TdbSeconds::from_parts(100.0, 0.75).plus_seconds(-0.5);
        assert_eq!((t.whole, t.fraction), (100.0, 0.25));
    }

    #[test]
    fn tdb_seconds_from_hifitime_epochs_are_exact() {
        let j2000 = Epoch::from_gregorian(2000, 1, 1, 12, 0, 0, 0, TimeScale::TDB);
        assert_eq!(TdbSeconds::from_epoch(&j2000), TdbSeconds::from_parts(0.0, 0.0));
        let later = Epoch::from_tdb_duration(Duration::from_total_nanoseconds(1_234_567_890_123_456_789));
        let t = TdbSeconds::from_epoch(&later);
        assert_eq!(t.whole, 1_234_567_890.0);
        // 0.123456789 s as the nearest double of the integer nanoseconds / 1e9.
        assert_eq!(t.fraction, 123_456_789.0 / 1e9);
        let earlier = Epoch::from_tdb_duration(Duration::from_total_nanoseconds(-1_500_000_000));
        assert_eq!(
            TdbSeconds::from_epoch(&earlier),
            TdbSeconds::from_parts(-1.0, -0.5)
        );
        // The same instant given in another time scale gives the same TDB seconds.
        let tt = j2000.to_time_scale(TimeScale::TT);
        let t = TdbSeconds::from_epoch(&tt);
        // hifitime's TDB ↔ TT conversion is iterated to below a nanosecond: 1e-9 s.
        assert!(t.to_seconds().abs() < 1e-9, "{t:?}");
    }

    #[test]
    fn naif_names_and_ids() {
        for (name, id) in [
            ("SSB", 0),
            ("solar system barycenter", 0),
            ("Solar_System_Barycentre", 0),
            ("Mercury barycenter", 1),
            ("pluto BARYCENTER", 9),
            ("EMBary", 3),
            ("EMB", 3),
            ("Earth-Moon barycenter", 3),
            ("earth moon barycentre", 3),
            ("Sun", 10),
            ("mercury", 199),
            ("Venus", 299),
            ("EARTH", 399),
            ("Moon", 301),
            ("Mars", 499),
            ("Jupiter", 599),
            ("Saturn", 699),
            ("Uranus", 799),
            ("Neptune", 899),
            ("Pluto", 999),
        ] {
            assert_eq!(naif_id(name), Some(id), "{name}");
        }
        assert_eq!(naif_id("Vulcan"), None);
        assert_eq!(naif_id(""), None);
        for (id, name) in NAIF_NAMES {
            assert_eq!(naif_name(id), Some(name));
            assert_eq!(naif_id(name), Some(id), "{name}");
        }
        assert_eq!(naif_name(42), None);
    }

    // -----------------------------------------------------------------------------------------
    // The real DE421 file
    // -----------------------------------------------------------------------------------------

    #[test]
    fn de421_basic_facts() {
        // DE421 is a fixed file (JPL does not revise it), so the facts below hold for every
        // release of the package that ships it. A missing file fails: a skip would hide them.
        let Some(path) = std::env::var_os("DYNBODY_DE421") else {
            panic!(
                "DYNBODY_DE421 is not set: point it at de421.bsp of the PyPI package skyfield-data \
                 (pip install skyfield-data; `make test` sets it)"
            )
        };
        let file = SpkFile::load(Path::new(&path)).unwrap();
        let bodies = file.bodies();
        for id in (0..=10).chain([199, 299, 301, 399, 499]) {
            assert!(bodies.contains(&id), "{id} missing from {bodies:?}");
        }
        let moon = file.chain_to_ssb(301).unwrap();
        assert_eq!(moon.pairs().collect::<Vec<_>>(), vec![(301, 3), (3, 0)]);
        // Coverage 1899-07-29 to 2053-10-09 (TDB midnights), to within a day.
        let (start, end) = file.chain_coverage(&moon);
        let day_of = |year, month, day| {
            TdbSeconds::from_epoch(&Epoch::from_gregorian(
                year,
                month,
                day,
                0,
                0,
                0,
                0,
                TimeScale::TDB,
            ))
            .to_seconds()
        };
        assert!((start - day_of(1899, 7, 29)).abs() <= DAY, "start {start}");
        assert!((end - day_of(2053, 10, 9)).abs() <= DAY, "end {end}");
        assert!(file.chain_state(&moon, TdbSeconds::new(end + 1.0)).is_err());
        assert!(file.chain_state(&moon, TdbSeconds::new(start - 1.0)).is_err());

        let j2000 = TdbSeconds::new(0.0);
        let (moon_earth, _) = file.state(301, 399, j2000).unwrap();
        let distance = moon_earth.norm();
        assert!((356_000e3..407_000e3).contains(&distance), "{distance} m");

        // The EMB is the mass-weighted mean: μ_E r_E + μ_M r_M = 0 with μ_E/μ_M = 81.30056907419062
        // (DE421's Earth/Moon mass ratio); the file's vectors obey it to rounding, so 1e-6
        // relative is a loose check that the two segments are read consistently.
        let ratio = 81.300_569_074_190_62;
        for seconds in [-3.0e9, 0.0, 1.0e9, 1.6e9] {
            let t = TdbSeconds::new(seconds);
            let earth = file.state(399, 3, t).unwrap();
            let moon_emb = file.state(301, 3, t).unwrap();
            let position = earth.0 * ratio + moon_emb.0;
            let velocity = earth.1 * ratio + moon_emb.1;
            assert!(
                position.norm() <= 1e-6 * moon_emb.0.norm(),
                "{seconds}: {position:?}"
            );
            assert!(
                velocity.norm() <= 1e-6 * moon_emb.1.norm(),
                "{seconds}: {velocity:?}"
            );
        }

        // Reference states at 1e9 s TDB past J2000 from Python jplephem 2.x (positions km,
        // velocities km/s), evaluated with the epoch split as 2451545 + 11574 days plus
        // 6400 s so that its own time argument loses nothing. The two readers agree to one
        // double spacing at 1.5e8 km (3e-5 m) and 1e-9 m/s; 1 mm and 1e-6 m/s are the
        // agreement asked of this reader.
        let t = TdbSeconds::new(1.0e9);
        for (target, center, position_km, velocity_km_s) in [
            (
                301,
                399,
                [
                    27_291.124_959_078_38,
                    376_419.656_890_870_3,
                    140_717.767_192_986_04,
                ],
                [
                    -0.963_760_532_215_040_4,
                    0.110_085_628_229_282_6,
                    -0.030_270_603_511_958_837,
                ],
            ),
            (
                399,
                0,
                [
                    146_036_505.703_246_15,
                    -32_675_858.160_048_924,
                    -14_150_143.841_280_619,
                ],
                [
                    6.594_034_442_753_885,
                    26.442_493_838_879_9,
                    11.463_054_864_627_928,
                ],
            ),
        ] {
            let (position, velocity) = file.state(target, center, t).unwrap();
            let position_error = (position - Vector3::from(position_km) * 1000.0).norm();
            let velocity_error = (velocity - Vector3::from(velocity_km_s) * 1000.0).norm();
            assert!(
                position_error <= 1e-3,
                "{target} wrt {center}: {position_error} m"
            );
            assert!(
                velocity_error <= 1e-6,
                "{target} wrt {center}: {velocity_error} m/s"
            );
        }
    }
}
