//! The slips of kinds 1 to 4, each computed here from what the student is given (the points, the
//! options and the givens) and the slip's own formula, as a student who makes it would: the test
//! knows none of the grading code's values. For every kind and many seeds, the grade of each
//! slip's value, written to 6 significant digits, must name that slip, or a slip listed before it
//! whose value is the same (two slips can give one value on a curve: the likelier is named). Every
//! slip of the catalogue must be named somewhere, and every slip the core lists must be one of
//! these formulas (nothing offered that no formula here gives). docs/SLIPS.md lists every slip.

use std::collections::BTreeMap;

use spline_core::{Axis, Method, Parametrization};
use spline_exercises::{
    agrees_to_shown_digits, Answer, Exercise, ExerciseKind, Quantity, Slip, Target, ThomasQuantity,
};

/// The digits a student writes the slip's value with.
const WRITTEN_DIGITS: u32 = 6;

/// Seeds per kind.
const SEEDS: u64 = 400;

/// `value` to `digits` significant digits, as a student writes it.
fn written(value: f64, digits: u32) -> Answer {
    let rounded = if value == 0.0 {
        0.0
    } else {
        let exponent = value.abs().log10().floor() as i32;
        let scale = 10f64.powi(digits as i32 - 1 - exponent);
        (value * scale).round() / scale
    };
    Answer {
        value: rounded,
        digits,
    }
}

/// The given value of `quantity` at `index` (and `axis`, where it has one).
fn given(exercise: &Exercise, quantity: Quantity, index: usize) -> f64 {
    exercise
        .givens()
        .iter()
        .find(|given| given.quantity == quantity && given.index == index)
        .unwrap_or_else(|| panic!("{quantity:?}_{index} is given"))
        .value
}

/// Every knot, as given.
fn given_knots(exercise: &Exercise) -> Vec<f64> {
    let mut knots: Vec<(usize, f64)> = exercise
        .givens()
        .iter()
        .filter(|given| given.quantity == Quantity::Knot)
        .map(|given| (given.index, given.value))
        .collect();
    knots.sort_by_key(|(index, _)| *index);
    knots.into_iter().map(|(_, knot)| knot).collect()
}

/// x_i of `axis`, P_n = P_0.
fn coordinate(exercise: &Exercise, axis: Axis, index: usize) -> f64 {
    let points = exercise.points();
    axis.of(points[index % points.len()])
}

/// One slip as a student computes it: its code and the value(s) it gives.
type Computed = (Slip, Vec<f64>);

/// The Hermite coefficients a0..a3 from x_i, x_{i+1}, m_i, m_{i+1} and h (MATH.md).
fn hermite(x0: f64, x1: f64, m0: f64, m1: f64, h: f64) -> [f64; 4] {
    [
        x0,
        m0 * h,
        3.0 * (x1 - x0) - 2.0 * m0 * h - m1 * h,
        2.0 * (x0 - x1) + m0 * h + m1 * h,
    ]
}

