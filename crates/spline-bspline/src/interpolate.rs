//! The bridge to the course: the C² interpolating spline through Q_0 .. Q_{n-1} at the knots
//! u_0 < ... < u_{n-1} is a cubic B-spline, whose control points solve a tridiagonal system.
//!
//! Natural and clamped: the knot vector u_0 ×4, u_1, ..., u_{n-2}, u_{n-1} ×4 has n + 2 control
//! points; P_0 = Q_0 and P_{n+1} = Q_{n-1} (the clamped ends pass through them), and the unknowns
//! P_1 .. P_n solve the rows C''(u_0) = 0 (clamped: C'(u_0) = m_0), C(u_i) = Q_i for i = 1..n-2
//! (at a simple knot only N_{i}, N_{i+1}, N_{i+2} are nonzero: three entries), and C''(u_{n-1}) = 0
//! (C'(u_{n-1}) = m_{n-1}).
//! Not-a-knot: u_1 and u_{n-2} are left out of the knot vector, so the cubic is one polynomial on
//! [u_0, u_2] and on [u_{n-3}, u_{n-1}]; n control points, P_0 = Q_0, P_{n-1} = Q_{n-1}, and
//! C(u_i) = Q_i for i = 1..n-2. The first and last rows have a fourth entry, removed by subtracting
//! a multiple of their neighbour row (as MATH.md does for the Hermite not-a-knot rows).

use glam::DVec2;
use spline_core::{knots, Parametrization, SplineError, TridiagonalSystem};

use crate::basis::basis_derivatives;
use crate::knots::find_span;
use crate::{BSpline, BSplineError};

/// The fewest points of a not-a-knot interpolation by a cubic B-spline.
pub const MIN_POINTS_NOT_A_KNOT_BSPLINE: usize = 4;

/// How the ends of the interpolating cubic are fixed.
#[derive(Clone, Debug, PartialEq)]
pub enum EndCondition {
    /// C'' = 0 at both ends.
    Natural,
    /// C' given at both ends (dC/du).
    Clamped {
        /// m_0.
        start: DVec2,
        /// m_{n-1}.
        end: DVec2,
    },
    /// C''' continuous at u_1 and u_{n-2}.
    NotAKnot,
}

/// The interpolating cubic B-spline and the system its control points solved.
#[derive(Clone, Debug, PartialEq)]
pub struct Interpolation {
    /// The curve: it passes through every Q_i at u_i.
    pub curve: BSpline,
    /// The course's knots u_i (the parameters of the points).
    pub parameters: Vec<f64>,
    /// The tridiagonal system in the unknown control points (P_1 .. P_n, or P_1 .. P_{n-2} for
    /// not-a-knot), with the Thomas algorithm's steps.
    pub system: TridiagonalSystem,
}

/// One row of the system: its nonzero entries (column, value) and right-hand side.
struct Row {
    entries: Vec<(usize, f64)>,
    rhs: DVec2,
}

impl Row {
    fn at(&self, column: usize) -> f64 {
        self.entries
            .iter()
            .find(|(c, _)| *c == column)
            .map_or(0.0, |(_, value)| *value)
    }

    /// This row minus `factor` times `other`, with the entry at `removed` dropped (it is zero then).
    fn minus(&self, factor: f64, other: &Row, removed: usize) -> Row {
        let mut columns: Vec<usize> = self
            .entries
            .iter()
            .chain(&other.entries)
            .map(|(c, _)| *c)
            .filter(|&c| c != removed)
            .collect();
        columns.sort_unstable();
        columns.dedup();
        Row {
            entries: columns
                .into_iter()
                .map(|c| (c, self.at(c) - factor * other.at(c)))
                .collect(),
            rhs: self.rhs - other.rhs * factor,
        }
    }
}

