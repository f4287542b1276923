//! Per-body gravity controls and the apparent gravitational acceleration in a body's
//! integration frame (spec §4.1.1 "gravity controls"; §3.3.4 eq. 3.14 needs the
//! gravitational acceleration of the composite CoM in the integration frame).
//!
//! # The apparent acceleration
//!
//! The integration frame I of a body is inertial in JEOD's sense (non-rotating) but its
//! origin O is a planet's centre or a barycentre that falls freely. The acceleration of the
//! body's CoM relative to I is therefore
//!
//! `a_app(r) = Σ_s a_s(r_s) − a_O`,
//!
//! where the sum runs over the body's *active* sources s, `r_s` is the CoM relative to the
//! centre of s, and `a_O` is the gravitational acceleration of O by the same active sources:
//! - O a planet P: `a_O = Σ_{s ≠ P} μ_s (r_s,P)/|r_s,P|³` pointing from P to s (a planet does
//!   not pull itself);
//! - O a barycentre B of members m with mass weights w_m = μ_m/Σμ: `a_O = Σ_m w_m a_m`, each
//!   member's acceleration by the active sources other than itself (for the Earth–Moon
//!   barycentre the Earth–Moon terms cancel and the Sun's remains);
//! - O the solar-system barycentre (the root): `a_O = 0`.
//!
//! The origin term uses the point-mass part of each source (the planets are far apart; the
//! Earth's J2 acting on the Moon is ~1e-9 of the Moon's acceleration by the Earth), exactly as
//! JEOD's Gravity Model does for its integration-frame accelerations.
//!
//! A source is evaluated as a point mass (`spherical = true`, degree 0, or no field) or by
//! its spherical-harmonic field truncated to `degree` and `order`, in the planet-fixed frame
//! (the position is turned into the fixed frame, the acceleration and gradient back). The
//! gravity gradient ∂a/∂r is the sum over the active sources whose `gradient` flag is set
//! (the origin term does not depend on r and has none).

use serde::{Deserialize, Serialize};

use super::environment::{Environment, NodeKind, NodeSnapshot};
use crate::error::{Error, Result};
use crate::math::{Matrix3, Vector3};

/// How one gravitational source acts on one body (JEOD's `GravityControls`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GravityControl {
    /// The planet's name in the environment.
    pub source: String,
    /// Whether it acts at all.
    pub active: bool,
    /// Point mass only (ignore the field's harmonics).
    pub spherical: bool,
    /// Degree of the harmonic series used (≤ the field's; `None`: the field's maximum, or 0
    /// without a field).
    pub degree: Option<usize>,
    /// Order (≤ degree; `None`: equal to the degree).
    pub order: Option<usize>,
    /// Add this source's gravity gradient to the body's (for vehicle-point accelerations and
    /// gravity-gradient torque).
    pub gradient: bool,
}

impl GravityControl {
    /// Active, full field, no gradient.
    pub fn new(source: &str) -> Self {
        Self {
            source: source.into(),
            active: true,
            spherical: false,
            degree: None,
            order: None,
            gradient: false,
        }
    }
}

/// A control resolved against an environment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct ResolvedControl {
    pub(crate) node: usize,
    pub(crate) active: bool,
    /// Degree used (0: point mass).
    pub(crate) degree: usize,
    pub(crate) order: usize,
    pub(crate) gradient: bool,
}

/// All gravity settings of one body.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct BodyGravity {
    /// The controls as given.
    pub(crate) controls: Vec<GravityControl>,
    /// The same, resolved (node indices, concrete degree and order).
    pub(crate) resolved: Vec<ResolvedControl>,
    /// Gravity-gradient torque on (spec §4.2.1: a non-transmitted torque on the root).
    pub(crate) gradient_torque: bool,
}

impl BodyGravity {
    /// The controls as given.
    pub fn controls(&self) -> &[GravityControl] {
        &self.controls
    }
    /// Whether gravity-gradient torque is on.
    pub fn gradient_torque(&self) -> bool {
        self.gradient_torque
    }
    /// Whether any source is active.
    pub(crate) fn any_active(&self) -> bool {
        self.resolved.iter().any(|c| c.active)
    }
    /// Bit mask of the active sources' nodes.
    pub(crate) fn source_mask(&self) -> u64 {
        self.resolved
            .iter()
            .filter(|c| c.active && c.node < 64)
            .fold(0, |m, c| m | (1u64 << c.node))
    }

