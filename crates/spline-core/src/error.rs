//! The one error type of the core: what is wrong with the input, where, in a sentence for students.

use core::fmt;

/// Why a spline could not be computed. Every variant names the offending index where there is one.
///
/// [`SplineError::code`] is a stable machine-readable name; [`SplineError::template`] is the
/// student-facing sentence with `{index}`, `{next}`, `{needed}` and `{got}` placeholders, filled by
/// [`fmt::Display`] here and by the TypeScript wrapper on the web (so that the wasm module carries
/// no number formatting).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SplineError {
    /// The method needs `needed` points and `got` were given.
    TooFewPoints {
        /// Minimum number of points for this method and curve (2; 3 closed; 3 not-a-knot).
        needed: usize,
        /// Number of points given.
        got: usize,
    },
    /// Point `index` has a coordinate that is NaN or infinite.
    NonFiniteCoordinate {
        /// Index of the point.
        index: usize,
    },
    /// Custom knot `index` is NaN or infinite.
    NonFiniteKnot {
        /// Index of the knot.
        index: usize,
    },
    /// Custom knot `index + 1` is not greater than knot `index`.
    KnotsNotIncreasing {
        /// Index of the first knot of the offending pair.
        index: usize,
    },
    /// The number of custom knots is not the number of points (open) or points + 1 (closed).
    KnotCountMismatch {
        /// Number of knots this curve needs.
        needed: usize,
        /// Number of knots given.
        got: usize,
    },
    /// Points `index` and `next` coincide, so a chordal or centripetal step would be zero.
    CoincidentPoints {
        /// Index of the first point of the pair.
        index: usize,
        /// Index of the second point (index + 1, or 0 when a closed curve wraps around).
        next: usize,
    },
    /// The tension c is NaN or infinite.
    NonFiniteTension,
    /// The centripetal exponent α is NaN, infinite or outside [0, 1].
    InvalidAlpha,
    /// The clamped end condition was asked for without both end slopes.
    MissingEndSlopes,
    /// End slope `index` (0 at the start, 1 at the end) is NaN or infinite.
    NonFiniteEndSlope {
        /// 0 for the first knot's slope, 1 for the last.
        index: usize,
    },
    /// Knots u_index and u_{index+1} are so close, compared with the other knot gaps, that the
    /// system's ratios h_{i-1}/h_i (or 1/h_i itself) overflow f64.
    KnotsTooClose {
        /// Index of the first knot of the pair.
        index: usize,
    },
    /// Points `index` and `next` are so close that their chordal or centripetal knot step is too
    /// small to compute with (e.g. 5e-324 apart), though not zero.
    PointsTooClose {
        /// Index of the first point of the pair.
        index: usize,
        /// Index of the second point (index + 1, or 0 when a closed curve wraps around).
        next: usize,
    },
    /// In function mode, points `index` and `next` have x values so close together (e.g. 1e-300
    /// apart) that the slopes and coefficients over that gap overflow f64, though they differ.
    XTooClose {
        /// Index of the first point of the pair.
        index: usize,
        /// Index of the second point (index + 1).
        next: usize,
    },
    /// The computation overflowed: the numbers are too large for f64 (e.g. coordinates near 1e308).
    Overflow,
    /// The tension, continuity or bias of knot `index` is NaN or infinite.
    NonFiniteKnotShape {
        /// Index of the knot.
        index: usize,
    },
    /// Kochanek–Bartels was given `got` sets of tension, continuity and bias for `needed` points.
    KnotShapeCountMismatch {
        /// One per point.
        needed: usize,
        /// Sets given.
        got: usize,
    },
    /// The function mode y(x) was asked for on a closed curve.
    ClosedFunction,
    /// Points `index` and `next` have the same x, so y(x) cannot pass through both.
    EqualX {
        /// Index of the first point of the pair.
        index: usize,
        /// index + 1.
        next: usize,
    },
    /// Point `next` lies left of point `index` in function mode.
    XNotIncreasing {
        /// Index of the first point of the pair.
        index: usize,
        /// index + 1.
        next: usize,
    },
    /// Monotone or Akima slopes were asked for on a parametric curve rather than a function y(x).
    NeedsFunctionMode,
}

