//! Exercises: right and wrong answers of every kind, each slip named, the digit rule's edges, the
//! seeded generator's determinism and distribution, and that no input panics.

use proptest::prelude::*;
use spline_core::{Axis, DVec2, Method, Options, Parametrization};
use spline_exercises::{
    agrees_to_shown_digits, Answer, Exercise, ExerciseError, ExerciseKind, Quantity, Slip, Target,
    ThomasQuantity, MAX_GRADED_DIGITS,
};

/// An answer written with every digit the grading reads.
fn exact(value: f64) -> Answer {
    Answer {
        value,
        digits: MAX_GRADED_DIGITS,
    }
}

fn answers(values: &[f64]) -> Vec<Answer> {
    values.iter().copied().map(exact).collect()
}

fn points() -> Vec<DVec2> {
    vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 3.0),
        DVec2::new(4.0, 0.0),
        DVec2::new(6.0, 1.0),
    ]
}

/// Non-uniform friendly knots for [`points`]: h = 1, 2, 0.5, 1.5.
fn custom() -> Parametrization {
    Parametrization::Custom(vec![0.0, 1.0, 3.0, 3.5, 5.0])
}

fn make(parametrization: Parametrization, method: Method, target: Target) -> Exercise {
    let options = Options {
        closed: false,
        parametrization,
        method,
    };
    Exercise::new(points(), options, target).expect("a well-posed exercise")
}

fn clamped() -> Method {
    Method::Clamped {
        start: DVec2::new(1.0, 0.0),
        end: DVec2::new(0.0, -1.0),
    }
}

/// The slip the core names for an answer of `values`, which must be wrong.
fn slip_of(exercise: &Exercise, values: &[f64]) -> Option<Slip> {
    let grade = exercise.grade(&answers(values)).unwrap();
    assert!(!grade.correct, "{values:?} is the right answer");
    grade.slip
}

/// Whether the core knows what `slip` would give in `exercise` (it can name that slip there).
fn offers(exercise: &Exercise, slip: Slip) -> bool {
    exercise
        .slips()
        .iter()
        .any(|(candidate, _)| *candidate == slip)
}

/// The values `slip` gives in `exercise` (the first, where it gives two).
fn slip_values(exercise: &Exercise, slip: Slip) -> Vec<f64> {
    exercise
        .slips()
        .into_iter()
        .find(|(candidate, _)| *candidate == slip)
        .unwrap_or_else(|| panic!("{slip:?} is not a slip of {:?}", exercise.target()))
        .1
}

/// One exercise of every kind on several methods and knots.
fn exercises_of_every_kind() -> Vec<Exercise> {
    let coefficient = |interval, power| Target::Coefficient {
        interval,
        power,
        axis: Axis::Y,
    };
    let thomas = |quantity, row| Target::ThomasStep {
        quantity,
        row,
        axis: Axis::X,
    };
    let cardinal = Method::Cardinal { tension: 0.5 };
    vec![
        make(Parametrization::Uniform, Method::Natural, coefficient(1, 2)),
        make(custom(), cardinal.clone(), coefficient(2, 1)),
        make(
            Parametrization::Chordal,
            Method::NotAKnot,
            coefficient(3, 3),
        ),
        make(
            Parametrization::Centripetal { alpha: 0.5 },
            clamped(),
            coefficient(0, 0),
        ),
        make(
            custom(),
            Method::FiniteDifference,
            Target::Slope {
                knot: 2,
                axis: Axis::X,
            },
        ),
        make(
            custom(),
            cardinal.clone(),
            Target::Slope {
                knot: 1,
                axis: Axis::Y,
            },
        ),
        make(
            Parametrization::Uniform,
            Method::FiniteDifference,
            Target::Slope {
                knot: 0,
                axis: Axis::Y,
            },
        ),
        make(
            Parametrization::Chordal,
            Method::FiniteDifference,
            Target::Knot { index: 2 },
        ),
        make(
            Parametrization::Centripetal { alpha: 0.5 },
            cardinal,
            Target::Knot { index: 4 },
        ),
        make(
            custom(),
            Method::Natural,
            Target::SystemRow {
                row: 2,
                axis: Axis::X,
            },
        ),
        make(
            Parametrization::Uniform,
            clamped(),
            Target::SystemRow {
                row: 0,
                axis: Axis::Y,
            },
        ),
        make(
            custom(),
            Method::NotAKnot,
            Target::SystemRow {
                row: 4,
                axis: Axis::Y,
            },
        ),
        make(custom(), Method::Natural, thomas(ThomasQuantity::Pivot, 2)),
        make(
            Parametrization::Uniform,
            clamped(),
            thomas(ThomasQuantity::UpperPrime, 1),
        ),
        make(
            custom(),
            Method::NotAKnot,
            thomas(ThomasQuantity::RhsPrime, 3),
        ),
        make(
            custom(),
            Method::Natural,
            thomas(ThomasQuantity::Solution, 1),
        ),
    ]
}

