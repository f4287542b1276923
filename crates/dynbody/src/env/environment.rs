//! The planets of a simulation: where they are (ephemerides), how they turn (planet-fixed
//! frames) and how strongly they pull (gravitational parameters and fields). This is JEOD's
//! Environment as the Dynamic Body Model sees it (spec §3.1.1.3: the inertial frames of the
//! planets are the integration frames; §3.1.1.11 and §4.1.1: the gravitational sources).
//!
//! # Frames
//!
//! Installing an [`EnvironmentSpec`] in a [`crate::world::World`] creates the root
//! `SSB.inertial` (the solar-system barycentre, ICRF axes) and, for every planet `P`,
//! `P.inertial` (origin at the planet's centre, ICRF axes, non-rotating) and, when the planet
//! turns, `P.pfix` (planet-fixed, child of `P.inertial`). Planets that share an intermediate
//! barycentre in the ephemeris (the Earth and the Moon share NAIF 3) hang under that
//! barycentre's inertial frame (`EMBary.inertial`), which hangs under the root. Every
//! inertial frame has ICRF axes; only the origins move, with the ephemeris.
//!
//! # Ephemeris modes
//!
//! - [`EphemerisSource::Spk`]: positions and velocities from a JPL SPK file
//!   ([`super::spk::SpkFile`]), evaluated at TDB.
//! - [`EphemerisSource::Fixed`]: no file; every planet sits at its fixed position relative to
//!   the barycentre, at rest (a single Earth at the origin is the usual case; an empty
//!   planet list is empty space).

use std::sync::Arc;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::earth_orientation::{EarthOrientation, EarthSlowTerms};
use super::moon_orientation::moon_iau_transform;
use super::spk::{naif_id, naif_name, Chain, SpkFile, TdbSeconds};
use super::SphericalHarmonicField;
use crate::error::{Error, Result};
use crate::handles::FrameId;
use crate::math::{Matrix3, Vector3};
use crate::time::{Epoch, TimeScale};

/// When the planets' positions and orientations are evaluated during an integration step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EphemerisUpdate {
    /// At every derivative evaluation, at the stage's own time (the default; the more
    /// accurate choice: the third-body and planet-fixed terms follow the planets).
    #[default]
    PerStage,
    /// Once per step: every stage of a step sees the planets (positions, velocities and
    /// planet-fixed orientations) where they were at the step's start, as JEOD's
    /// environment jobs do (they run once per integration step, before the integrator's
    /// derivative jobs). The planets still move to the step's end when the step commits.
    PerStep,
}

crate::error::named_choices!(EphemerisUpdate, "ephemeris update", {
    PerStage => "per_stage",
    PerStep => "per_step",
});

/// Name of the root frame an environment creates.
pub const ROOT_FRAME: &str = "SSB.inertial";

/// An SPK file shared between clones of a World; serialized as its path (a checkpoint
/// reloads the file).
#[derive(Debug, Clone)]
pub struct SharedSpk(pub Arc<SpkFile>);

impl Serialize for SharedSpk {
    fn serialize<S: Serializer>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error> {
        serializer.serialize_str(self.0.name())
    }
}

impl<'de> Deserialize<'de> for SharedSpk {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> std::result::Result<Self, D::Error> {
        let path = String::deserialize(deserializer)?;
        SpkFile::load(std::path::Path::new(&path))
            .map(|f| SharedSpk(Arc::new(f)))
            .map_err(serde::de::Error::custom)
    }
}

/// Where planet positions come from.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum EphemerisSource {
    /// No file: planets at their fixed positions, at rest.
    Fixed,
    /// A JPL SPK file.
    Spk(SharedSpk),
}

/// How a planet's body-fixed frame turns relative to its inertial frame.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum PlanetRotation {
    /// It does not turn: no `P.pfix` frame (a spherical-harmonic field then needs
    /// `spherical = true` controls, or it is evaluated in ICRF axes).
    None,
    /// The Earth: ICRF → ITRF by [`EarthOrientation`] (IAU 2006/2000A with IERS EOP, or
    /// the rotation angle only).
    Earth(EarthOrientation),
    /// The Moon: IAU WGCCRE 2009 rotation elements ([`super::moon_orientation`]).
    MoonIau,
}

