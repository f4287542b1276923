//! The full set of Keplerian elements derived from a Cartesian state (JEOD's
//! `OrbitalElements`), and the state from elements through the perifocal frame.
//!
//! From a state: Vallado, *Fundamentals of Astrodynamics and Applications*, 4th ed.,
//! Algorithm 9 (RV2COE), with the in-plane angles measured by `atan2` in an orthonormal basis
//! of the orbit plane (the node direction and the direction 90° ahead of it in the direction
//! of motion) instead of by `acos` with quadrant checks, so that every angle keeps full
//! precision near 0 and π. To a state: Algorithm 10 (COE2RV).
//!
//! # Singular cases
//! Where an angle is undefined it is set by convention and the whole orientation goes into
//! the angle measured after it, so that the elements always reproduce the state:
//!
//! | case | test | convention |
//! |---|---|---|
//! | circular | `e <` [`CIRCULAR_TOLERANCE`] | ω = 0: ν is measured from the ascending node (ν = u, the argument of latitude) |
//! | equatorial | `i <` [`EQUATORIAL_TOLERANCE`] or `i > π −` [`EQUATORIAL_TOLERANCE`] | Ω = 0: the x axis stands in for the node, ω is measured from it (the longitude of periapsis) |
//! | circular and equatorial | both | Ω = ω = 0: ν is measured from the x axis (ν = the true longitude) |
//! | parabolic | `|e − 1| <` [`PARABOLIC_TOLERANCE`] | a = ∞, Barker's anomalies (see [`kepler`](super::kepler)) |
//!
//! All in-plane angles (ω, ν, u and the true longitude) are measured in the direction of
//! motion, i.e. positive about the angular momentum; for a retrograde equatorial orbit this
//! is clockwise seen from +z, and the periapsis then lies at the angle `−ω` from the x axis.
//! The computed e and i are kept as they are (not forced to 0 or π): the state error of the
//! conventions is then at most about `2e·r` resp. `2i·r` (the radius `p/(1 + e cos ν)` and
//! the flight-path angle move by that order when ν is shifted by ω; the orbit plane tilts
//! about the x axis instead of the node), below 2e-11 of the radius.
//!
//! A rectilinear state (`|r × v| ≤ 8ε |r| |v|`, which includes `v = 0`) and `r = 0` have no
//! orbit plane and are errors.

use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

use super::kepler::{
    asymptote_true_anomaly, eccentric_from_true_unchecked, hyperbolic_from_true_unchecked,
    mean_from_eccentric_unchecked, mean_from_hyperbolic_unchecked, mean_from_parabolic_unchecked,
    parabolic_from_true_unchecked,
};
use super::{check_finite, check_gravitational_parameter, check_inclination, invalid, wrap_pi, wrap_two_pi};
use crate::error::{Error, Result};
use crate::math::{finite_vector, Vector3};

/// Below this eccentricity an orbit is treated as circular (ω = 0). The eccentricity vector
/// `(v × h)/μ − r/|r|` is the difference of two terms of size ≈ 1, so it carries an absolute
/// round-off of a few ε ≈ 1e-15: below 1e-11 its direction, hence ω, is uncertain by more than
/// 1e-4 rad and is meaningless, while setting ω = 0 (and ν = u) moves the reproduced state by
/// no more than about `2e·r` < 2e-11 `r`.
pub const CIRCULAR_TOLERANCE: f64 = 1e-11;

/// Within this angle (rad) of 0 or π an orbit is treated as equatorial (Ω = 0). The node
/// direction `z × h` has a length of `|h| sin i` and an absolute round-off of a few ε `|h|`,
/// so below 1e-11 rad its direction, hence Ω, is uncertain by more than 1e-4 rad, while the
/// convention (the plane tilted about the x axis instead of the node) moves the reproduced
/// state by no more than about `2i·r` < 2e-11 `r`.
pub const EQUATORIAL_TOLERANCE: f64 = 1e-11;

/// Within this distance of 1 an eccentricity is treated as parabolic (a = ∞). The
/// eccentricity carries an absolute round-off of a few ε, so within 1e-11 of 1 the
/// semi-major axis `p/(1 − e²)` is known to no better than about 1e-4 relative (and within
/// a few ε of 1 not even in sign); the anomalies then follow Barker's equation, which differs from Kepler's by
/// a relative `O(|1 − e|·(1 + tan²(ν/2)))`.
pub const PARABOLIC_TOLERANCE: f64 = 1e-11;

/// `|r × v|` at or below this multiple of `|r| |v|` is rectilinear: the cross product's own
/// round-off is a few ε `|r| |v|`, so its direction (the orbit plane) is undefined.
const RECTILINEAR_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// The type of conic section of an orbit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Conic {
    /// `e < 1` (including circular): closed, `a > 0`.
    Elliptic,
    /// `|e − 1| <` [`PARABOLIC_TOLERANCE`]: open, `a = ∞`.
    Parabolic,
    /// `e > 1`: open, `a < 0`.
    Hyperbolic,
}

