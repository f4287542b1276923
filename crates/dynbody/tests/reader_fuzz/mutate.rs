//! The mutators: structure-aware damage to DAF/SPK bytes, and line- and column-aware damage
//! to text tables. Each returns a new input; the seed is never changed.

use crate::rng::Rng;
use crate::spk_writer::{Order, RECORD, SUMMARIES_PER_RECORD, WORD};

/// Doubles that break readers: zeros, signs, NaN and infinities, the extremes, subnormals,
/// numbers just past integer precision, and small integers that are record numbers or
/// counts in small files.
const INTERESTING_F64: [f64; 22] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    5e-324,
    1e20,
    9_007_199_254_740_993.0,
    2.0,
    3.0,
    4.0,
    25.0,
    26.0,
    1e9,
    4_294_967_296.0,
    -3.0e9,
];

const INTERESTING_I32: [i32; 12] = [0, 1, -1, 2, 3, 4, 7, 128, i32::MAX, i32::MIN, 1_000_000, 65_536];

const INTERESTING_U8: [u8; 10] = [0x00, 0xff, 0x7f, 0x80, b' ', b'\n', b'\r', 0x01, 0xfe, b'A'];

/// What the mutator knows of a (possibly damaged) DAF file: its byte order and the byte
/// offsets of the summary records reachable from FWARD (at most a few, loops cut).
struct DafView {
    order: Order,
    summary_records: Vec<usize>,
    /// (begin, finish) word addresses named by those records' summaries.
    segments: Vec<(usize, usize)>,
}

fn view(bytes: &[u8]) -> DafView {
    let order = Order::of_file(bytes).unwrap_or(Order::Little);
    let i32_at = |offset: usize| -> Option<i32> {
        Some(order.i32_from(bytes.get(offset..offset + 4)?.try_into().ok()?))
    };
    let f64_at = |offset: usize| -> Option<f64> {
        Some(order.f64_from(bytes.get(offset..offset + 8)?.try_into().ok()?))
    };
    let mut summary_records = Vec::new();
    let mut segments = Vec::new();
    let mut record = i32_at(76).unwrap_or(0) as i64;
    while record >= 2 && summary_records.len() < 8 {
        let base = (record as usize - 1) * RECORD;
        if base + RECORD > bytes.len() || summary_records.contains(&base) {
            break;
        }
        summary_records.push(base);
        let count = f64_at(base + 16).unwrap_or(0.0);
        let count = if (0.0..=25.0).contains(&count) {
            count as usize
        } else {
            0
        };
        for summary in 0..count {
            let offset = base + 24 + 40 * summary;
            if let (Some(begin), Some(finish)) = (i32_at(offset + 32), i32_at(offset + 36)) {
                if begin >= 1 && finish >= begin {
                    segments.push((begin as usize, finish as usize));
                }
            }
        }
        let next = f64_at(base).unwrap_or(0.0);
        record = if next.is_finite() && (0.0..1e7).contains(&next) {
            next as i64
        } else {
            0
        };
    }
    DafView {
        order,
        summary_records,
        segments,
    }
}

fn put(bytes: &mut [u8], offset: usize, raw: &[u8]) {
    if let Some(slot) = bytes.get_mut(offset..offset + raw.len()) {
        slot.copy_from_slice(raw);
    }
}

fn interesting_f64(rng: &mut Rng, bytes: &[u8], around: Option<usize>) -> f64 {
    let records = bytes.len().div_ceil(RECORD) as f64;
    match rng.below(5) {
        0 | 1 => *rng.pick(&INTERESTING_F64),
        2 => *rng.pick(&[records, records + 1.0, records - 1.0, (bytes.len() / WORD) as f64]),
        3 => around.map_or(1.0, |base| {
            (base / RECORD + 1) as f64 + *rng.pick(&[0.0, 2.0, -2.0, 1.0])
        }),
        _ => (rng.unit() - 0.5) * 10f64.powi(rng.between(0, 12) as i32),
    }
}

fn interesting_i32(rng: &mut Rng, bytes: &[u8], view: &DafView) -> i32 {
    let words = (bytes.len() / WORD) as i32;
    match rng.below(4) {
        0 | 1 => *rng.pick(&INTERESTING_I32),
        2 => *rng.pick(&[
            words,
            words + 1,
            words - 1,
            words - 4,
            (bytes.len() / RECORD) as i32,
        ]),
        _ => match view.segments.get(rng.below(view.segments.len().max(1))) {
            Some(&(begin, finish)) => {
                *rng.pick(&[begin as i32, finish as i32, finish as i32 + 1, begin as i32 - 1])
            }
            None => rng.below(1000) as i32,
        },
    }
}

