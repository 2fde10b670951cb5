//! The error type of the exercises: a curve the core cannot solve, or an exercise asked for
//! something its curve does not have.

use core::fmt;

use spline_bspline::BSplineError;
use spline_core::{fill_template, SplineError};

/// Why an exercise could not be made, graded or checked.
///
/// Like [`SplineError`], it has a stable [`ExerciseError::code`] and a student-facing
/// [`ExerciseError::template`] with `{index}`, `{next}`, `{needed}` and `{got}` placeholders, filled
/// by [`fmt::Display`] here and by the TypeScript wrapper on the web; a [`ExerciseError::Curve`]
/// error answers with the core's own code and sentence.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ExerciseError {
    /// The exercise's curve (or the student's, for "make it so") cannot be solved.
    Curve(SplineError),
    /// A B-spline exercise's curve cannot be made or evaluated at its parameter.
    BSpline(BSplineError),
    /// An exercise asks for entry `index` (an interval, knot, row or power k of a_k) of a curve that
    /// has only `got` of them.
    TargetOutOfRange {
        /// The index asked for.
        index: usize,
        /// How many there are (valid indices are 0 .. got - 1).
        got: usize,
    },
    /// An exercise asks for a value its curve does not compute: a formula slope of a C2 method, a
    /// computed knot of uniform or custom knots, a system row or Thomas step of a local method or
    /// a closed curve, or a de Boor step of a rational B-spline.
    TargetNotInMethod,
    /// An answer to an exercise has `got` numbers where it needs `needed` (one, or four for a row).
    AnswerCountMismatch {
        /// Numbers the exercise needs.
        needed: usize,
        /// Numbers given.
        got: usize,
    },
    /// A "make it so" exercise moves its points but keeps their number: the curve checked has
    /// `got` points where the exercise has `needed`.
    PointCountChanged {
        /// The exercise's points.
        needed: usize,
        /// The points of the curve checked.
        got: usize,
    },
}

impl From<SplineError> for ExerciseError {
    fn from(error: SplineError) -> Self {
        Self::Curve(error)
    }
}

impl From<BSplineError> for ExerciseError {
    fn from(error: BSplineError) -> Self {
        Self::BSpline(error)
    }
}

impl ExerciseError {
    /// A stable kebab-case name for programs and tests, e.g. `"target-out-of-range"`; the core's
    /// [`SplineError::code`] for a curve that cannot be solved.
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self {
            Self::Curve(error) => error.code(),
            Self::BSpline(error) => error.code(),
            Self::TargetOutOfRange { .. } => "target-out-of-range",
            Self::TargetNotInMethod => "target-not-in-method",
            Self::AnswerCountMismatch { .. } => "answer-count-mismatch",
            Self::PointCountChanged { .. } => "point-count-changed",
        }
    }

    /// The sentence for students, with `{index}`, `{next}`, `{needed}` and `{got}` placeholders.
    #[must_use]
    pub fn template(&self) -> &'static str {
        match self {
            Self::Curve(error) => error.template(),
            Self::BSpline(error) => error.template(),
            Self::TargetOutOfRange { .. } => "The exercise asks for number {index}, but this curve has only {got} of them (counted from 0).",
            Self::TargetNotInMethod => "The exercise asks for a value this curve does not compute: formula slopes need finite differences or cardinal, computed knots need chordal or centripetal, system rows and Thomas steps need natural, clamped or not-a-knot on an open curve, and a de Boor step needs a B-spline whose weights are all 1.",
            Self::AnswerCountMismatch { .. } => "This answer needs {needed} numbers; {got} were given.",
            Self::PointCountChanged { .. } => "This exercise keeps its {needed} points: move them, but do not add or delete any (the curve has {got}).",
        }
    }

    /// The value of the `{index}` placeholder, where the error has one.
    #[must_use]
    pub fn index(&self) -> Option<usize> {
        match *self {
            Self::Curve(error) => error.index(),
            Self::BSpline(error) => error.index(),
            Self::TargetOutOfRange { index, .. } => Some(index),
            _ => None,
        }
    }

    /// The values of the `{next}`, `{needed}` and `{got}` placeholders, where the error has them.
    #[must_use]
    pub fn details(&self) -> [Option<usize>; 3] {
        match *self {
            Self::Curve(error) => error.details(),
            Self::BSpline(error) => error.details(),
            Self::AnswerCountMismatch { needed, got } | Self::PointCountChanged { needed, got } => {
                [None, Some(needed), Some(got)]
            }
            Self::TargetOutOfRange { got, .. } => [None, None, Some(got)],
            Self::TargetNotInMethod => [None; 3],
        }
    }
}

impl fmt::Display for ExerciseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&fill_template(
            self.template(),
            self.index(),
            self.details(),
        ))
    }
}

impl std::error::Error for ExerciseError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Curve(error) => Some(error),
            Self::BSpline(error) => Some(error),
            _ => None,
        }
    }
}
