//! Gravity costs, each beside a hand-written baseline measured in the same run
//! (`make bench` prints the ratios):
//!
//! - `gravity_field`: one EGM2008 acceleration evaluation at degree and order 8 and 36 by
//!   the engine (Cunningham recursion on normalized solid harmonics), against a
//!   hand-written classical evaluation (normalized Legendre functions of the geocentric
//!   latitude and their latitude derivative, then ∂U/∂r, ∂U/∂φ, ∂U/∂λ turned into
//!   Cartesian components — the textbook method, e.g. Vallado §8.6.1). The two are checked
//!   to agree before timing.
//! - `leo_body_step`: one RK4 step (1 s) of a LEO body under EGM2008 8×8 in the rotating
//!   Earth frame (IAU 2006/2000A, slow terms refreshed every 60 s) plus the Sun and the Moon
//!   from DE421, through the World (loads, equations of motion, frames, the planets' frames
//!   moved every step), against a hand-written RK4 loop of the same physics on raw arrays
//!   that calls the same ephemeris, Earth-rotation and field routines directly. Needs
//!   `DYNBODY_DE421` (set by `make bench`); without it this group is skipped with a note.
//!   The same with cannonball drag (Vallado's exponential atmosphere, co-rotating) and
//!   solar radiation pressure (conical shadows of the Earth and the Moon) as load models,
//!   against the hand-written loop with the same two terms (calling the same density,
//!   geodetic-height and shadow routines).

#![allow(clippy::needless_range_loop)] // the textbook baseline indexes P̄nm by (n, m) as the formulas do

use std::hint::black_box;
use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion};
use dynbody::body::{BodyOptions, StateItems};
use dynbody::derived::PlanetShape;
use dynbody::env::spk::{Chain, SpkFile, TdbSeconds};
use dynbody::env::{
    EarthOrientation, EarthRotationModel, EarthSlowTerms, EnvironmentSpec, EphemerisSource, GravityControl,
    PlanetRotation, PlanetSpec, SharedSpk, SphericalHarmonicField,
};
use dynbody::forces::radiation::{shadow_fraction, ASTRONOMICAL_UNIT, SOLAR_FLUX_AT_1_AU, SPEED_OF_LIGHT};
use dynbody::forces::{Atmosphere, Drag, DragShape, ModelKind, RadiationShape, SolarRadiation};
use dynbody::frame::FrameState;
use dynbody::loads::LoadCategory;
use dynbody::mass::MassProperties;
use dynbody::math::{LeftQuaternion, Matrix3, Vector3};
use dynbody::time::{duration_from_seconds, parse_epoch};
use dynbody::world::World;

/// The textbook evaluation: U = μ/r Σ (R/r)^n P̄nm(sin φ)(C̄ cos mλ + S̄ sin mλ); the
/// acceleration from ∂U/∂r, ∂U/∂φ, ∂U/∂λ (Vallado, *Fundamentals of Astrodynamics*, 4th ed.,
/// eq. 8-28 and §8.6.1). Normalized Legendre functions by the standard forward column
/// recursion; dP̄nm/dφ = √((n−m)(n+m+1)/k) P̄n,m+1 − m tan φ P̄nm with k = 2 for m = 0.
struct Classical {
    mu: f64,
    radius: f64,
    degree: usize,
    c: Vec<Vec<f64>>,
    s: Vec<Vec<f64>>,
}

impl Classical {
    fn new(field: &SphericalHarmonicField, degree: usize) -> Self {
        let mut c = vec![vec![0.0; degree + 2]; degree + 2];
        let mut s = vec![vec![0.0; degree + 2]; degree + 2];
        for n in 2..=degree {
            for m in 0..=n {
                let (cnm, snm) = field.coefficient(n, m).unwrap();
                c[n][m] = cnm;
                s[n][m] = snm;
            }
        }
        Self {
            mu: field.mu(),
            radius: field.radius(),
            degree,
            c,
            s,
        }
    }