#[test]
fn the_right_answer_is_correct_and_a_wrong_one_is_not_in_every_kind() {
    for exercise in exercises_of_every_kind() {
        let right = exercise.answer();
        assert_eq!(right.len(), exercise.target().answer_count());
        let grade = exercise.grade(&answers(&right)).unwrap();
        assert!(grade.correct, "{:?}", exercise.target());
        assert!(grade.entries.iter().all(|&agrees| agrees));
        assert_eq!(grade.slip, None);
        // Far from the right value and from every slip's.
        let wrong: Vec<f64> = right.iter().map(|value| 1000.0 + 7.0 * value).collect();
        let grade = exercise.grade(&answers(&wrong)).unwrap();
        assert!(!grade.correct, "{:?}", exercise.target());
        assert_eq!(grade.slip, None);
    }
}

#[test]
fn the_right_values_are_the_core_solves_values() {
    let exercise = make(
        custom(),
        Method::Natural,
        Target::SystemRow {
            row: 1,
            axis: Axis::Y,
        },
    );
    // Row 1 between h_0 = 1 and h_1 = 2: [h_1, 2h_1 + 2h_0, h_0 | 3(h_1 v_0 + h_0 v_1)], v_0 = 2, v_1 = 1/2.
    assert_eq!(
        exercise.answer(),
        vec![2.0, 6.0, 1.0, 3.0 * (2.0 * 2.0 + 0.5)]
    );
    let exercise = uniform_natural_a2_of_y();
    let hermite = exercise.spline().intervals[1];
    assert_eq!(exercise.answer(), vec![hermite.a[2].y]);
}

/// a2 of y on interval 1 of the uniform natural spline.
fn uniform_natural_a2_of_y() -> Exercise {
    let target = Target::Coefficient {
        interval: 1,
        power: 2,
        axis: Axis::Y,
    };
    make(Parametrization::Uniform, Method::Natural, target)
}

#[test]
fn a_row_grades_each_entry() {
    let exercise = make(
        custom(),
        Method::Natural,
        Target::SystemRow {
            row: 1,
            axis: Axis::Y,
        },
    );
    let mut answer = exercise.answer();
    answer[1] += 1.0;
    let grade = exercise.grade(&answers(&answer)).unwrap();
    assert!(!grade.correct);
    assert_eq!(grade.entries, vec![true, false, true, true]);
}

#[test]
fn swapped_a2_and_a3_are_named() {
    let exercise = uniform_natural_a2_of_y();
    let a3 = exercise.spline().intervals[1].a[3].y;
    assert_eq!(slip_of(&exercise, &[a3]), Some(Slip::SwappedA2A3));
}

#[test]
fn knot_gaps_left_out_are_named_in_coefficients_slopes_and_rows() {
    let targets = [
        (
            Method::Natural,
            Target::Coefficient {
                interval: 1,
                power: 1,
                axis: Axis::X,
            },
        ),
        (
            Method::Natural,
            Target::Coefficient {
                interval: 1,
                power: 3,
                axis: Axis::Y,
            },
        ),
        (
            Method::FiniteDifference,
            Target::Slope {
                knot: 2,
                axis: Axis::Y,
            },
        ),
        (
            Method::Natural,
            Target::SystemRow {
                row: 2,
                axis: Axis::Y,
            },
        ),
    ];
    for (method, target) in targets.clone() {
        let exercise = make(custom(), method, target);
        let values = slip_values(&exercise, Slip::KnotGapsLeftOut);
        assert_eq!(
            slip_of(&exercise, &values),
            Some(Slip::KnotGapsLeftOut),
            "{target:?}"
        );
    }
    // a1 = m_i h_i with h_1 = 2: without the gap it is m_1 alone.
    let exercise = make(custom(), Method::Natural, targets[0].1);
    assert_eq!(
        slip_values(&exercise, Slip::KnotGapsLeftOut),
        vec![exercise.spline().slopes[1].x]
    );
    // The uniform rows: [1, 4, 1 | 3(y_3 - y_1)].
    let exercise = make(custom(), Method::Natural, targets[3].1);
    assert_eq!(
        slip_values(&exercise, Slip::KnotGapsLeftOut),
        vec![1.0, 4.0, 1.0, -6.0]
    );
}

