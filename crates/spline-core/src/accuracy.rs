//! How far the computed slopes of a C2 system can be trusted: a forward error bound.
//!
//! Thomas without pivoting solves the system exactly for a nearby matrix, but the slopes are only
//! as good as the system's conditioning allows: with not-a-knot ends and knot gaps whose ratios
//! reach 1e-8, a few digits survive, or none. The bound is LAPACK's (`dgerfs`, Higham, *Accuracy
//! and Stability of Numerical Algorithms*, §7.2 and §15.3): for the computed slopes m̂ with
//! residual r̂ = d - A m̂,
//!
//!   ‖m - m̂‖∞ ≤ ‖ |A⁻¹| g ‖∞,   g = |r̂| + γ (|A| |m̂| + |d|),   γ = [`ROUNDING_ALLOWANCE`] · ε,
//!
//! where γ also covers the rounding of the residual and of the system's own entries. ‖ |A⁻¹| g ‖∞
//! comes from the Thomas pivots when every row is strictly diagonally dominant, and from Hager's
//! estimator otherwise (see [`inverse_weighted_norm`]).

use glam::DVec2;

use crate::slopes::Row;
use crate::tridiagonal::sweep;
use crate::TridiagonalSystem;

/// γ / ε: a few roundings per entry of the residual, of |A| |m̂| and of the assembled rows.
const ROUNDING_ALLOWANCE: f64 = 16.0;

/// The most iterations of Hager's estimator; it usually stops after two.
const MAX_ESTIMATOR_ITERATIONS: usize = 5;

/// The most significant digits an f64 result can have (⌊53 log10 2⌋).
pub const MAX_TRUSTED_DIGITS: u32 = 15;

impl TridiagonalSystem {
    /// A bound on the slopes' error relative to the largest slope, ‖m - m̂‖∞ / ‖m̂‖∞ (see the
    /// module documentation); 0 when every slope is 0 and the system is solved exactly. O(n) time:
    /// one residual pass, and for a system that is not strictly diagonally dominant (not-a-knot
    /// ends, the 3-point parabola) a few Thomas solves with A and Aᵀ.
    pub fn relative_error_bound(&self) -> f64 {
        let slopes = self.solution();
        let mut dominant = DominantBound::new(|i| slopes[i], slopes.len());
        for i in 0..slopes.len() {
            dominant.add(Row {
                lower: self.lower[i],
                diagonal: self.diagonal[i],
                upper: self.upper[i],
                rhs: self.rhs[i],
            });
        }
        if let Some(bound) = dominant.finish(self.cyclic) {
            return bound;
        }
        let largest = slopes.iter().fold(0.0_f64, |largest, slope| {
            largest.max(slope.abs().max_element())
        });
        let weights: Vec<DVec2> = (0..slopes.len())
            .map(|i| self.error_weight(i, slopes))
            .collect();
        let bound = [
            weights.iter().map(|w| w.x).collect::<Vec<_>>(),
            weights.iter().map(|w| w.y).collect(),
        ]
        .iter()
        .map(|weights| self.hager_inverse_weighted_norm(weights))
        .fold(0.0_f64, f64::max);
        relative_to(bound, largest)
    }

    /// The significant digits of the largest slopes that the error bound guarantees,
    /// ⌊-log10 [`Self::relative_error_bound`]⌋ within 0 ..= [`MAX_TRUSTED_DIGITS`].
    #[must_use]
    pub fn trusted_digits(&self) -> u32 {
        trusted_digits_of(self.relative_error_bound())
    }

    /// g_i = |r̂_i| + γ ((|A| |m̂|)_i + |d_i|) for both coordinates, with r̂ = d - A m̂.
    fn error_weight(&self, i: usize, slopes: &[DVec2]) -> DVec2 {
        let gamma = ROUNDING_ALLOWANCE * f64::EPSILON;
        let (product, magnitude) = self.row_terms(i, slopes);
        (self.rhs[i] - product).abs() + gamma * (magnitude + self.rhs[i].abs())
    }

    /// Row i of A m and of |A| |m|: the band, and the corners of a cyclic system.
    fn row_terms(&self, i: usize, m: &[DVec2]) -> (DVec2, DVec2) {
        let rows = m.len();
        let mut product = self.diagonal[i] * m[i];
        let mut magnitude = self.diagonal[i].abs() * m[i].abs();
        // The neighbours' indices wrap only on a cyclic system (no division in the loop).
        let left = if i > 0 {
            Some(i - 1)
        } else {
            self.cyclic.then(|| rows - 1)
        };
        let right = if i + 1 < rows {
            Some(i + 1)
        } else {
            self.cyclic.then_some(0)
        };
        if let Some(left) = left {
            product += self.lower[i] * m[left];
            magnitude += self.lower[i].abs() * m[left].abs();
        }
        if let Some(right) = right {
            product += self.upper[i] * m[right];
            magnitude += self.upper[i].abs() * m[right].abs();
        }
        (product, magnitude)
    }

