//! The inputs that crashed or misbehaved before the readers were hardened, kept in
//! `tests/data/fuzz/<reader>/`, each loaded from its file and checked for the rule it must
//! be refused by (or, for the one file that is valid once read carefully, for what it must
//! cost). The crafted files are written by [`item7_write_regression_files`] (ignored; run it
//! with `--ignored` to rewrite them); the `fuzz_case_*` files are inputs the fuzz tests
//! found before the fix, kept as found.
//!
//! Before the fix:
//! - SPK: the summary records were followed up to as many times as the file has records,
//!   rereading (and copying) every segment on each pass, so a record whose NEXT named
//!   itself made DE421 (16,395 records) copy its 17 MB of coefficients thousands of times
//!   (`dynbody run` aborted allocating 5 GB); every summary copied its segment's data, so
//!   25 summaries per record naming one segment multiplied the memory by 25 per record.
//! - IERS: a line cut inside a column silently ended the table (or gave a short number);
//!   values far outside any physical range (x_p = 1e300″, MJD 1e15) were accepted; a byte
//!   that is not UTF-8 was reported without its line.
//! - Gravity: an ICGEM file cut after its header loaded as a point mass; the header's
//!   max_degree was ignored (a file claiming degree 10^9, or cut before its last degree,
//!   loaded); a byte that is not UTF-8 was reported without its line.

use std::path::{Path, PathBuf};

use dynbody::env::{EopTable, SphericalHarmonicField, SpkFile};
use dynbody::error::Error;

use crate::counting_allocator::{live_bytes_on_this_thread, peak_bytes_on_this_thread, reset_peak_bytes};
use crate::spk_writer::{chebyshev_segment, write_spk, Layout, Order, Segment, RECORD};

fn directory(reader: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/fuzz")
        .join(reader)
}

const INIT: f64 = 1.0e8;
const DAY: f64 = 86_400.0;

fn tree() -> Vec<Segment> {
    vec![
        chebyshev_segment(3, 0, 2, INIT, 4.0 * DAY, 3, 10, 2.0),
        chebyshev_segment(301, 3, 3, INIT, DAY, 12, 8, 3.0),
        chebyshev_segment(399, 3, 2, INIT, DAY, 12, 13, 4.0),
        chebyshev_segment(10, 0, 3, INIT, 8.0 * DAY, 2, 11, 5.0),
    ]
}

fn little(per_record: usize) -> Layout {
    Layout {
        order: Order::Little,
        per_record,
        comment_records: 0,
    }
}

/// Sets word `address` (1-based) of a little-endian file.
fn set_word(bytes: &mut [u8], address: usize, value: f64) {
    let offset = (address - 1) * 8;
    bytes[offset..offset + 8].copy_from_slice(&value.to_le_bytes());
}