#[test]
fn no_knot_gap_slip_on_uniform_knots() {
    let exercise = make(
        Parametrization::Uniform,
        Method::FiniteDifference,
        Target::Slope {
            knot: 2,
            axis: Axis::X,
        },
    );
    assert!(!offers(&exercise, Slip::KnotGapsLeftOut));
}

#[test]
fn the_plain_average_is_named_for_a_cardinal_slope() {
    let exercise = make(
        custom(),
        Method::Cardinal { tension: 0.5 },
        Target::Slope {
            knot: 1,
            axis: Axis::X,
        },
    );
    // v_0 = 1, v_1 = 2/2 = 1 in x: the averages agree, so look at y: v_0 = 2, v_1 = 0.5.
    assert!(!offers(&exercise, Slip::PlainAverage));
    let exercise = make(
        custom(),
        Method::Cardinal { tension: 0.5 },
        Target::Slope {
            knot: 1,
            axis: Axis::Y,
        },
    );
    assert_eq!(
        slip_of(&exercise, &[0.5 * (2.0 + 0.5) / 2.0]),
        Some(Slip::PlainAverage)
    );
    // The weighted one: 0.5 (h_1 v_0 + h_0 v_1)/(h_0 + h_1) = 0.5 (4 + 0.5)/3.
    assert_eq!(exercise.answer(), vec![0.75]);
}

#[test]
fn uniform_knots_are_named_for_a_chordal_knot() {
    let exercise = make(
        Parametrization::Chordal,
        Method::FiniteDifference,
        Target::Knot { index: 2 },
    );
    assert_eq!(slip_of(&exercise, &[2.0]), Some(Slip::UniformKnots));
    assert_eq!(exercise.answer(), vec![5f64.sqrt() + 5f64.sqrt()]);
}

#[test]
fn the_natural_end_row_is_named_for_a_clamped_end() {
    for row in [0, 4] {
        let exercise = make(
            custom(),
            clamped(),
            Target::SystemRow { row, axis: Axis::X },
        );
        let values = slip_values(&exercise, Slip::NaturalEndRow);
        assert_eq!(slip_of(&exercise, &values), Some(Slip::NaturalEndRow));
    }
    let exercise = make(
        custom(),
        clamped(),
        Target::SystemRow {
            row: 0,
            axis: Axis::X,
        },
    );
    // [2h_0, h_0 | 3(x_1 - x_0)] with h_0 = 1, against the clamped [1, 0 | s_0].
    assert_eq!(
        slip_values(&exercise, Slip::NaturalEndRow),
        vec![0.0, 2.0, 1.0, 3.0]
    );
    assert_eq!(exercise.answer(), vec![0.0, 1.0, 0.0, 1.0]);
    let inner = make(
        custom(),
        clamped(),
        Target::SystemRow {
            row: 2,
            axis: Axis::X,
        },
    );
    assert!(!offers(&inner, Slip::NaturalEndRow));
}

#[test]
fn dividing_by_the_diagonal_is_named_in_the_forward_sweep() {
    for quantity in [ThomasQuantity::UpperPrime, ThomasQuantity::RhsPrime] {
        let exercise = make(
            custom(),
            Method::Natural,
            Target::ThomasStep {
                quantity,
                row: 2,
                axis: Axis::Y,
            },
        );
        let system = exercise.spline().system.clone().unwrap();
        let values = slip_values(&exercise, Slip::DiagonalInsteadOfPivot);
        if quantity == ThomasQuantity::UpperPrime {
            assert_eq!(values, vec![system.upper[2] / system.diagonal[2]]);
        }
        assert_eq!(
            slip_of(&exercise, &values),
            Some(Slip::DiagonalInsteadOfPivot)
        );
    }
}

