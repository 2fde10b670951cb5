//! The thin WebAssembly layer over `spline-bspline`: a module of its own, which the page fetches
//! only when the student first opens the B-spline mode (web/src/core/bspline.ts).
//!
//! Points cross the boundary interleaved (x0, y0, x1, y1, ...), homogeneous points as (w x, w y, w)
//! triples; each method returns its numbers in one flat array whose layout its doc comment gives
//! (the TypeScript wrapper reads them into typed objects). Bad input comes back as a thrown
//! [`BSplineWasmError`] with the code, the sentence template and the placeholders' values, which
//! the wrapper turns into a sentence of the catalogue. Nothing here formats a number or touches the
//! browser.
#![forbid(unsafe_code)]

use spline_bspline::{
    cox_de_boor_table, ellipse as ellipse_curve, interpolate as interpolate_curve, nonzero_basis,
    BSpline, BSplineError, DVec2, EndCondition, KnotKind,
};
use spline_core::Parametrization;
use wasm_bindgen::prelude::wasm_bindgen;

/// Why a B-spline could not be made or evaluated, thrown to JavaScript: the core's
/// [`BSplineError`] taken apart into its code, template and placeholder values.
#[wasm_bindgen]
#[derive(Debug)]
pub struct BSplineWasmError {
    error: BSplineError,
}

impl From<BSplineError> for BSplineWasmError {
    fn from(error: BSplineError) -> Self {
        Self { error }
    }
}

#[wasm_bindgen]
impl BSplineWasmError {
    /// The stable kebab-case code, e.g. `"knots-decreasing"`.
    pub fn code(&self) -> String {
        self.error.code().to_owned()
    }

    /// The sentence for students, with its placeholders unfilled.
    pub fn template(&self) -> String {
        self.error.template().to_owned()
    }

    /// `{index}`: the offending control point, knot or weight, where there is one.
    pub fn index(&self) -> Option<usize> {
        self.error.index()
    }

    /// `{next}`.
    pub fn next(&self) -> Option<usize> {
        self.error.details()[0]
    }

    /// `{needed}`.
    pub fn needed(&self) -> Option<usize> {
        self.error.details()[1]
    }

    /// `{got}`.
    pub fn got(&self) -> Option<usize> {
        self.error.details()[2]
    }
}

type Result<T> = core::result::Result<T, BSplineWasmError>;

/// Interleaved x, y pairs as points (a trailing odd number is dropped).
fn points_of(interleaved: &[f64]) -> Vec<DVec2> {
    interleaved
        .chunks_exact(2)
        .map(|pair| DVec2::new(pair[0], pair[1]))
        .collect()
}

/// Points interleaved.
fn flat(points: &[DVec2]) -> Vec<f64> {
    points.iter().flat_map(|point| [point.x, point.y]).collect()
}

/// A checked B-spline (see [`BSpline`]).
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct BSplineCurve {
    curve: BSpline,
}

/// The curve of `degree` with a knot vector of `kind` (0 clamped, 1 uniform, 2 periodic: the n
/// points closed by repeating the first p, 3 custom: `knots`), interleaved `control` points and
/// `weights` (empty: all 1).
///
/// # Errors
/// The core's [`BSplineError`]; an unknown kind is a custom one.
#[wasm_bindgen]
pub fn bspline(
    degree: usize,
    kind: u8,
    knots: &[f64],
    control: &[f64],
    weights: &[f64],
) -> Result<BSplineCurve> {
    let kind = match kind {
        0 => KnotKind::Clamped,
        1 => KnotKind::Uniform,
        2 => KnotKind::Periodic,
        _ => KnotKind::Custom(knots.to_vec()),
    };
    let weights = (!weights.is_empty()).then(|| weights.to_vec());
    let curve = BSpline::with_kind(degree, &kind, points_of(control), weights)?;
    Ok(BSplineCurve { curve })
}

/// The ellipse with centre (cx, cy) and semi-axes rx, ry as a quadratic NURBS (nine control
/// points, weights √2/2 at the corners); rx = ry draws the circle.
///
/// # Errors
/// [`BSplineError::NonFiniteControlPoint`] for numbers that are not finite.
#[wasm_bindgen]
pub fn ellipse(cx: f64, cy: f64, rx: f64, ry: f64) -> Result<BSplineCurve> {
    let curve = ellipse_curve(DVec2::new(cx, cy), DVec2::new(rx, ry))?;
    Ok(BSplineCurve { curve })
}

