//! The spline family of issue 15 against independent truths: the monotone (PCHIP) and Akima cubics
//! against SciPy, Kochanek–Bartels against its published tangents, arc lengths against SciPy's
//! quad (all in tests/fixtures/family-splines.json, written by tests/fixtures/generate-family.py),
//! and Kochanek–Bartels's special cases: cardinal, Catmull-Rom and the polyline.

use serde_json::Value;
use spline_core::{
    solve, DVec2, Hermite, Method, Options, Parametrization, SplineError, TensionContinuityBias,
};

/// |a - b| <= RELATIVE_TOLERANCE * max(1, |b|), b the reference value.
const RELATIVE_TOLERANCE: f64 = 1e-9;

/// The number of cases in the family's reference file, and how many of them are of the family's
/// methods (the others are course cases with arc lengths).
const FAMILY_CASE_COUNT: usize = 28;
const FAMILY_METHOD_CASE_COUNT: usize = 20;

/// The arc lengths agree with quad's to this, relative (both aim at 1e-13).
const LENGTH_TOLERANCE: f64 = 1e-11;

const FAMILY: &str = include_str!("../../../tests/fixtures/family-splines.json");

fn number(value: &Value) -> f64 {
    value.as_f64().expect("a number")
}

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .expect("a list")
        .iter()
        .map(number)
        .collect()
}

fn pairs(value: &Value) -> Vec<DVec2> {
    value
        .as_array()
        .expect("a list of pairs")
        .iter()
        .map(|pair| DVec2::new(number(&pair[0]), number(&pair[1])))
        .collect()
}

fn options(case: &Value) -> Options {
    let method = match case["method"].as_str().expect("a method name") {
        "monotone" => Method::Monotone,
        "akima" => Method::Akima,
        "kochanek-bartels" => {
            let [tension, continuity, bias] =
                ["tension", "continuity", "bias"].map(|name| numbers(&case[name]));
            Method::KochanekBartels(
                (0..tension.len())
                    .map(|i| TensionContinuityBias {
                        tension: tension[i],
                        continuity: continuity[i],
                        bias: bias[i],
                    })
                    .collect(),
            )
        }
        other => panic!("unknown method {other}"),
    };
    let function = case["mode"].as_str() == Some("function");
    Options {
        closed: case["closed"].as_bool().unwrap_or(false),
        parametrization: if function {
            Parametrization::FunctionOfX
        } else {
            Parametrization::Uniform
        },
        method,
    }
}

fn assert_close(what: &str, actual: DVec2, expected: DVec2) {
    for (axis, a, b) in [("x", actual.x, expected.x), ("y", actual.y, expected.y)] {
        assert!(
            (a - b).abs() <= RELATIVE_TOLERANCE * b.abs().max(1.0),
            "{what}.{axis}: {a} differs from the reference {b}"
        );
    }
}

fn cases() -> Vec<Value> {
    let family: Value = serde_json::from_str(FAMILY).expect("the family's file is JSON");
    family["cases"].as_array().expect("a list of cases").clone()
}

fn is_family_method(case: &Value) -> bool {
    matches!(
        case["method"].as_str(),
        Some("monotone" | "akima" | "kochanek-bartels")
    )
}

#[test]
fn every_case_of_the_family_reference_is_reproduced() {
    let cases = cases();
    assert_eq!(cases.len(), FAMILY_CASE_COUNT);
    let family: Vec<&Value> = cases.iter().filter(|case| is_family_method(case)).collect();
    assert_eq!(family.len(), FAMILY_METHOD_CASE_COUNT);
    for case in family {
        let name = case["name"].as_str().expect("a name");
        let spline = solve(&pairs(&case["points"]), &options(case)).unwrap();
        assert_eq!(spline.knots, numbers(&case["knots"]), "{name}: knots");
        for (i, (slope, expected)) in spline.slopes.iter().zip(pairs(&case["slopes"])).enumerate() {
            assert_close(&format!("{name}: m{i}"), *slope, expected);
        }
        if case["incoming_slopes"].is_array() {
            let incoming = spline.incoming_slopes.as_ref().expect("one-sided slopes");
            for (i, expected) in pairs(&case["incoming_slopes"]).into_iter().enumerate() {
                assert_close(&format!("{name}: m{i}⁻"), incoming[i], expected);
            }
        }
        let expected = case["coefficients"].as_array().expect("coefficients");
        assert_eq!(spline.intervals.len(), expected.len(), "{name}");
        for (i, (hermite, expected)) in spline.intervals.iter().zip(expected).enumerate() {
            for (k, (a, b)) in hermite.a.iter().zip(pairs(expected)).enumerate() {
                assert_close(&format!("{name}: interval {i} a{k}"), *a, b);
            }
        }
    }
}