    #[inline(never)]
    fn acceleration(&self, r: &Vector3) -> Vector3 {
        const N: usize = 40;
        let nmax = self.degree;
        let rn = r.norm();
        let rho = (r.x * r.x + r.y * r.y).sqrt();
        let (sphi, cphi) = (r.z / rn, rho / rn);
        let lambda = r.y.atan2(r.x);
        let mut p = [[0.0f64; N + 2]; N + 2];
        p[0][0] = 1.0;
        for m in 1..=nmax + 1 {
            let k = if m == 1 {
                3.0f64.sqrt()
            } else {
                ((2 * m + 1) as f64 / (2 * m) as f64).sqrt()
            };
            p[m][m] = k * cphi * p[m - 1][m - 1];
        }
        for m in 0..=nmax + 1 {
            if m < nmax + 1 {
                p[m + 1][m] = ((2 * m + 3) as f64).sqrt() * sphi * p[m][m];
            }
            for n in m + 2..=nmax + 1 {
                let (nf, mf) = (n as f64, m as f64);
                let a = ((4.0 * nf * nf - 1.0) / (nf * nf - mf * mf)).sqrt();
                let b = (((nf - 1.0) * (nf - 1.0) - mf * mf) / (4.0 * (nf - 1.0) * (nf - 1.0) - 1.0)).sqrt();
                p[n][m] = a * (sphi * p[n - 1][m] - b * p[n - 2][m]);
            }
        }
        let tphi = sphi / cphi;
        let (mut du_dr, mut du_dphi, mut du_dlambda) = (0.0, 0.0, 0.0);
        let ratio = self.radius / rn;
        let mut rn_pow = ratio;
        for n in 2..=nmax {
            rn_pow *= ratio;
            let nf = n as f64;
            for m in 0..=n {
                let mf = m as f64;
                let (sm, cm) = (mf * lambda).sin_cos();
                let cs = self.c[n][m] * cm + self.s[n][m] * sm;
                let k = if m == 0 { 2.0 } else { 1.0 };
                let dp = ((nf - mf) * (nf + mf + 1.0) / k).sqrt() * p[n][m + 1] - mf * tphi * p[n][m];
                du_dr += rn_pow * (nf + 1.0) * p[n][m] * cs;
                du_dphi += rn_pow * dp * cs;
                du_dlambda += rn_pow * mf * p[n][m] * (self.s[n][m] * cm - self.c[n][m] * sm);
            }
        }
        let k = self.mu / rn;
        let du_dr = -k / rn * (1.0 + du_dr);
        let (du_dphi, du_dlambda) = (k * du_dphi, k * du_dlambda);
        let a_horizontal = du_dr / rn - r.z / (rn * rn * rho) * du_dphi;
        Vector3::new(
            a_horizontal * r.x - du_dlambda * r.y / (rho * rho),
            a_horizontal * r.y + du_dlambda * r.x / (rho * rho),
            du_dr / rn * r.z + rho / (rn * rn) * du_dphi,
        )
    }
}

fn field_bench(c: &mut Criterion) {
    let field = SphericalHarmonicField::builtin("earth_egm2008_36x36")
        .unwrap()
        .unwrap();
    let r = Vector3::new(4.1e6, -3.3e6, 4.2e6);
    let mut group = c.benchmark_group("gravity_field");
    for degree in [8usize, 36] {
        let classical = Classical::new(&field, degree);
        let engine = field.evaluate(&r, degree, degree, false).unwrap().acceleration;
        let reference = classical.acceleration(&r);
        assert!(
            (engine - reference).norm() < 1e-13 * engine.norm(),
            "degree {degree}: the baseline disagrees with the engine: {:e}",
            (engine - reference).norm() / engine.norm()
        );
        group.bench_function(format!("engine_egm2008_{degree}x{degree}"), |b| {
            b.iter(|| field.evaluate(black_box(&r), degree, degree, false).unwrap())
        });
        group.bench_function(format!("engine_egm2008_{degree}x{degree}_with_gradient"), |b| {
            b.iter(|| field.evaluate(black_box(&r), degree, degree, true).unwrap())
        });
        group.bench_function(format!("baseline_classical_{degree}x{degree}"), |b| {
            b.iter(|| classical.acceleration(black_box(&r)))
        });
    }
    group.finish();
}

