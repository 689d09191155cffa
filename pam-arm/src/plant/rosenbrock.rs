//! The linearly implicit part of the plant's integrator: the Rosenbrock-W method ROS34PW2 of Rang &
//! Angermann (2005), for the steps that start with a joint in an end stop (README "Integrator").
//!
//! A Rosenbrock-W method solves, per stage, a linear system with W = I/(hγ) − T, T an approximation of
//! the Jacobian ∂f/∂y; its order conditions hold for *any* T (the "W" property), so a Jacobian taken by
//! finite differences at one state and kept over many steps changes the stability, never the order.
//! ROS34PW2: 4 stages, order 3, embedded order 2, L-stable, stiffly accurate, γ = 0.4358665215084590.
//! Time enters as the stages' abscissae c_i = Σ_j α_ij with T's time column zero (allowed by the W
//! property, so no ∂f/∂t is needed).
//!
//! Written in the transformed variables uᵢ = Σ_{j≤i} Γᵢⱼ kⱼ (Hairer & Wanner II, IV.7 (7.25)):
//! (I/(hγ) − T) uᵢ = f(tᵢ, y + Σ_{j<i} aᵢⱼ uⱼ) + Σ_{j<i} (cᵢⱼ/h) uⱼ, y₁ = y + Σ mⱼ uⱼ, with a = αΓ⁻¹,
//! c = −Γ⁻¹ (strictly lower part) and m = bᵀΓ⁻¹: no product with T per stage.

// The digits as published (more than f64 holds; the compiler rounds them).
#![allow(clippy::excessive_precision)]

/// ROS34PW2 as published (Rang & Angermann, BIT 45 (2005) 761-787; the digits of PETSc's `TSROSWRA34PW2`): α, Γ (lower triangular,
/// diagonal γ), b and the embedded b̂.
pub(super) const GAMMA: f64 = 4.358_665_215_084_590e-1;
pub(super) const ALPHA: [[f64; 4]; 4] = [
    [0.0, 0.0, 0.0, 0.0],
    [8.717_330_430_169_180_1e-1, 0.0, 0.0, 0.0],
    [
        8.445_706_001_536_942_3e-1,
        -1.129_906_423_648_418_5e-1,
        0.0,
        0.0,
    ],
    [0.0, 0.0, 1.0, 0.0],
];
pub(super) const GAMMA_TABLE: [[f64; 4]; 4] = [
    [GAMMA, 0.0, 0.0, 0.0],
    [-8.717_330_430_169_180_1e-1, GAMMA, 0.0, 0.0],
    [
        -9.033_805_701_304_408_2e-1,
        5.418_067_238_809_532_6e-2,
        GAMMA,
        0.0,
    ],
    [
        2.421_238_070_609_534_6e-1,
        -1.223_250_583_904_514_7,
        5.452_602_553_351_021_4e-1,
        GAMMA,
    ],
];
pub(super) const B: [f64; 4] = [
    2.421_238_070_609_534_6e-1,
    -1.223_250_583_904_514_7,
    1.545_260_255_335_102_0,
    GAMMA,
];
pub(super) const B_HAT: [f64; 4] = [
    3.781_090_314_581_936_9e-1,
    -9.604_229_221_242_317_8e-2,
    0.5,
    2.179_332_607_542_295_0e-1,
];

/// The coefficients in the transformed variables, computed from the published ones (the same operations
/// every time, so the same bits).
#[derive(Clone, Copy, Debug)]
pub(super) struct Transformed {
    /// aᵢⱼ = (αΓ⁻¹)ᵢⱼ.
    a: [[f64; 4]; 4],
    /// cᵢⱼ = −(Γ⁻¹)ᵢⱼ, j < i.
    c: [[f64; 4]; 4],
    /// m = bᵀΓ⁻¹.
    m: [f64; 4],
    /// (b − b̂)ᵀΓ⁻¹: the error estimate y₁ − ŷ₁ = Σ eⱼ uⱼ.
    e: [f64; 4],
    /// cᵢ = Σⱼ αᵢⱼ.
    time: [f64; 4],
}