#[test]
fn a_flipped_sign_is_named_in_every_kind_but_knots() {
    let pivot = Target::ThomasStep {
        quantity: ThomasQuantity::Pivot,
        row: 2,
        axis: Axis::X,
    };
    let solution = Target::ThomasStep {
        quantity: ThomasQuantity::Solution,
        row: 1,
        axis: Axis::Y,
    };
    let targets = [
        (
            Method::Natural,
            Target::Coefficient {
                interval: 1,
                power: 1,
                axis: Axis::X,
            },
        ),
        (
            Method::FiniteDifference,
            Target::Slope {
                knot: 2,
                axis: Axis::Y,
            },
        ),
        (
            Method::Natural,
            Target::SystemRow {
                row: 2,
                axis: Axis::Y,
            },
        ),
        (Method::Natural, pivot),
        (Method::NotAKnot, solution),
    ];
    for (method, target) in targets {
        let exercise = make(custom(), method, target);
        let values = slip_values(&exercise, Slip::SignFlipped);
        assert_eq!(
            slip_of(&exercise, &values),
            Some(Slip::SignFlipped),
            "{target:?}"
        );
    }
    // w_2 = b_2 - a_2 c'_1, flipped: b_2 + a_2 c'_1.
    let exercise = make(custom(), Method::Natural, pivot);
    let system = exercise.spline().system.clone().unwrap();
    let flipped = system.diagonal[2] + system.lower[2] * system.steps.upper_prime[1];
    assert_eq!(slip_values(&exercise, Slip::SignFlipped), vec![flipped]);
    let knot = make(
        Parametrization::Chordal,
        Method::FiniteDifference,
        Target::Knot { index: 2 },
    );
    assert!(!offers(&knot, Slip::SignFlipped));
}

#[test]
fn an_index_off_by_one_is_named_on_either_side_and_only_within_the_curve() {
    let exercise = make(
        custom(),
        Method::Natural,
        Target::Coefficient {
            interval: 1,
            power: 1,
            axis: Axis::X,
        },
    );
    let intervals = &exercise.spline().intervals;
    for neighbour in [0, 2] {
        assert_eq!(
            slip_of(&exercise, &[intervals[neighbour].a[1].x]),
            Some(Slip::OffByOne)
        );
    }
    let row = make(
        custom(),
        Method::Natural,
        Target::SystemRow {
            row: 0,
            axis: Axis::X,
        },
    );
    let off_by_one: Vec<_> = row
        .slips()
        .into_iter()
        .filter(|(slip, _)| *slip == Slip::OffByOne)
        .collect();
    assert_eq!(off_by_one.len(), 1, "row 0 has only row 1 beside it");
    assert_eq!(slip_of(&row, &off_by_one[0].1), Some(Slip::OffByOne));
}

#[test]
fn of_two_slips_giving_the_same_value_the_more_likely_is_named() {
    // On interval 0 of open finite differences m_0 = v_0 = Δ_0 (h = 1), so a2 + a3 = Δ_0 - m_0 = 0:
    // a3 is both a2 swapped and a2 with its sign flipped. The swap is the likelier slip.
    let exercise = make(
        Parametrization::Uniform,
        Method::FiniteDifference,
        Target::Coefficient {
            interval: 0,
            power: 2,
            axis: Axis::Y,
        },
    );
    let a = exercise.spline().intervals[0].a;
    assert_eq!(a[3].y, -a[2].y);
    assert_eq!(slip_of(&exercise, &[a[3].y]), Some(Slip::SwappedA2A3));
}

