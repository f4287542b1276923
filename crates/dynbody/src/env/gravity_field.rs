//! Spherical-harmonic gravity fields: potential, acceleration and gravity gradient.
//!
//! # Why this is hand-written
//!
//! No maintained Rust crate offers a fully normalized spherical-harmonic gravity model that
//! returns the acceleration *and* the gravity gradient (needed for gravity-gradient torque and
//! for variational equations) from a table in the geodesy (4π) normalization, without
//! allocating per call. The code here is our own implementation of a published algorithm.
//!
//! # Algorithm
//!
//! Cunningham's recursion for the solid harmonics `V_nm`, `W_nm` (Montenbruck & Gill,
//! *Satellite Orbits*, 2000, §3.2.4–3.2.5, eqs. 3.29–3.33), carried out directly on the
//! fully normalized functions `V̄_nm = N_nm V_nm`, `W̄_nm = N_nm W_nm` with
//! `N_nm = √((2 − δ_m0)(2n + 1)(n − m)!/(n + m)!)` (the normalized column recursion is the
//! standard one, e.g. Holmes & Featherstone, J. Geodesy 76, 2002, eq. 11; the sectoral step
//! is the normalized form of M&G eq. 3.29). Here
//!
//! `V_nm + i W_nm = (R/r)^(n+1) P_nm(sin φ) e^(i m λ)` (no Condon–Shortley phase), and
//!
//! `U = μ/r + (μ/R) Σ_{n≥1} Σ_m (C̄_nm V̄_nm + S̄_nm W̄_nm)`.
//!
//! Cartesian derivatives of `V_nm`, `W_nm` are again combinations of `V_{n+1,m±1}`,
//! `W_{n+1,m±1}`, `V_{n+1,m}` (M&G eq. 3.33 and the relations behind it). We write those
//! relations as linear operators `D_x`, `D_y`, `D_z` acting on the coefficient vector of one
//! degree and producing the coefficient vector of the next degree (normalization ratios
//! folded in), and apply them once for the acceleration and twice for the gradient. The
//! recursion therefore runs to degree `n_max + 1` (acceleration) or `n_max + 2` (gradient).
//! The central term `μ/r` is evaluated in closed form, so a degree-0 field is the exact
//! point mass.
//!
//! All per-evaluation work uses fixed-size stack buffers bounded by [`MAX_DEGREE`]; the
//! recursion and operator coefficients are computed once, at construction.

use std::path::Path;

use crate::error::{Error, Result};
use crate::math::{Matrix3, Vector3};

/// The highest degree a [`SphericalHarmonicField`] accepts. Tables of higher degree are
/// rejected (the evaluation buffers live on the stack and are sized by this constant).
pub const MAX_DEGREE: usize = 64;

/// Highest degree of the `V̄`, `W̄` recursion (two above the field, for the gradient).
const MAX_V_DEGREE: usize = MAX_DEGREE + 2;
/// Number of packed `(n, m)` entries for `n = 0..=MAX_V_DEGREE`.
const PACKED_V: usize = (MAX_V_DEGREE + 1) * (MAX_V_DEGREE + 2) / 2;
/// Length of one degree's coefficient vector (`m = 0..=MAX_V_DEGREE`).
const ROW: usize = MAX_V_DEGREE + 1;

/// Index of `(n, m)`, `m ≤ n`, in a triangle packed by degree.
#[inline]
fn idx(n: usize, m: usize) -> usize {
    n * (n + 1) / 2 + m
}

/// One evaluation of a gravity field at a point.
///
/// All quantities are expressed in the body-fixed (planet-fixed) frame of the field and refer
/// to the evaluation point given to [`SphericalHarmonicField::evaluate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GravitySample {
    /// Gravitational potential `U` (m²/s²), positive convention: `U = μ/r + …`, so that the
    /// acceleration is `+∇U`.
    pub potential: f64,
    /// Gravitational acceleration `∇U` (m/s²), body-fixed frame.
    pub acceleration: Vector3,
    /// Gravity gradient `∂a/∂r` (1/s²), the symmetric Hessian of `U`, body-fixed frame;
    /// `Some` only when asked for.
    pub gradient: Option<Matrix3>,
}

