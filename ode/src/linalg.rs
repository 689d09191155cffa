//! Dense LU factorisation with partial pivoting (Golub & Van Loan, algorithm 3.4.1), row-major.

/// `P A = L U` of an n×n matrix.
#[derive(Debug, Clone)]
pub struct Lu {
    n: usize,
    lu: Vec<f64>,
    pivot: Vec<usize>,
}

impl Lu {
    /// Factorises `a` (row-major, n×n); `None` when a pivot is zero or not finite.
    pub fn new(mut a: Vec<f64>, n: usize) -> Option<Lu> {
        assert_eq!(a.len(), n * n, "an n×n matrix");
        let mut pivot = vec![0; n];
        for k in 0..n {
            let (p, largest) = (k..n)
                .map(|i| (i, a[i * n + k].abs()))
                .fold((k, -1.0), |best, x| if x.1 > best.1 { x } else { best });
            if largest == 0.0 || !largest.is_finite() {
                return None;
            }
            pivot[k] = p;
            if p != k {
                for j in 0..n {
                    a.swap(k * n + j, p * n + j);
                }
            }
            let diagonal = a[k * n + k];
            for i in k + 1..n {
                let factor = a[i * n + k] / diagonal;
                a[i * n + k] = factor;
                for j in k + 1..n {
                    a[i * n + j] -= factor * a[k * n + j];
                }
            }
        }
        Some(Lu { n, lu: a, pivot })
    }

    /// Solves `A x = b` in place.
    pub fn solve(&self, b: &mut [f64]) {
        let n = self.n;
        for k in 0..n {
            b.swap(k, self.pivot[k]);
        }
        for i in 0..n {
            let mut sum = b[i];
            for j in 0..i {
                sum -= self.lu[i * n + j] * b[j];
            }
            b[i] = sum;
        }
        for i in (0..n).rev() {
            let mut sum = b[i];
            for j in i + 1..n {
                sum -= self.lu[i * n + j] * b[j];
            }
            b[i] = sum / self.lu[i * n + i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Lu;

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        let lu = Lu::new(vec![0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 2.0, 0.0, 3.0], 3).expect("regular");
        let mut b = vec![7.0, 3.0, 11.0];
        lu.solve(&mut b);
        for (x, expected) in b.iter().zip([1.0, 2.0, 3.0].iter()) {
            // 0x+2y+z=7, x+y=3, 2x+3z=11 at (1, 2, 3).
            assert!((x - expected).abs() < 1e-12, "{b:?}");
        }
        assert!(Lu::new(vec![1.0, 2.0, 2.0, 4.0], 2).is_none());
    }
}