#[test]
fn the_digit_rule_needs_three_digits_and_accepts_rounding_and_cutting_off() {
    let answer = |value, digits| Answer { value, digits };
    let agrees = |value, digits, right| agrees_to_shown_digits(answer(value, digits), right, 1.0);
    // 2.345 to three digits: rounded 2.35 (a tie either way) and cut off 2.34 pass, 2.33 and 2.36 do not.
    assert!(agrees(2.35, 3, 2.345) && agrees(2.34, 3, 2.345));
    assert!(!agrees(2.33, 3, 2.345) && !agrees(2.36, 3, 2.345));
    // Fewer than three digits are graded as three: "2" is 2.00.
    assert!(!agrees(2.0, 1, 2.4) && agrees(2.0, 1, 2.0) && agrees(2.0, 1, 2.009));
    assert!(!agrees(2.3, 2, 2.345));
    // More digits, a finer rule: 2.345 to four digits is 2.345 or 2.344 at most one unit off.
    assert!(agrees(2.345, 4, 2.3454) && !agrees(2.343, 4, 2.3454));
    // Relative to the size of the right value.
    assert!(agrees(12300.0, 3, 12345.0) && !agrees(12200.0, 3, 12345.0));
    assert!(agrees(-0.000123, 3, -0.0001234) && !agrees(0.000123, 3, -0.0001234));
    // Beyond twelve digits, twelve: 1/3 typed to 20 digits is right.
    assert!(agrees(0.333_333_333_333_333_3, 20, 1.0 / 3.0));
    assert!(!agrees(0.333_333_333_32, 20, 1.0 / 3.0));
    // A right value of 0 (or rounding left near it) against a number of size one.
    assert!(agrees(0.0, 1, 0.0) && agrees(0.004, 1, 0.0) && !agrees(0.02, 1, 0.0));
    assert!(agrees(0.0, 3, 1e-13) && agrees_to_shown_digits(answer(0.0, 3), 1e-8, 1e2));
    assert!(!agrees(0.0, 3, 1e-3));
    // Never a NaN or an infinity.
    assert!(!agrees(f64::NAN, 3, 1.0) && !agrees(f64::INFINITY, 3, 1.0));
}

#[test]
fn an_answer_is_graded_to_its_shown_digits() {
    let exercise = make(
        Parametrization::Chordal,
        Method::FiniteDifference,
        Target::Knot { index: 1 },
    );
    // u_1 = √5 = 2.2360679...
    let grade = |value, digits| exercise.grade(&[Answer { value, digits }]).unwrap().correct;
    assert!(grade(2.24, 3) && grade(2.236, 4) && grade(2.23, 3));
    // Within one unit of the last digit, though neither rounded nor cut off: 0.93 of a unit away.
    assert!(grade(2.237, 4));
    assert!(!grade(2.2, 2) && !grade(2.238, 4) && !grade(2.25, 3));
}

#[test]
fn targets_the_curve_does_not_have_are_refused() {
    let options = |method| Options {
        closed: false,
        parametrization: Parametrization::Uniform,
        method,
    };
    let new = |method, target| Exercise::new(points(), options(method), target).map(|_| ());
    let x = Axis::X;
    assert_eq!(
        new(Method::Natural, Target::Slope { knot: 1, axis: x }),
        Err(ExerciseError::TargetNotInMethod)
    );
    assert_eq!(
        new(Method::Natural, Target::Knot { index: 1 }),
        Err(ExerciseError::TargetNotInMethod)
    );
    let row = Target::SystemRow { row: 1, axis: x };
    assert_eq!(
        new(Method::FiniteDifference, row),
        Err(ExerciseError::TargetNotInMethod)
    );
    let closed = Options {
        closed: true,
        ..options(Method::Natural)
    };
    assert_eq!(
        Exercise::new(points(), closed, row).map(|_| ()),
        Err(ExerciseError::TargetNotInMethod)
    );
    let interval = Target::Coefficient {
        interval: 4,
        power: 0,
        axis: x,
    };
    assert_eq!(
        new(Method::Natural, interval),
        Err(ExerciseError::TargetOutOfRange { index: 4, got: 4 })
    );
    let power = Target::Coefficient {
        interval: 0,
        power: 4,
        axis: x,
    };
    assert_eq!(
        new(Method::Natural, power),
        Err(ExerciseError::TargetOutOfRange { index: 4, got: 4 })
    );
    let thomas = Target::ThomasStep {
        quantity: ThomasQuantity::Pivot,
        row: 5,
        axis: x,
    };
    assert_eq!(
        new(Method::Natural, thomas),
        Err(ExerciseError::TargetOutOfRange { index: 5, got: 5 })
    );
    let error = ExerciseError::TargetOutOfRange { index: 5, got: 5 };
    assert_eq!(
        error.to_string(),
        "The exercise asks for number 5, but this curve has only 5 of them (counted from 0)."
    );
}

