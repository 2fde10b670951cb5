//! The B-spline exercises across the boundary ([`spline_exercises::BSplineExercise`]): a basis
//! value, one de Boor step, a weight's effect. As for the other kinds, every export draws the
//! exercise again from its kind and seed, so that JavaScript keeps nothing alive in wasm.

use spline_core::Axis;
use spline_exercises::{
    Answer, BSplineExercise, BSplineExerciseKind, BSplineGiven, BSplineGrade, BSplineTarget,
};
use wasm_bindgen::prelude::wasm_bindgen;

use spline_wasm::{interleaved, SolveError};

use super::{exercise_error, ExerciseSlips};

/// The kind of B-spline exercise, as a number across the boundary ([`BSplineExerciseKind`]).
#[wasm_bindgen]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BSplineExerciseKindCode {
    /// [`BSplineExerciseKind::BasisValue`].
    BasisValue = 0,
    /// [`BSplineExerciseKind::DeBoorStep`].
    DeBoorStep = 1,
    /// [`BSplineExerciseKind::WeightEffect`].
    WeightEffect = 2,
}

/// The exercise of `kind` drawn from `seed` ([`BSplineExercise::from_seed`]).
fn drawn(kind: BSplineExerciseKindCode, seed: u32) -> BSplineExercise {
    let kind = match kind {
        BSplineExerciseKindCode::BasisValue => BSplineExerciseKind::BasisValue,
        BSplineExerciseKindCode::DeBoorStep => BSplineExerciseKind::DeBoorStep,
        BSplineExerciseKindCode::WeightEffect => BSplineExerciseKind::WeightEffect,
    };
    BSplineExercise::from_seed(kind, u64::from(seed))
}

/// What the student is given of the exercise of `kind` and `seed`: the curve, u, the target and
/// the givens, never the answer.
#[wasm_bindgen]
pub fn bspline_exercise_prompt(kind: BSplineExerciseKindCode, seed: u32) -> BSplineExercisePrompt {
    BSplineExercisePrompt {
        exercise: drawn(kind, seed),
    }
}

/// The right value(s) of the exercise ([`BSplineExercise::answer`]): for the answer key only.
#[wasm_bindgen]
pub fn bspline_exercise_answer(kind: BSplineExerciseKindCode, seed: u32) -> Vec<f64> {
    drawn(kind, seed).answer()
}

/// The slips the core recognises in the exercise and the value(s) each gives.
#[wasm_bindgen]
pub fn bspline_exercise_slips(kind: BSplineExerciseKindCode, seed: u32) -> ExerciseSlips {
    let (codes, values) = drawn(kind, seed)
        .slips()
        .into_iter()
        .map(|(slip, values)| (slip.code().to_owned(), values))
        .unzip::<_, _, Vec<String>, Vec<Vec<f64>>>();
    ExerciseSlips {
        codes,
        values: values.concat(),
    }
}

/// Grades an answer ([`BSplineExercise::grade`]): `values[i]` written with `digits[i]`
/// significant digits.
///
/// # Errors
/// [`spline_exercises::ExerciseError::AnswerCountMismatch`] unless there are as many values as the
/// exercise needs.
#[wasm_bindgen]
pub fn grade_bspline_exercise(
    kind: BSplineExerciseKindCode,
    seed: u32,
    values: &[f64],
    digits: &[u32],
) -> Result<BSplineExerciseGrade, SolveError> {
    let answer: Vec<Answer> = values
        .iter()
        .enumerate()
        .map(|(index, &value)| Answer {
            value,
            digits: digits.get(index).copied().unwrap_or(0),
        })
        .collect();
    drawn(kind, seed)
        .grade(&answer)
        .map(|grade| BSplineExerciseGrade { grade })
        .map_err(exercise_error)
}

/// A B-spline exercise's prompt, read through its getters.
#[wasm_bindgen]
pub struct BSplineExercisePrompt {
    exercise: BSplineExercise,
}

#[wasm_bindgen]
impl BSplineExercisePrompt {
    /// p.
    pub fn degree(&self) -> usize {
        self.exercise.curve().degree()
    }

    /// The knots u_0 ..= u_{n+p}.
    pub fn knots(&self) -> Vec<f64> {
        self.exercise.curve().knots().to_vec()
    }

    /// The control points, interleaved.
    pub fn control(&self) -> Vec<f64> {
        interleaved(self.exercise.curve().control())
    }

