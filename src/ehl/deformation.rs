//! Elastic deformation of the line contact by FFT convolution.
//!
//! Dimensionless form of docs/model.md sec. 6 (F), x = a X, p = p_s P, h = (a^2/R_ref) H:
//!
//! ```text
//! H_def(X_i) = -kappa int P(X') ln|X_i - X'| dX' = kappa sum_j K_{i-j} P_j,
//! kappa = 4 p_s R_ref/(pi E' a)                       (= 1/pi at the Hertz scales)
//! K_d = -[F(d dX + dX/2) - F(d dX - dX/2)],  F(t) = t ln|t| - t,  F(0) = 0
//! ```
//!
//! K_d is the log kernel integrated exactly over a piecewise-constant
//! pressure element of width dX centred at X_j (Venner and Lubrecht,
//! "Multilevel methods in lubrication", Elsevier 2000, ch. 9). The constant
//! ln(a) term is absorbed into h0. K is symmetric Toeplitz, so the product
//! K P is a convolution evaluated with a zero-padded circulant embedding of
//! length M >= 2N - 2 and the FFT (O(N log N) instead of O(N^2)). M = 2N - 2
//! suffices because K is symmetric: the circulant's entries c_d = K_d and
//! c_(M-d) = K_d (d = 1 .. N-1) meet at d = N - 1, where both are K_(N-1)
//! (a non-symmetric Toeplitz matrix needs M >= 2N - 1). The tooth pass's
//! grids have N = 2^k + 1 nodes (129 by default, doubled by refinement,
//! halved by nested iteration), so M = 2^(k+1): power-of-two transforms
//! (L = 128 for N = 129, against the 2-3-5-smooth L = 135 of M >= 2N - 1).
//!
//! **Real transforms.** P and K are real, so M is even, M = 2L, and each
//! real transform of length M is one complex transform of length L of the
//! packed sequence z_m = P_2m + i P_2m+1 with the split step of the
//! real-data FFT (Press et al., Numerical Recipes, 3rd ed., 2007, sec.
//! 12.3.2): with Z = DFT_L(z) and W = exp(-2 pi i/M),
//! E_k = (Z_k + conj Z_{L-k})/2, O_k = (Z_k - conj Z_{L-k})/(2i),
//! P^_k = E_k + W^k O_k (k = 0..L), and back, from the product Y_k = K^_k P^_k
//! (K^ real: K is symmetric), Z'_k = (Y_k + conj Y_{L-k}) + i W^-k (Y_k - conj Y_{L-k}),
//! whose inverse DFT_L is (K P)_2m + i (K P)_2m+1. Half the work of the
//! complex transforms of length M, the same product to round-off.

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// F(t) = t ln|t| - t, the antiderivative of ln|t| (F(0) = 0 by continuity).
fn log_antiderivative(t: f64) -> f64 {
    if t == 0.0 { 0.0 } else { t * t.abs().ln() - t }
}

/// The smallest integer >= n whose only prime factors are 2, 3 and 5 (fast FFT sizes).
fn smooth_size(n: usize) -> usize {
    let mut m = n.max(1);
    loop {
        let mut r = m;
        for f in [2, 3, 5] {
            while r.is_multiple_of(f) {
                r /= f;
            }
        }
        if r == 1 {
            return m;
        }
        m += 1;
    }
}

/// The deformation operator H_def = K P (without kappa) on a uniform grid.
pub struct Deformation {
    n: usize,
    dx: f64,
    /// Kernel values K_d, d = 0..N-1 (K_{-d} = K_d).
    kernel: Vec<f64>,
    /// K^_k / M, k = 0..=L (real: K is symmetric; the 1/M of the inverse
    /// transform folded in).
    kernel_hat: Vec<f64>,
    /// W^k = exp(-2 pi i k/M), k = 0..L.
    twiddle: Vec<Complex<f64>>,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
    /// The packed sequence (length L).
    buffer: Vec<Complex<f64>>,
    /// The half spectrum P^_k, k = 0..=L.
    spectrum: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl std::fmt::Debug for Deformation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Deformation")
            .field("n", &self.n)
            .field("fft_len", &(2 * self.buffer.len()))
            .finish()
    }
}

impl Clone for Deformation {
    fn clone(&self) -> Self {
        Deformation::new(self.n, self.kernel_spacing())
    }
}

