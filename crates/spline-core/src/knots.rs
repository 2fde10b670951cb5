//! Parametrizations: the knots u_i at which the curve passes through the points.

use glam::DVec2;

use crate::SplineError;

/// The exponent α of the centripetal parametrization: steps of |P_{i+1} - P_i|^α with α = 1/2.
pub const DEFAULT_CENTRIPETAL_ALPHA: f64 = 0.5;

/// The fewest points an open curve needs: one interval joins P_0 and P_1.
pub const MIN_POINTS_OPEN: usize = 2;

/// The fewest points a closed curve needs: P_0, P_1, P_2 and the step back to P_0.
pub const MIN_POINTS_CLOSED: usize = 3;

/// The range of the centripetal exponent α: 0 gives uniform steps, 1 chordal ones.
const ALPHA_RANGE: core::ops::RangeInclusive<f64> = 0.0..=1.0;

/// How the knots u_0 = 0 < u_1 < ... are chosen ("the result depends on the parametrization!").
#[derive(Clone, Debug, PartialEq)]
pub enum Parametrization {
    /// u_i = i.
    Uniform,
    /// u_{i+1} = u_i + |P_{i+1} - P_i|.
    Chordal,
    /// u_{i+1} = u_i + |P_{i+1} - P_i|^α, α in [0, 1] (α = 1/2 is the classic centripetal).
    Centripetal {
        /// The exponent α.
        alpha: f64,
    },
    /// Knots given by the user, strictly increasing; n + 1 of them for a closed curve.
    Custom(Vec<f64>),
    /// The function mode y(x): u_i = x_i, so the curve is (u, y(u)); the points go from left to
    /// right, no two with the same x, and the curve is open.
    FunctionOfX,
}

/// The knots u_i for `points` (n of them open, n + 1 closed, where the last step returns to P_0).
///
/// u_0 = 0 and u_{i+1} = u_i + |P_{i+1} - P_i|^α with α = 0 (uniform: u_i = i), α = 1 (chordal)
/// or the given α (centripetal); custom knots are returned as given once they are checked.
///
/// # Errors
/// [`SplineError::TooFewPoints`] below [`MIN_POINTS_OPEN`] ([`MIN_POINTS_CLOSED`] closed) points,
/// [`SplineError::NonFiniteCoordinate`], and the parametrization's own errors:
/// [`SplineError::InvalidAlpha`], [`SplineError::KnotCountMismatch`], [`SplineError::NonFiniteKnot`],
/// [`SplineError::KnotsNotIncreasing`], [`SplineError::CoincidentPoints`] (a zero step under chordal
/// or centripetal knots) and [`SplineError::Overflow`] (a knot beyond the range of f64).
pub fn knots(
    points: &[DVec2],
    closed: bool,
    parametrization: &Parametrization,
) -> Result<Vec<f64>, SplineError> {
    check_point_count(
        points.len(),
        if closed {
            MIN_POINTS_CLOSED
        } else {
            MIN_POINTS_OPEN
        },
    )?;
    check_points_finite(points)?;
    checked_knots(points, closed, parametrization)
}

/// [`SplineError::TooFewPoints`] unless there are at least `needed` points.
pub(crate) fn check_point_count(got: usize, needed: usize) -> Result<(), SplineError> {
    if got < needed {
        Err(SplineError::TooFewPoints { needed, got })
    } else {
        Ok(())
    }
}

/// [`SplineError::NonFiniteCoordinate`] naming the first point with a NaN or infinite coordinate.
pub(crate) fn check_points_finite(points: &[DVec2]) -> Result<(), SplineError> {
    match points.iter().position(|point| !point.is_finite()) {
        Some(index) => Err(SplineError::NonFiniteCoordinate { index }),
        None => Ok(()),
    }
}

/// The knots for points already checked by [`check_point_count`] and [`check_points_finite`];
/// validates the parametrization itself (α, custom knots) and every computed step.
pub(crate) fn checked_knots(
    points: &[DVec2],
    closed: bool,
    parametrization: &Parametrization,
) -> Result<Vec<f64>, SplineError> {
    let mut knots = vec![0.0; knot_count(points.len(), closed)];
    write_checked_knots(points, parametrization, &mut knots)?;
    Ok(knots)
}

