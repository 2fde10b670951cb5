//! Tridiagonal and cyclic tridiagonal systems, solved by the Thomas algorithm with its steps recorded.

use glam::DVec2;

/// The system A m = d of a C2 spline in the course's scaling (MATH.md), both coordinates at once.
///
/// Row i reads lower_i m_{i-1} + diagonal_i m_i + upper_i m_{i+1} = rhs_i. Open: lower_0 = 0 and
/// upper_{n-1} = 0. Cyclic: lower_0 is the corner entry A[0][n-1] and upper_{n-1} the corner A[n-1][0].
#[derive(Clone, Debug, PartialEq)]
pub struct TridiagonalSystem {
    /// Sub-diagonal (coefficient of m_{i-1}), one per row.
    pub lower: Vec<f64>,
    /// Main diagonal (coefficient of m_i).
    pub diagonal: Vec<f64>,
    /// Super-diagonal (coefficient of m_{i+1}), one per row.
    pub upper: Vec<f64>,
    /// Right-hand sides d_i for x and y.
    pub rhs: Vec<DVec2>,
    /// Whether the corner entries are part of the matrix (closed curve).
    pub cyclic: bool,
    /// What the Thomas algorithm computed, step by step.
    pub steps: ThomasSteps,
}

/// The Thomas algorithm's intermediate values, row by row.
///
/// Forward elimination, i = 0..n: w_i = b_i - a_i c'_{i-1}, c'_i = c_i / w_i,
/// d'_i = (d_i - a_i d'_{i-1}) / w_i (with c'_{-1} = d'_{-1} = 0).
/// Back substitution, i = n-1 down to 0: x_i = d'_i - c'_i x_{i+1} (x_n = 0).
/// For a cyclic system these are the steps on the Sherman-Morrison matrix A' (see [`CyclicCorrection`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ThomasSteps {
    /// w_i, the pivot of row i after elimination.
    pub pivot: Vec<f64>,
    /// c'_i, the eliminated super-diagonal.
    pub upper_prime: Vec<f64>,
    /// d'_i, the eliminated right-hand side.
    pub rhs_prime: Vec<DVec2>,
    /// x_i from back substitution (the slopes, for an open curve).
    pub solution: Vec<DVec2>,
    /// Present for a cyclic system.
    pub cyclic: Option<CyclicCorrection>,
}

/// Sherman-Morrison for a cyclic system: A = A' + u vᵀ with γ = -b_0, u = (γ, 0, .., 0, c_{n-1}),
/// v = (1, 0, .., 0, a_0/γ); A' is A without corners and with b'_0 = b_0 - γ,
/// b'_{n-1} = b_{n-1} - a_0 c_{n-1}/γ. Solve A' y = d and A' z = u by Thomas, then
/// m = y - (v·y)/(1 + v·z) z.
#[derive(Clone, Debug, PartialEq)]
pub struct CyclicCorrection {
    /// γ.
    pub gamma: f64,
    /// z, the solution of A' z = u.
    pub z: Vec<f64>,
    /// (v·y)/(1 + v·z) for x and y.
    pub factor: DVec2,
    /// The slopes m = y - factor z.
    pub solution: Vec<DVec2>,
}
