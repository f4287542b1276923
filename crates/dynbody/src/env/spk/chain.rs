//! [`SpkFile`], a loaded ephemeris, and its queries: the (target, center) pairs of its
//! segments, indexed once; the [`Chain`] of segments from a body up the segment tree to the
//! solar-system barycentre; the segment of each link that covers an epoch (the last in the
//! file when several do); and states composed link by link, center to center.

use std::fmt;

use super::epoch::{calendar_date, TdbSeconds};
use super::names::naif_name;
use super::segment::{ChebyshevLayout, SegmentInfo};
use crate::error::{Error, Result};
use crate::math::Vector3;

/// NAIF id of the solar-system barycentre, where the chains of [`SpkFile::chain_to_ssb`] end.
pub const SOLAR_SYSTEM_BARYCENTER: i32 = 0;
/// The most links a [`Chain`] holds.
pub const MAX_CHAIN_LINKS: usize = 8;

/// One link of a [`Chain`]: the segments of one (target, center) pair.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct Link {
    target: i32,
    center: i32,
    /// Index into `SpkFile::order` of the pair's first segment (sorted by start).
    first: usize,
    /// Number of segments of the pair.
    count: usize,
    /// Earliest start of the pair's segments, TDB s past J2000.
    start: f64,
    /// Latest end of the pair's segments, TDB s past J2000.
    end: f64,
}

/// A path from a body up the segment tree (to the solar-system barycentre, NAIF 0, for
/// chains from [`SpkFile::chain_to_ssb`]), found once and evaluated many times without
/// allocating.
///
/// It is a fixed-capacity array of at most [`MAX_CHAIN_LINKS`] links; each link keeps the
/// range of segments of its (target, center) pair sorted by start time, so files with several
/// segments per body (like de440) work. A chain belongs to the [`SpkFile`] that built it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chain {
    body: i32,
    root: i32,
    length: usize,
    links: [Link; MAX_CHAIN_LINKS],
}

impl Chain {
    fn empty(body: i32) -> Self {
        Self {
            body,
            root: body,
            length: 0,
            links: [Link::default(); MAX_CHAIN_LINKS],
        }
    }

    fn links(&self) -> &[Link] {
        self.links.get(..self.length).unwrap_or(&[])
    }

    /// The NAIF id of the body whose state the chain gives.
    pub fn body(&self) -> i32 {
        self.body
    }

    /// The NAIF id of the body the chain ends at (0 for chains to the barycentre).
    pub fn root(&self) -> i32 {
        self.root
    }

    /// The number of links (segment pairs) in the chain.
    pub fn len(&self) -> usize {
        self.length
    }

    /// Whether the chain has no links (the body is its own root, e.g. the barycentre).
    pub fn is_empty(&self) -> bool {
        self.length == 0
    }

    /// The (target, center) NAIF ids of each link, from the body upward.
    pub fn pairs(&self) -> impl Iterator<Item = (i32, i32)> + '_ {
        self.links().iter().map(|link| (link.target, link.center))
    }

    /// The body at position `index` of the path: the chain's body at 0, then each link's
    /// center.
    fn node(&self, index: usize) -> Option<i32> {
        if index == 0 {
            Some(self.body)
        } else {
            self.links().get(index - 1).map(|link| link.center)
        }
    }
}

/// An SPK file loaded into memory: its name, its segment summaries, and the coefficients of
/// all its type 2 and 3 segments, converted to native `f64` at load.
#[derive(Clone)]
pub struct SpkFile {
    pub(super) name: String,
    pub(super) segments: Vec<SegmentInfo>,
    /// Per segment (same index as `segments`): the layout of a type 2/3 segment, or `None`
    /// for types this reader does not evaluate.
    pub(super) layouts: Vec<Option<ChebyshevLayout>>,
    /// Segment indices sorted by (target, center, start, file position).
    pub(super) order: Vec<usize>,
    /// The distinct (target, center) pairs as links, sorted by (target, center).
    pub(super) pairs: Vec<Link>,
    /// The records (`MID`, `RADIUS`, coefficients) of every type 2/3 segment, km and s.
    pub(super) words: Vec<f64>,
}

