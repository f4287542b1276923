//! Unit tests of the rotation models against ERFA references: ERA and GMST, the full matrix
//! with and without pole offsets, the angular velocity, the slow terms held over a minute,
//! the model without EOP, the rotation angle alone, and the matrix through an EOP table.

use super::*;
/// Radians per arcsecond.
const RADIANS_PER_ARCSECOND: f64 = std::f64::consts::PI / (180.0 * 3600.0);

/// One ERFA reference case: inputs and ERFA's outputs (tools/make_orientation_fixture.py).
struct ErfaCase {
    tt_jd1: f64,
    tt_jd2: f64,
    ut1_minus_tt: f64,
    x_pole: f64,
    y_pole: f64,
    dx: f64,
    dy: f64,
    length_of_day_excess: f64,
    era: f64,
    gmst: f64,
    /// `erfa.c2t06a` (no dX, dY).
    c2t: [[f64; 3]; 3],
    /// `xys06a` + dX, dY, `c2ixys`, `era00`, `pom00(sp00)`, `c2tcio`.
    c2t_offsets: [[f64; 3]; 3],
}

/// ERFA references (tools/make_orientation_fixture.py, pyerfa 2.0.1.5).
const ERFA_CASES: [ErfaCase; 7] = [
    ErfaCase {
        tt_jd1: 2444313.5,
        tt_jd2: 0.25,
        ut1_minus_tt: -50.719708399999995,
        x_pole: 1.958938159891191e-07,
        y_pole: 8.659596527874198e-07,
        dx: -3.22885911618951e-09,
        dy: -1.915014040382667e-09,
        length_of_day_excess: 0.0027904,
        era: 4.590911436600784,
        gmst: 4.586484847462268,
        c2t: [
            [-0.12117868374381173, -0.9926306722622885, -0.00027402597345250893],
            [0.9926288148076412, -0.12117898721671254, 0.0019206953713199017],
            [-0.001939747327578389, -3.92587402852967e-05, 0.9999981179177572],
        ],
        c2t_offsets: [
            [-0.12117868374114549, -0.9926306722619813, -0.00027402826562395046],
            [0.9926288148016569, -0.12117898721860927, 0.00192069834432513],
            [
                -0.0019397505564375107,
                -3.9260655299338854e-05,
                0.9999981179114188,
            ],
        ],
    },
    ErfaCase {
        tt_jd1: 2448854.5,
        tt_jd2: 0.5097222222222222,
        ut1_minus_tt: -58.81521,
        x_pole: -2.3639515090900975e-07,
        y_pole: 2.351734204326137e-06,
        dx: -8.62968352374974e-10,
        dy: -1.2314267500182215e-09,
        length_of_day_excess: 0.0016839,
        era: 2.660360200070592,
        gmst: 2.658713512554508,
        c2t: [
            [-0.8864249169649644, 0.4628720151663677, -0.0006034562800116994],
            [-0.4628719055825249, -0.886425122368885, -0.000318521128690008],
            [-0.0006823533235634526, -3.02210678587007e-06, 0.9999997671923773],
        ],
        c2t_offsets: [
            [-0.8864249169646374, 0.4628720151667394, -0.0006034564749755459],
            [-0.46287190558187863, -0.8864251223686865, -0.00031852261970151424],
            [
                -0.0006823541865318034,
                -3.0233382126192815e-06,
                0.9999997671917846,
            ],
        ],
    },
    ErfaCase {
        tt_jd1: 2451544.5,
        tt_jd2: 0.5,
        ut1_minus_tt: -63.8285221,
        x_pole: 2.0992917205724017e-07,
        y_pole: 1.8319509123981703e-06,
        dx: -6.544984694978736e-10,
        dy: -9.890199094634534e-10,
        length_of_day_excess: 0.0009333000000000001,
        era: 4.890306763495783,
        gmst: 4.890306833822855,
        c2t: [
            [0.1769806211258012, -0.9842143360243746, -2.2583731795854217e-05],
            [0.9842143359613637, 0.17698062043422969, 2.9645355681775335e-05],
            [
                -2.5180501193594415e-05,
                -2.7473886055042088e-05,
                0.999999999305564,
            ],
        ],
        c2t_offsets: [
            [0.17698062112581994, -0.9842143360243515, -2.258458936988258e-05],
            [0.9842143359613436, 0.17698062043420443, 2.9646174885909787e-05],
            [-2.5181155692063955e-05, -2.74748750749516e-05, 0.9999999993055204],
        ],
    },
    ErfaCase {
        tt_jd1: 2454647.5,
        tt_jd2: 0.75,
        ut1_minus_tt: -65.6283796,
        x_pole: 1.0120631037265896e-06,
        y_pole: 2.4233799701205043e-06,
        dx: 1.1829453819072678e-09,
        dy: -2.1962059754261984e-09,
        length_of_day_excess: 0.0004919,
        era: 3.2949678448681254,
        gmst: 3.2968677532290904,
        c2t: [
            [-0.9882607072822832, -0.15277455626410857, 0.0008422590016769],
            [0.15277452512050893, -0.9882610657905984, -0.00010157082848844703],
            [0.000847889216920639, 2.829726020842216e-05, 0.9999996401415056],
        ],
        c2t_offsets: [
            [-0.9882607072814317, -0.15277455626502184, 0.0008422598352113392],
            [0.15277452511945225, -0.9882610657905201, -0.00010157317963727027],
            [0.0008478903998660173, 2.8295064002447828e-05, 0.9999996401405649],
        ],
    },
    ErfaCase {
        tt_jd1: 2457754.5,
        tt_jd2: 0.0208333333333333,
        ut1_minus_tt: -68.5927179,
        x_pole: 3.902944058404209e-07,
        y_pole: 1.2757629611556886e-06,
        dx: 5.8177641733144324e-11,
        dy: -8.144869842640206e-10,
        length_of_day_excess: 0.0010342,
        era: 1.882408622326139,
        gmst: 1.8862103156466734,
        c2t: [
            [-0.30659319950690583, 0.9518404856225858, 0.0005476731498653944],
            [-0.9518392337265751, -0.30659368494555606, 0.0015445032571928608],
            [0.0016380338595350888, -4.7762596028899915e-05, 0.9999986572810032],
        ],
        c2t_offsets: [
            [-0.30659319950624, 0.9518404856223438, 0.0005476739429639869],
            [-0.9518392337266897, -0.3065936849461799, 0.00154450306285216],
            [0.0016380339177127301, -4.776341051588488e-05, 0.999998657280869],
        ],
    },
    ErfaCase {
        tt_jd1: 2460440.5,
        tt_jd2: 0.125,
        ut1_minus_tt: -69.2053943,
        x_pole: 6.313728569089487e-08,
        y_pole: 2.029856705163894e-06,
        dx: 1.3817189911621775e-09,
        dy: -3.3936957677667524e-10,
        length_of_day_excess: -0.0003411,
        era: 4.761411497308735,
        gmst: 4.766857811201283,
        c2t: [
            [0.04900283506134304, -0.9987986362443021, -7.995294354916218e-05],
            [0.9987958552515712, 0.04900288731564069, -0.0023572371567006727],
            [0.002358323182500321, 3.5654634958206254e-05, 0.9999972185163887],
        ],
        c2t_offsets: [
            [0.04900283506080873, -0.9987986362442958, -7.995335021931026e-05],
            [0.998795855248335, 0.04900288731601682, -0.0023572385201296054],
            [0.002358324564219306, 3.565429558863024e-05, 0.9999972185131422],
        ],
    },
    ErfaCase {
        tt_jd1: 2462650.5,
        tt_jd2: 0.0,
        ut1_minus_tt: -69.434,
        x_pole: 5.817764173314431e-07,
        y_pole: 1.696847883883376e-06,
        dx: 9.696273622190722e-10,
        dy: -4.848136811095361e-10,
        length_of_day_excess: 0.0008,
        era: 4.291551409484661,
        gmst: 4.298350817907975,
        c2t: [
            [-0.40852333249815065, -0.9127470882050034, 0.0011999074519139768],
            [0.9127429915744417, -0.4085250940753166, -0.002734747244677841],
            [0.0029863248892311855, -2.2000940663498107e-05, 0.9999955406798645],
        ],
        c2t_offsets: [
            [-0.4085233324976379, -0.9127470882052938, 0.0011999074055188443],
            [0.9127429915714987, -0.4085250940746415, -0.002734748327760944],
            [0.0029863258588585435, -2.2001425477177912e-05, 0.9999955406769583],
        ],
    },
];