/// Appends `copies` copies of `template` (a summary record) as new records, each one's
/// NEXT naming the following copy (the last's 0), and links the record at byte `base` to
/// the first copy.
fn append_chain(bytes: &mut Vec<u8>, order: Order, base: usize, template: &[u8], copies: usize) {
    let first = bytes.len().div_ceil(RECORD) + 1;
    bytes.resize((first - 1) * RECORD, 0);
    put(bytes, base, &order.f64_bytes(first as f64));
    for copy in 0..copies {
        let mut block = template.to_vec();
        let next = if copy + 1 < copies {
            (first + copy + 1) as f64
        } else {
            0.0
        };
        block[..8].copy_from_slice(&order.f64_bytes(next));
        bytes.extend_from_slice(&block);
    }
}

/// One structure-aware mutation of a DAF/SPK file.
fn mutate_daf_once(rng: &mut Rng, bytes: &mut Vec<u8>) {
    if bytes.is_empty() {
        bytes.extend_from_slice(b"DAF/SPK ");
        return;
    }
    let view = view(bytes);
    let order = view.order;
    let records = bytes.len().div_ceil(RECORD);
    let summary = view
        .summary_records
        .get(rng.below(view.summary_records.len().max(1)))
        .copied();
    match rng.below(16) {
        // A bit flip, mostly in the structure records.
        0 | 1 => {
            let span = if rng.chance(3, 4) {
                bytes.len().min(4 * RECORD)
            } else {
                bytes.len()
            };
            let at = rng.below(span);
            bytes[at] ^= 1 << rng.below(8);
        }
        // A byte overwritten.
        2 => {
            let span = bytes.len().min(4 * RECORD);
            let at = rng.below(span);
            bytes[at] = *rng.pick(&INTERESTING_U8);
        }
        // An integer of the file record (ND, NI, FWARD, BWARD, FREE) or of a summary.
        3 | 4 => {
            let value = interesting_i32(rng, bytes, &view);
            let offset = match summary {
                Some(base) if rng.chance(3, 4) => {
                    base + 24 + 40 * rng.below(SUMMARIES_PER_RECORD) + 16 + 4 * rng.below(6)
                }
                _ => *rng.pick(&[8, 12, 76, 80, 84]),
            };
            put(bytes, offset, &order.i32_bytes(value));
        }
        // A control word of a summary record (NEXT, PREV, NSUM) or a summary's epoch.
        5 | 6 => {
            let value = interesting_f64(rng, bytes, summary);
            let offset = match summary {
                Some(base) if rng.chance(2, 3) => base + WORD * rng.below(3),
                Some(base) => base + 24 + 40 * rng.below(SUMMARIES_PER_RECORD) + WORD * rng.below(2),
                None => WORD * rng.below(bytes.len() / WORD + 1),
            };
            put(bytes, offset, &order.f64_bytes(value));
        }
        // A directory word (INIT, INTLEN, RSIZE, N) or a record's MID, RADIUS or coefficient.
        7 | 8 => {
            let value = interesting_f64(rng, bytes, None);
            if let Some(&(begin, finish)) = view.segments.get(rng.below(view.segments.len().max(1))) {
                let address = match rng.below(3) {
                    0 => finish.saturating_sub(rng.below(4)),
                    1 => begin + rng.below(2),
                    _ => begin + rng.below(finish - begin + 1),
                };
                put(bytes, (address.max(1) - 1) * WORD, &order.f64_bytes(value));
            }
        }
        // NEXT pointing to the record itself, to the first summary record, or back.
        9 => {
            if let Some(base) = summary {
                let itself = (base / RECORD + 1) as f64;
                let first = view.summary_records[0] / RECORD + 1;
                let target = *rng.pick(&[itself, first as f64, itself - 2.0, 1.0]);
                put(bytes, base, &order.f64_bytes(target));
            }
        }
        // Truncation.
        10 => {
            let length = match rng.below(3) {
                0 => rng.below(bytes.len()),
                1 => RECORD * rng.below(records),
                _ => bytes.len() - rng.between(1, 16).min(bytes.len()),
            };
            bytes.truncate(length);
        }
        // A record duplicated over another, inserted, or two records swapped (shuffled
        // summary records among them).
        11 => {
            let from = rng.below(records);
            let to = match summary {
                Some(base) if rng.chance(1, 2) => base / RECORD,
                _ => rng.below(records),
            };
            let copy: Vec<u8> = bytes
                .get(from * RECORD..((from + 1) * RECORD).min(bytes.len()))
                .unwrap_or(&[])
                .to_vec();
            match rng.below(3) {
                0 => {
                    let room = bytes.len().saturating_sub(to * RECORD);
                    put(bytes, to * RECORD, &copy[..copy.len().min(room)]);
                }
                1 => {
                    let at = (to * RECORD).min(bytes.len());
                    bytes.splice(at..at, copy);
                }
                _ => {
                    let other: Vec<u8> = bytes
                        .get(to * RECORD..((to + 1) * RECORD).min(bytes.len()))
                        .unwrap_or(&[])
                        .to_vec();
                    if other.len() == copy.len() {
                        put(bytes, to * RECORD, &copy);
                        put(bytes, from * RECORD, &other);
                    }
                }
            }
        }
        // Every summary names the first segment, and the summary record is chained to
        // copies of itself: the "all summaries name one segment" file.
        12 => {
            if let Some(base) = summary {
                let first_summary: Vec<u8> = bytes[base + 24..base + 64].to_vec();
                put(bytes, base + 16, &order.f64_bytes(SUMMARIES_PER_RECORD as f64));
                for k in 1..SUMMARIES_PER_RECORD {
                    put(bytes, base + 24 + 40 * k, &first_summary);
                }
                let copies = rng.between(1, 40);
                let template: Vec<u8> = bytes[base..base + RECORD].to_vec();
                append_chain(bytes, order, base, &template, copies);
            }
        }
        // A long chain of summary records (copies of one).
        13 => {
            if let Some(base) = summary {
                let template: Vec<u8> = bytes[base..base + RECORD].to_vec();
                let copies = rng.between(2, 60);
                append_chain(bytes, order, base, &template, copies);
            }
        }
        // A range of bytes copied over another (words shifted out of alignment too).
        14 => {
            let length = rng.between(1, 64).min(bytes.len());
            let from = rng.below(bytes.len() - length + 1);
            let to = rng.below(bytes.len() - length + 1);
            let copy = bytes[from..from + length].to_vec();
            put(bytes, to, &copy);
        }
        // Bytes appended.
        _ => {
            let extra = rng.between(1, 2 * RECORD);
            let fill = *rng.pick(&[0u8, 0xff, b' ']);
            bytes.extend(std::iter::repeat_n(fill, extra));
        }
    }
}

