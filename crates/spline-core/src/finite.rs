//! Finiteness of whole columns of a result, for the overflow check at the end of a solve.

use glam::DVec2;

/// Whether every number is finite. Without an early exit, so that the loop vectorizes: a solve
/// checks every column of its result.
pub(crate) fn all_finite(values: &[f64]) -> bool {
    values
        .iter()
        .fold(true, |finite, value| finite & value.is_finite())
}

/// Whether both coordinates of every vector are finite (see [`all_finite`]).
pub(crate) fn all_finite_vectors(values: &[DVec2]) -> bool {
    values.iter().fold(true, |finite, value| {
        finite & value.x.is_finite() & value.y.is_finite()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn any_nan_or_infinity_makes_a_column_non_finite() {
        assert!(all_finite(&[]) && all_finite(&[0.0, -1e308, f64::MIN_POSITIVE]));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(!all_finite(&[1.0, bad, 2.0]));
            assert!(!all_finite_vectors(&[DVec2::ONE, DVec2::new(0.0, bad)]));
        }
        assert!(all_finite_vectors(&[DVec2::ONE, DVec2::NEG_ONE]));
    }
}
