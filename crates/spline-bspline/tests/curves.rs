//! The curve's defining properties: the circle preset's radius, knot insertion and the Bézier form
//! leave the curve unchanged, de Boor's steps are the affine combinations of the formulas, and the
//! interpolating cubic is spline-core's C² spline number for number.

use proptest::prelude::*;
use spline_bspline::{
    circle, cox_de_boor_table, ellipse, interpolate, knot_vector, nonzero_basis,
    power_coefficients, BSpline, DVec2, EndCondition, KnotKind, CORNER_WEIGHT,
};
use spline_core::{solve, Method, Options, Parametrization};

fn close(a: DVec2, b: DVec2, tolerance: f64) -> bool {
    (a - b).abs().max_element() <= tolerance * b.abs().max_element().max(1.0)
}

/// A Bernstein–Bézier point by its definition Σ C(p,i) (1-t)^{p-i} t^i w_i B_i / Σ ... .
fn rational_bezier(points: &[DVec2], weights: &[f64], t: f64) -> DVec2 {
    let p = points.len() - 1;
    let binomial = |k: usize| (0..k).fold(1.0, |c, i| c * (p - i) as f64 / (i + 1) as f64);
    let (mut sum, mut weight) = (DVec2::ZERO, 0.0);
    for i in 0..=p {
        let b = binomial(i) * (1.0 - t).powi((p - i) as i32) * t.powi(i as i32) * weights[i];
        sum += points[i] * b;
        weight += b;
    }
    sum / weight
}

#[test]
fn the_circle_preset_lies_at_radius_one() {
    let curve = circle(DVec2::ZERO, 1.0).unwrap();
    assert_eq!(curve.control().len(), 9);
    assert_eq!(curve.weights()[1], CORNER_WEIGHT);
    for step in 0..=1000 {
        let u = f64::from(step) / 1000.0;
        let radius = curve.evaluate(u).unwrap().length();
        assert!((radius - 1.0).abs() <= 1e-12, "radius {radius} at u = {u}");
        let de_boor = curve.de_boor(u).unwrap().point.length();
        assert!(
            (de_boor - 1.0).abs() <= 1e-12,
            "de Boor's radius {de_boor} at u = {u}"
        );
    }
}

#[test]
fn the_ellipse_preset_satisfies_its_equation() {
    let (center, radii) = (DVec2::new(1.0, -2.0), DVec2::new(3.0, 0.5));
    let curve = ellipse(center, radii).unwrap();
    for step in 0..=400 {
        let point = (curve.evaluate(f64::from(step) / 400.0).unwrap() - center) / radii;
        assert!((point.length_squared() - 1.0).abs() <= 1e-12);
    }
}

#[test]
fn de_boor_records_each_affine_combination() {
    let control: Vec<DVec2> = (0..7)
        .map(|i| DVec2::new(f64::from(i), f64::from(i * i % 5)))
        .collect();
    let curve = BSpline::with_kind(3, &KnotKind::Clamped, control, None).unwrap();
    let u = 2.3;
    let construction = curve.de_boor(u).unwrap();
    assert_eq!(construction.span, 5);
    assert_eq!(construction.steps.len(), 6);
    let knots = curve.knots();
    for step in &construction.steps {
        let alpha = (u - knots[step.left_knot]) / (knots[step.right_knot] - knots[step.left_knot]);
        assert_eq!(step.right_knot, step.index + 3 + 1 - step.level);
        assert_eq!(step.alpha, alpha);
        assert_eq!(step.point, step.left * (1.0 - alpha) + step.right * alpha);
        assert_eq!(step.point.z, 1.0);
    }
    assert!(close(construction.point, curve.evaluate(u).unwrap(), 1e-14));
}

#[test]
fn the_cox_de_boor_table_ends_in_the_basis_value() {
    let knots = knot_vector(&KnotKind::Clamped, 3, 6).unwrap();
    let table = cox_de_boor_table(&knots, 2, 3, 1.5);
    assert_eq!(table.iter().map(Vec::len).collect::<Vec<_>>(), [4, 3, 2, 1]);
    let span_values = nonzero_basis(&knots, 3, 4, 1.5);
    // N_2,3 is the first of span 4's basis (N_1 .. N_4).
    assert!((table[3][0] - span_values[1]).abs() < 1e-15);
}

