//! Knot vectors u_0 <= u_1 <= ... <= u_{n+p} for n control points of degree p, and their checks.

use crate::BSplineError;

/// The highest degree the course's B-splines take (1 = the control polygon, 3 = cubic).
pub const MAX_DEGREE: usize = 5;

/// How a knot vector is made for n control points of degree p.
#[derive(Clone, Debug, PartialEq)]
pub enum KnotKind {
    /// p + 1 copies of 0, the interior knots 1, 2, ..., n - p - 1, p + 1 copies of n - p: the curve
    /// starts at P_0 and ends at P_{n-1}, tangent to the control polygon there.
    Clamped,
    /// u_j = j for j = 0..=n+p: every basis function the same shape, shifted; the domain is
    /// [p, n] and the curve starts and ends away from the end control points.
    Uniform,
    /// A closed curve: the uniform knots of n + p control points, the last p of which repeat the
    /// first p ([`crate::BSpline::periodic`]).
    Periodic,
    /// Knots given by the student (checked by [`check_knots`]).
    Custom(Vec<f64>),
}

/// The knot vector of `kind` for `control_count` control points (for [`KnotKind::Periodic`], the
/// distinct ones: the vector is the uniform one of `control_count + degree` points).
///
/// # Errors
/// [`BSplineError::DegreeOutOfRange`], [`BSplineError::TooFewControlPoints`] (fewer than p + 1),
/// and for custom knots those of [`check_knots`].
pub fn knot_vector(
    kind: &KnotKind,
    degree: usize,
    control_count: usize,
) -> Result<Vec<f64>, BSplineError> {
    check_degree(degree)?;
    let needed = if matches!(kind, KnotKind::Periodic) {
        // Wrapping p points needs at least p + 1 distinct ones, and a closed curve at least 3.
        (degree + 1).max(3)
    } else {
        degree + 1
    };
    if control_count < needed {
        return Err(BSplineError::TooFewControlPoints {
            needed,
            got: control_count,
        });
    }
    let n = control_count;
    let p = degree;
    let knots = match kind {
        KnotKind::Clamped => {
            let last = (n - p) as f64;
            let mut knots = vec![0.0; p + 1];
            knots.extend((1..n - p).map(|j| j as f64));
            knots.extend(std::iter::repeat(last).take(p + 1));
            knots
        }
        KnotKind::Uniform => (0..=n + p).map(|j| j as f64).collect(),
        KnotKind::Periodic => (0..=n + 2 * p).map(|j| j as f64).collect(),
        KnotKind::Custom(knots) => {
            check_knots(knots, degree, control_count)?;
            knots.clone()
        }
    };
    Ok(knots)
}

/// The degree must be 1..=[`MAX_DEGREE`].
///
/// # Errors
/// [`BSplineError::DegreeOutOfRange`].
pub fn check_degree(degree: usize) -> Result<(), BSplineError> {
    if (1..=MAX_DEGREE).contains(&degree) {
        Ok(())
    } else {
        Err(BSplineError::DegreeOutOfRange { got: degree })
    }
}

/// Checks a knot vector for `control_count` control points of degree p: n + p + 1 finite knots that
/// never decrease, each value repeated at most p times inside the domain (u_p, u_n) and at most
/// p + 1 times elsewhere, and a domain [u_p, u_n] of positive length.
///
/// # Errors
/// In this order: [`BSplineError::DegreeOutOfRange`], [`BSplineError::TooFewControlPoints`],
/// [`BSplineError::KnotVectorLength`], [`BSplineError::NonFiniteKnot`],
/// [`BSplineError::KnotsDecreasing`], [`BSplineError::EmptyDomain`],
/// [`BSplineError::KnotMultiplicity`].
pub fn check_knots(knots: &[f64], degree: usize, control_count: usize) -> Result<(), BSplineError> {
    check_degree(degree)?;
    let p = degree;
    if control_count < p + 1 {
        return Err(BSplineError::TooFewControlPoints {
            needed: p + 1,
            got: control_count,
        });
    }
    let needed = control_count + p + 1;
    if knots.len() != needed {
        return Err(BSplineError::KnotVectorLength {
            needed,
            got: knots.len(),
        });
    }
    if let Some(index) = knots.iter().position(|u| !u.is_finite()) {
        return Err(BSplineError::NonFiniteKnot { index });
    }
    if let Some(index) = knots.windows(2).position(|pair| pair[1] < pair[0]) {
        return Err(BSplineError::KnotsDecreasing {
            index,
            next: index + 1,
        });
    }
    let (start, end) = (knots[p], knots[control_count]);
    if start >= end {
        return Err(BSplineError::EmptyDomain);
    }
    let mut index = 0;
    while index < knots.len() {
        let value = knots[index];
        let copies = knots[index..].iter().take_while(|&&u| u == value).count();
        let allowed = if value > start && value < end {
            p
        } else {
            p + 1
        };
        if copies > allowed {
            return Err(BSplineError::KnotMultiplicity {
                index,
                needed: allowed,
                got: copies,
            });
        }
        index += copies;
    }
    Ok(())
}

/// How many times `value` appears in the knot vector.
#[must_use]
pub fn multiplicity(knots: &[f64], value: f64) -> usize {
    knots.iter().filter(|&&u| u == value).count()
}

/// The span k with u_k <= u < u_{k+1}, k in p..n (n control points), u_k < u_{k+1}; at the
/// domain's right end u = u_n, the last span of positive length (the curve's limit from the left).
/// `u` must lie in [u_p, u_n].
#[must_use]
pub fn find_span(knots: &[f64], degree: usize, control_count: usize, u: f64) -> usize {
    let above = knots.partition_point(|&knot| knot <= u);
    let mut span = above.saturating_sub(1).clamp(degree, control_count - 1);
    while span > degree && knots[span] == knots[span + 1] {
        span -= 1;
    }
    span
}
