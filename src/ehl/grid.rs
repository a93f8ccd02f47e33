//! Uniform grid of the dimensionless line-contact problem.
//!
//! X = x/a with a the reference (Hertz) half-width; nodes X_i = X_in + i dX,
//! i = 0..N-1, dX = (X_out - X_in)/(N - 1). Pressures are piecewise constant
//! over the elements [X_i - dX/2, X_i + dX/2] for the deformation integral
//! (see [`super::deformation`]).

/// A uniform one-dimensional grid in units of the reference half-width.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Node positions X_i [-].
    pub x: Vec<f64>,
    /// Node spacing dX [-].
    pub dx: f64,
}

impl Grid {
    /// N nodes from `inlet` to `outlet` (caller validates N >= 2, inlet < outlet).
    pub fn new(nodes: usize, inlet: f64, outlet: f64) -> Self {
        let dx = (outlet - inlet) / (nodes - 1) as f64;
        let x = (0..nodes).map(|i| inlet + i as f64 * dx).collect();
        Grid { x, dx }
    }

    pub fn len(&self) -> usize {
        self.x.len()
    }

    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Linear interpolation of nodal values `f` at position `xq` (clamped to the domain).
    pub fn interpolate(&self, f: &[f64], xq: f64) -> f64 {
        let n = self.len();
        let s = ((xq - self.x[0]) / self.dx).clamp(0.0, (n - 1) as f64);
        let i = (s.floor() as usize).min(n - 2);
        let t = s - i as f64;
        f[i] * (1.0 - t) + f[i + 1] * t
    }

    /// Four-point (cubic) Lagrange interpolation of nodal values `f` at `xq`
    /// (clamped to the domain; the stencil is shifted inwards at the ends).
    /// Used to carry a coarse-grid solution to a finer grid: unlike linear
    /// interpolation it leaves no O(1) kinks in the second differences that the
    /// Poiseuille term of the Reynolds equation would see.
    pub fn interpolate_cubic(&self, f: &[f64], xq: f64) -> f64 {
        let n = self.len();
        if n < 4 {
            return self.interpolate(f, xq);
        }
        let s = ((xq - self.x[0]) / self.dx).clamp(0.0, (n - 1) as f64);
        let i = (s.floor() as usize).clamp(1, n - 3);
        let t = s - i as f64;
        // Lagrange basis on the nodes i-1, i, i+1, i+2 (t measured from node i).
        let w_m = -t * (t - 1.0) * (t - 2.0) / 6.0;
        let w_0 = (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0;
        let w_1 = -(t + 1.0) * t * (t - 2.0) / 2.0;
        let w_2 = (t + 1.0) * t * (t - 1.0) / 6.0;
        w_m * f[i - 1] + w_0 * f[i] + w_1 * f[i + 1] + w_2 * f[i + 2]
    }
}
