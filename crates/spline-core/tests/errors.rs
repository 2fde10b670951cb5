//! Each error variant: the input that produces it, its stable code and its sentence for students.

use spline_core::{knots, solve, DVec2, Method, Options, Parametrization, SplineError};

fn square() -> Vec<DVec2> {
    vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(0.0, 1.0),
    ]
}

fn natural(closed: bool, parametrization: Parametrization) -> Options {
    Options {
        closed,
        parametrization,
        method: Method::Natural,
    }
}

fn uniform(method: Method) -> Options {
    Options {
        closed: false,
        parametrization: Parametrization::Uniform,
        method,
    }
}

#[test]
fn too_few_points() {
    let error = solve(&square()[..1], &uniform(Method::Natural)).unwrap_err();
    assert_eq!(error, SplineError::TooFewPoints { needed: 2, got: 1 });
    assert_eq!(error.code(), "too-few-points");
    assert_eq!(
        error.to_string(),
        "This curve needs at least 2 points; it has 1."
    );
}

#[test]
fn non_finite_coordinate() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut points = square();
        points[2].y = bad;
        let error = solve(&points, &uniform(Method::FiniteDifference)).unwrap_err();
        assert_eq!(error, SplineError::NonFiniteCoordinate { index: 2 });
        assert_eq!(error.code(), "non-finite-coordinate");
        assert_eq!(error.index(), Some(2));
        assert_eq!(
            error.to_string(),
            "Point P2 has a coordinate that is not a finite number."
        );
    }
}

#[test]
fn non_finite_knot() {
    let knots = vec![0.0, 1.0, 2.0, f64::INFINITY];
    let error = solve(&square(), &natural(false, Parametrization::Custom(knots))).unwrap_err();
    assert_eq!(error, SplineError::NonFiniteKnot { index: 3 });
    assert_eq!(error.code(), "non-finite-knot");
    assert_eq!(error.to_string(), "Knot u3 is not a finite number.");
}

#[test]
fn knots_not_increasing() {
    let knots = vec![0.0, 1.0, 1.0, 2.0, 3.0];
    let error = solve(&square(), &natural(true, Parametrization::Custom(knots))).unwrap_err();
    assert_eq!(error, SplineError::KnotsNotIncreasing { index: 1 });
    assert_eq!(error.code(), "knots-not-increasing");
    assert_eq!(
        error.to_string(),
        "Knots must increase: u2 is not greater than u1."
    );
}

#[test]
fn knot_count_mismatch_open_and_closed() {
    let four = Parametrization::Custom(vec![0.0, 1.0, 2.0, 3.0]);
    assert!(solve(&square(), &natural(false, four.clone())).is_ok());
    let error = solve(&square(), &natural(true, four)).unwrap_err();
    assert_eq!(error, SplineError::KnotCountMismatch { needed: 5, got: 4 });
    assert_eq!(error.code(), "knot-count-mismatch");
    assert_eq!(
        error.to_string(),
        "There must be 5 knots for these points; 4 were given."
    );
    let three = Parametrization::Custom(vec![0.0, 1.0, 2.0]);
    assert_eq!(
        solve(&square(), &natural(false, three)),
        Err(SplineError::KnotCountMismatch { needed: 4, got: 3 })
    );
}

#[test]
fn coincident_points() {
    let mut points = square();
    points[1] = points[0];
    let error = solve(&points, &natural(false, Parametrization::Chordal)).unwrap_err();
    assert_eq!(error, SplineError::CoincidentPoints { index: 0, next: 1 });
    assert_eq!(error.code(), "coincident-points");
    assert_eq!(error.details(), [Some(1), None, None]);
    assert!(error.to_string().starts_with("Points P0 and P1 coincide"));
}

