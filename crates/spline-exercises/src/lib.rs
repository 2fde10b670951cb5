//! The exercises of the Spline Lab course, graded by [`spline_core`]'s own solve.
//!
//! Kinds 1 to 4 ask for one value of a curve computed by hand ([`Exercise`]: a coefficient a_k, a
//! slope m_i or knot u_i, a row of the tridiagonal system, a step of the Thomas algorithm) and name
//! the usual [`Slip`] of a wrong answer; kind 5 asks which method made a curve ([`WhichCurve`]) and
//! kind 6 asks for an edit that meets a goal ([`MakeItSo`]). The B-spline kinds ([`BSplineExercise`])
//! ask for a basis function's value, one step of de Boor's algorithm or a weight's effect. Each is drawn from a seed, the same on
//! every machine. Errors are [`ExerciseError`]s: the core's [`spline_core::SplineError`] for a curve
//! that cannot be solved, or what the exercise asked for that its curve does not have.
//!
//! ```
//! use spline_exercises::{Answer, Exercise, ExerciseKind};
//! let exercise = Exercise::from_seed(ExerciseKind::Coefficient, 7);
//! let right: Vec<Answer> = exercise
//!     .answer()
//!     .into_iter()
//!     .map(|value| Answer { value, digits: 12 })
//!     .collect();
//! assert!(exercise.grade(&right).unwrap().correct);
//! ```
#![forbid(unsafe_code)]

mod bspline;
mod error;
mod exercise;
mod make_it_so;
mod which_curve;

pub use bspline::{
    BSplineExercise, BSplineExerciseKind, BSplineGiven, BSplineGrade, BSplineQuantity, BSplineSlip,
    BSplineTarget,
};
pub use error::ExerciseError;
pub use exercise::{
    agrees_to_shown_digits, Answer, Exercise, ExerciseKind, Given, Grade, Quantity, Slip, Target,
    ThomasQuantity, MAX_GRADED_DIGITS, MIN_GRADED_DIGITS, ROW_ANSWER_COUNT,
};
pub use make_it_so::{
    Editable, Goal, GoalCheck, MakeItSo, OVERSHOOT_TOLERANCE, PASS_THROUGH_TOLERANCE,
    SECOND_DERIVATIVE_TOLERANCE, TANGENT_TOLERANCE_DEGREES,
};
pub use which_curve::{
    curve_distance, ChoiceGrade, CurveSlip, Question, WhichCurve, MIN_VISIBLE_DIFFERENCE,
    SAME_CURVE_SAMPLES, SAME_CURVE_TOLERANCE,
};
