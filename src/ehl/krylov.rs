//! Restarted GMRES with right preconditioning (Saad and Schultz, SIAM J. Sci.
//! Stat. Comput. 7:856 (1986); Saad, "Iterative Methods for Sparse Linear
//! Systems", 2nd ed., 2003, Alg. 9.5), modified Gram-Schmidt, Givens rotations.
//! Workspace is allocated once and reused.
//!
//! The preconditioned basis vectors z_j = M^-1 v_j are kept, and a cycle's
//! update is x = x0 + Z y (as in flexible GMRES, Saad 2003, Alg. 9.6)
//! instead of x0 + M^-1 (V y): the same vector in exact arithmetic (M^-1
//! is linear and fixed within the solve), one preconditioner application
//! less per cycle. The EHL Newton solve's GMRES converges in one cycle
//! of ~4 iterations, so this is one banded solve in ~6.
//!
//! Hand-written on purpose: the EHL Jacobian is never formed (its elastic
//! part is a dense N x N convolution applied by FFT, `deformation`), so the
//! solver must be matrix-free, with the banded preconditioner of `banded`.
//! No well-kept Rust crate offers a matrix-free, restarted, right-
//! preconditioned GMRES with a reusable workspace (nalgebra's decompositions
//! need the matrix). Small dense algebra elsewhere in the crate uses
//! nalgebra; the test below checks GMRES against nalgebra's dense LU.

/// The linear operator and preconditioner GMRES needs.
pub trait LinearOperator {
    /// y = A x.
    fn apply(&mut self, x: &[f64], y: &mut [f64]);
    /// x <- M^{-1} x (in place).
    fn precondition(&mut self, x: &mut [f64]);
}

/// Outcome of one GMRES call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GmresStats {
    pub iterations: usize,
    /// Final ||b - A x|| / ||b|| (estimate from the Hessenberg least-squares problem).
    pub relative_residual: f64,
}

/// GMRES(restart) workspace for systems of size n.
#[derive(Clone, Debug)]
pub struct Gmres {
    n: usize,
    restart: usize,
    basis: Vec<Vec<f64>>,
    /// The preconditioned basis z_j = M^-1 v_j of the current cycle.
    preconditioned: Vec<Vec<f64>>,
    hessenberg: Vec<Vec<f64>>,
    cs: Vec<f64>,
    sn: Vec<f64>,
    g: Vec<f64>,
    y: Vec<f64>,
    w: Vec<f64>,
}

/// Lanes of the dot product (independent partial sums).
const DOT_LANES: usize = 4;

/// a . b with `DOT_LANES` partial sums combined at the end: the same
/// products, summed in a fixed order that does not wait for each addition
/// (a sequential sum is one long dependency chain, the inner loop of the
/// Gram-Schmidt orthogonalisation). Deterministic: the order depends on the
/// length only.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; DOT_LANES];
    let mut ca = a.chunks_exact(DOT_LANES);
    let mut cb = b.chunks_exact(DOT_LANES);
    for (x, y) in (&mut ca).zip(&mut cb) {
        for l in 0..DOT_LANES {
            acc[l] += x[l] * y[l];
        }
    }
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

impl Gmres {
    pub fn new(n: usize, restart: usize) -> Self {
        Gmres {
            n,
            restart,
            basis: vec![vec![0.0; n]; restart + 1],
            preconditioned: vec![vec![0.0; n]; restart],
            hessenberg: vec![vec![0.0; restart]; restart + 1],
            cs: vec![0.0; restart],
            sn: vec![0.0; restart],
            g: vec![0.0; restart + 1],
            y: vec![0.0; restart],
            w: vec![0.0; n],
        }
    }