/// The Keplerian elements and derived quantities of a two-body orbit (JEOD's
/// `OrbitalElements`), computed from a Cartesian state by [`OrbitalElements::from_state`].
///
/// Angles are in rad and measured in the axes of the state's frame (inclination from its z
/// axis, the node from its x axis; see the module doc for the singular cases and the
/// direction of the in-plane angles). Ranges: for an elliptic orbit ν, E, M in `[0, 2π)` and
/// the time since periapsis in `[0, period)`; for a hyperbolic orbit ν in `(−ν∞, ν∞)`
/// (`ν∞ = acos(−1/e)`) and H, M and the time since periapsis signed, negative before
/// periapsis; for a parabolic orbit ν in `(−π, π)` and D, M and the time signed likewise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OrbitalElements {
    /// The gravitational parameter μ the elements were computed with (m³/s²).
    pub gravitational_parameter: f64,
    /// The conic section (elliptic, parabolic or hyperbolic).
    pub conic: Conic,
    /// `e <` [`CIRCULAR_TOLERANCE`]: ω was set to 0 and ν is measured from the node.
    pub circular: bool,
    /// `i` within [`EQUATORIAL_TOLERANCE`] of 0 or π: Ω was set to 0 and the x axis stands in
    /// for the node.
    pub equatorial: bool,
    /// Semi-major axis a (m): `p/(1 − e²)`, positive for elliptic, negative for hyperbolic,
    /// `f64::INFINITY` for parabolic orbits.
    pub semi_major_axis: f64,
    /// Eccentricity e, the magnitude of the eccentricity vector (dimensionless, ≥ 0).
    pub eccentricity: f64,
    /// Inclination i of the orbit plane to the frame's x–y plane (rad, `[0, π]`; above π/2
    /// the orbit is retrograde).
    pub inclination: f64,
    /// Right ascension of the ascending node Ω, from the frame's x axis about its z axis (rad,
    /// `[0, 2π)`; 0 for an equatorial orbit).
    pub raan: f64,
    /// Argument of periapsis ω, from the node (the x axis for an equatorial orbit) to the
    /// periapsis in the direction of motion (rad, `[0, 2π)`; 0 for a circular orbit).
    pub arg_periapsis: f64,
    /// True anomaly ν, from the periapsis (the node or x axis for a circular orbit) to the
    /// position in the direction of motion (rad; range in the type doc).
    pub true_anomaly: f64,
    /// Mean anomaly M (rad): `E − e sin E` (elliptic), `e sinh H − H` (hyperbolic) or
    /// `D + D³/3` (parabolic); `M = n · time_since_periapsis`.
    pub mean_anomaly: f64,
    /// The auxiliary anomaly (rad): the eccentric anomaly E (elliptic), the hyperbolic anomaly
    /// H (hyperbolic) or the parabolic anomaly `D = tan(ν/2)` (parabolic, dimensionless).
    pub eccentric_anomaly: f64,
    /// Semi-latus rectum `p = h²/μ` (m).
    pub semi_latus_rectum: f64,
    /// Periapsis radius `p/(1 + e)` from the planet's centre (m).
    pub periapsis_radius: f64,
    /// Apoapsis radius `a(1 + e)` from the planet's centre (m); `f64::INFINITY` for open orbits.
    pub apoapsis_radius: f64,
    /// Mean motion n (rad/s): `√(μ/|a|³)`, or `2√(μ/p³)` for a parabola (Barker).
    pub mean_motion: f64,
    /// Orbital period `2π/n` (s); `f64::INFINITY` for open orbits.
    pub period: f64,
    /// Time since the last periapsis passage `M/n` (s); for a circular orbit, since the node
    /// passage (since the x axis when also equatorial).
    pub time_since_periapsis: f64,
    /// Argument of latitude `u = ω + ν`, from the node (x axis if equatorial) to the position
    /// in the direction of motion (rad, `[0, 2π)`).
    pub arg_latitude: f64,
    /// True longitude `Ω + ω + ν` (rad, `[0, 2π)`).
    pub true_longitude: f64,
    /// Specific orbital energy `−μ/(2a)` (J/kg = m²/s²), equal to `v²/2 − μ/r` to round-off;
    /// 0 for a parabola.
    pub specific_energy: f64,
    /// Specific angular momentum vector `h = r × v` (m²/s), in the state's frame.
    pub angular_momentum: Vector3,
    /// `|h|` (m²/s).
    pub angular_momentum_magnitude: f64,
    /// Distance from the planet's centre `|r|` (m).
    pub radius: f64,
    /// Radial velocity `ṙ = r·v/|r|` (m/s), positive moving away from the planet.
    pub radial_velocity: f64,
    /// Speed `|v|` (m/s).
    pub speed: f64,
}

impl OrbitalElements {
    /// The elements of the orbit through the state `position` (m), `velocity` (m/s) of the
    /// body relative to the planet's centre, in the axes of any frame, under the
    /// gravitational parameter `mu` (m³/s²). Vallado 4th ed. Algorithm 9 (RV2COE); singular
    /// cases as in the module doc, never NaN.
    ///
    /// # Errors
    /// `NonFinite` for NaN or infinite inputs (or a state whose magnitudes overflow);
    /// `InvalidValue` for `mu ≤ 0`, `position = 0`, or a rectilinear state.
    pub fn from_state(mu: f64, position: Vector3, velocity: Vector3) -> Result<OrbitalElements> {
        check_gravitational_parameter("orbital elements", mu)?;
        finite_vector(|| "orbital elements position".into(), position)?;
        finite_vector(|| "orbital elements velocity".into(), velocity)?;
        let radius = position.norm();
        let speed = velocity.norm();
        let angular_momentum = position.cross(&velocity);
        let h = angular_momentum.norm();
        Error::check_finite(
            || "orbital elements state magnitudes (overflow)".into(),
            &[radius, speed, h],
        )?;
        if radius == 0.0 {
            return Err(invalid(
                "orbital elements position",
                "must not be zero: the body is at the planet's centre",
            ));
        }
        if h <= RECTILINEAR_TOLERANCE * radius * speed {
            return Err(invalid(
                "orbital elements state",
                format!(
                    "must not be rectilinear: |r x v| = {h:e} m^2/s is zero to round-off (<= 8 eps |r| |v|), so the orbit plane is undefined"
                ),
            ));
        }
        let unit_normal = angular_momentum / h;
        let semi_latus_rectum = h * h / mu;
        let eccentricity_vector = velocity.cross(&angular_momentum) / mu - position / radius;
        let eccentricity = eccentricity_vector.norm();
        let conic = if (eccentricity - 1.0).abs() < PARABOLIC_TOLERANCE {
            Conic::Parabolic
        } else if eccentricity < 1.0 {
            Conic::Elliptic
        } else {
            Conic::Hyperbolic
        };

        let inclination = angular_momentum
            .x
            .hypot(angular_momentum.y)
            .atan2(angular_momentum.z);
        let equatorial = !(EQUATORIAL_TOLERANCE..=PI - EQUATORIAL_TOLERANCE).contains(&inclination);
        let raan = if equatorial {
            0.0
        } else {
            wrap_two_pi(angular_momentum.x.atan2(-angular_momentum.y))
        };
        // In-plane basis: the node direction and the direction 90° ahead of it in the
        // direction of motion (for an equatorial orbit the x axis stands in for the node).
        let node = Vector3::new(raan.cos(), raan.sin(), 0.0);
        let ahead = unit_normal.cross(&node);
        let in_plane_angle = |w: &Vector3| w.dot(&ahead).atan2(w.dot(&node));
        let circular = eccentricity < CIRCULAR_TOLERANCE;
        let arg_periapsis = if circular {
            0.0
        } else {
            wrap_two_pi(in_plane_angle(&eccentricity_vector))
        };
        let arg_latitude = wrap_two_pi(in_plane_angle(&position));
        let true_anomaly = match conic {
            Conic::Elliptic => wrap_two_pi(arg_latitude - arg_periapsis),
            Conic::Parabolic | Conic::Hyperbolic => wrap_pi(arg_latitude - arg_periapsis),
        };
        let radial_velocity = position.dot(&velocity) / radius;

        let (semi_major_axis, eccentric_anomaly, mean_anomaly, mean_motion, period, apoapsis_radius) =
            match conic {
                Conic::Elliptic => {
                    let a = semi_latus_rectum / ((1.0 - eccentricity) * (1.0 + eccentricity));
                    let eccentric = eccentric_from_true_unchecked(true_anomaly, eccentricity);
                    let mean = wrap_two_pi(mean_from_eccentric_unchecked(eccentric, eccentricity));
                    let n = (mu / (a * a * a)).sqrt();
                    (a, eccentric, mean, n, TAU / n, a * (1.0 + eccentricity))
                }
                Conic::Hyperbolic => {
                    let a = semi_latus_rectum / ((1.0 - eccentricity) * (1.0 + eccentricity));
                    // ν comes from a real state, so it lies inside the asymptotes; should
                    // round-off put it on or past one (a radius ~1e15 p), fall back to
                    // e sinh H = r·v/√(μ|a|), which needs no ν.
                    let hyperbolic = hyperbolic_from_true_unchecked(true_anomaly, eccentricity)
                        .unwrap_or_else(|_| {
                            (radius * radial_velocity / (eccentricity * (-mu * a).sqrt())).asinh()
                        });
                    let mean = mean_from_hyperbolic_unchecked(hyperbolic, eccentricity);
                    let n = (mu / -(a * a * a)).sqrt();
                    (a, hyperbolic, mean, n, f64::INFINITY, f64::INFINITY)
                }
                Conic::Parabolic => {
                    // D = tan(ν/2) = r·v/√(μp) (the latter if round-off put ν on ±π).
                    let parabolic = parabolic_from_true_unchecked(true_anomaly)
                        .unwrap_or_else(|_| radius * radial_velocity / (mu * semi_latus_rectum).sqrt());
                    let mean = mean_from_parabolic_unchecked(parabolic);
                    let n = 2.0 * (mu / (semi_latus_rectum * semi_latus_rectum * semi_latus_rectum)).sqrt();
                    (f64::INFINITY, parabolic, mean, n, f64::INFINITY, f64::INFINITY)
                }
            };
        let specific_energy = match conic {
            Conic::Parabolic => 0.0,
            Conic::Elliptic | Conic::Hyperbolic => -mu / (2.0 * semi_major_axis),
        };

        Ok(OrbitalElements {
            gravitational_parameter: mu,
            conic,
            circular,
            equatorial,
            semi_major_axis,
            eccentricity,
            inclination,
            raan,
            arg_periapsis,
            true_anomaly,
            mean_anomaly,
            eccentric_anomaly,
            semi_latus_rectum,
            periapsis_radius: semi_latus_rectum / (1.0 + eccentricity),
            apoapsis_radius,
            mean_motion,
            period,
            time_since_periapsis: mean_anomaly / mean_motion,
            arg_latitude,
            true_longitude: wrap_two_pi(raan + arg_latitude),
            specific_energy,
            angular_momentum,
            angular_momentum_magnitude: h,
            radius,
            radial_velocity,
            speed,
        })
    }

