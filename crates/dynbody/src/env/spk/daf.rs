//! The DAF container of an SPK file: the file record (identification word, byte order, FTP
//! validation string, summary format), the chain of summary records (walked once: a link
//! back is a loop), the segment summaries and the data blocks they name (shared when
//! identical, otherwise disjoint and outside the structure records), all read through
//! bounds-checked accessors; and [`SpkFile::load`] and [`SpkFile::from_bytes`], which
//! assemble them into a loaded file.

use std::path::Path;

use super::chain::{Link, SpkFile};
use super::segment::{ChebyshevLayout, Directory, SegmentInfo, CHEBYSHEV_DIRECTORY_WORDS};
use crate::data_file;
use crate::data_file::number as shown;
use crate::error::{Error, Result};

/// Bytes in one DAF record.
pub(super) const RECORD_BYTES: usize = 1024;
/// Bytes in one DAF word (an IEEE double).
pub(super) const WORD_BYTES: usize = 8;
/// Words in one DAF record.
pub(super) const WORDS_PER_RECORD: usize = RECORD_BYTES / WORD_BYTES;
/// `ND` of an SPK file: the doubles of a summary (start and end epoch).
const SPK_SUMMARY_DOUBLES: i32 = 2;
/// `NI` of an SPK file: the integers of a summary (target, center, frame, type, begin, end).
const SPK_SUMMARY_INTEGERS: i32 = 6;
/// `SS = ND + (NI + 1)/2`: words in one SPK summary.
pub(super) const SUMMARY_WORDS: usize = 5;
/// Words at the start of a summary record before the summaries (`NEXT`, `PREV`, `NSUM`).
pub(super) const SUMMARY_RECORD_CONTROL_WORDS: usize = 3;
/// The most summaries one summary record can hold.
pub(super) const MAX_SUMMARIES_PER_RECORD: usize =
    (WORDS_PER_RECORD - SUMMARY_RECORD_CONTROL_WORDS) / SUMMARY_WORDS;
/// Byte offset of the FTP validation string in the file record.
pub(super) const FTP_VALIDATION_OFFSET: usize = 699;
/// The FTP validation string: carriage returns, line feeds, a NUL and 8-bit characters that a
/// text-mode transfer would alter.
pub(super) const FTP_VALIDATION: &[u8] = b"FTPSTR:\r:\n:\r\n:\r\x00:\x81:\x10\xce:ENDFTP";

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum ByteOrder {
    Little,
    Big,
}

/// Bounds-checked reads of a DAF file's bytes in its byte order.
pub(super) struct DafBytes<'a> {
    pub(super) bytes: &'a [u8],
    pub(super) order: ByteOrder,
    name: &'a str,
}

impl DafBytes<'_> {
    pub(super) fn corrupt(&self, reason: String) -> Error {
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
    pub(super) fn word(&self, address: usize, what: &str) -> Result<f64> {
        let byte_offset = address
            .checked_sub(1)
            .and_then(|index| index.checked_mul(WORD_BYTES))
            .ok_or_else(|| self.corrupt(format!("{what} has the invalid word address {address}")))?;
        self.f64_at(byte_offset, what)
    }

    /// A double that must be a finite integer in `minimum..=maximum`.
    pub(super) fn integral(&self, value: f64, minimum: f64, maximum: f64, what: &str) -> Result<usize> {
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

pub(super) fn decode_f64(raw: [u8; 8], order: ByteOrder) -> f64 {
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

/// A segment's summary, read and checked before any data is copied.
#[derive(Debug, Clone, Copy)]
pub(super) struct Descriptor {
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
    pub(super) fn label(&self) -> String {
        segment_label(&self.place, &self.info)
    }
}

/// A block of data words named by one or more summaries (summaries naming the same words
/// share one copy).
#[derive(Debug, Clone, Copy)]
pub(super) struct DataBlock {
    pub(super) begin: usize,
    pub(super) finish: usize,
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
}

impl SpkFile {
    /// Reads and validates the SPK file at `path`.
    ///
    /// Errors ([`Error::DataFile`] naming the path): the file is missing (the message says
    /// which Python package ships the usual DE files) or unreadable, or it breaks one of the
    /// structural rules of [`SpkFile::from_bytes`].
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = data_file::read(path)?;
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
    /// degree above [`MAX_CHEBYSHEV_DEGREE`](super::MAX_CHEBYSHEV_DEGREE), a record radius that is not positive, a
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

#[cfg(test)]
mod tests;
