//! The North–East–Down (NED) frame of a site or of a vehicle's sub-point.
//!
//! At geodetic latitude φ and longitude λ (radians; see [`super::geodetic`]) the NED axes,
//! written in planet-fixed components, are
//!
//! - north `x̂ = (−sin φ cos λ, −sin φ sin λ, cos φ)`,
//! - east `ŷ = (−sin λ, cos λ, 0)`,
//! - down `ẑ = (−cos φ cos λ, −cos φ sin λ, −sin φ)`,
//!
//! a right-handed set (`x̂ × ŷ = ẑ`). Down is the inward normal of the ellipsoid for a
//! geodetic latitude and `−r̂` on a sphere (whose latitudes are geocentric). The attitude
//! `T_pfix_NED` has these vectors as its rows, so `v_NED = T_pfix_NED · v_pfix`
//! (`docs/conventions.md`).
//!
//! The NED frames here are fixed in the planet-fixed frame: their states relative to it
//! have zero velocity and angular velocity. [`ned_of_point`] places one at the current
//! sub-point of a vehicle, as a snapshot re-evaluated whenever the vehicle moves; the
//! vehicle's own velocity in NED axes then follows from composition (see the test
//! `vehicle_state_in_ned`).

use crate::error::Result;
use crate::frame::FrameState;
use crate::math::{LeftQuaternion, Matrix3, Vector3};

use super::geodetic::{Geodetic, PlanetShape};

/// `T_pfix_NED` at latitude `latitude` and longitude `longitude` (rad): rows north, east,
/// down in planet-fixed components (module doc). Pure trigonometry: non-finite angles give
/// a non-finite matrix (the state functions below check their inputs).
pub fn ned_transform(latitude: f64, longitude: f64) -> Matrix3 {
    let (sin_latitude, cos_latitude) = latitude.sin_cos();
    let (sin_longitude, cos_longitude) = longitude.sin_cos();
    Matrix3::new(
        -sin_latitude * cos_longitude,
        -sin_latitude * sin_longitude,
        cos_latitude,
        -sin_longitude,
        cos_longitude,
        0.0,
        -cos_latitude * cos_longitude,
        -cos_latitude * sin_longitude,
        -sin_latitude,
    )
}

/// The state of the NED frame of the site `site` relative to the planet-fixed frame of a
/// planet of shape `shape`: position of the site (m, planet-fixed axes), zero velocity,
/// attitude `T_pfix_NED`, zero angular velocity. Errors: an invalid shape, a non-finite
/// coordinate, a latitude outside [−π/2, π/2].
pub fn ned_frame_state(shape: &PlanetShape, site: &Geodetic) -> Result<FrameState> {
    let position = shape.geodetic_to_position(site)?;
    fixed_frame(position, site)
}

/// The NED frame at the geodetic sub-point of the planet-fixed position `position_pfix` (m),
/// with its origin at that position (not on the surface): the state relative to the
/// planet-fixed frame, with position `position_pfix`, zero velocity, attitude `T_pfix_NED`
/// at the point's geodetic latitude and longitude, zero angular velocity. This is the
/// frame in which a vehicle's NED-derived state is expressed. Errors: as
/// [`PlanetShape::position_to_geodetic`] (an invalid shape, a non-finite position, the
/// planet centre).
pub fn ned_of_point(shape: &PlanetShape, position_pfix: &Vector3) -> Result<FrameState> {
    let geodetic = shape.position_to_geodetic(position_pfix)?;
    fixed_frame(*position_pfix, &geodetic)
}

