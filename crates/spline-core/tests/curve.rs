//! `solve_curve`, which keeps no system, against `solve`, which keeps it: the same knots, slopes,
//! coefficients to the last bit, the trusted digits of its slopes (computed apart) those of the stored system, and the same error, for every
//! method (Kochanek–Bartels's two slopes per knot included), parametrization (the function mode
//! included) and open or closed curve, including points that make it fail.

use proptest::prelude::*;
use spline_core::{
    solve, solve_curve, trusted_digits, Curve, DVec2, Method, Options, Parametrization,
    TensionContinuityBias,
};

fn any_method() -> impl Strategy<Value = Method> {
    prop_oneof![
        Just(Method::FiniteDifference),
        (-1.0..2.0).prop_map(|tension| Method::Cardinal { tension }),
        Just(Method::Natural),
        (-3.0..3.0, -3.0..3.0, -3.0..3.0, -3.0..3.0).prop_map(|(a, b, c, d)| Method::Clamped {
            start: DVec2::new(a, b),
            end: DVec2::new(c, d),
        }),
        Just(Method::NotAKnot),
        // One shape per point of the longest curve; the test trims them to the curve's points.
        prop::collection::vec((-1.0..1.0, -1.0..1.0, -1.0..1.0), 12).prop_map(|shapes| {
            Method::KochanekBartels(
                shapes
                    .into_iter()
                    .map(|(tension, continuity, bias)| TensionContinuityBias {
                        tension,
                        continuity,
                        bias,
                    })
                    .collect(),
            )
        }),
        Just(Method::Monotone),
        Just(Method::Akima),
    ]
}

/// Kochanek–Bartels with one shape per point (the strategy draws the most a curve has).
fn fitted(method: Method, point_count: usize) -> Method {
    match method {
        Method::KochanekBartels(mut shapes) => {
            shapes.truncate(point_count);
            Method::KochanekBartels(shapes)
        }
        method => method,
    }
}

fn any_parametrization() -> impl Strategy<Value = Parametrization> {
    prop_oneof![
        Just(Parametrization::Uniform),
        Just(Parametrization::Chordal),
        (0.0..1.0).prop_map(|alpha| Parametrization::Centripetal { alpha }),
        prop::collection::vec(-1.0..50.0, 0..12).prop_map(|mut knots| {
            knots.sort_by(f64::total_cmp);
            Parametrization::Custom(knots)
        }),
        Just(Parametrization::FunctionOfX),
    ]
}

/// Points on a coarse grid (so that some coincide and some solves fail) or anywhere within ±1e6,
/// with the occasional huge coordinate that overflows.
fn any_points() -> impl Strategy<Value = Vec<DVec2>> {
    let coordinate = prop_oneof![
        (-4i32..4).prop_map(f64::from),
        -1e6..1e6,
        Just(1e300),
        Just(-1e-320),
        // `solve_curve` checks the points for these only once something fails: the error must be
        // the one `solve` names first.
        Just(f64::NAN),
        Just(f64::NEG_INFINITY),
    ];
    prop::collection::vec(
        (coordinate.clone(), coordinate).prop_map(|(x, y)| DVec2::new(x, y)),
        0..12,
    )
}

/// The full solve's curve, as [`Curve::of_spline`] lays it out.
fn full(points: &[DVec2], options: &Options) -> Result<Curve, spline_core::SplineError> {
    solve(points, options).map(|spline| Curve::of_spline(&spline, points))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn the_curve_alone_is_the_full_solve_s_curve_bit_for_bit(
        mut points in any_points(),
        sort_by_x: bool,
        closed: bool,
        parametrization in any_parametrization(),
        method in any_method(),
    ) {
        if sort_by_x {
            // So that the function mode, which needs x increasing, often solves.
            points.sort_by(|a, b| a.x.total_cmp(&b.x));
        }
        let method = fitted(method, points.len());
        let options = Options { closed, parametrization, method };
        let (curve, full) = (solve_curve(&points, &options), full(&points, &options));
        match (&curve, &full) {
            (Ok(curve), Ok(full)) => {
                let bits = |curve: &Curve| curve.numbers().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                prop_assert_eq!(bits(curve), bits(full));
                // The bound of the curve's own slopes, computed apart, is the stored system's.
                let slopes: Vec<DVec2> = curve.slopes().chunks_exact(2).map(DVec2::from_slice).collect();
                let system = solve(&points, &options).ok().and_then(|spline| spline.system);
                prop_assert_eq!(
                    trusted_digits(&points, curve.knots(), &slopes, &options),
                    system.map(|system| system.trusted_digits())
                );
            }
            _ => prop_assert_eq!(curve, full),
        }
    }
}

#[test]
fn the_layout_is_knots_slopes_then_coefficients() {
    let points = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 1.0),
    ];
    let options = Options {
        closed: false,
        parametrization: Parametrization::Uniform,
        method: Method::Natural,
    };
    let spline = solve(&points, &options).unwrap();
    let curve = solve_curve(&points, &options).unwrap();
    assert_eq!(curve.knots(), &spline.knots[..]);
    assert_eq!(curve.interval_count(), 2);
    let slopes: Vec<f64> = spline.slopes.iter().flat_map(|m| m.to_array()).collect();
    assert_eq!(curve.slopes(), &slopes[..]);
    let coefficients: Vec<f64> = spline
        .intervals
        .iter()
        .flat_map(|h| h.a)
        .flat_map(|a| a.to_array())
        .collect();
    assert_eq!(curve.coefficients(), &coefficients[..]);
    // Natural rows are strictly diagonally dominant: the slopes are good to nearly every digit.
    assert!(trusted_digits(&points, curve.knots(), &spline.slopes, &options).unwrap() >= 13);
}