impl Transformed {
    #[allow(clippy::needless_range_loop)]
    pub fn new() -> Self {
        // Γ⁻¹ by forward substitution (Γ lower triangular).
        let mut inverse = [[0.0; 4]; 4];
        for col in 0..4 {
            for row in col..4 {
                let mut sum = if row == col { 1.0 } else { 0.0 };
                for k in col..row {
                    sum -= GAMMA_TABLE[row][k] * inverse[k][col];
                }
                inverse[row][col] = sum / GAMMA_TABLE[row][row];
            }
        }
        let mut a = [[0.0; 4]; 4];
        let mut c = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..i {
                a[i][j] = (j..i).map(|k| ALPHA[i][k] * inverse[k][j]).sum();
                c[i][j] = -inverse[i][j];
            }
        }
        let m = std::array::from_fn(|j| (j..4).map(|k| B[k] * inverse[k][j]).sum());
        let e = std::array::from_fn(|j| (j..4).map(|k| (B[k] - B_HAT[k]) * inverse[k][j]).sum());
        let time = std::array::from_fn(|i| ALPHA[i].iter().sum());
        Self { a, c, m, e, time }
    }
}

/// W⁻¹ for W = I/(hγ) − T, restricted to its *active* components: those whose row or column of T is
/// not all zero. An inactive component k has W's row and column eₖ/(hγ) (e.g. the Bouc-Wen states with
/// the hysteresis off), so its stage value is hγ times its right-hand side. The inverse comes from an LU
/// factorization with partial pivoting, once per Jacobian and step size; each of the four solves of a
/// step is then one matrix-vector product, column by column (independent lanes, no reduction: the
/// compiler vectorizes it, and the order of the additions is fixed).
#[derive(Clone, Debug)]
pub(super) struct Factors<const D: usize> {
    /// The step h the factors are for.
    pub step_s: f64,
    active: [usize; D],
    n: usize,
    /// Column s of W⁻¹ (active block, n × n in the top-left corner) is `inverse_columns[s]`.
    inverse_columns: [[f64; D]; D],
    h_gamma: f64,
}

impl<const D: usize> Factors<D> {
    /// W⁻¹ for step `h`, or None if a pivot is zero or not finite.
    #[allow(clippy::needless_range_loop)]
    pub fn new(jacobian: &[[f64; D]; D], h: f64) -> Option<Self> {
        let h_gamma = h * GAMMA;
        let mut active = [0; D];
        let mut n = 0;
        for k in 0..D {
            if (0..D).any(|j| jacobian[k][j] != 0.0 || jacobian[j][k] != 0.0) {
                active[n] = k;
                n += 1;
            }
        }
        let mut lu = [[0.0; D]; D];
        let diagonal = 1.0 / h_gamma;
        for r in 0..n {
            for s in 0..n {
                let value = -jacobian[active[r]][active[s]];
                lu[r][s] = if r == s { diagonal + value } else { value };
            }
        }
        let mut pivot = [0; D];
        for col in 0..n {
            // Partial pivoting: the first row with the largest magnitude (deterministic).
            let mut best = col;
            for r in col + 1..n {
                if lu[r][col].abs() > lu[best][col].abs() {
                    best = r;
                }
            }
            pivot[col] = best;
            if best != col {
                lu.swap(best, col);
            }
            let p = lu[col][col];
            if !(p.is_finite() && p != 0.0) {
                return None;
            }
            let inverse = 1.0 / p;
            for r in col + 1..n {
                let factor = lu[r][col] * inverse;
                lu[r][col] = factor;
                if factor != 0.0 {
                    for s in col + 1..n {
                        lu[r][s] -= factor * lu[col][s];
                    }
                }
            }
        }
        // W⁻¹ column by column: solve L U x = P e_s.
        let mut inverse_columns = [[0.0; D]; D];
        for (s, column) in inverse_columns.iter_mut().enumerate().take(n) {
            let mut z = [0.0; D];
            z[s] = 1.0;
            for col in 0..n {
                z.swap(col, pivot[col]);
            }
            for r in 0..n {
                let mut sum = z[r];
                for q in 0..r {
                    sum -= lu[r][q] * z[q];
                }
                z[r] = sum;
            }
            for r in (0..n).rev() {
                let mut sum = z[r];
                for q in r + 1..n {
                    sum -= lu[r][q] * z[q];
                }
                z[r] = sum / lu[r][r];
            }
            *column = z;
        }
        if inverse_columns.iter().flatten().any(|v| !v.is_finite()) {
            return None;
        }
        Some(Self {
            step_s: h,
            active,
            n,
            inverse_columns,
            h_gamma,
        })
    }