fn coefficient_slips(
    exercise: &Exercise,
    interval: usize,
    power: usize,
    axis: Axis,
) -> Vec<Computed> {
    let (u0, u1) = (
        given(exercise, Quantity::Knot, interval),
        given(exercise, Quantity::Knot, interval + 1),
    );
    let (m0, m1) = (
        given(exercise, Quantity::Slope, interval),
        given(exercise, Quantity::Slope, interval + 1),
    );
    let h = u1 - u0;
    let (x0, x1) = (
        coordinate(exercise, axis, interval),
        coordinate(exercise, axis, interval + 1),
    );
    let a = hermite(x0, x1, m0, m1, h);
    let mut slips = Vec::new();
    if power >= 2 {
        slips.push((Slip::SwappedA2A3, vec![a[5 - power]]));
        let reversed = if power == 2 {
            3.0 * (x0 - x1) - 2.0 * m0 * h - m1 * h
        } else {
            2.0 * (x1 - x0) + m0 * h + m1 * h
        };
        slips.push((Slip::DifferenceReversed, vec![reversed]));
        slips.push((Slip::SwappedA2A3SignFlipped, vec![-a[5 - power]]));
    }
    slips.push((
        Slip::KnotGapsLeftOut,
        vec![hermite(x0, x1, m0, m1, 1.0)[power]],
    ));
    slips.push((Slip::SignFlipped, vec![-a[power]]));
    // The neighbouring intervals, with the curve's slopes there (not given: the student looks them up).
    let spline = exercise.spline();
    let slopes = &spline.slopes;
    for neighbour in [interval.checked_sub(1), Some(interval + 1)]
        .into_iter()
        .flatten()
    {
        if neighbour >= spline.intervals.len() {
            continue;
        }
        let h = spline.knots[neighbour + 1] - spline.knots[neighbour];
        let m = |index: usize| axis.of(slopes[index % slopes.len()]);
        let x = |index: usize| coordinate(exercise, axis, index);
        let a = hermite(
            x(neighbour),
            x(neighbour + 1),
            m(neighbour),
            m(neighbour + 1),
            h,
        );
        slips.push((Slip::OffByOne, vec![a[power]]));
    }
    slips
}

/// The finite-difference or cardinal slope at `knot` on `knots`, with every slip's value there.
fn slope_formulas(
    exercise: &Exercise,
    knots: &[f64],
    knot: usize,
    axis: Axis,
) -> (f64, Vec<Computed>) {
    let options = exercise.options();
    let count = exercise.points().len();
    let intervals = if options.closed { count } else { count - 1 };
    let h = |i: usize| knots[i + 1] - knots[i];
    let v = |i: usize| (coordinate(exercise, axis, i + 1) - coordinate(exercise, axis, i)) / h(i);
    let keep = match options.method {
        Method::Cardinal { tension } => Some(1.0 - tension),
        _ => None,
    };
    let around = match (knot, options.closed) {
        (0, true) => Some((intervals - 1, 0)),
        (0, false) => None,
        (k, _) if k < intervals => Some((k - 1, k)),
        _ => None,
    };
    let mut slips = Vec::new();
    let right = match around {
        Some((before, after)) => {
            let (h0, h1, v0, v1) = (h(before), h(after), v(before), v(after));
            let plain = (v0 + v1) / 2.0;
            let catmull_rom = (h1 * v0 + h0 * v1) / (h0 + h1);
            let same = (h0 * v0 + h1 * v1) / (h0 + h1);
            match keep {
                Some(keep) => {
                    slips.push((Slip::TensionFactorLeftOut, vec![catmull_rom]));
                    slips.push((Slip::PlainAverage, vec![keep * plain]));
                    slips.push((Slip::SameIntervalAverage, vec![keep * same]));
                    slips.push((Slip::FiniteDifferenceSlope, vec![plain]));
                    slips.push((Slip::AverageNotDivided, vec![keep * (h1 * v0 + h0 * v1)]));
                    keep * catmull_rom
                }
                None => {
                    slips.push((Slip::SameIntervalAverage, vec![same]));
                    slips.push((Slip::OppositeIntervalAverage, vec![catmull_rom]));
                    slips.push((Slip::AverageNotDivided, vec![v0 + v1]));
                    plain
                }
            }
        }
        None => {
            let secant = if knot == 0 { v(0) } else { v(knot - 1) };
            if keep.is_some() {
                slips.push((Slip::TensionFactorLeftOut, vec![secant]));
            }
            keep.unwrap_or(1.0) * secant
        }
    };
    (right, slips)
}

