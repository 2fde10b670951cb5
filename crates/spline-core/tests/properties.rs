//! Properties of every solved spline on random inputs, checked against the defining equations of
//! MATH.md and the course's matrices (never against our own earlier output).

use proptest::prelude::*;
use spline_core::{solve, DVec2, Hermite, Method, Options, Parametrization, Spline};

/// Relative tolerance of the defining equations: |residual| <= TOLERANCE * max(1, scale), where the
/// scale bounds the size of the terms that cancel in the residual.
const TOLERANCE: f64 = 1e-9;

/// Random walks take steps of at least this length, so that no two neighbours nearly coincide.
const MIN_STEP: f64 = 0.5;
const MAX_STEP: f64 = 10.0;

/// Most points a random curve gets.
const MAX_POINTS: usize = 30;

/// Both coordinates within the tolerance (a NaN in either fails).
fn close(actual: DVec2, expected: DVec2, scale: f64) -> bool {
    let (difference, tolerance) = ((actual - expected).abs(), TOLERANCE * scale.max(1.0));
    difference.x <= tolerance && difference.y <= tolerance
}

/// Σ |a_k| of an interval (the larger coordinate): bounds P on [0, 1].
fn coefficient_scale(hermite: &Hermite) -> f64 {
    hermite.a.iter().map(|a| a.abs().max_element()).sum()
}

/// A bound of the k-th derivative in u on the interval: k! Σ |a_j| / h^k, up to the constant.
fn derivative_scale(hermite: &Hermite, order: i32) -> f64 {
    6.0 * coefficient_scale(hermite) / hermite.h.powi(order)
}

/// x''' = 6 a3 / h³ on an interval.
fn third_derivative(hermite: &Hermite) -> DVec2 {
    6.0 * hermite.a[3] / hermite.h.powi(3)
}

/// Interval i + 1 after interval i, wrapping on a closed curve; None after the last of an open one.
fn following(spline: &Spline, i: usize, closed: bool) -> Option<usize> {
    match (i + 1 < spline.intervals.len(), closed) {
        (true, _) => Some(i + 1),
        (false, true) => Some(0),
        (false, false) => None,
    }
}

/// A random walk of `count` points with steps of MIN_STEP..MAX_STEP in any direction.
fn walk(count: std::ops::Range<usize>) -> impl Strategy<Value = Vec<DVec2>> {
    let start = (-100.0..100.0, -100.0..100.0);
    let step = (MIN_STEP..MAX_STEP, 0.0..std::f64::consts::TAU);
    (
        start,
        prop::collection::vec(step, count.start - 1..count.end - 1),
    )
        .prop_map(|((x, y), steps)| {
            let mut point = DVec2::new(x, y);
            let mut points = vec![point];
            for (length, angle) in steps {
                point += length * DVec2::from_angle(angle);
                points.push(point);
            }
            points
        })
}

/// A closed walk: also the step from the last point back to the first is at least MIN_STEP.
fn closed_walk() -> impl Strategy<Value = Vec<DVec2>> {
    walk(3..MAX_POINTS).prop_filter("the closing step is long enough", |points| {
        points[0].distance(points[points.len() - 1]) >= MIN_STEP
    })
}

/// Uniform, chordal, centripetal with any α, or custom steps of 0.2..5 (`knot_count` knots).
fn parametrization(knot_count: usize) -> impl Strategy<Value = Parametrization> {
    prop_oneof![
        Just(Parametrization::Uniform),
        Just(Parametrization::Chordal),
        (0.0..=1.0).prop_map(|alpha| Parametrization::Centripetal { alpha }),
        prop::collection::vec(0.2..5.0, knot_count - 1).prop_map(|steps| {
            let knots = std::iter::once(0.0).chain(steps.into_iter().scan(0.0, |u, step| {
                *u += step;
                Some(*u)
            }));
            Parametrization::Custom(knots.collect())
        }),
    ]
}

fn end_slope() -> impl Strategy<Value = DVec2> {
    (-10.0..10.0, -10.0..10.0).prop_map(|(x, y)| DVec2::new(x, y))
}