/// Cartesian axis of a derivative operator.
#[derive(Clone, Copy)]
enum Axis {
    X,
    Y,
    Z,
}

/// A spherical-harmonic gravity field with fully normalized coefficients (4π geodesy
/// normalization, no Condon–Shortley phase), expressed in the central body's body-fixed frame.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct SphericalHarmonicField {
    /// Name (file stem or the name given to [`Self::from_table`]).
    name: String,
    /// Gravitational parameter μ (m³/s²).
    mu: f64,
    /// Reference radius R of the expansion (m).
    radius: f64,
    /// Highest degree of the coefficients held.
    max_degree: usize,
    /// C̄_nm packed by `(n, m)`, `n = 0..=max_degree`; `C̄_00 = 1`.
    c: Vec<f64>,
    /// S̄_nm packed like `c`; `S̄_n0 = 0`.
    s: Vec<f64>,
    /// Sectoral step factor for `m = 1..=max_degree + 2` (index `m`).
    sect: Vec<f64>,
    /// Column recursion factors `a_nm`, `b_nm`, packed, `n ≤ max_degree + 2`.
    rec_a: Vec<f64>,
    /// See `rec_a`.
    rec_b: Vec<f64>,
    /// Derivative-operator factors, packed, `n ≤ max_degree + 1`: `α_nm` (to `m + 1`),
    /// `β_nm` (to `m − 1`), `γ_nm` (to `m`).
    op_alpha: Vec<f64>,
    /// See `op_alpha`.
    op_beta: Vec<f64>,
    /// See `op_alpha`.
    op_gamma: Vec<f64>,
}

impl SphericalHarmonicField {
    /// Builds a field from checked parts and precomputes the recursion tables.
    fn build(name: String, mu: f64, radius: f64, max_degree: usize, c: Vec<f64>, s: Vec<f64>) -> Self {
        let nv = max_degree + 2;
        let mut sect = vec![0.0; nv + 1];
        for (m, f) in sect.iter_mut().enumerate().skip(1) {
            let mf = m as f64;
            let k = ((2.0 * mf + 1.0) / (2.0 * mf)).sqrt();
            *f = if m == 1 { k * std::f64::consts::SQRT_2 } else { k };
        }
        let np = idx(nv, nv) + 1;
        let mut rec_a = vec![0.0; np];
        let mut rec_b = vec![0.0; np];
        for n in 1..=nv {
            for m in 0..n {
                let (nf, mf) = (n as f64, m as f64);
                rec_a[idx(n, m)] = ((2.0 * nf + 1.0) * (2.0 * nf - 1.0) / ((nf - mf) * (nf + mf))).sqrt();
                if n >= m + 2 {
                    rec_b[idx(n, m)] = ((2.0 * nf + 1.0) * (nf + mf - 1.0) * (nf - mf - 1.0)
                        / ((nf - mf) * (nf + mf) * (2.0 * nf - 3.0)))
                        .sqrt();
                }
            }
        }
        let no = idx(max_degree + 1, max_degree + 1) + 1;
        let mut op_alpha = vec![0.0; no];
        let mut op_beta = vec![0.0; no];
        let mut op_gamma = vec![0.0; no];
        for n in 0..=max_degree + 1 {
            let nf = n as f64;
            let q = (2.0 * nf + 1.0) / (2.0 * nf + 3.0);
            for m in 0..=n {
                let mf = m as f64;
                let i = idx(n, m);
                let half = if m == 0 { 0.5 } else { 1.0 };
                op_alpha[i] = (half * q * (nf + mf + 1.0) * (nf + mf + 2.0)).sqrt();
                if m >= 1 {
                    let two = if m == 1 { 2.0 } else { 1.0 };
                    op_beta[i] = (two * q * (nf - mf + 1.0) * (nf - mf + 2.0)).sqrt();
                }
                op_gamma[i] = (q * (nf - mf + 1.0) * (nf + mf + 1.0)).sqrt();
            }
        }
        SphericalHarmonicField {
            name,
            mu,
            radius,
            max_degree,
            c,
            s,
            sect,
            rec_a,
            rec_b,
            op_alpha,
            op_beta,
            op_gamma,
        }
    }