/// ERFA GCRS -> ITRS with the EOP of finals2000A.all for MJD 60440.0, at 0h UTC of that
/// day: TT = 2460440.5 + 0.0008007407407407408.
const ERFA_TABLE_TT: (f64, f64) = (2460440.5, 0.0008007407407407408);

const ERFA_TABLE_C2T: [[f64; 3]; 3] = [
    [-0.6694575752328603, -0.7428485596821682, 0.0016038520716177465],
    [0.7428465493097527, -0.6694594955693034, -0.001728574756113249],
    [0.0023577832667146807, 3.4208512168232855e-05, 0.9999972198400578],
];

/// Vallado Example 3-5 epoch: UT1 2448854.5 + 0.5097222222222222, TT 2448854.5 + 0.5104029538194444.
const VALLADO_TT_JD2: f64 = 0.5104029538194444;

/// ERFA gmst06 and gmst82 there (deg).
const VALLADO_GMST06_ERFA_DEG: f64 = 152.57879754007934;

const VALLADO_GMST82_ERFA_DEG: f64 = 152.57878785165767;

/// Rows of finals2000A.all (astropy-iers-data 0.2026.12.14) around 2024-05-10, committed
/// so that the comparison with ERFA through the table does not depend on the installed
/// release (Bulletin A values of past dates are revised now and then).
const SAMPLE_2024_LINES: &str = "\
24 5 9 60439.00 I  0.012613 0.000019  0.417407 0.000025  I-0.0216175 0.0000093 -0.0766 0.0069  I     0.296    0.308    -0.088    0.145  0.012646  0.417387 -0.0216091     0.277    -0.038  
24 510 60440.00 I  0.013023 0.000020  0.418688 0.000025  I-0.0213943 0.0000103 -0.3411 0.0071  I     0.285    0.308    -0.070    0.145  0.012979  0.418733 -0.0213867     0.269     0.035  
24 511 60441.00 I  0.013599 0.000007  0.420283 0.000024  I-0.0209972 0.0000108 -0.4198 0.0067  I     0.275    0.322    -0.055    0.027  0.013640  0.420261 -0.0209932     0.260     0.054  
";