    /// x with W x = b.
    pub fn solve(&self, b: &[f64; D]) -> [f64; D] {
        let mut x: [f64; D] = std::array::from_fn(|k| self.h_gamma * b[k]);
        let n = self.n;
        let mut z = [0.0; D];
        for (column, &k) in self.inverse_columns[..n].iter().zip(&self.active[..n]) {
            let weight = b[k];
            for (zr, wr) in z[..n].iter_mut().zip(&column[..n]) {
                *zr += wr * weight;
            }
        }
        for (&k, &value) in self.active[..n].iter().zip(&z[..n]) {
            x[k] = value;
        }
        x
    }
}

/// T ≈ ∂f/∂y at (t, y) by forward differences, f0 = f(t, y): column j from y + δⱼeⱼ with
/// δⱼ = √ε·max(|yⱼ|, floorⱼ); columns with `skip(j)` (components f does not depend on) are zero.
pub(super) fn jacobian<const D: usize>(
    f: impl Fn(f64, &[f64; D]) -> [f64; D],
    t: f64,
    y: &[f64; D],
    f0: &[f64; D],
    floor: &[f64; D],
    skip: impl Fn(usize) -> bool,
) -> Box<[[f64; D]; D]> {
    let root_epsilon = f64::EPSILON.sqrt();
    let mut jacobian = Box::new([[0.0; D]; D]);
    for j in 0..D {
        if skip(j) {
            continue;
        }
        let mut shifted = *y;
        shifted[j] = y[j] + root_epsilon * y[j].abs().max(floor[j]);
        // The increment actually represented.
        let delta = shifted[j] - y[j];
        let rate = f(t, &shifted);
        for (row, value) in jacobian.iter_mut().enumerate() {
            value[j] = (rate[row] - f0[row]) / delta;
        }
    }
    jacobian
}

