//! Knot insertion (Boehm) and, by inserting every knot up to the degree, the piecewise Bézier form
//! of the curve, and from there each span's power coefficients: for a cubic, the course's Hermite
//! a0..a3 in ū = (u - u_k)/h.

use glam::{DVec2, DVec3};
use spline_core::Hermite;

use crate::knots::multiplicity;
use crate::{BSpline, BSplineError};

/// Boehm's insertion of one knot ū into span k: the new control points are
/// Q_i = P_i for i <= k - p, Q_i = (1 - a_i) P_{i-1} + a_i P_i with a_i = (ū - u_i)/(u_{i+p} - u_i)
/// for k - p + 1 <= i <= k, and Q_i = P_{i-1} for i > k; on the homogeneous points for a rational
/// curve. The curve does not change.
#[derive(Clone, Debug, PartialEq)]
pub struct KnotInsertion {
    /// The curve with the new knot.
    pub curve: BSpline,
    /// The span k of ū in the old knot vector.
    pub span: usize,
    /// The factors a_i for i = k - p + 1..=k, in order.
    pub factors: Vec<f64>,
}

/// One span of the piecewise Bézier form: the p + 1 Bézier points and weights on [start, end].
#[derive(Clone, Debug, PartialEq)]
pub struct BezierSpan {
    /// u at the span's start.
    pub start: f64,
    /// u at the span's end.
    pub end: f64,
    /// B_0 .. B_p.
    pub points: Vec<DVec2>,
    /// Their weights (all 1 for a polynomial curve).
    pub weights: Vec<f64>,
}

impl BSpline {
    /// Inserts the knot `u` once (see [`KnotInsertion`]).
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`]; [`BSplineError::InsertionTooManyCopies`] when `u`
    /// is already there p times inside the domain (p + 1 times at its ends).
    pub fn insert_knot(&self, u: f64) -> Result<KnotInsertion, BSplineError> {
        let span = self.span(u)?;
        let p = self.degree();
        let (start, end) = self.domain();
        let copies = multiplicity(self.knots(), u);
        let allowed = if u > start && u < end { p } else { p + 1 };
        if copies >= allowed {
            return Err(BSplineError::InsertionTooManyCopies {
                needed: allowed,
                got: copies,
            });
        }
        // Boehm's factors hold on the closed span [u_k, u_{k+1}], so u = u_n goes into the last span.
        let knots = self.knots();
        let points = self.homogeneous();
        let factors: Vec<f64> = (span + 1 - p..=span)
            .map(|i| (u - knots[i]) / (knots[i + p] - knots[i]))
            .collect();
        let mut inserted: Vec<DVec3> = Vec::with_capacity(points.len() + 1);
        inserted.extend_from_slice(&points[..=span - p]);
        for (offset, &a) in factors.iter().enumerate() {
            let i = span + 1 - p + offset;
            inserted.push(points[i - 1] * (1.0 - a) + points[i] * a);
        }
        inserted.extend_from_slice(&points[span..]);
        let mut new_knots = knots.to_vec();
        new_knots.insert(span + 1, u);
        let curve = from_homogeneous(p, new_knots, &inserted, self.is_rational())?;
        Ok(KnotInsertion {
            curve,
            span,
            factors,
        })
    }

    /// The piecewise Bézier form: every distinct knot of the domain inserted until it is there p
    /// times, after which span k's control points P_{k-p} ..= P_k are its Bézier points.
    ///
    /// # Errors
    /// [`BSplineError::Overflow`] (a number of the result that is not finite).
    pub fn bezier_spans(&self) -> Result<Vec<BezierSpan>, BSplineError> {
        let p = self.degree();
        let (start, end) = self.domain();
        let mut distinct: Vec<f64> = self
            .knots()
            .iter()
            .copied()
            .filter(|&u| u >= start && u <= end)
            .collect();
        distinct.dedup();
        let mut curve = self.clone();
        for &u in &distinct {
            while multiplicity(curve.knots(), u) < p {
                curve = curve.insert_knot(u)?.curve;
            }
        }
        let knots = curve.knots();
        let spans = (p..curve.control().len())
            .filter(|&k| knots[k] < knots[k + 1])
            .map(|k| BezierSpan {
                start: knots[k],
                end: knots[k + 1],
                points: curve.control()[k - p..=k].to_vec(),
                weights: curve.weights()[k - p..=k].to_vec(),
            })
            .collect();
        Ok(spans)
    }

    /// For a polynomial cubic, each span's course form: the [`Hermite`] with h = u_{k+1} - u_k and
    /// a = the power coefficients of its Bézier points ([`power_coefficients`]); `None` for another
    /// degree or a rational curve (whose spans are not polynomials).
    ///
    /// # Errors
    /// Those of [`BSpline::bezier_spans`].
    pub fn hermite_spans(&self) -> Result<Option<Vec<Hermite>>, BSplineError> {
        if self.degree() != 3 || self.is_rational() {
            return Ok(None);
        }
        let spans = self.bezier_spans()?;
        Ok(Some(
            spans
                .iter()
                .map(|span| {
                    let a = power_coefficients(&span.points);
                    Hermite {
                        a: [a[0], a[1], a[2], a[3]],
                        h: span.end - span.start,
                    }
                })
                .collect(),
        ))
    }
}

/// The power form a_0 + a_1 ū + ... + a_p ū^p of the Bézier curve Σ C(p,i) (1-ū)^{p-i} ū^i B_i:
/// a_j = C(p,j) Σ_{i=0}^{j} (-1)^{j-i} C(j,i) B_i (for p = 3 the course's M_B).
#[must_use]
pub fn power_coefficients(bezier: &[DVec2]) -> Vec<DVec2> {
    let p = bezier.len() - 1;
    (0..=p)
        .map(|j| {
            let sum: DVec2 = (0..=j)
                .map(|i| {
                    let sign = if (j - i) % 2 == 0 { 1.0 } else { -1.0 };
                    bezier[i] * (sign * binomial(j, i))
                })
                .sum();
            sum * binomial(p, j)
        })
        .collect()
}

/// C(n, k), exactly for the small n here.
fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |product, i| product * (n - i) as f64 / (i + 1) as f64)
}

/// The curve of the homogeneous points (w x, w y, w); polynomial ones keep weight 1 exactly.
fn from_homogeneous(
    degree: usize,
    knots: Vec<f64>,
    points: &[DVec3],
    rational: bool,
) -> Result<BSpline, BSplineError> {
    let control = points.iter().map(|h| h.truncate() / h.z).collect();
    let weights = rational.then(|| points.iter().map(|h| h.z).collect());
    BSpline::new(degree, knots, control, weights).map_err(|error| match error {
        BSplineError::NonFiniteControlPoint { .. } | BSplineError::NonPositiveWeight { .. } => {
            BSplineError::Overflow
        }
        other => other,
    })
}
