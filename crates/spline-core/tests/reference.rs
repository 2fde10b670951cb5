//! Every case of the course's reference file (tests/fixtures/reference-splines.json, copied from
//! shared/reference/splines.json; see tests/fixtures/README.md) reproduced to 1e-9 relative.

use serde_json::Value;
use spline_core::{solve, DVec2, Method, Options, Parametrization, DEFAULT_CENTRIPETAL_ALPHA};

/// |a - b| <= RELATIVE_TOLERANCE * max(1, |b|), b the reference value.
const RELATIVE_TOLERANCE: f64 = 1e-9;

/// The number of cases in the reference file.
const REFERENCE_CASE_COUNT: usize = 60;

const REFERENCE: &str = include_str!("../../../tests/fixtures/reference-splines.json");

fn number(value: &Value) -> f64 {
    value.as_f64().expect("a number")
}

fn pair(value: &Value) -> DVec2 {
    DVec2::new(number(&value[0]), number(&value[1]))
}

fn pairs(value: &Value) -> Vec<DVec2> {
    value
        .as_array()
        .expect("an array of pairs")
        .iter()
        .map(pair)
        .collect()
}

fn options(case: &Value) -> Options {
    let parametrization = match case["parametrization"]
        .as_str()
        .expect("a parametrization name")
    {
        "uniform" => Parametrization::Uniform,
        "chordal" => Parametrization::Chordal,
        "centripetal" => Parametrization::Centripetal {
            alpha: DEFAULT_CENTRIPETAL_ALPHA,
        },
        other => panic!("unknown parametrization {other}"),
    };
    let method = match case["method"].as_str().expect("a method name") {
        "finite-difference" => Method::FiniteDifference,
        "cardinal" => Method::Cardinal {
            tension: number(&case["tension"]),
        },
        "natural" => Method::Natural,
        "clamped" => Method::Clamped {
            start: pair(&case["end_slopes"][0]),
            end: pair(&case["end_slopes"][1]),
        },
        "not-a-knot" => Method::NotAKnot,
        other => panic!("unknown method {other}"),
    };
    Options {
        closed: case["closed"].as_bool().expect("closed"),
        parametrization,
        method,
    }
}

fn assert_close(what: &str, actual: f64, expected: f64) {
    assert!(
        (actual - expected).abs() <= RELATIVE_TOLERANCE * expected.abs().max(1.0),
        "{what}: {actual} differs from the reference {expected}"
    );
}

fn assert_close_pair(what: &str, actual: DVec2, expected: DVec2) {
    assert_close(&format!("{what}.x"), actual.x, expected.x);
    assert_close(&format!("{what}.y"), actual.y, expected.y);
}

fn cases() -> Vec<Value> {
    let reference: Value = serde_json::from_str(REFERENCE).expect("the reference file is JSON");
    reference["cases"]
        .as_array()
        .expect("a list of cases")
        .clone()
}

#[test]
fn the_reference_file_holds_every_case() {
    assert_eq!(cases().len(), REFERENCE_CASE_COUNT);
}

#[test]
fn every_reference_case_is_reproduced() {
    for case in cases() {
        let name = case["name"].as_str().expect("a name");
        let spline = solve(&pairs(&case["points"]), &options(&case))
            .unwrap_or_else(|error| panic!("{name}: {error}"));

        let knots = case["knots"].as_array().expect("knots");
        assert_eq!(spline.knots.len(), knots.len(), "{name}: knot count");
        for (i, (actual, expected)) in spline.knots.iter().zip(knots).enumerate() {
            assert_close(&format!("{name} u_{i}"), *actual, number(expected));
        }

        let slopes = pairs(&case["slopes"]);
        assert_eq!(spline.slopes.len(), slopes.len(), "{name}: slope count");
        for (i, (actual, expected)) in spline.slopes.iter().zip(&slopes).enumerate() {
            assert_close_pair(&format!("{name} m_{i}"), *actual, *expected);
        }

        let coefficients = case["coefficients"].as_array().expect("coefficients");
        assert_eq!(
            spline.intervals.len(),
            coefficients.len(),
            "{name}: interval count"
        );
        for (i, (hermite, expected)) in spline.intervals.iter().zip(coefficients).enumerate() {
            for (k, (actual, expected)) in hermite.a.iter().zip(pairs(expected)).enumerate() {
                assert_close_pair(&format!("{name} interval {i} a{k}"), *actual, expected);
            }
        }
    }
}
