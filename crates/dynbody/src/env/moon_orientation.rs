//! The Moon's body-fixed frame from the IAU rotation elements.
//!
//! # Model
//!
//! IAU/IAG Working Group on Cartographic Coordinates and Rotational Elements 2009 (Archinal et
//! al., Celest. Mech. Dyn. Astr. 109, 101–135, 2011, Table 2; the same numbers as the NAIF text
//! PCKs `pck00010.tpc`/`pck00011.tpc`, frame `IAU_MOON`). With `d` TDB days and `T` TDB Julian
//! centuries past J2000.0 (JD 2451545.0 TDB), in degrees:
//!
//! ```text
//! α0 = 269.9949 + 0.0031 T − 3.8787 sin E1 − 0.1204 sin E2 + 0.0700 sin E3 − 0.0172 sin E4
//!      + 0.0072 sin E6 − 0.0052 sin E10 + 0.0043 sin E13
//! δ0 = 66.5392 + 0.0130 T + 1.5419 cos E1 + 0.0239 cos E2 − 0.0278 cos E3 + 0.0068 cos E4
//!      − 0.0029 cos E6 + 0.0009 cos E7 + 0.0008 cos E10 − 0.0009 cos E13
//! W  = 38.3213 + 13.17635815 d − 1.4·10⁻¹² d² + 3.5610 sin E1 + 0.1208 sin E2 − 0.0642 sin E3
//!      + 0.0158 sin E4 + 0.0252 sin E5 − 0.0066 sin E6 − 0.0047 sin E7 − 0.0046 sin E8
//!      + 0.0028 sin E9 + 0.0052 sin E10 + 0.0040 sin E11 + 0.0019 sin E12 − 0.0044 sin E13
//! E1 = 125.045 − 0.0529921 d    E2 = 250.089 − 0.1059842 d    E3 = 260.008 + 13.0120009 d
//! E4 = 176.625 + 13.3407154 d   E5 = 357.529 + 0.9856003 d    E6 = 311.589 + 26.4057084 d
//! E7 = 134.963 + 13.0649930 d   E8 = 276.617 + 0.3287146 d    E9 = 34.226 + 1.7484877 d
//! E10 = 15.134 − 0.1589763 d    E11 = 119.743 + 0.0036096 d   E12 = 239.961 + 0.1643573 d
//! E13 = 25.053 + 12.9590088 d
//! ```
//!
//! `α0, δ0` are the ICRF right ascension and declination of the Moon's north pole, `W` the
//! angle of the prime meridian from the node of the Moon's equator on the ICRF equator. The
//! left transformation (v_Moon = T · v_ICRF) is `T = R3(W) · R1(90° − δ0) · R3(90° + α0)`, with
//! `R1, R3` frame rotations. The angular velocity of the Moon frame relative to the ICRF is
//! computed from the analytic time derivatives of `α0, δ0, W` (the 3-1-3 Euler-angle rates).
//!
//! # Accuracy
//!
//! The IAU elements approximate the lunar mean-Earth/polar-axis (ME) frame; their libration
//! series is truncated, so they follow a DE-ephemeris ME frame to about 0.005° (NAIF,
//! `moon_de440_220930.tf`: amplitude ≈ 0.0051°, ≈ 155 m on the surface, mean ≈ 0.0024° over
//! 2000–2040 for DE440). The principal-axis (PA) frame of the DE ephemerides (the frame of the
//! lunar gravity fields) differs from the ME frame by a nearly constant ≈ 0.029° (DE421: the
//! PA→ME rotation of 67.92″, 78.56″, 0.30″ about z, y, x, `moon_080317.tf`), so the IAU frame
//! is ≈ 0.03° (≈ 0.9 km on the surface) from DE421 PA. For gravity-field work at that level
//! use the DE libration angles instead. The 13 E-terms' rates are included in ω; ω is exact
//! for the model (not for the real Moon, whose physical libration the model only
//! approximates).

use crate::math::{Matrix3, Vector3};

/// Julian date of J2000.0 (TDB).
const J2000_JULIAN_DATE: f64 = 2_451_545.0;
/// Days per Julian century.
const DAYS_PER_CENTURY: f64 = 36_525.0;
/// Seconds per day.
const SECONDS_PER_DAY: f64 = 86_400.0;