    /// The weights.
    pub fn weights(&self) -> Vec<f64> {
        self.exercise.curve().weights().to_vec()
    }

    /// u.
    pub fn parameter(&self) -> f64 {
        self.exercise.parameter()
    }

    /// The span k of u.
    pub fn span(&self) -> usize {
        self.exercise.span()
    }

    /// [`BSplineExerciseKind::code`] of the target's kind.
    pub fn target(&self) -> String {
        self.exercise.target().kind().code().to_owned()
    }

    /// i of N_i or w_i, j of d_j^r.
    pub fn target_index(&self) -> usize {
        self.exercise.target().index()
    }

    /// r, for a de Boor step.
    pub fn target_level(&self) -> Option<usize> {
        match self.exercise.target() {
            BSplineTarget::DeBoorStep { level, .. } => Some(level),
            _ => None,
        }
    }

    /// The new weight, for a weight's effect.
    pub fn target_weight(&self) -> Option<f64> {
        match self.exercise.target() {
            BSplineTarget::WeightEffect { weight, .. } => Some(weight),
            _ => None,
        }
    }

    /// `"x"` or `"y"`, for a weight's effect.
    pub fn target_axis(&self) -> Option<String> {
        match self.exercise.target() {
            BSplineTarget::WeightEffect { axis, .. } => Some(axis.code().to_owned()),
            _ => None,
        }
    }

    /// How many numbers the answer has.
    pub fn answer_count(&self) -> usize {
        self.exercise.target().answer_count()
    }

    /// [`spline_exercises::BSplineQuantity::code`] of each given.
    pub fn given_quantities(&self) -> Vec<String> {
        self.givens(|given| given.quantity.code().to_owned())
    }

    /// The index of each given.
    pub fn given_indices(&self) -> Vec<u32> {
        self.givens(|given| u32::try_from(given.index).unwrap_or(u32::MAX))
    }

    /// The level of each given de Boor point, u32::MAX for the others.
    pub fn given_levels(&self) -> Vec<u32> {
        self.givens(|given| {
            given
                .level
                .and_then(|level| u32::try_from(level).ok())
                .unwrap_or(u32::MAX)
        })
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

impl BSplineExercisePrompt {
    fn givens<T>(&self, field: impl Fn(&BSplineGiven) -> T) -> Vec<T> {
        self.exercise.givens().iter().map(field).collect()
    }
}

/// The grade of an answer to a B-spline exercise ([`BSplineGrade`]).
#[wasm_bindgen]
pub struct BSplineExerciseGrade {
    grade: BSplineGrade,
}

#[wasm_bindgen]
impl BSplineExerciseGrade {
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

    /// [`spline_exercises::BSplineSlip::code`] of the slip the answer shows, if any.
    pub fn slip(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.code().to_owned())
    }

    /// Its sentence.
    pub fn slip_template(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.template().to_owned())
    }

    /// Its hint.
    pub fn slip_hint(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.hint().to_owned())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_b_spline_exercise_is_drawn_again_and_grades_its_own_answer_and_its_slips() {
        for kind in [
            BSplineExerciseKindCode::BasisValue,
            BSplineExerciseKindCode::DeBoorStep,
            BSplineExerciseKindCode::WeightEffect,
        ] {
            let prompt = bspline_exercise_prompt(kind, 5);
            assert_eq!(prompt.knots(), bspline_exercise_prompt(kind, 5).knots());
            assert_eq!(prompt.control().len(), 2 * prompt.weights().len());
            let answer = bspline_exercise_answer(kind, 5);
            assert_eq!(answer.len(), prompt.answer_count());
            let grade = grade_bspline_exercise(kind, 5, &answer, &[17; 3]).expect("the count");
            assert!(grade.correct() && grade.slip().is_none());
            let slips = bspline_exercise_slips(kind, 5);
            if let Some(code) = slips.codes().first() {
                let values = &slips.values()[..answer.len()];
                let grade = grade_bspline_exercise(kind, 5, values, &[17; 3]).expect("the count");
                assert_eq!(grade.slip().as_deref(), Some(code.as_str()));
                assert!(grade.slip_template().is_some() && grade.slip_hint().is_some());
            }
            let count = prompt.given_values().len();
            assert_eq!(prompt.given_levels().len(), count);
        }
        let error = grade_bspline_exercise(BSplineExerciseKindCode::DeBoorStep, 5, &[1.0], &[3])
            .err()
            .expect("three numbers");
        assert_eq!(error.code(), "answer-count-mismatch");
    }
}