impl fmt::Debug for SpkFile {
    // Summarizes instead of printing millions of coefficients.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SpkFile")
            .field("name", &self.name)
            .field("segments", &self.segments)
            .field("coefficient_words", &self.words.len())
            .finish()
    }
}

impl SpkFile {
    /// Builds `order` and `pairs` from `segments`.
    pub(super) fn index(&mut self) {
        let segments = &self.segments;
        let mut order: Vec<usize> = (0..segments.len()).collect();
        order.sort_by(|&a, &b| match (segments.get(a), segments.get(b)) {
            (Some(x), Some(y)) => (x.target, x.center)
                .cmp(&(y.target, y.center))
                .then(x.start.total_cmp(&y.start))
                .then(a.cmp(&b)),
            _ => a.cmp(&b),
        });
        let mut pairs: Vec<Link> = Vec::new();
        for (position, &index) in order.iter().enumerate() {
            let Some(info) = segments.get(index) else {
                continue;
            };
            match pairs.last_mut() {
                Some(link) if link.target == info.target && link.center == info.center => {
                    link.count += 1;
                    link.start = link.start.min(info.start);
                    link.end = link.end.max(info.end);
                }
                _ => pairs.push(Link {
                    target: info.target,
                    center: info.center,
                    first: position,
                    count: 1,
                    start: info.start,
                    end: info.end,
                }),
            }
        }
        self.order = order;
        self.pairs = pairs;
    }
}

/// `id` with its name, e.g. `"399 (Earth)"`.
pub(super) fn describe_body(id: i32) -> String {
    match naif_name(id) {
        Some(name) => format!("{id} ({name})"),
        None => id.to_string(),
    }
}

/// The bodies of a chain's path, e.g. `"301 (Moon) -> 3 (Earth-Moon barycenter)"`.
fn chain_path(chain: &Chain) -> String {
    (0..=chain.length)
        .filter_map(|index| chain.node(index))
        .map(describe_body)
        .collect::<Vec<_>>()
        .join(" -> ")
}

fn describe_span(start: f64, end: f64) -> String {
    format!(
        "[{start}, {end}] s TDB past J2000 ({} to {})",
        calendar_date(start),
        calendar_date(end)
    )
}

impl SpkFile {
    /// The file's name (the path it was loaded from, or the name given to
    /// [`SpkFile::from_bytes`]).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Every segment's summary, in file order (epochs in TDB seconds past J2000).
    pub fn segments(&self) -> &[SegmentInfo] {
        &self.segments
    }

    /// The NAIF id of every target and center in the file, sorted and deduplicated.
    pub fn bodies(&self) -> Vec<i32> {
        let mut bodies: Vec<i32> = self
            .segments
            .iter()
            .flat_map(|segment| [segment.target, segment.center])
            .collect();
        bodies.sort_unstable();
        bodies.dedup();
        bodies
    }

    fn has_body(&self, body: i32) -> bool {
        body == SOLAR_SYSTEM_BARYCENTER
            || self
                .segments
                .iter()
                .any(|segment| segment.target == body || segment.center == body)
    }

    fn unknown_body(&self, body: i32) -> Error {
        let listed: Vec<String> = self.bodies().into_iter().map(describe_body).collect();
        Error::Ephemeris {
            what: format!("body {} in '{}'", describe_body(body), self.name),
            reason: format!(
                "the file has no segment for this body; its bodies are: {}",
                if listed.is_empty() {
                    "none".to_string()
                } else {
                    listed.join(", ")
                }
            ),
        }
    }

    /// The pair (as a link) to follow upward from `target`: among the pairs with this target,
    /// the one holding the segment that comes last in the file (the SPK precedence rule).
    fn pair_above(&self, target: i32) -> Option<Link> {
        let first = self.pairs.partition_point(|link| link.target < target);
        let candidates = self.pairs.get(first..)?;
        candidates
            .iter()
            .take_while(|link| link.target == target)
            .max_by_key(|link| {
                self.order
                    .get(link.first..link.first + link.count)
                    .and_then(|indices| indices.iter().max().copied())
                    .unwrap_or(0)
            })
            .copied()
    }

