//! Banded LU factorisation with partial pivoting (the scheme of LAPACK dgbtrf,
//! Anderson et al., LAPACK Users' Guide, 3rd ed., 1999): O(N kl (kl + ku)) work.
//!
//! Used as the preconditioner of the Newton-Krylov EHL solver: the exact
//! Jacobian truncated to the diagonals |i - j| <= m.
//!
//! Hand-written on purpose: nalgebra (the crate's dense linear algebra) has
//! no band storage, and a dense LU of the N-node Jacobian (N = 257 by
//! default) would cost O(N^3) per Newton step instead of O(N m^2); LAPACK's
//! dgbtrf would bring a system BLAS/LAPACK into an FMU that must run on any
//! host. The dense nalgebra LU is the test oracle below.

/// The band whose widths `factor` and `solve` take as constants: the EHL
/// preconditioner's default.
const D: usize = super::DEFAULT_PRECONDITIONER_HALF_BAND;

/// An N x N band matrix with kl sub- and ku super-diagonals, factorised in place.
#[derive(Clone, Debug)]
pub struct BandedLu {
    n: usize,
    kl: usize,
    ku: usize,
    /// Row-major storage: row i holds columns i - kl ..= i + kl + ku (pivoting fill included).
    width: usize,
    data: Vec<f64>,
    pivots: Vec<usize>,
    /// Multipliers of column k (rows k+1 ..= k+kl), contiguous for the forward solve.
    multipliers: Vec<f64>,
    /// 1/U_kk (a multiply instead of a division on the back-substitution chain).
    inverse_diagonal: Vec<f64>,
}

impl BandedLu {
    pub fn new(n: usize, kl: usize, ku: usize) -> Self {
        let width = 2 * kl + ku + 1;
        BandedLu {
            n,
            kl,
            ku,
            width,
            data: vec![0.0; n * width],
            pivots: vec![0; n],
            multipliers: vec![0.0; n * kl],
            inverse_diagonal: vec![0.0; n],
        }
    }

    pub fn half_bands(&self) -> (usize, usize) {
        (self.kl, self.ku)
    }

    /// Sets every entry to zero (before assembling a new matrix).
    pub fn clear(&mut self) {
        self.data.iter_mut().for_each(|v| *v = 0.0);
    }

    #[inline]
    fn index(&self, i: usize, j: usize) -> usize {
        i * self.width + (j + self.kl - i)
    }