impl SplineError {
    /// A stable kebab-case name for programs and tests, e.g. `"coincident-points"`.
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self {
            Self::TooFewPoints { .. } => "too-few-points",
            Self::NonFiniteCoordinate { .. } => "non-finite-coordinate",
            Self::NonFiniteKnot { .. } => "non-finite-knot",
            Self::KnotsNotIncreasing { .. } => "knots-not-increasing",
            Self::KnotCountMismatch { .. } => "knot-count-mismatch",
            Self::CoincidentPoints { .. } => "coincident-points",
            Self::NonFiniteTension => "non-finite-tension",
            Self::InvalidAlpha => "invalid-alpha",
            Self::MissingEndSlopes => "missing-end-slopes",
            Self::NonFiniteEndSlope { .. } => "non-finite-end-slope",
            Self::KnotsTooClose { .. } => "knots-too-close",
            Self::PointsTooClose { .. } => "points-too-close",
            Self::XTooClose { .. } => "x-too-close",
            Self::Overflow => "overflow",
            Self::NonFiniteKnotShape { .. } => "non-finite-knot-shape",
            Self::KnotShapeCountMismatch { .. } => "knot-shape-count-mismatch",
            Self::ClosedFunction => "closed-function",
            Self::EqualX { .. } => "equal-x",
            Self::XNotIncreasing { .. } => "x-not-increasing",
            Self::NeedsFunctionMode => "needs-function-mode",
        }
    }

    /// The sentence for students, with `{index}`, `{next}`, `{needed}` and `{got}` placeholders.
    #[must_use]
    pub fn template(&self) -> &'static str {
        match self {
            Self::TooFewPoints { .. } => "This curve needs at least {needed} points; it has {got}.",
            Self::NonFiniteCoordinate { .. } => "Point P{index} has a coordinate that is not a finite number.",
            Self::NonFiniteKnot { .. } => "Knot u{index} is not a finite number.",
            Self::KnotsNotIncreasing { .. } => "Knots must increase: u{next} is not greater than u{index}.",
            Self::KnotCountMismatch { .. } => "There must be {needed} knots for these points; {got} were given.",
            Self::CoincidentPoints { .. } => "Points P{index} and P{next} coincide, so the knot step between them would be zero. Move one of them or use uniform knots.",
            Self::NonFiniteTension => "The tension c is not a finite number.",
            Self::InvalidAlpha => "The centripetal exponent α must be a number between 0 and 1.",
            Self::MissingEndSlopes => "The clamped end condition needs both end slopes.",
            Self::NonFiniteEndSlope { .. } => "End slope {index} has a component that is not a finite number.",
            Self::KnotsTooClose { .. } => "Knots u{index} and u{next} are too close together to compute with, compared with the other knot gaps: move them apart.",
            Self::PointsTooClose { .. } => "Points P{index} and P{next} are too close together to compute with: move them apart or use uniform knots.",
            Self::XTooClose { .. } => "Points P{index} and P{next} have x values too close together to compute with: move them apart, left or right.",
            Self::Overflow => "The numbers are too large to compute with: scale the points down.",
            Self::NonFiniteKnotShape { .. } => "The tension, continuity or bias at knot u{index} is not a finite number.",
            Self::KnotShapeCountMismatch { .. } => "Kochanek–Bartels needs a tension, continuity and bias for each of the {needed} points; {got} were given.",
            Self::ClosedFunction => "A function y(x) cannot be a closed curve: open the curve or leave function mode.",
            Self::EqualX { .. } => "Points P{index} and P{next} have the same x, so a function y(x) cannot pass through both: move one of them left or right.",
            Self::XNotIncreasing { .. } => "Point P{next} lies left of P{index}: in function mode the points go from left to right, in order of x.",
            Self::NeedsFunctionMode => "Monotone and Akima slopes interpolate a function y(x): switch to function mode.",
        }
    }

    /// The offending index, where the error has one (a point, a knot or an end slope).
    #[must_use]
    pub fn index(&self) -> Option<usize> {
        match *self {
            Self::NonFiniteCoordinate { index }
            | Self::NonFiniteKnot { index }
            | Self::KnotsNotIncreasing { index }
            | Self::CoincidentPoints { index, .. }
            | Self::KnotsTooClose { index }
            | Self::PointsTooClose { index, .. }
            | Self::XTooClose { index, .. }
            | Self::NonFiniteEndSlope { index }
            | Self::NonFiniteKnotShape { index }
            | Self::EqualX { index, .. }
            | Self::XNotIncreasing { index, .. } => Some(index),
            _ => None,
        }
    }

    /// The values of the `{next}`, `{needed}` and `{got}` placeholders, where the error has them.
    #[must_use]
    pub fn details(&self) -> [Option<usize>; 3] {
        match *self {
            Self::TooFewPoints { needed, got }
            | Self::KnotCountMismatch { needed, got }
            | Self::KnotShapeCountMismatch { needed, got } => [None, Some(needed), Some(got)],
            Self::CoincidentPoints { next, .. }
            | Self::PointsTooClose { next, .. }
            | Self::XTooClose { next, .. }
            | Self::EqualX { next, .. }
            | Self::XNotIncreasing { next, .. } => [Some(next), None, None],
            Self::KnotsNotIncreasing { index } | Self::KnotsTooClose { index } => {
                [Some(index + 1), None, None]
            }
            _ => [None; 3],
        }
    }
}

impl fmt::Display for SplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&fill_template(
            self.template(),
            self.index(),
            self.details(),
        ))
    }
}

impl std::error::Error for SplineError {}

/// `template` with its `{index}`, `{next}`, `{needed}` and `{got}` placeholders replaced by `index`
/// and `details` (`[next, needed, got]`, as [`SplineError::details`] gives them); a placeholder
/// without a value stays as it is. Shared by the errors of the crates built on this one.
#[must_use]
pub fn fill_template(template: &str, index: Option<usize>, details: [Option<usize>; 3]) -> String {
    let [next, needed, got] = details;
    let mut text = template.to_owned();
    for (name, value) in [
        ("{index}", index),
        ("{next}", next),
        ("{needed}", needed),
        ("{got}", got),
    ] {
        if let Some(value) = value {
            text = text.replace(name, &value.to_string());
        }
    }
    text
}
