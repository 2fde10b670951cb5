//! The forms of one cubic (Hermite, power, Bézier), the basis matrices between them, de Casteljau's
//! construction, and the uniform cubic B-spline, each against a truth computed another way: the
//! power form evaluated by Horner, Bernstein's polynomials, the course's coefficient formulas, the
//! matrices' products, and values worked out by hand.

use spline_core::{
    apply, bezier_to_hermite, bspline_segment_points, de_casteljau, hermite_to_bezier,
    hermite_to_power, multiply, solve, uniform_bspline, Basis, DVec2, Hermite, Method, Options,
    Parametrization, SplineError, BEZIER_TO_POWER, BSPLINE_TO_BEZIER, BSPLINE_TO_POWER,
    MIN_POINTS_BSPLINE_CLOSED, MIN_POINTS_BSPLINE_OPEN, POWER_TO_BEZIER,
};

const TOLERANCE: f64 = 1e-12;

/// ū in [0, 1], ends included.
const UBARS: [f64; 6] = [0.0, 0.1, 0.25, 0.5, 0.8, 1.0];

fn points() -> Vec<DVec2> {
    [
        (-3.0, -1.0),
        (-1.5, 1.5),
        (0.5, 0.8),
        (2.0, 2.2),
        (3.5, -0.5),
    ]
    .map(|(x, y)| DVec2::new(x, y))
    .to_vec()
}

/// A natural spline on chordal knots, so that every h_i differs from 1 and from the others.
fn chordal_intervals() -> Vec<Hermite> {
    let options = Options {
        closed: false,
        parametrization: Parametrization::Chordal,
        method: Method::Natural,
    };
    solve(&points(), &options)
        .expect("five points solve")
        .intervals
}

fn identity() -> Basis {
    core::array::from_fn(|k| core::array::from_fn(|j| if k == j { 1.0 } else { 0.0 }))
}

fn assert_matrix_eq(actual: &Basis, expected: &Basis, what: &str) {
    for (k, (row, expected_row)) in actual.iter().zip(expected).enumerate() {
        for (j, (value, expected_value)) in row.iter().zip(expected_row).enumerate() {
            assert!(
                (value - expected_value).abs() < TOLERANCE,
                "{what}: [{k}][{j}] is {value}, not {expected_value}"
            );
        }
    }
}

fn assert_points_eq(actual: &[DVec2], expected: &[DVec2], what: &str) {
    assert_eq!(actual.len(), expected.len(), "{what}");
    for (k, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!(a.abs_diff_eq(*e, TOLERANCE), "{what}: {k} is {a}, not {e}");
    }
}

/// (1-t)³ B0 + 3(1-t)²t B1 + 3(1-t)t² B2 + t³ B3.
fn bernstein(b: [DVec2; 4], t: f64) -> DVec2 {
    let s = 1.0 - t;
    s * s * s * b[0] + 3.0 * s * s * t * b[1] + 3.0 * s * t * t * b[2] + t * t * t * b[3]
}

#[test]
fn de_casteljaus_point_is_the_power_form_at_ubar() {
    for (i, interval) in chordal_intervals().iter().enumerate() {
        for ubar in UBARS {
            let construction = de_casteljau(interval.bezier(), ubar);
            let expected = interval.evaluate(ubar).value;
            assert!(
                construction.point.abs_diff_eq(expected, TOLERANCE),
                "interval {i}, ū = {ubar}: {} is not {expected}",
                construction.point
            );
        }
    }
}

#[test]
fn de_casteljaus_levels_divide_each_leg_at_t() {
    let b = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 3.0),
        DVec2::new(4.0, 3.0),
        DVec2::new(6.0, 0.0),
    ];
    let t = 0.25;
    let construction = de_casteljau(b, t);
    // B0 + t (B1 - B0) = (0.25, 0.75), and so on along each leg.
    assert_points_eq(
        &construction.first,
        &[
            DVec2::new(0.25, 0.75),
            DVec2::new(1.75, 3.0),
            DVec2::new(4.5, 2.25),
        ],
        "first level",
    );
    assert_points_eq(
        &construction.second,
        &[DVec2::new(0.625, 1.3125), DVec2::new(2.4375, 2.8125)],
        "second level",
    );
    assert!(construction.point.abs_diff_eq(bernstein(b, t), TOLERANCE));
    // At the ends the construction collapses onto B0 and B3.
    assert_eq!(de_casteljau(b, 0.0).point, b[0]);
    assert_eq!(de_casteljau(b, 1.0).point, b[3]);
}

