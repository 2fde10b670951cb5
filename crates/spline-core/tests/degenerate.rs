//! Degenerate sizes (0, 1, 2, 3 and 4 points) for every method, open and closed, and coinciding points.

use spline_core::{
    solve, DVec2, Method, Options, Parametrization, SplineError, MIN_POINTS_CLOSED,
    MIN_POINTS_NOT_A_KNOT, MIN_POINTS_OPEN,
};

const TOLERANCE: f64 = 1e-12;

fn methods() -> [Method; 5] {
    [
        Method::FiniteDifference,
        Method::Cardinal { tension: 0.25 },
        Method::Natural,
        Method::Clamped {
            start: DVec2::new(1.0, -1.0),
            end: DVec2::new(0.0, 2.0),
        },
        Method::NotAKnot,
    ]
}

fn options(closed: bool, parametrization: Parametrization, method: Method) -> Options {
    Options {
        closed,
        parametrization,
        method,
    }
}

fn points(count: usize) -> Vec<DVec2> {
    [
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 1.0),
        DVec2::new(3.0, 4.0),
        DVec2::new(1.0, 6.0),
    ][..count]
        .to_vec()
}

#[test]
fn zero_points_are_too_few_for_every_method() {
    for method in methods() {
        for closed in [false, true] {
            let needed = method.min_points(closed);
            let result = solve(
                &[],
                &options(closed, Parametrization::Uniform, method.clone()),
            );
            assert_eq!(
                result,
                Err(SplineError::TooFewPoints { needed, got: 0 }),
                "{method:?} closed {closed}"
            );
        }
    }
}

#[test]
fn one_point_is_too_few_for_every_method() {
    for method in methods() {
        for closed in [false, true] {
            let needed = method.min_points(closed);
            let result = solve(
                &points(1),
                &options(closed, Parametrization::Chordal, method.clone()),
            );
            assert_eq!(
                result,
                Err(SplineError::TooFewPoints { needed, got: 1 }),
                "{method:?} closed {closed}"
            );
        }
    }
}

#[test]
fn two_points_make_one_interval_except_for_not_a_knot_and_closed_curves() {
    for method in methods() {
        let open = solve(
            &points(2),
            &options(false, Parametrization::Chordal, method.clone()),
        );
        if method == Method::NotAKnot {
            assert_eq!(
                open,
                Err(SplineError::TooFewPoints {
                    needed: MIN_POINTS_NOT_A_KNOT,
                    got: 2
                })
            );
        } else {
            let spline = open.unwrap();
            assert_eq!(spline.intervals.len(), 1, "{method:?}");
            assert!(spline.intervals[0]
                .evaluate(1.0)
                .value
                .abs_diff_eq(points(2)[1], TOLERANCE));
        }
        let closed = solve(
            &points(2),
            &options(true, Parametrization::Chordal, method.clone()),
        );
        assert_eq!(
            closed,
            Err(SplineError::TooFewPoints {
                needed: MIN_POINTS_CLOSED,
                got: 2
            }),
            "{method:?}"
        );
    }
}

#[test]
fn two_points_clamped_take_the_given_end_slopes() {
    let (start, end) = (DVec2::new(1.0, -1.0), DVec2::new(0.0, 2.0));
    let spline = solve(
        &points(2),
        &options(
            false,
            Parametrization::Uniform,
            Method::Clamped { start, end },
        ),
    )
    .unwrap();
    assert_eq!(spline.slopes, vec![start, end]);
}

#[test]
fn three_points_solve_open_and_closed_with_every_method() {
    for method in methods() {
        for closed in [false, true] {
            let spline = solve(
                &points(3),
                &options(
                    closed,
                    Parametrization::Centripetal { alpha: 0.5 },
                    method.clone(),
                ),
            )
            .unwrap_or_else(|error| panic!("{method:?} closed {closed}: {error}"));
            assert_eq!(spline.intervals.len(), if closed { 3 } else { 2 });
            assert_eq!(spline.knots.len(), if closed { 4 } else { 3 });
            assert_eq!(
                spline.system.is_some(),
                !matches!(method, Method::FiniteDifference | Method::Cardinal { .. })
            );
        }
    }
}

/// The interpolating polynomial through (u_i, P_i) in Newton's form and its derivative at u.
fn interpolating_polynomial_slope(knots: &[f64], points: &[DVec2], u: f64) -> DVec2 {
    // Divided differences, in place: after pass k, table[i] = P[u_i .. u_{i+k}].
    let mut table = points.to_vec();
    let mut coefficients = vec![table[0]];
    for k in 1..points.len() {
        for i in 0..points.len() - k {
            table[i] = (table[i + 1] - table[i]) / (knots[i + k] - knots[i]);
        }
        coefficients.push(table[0]);
    }
    // d/du of Σ c_k Π_{j<k} (u - u_j), by the product rule.
    let mut slope = DVec2::ZERO;
    for (k, coefficient) in coefficients.iter().enumerate().skip(1) {
        let derivative: f64 = (0..k)
            .map(|skip| {
                (0..k)
                    .filter(|&j| j != skip)
                    .map(|j| u - knots[j])
                    .product::<f64>()
            })
            .sum();
        slope += derivative * *coefficient;
    }
    slope
}