    /// The path from `body` upward until a body that is no segment's target (or the
    /// barycentre).
    fn walk_up(&self, body: i32) -> Result<Chain> {
        let mut chain = Chain::empty(body);
        let mut current = body;
        while current != SOLAR_SYSTEM_BARYCENTER {
            let Some(link) = self.pair_above(current) else {
                break;
            };
            let problem = if (0..=chain.length).any(|index| chain.node(index) == Some(link.center)) {
                Some(format!(
                    "the segments form a cycle: {} -> {}",
                    chain_path(&chain),
                    link.center
                ))
            } else if chain.length >= MAX_CHAIN_LINKS {
                Some(format!(
                    "the path {} -> {} needs more than {MAX_CHAIN_LINKS} links",
                    chain_path(&chain),
                    link.center
                ))
            } else {
                None
            };
            if let Some(reason) = problem {
                return Err(Error::Ephemeris {
                    what: format!("body {} in '{}'", describe_body(body), self.name),
                    reason,
                });
            }
            if let Some(slot) = chain.links.get_mut(chain.length) {
                *slot = link;
                chain.length += 1;
            }
            current = link.center;
        }
        chain.root = current;
        Ok(chain)
    }

    /// The chain of segments from `body` (NAIF id) to the solar-system barycentre (NAIF 0).
    /// Body 0 gives an empty chain.
    ///
    /// Errors ([`Error::Ephemeris`]): the file has no segment for `body` (the message lists
    /// the bodies it has), the segments from `body` do not reach the barycentre, or they form
    /// a cycle or a path longer than [`MAX_CHAIN_LINKS`].
    pub fn chain_to_ssb(&self, body: i32) -> Result<Chain> {
        if body == SOLAR_SYSTEM_BARYCENTER {
            return Ok(Chain::empty(body));
        }
        if !self.has_body(body) {
            return Err(self.unknown_body(body));
        }
        let chain = self.walk_up(body)?;
        if chain.root != SOLAR_SYSTEM_BARYCENTER {
            return Err(Error::Ephemeris {
                what: format!("body {} in '{}'", describe_body(body), self.name),
                reason: format!(
                    "no chain of segments reaches the solar-system barycentre (0): the path {} \
                     ends there",
                    chain_path(&chain)
                ),
            });
        }
        Ok(chain)
    }

    /// The span (TDB seconds past J2000, `(start, end)`) over which every link of `chain` has
    /// data: the intersection of the links' spans (each link's span runs from its earliest
    /// segment start to its latest segment end; a gap between a pair's segments is reported
    /// when evaluated). An empty chain covers `(−∞, +∞)`.
    pub fn chain_coverage(&self, chain: &Chain) -> (f64, f64) {
        chain
            .links()
            .iter()
            .fold((f64::NEG_INFINITY, f64::INFINITY), |(start, end), link| {
                (start.max(link.start), end.min(link.end))
            })
    }

    /// Position (m) and velocity (m/s) of the chain's body relative to the solar-system
    /// barycentre (relative to the chain's root in general), along ICRF axes, at `t`.
    /// Allocation-free unless it fails.
    ///
    /// Errors ([`Error::Ephemeris`], naming the body, the epoch in seconds and as a calendar
    /// date, and the covered span): `t` is not finite or is outside the data; a segment on
    /// the path is of a frame other than J2000 or a type other than 2 or 3; the chain was
    /// built by another file.
    pub fn chain_state(&self, chain: &Chain, t: TdbSeconds) -> Result<(Vector3, Vector3)> {
        self.partial_state(chain, chain.length, t)
    }

    /// The state of `chain.body` relative to the body at node `links` of its path (the sum
    /// of its first `links` links).
    fn partial_state(&self, chain: &Chain, links: usize, t: TdbSeconds) -> Result<(Vector3, Vector3)> {
        let mut position = Vector3::zeros();
        let mut velocity = Vector3::zeros();
        let used = chain.links().get(..links).unwrap_or(&[]);
        if used.is_empty() {
            return Ok((position, velocity));
        }
        if !t.is_finite() {
            return Err(self.epoch_error(chain, t, "the epoch is not finite".to_string()));
        }
        for link in used {
            let index = self.select_segment(chain, link, t)?;
            let (link_position, link_velocity) = self.evaluate(chain, index, t)?;
            position += link_position;
            velocity += link_velocity;
        }
        Ok((position, velocity))
    }