#[test]
fn the_hermite_matrix_gives_the_courses_coefficients() {
    for interval in chordal_intervals() {
        let form = interval.hermite_form();
        let rebuilt = Hermite::new(
            form.start,
            form.end,
            form.start_slope,
            form.end_slope,
            interval.h,
        );
        assert_points_eq(
            &rebuilt.a,
            &interval.a,
            "Hermite::new of the read-back form",
        );
        assert_points_eq(
            &apply(&hermite_to_power(interval.h), form.column()),
            &interval.a,
            "M_H(h) G_H",
        );
        assert_points_eq(
            &apply(&hermite_to_bezier(interval.h), form.column()),
            &interval.bezier(),
            "M_HB(h) G_H",
        );
        assert_points_eq(
            &apply(&BEZIER_TO_POWER, interval.bezier()),
            &interval.a,
            "M_B B",
        );
    }
}

#[test]
fn the_matrices_between_the_forms_are_inverse_and_compose() {
    for h in [1.0, 0.4, 2.5, 7.0] {
        assert_matrix_eq(
            &multiply(&bezier_to_hermite(h), &hermite_to_bezier(h)),
            &identity(),
            "Hermite -> Bézier -> Hermite",
        );
        assert_matrix_eq(
            &multiply(&hermite_to_bezier(h), &bezier_to_hermite(h)),
            &identity(),
            "Bézier -> Hermite -> Bézier",
        );
        assert_matrix_eq(
            &multiply(&POWER_TO_BEZIER, &hermite_to_power(h)),
            &hermite_to_bezier(h),
            "M_B⁻¹ M_H(h) = M_HB(h)",
        );
    }
    assert_matrix_eq(
        &multiply(&BEZIER_TO_POWER, &POWER_TO_BEZIER),
        &identity(),
        "M_B M_B⁻¹",
    );
    assert_matrix_eq(
        &multiply(&POWER_TO_BEZIER, &BEZIER_TO_POWER),
        &identity(),
        "M_B⁻¹ M_B",
    );
    // The B-spline's Bézier conversion is its power form in Bernstein's basis.
    assert_matrix_eq(
        &multiply(&BEZIER_TO_POWER, &BSPLINE_TO_BEZIER),
        &BSPLINE_TO_POWER,
        "M_B M_SB = M_S",
    );
}

#[test]
fn the_bspline_of_a_square_takes_the_values_worked_out_by_hand() {
    // D = (0,0), (6,0), (6,6), (0,6): one segment, S(t) = [1 t t² t³] M_S D with the 1/6 in M_S.
    // t = 0: (D0 + 4 D1 + D2)/6 = ((0,0) + (24,0) + (6,6))/6 = (5, 1).
    // t = 1: (D1 + 4 D2 + D3)/6 = ((6,0) + (24,24) + (0,6))/6 = (5, 5).
    // t = 1/2: the weights (1-t)³/6, (3t³ - 6t² + 4)/6, (-3t³ + 3t² + 3t + 1)/6, t³/6 are
    // 1/48, 23/48, 23/48, 1/48, so S = (23 (6,0) + 23 (6,6) + (0,6))/48 = (276, 144)/48 = (5.75, 3).
    let square = [(0.0, 0.0), (6.0, 0.0), (6.0, 6.0), (0.0, 6.0)].map(|(x, y)| DVec2::new(x, y));
    let spline = uniform_bspline(&square, false).expect("four points");
    assert_eq!(spline.intervals.len(), 1);
    assert_eq!(spline.knots, [0.0, 1.0]);
    let segment = spline.intervals[0];
    for (t, expected) in [(0.0, (5.0, 1.0)), (0.5, (5.75, 3.0)), (1.0, (5.0, 5.0))] {
        let value = segment.evaluate(t).value;
        assert!(
            value.abs_diff_eq(DVec2::new(expected.0, expected.1), TOLERANCE),
            "S({t}) = {value}"
        );
    }
    // The 1/3, 2/3 rule: B1 = (2 D1 + D2)/3 = (6, 2), B2 = (D1 + 2 D2)/3 = (6, 4).
    assert_points_eq(
        &segment.bezier(),
        &[
            DVec2::new(5.0, 1.0),
            DVec2::new(6.0, 2.0),
            DVec2::new(6.0, 4.0),
            DVec2::new(5.0, 5.0),
        ],
        "Bézier points of the square's segment",
    );
    // Its joint slopes are (D2 - D0)/2 = (3, 3) and (D3 - D1)/2 = (-3, 3).
    assert_points_eq(
        &spline.slopes,
        &[DVec2::new(3.0, 3.0), DVec2::new(-3.0, 3.0)],
        "slopes",
    );
}