/// The cubic B-spline through `points` at the knots of `parametrization` (the course's u_i; open
/// curves only), with `end`'s end conditions: the same curve as spline-core's natural, clamped
/// and not-a-knot splines of those points and knots.
///
/// # Errors
/// [`BSplineError::Interpolation`] with the curve core's errors: too few points (2, 4 for
/// not-a-knot), non-finite coordinates or end slopes, and those of [`spline_core::knots()`];
/// [`BSplineError::Overflow`].
pub fn interpolate(
    points: &[DVec2],
    parametrization: &Parametrization,
    end: &EndCondition,
) -> Result<Interpolation, BSplineError> {
    let needed = if matches!(end, EndCondition::NotAKnot) {
        MIN_POINTS_NOT_A_KNOT_BSPLINE
    } else {
        2
    };
    if points.len() < needed {
        return Err(SplineError::TooFewPoints {
            needed,
            got: points.len(),
        }
        .into());
    }
    if let EndCondition::Clamped { start, end } = end {
        if let Some(index) = [start, end].iter().position(|slope| !slope.is_finite()) {
            return Err(SplineError::NonFiniteEndSlope { index }.into());
        }
    }
    let parameters = knots(points, false, parametrization)?;
    let n = points.len();
    let (first, last) = (parameters[0], parameters[n - 1]);
    let interior = if matches!(end, EndCondition::NotAKnot) {
        &parameters[2..n - 2]
    } else {
        &parameters[1..n - 1]
    };
    let mut knot_vector = vec![first; 4];
    knot_vector.extend_from_slice(interior);
    knot_vector.extend([last; 4]);
    let control_count = knot_vector.len() - 4;
    // (u, derivative order, right-hand side) of each row.
    let conditions: Vec<(f64, usize, DVec2)> = match end {
        EndCondition::NotAKnot => (1..n - 1).map(|i| (parameters[i], 0, points[i])).collect(),
        EndCondition::Natural | EndCondition::Clamped { .. } => {
            let (order, start, finish) = match end {
                EndCondition::Clamped { start, end } => (1, *start, *end),
                _ => (2, DVec2::ZERO, DVec2::ZERO),
            };
            std::iter::once((first, order, start))
                .chain((1..n - 1).map(|i| (parameters[i], 0, points[i])))
                .chain(std::iter::once((last, order, finish)))
                .collect()
        }
    };
    // The unknowns are the control points 1 ..= control_count - 2: column c - 1 for point c.
    let known = |c: usize| match c {
        0 => Some(points[0]),
        c if c == control_count - 1 => Some(points[n - 1]),
        _ => None,
    };
    let mut rows: Vec<Row> = conditions
        .iter()
        .map(|&(u, order, rhs)| {
            let span = find_span(&knot_vector, 3, control_count, u);
            let basis = &basis_derivatives(&knot_vector, 3, span, u, order)[order];
            let mut row = Row {
                entries: Vec::with_capacity(4),
                rhs,
            };
            for (r, &value) in basis.iter().enumerate() {
                let c = span - 3 + r;
                match known(c) {
                    Some(point) => row.rhs -= point * value,
                    None if value != 0.0 => row.entries.push((c - 1, value)),
                    None => {}
                }
            }
            row
        })
        .collect();
    let m = rows.len();
    if m >= 3 {
        if rows[0].at(2) != 0.0 {
            let factor = rows[0].at(2) / rows[1].at(2);
            rows[0] = rows[0].minus(factor, &rows[1], 2);
        }
        if rows[m - 1].at(m - 3) != 0.0 {
            let factor = rows[m - 1].at(m - 3) / rows[m - 2].at(m - 3);
            rows[m - 1] = rows[m - 1].minus(factor, &rows[m - 2], m - 3);
        }
    }
    let lower = (0..m)
        .map(|i| if i == 0 { 0.0 } else { rows[i].at(i - 1) })
        .collect();
    let diagonal = (0..m).map(|i| rows[i].at(i)).collect();
    let upper = (0..m)
        .map(|i| if i + 1 == m { 0.0 } else { rows[i].at(i + 1) })
        .collect();
    let rhs = rows.iter().map(|row| row.rhs).collect();
    let system = TridiagonalSystem::solved(lower, diagonal, upper, rhs, false);
    let mut control = Vec::with_capacity(control_count);
    control.push(points[0]);
    control.extend_from_slice(system.solution());
    control.push(points[n - 1]);
    let curve = BSpline::new(3, knot_vector, control, None).map_err(|error| match error {
        BSplineError::NonFiniteControlPoint { .. } => BSplineError::Overflow,
        other => other,
    })?;
    Ok(Interpolation {
        curve,
        parameters,
        system,
    })
}