    /// Bit mask of the nodes whose planet-fixed attitude the evaluation needs (active
    /// sources evaluated with harmonics).
    pub(crate) fn rotation_mask(&self) -> u64 {
        self.resolved
            .iter()
            .filter(|c| c.active && c.degree > 0 && c.node < 64)
            .fold(0, |m, c| m | (1u64 << c.node))
    }
}

/// Where a body's integration frame sits among the environment's nodes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct IntegrationOrigin {
    /// The node whose inertial frame is the integration frame or its nearest environment
    /// ancestor (`None`: the root, the solar-system barycentre).
    pub(crate) node: Option<usize>,
    /// Position of the integration frame's origin relative to that node (m, ICRF axes);
    /// zero when the integration frame is the node's frame.
    pub(crate) offset: Vector3,
    /// `T_ICRF_integration` when the integration frame's axes are turned (`None`: ICRF axes).
    pub(crate) turned: Option<Matrix3>,
}

/// The apparent gravity at a point, integration-frame axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ApparentGravity {
    /// m/s².
    pub(crate) acceleration: Vector3,
    /// ∂a/∂r, 1/s² (zero unless asked for).
    pub(crate) gradient: Matrix3,
}

/// Point-mass acceleration at `r` (m, relative to the mass) and its gradient.
#[inline]
fn point_mass(mu: f64, r: &Vector3, with_gradient: bool) -> (Vector3, Matrix3) {
    let d2 = r.norm_squared();
    if d2 == 0.0 {
        return (Vector3::zeros(), Matrix3::zeros());
    }
    let d = d2.sqrt();
    let k = mu / (d2 * d);
    let a = -r * k;
    let g = if with_gradient {
        let u = r / d;
        (u * u.transpose() * 3.0 - Matrix3::identity()) * k
    } else {
        Matrix3::zeros()
    };
    (a, g)
}

impl Environment {
    /// Resolves `controls` (validation: known planets, each at most once, degree ≤ the
    /// field's, order ≤ degree, harmonics only for planets with a field — evaluated in the
    /// planet-fixed frame, or in ICRF axes for a planet without rotation); `body` names the
    /// owner in errors. Changes nothing.
    pub(crate) fn resolve_controls(
        &self,
        body: &str,
        controls: Vec<GravityControl>,
        gradient_torque: bool,
    ) -> Result<BodyGravity> {
        let mut resolved = Vec::with_capacity(controls.len());
        for (k, c) in controls.iter().enumerate() {
            let what = || format!("gravity control of body '{body}' for source '{}'", c.source);
            if controls[..k].iter().any(|d| d.source == c.source) {
                return Err(Error::InvalidValue {
                    what: what(),
                    rule: "a source may appear only once in a body's controls".into(),
                });
            }
            let node = self.planet_index(&c.source)?;
            let n = &self.nodes[node];
            let field_degree = n.field.as_ref().map_or(0, |f| f.max_degree());
            let degree = if c.spherical {
                0
            } else {
                match c.degree {
                    Some(d) if d > field_degree => {
                        return Err(Error::InvalidValue {
                            what: what(),
                            rule: match &n.field {
                                Some(f) => format!(
                                    "degree {d} exceeds the maximum degree {field_degree} of the field '{}'",
                                    f.name()
                                ),
                                None => format!(
                                    "degree {d} needs a spherical-harmonic field, and planet '{}' has none",
                                    c.source
                                ),
                            },
                        })
                    }
                    Some(d) => d,
                    None => field_degree,
                }
            };
            let order = if degree == 0 { 0 } else { c.order.unwrap_or(degree) };
            if order > degree {
                return Err(Error::InvalidValue {
                    what: what(),
                    rule: format!("order {order} exceeds the degree {degree}"),
                });
            }
            resolved.push(ResolvedControl {
                node,
                active: c.active,
                degree,
                order,
                gradient: c.gradient,
            });
        }
        let gravity = BodyGravity {
            controls,
            resolved,
            gradient_torque,
        };
        if gradient_torque && !gravity.resolved.iter().any(|c| c.gradient) {
            return Err(Error::InvalidValue {
                what: format!("gravity-gradient torque of body '{body}'"),
                rule: "needs at least one gravity control with gradient = true (the torque is computed from the gravity gradient)".into(),
            });
        }
        Ok(gravity)
    }

