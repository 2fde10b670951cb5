//! The slopes' error bound against the truth: an exact rational solve of the spline's defining
//! equations (C2 at the interior knots, and for not-a-knot x''' continuous at u_1 and u_{n-2}),
//! from the same f64 points and knots taken as exact numbers.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};
use spline_core::{solve, DVec2, Method, Options, Parametrization, Spline, MAX_TRUSTED_DIGITS};

fn exact(value: f64) -> BigRational {
    BigRational::from_float(value).expect("a finite number")
}

/// The power-form coefficients of one coordinate on an interval in t = (u - u_i)/h:
/// a2 = 3(P1 - P0) - 2h m0 - h m1, a3 = 2(P0 - P1) + h m0 + h m1 (MATH.md's Hermite form).
fn a2_a3(
    p0: &BigRational,
    p1: &BigRational,
    m0: &BigRational,
    m1: &BigRational,
    h: &BigRational,
) -> (BigRational, BigRational) {
    let three = BigRational::from_integer(BigInt::from(3));
    let two = BigRational::from_integer(BigInt::from(2));
    let a2 = &three * (p1 - p0) - &two * h * m0 - h * m1;
    let a3 = &two * (p0 - p1) + h * m0 + h * m1;
    (a2, a3)
}

/// The defining equations of the not-a-knot spline of one coordinate as residuals f(m) = 0:
/// x'' continuous at u_1 .. u_{n-2}, x''' continuous at u_1 and u_{n-2}.
fn not_a_knot_residuals(
    p: &[BigRational],
    u: &[BigRational],
    m: &[BigRational],
) -> Vec<BigRational> {
    let n = p.len();
    let h: Vec<BigRational> = u.windows(2).map(|pair| &pair[1] - &pair[0]).collect();
    let coefficients: Vec<_> = (0..n - 1)
        .map(|i| a2_a3(&p[i], &p[i + 1], &m[i], &m[i + 1], &h[i]))
        .collect();
    let two = BigRational::from_integer(BigInt::from(2));
    let six = BigRational::from_integer(BigInt::from(6));
    // x'' at the end of interval i - 1 and at the start of interval i, x''' on interval i.
    let second_end =
        |i: usize| (&two * &coefficients[i].0 + &six * &coefficients[i].1) / (&h[i] * &h[i]);
    let second_start = |i: usize| &two * &coefficients[i].0 / (&h[i] * &h[i]);
    let third = |i: usize| &six * &coefficients[i].1 / (&h[i] * &h[i] * &h[i]);
    let mut residuals: Vec<BigRational> = (1..n - 1)
        .map(|i| second_end(i - 1) - second_start(i))
        .collect();
    residuals.push(third(0) - third(1));
    residuals.push(third(n - 3) - third(n - 2));
    residuals
}

/// Solves the linear equations f(m) = 0 exactly: f is affine, so column j is f(e_j) - f(0).
fn solve_exactly(p: &[BigRational], u: &[BigRational]) -> Vec<BigRational> {
    let n = p.len();
    let zero = vec![BigRational::zero(); n];
    let offset = not_a_knot_residuals(p, u, &zero);
    let columns: Vec<Vec<BigRational>> = (0..n)
        .map(|j| {
            let mut unit = zero.clone();
            unit[j] = BigRational::from_integer(BigInt::from(1));
            not_a_knot_residuals(p, u, &unit)
                .iter()
                .zip(&offset)
                .map(|(f, f0)| f - f0)
                .collect()
        })
        .collect();
    // Row i: Σ_j columns[j][i] m_j = -offset_i. Gauss-Jordan with exact pivots.
    let mut rows: Vec<Vec<BigRational>> = (0..n)
        .map(|i| {
            let mut row: Vec<BigRational> = (0..n).map(|j| columns[j][i].clone()).collect();
            row.push(-offset[i].clone());
            row
        })
        .collect();
    for column in 0..n {
        let pivot_row = (column..n)
            .find(|&r| !rows[r][column].is_zero())
            .expect("a regular system");
        rows.swap(column, pivot_row);
        let pivot = rows[column][column].clone();
        for entry in rows[column].iter_mut() {
            *entry = &*entry / &pivot;
        }
        for r in 0..n {
            if r != column && !rows[r][column].is_zero() {
                let factor = rows[r][column].clone();
                let pivot_values = rows[column].clone();
                for (entry, value) in rows[r].iter_mut().zip(&pivot_values) {
                    *entry = &*entry - &factor * value;
                }
            }
        }
    }
    rows.into_iter().map(|row| row[n].clone()).collect()
}

