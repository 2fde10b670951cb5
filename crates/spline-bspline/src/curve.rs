//! A B-spline curve, rational or not: C(u) = Σ N_{i,p}(u) w_i P_i / Σ N_{i,p}(u) w_i.

use glam::{DVec2, DVec3};

use crate::basis::basis_derivatives;
use crate::knots::{check_knots, find_span, knot_vector, KnotKind};
use crate::BSplineError;

/// A checked B-spline of degree p with n control points P_i, weights w_i > 0 (all 1: the
/// polynomial B-spline) and n + p + 1 knots; its domain is [u_p, u_n].
///
/// The rational curve is the projection of the polynomial B-spline of the homogeneous points
/// (w_i x_i, w_i y_i, w_i): C(u) = A(u) / w(u) with A = Σ N_i w_i P_i and w = Σ N_i w_i.
#[derive(Clone, Debug, PartialEq)]
pub struct BSpline {
    degree: usize,
    knots: Vec<f64>,
    control: Vec<DVec2>,
    weights: Vec<f64>,
}

/// A point of the curve with its first two derivatives in u.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    /// C(u).
    pub value: DVec2,
    /// dC/du.
    pub first: DVec2,
    /// d²C/du².
    pub second: DVec2,
}

impl BSpline {
    /// The curve of `degree` on `knots` through the weights' pull of `control`; `weights` `None`
    /// means all 1.
    ///
    /// # Errors
    /// Those of [`check_knots`], then [`BSplineError::NonFiniteControlPoint`],
    /// [`BSplineError::WeightCountMismatch`] and [`BSplineError::NonPositiveWeight`].
    pub fn new(
        degree: usize,
        knots: Vec<f64>,
        control: Vec<DVec2>,
        weights: Option<Vec<f64>>,
    ) -> Result<Self, BSplineError> {
        check_knots(&knots, degree, control.len())?;
        if let Some(index) = control.iter().position(|point| !point.is_finite()) {
            return Err(BSplineError::NonFiniteControlPoint { index });
        }
        let weights = weights.unwrap_or_else(|| vec![1.0; control.len()]);
        if weights.len() != control.len() {
            return Err(BSplineError::WeightCountMismatch {
                needed: control.len(),
                got: weights.len(),
            });
        }
        if let Some(index) = weights.iter().position(|w| !(w.is_finite() && *w > 0.0)) {
            return Err(BSplineError::NonPositiveWeight { index });
        }
        Ok(Self {
            degree,
            knots,
            control,
            weights,
        })
    }

    /// The curve with a knot vector of `kind` ([`knot_vector`]); a periodic one closes the control
    /// polygon ([`BSpline::periodic`]).
    ///
    /// # Errors
    /// Those of [`knot_vector`] and [`BSpline::new`].
    pub fn with_kind(
        degree: usize,
        kind: &KnotKind,
        control: Vec<DVec2>,
        weights: Option<Vec<f64>>,
    ) -> Result<Self, BSplineError> {
        if matches!(kind, KnotKind::Periodic) {
            return Self::periodic(degree, control, weights);
        }
        let knots = knot_vector(kind, degree, control.len())?;
        Self::new(degree, knots, control, weights)
    }

    /// The closed curve on the n given points: the uniform B-spline of the n + p points
    /// P_0 .. P_{n-1}, P_0 .. P_{p-1} (and their weights), whose ends meet with C^{p-1} continuity.
    ///
    /// # Errors
    /// Those of [`knot_vector`] (at least max(p + 1, 3) points) and [`BSpline::new`].
    pub fn periodic(
        degree: usize,
        control: Vec<DVec2>,
        weights: Option<Vec<f64>>,
    ) -> Result<Self, BSplineError> {
        let knots = knot_vector(&KnotKind::Periodic, degree, control.len())?;
        if let Some(weights) = &weights {
            if weights.len() != control.len() {
                return Err(BSplineError::WeightCountMismatch {
                    needed: control.len(),
                    got: weights.len(),
                });
            }
        }
        let wrap = |values: &[DVec2]| -> Vec<DVec2> {
            values.iter().chain(&values[..degree]).copied().collect()
        };
        let wrapped_weights = weights.map(|w| w.iter().chain(&w[..degree]).copied().collect());
        Self::new(degree, knots, wrap(&control), wrapped_weights)
    }

    /// The degree p.
    #[must_use]
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The knots u_0 ..= u_{n+p}.
    #[must_use]
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The control points P_0 .. P_{n-1}.
    #[must_use]
    pub fn control(&self) -> &[DVec2] {
        &self.control
    }

