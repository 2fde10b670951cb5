//! The exercises across the boundary ([`spline_exercises`]). Kinds 1 to 4, a value computed by
//! hand ([`exercise_prompt`], [`grade_exercise`], [`exercise_answer`], [`exercise_slips`]), are here;
//! kinds 5 and 6 are in [`curve`]. Each export draws the exercise again from its kind and seed, so
//! that JavaScript keeps no exercise alive in wasm; a curve's settings come back as one
//! [`CurveSettings`].

use spline_core::Axis;
use spline_exercises::{Answer, Exercise, ExerciseError, ExerciseKind, Given, Grade, Target};
use spline_wasm::{interleaved, CurveSettings, SolveError};
use wasm_bindgen::prelude::wasm_bindgen;

pub mod bspline;
pub mod curve;

pub use bspline::*;
pub use curve::*;

/// The exercises' error taken apart for JavaScript as the core's are ([`SolveError`]).
fn exercise_error(error: ExerciseError) -> SolveError {
    SolveError::taken_apart(
        error.code(),
        error.template(),
        error.index(),
        error.details(),
    )
}

/// The kind of exercise, as a number across the boundary ([`ExerciseKind`]).
#[wasm_bindgen]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExerciseKindCode {
    /// [`ExerciseKind::Coefficient`].
    Coefficient = 0,
    /// [`ExerciseKind::Slope`] (a slope or a knot).
    Slope = 1,
    /// [`ExerciseKind::SystemRow`].
    SystemRow = 2,
    /// [`ExerciseKind::ThomasStep`].
    ThomasStep = 3,
}

/// The exercise of `kind` drawn from `seed` ([`Exercise::from_seed`]), on the shared curve of
/// `curve` if one is named ([`Exercise::from_seed_on_curve`]), at the instructor's `target` index
/// if one is named ([`Exercise::at`]): every export below draws it again from these numbers, so
/// that JavaScript keeps no exercise alive in wasm.
///
/// # Errors
/// [`ExerciseError::TargetOutOfRange`] if the seed's curve has no such interval, knot or row;
/// [`ExerciseError::TargetNotInMethod`] for a slope on a shared curve.
fn drawn(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
    curve: Option<u32>,
) -> Result<Exercise, SolveError> {
    let kind = match kind {
        ExerciseKindCode::Coefficient => ExerciseKind::Coefficient,
        ExerciseKindCode::Slope => ExerciseKind::Slope,
        ExerciseKindCode::SystemRow => ExerciseKind::SystemRow,
        ExerciseKindCode::ThomasStep => ExerciseKind::ThomasStep,
    };
    let exercise = match curve {
        None => Exercise::from_seed(kind, u64::from(seed)),
        Some(curve_seed) => {
            Exercise::from_seed_on_curve(kind, u64::from(seed), u64::from(curve_seed))
                .map_err(exercise_error)?
        }
    };
    match target {
        None => Ok(exercise),
        Some(index) => exercise.at(index as usize).map_err(exercise_error),
    }
}

/// What the student is given of the exercise of `kind`, `seed` and `target`: the curve, the
/// target and the [`Exercise::givens`], never the answer.
///
/// # Errors
/// Those of `drawn`: a target the curve does not have.
#[wasm_bindgen]
pub fn exercise_prompt(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
    curve: Option<u32>,
) -> Result<ExercisePrompt, SolveError> {
    drawn(kind, seed, target, curve).map(|exercise| ExercisePrompt { exercise })
}

/// The right value(s) of the exercise of `kind` and `seed` ([`Exercise::answer`]): for the answer
/// key only.
///
/// # Errors
/// Those of `drawn`.
#[wasm_bindgen]
pub fn exercise_answer(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
    curve: Option<u32>,
) -> Result<Vec<f64>, SolveError> {
    drawn(kind, seed, target, curve).map(|exercise| exercise.answer())
}

/// The slips the core recognises in the exercise of `kind` and `seed` and the value(s) each gives
/// ([`Exercise::slips`]), for an answer key's "usual wrong answers".
///
/// # Errors
/// Those of `drawn`.
#[wasm_bindgen]
pub fn exercise_slips(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
    curve: Option<u32>,
) -> Result<ExerciseSlips, SolveError> {
    let (codes, values) = drawn(kind, seed, target, curve)?
        .slips()
        .into_iter()
        .map(|(slip, values)| (slip.code().to_owned(), values))
        .unzip::<_, _, Vec<String>, Vec<Vec<f64>>>();
    Ok(ExerciseSlips {
        codes,
        values: values.concat(),
    })
}