    /// Position of the integration frame's origin relative to the SSB (m, ICRF).
    #[inline]
    fn origin_position(origin: &IntegrationOrigin, snapshot: &[NodeSnapshot]) -> Vector3 {
        match origin.node.and_then(|k| snapshot.get(k)) {
            Some(s) => s.position + origin.offset,
            None => origin.offset,
        }
    }

    /// Node `k` relative to the integration frame `origin` at the snapshot's instant, in the
    /// integration frame's axes: the position (m) and velocity (m/s) of its centre relative
    /// to the frame's origin, `T_integration_fixed` (v_fixed = T v), and the fixed frame's
    /// rotation rate (rad/s, fixed axes). For the models that need a planet at a stage.
    pub(crate) fn node_relative(
        &self,
        k: usize,
        origin: &IntegrationOrigin,
        snapshot: &[NodeSnapshot],
    ) -> (Vector3, Vector3, Matrix3, Vector3) {
        let s = snapshot.get(k).copied().unwrap_or_default();
        let (position, velocity) = if origin.node == Some(k) {
            (-origin.offset, Vector3::zeros())
        } else {
            let origin_velocity = origin
                .node
                .and_then(|m| snapshot.get(m))
                .map_or(Vector3::zeros(), |o| o.velocity);
            (
                s.position - Self::origin_position(origin, snapshot),
                s.velocity - origin_velocity,
            )
        };
        match &origin.turned {
            Some(t) => (
                t * position,
                t * velocity,
                s.to_fixed * t.transpose(),
                s.fixed_rate,
            ),
            None => (position, velocity, s.to_fixed, s.fixed_rate),
        }
    }

    /// Gravitational acceleration of the integration frame's origin by the active sources
    /// (point masses; see the module doc).
    fn origin_acceleration(
        &self,
        gravity: &BodyGravity,
        origin: &IntegrationOrigin,
        snapshot: &[NodeSnapshot],
    ) -> Vector3 {
        let Some(k) = origin.node else {
            return Vector3::zeros();
        };
        let pulled = |m: usize| -> Vector3 {
            let at = snapshot.get(m).map_or(Vector3::zeros(), |s| s.position);
            let mut a = Vector3::zeros();
            for c in gravity.resolved.iter().filter(|c| c.active && c.node != m) {
                let source = snapshot.get(c.node).map_or(Vector3::zeros(), |s| s.position);
                a += point_mass(self.nodes[c.node].mu, &(at - source), false).0;
            }
            a
        };
        match self.nodes[k].kind {
            NodeKind::Planet => pulled(k),
            NodeKind::Barycentre => self.nodes[k].members.iter().map(|&(m, w)| pulled(m) * w).sum(),
        }
    }

    /// Apparent gravity at `r` (m, relative to the integration frame's origin, its axes) for
    /// a body with `gravity` controls whose integration frame is `origin`, at the instant of
    /// `snapshot`. Allocates nothing.
    pub(crate) fn apparent_gravity(
        &self,
        gravity: &BodyGravity,
        origin: &IntegrationOrigin,
        snapshot: &[NodeSnapshot],
        r: &Vector3,
        with_gradient: bool,
    ) -> Result<ApparentGravity> {
        let r_icrf = match &origin.turned {
            Some(t) => t.tr_mul(r),
            None => *r,
        };
        let origin_position = Self::origin_position(origin, snapshot);
        let mut acceleration = Vector3::zeros();
        let mut gradient = Matrix3::zeros();
        for c in gravity.resolved.iter().filter(|c| c.active) {
            let node = &self.nodes[c.node];
            let s = snapshot.get(c.node).copied().unwrap_or_default();
            // Relative position without cancellation when the source is the origin's node.
            let relative = if origin.node == Some(c.node) {
                origin.offset + r_icrf
            } else {
                (origin_position - s.position) + r_icrf
            };
            let want = with_gradient && c.gradient;
            match (&node.field, c.degree) {
                (Some(field), degree) if degree > 0 => {
                    let fixed = s.to_fixed * relative;
                    let sample = field.evaluate(&fixed, degree, c.order, want)?;
                    acceleration += s.to_fixed.tr_mul(&sample.acceleration);
                    if let Some(g) = sample.gradient {
                        gradient += s.to_fixed.transpose() * g * s.to_fixed;
                    }
                }
                _ => {
                    let (a, g) = point_mass(node.mu, &relative, want);
                    acceleration += a;
                    gradient += g;
                }
            }
        }
        acceleration -= self.origin_acceleration(gravity, origin, snapshot);
        if let Some(t) = &origin.turned {
            acceleration = t * acceleration;
            gradient = t * gradient * t.transpose();
        }
        Ok(ApparentGravity {
            acceleration,
            gradient,
        })
    }
}