#[test]
fn arc_lengths_agree_with_scipy_quad() {
    let cases = cases();
    let mut measured = 0;
    for case in cases
        .iter()
        .filter(|case| case["length"] == Value::Bool(true))
    {
        let name = case["name"].as_str().expect("a name");
        let knots = numbers(&case["knots"]);
        let expected = numbers(&case["lengths"]["intervals"]);
        let coefficients = case["coefficients"].as_array().expect("coefficients");
        let mut total = 0.0;
        for (i, (interval, expected)) in coefficients.iter().zip(&expected).enumerate() {
            let a = pairs(interval);
            let hermite = Hermite {
                a: [a[0], a[1], a[2], a[3]],
                h: knots[i + 1] - knots[i],
            };
            let length = hermite.length();
            total += length;
            assert!(
                (length - expected).abs() <= LENGTH_TOLERANCE * expected.max(1.0),
                "{name}: interval {i} has length {length}, quad {expected}"
            );
        }
        let expected_total = number(&case["lengths"]["total"]);
        assert!((total - expected_total).abs() <= LENGTH_TOLERANCE * expected_total.max(1.0));
        measured += 1;
    }
    assert_eq!(measured, FAMILY_CASE_COUNT);
}

fn zigzag() -> Vec<DVec2> {
    vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 3.0),
        DVec2::new(4.0, 2.0),
        DVec2::new(5.0, -1.0),
        DVec2::new(8.0, 1.0),
    ]
}

fn spline_with(
    method: Method,
    closed: bool,
    parametrization: Parametrization,
) -> spline_core::Spline {
    solve(
        &zigzag(),
        &Options {
            closed,
            parametrization,
            method,
        },
    )
    .unwrap()
}

/// Per-knot tensions with continuity and bias 0.
fn tensions(tension: impl Fn(usize) -> f64) -> Vec<TensionContinuityBias> {
    (0..zigzag().len())
        .map(|i| TensionContinuityBias::cardinal(tension(i)))
        .collect()
}

#[test]
fn continuity_and_bias_zero_is_the_cardinal_spline_on_any_knots() {
    for closed in [false, true] {
        for parametrization in [
            Parametrization::Uniform,
            Parametrization::Chordal,
            Parametrization::Centripetal { alpha: 0.5 },
        ] {
            let kb = spline_with(
                Method::KochanekBartels(tensions(|_| 0.3)),
                closed,
                parametrization.clone(),
            );
            let cardinal = spline_with(Method::Cardinal { tension: 0.3 }, closed, parametrization);
            assert_eq!(kb.slopes, cardinal.slopes);
            assert_eq!(kb.incoming_slopes.as_ref(), Some(&cardinal.slopes));
            for (a, b) in kb.intervals.iter().zip(&cardinal.intervals) {
                for k in 0..4 {
                    assert!(a.a[k].abs_diff_eq(b.a[k], 1e-12));
                }
            }
        }
    }
}

#[test]
fn all_parameters_zero_is_catmull_rom() {
    let kb = spline_with(
        Method::KochanekBartels(tensions(|_| 0.0)),
        false,
        Parametrization::Centripetal { alpha: 0.5 },
    );
    let catmull_rom = spline_with(
        Method::Cardinal { tension: 0.0 },
        false,
        Parametrization::Centripetal { alpha: 0.5 },
    );
    assert_eq!(kb.slopes, catmull_rom.slopes);
}

#[test]
fn each_knot_takes_its_own_tension() {
    // Knot 2 at tension 1 has zero slopes; the others are Catmull-Rom's.
    let kb = spline_with(
        Method::KochanekBartels(tensions(|i| if i == 2 { 1.0 } else { 0.0 })),
        false,
        Parametrization::Uniform,
    );
    let catmull_rom = spline_with(
        Method::Cardinal { tension: 0.0 },
        false,
        Parametrization::Uniform,
    );
    assert_eq!(kb.slopes[2], DVec2::ZERO);
    for i in [0, 1, 3, 4] {
        assert_eq!(kb.slopes[i], catmull_rom.slopes[i], "m{i}");
    }
}

#[test]
fn continuity_minus_one_on_uniform_knots_is_the_polyline() {
    // Each interval starts and ends with its own chord Δ_i: P(ū) = P_i + ū Δ_i, so a2 = a3 = 0.
    let shape = TensionContinuityBias {
        tension: 0.0,
        continuity: -1.0,
        bias: 0.0,
    };
    for closed in [false, true] {
        let spline = spline_with(
            Method::KochanekBartels(vec![shape; zigzag().len()]),
            closed,
            Parametrization::Uniform,
        );
        for (i, hermite) in spline.intervals.iter().enumerate() {
            assert!(hermite.a[2].abs_diff_eq(DVec2::ZERO, 1e-12), "interval {i}");
            assert!(hermite.a[3].abs_diff_eq(DVec2::ZERO, 1e-12), "interval {i}");
        }
    }
}

