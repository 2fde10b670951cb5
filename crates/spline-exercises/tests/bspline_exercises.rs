//! The B-spline exercises against independent truths: the Cox–de Boor recursion and de Boor's
//! algorithm written here from their definitions, the rational curve Σ N w P / Σ N w, SciPy's
//! BSpline (tests/fixtures/bspline-scipy.json), and each slip's own formula.

use serde_json::Value;
use spline_bspline::{BSpline, DVec2};
use spline_core::Axis;
use spline_exercises::{
    Answer, BSplineExercise, BSplineExerciseKind, BSplineQuantity, BSplineSlip, BSplineTarget,
    ExerciseError,
};

const SEEDS: u64 = 300;
const SCIPY: &str = include_str!("../../../tests/fixtures/bspline-scipy.json");

/// N_{i,p}(u) by the recursion itself (half-open spans; the domain's last knot in the last span of
/// positive length), 0/0 taken as 0.
fn cox_de_boor(knots: &[f64], i: usize, p: usize, u: f64) -> f64 {
    if p == 0 {
        let last = knots.len() - 1;
        let closing = (0..last).rev().find(|&j| knots[j] < knots[j + 1]);
        let inside = knots[i] <= u && u < knots[i + 1];
        return f64::from(u8::from(
            inside || (Some(i) == closing && u == knots[i + 1]),
        ));
    }
    let fraction = |a: f64, b: f64| if b == 0.0 { 0.0 } else { a / b };
    fraction(u - knots[i], knots[i + p] - knots[i]) * cox_de_boor(knots, i, p - 1, u)
        + fraction(knots[i + p + 1] - u, knots[i + p + 1] - knots[i + 1])
            * cox_de_boor(knots, i + 1, p - 1, u)
}

/// C(u) = Σ N_i w_i P_i / Σ N_i w_i over every basis function.
fn rational_point(curve: &BSpline, weights: &[f64], u: f64) -> DVec2 {
    let (mut sum, mut weight) = (DVec2::ZERO, 0.0);
    for (i, point) in curve.control().iter().enumerate() {
        let n = cox_de_boor(curve.knots(), i, curve.degree(), u) * weights[i];
        sum += *point * n;
        weight += n;
    }
    sum / weight
}

/// The span k with u_k <= u < u_{k+1} inside the domain (the last one with positive length at its end).
fn span_of(curve: &BSpline, u: f64) -> usize {
    let (p, n, knots) = (curve.degree(), curve.control().len(), curve.knots());
    (p..n)
        .rev()
        .find(|&k| knots[k] <= u && knots[k] < knots[k + 1])
        .unwrap_or(p)
}

/// De Boor's triangle from its definition: level[r][j - (k - p)] = d_j^r.
fn de_boor_levels(curve: &BSpline, u: f64) -> (usize, Vec<Vec<DVec2>>) {
    let (p, knots) = (curve.degree(), curve.knots());
    let k = span_of(curve, u);
    let mut levels = vec![curve.control()[k - p..=k].to_vec()];
    for r in 1..=p {
        let below = &levels[r - 1];
        let mut level = below.clone();
        for j in k - p + r..=k {
            let alpha = (u - knots[j]) / (knots[j + p + 1 - r] - knots[j]);
            level[j - (k - p)] =
                below[j - 1 - (k - p)] * (1.0 - alpha) + below[j - (k - p)] * alpha;
        }
        levels.push(level);
    }
    (k, levels)
}

fn written(value: f64, digits: u32) -> Answer {
    Answer { value, digits }
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance * b.abs().max(1.0)
}

