//! Finite differences: the plain average of the two secant slopes at each knot.

use glam::DVec2;

use super::{local_slopes, Intervals};

/// m_i = (x_{i+1} - x_i)/(2 h_i) + (x_i - x_{i-1})/(2 h_{i-1}) = (v_{i-1} + v_i)/2, one-sided at the
/// ends of an open curve: m_0 = v_0 = (x_1 - x_0)/h_0, m_{n-1} = v_{n-2}; wrapped when closed.
pub(crate) fn finite_difference_slopes(intervals: &Intervals) -> Vec<DVec2> {
    local_slopes(
        intervals,
        |left, right| (left.secant + right.secant) / 2.0,
        |secant| secant,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slopes_average_the_neighbouring_secants_and_are_one_sided_at_the_ends() {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(3.0, 2.0),
        ];
        let knots = [0.0, 1.0, 3.0];
        let slopes = finite_difference_slopes(&Intervals::new(&points, &knots));
        // v_0 = (1, 2), v_1 = (2, 0) / 2 = (1, 0).
        assert_eq!(
            slopes,
            vec![
                DVec2::new(1.0, 2.0),
                DVec2::new(1.0, 1.0),
                DVec2::new(1.0, 0.0)
            ]
        );
    }

    #[test]
    fn closed_slopes_wrap_around() {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 2.0),
        ];
        let knots = [0.0, 1.0, 2.0, 3.0];
        let slopes = finite_difference_slopes(&Intervals::new(&points, &knots));
        // v_0 = (2, 0), v_1 = (0, 2), v_2 = (-2, -2).
        assert_eq!(
            slopes,
            vec![
                DVec2::new(0.0, -1.0),
                DVec2::new(1.0, 1.0),
                DVec2::new(-1.0, 0.0)
            ]
        );
    }
}