const H: f64 = 1.0;
const SLOW_INTERVAL_STEPS: u32 = 60;

/// The same physics on raw arrays: translational state of a LEO body (r, v relative to the
/// Earth, ICRF) and a torque-free rotational state, RK4.
struct Raw<'a> {
    spk: &'a SpkFile,
    earth: Chain,
    moon: Chain,
    sun: Chain,
    orientation: &'a EarthOrientation,
    field: &'a SphericalHarmonicField,
    mu_sun: f64,
    mu_moon: f64,
    inertia: [f64; 3],
    /// Cannonball drag (C_D A / m, m²/kg) and radiation (C_R A / m) per unit mass; 0: off.
    drag: f64,
    radiation: f64,
}

#[derive(Clone, Copy)]
struct State {
    r: Vector3,
    v: Vector3,
    q: [f64; 4],
    w: Vector3,
}

impl Raw<'_> {
    #[inline(always)]
    fn derivative(&self, s: &State, t: TdbSeconds, tt_jd2: f64, slow: &EarthSlowTerms) -> State {
        let (earth, _) = self.spk.chain_state(&self.earth, t).unwrap();
        let (moon, _) = self.spk.chain_state(&self.moon, t).unwrap();
        let (sun, _) = self.spk.chain_state(&self.sun, t).unwrap();
        let (to_fixed, rate) = self.orientation.transform(slow, 2_451_545.0, tt_jd2);
        let r_fixed = to_fixed * s.r;
        let fixed = self.field.evaluate(&r_fixed, 8, 8, false).unwrap().acceleration;
        let third = |mu: f64, body: Vector3| {
            let d = s.r - (body - earth);
            let e = earth - body;
            -d * (mu / d.norm().powi(3)) + e * (mu / e.norm().powi(3))
        };
        let mut a = to_fixed.tr_mul(&fixed) + third(self.mu_sun, sun) + third(self.mu_moon, moon);
        if self.drag > 0.0 {
            let v_rel = s.v - to_fixed.tr_mul(&rate).cross(&s.r);
            let height = PlanetShape::wgs84()
                .position_to_geodetic(&r_fixed)
                .unwrap()
                .altitude;
            let rho = Atmosphere::Exponential.density(height);
            a -= v_rel * (0.5 * rho * self.drag * v_rel.norm());
        }
        if self.radiation > 0.0 {
            let to_sun = (sun - earth) - s.r;
            let d = to_sun.norm();
            let nu = shadow_fraction(&to_sun, &(-s.r), 6_378_137.0)
                * shadow_fraction(&to_sun, &((moon - earth) - s.r), 1_737_400.0);
            let p = nu * SOLAR_FLUX_AT_1_AU / SPEED_OF_LIGHT * (ASTRONOMICAL_UNIT / d).powi(2);
            a -= to_sun * (p * self.radiation / d);
        }
        let w = s.w;
        let l = Vector3::new(
            self.inertia[0] * w.x,
            self.inertia[1] * w.y,
            self.inertia[2] * w.z,
        );
        let wl = w.cross(&l);
        let alpha = Vector3::new(
            -wl.x / self.inertia[0],
            -wl.y / self.inertia[1],
            -wl.z / self.inertia[2],
        );
        let [q0, q1, q2, q3] = s.q;
        let (hx, hy, hz) = (-0.5 * w.x, -0.5 * w.y, -0.5 * w.z);
        let qd = [
            -(hx * q1 + hy * q2 + hz * q3),
            hx * q0 + hy * q3 - hz * q2,
            hy * q0 + hz * q1 - hx * q3,
            hz * q0 + hx * q2 - hy * q1,
        ];
        State {
            r: s.v,
            v: a,
            q: qd,
            w: alpha,
        }
    }

    #[inline(never)]
    fn step(&self, s: &mut State, t: TdbSeconds, tt_jd2: f64, slow: &EarthSlowTerms) {
        let add = |s: &State, d: &State, h: f64| State {
            r: s.r + d.r * h,
            v: s.v + d.v * h,
            q: [
                s.q[0] + h * d.q[0],
                s.q[1] + h * d.q[1],
                s.q[2] + h * d.q[2],
                s.q[3] + h * d.q[3],
            ],
            w: s.w + d.w * h,
        };
        let half = t.plus_seconds(0.5 * H);
        let k1 = self.derivative(s, t, tt_jd2, slow);
        let k2 = self.derivative(&add(s, &k1, 0.5 * H), half, tt_jd2 + 0.5 * H / 86_400.0, slow);
        let k3 = self.derivative(&add(s, &k2, 0.5 * H), half, tt_jd2 + 0.5 * H / 86_400.0, slow);
        let k4 = self.derivative(&add(s, &k3, H), t.plus_seconds(H), tt_jd2 + H / 86_400.0, slow);
        let mut o = *s;
        o.r += (k1.r + k2.r * 2.0 + k3.r * 2.0 + k4.r) * (H / 6.0);
        o.v += (k1.v + k2.v * 2.0 + k3.v * 2.0 + k4.v) * (H / 6.0);
        o.w += (k1.w + k2.w * 2.0 + k3.w * 2.0 + k4.w) * (H / 6.0);
        for k in 0..4 {
            o.q[k] += H / 6.0 * (k1.q[k] + 2.0 * k2.q[k] + 2.0 * k3.q[k] + k4.q[k]);
        }
        let n = o.q.iter().map(|x| x * x).sum::<f64>().sqrt();
        for x in &mut o.q {
            *x /= n;
        }
        *s = o;
    }
}