/// The crafted regression files: (reader, file name, bytes).
fn crafted() -> Vec<(&'static str, &'static str, Vec<u8>)> {
    let mut files = Vec::new();

    // The reported abort, reduced: the only summary record (record 2) names itself as NEXT.
    let mut bytes = write_spk(little(25), "next points to itself", &tree());
    set_word(&mut bytes, RECORD / 8 + 1, 2.0);
    files.push(("spk", "next_points_to_itself.bsp", bytes));

    // Five linked summary records, the last linking back to the first.
    let days: Vec<Segment> = (0..30)
        .map(|day| chebyshev_segment(1000, 0, 2, INIT + day as f64 * DAY, DAY, 1, 3, day as f64))
        .collect();
    let mut bytes = write_spk(little(7), "summary records loop back", &days);
    // Summary records 2, 4, 6, 8, 10: the last one's NEXT (word 1 of record 10) → 2.
    set_word(&mut bytes, 9 * RECORD / 8 + 1, 2.0);
    files.push(("spk", "summary_records_loop_back.bsp", bytes));

    // The reported 2.4 MiB file, reduced: 8 summary records of 25 summaries, all naming the
    // one segment of the file (40 records of 41 words: 13 KB of data).
    let one = chebyshev_segment(301, 3, 2, INIT, DAY, 40, 13, 7.0);
    let copies = vec![one.clone(); 200];
    let mut bytes = write_spk(little(25), "all summaries name one segment", &copies);
    // Point every summary at the first summary's words and drop the other copies' data.
    let first_data = 1 + 2 * 8; // records 2..=17 are the summary and name records
    let begin = first_data * (RECORD / 8) + 1;
    let finish = begin + one.words.len() - 1;
    for record in 0..8 {
        let base = (1 + 2 * record) * RECORD;
        for summary in 0..25 {
            let offset = base + 24 + 40 * summary + 16 + 16;
            bytes[offset..offset + 4].copy_from_slice(&(begin as i32).to_le_bytes());
            bytes[offset + 4..offset + 8].copy_from_slice(&(finish as i32).to_le_bytes());
        }
    }
    bytes.truncate((finish * 8).div_ceil(RECORD) * RECORD);
    files.push(("spk", "all_summaries_name_one_segment.bsp", bytes));

    // A type 2 segment and a type 9 segment (not evaluated, so no directory to check) whose
    // data start inside the first's.
    let other = Segment {
        target: 2000,
        center: 0,
        frame: 1,
        data_type: 9,
        start: INIT,
        end: INIT + DAY,
        words: vec![1.0; 20],
    };
    let mut bytes = write_spk(little(25), "overlapping segments", &[tree()[0].clone(), other]);
    let first_begin = 3 * RECORD / 8 + 1;
    let second = RECORD + 24 + 40 + 32;
    for (offset, value) in [(second, first_begin + 5), (second + 4, first_begin + 24)] {
        bytes[offset..offset + 4].copy_from_slice(&(value as i32).to_le_bytes());
    }
    files.push(("spk", "overlapping_segments.bsp", bytes));

    // A segment whose data run through the summary record (record 3) and its name record:
    // records 2 to 7 hold the data, FWARD = 3.
    let segment = chebyshev_segment(3, 0, 2, INIT, DAY, 20, 10, 2.0);
    let written = write_spk(
        little(25),
        "data through the summary record",
        std::slice::from_ref(&segment),
    );
    let mut bytes = vec![0u8; 7 * RECORD];
    bytes[..RECORD].copy_from_slice(&written[..RECORD]);
    bytes[76..80].copy_from_slice(&3_i32.to_le_bytes());
    for (k, word) in segment.words.iter().enumerate() {
        bytes[RECORD + 8 * k..RECORD + 8 * k + 8].copy_from_slice(&word.to_le_bytes());
    }
    bytes[2 * RECORD..4 * RECORD].copy_from_slice(&written[RECORD..3 * RECORD]);
    let (begin, finish) = (RECORD / 8 + 1, RECORD / 8 + segment.words.len());
    let offset = 2 * RECORD + 24 + 32;
    bytes[offset..offset + 4].copy_from_slice(&(begin as i32).to_le_bytes());
    bytes[offset + 4..offset + 8].copy_from_slice(&(finish as i32).to_le_bytes());
    files.push(("spk", "data_through_the_summary_record.bsp", bytes));

    let excerpt =
        String::from_utf8_lossy(include_bytes!("../data/fuzz/seeds/finals2000A_excerpt.all")).into_owned();
    let lines: Vec<String> = excerpt.lines().map(str::to_string).collect();
    let joined = |lines: &[String]| lines.iter().map(|l| format!("{l}\n")).collect::<String>();
    let mut cut = lines.clone();
    cut[5].truncate(42);
    files.push(("iers", "truncated_line.all", joined(&cut).into_bytes()));
    let mut bytes = joined(&lines).into_bytes();
    let third = lines[0].len() + lines[1].len() + 2 + 30;
    bytes[third] = 0xff;
    files.push(("iers", "non_utf8_byte.all", bytes));
    let mut pole = lines.clone();
    pole[5].replace_range(18..27, "  1.0e300");
    files.push(("iers", "pole_out_of_range.all", joined(&pole).into_bytes()));
    let mut far = lines[..6].to_vec();
    far[5].replace_range(7..15, "1.0e+015");
    files.push(("iers", "mjd_far_future.all", joined(&far).into_bytes()));

    let head = "begin_of_head\nproduct_type gravity_field\nearth_gravity_constant 0.3986004415E+15\n\
                radius 0.63781363E+07\nmax_degree 3\nnorm fully_normalized\nend_of_head\n";
    files.push(("gravity", "header_only.gfc", head.as_bytes().to_vec()));
    let rows = "gfc 2 0 -0.484165143790815D-03 0.0\ngfc 2 1 0.0 0.0\n\
                gfc 2 2 0.243938357328313E-05 -0.140027370385934E-05\n";
    files.push((
        "gravity",
        "truncated_before_its_max_degree.gfc",
        format!("{head}{rows}").into_bytes(),
    ));
    files.push((
        "gravity",
        "max_degree_1e9.gfc",
        format!("{}{rows}", head.replace("max_degree 3", "max_degree 1000000000")).into_bytes(),
    ));
    files.push((
        "gravity",
        "degree_1e9_row.gfc",
        format!(
            "{}{rows}gfc 1000000000 0 1.0 0.0\n",
            head.replace("max_degree 3\n", "")
        )
        .into_bytes(),
    ));
    let mut bytes = format!("{}{rows}", head.replace("max_degree 3\n", "")).into_bytes();
    let at = head.replace("max_degree 3\n", "").len() + 12;
    bytes[at] = 0xc3;
    files.push(("gravity", "non_utf8_byte.gfc", bytes));
    files
}