impl Deformation {
    /// Kernel and FFT plans for N nodes of spacing dX.
    pub fn new(n: usize, dx: f64) -> Self {
        let half = dx / 2.0;
        let kernel: Vec<f64> = (0..n)
            .map(|d| {
                let xd = d as f64 * dx;
                -(log_antiderivative(xd + half) - log_antiderivative(xd - half))
            })
            .collect();
        // M = 2L >= 2N - 2 (K symmetric, see the module notes) with L
        // 2-3-5-smooth.
        let l = smooth_size(n.saturating_sub(1));
        let m = 2 * l;
        let mut planner = FftPlanner::new();
        let forward = planner.plan_fft_forward(l);
        let inverse = planner.plan_fft_inverse(l);
        // The kernel's spectrum once, by a complex transform of length M.
        let full = planner.plan_fft_forward(m);
        let mut k_full = vec![Complex::new(0.0, 0.0); m];
        k_full[0].re = kernel[0];
        for d in 1..n {
            k_full[d].re = kernel[d];
            k_full[m - d].re = kernel[d];
        }
        full.process(&mut k_full);
        let scale = 1.0 / m as f64;
        let kernel_hat = k_full[..=l].iter().map(|c| c.re * scale).collect();
        let twiddle = (0..l)
            .map(|k| {
                let a = -2.0 * std::f64::consts::PI * k as f64 / m as f64;
                Complex::new(a.cos(), a.sin())
            })
            .collect();
        let scratch_len = forward
            .get_inplace_scratch_len()
            .max(inverse.get_inplace_scratch_len());
        Deformation {
            n,
            dx,
            kernel,
            kernel_hat,
            twiddle,
            forward,
            inverse,
            buffer: vec![Complex::new(0.0, 0.0); l],
            spectrum: vec![Complex::new(0.0, 0.0); l + 1],
            scratch: vec![Complex::new(0.0, 0.0); scratch_len],
        }
    }

    fn kernel_spacing(&self) -> f64 {
        self.dx
    }

    /// Kernel value K_d for |d| < N.
    pub fn kernel(&self, d: isize) -> f64 {
        self.kernel[d.unsigned_abs()]
    }

    /// K(0), .., K(n - 1): [`kernel`](Self::kernel) at offsets 0 ..= n - 1.
    pub fn kernel_values(&self) -> &[f64] {
        &self.kernel
    }

    /// out_i = sum_j K_{i-j} p_j (p and out of length N).
    pub fn apply(&mut self, p: &[f64], out: &mut [f64]) {
        let n = self.n;
        let l = self.buffer.len();
        // Pack z_m = p_2m + i p_2m+1 (zero padded to M = 2L).
        let pairs = p[..n].chunks_exact(2);
        let odd = pairs.remainder().first().copied();
        let mut packed = 0;
        for (b, c) in self.buffer.iter_mut().zip(pairs) {
            *b = Complex::new(c[0], c[1]);
            packed += 1;
        }
        if let Some(v) = odd {
            self.buffer[packed] = Complex::new(v, 0.0);
            packed += 1;
        }
        for b in self.buffer[packed..].iter_mut() {
            *b = Complex::new(0.0, 0.0);
        }
        self.forward
            .process_with_scratch(&mut self.buffer, &mut self.scratch);
        // Split: P^_k = E_k + W^k O_k, k = 0..=L (Z_L = Z_0, W^L = -1).
        let z = &self.buffer;
        let z0 = z[0];
        self.spectrum[0] = Complex::new((z0.re + z0.im) * self.kernel_hat[0], 0.0);
        self.spectrum[l] = Complex::new((z0.re - z0.im) * self.kernel_hat[l], 0.0);
        for k in 1..l {
            let zk = z[k];
            let zc = z[l - k].conj();
            let e = (zk + zc) * 0.5;
            // O_k = (Z_k - conj Z_{L-k})/(2i).
            let d = zk - zc;
            let o = Complex::new(0.5 * d.im, -0.5 * d.re);
            self.spectrum[k] = (e + self.twiddle[k] * o) * self.kernel_hat[k];
        }
        // Merge: Z'_k = (Y_k + conj Y_{L-k}) + i W^-k (Y_k - conj Y_{L-k}).
        for k in 0..l {
            let yk = self.spectrum[k];
            let yc = self.spectrum[l - k].conj();
            let t = self.twiddle[k].conj() * (yk - yc);
            self.buffer[k] = (yk + yc) + Complex::new(-t.im, t.re);
        }
        self.inverse
            .process_with_scratch(&mut self.buffer, &mut self.scratch);
        for (o, b) in out[..n].chunks_mut(2).zip(&self.buffer) {
            o[0] = b.re;
            if let Some(x) = o.get_mut(1) {
                *x = b.im;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The FFT product (real transforms, `Deformation::apply`) equals the direct
    /// O(N^2) sum, for even, odd and 2^k + 1 grids (round-off tolerance 1e-12
    /// relative).
    #[test]
    fn fft_convolution_matches_direct_sum() {
        // 17, 37, 129: M = 2N - 2 exactly (the shortest embedding, where
        // the circulant's two halves meet); 64: M = 2N; 2: M = 2.
        for n in [2, 17, 37, 64, 129] {
            convolution_matches_direct_sum(n);
        }
    }

    fn convolution_matches_direct_sum(n: usize) {
        let dx = 0.1;
        let mut d = Deformation::new(n, dx);
        let p: Vec<f64> = (0..n).map(|i| ((i * 7 % 11) as f64).sin() + 0.3).collect();
        let mut out = vec![0.0; n];
        d.apply(&p, &mut out);
        // The dense influence matrix K_ij = kernel(i - j) times p.
        let k = nalgebra::DMatrix::from_fn(n, n, |i, j| d.kernel(i as isize - j as isize));
        let direct_sum = &k * nalgebra::DVector::from_column_slice(&p);
        for i in 0..n {
            let direct = direct_sum[i];
            assert!(
                (out[i] - direct).abs() < 1e-12 * direct.abs().max(1.0),
                "{i}: {} vs {direct}",
                out[i]
            );
        }
        assert!((d.kernel_spacing() - dx).abs() < 1e-12);
    }
}