/// A planet to add to an environment.
#[derive(Debug, Clone)]
pub struct PlanetSpec {
    /// Name: a NAIF name (`"Earth"`, `"Moon"`, `"Sun"`, `"Mars"`, …) when an ephemeris is used.
    pub name: String,
    /// Gravitational parameter GM (m³/s²); `None`: the field's, else the DE421 value of the
    /// named planet ([`default_mu`]).
    pub mu: Option<f64>,
    /// Spherical-harmonic field in the planet-fixed frame, if any.
    pub field: Option<SphericalHarmonicField>,
    /// Rotation; `None`: the default of the name (Earth: IAU 2006/2000A without EOP; Moon:
    /// IAU rotation elements; others: no rotation).
    pub rotation: Option<PlanetRotation>,
    /// Position relative to the barycentre (m, ICRF) when no ephemeris is used.
    pub fixed_position: Vector3,
}

impl PlanetSpec {
    /// A planet with the defaults of its name.
    pub fn new(name: &str) -> Self {
        Self {
            name: name.into(),
            mu: None,
            field: None,
            rotation: None,
            fixed_position: Vector3::zeros(),
        }
    }
}

/// A set of planets and their ephemeris.
#[derive(Debug, Clone)]
pub struct EnvironmentSpec {
    /// Where positions come from.
    pub ephemeris: EphemerisSource,
    /// The planets.
    pub planets: Vec<PlanetSpec>,
}

/// DE421 gravitational parameters (m³/s²) of the named bodies (Folkner, Williams & Boggs,
/// *The Planetary and Lunar Ephemeris DE 421*, IPN Progress Report 42-178, 2009, Table 1;
/// planets with satellites: the system value).
pub fn default_mu(name: &str) -> Option<f64> {
    let km3 = match naif_id(name)? {
        10 => 132_712_440_040.944,
        399 => 398_600.436_233,
        301 => 4_902.800_076,
        199 | 1 => 22_032.090,
        299 | 2 => 324_858.592,
        499 | 4 => 42_828.375_214,
        599 | 5 => 126_712_764.8,
        699 | 6 => 37_940_585.2,
        799 | 7 => 5_794_548.6,
        899 | 8 => 6_836_535.0,
        999 | 9 => 977.0,
        _ => return None,
    };
    Some(km3 * 1e9)
}

/// Equatorial radii (m) of the named bodies, for altitudes and default planet shapes:
/// the Earth's is WGS-84's; the others are the IAU WGCCRE 2015 mean or equatorial values
/// (Archinal et al., Celest. Mech. Dyn. Astr. 130:22, 2018).
pub fn default_radius(name: &str) -> Option<f64> {
    Some(match naif_id(name)? {
        10 => 695_700e3,
        399 => 6_378_137.0,
        301 => 1_737_400.0,
        199 | 1 => 2_440_530.0,
        299 | 2 => 6_051_800.0,
        499 | 4 => 3_396_190.0,
        599 | 5 => 71_492e3,
        699 | 6 => 60_268e3,
        799 | 7 => 25_559e3,
        899 | 8 => 24_764e3,
        999 | 9 => 1_188_300.0,
        _ => return None,
    })
}

/// Planet or barycentre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) enum NodeKind {
    Planet,
    Barycentre,
}

/// One planet or barycentre of an installed environment.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct Node {
    pub(crate) name: String,
    pub(crate) kind: NodeKind,
    /// Segment chain to the SSB (SPK mode).
    #[serde(skip)]
    pub(crate) chain: Option<Chain>,
    pub(crate) naif: Option<i32>,
    /// Fixed position relative to the SSB (m, ICRF; fixed mode).
    pub(crate) fixed_position: Vector3,
    /// GM (m³/s²); for a barycentre the sum of its members'.
    pub(crate) mu: f64,
    pub(crate) field: Option<Arc<SphericalHarmonicField>>,
    pub(crate) rotation: PlanetRotation,
    pub(crate) inertial: FrameId,
    pub(crate) fixed_frame: Option<FrameId>,
    /// The barycentre node it hangs under (`None`: the root).
    pub(crate) parent: Option<usize>,
    /// For a barycentre: its member planets and their mass weights (GM / ΣGM).
    pub(crate) members: Vec<(usize, f64)>,
}