/// Rewrites the crafted regression files (the fuzz-found ones are kept as found).
#[test]
#[ignore = "writes the regression files into the source tree"]
fn item7_write_regression_files() {
    for (reader, name, bytes) in crafted() {
        let dir = directory(reader);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(name), bytes).unwrap();
    }
}

#[test]
#[ignore = "prints what the readers say of every regression file"]
fn item7_show_regression_files() {
    for reader in ["spk", "iers", "gravity"] {
        let mut paths: Vec<PathBuf> = std::fs::read_dir(directory(reader))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        paths.sort();
        for path in paths {
            let outcome = match reader {
                "spk" => SpkFile::load(&path)
                    .map(|f| format!("{} segments, {} heap bytes", f.segments().len(), f.heap_bytes())),
                "iers" => EopTable::load(&path).map(|t| format!("{} rows", t.len())),
                _ => SphericalHarmonicField::load(&path).map(|f| format!("degree {}", f.max_degree())),
            };
            println!(
                "{}: {} bytes: {outcome:?}",
                path.display(),
                std::fs::metadata(&path).unwrap().len()
            );
        }
    }
}

/// What a regression file must give: refused by a rule (a part of the reason), or accepted
/// with this many segments (SPK files whose summaries share data).
enum Expected {
    Refused(&'static str),
    Accepted { segments: usize },
}

use Expected::{Accepted, Refused};

const SPK_FILES: [(&str, Expected); 9] = [
    (
        "next_points_to_itself.bsp",
        Refused("summary record 2: NEXT = 2 points back to summary record 2, which was already read: the summary records' NEXT links form a loop"),
    ),
    (
        "summary_records_loop_back.bsp",
        Refused("summary record 10: NEXT = 2 points back to summary record 2, which was already read"),
    ),
    (
        "fuzz_case_10453.bsp",
        Refused("summary record 8: NEXT = 8 points back to summary record 8"),
    ),
    (
        "fuzz_case_16001.bsp",
        Refused("summary record 3: NEXT = 3 points back to summary record 3"),
    ),
    (
        "overlapping_segments.bsp",
        Refused("segment 2 (summary 2 of summary record 2: 2000 relative to 0, type 9): its data (words 390..409) overlap the data of segment 1"),
    ),
    (
        "data_through_the_summary_record.bsp",
        Refused("its data (words 129..772) reach into record 3, a summary or name record"),
    ),
    // 200 summaries naming one segment's words share one copy of them.
    ("all_summaries_name_one_segment.bsp", Accepted { segments: 200 }),
    // The fuzz find of that kind: 75 summaries, many naming the same segments.
    ("fuzz_case_13266.bsp", Accepted { segments: 75 }),
    // Summary records chained to copies of themselves, the last one to itself.
    (
        "fuzz_case_549.bsp",
        Refused("summary record 10: NEXT = 10 points back to summary record 10"),
    ),
];

const IERS_FILES: [(&str, &str); 4] = [
    (
        "truncated_line.all",
        "line 6 ends at column 42, inside the y_p field (columns 38-46): the line is truncated",
    ),
    (
        "non_utf8_byte.all",
        "line 3: byte 0xff at column 31 is not ASCII text",
    ),
    (
        "pole_out_of_range.all",
        "line 6: x_p (columns 19-27) = 1e300 arcsec: |x_p| must not exceed 2 arcsec",
    ),
    (
        "mjd_far_future.all",
        "line 6: MJD 1000000000000000 is outside MJD 36934 to 88069 (1960 to 2100)",
    ),
];

const GRAVITY_FILES: [(&str, &str); 5] = [
    (
        "header_only.gfc",
        "not a valid gravity table: the table lists no coefficients",
    ),
    (
        "truncated_before_its_max_degree.gfc",
        "the header's max_degree (line 5) is 3, but the coefficients end at degree 2 (a truncated file?)",
    ),
    (
        "max_degree_1e9.gfc",
        "line 5: max_degree 1000000000 exceeds the supported maximum 64",
    ),
    (
        "degree_1e9_row.gfc",
        "line 10: degree 1000000000 exceeds the supported maximum 64",
    ),
    (
        "non_utf8_byte.gfc",
        "line 7 is not UTF-8 text: byte 0xc3 at column 13",
    ),
];

/// Loads `path` with `load`, measuring the peak allocation, and checks the outcome: a
/// `DataFile` error naming the path and containing `rule`, within `bound(file size)`.
fn check_refused<T: std::fmt::Debug>(
    path: &Path,
    rule: &str,
    bound: fn(usize) -> usize,
    load: impl Fn(&Path) -> dynbody::Result<T>,
) {
    let size = std::fs::metadata(path).unwrap().len() as usize;
    let before = live_bytes_on_this_thread();
    reset_peak_bytes();
    let result = load(path);
    let peak = (peak_bytes_on_this_thread() - before).max(0) as usize;
    match result {
        Err(Error::DataFile { path: named, reason }) => {
            assert_eq!(named, path.display().to_string(), "{reason}");
            assert!(
                reason.contains(rule),
                "{}: {reason}\n  expected: {rule}",
                path.display()
            );
        }
        other => panic!("{}: expected a DataFile error, got {other:?}", path.display()),
    }
    assert!(
        peak <= bound(size),
        "{}: {peak} bytes allocated for {size}",
        path.display()
    );
}

/// Every file of `reader`'s directory is listed, and every listed file exists.
fn check_listed(reader: &str, listed: &[&str]) {
    let mut present: Vec<String> = std::fs::read_dir(directory(reader))
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    present.sort();
    let mut expected: Vec<String> = listed.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(
        present, expected,
        "tests/data/fuzz/{reader}/ and the list of regression files differ"
    );
}

#[test]
fn item7_regression_files_are_up_to_date() {
    for (reader, name, bytes) in crafted() {
        let kept = std::fs::read(directory(reader).join(name)).unwrap();
        assert!(
            kept == bytes,
            "tests/data/fuzz/{reader}/{name} differs from what its generator writes"
        );
    }
}

#[test]
fn item7_spk_regression_files() {
    check_listed("spk", &SPK_FILES.map(|(name, _)| name));
    for (name, expected) in SPK_FILES {
        let path = directory("spk").join(name);
        match expected {
            Refused(rule) => check_refused(&path, rule, crate::spk_bound, SpkFile::load),
            Accepted { segments } => {
                let size = std::fs::metadata(&path).unwrap().len() as usize;
                let before = live_bytes_on_this_thread();
                reset_peak_bytes();
                let file = SpkFile::load(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
                let peak = (peak_bytes_on_this_thread() - before).max(0) as usize;
                assert_eq!(file.segments().len(), segments, "{name}");
                // Shared data: what the file holds is below its size plus 200 bytes per
                // segment (its summary, layout, order and pair tables), where copying each
                // summary's data held up to 25 times the file per summary record.
                let held = file.heap_bytes();
                assert!(
                    held <= size + 200 * file.segments().len(),
                    "{name}: holds {held} bytes for {size}"
                );
                assert!(
                    peak <= crate::spk_bound(size),
                    "{name}: {peak} bytes allocated for {size}"
                );
                crate::exercise_spk(&file).unwrap_or_else(|e| panic!("{name}: {e}"));
            }
        }
    }
}

#[test]
fn item7_iers_regression_files() {
    check_listed("iers", &IERS_FILES.map(|(name, _)| name));
    for (name, rule) in IERS_FILES {
        check_refused(
            &directory("iers").join(name),
            rule,
            crate::iers_bound,
            EopTable::load,
        );
    }
}

#[test]
fn item7_gravity_regression_files() {
    check_listed("gravity", &GRAVITY_FILES.map(|(name, _)| name));
    for (name, rule) in GRAVITY_FILES {
        check_refused(
            &directory("gravity").join(name),
            rule,
            crate::gravity_bound,
            SphericalHarmonicField::load,
        );
    }
}

/// The reported abort, as it was: DE421 with its summary record's NEXT pointing to itself
/// (17 MB, in memory). Refused after one pass over the record, allocating no more than the
/// reader's bound (before the fix: 16,395 passes, each copying 17 MB, and an abort).
#[test]
fn item7_de421_with_next_pointing_to_itself() {
    let Some(path) = std::env::var_os("DYNBODY_DE421") else {
        println!("DYNBODY_DE421 is not set: the self-looping DE421 is not checked");
        return;
    };
    let mut bytes = std::fs::read(&path).unwrap();
    // FWARD (bytes 76..80, little-endian in DE421) names the summary record; its NEXT is the
    // record's first word.
    let record = i32::from_le_bytes(bytes[76..80].try_into().unwrap()) as usize;
    let next = (record - 1) * RECORD;
    bytes[next..next + 8].copy_from_slice(&(record as f64).to_le_bytes());
    let before = live_bytes_on_this_thread();
    reset_peak_bytes();
    let result = SpkFile::from_bytes(&bytes, "de421_looped.bsp");
    let peak = (peak_bytes_on_this_thread() - before).max(0) as usize;
    match result {
        Err(Error::DataFile { path, reason }) => {
            assert_eq!(path, "de421_looped.bsp");
            assert_eq!(
                reason,
                format!(
                    "summary record {record}: NEXT = {record} points back to summary record {record}, \
                     which was already read: the summary records' NEXT links form a loop"
                )
            );
        }
        other => panic!("expected a DataFile error, got {other:?}"),
    }
    // The chain walk keeps a flag per record (16,395 bytes twice): far below the file.
    assert!(peak <= bytes.len() / 100, "{peak} bytes allocated");
}