/// Rotation angle (rad) of `a · bᵀ`: atan2 of sin θ (from the skew part, precise for
/// small angles, where acos of the trace loses everything below ~1e-8 rad) and cos θ.
fn angle_between(a: &Matrix3, b: &Matrix3) -> f64 {
    let relative = a * b.transpose();
    let skew = relative - relative.transpose();
    let sine = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]).norm() / 2.0;
    sine.atan2((relative.trace() - 1.0) / 2.0)
}

/// Largest element of |a − b|.
fn max_difference(a: &Matrix3, b: &[[f64; 3]; 3]) -> f64 {
    (a - matrix_from_sofa(b)).abs().max()
}

fn slow_terms_of(case: &ErfaCase, with_offsets: bool) -> EarthSlowTerms {
    let (dx, dy) = if with_offsets {
        (case.dx, case.dy)
    } else {
        (0.0, 0.0)
    };
    let values = EopValues {
        x_pole: case.x_pole,
        y_pole: case.y_pole,
        ut1_minus_utc: 0.0,
        length_of_day_excess: case.length_of_day_excess,
        dx,
        dy,
    };
    iau2006_slow_terms(case.tt_jd1, case.tt_jd2, case.ut1_minus_tt, &values)
}

/// ERA at J2000.0 UT1 is 2π × 0.7790572732640 (IERS Conventions 2010 eq. 5.15 at
/// t = 0). Both sides are the same expression in f64 (a few ulp of 4.9 rad ≈ 1e-15), so
/// 1e-12 only guards against a wrong constant or date handling.
#[test]
fn era_at_j2000_is_the_iers_constant() {
    let expected = std::f64::consts::TAU * 0.779_057_273_264_0;
    assert!((earth_rotation_angle(2_451_545.0, 0.0) - expected).abs() < 1e-12);
    assert!((earth_rotation_angle(0.0, 2_451_545.0) - expected).abs() < 1e-12);
    // One UT1 day later the angle has advanced by 2π × 0.00273781191135448 (mod 2π).
    let advanced =
        (expected + std::f64::consts::TAU * 0.002_737_811_911_354_48).rem_euclid(std::f64::consts::TAU);
    assert!((earth_rotation_angle(2_451_545.0, 1.0) - advanced).abs() < 1e-12);
}

