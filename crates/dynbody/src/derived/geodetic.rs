//! Planet shapes and geodetic coordinates (latitude, longitude, altitude).
//!
//! Positions are planet-fixed Cartesian coordinates (m): origin at the planet centre, z along
//! the rotation (polar) axis towards the north pole, x through latitude 0 and longitude 0.
//! Angles are in radians, altitudes in metres.
//!
//! - On an ellipsoid of revolution ([`PlanetShape::Ellipsoid`], equatorial radius `a`,
//!   flattening `f`, polar radius `b = a(1 − f)`, eccentricity `e² = f(2 − f)`) the latitude
//!   is the *geodetic* latitude: the angle between the equatorial plane and the ellipsoid
//!   normal through the point, and the altitude is the signed distance along that normal
//!   from the nearest surface point (negative inside).
//! - On a sphere ([`PlanetShape::Spherical`]) the latitude is the *geocentric* latitude
//!   `atan2(z, hypot(x, y))` and the altitude `|r| − R`. An ellipsoid of zero flattening is
//!   treated exactly as a sphere.
//! - Longitudes are east-positive; the inverse returns them in (−π, π] (the `f64` value −π
//!   is returned as +π), and 0 for points on the polar axis, where longitude is undefined.
//!
//! # The forward map
//! `x = (N + h) cos φ cos λ`, `y = (N + h) cos φ sin λ`, `z = (N (1 − e²) + h) sin φ` with the
//! prime-vertical radius of curvature `N = a / √(1 − e² sin² φ)`. Any finite latitude in
//! [−π/2, π/2], longitude and altitude is accepted.
//!
//! # The inverse map (ellipsoid)
//! Written for this crate. In the meridian half-plane of the point (horizontal distance
//! `p = hypot(x, y)`, height `w = |z|`; the sign of z is restored at the end) the nearest
//! surface point is `(a cos t, b sin t)`, with `t` the parametric (reduced) latitude. The
//! squared distance `(p − a cos t)² + (w − b sin t)²` is stationary where
//!
//! `g(t) = p sin t − (1 − f) w cos t − a e² sin t cos t = 0`
//!
//! (its derivative divided by `2a`). For `p, w > 0`, `g(0) = −(1 − f) w < 0 < p = g(π/2)`,
//! and the root in (0, π/2) is unique and is the nearest surface point, also inside the
//! evolute (the ≈ 43 km astroid around the centre where a point has four normals to the
//! ellipse). Proof: a stationary point `x` of the distance from `y` satisfies the Lagrange
//! condition `x_i = a_i² y_i / (a_i² + s)` (semi-axes `a_i`); with `x` and `y` both in the
//! open first quadrant every `a_i² + s > 0`, i.e. `s > −b²`, where
//! `Σ (a_i y_i / (a_i² + s))² − 1` falls strictly from +∞ to −1, so there is one such `s`
//! (the argument of D. Eberly, *Distance from a Point to an Ellipse, an Ellipsoid, or a
//! Hyperellipsoid*, Geometric Tools). The root is found by Newton's method kept inside a
//! shrinking bracket (a bisection replaces any step that would leave it or that meets a
//! non-positive slope), started from `tan t₀ = a w / (b p)`, which is exact for points on
//! the surface, until the Newton correction is at the round-off level of `t` (convergence
//! in `f64`). To keep relative precision near the poles, where `t → π/2`, the same
//! equation is solved for the co-latitude `u = π/2 − t`
//! (`g = q sin u − p cos u + a e² sin u cos u` with `q = (1 − f) w`: the same form with the
//! roles of `p` and `q` exchanged and `a e²` negated) whenever the start is nearer the pole.
//! Measured (tests): 3 evaluations of `g` near the surface, at most 5 (mean 3.4) from 10⁵ to
//! 10⁹ m, about 10 inside the evolute and up to 45 right next to its cusps, where the root is
//! double and Newton's method slows to bisection. Then
//!
//! - `tan φ = tan t / (1 − f)` (geodetic latitude from the parametric one, by `atan2`);
//! - `h = (p − a cos t) cos φ + (w − b sin t) sin φ` (projection of the offset from the foot
//!   point on the normal: no division by `cos φ`, so the poles need no special case).
//!
//! Special cases, all closed form: on the polar axis (`p = 0`) the nearest point is the pole,
//! `φ = ±π/2`, `h = |z| − b`; in the equatorial plane (`z = 0`) it is the equator point
//! (`φ = 0`, `h = p − a`) when `p ≥ a e²`, else — inside the evolute — the point with
//! `cos t = p / (a e²)`, in the northern hemisphere (of the two mirror-image nearest points
//! the northern one is returned; GeographicLib's CartConvert gives the same for its example
//! (30000, 30000, 0) m, see the tests). The centre (`r = 0`), which has no
//! longitude and two nearest points (the poles), is an error.
//!
//! Accuracy: the inverse is solved to the `f64` round-off of its inputs (the iteration stops
//! on a Newton correction of ≤ 4ε relative, after which the remaining error is its square);
//! what is left is round-off, a few units in the last place of `max(|r|, a)`. Measured round
//! trips geodetic → position → geodetic → position: ≤ 3.4e-9 m for |h| ≤ 10 km (one ulp of a
//! coordinate there is 9.3e-10 m, and the forward map alone rounds by a few), ≤ 3.9e-8 m up
//! to 10⁸ m altitude, residual ≤ 3.9e-7 m at 10⁹ m (one ulp: 1.2e-7 m); latitude and
//! longitude to ≤ 4.4e-16 rad. Inside the evolute the foot point itself is ill-conditioned,
//! but the altitude (a minimum distance) is not, and the residual stays ≤ 8ε·a.

use std::f64::consts::{FRAC_PI_2, PI};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::math::Vector3;