    /// A central point mass of gravitational parameter `mu` (m³/s²) with reference radius
    /// `radius` (m); degree 0. `mu` and `radius` should be finite and positive;
    /// [`Self::evaluate`] returns [`Error::InvalidValue`] if they are not.
    pub fn point_mass(mu: f64, radius: f64) -> Self {
        Self::build("point mass".to_string(), mu, radius, 0, vec![1.0], vec![0.0])
    }

    /// Parses a coefficient table.
    ///
    /// Accepted formats:
    /// - the shipped `data/gravity/*.txt` format: `#` comment lines, of which
    ///   `# mu … = <value> m^3/s^2` and `# reference radius … = <value> m` give μ (m³/s²) and
    ///   R (m), then rows `n m C̄nm S̄nm`;
    /// - ICGEM `.gfc` files (static fields): header keys `earth_gravity_constant`, `radius`,
    ///   `max_degree` (when present, the rows must end at that degree), `norm` (must be
    ///   `fully_normalized` when present), `end_of_head`, then rows
    ///   `gfc n m C̄nm S̄nm [σC σS]`. `D` exponents (`1.0D-06`) are accepted.
    ///
    /// Coefficients are fully normalized. `C̄_00 = 1` is implicit (a listed `0 0` row must be
    /// `1 0`); degree-1 rows are optional (zero when absent); every `(n, m)` with
    /// `2 ≤ n ≤ n_max` must be listed exactly once, and at least one row must be given.
    /// `n_max ≤` [`MAX_DEGREE`].
    ///
    /// Errors ([`Error::InvalidValue`], `what` names `name` and the 1-based line number):
    /// unparsable rows, `m > n`, degree above [`MAX_DEGREE`] (in a row or in the header),
    /// non-finite values, duplicates; also missing μ/R, no rows, missing rows or rows that
    /// do not end at the header's `max_degree` (without a line number).
    ///
    /// Memory: the coefficients are held in arrays for [`MAX_DEGREE`] (2,145 entries each)
    /// whatever the text, so a table costs the same bounded amount however long it is.
    pub fn from_table(text: &str, name: &str) -> Result<Self> {
        let table = parse_table(text).map_err(|fault| Error::InvalidValue {
            what: match (fault.line, fault.subject) {
                (Some(line), _) => format!("gravity table '{name}' line {line}"),
                (None, Some(subject)) => format!("gravity table '{name}' {subject}"),
                (None, None) => format!("gravity table '{name}'"),
            },
            rule: fault.rule,
        })?;
        Ok(Self::build(
            name.to_string(),
            table.mu,
            table.radius,
            table.max_degree,
            table.c,
            table.s,
        ))
    }

    /// Parses the bytes of a table file at `path` (see [`Self::from_table`]); the field is
    /// named after the file stem.
    ///
    /// Errors: [`Error::DataFile`] naming `path`, the line and the rule: a line that is not
    /// UTF-8 text, or any rule of [`Self::from_table`].
    pub fn from_file_bytes(bytes: &[u8], path: &Path) -> Result<Self> {
        let shown = path.display().to_string();
        let data_file = |reason: String| Error::DataFile {
            path: shown.clone(),
            reason: format!("not a valid gravity table: {reason}"),
        };
        let text = crate::data_file::utf8(bytes, &shown)?;
        let table = parse_table(text).map_err(|fault| {
            data_file(match (fault.line, fault.subject) {
                (Some(line), _) => format!("line {line}: {}", fault.rule),
                (None, Some(subject)) => format!("{subject} {}", fault.rule),
                (None, None) => fault.rule,
            })
        })?;
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        Ok(Self::build(
            name,
            table.mu,
            table.radius,
            table.max_degree,
            table.c,
            table.s,
        ))
    }