    /// Solves A x = b from x = 0 to ||r|| <= tol ||b|| or `max_iterations` inner steps.
    pub fn solve<A: LinearOperator>(
        &mut self,
        op: &mut A,
        b: &[f64],
        x: &mut [f64],
        tol: f64,
        max_iterations: usize,
    ) -> GmresStats {
        let n = self.n;
        x.iter_mut().for_each(|v| *v = 0.0);
        let bnorm = dot(b, b).sqrt();
        if bnorm == 0.0 {
            return GmresStats {
                iterations: 0,
                relative_residual: 0.0,
            };
        }
        let mut total = 0;
        let mut rel = 1.0;
        let mut first = true;
        while total < max_iterations {
            // r = b - A x
            if first {
                self.basis[0].copy_from_slice(b);
                first = false;
            } else {
                op.apply(x, &mut self.w);
                for ((r, bi), wi) in self.basis[0].iter_mut().zip(b).zip(&self.w) {
                    *r = bi - wi;
                }
            }
            let beta = dot(&self.basis[0], &self.basis[0]).sqrt();
            rel = beta / bnorm;
            if rel <= tol {
                break;
            }
            self.basis[0].iter_mut().for_each(|v| *v /= beta);
            self.g.iter_mut().for_each(|v| *v = 0.0);
            self.g[0] = beta;
            let mut k_used = 0;
            for k in 0..self.restart {
                // w = A M^{-1} v_k
                let z = &mut self.preconditioned[k];
                z.copy_from_slice(&self.basis[k]);
                op.precondition(z);
                op.apply(z, &mut self.w);
                for j in 0..=k {
                    let h = dot(&self.w, &self.basis[j]);
                    self.hessenberg[j][k] = h;
                    let v = &self.basis[j];
                    for (wi, vi) in self.w.iter_mut().zip(v) {
                        *wi -= h * vi;
                    }
                }
                let hn = dot(&self.w, &self.w).sqrt();
                self.hessenberg[k + 1][k] = hn;
                if hn > 0.0 {
                    for i in 0..n {
                        self.basis[k + 1][i] = self.w[i] / hn;
                    }
                }
                for j in 0..k {
                    let (c, s) = (self.cs[j], self.sn[j]);
                    let (h0, h1) = (self.hessenberg[j][k], self.hessenberg[j + 1][k]);
                    self.hessenberg[j][k] = c * h0 + s * h1;
                    self.hessenberg[j + 1][k] = -s * h0 + c * h1;
                }
                let (h0, h1) = (self.hessenberg[k][k], self.hessenberg[k + 1][k]);
                let r = h0.hypot(h1);
                let (c, s) = if r == 0.0 {
                    (1.0, 0.0)
                } else {
                    (h0 / r, h1 / r)
                };
                self.cs[k] = c;
                self.sn[k] = s;
                self.hessenberg[k][k] = r;
                self.hessenberg[k + 1][k] = 0.0;
                self.g[k + 1] = -s * self.g[k];
                self.g[k] *= c;
                total += 1;
                k_used = k + 1;
                rel = self.g[k + 1].abs() / bnorm;
                if rel <= tol || total >= max_iterations || hn == 0.0 {
                    break;
                }
            }
            // y = H^{-1} g, x += M^{-1} V y
            for i in (0..k_used).rev() {
                let mut s = self.g[i];
                for j in i + 1..k_used {
                    s -= self.hessenberg[i][j] * self.y[j];
                }
                self.y[i] = s / self.hessenberg[i][i];
            }
            for j in 0..k_used {
                let yj = self.y[j];
                for (xi, zi) in x.iter_mut().zip(&self.preconditioned[j]) {
                    *xi += yj * zi;
                }
            }
            if rel <= tol {
                break;
            }
        }
        GmresStats {
            iterations: total,
            relative_residual: rel,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Tridiag;
    impl LinearOperator for Tridiag {
        fn apply(&mut self, x: &[f64], y: &mut [f64]) {
            let n = x.len();
            for i in 0..n {
                let l = if i > 0 { x[i - 1] } else { 0.0 };
                let r = if i + 1 < n { x[i + 1] } else { 0.0 };
                y[i] = 3.0 * x[i] - l - 0.5 * r;
            }
        }
        fn precondition(&mut self, x: &mut [f64]) {
            x.iter_mut().for_each(|v| *v /= 3.0);
        }
    }

    /// GMRES on a nonsymmetric tridiagonal system reaches its tolerance
    /// (oracle: the true residual b - A x, tolerance 1e-10 relative).
    #[test]
    fn gmres_solves_a_nonsymmetric_system() {
        let n = 50;
        let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).sin()).collect();
        let mut x = vec![0.0; n];
        let mut g = Gmres::new(n, 10);
        let stats = g.solve(&mut Tridiag, &b, &mut x, 1e-12, 500);
        let mut ax = vec![0.0; n];
        Tridiag.apply(&x, &mut ax);
        let r: f64 = ax
            .iter()
            .zip(&b)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt();
        let bn: f64 = b.iter().map(|v| v * v).sum::<f64>().sqrt();
        // More iterations than the restart length: the update of a cycle
        // from its preconditioned basis is exercised across restarts.
        assert!(stats.iterations > 10, "{} iterations", stats.iterations);
        assert!(
            r / bn < 1e-10,
            "residual {} after {} iterations",
            r / bn,
            stats.iterations
        );
        // The same system as a dense matrix, solved by nalgebra's LU: the
        // solutions agree to the GMRES tolerance (1e-12 relative residual,
        // condition number of the diagonally dominant matrix ~ 3: 1e-10).
        let dense = nalgebra::DMatrix::from_fn(n, n, |i, j| match j as isize - i as isize {
            0 => 3.0,
            -1 => -1.0,
            1 => -0.5,
            _ => 0.0,
        });
        let reference = dense
            .lu()
            .solve(&nalgebra::DVector::from_vec(b.clone()))
            .expect("nonsingular");
        let diff = (nalgebra::DVector::from_vec(x) - &reference).amax();
        assert!(diff < 1e-10 * reference.amax(), "GMRES vs dense LU: {diff}");
    }
}