/// Vallado, Fundamentals of Astrodynamics and Applications, Example 3-5: 1992-08-20
/// 12:14:00 UT1 → GMST = 152.578787886°. That value is the IAU 1982 GMST (Aoki et al.);
/// ours is the IAU 2006 GMST (ERA based). ERFA puts the two models 0.0349″ apart on this
/// date (gmst06 − gmst82 = 9.69e-6°, VALLADO_GMST06_ERFA_DEG − VALLADO_GMST82_ERFA_DEG),
/// so the published value is checked to 0.05″ = 1.4e-5° (model difference plus margin;
/// Vallado's 9 decimals and the TT − UT1 used for the TT argument, ≈ 1e-4″ per minute,
/// are far below). ERFA's gmst82 itself reproduces the published value to 3.4e-8°
/// (0.12 mas), which confirms the epoch; our IAU 2006 value matches ERFA's gmst06 to
/// 1e-12 rad (same formula in f64).
#[test]
fn gmst_matches_vallado_example_3_5() {
    let (ut1_jd1, ut1_jd2) = (2_448_854.5, 12.0 / 24.0 + 14.0 / 1440.0);
    let gmst = gmst_2006(ut1_jd1, ut1_jd2, ut1_jd1, VALLADO_TT_JD2).to_degrees();
    let published_iau_1982 = 152.578_787_886;
    let model_difference = 0.05 / 3600.0;
    assert!(
        (gmst - published_iau_1982).abs() < model_difference,
        "GMST {gmst}° vs published {published_iau_1982}°"
    );
    assert!((VALLADO_GMST82_ERFA_DEG - published_iau_1982).abs() < 1e-7);
    assert!((gmst - VALLADO_GMST06_ERFA_DEG).to_radians().abs() < 1e-12);
}

/// ERA and GMST against ERFA (`era00`, `gmst06`) at seven epochs 1980–2030, to 1e-12 rad:
/// the same formulas in f64; the rounding of ERA is ≈ 30 cycles × 1e-16 ≈ 2e-14 rad.
#[test]
fn era_and_gmst_match_erfa() {
    for case in &ERFA_CASES {
        let ut1_jd2 = case.tt_jd2 + case.ut1_minus_tt / SECONDS_PER_DAY;
        let era = earth_rotation_angle(case.tt_jd1, ut1_jd2);
        assert!(
            (era - case.era).abs() < 1e-12,
            "ERA at {}: {era} vs {}",
            case.tt_jd1,
            case.era
        );
        let gmst = gmst_2006(case.tt_jd1, ut1_jd2, case.tt_jd1, case.tt_jd2);
        assert!((gmst - case.gmst).abs() < 1e-12, "GMST at {}", case.tt_jd1);
        assert!((0.0..std::f64::consts::TAU).contains(&era));
    }
}