/// Where every node is at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct NodeSnapshot {
    /// Position relative to the SSB, m, ICRF axes.
    pub(crate) position: Vector3,
    /// Velocity relative to the SSB, m/s, ICRF axes.
    pub(crate) velocity: Vector3,
    /// `T_inertial_fixed` (v_fixed = T v_ICRF); identity for a non-rotating node.
    pub(crate) to_fixed: Matrix3,
    /// Angular velocity of the fixed frame relative to the inertial frame, rad/s, fixed axes.
    pub(crate) fixed_rate: Vector3,
}

impl Default for NodeSnapshot {
    fn default() -> Self {
        Self {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            to_fixed: Matrix3::identity(),
            fixed_rate: Vector3::zeros(),
        }
    }
}

/// One instant in the two time arguments the environment needs: TDB seconds past J2000
/// (ephemerides, Moon rotation) and the TT Julian date in two parts (Earth orientation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct EnvironmentTime {
    pub(crate) tdb: TdbSeconds,
    /// TT Julian date = `tt_jd1 + tt_jd2` (jd1 = 2451545.0 + whole TT days past J2000,
    /// jd2 = the fraction of the day, as SOFA recommends for precision).
    pub(crate) tt_jd1: f64,
    pub(crate) tt_jd2: f64,
}

impl EnvironmentTime {
    /// The arguments of `epoch`: TT exactly from the epoch's integer nanoseconds past J2000
    /// TT, and TDB = TT + (TDB − TT) with the periodic term of the SPICE/hifitime model,
    /// `1.658 ms · sin(g + 0.0167 sin g)`, `g = 357.528° + 1.9909100181e-7 rad/s · t_TDB`
    /// (the implicit equation solved by two fixed-point steps, whose contraction factor is
    /// 3.3e-10: exact to 1e-18 s; hifitime's own TT → TDB iteration stops at 1 ns). Costs
    /// ~60 ns instead of ~200 ns for hifitime's conversion, every step.
    pub(crate) fn of(epoch: &Epoch) -> Self {
        static J2000_TT: std::sync::OnceLock<Epoch> = std::sync::OnceLock::new();
        let j2000 = J2000_TT.get_or_init(|| Epoch::from_gregorian_hms(2000, 1, 1, 12, 0, 0, TimeScale::TT));
        let ns = (*epoch - *j2000).total_nanoseconds();
        let whole_seconds = ns.div_euclid(1_000_000_000);
        let fraction = ns.rem_euclid(1_000_000_000) as f64 * 1e-9;
        let tt = whole_seconds as f64 + fraction;
        let periodic = |tdb: f64| {
            let g = 357.528f64.to_radians() + 1.990_910_018_065_731e-7 * tdb;
            1.658e-3 * (g + 1.67e-2 * g.sin()).sin()
        };
        let delta = periodic(tt + periodic(tt));
        let whole_days = ns.div_euclid(86_400_000_000_000);
        let rest = ns.rem_euclid(86_400_000_000_000) as f64 * 1e-9 / 86_400.0;
        Self {
            tdb: TdbSeconds::from_parts(whole_seconds as f64, fraction + delta),
            tt_jd1: 2_451_545.0 + whole_days as f64,
            tt_jd2: rest,
        }
    }

    /// The same arguments `dt` seconds later (TDB − TT is taken as constant over `dt`,
    /// which changes it by less than 1e-10 s per 100 s).
    pub(crate) fn plus_seconds(&self, dt: f64) -> Self {
        Self {
            tdb: self.tdb.plus_seconds(dt),
            tt_jd1: self.tt_jd1,
            tt_jd2: self.tt_jd2 + dt / 86_400.0,
        }
    }

    /// TDB as a two-part Julian date.
    pub(crate) fn tdb_jd(&self) -> (f64, f64) {
        (
            2_451_545.0,
            self.tdb.whole / 86_400.0 + self.tdb.fraction / 86_400.0,
        )
    }
}

/// An installed environment: planets and barycentres (nodes), their frames and ephemeris.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Environment {
    pub(crate) ephemeris: EphemerisSource,
    /// Planets first (in the order given), then barycentres.
    pub(crate) nodes: Vec<Node>,
    pub(crate) root: FrameId,
    /// How often (s of simulation time) the slowly varying Earth-orientation terms
    /// (precession–nutation, polar motion, UT1 − TT) are recomputed; the Earth rotation angle
    /// is evaluated at every instant. Default 60 s: the pole then lags by at most
    /// 60 s × 3e-6 ″/s ≈ 2e-4 ″ (1e-9 rad, 6 mm at the Earth's surface); 0 recomputes them
    /// at every step.
    pub(crate) orientation_update_interval: f64,
}

