//! Conics drawn exactly by quadratic NURBS: the circle and the ellipse on nine control points.

use glam::DVec2;

use crate::{BSpline, BSplineError};

/// The weight of a corner of the square around a quarter circle: cos 45° = √2/2.
pub const CORNER_WEIGHT: f64 = core::f64::consts::FRAC_1_SQRT_2;

/// The ellipse with centre `center` and semi-axes `radii` (x and y), as a quadratic NURBS: nine
/// control points at the middles and corners of its bounding box (starting and ending at
/// (center.x + radii.x, center.y), counter-clockwise), weights 1 at the middles and √2/2 at the
/// corners, knots 0,0,0, ¼,¼, ½,½, ¾,¾, 1,1,1. Each quarter is a conic arc: the exact curve.
///
/// # Errors
/// [`BSplineError::NonFiniteControlPoint`] for a centre or radii that are not finite.
pub fn ellipse(center: DVec2, radii: DVec2) -> Result<BSpline, BSplineError> {
    let unit = [
        (1.0, 0.0),
        (1.0, 1.0),
        (0.0, 1.0),
        (-1.0, 1.0),
        (-1.0, 0.0),
        (-1.0, -1.0),
        (0.0, -1.0),
        (1.0, -1.0),
        (1.0, 0.0),
    ];
    let control = unit
        .iter()
        .map(|&(x, y)| center + DVec2::new(x, y) * radii)
        .collect();
    let weights = (0..9)
        .map(|i| if i % 2 == 1 { CORNER_WEIGHT } else { 1.0 })
        .collect();
    let knots = vec![
        0.0, 0.0, 0.0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1.0, 1.0, 1.0,
    ];
    BSpline::new(2, knots, control, Some(weights))
}

/// The circle with centre `center` and radius `radius` ([`ellipse`] with equal semi-axes).
///
/// # Errors
/// Those of [`ellipse`].
pub fn circle(center: DVec2, radius: f64) -> Result<BSpline, BSplineError> {
    ellipse(center, DVec2::splat(radius))
}