#[test]
fn periodic_curves_close_with_continuous_derivatives() {
    let control = vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 0.0),
        DVec2::new(3.0, 2.0),
        DVec2::new(1.0, 3.0),
        DVec2::new(-1.0, 1.0),
    ];
    for p in 1..=4 {
        let curve = BSpline::with_kind(p, &KnotKind::Periodic, control.clone(), None).unwrap();
        let (start, end) = curve.domain();
        let (a, b) = (
            curve.derivatives(start, 2).unwrap(),
            curve.derivatives(end, 2).unwrap(),
        );
        assert!(
            close(a.value, b.value, 1e-12),
            "degree {p}: the curve closes"
        );
        if p >= 2 {
            assert!(
                close(a.first, b.first, 1e-12),
                "degree {p}: C1 at the joint"
            );
        }
        if p >= 3 {
            assert!(
                close(a.second, b.second, 1e-12),
                "degree {p}: C2 at the joint"
            );
        }
    }
}

fn arbitrary_curve() -> impl Strategy<Value = BSpline> {
    (1usize..=5, 0usize..5, any::<bool>(), 0usize..3)
        .prop_flat_map(|(p, extra, rational, kind)| {
            let n = p + 1 + extra;
            (
                Just(p),
                Just(kind),
                prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64), n),
                prop::collection::vec(
                    if rational {
                        0.2..3.0f64
                    } else {
                        1.0..1.0000001f64
                    },
                    n,
                ),
                prop::collection::vec(0.05..1.0f64, n - p - 1),
            )
        })
        .prop_map(|(p, kind, control, weights, gaps)| {
            let control: Vec<DVec2> = control.into_iter().map(|(x, y)| DVec2::new(x, y)).collect();
            let kind = match kind {
                0 => KnotKind::Clamped,
                1 => KnotKind::Uniform,
                _ => {
                    let mut knots = vec![0.0; p + 1];
                    let mut u = 0.0;
                    for gap in gaps {
                        u += gap;
                        knots.push(u);
                    }
                    knots.extend(std::iter::repeat(u + 1.0).take(p + 1));
                    KnotKind::Custom(knots)
                }
            };
            BSpline::with_kind(p, &kind, control, Some(weights)).unwrap()
        })
}

proptest! {
    #[test]
    fn knot_insertion_keeps_the_curve(curve in arbitrary_curve(), where_ in 0.0..1.0f64) {
        let (start, end) = curve.domain();
        let u = start + (end - start) * where_;
        let inserted = curve.insert_knot(u).unwrap();
        prop_assert_eq!(inserted.curve.control().len(), curve.control().len() + 1);
        for step in 0..=20 {
            let t = f64::from(step) / 20.0;
            let v = start * (1.0 - t) + end * t;
            prop_assert!(close(inserted.curve.evaluate(v).unwrap(), curve.evaluate(v).unwrap(), 1e-11));
        }
    }

    #[test]
    fn the_bezier_spans_are_the_curve(curve in arbitrary_curve()) {
        for span in curve.bezier_spans().unwrap() {
            prop_assert_eq!(span.points.len(), curve.degree() + 1);
            for step in 0..=10 {
                let t = f64::from(step) / 10.0;
                let u = span.start * (1.0 - t) + span.end * t;
                let expected = curve.evaluate(u).unwrap();
                prop_assert!(close(rational_bezier(&span.points, &span.weights, t), expected, 1e-10));
            }
        }
    }

    #[test]
    fn the_power_form_is_the_bezier_curve(points in prop::collection::vec((-5.0..5.0f64, -5.0..5.0f64), 2..7), t in 0.0..1.0f64) {
        let points: Vec<DVec2> = points.into_iter().map(|(x, y)| DVec2::new(x, y)).collect();
        let a = power_coefficients(&points);
        let power = a.iter().rev().fold(DVec2::ZERO, |sum, &coefficient| sum * t + coefficient);
        let weights = vec![1.0; points.len()];
        prop_assert!(close(power, rational_bezier(&points, &weights, t), 1e-12));
    }
}

fn course_points() -> Vec<DVec2> {
    vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.5),
        DVec2::new(2.5, 1.0),
        DVec2::new(4.0, 3.0),
        DVec2::new(5.5, -0.5),
        DVec2::new(7.0, 1.5),
    ]
}