#[test]
fn control_points_evenly_on_a_line_give_the_line() {
    // D_k = (k, 2k + 1): segment k is D_{k+1} + t (D_{k+2} - D_{k+1}) = (k + 1 + t, 2(k + 1 + t) + 1).
    let line: Vec<DVec2> = (0..7)
        .map(|k| DVec2::new(f64::from(k), 2.0 * f64::from(k) + 1.0))
        .collect();
    let spline = uniform_bspline(&line, false).expect("seven points");
    assert_eq!(spline.intervals.len(), 4);
    for (k, segment) in spline.intervals.iter().enumerate() {
        for t in UBARS {
            let x = k as f64 + 1.0 + t;
            assert!(segment
                .evaluate(t)
                .value
                .abs_diff_eq(DVec2::new(x, 2.0 * x + 1.0), TOLERANCE));
        }
    }
}

/// Value, dP/du and d²P/du² of consecutive segments agree at their joint (the closing one too).
fn assert_c2_at_joints(segments: &[Hermite], closed: bool) {
    let joints = if closed {
        segments.len()
    } else {
        segments.len() - 1
    };
    for k in 0..joints {
        let left = segments[k].evaluate(1.0);
        let right = segments[(k + 1) % segments.len()].evaluate(0.0);
        assert!(
            left.value.abs_diff_eq(right.value, TOLERANCE),
            "P at joint {k}"
        );
        assert!(
            left.first.abs_diff_eq(right.first, TOLERANCE),
            "P' at joint {k}"
        );
        assert!(
            left.second.abs_diff_eq(right.second, TOLERANCE),
            "P'' at joint {k}"
        );
    }
}

#[test]
fn the_bspline_is_c2_at_its_joints_open_and_closed() {
    let open = uniform_bspline(&points(), false).expect("five points");
    assert_eq!(open.intervals.len(), points().len() - 3);
    assert_c2_at_joints(&open.intervals, false);
    let closed = uniform_bspline(&points(), true).expect("five points");
    assert_eq!(closed.intervals.len(), points().len());
    assert_eq!(closed.knots.len(), points().len() + 1);
    assert_c2_at_joints(&closed.intervals, true);
    // A C2 interpolating spline through its joints has as its slopes dP/du there.
    for (k, segment) in closed.intervals.iter().enumerate() {
        assert!(closed.slopes[k].abs_diff_eq(segment.evaluate(0.0).first, TOLERANCE));
    }
}

#[test]
fn the_bsplines_bezier_points_reproduce_it() {
    for closed in [false, true] {
        let spline = uniform_bspline(&points(), closed).expect("five points");
        for (k, segment) in spline.intervals.iter().enumerate() {
            let bezier = apply(&BSPLINE_TO_BEZIER, bspline_segment_points(&points(), k));
            assert_points_eq(&bezier, &segment.bezier(), "the 1/3, 2/3 rule");
            for t in UBARS {
                assert!(bernstein(bezier, t).abs_diff_eq(segment.evaluate(t).value, TOLERANCE));
            }
        }
    }
}

#[test]
fn a_closed_bsplines_segments_wrap_around_the_points() {
    let spline = uniform_bspline(&points(), true).expect("five points");
    let last = spline.intervals[4];
    // Segment 4 is drawn by D4, D0, D1, D2; it starts at (D4 + 4 D0 + D1)/6.
    let [d4, d0, d1] = [points()[4], points()[0], points()[1]];
    assert!(last
        .evaluate(0.0)
        .value
        .abs_diff_eq((d4 + 4.0 * d0 + d1) / 6.0, TOLERANCE));
}

#[test]
fn too_few_or_bad_points_are_named() {
    let p = points();
    assert_eq!(
        uniform_bspline(&p[..3], false),
        Err(SplineError::TooFewPoints {
            needed: MIN_POINTS_BSPLINE_OPEN,
            got: 3
        })
    );
    assert_eq!(
        uniform_bspline(&p[..2], true),
        Err(SplineError::TooFewPoints {
            needed: MIN_POINTS_BSPLINE_CLOSED,
            got: 2
        })
    );
    assert!(uniform_bspline(&p[..3], true).is_ok());
    let mut bad = p.clone();
    bad[2].y = f64::NAN;
    assert_eq!(
        uniform_bspline(&bad, false),
        Err(SplineError::NonFiniteCoordinate { index: 2 })
    );
    let huge = [1e308, -1e308, 1e308, -1e308].map(|x| DVec2::new(x, 0.0));
    assert_eq!(uniform_bspline(&huge, false), Err(SplineError::Overflow));
}
