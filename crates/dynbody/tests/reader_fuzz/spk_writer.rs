//! A tiny DAF/SPK writer for the fuzz seeds, written from NAIF's DAF and SPK Required
//! Reading independently of the reader under test: a file record, comment records, linked
//! summary records each followed by a name record, then the segments' data (type 2 or 3
//! Chebyshev records and their 4-word directory).

pub const RECORD: usize = 1024;
pub const WORD: usize = 8;
pub const WORDS_PER_RECORD: usize = RECORD / WORD;
/// Summaries in a full SPK summary record: (128 − 3 control words) / 5 words.
pub const SUMMARIES_PER_RECORD: usize = 25;
/// The FTP validation string of NAIF's writers (byte 699 of the file record).
pub const FTP: &[u8] = b"FTPSTR:\r:\n:\r\n:\r\x00:\x81:\x10\xce:ENDFTP";

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    Little,
    Big,
}

impl Order {
    pub fn f64_bytes(self, value: f64) -> [u8; 8] {
        match self {
            Order::Little => value.to_le_bytes(),
            Order::Big => value.to_be_bytes(),
        }
    }

    pub fn i32_bytes(self, value: i32) -> [u8; 4] {
        match self {
            Order::Little => value.to_le_bytes(),
            Order::Big => value.to_be_bytes(),
        }
    }

    pub fn f64_from(self, raw: [u8; 8]) -> f64 {
        match self {
            Order::Little => f64::from_le_bytes(raw),
            Order::Big => f64::from_be_bytes(raw),
        }
    }

    pub fn i32_from(self, raw: [u8; 4]) -> i32 {
        match self {
            Order::Little => i32::from_le_bytes(raw),
            Order::Big => i32::from_be_bytes(raw),
        }
    }

    /// The byte order named by a file record's LOCFMT, if it is one of the two.
    pub fn of_file(bytes: &[u8]) -> Option<Order> {
        match bytes.get(88..96)? {
            b"LTL-IEEE" => Some(Order::Little),
            b"BIG-IEEE" => Some(Order::Big),
            _ => None,
        }
    }
}

/// A segment to write: its summary and its data words (records, then the directory).
#[derive(Debug, Clone)]
pub struct Segment {
    pub target: i32,
    pub center: i32,
    pub frame: i32,
    pub data_type: i32,
    pub start: f64,
    pub end: f64,
    pub words: Vec<f64>,
}

/// A type 2 (`data_type` 2) or 3 segment of `records` records of `interval` seconds from
/// `init`, with `coefficients` Chebyshev coefficients per component; the coefficients are
/// small arbitrary numbers derived from `seed`.
#[allow(clippy::too_many_arguments)]
pub fn chebyshev_segment(
    target: i32,
    center: i32,
    data_type: i32,
    init: f64,
    interval: f64,
    records: usize,
    coefficients: usize,
    seed: f64,
) -> Segment {
    let components = if data_type == 3 { 6 } else { 3 };
    let record_size = 2 + components * coefficients;
    let mut words = Vec::with_capacity(records * record_size + 4);
    for k in 0..records {
        words.push(init + (k as f64 + 0.5) * interval);
        words.push(interval / 2.0);
        for j in 0..components * coefficients {
            let magnitude = 1.0e5 / (1.0 + j as f64 % coefficients as f64).powi(3);
            words.push(magnitude * ((seed + 0.37 * (j + 11 * k) as f64).sin()));
        }
    }
    words.extend([init, interval, record_size as f64, records as f64]);
    Segment {
        target,
        center,
        frame: 1,
        data_type,
        start: init,
        end: init + records as f64 * interval,
        words,
    }
}

/// How the file is laid out.
#[derive(Debug, Clone, Copy)]
pub struct Layout {
    pub order: Order,
    /// Summaries per summary record, 1..=25.
    pub per_record: usize,
    /// Comment records between the file record and the first summary record.
    pub comment_records: usize,
}