/// One to four stacked structure-aware mutations of a DAF/SPK file.
pub fn mutate_daf(rng: &mut Rng, seed: &[u8]) -> Vec<u8> {
    let mut bytes = seed.to_vec();
    let count = 1 + (rng.below(8).trailing_zeros() as usize).min(3);
    for _ in 0..count {
        mutate_daf_once(rng, &mut bytes);
    }
    bytes
}

/// Tokens that break number parsers: non-finite spellings, overflow, underflow, huge
/// integers, signs and dots alone, Fortran exponents, hexadecimal, empty.
const INTERESTING_TOKENS: [&str; 26] = [
    "NaN",
    "nan",
    "inf",
    "-inf",
    "Infinity",
    "1e999",
    "-1e999",
    "1D+400",
    "1e308",
    "1e-400",
    "0",
    "-0",
    "99999999999999999999",
    "18446744073709551616",
    "4294967296",
    "1000000000",
    "65",
    "64",
    "-1",
    "+",
    ".",
    "-",
    "0x10",
    "1.0D-06",
    "",
    "1e5",
];

/// Whole-line replacements: ICGEM header keys with absurd values, a time-variable row, a
/// row of a huge degree, and lines that are not text.
const INTERESTING_LINES: [&str; 12] = [
    "max_degree 1000000000",
    "max_degree 18446744073709551615",
    "gfc 1000000000 0 1.0 0.0 0 0",
    "gfc 64 64 1.0 0.0",
    "gfct 2 0 1.0 0.0 0 0 20000101",
    "begin_of_head",
    "end_of_head",
    "norm unnormalized",
    "# mu = nan m^3/s^2",
    "# reference radius = -1 m",
    "\u{0}\u{0}\u{0}",
    "                                                                                                                              ",
];

/// Line starts (byte offsets) and ends (excluding the `\n`).
fn lines(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut start = 0;
    for (index, &byte) in bytes.iter().enumerate() {
        if byte == b'\n' {
            spans.push((start, index));
            start = index + 1;
        }
    }
    if start < bytes.len() {
        spans.push((start, bytes.len()));
    }
    spans
}

/// The byte ranges of the whitespace-separated tokens of `bytes[start..end]`.
fn tokens(bytes: &[u8], start: usize, end: usize) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut at = start;
    while at < end {
        while at < end && bytes[at].is_ascii_whitespace() {
            at += 1;
        }
        let first = at;
        while at < end && !bytes[at].is_ascii_whitespace() {
            at += 1;
        }
        if first < at {
            spans.push((first, at));
        }
    }
    spans
}