/// [`checked_knots`] written into `knots`, whose length is the knot count (n open, n + 1 closed):
/// how a curve solve computes its knots in place, in its own buffer. On an error `knots` holds
/// what was computed before it.
pub(crate) fn write_checked_knots(
    points: &[DVec2],
    parametrization: &Parametrization,
    knots: &mut [f64],
) -> Result<(), SplineError> {
    match parametrization {
        Parametrization::Uniform => {
            for (i, knot) in knots.iter_mut().enumerate() {
                *knot = i as f64;
            }
            Ok(())
        }
        Parametrization::Chordal => accumulated_steps(points, knots, distance),
        Parametrization::Centripetal { alpha } => {
            if !ALPHA_RANGE.contains(alpha) {
                return Err(SplineError::InvalidAlpha);
            }
            accumulated_steps(points, knots, |from, to| distance(from, to).powf(*alpha))
        }
        Parametrization::Custom(custom) => {
            check_custom_knots(custom, knots.len())?;
            knots.copy_from_slice(custom);
            Ok(())
        }
        Parametrization::FunctionOfX => function_knots(points, knots),
    }
}

/// u_i = x_i for the function mode: [`SplineError::ClosedFunction`] for a closed curve (one knot
/// more than points), [`SplineError::EqualX`] for two neighbours with the same x,
/// [`SplineError::XNotIncreasing`] for a point left of the one before it.
fn function_knots(points: &[DVec2], knots: &mut [f64]) -> Result<(), SplineError> {
    if knots.len() > points.len() {
        return Err(SplineError::ClosedFunction);
    }
    for (index, pair) in points.windows(2).enumerate() {
        let next = index + 1;
        if pair[1].x == pair[0].x {
            return Err(SplineError::EqualX { index, next });
        }
        if pair[1].x < pair[0].x {
            return Err(SplineError::XNotIncreasing { index, next });
        }
    }
    for (knot, point) in knots.iter_mut().zip(points) {
        *knot = point.x;
    }
    Ok(())
}

/// n knots for n points on an open curve, n + 1 on a closed one (u_n belongs to P_n = P_0).
pub(crate) fn knot_count(point_count: usize, closed: bool) -> usize {
    point_count + usize::from(closed)
}

/// u_0 = 0, u_{i+1} = u_i + step(P_i, P_{i+1}) into every entry of `knots`, wrapping to P_0 at the
/// end.
///
/// A step that does not increase the knot (coincident points, or a step too small to change u_i
/// in f64) is [`SplineError::CoincidentPoints`]; an infinite knot is [`SplineError::Overflow`].
fn accumulated_steps(
    points: &[DVec2],
    knots: &mut [f64],
    step: impl Fn(DVec2, DVec2) -> f64,
) -> Result<(), SplineError> {
    let mut knot = 0.0;
    knots[0] = knot;
    for index in 0..knots.len() - 1 {
        let next = if index + 1 == points.len() {
            0
        } else {
            index + 1
        };
        let following = knot + step(points[index], points[next]);
        if following.is_infinite() {
            return Err(SplineError::Overflow);
        }
        if following <= knot {
            return Err(SplineError::CoincidentPoints { index, next });
        }
        knot = following;
        knots[index + 1] = knot;
    }
    Ok(())
}

/// |to - from|, without overflow or underflow of the squared length for very large or very small
/// differences (where x² + y² is not a normal f64, it falls back to `hypot`).
fn distance(from: DVec2, to: DVec2) -> f64 {
    let delta = to - from;
    let squared = delta.length_squared();
    if squared.is_normal() {
        squared.sqrt()
    } else {
        delta.x.hypot(delta.y)
    }
}

