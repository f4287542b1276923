//! Butcher tableaux of the explicit Runge–Kutta methods.
//!
//! A tableau `(A, b, c)` defines the `s`-stage explicit method
//! `kᵢ = f(t + cᵢh, y + h Σⱼ<ᵢ aᵢⱼ kⱼ)`, `y₁ = y + h Σᵢ bᵢ kᵢ`
//! (Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., §II.1).
//! Row `i` of `a` holds `aᵢ₀ … aᵢ,ᵢ₋₁`. Every coefficient is written as the exact rational
//! of the source, evaluated by the compiler (one correctly rounded division each).
//!
//! The unit tests check every order condition `Σ bᵢ Φᵢ(τ) = 1/γ(τ)` over all rooted trees
//! `τ` up to the claimed order (Butcher's order conditions, HNW I, §II.2), and that some
//! condition of the next order fails, so a mistyped coefficient cannot pass unnoticed.

/// An explicit Runge–Kutta tableau (see the module documentation).
#[derive(Debug)]
pub(crate) struct Tableau {
    /// The strictly lower-triangular matrix `A`, row `i` of length `i`.
    pub a: &'static [&'static [f64]],
    /// The weights `b` of the propagated solution.
    pub b: &'static [f64],
    /// The nodes `c` (fractions of the step at which the stages are evaluated).
    pub c: &'static [f64],
}

impl Tableau {
    /// Number of stages `s`.
    pub const fn stages(&self) -> usize {
        self.b.len()
    }
}

/// Forward Euler: one stage, order 1.
pub(crate) const EULER: Tableau = Tableau {
    a: &[&[]],
    b: &[1.0],
    c: &[0.0],
};

/// Heun's method / explicit trapezoidal rule (HNW I, §II.1, the two-stage family with
/// `c₂ = 1`): order 2.
pub(crate) const HEUN: Tableau = Tableau {
    a: &[&[], &[1.0]],
    b: &[0.5, 0.5],
    c: &[0.0, 1.0],
};

/// Explicit midpoint rule (Runge 1895; HNW I, §II.1, the two-stage family with `c₂ = ½`):
/// order 2.
pub(crate) const MIDPOINT: Tableau = Tableau {
    a: &[&[], &[0.5]],
    b: &[0.0, 1.0],
    c: &[0.0, 0.5],
};

/// The classical Runge–Kutta method (Kutta 1901; HNW I, §II.1): order 4.
pub(crate) const RK4: Tableau = Tableau {
    a: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    b: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
    c: &[0.0, 0.5, 0.5, 1.0],
};

/// Fehlberg's RK4(5) pair, E. Fehlberg, "Low-order classical Runge–Kutta formulas with
/// stepsize control and their application to some heat transfer problems", NASA TR R-315
/// (1969) (also HNW I, §II.5). The weights are those of the **fifth-order**
/// solution: at fixed step the more accurate solution is propagated (local extrapolation),
/// so the method is of order 5. The fourth-order weights (used only for step control, which
/// this fixed-step integrator does not do) are [`RKF45_B4`].
pub(crate) const RKF45: Tableau = Tableau {
    a: &[
        &[],
        &[1.0 / 4.0],
        &[3.0 / 32.0, 9.0 / 32.0],
        &[1932.0 / 2197.0, -7200.0 / 2197.0, 7296.0 / 2197.0],
        &[439.0 / 216.0, -8.0, 3680.0 / 513.0, -845.0 / 4104.0],
        &[-8.0 / 27.0, 2.0, -3544.0 / 2565.0, 1859.0 / 4104.0, -11.0 / 40.0],
    ],
    b: &[
        16.0 / 135.0,
        0.0,
        6656.0 / 12825.0,
        28561.0 / 56430.0,
        -9.0 / 50.0,
        2.0 / 55.0,
    ],
    c: &[0.0, 1.0 / 4.0, 3.0 / 8.0, 12.0 / 13.0, 1.0, 1.0 / 2.0],
};

/// The embedded fourth-order weights of Fehlberg's 4(5) pair (NASA TR R-315), not
/// propagated; kept to check the pair's order conditions.
#[cfg(test)]
pub(crate) const RKF45_B4: &[f64] = &[
    25.0 / 216.0,
    0.0,
    1408.0 / 2565.0,
    2197.0 / 4104.0,
    -1.0 / 5.0,
    0.0,
];