/// Libration arguments E1..E13: value at J2000 (deg) and rate (deg/day), Archinal et al. 2011
/// Table 2.
const ARGUMENTS: [(f64, f64); 13] = [
    (125.045, -0.052_992_1),
    (250.089, -0.105_984_2),
    (260.008, 13.012_000_9),
    (176.625, 13.340_715_4),
    (357.529, 0.985_600_3),
    (311.589, 26.405_708_4),
    (134.963, 13.064_993_0),
    (276.617, 0.328_714_6),
    (34.226, 1.748_487_7),
    (15.134, -0.158_976_3),
    (119.743, 0.003_609_6),
    (239.961, 0.164_357_3),
    (25.053, 12.959_008_8),
];

/// α0: constant (deg) and rate (deg per Julian century).
const POLE_RIGHT_ASCENSION: (f64, f64) = (269.9949, 0.0031);
/// α0: amplitudes (deg) of sin E1..E13.
const POLE_RIGHT_ASCENSION_TERMS: [f64; 13] = [
    -3.8787, -0.1204, 0.0700, -0.0172, 0.0, 0.0072, 0.0, 0.0, 0.0, -0.0052, 0.0, 0.0, 0.0043,
];
/// δ0: constant (deg) and rate (deg per Julian century).
const POLE_DECLINATION: (f64, f64) = (66.5392, 0.0130);
/// δ0: amplitudes (deg) of cos E1..E13.
const POLE_DECLINATION_TERMS: [f64; 13] = [
    1.5419, 0.0239, -0.0278, 0.0068, 0.0, -0.0029, 0.0009, 0.0, 0.0, 0.0008, 0.0, 0.0, -0.0009,
];
/// W: constant (deg), rate (deg/day) and quadratic coefficient (deg/day²).
const PRIME_MERIDIAN: (f64, f64, f64) = (38.3213, 13.176_358_15, -1.4e-12);
/// W: amplitudes (deg) of sin E1..E13.
const PRIME_MERIDIAN_TERMS: [f64; 13] = [
    3.5610, 0.1208, -0.0642, 0.0158, 0.0252, -0.0066, -0.0047, -0.0046, 0.0028, 0.0052, 0.0040, 0.0019,
    -0.0044,
];

/// α0, δ0, W (rad; W reduced to [0, 2π)) and their rates (rad/s) at `days` TDB days past J2000.
fn angles_and_rates(days: f64) -> ([f64; 3], [f64; 3]) {
    let centuries = days / DAYS_PER_CENTURY;
    // Angles in degrees, rates in degrees per day.
    let mut right_ascension = POLE_RIGHT_ASCENSION.0 + POLE_RIGHT_ASCENSION.1 * centuries;
    let mut right_ascension_rate = POLE_RIGHT_ASCENSION.1 / DAYS_PER_CENTURY;
    let mut declination = POLE_DECLINATION.0 + POLE_DECLINATION.1 * centuries;
    let mut declination_rate = POLE_DECLINATION.1 / DAYS_PER_CENTURY;
    let (meridian_constant, meridian_rate, meridian_quadratic) = PRIME_MERIDIAN;
    // The linear part of W reduced first (exact) to keep its digits.
    let mut prime_meridian =
        (meridian_rate * days).rem_euclid(360.0) + meridian_constant + meridian_quadratic * days * days;
    let mut prime_meridian_rate = meridian_rate + 2.0 * meridian_quadratic * days;
    for (index, &(argument_at_epoch, argument_rate)) in ARGUMENTS.iter().enumerate() {
        let argument = (argument_at_epoch + argument_rate * days).to_radians();
        let (sine, cosine) = argument.sin_cos();
        // d(E)/dt in rad/day, so amplitude (deg) × rate (rad/day) is deg/day.
        let argument_rate = argument_rate.to_radians();
        right_ascension += POLE_RIGHT_ASCENSION_TERMS[index] * sine;
        right_ascension_rate += POLE_RIGHT_ASCENSION_TERMS[index] * cosine * argument_rate;
        declination += POLE_DECLINATION_TERMS[index] * cosine;
        declination_rate -= POLE_DECLINATION_TERMS[index] * sine * argument_rate;
        prime_meridian += PRIME_MERIDIAN_TERMS[index] * sine;
        prime_meridian_rate += PRIME_MERIDIAN_TERMS[index] * cosine * argument_rate;
    }
    let prime_meridian = prime_meridian.rem_euclid(360.0);
    let per_second = |degrees_per_day: f64| degrees_per_day.to_radians() / SECONDS_PER_DAY;
    (
        [
            right_ascension.to_radians(),
            declination.to_radians(),
            prime_meridian.to_radians(),
        ],
        [
            per_second(right_ascension_rate),
            per_second(declination_rate),
            per_second(prime_meridian_rate),
        ],
    )
}