#[test]
fn non_finite_tension() {
    for tension in [f64::NAN, f64::INFINITY] {
        let error = solve(&square(), &uniform(Method::Cardinal { tension })).unwrap_err();
        assert_eq!(error, SplineError::NonFiniteTension);
        assert_eq!(error.code(), "non-finite-tension");
        assert_eq!(error.to_string(), "The tension c is not a finite number.");
    }
}

#[test]
fn invalid_alpha() {
    for alpha in [-0.5, 1.01, f64::NAN] {
        let error = solve(
            &square(),
            &natural(false, Parametrization::Centripetal { alpha }),
        )
        .unwrap_err();
        assert_eq!(error, SplineError::InvalidAlpha);
        assert_eq!(error.code(), "invalid-alpha");
        assert_eq!(
            error.to_string(),
            "The centripetal exponent α must be a number between 0 and 1."
        );
    }
}

/// The core's clamped method always carries both slopes; the wasm layer reports them missing.
#[test]
fn missing_end_slopes_has_its_code_and_sentence() {
    let error = SplineError::MissingEndSlopes;
    assert_eq!(error.code(), "missing-end-slopes");
    assert_eq!(
        error.to_string(),
        "The clamped end condition needs both end slopes."
    );
}

#[test]
fn non_finite_end_slope_names_the_end() {
    let good = DVec2::new(1.0, 0.0);
    let bad = DVec2::new(0.0, f64::NAN);
    let start = solve(
        &square(),
        &uniform(Method::Clamped {
            start: bad,
            end: good,
        }),
    )
    .unwrap_err();
    assert_eq!(start, SplineError::NonFiniteEndSlope { index: 0 });
    let end = solve(
        &square(),
        &uniform(Method::Clamped {
            start: good,
            end: bad,
        }),
    )
    .unwrap_err();
    assert_eq!(end, SplineError::NonFiniteEndSlope { index: 1 });
    assert_eq!(end.code(), "non-finite-end-slope");
    assert_eq!(
        end.to_string(),
        "End slope 1 has a component that is not a finite number."
    );
}

#[test]
fn overflow_for_coordinates_near_the_limit_of_f64() {
    let huge = [
        DVec2::new(-1e308, 0.0),
        DVec2::new(1e308, 1.0),
        DVec2::new(-1e308, 2.0),
    ];
    for method in [Method::FiniteDifference, Method::Natural, Method::NotAKnot] {
        let error = solve(&huge, &uniform(method.clone())).unwrap_err();
        assert_eq!(error, SplineError::Overflow, "{method:?}");
    }
    assert_eq!(
        solve(&huge, &natural(false, Parametrization::Chordal)),
        Err(SplineError::Overflow)
    );
    assert_eq!(SplineError::Overflow.code(), "overflow");
    assert_eq!(
        SplineError::Overflow.to_string(),
        "The numbers are too large to compute with: scale the points down."
    );
}

/// Issue 21: x values 1e-300 apart overflow the slopes over that gap; the points are not large,
/// and the message must say what is wrong: the points are too close together.
#[test]
fn x_values_too_close_in_function_mode_are_named_not_called_too_large() {
    let points = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1e-300, 1.0),
        DVec2::new(2e-300, 0.0),
    ];
    for method in [Method::Monotone, Method::Natural, Method::FiniteDifference] {
        let options = Options {
            closed: false,
            parametrization: Parametrization::FunctionOfX,
            method: method.clone(),
        };
        let error = solve(&points, &options).unwrap_err();
        assert!(
            matches!(error, SplineError::XTooClose { index, next } if next == index + 1 && index < 2),
            "{method:?}: {error:?}"
        );
        assert_eq!(error.code(), "x-too-close");
    }
    let error = SplineError::XTooClose { index: 0, next: 1 };
    assert_eq!(
        error.to_string(),
        "Points P0 and P1 have x values too close together to compute with: move them apart, left or right."
    );
    // The same points as a parametric curve with uniform knots are a tiny curve, and solve.
    assert!(solve(&points, &uniform(Method::Natural)).is_ok());
}