fn slope_slips(exercise: &Exercise, knot: usize, axis: Axis) -> Vec<Computed> {
    let knots = given_knots(exercise);
    let (right, mut slips) = slope_formulas(exercise, &knots, knot, axis);
    let uniform: Vec<f64> = (0..knots.len()).map(|i| i as f64).collect();
    slips.push((
        Slip::KnotGapsLeftOut,
        vec![slope_formulas(exercise, &uniform, knot, axis).0],
    ));
    slips.push((Slip::SignFlipped, vec![-right]));
    let slopes = exercise.spline().slopes.len();
    for neighbour in [knot.checked_sub(1), Some(knot + 1)].into_iter().flatten() {
        if neighbour < slopes {
            slips.push((
                Slip::OffByOne,
                vec![slope_formulas(exercise, &knots, neighbour, axis).0],
            ));
        }
    }
    slips
}

fn knot_slips(exercise: &Exercise, index: usize) -> Vec<Computed> {
    let alpha = match exercise.options().parametrization {
        Parametrization::Centripetal { alpha } => alpha,
        _ => 1.0,
    };
    let step = |j: usize| {
        let (dx, dy) = (
            coordinate(exercise, Axis::X, j + 1) - coordinate(exercise, Axis::X, j),
            coordinate(exercise, Axis::Y, j + 1) - coordinate(exercise, Axis::Y, j),
        );
        dx * dx + dy * dy
    };
    // Σ over the first `upto` steps of (Δx² + Δy²)^power.
    let sum = |upto: usize, power: f64| (0..upto).map(|j| step(j).powf(power)).sum::<f64>();
    let mut slips = vec![(Slip::UniformKnots, vec![index as f64])];
    if alpha == 1.0 {
        slips.push((Slip::CentripetalForChordal, vec![sum(index, 0.25)]));
    } else {
        slips.push((Slip::ChordalForCentripetal, vec![sum(index, 0.5)]));
    }
    slips.push((Slip::DistanceNotRooted, vec![sum(index, alpha)]));
    slips.push((Slip::StepNotSummed, vec![step(index - 1).powf(alpha / 2.0)]));
    let knots = exercise.spline().knots.len();
    for neighbour in [index - 1, index + 1] {
        if neighbour < knots {
            slips.push((Slip::OffByOne, vec![sum(neighbour, alpha / 2.0)]));
        }
    }
    slips
}

/// Row `row` of A x′ = d (MATH.md) on `knots`, for `axis`.
fn row_formula(exercise: &Exercise, knots: &[f64], row: usize, axis: Axis) -> [f64; 4] {
    let n = exercise.points().len();
    let h = |i: usize| knots[i + 1] - knots[i];
    let x = |i: usize| coordinate(exercise, axis, i);
    let v = |i: usize| (x(i + 1) - x(i)) / h(i);
    match (exercise.options().method.clone(), row) {
        (Method::Clamped { start, .. }, 0) => [0.0, 1.0, 0.0, axis.of(start)],
        (Method::Clamped { end, .. }, r) if r == n - 1 => [0.0, 1.0, 0.0, axis.of(end)],
        (Method::NotAKnot, 0) => {
            let (h0, h1) = (h(0), h(1));
            let d = ((h0 + 2.0 * (h0 + h1)) * h1 * v(0) + h0 * h0 * v(1)) / (h0 + h1);
            [0.0, h1, h0 + h1, d]
        }
        (Method::NotAKnot, r) if r == n - 1 => {
            let (last, before) = (h(n - 2), h(n - 3));
            let d = ((last + 2.0 * (last + before)) * before * v(n - 2) + last * last * v(n - 3))
                / (last + before);
            [last + before, before, 0.0, d]
        }
        (_, 0) => [0.0, 2.0 * h(0), h(0), 3.0 * (x(1) - x(0))],
        (_, r) if r == n - 1 => [h(n - 2), 2.0 * h(n - 2), 0.0, 3.0 * (x(n - 1) - x(n - 2))],
        (_, r) => {
            let (h0, h1) = (h(r - 1), h(r));
            let d = 3.0 * (h1 / h0) * (x(r) - x(r - 1)) + 3.0 * (h0 / h1) * (x(r + 1) - x(r));
            [h1, 2.0 * h1 + 2.0 * h0, h0, d]
        }
    }
}

