//! Spherical-harmonic gravity (`dynbody::env::SphericalHarmonicField`): loading the shipped
//! tables, the point-mass and J2 limits against closed forms, acceleration and gradient
//! against finite differences of the potential and of the acceleration (degree 36), Laplace's
//! equation, rotational invariance of a zonal field, and rejection of bad input.

use std::path::PathBuf;

use dynbody::env::SphericalHarmonicField;
use dynbody::math::{Matrix3, Vector3};
use dynbody::Error;

const EPS: f64 = f64::EPSILON;

fn table(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/gravity")
        .join(file)
}

fn egm2008() -> SphericalHarmonicField {
    SphericalHarmonicField::load(&table("earth_egm2008_36x36.txt")).unwrap()
}

/// Deterministic pseudo-random numbers in [-1, 1) (64-bit LCG, Knuth's MMIX constants).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    /// A point at radius `r` (m) in a pseudo-random direction.
    fn point(&mut self, r: f64) -> Vector3 {
        loop {
            let v = Vector3::new(self.next(), self.next(), self.next());
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v * (r / n);
            }
        }
    }
}

#[test]
fn shipped_tables_load_with_header_values() {
    let egm = egm2008();
    assert_eq!(egm.name(), "earth_egm2008_36x36");
    assert_eq!(egm.mu(), 3.986004415e14);
    assert_eq!(egm.radius(), 6378136.3);
    assert_eq!(egm.max_degree(), 36);
    assert_eq!(egm.coefficient(0, 0), Some((1.0, 0.0)));
    assert_eq!(egm.coefficient(1, 1), Some((0.0, 0.0)));
    assert_eq!(egm.coefficient(2, 0), Some((-4.84165143790815e-04, 0.0)));
    assert_eq!(
        egm.coefficient(2, 2),
        Some((2.43938357328313e-06, -1.40027370385934e-06))
    );
    assert!(egm.coefficient(36, 36).is_some());
    assert_eq!(egm.coefficient(37, 0), None);
    assert_eq!(egm.coefficient(3, 4), None);

    let jgm = SphericalHarmonicField::load(&table("earth_jgm3_36x36.txt")).unwrap();
    assert_eq!(jgm.mu(), 3.986004415e14);
    assert_eq!(jgm.radius(), 6378136.3);
    assert_eq!(jgm.max_degree(), 36);
    assert_eq!(jgm.coefficient(2, 0), Some((-4.84169548456e-04, 0.0)));
    assert_eq!(
        jgm.coefficient(2, 2),
        Some((2.43926074866e-06, -1.40026639759e-06))
    );

    let moon = SphericalHarmonicField::load(&table("moon_grgm1200a_36x36.txt")).unwrap();
    assert_eq!(moon.mu(), 4.9028001224453e12);
    assert_eq!(moon.radius(), 1738000.0);
    assert_eq!(moon.max_degree(), 36);
    assert_eq!(moon.coefficient(2, 0), Some((-9.08843393474243e-05, 0.0)));
    assert_eq!(
        moon.coefficient(2, 2),
        Some((3.46730964706963e-05, 9.07918983437229e-10))
    );
}

#[test]
fn degree_zero_is_the_point_mass() {
    // The central term is evaluated in closed form, so only the rounding of −μ r/|r|³
    // itself (a few operations, ≤ ~4 ulp) separates the two: 1e-15 relative.
    let egm = egm2008();
    let pm = SphericalHarmonicField::point_mass(egm.mu(), egm.radius());
    let mut rng = Lcg(1);
    for r in [6.6e6, 7.0e6, 4.2e7, 3.8e8] {
        for _ in 0..5 {
            let p = rng.point(r);
            let exact = -egm.mu() * p / p.norm().powi(3);
            for field in [&egm, &pm] {
                let g = field.evaluate(&p, 0, 0, true).unwrap();
                assert!((g.acceleration - exact).norm() <= 1e-15 * exact.norm(), "{p:?}");
                assert!((g.potential - egm.mu() / p.norm()).abs() <= 1e-15 * g.potential);
            }
        }
    }
}