#[test]
fn an_answer_of_the_wrong_count_is_refused() {
    let exercise = make(
        custom(),
        Method::Natural,
        Target::SystemRow {
            row: 1,
            axis: Axis::Y,
        },
    );
    let error = ExerciseError::AnswerCountMismatch { needed: 4, got: 1 };
    assert_eq!(exercise.grade(&answers(&[1.0])), Err(error));
    assert_eq!(
        error.to_string(),
        "This answer needs 4 numbers; 1 were given."
    );
}

#[test]
fn the_givens_hold_what_the_student_needs_and_never_the_answer() {
    let coefficient = make(
        custom(),
        Method::Natural,
        Target::Coefficient {
            interval: 1,
            power: 2,
            axis: Axis::Y,
        },
    );
    let givens = coefficient.givens();
    let quantities: Vec<(Quantity, usize)> = givens
        .iter()
        .map(|given| (given.quantity, given.index))
        .collect();
    assert_eq!(
        quantities,
        vec![
            (Quantity::Knot, 1),
            (Quantity::Knot, 2),
            (Quantity::Slope, 1),
            (Quantity::Slope, 2)
        ]
    );
    assert_eq!(givens[2].value, coefficient.spline().slopes[1].y);
    let forward = make(
        custom(),
        Method::Natural,
        Target::ThomasStep {
            quantity: ThomasQuantity::RhsPrime,
            row: 2,
            axis: Axis::Y,
        },
    );
    let quantities: Vec<(Quantity, usize)> = forward
        .givens()
        .iter()
        .map(|given| (given.quantity, given.index))
        .collect();
    assert_eq!(
        quantities,
        vec![
            (Quantity::Lower, 2),
            (Quantity::Diagonal, 2),
            (Quantity::Upper, 2),
            (Quantity::Rhs, 2),
            (Quantity::UpperPrime, 1),
            (Quantity::RhsPrime, 1)
        ]
    );
    let back = make(
        custom(),
        Method::Natural,
        Target::ThomasStep {
            quantity: ThomasQuantity::Solution,
            row: 4,
            axis: Axis::X,
        },
    );
    let quantities: Vec<(Quantity, usize)> = back
        .givens()
        .iter()
        .map(|given| (given.quantity, given.index))
        .collect();
    assert_eq!(
        quantities,
        vec![(Quantity::RhsPrime, 4), (Quantity::UpperPrime, 4)]
    );
    let knot = make(
        Parametrization::Chordal,
        Method::FiniteDifference,
        Target::Knot { index: 2 },
    );
    assert!(knot.givens().is_empty());
}

#[test]
fn a_seed_gives_the_same_exercise_on_every_machine() {
    let exercise = Exercise::from_seed(ExerciseKind::Coefficient, 7);
    let expected = [
        DVec2::new(1.0, -2.0),
        DVec2::new(-2.0, -0.7),
        DVec2::new(3.7, 3.0),
        DVec2::new(0.0, -2.0),
    ];
    assert_eq!(exercise.points(), &expected);
    assert_eq!(
        exercise.options(),
        &Options {
            closed: true,
            parametrization: Parametrization::Centripetal { alpha: 0.5 },
            method: Method::NotAKnot
        }
    );
    assert_eq!(
        exercise.target(),
        Target::Coefficient {
            interval: 0,
            power: 1,
            axis: Axis::X
        }
    );
    let row = Exercise::from_seed(ExerciseKind::SystemRow, 7);
    assert_eq!(
        row.points(),
        &[
            DVec2::new(3.2, 0.0),
            DVec2::new(-0.3, -3.0),
            DVec2::new(-4.0, 4.0),
            DVec2::new(3.0, 3.0)
        ]
    );
    assert_eq!(
        row.options().parametrization,
        Parametrization::Custom(vec![0.0, 2.0, 3.5, 4.0])
    );
    assert_eq!(row.answer(), vec![1.5, 7.0, 2.0, -22.675]);
    for kind in ExerciseKind::ALL {
        assert_eq!(
            Exercise::from_seed(kind, 12345),
            Exercise::from_seed(kind, 12345)
        );
        assert_ne!(Exercise::from_seed(kind, 1), Exercise::from_seed(kind, 2));
    }
}