    /// ‖ |A⁻¹| g ‖∞ for weights g ≥ 0. For strictly diagonally dominant rows, ρ < 1 (natural,
    /// clamped, periodic; a cyclic system always is, for increasing knots), Varah's
    /// ‖(D⁻¹A)⁻¹‖∞ ≤ 1 / (1 - ρ) with D = diag(b) gives ‖ |A⁻¹| g ‖∞ ≤ max_i (g_i / |b_i|) / (1 - ρ),
    /// computed in [`DominantBound`]'s one pass. Otherwise, here:
    /// ‖ |A⁻¹| g ‖∞ = ‖A⁻¹ diag(g)‖∞ = ‖diag(g) A⁻ᵀ‖₁ for weights g ≥ 0 of one coordinate, estimated
    /// by Hager's method with Higham's extra test vector ([`hager_one_norm`]): for the rows that are
    /// not diagonally dominant (not-a-knot ends, the 3-point parabola).
    fn hager_inverse_weighted_norm(&self, weights: &[f64]) -> f64 {
        let (lower_t, upper_t) = self.transposed_band();
        let apply = |vector: &[f64]| -> Vec<f64> {
            let solved = band_solve(&lower_t, &self.diagonal, &upper_t, vector);
            solved.iter().zip(weights).map(|(x, g)| x * g).collect()
        };
        let apply_transpose = |vector: &[f64]| -> Vec<f64> {
            let weighted: Vec<f64> = vector.iter().zip(weights).map(|(x, g)| x * g).collect();
            band_solve(&self.lower, &self.diagonal, &self.upper, &weighted)
        };
        hager_one_norm(weights.len(), apply, apply_transpose)
    }

    /// The off-diagonals of Aᵀ of an open system: lowerᵀ_i = c_{i-1}, upperᵀ_i = a_{i+1}.
    fn transposed_band(&self) -> (Vec<f64>, Vec<f64>) {
        let rows = self.diagonal.len();
        let lower = (0..rows)
            .map(|i| if i == 0 { 0.0 } else { self.upper[i - 1] })
            .collect();
        let upper = (0..rows)
            .map(|i| {
                if i + 1 == rows {
                    0.0
                } else {
                    self.lower[i + 1]
                }
            })
            .collect();
        (lower, upper)
    }
}

/// [`TridiagonalSystem::relative_error_bound`] in one pass over the rows and the computed slopes
/// m̂ (`slope(i)`, i < `count`), given row by row to [`Self::add`], when Varah's bound applies: every
/// row strictly diagonally dominant, ρ = max_i (|a_i| + |c_i|) / |b_i| < 1, or a cyclic system
/// (periodic rows always are, for increasing knots). Then ‖ |A⁻¹| g ‖∞ ≤ max_i (g_i / |b_i|) / (1 - ρ),
/// with g_i = |r̂_i| + γ ((|A| |m̂|)_i + |d_i|) and r̂ = d - A m̂, relative to ‖m̂‖∞. Otherwise
/// (not-a-knot ends, the 3-point parabola) [`Self::finish`] gives None: Hager's estimator is needed.
///
/// The rows are those of [`crate::slopes::for_each_row`]: an open system's a_0 and c_{n-1} are 0, a
/// cyclic one's are the corners, so m̂_{i-1} and m̂_{i+1} wrap around without a test. This is what a
/// curve solve that records no system computes ([`crate::solve_curve`]).
pub(crate) struct DominantBound<S> {
    slope: S,
    count: usize,
    row: usize,
    left: DVec2,
    here: DVec2,
    largest: f64,
    dominance: f64,
    scaled: DVec2,
}

impl<S: Fn(usize) -> DVec2> DominantBound<S> {
    /// A bound over `count` rows whose slopes `slope` gives.
    pub(crate) fn new(slope: S, count: usize) -> Self {
        let (left, here) = (slope(count - 1), slope(0));
        Self {
            slope,
            count,
            row: 0,
            left,
            here,
            largest: 0.0,
            dominance: 0.0,
            scaled: DVec2::ZERO,
        }
    }