#[test]
fn the_answers_are_the_definitions_computed_here() {
    for seed in 0..SEEDS {
        for kind in BSplineExerciseKind::ALL {
            let exercise = BSplineExercise::from_seed(kind, seed);
            let curve = exercise.curve();
            let (u, p) = (exercise.parameter(), curve.degree());
            let answer = exercise.answer();
            assert_eq!(answer.len(), exercise.target().answer_count());
            assert_eq!(exercise.span(), span_of(curve, u), "{kind:?} {seed}");
            match exercise.target() {
                BSplineTarget::BasisValue { index } => {
                    let right = cox_de_boor(curve.knots(), index, p, u);
                    assert!(
                        close(answer[0], right, 1e-14),
                        "{seed}: {answer:?} vs {right}"
                    );
                    assert!(right > 0.0, "{seed}: a function of u's span");
                }
                BSplineTarget::DeBoorStep { level, index } => {
                    let (k, levels) = de_boor_levels(curve, u);
                    let knots = curve.knots();
                    let alpha = (u - knots[index]) / (knots[index + p + 1 - level] - knots[index]);
                    let point = levels[level][index - (k - p)];
                    assert!(close(answer[0], alpha, 1e-14), "{seed}: α");
                    assert!(close(answer[1], point.x, 1e-13) && close(answer[2], point.y, 1e-13));
                    // The construction ends at the curve's point Σ N_i P_i.
                    let end = levels[p][p];
                    let sum = rational_point(curve, &vec![1.0; curve.control().len()], u);
                    assert!(end.distance(sum) <= 1e-12 * sum.length().max(1.0), "{seed}");
                    // The givens are its two points of level r - 1 and α's two knots.
                    let givens = exercise.givens();
                    let value = |quantity, index: usize, axis: Option<Axis>| {
                        givens
                            .iter()
                            .find(|g| g.quantity == quantity && g.index == index && g.axis == axis)
                            .map(|g| g.value)
                    };
                    let previous = &levels[level - 1];
                    assert_eq!(
                        value(BSplineQuantity::Knot, index, None),
                        Some(knots[index])
                    );
                    let left = previous[index - 1 - (k - p)];
                    assert!(close(
                        value(BSplineQuantity::DeBoorPoint, index - 1, Some(Axis::X)).unwrap(),
                        left.x,
                        1e-13
                    ));
                    assert!(close(
                        value(BSplineQuantity::DeBoorPoint, index - 1, Some(Axis::Y)).unwrap(),
                        left.y,
                        1e-13
                    ));
                }
                BSplineTarget::WeightEffect {
                    index,
                    weight,
                    axis,
                } => {
                    let mut weights = curve.weights().to_vec();
                    assert_ne!(weights[index], weight, "{seed}: a change");
                    weights[index] = weight;
                    let right = axis.of(rational_point(curve, &weights, u));
                    assert!(
                        close(answer[0], right, 1e-13),
                        "{seed}: {answer:?} vs {right}"
                    );
                    // The givens are the N_j(u) of the span, which sum to 1.
                    let givens = exercise.givens();
                    assert_eq!(givens.len(), p + 1);
                    let sum: f64 = givens.iter().map(|g| g.value).sum();
                    assert!(close(sum, 1.0, 1e-14));
                    for given in givens {
                        assert!(close(
                            given.value,
                            cox_de_boor(curve.knots(), given.index, p, u),
                            1e-14
                        ));
                    }
                }
            }
        }
    }
}

#[test]
fn the_answers_equal_scipy_on_its_cases() {
    let fixture: Value = serde_json::from_str(SCIPY).expect("the fixture");
    let mut checked = 0;
    for case in fixture["cases"].as_array().expect("cases") {
        let numbers = |value: &Value| -> Vec<f64> {
            value
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect()
        };
        let degree = case["degree"].as_u64().unwrap() as usize;
        let knots = numbers(&case["knots"]);
        let control: Vec<DVec2> = case["control"]
            .as_array()
            .unwrap()
            .iter()
            .map(|pair| DVec2::new(pair[0].as_f64().unwrap(), pair[1].as_f64().unwrap()))
            .collect();
        let weights = case["weights"]
            .as_array()
            .map(|_| numbers(&case["weights"]));
        let curve = BSpline::new(degree, knots, control.clone(), weights.clone()).expect("a curve");
        for (k, u) in numbers(&case["at"]).into_iter().enumerate() {
            let basis = numbers(&case["basis"][k]);
            for (i, &expected) in basis.iter().enumerate() {
                let exercise =
                    BSplineExercise::new(curve.clone(), u, BSplineTarget::BasisValue { index: i })
                        .expect("a basis function of the curve");
                assert!(close(exercise.answer()[0], expected, 1e-12), "N_{i} at {u}");
                checked += 1;
            }
            let value = &case["values"][k];
            let expected = DVec2::new(value[0].as_f64().unwrap(), value[1].as_f64().unwrap());
            // A weight set to its own value leaves SciPy's point.
            let own = weights.as_ref().map_or(1.0, |w| w[0]);
            for axis in [Axis::X, Axis::Y] {
                let target = BSplineTarget::WeightEffect {
                    index: 0,
                    weight: own,
                    axis,
                };
                let exercise = BSplineExercise::new(curve.clone(), u, target).expect("a weight");
                assert!(
                    close(exercise.answer()[0], axis.of(expected), 1e-12),
                    "C({u})"
                );
            }
            // De Boor's last combination d_k^p is SciPy's point (polynomial cases).
            if weights.is_none() {
                let span = curve.span(u).unwrap();
                let target = BSplineTarget::DeBoorStep {
                    level: degree,
                    index: span,
                };
                let answer = BSplineExercise::new(curve.clone(), u, target)
                    .expect("a step")
                    .answer();
                assert!(close(answer[1], expected.x, 1e-12) && close(answer[2], expected.y, 1e-12));
            }
        }
    }
    assert!(checked > 500, "{checked} basis values");
}

