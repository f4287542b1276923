//! Unit tests of the DAF container: loading from disk and from bytes, and the refusal of
//! truncated, foreign, damaged or inconsistent files; summaries across linked summary
//! records and summaries sharing words.

use super::*;
use crate::env::spk::testing::*;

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
