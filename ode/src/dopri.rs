//! The Dormand-Prince 5(4) pair (Dormand & Prince 1980; coefficients as tabulated in Hairer, Nørsett
//! & Wanner, *Solving ODEs I*, table II.5.2) and its 4th-order dense output (ibid., II.6, the
//! `contd5` form).

use crate::{F_NEW, Solver, StepError, System, Y_NEW, Y_TEMP};

const C: [f64; 6] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [&[f64]; 6] = [
    &[1.0 / 5.0],
    &[3.0 / 40.0, 9.0 / 40.0],
    &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
    &[
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
    ],
    &[
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ],
    &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// b - b̂: the 5th-order weights minus the embedded 4th-order ones, stages 1..7.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// The dense output's coefficients of stages 1..7.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

impl Solver {
    /// Stage k (0-based, k ≥ 1) of the derivatives: `self.f` for 0, `work[k - 1]` else
    /// (work[5] = F_NEW is the 7th stage).
    fn stage(&self, k: usize) -> &[f64] {
        if k == 0 { &self.f } else { &self.work[k - 1] }
    }

    /// One attempt of size `h`: the candidate in work[Y_NEW], f there in work[F_NEW], the dense
    /// output prepared; returns the error norm (≤ 1: acceptable).
    pub(crate) fn dopri_attempt<S: System>(
        &mut self,
        system: &mut S,
        h: f64,
    ) -> Result<f64, StepError<S::Error>> {
        let n = self.n;
        for (row, coefficients) in A.iter().enumerate() {
            for i in 0..n {
                let mut sum = 0.0;
                for (k, a) in coefficients.iter().enumerate() {
                    sum += a * self.stage(k)[i];
                }
                self.work[Y_TEMP][i] = self.y[i] + h * sum;
            }
            if row == 5 {
                let (temp, candidate) = (Y_TEMP, Y_NEW);
                let values = self.work[temp].clone();
                self.work[candidate].copy_from_slice(&values);
            }
            // Stage row + 2 (1-based) goes to work[row]; the last (FSAL) is work[F_NEW] = work[5].
            self.evaluate_temp(system, self.t + C[row] * h, row)?;
        }
        if self.work[Y_NEW].iter().any(|v| !v.is_finite()) {
            return Err(StepError::NotFinite { t: self.t });
        }
        let error = self.error_norm(|i| {
            let mut sum = 0.0;
            for (k, e) in E.iter().enumerate() {
                sum += e * self.stage(k)[i];
            }
            h * sum
        });
        for i in 0..n {
            let y_new = self.work[Y_NEW][i];
            let difference = y_new - self.y[i];
            let b = h * self.f[i] - difference;
            self.dense[0][i] = self.y[i];
            self.dense[1][i] = difference;
            self.dense[2][i] = b;
            self.dense[3][i] = difference - h * self.work[F_NEW][i] - b;
            let mut sum = 0.0;
            for (k, d) in D.iter().enumerate() {
                sum += d * self.stage(k)[i];
            }
            self.dense[4][i] = h * sum;
        }
        Ok(error)
    }
}

/// The continuous extension at fraction `s` of the step.
pub(crate) fn interpolate(dense: &[Vec<f64>], s: f64, out: &mut [f64]) {
    let s1 = 1.0 - s;
    for (i, value) in out.iter_mut().enumerate() {
        *value = dense[0][i]
            + s * (dense[1][i] + s1 * (dense[2][i] + s * (dense[3][i] + s1 * dense[4][i])));
    }
}