#[test]
fn each_interval_starts_with_its_knots_outgoing_slope_and_ends_with_the_next_knots_incoming_one() {
    let shapes = (0..zigzag().len())
        .map(|i| TensionContinuityBias {
            tension: 0.1 * i as f64,
            continuity: 0.7 - 0.35 * i as f64,
            bias: 0.2 * i as f64 - 0.4,
        })
        .collect();
    for closed in [false, true] {
        let spline = spline_with(
            Method::KochanekBartels(Vec::clone(&shapes)),
            closed,
            Parametrization::Chordal,
        );
        let incoming = spline.incoming_slopes.as_ref().expect("one-sided slopes");
        let n = spline.slopes.len();
        for (i, hermite) in spline.intervals.iter().enumerate() {
            // dP/du at ū = 0 and ū = 1 of the Hermite piece: the defining conditions.
            assert!(hermite
                .evaluate(0.0)
                .first
                .abs_diff_eq(spline.slopes[i], 1e-12));
            assert!(hermite
                .evaluate(1.0)
                .first
                .abs_diff_eq(incoming[(i + 1) % n], 1e-12));
        }
    }
}

#[test]
fn kochanek_bartels_needs_one_finite_shape_per_point() {
    let solved = |parameters| {
        solve(
            &zigzag(),
            &Options {
                closed: false,
                parametrization: Parametrization::Uniform,
                method: Method::KochanekBartels(parameters),
            },
        )
    };
    assert_eq!(
        solved(tensions(|_| 0.0)[..3].to_vec()),
        Err(SplineError::KnotShapeCountMismatch { needed: 5, got: 3 })
    );
    let mut parameters = tensions(|_| 0.0);
    parameters[3].bias = f64::NAN;
    let error = solved(parameters).unwrap_err();
    assert_eq!(error, SplineError::NonFiniteKnotShape { index: 3 });
    assert_eq!(
        error.to_string(),
        "The tension, continuity or bias at knot u3 is not a finite number."
    );
}

fn function(points: &[DVec2], method: Method) -> Result<spline_core::Spline, SplineError> {
    solve(
        points,
        &Options {
            closed: false,
            parametrization: Parametrization::FunctionOfX,
            method,
        },
    )
}

#[test]
fn a_function_y_of_x_has_its_x_as_knots_and_dx_du_one() {
    let points = [
        DVec2::new(-1.0, 2.0),
        DVec2::new(0.5, 0.0),
        DVec2::new(3.0, 1.0),
        DVec2::new(4.0, 5.0),
    ];
    for method in [
        Method::Natural,
        Method::NotAKnot,
        Method::Monotone,
        Method::Akima,
    ] {
        let spline = function(&points, method.clone()).unwrap();
        assert_eq!(spline.knots, vec![-1.0, 0.5, 3.0, 4.0], "{method:?}");
        assert!(
            spline.slopes.iter().all(|slope| slope.x == 1.0),
            "{method:?}"
        );
        // x(ū) = x_i + h_i ū: the curve is the graph of y(x).
        for hermite in &spline.intervals {
            assert_eq!([hermite.a[2].x, hermite.a[3].x], [0.0, 0.0], "{method:?}");
        }
    }
}

#[test]
fn function_mode_names_equal_and_unsorted_x_and_a_closed_curve() {
    let equal = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(1.0, 2.0),
    ];
    let error = function(&equal, Method::Natural).unwrap_err();
    assert_eq!(error, SplineError::EqualX { index: 1, next: 2 });
    assert_eq!(
        error.to_string(),
        "Points P1 and P2 have the same x, so a function y(x) cannot pass through both: move one of them left or right."
    );
    let unsorted = [
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 1.0),
        DVec2::new(1.0, 2.0),
    ];
    assert_eq!(
        function(&unsorted, Method::Akima),
        Err(SplineError::XNotIncreasing { index: 1, next: 2 })
    );
    let closed = solve(
        &unsorted,
        &Options {
            closed: true,
            parametrization: Parametrization::FunctionOfX,
            method: Method::Natural,
        },
    );
    assert_eq!(closed, Err(SplineError::ClosedFunction));
    let parametric = solve(
        &unsorted,
        &Options {
            closed: false,
            parametrization: Parametrization::Chordal,
            method: Method::Monotone,
        },
    );
    assert_eq!(parametric, Err(SplineError::NeedsFunctionMode));
}

#[test]
fn the_monotone_cubic_stays_within_the_data_where_the_natural_spline_overshoots() {
    let step = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0].map(|y| y);
    let points: Vec<DVec2> = step
        .iter()
        .enumerate()
        .map(|(i, &y)| DVec2::new(i as f64, y))
        .collect();
    let within = |spline: &spline_core::Spline| {
        spline
            .samples(64)
            .all(|sample| (-1e-12..=1.0 + 1e-12).contains(&sample.point.value.y))
    };
    assert!(within(&function(&points, Method::Monotone).unwrap()));
    assert!(!within(&function(&points, Method::Natural).unwrap()));
}

#[test]
fn two_points_make_the_line_for_monotone_and_akima() {
    let points = [DVec2::new(0.0, 1.0), DVec2::new(2.0, 5.0)];
    for method in [Method::Monotone, Method::Akima] {
        let spline = function(&points, method).unwrap();
        assert_eq!(spline.slopes, vec![DVec2::new(1.0, 2.0); 2]);
    }
}