/// The C2 family: natural, clamped, not-a-knot.
fn c2_method() -> BoxedStrategy<Method> {
    prop_oneof![
        Just(Method::Natural),
        (end_slope(), end_slope()).prop_map(|(start, end)| Method::Clamped { start, end }),
        Just(Method::NotAKnot),
    ]
    .boxed()
}

fn any_method() -> BoxedStrategy<Method> {
    prop_oneof![
        Just(Method::FiniteDifference),
        (0.0..=1.0).prop_map(|tension| Method::Cardinal { tension }),
        c2_method(),
    ]
    .boxed()
}

/// A well-posed curve: points, options.
fn curve(
    method: impl Strategy<Value = Method> + Clone,
) -> impl Strategy<Value = (Vec<DVec2>, Options)> {
    let open = walk(3..MAX_POINTS).prop_map(|points| (points, false));
    let closed = closed_walk().prop_map(|points| (points, true));
    prop_oneof![open, closed].prop_flat_map(move |(points, closed)| {
        let knot_count = points.len() + usize::from(closed);
        (Just(points), parametrization(knot_count), method.clone()).prop_map(
            move |(points, parametrization, method)| {
                (
                    points,
                    Options {
                        closed,
                        parametrization,
                        method,
                    },
                )
            },
        )
    })
}

/// The residual of row i of A m = d, with the corners of a cyclic system, and the scale of its terms.
fn residual(spline: &Spline, row: usize) -> (DVec2, f64) {
    let system = spline.system.as_ref().expect("a C2 spline has its system");
    let m = &spline.slopes;
    let rows = m.len();
    let (previous, next) = ((row + rows - 1) % rows, (row + 1) % rows);
    let mut terms = vec![system.diagonal[row] * m[row]];
    if row > 0 || system.cyclic {
        terms.push(system.lower[row] * m[previous]);
    }
    if row + 1 < rows || system.cyclic {
        terms.push(system.upper[row] * m[next]);
    }
    let scale = terms
        .iter()
        .map(|term| term.abs().max_element())
        .sum::<f64>()
        + system.rhs[row].abs().max_element();
    (terms.iter().sum::<DVec2>() - system.rhs[row], scale)
}

