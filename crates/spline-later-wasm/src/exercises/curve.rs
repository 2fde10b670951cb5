//! Exercise kinds 5 and 6 across the boundary: "which one made this curve"
//! ([`which_curve_prompt`], [`grade_which_curve`]) and "make it so" ([`make_it_so_prompt`],
//! [`check_make_it_so`]). As for kinds 1 to 4, every export draws the exercise again from its
//! seed, so that JavaScript keeps nothing alive in wasm, and a curve's settings cross as the codes
//! of `solve()` (of spline-wasm) in one [`CurveSettings`].

use spline_core::Axis;
use spline_exercises::{ChoiceGrade, Goal, GoalCheck, MakeItSo, WhichCurve};
use wasm_bindgen::prelude::wasm_bindgen;

use spline_wasm::{interleaved, to_points, CurveSettings, SolveError};

use super::exercise_error;

/// What the student is shown of the "which one made this curve" exercise of `seed`: the points and
/// the choices ([`WhichCurve::from_seed`]). The drawn choice is there for the page to draw the curve
/// and for the answer key; the page never names it.
#[wasm_bindgen]
pub fn which_curve_prompt(seed: u32) -> WhichCurvePrompt {
    WhichCurvePrompt {
        exercise: WhichCurve::from_seed(u64::from(seed)),
    }
}

/// Grades choice `choice` of the exercise of `seed` ([`WhichCurve::grade`]).
///
/// # Errors
/// [`spline_exercises::ExerciseError::TargetOutOfRange`] if `choice` is not the index of a choice.
#[wasm_bindgen]
pub fn grade_which_curve(seed: u32, choice: usize) -> Result<WhichCurveGrade, SolveError> {
    WhichCurve::from_seed(u64::from(seed))
        .grade(choice)
        .map(|grade| WhichCurveGrade { grade })
        .map_err(exercise_error)
}

/// A "which one made this curve" exercise, read through its getters; choice i's settings are
/// [`WhichCurvePrompt::choice`] i.
#[wasm_bindgen]
pub struct WhichCurvePrompt {
    exercise: WhichCurve,
}

#[wasm_bindgen]
impl WhichCurvePrompt {
    /// The points, interleaved.
    pub fn points(&self) -> Vec<f64> {
        interleaved(self.exercise.points())
    }

    /// Whether the curve is closed.
    pub fn closed(&self) -> bool {
        self.exercise.options().closed
    }

    /// [`spline_exercises::Question::code`]: what the student picks.
    pub fn question(&self) -> String {
        self.exercise.question().code().to_owned()
    }

    /// The index of the choice that made the curve.
    pub fn drawn(&self) -> usize {
        self.exercise.drawn()
    }

    /// Every choice that makes the same curve, for the answer key.
    pub fn right_choices(&self) -> Vec<u32> {
        let right = self.exercise.right_choices().into_iter();
        right
            .map(|choice| u32::try_from(choice).unwrap_or(u32::MAX))
            .collect()
    }

    /// How many choices there are.
    pub fn choice_count(&self) -> usize {
        self.exercise.choices().len()
    }

    /// The settings of choice `index` (none beyond the last).
    pub fn choice(&self, index: usize) -> Option<CurveSettings> {
        let choice = self.exercise.choices().get(index)?;
        Some(CurveSettings::from(choice.clone()))
    }
}

/// The grade of a choice ([`ChoiceGrade`]), with the slip's sentences for the TypeScript wrapper.
#[wasm_bindgen]
pub struct WhichCurveGrade {
    grade: ChoiceGrade,
}

#[wasm_bindgen]
impl WhichCurveGrade {
    /// Whether the choice makes the drawn curve.
    pub fn correct(&self) -> bool {
        self.grade.correct
    }

    /// [`spline_exercises::CurveSlip::code`] of the confusion the choice shows, if it is a known one.
    pub fn slip(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.code().to_owned())
    }

    /// [`spline_exercises::CurveSlip::template`]: what distinguishes the two settings.
    pub fn slip_template(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.template().to_owned())
    }

    /// [`spline_exercises::CurveSlip::hint`]: what to look at.
    pub fn slip_hint(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.hint().to_owned())
    }
}

/// What the student is shown of the "make it so" exercise of `seed`: the curve at the start, the
/// goal and what may change ([`MakeItSo::from_seed`]), and, for the answer key only, a curve that
/// meets the goal ([`MakeItSo::solution`]).
#[wasm_bindgen]
pub fn make_it_so_prompt(seed: u32) -> MakeItSoPrompt {
    MakeItSoPrompt {
        exercise: MakeItSo::from_seed(u64::from(seed)),
    }
}

