//! Test support shared by the orbit module's tests: random orbits of each regime, a
//! property runner that records the worst errors, and angle comparisons. Compiled for
//! tests only (`#[cfg(test)] mod testing;` in `orbit/mod.rs`), where panicking on a failed
//! property is the point.
#![cfg(test)]

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRng, TestRunner};

use super::kepler::asymptote_true_anomaly;
use super::wrap_pi;

/// Earth's gravitational parameter (m³/s², the WGS-84/EGM2008 value, as Vallado's examples).
pub const EARTH_MU: f64 = 3.986004418e14;
/// Earth's equatorial radius (m, WGS-84).
pub const EARTH_RADIUS: f64 = 6.378137e6;
/// The Moon's gravitational parameter (m³/s², DE421's 4902.800066 km³/s²).
pub const MOON_MU: f64 = 4.902800066e12;
/// The Moon's mean radius (m, IAU).
pub const MOON_RADIUS: f64 = 1.7374e6;

/// The regimes the round trips sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// e in [0.001, 0.9], i in [1e-3, π − 1e-3].
    Elliptic,
    /// e in [1e-9, 1e-6] (log-uniform), i as elliptic.
    NearCircular,
    /// e in [0.001, 0.9], i in [0, 1e-6] or [π − 1e-6, π] (exact 0 and π included).
    NearEquatorial,
    /// e in [1e-9, 1e-6] and i as near-equatorial.
    NearCircularEquatorial,
    /// e in [0.001, 0.9], i in [π/2 + 1e-3, π − 1e-3].
    Retrograde,
    /// e in [1.1, 5], ν within 0.99 of the asymptotes, i in [1e-3, π − 1e-3].
    Hyperbolic,
}

impl Family {
    pub const ALL: [Family; 6] = [
        Family::Elliptic,
        Family::NearCircular,
        Family::NearEquatorial,
        Family::NearCircularEquatorial,
        Family::Retrograde,
        Family::Hyperbolic,
    ];

    pub fn circular(self) -> bool {
        matches!(self, Family::NearCircular | Family::NearCircularEquatorial)
    }

    pub fn equatorial(self) -> bool {
        matches!(self, Family::NearEquatorial | Family::NearCircularEquatorial)
    }
}

/// An orbit and a place on it: μ (m³/s²), planet radius R (m), a (m), e, i, Ω, ω, ν (rad).
#[derive(Debug, Clone, Copy)]
pub struct Orbit {
    pub family: Family,
    pub mu: f64,
    pub planet_radius: f64,
    pub semi_major_axis: f64,
    pub eccentricity: f64,
    pub inclination: f64,
    pub raan: f64,
    pub arg_periapsis: f64,
    pub true_anomaly: f64,
}

impl Orbit {
    pub fn semi_latus_rectum(&self) -> f64 {
        self.semi_major_axis * (1.0 - self.eccentricity) * (1.0 + self.eccentricity)
    }

    pub fn prograde(&self) -> bool {
        self.inclination < FRAC_PI_2
    }
}

/// Random orbits of `family`: Earth or Moon μ, periapsis radius 6.6e6–5e7 m.
pub fn orbits(family: Family) -> impl Strategy<Value = Orbit> {
    let planet = prop_oneof![Just((EARTH_MU, EARTH_RADIUS)), Just((MOON_MU, MOON_RADIUS))];
    let periapsis_radius = 6.6e6..5e7_f64;
    let eccentricity = match family {
        Family::Elliptic | Family::NearEquatorial | Family::Retrograde => (0.001..0.9_f64).boxed(),
        Family::NearCircular | Family::NearCircularEquatorial => {
            (-9.0..-6.0_f64).prop_map(|x| 10f64.powf(x)).boxed()
        }
        Family::Hyperbolic => (1.1..5.0_f64).boxed(),
    };
    let inclination = match family {
        Family::Elliptic | Family::NearCircular | Family::Hyperbolic => (1e-3..PI - 1e-3).boxed(),
        Family::Retrograde => (FRAC_PI_2 + 1e-3..PI - 1e-3).boxed(),
        Family::NearEquatorial | Family::NearCircularEquatorial => prop_oneof![
            Just(0.0),
            Just(PI),
            (0.0..1e-6_f64),
            (0.0..1e-6_f64).prop_map(|x| PI - x),
            (-14.0..-6.0_f64).prop_map(|x| 10f64.powf(x)),
            (-14.0..-6.0_f64).prop_map(|x| PI - 10f64.powf(x)),
        ]
        .boxed(),
    };
    let anomaly_fraction = -1.0..1.0_f64;
    (
        planet,
        periapsis_radius,
        eccentricity,
        inclination,
        0.0..TAU,
        0.0..TAU,
        anomaly_fraction,
    )
        .prop_map(
            move |(
                (mu, planet_radius),
                periapsis_radius,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                fraction,
            )| {
                let true_anomaly = if eccentricity > 1.0 {
                    0.99 * asymptote_true_anomaly(eccentricity) * fraction
                } else {
                    (fraction + 1.0) * PI
                };
                Orbit {
                    family,
                    mu,
                    planet_radius,
                    semi_major_axis: periapsis_radius / (1.0 - eccentricity),
                    eccentricity,
                    inclination,
                    raan,
                    arg_periapsis,
                    true_anomaly,
                }
            },
        )
}

/// The worst value of each named error measure seen by a property run.
#[derive(Default)]
pub struct Worst(RefCell<BTreeMap<String, f64>>);

impl Worst {
    /// Record `error` under `name` and assert it is within `tolerance`.
    pub fn assert_within(&self, name: &str, error: f64, tolerance: f64, case: &dyn std::fmt::Debug) {
        let mut map = self.0.borrow_mut();
        let entry = map.entry(name.to_string()).or_insert(0.0);
        *entry = entry.max(error);
        assert!(
            error <= tolerance,
            "{name}: error {error:e} exceeds {tolerance:e} for {case:?}"
        );
    }

    pub fn report(&self, title: &str) {
        for (name, value) in self.0.borrow().iter() {
            eprintln!("{title}: worst {name} = {value:.3e}");
        }
    }
}

/// Run `test` on `cases` orbits of `family` with a fixed seed (reproducible worst errors),
/// without failure-persistence files; panics with the (shrunk) failing orbit.
pub fn run_orbits(family: Family, cases: u32, test: impl Fn(&Orbit)) {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner =
        TestRunner::new_with_rng(config.clone(), TestRng::deterministic_rng(config.rng_algorithm));
    let result = runner.run(&orbits(family), |orbit| {
        test(&orbit);
        Ok(())
    });
    assert!(result.is_ok(), "{family:?}: {:?}", result.err());
}

/// |a − b| reduced to [0, π] (rad): the distance between two angles.
pub fn angle_error(a: f64, b: f64) -> f64 {
    wrap_pi(a - b).abs()
}

/// |a − b| / |b|.
pub fn relative_error(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}
