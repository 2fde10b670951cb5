//! What is wrong with a B-spline's input, in a sentence for students.

use core::fmt;

use spline_core::{fill_template, SplineError};

/// Why a B-spline could not be made or evaluated. Every variant names the offending index where
/// there is one.
///
/// [`BSplineError::code`] is a stable machine-readable name; [`BSplineError::template`] is the
/// student-facing sentence with `{index}`, `{next}`, `{needed}` and `{got}` placeholders, filled by
/// [`fmt::Display`] here and by the TypeScript wrapper on the web.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BSplineError {
    /// The degree p is outside 1..=[`crate::MAX_DEGREE`].
    DegreeOutOfRange {
        /// The degree asked for.
        got: usize,
    },
    /// A curve of this degree needs `needed` control points (p + 1) and `got` were given.
    TooFewControlPoints {
        /// p + 1 (p + 1 points, or 3 for a closed curve, for interpolation).
        needed: usize,
        /// Control points given.
        got: usize,
    },
    /// Control point `index` has a coordinate that is NaN or infinite.
    NonFiniteControlPoint {
        /// Index of the control point.
        index: usize,
    },
    /// The knot vector has `got` knots; n control points of degree p need n + p + 1.
    KnotVectorLength {
        /// n + p + 1.
        needed: usize,
        /// Knots given.
        got: usize,
    },
    /// Knot `index` is NaN or infinite.
    NonFiniteKnot {
        /// Index of the knot.
        index: usize,
    },
    /// Knot `next` = `index` + 1 is smaller than knot `index`: a knot vector never decreases.
    KnotsDecreasing {
        /// Index of the first knot of the pair.
        index: usize,
        /// index + 1.
        next: usize,
    },
    /// The knot starting at `index` is repeated `got` times, more than the `needed` allowed (the
    /// degree p inside the domain, p + 1 at its ends).
    KnotMultiplicity {
        /// Index of the first copy of the knot.
        index: usize,
        /// The largest multiplicity allowed there.
        needed: usize,
        /// The multiplicity found.
        got: usize,
    },
    /// The domain [u_p, u_n] is a single value: the curve has no span to draw.
    EmptyDomain,
    /// There are `got` weights for `needed` control points.
    WeightCountMismatch {
        /// One per control point.
        needed: usize,
        /// Weights given.
        got: usize,
    },
    /// Weight `index` is zero, negative or not a finite number.
    NonPositiveWeight {
        /// Index of the weight.
        index: usize,
    },
    /// A parameter u is NaN, infinite or outside the domain [u_p, u_n].
    ParameterOutsideDomain,
    /// A knot inserted at the parameter would be repeated more than the degree allows (already
    /// `got` copies, at most `needed`).
    InsertionTooManyCopies {
        /// The largest multiplicity allowed there.
        needed: usize,
        /// The copies already there.
        got: usize,
    },
    /// The interpolation parameters (the course's knots u_i) are wrong: the curve core's error.
    Interpolation(SplineError),
    /// The numbers are too large for f64 (e.g. coordinates near 1e308, or knots very close).
    Overflow,
}

impl BSplineError {
    /// A stable kebab-case name for programs and tests, e.g. `"knots-decreasing"`.
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self {
            Self::DegreeOutOfRange { .. } => "degree-out-of-range",
            Self::TooFewControlPoints { .. } => "too-few-control-points",
            Self::NonFiniteControlPoint { .. } => "non-finite-control-point",
            Self::KnotVectorLength { .. } => "knot-vector-length",
            Self::NonFiniteKnot { .. } => "non-finite-knot",
            Self::KnotsDecreasing { .. } => "knots-decreasing",
            Self::KnotMultiplicity { .. } => "knot-multiplicity",
            Self::EmptyDomain => "empty-domain",
            Self::WeightCountMismatch { .. } => "weight-count-mismatch",
            Self::NonPositiveWeight { .. } => "non-positive-weight",
            Self::ParameterOutsideDomain => "parameter-outside-domain",
            Self::InsertionTooManyCopies { .. } => "insertion-too-many-copies",
            Self::Interpolation(error) => error.code(),
            Self::Overflow => "overflow",
        }
    }

    /// The sentence for students, with `{index}`, `{next}`, `{needed}` and `{got}` placeholders.
    #[must_use]
    pub fn template(&self) -> &'static str {
        match self {
            Self::DegreeOutOfRange { .. } => "The degree must be a whole number from 1 to 5; it is {got}.",
            Self::TooFewControlPoints { .. } => "A B-spline of this degree needs at least {needed} control points; it has {got}.",
            Self::NonFiniteControlPoint { .. } => "Control point P{index} has a coordinate that is not a finite number.",
            Self::KnotVectorLength { .. } => "The knot vector needs {needed} knots (control points + degree + 1); it has {got}.",
            Self::NonFiniteKnot { .. } => "Knot u{index} is not a finite number.",
            Self::KnotsDecreasing { .. } => "A knot vector never decreases: u{next} is smaller than u{index}.",
            Self::KnotMultiplicity { .. } => "Knot u{index} is repeated {got} times; at most {needed} copies are allowed there (the degree inside the curve, the degree + 1 at its ends).",
            Self::EmptyDomain => "The curve's domain [u_p, u_n] is a single value: spread the knots apart.",
            Self::WeightCountMismatch { .. } => "There must be one weight per control point: {needed}; {got} were given.",
            Self::NonPositiveWeight { .. } => "Weight w{index} must be a number greater than 0.",
            Self::ParameterOutsideDomain => "The parameter u must be a number inside the curve's domain [u_p, u_n].",
            Self::InsertionTooManyCopies { .. } => "This knot is already there {got} times; inserting it again would exceed the {needed} copies allowed.",
            Self::Interpolation(error) => error.template(),
            Self::Overflow => "The numbers are too large to compute with: scale the points down.",
        }
    }

    /// The offending index, where the error has one (a control point, a knot or a weight).
    #[must_use]
    pub fn index(&self) -> Option<usize> {
        match *self {
            Self::NonFiniteControlPoint { index }
            | Self::NonFiniteKnot { index }
            | Self::KnotsDecreasing { index, .. }
            | Self::KnotMultiplicity { index, .. }
            | Self::NonPositiveWeight { index } => Some(index),
            Self::Interpolation(error) => error.index(),
            _ => None,
        }
    }

    /// The values of the `{next}`, `{needed}` and `{got}` placeholders, where the error has them.
    #[must_use]
    pub fn details(&self) -> [Option<usize>; 3] {
        match *self {
            Self::TooFewControlPoints { needed, got }
            | Self::KnotVectorLength { needed, got }
            | Self::WeightCountMismatch { needed, got }
            | Self::InsertionTooManyCopies { needed, got } => [None, Some(needed), Some(got)],
            Self::KnotMultiplicity { needed, got, .. } => [None, Some(needed), Some(got)],
            Self::DegreeOutOfRange { got } => [None, None, Some(got)],
            Self::KnotsDecreasing { next, .. } => [Some(next), None, None],
            Self::Interpolation(error) => error.details(),
            _ => [None; 3],
        }
    }
}

impl fmt::Display for BSplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&fill_template(
            self.template(),
            self.index(),
            self.details(),
        ))
    }
}

impl std::error::Error for BSplineError {}

impl From<SplineError> for BSplineError {
    fn from(error: SplineError) -> Self {
        Self::Interpolation(error)
    }
}