/// Grades an answer to the exercise of `kind` and `seed` ([`Exercise::grade`]): `values[i]`
/// written with `digits[i]` significant digits (a value without its count is graded to the
/// fewest digits, [`spline_exercises::MIN_GRADED_DIGITS`]).
///
/// # Errors
/// [`ExerciseError::AnswerCountMismatch`] unless there are as many values as the exercise needs;
/// those of `drawn`.
#[wasm_bindgen]
pub fn grade_exercise(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
    curve: Option<u32>,
    values: &[f64],
    digits: &[u32],
) -> Result<ExerciseGrade, SolveError> {
    let answer: Vec<Answer> = values
        .iter()
        .enumerate()
        .map(|(index, &value)| Answer {
            value,
            digits: digits.get(index).copied().unwrap_or(0),
        })
        .collect();
    drawn(kind, seed, target, curve)?
        .grade(&answer)
        .map(|grade| ExerciseGrade { grade })
        .map_err(exercise_error)
}

/// An exercise's prompt, read through its getters: the curve in `solve()` (of spline-wasm)'s terms, the target,
/// and the givens as parallel lists.
#[wasm_bindgen]
pub struct ExercisePrompt {
    exercise: Exercise,
}

#[wasm_bindgen]
impl ExercisePrompt {
    /// The points, interleaved.
    pub fn points(&self) -> Vec<f64> {
        interleaved(self.exercise.points())
    }

    /// The curve's settings.
    pub fn curve(&self) -> CurveSettings {
        self.exercise.options().clone().into()
    }

    /// [`Target::code`]: what the target is.
    pub fn target(&self) -> String {
        self.exercise.target().code().to_owned()
    }

    /// [`Target::index`]: the interval, knot or row.
    pub fn target_index(&self) -> usize {
        self.exercise.target().index()
    }

    /// k of a_k, for a coefficient.
    pub fn target_power(&self) -> Option<u32> {
        match self.exercise.target() {
            Target::Coefficient { power, .. } => u32::try_from(power).ok(),
            _ => None,
        }
    }

    /// `"x"` or `"y"`, where the value has a coordinate ([`Target::axis`]).
    pub fn target_axis(&self) -> Option<String> {
        self.exercise
            .target()
            .axis()
            .map(|axis| axis.code().to_owned())
    }

    /// [`ThomasQuantity::code`](spline_exercises::ThomasQuantity::code), for a Thomas step.
    pub fn target_quantity(&self) -> Option<String> {
        match self.exercise.target() {
            Target::ThomasStep { quantity, .. } => Some(quantity.code().to_owned()),
            _ => None,
        }
    }

    /// How many numbers the answer has ([`Target::answer_count`]).
    pub fn answer_count(&self) -> usize {
        self.exercise.target().answer_count()
    }

    /// [`Quantity::code`](spline_exercises::Quantity::code) of each given.
    pub fn given_quantities(&self) -> Vec<String> {
        self.givens(|given| given.quantity.code().to_owned())
    }

    /// The index of each given.
    pub fn given_indices(&self) -> Vec<u32> {
        self.givens(|given| u32::try_from(given.index).unwrap_or(u32::MAX))
    }

    /// The coordinate of each given, `"x"`, `"y"`, or `""` where it has none.
    pub fn given_axes(&self) -> Vec<String> {
        self.givens(|given| given.axis.map_or("", Axis::code).to_owned())
    }

    /// The value of each given.
    pub fn given_values(&self) -> Vec<f64> {
        self.givens(|given| given.value)
    }
}

impl ExercisePrompt {
    /// One field of every given, in order.
    fn givens<T>(&self, field: impl Fn(&Given) -> T) -> Vec<T> {
        self.exercise.givens().iter().map(field).collect()
    }
}

/// The slips of an exercise and their values: slip i gives the run of
/// [`ExercisePrompt::answer_count`] numbers at i · answer_count in [`ExerciseSlips::values`].
#[wasm_bindgen]
pub struct ExerciseSlips {
    pub(crate) codes: Vec<String>,
    pub(crate) values: Vec<f64>,
}