/// TDB days past J2000 from a two-part Julian date, subtracting J2000 from the larger part
/// first so that no digits are lost.
fn days_past_j2000(tdb_jd1: f64, tdb_jd2: f64) -> f64 {
    if tdb_jd1.abs() >= tdb_jd2.abs() {
        (tdb_jd1 - J2000_JULIAN_DATE) + tdb_jd2
    } else {
        (tdb_jd2 - J2000_JULIAN_DATE) + tdb_jd1
    }
}

/// The Moon's pole right ascension α0, pole declination δ0 (ICRF) and prime-meridian angle W
/// (reduced to [0, 2π)), all in radians, at TDB two-part Julian date `tdb_jd1 + tdb_jd2` (IAU
/// WGCCRE 2009; see the module documentation). Non-finite input gives NaN.
pub fn moon_pole_and_prime_meridian(tdb_jd1: f64, tdb_jd2: f64) -> (f64, f64, f64) {
    let ([right_ascension, declination, prime_meridian], _) =
        angles_and_rates(days_past_j2000(tdb_jd1, tdb_jd2));
    (right_ascension, declination, prime_meridian)
}

/// Left transformation `T` from the ICRF to the Moon's IAU body-fixed frame
/// (v_Moon = T · v_ICRF, `T = R3(W) · R1(90° − δ0) · R3(90° + α0)`) and the angular velocity of
/// the Moon frame relative to the ICRF (rad/s, Moon axes), at TDB two-part Julian date
/// `tdb_jd1 + tdb_jd2` (the days past J2000 are formed without losing precision).
///
/// With φ = 90° + α0, θ = 90° − δ0: ω = (φ̇ sin θ sin W + θ̇ cos W, φ̇ sin θ cos W − θ̇ sin W,
/// Ẇ + φ̇ cos θ). No allocation; non-finite input gives non-finite output.
pub fn moon_iau_transform(tdb_jd1: f64, tdb_jd2: f64) -> (Matrix3, Vector3) {
    let (
        [right_ascension, declination, prime_meridian],
        [right_ascension_rate, declination_rate, prime_meridian_rate],
    ) = angles_and_rates(days_past_j2000(tdb_jd1, tdb_jd2));
    // Node angle φ = 90° + α0: sin φ = cos α0, cos φ = −sin α0.
    let (sine_ra, cosine_ra) = right_ascension.sin_cos();
    let (sine_node, cosine_node) = (cosine_ra, -sine_ra);
    // Inclination θ = 90° − δ0: sin θ = cos δ0, cos θ = sin δ0.
    let (sine_dec, cosine_dec) = declination.sin_cos();
    let (sine_tilt, cosine_tilt) = (cosine_dec, sine_dec);
    let (sine_w, cosine_w) = prime_meridian.sin_cos();
    let node = Matrix3::new(
        cosine_node,
        sine_node,
        0.0,
        -sine_node,
        cosine_node,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    let tilt = Matrix3::new(
        1.0,
        0.0,
        0.0,
        0.0,
        cosine_tilt,
        sine_tilt,
        0.0,
        -sine_tilt,
        cosine_tilt,
    );
    let spin = Matrix3::new(cosine_w, sine_w, 0.0, -sine_w, cosine_w, 0.0, 0.0, 0.0, 1.0);
    let transform = spin * tilt * node;
    let node_rate = right_ascension_rate;
    let tilt_rate = -declination_rate;
    let angular_velocity = Vector3::new(
        node_rate * sine_tilt * sine_w + tilt_rate * cosine_w,
        node_rate * sine_tilt * cosine_w - tilt_rate * sine_w,
        prime_meridian_rate + node_rate * cosine_tilt,
    );
    (transform, angular_velocity)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (TDB days past J2000, alpha0, delta0, W (rad, W in [0, 2pi)), ICRF -> Moon matrix),
    /// from tools/make_orientation_fixture.py.
    type MoonReference = (f64, f64, f64, f64, [[f64; 3]; 3]);
    const PYTHON_MOON: [MoonReference; 5] = [
        (
            -7305.0,
            4.681564184343565,
            1.1378728546035897,
            4.653539909344984,
            [
                [-0.08671530554525084, -0.9039286061615851, -0.4188001083416381],
                [0.9961492242245461, -0.08413021280587821, -0.02467448824337774],
                [-0.012929766472320008, -0.4193270588168758, 0.9077431568912869],
            ],
        ),
        (
            0.0,
            4.657546083023791,
            1.1456533675897982,
            0.7189929926922299,
            [
                [0.7842270520919169, 0.5578471124601639, 0.2716514860755947],
                [-0.6200619152508559, 0.7205566654668132, 0.31035675134719964],
                [-0.022608671404182493, -0.4118309009426129, 0.9109797785934293],
            ],
        ),
        (
            3652.75,
            4.7755631962407445,
            1.1709771862003668,
            4.972955485947313,
            [
                [0.313304104018778, -0.8719977745129596, -0.3761122434186854],
                [0.9493348414366022, 0.2978369536533013, 0.10028214134661517],
                [0.0245743207338877, -0.3884752634119282, 0.9211314089083604],
            ],
        ),
        (
            9131.5,
            4.709687818555467,
            1.188760224298881,
            2.0660580615413844,
            [
                [-0.47305495550650806, 0.8176949298270225, 0.3280152600198904],
                [-0.8810323461602382, -0.43862091313621565, -0.1771826729083251],
                [-0.0010070204177996345, -0.3728091955608565, 0.9279074790167094],
            ],
        ),
        (
            14610.0,
            4.646117855114144,
            1.1699068545676385,
            5.382661131465239,
            [
                [0.5720547105837084, -0.7610737698623647, -0.3058106030314808],
                [0.819808252439748, 0.5187960000245361, 0.24241522144912434],
                [-0.025842548842481546, -0.38938082539594815, 0.9207142528946177],
            ],
        ),
    ];

    /// CSPICE `sxform('IAU_MOON', 'J2000', et)` rotation block at et = 14610 TDB days past J2000
    /// with the pck00011.tpc Moon constants (the same as pck00010 / WGCCRE 2009), as quoted in
    /// a public Rust SPICE reader's test (found with a code search; the repository was not
    /// identified). It maps Moon axes to J2000, so it is our T transposed (J2000 = ICRF in
    /// SPICE).
    const CSPICE_MOON_TO_J2000_14610: [[f64; 3]; 3] = [
        [
            5.720_547_105_837_333e-1,
            8.198_082_524_397_307e-1,
            -2.584_254_884_248_154_6e-2,
        ],
        [
            -7.610_737_698_623_49e-1,
            5.187_960_000_245_592e-1,
            -3.893_808_253_959_481_5e-1,
        ],
        [
            -3.058_106_030_314_734_5e-1,
            2.424_152_214_491_336e-1,
            9.207_142_528_946_177e-1,
        ],
    ];

    /// ICRF → MOON_PA_DE421 (`spiceypy.pxform('J2000', 'MOON_PA', …)` with moon_080317.tf and
    /// moon_pa_de421_1900-2050.bpc), from skyfield's tests (skyfield/tests/
    /// test_planetarylib.py): (TDB days past J2000, matrix).
    const DE421_PRINCIPAL_AXES: [(f64, [[f64; 3]; 3]); 2] = [
        (
            -11_150.0,
            [
                [
                    0.999_415_089_738_026_4,
                    0.032_310_270_603_926_7,
                    0.011_203_785_852_719_9,
                ],
                [
                    -0.034_157_426_811_763_4,
                    0.927_264_268_594_478_2,
                    0.372_846_143_042_336_4,
                ],
                [
                    0.001_657_889_481_116_8,
                    -0.373_010_754_002_412_7,
                    0.927_825_537_911_637_8,
                ],
            ],
        ),
        (
            0.0,
            [
                [
                    0.784_044_740_696_136_2,
                    0.558_235_994_489_381_1,
                    0.271_378_737_271_696_4,
                ],
                [
                    -0.620_303_293_974_500_2,
                    0.720_395_721_935_179_9,
                    0.310_248_009_343_937_5,
                ],
                [
                    -0.022_308_475_320_237_5,
                    -0.411_585_444_681_833_7,
                    0.911_098_103_200_167_8,
                ],
            ],
        ),
    ];

    fn matrix(rows: &[[f64; 3]; 3]) -> Matrix3 {
        Matrix3::new(
            rows[0][0], rows[0][1], rows[0][2], rows[1][0], rows[1][1], rows[1][2], rows[2][0], rows[2][1],
            rows[2][2],
        )
    }

    /// Rotation angle (rad) of `a · bᵀ` (atan2 of the skew part and the trace: precise for
    /// small angles too).
    fn angle_between(a: &Matrix3, b: &Matrix3) -> f64 {
        let relative = a * b.transpose();
        let skew = relative - relative.transpose();
        let sine = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]).norm() / 2.0;
        sine.atan2((relative.trace() - 1.0) / 2.0)
    }

    /// Epochs 1980–2040 (TDB days past J2000) used by several tests.
    const DAYS: [f64; 6] = [-7305.0, -11_150.0, 0.0, 3652.75, 9131.5, 14_610.0];

    /// T is a proper rotation: |T Tᵀ − I| below 1e-14 (three products of exact-up-to-rounding
    /// rotations: a few ε = 2.2e-16 per element) and det T = 1.
    #[test]
    fn transform_is_orthonormal() {
        for days in DAYS {
            let (transform, _) = moon_iau_transform(J2000_JULIAN_DATE, days);
            let deviation = (transform * transform.transpose() - Matrix3::identity())
                .abs()
                .max();
            assert!(deviation < 1e-14, "{days}: {deviation:e}");
            assert!((transform.determinant() - 1.0).abs() < 1e-14);
        }
    }

    /// ω against the centred difference of T (Ṫ = −[ω×] T) with h = 100 s: truncation
    /// h² |ω|³ / 6 ≈ 3e-14 rad/s (|ω| = 2.66e-6 rad/s; the libration terms add far less),
    /// rounding of T (≈ 5e-13 in W at 40 years) / 2h ≈ 3e-15 rad/s: tolerance 1e-13 rad/s
    /// (4e-8 of |ω|).
    #[test]
    fn angular_velocity_matches_finite_differences() {
        let step = 100.0;
        for days in DAYS {
            let (transform, angular_velocity) = moon_iau_transform(J2000_JULIAN_DATE, days);
            let later = moon_iau_transform(J2000_JULIAN_DATE, days + step / SECONDS_PER_DAY).0;
            let earlier = moon_iau_transform(J2000_JULIAN_DATE, days - step / SECONDS_PER_DAY).0;
            let skew = -(later - earlier) / (2.0 * step) * transform.transpose();
            let measured = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
            let error = (measured - angular_velocity).norm();
            assert!(error < 1e-13, "{days}: {error:e} rad/s");
        }
    }

    /// W advances by 13.17635815°/day plus the rates of its periodic terms, whose sum is at
    /// most Σ|wᵢ Ėᵢ| ≈ 0.027°/day (Ėᵢ in rad/day; the E3 term alone 0.0146°/day): over one
    /// day and as |ω| (the pole rates add < 1e-3°/day) it stays within 13.17635815 ± 0.03°.
    #[test]
    fn rotation_rate_is_13_176_degrees_per_day() {
        let bound: f64 = ARGUMENTS
            .iter()
            .zip(PRIME_MERIDIAN_TERMS)
            .map(|(&(_, rate), amplitude)| (amplitude * rate.to_radians()).abs())
            .sum();
        assert!(bound < 0.03, "{bound}");
        for days in DAYS {
            let (_, _, w0) = moon_pole_and_prime_meridian(J2000_JULIAN_DATE, days);
            let (_, _, w1) = moon_pole_and_prime_meridian(J2000_JULIAN_DATE, days + 1.0);
            let advance = (w1 - w0).to_degrees().rem_euclid(360.0);
            assert!((advance - 13.176_358_15).abs() < 0.03, "{days}: {advance}°/day");
            let (_, angular_velocity) = moon_iau_transform(J2000_JULIAN_DATE, days);
            let degrees_per_day = angular_velocity.norm().to_degrees() * SECONDS_PER_DAY;
            assert!(
                (degrees_per_day - 13.176_358_15).abs() < 0.03,
                "{days}: {degrees_per_day}"
            );
            assert!((0.0..std::f64::consts::TAU).contains(&w0));
        }
    }

    /// The pole: δ0 = 66.5392° + 0.013° T ± Σ|δᵢ| (1.605°), α0 = 269.9949° ± Σ|αᵢ| (4.16°);
    /// the Moon's z axis in ICRF (third row of T) is the pole unit vector (to a few ε).
    #[test]
    fn pole_points_to_alpha0_delta0() {
        for days in DAYS {
            let (right_ascension, declination, _) = moon_pole_and_prime_meridian(J2000_JULIAN_DATE, days);
            let declination_degrees = declination.to_degrees();
            assert!(
                (declination_degrees - 66.5392).abs() < 1.61,
                "{declination_degrees}"
            );
            assert!((right_ascension.to_degrees() - 269.9949).abs() < 4.17);
            let (transform, _) = moon_iau_transform(J2000_JULIAN_DATE, days);
            let pole = Vector3::new(
                declination.cos() * right_ascension.cos(),
                declination.cos() * right_ascension.sin(),
                declination.sin(),
            );
            assert!((transform.row(2).transpose() - pole).norm() < 1e-15);
        }
    }

    /// Against the separate Python evaluation of tools/make_orientation_fixture.py (century
    /// rates for the arguments, its own matrices): angles and matrix to 1e-12 (W ≈ 3400 rad
    /// at 40 years carries ≈ 5e-13 rad of rounding in either code). The two-part date split
    /// does not matter.
    #[test]
    fn matches_independent_python_evaluation() {
        for (days, right_ascension, declination, prime_meridian, expected) in &PYTHON_MOON {
            let (a, d, w) = moon_pole_and_prime_meridian(J2000_JULIAN_DATE, *days);
            assert!((a - right_ascension).abs() < 1e-12, "{days}");
            assert!((d - declination).abs() < 1e-12, "{days}");
            let w_difference = (w - prime_meridian + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(w_difference.abs() < 1e-12, "{days}: {w_difference:e}");
            for (jd1, jd2) in [(J2000_JULIAN_DATE, *days), (J2000_JULIAN_DATE + days, 0.0)] {
                let (transform, _) = moon_iau_transform(jd1, jd2);
                let difference = (transform - matrix(expected)).abs().max();
                assert!(difference < 1e-12, "{days}: {difference:e}");
            }
        }
    }

    /// Against CSPICE's IAU_MOON at 2040-01-01 12:00 TDB: 1e-12 per element (the rounding of
    /// W ≈ 3360 rad, ≈ 5e-13, in either code).
    #[test]
    fn matches_cspice_iau_moon() {
        let (transform, _) = moon_iau_transform(J2000_JULIAN_DATE, 14_610.0);
        let difference = (transform.transpose() - matrix(&CSPICE_MOON_TO_J2000_14610))
            .abs()
            .max();
        assert!(difference < 1e-12, "{difference:e}");
    }

    /// The model's accuracy against the DE421 frames (module documentation): the IAU frame
    /// is 0.02°–0.035° from MOON_PA_DE421 (the ≈ 104″ = 0.029° PA→ME rotation plus ≤ 0.005°
    /// IAU-vs-ME); and the example vector of NAIF's moon_080317.tf, at et = 259056665.1855896 s,
    /// points within 0.006° of its MOON_ME_DE421 coordinates (IAU vs ME ≤ 0.0051°, NAIF) but
    /// ≈ 0.03° from its MOON_PA_DE421 ones (coordinates from skyfield's tests).
    #[test]
    fn within_stated_accuracy_of_de421_frames() {
        for (days, principal_axes) in &DE421_PRINCIPAL_AXES {
            let (transform, _) = moon_iau_transform(J2000_JULIAN_DATE, *days);
            let angle = angle_between(&transform, &matrix(principal_axes)).to_degrees();
            assert!((0.02..0.035).contains(&angle), "{days}: {angle}°");
        }
        let days = 259_056_665.185_589_6 / SECONDS_PER_DAY;
        let (transform, _) = moon_iau_transform(J2000_JULIAN_DATE, days);
        let icrf = Vector3::new(
            2.479_827_337_107_166e5,
            -2.618_999_668_365_149_4e5,
            -1.245_583_087_609_74e5,
        );
        let mean_earth = Vector3::new(379_892.825, 33_510.118, -12_661.527_8);
        let principal_axes = Vector3::new(379_908.634, 33_385.003, -12_516.885_9);
        let ours = transform * icrf;
        let to_mean_earth = ours.angle(&mean_earth).to_degrees();
        let to_principal_axes = ours.angle(&principal_axes).to_degrees();
        assert!(to_mean_earth < 0.006, "{to_mean_earth}°");
        assert!((0.02..0.035).contains(&to_principal_axes), "{to_principal_axes}°");
    }
}