    /// Takes the next row.
    #[inline]
    pub(crate) fn add(&mut self, row: Row) {
        let gamma = ROUNDING_ALLOWANCE * f64::EPSILON;
        let next = if self.row + 1 == self.count {
            0
        } else {
            self.row + 1
        };
        let right = (self.slope)(next);
        let (left, here) = (self.left, self.here);
        let product = row.lower * left + row.diagonal * here + row.upper * right;
        let magnitude = row.lower.abs() * left.abs()
            + row.diagonal.abs() * here.abs()
            + row.upper.abs() * right.abs();
        let weight = (row.rhs - product).abs() + gamma * (magnitude + row.rhs.abs());
        let diagonal = row.diagonal.abs();
        self.largest = self.largest.max(here.abs().max_element());
        self.dominance = self
            .dominance
            .max((row.lower.abs() + row.upper.abs()) / diagonal);
        self.scaled = self.scaled.max(weight / diagonal);
        (self.left, self.here, self.row) = (here, right, self.row + 1);
    }

    /// The relative bound, or None when the rows are not all strictly dominant and not `cyclic`.
    pub(crate) fn finish(self, cyclic: bool) -> Option<f64> {
        (self.dominance < 1.0 || cyclic).then(|| {
            let bound = self.scaled.max_element() / (1.0 - self.dominance.min(1.0 - f64::EPSILON));
            relative_to(bound, self.largest)
        })
    }
}

/// The significant digits a relative error `bound` guarantees, ⌊-log10 bound⌋ within
/// 0 ..= [`MAX_TRUSTED_DIGITS`] (a NaN bound guarantees none).
pub(crate) fn trusted_digits_of(bound: f64) -> u32 {
    if bound.is_nan() || bound >= 1.0 {
        return 0;
    }
    let digits = -bound.log10();
    // `as` saturates: an infinite number of digits (a zero bound) becomes u32::MAX.
    (digits.floor() as u32).min(MAX_TRUSTED_DIGITS)
}

/// `bound` / `largest`, and 0 for a zero bound (every slope 0, solved exactly).
fn relative_to(bound: f64, largest: f64) -> f64 {
    if bound == 0.0 {
        0.0
    } else {
        bound / largest
    }
}

/// x with A x = v for the open band (lower, diagonal, upper), by the slopes' own Thomas sweep.
fn band_solve(lower: &[f64], diagonal: &[f64], upper: &[f64], v: &[f64]) -> Vec<f64> {
    sweep(lower, diagonal, upper, v.iter().copied()).solution
}

/// An estimate of ‖M‖₁ (a lower bound, nearly always within a factor 3, usually exact) of an n × n
/// matrix known through products M v (`apply`) and Mᵀ v (`apply_transpose`): Hager's method
/// (LAPACK `dlacon`), then the larger of its result and 2 ‖M b‖₁ / (3n) for Higham's vector
/// b_i = (-1)^i (1 + i/(n-1)), which catches the matrices that mislead the first part.
fn hager_one_norm(
    n: usize,
    apply: impl Fn(&[f64]) -> Vec<f64>,
    apply_transpose: impl Fn(&[f64]) -> Vec<f64>,
) -> f64 {
    if n == 0 {
        return 0.0;
    }
    let one_norm = |v: &[f64]| v.iter().map(|x| x.abs()).sum::<f64>();
    let mut x = vec![1.0 / n as f64; n];
    let mut estimate = 0.0_f64;
    let mut previous_index = None;
    for _ in 0..MAX_ESTIMATOR_ITERATIONS {
        let y = apply(&x);
        estimate = estimate.max(one_norm(&y));
        let signs: Vec<f64> = y
            .iter()
            .map(|&value| if value < 0.0 { -1.0 } else { 1.0 })
            .collect();
        let z = apply_transpose(&signs);
        let (index, largest) =
            z.iter()
                .enumerate()
                .fold((0, f64::NEG_INFINITY), |best, (i, value)| {
                    if value.abs() > best.1 {
                        (i, value.abs())
                    } else {
                        best
                    }
                });
        let along_x: f64 = z.iter().zip(&x).map(|(z, x)| z * x).sum();
        if largest <= along_x || previous_index == Some(index) {
            break;
        }
        previous_index = Some(index);
        x = vec![0.0; n];
        x[index] = 1.0;
    }
    let alternating: Vec<f64> = (0..n)
        .map(|i| {
            let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
            sign * (1.0 + i as f64 / (n.max(2) - 1) as f64)
        })
        .collect();
    estimate.max(2.0 * one_norm(&apply(&alternating)) / (3.0 * n as f64))
}
