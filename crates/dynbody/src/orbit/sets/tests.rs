//! Unit tests of the element sets: round trips through a state for every set and orbit
//! regime, the sets that describe one orbit in two ways agreeing, set 6 against a direct
//! construction, the numbers and values, serde, and the typed errors of invalid inputs.

use super::*;
use crate::error::Error;
use crate::math::Vector3;
use crate::orbit::kepler::mean_from_true;
use crate::orbit::testing::{
    angle_error, relative_error, run_orbits, Family, Orbit, Worst, EARTH_MU, EARTH_RADIUS,
};
use crate::orbit::to_state;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

fn mean_motion_of(orbit: &Orbit) -> f64 {
    let a = orbit.semi_major_axis.abs();
    (orbit.mu / (a * a * a)).sqrt()
}

/// The set of kind `kind` built directly from the orbit's classical elements (not through
/// a state).
fn set_of(kind: ElementSetKind, orbit: &Orbit) -> ElementSet {
    let (a, e) = (orbit.semi_major_axis, orbit.eccentricity);
    let p = orbit.semi_latus_rectum();
    let mean = mean_from_true(orbit.true_anomaly, e).unwrap();
    let time = mean / mean_motion_of(orbit);
    let (periapsis, apoapsis) = (
        a * (1.0 - e) - orbit.planet_radius,
        a * (1.0 + e) - orbit.planet_radius,
    );
    let radius = p / (1.0 + e * orbit.true_anomaly.cos());
    let radial_velocity = (orbit.mu / p).sqrt() * e * orbit.true_anomaly.sin();
    let values = match kind {
        ElementSetKind::Set1 => [a, e, orbit.inclination, orbit.raan, orbit.arg_periapsis, time],
        ElementSetKind::Set2 => [a, e, orbit.inclination, orbit.raan, orbit.arg_periapsis, mean],
        ElementSetKind::Set3 => [
            p,
            e,
            orbit.inclination,
            orbit.raan,
            orbit.arg_periapsis,
            orbit.true_anomaly,
        ],
        ElementSetKind::Set4 => [
            orbit.inclination,
            orbit.raan,
            periapsis,
            apoapsis,
            orbit.arg_periapsis,
            orbit.true_anomaly,
        ],
        ElementSetKind::Set5 => [
            orbit.inclination,
            orbit.raan,
            periapsis,
            apoapsis,
            orbit.arg_periapsis,
            time,
        ],
        ElementSetKind::Set6 => [
            a,
            orbit.inclination,
            orbit.raan,
            orbit.arg_periapsis + orbit.true_anomaly,
            radius,
            radial_velocity,
        ],
        ElementSetKind::Set10 => [
            a,
            e,
            orbit.inclination,
            orbit.true_anomaly,
            orbit.raan,
            orbit.arg_periapsis,
        ],
        ElementSetKind::Set11 => [
            apoapsis,
            periapsis,
            orbit.inclination,
            orbit.true_anomaly,
            orbit.raan,
            orbit.arg_periapsis,
        ],
    };
    ElementSet::from_values(kind, values)
}

fn allowed(kind: ElementSetKind, family: Family) -> bool {
    family != Family::Hyperbolic
        || !matches!(
            kind,
            ElementSetKind::Set4 | ElementSetKind::Set5 | ElementSetKind::Set11
        )
}

/// The value named `name` of `set`.
fn value(set: &ElementSet, name: &str) -> Option<f64> {
    let names = set.kind().field_names();
    names.iter().position(|n| *n == name).map(|k| set.values()[k])
}