    /// Reads and parses a table file (see [`Self::from_table`]); the field is named after the
    /// file stem. A missing, unreadable or malformed file is [`Error::DataFile`] naming the
    /// path (and, for a malformed one, the line and the rule it breaks).
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = crate::data_file::read(path)?;
        Self::from_file_bytes(&bytes, path)
    }

    /// Names of the tables shipped inside the library (copies of `data/gravity/`).
    pub const BUILTIN: [&'static str; 3] =
        ["earth_egm2008_36x36", "earth_jgm3_36x36", "moon_grgm1200a_36x36"];

    /// For a gravity field named in a scenario or call that is neither a shipped table nor a
    /// file: the shipped tables, and the closest one when `name` is a near miss (at most 3
    /// edits away, e.g. `earth_egm2008_36x3`).
    pub fn shipped_tables_hint(name: &str) -> String {
        let closest = Self::BUILTIN
            .iter()
            .map(|table| (edit_distance(name, table), *table))
            .min();
        let suggestion = match closest {
            Some((distance, table)) if distance <= 3 => format!("; did you mean '{table}'?"),
            _ => String::new(),
        };
        format!(
            "the gravity tables shipped in the library are {}{suggestion}",
            Self::BUILTIN.join(", ")
        )
    }

    /// A table shipped inside the library by name (see [`Self::BUILTIN`]), or `None`.
    pub fn builtin(name: &str) -> Option<Result<Self>> {
        let text = match name {
            "earth_egm2008_36x36" => include_str!("../../../../data/gravity/earth_egm2008_36x36.txt"),
            "earth_jgm3_36x36" => include_str!("../../../../data/gravity/earth_jgm3_36x36.txt"),
            "moon_grgm1200a_36x36" => include_str!("../../../../data/gravity/moon_grgm1200a_36x36.txt"),
            _ => return None,
        };
        Some(Self::from_table(text, name))
    }

    /// The field's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Gravitational parameter μ (m³/s²).
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// Reference radius R of the expansion (m).
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Highest degree of the coefficients held.
    pub fn max_degree(&self) -> usize {
        self.max_degree
    }

    /// Fully normalized `(C̄_nm, S̄_nm)` (dimensionless), or `None` if `m > n` or
    /// `n > max_degree`. `(0, 0)` is `(1, 0)`; degree 1 is `(0, 0)` unless the table gave it.
    pub fn coefficient(&self, n: usize, m: usize) -> Option<(f64, f64)> {
        if m > n || n > self.max_degree {
            return None;
        }
        let i = idx(n, m);
        Some((self.c[i], self.s[i]))
    }

    /// Potential, acceleration and (optionally) gravity gradient at `r` (m), the position of
    /// the evaluation point relative to the body's centre of mass, in the body-fixed frame;
    /// the series is truncated at `degree` (≤ [`Self::max_degree`]) and `order` (≤ `degree`).
    /// See [`GravitySample`] for units and frames.
    ///
    /// Errors: non-finite `r` ([`Error::NonFinite`]); `r = 0`, `degree > max_degree`,
    /// `order > degree`, or a point-mass field built with non-positive μ/R
    /// ([`Error::InvalidValue`]). Allocates nothing.
    pub fn evaluate(
        &self,
        r: &Vector3,
        degree: usize,
        order: usize,
        with_gradient: bool,
    ) -> Result<GravitySample> {
        let what = || format!("gravity field '{}' evaluation point", self.name);
        Error::check_finite(what, r.as_slice())?;
        let r2 = r.norm_squared();
        if r2 == 0.0 {
            return Err(Error::InvalidValue {
                what: what(),
                rule: "must not be the origin (r = 0)".into(),
            });
        }
        if degree > self.max_degree {
            return Err(Error::InvalidValue {
                what: format!("gravity field '{}' degree", self.name),
                rule: format!("{degree} exceeds the field's maximum degree {}", self.max_degree),
            });
        }
        if order > degree {
            return Err(Error::InvalidValue {
                what: format!("gravity field '{}' order", self.name),
                rule: format!("{order} exceeds the degree {degree}"),
            });
        }
        if !(self.mu.is_finite() && self.mu > 0.0 && self.radius.is_finite() && self.radius > 0.0) {
            return Err(Error::InvalidValue {
                what: format!("gravity field '{}'", self.name),
                rule: format!(
                    "mu ({}) and radius ({}) must be finite and > 0",
                    self.mu, self.radius
                ),
            });
        }

        // Central term in closed form.
        let rn = r2.sqrt();
        let inv_r3 = 1.0 / (r2 * rn);
        let mut potential = self.mu / rn;
        let mut acceleration = -self.mu * inv_r3 * r;
        let mut gradient = if with_gradient {
            let u = r / rn;
            Some(self.mu * inv_r3 * (3.0 * u * u.transpose() - Matrix3::identity()))
        } else {
            None
        };
        if degree == 0 {
            return Ok(GravitySample {
                potential,
                acceleration,
                gradient,
            });
        }

        // Normalized solid harmonics V̄_nm, W̄_nm up to degree `top`, order `mtop`.
        let extra = if with_gradient { 2 } else { 1 };
        let top = degree + extra;
        let mtop = order + extra;
        let mut v = [0.0f64; PACKED_V];
        let mut w = [0.0f64; PACKED_V];
        let rr = self.radius;
        let f = rr / r2; // R/r² (1/m)
        let (xf, yf, zf) = (r.x * f, r.y * f, r.z * f);
        let rho2 = rr * f; // R²/r²
        v[0] = rr / rn;
        for m in 0..=mtop {
            if m > 0 {
                let (vp, wp) = (v[idx(m - 1, m - 1)], w[idx(m - 1, m - 1)]);
                let k = self.sect[m];
                v[idx(m, m)] = k * (xf * vp - yf * wp);
                w[idx(m, m)] = k * (xf * wp + yf * vp);
            }
            for n in (m + 1)..=top {
                let i = idx(n, m);
                let (a, b) = (self.rec_a[i], self.rec_b[i]);
                let (v1, w1) = (v[idx(n - 1, m)], w[idx(n - 1, m)]);
                let (v2, w2) = if n >= m + 2 {
                    (v[idx(n - 2, m)], w[idx(n - 2, m)])
                } else {
                    (0.0, 0.0)
                };
                v[i] = a * zf * v1 - b * rho2 * v2;
                w[i] = a * zf * w1 - b * rho2 * w2;
            }
        }

        let dot = |n: usize, mmax: usize, cv: &[f64; ROW], sw: &[f64; ROW]| -> f64 {
            let base = idx(n, 0);
            let mut sum = 0.0;
            for m in 0..=mmax {
                sum += cv[m] * v[base + m] + sw[m] * w[base + m];
            }
            sum
        };

        let mut pot_sum = 0.0;
        let mut acc_sum = Vector3::zeros();
        let mut grad_sum = Matrix3::zeros();
        for n in 1..=degree {
            let mi = order.min(n);
            let mut cin = [0.0f64; ROW];
            let mut sin = [0.0f64; ROW];
            let base = idx(n, 0);
            cin[..=mi].copy_from_slice(&self.c[base..=base + mi]);
            sin[..=mi].copy_from_slice(&self.s[base..=base + mi]);
            pot_sum += dot(n, mi, &cin, &sin);

            let mut d = [([0.0f64; ROW], [0.0f64; ROW]); 3];
            for (axis, out) in [Axis::X, Axis::Y, Axis::Z].into_iter().zip(d.iter_mut()) {
                self.apply(axis, n, mi, &cin, &sin, &mut out.0, &mut out.1);
            }
            for (j, out) in d.iter().enumerate() {
                acc_sum[j] += dot(n + 1, mi + 1, &out.0, &out.1);
            }
            if with_gradient {
                let axes = [Axis::X, Axis::Y, Axis::Z];
                for (j, first) in d.iter().enumerate() {
                    for (k, &axis) in axes.iter().enumerate().skip(j) {
                        let mut cv = [0.0f64; ROW];
                        let mut sw = [0.0f64; ROW];
                        self.apply(axis, n + 1, mi + 1, &first.0, &first.1, &mut cv, &mut sw);
                        let g = dot(n + 2, mi + 2, &cv, &sw);
                        grad_sum[(j, k)] += g;
                        if k != j {
                            grad_sum[(k, j)] += g;
                        }
                    }
                }
            }
        }
        let scale = self.mu / rr;
        potential += scale * pot_sum;
        acceleration += (scale / rr) * acc_sum;
        if let Some(g) = gradient.as_mut() {
            *g += (scale / (rr * rr)) * grad_sum;
        }
        Ok(GravitySample {
            potential,
            acceleration,
            gradient,
        })
    }

    /// Applies `R ∂/∂axis` to `f = Σ_{m≤mi} cin_m V̄_nm + sin_m W̄_nm` (degree `n`), adding
    /// the coefficients of the result in terms of `V̄_{n+1,m}`, `W̄_{n+1,m}` (`m ≤ mi + 1`) to
    /// `cv`, `sw` (which the caller zeroes). Normalized form of the relations of
    /// Montenbruck & Gill eq. 3.33.
    #[allow(clippy::too_many_arguments)]
    fn apply(
        &self,
        axis: Axis,
        n: usize,
        mi: usize,
        cin: &[f64; ROW],
        sin: &[f64; ROW],
        cv: &mut [f64; ROW],
        sw: &mut [f64; ROW],
    ) {
        let base = idx(n, 0);
        for m in 0..=mi {
            let (c, s) = (cin[m], sin[m]);
            let i = base + m;
            match axis {
                Axis::Z => {
                    let g = self.op_gamma[i];
                    cv[m] -= g * c;
                    if m > 0 {
                        sw[m] -= g * s;
                    }
                }
                Axis::X => {
                    let al = self.op_alpha[i];
                    if m == 0 {
                        cv[1] -= al * c;
                    } else {
                        let be = self.op_beta[i];
                        cv[m + 1] -= 0.5 * al * c;
                        cv[m - 1] += 0.5 * be * c;
                        sw[m + 1] -= 0.5 * al * s;
                        if m > 1 {
                            sw[m - 1] += 0.5 * be * s;
                        }
                    }
                }
                Axis::Y => {
                    let al = self.op_alpha[i];
                    if m == 0 {
                        sw[1] -= al * c;
                    } else {
                        let be = self.op_beta[i];
                        sw[m + 1] -= 0.5 * al * c;
                        if m > 1 {
                            sw[m - 1] -= 0.5 * be * c;
                        }
                        cv[m + 1] += 0.5 * al * s;
                        cv[m - 1] += 0.5 * be * s;
                    }
                }
            }
        }
    }
}