/// Each slip's value from its own formula, as this test writes it.
fn slip_formulas(exercise: &BSplineExercise) -> Vec<(BSplineSlip, Vec<f64>)> {
    let curve = exercise.curve();
    let (u, p, knots) = (exercise.parameter(), curve.degree(), curve.knots());
    let count = curve.control().len();
    let fraction = |a: f64, b: f64| if b == 0.0 { 0.0 } else { a / b };
    let neighbours = |i: usize| {
        [i.checked_sub(1), Some(i + 1).filter(|&j| j < count)]
            .into_iter()
            .flatten()
    };
    let mut slips = Vec::new();
    match exercise.target() {
        BSplineTarget::BasisValue { index: i } => {
            slips.push((
                BSplineSlip::DegreeBelow,
                vec![cox_de_boor(knots, i, p - 1, u)],
            ));
            let left =
                fraction(u - knots[i], knots[i + p] - knots[i]) * cox_de_boor(knots, i, p - 1, u);
            let right = fraction(knots[i + p + 1] - u, knots[i + p + 1] - knots[i + 1])
                * cox_de_boor(knots, i + 1, p - 1, u);
            slips.push((BSplineSlip::LeftTermOnly, vec![left]));
            slips.push((BSplineSlip::RightTermOnly, vec![right]));
            for j in neighbours(i) {
                slips.push((
                    BSplineSlip::NeighbourBasis,
                    vec![cox_de_boor(knots, j, p, u)],
                ));
            }
        }
        BSplineTarget::DeBoorStep { level, index: j } => {
            let (k, levels) = de_boor_levels(curve, u);
            let (l, r) = (
                levels[level - 1][j - 1 - (k - p)],
                levels[level - 1][j - (k - p)],
            );
            let alpha = (u - knots[j]) / (knots[j + p + 1 - level] - knots[j]);
            let swapped = l * alpha + r * (1.0 - alpha);
            slips.push((
                BSplineSlip::AlphaComplement,
                vec![1.0 - alpha, swapped.x, swapped.y],
            ));
            slips.push((
                BSplineSlip::PointsSwapped,
                vec![alpha, swapped.x, swapped.y],
            ));
            let first = (u - knots[j]) / (knots[j + p + 1] - knots[j]);
            let point = l * (1.0 - first) + r * first;
            slips.push((BSplineSlip::LevelLeftOut, vec![first, point.x, point.y]));
        }
        BSplineTarget::WeightEffect {
            index,
            weight,
            axis,
        } => {
            let mut weights = curve.weights().to_vec();
            weights[index] = weight;
            let numerator: f64 = (0..count)
                .map(|j| cox_de_boor(knots, j, p, u) * weights[j] * axis.of(curve.control()[j]))
                .sum();
            slips.push((BSplineSlip::DenominatorLeftOut, vec![numerator]));
            slips.push((
                BSplineSlip::WeightUnchanged,
                vec![axis.of(rational_point(curve, curve.weights(), u))],
            ));
            for j in neighbours(index) {
                let mut moved = curve.weights().to_vec();
                moved[j] = weight;
                slips.push((
                    BSplineSlip::NeighbourWeight,
                    vec![axis.of(rational_point(curve, &moved, u))],
                ));
            }
        }
    }
    slips
}