/// Compare `got` with `expected` value by value, with the tolerances of the round-trip
/// test (its doc).
fn compare(orbit: &Orbit, got: &ElementSet, expected: &ElementSet, speed: f64, worst: &Worst) {
    let kind = expected.kind();
    let label = |what: &str| format!("set {} {what}", kind.number());
    for name in ["semi_major_axis", "semi_latus_rectum", "radius"] {
        if let (Some(x), Some(y)) = (value(got, name), value(expected, name)) {
            worst.assert_within(&label(name), relative_error(x, y), 1e-10, orbit);
        }
    }
    for name in ["periapsis_altitude", "apoapsis_altitude"] {
        if let (Some(x), Some(y)) = (value(got, name), value(expected, name)) {
            worst.assert_within(
                &label(name),
                (x - y).abs() / (y + orbit.planet_radius),
                1e-10,
                orbit,
            );
        }
    }
    if let (Some(x), Some(y)) = (value(got, "eccentricity"), value(expected, "eccentricity")) {
        if orbit.family.circular() {
            worst.assert_within(&label("eccentricity (absolute)"), (x - y).abs(), 1e-13, orbit);
        } else {
            worst.assert_within(&label("eccentricity"), relative_error(x, y), 1e-10, orbit);
        }
    }
    if let (Some(x), Some(y)) = (value(got, "radial_velocity"), value(expected, "radial_velocity")) {
        worst.assert_within(
            &label("radial_velocity / speed"),
            (x - y).abs() / speed,
            1e-10,
            orbit,
        );
    }
    let inclination = (value(got, "inclination").unwrap() - value(expected, "inclination").unwrap()).abs();
    worst.assert_within(&label("inclination"), inclination, 1e-10, orbit);

    // The angles: the phase is ν, M or n·t (rad); set 6 has u = ω + ν instead of ω and ν.
    let mean_motion = mean_motion_of(orbit);
    let phase = |set: &ElementSet| {
        value(set, "true_anomaly")
            .or_else(|| value(set, "mean_anomaly"))
            .or_else(|| value(set, "time_since_periapsis").map(|t| t * mean_motion))
    };
    let raan = (value(got, "raan").unwrap(), value(expected, "raan").unwrap());
    let sign = if orbit.prograde() { 1.0 } else { -1.0 };
    let (in_plane_got, in_plane_expected, phase_scale) = match (phase(got), phase(expected)) {
        (Some(phase_got), Some(phase_expected)) => {
            let (w_got, w_expected) = (
                value(got, "arg_periapsis").unwrap(),
                value(expected, "arg_periapsis").unwrap(),
            );
            let scale = phase_expected.abs().max(1.0);
            if !orbit.family.circular() {
                worst.assert_within(
                    &label("phase / max(1, |phase|)"),
                    angle_error(phase_got, phase_expected) / scale,
                    1e-10,
                    orbit,
                );
                if !orbit.family.equatorial() {
                    worst.assert_within(
                        &label("arg_periapsis"),
                        angle_error(w_got, w_expected),
                        1e-10,
                        orbit,
                    );
                }
                (w_got, w_expected, 1.0)
            } else {
                (w_got + phase_got, w_expected + phase_expected, scale)
            }
        }
        _ => (
            value(got, "arg_latitude").unwrap(),
            value(expected, "arg_latitude").unwrap(),
            1.0,
        ),
    };
    if orbit.family.equatorial() {
        let longitude = angle_error(raan.0 + sign * in_plane_got, raan.1 + sign * in_plane_expected);
        worst.assert_within(
            &label("raan +- in-plane angle"),
            longitude / phase_scale,
            1e-10,
            orbit,
        );
    } else {
        worst.assert_within(&label("raan"), angle_error(raan.0, raan.1), 1e-10, orbit);
        worst.assert_within(
            &label("in-plane angle"),
            angle_error(in_plane_got, in_plane_expected) / phase_scale,
            1e-10,
            orbit,
        );
    }
}