    /// The state (position in m, velocity in m/s, relative to the planet's centre in the
    /// frame the elements were computed in) these elements describe, from p, e, i, Ω, ω, ν
    /// through the perifocal frame ([`to_state_from_p`]).
    pub fn to_state(&self) -> Result<(Vector3, Vector3)> {
        state_from_p(
            "orbital elements",
            self.gravitational_parameter,
            self.semi_latus_rectum,
            self.eccentricity,
            self.inclination,
            self.raan,
            self.arg_periapsis,
            self.true_anomaly,
        )
    }
}

/// The state of an elliptic (`0 ≤ e < 1`, `a > 0`) or hyperbolic (`e > 1`, `a < 0`) orbit from
/// its classical elements: semi-major axis `a` (m), eccentricity `e`, inclination `i` (rad,
/// `[0, π]`), right ascension of the ascending node `raan` Ω, argument of periapsis ω and true
/// anomaly ν (rad, any finite values), under the gravitational parameter `mu` (m³/s²).
/// Returns the position (m) and velocity (m/s) relative to the planet's centre in the frame
/// the angles are measured in. Through the perifocal frame, Vallado 4th ed. Algorithm 10
/// (COE2RV), with `p = a(1 − e)(1 + e)`. For a circular orbit pass ω = 0 and the argument of
/// latitude as ν; for an equatorial one Ω = 0 and the longitude of periapsis as ω.
///
/// # Errors
/// `NonFinite` for NaN or infinite inputs; `InvalidValue` for `mu ≤ 0`, `e < 0`, `e = 1` (a
/// parabola has no finite `a`: use [`to_state_from_p`]), `a ≤ 0` with `e < 1`, `a ≥ 0` with
/// `e > 1`, `i` outside `[0, π]`, or a hyperbolic ν on or beyond the asymptotes.
pub fn to_state(
    mu: f64,
    semi_major_axis: f64,
    eccentricity: f64,
    inclination: f64,
    raan: f64,
    arg_periapsis: f64,
    true_anomaly: f64,
) -> Result<(Vector3, Vector3)> {
    state_from_semi_major_axis(
        "orbital elements",
        mu,
        semi_major_axis,
        eccentricity,
        inclination,
        raan,
        arg_periapsis,
        true_anomaly,
    )
}

/// The state of any conic (`e ≥ 0`, including the parabola `e = 1`) from its semi-latus
/// rectum `p` (m, > 0), eccentricity `e`, inclination `i` (rad, `[0, π]`), Ω, ω and ν (rad),
/// under `mu` (m³/s²): position (m) and velocity (m/s) relative to the planet's centre, as
/// [`to_state`] (Vallado 4th ed. Algorithm 10, COE2RV).
///
/// # Errors
/// `NonFinite` for NaN or infinite inputs; `InvalidValue` for `mu ≤ 0`, `p ≤ 0`, `e < 0`, `i`
/// outside `[0, π]`, or ν on or beyond the asymptotes (`1 + e cos ν ≤ 0`: for `e = 1`, ν = π).
pub fn to_state_from_p(
    mu: f64,
    semi_latus_rectum: f64,
    eccentricity: f64,
    inclination: f64,
    raan: f64,
    arg_periapsis: f64,
    true_anomaly: f64,
) -> Result<(Vector3, Vector3)> {
    state_from_p(
        "orbital elements",
        mu,
        semi_latus_rectum,
        eccentricity,
        inclination,
        raan,
        arg_periapsis,
        true_anomaly,
    )
}

/// `e ≥ 0` and finite; errors name `context`.
pub(crate) fn check_eccentricity(context: &str, eccentricity: f64) -> Result<()> {
    check_finite(|| format!("{context} eccentricity"), eccentricity)?;
    if eccentricity >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            format!("{context} eccentricity"),
            format!("must be >= 0 (got {eccentricity})"),
        ))
    }
}