proptest! {
    #[test]
    fn every_interval_interpolates_both_of_its_points((points, options) in curve(any_method())) {
        let spline = solve(&points, &options).unwrap();
        for (i, hermite) in spline.intervals.iter().enumerate() {
            let end = points[(i + 1) % points.len()];
            let scale = coefficient_scale(hermite);
            prop_assert!(close(hermite.evaluate(0.0).value, points[i], scale), "interval {i} start");
            prop_assert!(close(hermite.evaluate(1.0).value, end, scale), "interval {i} end");
        }
    }

    #[test]
    fn slopes_are_continuous_at_every_knot((points, options) in curve(any_method())) {
        let spline = solve(&points, &options).unwrap();
        for (i, hermite) in spline.intervals.iter().enumerate() {
            let scale = derivative_scale(hermite, 1);
            prop_assert!(close(hermite.evaluate(0.0).first, spline.slopes[i], scale), "m_{i} at the start of {i}");
            if let Some(next) = following(&spline, i, options.closed) {
                let at_end = hermite.evaluate(1.0).first;
                prop_assert!(close(at_end, spline.slopes[next], scale), "m_{next} at the end of {i}");
            }
        }
    }

    #[test]
    fn the_c2_family_has_continuous_second_derivatives((points, options) in curve(c2_method())) {
        let spline = solve(&points, &options).unwrap();
        for (i, hermite) in spline.intervals.iter().enumerate() {
            if let Some(next) = following(&spline, i, options.closed) {
                let after = &spline.intervals[next];
                let scale = derivative_scale(hermite, 2) + derivative_scale(after, 2);
                let (left, right) = (hermite.evaluate(1.0).second, after.evaluate(0.0).second);
                prop_assert!(close(left, right, scale), "x'' jumps at knot {next}: {left} vs {right}");
            }
        }
    }

    #[test]
    fn the_open_natural_spline_has_no_curvature_at_its_ends(
        (points, options) in curve(Just(Method::Natural)).prop_filter("open", |(_, options)| !options.closed),
    ) {
        let spline = solve(&points, &options).unwrap();
        let (first, last) = (&spline.intervals[0], spline.intervals.last().unwrap());
        prop_assert!(close(first.evaluate(0.0).second, DVec2::ZERO, derivative_scale(first, 2)));
        prop_assert!(close(last.evaluate(1.0).second, DVec2::ZERO, derivative_scale(last, 2)));
    }

    #[test]
    fn not_a_knot_has_a_continuous_third_derivative_at_the_second_and_second_last_knots(
        (points, options) in curve(Just(Method::NotAKnot)).prop_filter("open, 4 points or more", |(points, options)| {
            !options.closed && points.len() >= 4
        }),
    ) {
        let spline = solve(&points, &options).unwrap();
        let count = spline.intervals.len();
        for (left, right) in [(0, 1), (count - 2, count - 1)] {
            let (left, right) = (&spline.intervals[left], &spline.intervals[right]);
            let scale = derivative_scale(left, 3) + derivative_scale(right, 3);
            prop_assert!(close(third_derivative(left), third_derivative(right), scale));
        }
    }

    #[test]
    fn the_thomas_solution_satisfies_the_system_including_the_corners((points, options) in curve(c2_method())) {
        let spline = solve(&points, &options).unwrap();
        let system = spline.system.as_ref().unwrap();
        prop_assert_eq!(system.cyclic, options.closed);
        prop_assert_eq!(system.solution(), &spline.slopes[..]);
        // No pivoting is needed: every pivot is positive, the not-a-knot rows included.
        prop_assert!(system.steps.pivot.iter().all(|&w| w > 0.0), "pivots {:?}", system.steps.pivot);
        for row in 0..spline.slopes.len() {
            let (residual, scale) = residual(&spline, row);
            prop_assert!(close(residual, DVec2::ZERO, scale), "row {row}: residual {residual}");
        }
    }

    #[test]
    fn uniform_cardinal_slopes_are_the_course_formula(
        points in prop::collection::vec((-100.0..100.0, -100.0..100.0), 2..MAX_POINTS),
        tension in 0.0..=1.0,
    ) {
        let points: Vec<DVec2> = points.into_iter().map(DVec2::from).collect();
        let options = Options { closed: false, parametrization: Parametrization::Uniform, method: Method::Cardinal { tension } };
        let spline = solve(&points, &options).unwrap();
        let n = points.len();
        let scale = 1.0 - tension;
        let course = |i: usize| match i {
            0 => scale * (points[1] - points[0]),
            _ if i == n - 1 => scale * (points[n - 1] - points[n - 2]),
            _ => scale * (points[i + 1] - points[i - 1]) / 2.0,
        };
        for (i, slope) in spline.slopes.iter().enumerate() {
            prop_assert!(close(*slope, course(i), 200.0), "m_{i}");
        }
    }

    #[test]
    fn the_uniform_natural_system_is_the_course_matrix(
        points in prop::collection::vec((-100.0..100.0, -100.0..100.0), 2..MAX_POINTS),
    ) {
        let points: Vec<DVec2> = points.into_iter().map(DVec2::from).collect();
        let options = Options { closed: false, parametrization: Parametrization::Uniform, method: Method::Natural };
        let system = solve(&points, &options).unwrap().system.unwrap();
        let n = points.len();
        for i in 0..n {
            let (end, last) = (i == 0 || i == n - 1, i == n - 1);
            prop_assert_eq!(system.diagonal[i], if end { 2.0 } else { 4.0 });
            prop_assert_eq!(system.lower[i], if i == 0 { 0.0 } else { 1.0 });
            prop_assert_eq!(system.upper[i], if last { 0.0 } else { 1.0 });
            let rhs = match i {
                0 => 3.0 * (points[1] - points[0]),
                _ if last => 3.0 * (points[n - 1] - points[n - 2]),
                _ => 3.0 * (points[i + 1] - points[i - 1]),
            };
            prop_assert!(close(system.rhs[i], rhs, 600.0), "rhs_{i}");
        }
    }

    #[test]
    fn two_points_give_the_straight_segment(
        points in walk(2..3),
        parametrization in parametrization(2),
        method in prop_oneof![
            Just(Method::FiniteDifference),
            (0.0..=1.0).prop_map(|tension| Method::Cardinal { tension }),
            Just(Method::Natural),
        ],
    ) {
        let spline = solve(&points, &Options { closed: false, parametrization, method: method.clone() }).unwrap();
        let (start, end) = (points[0], points[1]);
        let chord = end - start;
        let [b0, b1, b2, b3] = spline.intervals[0].bezier();
        let scale = chord.length() * chord.length();
        for control in [b0, b1, b2, b3] {
            prop_assert!((control - start).perp_dot(chord).abs() <= TOLERANCE * scale.max(1.0), "{control} off the chord");
        }
        if !matches!(method, Method::Cardinal { .. }) {
            // m = Δ / h: the segment traversed at constant speed.
            prop_assert!(close(b1, start + chord / 3.0, chord.length()));
            prop_assert!(close(b2, start + 2.0 * chord / 3.0, chord.length()));
        }
    }

    #[test]
    fn tension_one_gives_the_polyline((points, options) in curve(Just(Method::Cardinal { tension: 1.0 }))) {
        let spline = solve(&points, &options).unwrap();
        for (i, hermite) in spline.intervals.iter().enumerate() {
            let (start, end) = (points[i], points[(i + 1) % points.len()]);
            let [b0, b1, b2, b3] = hermite.bezier();
            let scale = coefficient_scale(hermite);
            prop_assert!(close(b0, start, scale) && close(b1, start, scale), "interval {i}");
            prop_assert!(close(b2, end, scale) && close(b3, end, scale), "interval {i}");
        }
    }
}