/// Found by the no-panic property: the slope -f64::MAX makes a2 = 3Δ - 2 m h - m h = -inf + inf = NaN
/// in x while y stays finite.
#[test]
fn overflow_when_one_coordinate_of_a_coefficient_is_nan() {
    let points = [DVec2::new(f64::MAX, 1e-308), DVec2::new(1e-308, 1e-308)];
    assert_eq!(
        solve(&points, &uniform(Method::FiniteDifference)),
        Err(SplineError::Overflow)
    );
}

#[test]
fn overflow_for_custom_knots_too_far_apart() {
    let knots = vec![-1e308, 0.0, 1e308, f64::MAX];
    assert_eq!(
        solve(&square(), &natural(false, Parametrization::Custom(knots))),
        Err(SplineError::Overflow)
    );
}

#[test]
fn large_but_representable_coordinates_still_solve() {
    let large: Vec<DVec2> = square().iter().map(|point| *point * 1e150).collect();
    let spline = solve(&large, &natural(true, Parametrization::Chordal)).unwrap();
    assert!(spline.slopes.iter().all(|slope| slope.is_finite()));
}

#[test]
fn errors_come_in_the_documented_order() {
    let mut points = square();
    points[0].x = f64::NAN;
    let everything_wrong = Options {
        closed: true,
        parametrization: Parametrization::Custom(vec![1.0, 0.0]),
        method: Method::Cardinal { tension: f64::NAN },
    };
    assert_eq!(
        solve(&points[..2], &everything_wrong),
        Err(SplineError::TooFewPoints { needed: 3, got: 2 })
    );
    assert_eq!(
        solve(&points, &everything_wrong),
        Err(SplineError::NonFiniteCoordinate { index: 0 })
    );
    points[0].x = 0.0;
    assert_eq!(
        solve(&points, &everything_wrong),
        Err(SplineError::NonFiniteTension)
    );
    let knots_wrong = Options {
        method: Method::Natural,
        ..everything_wrong
    };
    assert_eq!(
        solve(&points, &knots_wrong),
        Err(SplineError::KnotCountMismatch { needed: 5, got: 2 })
    );
}

#[test]
fn the_public_knots_function_checks_its_own_input() {
    assert_eq!(
        knots(&[], false, &Parametrization::Uniform),
        Err(SplineError::TooFewPoints { needed: 2, got: 0 })
    );
    let mut points = square();
    points[1].x = f64::NAN;
    assert_eq!(
        knots(&points, false, &Parametrization::Chordal),
        Err(SplineError::NonFiniteCoordinate { index: 1 })
    );
}

#[test]
fn points_too_close_for_chordal_knots_are_named() {
    let tiny = [
        DVec2::new(0.0, 0.0),
        DVec2::new(5e-324, 0.0),
        DVec2::new(1e-323, 0.0),
    ];
    let error = solve(&tiny, &natural(false, Parametrization::Chordal)).unwrap_err();
    assert_eq!(error, SplineError::PointsTooClose { index: 0, next: 1 });
    assert_eq!(error.code(), "points-too-close");
    assert_eq!(
        error.to_string(),
        "Points P0 and P1 are too close together to compute with: move them apart or use uniform knots."
    );
}

#[test]
fn knots_too_close_compared_with_the_other_gaps_are_named() {
    let knots = vec![0.0, 1e-300, 1.0, 2.0];
    for method in [Method::FiniteDifference, Method::Natural, Method::NotAKnot] {
        let options = Options {
            closed: false,
            parametrization: Parametrization::Custom(knots.clone()),
            method: method.clone(),
        };
        let Err(error) = solve(&square(), &options) else {
            continue; // a method whose numbers stay finite is not an error
        };
        assert_eq!(error, SplineError::KnotsTooClose { index: 0 }, "{method:?}");
        assert_eq!(
            error.to_string(),
            "Knots u0 and u1 are too close together to compute with, compared with the other knot gaps: move them apart."
        );
    }
}