#[wasm_bindgen]
impl BSplineCurve {
    /// The degree p.
    pub fn degree(&self) -> usize {
        self.curve.degree()
    }

    /// The knots u_0 ..= u_{n+p}.
    pub fn knots(&self) -> Vec<f64> {
        self.curve.knots().to_vec()
    }

    /// The control points, interleaved (a periodic curve's n + p, the first p repeated).
    pub fn control(&self) -> Vec<f64> {
        flat(self.curve.control())
    }

    /// The weights, one per control point.
    pub fn weights(&self) -> Vec<f64> {
        self.curve.weights().to_vec()
    }

    /// [u_p, u_n].
    pub fn domain(&self) -> Vec<f64> {
        let (start, end) = self.curve.domain();
        vec![start, end]
    }

    /// Six numbers per parameter of `at`: C(u), C'(u), C''(u), each (x, y).
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`], [`BSplineError::Overflow`].
    pub fn points(&self, at: &[f64]) -> Result<Vec<f64>> {
        let mut numbers = Vec::with_capacity(at.len() * 6);
        for &u in at {
            let point = self.curve.derivatives(u, 2)?;
            numbers.extend(flat(&[point.value, point.first, point.second]));
        }
        Ok(numbers)
    }

    /// `per_span` + 1 points on each span of positive length, interleaved, for drawing.
    pub fn sample(&self, per_span: usize) -> Vec<f64> {
        flat(&self.curve.sample(per_span))
    }

    /// n numbers per parameter of `at`: every basis function N_{0,p}(u) .. N_{n-1,p}(u).
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`].
    pub fn basis(&self, at: &[f64]) -> Result<Vec<f64>> {
        let (p, n) = (self.curve.degree(), self.curve.control().len());
        let mut numbers = vec![0.0; at.len() * n];
        for (row, &u) in at.iter().enumerate() {
            let span = self.curve.span(u)?;
            let values = nonzero_basis(self.curve.knots(), p, span, u);
            numbers[row * n + span - p..=row * n + span].copy_from_slice(&values);
        }
        Ok(numbers)
    }

    /// The Cox–de Boor table of N_{i,p}(u), row by row: degree q = 0..=p holds N_{i+r,q}(u) for
    /// r = 0..=p-q (p + 1, then p, ..., then 1 number; the last is N_{i,p}(u)).
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`] (also for i beyond the last basis function).
    pub fn cox_de_boor(&self, i: usize, u: f64) -> Result<Vec<f64>> {
        self.curve.span(u)?;
        if i >= self.curve.control().len() {
            return Err(BSplineError::ParameterOutsideDomain.into());
        }
        let table = cox_de_boor_table(self.curve.knots(), i, self.curve.degree(), u);
        Ok(table.into_iter().flatten().collect())
    }

    /// De Boor's construction at u: [span k, C(u).x, C(u).y], then the p + 1 starting points
    /// d_j^0 (w x, w y, w), then each step as 14 numbers: level r, index j, knot indices j and
    /// j + p + 1 - r, α, d_{j-1}^{r-1} (3), d_j^{r-1} (3), d_j^r (3).
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`], [`BSplineError::Overflow`].
    pub fn de_boor(&self, u: f64) -> Result<Vec<f64>> {
        let construction = self.curve.de_boor(u)?;
        let mut numbers = vec![
            construction.span as f64,
            construction.point.x,
            construction.point.y,
        ];
        numbers.extend(construction.start.iter().flat_map(|d| d.to_array()));
        for step in &construction.steps {
            numbers.extend([
                step.level as f64,
                step.index as f64,
                step.left_knot as f64,
                step.right_knot as f64,
                step.alpha,
            ]);
            for point in [step.left, step.right, step.point] {
                numbers.extend(point.to_array());
            }
        }
        Ok(numbers)
    }

    /// The curve with the knot u inserted once (Boehm).
    ///
    /// # Errors
    /// [`BSplineError::ParameterOutsideDomain`], [`BSplineError::InsertionTooManyCopies`].
    pub fn insert_knot(&self, u: f64) -> Result<BSplineCurve> {
        let curve = self.curve.insert_knot(u)?.curve;
        Ok(BSplineCurve { curve })
    }

    /// Boehm's insertion of u: [span k, a_{k-p+1} .. a_k].
    ///
    /// # Errors
    /// Those of [`BSplineCurve::insert_knot`].
    pub fn insertion_factors(&self, u: f64) -> Result<Vec<f64>> {
        let insertion = self.curve.insert_knot(u)?;
        let mut numbers = vec![insertion.span as f64];
        numbers.extend(insertion.factors);
        Ok(numbers)
    }

    /// The piecewise Bézier form: per span, its start and end u, then its p + 1 Bézier points as
    /// (x, y, w) (2 + 3(p + 1) numbers a span).
    ///
    /// # Errors
    /// [`BSplineError::Overflow`].
    pub fn bezier_spans(&self) -> Result<Vec<f64>> {
        let spans = self.curve.bezier_spans()?;
        let mut numbers = Vec::new();
        for span in spans {
            numbers.extend([span.start, span.end]);
            for (point, w) in span.points.iter().zip(&span.weights) {
                numbers.extend([point.x, point.y, *w]);
            }
        }
        Ok(numbers)
    }

    /// A polynomial cubic's spans in the course's Hermite form: per span h, then a0 .. a3 as
    /// (x, y) (9 numbers a span); empty for another degree or a rational curve.
    ///
    /// # Errors
    /// [`BSplineError::Overflow`].
    pub fn hermite_spans(&self) -> Result<Vec<f64>> {
        let spans = self.curve.hermite_spans()?.unwrap_or_default();
        Ok(spans
            .iter()
            .flat_map(|span| std::iter::once(span.h).chain(flat(&span.a)))
            .collect())
    }
}