/// Any f64 at all, with the troublesome ones and small equal values (coincident points) frequent.
fn wild_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>(),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(f64::MAX),
        Just(1e308),
        Just(-1e308),
        Just(1e-308),
        Just(0.0),
        Just(1.0),
        -1e3..1e3,
    ]
}

fn wild_pair() -> impl Strategy<Value = DVec2> {
    (wild_number(), wild_number()).prop_map(|(x, y)| DVec2::new(x, y))
}

fn wild_options() -> impl Strategy<Value = Options> {
    let parametrization = prop_oneof![
        Just(Parametrization::Uniform),
        Just(Parametrization::Chordal),
        wild_number().prop_map(|alpha| Parametrization::Centripetal { alpha }),
        prop::collection::vec(wild_number(), 0..52).prop_map(Parametrization::Custom),
        prop::collection::vec(0.0..100.0, 0..52).prop_map(|mut knots| {
            knots.sort_by(f64::total_cmp);
            Parametrization::Custom(knots)
        }),
    ];
    let method = prop_oneof![
        Just(Method::FiniteDifference),
        wild_number().prop_map(|tension| Method::Cardinal { tension }),
        Just(Method::Natural),
        (wild_pair(), wild_pair()).prop_map(|(start, end)| Method::Clamped { start, end }),
        Just(Method::NotAKnot),
    ];
    (any::<bool>(), parametrization, method).prop_map(|(closed, parametrization, method)| Options {
        closed,
        parametrization,
        method,
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn no_input_panics_and_every_result_is_finite(
        points in prop::collection::vec(wild_pair(), 0..50),
        options in wild_options(),
    ) {
        match solve(&points, &options) {
            Ok(spline) => {
                let n = points.len();
                let closed = usize::from(options.closed);
                prop_assert_eq!(spline.knots.len(), n + closed);
                prop_assert_eq!(spline.slopes.len(), n);
                prop_assert_eq!(spline.intervals.len(), n - 1 + closed);
                prop_assert!(spline.knots.iter().all(|u| u.is_finite()));
                prop_assert!(spline.slopes.iter().all(|m| m.is_finite()));
                for hermite in &spline.intervals {
                    prop_assert!(hermite.bezier().iter().all(|b| b.is_finite()));
                }
                for sample in spline.samples(4) {
                    let point = sample.point;
                    prop_assert!(sample.u.is_finite() && point.value.is_finite());
                    prop_assert!(point.first.is_finite() && point.second.is_finite());
                }
                if let Some(system) = &spline.system {
                    prop_assert!(system.solution().iter().all(|m| m.is_finite()));
                    prop_assert!(system.steps.pivot.iter().all(|w| w.is_finite()));
                }
            }
            Err(error) => {
                prop_assert!(!error.code().is_empty());
                prop_assert!(!error.to_string().contains('{'), "unfilled placeholder in {}", error);
            }
        }
    }
}