/// One ROS34PW2 step of size `factors.step_s` from (t, y) with f0 = f(t, y): y₁ and the error estimate
/// y₁ − ŷ₁ (ŷ₁ of order 2). Three evaluations of f.
pub(super) fn step<const D: usize>(
    f: impl Fn(f64, &[f64; D]) -> [f64; D],
    coefficients: &Transformed,
    factors: &Factors<D>,
    t: f64,
    y: &[f64; D],
    f0: &[f64; D],
) -> ([f64; D], [f64; D]) {
    let h = factors.step_s;
    let mut u = [[0.0; D]; 4];
    u[0] = factors.solve(f0);
    for i in 1..4 {
        let stage: [f64; D] = std::array::from_fn(|n| {
            let mut sum = y[n];
            for (j, uj) in u.iter().enumerate().take(i) {
                sum += coefficients.a[i][j] * uj[n];
            }
            sum
        });
        let rate = f(t + coefficients.time[i] * h, &stage);
        let rhs: [f64; D] = std::array::from_fn(|n| {
            let mut sum = 0.0;
            for (j, uj) in u.iter().enumerate().take(i) {
                sum += coefficients.c[i][j] * uj[n];
            }
            rate[n] + sum / h
        });
        u[i] = factors.solve(&rhs);
    }
    let y_new = std::array::from_fn(|n| {
        y[n] + coefficients.m[0] * u[0][n]
            + coefficients.m[1] * u[1][n]
            + coefficients.m[2] * u[2][n]
            + coefficients.m[3] * u[3][n]
    });
    let error = std::array::from_fn(|n| {
        coefficients.e[0] * u[0][n]
            + coefficients.e[1] * u[1][n]
            + coefficients.e[2] * u[2][n]
            + coefficients.e[3] * u[3][n]
    });
    (y_new, error)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row_sum(row: &[f64; 4]) -> f64 {
        row.iter().sum()
    }

    #[test]
    fn coefficients_satisfy_the_order_conditions() {
        // Hairer & Wanner II, Table IV.7.1 (β = α + Γ below the diagonal, βᵢ = Σ_{j<i} βᵢⱼ): order 3 with
        // the exact Jacobian, plus the conditions that split α from Γ for a W-method (Table IV.7.3, order
        // ≤ 2 in T: Σ bᵢαᵢ = 1/2, Σ bᵢγᵢ = −γ with γᵢ = Σ_{j<i} Γᵢⱼ), and the embedded pair's order 2.
        let alpha: [f64; 4] = std::array::from_fn(|i| row_sum(&ALPHA[i]));
        let gamma: [f64; 4] = std::array::from_fn(|i| row_sum(&GAMMA_TABLE[i]) - GAMMA);
        let beta: [[f64; 4]; 4] = std::array::from_fn(|i| {
            std::array::from_fn(|j| ALPHA[i][j] + GAMMA_TABLE[i][j] * f64::from(j < i))
        });
        let beta_sum: [f64; 4] = std::array::from_fn(|i| row_sum(&beta[i]));
        let dot = |w: &[f64; 4], v: &[f64; 4]| (0..4).map(|i| w[i] * v[i]).sum::<f64>();
        let g = GAMMA;
        for (weights, order) in [(B, 3), (B_HAT, 2)] {
            assert!((weights.iter().sum::<f64>() - 1.0).abs() < 1e-15);
            assert!((dot(&weights, &beta_sum) - (0.5 - g)).abs() < 1e-15);
            assert!((dot(&weights, &alpha) - 0.5).abs() < 1e-15);
            assert!((dot(&weights, &gamma) + g).abs() < 1e-15);
            if order == 3 {
                let squares = alpha.map(|a| a * a);
                assert!((dot(&weights, &squares) - 1.0 / 3.0).abs() < 1e-15);
                let nested: f64 = (0..4)
                    .map(|i| weights[i] * (0..i).map(|j| beta[i][j] * beta_sum[j]).sum::<f64>())
                    .sum();
                assert!((nested - (1.0 / 6.0 - g + g * g)).abs() < 1e-15);
            }
        }
        // Stiffly accurate: b is the last row of α + Γ.
        for j in 0..4 {
            assert!((B[j] - ALPHA[3][j] - GAMMA_TABLE[3][j]).abs() < 1e-15);
        }
        // L-stability's γ: the root of 6γ³ − 18γ² + 9γ − 1 (Hairer & Wanner II, Table IV.6.3 for s = 3, p = 3).
        assert!((6.0 * g * g * g - 18.0 * g * g + 9.0 * g - 1.0).abs() < 1e-13);
    }

    /// The stop's linear oscillator J q̈ = −k q − c q̇ from q = q₀, q̇ = 0, by ROS34PW2 with the exact
    /// Jacobian, against the closed form q(t) = e^(−ζωt)(q₀ cos ω_d t + q₀ ζω/ω_d sin ω_d t).
    #[test]
    fn stop_oscillator_matches_its_closed_form() {
        // Axis 1 resting in its stop: k = 10⁴ N·m/rad, J ≈ 0.05 kg·m², c = 10 N·m·s/rad: λ ≈ −100 ± 440i.
        let (k, c, inertia) = (1.0e4, 10.0, 0.05);
        let f = |_: f64, y: &[f64; 2]| [y[1], (-k * y[0] - c * y[1]) / inertia];
        let exact_jacobian = [[0.0, 1.0], [-k / inertia, -c / inertia]];
        let q0 = 1e-3;
        let exact = |t: f64| {
            let omega = (k / inertia).sqrt();
            let zeta = c / (2.0 * (k * inertia).sqrt());
            let damped = omega * (1.0 - zeta * zeta).sqrt();
            (-zeta * omega * t).exp()
                * (q0 * (damped * t).cos() + q0 * zeta * omega / damped * (damped * t).sin())
        };
        let coefficients = Transformed::new();
        let run = |h: f64, steps: usize| {
            let factors = Factors::new(&exact_jacobian, h).unwrap();
            let mut y = [q0, 0.0];
            let mut worst = 0.0_f64;
            for n in 0..steps {
                let f0 = f(0.0, &y);
                y = step(f, &coefficients, &factors, n as f64 * h, &y, &f0).0;
                worst = worst.max((y[0] - exact((n + 1) as f64 * h)).abs());
            }
            (worst, y)
        };
        // Order 3: halving h divides the error by ≈ 8 (0.1 s, small steps against 1/|λ|).
        let (coarse, _) = run(1e-4, 1000);
        let (fine, _) = run(5e-5, 2000);
        let ratio = coarse / fine;
        assert!((6.5..9.5).contains(&ratio), "{coarse} / {fine} = {ratio}");
        assert!(fine < 1e-3 * q0, "{fine}");
        // L-stable: at h = 10 ms (h|λ| ≈ 4.5) 10 s of steps decay to rest, no growth.
        let (_, y) = run(1e-2, 1000);
        assert!(y[0].abs() < 1e-12 && y[1].abs() < 1e-9, "{y:?}");
    }

    /// The W property: with a wrong Jacobian (here zero, and a perturbed one) the order stays 3, on a
    /// nonlinear non-autonomous problem with a known solution: y' = −y² + g(t) with y = 1/(1 + t) + sin t
    /// ⇒ g = y² − 1/(1+t)² + cos t.
    #[test]
    fn order_three_holds_with_a_wrong_jacobian() {
        let solution = |t: f64| [1.0 / (1.0 + t) + t.sin(), t.cos()];
        let f = |t: f64, y: &[f64; 2]| {
            let exact = 1.0 / (1.0 + t) + t.sin();
            [
                -y[0] * y[0] + exact * exact - 1.0 / ((1.0 + t) * (1.0 + t)) + t.cos(),
                -y[0].sin() + (1.0 / (1.0 + t) + t.sin()).sin() - t.sin() + 0.3 * (y[1] - t.cos()),
            ]
        };
        let coefficients = Transformed::new();
        for jacobian in [[[0.0, 0.0], [0.0, 0.0]], [[-1.7, 0.4], [0.2, 0.9]]] {
            let error = |steps: usize| {
                let h = 1.0 / steps as f64;
                let factors = Factors::new(&jacobian, h).unwrap();
                let mut y = solution(0.0);
                for n in 0..steps {
                    let t = n as f64 * h;
                    y = step(f, &coefficients, &factors, t, &y, &f(t, &y)).0;
                }
                let end = solution(1.0);
                (y[0] - end[0]).abs().max((y[1] - end[1]).abs())
            };
            let ratio = error(40) / error(80);
            assert!((6.5..9.5).contains(&ratio), "{jacobian:?}: ratio {ratio}");
        }
    }

    #[test]
    fn factors_solve_with_inactive_components_and_pivoting() {
        // Component 1 is inactive (zero row and column); the active block needs a row swap at hγ = 1.
        let h = 1.0 / GAMMA;
        let jacobian = [[1.0, 0.0, 3.0], [0.0, 0.0, 0.0], [2.0, 0.0, 1.0]];
        // W = I − T = [[0, 0, −3], [0, 1, 0], [−2, 0, 0]].
        let factors = Factors::new(&jacobian, h).unwrap();
        let x = factors.solve(&[6.0, 5.0, 4.0]);
        assert_eq!(x, [-2.0, 5.0, -2.0]);
        assert!(
            Factors::new(&[[1.0, 0.0], [0.0, 0.0]], h).is_none(),
            "singular W"
        );
    }

    #[test]
    fn finite_difference_jacobian_of_a_known_function() {
        let f = |t: f64, y: &[f64; 3]| [y[0] * y[1], t + y[1].sin(), 0.0];
        let y = [2.0, 0.5, 7.0];
        let j = jacobian(f, 0.3, &y, &f(0.3, &y), &[1.0; 3], |k| k == 2);
        let expected = [[0.5, 2.0, 0.0], [0.0, 0.5_f64.cos(), 0.0], [0.0; 3]];
        for r in 0..3 {
            for c in 0..3 {
                assert!(
                    (j[r][c] - expected[r][c]).abs() < 1e-7,
                    "{r},{c}: {}",
                    j[r][c]
                );
            }
        }
    }
}