/// The file's bytes.
pub fn write_spk(layout: Layout, internal_name: &str, segments: &[Segment]) -> Vec<u8> {
    let order = layout.order;
    let per_record = layout.per_record.clamp(1, SUMMARIES_PER_RECORD);
    let groups: Vec<&[Segment]> = if segments.is_empty() {
        vec![&[]]
    } else {
        segments.chunks(per_record).collect()
    };
    let first_summary = 2 + layout.comment_records;
    let data_record = first_summary + 2 * groups.len();
    let mut address = (data_record - 1) * WORDS_PER_RECORD + 1;
    let mut ranges = Vec::new();
    for segment in segments {
        ranges.push((address, address + segment.words.len() - 1));
        address += segment.words.len();
    }
    let mut out = Vec::new();
    out.extend_from_slice(b"DAF/SPK ");
    out.extend_from_slice(&order.i32_bytes(2));
    out.extend_from_slice(&order.i32_bytes(6));
    let mut name = internal_name.as_bytes().to_vec();
    name.resize(60, b' ');
    out.extend_from_slice(&name);
    out.extend_from_slice(&order.i32_bytes(first_summary as i32));
    out.extend_from_slice(&order.i32_bytes((first_summary + 2 * (groups.len() - 1)) as i32));
    out.extend_from_slice(&order.i32_bytes(address as i32));
    out.extend_from_slice(match order {
        Order::Little => b"LTL-IEEE",
        Order::Big => b"BIG-IEEE",
    });
    out.resize(699, 0);
    out.extend_from_slice(FTP);
    out.resize(RECORD, 0);
    for comment in 0..layout.comment_records {
        let mut text =
            format!("comment record {comment}: written for the dynbody reader fuzz test\0").into_bytes();
        text.resize(1000, b' ');
        out.extend_from_slice(&text);
        out.resize((2 + comment) * RECORD, 0);
    }
    let mut index = 0;
    for (group_number, group) in groups.iter().enumerate() {
        let record = first_summary + 2 * group_number;
        let next = if group_number + 1 < groups.len() {
            record + 2
        } else {
            0
        };
        let previous = if group_number == 0 { 0 } else { record - 2 };
        for value in [next as f64, previous as f64, group.len() as f64] {
            out.extend_from_slice(&order.f64_bytes(value));
        }
        for segment in group.iter() {
            let (begin, end) = ranges[index];
            index += 1;
            out.extend_from_slice(&order.f64_bytes(segment.start));
            out.extend_from_slice(&order.f64_bytes(segment.end));
            for value in [
                segment.target,
                segment.center,
                segment.frame,
                segment.data_type,
                begin as i32,
                end as i32,
            ] {
                out.extend_from_slice(&order.i32_bytes(value));
            }
        }
        out.resize(record * RECORD, 0);
        for segment in group.iter() {
            let mut name = format!("{} wrt {}", segment.target, segment.center).into_bytes();
            name.resize(40, b' ');
            out.extend_from_slice(&name);
        }
        out.resize((record + 1) * RECORD, 0);
    }
    for segment in segments {
        for &word in &segment.words {
            out.extend_from_slice(&order.f64_bytes(word));
        }
    }
    out.resize(out.len().div_ceil(RECORD) * RECORD, 0);
    out
}

/// A reduced copy of a real SPK file (such as DE421): its internal name and, for each
/// segment of its first summary record, the first `records` Chebyshev records with the
/// directory rewritten for them (and the end epoch to match). `None` when the file is not
/// a little- or big-endian SPK with type 2/3 segments as expected.
pub fn excerpt(bytes: &[u8], records: usize, layout: Layout) -> Option<Vec<u8>> {
    let order = Order::of_file(bytes)?;
    let f64_at = |offset: usize| -> Option<f64> {
        Some(order.f64_from(bytes.get(offset..offset + 8)?.try_into().ok()?))
    };
    let i32_at = |offset: usize| -> Option<i32> {
        Some(order.i32_from(bytes.get(offset..offset + 4)?.try_into().ok()?))
    };
    let internal = String::from_utf8_lossy(bytes.get(16..76)?).trim_end().to_string();
    let first = usize::try_from(i32_at(76)?).ok()?;
    let base = (first - 1) * RECORD;
    let count = f64_at(base + 16)? as usize;
    let mut segments = Vec::new();
    for summary in 0..count.min(SUMMARIES_PER_RECORD) {
        let offset = base + 24 + 40 * summary;
        let start = f64_at(offset)?;
        let ints: Vec<i32> = (0..6)
            .map(|k| i32_at(offset + 16 + 4 * k))
            .collect::<Option<_>>()?;
        if ints[3] != 2 && ints[3] != 3 {
            continue;
        }
        let (begin, finish) = (usize::try_from(ints[4]).ok()?, usize::try_from(ints[5]).ok()?);
        let word = |address: usize| f64_at((address - 1) * WORD);
        let (init, interval, record_size) = (word(finish - 3)?, word(finish - 2)?, word(finish - 1)?);
        let available = word(finish)? as usize;
        let kept = records.min(available);
        let record_size = record_size as usize;
        let mut words: Vec<f64> = (0..kept * record_size)
            .map(|k| word(begin + k))
            .collect::<Option<_>>()?;
        words.extend([init, interval, record_size as f64, kept as f64]);
        segments.push(Segment {
            target: ints[0],
            center: ints[1],
            frame: ints[2],
            data_type: ints[3],
            start: start.max(init),
            end: init + kept as f64 * interval,
            words,
        });
    }
    Some(write_spk(layout, &internal, &segments))
}