/// ‖m - m̂‖∞ / ‖m‖∞ over both coordinates, from the exact slopes.
fn actual_relative_error(points: &[DVec2], knots: &[f64], spline: &Spline) -> f64 {
    let u: Vec<BigRational> = knots.iter().map(|&k| exact(k)).collect();
    let mut largest_error = BigRational::zero();
    let mut largest_slope = BigRational::zero();
    for coordinate in 0..2 {
        let p: Vec<BigRational> = points
            .iter()
            .map(|point| exact(point[coordinate]))
            .collect();
        for (truth, computed) in solve_exactly(&p, &u).iter().zip(&spline.slopes) {
            let error = (truth - exact(computed[coordinate])).abs();
            if error > largest_error {
                largest_error = error;
            }
            if truth.abs() > largest_slope {
                largest_slope = truth.abs();
            }
        }
    }
    (largest_error / largest_slope)
        .to_f64()
        .expect("a representable ratio")
}

fn not_a_knot(points: &[DVec2], knots: &[f64]) -> Spline {
    let options = Options {
        closed: false,
        parametrization: Parametrization::Custom(knots.to_vec()),
        method: Method::NotAKnot,
    };
    solve(points, &options).expect("valid input")
}

fn four_points() -> Vec<DVec2> {
    vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, -1.0),
        DVec2::new(4.0, 1.5),
    ]
}

/// A relative error bound at which no digit is trusted.
const UNTRUSTED_ERROR: f64 = 0.1;
/// How far above the actual error a bound may be (the rounding of the slopes themselves included).
const MAX_PESSIMISM: f64 = 1e5;

#[test]
fn the_bound_holds_and_is_close_for_ill_conditioned_not_a_knot_systems() {
    let points = four_points();
    for exponent in 8..=12 {
        let ratio = 10f64.powi(-exponent);
        for knots in [
            vec![0.0, ratio, 1.0, 2.0],
            vec![0.0, 1.0, 1.0 + ratio, 2.0],
            vec![0.0, 1.0, 2.0, 2.0 + ratio],
        ] {
            let spline = not_a_knot(&points, &knots);
            let system = spline.system.as_ref().unwrap();
            let bound = system.relative_error_bound();
            let actual = actual_relative_error(&points, &knots, &spline);
            // The bound is first order: it holds, and is useful, while it is small; past that the
            // result is simply not to be trusted, which the digits say.
            if bound < UNTRUSTED_ERROR {
                assert!(
                    actual <= bound,
                    "knots {knots:?}: actual error {actual:e} above the bound {bound:e}"
                );
                assert!(
                    bound <= MAX_PESSIMISM * actual.max(f64::EPSILON),
                    "knots {knots:?}: bound {bound:e} far above the actual error {actual:e}"
                );
            } else {
                assert_eq!(system.trusted_digits(), 0, "knots {knots:?}");
                assert!(
                    actual > 1e-3,
                    "knots {knots:?}: actual error {actual:e}, bound {bound:e}"
                );
            }
        }
    }
}

#[test]
fn well_spread_knots_keep_nearly_every_digit() {
    let points = four_points();
    let spline = not_a_knot(&points, &[0.0, 1.0, 2.5, 3.0]);
    let system = spline.system.as_ref().unwrap();
    assert!(
        actual_relative_error(&points, &[0.0, 1.0, 2.5, 3.0], &spline)
            <= system.relative_error_bound()
    );
    assert!(
        system.trusted_digits() >= 13,
        "{} digits",
        system.trusted_digits()
    );
    for (method, closed) in [
        (Method::Natural, false),
        (Method::Natural, true),
        (
            Method::Clamped {
                start: DVec2::X,
                end: DVec2::Y,
            },
            false,
        ),
    ] {
        let options = Options {
            closed,
            parametrization: Parametrization::Chordal,
            method: method.clone(),
        };
        let spline = solve(&points, &options).unwrap();
        let digits = spline.system.as_ref().unwrap().trusted_digits();
        assert!(
            (13..=MAX_TRUSTED_DIGITS).contains(&digits),
            "{method:?} closed {closed}: {digits} digits"
        );
    }
}