/// For every set and every regime it allows: set (built from the classical elements) →
/// state equals the classical elements' state; state → set gives back the set; and
/// set → state → set → state gives back the state. Tolerances as the elements round
/// trip (elements.rs): 1e-10 relative on lengths (altitudes relative to their apsis
/// radius, which carries the absolute error; ṙ relative to the speed), e relative 1e-10
/// or absolute 1e-13 when near-circular, 1e-10 rad on the defined angles (the phase — ν,
/// M or n·t — relative to max(1, |phase|), as hyperbolic M and n·t grow without bound),
/// the defined combinations in the singular regimes, and 1e-10 of |r| and |v|.
#[test]
fn round_trips_for_every_set_and_regime() {
    for family in Family::ALL {
        let worst = Worst::default();
        run_orbits(family, 400, |orbit| {
            let (position, velocity) = to_state(
                orbit.mu,
                orbit.semi_major_axis,
                orbit.eccentricity,
                orbit.inclination,
                orbit.raan,
                orbit.arg_periapsis,
                orbit.true_anomaly,
            )
            .unwrap();
            let speed = velocity.norm();
            for kind in ElementSetKind::ALL.into_iter().filter(|k| allowed(*k, family)) {
                let expected = set_of(kind, orbit);
                let (r, v) = expected.to_state(orbit.mu, orbit.planet_radius).unwrap();
                let label = |what: &str| format!("set {} {what}", kind.number());
                worst.assert_within(
                    &label("state from set |dr|/|r|"),
                    (r - position).norm() / position.norm(),
                    1e-10,
                    orbit,
                );
                worst.assert_within(
                    &label("state from set |dv|/|v|"),
                    (v - velocity).norm() / speed,
                    1e-10,
                    orbit,
                );
                let got = ElementSet::from_state(kind, orbit.mu, orbit.planet_radius, r, v).unwrap();
                assert_eq!(got.kind(), kind);
                compare(orbit, &got, &expected, speed, &worst);
                let (r_back, v_back) = got.to_state(orbit.mu, orbit.planet_radius).unwrap();
                worst.assert_within(
                    &label("state round trip |dr|/|r|"),
                    (r_back - r).norm() / r.norm(),
                    1e-10,
                    orbit,
                );
                worst.assert_within(
                    &label("state round trip |dv|/|v|"),
                    (v_back - v).norm() / v.norm(),
                    1e-10,
                    orbit,
                );
            }
        });
        worst.report(&format!("{family:?} sets"));
    }
}

/// Sets 4 and 11 take the same values in different orders and compute by different paths
/// (a, e and set 10; p, e and set 3): the same state to 1e-12 of |r| and |v|. Both paths
/// form p to a few ε (`a(1 − e)(1 + e)` against `2 r_a r_p/(r_a + r_p)`) and then share the
/// perifocal computation, so they differ at the 1e-15 level; 1e-12 leaves a wide margin.
#[test]
fn sets_4_and_11_agree() {
    for family in [
        Family::Elliptic,
        Family::NearCircular,
        Family::NearEquatorial,
        Family::Retrograde,
    ] {
        let worst = Worst::default();
        run_orbits(family, 500, |orbit| {
            let set4 = set_of(ElementSetKind::Set4, orbit);
            let ElementSet::Set4 {
                inclination,
                raan,
                periapsis_altitude,
                apoapsis_altitude,
                arg_periapsis,
                true_anomaly,
            } = set4
            else {
                unreachable!()
            };
            let set11 = ElementSet::Set11 {
                apoapsis_altitude,
                periapsis_altitude,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            };
            let (r4, v4) = set4.to_state(orbit.mu, orbit.planet_radius).unwrap();
            let (r11, v11) = set11.to_state(orbit.mu, orbit.planet_radius).unwrap();
            worst.assert_within("|dr|/|r|", (r4 - r11).norm() / r4.norm(), 1e-12, orbit);
            worst.assert_within("|dv|/|v|", (v4 - v11).norm() / v4.norm(), 1e-12, orbit);
        });
        worst.report(&format!("{family:?} set 4 vs 11"));
    }
}