/// spline-core's spline of the same points, knots and end condition against the B-spline, at the
/// knots and between them, and span by span their Hermite coefficients a0..a3.
fn assert_same_as_spline_core(
    points: &[DVec2],
    parametrization: &Parametrization,
    method: Method,
    end: EndCondition,
) {
    let options = Options {
        closed: false,
        parametrization: parametrization.clone(),
        method,
    };
    let spline = solve(points, &options).unwrap();
    let interpolation = interpolate(points, parametrization, &end).unwrap();
    assert_eq!(interpolation.parameters, spline.knots);
    let hermite = interpolation.curve.hermite_spans().unwrap().unwrap();
    let not_a_knot = matches!(end, EndCondition::NotAKnot);
    if !not_a_knot {
        assert_eq!(hermite.len(), spline.intervals.len());
    }
    for (i, interval) in spline.intervals.iter().enumerate() {
        for step in 0..=8 {
            let ubar = f64::from(step) / 8.0;
            let u = spline.knots[i] + interval.h * ubar;
            let expected = interval.evaluate(ubar);
            let actual = interpolation.curve.derivatives(u, 2).unwrap();
            assert!(
                close(actual.value, expected.value, 1e-12),
                "{end:?} at u = {u}: {} vs {}",
                actual.value,
                expected.value
            );
            assert!(
                close(actual.first, expected.first, 1e-12),
                "{end:?}: C' at u = {u}"
            );
            assert!(
                close(actual.second, expected.second, 1e-11),
                "{end:?}: C'' at u = {u}"
            );
        }
        if !not_a_knot {
            for k in 0..4 {
                assert!(
                    close(hermite[i].a[k], interval.a[k], 1e-12),
                    "{end:?}: interval {i}'s a{k}"
                );
            }
            assert!((hermite[i].h - interval.h).abs() <= 1e-15 * interval.h.max(1.0));
        }
    }
}

#[test]
fn the_interpolating_cubic_is_the_natural_spline() {
    for parametrization in [
        Parametrization::Uniform,
        Parametrization::Chordal,
        Parametrization::Centripetal { alpha: 0.5 },
    ] {
        assert_same_as_spline_core(
            &course_points(),
            &parametrization,
            Method::Natural,
            EndCondition::Natural,
        );
        assert_same_as_spline_core(
            &course_points()[..2],
            &parametrization,
            Method::Natural,
            EndCondition::Natural,
        );
    }
}

#[test]
fn the_interpolating_cubic_is_the_clamped_and_the_not_a_knot_spline() {
    let (start, end) = (DVec2::new(1.0, -2.0), DVec2::new(0.5, 3.0));
    for parametrization in [Parametrization::Uniform, Parametrization::Chordal] {
        assert_same_as_spline_core(
            &course_points(),
            &parametrization,
            Method::Clamped { start, end },
            EndCondition::Clamped { start, end },
        );
        for count in 4..=6 {
            assert_same_as_spline_core(
                &course_points()[..count],
                &parametrization,
                Method::NotAKnot,
                EndCondition::NotAKnot,
            );
        }
    }
}

proptest! {
    #[test]
    fn the_interpolating_cubic_is_the_natural_spline_on_random_points(
        points in prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64), 2..12),
        gaps in prop::collection::vec(0.1..3.0f64, 12),
    ) {
        let points: Vec<DVec2> = points.into_iter().map(|(x, y)| DVec2::new(x, y)).collect();
        let knots: Vec<f64> = std::iter::once(0.0).chain(gaps.iter().scan(0.0, |u, gap| { *u += gap; Some(*u) })).take(points.len()).collect();
        assert_same_as_spline_core(&points, &Parametrization::Custom(knots), Method::Natural, EndCondition::Natural);
    }
}

#[test]
fn the_system_is_tridiagonal_in_the_inner_control_points() {
    let interpolation = interpolate(
        &course_points(),
        &Parametrization::Uniform,
        &EndCondition::Natural,
    )
    .unwrap();
    let system = &interpolation.system;
    assert_eq!(system.diagonal.len(), course_points().len());
    // Uniform knots, interior rows: N at a simple knot is 1/6, 4/6, 1/6.
    for i in 2..4 {
        assert!((system.lower[i] - 1.0 / 6.0).abs() < 1e-15);
        assert!((system.diagonal[i] - 4.0 / 6.0).abs() < 1e-15);
        assert!((system.upper[i] - 1.0 / 6.0).abs() < 1e-15);
    }
    let control = interpolation.curve.control();
    assert_eq!(&control[1..control.len() - 1], system.solution());
}