fn row_slips(exercise: &Exercise, row: usize, axis: Axis) -> Vec<Computed> {
    let knots = given_knots(exercise);
    let n = exercise.points().len();
    let right = row_formula(exercise, &knots, row, axis);
    let [lower, diagonal, upper, d] = right;
    let method = exercise.options().method.clone();
    let inner = row > 0 && row < n - 1;
    let mut slips = Vec::new();
    if matches!(method, Method::Clamped { .. }) && !inner {
        let h = |i: usize| knots[i + 1] - knots[i];
        let x = |i: usize| coordinate(exercise, axis, i);
        let natural = if row == 0 {
            [0.0, 2.0 * h(0), h(0), 3.0 * (x(1) - x(0))]
        } else {
            [h(n - 2), 2.0 * h(n - 2), 0.0, 3.0 * (x(n - 1) - x(n - 2))]
        };
        slips.push((Slip::NaturalEndRow, natural.to_vec()));
    }
    if inner {
        // h_i and h_{i-1} swapped everywhere in the row, d_i in the ratios form and in the secants form.
        let (h0, h1) = (knots[row] - knots[row - 1], knots[row + 1] - knots[row]);
        let x = |i: usize| coordinate(exercise, axis, i);
        let ratios =
            3.0 * (h0 / h1) * (x(row) - x(row - 1)) + 3.0 * (h1 / h0) * (x(row + 1) - x(row));
        let secants = 3.0 * (h0 * (x(row) - x(row - 1)) / h0 + h1 * (x(row + 1) - x(row)) / h1);
        for d in [ratios, secants] {
            slips.push((Slip::GapsSwapped, vec![h0, diagonal, h1, d]));
            slips.push((Slip::GapsSwappedSignFlipped, vec![h0, diagonal, h1, -d]));
        }
    }
    slips.push((Slip::LowerUpperSwapped, vec![upper, diagonal, lower, d]));
    if inner || method == Method::Natural {
        slips.push((
            Slip::FactorThreeLeftOut,
            vec![lower, diagonal, upper, d / 3.0],
        ));
    }
    let uniform: Vec<f64> = (0..knots.len()).map(|i| i as f64).collect();
    slips.push((
        Slip::KnotGapsLeftOut,
        row_formula(exercise, &uniform, row, axis).to_vec(),
    ));
    slips.push((Slip::SignFlipped, vec![lower, diagonal, upper, -d]));
    for neighbour in [row.checked_sub(1), Some(row + 1)].into_iter().flatten() {
        if neighbour < n {
            slips.push((
                Slip::OffByOne,
                row_formula(exercise, &knots, neighbour, axis).to_vec(),
            ));
        }
    }
    slips
}

