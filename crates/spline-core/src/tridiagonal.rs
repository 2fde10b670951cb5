//! Tridiagonal and cyclic tridiagonal systems, solved by the Thomas algorithm with its steps recorded.

use core::ops::{Div, Mul, Sub};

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

impl TridiagonalSystem {
    /// Solves A m = d and records the steps: the Thomas algorithm for an open system, Sherman-Morrison
    /// on top of it for a cyclic one (see [`ThomasSteps`] and [`CyclicCorrection`]). O(n) time and
    /// memory; no pivoting, which is stable for the strictly diagonally dominant rows of the natural,
    /// clamped and periodic splines.
    ///
    /// The rows come in as the four equally long columns of [`TridiagonalSystem`]; a cyclic system has
    /// at least 3 rows (a closed curve at least 3 points).
    pub(crate) fn solved(
        lower: Vec<f64>,
        diagonal: Vec<f64>,
        upper: Vec<f64>,
        rhs: Vec<DVec2>,
        cyclic: bool,
    ) -> Self {
        let steps = if cyclic {
            cyclic_thomas(&lower, &diagonal, &upper, &rhs)
        } else {
            thomas(&lower, &diagonal, &upper, &rhs)
        };
        Self {
            lower,
            diagonal,
            upper,
            rhs,
            cyclic,
            steps,
        }
    }

    /// The solution m of A m = d: [`ThomasSteps::solution`] for an open system,
    /// [`CyclicCorrection::solution`] (m = y - factor z) for a cyclic one.
    pub fn solution(&self) -> &[DVec2] {
        match &self.steps.cyclic {
            Some(correction) => &correction.solution,
            None => &self.steps.solution,
        }
    }

    /// Whether every entry, right-hand side and recorded step is a finite number.
    pub(crate) fn is_finite(&self) -> bool {
        let steps = &self.steps;
        let numbers = [
            &self.lower,
            &self.diagonal,
            &self.upper,
            &steps.pivot,
            &steps.upper_prime,
        ];
        let vectors = [&self.rhs, &steps.rhs_prime, &steps.solution];
        numbers
            .iter()
            .all(|column| column.iter().all(|value| value.is_finite()))
            && vectors
                .iter()
                .all(|column| column.iter().all(|value| value.is_finite()))
            && steps.cyclic.as_ref().map_or(true, |correction| {
                correction.gamma.is_finite()
                    && correction.factor.is_finite()
                    && correction.z.iter().all(|value| value.is_finite())
                    && correction.solution.iter().all(|value| value.is_finite())
            })
    }
}

/// The Thomas algorithm on the tridiagonal band of the rows (a_0 and c_{n-1}, the corners of a cyclic
/// system, are not part of it): forward elimination, then back substitution, both coordinates at once.
fn thomas(lower: &[f64], diagonal: &[f64], upper: &[f64], rhs: &[DVec2]) -> ThomasSteps {
    let (pivot, upper_prime) = eliminate(lower, diagonal, upper);
    let (rhs_prime, solution) = substitute(lower, &pivot, &upper_prime, rhs.iter().copied());
    ThomasSteps {
        pivot,
        upper_prime,
        rhs_prime,
        solution,
        cyclic: None,
    }
}

/// The pivots and eliminated super-diagonal of the band: w_0 = b_0, c'_0 = c_0 / w_0,
/// w_i = b_i - a_i c'_{i-1}, c'_i = c_i / w_i, and c'_{n-1} = 0 (there is no m_n).
fn eliminate(lower: &[f64], diagonal: &[f64], upper: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let rows = diagonal.len();
    let mut pivot = Vec::with_capacity(rows);
    let mut upper_prime = Vec::with_capacity(rows);
    let mut previous_upper_prime = 0.0;
    for (i, (&b, &c)) in diagonal.iter().zip(upper).enumerate() {
        let a = if i == 0 { 0.0 } else { lower[i] };
        let w = b - a * previous_upper_prime;
        let c = if i + 1 == rows { 0.0 } else { c };
        previous_upper_prime = c / w;
        pivot.push(w);
        upper_prime.push(previous_upper_prime);
    }
    (pivot, upper_prime)
}

/// Forward substitution d'_0 = d_0 / w_0, d'_i = (d_i - a_i d'_{i-1}) / w_i, then back substitution
/// x_{n-1} = d'_{n-1}, x_i = d'_i - c'_i x_{i+1}; returns (d', x). Generic so that the slopes (DVec2:
/// x and y in one sweep) and Sherman-Morrison's z (f64) share one implementation.
fn substitute<T>(
    lower: &[f64],
    pivot: &[f64],
    upper_prime: &[f64],
    rhs: impl Iterator<Item = T>,
) -> (Vec<T>, Vec<T>)
where
    T: Copy + Default + Sub<Output = T> + Mul<f64, Output = T> + Div<f64, Output = T>,
{
    let mut rhs_prime = Vec::with_capacity(pivot.len());
    let mut previous = T::default();
    for (i, (d, &w)) in rhs.zip(pivot).enumerate() {
        previous = if i == 0 {
            d / w
        } else {
            (d - previous * lower[i]) / w
        };
        rhs_prime.push(previous);
    }
    let mut solution = rhs_prime.clone();
    for i in (0..solution.len().saturating_sub(1)).rev() {
        solution[i] = solution[i] - solution[i + 1] * upper_prime[i];
    }
    (rhs_prime, solution)
}

/// A cyclic system by Sherman-Morrison (see [`CyclicCorrection`]): A = A' + u vᵀ with γ = -b_0,
/// u = (γ, 0, .., 0, c_{n-1}), v = (1, 0, .., 0, a_0/γ), b'_0 = b_0 - γ,
/// b'_{n-1} = b_{n-1} - a_0 c_{n-1}/γ; Thomas on A' gives y (A' y = d) and z (A' z = u), and
/// m = y - (v·y)/(1 + v·z) z.
fn cyclic_thomas(lower: &[f64], diagonal: &[f64], upper: &[f64], rhs: &[DVec2]) -> ThomasSteps {
    let rows = diagonal.len();
    let last = rows - 1;
    let (corner_top, corner_bottom) = (lower[0], upper[last]);
    let gamma = -diagonal[0];
    let mut reduced = diagonal.to_vec();
    reduced[0] -= gamma;
    reduced[last] -= corner_top * corner_bottom / gamma;

    let mut steps = thomas(lower, &reduced, upper, rhs);
    let u = (0..rows).map(|i| match i {
        0 => gamma,
        _ if i == last => corner_bottom,
        _ => 0.0,
    });
    let (_, z) = substitute(lower, &steps.pivot, &steps.upper_prime, u);
    let v_last = corner_top / gamma;
    let y = &steps.solution;
    let factor = (y[0] + y[last] * v_last) / (1.0 + z[0] + z[last] * v_last);
    let solution = y.iter().zip(&z).map(|(&y, &z)| y - factor * z).collect();
    steps.cyclic = Some(CyclicCorrection {
        gamma,
        z,
        factor,
        solution,
    });
    steps
}
