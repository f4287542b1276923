//! Unit tests of the type 2 and 3 segments: evaluation against known polynomials, record
//! selection, the Chebyshev sums, and the checks of directories and records.

use super::*;
use crate::env::spk::daf::{ByteOrder, RECORD_BYTES};
use crate::env::spk::testing::*;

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
    let file = SpkFile::from_bytes(&build(ByteOrder::Little, &[other_frame, other_type]), "odd.bsp").unwrap();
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
        reason.contains("52 Chebyshev coefficients per component (degree 51), above the accepted degree 50"),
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