fn thomas_slips(exercise: &Exercise, quantity: ThomasQuantity, row: usize) -> Vec<Computed> {
    let value = |quantity, index| given(exercise, quantity, index);
    let mut slips = Vec::new();
    if quantity == ThomasQuantity::Solution {
        let (rhs_prime, upper_prime) = (
            value(Quantity::RhsPrime, row),
            value(Quantity::UpperPrime, row),
        );
        let next = if row + 1 < exercise.points().len() {
            value(Quantity::Solution, row + 1)
        } else {
            0.0
        };
        slips.push((Slip::SignFlipped, vec![rhs_prime + upper_prime * next]));
    } else {
        let (a, b, c, d) = (
            value(Quantity::Lower, row),
            value(Quantity::Diagonal, row),
            value(Quantity::Upper, row),
            value(Quantity::Rhs, row),
        );
        let (c_before, d_before) = match row {
            0 => (0.0, 0.0),
            _ => (
                value(Quantity::UpperPrime, row - 1),
                value(Quantity::RhsPrime, row - 1),
            ),
        };
        let pivot = b - a * c_before;
        match quantity {
            ThomasQuantity::Pivot => slips.push((Slip::SignFlipped, vec![b + a * c_before])),
            ThomasQuantity::UpperPrime => {
                slips.push((Slip::DiagonalInsteadOfPivot, vec![c / b]));
                slips.push((Slip::DivisionLeftOut, vec![c]));
                slips.push((Slip::SignFlipped, vec![c / (b + a * c_before)]));
            }
            _ => {
                slips.push((Slip::DiagonalInsteadOfPivot, vec![(d - a * d_before) / b]));
                slips.push((Slip::DivisionLeftOut, vec![d - a * d_before]));
                slips.push((Slip::SignFlipped, vec![(d + a * d_before) / pivot]));
            }
        }
    }
    // The neighbouring rows' values, as the stepper shows them.
    let steps = &exercise
        .spline()
        .system
        .as_ref()
        .expect("a C2 exercise")
        .steps;
    for neighbour in [row.checked_sub(1), Some(row + 1)].into_iter().flatten() {
        let axis = exercise.target().axis().unwrap_or(Axis::X);
        let value = match quantity {
            ThomasQuantity::Pivot => steps.pivot.get(neighbour).copied(),
            ThomasQuantity::UpperPrime => steps.upper_prime.get(neighbour).copied(),
            ThomasQuantity::RhsPrime => steps.rhs_prime.get(neighbour).map(|v| axis.of(*v)),
            ThomasQuantity::Solution => steps.solution.get(neighbour).map(|v| axis.of(*v)),
        };
        if let Some(value) = value {
            slips.push((Slip::OffByOne, vec![value]));
        }
    }
    slips
}

/// Every slip of the exercise as a student computes it.
fn computed_slips(exercise: &Exercise) -> Vec<Computed> {
    match exercise.target() {
        Target::Coefficient {
            interval,
            power,
            axis,
        } => coefficient_slips(exercise, interval, power, axis),
        Target::Slope { knot, axis } => slope_slips(exercise, knot, axis),
        Target::Knot { index } => knot_slips(exercise, index),
        Target::SystemRow { row, axis } => row_slips(exercise, row, axis),
        Target::ThomasStep { quantity, row, .. } => thomas_slips(exercise, quantity, row),
    }
}

/// Whether `answer` agrees with `values` by the grading's digit rule.
fn agrees(answer: &[Answer], values: &[f64], size: f64) -> bool {
    answer
        .iter()
        .zip(values)
        .all(|(&answer, &value)| agrees_to_shown_digits(answer, value, size))
}

#[test]
fn every_slip_computed_from_its_formula_is_named_in_every_kind() {
    let mut named: BTreeMap<&str, usize> = BTreeMap::new();
    for kind in ExerciseKind::ALL {
        for seed in 0..SEEDS {
            let exercise = Exercise::from_seed(kind, seed);
            let (right, size) = (exercise.answer(), exercise.size());
            let listed = exercise.slips();
            for (slip, values) in computed_slips(&exercise) {
                let answer: Vec<Answer> =
                    values.iter().map(|&v| written(v, WRITTEN_DIGITS)).collect();
                let grade = exercise.grade(&answer).unwrap();
                let context = format!(
                    "{kind:?} seed {seed} {:?}: {slip:?} = {values:?}",
                    exercise.target()
                );
                if grade.correct || agrees(&answer, &right, size) {
                    // The slip gives the right value on this curve: it is no slip here.
                    continue;
                }
                let got = grade.slip.unwrap_or_else(|| panic!("{context}: not named"));
                if got == slip {
                    *named.entry(slip.code()).or_default() += 1;
                    continue;
                }
                // Another slip named: one listed before it, of the same value, which stands for both.
                let position = |wanted: Slip| {
                    listed.iter().position(|(listed, values)| {
                        *listed == wanted && agrees(&answer, values, size)
                    })
                };
                let got_at = position(got).unwrap_or_else(|| panic!("{context}: named {got:?}"));
                if let Some(slip_at) = position(slip) {
                    assert!(
                        got_at < slip_at,
                        "{context}: {got:?} is named though {slip:?} comes first"
                    );
                }
            }
            // Nothing offered that no formula gives.
            for (slip, values) in &listed {
                let answer: Vec<Answer> = values.iter().map(|&v| written(v, 12)).collect();
                assert!(
                    computed_slips(&exercise)
                        .iter()
                        .any(|(computed, formula)| computed == slip
                            && agrees(&answer, formula, size)),
                    "{kind:?} seed {seed}: {slip:?} = {values:?} is no formula's value"
                );
            }
        }
    }
    for slip in Slip::ALL {
        assert!(
            named.contains_key(slip.code()),
            "{slip:?} is never named: {named:?}"
        );
    }
}