    /// Adds `v` to entry (i, j); entries outside the band (|i-j| beyond kl, ku) are dropped.
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        if j + self.kl >= i && j <= i + self.ku && j < self.n {
            let k = self.index(i, j);
            self.data[k] += v;
        }
    }

    /// Row i of the storage and the column of its first entry (i - kl, may
    /// be negative): entry (i, j) is at `j - first` (for assembling a row
    /// without the per-entry checks of [`add`](Self::add)).
    #[inline]
    pub fn row_mut(&mut self, i: usize) -> (&mut [f64], isize) {
        let w = self.width;
        (
            &mut self.data[i * w..(i + 1) * w],
            i as isize - self.kl as isize,
        )
    }

    /// Factorises A = P L U in place. Returns false for an exactly singular pivot.
    ///
    /// Row-slice form of the elimination: row r of the band holds columns
    /// r - kl ..= r + kl + ku contiguously, so the update of row r by row k
    /// is one contiguous multiply-subtract.
    pub fn factor(&mut self) -> bool {
        // The EHL preconditioner's default band (D) with its widths as
        // constants: the interior columns' loops then have fixed trip
        // counts (unrolled, no bounds checks inside). The same operations
        // in the same order as any other band: bit-identical.
        match (self.kl, self.ku) {
            (D, D) => self.factor_with(D, D),
            (kl, ku) => self.factor_with(kl, ku),
        }
    }

    #[inline(always)]
    fn factor_with(&mut self, kl: usize, ku: usize) -> bool {
        let n = self.n;
        debug_assert_eq!((kl, ku), (self.kl, self.ku));
        for k in 0..n {
            let ok = if k + kl + ku < n {
                self.eliminate(k, kl, ku, kl, kl + ku + 1)
            } else {
                let last_row = (k + kl).min(n - 1);
                let last_col = (k + kl + ku).min(n - 1);
                self.eliminate(k, kl, ku, last_row - k, last_col - k + 1)
            };
            if !ok {
                return false;
            }
        }
        true
    }

    /// Column k of `factor`: the pivot among the `rows` rows below k, the
    /// swap, and the update of those rows over `len` columns from k.
    #[inline(always)]
    fn eliminate(&mut self, k: usize, kl: usize, ku: usize, rows: usize, len: usize) -> bool {
        let w = 2 * kl + ku + 1;
        // Column k of row r is at offset kl - (r - k) of that row.
        let mut piv = k;
        let mut best = self.data[k * w + kl].abs();
        for r in k + 1..=k + rows {
            let v = self.data[r * w + kl - (r - k)].abs();
            if v > best {
                best = v;
                piv = r;
            }
        }
        self.pivots[k] = piv;
        if best == 0.0 {
            return false;
        }
        if piv != k {
            let (top, bottom) = self.data.split_at_mut(piv * w);
            let off = kl - (piv - k);
            top[k * w + kl..k * w + kl + len].swap_with_slice(&mut bottom[off..off + len]);
        }
        let d = self.data[k * w + kl];
        self.inverse_diagonal[k] = 1.0 / d;
        let (top, rest) = self.data.split_at_mut((k + 1) * w);
        let pivot_row = &top[k * w + kl + 1..k * w + kl + len];
        let multipliers = &mut self.multipliers[k * kl..k * kl + rows];
        for (i, m) in multipliers.iter_mut().enumerate() {
            let r = k + 1 + i;
            let at = (r - k - 1) * w + kl - (r - k);
            let row = &mut rest[at..at + len];
            let l = row[0] / d;
            row[0] = l;
            *m = l;
            if l != 0.0 {
                for (x, u) in row[1..].iter_mut().zip(pivot_row) {
                    *x -= l * u;
                }
            }
        }
        // Row k of U is final: stored divided by its diagonal for the back
        // substitution (`solve_with`), where it is only read.
        let inverse = self.inverse_diagonal[k];
        for u in &mut self.data[k * w + kl + 1..k * w + kl + len] {
            *u *= inverse;
        }
        true
    }

    /// Solves A x = b in place after [`factor`](Self::factor).
    pub fn solve(&self, b: &mut [f64]) {
        // As in `factor`: the preconditioner's band with constant widths
        // (the rows of the interior as arrays: unrolled, no bounds checks).
        match (self.kl, self.ku) {
            (D, D) => self.solve_with::<D, { 2 * D + 1 }, 1>([b]),
            _ => self.solve_with::<0, 0, 1>([b]),
        }
    }

    /// Solves A x = a and A y = b in place, together: each result is the
    /// one [`solve`](Self::solve) gives (the same operations in the same
    /// order), in about the time of one, since the triangular solves are
    /// dependency chains bound by latency and the two chains interleave.
    pub fn solve_pair(&self, a: &mut [f64], b: &mut [f64]) {
        match (self.kl, self.ku) {
            (D, D) => self.solve_with::<D, { 2 * D + 1 }, 2>([a, b]),
            _ => self.solve_with::<0, 0, 2>([a, b]),
        }
    }

    /// `solve` of R right-hand sides, with the band's kl and the length
    /// C = kl + ku + 1 of a row of U as constants (KL = C = 0: any band,
    /// from `self`).
    #[inline(always)]
    fn solve_with<const KL: usize, const C: usize, const R: usize>(&self, bs: [&mut [f64]; R]) {
        let n = self.n;
        let (kl, w) = (self.kl, self.width);
        let fixed = KL != 0;
        debug_assert!(!fixed || (KL == kl && C == w - kl));
        let mut bs = bs.map(|b| &mut b[..n]);
        for k in 0..n {
            let piv = self.pivots[k];
            for b in bs.iter_mut() {
                if piv != k {
                    b.swap(k, piv);
                }
                let bk = b[k];
                if bk == 0.0 {
                    continue;
                }
                if fixed && k + KL < n {
                    let l: &[f64; KL] = self.multipliers[k * KL..(k + 1) * KL]
                        .try_into()
                        .expect("KL multipliers");
                    let t: &mut [f64; KL] =
                        (&mut b[k + 1..k + 1 + KL]).try_into().expect("KL rows");
                    for (bi, li) in t.iter_mut().zip(l) {
                        *bi -= li * bk;
                    }
                } else {
                    let rows = kl.min(n - 1 - k);
                    let l = &self.multipliers[k * kl..k * kl + rows];
                    for (bi, li) in b[k + 1..k + 1 + rows].iter_mut().zip(l) {
                        *bi -= li * bk;
                    }
                }
            }
        }
        for k in (0..n).rev() {
            // Row k of U: columns k ..= k + kl + ku, stored contiguously from
            // offset kl, divided by U_kk (`eliminate`): x_k = b_k / U_kk -
            // sum_j (U_kj / U_kk) x_j. The back substitution is a dependency
            // chain, so the sum runs from the farthest column to the nearest
            // and the nearest term, x_(k+1) (just computed), comes last: one
            // multiply and one subtraction per row on the chain.
            let inverse = self.inverse_diagonal[k];
            for b in bs.iter_mut() {
                let bk = b[k] * inverse;
                b[k] = if fixed && k + C <= n {
                    let row: &[f64; C] = self.data[k * w + kl..k * w + kl + C]
                        .try_into()
                        .expect("a row of U");
                    let x: &[f64; C] = b[k..k + C].try_into().expect("C unknowns");
                    let mut far = 0.0;
                    for t in 1..C - 1 {
                        let i = C - t;
                        far += row[i] * x[i];
                    }
                    (bk - far) - row[1] * x[1]
                } else {
                    let cols = (w - kl).min(n - k);
                    let row = &self.data[k * w + kl..k * w + kl + cols];
                    if cols == 1 {
                        bk
                    } else {
                        let far = row[2..]
                            .iter()
                            .zip(&b[k + 2..k + cols])
                            .rev()
                            .fold(0.0, |acc, (u, x)| acc + u * x);
                        (bk - far) - row[1] * b[k + 1]
                    }
                };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A band matrix that needs pivoting (zero diagonal) is solved to round-off
    /// (oracle: the residual A x - b, tolerance 1e-12).
    #[test]
    fn solves_a_band_system_that_needs_pivoting() {
        let n = 12;
        let (kl, ku) = (2, 3);
        let entry = |i: usize, j: usize| -> f64 {
            if i == j {
                if i.is_multiple_of(3) { 0.0 } else { 1.5 }
            } else {
                ((i * 5 + j * 3) % 7) as f64 / 7.0 - 0.4
            }
        };
        let mut lu = BandedLu::new(n, kl, ku);
        let band = |i: usize, j: usize| j + kl >= i && j <= i + ku;
        let dense =
            nalgebra::DMatrix::from_fn(n, n, |i, j| if band(i, j) { entry(i, j) } else { 0.0 });
        for i in 0..n {
            for j in 0..n {
                if band(i, j) {
                    lu.add(i, j, entry(i, j));
                }
            }
        }
        assert!(lu.factor());
        let b = nalgebra::DVector::from_fn(n, |i, _| (i as f64).cos());
        let mut x = b.as_slice().to_vec();
        lu.solve(&mut x);
        let x = nalgebra::DVector::from_vec(x);
        let r = &dense * &x - &b;
        for (i, r) in r.iter().enumerate() {
            assert!(r.abs() < 1e-12, "row {i}: residual {r}");
        }
        // The dense LU of the same matrix (nalgebra, partial pivoting) gives
        // the same solution (the system is well conditioned: 1e-12).
        let reference = dense.lu().solve(&b).expect("nonsingular");
        assert!((x - reference).amax() < 1e-12);
    }

    /// The default band of the EHL preconditioner (kl = ku = 4) on a matrix
    /// that needs pivoting, against the dense LU (oracle: nalgebra, partial
    /// pivoting; tolerance 1e-12 on the solution and the residual).
    #[test]
    fn default_band_matches_the_dense_lu() {
        let (n, kl, ku) = (40, 4, 4);
        let entry = |i: usize, j: usize| -> f64 {
            // A zero diagonal in every third row (so partial pivoting
            // swaps rows), diagonally dominant otherwise.
            let base = ((i * 7 + j * 11) % 13) as f64 / 13.0 - 0.45;
            match (i == j, i % 3) {
                (true, 0) => 0.0,
                (true, _) => 4.0 + base,
                _ => base,
            }
        };
        let band = |i: usize, j: usize| j + kl >= i && j <= i + ku;
        let mut lu = BandedLu::new(n, kl, ku);
        for i in 0..n {
            for j in 0..n {
                if band(i, j) {
                    lu.add(i, j, entry(i, j));
                }
            }
        }
        let dense =
            nalgebra::DMatrix::from_fn(n, n, |i, j| if band(i, j) { entry(i, j) } else { 0.0 });
        assert!(lu.factor());
        assert!(lu.pivots.iter().enumerate().any(|(k, &p)| p != k));
        let b = nalgebra::DVector::from_fn(n, |i, _| (0.3 * i as f64).sin());
        let mut x = b.as_slice().to_vec();
        lu.solve(&mut x);
        let x = nalgebra::DVector::from_vec(x);
        assert!((&dense * &x - &b).amax() < 1e-12);
        let reference = dense.lu().solve(&b).expect("nonsingular");
        assert!((x - reference).amax() < 1e-12);
    }

    /// `solve_pair` gives each right-hand side exactly what `solve` gives
    /// it (the same operations in the same order; oracle: `solve`, bit for
    /// bit), for the default band (the fixed-width path) and another band
    /// (the general path), both on matrices that need pivoting.
    #[test]
    fn a_pair_of_solves_is_two_solves() {
        for (n, kl, ku) in [(40, 4, 4), (17, 2, 3)] {
            let mut lu = BandedLu::new(n, kl, ku);
            for i in 0..n {
                for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                    let v = ((i * 7 + j * 11) % 13) as f64 / 13.0 - 0.45;
                    let diagonal = if i % 3 == 0 { 0.0 } else { 4.0 };
                    lu.add(i, j, if i == j { diagonal } else { v });
                }
            }
            assert!(lu.factor());
            assert!(lu.pivots.iter().enumerate().any(|(k, &p)| p != k));
            let a: Vec<f64> = (0..n).map(|i| (0.3 * i as f64).sin()).collect();
            let b: Vec<f64> = (0..n).map(|i| 1.0 / (1.0 + i as f64)).collect();
            let (mut a1, mut b1) = (a.clone(), b.clone());
            lu.solve(&mut a1);
            lu.solve(&mut b1);
            let (mut a2, mut b2) = (a, b);
            lu.solve_pair(&mut a2, &mut b2);
            assert_eq!(a1, a2, "band ({kl}, {ku})");
            assert_eq!(b1, b2, "band ({kl}, {ku})");
        }
    }
}