impl Environment {
    /// The update interval of the slow Earth-orientation terms (s; see the field doc).
    pub fn orientation_update_interval(&self) -> f64 {
        self.orientation_update_interval
    }

    /// The root frame (`SSB.inertial`).
    pub fn root_frame(&self) -> FrameId {
        self.root
    }

    /// Names of the planets, in the order given.
    pub fn planet_names(&self) -> impl Iterator<Item = &str> {
        self.nodes
            .iter()
            .filter(|n| n.kind == NodeKind::Planet)
            .map(|n| n.name.as_str())
    }

    /// The node index of a planet.
    pub fn planet_index(&self, name: &str) -> Result<usize> {
        self.nodes
            .iter()
            .position(|n| n.kind == NodeKind::Planet && n.name == name)
            .ok_or_else(|| Error::UnknownName {
                kind: "planet",
                name: format!(
                    "{name} (the environment has: {})",
                    self.planet_names().collect::<Vec<_>>().join(", ")
                ),
            })
    }

    /// The gravitational parameter (m³/s²) of a planet.
    pub fn mu(&self, planet: &str) -> Result<f64> {
        Ok(self.nodes[self.planet_index(planet)?].mu)
    }

    /// The spherical-harmonic field of a planet, if it has one.
    pub fn field(&self, planet: &str) -> Result<Option<&SphericalHarmonicField>> {
        Ok(self.nodes[self.planet_index(planet)?].field.as_deref())
    }

    /// The SPK file, if the environment uses one.
    pub fn ephemeris_file(&self) -> Option<&SpkFile> {
        match &self.ephemeris {
            EphemerisSource::Spk(f) => Some(&f.0),
            EphemerisSource::Fixed => None,
        }
    }

    /// Bit mask of the nodes an evaluation needs for a body whose integration frame is at
    /// `origin`: its active sources, the origin's node and, for a barycentre, its members.
    pub(crate) fn position_mask(&self, sources: u64, origin: Option<usize>) -> u64 {
        let mut mask = sources;
        if let Some(k) = origin.filter(|&k| k < 64) {
            mask |= 1u64 << k;
            for &(m, _) in &self.nodes[k].members {
                mask |= 1u64 << m;
            }
        }
        mask
    }