/// WGS-84 equatorial radius (m) (NGA.STND.0036, *World Geodetic System 1984*, Table 3.1).
pub const WGS84_EQUATORIAL_RADIUS: f64 = 6_378_137.0;

/// WGS-84 flattening, `1 / 298.257223563` (NGA.STND.0036, Table 3.1).
pub const WGS84_FLATTENING: f64 = 1.0 / 298.257_223_563;

/// Most evaluations of the stationarity function in the inverse. Bisection alone halves the
/// bracket [0, π/2] to below one ulp of its end points in about 60 steps; Newton steps take
/// over long before that everywhere outside the evolute, so the cap is never reached in
/// practice (the tests measure the largest count).
const MAX_ITERATIONS: usize = 100;

/// The shape of a planet's surface, the reference for geodetic coordinates (see the module
/// doc). Plain data: every method validates it ([`PlanetShape::validate`]).
///
/// In TOML: `kind = "spherical"`, `radius = …` or `kind = "ellipsoid"`,
/// `equatorial_radius = …`, `flattening = …` (m, dimensionless).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum PlanetShape {
    /// A sphere; latitudes are geocentric.
    Spherical {
        /// Radius (m), positive and finite.
        radius: f64,
    },
    /// An oblate ellipsoid of revolution about the planet-fixed z axis; latitudes are
    /// geodetic.
    Ellipsoid {
        /// Equatorial radius `a` (m), positive and finite.
        equatorial_radius: f64,
        /// Flattening `f = (a − b) / a`, in [0, 1) (dimensionless).
        flattening: f64,
    },
}

/// Geodetic coordinates of a point relative to a [`PlanetShape`] (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geodetic {
    /// Latitude (rad), in [−π/2, π/2]: geodetic on an ellipsoid, geocentric on a sphere.
    pub latitude: f64,
    /// East longitude (rad); the inverse returns it in (−π, π].
    pub longitude: f64,
    /// Altitude above the surface along the normal (m); negative below the surface.
    pub altitude: f64,
}

impl Geodetic {
    /// Geodetic coordinates from latitude (rad), longitude (rad) and altitude (m).
    pub const fn new(latitude: f64, longitude: f64, altitude: f64) -> Self {
        Self {
            latitude,
            longitude,
            altitude,
        }
    }
}

/// The validated numbers of a shape.
#[derive(Debug, Clone, Copy)]
struct Ellipse {
    /// Equatorial radius `a` (m).
    equatorial_radius: f64,
    /// Flattening `f`.
    flattening: f64,
    /// `(1 − f)`, the axis ratio `b / a`.
    axis_ratio: f64,
    /// `e² = f (2 − f)`.
    eccentricity_squared: f64,
}

/// The nearest surface point of a meridian-plane point, as its parametric latitude.
#[derive(Debug, Clone, Copy)]
struct Foot {
    sin_parametric: f64,
    cos_parametric: f64,
    /// Evaluations of the stationarity function (read by the tests' convergence counts).
    #[cfg_attr(not(test), allow(dead_code))]
    iterations: usize,
}

impl PlanetShape {
    /// The WGS-84 ellipsoid: `a = 6378137 m`, `f = 1/298.257223563`.
    pub const fn wgs84() -> Self {
        PlanetShape::Ellipsoid {
            equatorial_radius: WGS84_EQUATORIAL_RADIUS,
            flattening: WGS84_FLATTENING,
        }
    }

    /// A sphere of `radius` (m), validated.
    pub fn spherical(radius: f64) -> Result<Self> {
        let shape = PlanetShape::Spherical { radius };
        shape.validate()?;
        Ok(shape)
    }

    /// An ellipsoid of equatorial radius `equatorial_radius` (m) and flattening `flattening`,
    /// validated.
    pub fn ellipsoid(equatorial_radius: f64, flattening: f64) -> Result<Self> {
        let shape = PlanetShape::Ellipsoid {
            equatorial_radius,
            flattening,
        };
        shape.validate()?;
        Ok(shape)
    }

    /// Checks the rules: radius positive and finite; flattening finite with `0 ≤ f < 1`.
    pub fn validate(&self) -> Result<()> {
        self.ellipse().map(|_| ())
    }

    /// Equatorial radius `a` (m) (the radius of a sphere).
    pub fn equatorial_radius(&self) -> f64 {
        match *self {
            PlanetShape::Spherical { radius } => radius,
            PlanetShape::Ellipsoid {
                equatorial_radius, ..
            } => equatorial_radius,
        }
    }

    /// Flattening `f` (0 for a sphere).
    pub fn flattening(&self) -> f64 {
        match *self {
            PlanetShape::Spherical { .. } => 0.0,
            PlanetShape::Ellipsoid { flattening, .. } => flattening,
        }
    }

    /// Polar radius `b = a (1 − f)` (m).
    pub fn polar_radius(&self) -> f64 {
        self.equatorial_radius() * (1.0 - self.flattening())
    }

    /// First eccentricity squared `e² = f (2 − f)` (0 for a sphere).
    pub fn eccentricity_squared(&self) -> f64 {
        let flattening = self.flattening();
        flattening * (2.0 - flattening)
    }