#[test]
fn degree_two_order_zero_is_analytic_j2() {
    let egm = egm2008();
    let (mu, re) = (egm.mu(), egm.radius());
    let j2 = -5f64.sqrt() * egm.coefficient(2, 0).unwrap().0;
    let mut rng = Lcg(2);
    let mut worst_total: f64 = 0.0;
    let mut worst_pert: f64 = 0.0;
    for r in [6.5e6, 7.0e6, 1.2e7, 4.2e7] {
        for _ in 0..10 {
            let p = rng.point(r);
            let rn = p.norm();
            let zr2 = (p.z / rn).powi(2);
            // U = μ/r [1 − J2 (R/r)² P2(z/r)] differentiated by hand:
            let k = 1.5 * j2 * mu * re * re / rn.powi(5);
            let pert = Vector3::new(
                k * p.x * (5.0 * zr2 - 1.0),
                k * p.y * (5.0 * zr2 - 1.0),
                k * p.z * (5.0 * zr2 - 3.0),
            );
            let central = -mu * p / rn.powi(3);
            let g = egm.evaluate(&p, 2, 0, false).unwrap();
            // Whole acceleration to 1e-13 relative (the J2 part is ~1e-3 of it, so this also
            // checks J2 to ~1e-10).
            let e = (g.acceleration - (central + pert)).norm() / g.acceleration.norm();
            worst_total = worst_total.max(e);
            assert!(e <= 1e-13, "relative error {e:e} at {p:?}");
            // The J2 part alone: subtracting the central term costs ~eps·|a|, i.e.
            // ~2e-16/1e-3 ≈ 2e-13 of |a_J2|; allow 1e-11.
            let ep = (g.acceleration - central - pert).norm() / pert.norm();
            worst_pert = worst_pert.max(ep);
            assert!(ep <= 1e-11, "J2 part relative error {ep:e} at {p:?}");
            let u = mu / rn * (1.0 - j2 * (re / rn).powi(2) * 0.5 * (3.0 * zr2 - 1.0));
            assert!((g.potential - u).abs() <= 1e-14 * u);
        }
    }
    println!("J2: worst relative error total {worst_total:e}, J2 part {worst_pert:e}");
}

/// Fourth-order centred difference of `f` along axis `j` with step `h`.
fn d4<T, F>(f: F, p: &Vector3, j: usize, h: f64) -> T
where
    F: Fn(&Vector3) -> T,
    T: std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T> + Copy,
{
    let at = |k: f64| {
        let mut q = *p;
        q[j] += k * h;
        f(&q)
    };
    ((at(1.0) - at(-1.0)) * 8.0 - (at(2.0) - at(-2.0))) * (1.0 / (12.0 * h))
}

/// Checks a = ∇U and G = ∂a/∂r by fourth-order centred differences (step `h`, m) at `p`,
/// degree and order `n`.
///
/// Error model of the 4th-order formula: truncation h⁴/30·|f⁽⁵⁾| plus round-off
/// (8+8+1+1)/12·δf/h = 1.5 δf/h, with δf the evaluation error of f. We allow
/// `20 eps |f| / h` for round-off (δf ≲ 13 eps |f|) and twice the truncation bound, with
/// `k5` ≥ |U⁽⁵⁾| (m⁻³ s⁻²) and `k6` ≥ |U⁽⁶⁾| = |a⁽⁵⁾| (m⁻⁴ s⁻²) supplied by the caller.
fn check_fd(field: &SphericalHarmonicField, p: &Vector3, n: usize, h: f64, k5: f64, k6: f64) -> (f64, f64) {
    let (ra, rg, _, _) = check_fd_tol(field, p, n, h, k5, k6);
    (ra, rg)
}