    /// Number of nodes (planets and barycentres): the length of a snapshot.
    pub(crate) fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The slow Earth-orientation terms of every Earth-rotating node at `time` (the others
    /// get `None`).
    pub(crate) fn slow_terms(
        &self,
        time: &EnvironmentTime,
        out: &mut [Option<EarthSlowTerms>],
    ) -> Result<()> {
        for (node, slot) in self.nodes.iter().zip(out.iter_mut()) {
            *slot = match &node.rotation {
                PlanetRotation::Earth(o) => Some(o.slow_terms(time.tt_jd1, time.tt_jd2)?),
                _ => None,
            };
        }
        Ok(())
    }

    /// Positions and velocities of the nodes whose bit is set in `positions`, with the
    /// planet-fixed attitudes of those also set in `rotations` (the others get the identity),
    /// at `time`, into `out` (length [`Self::node_count`]; unselected nodes are left as they
    /// were). `slow` holds the Earth terms from
    /// [`Self::slow_terms`] at a nearby time. Allocates nothing.
    pub(crate) fn snapshot(
        &self,
        time: &EnvironmentTime,
        slow: &[Option<EarthSlowTerms>],
        positions: u64,
        rotations: u64,
        out: &mut [NodeSnapshot],
    ) -> Result<()> {
        for (k, node) in self.nodes.iter().enumerate() {
            if k >= 64 || positions & (1u64 << k) == 0 {
                continue;
            }
            let (position, velocity) = match (&self.ephemeris, &node.chain) {
                (EphemerisSource::Spk(file), Some(chain)) => file.0.chain_state(chain, time.tdb)?,
                _ => (node.fixed_position, Vector3::zeros()),
            };
            let (to_fixed, fixed_rate) = if k < 64 && rotations & (1u64 << k) != 0 {
                match (&node.rotation, slow.get(k).copied().flatten()) {
                    (PlanetRotation::Earth(o), Some(s)) => o.transform(&s, time.tt_jd1, time.tt_jd2),
                    (PlanetRotation::MoonIau, _) => {
                        let (jd1, jd2) = time.tdb_jd();
                        moon_iau_transform(jd1, jd2)
                    }
                    _ => (Matrix3::identity(), Vector3::zeros()),
                }
            } else {
                (Matrix3::identity(), Vector3::zeros())
            };
            if let Some(slot) = out.get_mut(k) {
                *slot = NodeSnapshot {
                    position,
                    velocity,
                    to_fixed,
                    fixed_rate,
                };
            }
        }
        Ok(())
    }

    /// Builds the nodes of `spec`, adding their frames to `frames` (a scratch copy: the
    /// caller keeps it only on success). Validates every rule first.
    pub(crate) fn build(spec: EnvironmentSpec, frames: &mut crate::frame::FrameTree) -> Result<Self> {
        let what = |name: &str| format!("planet '{name}'");
        if spec.planets.len() > 32 {
            return Err(Error::InvalidValue {
                what: "environment".into(),
                rule: format!("at most 32 planets (got {})", spec.planets.len()),
            });
        }
        // Validation of the planets themselves.
        for (k, p) in spec.planets.iter().enumerate() {
            if spec.planets[..k].iter().any(|q| q.name == p.name) {
                return Err(Error::DuplicateName {
                    kind: "planet",
                    name: p.name.clone(),
                });
            }
            Error::check_finite(
                || format!("{} position", what(&p.name)),
                p.fixed_position.as_slice(),
            )?;
            if let Some(mu) = p.mu {
                Error::check_finite(|| format!("{} mu", what(&p.name)), &[mu])?;
                if mu <= 0.0 {
                    return Err(Error::InvalidValue {
                        what: format!("{} mu", what(&p.name)),
                        rule: format!("must be > 0 (got {mu} m³/s²)"),
                    });
                }
            }
            if p.mu.is_none() && p.field.is_none() && default_mu(&p.name).is_none() {
                return Err(Error::InvalidValue {
                    what: format!("{} mu", what(&p.name)),
                    rule: "is required: the name is not one with a known GM and no gravity field gives one"
                        .into(),
                });
            }
        }
        let spk = match &spec.ephemeris {
            EphemerisSource::Spk(f) => Some(f.0.clone()),
            EphemerisSource::Fixed => None,
        };
        // Chains (SPK mode) and barycentres shared by two or more planets.
        let mut chains: Vec<Option<Chain>> = Vec::with_capacity(spec.planets.len());
        let mut naifs: Vec<Option<i32>> = Vec::with_capacity(spec.planets.len());
        let mut intermediate: Vec<Option<i32>> = Vec::with_capacity(spec.planets.len());
        for p in &spec.planets {
            let id = naif_id(&p.name);
            naifs.push(id);
            match &spk {
                Some(file) => {
                    let id = id.ok_or_else(|| Error::Ephemeris {
                        what: what(&p.name),
                        reason: format!(
                            "is not a body name the ephemeris knows (a NAIF name such as Sun, Earth, Moon, Mars; file '{}')",
                            file.name()
                        ),
                    })?;
                    let chain = file.chain_to_ssb(id)?;
                    let (first_center, _) = segment_pair(file, id);
                    chains.push(Some(chain));
                    intermediate.push(first_center.filter(|&c| c != 0));
                }
                None => {
                    chains.push(None);
                    intermediate.push(None);
                }
            }
        }
        let mut barycentres: Vec<i32> = Vec::new();
        for (k, c) in intermediate.iter().enumerate() {
            if let Some(c) = *c {
                let shared = intermediate
                    .iter()
                    .enumerate()
                    .any(|(j, d)| j != k && *d == Some(c));
                if shared && !barycentres.contains(&c) {
                    barycentres.push(c);
                }
            }
        }
        // Frame names must be free.
        let barycentre_name = |id: i32| -> String {
            match id {
                3 => "EMBary".to_string(),
                _ => naif_name(id).map_or(format!("NAIF{id}"), |n| n.replace(' ', "_")),
            }
        };
        // Frames.
        let root = frames.add_frame(ROOT_FRAME, None, true)?;
        let mut nodes: Vec<Node> = Vec::new();
        let planet_count = spec.planets.len();
        let mut barycentre_frames = Vec::new();
        for (b, &id) in barycentres.iter().enumerate() {
            let name = barycentre_name(id);
            let frame = frames.add_frame(&format!("{name}.inertial"), Some(root), true)?;
            barycentre_frames.push((planet_count + b, frame, name, id));
        }
        for (k, p) in spec.planets.into_iter().enumerate() {
            let parent = intermediate[k].and_then(|c| barycentres.iter().position(|&b| b == c));
            let parent_frame = parent.map_or(root, |b| barycentre_frames[b].1);
            let inertial = frames.add_frame(&format!("{}.inertial", p.name), Some(parent_frame), true)?;
            let rotation = p.rotation.unwrap_or_else(|| match naifs[k] {
                Some(399) => PlanetRotation::Earth(EarthOrientation::new(Default::default(), None)),
                Some(301) => PlanetRotation::MoonIau,
                _ => PlanetRotation::None,
            });
            let fixed_frame = match rotation {
                PlanetRotation::None => None,
                _ => Some(frames.add_frame(&format!("{}.pfix", p.name), Some(inertial), false)?),
            };
            let mu =
                p.mu.or(p.field.as_ref().map(|f| f.mu()))
                    .or(default_mu(&p.name))
                    .unwrap_or(0.0);
            nodes.push(Node {
                name: p.name,
                kind: NodeKind::Planet,
                chain: chains[k],
                naif: naifs[k],
                fixed_position: p.fixed_position,
                mu,
                field: p.field.map(Arc::new),
                rotation,
                inertial,
                fixed_frame,
                parent: parent.map(|b| planet_count + b),
                members: Vec::new(),
            });
        }
        for (index, frame, name, id) in barycentre_frames {
            let chain = match &spk {
                Some(file) => Some(file.chain_to_ssb(id)?),
                None => None,
            };
            let members: Vec<usize> = (0..planet_count)
                .filter(|&k| nodes[k].parent == Some(index))
                .collect();
            let total: f64 = members.iter().map(|&k| nodes[k].mu).sum();
            nodes.push(Node {
                name,
                kind: NodeKind::Barycentre,
                chain,
                naif: Some(id),
                fixed_position: Vector3::zeros(),
                mu: total,
                field: None,
                rotation: PlanetRotation::None,
                inertial: frame,
                fixed_frame: None,
                parent: None,
                members: members.iter().map(|&k| (k, nodes[k].mu / total)).collect(),
            });
        }
        Ok(Self {
            ephemeris: spec.ephemeris,
            nodes,
            root,
            orientation_update_interval: 60.0,
        })
    }

    /// Whether the segment chains must be re-resolved (after deserialization).
    pub(crate) fn needs_relink(&self) -> bool {
        matches!(self.ephemeris, EphemerisSource::Spk(_))
            && self.nodes.iter().any(|n| n.naif.is_some() && n.chain.is_none())
    }

    /// The node whose inertial frame is `frame`, if any.
    pub(crate) fn node_of_frame(&self, frame: FrameId) -> Option<usize> {
        self.nodes.iter().position(|n| n.inertial == frame)
    }

    /// The planet whose inertial or planet-fixed frame `frame` is: its name and whether the
    /// frame is the planet-fixed one.
    pub fn planet_of_frame(&self, frame: FrameId) -> Option<(&str, bool)> {
        self.nodes
            .iter()
            .filter(|n| n.kind == NodeKind::Planet)
            .find_map(|n| {
                if n.inertial == frame {
                    Some((n.name.as_str(), false))
                } else if n.fixed_frame == Some(frame) {
                    Some((n.name.as_str(), true))
                } else {
                    None
                }
            })
    }

    /// The equatorial radius of a planet (m): its field's reference radius, else
    /// [`default_radius`] of its name.
    pub fn radius(&self, planet: &str) -> Result<f64> {
        let node = &self.nodes[self.planet_index(planet)?];
        node.field
            .as_ref()
            .map(|f| f.radius())
            .or_else(|| default_radius(&node.name))
            .ok_or_else(|| Error::InvalidValue {
                what: format!("planet '{planet}' radius"),
                rule: "is not known: give the radius explicitly (no gravity field, and not a name with a known radius)".into(),
            })
    }

    /// The inertial and planet-fixed frames of a planet or barycentre by name.
    pub fn frames_of(&self, name: &str) -> Option<(FrameId, Option<FrameId>)> {
        self.nodes
            .iter()
            .find(|n| n.name == name)
            .map(|n| (n.inertial, n.fixed_frame))
    }

    /// Re-resolves the segment chains after deserialization (they are not serialized).
    pub(crate) fn relink(&mut self) -> Result<()> {
        if let EphemerisSource::Spk(file) = &self.ephemeris {
            for node in &mut self.nodes {
                if let Some(id) = node.naif {
                    node.chain = Some(file.0.chain_to_ssb(id)?);
                }
            }
        }
        Ok(())
    }

    /// The frame states of every node (inertial frame relative to its parent; planet-fixed
    /// frame relative to the inertial frame) from a snapshot.
    pub(crate) fn frame_states<'a>(
        &'a self,
        snapshot: &'a [NodeSnapshot],
    ) -> impl Iterator<Item = (FrameId, crate::frame::FrameState)> + 'a {
        self.nodes.iter().enumerate().flat_map(move |(k, node)| {
            let here = snapshot.get(k).copied().unwrap_or_default();
            let parent = node
                .parent
                .and_then(|p| snapshot.get(p).copied())
                .unwrap_or(NodeSnapshot {
                    position: Vector3::zeros(),
                    velocity: Vector3::zeros(),
                    ..Default::default()
                });
            let mut inertial = crate::frame::FrameState::identity();
            inertial.position = here.position - parent.position;
            inertial.velocity = here.velocity - parent.velocity;
            let fixed = node.fixed_frame.map(|f| {
                let mut s = crate::frame::FrameState::identity();
                s.set_attitude(crate::math::LeftQuaternion::from_matrix_unchecked(&here.to_fixed));
                s.ang_vel = here.fixed_rate;
                (f, s)
            });
            std::iter::once((node.inertial, inertial)).chain(fixed)
        })
    }
}