    fn ellipse(&self) -> Result<Ellipse> {
        let (equatorial_radius, flattening, radius_name) = match *self {
            PlanetShape::Spherical { radius } => (radius, 0.0, "planet shape radius"),
            PlanetShape::Ellipsoid {
                equatorial_radius,
                flattening,
            } => (equatorial_radius, flattening, "planet shape equatorial radius"),
        };
        Error::check_finite(|| radius_name.into(), &[equatorial_radius])?;
        if equatorial_radius <= 0.0 {
            return Err(Error::InvalidValue {
                what: radius_name.into(),
                rule: format!("must be positive (m), got {equatorial_radius}"),
            });
        }
        Error::check_finite(|| "planet shape flattening".into(), &[flattening])?;
        if !(0.0..1.0).contains(&flattening) {
            return Err(Error::InvalidValue {
                what: "planet shape flattening".into(),
                rule: format!("must satisfy 0 <= f < 1 (an oblate ellipsoid), got {flattening}"),
            });
        }
        Ok(Ellipse {
            equatorial_radius,
            flattening,
            axis_ratio: 1.0 - flattening,
            eccentricity_squared: flattening * (2.0 - flattening),
        })
    }

    /// Planet-fixed Cartesian position (m) of the point with geodetic coordinates `geodetic`
    /// (formula in the module doc). Errors: an invalid shape, a non-finite coordinate, a
    /// latitude outside [−π/2, π/2].
    pub fn geodetic_to_position(&self, geodetic: &Geodetic) -> Result<Vector3> {
        let ellipse = self.ellipse()?;
        let Geodetic {
            latitude,
            longitude,
            altitude,
        } = *geodetic;
        Error::check_finite(|| "geodetic coordinates".into(), &[latitude, longitude, altitude])?;
        if latitude.abs() > FRAC_PI_2 {
            return Err(Error::InvalidValue {
                what: "geodetic latitude".into(),
                rule: format!("must lie in [-pi/2, pi/2] rad, got {latitude}"),
            });
        }
        let (sin_latitude, cos_latitude) = latitude.sin_cos();
        let (sin_longitude, cos_longitude) = longitude.sin_cos();
        let prime_vertical_radius = ellipse.equatorial_radius
            / (1.0 - ellipse.eccentricity_squared * sin_latitude * sin_latitude).sqrt();
        let horizontal = (prime_vertical_radius + altitude) * cos_latitude;
        let vertical =
            (prime_vertical_radius * ellipse.axis_ratio * ellipse.axis_ratio + altitude) * sin_latitude;
        Ok(Vector3::new(
            horizontal * cos_longitude,
            horizontal * sin_longitude,
            vertical,
        ))
    }

    /// Geodetic coordinates of the planet-fixed position `position` (m) (method and accuracy
    /// in the module doc). Errors: an invalid shape, a non-finite position, the centre
    /// (`position = 0`).
    pub fn position_to_geodetic(&self, position: &Vector3) -> Result<Geodetic> {
        let ellipse = self.ellipse()?;
        Error::check_finite(|| "position for geodetic coordinates".into(), position.as_slice())?;
        let (x, y, z) = (position.x, position.y, position.z);
        let horizontal = x.hypot(y);
        if horizontal == 0.0 && z == 0.0 {
            return Err(Error::InvalidValue {
                what: "position for geodetic coordinates".into(),
                rule: "must be non-zero: the planet centre has no latitude or longitude".into(),
            });
        }
        let longitude = longitude_of(x, y);
        let geodetic = if ellipse.flattening == 0.0 {
            Geodetic {
                latitude: z.atan2(horizontal),
                longitude,
                altitude: horizontal.hypot(z) - ellipse.equatorial_radius,
            }
        } else {
            let vertical = z.abs();
            let foot = ellipse.nearest_surface_point(horizontal, vertical);
            let (latitude, altitude) = ellipse.latitude_and_altitude(horizontal, vertical, &foot);
            Geodetic {
                latitude: if z < 0.0 { -latitude } else { latitude },
                longitude,
                altitude,
            }
        };
        Error::check_finite(
            || "geodetic coordinates of the position (the position is too large)".into(),
            &[geodetic.latitude, geodetic.longitude, geodetic.altitude],
        )?;
        Ok(geodetic)
    }
}

/// East longitude (rad) of the point with planet-fixed `x`, `y`: in (−π, π], −π mapped to
/// +π, 0 on the polar axis.
fn longitude_of(x: f64, y: f64) -> f64 {
    if x == 0.0 && y == 0.0 {
        return 0.0;
    }
    let longitude = y.atan2(x);
    if longitude <= -PI {
        PI
    } else {
        longitude
    }
}

impl Ellipse {
    /// The nearest point of the meridian ellipse to the meridian-plane point at horizontal
    /// distance `horizontal ≥ 0` and height `vertical ≥ 0` (m), not both zero; flattening > 0.
    fn nearest_surface_point(&self, horizontal: f64, vertical: f64) -> Foot {
        // a e² (m): the equatorial half-width of the evolute.
        let evolute = self.equatorial_radius * self.eccentricity_squared;
        if horizontal == 0.0 {
            return Foot {
                sin_parametric: 1.0,
                cos_parametric: 0.0,
                iterations: 0,
            };
        }
        if vertical == 0.0 {
            if horizontal >= evolute {
                return Foot {
                    sin_parametric: 0.0,
                    cos_parametric: 1.0,
                    iterations: 0,
                };
            }
            // Inside the evolute on the equatorial plane: g = sin t (p − a e² cos t).
            let cos_parametric = horizontal / evolute;
            return Foot {
                sin_parametric: ((1.0 - cos_parametric) * (1.0 + cos_parametric)).sqrt(),
                cos_parametric,
                iterations: 0,
            };
        }
        let scaled_vertical = self.axis_ratio * vertical;
        // tan t₀ = a w / (b p): exact for a point on the surface; t₀ ≤ π/4 iff w ≤ (1 − f) p.
        if vertical <= self.axis_ratio * horizontal {
            // Start nearer the equator: solve for t.
            let start = vertical.atan2(self.axis_ratio * horizontal);
            let (angle, iterations) = solve_stationary_angle(horizontal, scaled_vertical, evolute, start);
            let (sin_parametric, cos_parametric) = angle.sin_cos();
            Foot {
                sin_parametric,
                cos_parametric,
                iterations,
            }
        } else {
            // Start nearer the pole: solve for u = π/2 − t.
            let start = (self.axis_ratio * horizontal).atan2(vertical);
            let (angle, iterations) = solve_stationary_angle(scaled_vertical, horizontal, -evolute, start);
            let (sin_colatitude, cos_colatitude) = angle.sin_cos();
            Foot {
                sin_parametric: cos_colatitude,
                cos_parametric: sin_colatitude,
                iterations,
            }
        }
    }

