//! The Rosenbrock 2(3) method of Shampine & Reichelt (*The MATLAB ODE Suite*, SIAM J. Sci. Comput.
//! 18, 1997, section 3.1): d = 1/(2 + √2), e32 = 6 + √2; W = I - h d J; its error estimate is
//! h/6 (k1 - 2 k2 + k3) and its continuous extension y + h (s(1-s) k1 + s(s-2d) k2) / (1 - 2d).
//! J by forward differences, ∂f/∂t too (non-autonomous FMUs).

use crate::{F_NEW, Lu, Solver, StepError, System, Y_NEW, Y_TEMP};

const D: f64 = 0.292_893_218_813_452_4; // 1 / (2 + √2)
const E32: f64 = 7.414_213_562_373_095; // 6 + √2
const K1: usize = 0;
const K2: usize = 1;
const K3: usize = 2;
const F1: usize = 3;
const DFDT: usize = 4;

impl Solver {
    /// The Jacobian at the current point, column by column, and ∂f/∂t into work[DFDT].
    fn form_jacobian<S: System>(&mut self, system: &mut S) -> Result<(), StepError<S::Error>> {
        let n = self.n;
        self.stats.jacobians += 1;
        let root = f64::EPSILON.sqrt();
        for j in 0..n {
            let delta = root * self.y[j].abs().max(1e-5);
            self.work[Y_TEMP].copy_from_slice(&self.y);
            self.work[Y_TEMP][j] += delta;
            self.evaluate_temp(system, self.t, F1)?;
            for i in 0..n {
                self.jacobian[i * n + j] = (self.work[F1][i] - self.f[i]) / delta;
            }
        }
        let dt = root * self.t.abs().max(1e-3);
        self.work[Y_TEMP].copy_from_slice(&self.y);
        self.evaluate_temp(system, self.t + dt, DFDT)?;
        for i in 0..n {
            self.work[DFDT][i] = (self.work[DFDT][i] - self.f[i]) / dt;
        }
        self.jacobian_at = Some(self.t);
        Ok(())
    }

    /// W⁻¹ applied to work[k] in place.
    fn solve_in(&mut self, k: usize) {
        if let Some(lu) = &self.lu {
            lu.solve(&mut self.work[k]);
        }
    }

    pub(crate) fn rosenbrock_attempt<S: System>(
        &mut self,
        system: &mut S,
        h: f64,
    ) -> Result<f64, StepError<S::Error>> {
        let n = self.n;
        if self.jacobian_at != Some(self.t) {
            self.form_jacobian(system)?;
        }
        let mut w = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                w[i * n + j] = f64::from(u8::from(i == j)) - h * D * self.jacobian[i * n + j];
            }
        }
        self.lu = Lu::new(w, n);
        if self.lu.is_none() {
            return Err(StepError::Singular { t: self.t });
        }
        for i in 0..n {
            self.work[K1][i] = self.f[i] + h * D * self.work[DFDT][i];
        }
        self.solve_in(K1);
        for i in 0..n {
            self.work[Y_TEMP][i] = self.y[i] + 0.5 * h * self.work[K1][i];
        }
        self.evaluate_temp(system, self.t + 0.5 * h, F1)?;
        for i in 0..n {
            self.work[K2][i] = self.work[F1][i] - self.work[K1][i];
        }
        self.solve_in(K2);
        for i in 0..n {
            self.work[K2][i] += self.work[K1][i];
            self.work[Y_TEMP][i] = self.y[i] + h * self.work[K2][i];
        }
        if self.work[Y_TEMP].iter().any(|v| !v.is_finite()) {
            return Err(StepError::NotFinite { t: self.t });
        }
        let candidate = self.work[Y_TEMP].clone();
        self.work[Y_NEW].copy_from_slice(&candidate);
        self.evaluate_temp(system, self.t + h, F_NEW)?;
        for i in 0..n {
            self.work[K3][i] = self.work[F_NEW][i]
                - E32 * (self.work[K2][i] - self.work[F1][i])
                - 2.0 * (self.work[K1][i] - self.f[i])
                + h * D * self.work[DFDT][i];
        }
        self.solve_in(K3);
        let error = self.error_norm(|i| {
            h / 6.0 * (self.work[K1][i] - 2.0 * self.work[K2][i] + self.work[K3][i])
        });
        for i in 0..n {
            self.dense[0][i] = self.work[K1][i];
            self.dense[1][i] = self.work[K2][i];
        }
        Ok(error)
    }
}

/// The continuous extension at fraction `s` of a step of size `h` from `y0`.
pub(crate) fn interpolate(y0: &[f64], dense: &[Vec<f64>], h: f64, s: f64, out: &mut [f64]) {
    let a = s * (1.0 - s) / (1.0 - 2.0 * D);
    let b = s * (s - 2.0 * D) / (1.0 - 2.0 * D);
    for (i, value) in out.iter_mut().enumerate() {
        *value = y0[i] + h * (a * dense[0][i] + b * dense[1][i]);
    }
}