/// Gravity-gradient torque about the CoM, `τ_i = −ε_ijk (G I)_kj` (from τ = ∫ ρ × (G ρ) dm
/// with ∫ ρρᵀ dm = ½ tr(I) E − I; the E part vanishes because G is symmetric), for the
/// gradient `g` and the inertia `inertia` about the CoM, both in the same axes (the torque is
/// in those axes). For a point-mass source it is `3μ/r³ r̂ × (I r̂)`.
pub(crate) fn gravity_gradient_torque(g: &Matrix3, inertia: &Matrix3) -> Vector3 {
    let m = g * inertia;
    Vector3::new(
        m[(1, 2)] - m[(2, 1)],
        m[(2, 0)] - m[(0, 2)],
        m[(0, 1)] - m[(1, 0)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tensor form equals the classical point-mass formula 3μ/r³ r̂ × I r̂. The tensor
    /// form subtracts products of size |G||I| ≈ 3·|τ|/sin(angle) here, so a few ulps of those:
    /// 1e-13 relative of |τ|.
    #[test]
    fn gradient_torque_equals_point_mass_formula() {
        let mu = 3.986004418e14;
        let r = Vector3::new(6.9e6, -1.2e6, 0.4e6);
        let (_, g) = point_mass(mu, &r, true);
        let inertia = Matrix3::new(1200.0, 15.0, -30.0, 15.0, 900.0, 22.0, -30.0, 22.0, 400.0);
        let tau = gravity_gradient_torque(&g, &inertia);
        let u = r.normalize();
        let expected = u.cross(&(inertia * u)) * (3.0 * mu / r.norm().powi(3));
        assert!(
            (tau - expected).norm() < 1e-13 * expected.norm(),
            "{tau} vs {expected}"
        );
        // A sphere feels none.
        let sphere = Matrix3::identity() * 500.0;
        assert!(gravity_gradient_torque(&g, &sphere).norm() < 1e-20);
    }

    /// Builds an environment by hand: Earth and Moon under a barycentre, the Sun at the root.
    fn earth_moon_barycentre() -> (Environment, Vec<NodeSnapshot>) {
        use super::super::environment::{EphemerisSource, Node, PlanetRotation};
        use crate::handles::FrameId;
        let planet = |name: &str, mu: f64, parent: Option<usize>| Node {
            name: name.into(),
            kind: NodeKind::Planet,
            chain: None,
            naif: None,
            fixed_position: Vector3::zeros(),
            mu,
            field: None,
            rotation: PlanetRotation::None,
            inertial: FrameId::default(),
            fixed_frame: None,
            parent,
            members: Vec::new(),
        };
        let (mu_e, mu_m, mu_s) = (3.986e14, 4.903e12, 1.327e20);
        let mut bary = planet("EMBary", mu_e + mu_m, None);
        bary.kind = NodeKind::Barycentre;
        bary.members = vec![(0, mu_e / (mu_e + mu_m)), (1, mu_m / (mu_e + mu_m))];
        let env = Environment {
            ephemeris: EphemerisSource::Fixed,
            nodes: vec![
                planet("Earth", mu_e, Some(3)),
                planet("Moon", mu_m, Some(3)),
                planet("Sun", mu_s, None),
                bary,
            ],
            root: FrameId::default(),
            orientation_update_interval: 60.0,
        };
        let at = |x: f64, y: f64| NodeSnapshot {
            position: Vector3::new(x, y, 1.0e6),
            ..Default::default()
        };
        let snapshot = vec![
            at(1.4959e11, 0.0),
            at(1.4959e11 + 3.84e8, 2.0e7),
            at(0.0, 0.0),
            at(1.4959e11 + 4.67e6, 2.4e5),
        ];
        (env, snapshot)
    }

    fn controls(env: &Environment, names: &[&str]) -> BodyGravity {
        env.resolve_controls(
            "probe",
            names.iter().map(|n| GravityControl::new(n)).collect(),
            false,
        )
        .unwrap()
    }

    /// In the Earth–Moon barycentre frame the subtracted acceleration is the mass-weighted
    /// mean of the Earth's and the Moon's, each pulled by the active sources other than
    /// itself (independent formula; sums of the same terms: 1e-15 relative of the Sun's
    /// pull, the largest). With all three active the Earth–Moon terms cancel in the mean
    /// and only the Sun's remains (to the ratio of the tidal term to the Sun's pull, ~1e-3).
    #[test]
    fn barycentre_origin_acceleration_is_the_weighted_mean() {
        let (env, snap) = earth_moon_barycentre();
        let gravity = controls(&env, &["Earth", "Moon", "Sun"]);
        let origin = IntegrationOrigin {
            node: Some(3),
            offset: Vector3::zeros(),
            turned: None,
        };
        let found = env.origin_acceleration(&gravity, &origin, &snap);
        let pm = |mu: f64, from: usize, to: usize| {
            point_mass(mu, &(snap[from].position - snap[to].position), false).0
        };
        let (mu_e, mu_m, mu_s) = (env.nodes[0].mu, env.nodes[1].mu, env.nodes[2].mu);
        let w_e = mu_e / (mu_e + mu_m);
        let a_earth = pm(mu_m, 0, 1) + pm(mu_s, 0, 2);
        let a_moon = pm(mu_e, 1, 0) + pm(mu_s, 1, 2);
        let expected = a_earth * w_e + a_moon * (1.0 - w_e);
        let scale = pm(mu_s, 0, 2).norm();
        assert!((found - expected).norm() < 1e-15 * scale, "{found} vs {expected}");
        // The mutual terms cancel: the mean is close to the Sun's pull at the barycentre.
        let sun_at_barycentre = pm(mu_s, 3, 2);
        assert!((found - sun_at_barycentre).norm() < 1e-3 * scale);
        // (w_E μ_M − w_M μ_E)/d² = 0 up to the rounding of the weights and the products: a
        // few ulps of the terms.
        let mutual = pm(mu_m, 0, 1) * w_e + pm(mu_e, 1, 0) * (1.0 - w_e);
        assert!(
            mutual.norm() < 1e-14 * pm(mu_m, 0, 1).norm(),
            "{:e}",
            mutual.norm() / pm(mu_m, 0, 1).norm()
        );
        // In the Earth's frame: the Earth does not pull itself.
        let earth_origin = IntegrationOrigin {
            node: Some(0),
            ..origin
        };
        let found = env.origin_acceleration(&gravity, &earth_origin, &snap);
        assert!((found - a_earth).norm() < 1e-15 * scale);
        // With the Sun inactive, nothing of it remains anywhere.
        let no_sun = controls(&env, &["Earth", "Moon"]);
        let found = env.origin_acceleration(&no_sun, &earth_origin, &snap);
        assert_eq!(found, pm(mu_m, 0, 1));
        // The root (SSB) does not accelerate.
        let root = IntegrationOrigin { node: None, ..origin };
        assert_eq!(env.origin_acceleration(&gravity, &root, &snap), Vector3::zeros());
    }

    /// A turned integration frame gets the acceleration in its own axes: T·a and T·G·Tᵀ of
    /// the unturned result (the same numbers rotated: 1e-15 relative).
    #[test]
    fn turned_integration_frames_get_their_own_axes() {
        let (env, snap) = earth_moon_barycentre();
        let gravity = env
            .resolve_controls(
                "probe",
                vec![GravityControl {
                    gradient: true,
                    ..GravityControl::new("Earth")
                }],
                false,
            )
            .unwrap();
        let plain = IntegrationOrigin {
            node: Some(0),
            offset: Vector3::zeros(),
            turned: None,
        };
        let t = *nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 1.1).matrix();
        let turned = IntegrationOrigin {
            turned: Some(t),
            ..plain
        };
        let r = Vector3::new(7.0e6, -1.0e6, 2.0e5);
        let a = env.apparent_gravity(&gravity, &plain, &snap, &r, true).unwrap();
        let b = env
            .apparent_gravity(&gravity, &turned, &snap, &(t * r), true)
            .unwrap();
        assert!((b.acceleration - t * a.acceleration).norm() < 1e-15 * a.acceleration.norm());
        assert!((b.gradient - t * a.gradient * t.transpose()).amax() < 1e-15 * a.gradient.amax());
    }
}