/// Fehlberg's RK7(8) pair, E. Fehlberg, "Classical fifth-, sixth-, seventh-, and
/// eighth-order Runge–Kutta formulas with stepsize control", NASA TR R-287 (1968)
/// (also HNW I, §II.5, "RKF7(8)"): 13 stages. The weights are those of the
/// **eighth-order** solution (local extrapolation at fixed step), so the method is of
/// order 8. The seventh-order weights are [`RKF78_B7`].
pub(crate) const RKF78: Tableau = Tableau {
    a: &[
        &[],
        &[2.0 / 27.0],
        &[1.0 / 36.0, 1.0 / 12.0],
        &[1.0 / 24.0, 0.0, 1.0 / 8.0],
        &[5.0 / 12.0, 0.0, -25.0 / 16.0, 25.0 / 16.0],
        &[1.0 / 20.0, 0.0, 0.0, 1.0 / 4.0, 1.0 / 5.0],
        &[-25.0 / 108.0, 0.0, 0.0, 125.0 / 108.0, -65.0 / 27.0, 125.0 / 54.0],
        &[
            31.0 / 300.0,
            0.0,
            0.0,
            0.0,
            61.0 / 225.0,
            -2.0 / 9.0,
            13.0 / 900.0,
        ],
        &[
            2.0,
            0.0,
            0.0,
            -53.0 / 6.0,
            704.0 / 45.0,
            -107.0 / 9.0,
            67.0 / 90.0,
            3.0,
        ],
        &[
            -91.0 / 108.0,
            0.0,
            0.0,
            23.0 / 108.0,
            -976.0 / 135.0,
            311.0 / 54.0,
            -19.0 / 60.0,
            17.0 / 6.0,
            -1.0 / 12.0,
        ],
        &[
            2383.0 / 4100.0,
            0.0,
            0.0,
            -341.0 / 164.0,
            4496.0 / 1025.0,
            -301.0 / 82.0,
            2133.0 / 4100.0,
            45.0 / 82.0,
            45.0 / 164.0,
            18.0 / 41.0,
        ],
        &[
            3.0 / 205.0,
            0.0,
            0.0,
            0.0,
            0.0,
            -6.0 / 41.0,
            -3.0 / 205.0,
            -3.0 / 41.0,
            3.0 / 41.0,
            6.0 / 41.0,
            0.0,
        ],
        &[
            -1777.0 / 4100.0,
            0.0,
            0.0,
            -341.0 / 164.0,
            4496.0 / 1025.0,
            -289.0 / 82.0,
            2193.0 / 4100.0,
            51.0 / 82.0,
            33.0 / 164.0,
            12.0 / 41.0,
            0.0,
            1.0,
        ],
    ],
    b: &[
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        34.0 / 105.0,
        9.0 / 35.0,
        9.0 / 35.0,
        9.0 / 280.0,
        9.0 / 280.0,
        0.0,
        41.0 / 840.0,
        41.0 / 840.0,
    ],
    c: &[
        0.0,
        2.0 / 27.0,
        1.0 / 9.0,
        1.0 / 6.0,
        5.0 / 12.0,
        1.0 / 2.0,
        5.0 / 6.0,
        1.0 / 6.0,
        2.0 / 3.0,
        1.0 / 3.0,
        1.0,
        0.0,
        1.0,
    ],
};

/// The embedded seventh-order weights of Fehlberg's 7(8) pair (NASA TR R-287), not
/// propagated; kept to check the pair's order conditions.
#[cfg(test)]
pub(crate) const RKF78_B7: &[f64] = &[
    41.0 / 840.0,
    0.0,
    0.0,
    0.0,
    0.0,
    34.0 / 105.0,
    9.0 / 35.0,
    9.0 / 35.0,
    9.0 / 280.0,
    9.0 / 280.0,
    41.0 / 840.0,
    0.0,
    0.0,
];

#[cfg(test)]
mod tests {
    use super::*;

    /// A rooted tree, as the list of the subtrees hanging from its root.
    #[derive(Debug, Clone)]
    struct Tree {
        children: Vec<Tree>,
    }

    impl Tree {
        fn order(&self) -> usize {
            1 + self.children.iter().map(Tree::order).sum::<usize>()
        }

        /// The density γ(τ) = |τ| Π γ(children) (HNW I, §II.2).
        fn gamma(&self) -> f64 {
            self.order() as f64 * self.children.iter().map(Tree::gamma).product::<f64>()
        }

        /// The elementary weight vector Φᵢ(τ) = Πᵤ (Σⱼ aᵢⱼ Φⱼ(u)) over the children u
        /// (HNW I, §II.2).
        fn phi(&self, tab: &Tableau) -> Vec<f64> {
            let s = tab.stages();
            let mut out = vec![1.0; s];
            for child in &self.children {
                let pc = child.phi(tab);
                for (i, o) in out.iter_mut().enumerate() {
                    *o *= tab.a[i].iter().zip(&pc).map(|(a, p)| a * p).sum::<f64>();
                }
            }
            out
        }
    }