#[test]
fn drawn_exercises_follow_the_documented_distribution() {
    for kind in ExerciseKind::ALL {
        let mut closed = 0;
        for seed in 0..300 {
            let exercise = Exercise::from_seed(kind, seed);
            assert_eq!(exercise.target().kind(), kind);
            let points = exercise.points();
            assert!((4..=5).contains(&points.len()));
            for point in points {
                for coordinate in point.to_array() {
                    assert!(coordinate.abs() <= 4.0, "{coordinate}");
                    let tenths = coordinate * 10.0;
                    assert_eq!(
                        tenths,
                        tenths.round(),
                        "{coordinate} has one decimal at most"
                    );
                }
            }
            assert!(points.windows(2).all(|pair| pair[0] != pair[1]));
            if exercise.options().closed {
                closed += 1;
                assert_ne!(points[0], points[points.len() - 1]);
            }
            assert!(exercise.answer().iter().all(|value| value.is_finite()));
            let grade = exercise.grade(&answers(&exercise.answer())).unwrap();
            assert!(grade.correct, "seed {seed} of {kind:?}");
        }
        let expect_closed = matches!(kind, ExerciseKind::Coefficient | ExerciseKind::Slope);
        assert_eq!(
            closed > 0,
            expect_closed,
            "{kind:?}: {closed} closed of 300"
        );
    }
}

#[test]
fn every_slip_is_drawn_by_some_seed() {
    let mut seen = Vec::new();
    for kind in ExerciseKind::ALL {
        for seed in 0..200 {
            seen.extend(
                Exercise::from_seed(kind, seed)
                    .slips()
                    .into_iter()
                    .map(|(slip, _)| slip),
            );
        }
    }
    for slip in Slip::ALL {
        assert!(seen.contains(&slip), "{slip:?}");
    }
}

#[test]
fn slips_have_stable_codes_and_sentences() {
    let codes: Vec<&str> = Slip::ALL.iter().map(|slip| slip.code()).collect();
    assert_eq!(
        codes,
        [
            "swapped-a2-a3",
            "difference-reversed",
            "knot-gaps-left-out",
            "swapped-a2-a3-sign-flipped",
            "tension-factor-left-out",
            "plain-average",
            "same-interval-average",
            "opposite-interval-average",
            "finite-difference-slope",
            "average-not-divided",
            "uniform-knots",
            "chordal-for-centripetal",
            "centripetal-for-chordal",
            "distance-not-rooted",
            "step-not-summed",
            "natural-end-row",
            "gaps-swapped",
            "lower-upper-swapped",
            "factor-three-left-out",
            "gaps-swapped-sign-flipped",
            "diagonal-instead-of-pivot",
            "division-left-out",
            "sign-flipped",
            "off-by-one"
        ]
    );
    for slip in Slip::ALL {
        assert!(slip.template().ends_with('.') && slip.hint().ends_with('.'));
        // A placeholder of the catalogue is {name}; the course's subscripts, x_{i+1}, are text.
        for sentence in [slip.template(), slip.hint()] {
            let placeholder = sentence.split('{').skip(1).any(|after| {
                let name = after.split('}').next().unwrap_or("");
                let name = name.strip_prefix('^').unwrap_or(name);
                name.starts_with(|c: char| c.is_ascii_alphabetic())
                    && name.chars().all(|c| c.is_ascii_alphanumeric())
            });
            assert!(!placeholder, "sentences carry no numbers: {sentence}");
        }
    }
}

/// Any target index or power, on any small curve.
fn any_target() -> impl Strategy<Value = Target> {
    let axis = prop_oneof![Just(Axis::X), Just(Axis::Y)];
    let quantity = prop::sample::select(ThomasQuantity::ALL.to_vec());
    (0usize..8, 0usize..6, axis, quantity, 0usize..5).prop_map(
        |(index, power, axis, quantity, which)| match which {
            0 => Target::Coefficient {
                interval: index,
                power,
                axis,
            },
            1 => Target::Slope { knot: index, axis },
            2 => Target::Knot { index },
            3 => Target::SystemRow { row: index, axis },
            _ => Target::ThomasStep {
                quantity,
                row: index,
                axis,
            },
        },
    )
}

fn any_method() -> impl Strategy<Value = Method> {
    prop_oneof![
        Just(Method::FiniteDifference),
        (-1.0..2.0).prop_map(|tension| Method::Cardinal { tension }),
        Just(Method::Natural),
        Just(clamped()),
        Just(Method::NotAKnot),
    ]
}

