//! The curve's description against cases computed by hand: a cubic whose turning points, inflection
//! and overshoot are known, the continuity of natural and cardinal splines at their knots, a cusp,
//! a loop within an interval and a crossing of two intervals.

use spline_core::{
    describe, describe_intervals, solve, Axis, Continuity, DVec2, Hermite, Method, Options,
    Parametrization, Trend,
};

const TOLERANCE: f64 = 1e-9;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TOLERANCE
}

fn uniform(points: &[(f64, f64)], method: Method, closed: bool) -> spline_core::Spline {
    let points: Vec<DVec2> = points.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
    let options = Options {
        closed,
        parametrization: Parametrization::Uniform,
        method,
    };
    solve(&points, &options).unwrap()
}

/// x(ū) = 3/16 ū - ū²/2 + ū³/3, so x' = (ū - 1/4)(ū - 3/4): a maximum at 1/4 (x = 1/48), a minimum
/// at 3/4 (x = 0), an inflection at -a2/(3 a3) = 1/2, and x(1) = 1/48: both within the range of the
/// ends. y from 0 to 1 with slopes 6 and 0: y(ū) = 6ū - 9ū² + 4ū³, y' = 6(2ū - 1)(ū - 1), a maximum
/// at ū = 1/2 of y = 5/4, which overshoots y(1) = 1 by 1/4; y'' = -18 + 24 ū, an inflection at 3/4.
fn known_cubic() -> Hermite {
    Hermite {
        a: [
            DVec2::new(0.0, 0.0),
            DVec2::new(3.0 / 16.0, 6.0),
            DVec2::new(-0.5, -9.0),
            DVec2::new(1.0 / 3.0, 4.0),
        ],
        h: 1.0,
    }
}

#[test]
fn a_cubic_rises_and_falls_between_the_roots_of_its_derivative() {
    let description = describe_intervals(&[known_cubic()], false);
    let x_pieces: Vec<(f64, f64, Trend)> = description
        .pieces
        .iter()
        .filter(|piece| piece.axis == Axis::X)
        .map(|piece| (piece.from, piece.to, piece.trend))
        .collect();
    assert_eq!(x_pieces.len(), 3);
    let expected = [
        (0.0, 0.25, Trend::Rising),
        (0.25, 0.75, Trend::Falling),
        (0.75, 1.0, Trend::Rising),
    ];
    for (got, want) in x_pieces.iter().zip(expected) {
        assert!(
            close(got.0, want.0) && close(got.1, want.1) && got.2 == want.2,
            "{got:?} {want:?}"
        );
    }
    let x_extrema: Vec<_> = description
        .extrema
        .iter()
        .filter(|e| e.axis == Axis::X)
        .collect();
    assert_eq!(x_extrema.len(), 2);
    assert!(
        x_extrema[0].maximum
            && close(x_extrema[0].ubar, 0.25)
            && close(x_extrema[0].value, 1.0 / 48.0)
    );
    assert!(
        !x_extrema[1].maximum && close(x_extrema[1].ubar, 0.75) && close(x_extrema[1].value, 0.0)
    );
    let inflections: Vec<(Axis, f64)> = description
        .inflections
        .iter()
        .map(|i| (i.axis, i.ubar))
        .collect();
    assert_eq!(inflections.len(), 2);
    assert!(inflections[0].0 == Axis::X && close(inflections[0].1, 0.5));
    assert!(inflections[1].0 == Axis::Y && close(inflections[1].1, 0.75));
}

#[test]
fn only_the_coordinate_that_leaves_the_range_of_its_points_overshoots() {
    let description = describe_intervals(&[known_cubic()], false);
    assert_eq!(
        description.overshoots.len(),
        1,
        "{:?}",
        description.overshoots
    );
    let overshoot = description.overshoots[0];
    assert_eq!(overshoot.axis, Axis::Y);
    assert!(
        close(overshoot.ubar, 0.5) && close(overshoot.value, 1.25) && close(overshoot.beyond, 0.25)
    );
    let y_pieces: Vec<Trend> = description
        .pieces
        .iter()
        .filter(|piece| piece.axis == Axis::Y)
        .map(|piece| piece.trend)
        .collect();
    assert_eq!(y_pieces, [Trend::Rising, Trend::Falling]);
}