/// Checks the student's curve for the exercise of `seed` ([`MakeItSo::check`]): their `points`
/// (interleaved; read when the goal moves the points) and their `tension` (read when it sets it).
///
/// # Errors
/// [`spline_exercises::ExerciseError::PointCountChanged`], or the errors of a solve of the student's curve.
#[wasm_bindgen]
pub fn check_make_it_so(
    seed: u32,
    points: &[f64],
    tension: f64,
) -> Result<GoalCheckResult, SolveError> {
    MakeItSo::from_seed(u64::from(seed))
        .check(to_points(points), tension)
        .map(|check| GoalCheckResult { check })
        .map_err(exercise_error)
}

/// A "make it so" exercise, read through its getters.
#[wasm_bindgen]
pub struct MakeItSoPrompt {
    exercise: MakeItSo,
}

#[wasm_bindgen]
impl MakeItSoPrompt {
    /// The points at the start, interleaved.
    pub fn points(&self) -> Vec<f64> {
        interleaved(self.exercise.points())
    }

    /// The curve's settings at the start.
    pub fn curve(&self) -> CurveSettings {
        self.exercise.options().clone().into()
    }

    /// [`Goal::code`].
    pub fn goal(&self) -> String {
        self.exercise.goal().code().to_owned()
    }

    /// The goal's knot or interval (none for a target point).
    pub fn goal_index(&self) -> Option<usize> {
        match self.exercise.goal() {
            Goal::PassThrough { .. } => None,
            Goal::TangentAlong { knot, .. } | Goal::SecondDerivativeContinuous { knot, .. } => {
                Some(knot)
            }
            Goal::NoOvershoot { interval, .. } => Some(interval),
        }
    }

    /// `"x"` or `"y"`, for the goals about one coordinate.
    pub fn goal_axis(&self) -> Option<String> {
        match self.exercise.goal() {
            Goal::NoOvershoot { axis, .. } | Goal::SecondDerivativeContinuous { axis, .. } => {
                Some(Axis::code(axis).to_owned())
            }
            _ => None,
        }
    }

    /// The target point or the tangent's direction (two numbers; empty for the other goals).
    pub fn goal_vector(&self) -> Vec<f64> {
        match self.exercise.goal() {
            Goal::PassThrough { target: vector }
            | Goal::TangentAlong {
                direction: vector, ..
            } => vector.to_array().to_vec(),
            _ => Vec::new(),
        }
    }

    /// [`spline_exercises::Editable::code`]: what the student may change.
    pub fn editable(&self) -> String {
        self.exercise.goal().editable().code().to_owned()
    }

    /// [`Goal::tolerance`].
    pub fn tolerance(&self) -> f64 {
        self.exercise.goal().tolerance()
    }

    /// The points of a curve that meets the goal (for the answer key only), interleaved.
    pub fn solution_points(&self) -> Vec<f64> {
        self.exercise
            .solution()
            .map_or_else(Vec::new, |(points, _)| interleaved(&points))
    }

    /// The tension of that curve.
    pub fn solution_tension(&self) -> Option<f64> {
        self.exercise.solution().map(|(_, tension)| tension)
    }
}

/// A check of the student's curve ([`GoalCheck`]).
#[wasm_bindgen]
pub struct GoalCheckResult {
    check: GoalCheck,
}

#[wasm_bindgen]
impl GoalCheckResult {
    /// Whether the goal is met.
    pub fn met(&self) -> bool {
        self.check.met
    }

    /// How far off it is, in the goal's unit.
    pub fn off(&self) -> f64 {
        self.check.off
    }

    /// The goal's tolerance.
    pub fn tolerance(&self) -> f64 {
        self.check.tolerance
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_which_curve_prompt_lists_every_choice_and_grades_its_drawn_one_right() {
        let prompt = which_curve_prompt(7);
        let count = prompt.choice_count();
        assert!(count >= 3);
        let closed = prompt.closed();
        assert!((0..count).all(|index| prompt
            .choice(index)
            .is_some_and(|choice| choice.closed() == closed)));
        assert!(prompt.choice(count).is_none());
        assert!(grade_which_curve(7, prompt.drawn())
            .expect("a choice")
            .correct());
        let error = grade_which_curve(7, count).err().expect("no such choice");
        assert_eq!(error.code(), "target-out-of-range");
    }

    #[test]
    fn a_make_it_so_prompt_is_checked_at_its_start_and_at_its_solution() {
        let prompt = make_it_so_prompt(7);
        let start = check_make_it_so(7, &prompt.points(), prompt.curve().tension().unwrap_or(0.0))
            .expect("the start solves");
        assert!(!start.met() && start.off() > start.tolerance());
        let tension = prompt.solution_tension().expect("reachable");
        let solved = check_make_it_so(7, &prompt.solution_points(), tension).expect("it solves");
        assert!(solved.met());
        let error = check_make_it_so(7, &[0.0, 0.0], 0.0);
        let editable_points = prompt.editable() == "points";
        assert_eq!(error.is_err(), editable_points);
    }
}