/// [`check_fd`], also returning the two tolerances (m/s², 1/s²).
fn check_fd_tol(
    field: &SphericalHarmonicField,
    p: &Vector3,
    n: usize,
    h: f64,
    k5: f64,
    k6: f64,
) -> (f64, f64, f64, f64) {
    let g = field.evaluate(p, n, n, true).unwrap();
    let grad = g.gradient.unwrap();
    let tol_a = 20.0 * EPS * g.potential.abs() / h + 2.0 * h.powi(4) / 30.0 * k5;
    let tol_g = 20.0 * EPS * g.acceleration.norm() / h + 2.0 * h.powi(4) / 30.0 * k6;
    let pot = |q: &Vector3| field.evaluate(q, n, n, false).unwrap().potential;
    let acc = |q: &Vector3| field.evaluate(q, n, n, false).unwrap().acceleration;
    let mut worst_a: f64 = 0.0;
    let mut worst_g: f64 = 0.0;
    for j in 0..3 {
        let ea = (d4(pot, p, j, h) - g.acceleration[j]).abs();
        worst_a = worst_a.max(ea / tol_a);
        assert!(ea <= tol_a, "a[{j}] vs dU/dx: error {ea:e} > {tol_a:e} at {p:?}");
        let col: Vector3 = d4(acc, p, j, h);
        let eg = (col - grad.column(j)).amax();
        worst_g = worst_g.max(eg / tol_g);
        assert!(
            eg <= tol_g,
            "G[:,{j}] vs da/dx: error {eg:e} > {tol_g:e} at {p:?}"
        );
    }
    // Symmetric (Hessian) and, outside the mass, trace-free (Laplace): the trace is a sum
    // of terms of size ~|G| that cancel, so round-off of ~10 eps |G| is allowed.
    assert!((grad - grad.transpose()).amax() <= 1e-15 * grad.amax());
    let tr = grad.trace();
    assert!(
        tr.abs() <= 1e-14 * grad.amax(),
        "trace {tr:e} vs |G| {:e}",
        grad.amax()
    );
    (worst_a, worst_g, tol_a, tol_g)
}

#[test]
fn acceleration_and_gradient_match_finite_differences_at_degree_36() {
    let egm = egm2008();
    let re = egm.radius();
    let mut rng = Lcg(3);
    for r in [re + 400e3, 2.0 * re] {
        // Fifth/sixth derivatives are dominated by the central term, 120 μ/r⁶ and 720 μ/r⁷
        // (J2 adds ≤ 1e-3·(3·4·5·6·7/120) ≈ 2 % of that; higher degrees far less, their
        // coefficients being ≲ 1e-6). Step h = 1e-3 r: truncation ≈ 4 (h/r)⁴ |a| = 4e-12 |a|,
        // round-off ≈ 1.5 · 13 eps |U| / h = 1.5 · 13 eps · 1e3 |a| ≈ 4e-12 |a| (|U| = r |a|).
        let mu = egm.mu();
        let (h, k5, k6) = (
            1e-3 * r,
            1.1 * 120.0 * mu / r.powi(6),
            1.1 * 720.0 * mu / r.powi(7),
        );
        let mut worst = (0.0f64, 0.0f64);
        for _ in 0..6 {
            let p = rng.point(r);
            let (a, g) = check_fd(&egm, &p, 36, h, k5, k6);
            worst = (worst.0.max(a), worst.1.max(g));
        }
        // Polar point: the recursion is in Cartesian form, no singularity at the poles.
        let (a, g) = check_fd(&egm, &Vector3::new(1e-3, 0.0, r), 36, h, k5, k6);
        worst = (worst.0.max(a), worst.1.max(g));
        println!(
            "EGM2008 36x36 r = {r} m: worst FD error / tolerance: accel {:.3}, gradient {:.3}",
            worst.0, worst.1
        );
        assert!(
            worst.0 <= 1.0 && worst.1 <= 1.0,
            "finite-difference error above its tolerance: {worst:?}"
        );
    }
}