/// Custom knots: exactly `needed` of them, each finite, u_{i+1} > u_i.
fn check_custom_knots(knots: &[f64], needed: usize) -> Result<(), SplineError> {
    if knots.len() != needed {
        return Err(SplineError::KnotCountMismatch {
            needed,
            got: knots.len(),
        });
    }
    if let Some(index) = knots.iter().position(|knot| !knot.is_finite()) {
        return Err(SplineError::NonFiniteKnot { index });
    }
    match knots.windows(2).position(|pair| pair[1] <= pair[0]) {
        Some(index) => Err(SplineError::KnotsNotIncreasing { index }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<DVec2> {
        vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(3.0, 0.0),
            DVec2::new(3.0, 4.0),
            DVec2::new(0.0, 4.0),
        ]
    }

    #[test]
    fn uniform_knots_are_the_indices() {
        assert_eq!(
            knots(&square(), false, &Parametrization::Uniform),
            Ok(vec![0.0, 1.0, 2.0, 3.0])
        );
        assert_eq!(
            knots(&square(), true, &Parametrization::Uniform),
            Ok(vec![0.0, 1.0, 2.0, 3.0, 4.0])
        );
    }

    #[test]
    fn chordal_knots_add_the_side_lengths_and_close_back_to_the_first_point() {
        assert_eq!(
            knots(&square(), false, &Parametrization::Chordal),
            Ok(vec![0.0, 3.0, 7.0, 10.0])
        );
        assert_eq!(
            knots(&square(), true, &Parametrization::Chordal),
            Ok(vec![0.0, 3.0, 7.0, 10.0, 14.0])
        );
    }

    #[test]
    fn centripetal_knots_add_powers_of_the_side_lengths() {
        let points = [DVec2::ZERO, DVec2::new(4.0, 0.0), DVec2::new(4.0, 9.0)];
        let half = Parametrization::Centripetal {
            alpha: DEFAULT_CENTRIPETAL_ALPHA,
        };
        assert_eq!(knots(&points, false, &half), Ok(vec![0.0, 2.0, 5.0]));
        let zero = Parametrization::Centripetal { alpha: 0.0 };
        assert_eq!(knots(&points, false, &zero), Ok(vec![0.0, 1.0, 2.0]));
        let one = Parametrization::Centripetal { alpha: 1.0 };
        assert_eq!(
            knots(&points, false, &one),
            knots(&points, false, &Parametrization::Chordal)
        );
    }

    #[test]
    fn alpha_outside_zero_to_one_or_not_finite_is_rejected() {
        for alpha in [-0.1, 1.5, f64::NAN, f64::INFINITY] {
            let parametrization = Parametrization::Centripetal { alpha };
            assert_eq!(
                knots(&square(), false, &parametrization),
                Err(SplineError::InvalidAlpha)
            );
        }
    }

    #[test]
    fn coincident_points_are_named_including_the_closing_pair() {
        let mut points = square();
        points[2] = points[1];
        let error = SplineError::CoincidentPoints { index: 1, next: 2 };
        assert_eq!(knots(&points, false, &Parametrization::Chordal), Err(error));
        let closing = [DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ZERO];
        let error = SplineError::CoincidentPoints { index: 3, next: 0 };
        assert_eq!(
            knots(&closing, true, &Parametrization::Centripetal { alpha: 0.5 }),
            Err(error)
        );
        assert!(knots(&closing, true, &Parametrization::Uniform).is_ok());
    }

    #[test]
    fn custom_knots_are_checked_for_count_finiteness_and_order() {
        let custom = |knots: &[f64]| Parametrization::Custom(knots.to_vec());
        let points = square();
        assert_eq!(
            knots(&points, false, &custom(&[0.0, 1.0, 5.0, 6.0])),
            Ok(vec![0.0, 1.0, 5.0, 6.0])
        );
        let mismatch = SplineError::KnotCountMismatch { needed: 5, got: 4 };
        assert_eq!(
            knots(&points, true, &custom(&[0.0, 1.0, 5.0, 6.0])),
            Err(mismatch)
        );
        let non_finite = SplineError::NonFiniteKnot { index: 2 };
        assert_eq!(
            knots(&points, false, &custom(&[0.0, 1.0, f64::NAN, 6.0])),
            Err(non_finite)
        );
        let equal = SplineError::KnotsNotIncreasing { index: 1 };
        assert_eq!(
            knots(&points, false, &custom(&[0.0, 1.0, 1.0, 6.0])),
            Err(equal)
        );
        let decreasing = SplineError::KnotsNotIncreasing { index: 2 };
        assert_eq!(
            knots(&points, false, &custom(&[0.0, 1.0, 5.0, 4.0])),
            Err(decreasing)
        );
    }

    #[test]
    fn huge_and_tiny_steps_neither_overflow_nor_vanish_in_the_squares() {
        let tiny = [DVec2::ZERO, DVec2::new(3e-200, 4e-200)];
        assert_eq!(
            knots(&tiny, false, &Parametrization::Chordal),
            Ok(vec![0.0, 5e-200])
        );
        let huge = [DVec2::ZERO, DVec2::new(3e200, 4e200)];
        let length = knots(&huge, false, &Parametrization::Chordal).unwrap()[1];
        assert!((length - 5e200).abs() <= 1e-15 * 5e200, "{length}");
        let beyond = [DVec2::new(-1e308, 0.0), DVec2::new(1e308, 0.0)];
        assert_eq!(
            knots(&beyond, false, &Parametrization::Chordal),
            Err(SplineError::Overflow)
        );
    }

    #[test]
    fn too_few_or_non_finite_points_are_rejected() {
        let too_few = SplineError::TooFewPoints {
            needed: MIN_POINTS_CLOSED,
            got: 2,
        };
        assert_eq!(
            knots(&square()[..2], true, &Parametrization::Uniform),
            Err(too_few)
        );
        let mut points = square();
        points[3].y = f64::NEG_INFINITY;
        let error = SplineError::NonFiniteCoordinate { index: 3 };
        assert_eq!(knots(&points, false, &Parametrization::Chordal), Err(error));
    }
}