fn fixed_frame(position: Vector3, geodetic: &Geodetic) -> Result<FrameState> {
    let transform = ned_transform(geodetic.latitude, geodetic.longitude);
    FrameState::new(
        position,
        Vector3::zeros(),
        LeftQuaternion::from_matrix_unchecked(&transform),
        Vector3::zeros(),
        || "NED frame".into(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;
    use crate::math::validate_transformation_matrix;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    const EPS: f64 = f64::EPSILON;

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 2000,
            failure_persistence: None,
            ..ProptestConfig::default()
        })]

        /// Orthonormal and proper: each element of T Tᵀ − I is a sum of three products of
        /// rounded sines and cosines (≤ ~4ε each), so 1e-15 (≈ 4.5ε) bounds it; likewise the
        /// determinant.
        #[test]
        fn orthonormal_and_proper(latitude in -FRAC_PI_2..=FRAC_PI_2, longitude in -PI..=PI) {
            let transform = ned_transform(latitude, longitude);
            let deviation = (transform * transform.transpose() - Matrix3::identity()).abs().max();
            prop_assert!(deviation <= 1e-15, "{deviation}");
            // Cofactor determinant: ≈ 8ε of round-off plus the deviation above: 16ε.
            prop_assert!((transform.determinant() - 1.0).abs() <= 16.0 * EPS);
            prop_assert!(validate_transformation_matrix(&transform, || "NED".into()).is_ok());
            // Right-handed: north × east = down, to the same round-off.
            let (north, east, down) = (
                transform.row(0).transpose(),
                transform.row(1).transpose(),
                transform.row(2).transpose(),
            );
            prop_assert!((north.cross(&east) - down).abs().max() <= 1e-15);
        }

        /// Down is the inward ellipsoid normal: minus the normalized gradient of
        /// (x² + y²)/a² + z²/b² − 1 at the surface point. The gradient is built from the
        /// rounded position (relative error ≈ 2ε) and normalized (≈ 2ε more); the NED row
        /// from sines and cosines (≈ 2ε): 8ε bounds the difference.
        #[test]
        fn down_is_ellipsoid_normal(latitude in -FRAC_PI_2..=FRAC_PI_2, longitude in -PI..=PI) {
            let shape = PlanetShape::wgs84();
            let (a, b) = (shape.equatorial_radius(), shape.polar_radius());
            let site = Geodetic::new(latitude, longitude, 0.0);
            let point = shape.geodetic_to_position(&site).unwrap();
            let gradient = Vector3::new(
                2.0 * point.x / (a * a),
                2.0 * point.y / (a * a),
                2.0 * point.z / (b * b),
            );
            let down = ned_transform(latitude, longitude).row(2).transpose();
            let difference = (down + gradient.normalize()).abs().max();
            prop_assert!(difference <= 8.0 * EPS, "{difference}");
            // The same holds above the surface: the normal through the point is the normal
            // at its foot, and the inverse returns that foot's latitude.
            let above = shape.geodetic_to_position(&Geodetic::new(latitude, longitude, 4e5)).unwrap();
            let frame = ned_of_point(&shape, &above).unwrap();
            prop_assert!((frame.matrix().row(2).transpose() + gradient.normalize()).abs().max() <= 1e-14);
        }

        /// On a sphere (geocentric latitude) down is −r̂.
        #[test]
        fn spherical_down_is_minus_radial(x in -1e7..1e7_f64, y in -1e7..1e7_f64, z in -1e7..1e7_f64) {
            prop_assume!(Vector3::new(x, y, z).norm() > 1.0);
            let shape = PlanetShape::Spherical { radius: 6_371_000.0 };
            let position = Vector3::new(x, y, z);
            let frame = ned_of_point(&shape, &position).unwrap();
            // Rows from sines and cosines of atan2 results (≈ 4ε), r̂ from a normalization
            // (≈ 2ε); the state's matrix is rebuilt from its quaternion (≈ 4ε): 1e-15.
            prop_assert!((frame.matrix().row(2).transpose() + position.normalize()).abs().max() <= 1e-15);
        }
    }

    /// At latitude 0, longitude 0: north = +z, east = +y, down = −x (an exact permutation).
    #[test]
    fn permutation_at_origin() {
        let expected = Matrix3::new(0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0);
        let transform = ned_transform(0.0, 0.0);
        // sin 0 = 0 exactly, so the zero entries are ±0.
        assert_eq!(transform, expected);
        // At the north pole, longitude 0: north = −x, east = +y, down = −z (to cos(FRAC_PI_2)
        // = 6.1e-17).
        let pole = ned_transform(FRAC_PI_2, 0.0);
        let expected = Matrix3::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0);
        assert!((pole - expected).abs().max() <= 1e-16);
    }

    #[test]
    fn site_state() {
        let shape = PlanetShape::wgs84();
        let site = Geodetic::new(0.7, -1.9, 1234.0);
        let state = ned_frame_state(&shape, &site).unwrap();
        assert_eq!(state.position, shape.geodetic_to_position(&site).unwrap());
        assert_eq!(state.velocity, Vector3::zeros());
        assert_eq!(state.ang_vel, Vector3::zeros());
        // The matrix is rebuilt from the quaternion extracted from T (round-off ≈ 4ε).
        assert!((state.matrix() - ned_transform(0.7, -1.9)).abs().max() <= 1e-15);
    }

    /// The NED frame of a site on a rotating planet, composed with the planet-fixed frame's
    /// state relative to the inertial frame (FrameState::compose), is the NED frame moving
    /// with the planet: position T_ipᵀ r, velocity T_ipᵀ (ω × r), attitude T_pn T_ip,
    /// angular velocity T_pn ω (NED axes).
    #[test]
    fn composes_with_rotating_planet() {
        let shape = PlanetShape::wgs84();
        let site = Geodetic::new(-0.4, 2.2, 350.0);
        let ned_in_pfix = ned_frame_state(&shape, &site).unwrap();
        let rate = 7.292_115e-5;
        let angle = 1.234;
        let pfix_in_inertial = FrameState::new(
            Vector3::zeros(),
            Vector3::zeros(),
            LeftQuaternion::from_axis_angle(Vector3::z(), angle, || "pfix".into()).unwrap(),
            Vector3::new(0.0, 0.0, rate),
            || "pfix".into(),
        )
        .unwrap();
        let ned_in_inertial = FrameState::compose(&pfix_in_inertial, &ned_in_pfix);

        let t_ip = *pfix_in_inertial.matrix();
        let t_pn = ned_transform(site.latitude, site.longitude);
        let r = ned_in_pfix.position;
        let omega = Vector3::new(0.0, 0.0, rate);
        // Products of a few rounded rotations applied to |r| ≈ 6.4e6 m: ≈ 8ε|r| ≈ 1e-8 m.
        assert!((ned_in_inertial.position - t_ip.transpose() * r).norm() <= 8.0 * EPS * r.norm());
        // |ω × r| ≈ 465 m/s: 8ε·465 ≈ 1e-12 m/s.
        let velocity = t_ip.transpose() * omega.cross(&r);
        assert!((ned_in_inertial.velocity - velocity).norm() <= 8.0 * EPS * velocity.norm());
        assert!((ned_in_inertial.matrix() - t_pn * t_ip).abs().max() <= 1e-15);
        assert!((ned_in_inertial.ang_vel - t_pn * omega).norm() <= 4.0 * EPS * rate);
        // The NED up axis (−down), in inertial axes, is the site normal turned by the planet.
        let up_inertial = -(ned_in_inertial.matrix().row(2).transpose());
        let up_pfix = -(t_pn.row(2).transpose());
        assert!((up_inertial - t_ip.transpose() * up_pfix).abs().max() <= 1e-15);
    }

    /// A vehicle's state in its NED frame: composing the inverse of the NED frame's state
    /// (planet-fixed → NED) with the vehicle's planet-fixed state puts the vehicle at the NED
    /// origin with its planet-fixed velocity turned into NED axes.
    #[test]
    fn vehicle_state_in_ned() {
        let shape = PlanetShape::wgs84();
        let position = Vector3::new(4.1e6, -3.3e6, 3.9e6);
        let velocity = Vector3::new(120.0, 7100.0, -2300.0);
        let vehicle_in_pfix = FrameState::new(
            position,
            velocity,
            LeftQuaternion::identity(),
            Vector3::zeros(),
            || "vehicle".into(),
        )
        .unwrap();
        let ned = ned_of_point(&shape, &position).unwrap();
        assert_eq!(ned.position, position);
        let geodetic = shape.position_to_geodetic(&position).unwrap();
        assert!(
            (ned.matrix() - ned_transform(geodetic.latitude, geodetic.longitude))
                .abs()
                .max()
                <= 1e-15
        );
        let vehicle_in_ned = FrameState::compose(&ned.inverse(), &vehicle_in_pfix);
        // r = r_site − r_site with rotations in between: ≈ 4ε|r| ≈ 6e-9 m.
        assert!(vehicle_in_ned.position.norm() <= 8.0 * EPS * position.norm());
        let expected = ned.matrix() * velocity;
        assert!((vehicle_in_ned.velocity - expected).norm() <= 8.0 * EPS * velocity.norm());
        // Down points at the planet: the vertical speed is minus the rate of altitude, i.e.
        // the component of the velocity along the ellipsoid normal.
        let up = -(ned.matrix().row(2).transpose());
        assert!((vehicle_in_ned.velocity.z + velocity.dot(&up)).abs() <= 8.0 * EPS * velocity.norm());
    }

    #[test]
    fn errors() {
        let shape = PlanetShape::wgs84();
        assert!(matches!(
            ned_of_point(&shape, &Vector3::zeros()),
            Err(Error::InvalidValue { .. })
        ));
        assert!(matches!(
            ned_of_point(&shape, &Vector3::new(1.0, f64::NAN, 0.0)),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            ned_frame_state(&shape, &Geodetic::new(0.1, f64::INFINITY, 0.0)),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            ned_frame_state(&shape, &Geodetic::new(1.6, 0.0, 0.0)),
            Err(Error::InvalidValue { .. })
        ));
        let bad = PlanetShape::Ellipsoid {
            equatorial_radius: 6e6,
            flattening: 1.0,
        };
        assert!(matches!(
            ned_frame_state(&bad, &Geodetic::new(0.1, 0.2, 0.0)),
            Err(Error::InvalidValue { .. })
        ));
        assert!(matches!(
            ned_of_point(&bad, &Vector3::x()),
            Err(Error::InvalidValue { .. })
        ));
    }
}
