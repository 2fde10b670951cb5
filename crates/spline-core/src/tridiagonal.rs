//! Tridiagonal and cyclic tridiagonal systems, solved by the Thomas algorithm with its steps recorded.

use core::ops::{Mul, Sub};

use glam::DVec2;

use crate::finite::{all_finite, all_finite_vectors};

/// The system A m = d of a C2 spline in the course's scaling (MATH.md), both coordinates at once.
///
/// Row i reads lower_i m_{i-1} + diagonal_i m_i + upper_i m_{i+1} = rhs_i. Open: lower_0 = 0 and
/// upper_{n-1} = 0. Cyclic: lower_0 is the corner entry `A[0][n-1]` and upper_{n-1} the corner `A[n-1][0]`.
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
    #[must_use]
    pub fn solved(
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
    #[must_use]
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
        numbers.iter().all(|column| all_finite(column))
            && vectors.iter().all(|column| all_finite_vectors(column))
            && steps.cyclic.as_ref().map_or(true, |correction| {
                all_finite(&[correction.gamma, correction.factor.x, correction.factor.y])
                    && all_finite(&correction.z)
                    && all_finite_vectors(&correction.solution)
            })
    }
}

/// The Thomas algorithm on the tridiagonal band of the rows, both coordinates at once (a_0 and
/// c_{n-1}, the corners of a cyclic system, are not part of the band).
fn thomas(lower: &[f64], diagonal: &[f64], upper: &[f64], rhs: &[DVec2]) -> ThomasSteps {
    let Sweep {
        pivot,
        upper_prime,
        rhs_prime,
        solution,
    } = sweep(lower, diagonal, upper, rhs.iter().copied());
    ThomasSteps {
        pivot,
        upper_prime,
        rhs_prime,
        solution,
        cyclic: None,
    }
}

/// Every value one Thomas sweep produces.
pub(crate) struct Sweep<T> {
    pivot: Vec<f64>,
    upper_prime: Vec<f64>,
    rhs_prime: Vec<T>,
    pub(crate) solution: Vec<T>,
}