/// The centre of the first segment of `body`'s chain (the body it is given relative to).
fn segment_pair(file: &SpkFile, body: i32) -> (Option<i32>, Option<i32>) {
    let center = file
        .segments()
        .iter()
        .find(|s| s.target == body)
        .map(|s| s.center);
    (center, Some(body))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form TDB equals hifitime's TT → TDB conversion to its iteration tolerance
    /// (hifitime stops iterating below 1 ns; both use the same periodic term), at epochs
    /// over 1900–2100, and the TT Julian date is exact.
    #[test]
    fn environment_time_matches_hifitime() {
        for k in 0..=40 {
            let seconds = -3.1e9 + k as f64 * 1.55e8 + 0.123_456_789;
            let epoch = Epoch::from_gregorian_hms(2000, 1, 1, 12, 0, 0, TimeScale::TT)
                + hifitime::Duration::from_seconds(seconds);
            let t = EnvironmentTime::of(&epoch);
            let reference = TdbSeconds::from_epoch(&epoch);
            let difference = (t.tdb.whole - reference.whole) + (t.tdb.fraction - reference.fraction);
            assert!(difference.abs() < 2e-9, "{seconds}: {difference:e} s");
            let jd_seconds = (((t.tt_jd1 - 2_451_545.0) + t.tt_jd2) * 86_400.0 - seconds).abs();
            // The day fraction is exact to 1e-16 day (1e-11 s); rebuilding the seconds here
            // rounds at 1 ulp of ~3e9 s (5e-7 s).
            assert!(jd_seconds < 1e-6, "{jd_seconds:e}");
            assert!((0.0..1.0).contains(&t.tt_jd2) && t.tt_jd1.fract() == 0.0);
            let later = t.plus_seconds(30.5);
            let exact = EnvironmentTime::of(&(epoch + hifitime::Duration::from_seconds(30.5)));
            // TDB − TT changes by < 3.3e-10 s/s: over 30.5 s, 1e-8 s.
            let drift = (later.tdb.whole - exact.tdb.whole) + (later.tdb.fraction - exact.tdb.fraction);
            assert!(drift.abs() < 1.1e-8, "{drift:e}");
        }
    }
}
