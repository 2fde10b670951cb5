//! Exercise kinds 5 and 6: "which one made this curve" graded by comparing curves, each usual
//! confusion named, and "make it so" checked against hand-computed curves; the seeded draws'
//! determinism and reachability; bad input.

use spline_core::{solve, Axis, DVec2, Method, Options, Parametrization, SplineError};
use spline_exercises::{
    curve_distance, CurveSlip, Editable, ExerciseError, Goal, MakeItSo, Question, WhichCurve,
    MIN_VISIBLE_DIFFERENCE, OVERSHOOT_TOLERANCE, PASS_THROUGH_TOLERANCE, SAME_CURVE_TOLERANCE,
};

const SEEDS: std::ops::Range<u64> = 0..120;

fn p(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn options(parametrization: Parametrization, method: Method) -> Options {
    Options {
        closed: false,
        parametrization,
        method,
    }
}

/// Uneven points: chords of lengths about 1, 3.2, 1.4, 3.
fn uneven() -> Vec<DVec2> {
    vec![
        p(0.0, 0.0),
        p(1.0, 0.0),
        p(2.0, 3.0),
        p(3.0, 2.0),
        p(0.0, 2.0),
    ]
}

fn which(
    points: Vec<DVec2>,
    question: Question,
    choices: Vec<Options>,
    drawn: usize,
) -> WhichCurve {
    WhichCurve::new(points, question, choices, drawn).expect("every choice solves")
}

/// The slip of picking `chosen` where `truth` made the curve through [`uneven`].
fn slip(chosen: Options, truth: Options) -> Option<CurveSlip> {
    let exercise = which(uneven(), Question::Method, vec![truth, chosen], 0);
    let grade = exercise.grade(1).unwrap();
    assert!(!grade.correct);
    grade.slip
}

mod which_curve {
    use super::*;

    #[test]
    fn the_drawn_setting_is_right_and_a_visibly_different_one_is_wrong() {
        let choices = vec![
            options(Parametrization::Uniform, Method::Natural),
            options(Parametrization::Uniform, Method::NotAKnot),
        ];
        let exercise = which(uneven(), Question::EndCondition, choices, 1);
        assert!(exercise.grade(1).unwrap().correct);
        let wrong = exercise.grade(0).unwrap();
        assert!(!wrong.correct);
        assert_eq!(wrong.slip, Some(CurveSlip::EndsConfused));
        assert!(exercise.distance(0).unwrap() > MIN_VISIBLE_DIFFERENCE * exercise.size());
    }

    #[test]
    fn finite_differences_and_catmull_rom_are_the_same_curve_on_uniform_knots_only() {
        // Uniform: m_i = (P_{i+1} - P_{i-1})/2 for both, m_0 = P_1 - P_0 for both.
        let on = |parametrization: Parametrization| {
            let choices = vec![
                options(parametrization.clone(), Method::FiniteDifference),
                options(parametrization, Method::Cardinal { tension: 0.0 }),
            ];
            which(uneven(), Question::Method, choices, 0).right_choices()
        };
        assert_eq!(on(Parametrization::Uniform), vec![0, 1]);
        assert_eq!(on(Parametrization::Chordal), vec![0]);
    }

    #[test]
    fn on_evenly_spaced_points_every_parametrization_makes_the_same_curve() {
        // Chords all 2: chordal knots 0, 2, 4, 6 and centripetal 0, √2, 2√2, 3√2 are proportional to
        // uniform ones, and a Hermite curve at the same ū does not change when every h_i and 1/m_i
        // scale alike.
        let square = vec![p(0.0, 0.0), p(2.0, 0.0), p(2.0, 2.0), p(0.0, 2.0)];
        let choices = [
            Parametrization::Uniform,
            Parametrization::Chordal,
            Parametrization::Centripetal { alpha: 0.5 },
        ]
        .into_iter()
        .map(|parametrization| options(parametrization, Method::Natural))
        .collect();
        let exercise = which(square, Question::Parametrization, choices, 1);
        assert_eq!(exercise.right_choices(), vec![0, 1, 2]);
        assert!(exercise.grade(2).unwrap().correct);
    }

    #[test]
    fn the_distance_of_two_curves_is_zero_for_one_curve_and_its_offset_otherwise() {
        let points = uneven();
        let method = options(Parametrization::Uniform, Method::Natural);
        let spline = solve(&points, &method).unwrap();
        assert_eq!(curve_distance(&spline, &spline), 0.0);
        // Every point moved by (0, 0.5): the C2 spline is affine-invariant, so the curve moves by 0.5.
        let moved: Vec<DVec2> = points.iter().map(|point| *point + p(0.0, 0.5)).collect();
        let offset = curve_distance(&spline, &solve(&moved, &method).unwrap());
        assert!((offset - 0.5).abs() < 1e-12);
        // Fewer intervals: not the same curve at all.
        let shorter = solve(&points[..4], &method).unwrap();
        assert_eq!(curve_distance(&spline, &shorter), f64::INFINITY);
    }

    #[test]
    fn each_usual_confusion_is_named_both_ways() {
        let uniform = |method| options(Parametrization::Uniform, method);
        let natural = || uniform(Method::Natural);
        let not_a_knot = || uniform(Method::NotAKnot);
        let clamped = || {
            uniform(Method::Clamped {
                start: p(1.0, 2.0),
                end: p(-1.0, 0.0),
            })
        };
        let cardinal = |tension| uniform(Method::Cardinal { tension });
        let knots = |parametrization| options(parametrization, Method::Natural);
        let centripetal = || knots(Parametrization::Centripetal { alpha: 0.5 });
        let cases = [
            (natural(), not_a_knot(), CurveSlip::EndsConfused),
            (not_a_knot(), natural(), CurveSlip::EndsConfused),
            (clamped(), natural(), CurveSlip::ClampedConfused),
            (not_a_knot(), clamped(), CurveSlip::ClampedConfused),
            (
                knots(Parametrization::Chordal),
                centripetal(),
                CurveSlip::ChordalCentripetal,
            ),
            (
                centripetal(),
                knots(Parametrization::Chordal),
                CurveSlip::ChordalCentripetal,
            ),
            (
                knots(Parametrization::Uniform),
                centripetal(),
                CurveSlip::UniformKnotsConfused,
            ),
            (
                knots(Parametrization::Chordal),
                knots(Parametrization::Uniform),
                CurveSlip::UniformKnotsConfused,
            ),
            (cardinal(0.25), cardinal(0.5), CurveSlip::TensionTooLow),
            (cardinal(0.75), cardinal(0.5), CurveSlip::TensionTooHigh),
            (
                uniform(Method::FiniteDifference),
                natural(),
                CurveSlip::LocalVersusC2,
            ),
            (natural(), cardinal(0.5), CurveSlip::LocalVersusC2),
            // Evenly spaced knots: finite differences are Catmull-Rom, only (1 - c) differs.
            (
                uniform(Method::FiniteDifference),
                cardinal(0.5),
                CurveSlip::TensionShortensTangents,
            ),
            (
                cardinal(0.5),
                uniform(Method::FiniteDifference),
                CurveSlip::TensionShortensTangents,
            ),
            // Uneven chordal knots: the weights differ, and the length too where c > 0.
            (
                options(Parametrization::Chordal, Method::FiniteDifference),
                options(Parametrization::Chordal, Method::Cardinal { tension: 0.5 }),
                CurveSlip::AverageVersusCardinal,
            ),
            (
                options(Parametrization::Chordal, Method::FiniteDifference),
                options(Parametrization::Chordal, Method::Cardinal { tension: 0.0 }),
                CurveSlip::AverageVersusCatmullRom,
            ),
        ];
        for (chosen, truth, expected) in cases {
            assert_eq!(
                slip(chosen.clone(), truth.clone()),
                Some(expected),
                "{chosen:?} for {truth:?}"
            );
        }
        assert_eq!(CurveSlip::ALL.len(), 10);
    }

    #[test]
    fn a_confusion_that_is_no_usual_one_is_wrong_without_a_slip() {
        let clamped = |start| {
            options(
                Parametrization::Uniform,
                Method::Clamped {
                    start,
                    end: p(0.0, 1.0),
                },
            )
        };
        assert_eq!(slip(clamped(p(1.0, 0.0)), clamped(p(0.0, 3.0))), None);
    }

    #[test]
    fn bad_input_is_named() {
        let choices = || {
            vec![
                options(Parametrization::Uniform, Method::Natural),
                options(Parametrization::Uniform, Method::NotAKnot),
            ]
        };
        let exercise = which(uneven(), Question::EndCondition, choices(), 0);
        assert_eq!(
            exercise.grade(2),
            Err(ExerciseError::TargetOutOfRange { index: 2, got: 2 })
        );
        assert_eq!(
            WhichCurve::new(uneven(), Question::EndCondition, choices(), 5).unwrap_err(),
            ExerciseError::TargetOutOfRange { index: 5, got: 2 }
        );
        assert_eq!(
            WhichCurve::new(uneven(), Question::Method, choices()[..1].to_vec(), 0).unwrap_err(),
            ExerciseError::TargetOutOfRange { index: 1, got: 1 }
        );
        let repeated = vec![p(0.0, 0.0), p(0.0, 0.0), p(1.0, 1.0)];
        let knots = vec![
            options(Parametrization::Uniform, Method::Natural),
            options(Parametrization::Chordal, Method::Natural),
        ];
        assert_eq!(
            WhichCurve::new(repeated, Question::Parametrization, knots, 0).unwrap_err(),
            ExerciseError::Curve(SplineError::CoincidentPoints { index: 0, next: 1 })
        );
    }

    #[test]
    fn a_seed_draws_the_same_exercise_and_every_draw_can_be_told_apart() {
        let mut questions = std::collections::HashSet::new();
        let mut coincidences = 0;
        for seed in SEEDS {
            let exercise = WhichCurve::from_seed(seed);
            assert_eq!(exercise, WhichCurve::from_seed(seed));
            questions.insert(exercise.question().code());
            let right = exercise.right_choices();
            assert!(right.contains(&exercise.drawn()), "seed {seed}");
            assert!(right.len() < exercise.choices().len(), "seed {seed}");
            coincidences += usize::from(right.len() > 1);
            for choice in 0..exercise.choices().len() {
                let distance = exercise.distance(choice).unwrap();
                let same = distance <= SAME_CURVE_TOLERANCE * exercise.size();
                assert_eq!(exercise.grade(choice).unwrap().correct, same);
                assert!(
                    same || distance >= MIN_VISIBLE_DIFFERENCE * exercise.size(),
                    "seed {seed}"
                );
                assert!(exercise
                    .points()
                    .iter()
                    .all(|point| (point.x * 10.0).fract() == 0.0));
            }
        }
        assert_eq!(questions.len(), Question::ALL.len());
        // Finite differences and Catmull-Rom on uniform knots: some draws have two right choices.
        assert!(coincidences > 0);
    }
}

mod make_it_so {
    use super::*;

    fn uniform(method: Method) -> Options {
        options(Parametrization::Uniform, method)
    }

    fn catmull_rom() -> Options {
        uniform(Method::Cardinal { tension: 0.0 })
    }

    #[test]
    fn pass_through_measures_the_distance_to_the_curve() {
        // Evenly spaced points on the x axis: the Catmull-Rom curve is the axis itself (x(u) = u),
        // so a target at height 0.4 is 0.4 off, whatever the tension.
        let line: Vec<DVec2> = (0..4).map(|i| p(f64::from(i), 0.0)).collect();
        let goal = Goal::PassThrough {
            target: p(1.5, 0.4),
        };
        let exercise = MakeItSo::new(line.clone(), catmull_rom(), goal).unwrap();
        let check = exercise.check(&line, 0.3).unwrap();
        assert!((check.off - 0.4).abs() < 1e-9);
        assert!(!check.met);
        assert_eq!(check.tolerance, PASS_THROUGH_TOLERANCE);
    }

    #[test]
    fn pass_through_is_met_at_the_tension_that_puts_the_middle_of_an_interval_on_the_target() {
        // Interval 1 of uniform cardinal slopes m_i = (1 - c)(P_{i+1} - P_{i-1})/2: its middle is
        // (P_1 + P_2)/2 + (m_1 - m_2)/8 (h = 1).
        let points = vec![p(0.0, 0.0), p(2.0, 0.0), p(0.0, 2.0), p(-2.0, 2.0)];
        let c = 0.8;
        let slope = |i: usize| (1.0 - c) * (points[i + 1] - points[i - 1]) / 2.0;
        let target = (points[1] + points[2]) / 2.0 + (slope(1) - slope(2)) / 8.0;
        let exercise =
            MakeItSo::new(points.clone(), catmull_rom(), Goal::PassThrough { target }).unwrap();
        let at = exercise.check(&points, c).unwrap();
        assert!(at.met && at.off < 1e-9, "{at:?}");
        assert!(!exercise.check(&points, 0.0).unwrap().met);
        // A tension goal ignores the points it is given: the student cannot move them.
        let moved: Vec<DVec2> = points.iter().map(|point| *point + p(1.0, 1.0)).collect();
        assert_eq!(exercise.check(&moved, c).unwrap(), at);
        let (key_points, key_tension) = exercise.solution().unwrap();
        assert_eq!(key_points, points);
        assert!(exercise.check(&points, key_tension).unwrap().met);
    }

    #[test]
    fn the_tangent_is_off_by_its_angle_to_the_direction() {
        // Finite differences on uniform knots: m_1 = (P_2 - P_0)/2 = (1, 1), at 45° to (1, 0) and
        // along (1, 1) (or (-1, -1): a line has two directions).
        let points = vec![p(0.0, 0.0), p(1.0, 0.0), p(2.0, 2.0), p(3.0, 2.0)];
        let along = |direction| {
            let goal = Goal::TangentAlong { knot: 1, direction };
            let exercise =
                MakeItSo::new(points.clone(), uniform(Method::FiniteDifference), goal).unwrap();
            assert_eq!(exercise.goal().editable(), Editable::Points);
            exercise.check(&points, 0.0).unwrap()
        };
        assert!((along(p(1.0, 0.0)).off - 45.0).abs() < 1e-9);
        assert!(along(p(1.0, 1.0)).met);
        assert!(along(p(-2.0, -2.0)).off < 1e-6);
        assert!((along(p(1.0, -1.0)).off - 90.0).abs() < 1e-6);
    }

    #[test]
    fn no_overshoot_measures_how_far_the_interval_leaves_its_range() {
        // Catmull-Rom on (0,0), (1,0), (2,1), (3,1): interval 0 has y slopes m_0 = 0 (one-sided,
        // v_0 = 0) and m_1 = 1/2, so y(ū) = ū³/2 - ū²/2, lowest at ū = 2/3: -2/27 below y = 0.
        let points = vec![p(0.0, 0.0), p(1.0, 0.0), p(2.0, 1.0), p(3.0, 1.0)];
        let goal = Goal::NoOvershoot {
            interval: 0,
            axis: Axis::Y,
        };
        let exercise = MakeItSo::new(points.clone(), catmull_rom(), goal).unwrap();
        let start = exercise.check(&points, 0.0).unwrap();
        assert!((start.off - 2.0 / 27.0).abs() < 1e-9, "{start:?}");
        // Tension c scales every slope by 1 - c, so the dip by 1 - c: under 0.01 from c = 1 - 0.135.
        assert!(!exercise.check(&points, 0.86).unwrap().met);
        assert!(exercise.check(&points, 0.87).unwrap().met);
        let (_, tension) = exercise.solution().unwrap();
        assert!((tension - 0.87).abs() < 1e-12);
        assert_eq!(exercise.check(&points, 1.0).unwrap().off, 0.0);
        assert_eq!(start.tolerance, OVERSHOOT_TOLERANCE);
    }

    #[test]
    fn the_second_derivative_jump_is_the_hermite_formula_s() {
        // Interval i on h = 1: P″(0) = 6(P_{i+1} - P_i) - 4m_i - 2m_{i+1} and
        // P″(1) = -6(P_{i+1} - P_i) + 2m_i + 4m_{i+1}; Catmull-Rom m_i = (P_{i+1} - P_{i-1})/2.
        let points = vec![
            p(0.0, 0.0),
            p(1.0, 0.0),
            p(2.0, 1.0),
            p(3.0, 3.0),
            p(4.0, 3.0),
        ];
        let m = |i: usize| (points[i + 1] - points[i - 1]) / 2.0;
        let left = -6.0 * (points[2] - points[1]) + 2.0 * m(1) + 4.0 * m(2);
        let right = 6.0 * (points[3] - points[2]) - 4.0 * m(2) - 2.0 * m(3);
        let goal = Goal::SecondDerivativeContinuous {
            knot: 2,
            axis: Axis::Y,
        };
        let exercise = MakeItSo::new(points.clone(), catmull_rom(), goal).unwrap();
        let check = exercise.check(&points, 0.0).unwrap();
        assert!(
            (check.off - (left.y - right.y).abs()).abs() < 1e-9,
            "{check:?}"
        );
        assert!(check.off > 1.0);
        let (solution, _) = exercise.solution().unwrap();
        assert!(exercise.check(&solution, 0.0).unwrap().off < 1e-9);
        // Only P_3's y moved: the jump does not depend on P_2 itself (-6 + 1 on both sides).
        let moved: Vec<usize> = (0..points.len())
            .filter(|&i| solution[i] != points[i])
            .collect();
        assert_eq!(moved, vec![3]);
        assert_eq!(solution[3].x, points[3].x);
    }

    #[test]
    fn bad_input_is_named() {
        let points = uneven();
        let tangent = Goal::TangentAlong {
            knot: 1,
            direction: p(1.0, 0.0),
        };
        let exercise = MakeItSo::new(points.clone(), catmull_rom(), tangent).unwrap();
        assert_eq!(
            exercise.check(&points[..4], 0.0),
            Err(ExerciseError::PointCountChanged { needed: 5, got: 4 })
        );
        let mut broken = points.clone();
        broken[3] = p(f64::NAN, 0.0);
        assert_eq!(
            exercise.check(&broken, 0.0),
            Err(ExerciseError::Curve(SplineError::NonFiniteCoordinate {
                index: 3
            }))
        );
        let pass = Goal::PassThrough {
            target: p(0.0, 0.0),
        };
        assert_eq!(
            MakeItSo::new(points.clone(), uniform(Method::Natural), pass).unwrap_err(),
            ExerciseError::TargetNotInMethod
        );
        let tension_goal = MakeItSo::new(points.clone(), catmull_rom(), pass).unwrap();
        assert_eq!(
            tension_goal.check(&points, f64::INFINITY),
            Err(ExerciseError::Curve(SplineError::NonFiniteTension))
        );
        let far = Goal::TangentAlong {
            knot: 7,
            direction: p(1.0, 0.0),
        };
        assert_eq!(
            MakeItSo::new(points.clone(), catmull_rom(), far).unwrap_err(),
            ExerciseError::TargetOutOfRange { index: 7, got: 5 }
        );
        let end = Goal::SecondDerivativeContinuous {
            knot: 0,
            axis: Axis::X,
        };
        assert_eq!(
            MakeItSo::new(points, catmull_rom(), end).unwrap_err(),
            ExerciseError::TargetOutOfRange { index: 0, got: 5 }
        );
    }

    #[test]
    fn a_seed_draws_the_same_reachable_goal_that_the_start_does_not_meet() {
        let mut goals = std::collections::HashSet::new();
        for seed in SEEDS {
            let exercise = MakeItSo::from_seed(seed);
            assert_eq!(exercise, MakeItSo::from_seed(seed));
            goals.insert(exercise.goal().code());
            let tension = match exercise.options().method {
                Method::Cardinal { tension } => tension,
                _ => 0.0,
            };
            let start = exercise.check(exercise.points(), tension).unwrap();
            assert!(!start.met, "seed {seed}");
            let (points, tension) = exercise.solution().expect("reachable");
            assert!(exercise.check(&points, tension).unwrap().met, "seed {seed}");
        }
        assert_eq!(goals.len(), 4);
    }
}