/// Drag (C_D A / m) and radiation (C_R A / m) of the benchmark body, m²/kg.
const DRAG_PER_MASS: f64 = 2.2 * 2.0 / 500.0;
const RADIATION_PER_MASS: f64 = 1.5 * 2.0 / 500.0;

fn leo_world(spk: Arc<SpkFile>, field: SphericalHarmonicField) -> World {
    let mut w = World::new();
    w.set_epoch(parse_epoch("2026-01-01T00:00:00 TT").unwrap())
        .unwrap();
    let mut earth = PlanetSpec::new("Earth");
    earth.field = Some(field);
    earth.rotation = Some(PlanetRotation::Earth(EarthOrientation::new(
        EarthRotationModel::Iau2006,
        None,
    )));
    let mut moon = PlanetSpec::new("Moon");
    moon.rotation = Some(PlanetRotation::None);
    w.set_environment(EnvironmentSpec {
        ephemeris: EphemerisSource::Spk(SharedSpk(spk)),
        planets: vec![earth, PlanetSpec::new("Sun"), moon],
    })
    .unwrap();
    let frame = w.frame_id("Earth.inertial").unwrap();
    let inertia = Matrix3::from_diagonal(&Vector3::new(100.0, 200.0, 300.0));
    let core = MassProperties::aligned(500.0, Vector3::zeros(), inertia, || "sat".into()).unwrap();
    let b = w.add_body("sat", core, frame, BodyOptions::default()).unwrap();
    let mut earth_control = GravityControl::new("Earth");
    earth_control.degree = Some(8);
    earth_control.order = Some(8);
    w.set_gravity_controls(
        b,
        vec![
            earth_control,
            GravityControl::new("Sun"),
            GravityControl::new("Moon"),
        ],
        false,
    )
    .unwrap();
    let s = FrameState::new(
        Vector3::new(6.778e6, 0.0, 0.0),
        Vector3::new(0.0, 4761.0, 6010.3),
        LeftQuaternion::identity(),
        Vector3::new(0.01, 0.002, -0.005),
        || "s".into(),
    )
    .unwrap();
    let comp = w.body(b).unwrap().composite_body();
    w.set_state(b, StateItems::ALL, &s, comp).unwrap();
    w.propagate_full_state(b).unwrap();
    w
}