/// The semi-major axis must be finite and agree in sign with the eccentricity (`a > 0` for
/// `e < 1`, `a < 0` for `e > 1`); `e = 1` has no finite semi-major axis.
pub(crate) fn check_semi_major_axis(context: &str, semi_major_axis: f64, eccentricity: f64) -> Result<()> {
    check_eccentricity(context, eccentricity)?;
    check_finite(|| format!("{context} semi-major axis"), semi_major_axis)?;
    if eccentricity == 1.0 {
        Err(invalid(
            format!("{context} eccentricity"),
            "must not be 1 with a semi-major axis: a parabola has an infinite semi-major axis (give the semi-latus rectum instead: element set 3 or to_state_from_p)",
        ))
    } else if eccentricity < 1.0 && semi_major_axis <= 0.0 {
        Err(invalid(
            format!("{context} semi-major axis"),
            format!("must be > 0 m for an elliptic orbit (e = {eccentricity} < 1; got {semi_major_axis} m)"),
        ))
    } else if eccentricity > 1.0 && semi_major_axis >= 0.0 {
        Err(invalid(
            format!("{context} semi-major axis"),
            format!("must be < 0 m for a hyperbolic orbit (e = {eccentricity} > 1; got {semi_major_axis} m)"),
        ))
    } else {
        Ok(())
    }
}

/// [`to_state`] with errors naming `context`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn state_from_semi_major_axis(
    context: &str,
    mu: f64,
    semi_major_axis: f64,
    eccentricity: f64,
    inclination: f64,
    raan: f64,
    arg_periapsis: f64,
    true_anomaly: f64,
) -> Result<(Vector3, Vector3)> {
    check_gravitational_parameter(context, mu)?;
    check_semi_major_axis(context, semi_major_axis, eccentricity)?;
    let semi_latus_rectum = semi_major_axis * (1.0 - eccentricity) * (1.0 + eccentricity);
    state_from_p(
        context,
        mu,
        semi_latus_rectum,
        eccentricity,
        inclination,
        raan,
        arg_periapsis,
        true_anomaly,
    )
}