    /// The weights w_0 .. w_{n-1} (all 1 for a polynomial B-spline).
    #[must_use]
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Whether some weight differs from 1.
    #[must_use]
    pub fn is_rational(&self) -> bool {
        self.weights.iter().any(|&w| w != 1.0)
    }

    /// The homogeneous control points (w_i x_i, w_i y_i, w_i).
    #[must_use]
    pub fn homogeneous(&self) -> Vec<DVec3> {
        self.control
            .iter()
            .zip(&self.weights)
            .map(|(point, &w)| (*point * w).extend(w))
            .collect()
    }

    /// The domain [u_p, u_n].
    #[must_use]
    pub fn domain(&self) -> (f64, f64) {
        (self.knots[self.degree], self.knots[self.control.len()])
    }

    /// The span k of u (u_k <= u < u_{k+1}, the last span at the domain's right end).
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`] for u outside [u_p, u_n] or not finite.
    pub fn span(&self, u: f64) -> Result<usize, BSplineError> {
        let (start, end) = self.domain();
        if !(start..=end).contains(&u) {
            return Err(BSplineError::ParameterOutsideDomain);
        }
        Ok(find_span(&self.knots, self.degree, self.control.len(), u))
    }

    /// C(u) = Σ N_{i,p}(u) w_i P_i / Σ N_{i,p}(u) w_i over the p + 1 basis functions of u's span.
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`], [`BSplineError::Overflow`].
    pub fn evaluate(&self, u: f64) -> Result<DVec2, BSplineError> {
        Ok(self.derivatives(u, 0)?.value)
    }

    /// C(u) and its derivatives up to `order` (0, 1 or 2; the others stay 0): for the polynomial
    /// curve C^(d) = Σ N_i^(d) P_i; for the rational one, from A = Σ N_i w_i P_i and w = Σ N_i w_i,
    /// C = A/w, C' = (A' - w' C)/w, C'' = (A'' - 2 w' C' - w'' C)/w.
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`], [`BSplineError::Overflow`].
    pub fn derivatives(&self, u: f64, order: usize) -> Result<CurvePoint, BSplineError> {
        let span = self.span(u)?;
        let p = self.degree;
        let basis = basis_derivatives(&self.knots, p, span, u, order.min(2));
        let first_index = span - p;
        let combine = |row: &Vec<f64>| -> DVec3 {
            row.iter()
                .enumerate()
                .map(|(r, &n)| {
                    let i = first_index + r;
                    (self.control[i] * self.weights[i]).extend(self.weights[i]) * n
                })
                .sum()
        };
        let homogeneous: Vec<DVec3> = basis.iter().map(combine).collect();
        let point = if self.is_rational() {
            let (a, w) = (homogeneous[0].truncate(), homogeneous[0].z);
            let value = a / w;
            let mut point = CurvePoint {
                value,
                first: DVec2::ZERO,
                second: DVec2::ZERO,
            };
            if order >= 1 {
                let (a1, w1) = (homogeneous[1].truncate(), homogeneous[1].z);
                point.first = (a1 - w1 * value) / w;
                if order >= 2 {
                    let (a2, w2) = (homogeneous[2].truncate(), homogeneous[2].z);
                    point.second = (a2 - 2.0 * w1 * point.first - w2 * value) / w;
                }
            }
            point
        } else {
            // All weights 1: the homogeneous sums are the curve's own (no division).
            let at = |d: usize| homogeneous.get(d).map_or(DVec2::ZERO, |h| h.truncate());
            CurvePoint {
                value: at(0),
                first: at(1),
                second: at(2),
            }
        };
        if point.value.is_finite() && point.first.is_finite() && point.second.is_finite() {
            Ok(point)
        } else {
            Err(BSplineError::Overflow)
        }
    }

    /// `per_span` + 1 points on every span of positive length (shared ends once), for drawing.
    #[must_use]
    pub fn sample(&self, per_span: usize) -> Vec<DVec2> {
        let per_span = per_span.max(1);
        let (start, end) = self.domain();
        let breaks: Vec<f64> = self
            .knots
            .iter()
            .copied()
            .filter(|&u| u >= start && u <= end)
            .fold(Vec::new(), |mut distinct, u| {
                if distinct.last() != Some(&u) {
                    distinct.push(u);
                }
                distinct
            });
        let mut points = Vec::with_capacity((breaks.len() - 1) * per_span + 1);
        for pair in breaks.windows(2) {
            for step in 0..per_span {
                let u = pair[0] + (pair[1] - pair[0]) * step as f64 / per_span as f64;
                points.extend(self.evaluate(u).ok());
            }
        }
        points.extend(self.evaluate(end).ok());
        points
    }
}
