//! Every case of tests/fixtures/bspline-scipy.json (SciPy's BSpline; see tests/fixtures/README.md):
//! values, first and second derivatives, the basis functions and their derivatives, and de Boor's
//! point, to 1e-12 relative: |a - b| <= 1e-12 * max(1, |b|).

use serde_json::Value;
use spline_bspline::{basis_derivatives, basis_function, find_span, BSpline, DVec2};

const RELATIVE_TOLERANCE: f64 = 1e-12;

/// 2 × 3 knot kinds × 5 degrees.
const CASE_COUNT: usize = 30;

const REFERENCE: &str = include_str!("../../../tests/fixtures/bspline-scipy.json");

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .expect("an array")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect()
}

fn pairs(value: &Value) -> Vec<DVec2> {
    value
        .as_array()
        .expect("an array of pairs")
        .iter()
        .map(|pair| DVec2::new(pair[0].as_f64().unwrap(), pair[1].as_f64().unwrap()))
        .collect()
}

fn assert_close(what: &str, actual: f64, expected: f64) {
    assert!(
        (actual - expected).abs() <= RELATIVE_TOLERANCE * expected.abs().max(1.0),
        "{what}: {actual} differs from SciPy's {expected}"
    );
}

fn assert_close_pair(what: &str, actual: DVec2, expected: DVec2) {
    assert_close(&format!("{what}.x"), actual.x, expected.x);
    assert_close(&format!("{what}.y"), actual.y, expected.y);
}

fn cases() -> Vec<Value> {
    let reference: Value = serde_json::from_str(REFERENCE).expect("the reference file is JSON");
    let cases = reference["cases"]
        .as_array()
        .expect("a list of cases")
        .clone();
    assert_eq!(cases.len(), CASE_COUNT);
    cases
}

fn curve(case: &Value) -> BSpline {
    let weights = (!case["weights"].is_null()).then(|| numbers(&case["weights"]));
    BSpline::new(
        case["degree"].as_u64().unwrap() as usize,
        numbers(&case["knots"]),
        pairs(&case["control"]),
        weights,
    )
    .expect("a valid reference curve")
}

#[test]
fn values_and_derivatives_equal_scipy() {
    for (number, case) in cases().iter().enumerate() {
        let curve = curve(case);
        let (values, first, second) = (
            pairs(&case["values"]),
            pairs(&case["first"]),
            pairs(&case["second"]),
        );
        for (k, &u) in numbers(&case["at"]).iter().enumerate() {
            let point = curve.derivatives(u, 2).expect("u in the domain");
            let what = format!(
                "case {number} ({}, p = {}) at u = {u}",
                case["kind"],
                curve.degree()
            );
            assert_close_pair(&format!("{what}: C"), point.value, values[k]);
            assert_close_pair(&format!("{what}: C'"), point.first, first[k]);
            if curve.degree() >= 2 || curve.is_rational() {
                assert_close_pair(&format!("{what}: C''"), point.second, second[k]);
            }
            assert_close_pair(
                &format!("{what}: de Boor"),
                curve.de_boor(u).unwrap().point,
                values[k],
            );
        }
    }
}

#[test]
fn basis_functions_equal_scipy() {
    for (number, case) in cases().iter().enumerate() {
        let curve = curve(case);
        let p = curve.degree();
        let n = curve.control().len();
        let (basis, basis_first) = (&case["basis"], &case["basis_first"]);
        for (k, &u) in numbers(&case["at"]).iter().enumerate() {
            let span = find_span(curve.knots(), p, n, u);
            let derivatives = basis_derivatives(curve.knots(), p, span, u, 1);
            let expected = numbers(&basis[k]);
            let expected_first = numbers(&basis_first[k]);
            for i in 0..n {
                let what = format!("case {number}: N_{i},{p}({u})");
                let local = (span - p..=span).contains(&i).then(|| i + p - span);
                let (value, slope) =
                    local.map_or((0.0, 0.0), |r| (derivatives[0][r], derivatives[1][r]));
                assert_close(&what, value, expected[i]);
                assert_close(&format!("{what}'"), slope, expected_first[i]);
                assert_close(
                    &format!("{what} by the recursion"),
                    basis_function(curve.knots(), i, p, u),
                    expected[i],
                );
            }
        }
    }
}