    /// Geodetic latitude (rad, ≥ 0) and altitude (m) of the meridian-plane point from its
    /// nearest surface point.
    fn latitude_and_altitude(&self, horizontal: f64, vertical: f64, foot: &Foot) -> (f64, f64) {
        // Normal direction ∝ (b cos t, a sin t) = a ((1 − f) cos t, sin t).
        let normal_horizontal = self.axis_ratio * foot.cos_parametric;
        let normal_vertical = foot.sin_parametric;
        let normal_length = normal_horizontal.hypot(normal_vertical);
        let latitude = normal_vertical.atan2(normal_horizontal);
        let polar_radius = self.equatorial_radius * self.axis_ratio;
        let offset_horizontal = horizontal - self.equatorial_radius * foot.cos_parametric;
        let offset_vertical = vertical - polar_radius * foot.sin_parametric;
        let altitude =
            (offset_horizontal * normal_horizontal + offset_vertical * normal_vertical) / normal_length;
        (latitude, altitude)
    }
}

/// The root in [0, π/2] of `g(θ) = along sin θ − across cos θ − coupling sin θ cos θ` with
/// `along, across > 0` (so `g(0) < 0 < g(π/2)`, one root), by Newton's method safeguarded by
/// bisection, from `start`. Returns the angle (rad) and the number of evaluations of `g`.
fn solve_stationary_angle(along: f64, across: f64, coupling: f64, start: f64) -> (f64, usize) {
    let mut below = 0.0_f64;
    let mut above = FRAC_PI_2;
    let mut angle = start.clamp(below, above);
    for iteration in 1..=MAX_ITERATIONS {
        let (sin_angle, cos_angle) = angle.sin_cos();
        let value = along * sin_angle - across * cos_angle - coupling * sin_angle * cos_angle;
        if value == 0.0 {
            return (angle, iteration);
        }
        if value < 0.0 {
            below = angle;
        } else {
            above = angle;
        }
        let slope = along * cos_angle + across * sin_angle
            - coupling * (cos_angle - sin_angle) * (cos_angle + sin_angle);
        if slope > 0.0 {
            let correction = value / slope;
            let newton = angle - correction;
            // A correction at the round-off level of the angle: converged (after a Newton step
            // the remaining error is of the order of the correction squared). Tested before
            // the bracket, which the rounded step may touch.
            if correction.abs() <= 4.0 * f64::EPSILON * angle {
                return (newton.clamp(below, above), iteration);
            }
            if newton > below && newton < above {
                angle = newton;
                continue;
            }
        }
        // Bisection, for a step that would leave the bracket or meets a non-positive slope.
        let middle = 0.5 * (below + above);
        if above - below <= 4.0 * f64::EPSILON * above {
            return (middle, iteration);
        }
        angle = middle;
    }
    (angle, MAX_ITERATIONS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const EPS: f64 = f64::EPSILON;

    fn spherical_earth() -> PlanetShape {
        PlanetShape::Spherical { radius: 6_371_000.0 }
    }

    /// Difference of two longitudes wrapped into [−π, π].
    fn longitude_difference(a: f64, b: f64) -> f64 {
        let d = (a - b).rem_euclid(2.0 * PI);
        if d > PI {
            d - 2.0 * PI
        } else {
            d
        }
    }

    /// Deterministic pseudo-random numbers in [0, 1) (SplitMix64), for sweeps that report
    /// their largest error.
    struct Sweep(u64);
    impl Sweep {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }
        fn uniform(&mut self, low: f64, high: f64) -> f64 {
            low + (high - low) * self.next()
        }
        fn log_uniform(&mut self, low: f64, high: f64) -> f64 {
            (low.ln() + (high.ln() - low.ln()) * self.next()).exp()
        }
    }

    /// Largest position error of a round trip, and the tolerance: the position P(g) is
    /// rounded to ½ ulp per component and the forward map adds ≈ 3ε relative (sin, cos,
    /// sqrt, products), so two forward evaluations of the same point differ by up to ≈ 4ε|r|
    /// per component; 8ε·max(|r|, a) (≈ 1.1e-8 m at the surface) bounds that with margin.
    fn position_tolerance(position: &Vector3, shape: &PlanetShape) -> f64 {
        8.0 * EPS * position.norm().max(shape.equatorial_radius())
    }

    /// Error of the recovered geodetic point, in metres along the three geodetic directions:
    /// |Δh|, (N + h)|Δφ| and (N + h) cos φ |Δλ| — the inverse's own error, without the
    /// round-off of a second forward evaluation.
    fn geodetic_error_metres(shape: &PlanetShape, exact: &Geodetic, recovered: &Geodetic) -> f64 {
        let radius = shape.equatorial_radius() + exact.altitude;
        let north = radius * (recovered.latitude - exact.latitude).abs();
        let east =
            radius * exact.latitude.cos() * longitude_difference(recovered.longitude, exact.longitude).abs();
        let up = (recovered.altitude - exact.altitude).abs();
        north.hypot(east).hypot(up)
    }

    struct RoundTrip {
        position_error: f64,
        position_error_over_tolerance: f64,
        geodetic_error: f64,
        latitude_error: f64,
        longitude_error: f64,
    }

    fn round_trip(shape: &PlanetShape, geodetic: &Geodetic) -> RoundTrip {
        let position = shape.geodetic_to_position(geodetic).unwrap();
        let recovered = shape.position_to_geodetic(&position).unwrap();
        let again = shape.geodetic_to_position(&recovered).unwrap();
        let position_error = (again - position).norm();
        RoundTrip {
            position_error,
            position_error_over_tolerance: position_error / position_tolerance(&position, shape),
            geodetic_error: geodetic_error_metres(shape, geodetic, &recovered),
            latitude_error: (recovered.latitude - geodetic.latitude).abs(),
            // The longitude is recovered even at latitude ±FRAC_PI_2 exactly: cos(FRAC_PI_2)
            // = 6.1e-17, not 0, so the point is 4e-10 m off the axis in the right direction.
            longitude_error: longitude_difference(recovered.longitude, geodetic.longitude).abs(),
        }
    }

    /// Angle tolerance of the round trips (1e-14 rad, the requirement): the inverse recovers
    /// latitude and longitude to a few ulps of π/2 (≈ 2.2e-16 rad each), from a position
    /// rounded to ½ ulp per component (≈ 1e-16 relative, i.e. ≈ 1e-16 rad of direction).
    const ANGLE_TOLERANCE: f64 = 1e-14;

    fn check_round_trip(shape: &PlanetShape, geodetic: &Geodetic) -> std::result::Result<(), TestCaseError> {
        let trip = round_trip(shape, geodetic);
        prop_assert!(
            trip.position_error_over_tolerance <= 1.0,
            "{geodetic:?}: {}",
            trip.position_error
        );
        // Geodetic error ≤ the same bound (it is the same rounding seen from the other side).
        prop_assert!(
            trip.geodetic_error <= 8.0 * EPS * (shape.equatorial_radius() + geodetic.altitude.abs())
        );
        prop_assert!(
            trip.latitude_error <= ANGLE_TOLERANCE,
            "{geodetic:?}: {}",
            trip.latitude_error
        );
        prop_assert!(
            trip.longitude_error <= ANGLE_TOLERANCE,
            "{geodetic:?}: {}",
            trip.longitude_error
        );
        Ok(())
    }

    fn latitude_strategy() -> impl Strategy<Value = f64> {
        prop_oneof![
            4 => -FRAC_PI_2..=FRAC_PI_2,
            1 => Just(FRAC_PI_2),
            1 => Just(-FRAC_PI_2),
            1 => (0.0..=1e-9_f64).prop_map(|offset| FRAC_PI_2 - offset),
            1 => (0.0..=1e-9_f64).prop_map(|offset| -FRAC_PI_2 + offset),
            1 => -1e-9..=1e-9_f64,
        ]
    }

    fn altitude_strategy() -> impl Strategy<Value = f64> {
        prop_oneof![-5e3..=1e5_f64, 1e5..=1e8_f64, Just(0.0), Just(-5e3), Just(1e8)]
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 4000,
            failure_persistence: None,
            ..ProptestConfig::default()
        })]

        #[test]
        fn wgs84_round_trip(
            latitude in latitude_strategy(),
            longitude in -PI..=PI,
            altitude in altitude_strategy(),
        ) {
            let geodetic = Geodetic::new(latitude, if longitude == -PI { PI } else { longitude }, altitude);
            check_round_trip(&PlanetShape::wgs84(), &geodetic)?;
        }

        #[test]
        fn spherical_round_trip(
            latitude in latitude_strategy(),
            longitude in -PI..=PI,
            altitude in altitude_strategy(),
        ) {
            let geodetic = Geodetic::new(latitude, if longitude == -PI { PI } else { longitude }, altitude);
            check_round_trip(&spherical_earth(), &geodetic)?;
        }

        /// The spherical inverse is exactly atan2/hypot (same expressions, so bit-equal).
        #[test]
        fn spherical_is_geocentric(
            x in -1e9..1e9_f64, y in -1e9..1e9_f64, z in -1e9..1e9_f64,
        ) {
            prop_assume!(x != 0.0 || y != 0.0 || z != 0.0);
            let shape = spherical_earth();
            let geodetic = shape.position_to_geodetic(&Vector3::new(x, y, z)).unwrap();
            prop_assert_eq!(geodetic.latitude, z.atan2(x.hypot(y)));
            let longitude = y.atan2(x);
            prop_assert_eq!(geodetic.longitude, if longitude == -PI { PI } else { longitude });
            prop_assert_eq!(geodetic.altitude, x.hypot(y).hypot(z) - 6_371_000.0);
            // An ellipsoid of zero flattening is the same sphere.
            let flat = PlanetShape::ellipsoid(6_371_000.0, 0.0).unwrap();
            prop_assert_eq!(flat.position_to_geodetic(&Vector3::new(x, y, z)).unwrap(), geodetic);
        }
    }

    /// Deterministic sweep of the required range that reports the largest errors.
    #[test]
    fn round_trip_errors_measured() {
        let mut sweep = Sweep(1);
        for (name, shape) in [("WGS-84", PlanetShape::wgs84()), ("sphere", spherical_earth())] {
            let mut worst = [0.0_f64; 5];
            for index in 0..200_000 {
                let latitude = match index % 5 {
                    0 => FRAC_PI_2 * if index % 2 == 0 { 1.0 } else { -1.0 },
                    1 => (FRAC_PI_2 - sweep.uniform(0.0, 1e-9)) * if index % 2 == 0 { 1.0 } else { -1.0 },
                    _ => sweep.uniform(-FRAC_PI_2, FRAC_PI_2),
                };
                let altitude = if index % 3 == 0 {
                    sweep.uniform(-5e3, 1e5)
                } else {
                    sweep.log_uniform(1e-3, 1e8) - 5e3 * sweep.next()
                };
                let geodetic = Geodetic::new(latitude, sweep.uniform(-PI, PI), altitude);
                let trip = round_trip(&shape, &geodetic);
                worst[0] = worst[0].max(trip.position_error);
                worst[1] = worst[1].max(trip.position_error_over_tolerance);
                worst[2] = worst[2].max(trip.geodetic_error);
                worst[3] = worst[3].max(trip.latitude_error);
                worst[4] = worst[4].max(trip.longitude_error);
            }
            eprintln!(
                "{name}: max position error {:.3e} m ({:.3} of 8ε·max(|r|, a)), geodetic error {:.3e} m, \
                 latitude {:.3e} rad, longitude {:.3e} rad",
                worst[0], worst[1], worst[2], worst[3], worst[4]
            );
            assert!(worst[1] <= 1.0);
            assert!(worst[3] <= ANGLE_TOLERANCE && worst[4] <= ANGLE_TOLERANCE);
        }
    }

    /// Near the surface (|h| ≤ 10 km) the errors in metres, against the required 1e-9 m.
    #[test]
    fn near_surface_errors_measured() {
        let mut sweep = Sweep(7);
        let shape = PlanetShape::wgs84();
        let (mut worst_position, mut worst_geodetic) = (0.0_f64, 0.0_f64);
        for _ in 0..200_000 {
            let geodetic = Geodetic::new(
                sweep.uniform(-FRAC_PI_2, FRAC_PI_2),
                sweep.uniform(-PI, PI),
                sweep.uniform(-5e3, 1e4),
            );
            let trip = round_trip(&shape, &geodetic);
            worst_position = worst_position.max(trip.position_error);
            worst_geodetic = worst_geodetic.max(trip.geodetic_error);
        }
        eprintln!(
            "WGS-84 |h| <= 10 km: max position error {worst_position:.3e} m, \
             geodetic error {worst_geodetic:.3e} m"
        );
        // One ulp of a coordinate near the surface is 2^-30 m = 9.3e-10 m (|x| in [2^22, 2^23)
        // m); the round trip cannot do better than a few of them: 8ε·a = 1.1e-8 m.
        assert!(worst_position <= 8.0 * EPS * WGS84_EQUATORIAL_RADIUS);
        assert!(worst_geodetic <= 8.0 * EPS * WGS84_EQUATORIAL_RADIUS);
    }

    /// The inverse from arbitrary positions, centre region to 1e9 m: the returned point maps
    /// back to the position (residual at the round-off of max(|r|, a)), the iteration
    /// converges well before its cap, and the altitude is the distance to the nearest
    /// surface point (compared with a dense sampling of the meridian ellipse).
    #[test]
    fn inverse_from_centre_to_far_measured() {
        let shape = PlanetShape::wgs84();
        let ellipse = shape.ellipse().unwrap();
        let mut sweep = Sweep(3);
        let (mut worst_residual_ratio, mut worst_residual) = (0.0_f64, 0.0_f64);
        let mut most_iterations = [0_usize; 3];
        let mut total_iterations = [0_usize; 3];
        let mut counted = [0_usize; 3];
        for index in 0..300_000 {
            let radius = match index % 3 {
                0 => sweep.log_uniform(1e-6, 1e5),    // centre region (evolute ≈ 43 km)
                1 => sweep.log_uniform(6.3e6, 6.5e6), // near the surface
                _ => sweep.log_uniform(1e5, 1e9),
            };
            let direction = Vector3::new(
                sweep.uniform(-1.0, 1.0),
                sweep.uniform(-1.0, 1.0),
                sweep.uniform(-1.0, 1.0),
            );
            if direction.norm() < 1e-3 {
                continue;
            }
            let position = direction.normalize() * radius;
            let geodetic = shape.position_to_geodetic(&position).unwrap();
            let back = shape.geodetic_to_position(&geodetic).unwrap();
            // The forward map at h ≈ −b (centre) computes N + h with cancellation: its
            // round-off is ε·a, hence max(|r|, a).
            let residual = (back - position).norm();
            worst_residual = worst_residual.max(residual);
            worst_residual_ratio =
                worst_residual_ratio.max(residual / (8.0 * EPS * radius.max(WGS84_EQUATORIAL_RADIUS)));
            let foot = ellipse.nearest_surface_point(position.xy().norm(), position.z.abs());
            let class = index % 3;
            most_iterations[class] = most_iterations[class].max(foot.iterations);
            total_iterations[class] += foot.iterations;
            counted[class] += 1;
        }
        eprintln!(
            "inverse residual: max {worst_residual:.3e} m ({worst_residual_ratio:.3} of 8ε·max(|r|, a)); \
             evaluations of g (most, mean): centre {}, {:.2}; surface {}, {:.2}; 1e5..1e9 m {}, {:.2}",
            most_iterations[0],
            total_iterations[0] as f64 / counted[0] as f64,
            most_iterations[1],
            total_iterations[1] as f64 / counted[1] as f64,
            most_iterations[2],
            total_iterations[2] as f64 / counted[2] as f64,
        );
        assert!(worst_residual_ratio <= 1.0);
        assert!(most_iterations.iter().all(|&count| count < MAX_ITERATIONS));
    }

    /// Near the cusps of the evolute (the astroid with cusps at p = a e² on the equatorial
    /// plane and w = (a² − b²)/b on the axis), where the stationarity equation has a double
    /// root and Newton's method slows down, the safeguarded iteration still converges before
    /// its cap and the result maps back to the position.
    #[test]
    fn evolute_cusps_converge() {
        let shape = PlanetShape::wgs84();
        let ellipse = shape.ellipse().unwrap();
        let (a, b) = (shape.equatorial_radius(), shape.polar_radius());
        let equatorial_cusp = a * shape.eccentricity_squared();
        let polar_cusp = (a * a - b * b) / b;
        let mut sweep = Sweep(5);
        let mut most = 0_usize;
        for index in 0..100_000 {
            let offset = sweep.log_uniform(1e-12, 1e-1) * if index % 2 == 0 { 1.0 } else { -1.0 };
            let across = sweep.log_uniform(1e-12, 1e3);
            let (p, w) = if index % 4 < 2 {
                (equatorial_cusp * (1.0 + offset), across)
            } else {
                (across, polar_cusp * (1.0 + offset))
            };
            let foot = ellipse.nearest_surface_point(p, w);
            most = most.max(foot.iterations);
            let position = Vector3::new(p, 0.0, w);
            let back = shape
                .geodetic_to_position(&shape.position_to_geodetic(&position).unwrap())
                .unwrap();
            // Round-off of the forward map at h ≈ −b: 8ε·a (as in the sweep above).
            assert!((back - position).norm() <= 8.0 * EPS * a, "{position:?}");
        }
        eprintln!("evolute cusps: most evaluations of g {most}");
        assert!(most < MAX_ITERATIONS);
    }

    /// Inside the evolute the altitude is minus the distance to the nearest surface point.
    #[test]
    fn centre_region_altitude_is_nearest_distance() {
        let shape = PlanetShape::wgs84();
        let (a, b) = (shape.equatorial_radius(), shape.polar_radius());
        // 200001 samples of the meridian quarter-ellipse: the sampled minimum exceeds the
        // true one by at most (Δt)² max|d″| / 8 ≈ (7.9e-6)² · 6.4e6 m / 8 ≈ 5e-5 m.
        let samples: Vec<(f64, f64)> = (0..=200_000)
            .map(|index| {
                let t = FRAC_PI_2 * index as f64 / 200_000.0;
                (a * t.cos(), b * t.sin())
            })
            .collect();
        let mut sweep = Sweep(11);
        for _ in 0..200 {
            let position = Vector3::new(
                sweep.uniform(-5e4, 5e4),
                sweep.uniform(-5e4, 5e4),
                sweep.uniform(-5e4, 5e4),
            );
            let (p, w) = (position.xy().norm(), position.z.abs());
            let nearest = samples
                .iter()
                .map(|(sx, sz)| (p - sx).hypot(w - sz))
                .fold(f64::INFINITY, f64::min);
            let geodetic = shape.position_to_geodetic(&position).unwrap();
            assert!(geodetic.altitude < 0.0);
            assert!(-geodetic.altitude <= nearest + 1e-6, "{position:?}");
            assert!(-geodetic.altitude >= nearest - 1e-4, "{position:?}");
        }
        // On the equatorial plane inside the evolute: the northern of the two nearest points.
        let geodetic = shape
            .position_to_geodetic(&Vector3::new(1000.0, 0.0, 0.0))
            .unwrap();
        assert!(geodetic.latitude > 1.0 && geodetic.latitude < FRAC_PI_2);
        // On the polar axis: the pole.
        let geodetic = shape
            .position_to_geodetic(&Vector3::new(0.0, 0.0, -10.0))
            .unwrap();
        assert_eq!(geodetic.latitude, -FRAC_PI_2);
        assert_eq!(geodetic.longitude, 0.0);
        // h = |z| − b is one subtraction: one rounding of ≈ b.
        assert!((geodetic.altitude - (10.0 - b)).abs() <= 2.0 * EPS * b);
        // Tiny positions near the centre stay finite.
        let geodetic = shape
            .position_to_geodetic(&Vector3::new(1e-300, -2e-300, 3e-300))
            .unwrap();
        assert!(geodetic.latitude.is_finite() && geodetic.altitude.is_finite());
        assert!((geodetic.altitude + b).abs() < 1e-6);
    }

    /// Published values: GeographicLib's CartConvert manual page (C. F. F. Karney,
    /// GeographicLib, `man/CartConvert.pod`, EXAMPLES), WGS-84:
    /// - `echo 33.3 44.4 6000 | CartConvert` ⇒ `3816209.60 3737108.55 3485109.57` (m, printed
    ///   to 0.01 m, hence the 0.005 m tolerance);
    /// - `echo 30000 30000 0 | CartConvert -r` ⇒ `6.483 45 -6335709.73` (a point inside the
    ///   evolute; latitude printed to 0.001°, altitude to 0.01 m).
    #[test]
    fn published_values() {
        let shape = PlanetShape::wgs84();
        let position = shape
            .geodetic_to_position(&Geodetic::new(
                33.3_f64.to_radians(),
                44.4_f64.to_radians(),
                6000.0,
            ))
            .unwrap();
        let expected = Vector3::new(3_816_209.60, 3_737_108.55, 3_485_109.57);
        assert!((position - expected).abs().max() <= 0.005, "{position:?}");
        let geodetic = shape.position_to_geodetic(&expected).unwrap();
        // 0.005 m of printing precision on a radius of 6.4e6 m is 7.8e-10 rad = 4.5e-8°.
        assert!((geodetic.latitude.to_degrees() - 33.3).abs() < 1e-7);
        assert!((geodetic.longitude.to_degrees() - 44.4).abs() < 1e-7);
        assert!((geodetic.altitude - 6000.0).abs() < 0.005);

        let geodetic = shape
            .position_to_geodetic(&Vector3::new(30_000.0, 30_000.0, 0.0))
            .unwrap();
        assert!(
            (geodetic.latitude.to_degrees() - 6.483).abs() <= 0.0005,
            "{geodetic:?}"
        );
        assert!((geodetic.longitude.to_degrees() - 45.0).abs() <= 1e-12);
        assert!((geodetic.altitude + 6_335_709.73).abs() <= 0.005, "{geodetic:?}");

        // Exact special points: the equator at longitude 0 and the north pole.
        let position = shape.geodetic_to_position(&Geodetic::new(0.0, 0.0, 0.0)).unwrap();
        assert_eq!(position, Vector3::new(WGS84_EQUATORIAL_RADIUS, 0.0, 0.0));
        let pole = Vector3::new(0.0, 0.0, shape.polar_radius());
        let geodetic = shape.position_to_geodetic(&pole).unwrap();
        assert_eq!(
            (geodetic.latitude, geodetic.longitude, geodetic.altitude),
            (FRAC_PI_2, 0.0, 0.0)
        );
    }

    #[test]
    fn longitude_range() {
        let shape = PlanetShape::wgs84();
        let geodetic = shape
            .position_to_geodetic(&Vector3::new(-7e6, -0.0, 1.0))
            .unwrap();
        assert_eq!(geodetic.longitude, PI);
        let geodetic = shape.position_to_geodetic(&Vector3::new(-7e6, 0.0, 1.0)).unwrap();
        assert_eq!(geodetic.longitude, PI);
        let geodetic = shape
            .position_to_geodetic(&Vector3::new(-7e6, -1.0, 1.0))
            .unwrap();
        assert!(geodetic.longitude > -PI && geodetic.longitude < 0.0);
        // Longitudes outside (−π, π] are accepted by the forward map and come back wrapped.
        let position = shape
            .geodetic_to_position(&Geodetic::new(0.3, 3.0 * PI / 2.0, 100.0))
            .unwrap();
        let geodetic = shape.position_to_geodetic(&position).unwrap();
        assert!((geodetic.longitude + FRAC_PI_2).abs() <= 4.0 * EPS * PI); // sin/cos of 3π/2
    }

    #[test]
    fn serde_round_trip() {
        for shape in [PlanetShape::wgs84(), spherical_earth()] {
            let text = toml::to_string(&shape).unwrap();
            assert_eq!(toml::from_str::<PlanetShape>(&text).unwrap(), shape);
        }
        let shape: PlanetShape = toml::from_str(
            "kind = \"ellipsoid\"\nequatorial_radius = 6378137.0\nflattening = 0.0033528106647474805",
        )
        .unwrap();
        assert_eq!(shape, PlanetShape::wgs84());
        assert!(toml::from_str::<PlanetShape>("kind = \"spherical\"\nradius = 1.0\nextra = 2").is_err());
    }

    #[test]
    fn errors() {
        let shape = PlanetShape::wgs84();
        for shape in [PlanetShape::wgs84(), spherical_earth()] {
            assert!(matches!(
                shape.position_to_geodetic(&Vector3::zeros()),
                Err(Error::InvalidValue { .. })
            ));
        }
        assert!(matches!(
            shape.position_to_geodetic(&Vector3::new(f64::NAN, 0.0, 1.0)),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            shape.position_to_geodetic(&Vector3::new(1.0, f64::INFINITY, 1.0)),
            Err(Error::NonFinite { .. })
        ));
        for bad in [
            Geodetic::new(f64::NAN, 0.0, 0.0),
            Geodetic::new(0.0, f64::INFINITY, 0.0),
            Geodetic::new(0.0, 0.0, f64::NEG_INFINITY),
        ] {
            assert!(matches!(
                shape.geodetic_to_position(&bad),
                Err(Error::NonFinite { .. })
            ));
        }
        for latitude in [FRAC_PI_2 + 1e-15, -2.0] {
            assert!(matches!(
                shape.geodetic_to_position(&Geodetic::new(latitude, 0.0, 0.0)),
                Err(Error::InvalidValue { .. })
            ));
        }
        let position = Vector3::new(7e6, 0.0, 0.0);
        let site = Geodetic::new(0.1, 0.2, 0.3);
        for (bad, non_finite) in [
            (PlanetShape::Spherical { radius: 0.0 }, false),
            (PlanetShape::Spherical { radius: -1.0 }, false),
            (PlanetShape::Spherical { radius: f64::NAN }, true),
            (
                PlanetShape::Ellipsoid {
                    equatorial_radius: f64::INFINITY,
                    flattening: 0.0,
                },
                true,
            ),
            (
                PlanetShape::Ellipsoid {
                    equatorial_radius: -6e6,
                    flattening: 0.0,
                },
                false,
            ),
            (
                PlanetShape::Ellipsoid {
                    equatorial_radius: 6e6,
                    flattening: -0.1,
                },
                false,
            ),
            (
                PlanetShape::Ellipsoid {
                    equatorial_radius: 6e6,
                    flattening: 1.0,
                },
                false,
            ),
            (
                PlanetShape::Ellipsoid {
                    equatorial_radius: 6e6,
                    flattening: f64::NAN,
                },
                true,
            ),
        ] {
            let check = |result: Result<()>| match result {
                Err(Error::NonFinite { .. }) => non_finite,
                Err(Error::InvalidValue { .. }) => !non_finite,
                _ => false,
            };
            assert!(check(bad.validate()), "{bad:?}");
            assert!(check(bad.position_to_geodetic(&position).map(|_| ())), "{bad:?}");
            assert!(check(bad.geodetic_to_position(&site).map(|_| ())), "{bad:?}");
        }
        assert!(PlanetShape::spherical(-1.0).is_err());
        assert!(PlanetShape::ellipsoid(6e6, 1.5).is_err());
        // A position too large for the arithmetic is an error, not a NaN.
        let huge = Vector3::new(f64::MAX, f64::MAX, 0.0);
        assert!(shape.position_to_geodetic(&huge).is_err());
    }
}