#[test]
fn a_straight_segment_has_no_turning_point_and_a_constant_coordinate() {
    // From (0, 1) to (2, 1) with slopes (2, 0): x = 2ū, y = 1.
    let line = Hermite::new(
        DVec2::new(0.0, 1.0),
        DVec2::new(2.0, 1.0),
        DVec2::new(2.0, 0.0),
        DVec2::new(2.0, 0.0),
        1.0,
    );
    let description = describe_intervals(&[line], false);
    let trends: Vec<(Axis, Trend)> = description
        .pieces
        .iter()
        .map(|p| (p.axis, p.trend))
        .collect();
    assert_eq!(
        trends,
        [(Axis::X, Trend::Rising), (Axis::Y, Trend::Constant)]
    );
    assert!(description.extrema.is_empty() && description.inflections.is_empty());
    assert!(
        description.overshoots.is_empty()
            && description.cusps.is_empty()
            && description.crossings.is_empty()
    );
}

#[test]
fn a_natural_spline_is_c2_at_every_interior_knot() {
    let points = [
        (0.0, 0.0),
        (1.0, 2.0),
        (3.0, 3.0),
        (4.0, 1.0),
        (6.0, 2.5),
        (7.0, -1.0),
    ];
    for closed in [false, true] {
        let spline = uniform(&points, Method::Natural, closed);
        let description = describe(&spline, closed);
        let expected_joints = if closed {
            points.len()
        } else {
            points.len() - 2
        };
        assert_eq!(description.joints.len(), expected_joints);
        for joint in &description.joints {
            assert_eq!(
                joint.continuity,
                Continuity::C2,
                "knot {}: {:?}",
                joint.knot,
                joint.second_jump
            );
            assert!(joint.second_jump.abs().max_element() < 1e-9);
        }
    }
}

#[test]
fn a_cardinal_spline_with_tension_jumps_in_x_second_derivative_by_the_hand_computed_amount() {
    // Uniform, c = 1/2, x = 0, 1, 3, 4: x'_0 = (1 - c)(x_1 - x_0) = 1/2, x'_1 = (1 - c)(x_2 - x_0)/2 = 3/4.
    // x'_2 = (1 - c)(x_3 - x_1)/2 = 3/4.
    // Interval 0: a2 = 3(1) - 2(1/2) - 3/4 = 5/4, a3 = -2 + 1/2 + 3/4 = -3/4, so x''(1) = 2 a2 + 6 a3 = -2.
    // Interval 1: a2 = 3(2) - 2(3/4) - 3/4 = 15/4, so x''(0) = 2 a2 = 15/2. The jump: -2 - 15/2 = -19/2.
    let spline = uniform(
        &[(0.0, 0.0), (1.0, 2.0), (3.0, 1.0), (4.0, 3.0)],
        Method::Cardinal { tension: 0.5 },
        false,
    );
    let description = describe(&spline, false);
    let joint = description
        .joints
        .iter()
        .find(|joint| joint.knot == 1)
        .unwrap();
    assert_eq!(joint.continuity, Continuity::C1);
    assert!(close(joint.second_left.x, -2.0) && close(joint.second_right.x, 7.5));
    assert!(close(joint.second_jump.x, -9.5), "{:?}", joint.second_jump);
    assert!(
        joint.value_jump.abs().max_element() < TOLERANCE
            && joint.first_jump.abs().max_element() < TOLERANCE
    );
}

#[test]
fn the_cusp_of_a_bezier_with_crossed_inner_points_is_where_both_derivatives_vanish() {
    // B = (0,0), (1,1), (0,1), (1,0): x' = 3(1 - 2t)², y' = 3 - 6t; both zero at t = 1/2, P = (1/2, 3/4).
    // As a Hermite interval (h = 1): m_0 = 3(B1 - B0) = (3, 3), m_1 = 3(B3 - B2) = (3, -3).
    let cusp = Hermite::new(
        DVec2::ZERO,
        DVec2::new(1.0, 0.0),
        DVec2::new(3.0, 3.0),
        DVec2::new(3.0, -3.0),
        1.0,
    );
    let description = describe_intervals(&[cusp], false);
    assert_eq!(description.cusps.len(), 1);
    assert!(close(description.cusps[0].ubar, 0.5));
    assert!(description.cusps[0]
        .point
        .abs_diff_eq(DVec2::new(0.5, 0.75), TOLERANCE));
    assert!(description.crossings.is_empty(), "a cusp is not a loop");
}