/// Set 1 with a time t and set 2 with M = n·t (n = √(μ/|a|³)) describe the same place,
/// and so do sets 5 and 4 with ν from that M: 1e-12 of |r| and |v| (the same arithmetic
/// after M; Kepler's equation is solved once for the set-4 ν, so ν carries its 1e-15-level
/// round-off, amplified by dν/dM ≤ 44 for e ≤ 0.9).
#[test]
fn time_and_mean_anomaly_sets_agree() {
    for family in [Family::Elliptic, Family::Retrograde, Family::Hyperbolic] {
        let worst = Worst::default();
        run_orbits(family, 500, |orbit| {
            let set1 = set_of(ElementSetKind::Set1, orbit);
            let ElementSet::Set1 {
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                time_since_periapsis,
            } = set1
            else {
                unreachable!()
            };
            let mean_anomaly = mean_motion_of(orbit) * time_since_periapsis;
            let set2 = ElementSet::Set2 {
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                mean_anomaly,
            };
            let (r1, v1) = set1.to_state(orbit.mu, orbit.planet_radius).unwrap();
            let (r2, v2) = set2.to_state(orbit.mu, orbit.planet_radius).unwrap();
            worst.assert_within("set 1 vs 2 |dr|/|r|", (r1 - r2).norm() / r1.norm(), 1e-12, orbit);
            worst.assert_within("set 1 vs 2 |dv|/|v|", (v1 - v2).norm() / v1.norm(), 1e-12, orbit);
            if family != Family::Hyperbolic {
                let set5 = set_of(ElementSetKind::Set5, orbit);
                let set4 = set_of(ElementSetKind::Set4, orbit);
                let (r5, v5) = set5.to_state(orbit.mu, orbit.planet_radius).unwrap();
                let (r4, v4) = set4.to_state(orbit.mu, orbit.planet_radius).unwrap();
                worst.assert_within("set 5 vs 4 |dr|/|r|", (r5 - r4).norm() / r4.norm(), 1e-12, orbit);
                worst.assert_within("set 5 vs 4 |dv|/|v|", (v5 - v4).norm() / v4.norm(), 1e-12, orbit);
            }
        });
        worst.report(&format!("{family:?} time sets"));
    }
}

/// Set 6 through vis-viva and the perifocal frame equals the state built directly from its
/// values: r = r (cos u n̂ + sin u m̂), v = ṙ r̂ + v_t θ̂ with n̂ the node, m̂ 90° ahead,
/// θ̂ = ĥ × r̂ and v_t = √(μ(2/r − 1/a) − ṙ²). Tolerance 1e-12 of |r| and |v|: both are a
/// few roundings of the same quantities (the vis-viva path passes through p, e, ν and
/// ω = u − ν, each to a few ε), exact in exact arithmetic even for e → 0.
#[test]
fn set_6_matches_the_direct_construction() {
    for family in Family::ALL {
        let worst = Worst::default();
        run_orbits(family, 400, |orbit| {
            let set = set_of(ElementSetKind::Set6, orbit);
            let ElementSet::Set6 {
                semi_major_axis,
                inclination,
                raan,
                arg_latitude,
                radius,
                radial_velocity,
            } = set
            else {
                unreachable!()
            };
            let (position, velocity) = set.to_state(orbit.mu, orbit.planet_radius).unwrap();
            let node = Vector3::new(raan.cos(), raan.sin(), 0.0);
            let ahead = Vector3::new(
                -inclination.cos() * raan.sin(),
                inclination.cos() * raan.cos(),
                inclination.sin(),
            );
            let radial = arg_latitude.cos() * node + arg_latitude.sin() * ahead;
            let transverse = -arg_latitude.sin() * node + arg_latitude.cos() * ahead;
            let tangential = (orbit.mu * (2.0 / radius - 1.0 / semi_major_axis)
                - radial_velocity * radial_velocity)
                .sqrt();
            let direct_position = radius * radial;
            let direct_velocity = radial_velocity * radial + tangential * transverse;
            worst.assert_within(
                "|dr|/|r|",
                (position - direct_position).norm() / radius,
                1e-12,
                orbit,
            );
            worst.assert_within(
                "|dv|/|v|",
                (velocity - direct_velocity).norm() / direct_velocity.norm(),
                1e-12,
                orbit,
            );
        });
        worst.report(&format!("{family:?} set 6 direct"));
    }
}

#[test]
fn kinds_numbers_and_values() {
    for kind in ElementSetKind::ALL {
        assert_eq!(ElementSetKind::from_number(kind.number()).unwrap(), kind);
        let values = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let set = ElementSet::from_values(kind, values);
        assert_eq!(
            (set.kind(), set.number(), set.values()),
            (kind, kind.number(), values)
        );
    }
    let numbers: Vec<u8> = ElementSetKind::ALL.iter().map(|k| k.number()).collect();
    assert_eq!(numbers, [1, 2, 3, 4, 5, 6, 10, 11]);
    for number in [0, 7, 8, 9, 12, 255] {
        match ElementSetKind::from_number(number) {
            Err(Error::InvalidValue { what, rule }) => {
                assert!(
                    what.contains("set number") && rule.contains("1, 2, 3, 4, 5, 6, 10, 11"),
                    "{rule}"
                )
            }
            other => panic!("{other:?}"),
        }
    }
}