/// A rule a coefficient table breaks: where (a 1-based line, or a subject such as `"mu"`)
/// and the rule.
struct TableFault {
    line: Option<usize>,
    subject: Option<&'static str>,
    rule: String,
}

impl TableFault {
    fn at(line: usize, rule: String) -> Self {
        TableFault {
            line: Some(line),
            subject: None,
            rule,
        }
    }

    fn table(subject: Option<&'static str>, rule: String) -> Self {
        TableFault {
            line: None,
            subject,
            rule,
        }
    }
}

/// A table's content, checked.
struct ParsedTable {
    mu: f64,
    radius: f64,
    max_degree: usize,
    c: Vec<f64>,
    s: Vec<f64>,
}

/// Coefficients of degrees `0..=MAX_DEGREE`, packed.
const PACKED_COEFFICIENTS: usize = (MAX_DEGREE + 1) * (MAX_DEGREE + 2) / 2;

/// The ICGEM header keys (a line starting with one of them before any row is header).
const ICGEM_KEYS: [&str; 11] = [
    "begin_of_head",
    "product_type",
    "modelname",
    "model_name",
    "earth_gravity_constant",
    "gravity_constant",
    "radius",
    "max_degree",
    "norm",
    "tide_system",
    "errors",
];

/// Parses the text of a coefficient table (the rules of
/// [`SphericalHarmonicField::from_table`]).
fn parse_table(text: &str) -> std::result::Result<ParsedTable, TableFault> {
    use crate::data_file::quoted;
    let mut mu: Option<f64> = None;
    let mut radius: Option<f64> = None;
    // (max_degree, line) of an ICGEM header.
    let mut header_degree: Option<(usize, usize)> = None;
    // Fixed-size arrays for the largest accepted degree: the memory does not depend on
    // what the text claims.
    let mut c = vec![0.0; PACKED_COEFFICIENTS];
    let mut s = vec![0.0; PACKED_COEFFICIENTS];
    // The line (1-based) that gave each coefficient; 0: not given.
    let mut seen = vec![0_usize; PACKED_COEFFICIENTS];
    c[0] = 1.0;
    let mut max_degree = 0;
    let mut rows = 0_usize;
    // An ICGEM file may start with free text; everything before `end_of_head` is header.
    let mut in_icgem_head = text
        .lines()
        .any(|l| l.split_whitespace().next() == Some("begin_of_head"));
    for (k, raw) in text.lines().enumerate() {
        let lineno = k + 1;
        let line = raw.trim();
        if line.is_empty() {
            continue;
        }
        if let Some(comment) = line.strip_prefix('#') {
            let comment = comment.trim();
            let value_after_eq = || -> std::result::Result<f64, TableFault> {
                let rest = comment.split_once('=').map(|(_, r)| r.trim()).unwrap_or("");
                let tok = rest.split_whitespace().next().unwrap_or("");
                parse_number(tok).ok_or_else(|| {
                    TableFault::at(
                        lineno,
                        format!(
                            "cannot read a number after '=' in header line '{}'",
                            quoted(comment)
                        ),
                    )
                })
            };
            if comment.starts_with("mu") && comment.contains('=') && mu.is_none() {
                mu = Some(value_after_eq()?);
            } else if comment.starts_with("reference radius") && comment.contains('=') && radius.is_none() {
                radius = Some(value_after_eq()?);
            }
            continue;
        }
        let mut toks = line.split_whitespace();
        let first = toks.next().unwrap_or("");
        if first == "end_of_head" {
            in_icgem_head = false;
            continue;
        }
        if ICGEM_KEYS.contains(&first) && rows == 0 {
            in_icgem_head = true;
        }
        if in_icgem_head {
            let value = toks.next().unwrap_or("");
            let number = |key: &str| {
                parse_number(value).ok_or_else(|| {
                    TableFault::at(
                        lineno,
                        format!("'{key}' needs a number, found '{}'", quoted(value)),
                    )
                })
            };
            match first {
                "earth_gravity_constant" | "gravity_constant" => mu = Some(number(first)?),
                "radius" => radius = Some(number(first)?),
                "max_degree" => {
                    let degree: usize = value.parse().map_err(|_| {
                        TableFault::at(
                            lineno,
                            format!(
                                "'max_degree' needs a non-negative integer, found '{}'",
                                quoted(value)
                            ),
                        )
                    })?;
                    if degree > MAX_DEGREE {
                        return Err(TableFault::at(
                            lineno,
                            format!("max_degree {degree} exceeds the supported maximum {MAX_DEGREE}"),
                        ));
                    }
                    header_degree = Some((degree, lineno));
                }
                "norm" if value != "fully_normalized" => {
                    return Err(TableFault::at(
                        lineno,
                        format!(
                            "only fully normalized coefficients are supported, found norm '{}'",
                            quoted(value)
                        ),
                    ));
                }
                _ => {}
            }
            continue;
        }
        if first == "gfct" || first == "trnd" || first == "asin" || first == "acos" {
            return Err(TableFault::at(
                lineno,
                format!("time-variable ICGEM rows ('{first}') are not supported"),
            ));
        }
        // The first four fields of the row (after `gfc`), and how many there are.
        let mut fields = [""; 4];
        let mut count = 0;
        let row_tokens = if first == "gfc" {
            toks
        } else {
            line.split_whitespace()
        };
        for token in row_tokens {
            if let Some(slot) = fields.get_mut(count) {
                *slot = token;
            }
            count += 1;
        }
        if count < 4 {
            return Err(TableFault::at(
                lineno,
                format!(
                    "expected 'n m Cnm Snm', found '{}' ({count} fields)",
                    quoted(line)
                ),
            ));
        }
        let [degree, order, c_text, s_text] = fields;
        let n: usize = degree.parse().map_err(|_| {
            TableFault::at(
                lineno,
                format!("degree '{}' is not a non-negative integer", quoted(degree)),
            )
        })?;
        let m: usize = order.parse().map_err(|_| {
            TableFault::at(
                lineno,
                format!("order '{}' is not a non-negative integer", quoted(order)),
            )
        })?;
        let cnm = parse_number(c_text)
            .ok_or_else(|| TableFault::at(lineno, format!("Cnm '{}' is not a number", quoted(c_text))))?;
        let snm = parse_number(s_text)
            .ok_or_else(|| TableFault::at(lineno, format!("Snm '{}' is not a number", quoted(s_text))))?;
        if m > n {
            return Err(TableFault::at(lineno, format!("order {m} exceeds degree {n}")));
        }
        if n > MAX_DEGREE {
            return Err(TableFault::at(
                lineno,
                format!("degree {n} exceeds the supported maximum {MAX_DEGREE}"),
            ));
        }
        if !cnm.is_finite() || !snm.is_finite() {
            return Err(TableFault::at(lineno, "coefficients must be finite".to_string()));
        }
        if n == 0 && ((cnm - 1.0).abs() > 1e-12 || snm != 0.0) {
            return Err(TableFault::at(
                lineno,
                format!("C00 must be 1 and S00 0, found {cnm} {snm}"),
            ));
        }
        // n ≤ MAX_DEGREE and m ≤ n: inside the arrays.
        let i = idx(n, m);
        if let Some(&first_line) = seen.get(i).filter(|&&line| line != 0) {
            return Err(TableFault::at(
                lineno,
                format!("coefficient ({n}, {m}) already given on line {first_line}"),
            ));
        }
        if let (Some(seen), Some(c), Some(s)) = (seen.get_mut(i), c.get_mut(i), s.get_mut(i)) {
            *seen = lineno;
            *c = cnm;
            *s = if m == 0 { 0.0 } else { snm };
        }
        rows += 1;
        max_degree = max_degree.max(n);
    }
    let mu = mu.ok_or_else(|| {
        TableFault::table(
            None,
            "no gravitational parameter (a '# mu ... = <value> m^3/s^2' line or \
             'earth_gravity_constant')"
                .into(),
        )
    })?;
    let radius = radius.ok_or_else(|| {
        TableFault::table(
            None,
            "no reference radius (a '# reference radius ... = <value> m' line or 'radius')".into(),
        )
    })?;
    if !(mu.is_finite() && mu > 0.0) {
        return Err(TableFault::table(Some("mu"), format!("must be > 0, is {mu}")));
    }
    if !(radius.is_finite() && radius > 0.0) {
        return Err(TableFault::table(
            Some("reference radius"),
            format!("must be > 0, is {radius}"),
        ));
    }
    if rows == 0 {
        return Err(TableFault::table(
            None,
            "the table lists no coefficients (a header without rows: a truncated file?)".into(),
        ));
    }
    if let Some((degree, line)) = header_degree {
        if degree != max_degree {
            return Err(TableFault::table(
                None,
                format!(
                    "the header's max_degree (line {line}) is {degree}, but the coefficients end \
                     at degree {max_degree}{}",
                    if max_degree < degree {
                        " (a truncated file?)"
                    } else {
                        ""
                    }
                ),
            ));
        }
    }
    for n in 2..=max_degree {
        for m in 0..=n {
            if seen.get(idx(n, m)).is_none_or(|&line| line == 0) {
                return Err(TableFault::table(
                    None,
                    format!("coefficient ({n}, {m}) is missing (max degree {max_degree})"),
                ));
            }
        }
    }
    let used = idx(max_degree, max_degree) + 1;
    c.truncate(used);
    s.truncate(used);
    c.shrink_to_fit();
    s.shrink_to_fit();
    Ok(ParsedTable {
        mu,
        radius,
        max_degree,
        c,
        s,
    })
}

/// The Levenshtein distance between `a` and `b` (insertions, deletions and substitutions of
/// characters), by the two-row dynamic programme.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut current = vec![0; b.len() + 1];
    for (i, ca) in a.chars().enumerate() {
        current[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let substitution = previous[j] + usize::from(ca != cb);
            current[j + 1] = substitution.min(previous[j + 1] + 1).min(current[j] + 1);
        }
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()]
}

/// Parses a decimal number, accepting Fortran `D` exponents.
fn parse_number(tok: &str) -> Option<f64> {
    if tok.is_empty() {
        return None;
    }
    if tok.contains(['D', 'd']) {
        tok.replace(['D', 'd'], "e").parse().ok()
    } else {
        tok.parse().ok()
    }
}
