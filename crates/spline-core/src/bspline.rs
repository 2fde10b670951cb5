//! The uniform cubic B-spline on the control points D_0 .. D_{n-1}: an approximating curve (it
//! passes near the points, not through them) that is C2 everywhere, the compare curve that answers
//! "what if the curve did not have to interpolate?".
//!
//! Segment k, for t in [0, 1], is drawn by D_k .. D_{k+3} (indices modulo n when closed):
//!   S_k(t) = (1/6) [1 t t² t³] M_S [D_k D_{k+1} D_{k+2} D_{k+3}]ᵀ,
//!   M_S = [[1, 4, 1, 0], [-3, 0, 3, 0], [3, -6, 3, 0], [-1, 3, -3, 1]],
//! so an open curve has n - 3 segments (it needs 4 points) and a closed one n (it needs 3). The
//! segment drawn by D_k .. D_{k+3} lies beside the interpolating curve's interval k + 1, from D_{k+1}
//! to D_{k+2}. Its Bézier points are the "1/3, 2/3 rule": B1, B2 divide the leg D_{k+1} D_{k+2} in
//! thirds, and B0, B3 are the middles of the thirds beside the joints, B0 = (D_k + 4 D_{k+1} + D_{k+2})/6.
//!
//! As a Hermite spline with knots u_k = k (h = 1), it passes through its joints
//! Q_k = (D_k + 4 D_{k+1} + D_{k+2})/6 with slopes (D_{k+2} - D_k)/2: that is how [`uniform_bspline`]
//! returns it, a [`Spline`] that every reader of a solved curve can draw, sample and describe.

use glam::DVec2;

use crate::finite::all_finite_vectors;
use crate::forms::{apply, Basis};
use crate::knots::{check_point_count, check_points_finite};
use crate::{Hermite, Spline, SplineError};

/// An open uniform cubic B-spline needs four control points for its one segment.
pub const MIN_POINTS_BSPLINE_OPEN: usize = 4;

/// A closed one needs three (each segment then takes one point twice).
pub const MIN_POINTS_BSPLINE_CLOSED: usize = 3;

/// The uniform cubic B-spline basis: a = M_S D for the segment's D_k .. D_{k+3}, with the 1/6 in.
pub const BSPLINE_TO_POWER: Basis = [
    [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0],
    [-3.0 / 6.0, 0.0, 3.0 / 6.0, 0.0],
    [3.0 / 6.0, -6.0 / 6.0, 3.0 / 6.0, 0.0],
    [-1.0 / 6.0, 3.0 / 6.0, -3.0 / 6.0, 1.0 / 6.0],
];

/// B = M_SB D, the segment's Bézier points (the 1/3, 2/3 rule): B0 = (D_k + 4 D_{k+1} + D_{k+2})/6,
/// B1 = (2 D_{k+1} + D_{k+2})/3, B2 = (D_{k+1} + 2 D_{k+2})/3, B3 = (D_{k+1} + 4 D_{k+2} + D_{k+3})/6.
pub const BSPLINE_TO_BEZIER: Basis = [
    [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0],
    [0.0, 2.0 / 3.0, 1.0 / 3.0, 0.0],
    [0.0, 1.0 / 3.0, 2.0 / 3.0, 0.0],
    [0.0, 1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0],
];

/// The minimum number of control points of the uniform cubic B-spline, open or closed.
#[must_use]
pub fn bspline_min_points(closed: bool) -> usize {
    if closed {
        MIN_POINTS_BSPLINE_CLOSED
    } else {
        MIN_POINTS_BSPLINE_OPEN
    }
}

/// The control points D_k .. D_{k+3} of segment k (indices modulo n, for a closed curve).
/// `points` must have at least [`MIN_POINTS_BSPLINE_CLOSED`] points and k < n.
#[must_use]
pub fn bspline_segment_points(points: &[DVec2], k: usize) -> [DVec2; 4] {
    core::array::from_fn(|j| points[(k + j) % points.len()])
}

/// The uniform cubic B-spline on `points` as a Hermite spline through its joints (see the module):
/// segment k is `Hermite { a: M_S (D_k .. D_{k+3}), h: 1 }`, the knots are 0, 1, .., one per joint
/// (and the closing one), the slopes are dP/du at each joint. O(n).
///
/// # Errors
/// [`SplineError::TooFewPoints`] below [`bspline_min_points`], [`SplineError::NonFiniteCoordinate`],
/// and [`SplineError::Overflow`] if a number of the result would not be finite.
pub fn uniform_bspline(points: &[DVec2], closed: bool) -> Result<Spline, SplineError> {
    check_point_count(points.len(), bspline_min_points(closed))?;
    check_points_finite(points)?;
    let segment_count = if closed {
        points.len()
    } else {
        points.len() - 3
    };
    let intervals: Vec<Hermite> = (0..segment_count)
        .map(|k| Hermite {
            a: apply(&BSPLINE_TO_POWER, bspline_segment_points(points, k)),
            h: 1.0,
        })
        .collect();
    // dP/du = a1 at each segment's start; an open curve's last joint is the end of its last segment.
    let mut slopes: Vec<DVec2> = intervals.iter().map(|segment| segment.a[1]).collect();
    if !closed {
        slopes.extend(intervals.last().map(|segment| segment.evaluate(1.0).first));
    }
    if !(intervals.iter().all(Hermite::is_finite_on_the_interval) && all_finite_vectors(&slopes)) {
        return Err(SplineError::Overflow);
    }
    Ok(Spline {
        knots: (0..=segment_count).map(|k| k as f64).collect(),
        slopes,
        // One slope per joint: a B-spline is C2 there.
        incoming_slopes: None,
        intervals,
        system: None,
    })
}