#[test]
fn the_right_rows_and_slopes_of_these_formulas_are_the_core_s() {
    // The test's own formulas give the core's right values, so the slips above are built on them.
    for seed in 0..SEEDS {
        let exercise = Exercise::from_seed(ExerciseKind::SystemRow, seed);
        let Target::SystemRow { row, axis } = exercise.target() else {
            unreachable!()
        };
        let row_values = row_formula(&exercise, &given_knots(&exercise), row, axis);
        let size = exercise.size();
        let answer: Vec<Answer> = row_values.iter().map(|&v| written(v, 12)).collect();
        assert!(exercise.grade(&answer).unwrap().correct, "row, seed {seed}");
        let exercise = Exercise::from_seed(ExerciseKind::Slope, seed);
        if let Target::Slope { knot, axis } = exercise.target() {
            let (right, _) = slope_formulas(&exercise, &given_knots(&exercise), knot, axis);
            assert!(
                agrees(
                    &[written(right, 12)],
                    &exercise.answer(),
                    size.max(exercise.size())
                ),
                "slope, seed {seed}"
            );
        }
    }
}

/// The exercise of the issue's links (`#exercise=kind,seed,attempts`).
fn seed(kind: ExerciseKind, seed: u64) -> Exercise {
    Exercise::from_seed(kind, seed)
}

/// The slip named for `values` written to 3 significant digits, as the issue's student typed them.
fn named_for(exercise: &Exercise, values: &[f64]) -> Option<Slip> {
    let answer: Vec<Answer> = values.iter().map(|&value| written(value, 3)).collect();
    exercise.grade(&answer).unwrap().slip
}

#[test]
fn the_slips_of_the_issue_s_links_are_named() {
    // coefficient,2 (a3 = 4.45): the difference of the points the wrong way round gives -7.55.
    let exercise = seed(ExerciseKind::Coefficient, 2);
    let Target::Coefficient {
        interval,
        power,
        axis,
    } = exercise.target()
    else {
        panic!("coefficient seed 2 asks a coefficient")
    };
    let reversed = coefficient_slips(&exercise, interval, power, axis)
        .into_iter()
        .find(|(slip, _)| *slip == Slip::DifferenceReversed)
        .unwrap()
        .1;
    assert!((reversed[0] + 7.55).abs() < 0.005, "{reversed:?}");
    let typed = Answer {
        value: -7.55,
        digits: 3,
    };
    assert_eq!(
        exercise.grade(&[typed]).unwrap().slip,
        Some(Slip::DifferenceReversed)
    );
    // slope,12: (1 - c) forgotten, and the average over the same interval.
    let exercise = seed(ExerciseKind::Slope, 12);
    let Target::Slope { knot, axis } = exercise.target() else {
        panic!("slope seed 12 asks a slope")
    };
    for wanted in [Slip::TensionFactorLeftOut, Slip::SameIntervalAverage] {
        let (_, values) = slope_slips(&exercise, knot, axis)
            .into_iter()
            .find(|(slip, _)| *slip == wanted)
            .unwrap_or_else(|| panic!("{wanted:?} on slope seed 12"));
        assert_eq!(named_for(&exercise, &values), Some(wanted));
    }
    // slope,3: the chordal sum for a centripetal knot.
    let exercise = seed(ExerciseKind::Slope, 3);
    let Target::Knot { index } = exercise.target() else {
        panic!("slope seed 3 asks a knot")
    };
    let (_, values) = knot_slips(&exercise, index)
        .into_iter()
        .find(|(slip, _)| *slip == Slip::ChordalForCentripetal)
        .unwrap();
    assert_eq!(
        named_for(&exercise, &values),
        Some(Slip::ChordalForCentripetal)
    );
    // system-row,7: h_i and h_{i-1} swapped.
    let exercise = seed(ExerciseKind::SystemRow, 7);
    let Target::SystemRow { row, axis } = exercise.target() else {
        unreachable!()
    };
    let (_, values) = row_slips(&exercise, row, axis)
        .into_iter()
        .find(|(slip, _)| *slip == Slip::GapsSwapped)
        .unwrap();
    assert_eq!(named_for(&exercise, &values), Some(Slip::GapsSwapped));
}

