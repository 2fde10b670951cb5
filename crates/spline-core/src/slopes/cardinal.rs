//! Cardinal splines: (1 - c) times the (non-uniform) Catmull-Rom tangent.

use glam::DVec2;

use super::{local_slopes, Intervals};

/// m_i = (1 - c) (h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i): the secant slopes weighted by the
/// opposite interval, scaled by 1 - c; one-sided at the ends of an open curve, m_0 = (1 - c) v_0 and
/// m_{n-1} = (1 - c) v_{n-2}; wrapped when closed. With uniform knots this is the notes'
/// m_i = (1 - c)(x_{i+1} - x_{i-1})/2, m_0 = (1 - c)(x_1 - x_0), m_{n-1} = (1 - c)(x_{n-1} - x_{n-2}).
pub(crate) fn cardinal_slopes(intervals: &Intervals, tension: f64) -> Vec<DVec2> {
    let scale = 1.0 - tension;
    local_slopes(
        intervals,
        |left, right| scale * (right.h * left.secant + left.h * right.secant) / (left.h + right.h),
        |secant| scale * secant,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_uniform_tangent_weights_each_secant_by_the_opposite_interval() {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 3.0),
        ];
        let knots = [0.0, 1.0, 4.0];
        let slopes = cardinal_slopes(&Intervals::new(&points, &knots), 0.5);
        // v_0 = (1, 0), v_1 = (0, 1), h_0 = 1, h_1 = 3: (3 v_0 + 1 v_1)/4 = (0.75, 0.25).
        assert_eq!(
            slopes,
            vec![
                DVec2::new(0.5, 0.0),
                DVec2::new(0.375, 0.125),
                DVec2::new(0.0, 0.5)
            ]
        );
    }

    #[test]
    fn tension_one_gives_zero_slopes() {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 5.0),
            DVec2::new(-3.0, 3.0),
        ];
        let knots = [0.0, 1.0, 2.0, 3.0];
        let slopes = cardinal_slopes(&Intervals::new(&points, &knots), 1.0);
        assert!(slopes.iter().all(|slope| *slope == DVec2::ZERO));
    }
}