/// The interpolating cubic B-spline and its tridiagonal system.
#[wasm_bindgen]
#[derive(Debug)]
pub struct BSplineInterpolation {
    curve: BSpline,
    parameters: Vec<f64>,
    system: spline_core::TridiagonalSystem,
}

/// The cubic B-spline through the interleaved `points` with knots u_i by `parametrization`
/// (0 uniform, 1 chordal, 2 centripetal with `alpha`, 3 custom: `knots`) and `end` (0 natural,
/// 1 clamped with `slopes` = (m_0, m_{n-1}) interleaved, 2 not-a-knot).
///
/// # Errors
/// The core's [`BSplineError`] (the curve core's errors as [`BSplineError::Interpolation`]).
#[wasm_bindgen]
pub fn interpolate(
    points: &[f64],
    parametrization: u8,
    alpha: f64,
    knots: &[f64],
    end: u8,
    slopes: &[f64],
) -> Result<BSplineInterpolation> {
    let parametrization = match parametrization {
        0 => Parametrization::Uniform,
        1 => Parametrization::Chordal,
        2 => Parametrization::Centripetal { alpha },
        _ => Parametrization::Custom(knots.to_vec()),
    };
    let slope = |i: usize| {
        DVec2::new(
            slopes.get(2 * i).copied().unwrap_or(f64::NAN),
            slopes.get(2 * i + 1).copied().unwrap_or(f64::NAN),
        )
    };
    let end = match end {
        0 => EndCondition::Natural,
        1 => EndCondition::Clamped {
            start: slope(0),
            end: slope(1),
        },
        _ => EndCondition::NotAKnot,
    };
    let result = interpolate_curve(&points_of(points), &parametrization, &end)?;
    Ok(BSplineInterpolation {
        curve: result.curve,
        parameters: result.parameters,
        system: result.system,
    })
}

#[wasm_bindgen]
impl BSplineInterpolation {
    /// The interpolating curve.
    pub fn curve(&self) -> BSplineCurve {
        BSplineCurve {
            curve: self.curve.clone(),
        }
    }

    /// The course's knots u_i of the points.
    pub fn parameters(&self) -> Vec<f64> {
        self.parameters.clone()
    }

    /// The system's sub-diagonal (its first entry 0).
    pub fn lower(&self) -> Vec<f64> {
        self.system.lower.clone()
    }

    /// The system's diagonal.
    pub fn diagonal(&self) -> Vec<f64> {
        self.system.diagonal.clone()
    }

    /// The system's super-diagonal (its last entry 0).
    pub fn upper(&self) -> Vec<f64> {
        self.system.upper.clone()
    }

    /// The right-hand sides, interleaved.
    pub fn rhs(&self) -> Vec<f64> {
        flat(&self.system.rhs)
    }

    /// The unknown control points the system solved for, interleaved.
    pub fn solution(&self) -> Vec<f64> {
        flat(self.system.solution())
    }
}
