//! Bad input is refused with the error that names what is wrong, never a panic or a NaN.

use spline_bspline::{
    check_knots, circle, interpolate, knot_vector, BSpline, BSplineError, DVec2, EndCondition,
    KnotKind,
};
use spline_core::{Parametrization, SplineError};

fn points(n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|i| DVec2::new(i as f64, (i % 2) as f64))
        .collect()
}

#[test]
fn knot_vectors_are_checked() {
    assert_eq!(
        check_knots(&[0.0; 8], 0, 4),
        Err(BSplineError::DegreeOutOfRange { got: 0 })
    );
    assert_eq!(
        check_knots(&[0.0; 8], 6, 4),
        Err(BSplineError::DegreeOutOfRange { got: 6 })
    );
    assert_eq!(
        check_knots(&[0.0; 8], 3, 3),
        Err(BSplineError::TooFewControlPoints { needed: 4, got: 3 })
    );
    assert_eq!(
        check_knots(&[0.0; 7], 3, 4),
        Err(BSplineError::KnotVectorLength { needed: 8, got: 7 })
    );
    let mut knots = vec![0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    knots[4] = f64::NAN;
    assert_eq!(
        check_knots(&knots, 3, 4),
        Err(BSplineError::NonFiniteKnot { index: 4 })
    );
    let decreasing = [0.0, 0.0, 0.0, 0.0, 2.0, 1.0, 3.0, 3.0, 3.0, 3.0];
    let error = check_knots(&decreasing, 3, 6).unwrap_err();
    assert_eq!(error, BSplineError::KnotsDecreasing { index: 4, next: 5 });
    assert_eq!(
        error.to_string(),
        "A knot vector never decreases: u5 is smaller than u4."
    );
    let too_many = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0];
    let error = check_knots(&too_many, 3, 8).unwrap_err();
    assert_eq!(
        error,
        BSplineError::KnotMultiplicity {
            index: 4,
            needed: 3,
            got: 4
        }
    );
    assert!(error
        .to_string()
        .starts_with("Knot u4 is repeated 4 times; at most 3 copies"));
    let clamped_five = [0.0; 5]
        .iter()
        .chain(&[1.0, 1.0, 1.0, 1.0])
        .copied()
        .collect::<Vec<_>>();
    assert_eq!(
        check_knots(&clamped_five, 3, 5),
        Err(BSplineError::KnotMultiplicity {
            index: 0,
            needed: 4,
            got: 5
        })
    );
    assert_eq!(check_knots(&[1.0; 8], 3, 4), Err(BSplineError::EmptyDomain));
    assert_eq!(
        knot_vector(&KnotKind::Periodic, 3, 3),
        Err(BSplineError::TooFewControlPoints { needed: 4, got: 3 })
    );
}

#[test]
fn control_points_weights_and_parameters_are_checked() {
    let knots = knot_vector(&KnotKind::Clamped, 3, 4).unwrap();
    let mut control = points(4);
    control[2].y = f64::INFINITY;
    assert_eq!(
        BSpline::new(3, knots.clone(), control, None),
        Err(BSplineError::NonFiniteControlPoint { index: 2 })
    );
    assert_eq!(
        BSpline::new(3, knots.clone(), points(4), Some(vec![1.0; 3])),
        Err(BSplineError::WeightCountMismatch { needed: 4, got: 3 })
    );
    for bad in [0.0, -1.0, f64::NAN] {
        let error =
            BSpline::new(3, knots.clone(), points(4), Some(vec![1.0, bad, 1.0, 1.0])).unwrap_err();
        assert_eq!(error, BSplineError::NonPositiveWeight { index: 1 });
        assert_eq!(
            error.to_string(),
            "Weight w1 must be a number greater than 0."
        );
    }
    let curve = BSpline::new(3, knots, points(4), None).unwrap();
    for u in [-0.1, 1.1, f64::NAN] {
        assert_eq!(curve.evaluate(u), Err(BSplineError::ParameterOutsideDomain));
        assert_eq!(
            curve.de_boor(u).map(|_| ()),
            Err(BSplineError::ParameterOutsideDomain)
        );
    }
}

#[test]
fn a_knot_is_inserted_at_most_up_to_the_degree() {
    let curve = circle(DVec2::ZERO, 1.0).unwrap();
    assert_eq!(
        curve.insert_knot(0.25).map(|_| ()),
        Err(BSplineError::InsertionTooManyCopies { needed: 2, got: 2 })
    );
    assert_eq!(
        curve.insert_knot(0.0).map(|_| ()),
        Err(BSplineError::InsertionTooManyCopies { needed: 3, got: 3 })
    );
    let once = curve.insert_knot(0.1).unwrap();
    assert_eq!(once.factors.len(), 2);
}

#[test]
fn interpolation_refuses_what_the_curve_core_refuses() {
    let error = interpolate(
        &points(3),
        &Parametrization::Uniform,
        &EndCondition::NotAKnot,
    )
    .unwrap_err();
    assert_eq!(
        error,
        BSplineError::Interpolation(SplineError::TooFewPoints { needed: 4, got: 3 })
    );
    let same = vec![DVec2::ZERO, DVec2::ZERO, DVec2::ONE];
    assert_eq!(
        interpolate(&same, &Parametrization::Chordal, &EndCondition::Natural)
            .unwrap_err()
            .code(),
        "coincident-points"
    );
    let clamped = EndCondition::Clamped {
        start: DVec2::new(f64::NAN, 0.0),
        end: DVec2::ZERO,
    };
    assert_eq!(
        interpolate(&points(4), &Parametrization::Uniform, &clamped).unwrap_err(),
        BSplineError::Interpolation(SplineError::NonFiniteEndSlope { index: 0 })
    );
}

#[test]
fn huge_coordinates_overflow_with_an_error() {
    let control = vec![
        DVec2::splat(1e308),
        DVec2::splat(-1e308),
        DVec2::splat(1e308),
    ];
    let curve = BSpline::with_kind(2, &KnotKind::Clamped, control, None).unwrap();
    assert!(curve.evaluate(0.5).unwrap().is_finite());
    assert_eq!(curve.derivatives(0.0, 1), Err(BSplineError::Overflow));
}