#[test]
fn three_points_not_a_knot_is_the_interpolating_parabola() {
    for parametrization in [
        Parametrization::Uniform,
        Parametrization::Chordal,
        Parametrization::Custom(vec![0.0, 0.5, 3.0]),
    ] {
        let points = points(3);
        let spline = solve(
            &points,
            &options(false, parametrization.clone(), Method::NotAKnot),
        )
        .unwrap();
        for (i, slope) in spline.slopes.iter().enumerate() {
            let parabola = interpolating_polynomial_slope(&spline.knots, &points, spline.knots[i]);
            assert!(
                slope.abs_diff_eq(parabola, 1e-12),
                "{parametrization:?} m_{i}: {slope} vs {parabola}"
            );
        }
        for hermite in &spline.intervals {
            assert!(
                hermite.a[3].abs_diff_eq(DVec2::ZERO, 1e-12),
                "{parametrization:?}: a parabola has no cubic term"
            );
        }
    }
}

#[test]
fn four_points_not_a_knot_is_the_interpolating_cubic() {
    let points = points(4);
    let spline = solve(
        &points,
        &options(false, Parametrization::Chordal, Method::NotAKnot),
    )
    .unwrap();
    for (i, slope) in spline.slopes.iter().enumerate() {
        let cubic = interpolating_polynomial_slope(&spline.knots, &points, spline.knots[i]);
        assert!(slope.abs_diff_eq(cubic, 1e-12), "m_{i}: {slope} vs {cubic}");
    }
}

#[test]
fn minimum_point_counts_follow_the_method_and_the_curve() {
    for method in methods() {
        assert_eq!(method.min_points(true), MIN_POINTS_CLOSED);
        let open = if method == Method::NotAKnot {
            MIN_POINTS_NOT_A_KNOT
        } else {
            MIN_POINTS_OPEN
        };
        assert_eq!(method.min_points(false), open);
    }
}

#[test]
fn coinciding_points_are_an_error_for_chordal_and_centripetal_knots_only() {
    let mut points = points(4);
    points[2] = points[1];
    for method in methods() {
        for parametrization in [
            Parametrization::Chordal,
            Parametrization::Centripetal { alpha: 0.5 },
        ] {
            let result = solve(&points, &options(false, parametrization, method.clone()));
            assert_eq!(
                result,
                Err(SplineError::CoincidentPoints { index: 1, next: 2 }),
                "{method:?}"
            );
        }
        let uniform = solve(
            &points,
            &options(false, Parametrization::Uniform, method.clone()),
        )
        .unwrap();
        assert!(uniform.intervals[1].evaluate(0.5).value.is_finite());
    }
}

#[test]
fn a_closed_curve_ending_on_its_first_point_names_the_closing_pair() {
    let mut points = points(4);
    points[3] = points[0];
    let result = solve(
        &points,
        &options(true, Parametrization::Chordal, Method::Natural),
    );
    assert_eq!(
        result,
        Err(SplineError::CoincidentPoints { index: 3, next: 0 })
    );
    assert!(solve(
        &points,
        &options(false, Parametrization::Chordal, Method::Natural)
    )
    .is_ok());
}

#[test]
fn non_increasing_custom_knots_name_the_first_bad_pair() {
    for (knots, index) in [
        (vec![0.0, 1.0, 1.0, 2.0], 1),
        (vec![0.0, 2.0, 1.0, 3.0], 1),
        (vec![3.0, 2.0, 4.0, 5.0], 0),
    ] {
        for method in methods() {
            let result = solve(
                &points(4),
                &options(
                    false,
                    Parametrization::Custom(knots.clone()),
                    method.clone(),
                ),
            );
            assert_eq!(
                result,
                Err(SplineError::KnotsNotIncreasing { index }),
                "{knots:?} {method:?}"
            );
        }
    }
}

#[test]
fn custom_knots_need_not_start_at_zero() {
    let knots = vec![-2.0, -1.0, 0.5, 4.0];
    let spline = solve(
        &points(4),
        &options(
            false,
            Parametrization::Custom(knots.clone()),
            Method::Natural,
        ),
    )
    .unwrap();
    assert_eq!(spline.knots, knots);
}