/// One Thomas sweep over the band: forward elimination w_i = b_i - a_i c'_{i-1}, c'_i = c_i / w_i,
/// d'_i = (d_i - a_i d'_{i-1}) / w_i with c'_{-1} = d'_{-1} = 0 and c'_{n-1} = 0 (there is no m_n),
/// then back substitution x_{n-1} = d'_{n-1}, x_i = d'_i - c'_i x_{i+1}.
///
/// Generic so that the slopes (DVec2: x and y in one sweep) and Sherman-Morrison's z (f64) share one
/// implementation. d' is multiplied by 1/w_i, which takes the division off the chain from row to row.
pub(crate) fn sweep<T>(
    lower: &[f64],
    diagonal: &[f64],
    upper: &[f64],
    rhs: impl Iterator<Item = T>,
) -> Sweep<T>
where
    T: Copy + Default + Sub<Output = T> + Mul<f64, Output = T>,
{
    let rows = diagonal.len();
    let mut pivot = Vec::with_capacity(rows);
    let mut upper_prime = Vec::with_capacity(rows);
    let mut rhs_prime = Vec::with_capacity(rows);
    let (mut previous_upper, mut previous_rhs) = (0.0, T::default());
    for (i, (((&a, &b), &c), d)) in lower.iter().zip(diagonal).zip(upper).zip(rhs).enumerate() {
        let a = if i == 0 { 0.0 } else { a };
        let c = if i + 1 == rows { 0.0 } else { c };
        let w = b - a * previous_upper;
        previous_upper = c / w;
        previous_rhs = (d - previous_rhs * a) * (1.0 / w);
        pivot.push(w);
        upper_prime.push(previous_upper);
        rhs_prime.push(previous_rhs);
    }
    let mut solution = rhs_prime.clone();
    for i in (0..rows.saturating_sub(1)).rev() {
        solution[i] = solution[i] - solution[i + 1] * upper_prime[i];
    }
    Sweep {
        pivot,
        upper_prime,
        rhs_prime,
        solution,
    }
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
    let z = sweep(lower, &reduced, upper, u).solution;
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

#[cfg(test)]
mod tests {
    use super::*;

    const TOLERANCE: f64 = 1e-12;

    /// A m for the rows, with the corners when `cyclic` (the independent truth the solves must meet).
    fn multiply(
        lower: &[f64],
        diagonal: &[f64],
        upper: &[f64],
        m: &[DVec2],
        cyclic: bool,
    ) -> Vec<DVec2> {
        let rows = diagonal.len();
        (0..rows)
            .map(|i| {
                let mut row = diagonal[i] * m[i];
                if i > 0 || cyclic {
                    row += lower[i] * m[(i + rows - 1) % rows];
                }
                if i + 1 < rows || cyclic {
                    row += upper[i] * m[(i + 1) % rows];
                }
                row
            })
            .collect()
    }

    fn known_slopes() -> Vec<DVec2> {
        vec![
            DVec2::new(1.0, 2.0),
            DVec2::new(3.0, -1.0),
            DVec2::new(0.0, 5.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(-4.0, 0.5),
        ]
    }

    fn assert_all_close(actual: &[DVec2], expected: &[DVec2]) {
        assert_eq!(actual.len(), expected.len());
        for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
            assert!(a.abs_diff_eq(*e, TOLERANCE), "row {i}: {a} vs {e}");
        }
    }

    #[test]
    fn thomas_solves_the_course_matrix_and_records_its_recurrences() {
        // The notes' uniform natural matrix: 2 1 / 1 4 1 / ... / 1 2.
        let (lower, diagonal, upper) = (
            vec![0.0, 1.0, 1.0, 1.0, 1.0],
            vec![2.0, 4.0, 4.0, 4.0, 2.0],
            vec![1.0, 1.0, 1.0, 1.0, 0.0],
        );
        let m = known_slopes();
        let rhs = multiply(&lower, &diagonal, &upper, &m, false);
        let system = TridiagonalSystem::solved(lower, diagonal, upper, rhs, false);
        assert_all_close(system.solution(), &m);

        let steps = &system.steps;
        assert!(steps.cyclic.is_none());
        assert_eq!(steps.pivot[0], 2.0);
        assert_eq!(steps.upper_prime[0], 0.5);
        for i in 1..m.len() {
            let w = system.diagonal[i] - system.lower[i] * steps.upper_prime[i - 1];
            assert_eq!(steps.pivot[i], w, "w_{i}");
            let d = (system.rhs[i] - system.lower[i] * steps.rhs_prime[i - 1]) / w;
            assert!(steps.rhs_prime[i].abs_diff_eq(d, TOLERANCE), "d'_{i}");
        }
        assert_eq!(steps.upper_prime[4], 0.0);
        assert_eq!(steps.solution[4], steps.rhs_prime[4]);
        for i in 0..4 {
            assert_eq!(
                steps.solution[i],
                steps.rhs_prime[i] - steps.upper_prime[i] * steps.solution[i + 1],
                "x_{i}"
            );
        }
    }

    #[test]
    fn one_and_two_row_systems_are_solved_too() {
        let one = TridiagonalSystem::solved(
            vec![0.0],
            vec![4.0],
            vec![0.0],
            vec![DVec2::new(8.0, -2.0)],
            false,
        );
        assert_eq!(one.solution(), &[DVec2::new(2.0, -0.5)]);
        let m = vec![DVec2::new(1.0, 1.0), DVec2::new(-1.0, 3.0)];
        let (lower, diagonal, upper) = (vec![0.0, 1.0], vec![2.0, 2.0], vec![1.0, 0.0]);
        let rhs = multiply(&lower, &diagonal, &upper, &m, false);
        assert_all_close(
            TridiagonalSystem::solved(lower, diagonal, upper, rhs, false).solution(),
            &m,
        );
    }

    #[test]
    fn sherman_morrison_solves_the_cyclic_system_with_its_corners() {
        // A periodic spline's rows: h = 1, 2, 0.5, 3, 1.5 (row i: h_i, 2h_i + 2h_{i-1}, h_{i-1}).
        let h = [1.0, 2.0, 0.5, 3.0, 1.5];
        let rows = h.len();
        let previous = |i: usize| h[(i + rows - 1) % rows];
        let lower: Vec<f64> = (0..rows).map(|i| h[i]).collect();
        let diagonal: Vec<f64> = (0..rows).map(|i| 2.0 * (h[i] + previous(i))).collect();
        let upper: Vec<f64> = (0..rows).map(previous).collect();
        let m = known_slopes();
        let rhs = multiply(&lower, &diagonal, &upper, &m, true);
        let system = TridiagonalSystem::solved(
            lower.clone(),
            diagonal.clone(),
            upper.clone(),
            rhs.clone(),
            true,
        );
        assert_all_close(system.solution(), &m);

        let correction = system
            .steps
            .cyclic
            .as_ref()
            .expect("a cyclic system records its correction");
        assert_eq!(correction.gamma, -diagonal[0]);
        // A' is A without corners, b'_0 = b_0 - γ, b'_{n-1} = b_{n-1} - a_0 c_{n-1}/γ.
        let mut reduced = diagonal.clone();
        reduced[0] -= correction.gamma;
        reduced[rows - 1] -= lower[0] * upper[rows - 1] / correction.gamma;
        let y = &system.steps.solution;
        assert_all_close(&multiply(&lower, &reduced, &upper, y, false), &rhs);
        let z: Vec<DVec2> = correction.z.iter().map(|&z| DVec2::splat(z)).collect();
        let mut u = vec![DVec2::ZERO; rows];
        u[0] = DVec2::splat(correction.gamma);
        u[rows - 1] = DVec2::splat(upper[rows - 1]);
        assert_all_close(&multiply(&lower, &reduced, &upper, &z, false), &u);
        let corrected: Vec<DVec2> = y
            .iter()
            .zip(&correction.z)
            .map(|(&y, &z)| y - correction.factor * z)
            .collect();
        assert_all_close(&correction.solution, &corrected);
    }
}
