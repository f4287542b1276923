//! Unit tests of the segment chains and the queries: segment selection by time and file
//! order, chains through intermediate bodies, states between any two bodies, the errors
//! naming bodies and epochs, and the real DE421 file.

use super::*;
use crate::env::spk::daf::ByteOrder;
use crate::env::spk::testing::*;
use hifitime::{Epoch, TimeScale};
use std::path::Path;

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
