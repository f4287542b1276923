//! Atmospheric density models for drag.
//!
//! [`Atmosphere::Exponential`] is the piecewise exponential atmosphere of Vallado,
//! *Fundamentals of Astrodynamics and Applications* (4th ed., 2013), Table 8-4: for the band
//! with the largest base altitude `h₀ ≤ h`, `ρ = ρ₀ exp(−(h − h₀)/H)` with `h` the height
//! above the planet's reference ellipsoid. The table is continuous at the band edges to its
//! printed digits (e.g. 2.418e-11 · exp(−50/53.628) = 9.518e-12 kg/m³ at 350 km). Below 0 m
//! the first band is used; above 1000 km the last band's exponential continues (Vallado
//! gives the table to 1000 km). It is written here because it is a table of 28 rows; no
//! crate offers it.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// An atmosphere: density as a function of the height above the reference ellipsoid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Atmosphere {
    /// Vallado's exponential atmosphere (Table 8-4), static (no solar or diurnal variation).
    Exponential,
}

/// Vallado Table 8-4: base altitude (km), nominal density at the base (kg/m³), scale
/// height (km).
const VALLADO_TABLE_8_4: [(f64, f64, f64); 28] = [
    (0.0, 1.225, 7.249),
    (25.0, 3.899e-2, 6.349),
    (30.0, 1.774e-2, 6.682),
    (40.0, 3.972e-3, 7.554),
    (50.0, 1.057e-3, 8.382),
    (60.0, 3.206e-4, 7.714),
    (70.0, 8.770e-5, 6.549),
    (80.0, 1.905e-5, 5.799),
    (90.0, 3.396e-6, 5.382),
    (100.0, 5.297e-7, 5.877),
    (110.0, 9.661e-8, 7.263),
    (120.0, 2.438e-8, 9.473),
    (130.0, 8.484e-9, 12.636),
    (140.0, 3.845e-9, 16.149),
    (150.0, 2.070e-9, 22.523),
    (180.0, 5.464e-10, 29.740),
    (200.0, 2.789e-10, 37.105),
    (250.0, 7.248e-11, 45.546),
    (300.0, 2.418e-11, 53.628),
    (350.0, 9.518e-12, 53.298),
    (400.0, 3.725e-12, 58.515),
    (450.0, 1.585e-12, 60.828),
    (500.0, 6.967e-13, 63.822),
    (600.0, 1.454e-13, 71.835),
    (700.0, 3.614e-14, 88.667),
    (800.0, 1.170e-14, 124.64),
    (900.0, 5.245e-15, 181.05),
    (1000.0, 3.019e-15, 268.00),
];

impl Atmosphere {
    /// `"exponential"`.
    pub fn name(self) -> &'static str {
        match self {
            Atmosphere::Exponential => "exponential",
        }
    }

    /// Parses [`Self::name`].
    pub fn from_name(name: &str) -> Result<Self> {
        match name.trim() {
            "exponential" => Ok(Atmosphere::Exponential),
            other => Err(Error::UnknownChoice {
                kind: "atmosphere",
                name: other.into(),
                expected: "\"exponential\"".into(),
            }),
        }
    }

    /// Density (kg/m³) at `height` (m above the reference ellipsoid; finite).
    pub fn density(self, height: f64) -> f64 {
        match self {
            Atmosphere::Exponential => {
                let h_km = height / 1000.0;
                let band = VALLADO_TABLE_8_4
                    .iter()
                    .rev()
                    .find(|(base, _, _)| *base <= h_km)
                    .unwrap_or(&VALLADO_TABLE_8_4[0]);
                let (base, rho0, scale) = *band;
                rho0 * (-(h_km - base) / scale).exp()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table is continuous at its band edges to the printed 4 digits (a typo in a row
    /// would show as a jump): the density of each band carried to the next base agrees with
    /// the next band's ρ₀ to 0.5 % (four significant digits of ρ₀ and H, compounded).
    #[test]
    fn bands_meet() {
        for w in VALLADO_TABLE_8_4.windows(2) {
            let (b0, r0, h0) = w[0];
            let (b1, r1, _) = w[1];
            let carried = r0 * (-(b1 - b0) / h0).exp();
            assert!(
                (carried / r1 - 1.0).abs() < 5e-3,
                "{b0} km → {b1} km: {carried} vs {r1}"
            );
        }
    }

    #[test]
    fn values_at_the_bases_and_between() {
        let a = Atmosphere::Exponential;
        assert_eq!(a.density(400e3), 3.725e-12);
        assert_eq!(a.density(0.0), 1.225);
        let mid = a.density(425e3);
        assert!((mid - 3.725e-12 * (-25.0f64 / 58.515).exp()).abs() <= 1e-27);
        assert!(a.density(2000e3) < a.density(1000e3));
        assert_eq!(Atmosphere::from_name("exponential").unwrap(), a);
        assert!(Atmosphere::from_name("msis").is_err());
    }
}