/// A synthetic field whose degree-36 terms are large (|C̄|, |S̄| up to 0.05), so that errors
/// in the high-degree, high-order operators cannot hide under the central term.
#[test]
fn loud_degree_36_field_matches_finite_differences() {
    let mut text = String::from("# mu = 3.986004415e14 m^3/s^2\n# reference radius = 6378136.3 m\n");
    let mut rng = Lcg(4);
    for n in 2..=36 {
        for m in 0..=n {
            let (c, s) = if n == 36 {
                (0.05 * rng.next(), if m == 0 { 0.0 } else { 0.05 * rng.next() })
            } else {
                (0.0, 0.0)
            };
            text.push_str(&format!("{n} {m} {c:e} {s:e}\n"));
        }
    }
    let field = SphericalHarmonicField::from_table(&text, "loud").unwrap();
    let re = field.radius();
    let r = 1.1 * re;
    let mut worst = (0.0f64, 0.0f64);
    for _ in 0..6 {
        let p = rng.point(r);
        // The degree-36 part must really be large here, or the test would prove nothing.
        let full = field.evaluate(&p, 36, 36, false).unwrap().acceleration;
        let pm = field.evaluate(&p, 0, 0, false).unwrap().acceleration;
        assert!((full - pm).norm() > 1e-3 * pm.norm());
        // The degree-36 part δU ∝ r^-37 has |δU⁽⁵⁾| ≤ |δU|_max · 37·38·39·40·41 / r⁵ and
        // |δU⁽⁶⁾| ≤ |δU|_max · 37···42 / r⁶, with |δU|_max ≤ μ/r (R/r)^36 Σ|C̄,S̄|·max|P̄|;
        // we bound it by 10 |δa| r / 37 measured here (|∇δU| ≈ 37 |δU| / r, factor 10 for the
        // angular variation). That term dominates, so h = 1e-4 r (truncation ~(37 h/r)⁴).
        let mu = field.mu();
        let du = 10.0 * (full - pm).norm() * r / 37.0;
        let p5: f64 = (37..=41).map(|k| k as f64).product();
        let p6 = p5 * 42.0;
        let k5 = 120.0 * mu / r.powi(6) + du * p5 / r.powi(5);
        let k6 = 720.0 * mu / r.powi(7) + du * p6 / r.powi(6);
        let (a, g, ta, tg) = check_fd_tol(&field, &p, 36, 1e-4 * r, k5, k6);
        worst = (worst.0.max(a), worst.1.max(g));
        let grad_pert = field.evaluate(&p, 36, 36, true).unwrap().gradient.unwrap()
            - field.evaluate(&p, 0, 0, true).unwrap().gradient.unwrap();
        println!(
            "loud field: |δa| = {:.3e} m/s², tol_a/|δa| = {:.1e}; |δG| = {:.3e} 1/s², tol_g/|δG| = {:.1e}",
            (full - pm).norm(),
            ta / (full - pm).norm(),
            grad_pert.amax(),
            tg / grad_pert.amax()
        );
    }
    println!(
        "loud field: worst FD error / tolerance: accel {:.3}, gradient {:.3}",
        worst.0, worst.1
    );
}

#[test]
fn zonal_field_is_invariant_under_rotation_about_z() {
    let egm = egm2008();
    let mut rng = Lcg(5);
    let mut worst: f64 = 0.0;
    for _ in 0..10 {
        let p = rng.point(7.0e6);
        let angle = std::f64::consts::PI * rng.next();
        let rz = Matrix3::new(
            angle.cos(),
            -angle.sin(),
            0.0,
            angle.sin(),
            angle.cos(),
            0.0,
            0.0,
            0.0,
            1.0,
        );
        let g0 = egm.evaluate(&p, 36, 0, true).unwrap();
        let g1 = egm.evaluate(&(rz * p), 36, 0, true).unwrap();
        // Rounding of the rotated point and of the rotation itself: ~1e-15 relative; allow 1e-14.
        let e = (g1.acceleration - rz * g0.acceleration).norm() / g0.acceleration.norm();
        worst = worst.max(e);
        assert!(e <= 1e-14, "{e:e}");
        assert!((g1.potential - g0.potential).abs() <= 1e-14 * g0.potential);
        let grot = rz * g0.gradient.unwrap() * rz.transpose();
        assert!((g1.gradient.unwrap() - grot).amax() <= 1e-13 * grot.amax());
        // A tesseral field is not invariant: order 36 changes the acceleration by far more.
        let t0 = egm.evaluate(&p, 36, 36, false).unwrap().acceleration;
        let t1 = egm.evaluate(&(rz * p), 36, 36, false).unwrap().acceleration;
        if angle.abs() > 0.1 {
            assert!((t1 - rz * t0).norm() > 1e-9 * t0.norm());
        }
    }
    println!("zonal rotation: worst relative error {worst:e}");
}