fn leo_bench(c: &mut Criterion) {
    let Some(path) = std::env::var_os("DYNBODY_DE421") else {
        eprintln!("leo_body_step skipped: set DYNBODY_DE421 to de421.bsp (make bench does)");
        return;
    };
    let spk = Arc::new(SpkFile::load(std::path::Path::new(&path)).unwrap());
    let field = SphericalHarmonicField::builtin("earth_egm2008_36x36")
        .unwrap()
        .unwrap();
    let mut group = c.benchmark_group("leo_body_step");
    let mut w = leo_world(spk.clone(), field.clone());
    let step = duration_from_seconds(H, "step").unwrap();
    group.bench_function("engine_egm2008_8x8_sun_moon_rk4", |b| {
        b.iter(|| w.step(black_box(step)).unwrap())
    });

    let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
    let raw = Raw {
        spk: &spk,
        earth: spk.chain_to_ssb(399).unwrap(),
        moon: spk.chain_to_ssb(301).unwrap(),
        sun: spk.chain_to_ssb(10).unwrap(),
        orientation: &orientation,
        field: &field,
        mu_sun: dynbody::env::default_mu("Sun").unwrap(),
        mu_moon: dynbody::env::default_mu("Moon").unwrap(),
        inertia: [100.0, 200.0, 300.0],
        drag: 0.0,
        radiation: 0.0,
    };
    let epoch = parse_epoch("2026-01-01T00:00:00 TT").unwrap();
    let mut t = TdbSeconds::from_epoch(&epoch);
    // TT days past J2000.
    let mut tt_jd2 = (epoch - parse_epoch("2000-01-01T12:00:00 TT").unwrap()).to_seconds() / 86_400.0;
    let mut slow = orientation.slow_terms(2_451_545.0, tt_jd2).unwrap();
    let mut s = State {
        r: Vector3::new(6.778e6, 0.0, 0.0),
        v: Vector3::new(0.0, 4761.0, 6010.3),
        q: [1.0, 0.0, 0.0, 0.0],
        w: Vector3::new(0.01, 0.002, -0.005),
    };
    let s0 = s;
    let mut steps = 0u32;
    group.bench_function("baseline_hand_written_rk4_same_physics", |b| {
        b.iter(|| {
            if steps % SLOW_INTERVAL_STEPS == 0 {
                slow = orientation.slow_terms(2_451_545.0, tt_jd2).unwrap();
            }
            raw.step(black_box(&mut s), t, tt_jd2, &slow);
            t = t.plus_seconds(H);
            tt_jd2 += H / 86_400.0;
            steps += 1;
        })
    });

    // The same with cannonball drag (exponential atmosphere) and radiation pressure
    // (conical shadows of the Earth and the Moon) as load models.
    let mut w = leo_world(spk.clone(), field.clone());
    let b = w.body_id("sat").unwrap();
    w.add_load_model(
        b,
        "drag",
        LoadCategory::Environmental,
        ModelKind::Drag(Drag {
            planet: "Earth".into(),
            atmosphere: Atmosphere::Exponential,
            shape: DragShape::Cannonball {
                area: 2.0,
                drag_coefficient: 2.2,
            },
        }),
    )
    .unwrap();
    w.add_load_model(
        b,
        "srp",
        LoadCategory::Environmental,
        ModelKind::SolarRadiation(SolarRadiation {
            occulters: vec!["Earth".into(), "Moon".into()],
            shape: RadiationShape::Cannonball {
                area: 2.0,
                coefficient: 1.5,
            },
        }),
    )
    .unwrap();
    group.bench_function("engine_8x8_sun_moon_drag_srp_rk4", |b| {
        b.iter(|| w.step(black_box(step)).unwrap())
    });
    let raw = Raw {
        drag: DRAG_PER_MASS,
        radiation: RADIATION_PER_MASS,
        ..raw
    };
    let mut s = s0;
    let mut t = TdbSeconds::from_epoch(&epoch);
    let mut tt_jd2 = (epoch - parse_epoch("2000-01-01T12:00:00 TT").unwrap()).to_seconds() / 86_400.0;
    let mut steps = 0u32;
    group.bench_function("baseline_hand_written_drag_srp", |b| {
        b.iter(|| {
            if steps % SLOW_INTERVAL_STEPS == 0 {
                slow = orientation.slow_terms(2_451_545.0, tt_jd2).unwrap();
            }
            raw.step(black_box(&mut s), t, tt_jd2, &slow);
            t = t.plus_seconds(H);
            tt_jd2 += H / 86_400.0;
            steps += 1;
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = field_bench, leo_bench
}
criterion_main!(benches);