fn any_parametrization() -> impl Strategy<Value = Parametrization> {
    prop_oneof![
        Just(Parametrization::Uniform),
        Just(Parametrization::Chordal),
        Just(Parametrization::Centripetal { alpha: 0.5 }),
        prop::collection::vec(-1.0..5.0, 0..8).prop_map(Parametrization::Custom),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn no_exercise_or_answer_panics(
        points in prop::collection::vec((-5i32..5, -5i32..5).prop_map(|(x, y)| DVec2::new(f64::from(x), f64::from(y))), 0..7),
        closed: bool,
        parametrization in any_parametrization(),
        method in any_method(),
        target in any_target(),
        values in prop::collection::vec(prop_oneof![any::<f64>(), -10.0..10.0], 0..5),
        digits in 0u32..40,
    ) {
        let options = Options { closed, parametrization, method };
        if let Ok(exercise) = Exercise::new(points, options, target) {
            let answer: Vec<Answer> = values.iter().map(|&value| Answer { value, digits }).collect();
            let _ = exercise.grade(&answer);
            let _ = exercise.givens();
            prop_assert!(exercise.answer().iter().all(|value| value.is_finite()));
            for (_, slip) in exercise.slips() {
                prop_assert_eq!(slip.len(), exercise.target().answer_count());
            }
        }
    }

    #[test]
    fn every_seed_draws_a_gradeable_exercise(seed: u64, kind in prop::sample::select(ExerciseKind::ALL.to_vec())) {
        let exercise = Exercise::from_seed(kind, seed);
        let grade = exercise.grade(&answers(&exercise.answer())).unwrap();
        prop_assert!(grade.correct);
    }
}

#[test]
fn the_instructor_names_the_target_on_the_seed_s_curve_and_an_index_beyond_it_is_refused() {
    for kind in ExerciseKind::ALL {
        for seed in 0..40 {
            let drawn = Exercise::from_seed(kind, seed);
            let count = drawn.spline().knots.len();
            for index in 0..count + 1 {
                match Exercise::from_seed_at(kind, seed, index) {
                    Ok(named) => {
                        assert_eq!(named.points(), drawn.points());
                        assert_eq!(named.options(), drawn.options());
                        assert_eq!(named.target().index(), index);
                        assert_eq!(named.target().code(), drawn.target().code());
                        assert_eq!(named.target().axis(), drawn.target().axis());
                        // Its answer is the value the core's solve has there.
                        let grade = named.grade(&answers(&named.answer())).unwrap();
                        assert!(grade.correct);
                    }
                    Err(error) => {
                        assert!(
                            matches!(error, ExerciseError::TargetOutOfRange { index: at, got } if at == index && got <= index),
                            "{kind:?} {seed} {index}: {error:?}"
                        );
                    }
                }
            }
            // The drawn index is always accepted, and gives the drawn exercise.
            let at = Exercise::from_seed_at(kind, seed, drawn.target().index()).unwrap();
            assert_eq!(at, drawn);
        }
    }
}

#[test]
fn an_assignment_s_items_share_one_curve_the_system_row_curve_of_its_seed() {
    for curve_seed in 0..30 {
        let curve = Exercise::from_seed(ExerciseKind::SystemRow, curve_seed);
        for kind in [
            ExerciseKind::Coefficient,
            ExerciseKind::SystemRow,
            ExerciseKind::ThomasStep,
        ] {
            for seed in 0..10 {
                let shared = Exercise::from_seed_on_curve(kind, seed, curve_seed).unwrap();
                assert_eq!(shared.points(), curve.points());
                assert_eq!(shared.options(), curve.options());
                assert_eq!(shared.target().kind(), kind);
                // The answer is the core's value on that curve, graded right; the draw is the same every time.
                assert!(shared.grade(&answers(&shared.answer())).unwrap().correct);
                assert_eq!(
                    shared,
                    Exercise::from_seed_on_curve(kind, seed, curve_seed).unwrap()
                );
            }
        }
        // A formula slope or a computed knot: a C2 curve on uniform or custom knots has neither.
        assert_eq!(
            Exercise::from_seed_on_curve(ExerciseKind::Slope, 1, curve_seed),
            Err(ExerciseError::TargetNotInMethod)
        );
    }
}