    /// All rooted trees of order 1..=max_order, each exactly once: a tree of order n is a
    /// root with a multiset of smaller trees of total order n − 1, chosen in non-increasing
    /// index order so that each multiset appears once.
    fn trees_up_to(max_order: usize) -> Vec<Tree> {
        fn choose(
            pool: &[Tree],
            remaining: usize,
            max_index: usize,
            current: &mut Vec<Tree>,
            out: &mut Vec<Tree>,
        ) {
            if remaining == 0 {
                out.push(Tree {
                    children: current.clone(),
                });
                return;
            }
            for idx in (0..=max_index.min(pool.len().saturating_sub(1))).rev() {
                let o = pool[idx].order();
                if o <= remaining {
                    current.push(pool[idx].clone());
                    choose(pool, remaining - o, idx, current, out);
                    current.pop();
                }
            }
        }
        let mut all: Vec<Tree> = Vec::new();
        for n in 1..=max_order {
            let mut new = Vec::new();
            if n == 1 {
                new.push(Tree { children: vec![] });
            } else {
                choose(&all, n - 1, all.len() - 1, &mut Vec::new(), &mut new);
            }
            all.extend(new);
        }
        all
    }

    /// Largest |Σ bᵢ Φᵢ(τ) − 1/γ(τ)| over the trees of exactly order `n`.
    fn worst_residual(tab: &Tableau, b: &[f64], trees: &[Tree], n: usize) -> f64 {
        trees
            .iter()
            .filter(|t| t.order() == n)
            .map(|t| {
                let phi = t.phi(tab);
                let sum: f64 = b.iter().zip(&phi).map(|(b, p)| b * p).sum();
                (sum - 1.0 / t.gamma()).abs()
            })
            .fold(0.0, f64::max)
    }

    /// Residual tolerance: the conditions are sums of at most 13 products of coefficients of
    /// magnitude ≤ 16 nested ≤ 8 deep, evaluated in f64; their round-off stays below 1e-12,
    /// while a single mistyped digit in a coefficient gives residuals ≥ 1e-6.
    const TOL: f64 = 1e-12;

    /// Checks the row-sum condition cᵢ = Σⱼ aᵢⱼ, every condition up to `order`, and that
    /// some condition of order `order + 1` fails (by far more than round-off).
    fn assert_order(name: &str, tab: &Tableau, b: &[f64], order: usize) {
        assert_eq!(tab.a.len(), tab.stages(), "{name}: rows of A");
        assert_eq!(tab.c.len(), tab.stages(), "{name}: nodes");
        for (i, row) in tab.a.iter().enumerate() {
            assert_eq!(row.len(), i, "{name}: row {i} of A");
            let sum: f64 = row.iter().sum();
            assert!(
                (sum - tab.c[i]).abs() < TOL,
                "{name}: row {i} sums to {sum}, c = {}",
                tab.c[i]
            );
        }
        let trees = trees_up_to(order + 1);
        for n in 1..=order {
            let r = worst_residual(tab, b, &trees, n);
            assert!(r < TOL, "{name}: order-{n} condition residual {r:e}");
        }
        let r = worst_residual(tab, b, &trees, order + 1);
        assert!(
            r > 1e-6,
            "{name}: unexpectedly satisfies the order-{} conditions ({r:e})",
            order + 1
        );
    }

    /// The number of rooted trees of each order is OEIS A000081: 1, 1, 2, 4, 9, 20, 48, 115, 286.
    #[test]
    fn tree_generator_counts_match_a000081() {
        let trees = trees_up_to(9);
        let counts: Vec<usize> = (1..=9)
            .map(|n| trees.iter().filter(|t| t.order() == n).count())
            .collect();
        assert_eq!(counts, [1, 1, 2, 4, 9, 20, 48, 115, 286]);
    }

    #[test]
    fn low_order_methods_have_their_order() {
        assert_order("euler", &EULER, EULER.b, 1);
        assert_order("heun", &HEUN, HEUN.b, 2);
        assert_order("midpoint", &MIDPOINT, MIDPOINT.b, 2);
        assert_order("rk4", &RK4, RK4.b, 4);
    }

    #[test]
    fn fehlberg_45_pair_has_orders_5_and_4() {
        assert_order("rkf45 (5th-order weights)", &RKF45, RKF45.b, 5);
        assert_order("rkf45 (4th-order weights)", &RKF45, RKF45_B4, 4);
    }

    #[test]
    fn fehlberg_78_pair_has_orders_8_and_7() {
        assert_order("rkf78 (8th-order weights)", &RKF78, RKF78.b, 8);
        assert_order("rkf78 (7th-order weights)", &RKF78, RKF78_B7, 7);
    }
}