/// The full ICRF → ITRF matrix against ERFA (C, independent of the `sofars` port) at seven
/// epochs 1980–2030: `c2t06a` without dX, dY and the SOFA cookbook composition with them.
/// Tolerance 1e-12 per element: both evaluate the same series in f64, whose rounding
/// (≈ 1e-15 in the nutation sums, ≈ 2e-14 rad in ERA) is far below; a wrong term, sign or
/// argument would show at the 1e-10 level or above (1 µas = 4.8e-12 rad; the smallest
/// dX here is 0.012 mas = 6e-11 rad).
#[test]
fn full_matrix_matches_erfa() {
    let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
    for case in &ERFA_CASES {
        for with_offsets in [false, true] {
            let slow = slow_terms_of(case, with_offsets);
            let (transform, _) = orientation.transform(&slow, case.tt_jd1, case.tt_jd2);
            let expected = if with_offsets {
                &case.c2t_offsets
            } else {
                &case.c2t
            };
            let difference = max_difference(&transform, expected);
            assert!(
                difference < 1e-12,
                "TT {} + {} (offsets {with_offsets}): max difference {difference:e}",
                case.tt_jd1,
                case.tt_jd2
            );
        }
        // The offsets matter at their own size (a check that they are applied at all).
        let with = orientation
            .transform(&slow_terms_of(case, true), case.tt_jd1, case.tt_jd2)
            .0;
        let without = orientation
            .transform(&slow_terms_of(case, false), case.tt_jd1, case.tt_jd2)
            .0;
        let offset = case.dx.hypot(case.dy);
        assert!((angle_between(&with, &without) - offset).abs() < 0.01 * offset + 1e-13);
    }
}

/// The angular velocity: with the slow terms held, T(t) turns exactly about W·z at the
/// ERA rate, so the centred difference (h = 1 s: truncation ω³h²/6 ≈ 7e-14 rad/s,
/// rounding ≈ 2e-14 rad / 2 s) matches ω up to the LOD factor ω_E·|LOD|/86400 (the ERA
/// of `transform` advances at the nominal rate; ≈ 2.4e-12 rad/s for LOD = 2.8 ms).
/// With the slow terms recomputed at each time, the difference is the neglected
/// precession–nutation rate, < 1.5e-11 rad/s (`earth_orientation` module documentation), plus that LOD term.
#[test]
fn angular_velocity_matches_finite_differences() {
    let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
    let step = 1.0;
    let step_days = step / SECONDS_PER_DAY;
    for case in &ERFA_CASES {
        let slow = slow_terms_of(case, true);
        let (transform, angular_velocity) = orientation.transform(&slow, case.tt_jd1, case.tt_jd2);
        let lod_term = EARTH_ROTATION_RATE * case.length_of_day_excess.abs() / SECONDS_PER_DAY;
        // Held slow terms.
        let later = orientation
            .transform(&slow, case.tt_jd1, case.tt_jd2 + step_days)
            .0;
        let earlier = orientation
            .transform(&slow, case.tt_jd1, case.tt_jd2 - step_days)
            .0;
        let skew = -(later - earlier) / (2.0 * step) * transform.transpose();
        let measured = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
        let error = (measured - angular_velocity).norm();
        assert!(
            error < lod_term + 1e-13,
            "held slow terms at {}: {error:e}",
            case.tt_jd1
        );
        // Recomputed slow terms (same EOP values at the three epochs).
        let full = |jd2: f64| {
            let slow = iau2006_slow_terms(
                case.tt_jd1,
                jd2,
                case.ut1_minus_tt,
                &EopValues {
                    x_pole: case.x_pole,
                    y_pole: case.y_pole,
                    ut1_minus_utc: 0.0,
                    length_of_day_excess: case.length_of_day_excess,
                    dx: case.dx,
                    dy: case.dy,
                },
            );
            orientation.transform(&slow, case.tt_jd1, jd2).0
        };
        let skew = -(full(case.tt_jd2 + step_days) - full(case.tt_jd2 - step_days)) / (2.0 * step)
            * transform.transpose();
        let measured = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
        let error = (measured - angular_velocity).norm();
        assert!(
            error < lod_term + 1.5e-11,
            "recomputed slow terms at {}: {error:e}",
            case.tt_jd1
        );
        assert!((angular_velocity.norm() - EARTH_ROTATION_RATE).abs() <= lod_term * 1.0001);
    }
}