#[wasm_bindgen]
impl ExerciseSlips {
    /// [`Slip::code`](spline_exercises::Slip::code) of each slip, in the order grading tries them.
    pub fn codes(&self) -> Vec<String> {
        self.codes.clone()
    }

    /// Their values, back to back.
    pub fn values(&self) -> Vec<f64> {
        self.values.clone()
    }
}

/// The grade of an answer ([`Grade`]), with the slip's sentences for the TypeScript wrapper.
#[wasm_bindgen]
pub struct ExerciseGrade {
    grade: Grade,
}

#[wasm_bindgen]
impl ExerciseGrade {
    /// Whether every number is right.
    pub fn correct(&self) -> bool {
        self.grade.correct
    }

    /// 1 for each number that is right, 0 for each that is not.
    pub fn entries(&self) -> Vec<u8> {
        self.grade
            .entries
            .iter()
            .map(|&right| u8::from(right))
            .collect()
    }

    /// [`Slip::code`](spline_exercises::Slip::code) of the slip the answer shows, if it shows one.
    pub fn slip(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.code().to_owned())
    }

    /// [`Slip::template`](spline_exercises::Slip::template): what the student did.
    pub fn slip_template(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.template().to_owned())
    }

    /// [`Slip::hint`](spline_exercises::Slip::hint): what to look at next.
    pub fn slip_hint(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.hint().to_owned())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exercise_is_drawn_again_from_its_kind_and_seed_and_grades_its_own_answer() {
        for kind in [
            ExerciseKindCode::Coefficient,
            ExerciseKindCode::Slope,
            ExerciseKindCode::SystemRow,
            ExerciseKindCode::ThomasStep,
        ] {
            let prompt = exercise_prompt(kind, 7, None, None).expect("drawn");
            assert_eq!(
                prompt.points(),
                exercise_prompt(kind, 7, None, None)
                    .expect("drawn")
                    .points()
            );
            let answer = exercise_answer(kind, 7, None, None).expect("drawn");
            assert_eq!(answer.len(), prompt.answer_count());
            let grade =
                grade_exercise(kind, 7, None, None, &answer, &[17; 4]).expect("the right count");
            assert!(grade.correct() && grade.slip().is_none());
            assert!(grade.entries().iter().all(|&right| right == 1));
            let slips = exercise_slips(kind, 7, None, None).expect("drawn");
            assert_eq!(slips.values().len(), slips.codes().len() * answer.len());
            let count = prompt.given_values().len();
            assert_eq!(prompt.given_quantities().len(), count);
            assert_eq!(prompt.given_axes().len(), count);
        }
    }

    #[test]
    fn a_slip_comes_with_its_sentences_and_a_wrong_count_is_an_error() {
        let slips = exercise_slips(ExerciseKindCode::Coefficient, 7, None, None).expect("drawn");
        let answer = &slips.values()[..1];
        let grade = grade_exercise(ExerciseKindCode::Coefficient, 7, None, None, answer, &[17])
            .expect("one number");
        assert!(!grade.correct());
        assert_eq!(grade.slip().as_deref(), Some(slips.codes()[0].as_str()));
        assert!(grade.slip_template().is_some() && grade.slip_hint().is_some());
        let error = grade_exercise(ExerciseKindCode::SystemRow, 7, None, None, &[1.0], &[3])
            .err()
            .expect("a row needs four numbers");
        assert_eq!(error.code(), "answer-count-mismatch");
        let beyond = exercise_prompt(ExerciseKindCode::Coefficient, 7, Some(99), None)
            .err()
            .expect("no interval 99");
        assert_eq!(beyond.code(), "target-out-of-range");
        let named =
            exercise_prompt(ExerciseKindCode::Coefficient, 7, Some(1), None).expect("interval 1");
        assert_eq!(named.target_index(), 1);
        // A shared curve: the system-row exercise's curve of that seed; a slope is refused there.
        let shared =
            exercise_prompt(ExerciseKindCode::Coefficient, 3, None, Some(7)).expect("shared");
        let row = exercise_prompt(ExerciseKindCode::SystemRow, 7, None, None).expect("drawn");
        assert_eq!(shared.points(), row.points());
        let slope = exercise_prompt(ExerciseKindCode::Slope, 3, None, Some(7))
            .err()
            .expect("no formula slope on a C2 curve");
        assert_eq!(slope.code(), "target-not-in-method");
    }
}