#[test]
fn bad_input_is_rejected() {
    let egm = egm2008();
    let p = Vector3::new(7.0e6, 0.0, 0.0);
    assert!(matches!(
        egm.evaluate(&Vector3::zeros(), 2, 2, false),
        Err(Error::InvalidValue { .. })
    ));
    assert!(matches!(
        egm.evaluate(&Vector3::new(f64::NAN, 0.0, 0.0), 2, 2, false),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        egm.evaluate(&Vector3::new(0.0, f64::INFINITY, 0.0), 2, 2, true),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        egm.evaluate(&p, 37, 0, false),
        Err(Error::InvalidValue { .. })
    ));
    assert!(matches!(
        egm.evaluate(&p, 10, 11, false),
        Err(Error::InvalidValue { .. })
    ));
    assert!(egm.evaluate(&p, 36, 36, true).is_ok());

    let header = "# mu = 3.986004415e14 m^3/s^2\n# reference radius = 6378136.3 m\n";
    let good = format!("{header}2 0 -4.8e-4 0.0\n2 1 0.0 0.0\n2 2 2.4e-6 -1.4e-6\n");
    let f = SphericalHarmonicField::from_table(&good, "t").unwrap();
    assert_eq!(f.max_degree(), 2);
    let msg = |text: &str| {
        SphericalHarmonicField::from_table(text, "t")
            .unwrap_err()
            .to_string()
    };
    // Malformed number on line 4.
    let m = msg(&format!(
        "{header}2 0 -4.8e-4 0.0\n2 1 x.0 0.0\n2 2 2.4e-6 -1.4e-6\n"
    ));
    assert!(m.contains("line 4"), "{m}");
    // Too few fields on line 5.
    let m = msg(&format!("{header}2 0 -4.8e-4 0.0\n2 1 0.0 0.0\n2 2 2.4e-6\n"));
    assert!(m.contains("line 5"), "{m}");
    // Order above degree on line 3.
    let m = msg(&format!("{header}2 3 0.0 0.0\n"));
    assert!(m.contains("line 3"), "{m}");
    // Duplicate on line 4 (first on line 3).
    let m = msg(&format!("{header}2 0 0.0 0.0\n2 0 0.0 0.0\n"));
    assert!(m.contains("line 4") && m.contains("line 3"), "{m}");
    // Missing row (2, 2), missing mu.
    assert!(msg(&format!("{header}2 0 0.0 0.0\n2 1 0.0 0.0\n")).contains("(2, 2)"));
    assert!(msg("# reference radius = 1.0 m\n").contains("gravitational parameter"));
    // Degree above MAX_DEGREE.
    let m = msg(&format!("{header}65 0 0.0 0.0\n"));
    assert!(m.contains("line 3"), "{m}");
    // Missing and corrupt files: DataFile errors naming the path (and the rule).
    let missing = SphericalHarmonicField::load(&table("no_such_field.txt")).unwrap_err();
    assert!(
        matches!(&missing, Error::DataFile { path, reason } if path.contains("no_such_field.txt") && reason.starts_with("not found")),
        "{missing}"
    );
    let dir = std::env::temp_dir().join(format!("dynbody_gravity_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let corrupt = dir.join("corrupt_field.txt");
    std::fs::write(&corrupt, format!("{header}2 0 oops 0.0\n")).unwrap();
    let e = SphericalHarmonicField::load(&corrupt).unwrap_err();
    assert!(
        matches!(&e, Error::DataFile { reason, .. } if reason.contains("line 3")),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn icgem_gfc_lines_are_accepted() {
    let text = "some free text\nbegin_of_head\nproduct_type gravity_field\nearth_gravity_constant 0.3986004415E+15\n\
                radius 0.63781363E+07\nmax_degree 2\nnorm fully_normalized\nkey L M C S sigma_C sigma_S\n\
                end_of_head\ngfc 0 0 1.0 0.0 0 0\ngfc 2 0 -0.484165143790815D-03 0.0 0 0\n\
                gfc 2 1 0.0 0.0 0 0\ngfc 2 2 0.243938357328313E-05 -0.140027370385934E-05 0 0\n";
    let f = SphericalHarmonicField::from_table(text, "gfc").unwrap();
    assert_eq!(f.mu(), 3.986004415e14);
    assert_eq!(f.radius(), 6378136.3);
    assert_eq!(f.max_degree(), 2);
    let egm = egm2008();
    assert_eq!(f.coefficient(2, 0), egm.coefficient(2, 0));
    assert_eq!(f.coefficient(2, 2), egm.coefficient(2, 2));
    // The same coefficients in the shipped format give bit-identical results.
    let same = "# mu = 3.986004415e14 m^3/s^2\n# reference radius = 6378136.3 m\n\
                2 0 -4.84165143790815e-04 0.0\n2 1 0.0 0.0\n2 2 2.43938357328313e-06 -1.40027370385934e-06\n";
    let g = SphericalHarmonicField::from_table(same, "same").unwrap();
    let p = Vector3::new(5.0e6, 3.0e6, 2.0e6);
    assert_eq!(
        f.evaluate(&p, 2, 2, true).unwrap(),
        g.evaluate(&p, 2, 2, true).unwrap()
    );
    let unnorm = text.replace("fully_normalized", "unnormalized");
    assert!(SphericalHarmonicField::from_table(&unnorm, "gfc").is_err());
}

/// Independent check of the potential (so that a consistent error in both the recursion and
/// the derivative operators could not pass the finite-difference tests): the degree-36 part
/// of a synthetic field summed directly from unnormalized associated Legendre functions
/// (textbook three-term recursion in n, factorial normalization), in spherical coordinates.
#[test]
fn potential_matches_direct_legendre_sum() {
    let mut text = String::from("# mu = 3.986004415e14 m^3/s^2\n# reference radius = 6378136.3 m\n");
    let mut rng = Lcg(6);
    let n = 36usize;
    let cs: Vec<(f64, f64)> = (0..=n)
        .map(|m| (rng.next(), if m == 0 { 0.0 } else { rng.next() }))
        .collect();
    for k in 2..=n {
        for (m, &(c, s)) in cs.iter().enumerate().take(k + 1) {
            let (c, s) = if k == n { (c, s) } else { (0.0, 0.0) };
            text.push_str(&format!("{k} {m} {c:e} {s:e}\n"));
        }
    }
    let field = SphericalHarmonicField::from_table(&text, "direct").unwrap();
    let (mu, re) = (field.mu(), field.radius());
    let fact = |k: usize| (1..=k).map(|i| i as f64).product::<f64>();
    let mut worst: f64 = 0.0;
    for _ in 0..10 {
        let p = rng.point(1.05 * re);
        let rn = p.norm();
        let (t, u) = (p.z / rn, (p.x * p.x + p.y * p.y).sqrt() / rn); // sin φ, cos φ
        let lambda = p.y.atan2(p.x);
        let mut sum = 0.0;
        let mut scale = 0.0; // Σ |terms|, for the round-off bound
        for (m, &(c, s)) in cs.iter().enumerate() {
            // P_mm = (2m−1)!! cos^m φ, P_{m+1,m} = (2m+1) sin φ P_mm, then the n recursion.
            let mut p_prev = (1..=m).map(|i| (2 * i - 1) as f64).product::<f64>() * u.powi(m as i32);
            let mut p_cur = (2 * m + 1) as f64 * t * p_prev;
            if m == n {
                p_cur = p_prev;
            } else {
                for k in (m + 2)..=n {
                    let next =
                        ((2 * k - 1) as f64 * t * p_cur - (k + m - 1) as f64 * p_prev) / (k - m) as f64;
                    p_prev = p_cur;
                    p_cur = next;
                }
            }
            let norm =
                ((if m == 0 { 1.0 } else { 2.0 }) * (2 * n + 1) as f64 * fact(n - m) / fact(n + m)).sqrt();
            let ml = m as f64 * lambda;
            let term = norm * p_cur * (c * ml.cos() + s * ml.sin());
            sum += term;
            scale += term.abs();
        }
        let du_direct = mu / rn * (re / rn).powi(n as i32 + 1) * (rn / re) * sum;
        let du = field.evaluate(&p, n, n, false).unwrap().potential - mu / rn;
        // Round-off: the subtraction of μ/r costs ~eps μ/r; the direct sum ~1e3 eps · scale.
        let tol = 4.0 * EPS * mu / rn + 1e3 * EPS * mu / rn * (re / rn).powi(n as i32) * scale;
        let e = (du - du_direct).abs();
        worst = worst.max(e / du_direct.abs());
        assert!(
            e <= tol,
            "δU {du:e} vs direct {du_direct:e}: error {e:e} > {tol:e}"
        );
    }
    println!("direct Legendre sum: worst relative error of δU {worst:e}");
}