#[test]
fn a_loop_within_one_interval_is_found_where_the_curve_meets_itself() {
    // B = (0,0), (2,1), (-1,1), (1,0), symmetric about x = 1/2, so P(s) = P(1 - s) where
    // x(s) = x(1 - s): (1 - 2s)(-10 s² + 10 s - 1) = 0, s = 1/2 - √15/10.
    // Hermite: m_0 = 3(B1 - B0) = (6, 3), m_1 = 3(B3 - B2) = (6, -3).
    let looped = Hermite::new(
        DVec2::ZERO,
        DVec2::new(1.0, 0.0),
        DVec2::new(6.0, 3.0),
        DVec2::new(6.0, -3.0),
        1.0,
    );
    let description = describe_intervals(&[looped], false);
    assert_eq!(
        description.crossings.len(),
        1,
        "{:?}",
        description.crossings
    );
    let crossing = description.crossings[0];
    let s = 0.5 - 15f64.sqrt() / 10.0;
    assert!(close(crossing.first_ubar, s) && close(crossing.second_ubar, 1.0 - s));
    assert!(looped
        .evaluate(crossing.first_ubar)
        .value
        .abs_diff_eq(looped.evaluate(crossing.second_ubar).value, TOLERANCE));
    assert!(close(crossing.point.x, 0.5));
}

#[test]
fn two_intervals_that_are_not_neighbours_cross_where_their_segments_do() {
    // Tension 1: every slope is zero and each interval runs straight from P_i to P_{i+1}, at
    // x = P_i + (3ū² - 2ū³)(P_{i+1} - P_i). Segments 0 and 2 of (0,0), (2,2), (2,0), (0,2) cross at
    // (1, 1), halfway along both: ū = 1/2 on each.
    let spline = uniform(
        &[(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)],
        Method::Cardinal { tension: 1.0 },
        false,
    );
    let description = describe(&spline, false);
    assert_eq!(
        description.crossings.len(),
        1,
        "{:?}",
        description.crossings
    );
    let crossing = description.crossings[0];
    assert_eq!((crossing.first_interval, crossing.second_interval), (0, 2));
    assert!((crossing.first_ubar - 0.5).abs() < 1e-6 && (crossing.second_ubar - 0.5).abs() < 1e-6);
    assert!(crossing.point.abs_diff_eq(DVec2::new(1.0, 1.0), 1e-6));
}

#[test]
fn neighbours_meeting_at_their_knot_and_a_smooth_closed_curve_do_not_cross() {
    let square = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)];
    for method in [
        Method::Natural,
        Method::Cardinal { tension: 0.0 },
        Method::Cardinal { tension: 1.0 },
    ] {
        let spline = uniform(&square, method.clone(), true);
        let description = describe(&spline, true);
        assert!(
            description.crossings.is_empty(),
            "{method:?}: {:?}",
            description.crossings
        );
    }
}

#[test]
fn a_straight_natural_spline_is_c2_although_its_second_derivatives_are_rounding_noise() {
    let spline = uniform(
        &[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)],
        Method::Natural,
        false,
    );
    let description = describe(&spline, false);
    assert!(description
        .joints
        .iter()
        .all(|joint| joint.continuity == Continuity::C2));
}

#[test]
fn a_tangle_lists_at_most_max_crossings_and_says_there_are_more() {
    // A zigzag (tension 1: straight segments) back and forth across a strip, each pass
    // shifted a little: every segment crosses many others.
    let points: Vec<(f64, f64)> = (0..60)
        .map(|i| (if i % 2 == 0 { 0.0 } else { 10.0 }, (i % 7) as f64))
        .collect();
    let spline = uniform(&points, Method::Cardinal { tension: 1.0 }, false);
    let description = describe(&spline, false);
    assert_eq!(description.crossings.len(), spline_core::MAX_CROSSINGS);
    assert!(description.more_crossings);
    assert!(!describe_intervals(&[known_cubic()], false).more_crossings);
}