/// Slow terms computed at t0 and used at t0 + 60 s vs. recomputed at t0 + 60 s: the CIP
/// moves < 100″/yr = 1.5e-11 rad/s on the sky (20″/yr precession plus nutation rates), so
/// the angle stays below 60 s × 1.5e-11 rad/s = 9e-10 rad (without EOP UT1 − TT is
/// constant, so there is no UT1 drift term).
#[test]
fn slow_terms_held_for_a_minute() {
    let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
    let minute = 60.0 / SECONDS_PER_DAY;
    for case in &ERFA_CASES {
        let Ok(held) = orientation.slow_terms(case.tt_jd1, case.tt_jd2) else {
            panic!("slow terms at {}", case.tt_jd1)
        };
        let Ok(fresh) = orientation.slow_terms(case.tt_jd1, case.tt_jd2 + minute) else {
            panic!("slow terms at {} + 60 s", case.tt_jd1)
        };
        let approximate = orientation.transform(&held, case.tt_jd1, case.tt_jd2 + minute).0;
        let exact = orientation.transform(&fresh, case.tt_jd1, case.tt_jd2 + minute).0;
        let angle = angle_between(&approximate, &exact);
        assert!(angle < 9e-10, "at {}: {angle:e} rad", case.tt_jd1);
    }
}

