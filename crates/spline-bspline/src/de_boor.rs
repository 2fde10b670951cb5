//! De Boor's algorithm, every affine combination recorded for the stepper.
//!
//! On span k (u_k <= u < u_{k+1}) start from d_j^0 = P_j, j = k-p..=k; for r = 1..=p and
//! j = k-p+r..=k: α_{j,r} = (u - u_j)/(u_{j+p+1-r} - u_j) and d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.
//! C(u) = d_k^p. A rational curve runs it on the homogeneous points (w x, w y, w) and divides by
//! the last coordinate at the end.

use core::ops::{Add, Mul};

use glam::{DVec2, DVec3};

use crate::{BSpline, BSplineError};

/// One affine combination d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeBoorStep {
    /// The level r (1..=p).
    pub level: usize,
    /// The index j of the point made (k-p+r..=k).
    pub index: usize,
    /// The knot index j of α's u_j; its other knot is u_{j+p+1-r} ([`DeBoorStep::right_knot`]).
    pub left_knot: usize,
    /// The knot index j + p + 1 - r.
    pub right_knot: usize,
    /// α = (u - u_j)/(u_{j+p+1-r} - u_j).
    pub alpha: f64,
    /// d_{j-1}^{r-1} (homogeneous: (w x, w y, w); w = 1 for a polynomial curve).
    pub left: DVec3,
    /// d_j^{r-1}.
    pub right: DVec3,
    /// d_j^r.
    pub point: DVec3,
}

/// The whole construction at one parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct DeBoor {
    /// u.
    pub parameter: f64,
    /// The span k.
    pub span: usize,
    /// d_j^0 = (w_j P_j, w_j) for j = k-p..=k.
    pub start: Vec<DVec3>,
    /// The p(p+1)/2 combinations, level by level, j increasing within a level.
    pub steps: Vec<DeBoorStep>,
    /// C(u) = d_k^p divided by its weight.
    pub point: DVec2,
}

impl BSpline {
    /// De Boor's construction of C(u) with every step (see the module's formulas). A polynomial
    /// curve is computed on its plain points (weight 1 carried along exactly), a rational one on
    /// its homogeneous points.
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`], [`BSplineError::Overflow`].
    pub fn de_boor(&self, u: f64) -> Result<DeBoor, BSplineError> {
        let span = self.span(u)?;
        let p = self.degree();
        let first = span - p;
        let (start, steps, last) = if self.is_rational() {
            let points = self.homogeneous()[first..=span].to_vec();
            let (steps, last) = de_boor_steps(self.knots(), p, span, u, &points, |point| point);
            (points, steps, last)
        } else {
            let lift = |point: DVec2| point.extend(1.0);
            let points = &self.control()[first..=span];
            let (steps, last) = de_boor_steps(self.knots(), p, span, u, points, lift);
            (
                points.iter().copied().map(lift).collect(),
                steps,
                lift(last),
            )
        };
        let point = last.truncate() / last.z;
        if !point.is_finite() {
            return Err(BSplineError::Overflow);
        }
        Ok(DeBoor {
            parameter: u,
            span,
            start,
            steps,
            point,
        })
    }
}

/// The recorded combinations on `points` = d_{k-p}^0 ..= d_k^0 (each recorded through `lift`),
/// and d_k^p.
fn de_boor_steps<T>(
    knots: &[f64],
    p: usize,
    span: usize,
    u: f64,
    points: &[T],
    lift: impl Fn(T) -> DVec3,
) -> (Vec<DeBoorStep>, T)
where
    T: Copy + Add<Output = T> + Mul<f64, Output = T>,
{
    let first = span - p;
    let mut level: Vec<T> = points.to_vec();
    let mut steps = Vec::with_capacity(p * (p + 1) / 2);
    for r in 1..=p {
        let level_start = steps.len();
        // Downwards in j so that d_{j-1}^{r-1} is still there when d_j^r overwrites d_j^{r-1}.
        for j in (first + r..=span).rev() {
            let right_knot = j + p + 1 - r;
            let alpha = (u - knots[j]) / (knots[right_knot] - knots[j]);
            let (left, right) = (level[j - 1 - first], level[j - first]);
            let point = left * (1.0 - alpha) + right * alpha;
            level[j - first] = point;
            steps.push(DeBoorStep {
                level: r,
                index: j,
                left_knot: j,
                right_knot,
                alpha,
                left: lift(left),
                right: lift(right),
                point: lift(point),
            });
        }
        steps[level_start..].reverse();
    }
    (steps, level[p])
}