#[test]
fn each_slip_s_formula_is_graded_as_that_slip_and_the_right_answer_as_right() {
    let mut named = std::collections::HashSet::new();
    for seed in 0..SEEDS {
        for kind in BSplineExerciseKind::ALL {
            let exercise = BSplineExercise::from_seed(kind, seed);
            let right: Vec<Answer> = exercise.answer().iter().map(|&v| written(v, 12)).collect();
            let grade = exercise.grade(&right).unwrap();
            assert!(grade.correct && grade.slip.is_none() && grade.entries.iter().all(|&e| e));
            let listed = exercise.slips();
            for (slip, values) in &listed {
                // Every listed slip is one of the formulas' values.
                let formula = slip_formulas(&exercise).into_iter().find(|(s, v)| {
                    s == slip && v.iter().zip(values).all(|(a, b)| close(*a, *b, 1e-12))
                });
                assert!(formula.is_some(), "{kind:?} {seed}: {slip:?} {values:?}");
                let answer: Vec<Answer> = values.iter().map(|&v| written(v, 12)).collect();
                let grade = exercise.grade(&answer).unwrap();
                assert!(!grade.correct);
                // The first listed slip with these values is named (an earlier one may share them to 12 digits: never listed).
                assert_eq!(grade.slip, Some(*slip), "{kind:?} {seed}");
                named.insert(*slip);
            }
        }
    }
    for slip in BSplineSlip::ALL {
        assert!(named.contains(&slip), "{slip:?} is never named");
        assert!(slip.template().ends_with('.') && slip.hint().ends_with('.'));
    }
}

#[test]
fn an_answer_to_three_digits_is_right_and_a_wrong_count_is_refused() {
    let exercise = BSplineExercise::from_seed(BSplineExerciseKind::DeBoorStep, 4);
    let right = exercise.answer();
    let rounded: Vec<Answer> = right
        .iter()
        .map(|&v| written(format!("{v:.3e}").parse().unwrap(), 4))
        .collect();
    assert!(exercise.grade(&rounded).unwrap().correct);
    let off: Vec<Answer> = right.iter().map(|&v| written(v + 0.5, 3)).collect();
    let grade = exercise.grade(&off).unwrap();
    assert!(!grade.correct && grade.entries.iter().all(|&e| !e));
    assert_eq!(
        exercise.grade(&[written(1.0, 3)]),
        Err(ExerciseError::AnswerCountMismatch { needed: 3, got: 1 })
    );
}

#[test]
fn a_seed_draws_the_same_exercise_and_bad_targets_are_refused() {
    for kind in BSplineExerciseKind::ALL {
        assert_eq!(
            BSplineExercise::from_seed(kind, 9),
            BSplineExercise::from_seed(kind, 9)
        );
    }
    let codes: Vec<&str> = BSplineExerciseKind::ALL
        .iter()
        .map(|kind| kind.code())
        .collect();
    assert_eq!(codes, ["basis-value", "de-boor-step", "weight-effect"]);
    let curve = BSpline::new(
        2,
        vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0],
        vec![DVec2::ZERO, DVec2::X, DVec2::ONE],
        None,
    )
    .unwrap();
    let outside = BSplineExercise::new(curve.clone(), 2.0, BSplineTarget::BasisValue { index: 0 });
    assert_eq!(outside.unwrap_err().code(), "parameter-outside-domain");
    let beyond = BSplineExercise::new(curve.clone(), 0.5, BSplineTarget::BasisValue { index: 3 });
    assert_eq!(
        beyond.unwrap_err(),
        ExerciseError::TargetOutOfRange { index: 3, got: 3 }
    );
    let level = BSplineExercise::new(
        curve.clone(),
        0.5,
        BSplineTarget::DeBoorStep { level: 3, index: 2 },
    );
    assert_eq!(level.unwrap_err().code(), "target-out-of-range");
    let rational = BSpline::new(
        2,
        curve.knots().to_vec(),
        curve.control().to_vec(),
        Some(vec![1.0, 2.0, 1.0]),
    )
    .unwrap();
    let step = BSplineExercise::new(
        rational,
        0.5,
        BSplineTarget::DeBoorStep { level: 1, index: 2 },
    );
    assert_eq!(step.unwrap_err(), ExerciseError::TargetNotInMethod);
    let weight = BSplineTarget::WeightEffect {
        index: 1,
        weight: 0.0,
        axis: Axis::X,
    };
    assert_eq!(
        BSplineExercise::new(curve, 0.5, weight).unwrap_err(),
        ExerciseError::TargetNotInMethod
    );
}

#[test]
fn docs_slips_lists_every_b_spline_slip() {
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/SLIPS.md"))
        .expect("docs/SLIPS.md");
    for slip in BSplineSlip::ALL {
        assert!(
            page.contains(&format!("`{}`", slip.code())),
            "{slip:?} is not in docs/SLIPS.md"
        );
    }
}