/// Without EOP: UT1 = UTC (UT1 − TT = −(32.184 s + TAI − UTC)), no polar motion, nominal
/// rate. 2017-01-01 00:30 TT follows the 37th second of TAI − UTC by 30 min.
#[test]
fn without_eop_ut1_is_utc() {
    let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
    let Ok(slow) = orientation.slow_terms(2_457_754.5, 0.020_833_333_333_333_3) else {
        panic!("slow terms")
    };
    assert!((slow.ut1_minus_tt - (-69.184)).abs() < 1e-9);
    // Only the TIO locator s' = −47 µas × 0.17 century ≈ −3.9e-11 rad remains in W.
    let tio_locator = sofars::pnp::sp00(2_457_754.5, 0.020_833_333_333_333_3);
    assert!((tio_locator + 47e-6 * RADIANS_PER_ARCSECOND * 0.17).abs() < 1e-12);
    let expected = Matrix3::new(1.0, tio_locator, 0.0, -tio_locator, 1.0, 0.0, 0.0, 0.0, 1.0);
    assert!((slow.polar_motion - expected).abs().max() < 1e-20);
    assert_eq!(slow.rotation_rate, EARTH_ROTATION_RATE);
    // 1980-03-15: TAI − UTC = 19 s.
    let Ok(slow) = orientation.slow_terms(2_444_313.5, 0.25) else {
        panic!("slow terms 1980")
    };
    assert!((slow.ut1_minus_tt - (-51.184)).abs() < 1e-9);
    assert!(matches!(
        orientation.slow_terms(f64::NAN, 0.0),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(orientation.model(), EarthRotationModel::Iau2006);
    assert!(orientation.eop().is_none());
}

/// RotationAngleOnly is R3(ERA) alone; its pole is the ICRF pole, off the CIP by
/// √(X² + Y²). At 2020-01-01 (T = 0.2 century) X ≈ 2004.19″ T − 0.43″ T² ≈ 400.8″ and
/// Y ≈ −22.4″ T² ≈ −0.9″, plus nutation (|ΔX| ≤ 17.2″ sin ε ≈ 6.9″, |ΔY| ≤ 9.2″) and the
/// frame bias (0.02″): the angle between the two models lies in 400.8″ ± 12″.
#[test]
fn rotation_angle_only_misses_the_precession() {
    let simple = EarthOrientation::new(EarthRotationModel::RotationAngleOnly, None);
    let full = EarthOrientation::new(EarthRotationModel::Iau2006, None);
    let (tt_jd1, tt_jd2) = (2_458_849.5, 0.0);
    let (Ok(simple_slow), Ok(full_slow)) =
        (simple.slow_terms(tt_jd1, tt_jd2), full.slow_terms(tt_jd1, tt_jd2))
    else {
        panic!("slow terms")
    };
    let (simple_transform, simple_rate) = simple.transform(&simple_slow, tt_jd1, tt_jd2);
    let (full_transform, _) = full.transform(&full_slow, tt_jd1, tt_jd2);
    let angle_arcsec = angle_between(&simple_transform, &full_transform) / RADIANS_PER_ARCSECOND;
    assert!((angle_arcsec - 400.8).abs() < 12.0, "{angle_arcsec}″");
    // It is exactly a z rotation by ERA, with ω along z.
    let era = earth_rotation_angle(tt_jd1, tt_jd2 + simple_slow.ut1_minus_tt / SECONDS_PER_DAY);
    assert!((simple_transform[(0, 0)] - era.cos()).abs() < 1e-15);
    assert!((simple_transform[(0, 1)] - era.sin()).abs() < 1e-15);
    assert_eq!(simple_transform[(2, 2)], 1.0);
    assert_eq!(simple_rate, Vector3::new(0.0, 0.0, EARTH_ROTATION_RATE));
}

/// The full matrix through a table (the committed rows around 2024-05-10) against ERFA at
/// 0h UTC of 2024-05-10, where the interpolated EOP are that row's values, to 1e-12 as in
/// `full_matrix_matches_erfa`; and the slow terms held over a minute.
#[test]
fn matrix_through_the_table_matches_erfa() {
    let table = match EopTable::parse(SAMPLE_2024_LINES, "sample 2024") {
        Ok(table) => table,
        Err(error) => panic!("{error}"),
    };
    let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, Some(table));
    let (tt_jd1, tt_jd2) = ERFA_TABLE_TT;
    let Ok(slow) = orientation.slow_terms(tt_jd1, tt_jd2) else {
        panic!("slow terms")
    };
    let (transform, _) = orientation.transform(&slow, tt_jd1, tt_jd2);
    let difference = max_difference(&transform, &ERFA_TABLE_C2T);
    assert!(difference < 1e-12, "through the table: {difference:e}");
    // Held slow terms over a minute with the real UT1 drift: 9e-10 rad (precession–
    // nutation) + 60 s × ω_E × |LOD|/86400 (< 1e-10 rad for |LOD| < 2 ms).
    let minute = 60.0 / SECONDS_PER_DAY;
    let Ok(fresh) = orientation.slow_terms(tt_jd1, tt_jd2 + minute) else {
        panic!("fresh")
    };
    let held = orientation.transform(&slow, tt_jd1, tt_jd2 + minute).0;
    let exact = orientation.transform(&fresh, tt_jd1, tt_jd2 + minute).0;
    assert!(angle_between(&held, &exact) < 1e-9);
}

/// The orientation of an EOP table refuses an epoch outside the table's span (an
/// `Ephemeris` error) and answers inside it (2016-12-31 12:00 UTC).
#[test]
fn an_eop_table_outside_its_span_is_an_error() {
    let table = crate::time::eop::tests::sample_table();
    let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, Some(table));
    assert!(matches!(
        orientation.slow_terms(2_451_545.0, 0.0),
        Err(crate::Error::Ephemeris { .. })
    ));
    assert!(orientation
        .slow_terms(2_457_753.5, 0.5 + 69.184 / super::super::SECONDS_PER_DAY)
        .is_ok());
}