#[test]
fn serde_round_trip() {
    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    struct Holder {
        kind: ElementSetKind,
        set: ElementSet,
    }
    for kind in ElementSetKind::ALL {
        let holder = Holder {
            kind,
            set: ElementSet::from_values(kind, [7e6, 0.1, 0.5, 1.0, 2.0, 3.0]),
        };
        let text = toml::to_string(&holder).unwrap();
        let back: Holder = toml::from_str(&text).unwrap();
        assert_eq!(back, holder);
    }
}

/// Each validation rule gives a typed error naming the set and the broken rule.
#[test]
fn invalid_inputs_are_typed_errors() {
    let (mu, planet) = (EARTH_MU, EARTH_RADIUS);
    let expect = |set: ElementSet, field: &str, rule_part: &str| match set.to_state(mu, planet) {
        Err(Error::InvalidValue { what, rule }) => {
            let prefix = format!("orbital element set {}", set.number());
            assert!(what.starts_with(&prefix), "'{what}' does not name {prefix}");
            assert!(what.contains(field), "'{what}' does not name {field}");
            assert!(rule.contains(rule_part), "'{rule}' lacks '{rule_part}'");
        }
        other => panic!("{set:?}: expected InvalidValue, got {other:?}"),
    };
    let set = ElementSet::from_values;
    use ElementSetKind::*;
    // e < 0.
    expect(set(Set1, [7e6, -0.1, 0.5, 0.0, 0.0, 0.0]), "eccentricity", ">= 0");
    expect(set(Set3, [7e6, -0.1, 0.5, 0.0, 0.0, 0.0]), "eccentricity", ">= 0");
    // a ≤ 0 with e < 1; a > 0 with e > 1.
    expect(
        set(Set10, [-7e6, 0.1, 0.5, 0.0, 0.0, 0.0]),
        "semi-major axis",
        "> 0 m for an elliptic orbit",
    );
    expect(
        set(Set1, [0.0, 0.1, 0.5, 0.0, 0.0, 0.0]),
        "semi-major axis",
        "> 0 m for an elliptic orbit",
    );
    expect(
        set(Set2, [7e6, 1.5, 0.5, 0.0, 0.0, 0.0]),
        "semi-major axis",
        "< 0 m for a hyperbolic orbit",
    );
    // e = 1 in a set needing a.
    for kind in [Set1, Set2, Set10] {
        expect(
            set(kind, [7e6, 1.0, 0.5, 0.0, 0.0, 0.0]),
            "eccentricity",
            "parabola",
        );
    }
    // Apoapsis below periapsis.
    expect(
        set(Set4, [0.5, 0.0, 4e5, 3e5, 0.0, 0.0]),
        "apoapsis_altitude",
        "must not be below periapsis_altitude",
    );
    expect(
        set(Set5, [0.5, 0.0, 4e5, 3e5, 0.0, 0.0]),
        "apoapsis_altitude",
        "must not be below periapsis_altitude",
    );
    expect(
        set(Set11, [3e5, 4e5, 0.5, 0.0, 0.0, 0.0]),
        "apoapsis_altitude",
        "must not be below periapsis_altitude",
    );
    // Periapsis inside the planet's centre.
    expect(
        set(Set4, [0.5, 0.0, -planet - 1.0, 3e5, 0.0, 0.0]),
        "periapsis_altitude",
        "must be > 0",
    );
    // i outside [0, π].
    expect(
        set(Set4, [-0.1, 0.0, 3e5, 4e5, 0.0, 0.0]),
        "inclination",
        "[0, pi]",
    );
    expect(
        set(Set6, [7e6, 3.5, 0.0, 0.0, 7e6, 0.0]),
        "inclination",
        "[0, pi]",
    );
    expect(
        set(Set11, [4e5, 3e5, PI + 1e-9, 0.0, 0.0, 0.0]),
        "inclination",
        "[0, pi]",
    );
    // p ≤ 0.
    expect(
        set(Set3, [0.0, 0.1, 0.5, 0.0, 0.0, 0.0]),
        "semi-latus rectum",
        "> 0 m",
    );
    // Set 6: a = 0, r ≤ 0, negative tangential speed² (ṙ too large, or r > 2a).
    expect(
        set(Set6, [0.0, 0.5, 0.0, 0.0, 7e6, 0.0]),
        "set 6 a",
        "must not be zero",
    );
    expect(set(Set6, [7e6, 0.5, 0.0, 0.0, -1.0, 0.0]), "radius", "> 0 m");
    expect(
        set(Set6, [7e6, 0.5, 0.0, 0.0, 7e6, 1e4]),
        "radial_velocity",
        "tangential speed squared",
    );
    expect(
        set(Set6, [7e6, 0.5, 0.0, 0.0, 1.5e7, 0.0]),
        "radial_velocity",
        "tangential speed squared",
    );
    // True anomaly beyond the asymptotes.
    expect(
        set(Set10, [-7e6, 2.0, 0.5, 2.5, 0.0, 0.0]),
        "true anomaly",
        "asymptotes",
    );
    expect(
        set(Set3, [7e6, 1.0, 0.5, 0.0, 0.0, PI]),
        "true anomaly",
        "parabola",
    );
    // μ and the planet radius.
    match set(Set10, [7e6, 0.1, 0.5, 0.0, 0.0, 0.0]).to_state(-1.0, planet) {
        Err(Error::InvalidValue { what, .. }) => assert!(what.contains("set 10 gravitational parameter")),
        other => panic!("{other:?}"),
    }
    match set(Set4, [0.5, 0.0, 3e5, 4e5, 0.0, 0.0]).to_state(mu, -1.0) {
        Err(Error::InvalidValue { what, .. }) => assert!(what.contains("set 4 planet radius")),
        other => panic!("{other:?}"),
    }
    // Any NaN or infinity is NonFinite naming the set and the value.
    for kind in ElementSetKind::ALL {
        for k in 0..6 {
            let mut values = [7e6, 0.1, 0.5, 0.2, 7e6, 0.1];
            values[k] = if k % 2 == 0 { f64::NAN } else { f64::INFINITY };
            match ElementSet::from_values(kind, values).to_state(mu, planet) {
                Err(Error::NonFinite { what }) => {
                    assert!(
                        what.contains(&format!("set {}", kind.number()))
                            && what.contains(kind.field_names()[k]),
                        "{what}"
                    )
                }
                other => panic!("{kind:?} value {k}: {other:?}"),
            }
        }
    }
    // From a state: conic restrictions and the planet radius.
    let (r, v) = to_state(mu, -7e6, 2.0, 0.5, 0.0, 0.0, 0.3).unwrap();
    for kind in [Set4, Set5, Set11] {
        match ElementSet::from_state(kind, mu, planet, r, v) {
            Err(Error::InvalidValue { what, rule }) => {
                assert!(
                    what.contains(&format!("set {}", kind.number())) && rule.contains("elliptic"),
                    "{rule}"
                )
            }
            other => panic!("{other:?}"),
        }
    }
    let (r, v) = crate::orbit::to_state_from_p(mu, 1e7, 1.0, 0.5, 0.0, 0.0, 0.3).unwrap();
    for kind in [Set1, Set2, Set6, Set10] {
        assert!(matches!(
            ElementSet::from_state(kind, mu, planet, r, v),
            Err(Error::InvalidValue { .. })
        ));
    }
    let parabola = ElementSet::from_state(Set3, mu, planet, r, v).unwrap();
    let (r_back, v_back) = parabola.to_state(mu, planet).unwrap();
    // 1e-12: a few roundings of a parabolic state, no amplification.
    assert!((r_back - r).norm() < 1e-12 * r.norm() && (v_back - v).norm() < 1e-12 * v.norm());
    assert!(matches!(
        ElementSet::from_state(Set3, mu, f64::NAN, r, v),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        ElementSet::from_state(Set3, mu, planet, r * f64::NAN, v),
        Err(Error::NonFinite { .. })
    ));
}