/// [`to_state_from_p`] with errors naming `context`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn state_from_p(
    context: &str,
    mu: f64,
    semi_latus_rectum: f64,
    eccentricity: f64,
    inclination: f64,
    raan: f64,
    arg_periapsis: f64,
    true_anomaly: f64,
) -> Result<(Vector3, Vector3)> {
    check_gravitational_parameter(context, mu)?;
    check_finite(|| format!("{context} semi-latus rectum"), semi_latus_rectum)?;
    if semi_latus_rectum <= 0.0 {
        return Err(invalid(
            format!("{context} semi-latus rectum"),
            format!("must be > 0 m (got {semi_latus_rectum} m)"),
        ));
    }
    check_eccentricity(context, eccentricity)?;
    check_inclination(context, inclination)?;
    check_finite(
        || format!("{context} right ascension of the ascending node"),
        raan,
    )?;
    check_finite(|| format!("{context} argument of periapsis"), arg_periapsis)?;
    check_finite(|| format!("{context} true anomaly"), true_anomaly)?;

    let (sin_nu, cos_nu) = true_anomaly.sin_cos();
    let denominator = 1.0 + eccentricity * cos_nu;
    let outside = || {
        let rule = if eccentricity > 1.0 {
            format!(
                "must lie strictly between the asymptotes of the hyperbola, |nu| < acos(-1/e) = {} rad for e = {eccentricity} (got {true_anomaly} rad)",
                asymptote_true_anomaly(eccentricity)
            )
        } else {
            format!("must not be pi rad on a parabola: the point at infinity (got {true_anomaly} rad)")
        };
        invalid(format!("{context} true anomaly"), rule)
    };
    if denominator.is_nan() || denominator <= 0.0 {
        return Err(outside());
    }
    let radius = semi_latus_rectum / denominator;
    let speed_scale = (mu / semi_latus_rectum).sqrt();
    // Perifocal components: P towards periapsis, Q 90° ahead in the direction of motion.
    let position_p = radius * cos_nu;
    let position_q = radius * sin_nu;
    let velocity_p = -speed_scale * sin_nu;
    let velocity_q = speed_scale * (eccentricity + cos_nu);
    let (sin_raan, cos_raan) = raan.sin_cos();
    let (sin_i, cos_i) = inclination.sin_cos();
    let (sin_w, cos_w) = arg_periapsis.sin_cos();
    // Columns of R3(−Ω) R1(−i) R3(−ω): the perifocal axes in the frame's axes.
    let axis_p = Vector3::new(
        cos_raan * cos_w - sin_raan * sin_w * cos_i,
        sin_raan * cos_w + cos_raan * sin_w * cos_i,
        sin_w * sin_i,
    );
    let axis_q = Vector3::new(
        -cos_raan * sin_w - sin_raan * cos_w * cos_i,
        -sin_raan * sin_w + cos_raan * cos_w * cos_i,
        cos_w * sin_i,
    );
    let position = position_p * axis_p + position_q * axis_q;
    let velocity = velocity_p * axis_p + velocity_q * axis_q;
    // Only non-finite when the radius overflows (1 + e cos ν within ~1e-308 p of 0, or p
    // itself near f64::MAX).
    finite_vector(|| format!("{context} position (overflow)"), position)?;
    finite_vector(|| format!("{context} velocity (overflow)"), velocity)?;
    Ok((position, velocity))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orbit::kepler::{mean_from_true, true_from_mean};
    use crate::orbit::testing::{angle_error, relative_error, run_orbits, Family, Orbit, Worst, EARTH_MU};

    fn state_of(orbit: &Orbit) -> (Vector3, Vector3) {
        to_state(
            orbit.mu,
            orbit.semi_major_axis,
            orbit.eccentricity,
            orbit.inclination,
            orbit.raan,
            orbit.arg_periapsis,
            orbit.true_anomaly,
        )
        .unwrap()
    }

    fn assert_no_nan(elements: &OrbitalElements) {
        let scalars = [
            elements.semi_major_axis,
            elements.eccentricity,
            elements.inclination,
            elements.raan,
            elements.arg_periapsis,
            elements.true_anomaly,
            elements.mean_anomaly,
            elements.eccentric_anomaly,
            elements.semi_latus_rectum,
            elements.periapsis_radius,
            elements.apoapsis_radius,
            elements.mean_motion,
            elements.period,
            elements.time_since_periapsis,
            elements.arg_latitude,
            elements.true_longitude,
            elements.specific_energy,
            elements.angular_momentum_magnitude,
            elements.radius,
            elements.radial_velocity,
            elements.speed,
        ];
        assert!(scalars.iter().all(|x| !x.is_nan()), "NaN in {elements:?}");
        for angle in [
            elements.raan,
            elements.arg_periapsis,
            elements.arg_latitude,
            elements.true_longitude,
        ] {
            assert!(
                (0.0..TAU).contains(&angle),
                "angle {angle} outside [0, 2pi) in {elements:?}"
            );
        }
        assert!((0.0..=PI).contains(&elements.inclination));
    }

    /// Elements → state → elements and state → elements → state for every regime, μ of the
    /// Earth and the Moon, periapsis radii 6.6e6–5e7 m (testing.rs).
    ///
    /// Tolerances (the requirement): 1e-10 relative on a, p and the periapsis radius and 1e-10 rad
    /// on the angles where they are defined; in the singular regimes the defined combinations
    /// (u = ω + ν for near-circular orbits; Ω ± ω, the longitude of periapsis, for
    /// near-equatorial ones with + prograde and − retrograde; Ω ± (ω + ν) when both) and the
    /// state itself. e is compared relatively (1e-10) where e ≥ 1e-3 and absolutely
    /// (1e-13) for the near-circular orbits: the eccentricity vector is a difference of unit-
    /// size terms, so its round-off is absolute, a few ε (≈ 1e-15; 1e-13 leaves a factor 50).
    /// The mean anomaly is compared to 1e-10 × max(1, |M|) rad (hyperbolic M grows without
    /// bound and its round-off with it). The reproduced state: 1e-10 of |r| and of |v|.
    #[test]
    fn round_trips_in_every_regime() {
        for family in Family::ALL {
            let worst = Worst::default();
            run_orbits(family, 1500, |orbit| {
                let (position, velocity) = state_of(orbit);
                let elements = OrbitalElements::from_state(orbit.mu, position, velocity).unwrap();
                assert_no_nan(&elements);
                worst.assert_within(
                    "a",
                    relative_error(elements.semi_major_axis, orbit.semi_major_axis),
                    1e-10,
                    orbit,
                );
                worst.assert_within(
                    "p",
                    relative_error(elements.semi_latus_rectum, orbit.semi_latus_rectum()),
                    1e-10,
                    orbit,
                );
                let periapsis = orbit.semi_major_axis * (1.0 - orbit.eccentricity);
                worst.assert_within(
                    "periapsis radius",
                    relative_error(elements.periapsis_radius, periapsis),
                    1e-10,
                    orbit,
                );
                if family.circular() {
                    worst.assert_within(
                        "e (absolute)",
                        (elements.eccentricity - orbit.eccentricity).abs(),
                        1e-13,
                        orbit,
                    );
                } else {
                    worst.assert_within(
                        "e",
                        relative_error(elements.eccentricity, orbit.eccentricity),
                        1e-10,
                        orbit,
                    );
                }
                worst.assert_within(
                    "i",
                    (elements.inclination - orbit.inclination).abs(),
                    1e-10,
                    orbit,
                );
                let sign = if orbit.prograde() { 1.0 } else { -1.0 };
                let latitude_in = orbit.arg_periapsis + orbit.true_anomaly;
                let latitude_out = elements.arg_periapsis + elements.true_anomaly;
                match (family.circular(), family.equatorial()) {
                    (false, false) => {
                        worst.assert_within("raan", angle_error(elements.raan, orbit.raan), 1e-10, orbit);
                        worst.assert_within(
                            "arg_periapsis",
                            angle_error(elements.arg_periapsis, orbit.arg_periapsis),
                            1e-10,
                            orbit,
                        );
                        worst.assert_within(
                            "true_anomaly",
                            angle_error(elements.true_anomaly, orbit.true_anomaly),
                            1e-10,
                            orbit,
                        );
                        let mean = mean_from_true(orbit.true_anomaly, orbit.eccentricity).unwrap();
                        let tolerance = 1e-10 * mean.abs().max(1.0);
                        worst.assert_within(
                            "mean_anomaly / max(1, |M|)",
                            angle_error(elements.mean_anomaly, mean) / mean.abs().max(1.0),
                            1e-10,
                            orbit,
                        );
                        assert!(angle_error(elements.mean_anomaly, mean) <= tolerance);
                    }
                    (true, false) => {
                        worst.assert_within("raan", angle_error(elements.raan, orbit.raan), 1e-10, orbit);
                        worst.assert_within(
                            "u = arg_periapsis + true_anomaly",
                            angle_error(latitude_out, latitude_in),
                            1e-10,
                            orbit,
                        );
                        worst.assert_within(
                            "arg_latitude",
                            angle_error(elements.arg_latitude, latitude_in),
                            1e-10,
                            orbit,
                        );
                    }
                    (false, true) => {
                        let longitude_in = orbit.raan + sign * orbit.arg_periapsis;
                        let longitude_out = elements.raan + sign * elements.arg_periapsis;
                        worst.assert_within(
                            "raan +- arg_periapsis",
                            angle_error(longitude_out, longitude_in),
                            1e-10,
                            orbit,
                        );
                        worst.assert_within(
                            "true_anomaly",
                            angle_error(elements.true_anomaly, orbit.true_anomaly),
                            1e-10,
                            orbit,
                        );
                    }
                    (true, true) => {
                        let longitude_in = orbit.raan + sign * latitude_in;
                        let longitude_out = elements.raan + sign * latitude_out;
                        worst.assert_within(
                            "raan +- (arg_periapsis + true_anomaly)",
                            angle_error(longitude_out, longitude_in),
                            1e-10,
                            orbit,
                        );
                    }
                }
                if elements.equatorial {
                    assert_eq!(elements.raan, 0.0);
                }
                let (position_back, velocity_back) = elements.to_state().unwrap();
                worst.assert_within(
                    "state |dr|/|r|",
                    (position_back - position).norm() / position.norm(),
                    1e-10,
                    orbit,
                );
                worst.assert_within(
                    "state |dv|/|v|",
                    (velocity_back - velocity).norm() / velocity.norm(),
                    1e-10,
                    orbit,
                );
                // The time since periapsis and the mean anomaly agree with the mean motion.
                assert!(
                    (elements.time_since_periapsis * elements.mean_motion - elements.mean_anomaly).abs()
                        <= 1e-14 * elements.mean_anomaly.abs().max(1.0)
                );
            });
            worst.report(&format!("{family:?}"));
        }
    }

    /// The state built from (a, e) has the specific energy −μ/(2a) and the angular momentum
    /// √(μp) of those elements, and `from_state` reports them. Tolerance 1e-12 relative: the
    /// state's energy `v²/2 − μ/r` is a difference of terms up to (1 + e)/(1 − e) = 19 times
    /// larger than itself at e = 0.9, each carrying ≈ 2ε, i.e. ≲ 1e-14; |r × v| carries a few ε.
    #[test]
    fn energy_and_angular_momentum_are_those_of_the_elements() {
        for family in Family::ALL {
            let worst = Worst::default();
            run_orbits(family, 500, |orbit| {
                let (position, velocity) = state_of(orbit);
                let energy = 0.5 * velocity.norm_squared() - orbit.mu / position.norm();
                let expected_energy = -orbit.mu / (2.0 * orbit.semi_major_axis);
                worst.assert_within("energy", relative_error(energy, expected_energy), 1e-12, orbit);
                let momentum = position.cross(&velocity).norm();
                let expected_momentum = (orbit.mu * orbit.semi_latus_rectum()).sqrt();
                worst.assert_within(
                    "angular momentum",
                    relative_error(momentum, expected_momentum),
                    1e-12,
                    orbit,
                );
                let elements = OrbitalElements::from_state(orbit.mu, position, velocity).unwrap();
                worst.assert_within(
                    "reported energy",
                    relative_error(elements.specific_energy, energy),
                    1e-12,
                    orbit,
                );
                worst.assert_within(
                    "reported momentum",
                    relative_error(elements.angular_momentum_magnitude, momentum),
                    1e-15,
                    orbit,
                );
                worst.assert_within(
                    "radial velocity",
                    (elements.radial_velocity - position.dot(&velocity) / position.norm()).abs()
                        / velocity.norm(),
                    1e-15,
                    orbit,
                );
            });
            worst.report(&format!("{family:?} conservation"));
        }
    }

    /// Vallado, *Fundamentals of Astrodynamics and Applications*, 4th ed., Example 2-5
    /// (RV2COE, p. 114–116): the state r = [6524.834, 6862.875, 6448.296] km, v = [4.901327,
    /// 5.533756, −1.976341] km/s with μ = 398600.4418 km³/s² gives p = 11067.790 km,
    /// a = 36127.343 km, e = 0.83285, i = 87.870°, Ω = 227.89°, ω = 53.38°, ν = 92.335° (the
    /// values as printed in the book; the companion code `ex2_5.m` of the book's software has
    /// the same state). Tolerance: the book carries about 7 significant figures through its
    /// intermediate results and prints some angles truncated rather than rounded (Ω is
    /// 227.898°, printed 227.89°), so one unit in the last printed digit for e and the angles,
    /// and 1e-6 relative (7 significant figures) for p and a. The measured offsets are
    /// printed: p is 7.5e-7 and a 1.5e-7 relative off, Ω 0.008°, i 0.0009°, ω 0.005°.
    #[test]
    fn vallado_example_2_5() {
        let position = Vector3::new(6524.834, 6862.875, 6448.296) * 1e3;
        let velocity = Vector3::new(4.901327, 5.533756, -1.976341) * 1e3;
        let elements = OrbitalElements::from_state(EARTH_MU, position, velocity).unwrap();
        let degrees = |x: f64| x.to_degrees();
        let checks = [
            (
                "p km",
                elements.semi_latus_rectum / 1e3,
                11067.790,
                1e-6 * 11067.790,
            ),
            (
                "a km",
                elements.semi_major_axis / 1e3,
                36127.343,
                1e-6 * 36127.343,
            ),
            ("e", elements.eccentricity, 0.83285, 0.00001),
            ("i deg", degrees(elements.inclination), 87.870, 0.001),
            ("raan deg", degrees(elements.raan), 227.89, 0.01),
            ("arg_periapsis deg", degrees(elements.arg_periapsis), 53.38, 0.01),
            ("true_anomaly deg", degrees(elements.true_anomaly), 92.335, 0.001),
        ];
        for (name, value, printed, tolerance) in checks {
            eprintln!(
                "Vallado 2-5 {name}: {value:.6} vs printed {printed}, off by {:.2e}",
                (value - printed).abs()
            );
            assert!(
                (value - printed).abs() <= tolerance,
                "{name}: {value} vs {printed}"
            );
        }
        assert_eq!(elements.conic, Conic::Elliptic);
        assert!(!elements.circular && !elements.equatorial);
    }

    /// Vallado 4th ed. Example 2-6 (COE2RV, p. 116–118) inverts Example 2-5: from its printed
    /// elements p = 11067.790 km, e = 0.83285, i = 87.87°, Ω = 227.89°, ω = 53.38°, ν = 92.335°
    /// (as in the companion code `ex2_6.m`) the book prints r = [6525.344, 6861.535, 6449.125]
    /// km, v = [4.902276, 5.533124, −1.975709] km/s.
    ///
    /// Tolerances: (1) against the book's state, 3e-6 of |r| and |v| per component: the book's
    /// 7-significant-figure arithmetic (its 2-5 values of p and a are already 7.5e-7 off)
    /// rounds the perifocal components and the nine rotation-matrix entries, and the
    /// component sums accumulate a few 1e-6 (measured 2.1e-6). (2) Against Example 2-5's
    /// state, of which these elements are the printed (rounded or truncated) values: each
    /// element is uncertain by one unit in its last printed digit (as in the 2-5 test), which
    /// propagated through the state's partial derivatives (central differences with that unit
    /// as step) plus half a unit of the state's own last digits bounds each component.
    #[test]
    fn vallado_example_2_6() {
        let elements = [
            11067.790e3,
            0.83285,
            87.87_f64.to_radians(),
            227.89_f64.to_radians(),
            53.38_f64.to_radians(),
            92.335_f64.to_radians(),
        ];
        let units = [
            0.001e3,
            0.00001,
            0.01_f64.to_radians(),
            0.01_f64.to_radians(),
            0.01_f64.to_radians(),
            0.001_f64.to_radians(),
        ];
        let state = |x: &[f64; 6]| to_state_from_p(EARTH_MU, x[0], x[1], x[2], x[3], x[4], x[5]).unwrap();
        let (position, velocity) = state(&elements);

        let book_position = Vector3::new(6525.344, 6861.535, 6449.125) * 1e3;
        let book_velocity = Vector3::new(4.902276, 5.533124, -1.975709) * 1e3;
        let worst_position = (position - book_position).amax() / position.norm();
        let worst_velocity = (velocity - book_velocity).amax() / velocity.norm();
        eprintln!("Vallado 2-6 vs the book: {worst_position:.2e} of |r|, {worst_velocity:.2e} of |v|");
        assert!(worst_position <= 3e-6 && worst_velocity <= 3e-6);

        let mut position_bound = Vector3::repeat(0.0005e3);
        let mut velocity_bound = Vector3::repeat(0.0000005e3);
        for k in 0..6 {
            let (mut plus, mut minus) = (elements, elements);
            plus[k] += units[k];
            minus[k] -= units[k];
            let ((position_plus, velocity_plus), (position_minus, velocity_minus)) =
                (state(&plus), state(&minus));
            position_bound += ((position_plus - position_minus) / 2.0).abs();
            velocity_bound += ((velocity_plus - velocity_minus) / 2.0).abs();
        }
        let example_2_5_position = Vector3::new(6524.834, 6862.875, 6448.296) * 1e3;
        let example_2_5_velocity = Vector3::new(4.901327, 5.533756, -1.976341) * 1e3;
        for axis in 0..3 {
            let position_error = (position[axis] - example_2_5_position[axis]).abs();
            let velocity_error = (velocity[axis] - example_2_5_velocity[axis]).abs();
            eprintln!(
                "Vallado 2-6 vs 2-5's state, axis {axis}: {position_error:.1} m of {:.1} m, {velocity_error:.4} m/s of {:.4} m/s",
                position_bound[axis], velocity_bound[axis]
            );
            assert!(position_error <= position_bound[axis] && velocity_error <= velocity_bound[axis]);
        }
        // And the book's elements come back from the computed state to round-off (1e-13:
        // a few roundings, condition ≈ 1 at this ν and e).
        let back = OrbitalElements::from_state(EARTH_MU, position, velocity).unwrap();
        assert!(relative_error(back.semi_latus_rectum, elements[0]) < 1e-13);
        assert!(angle_error(back.true_anomaly, elements[5]) < 1e-13);
        assert!(angle_error(back.raan, elements[3]) < 1e-13);
    }

    /// Exactly circular and/or exactly equatorial orbits follow the documented conventions,
    /// with no NaN, and reproduce their state. Angle and state tolerance 1e-13 (rad,
    /// relative): a handful of roundings of angles below 2π (ε · 2π ≈ 1.4e-15 each), no
    /// amplification (e = 0.3 or the exact singular cases). Just inside the thresholds the
    /// conventions drop ω and Ω of orbits with e = i = 5e-12, which moves the state by up to
    /// 2e + i = 1.5e-11 relative (module doc): 2e-11 there.
    #[test]
    fn singular_conventions() {
        let (mu, a) = (EARTH_MU, 7.0e6);
        let (raan, arg_periapsis, true_anomaly) = (1.0, 2.0, 0.5);
        let close = |x: f64, y: f64| angle_error(x, y) < 1e-13;
        let check_within = |e: f64, i: f64, tolerance: f64| {
            let (position, velocity) = to_state(mu, a, e, i, raan, arg_periapsis, true_anomaly).unwrap();
            let elements = OrbitalElements::from_state(mu, position, velocity).unwrap();
            assert_no_nan(&elements);
            let (position_back, velocity_back) = elements.to_state().unwrap();
            assert!(
                (position_back - position).norm() < tolerance * position.norm(),
                "e = {e}, i = {i}: {:e}",
                (position_back - position).norm() / position.norm()
            );
            assert!((velocity_back - velocity).norm() < tolerance * velocity.norm());
            elements
        };
        let check = |e: f64, i: f64| check_within(e, i, 1e-13);
        // Circular inclined: ω = 0, ν = u.
        let elements = check(0.0, 1.0);
        assert!(elements.circular && !elements.equatorial);
        assert_eq!(elements.arg_periapsis, 0.0);
        assert!(close(elements.raan, raan) && close(elements.true_anomaly, arg_periapsis + true_anomaly));
        assert!(close(elements.arg_latitude, arg_periapsis + true_anomaly));
        // Equatorial prograde: Ω = 0, ω = the longitude of periapsis Ω + ω.
        let elements = check(0.3, 0.0);
        assert!(!elements.circular && elements.equatorial);
        assert_eq!(elements.raan, 0.0);
        assert!(
            close(elements.arg_periapsis, raan + arg_periapsis) && close(elements.true_anomaly, true_anomaly)
        );
        // Equatorial retrograde: the periapsis lies at Ω − ω from x; with Ω = 0 it is at −ω.
        let elements = check(0.3, PI);
        assert_eq!(elements.raan, 0.0);
        assert!(
            close(elements.arg_periapsis, arg_periapsis - raan) && close(elements.true_anomaly, true_anomaly)
        );
        // Circular equatorial: Ω = ω = 0, ν = the true longitude.
        let elements = check(0.0, 0.0);
        assert!(elements.circular && elements.equatorial);
        assert_eq!((elements.raan, elements.arg_periapsis), (0.0, 0.0));
        assert!(close(elements.true_anomaly, raan + arg_periapsis + true_anomaly));
        assert!(close(
            elements.true_longitude,
            raan + arg_periapsis + true_anomaly
        ));
        let elements = check(0.0, PI);
        assert!(close(elements.true_anomaly, arg_periapsis + true_anomaly - raan));
        // Just inside the thresholds the same conventions hold.
        let elements = check_within(0.5 * CIRCULAR_TOLERANCE, 0.5 * EQUATORIAL_TOLERANCE, 2e-11);
        assert!(elements.circular && elements.equatorial);
    }

    /// A parabola (e = 1 from p): a = ∞, Barker's anomalies, open-orbit infinities, and the
    /// state back. Near e = 1 the elliptic and hyperbolic times since periapsis tend to
    /// Barker's: for |e − 1| = 1e-7 they differ by 1e-6 relative at most here (the first-
    /// order term of t(ν) in e − 1 is (e − 1)·O(1 + D²) relative, D = tan(ν/2) ≤ 1.2 here).
    /// Before periapsis the elliptic time is `period − |t|` with M held in [0, 2π), so it
    /// carries an absolute round-off of 2 ulp(2π)/n on top (≈ 1.7e-5 of |t| here, where M
    /// is only 5e-11 rad from 2π).
    #[test]
    fn parabolic_orbits() {
        let (mu, p) = (EARTH_MU, 1.4e7);
        for true_anomaly in [-1.5, -0.3, 0.0, 0.7, 1.7] {
            let (position, velocity) = to_state_from_p(mu, p, 1.0, 0.4, 1.0, 2.0, true_anomaly).unwrap();
            let elements = OrbitalElements::from_state(mu, position, velocity).unwrap();
            assert_no_nan(&elements);
            assert_eq!(elements.conic, Conic::Parabolic);
            assert_eq!(elements.semi_major_axis, f64::INFINITY);
            assert_eq!(
                (
                    elements.period,
                    elements.apoapsis_radius,
                    elements.specific_energy
                ),
                (f64::INFINITY, f64::INFINITY, 0.0)
            );
            // 1e-12: a few roundings, no amplification (|e − 1| ≈ 1e-16 here).
            assert!(angle_error(elements.true_anomaly, true_anomaly) < 1e-12);
            assert!(relative_error(elements.semi_latus_rectum, p) < 1e-12);
            let parabolic = (0.5 * true_anomaly).tan();
            assert!((elements.eccentric_anomaly - parabolic).abs() < 1e-12);
            let barker_time = 0.5 * (p * p * p / mu).sqrt() * (parabolic + parabolic.powi(3) / 3.0);
            assert!(
                (elements.time_since_periapsis - barker_time).abs() <= 1e-12 * barker_time.abs().max(1.0)
            );
            let (position_back, velocity_back) = elements.to_state().unwrap();
            assert!((position_back - position).norm() < 1e-12 * position.norm());
            assert!((velocity_back - velocity).norm() < 1e-12 * velocity.norm());
            for e in [1.0 - 1e-7, 1.0 + 1e-7] {
                let (r, v) = to_state_from_p(mu, p, e, 0.4, 1.0, 2.0, true_anomaly).unwrap();
                let near = OrbitalElements::from_state(mu, r, v).unwrap();
                assert_ne!(near.conic, Conic::Parabolic);
                let signed = if near.conic == Conic::Elliptic && near.time_since_periapsis > 0.5 * near.period
                {
                    near.time_since_periapsis - near.period
                } else {
                    near.time_since_periapsis
                };
                let error = (signed - barker_time).abs();
                let representation = if near.conic == Conic::Elliptic {
                    4.0 * PI * f64::EPSILON / near.mean_motion
                } else {
                    0.0
                };
                let tolerance = 1e-6 * barker_time.abs() + representation + 1e-9;
                eprintln!(
                    "near-parabolic e = {e}, nu = {true_anomaly}: {:.2e} relative ({:.2} of tolerance)",
                    error / barker_time.abs().max(1e-300),
                    error / tolerance
                );
                assert!(
                    error <= tolerance,
                    "e = {e}, nu = {true_anomaly}: {signed} vs {barker_time}"
                );
            }
        }
    }

    #[test]
    fn invalid_inputs_are_typed_errors() {
        let invalid_naming = |result: Result<(Vector3, Vector3)>, word: &str| match result {
            Err(Error::InvalidValue { what, rule }) => {
                assert!(
                    what.contains(word) || rule.contains(word),
                    "{what}: {rule} lacks '{word}'"
                )
            }
            other => panic!("expected InvalidValue with '{word}', got {other:?}"),
        };
        let mu = EARTH_MU;
        invalid_naming(to_state(mu, 7e6, -0.1, 0.1, 0.0, 0.0, 0.0), "eccentricity");
        invalid_naming(
            to_state(mu, -7e6, 0.1, 0.1, 0.0, 0.0, 0.0),
            "must be > 0 m for an elliptic orbit",
        );
        invalid_naming(to_state(mu, 0.0, 0.1, 0.1, 0.0, 0.0, 0.0), "semi-major axis");
        invalid_naming(
            to_state(mu, 7e6, 1.5, 0.1, 0.0, 0.0, 0.0),
            "must be < 0 m for a hyperbolic orbit",
        );
        invalid_naming(to_state(mu, 7e6, 1.0, 0.1, 0.0, 0.0, 0.0), "parabola");
        invalid_naming(to_state(mu, 7e6, 0.1, -0.1, 0.0, 0.0, 0.0), "inclination");
        invalid_naming(to_state(mu, 7e6, 0.1, 3.2, 0.0, 0.0, 0.0), "[0, pi]");
        invalid_naming(to_state(mu, -7e6, 2.0, 0.1, 0.0, 0.0, 2.1), "asymptotes");
        invalid_naming(
            to_state(-1.0, 7e6, 0.1, 0.1, 0.0, 0.0, 0.0),
            "gravitational parameter",
        );
        invalid_naming(
            to_state_from_p(mu, 0.0, 0.1, 0.1, 0.0, 0.0, 0.0),
            "semi-latus rectum",
        );
        invalid_naming(to_state_from_p(mu, 7e6, 1.0, 0.1, 0.0, 0.0, PI), "parabola");
        let non_finite = |result: Result<(Vector3, Vector3)>| {
            assert!(matches!(result, Err(Error::NonFinite { .. })), "{result:?}")
        };
        non_finite(to_state(mu, f64::NAN, 0.1, 0.1, 0.0, 0.0, 0.0));
        non_finite(to_state(mu, 7e6, 0.1, 0.1, f64::INFINITY, 0.0, 0.0));
        non_finite(to_state_from_p(mu, 7e6, 0.1, 0.1, 0.0, 0.0, f64::NAN));
        non_finite(to_state(f64::NAN, 7e6, 0.1, 0.1, 0.0, 0.0, 0.0));

        let from = |r: Vector3, v: Vector3| OrbitalElements::from_state(mu, r, v).map(|_| ());
        let r = Vector3::new(7e6, 0.0, 0.0);
        let invalid_state = |result: Result<()>, word: &str| match result {
            Err(Error::InvalidValue { what, rule }) => {
                assert!(
                    what.contains(word) || rule.contains(word),
                    "{what}: {rule} lacks '{word}'"
                )
            }
            other => panic!("expected InvalidValue with '{word}', got {other:?}"),
        };
        invalid_state(from(Vector3::zeros(), Vector3::new(0.0, 7e3, 0.0)), "position");
        invalid_state(from(r, Vector3::zeros()), "rectilinear");
        invalid_state(from(r, Vector3::new(-3e3, 0.0, 0.0)), "rectilinear");
        invalid_state(
            OrbitalElements::from_state(0.0, r, Vector3::new(0.0, 7e3, 0.0)).map(|_| ()),
            "gravitational parameter",
        );
        assert!(matches!(
            from(Vector3::new(f64::NAN, 0.0, 0.0), Vector3::new(0.0, 7e3, 0.0)),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            from(r, Vector3::new(0.0, f64::INFINITY, 0.0)),
            Err(Error::NonFinite { .. })
        ));
    }

    /// Serde: the elements survive a TOML round trip unchanged (including the infinities of
    /// an open orbit).
    #[test]
    fn serde_round_trip() {
        for (e, a) in [(0.1, 7e6), (2.0, -7e6)] {
            let (r, v) = to_state(EARTH_MU, a, e, 0.4, 1.0, 2.0, 0.3).unwrap();
            let elements = OrbitalElements::from_state(EARTH_MU, r, v).unwrap();
            let text = toml::to_string(&elements).unwrap();
            let back: OrbitalElements = toml::from_str(&text).unwrap();
            assert_eq!(back, elements);
        }
    }

    /// Kepler's equation links the reported anomalies: ν(M) recovers ν (1e-12 rad: a few
    /// roundings amplified by dν/dM ≤ 44 at e = 0.9, see the kepler tests).
    #[test]
    fn reported_anomalies_are_consistent() {
        run_orbits(Family::Elliptic, 300, |orbit| {
            let (r, v) = state_of(orbit);
            let elements = OrbitalElements::from_state(orbit.mu, r, v).unwrap();
            let back = true_from_mean(elements.mean_anomaly, elements.eccentricity).unwrap();
            assert!(angle_error(back, elements.true_anomaly) < 1e-12);
            assert!((0.0..elements.period).contains(&elements.time_since_periapsis));
        });
    }
}