    pub(super) fn epoch_error(&self, chain: &Chain, t: TdbSeconds, reason: String) -> Error {
        Error::Ephemeris {
            what: format!(
                "state of body {} in '{}' at {} s TDB past J2000 ({})",
                describe_body(chain.body),
                self.name,
                t.to_seconds(),
                calendar_date(t.to_seconds())
            ),
            reason,
        }
    }

    pub(super) fn foreign_chain(&self, chain: &Chain) -> Error {
        Error::Ephemeris {
            what: format!("chain of body {}", describe_body(chain.body)),
            reason: format!("the chain was not built by '{}'", self.name),
        }
    }

    /// The segment of `link`'s pair covering `t`; the latest in the file when several do.
    fn select_segment(&self, chain: &Chain, link: &Link, t: TdbSeconds) -> Result<usize> {
        let indices = link
            .first
            .checked_add(link.count)
            .and_then(|end| self.order.get(link.first..end))
            .ok_or_else(|| self.foreign_chain(chain))?;
        let mut best: Option<usize> = None;
        for &index in indices {
            let info = self
                .segments
                .get(index)
                .ok_or_else(|| self.foreign_chain(chain))?;
            if info.target != link.target || info.center != link.center {
                return Err(self.foreign_chain(chain));
            }
            if t.seconds_after(info.start) < 0.0 {
                break; // sorted by start: no later segment covers t
            }
            if t.seconds_after(info.end) <= 0.0 && best.is_none_or(|b| index > b) {
                best = Some(index);
            }
        }
        best.ok_or_else(|| {
            let spans: Vec<String> = indices
                .iter()
                .filter_map(|&index| self.segments.get(index))
                .map(|info| format!("[{}, {}]", info.start, info.end))
                .collect();
            self.epoch_error(
                chain,
                t,
                format!(
                    "no segment of {} relative to {} covers the epoch: they cover {} (segment \
                     spans {} s)",
                    describe_body(link.target),
                    describe_body(link.center),
                    describe_span(link.start, link.end),
                    spans.join(", ")
                ),
            )
        })
    }

    /// Position (m) and velocity (m/s) of `target` relative to `center` (NAIF ids), ICRF
    /// axes, at `t`, through their nearest common ancestor in the segment tree: e.g. the
    /// Moon relative to the Earth is (Moon wrt EMB) − (Earth wrt EMB), not a difference of
    /// two large barycentric vectors. Allocation-free unless it fails.
    ///
    /// Errors ([`Error::Ephemeris`]): an unknown body (listing the file's bodies), bodies no
    /// segments connect, or the failures of [`SpkFile::chain_state`].
    pub fn state(&self, target: i32, center: i32, t: TdbSeconds) -> Result<(Vector3, Vector3)> {
        for body in [target, center] {
            if !self.has_body(body) {
                return Err(self.unknown_body(body));
            }
        }
        let up_from_target = self.walk_up(target)?;
        let up_from_center = self.walk_up(center)?;
        for target_links in 0..=up_from_target.length {
            let node = up_from_target.node(target_links);
            let common = (0..=up_from_center.length).find(|&j| up_from_center.node(j) == node);
            if let Some(center_links) = common {
                let (target_position, target_velocity) =
                    self.partial_state(&up_from_target, target_links, t)?;
                let (center_position, center_velocity) =
                    self.partial_state(&up_from_center, center_links, t)?;
                return Ok((
                    target_position - center_position,
                    target_velocity - center_velocity,
                ));
            }
        }
        Err(Error::Ephemeris {
            what: format!(
                "state of {} relative to {} in '{}'",
                describe_body(target),
                describe_body(center),
                self.name
            ),
            reason: format!(
                "no chain of segments connects them: {} leads up to {}, {} to {}",
                target, up_from_target.root, center, up_from_center.root
            ),
        })
    }
}

#[cfg(test)]
mod tests;