/// One line- or column-aware mutation of a text table.
fn mutate_text_once(rng: &mut Rng, bytes: &mut Vec<u8>, donors: &[&[u8]]) {
    let spans = lines(bytes);
    if spans.is_empty() {
        bytes.extend_from_slice(rng.pick(&INTERESTING_LINES).as_bytes());
        return;
    }
    let (start, end) = *rng.pick(&spans);
    match rng.below(14) {
        // A bit flip or a byte overwritten (non-UTF-8 bytes and control characters included).
        0 | 1 => {
            let at = rng.below(bytes.len());
            if rng.chance(1, 2) {
                bytes[at] ^= 1 << rng.below(8);
            } else {
                bytes[at] = *rng.pick(&[0xff, 0xc3, 0x80, 0x00, b'\r', b'\t', b'-', b'.', b'e', b'D']);
            }
        }
        // A digit replaced.
        2 | 3 => {
            let digits: Vec<usize> = (start..end).filter(|&i| bytes[i].is_ascii_digit()).collect();
            if !digits.is_empty() {
                let at = *rng.pick(&digits);
                bytes[at] = *rng.pick(b"0123456789-+.eE xD9");
            }
        }
        // A field widened or narrowed: characters inserted or deleted inside a line, which
        // shifts the columns after them.
        4 => {
            let at = rng.between(start, end);
            let count = rng.between(1, 6);
            if rng.chance(1, 2) {
                let fill = *rng.pick(b" 90.");
                bytes.splice(at..at, std::iter::repeat_n(fill, count));
            } else {
                let stop = (at + count).min(end);
                bytes.drain(at..stop);
            }
        }
        // A token replaced by an interesting one.
        5 | 6 => {
            let found = tokens(bytes, start, end);
            if !found.is_empty() {
                let (first, last) = *rng.pick(&found);
                let token = rng.pick(&INTERESTING_TOKENS).as_bytes().to_vec();
                let token = if rng.chance(1, 2) && token.len() < last - first {
                    // Right-justified in the same width, as in a fixed-column file.
                    let mut padded = vec![b' '; last - first - token.len()];
                    padded.extend_from_slice(&token);
                    padded
                } else {
                    token
                };
                bytes.splice(first..last, token);
            }
        }
        // A line truncated at a random column.
        7 => {
            let cut = rng.between(start, end);
            bytes.drain(cut..end);
        }
        // A line deleted or duplicated (possibly many times), or two lines swapped.
        8 | 9 => {
            let line: Vec<u8> = bytes[start..end].to_vec();
            match rng.below(4) {
                0 => {
                    let stop = (end + 1).min(bytes.len());
                    bytes.drain(start..stop);
                }
                1 => {
                    let copies = *rng.pick(&[1usize, 2, 50, 400]);
                    let mut block = Vec::new();
                    for _ in 0..copies {
                        block.extend_from_slice(&line);
                        block.push(b'\n');
                    }
                    bytes.splice(start..start, block);
                }
                _ => {
                    let (other_start, other_end) = *rng.pick(&spans);
                    if other_end <= start {
                        let other: Vec<u8> = bytes[other_start..other_end].to_vec();
                        bytes.splice(start..end, other);
                        bytes.splice(other_start..other_end, line);
                    }
                }
            }
        }
        // A line from another seed, or an interesting line, inserted.
        10 => {
            let mut line = if rng.chance(1, 2) && !donors.is_empty() {
                let donor = *rng.pick(donors);
                let donor_lines = lines(donor);
                match donor_lines.get(rng.below(donor_lines.len().max(1))) {
                    Some(&(a, b)) => donor[a..b].to_vec(),
                    None => Vec::new(),
                }
            } else {
                rng.pick(&INTERESTING_LINES).as_bytes().to_vec()
            };
            line.push(b'\n');
            bytes.splice(start..start, line);
        }
        // The file truncated.
        11 => {
            let cut = rng.below(bytes.len());
            bytes.truncate(cut);
        }
        // Line ends changed to CR LF, or tabs for spaces, in one line.
        12 => {
            if rng.chance(1, 2) {
                bytes.insert(end, b'\r');
            } else {
                for byte in &mut bytes[start..end] {
                    if *byte == b' ' && rng.chance(1, 4) {
                        *byte = b'\t';
                    }
                }
            }
        }
        // A range copied over another.
        _ => {
            let length = rng.between(1, 32).min(bytes.len());
            let from = rng.below(bytes.len() - length + 1);
            let to = rng.below(bytes.len() - length + 1);
            let copy = bytes[from..from + length].to_vec();
            bytes[to..to + length].copy_from_slice(&copy);
        }
    }
}

/// One to four stacked mutations of a text table; `donors` supply lines to insert.
pub fn mutate_text(rng: &mut Rng, seed: &[u8], donors: &[&[u8]]) -> Vec<u8> {
    let mut bytes = seed.to_vec();
    let count = 1 + (rng.below(8).trailing_zeros() as usize).min(3);
    for _ in 0..count {
        mutate_text_once(rng, &mut bytes, donors);
    }
    bytes
}