#[test]
fn a_slip_whose_claim_does_not_hold_on_this_curve_is_not_offered() {
    // Evenly spaced knots: no weighting by either interval, no swapped gaps; uniform knots
    // (u_i = i) no knot gap left out either.
    let gap_slips = [
        Slip::SameIntervalAverage,
        Slip::OppositeIntervalAverage,
        Slip::PlainAverage,
        Slip::GapsSwapped,
        Slip::GapsSwappedSignFlipped,
    ];
    let mut uniform = 0;
    for kind in ExerciseKind::ALL {
        for seed in 0..SEEDS {
            let exercise = Exercise::from_seed(kind, seed);
            let knots = &exercise.spline().knots;
            let evenly_spaced = knots
                .windows(2)
                .all(|pair| pair[1] - pair[0] == knots[1] - knots[0]);
            if !evenly_spaced {
                continue;
            }
            uniform += 1;
            let unit = knots[1] - knots[0] == 1.0;
            for (slip, _) in exercise.slips() {
                let claim_fails =
                    gap_slips.contains(&slip) || (unit && slip == Slip::KnotGapsLeftOut);
                assert!(
                    !claim_fails,
                    "{kind:?} seed {seed}: {slip:?} on evenly spaced knots"
                );
            }
            // Catmull-Rom (c = 0): no factor (1 - c) to forget.
            if exercise.options().method == (Method::Cardinal { tension: 0.0 }) {
                assert!(exercise
                    .slips()
                    .iter()
                    .all(|(slip, _)| *slip != Slip::TensionFactorLeftOut));
            }
        }
    }
    assert!(uniform > 100, "{uniform} uniform exercises");
}

#[test]
fn no_slip_is_listed_twice_with_one_value() {
    for kind in ExerciseKind::ALL {
        for seed in 0..SEEDS {
            let exercise = Exercise::from_seed(kind, seed);
            let size = exercise.size();
            let slips = exercise.slips();
            for (i, (slip, values)) in slips.iter().enumerate() {
                let answer: Vec<Answer> = values.iter().map(|&v| written(v, 12)).collect();
                for (other, earlier) in &slips[..i] {
                    assert!(
                        !agrees(&answer, earlier, size),
                        "{kind:?} seed {seed}: {slip:?} repeats {other:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn docs_slips_lists_every_slip_by_its_code() {
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/SLIPS.md"))
        .expect("docs/SLIPS.md");
    for slip in Slip::ALL {
        assert!(
            page.contains(&format!("`{}`", slip.code())),
            "{slip:?} is not in docs/SLIPS.md"
        );
    }
    for slip in spline_exercises::CurveSlip::ALL {
        assert!(
            page.contains(&format!("`{}`", slip.code())),
            "{slip:?} is not in docs/SLIPS.md"
        );
    }
}
