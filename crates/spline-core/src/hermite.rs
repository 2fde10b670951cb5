//! One interval in the course's local cubic Hermite form.

use glam::DVec2;

/// Interval i as `x_[i](ū)` = a0 + a1 ū + a2 ū² + a3 ū³ for ū = (u - u_i)/h_i in [0, 1], per coordinate:
/// a0 = P_i, a1 = m_i h_i, a2 = 3(P_{i+1} - P_i) - 2 m_i h_i - m_{i+1} h_i,
/// a3 = 2(P_i - P_{i+1}) + m_i h_i + m_{i+1} h_i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hermite {
    /// [a0, a1, a2, a3], each an (x, y) pair.
    pub a: [DVec2; 4],
    /// h_i = u_{i+1} - u_i.
    pub h: f64,
}

/// The curve and its first two derivatives with respect to u at one parameter value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HermitePoint {
    /// P(u).
    pub value: DVec2,
    /// dP/du = (a1 + 2 a2 ū + 3 a3 ū²) / h.
    pub first: DVec2,
    /// d²P/du² = (2 a2 + 6 a3 ū) / h².
    pub second: DVec2,
}

impl Hermite {
    /// The interval from P_i = `start` to P_{i+1} = `end` with slopes m_i = `start_slope`,
    /// m_{i+1} = `end_slope` (dP/du) and length h = h_i in u:
    /// a0 = P_i, a1 = m_i h, a2 = 3(P_{i+1} - P_i) - 2 m_i h - m_{i+1} h, a3 = 2(P_i - P_{i+1}) + m_i h + m_{i+1} h.
    #[inline]
    #[must_use]
    pub fn new(start: DVec2, end: DVec2, start_slope: DVec2, end_slope: DVec2, h: f64) -> Self {
        let delta = end - start;
        let (start_tangent, end_tangent) = (start_slope * h, end_slope * h);
        let a2 = 3.0 * delta - 2.0 * start_tangent - end_tangent;
        let a3 = -2.0 * delta + start_tangent + end_tangent;
        Self {
            a: [start, start_tangent, a2, a3],
            h,
        }
    }

    /// P, dP/du and d²P/du² at ū (ū in [0, 1] on the interval; other values extrapolate the cubic):
    /// P = a0 + a1 ū + a2 ū² + a3 ū³, dP/du = (a1 + 2 a2 ū + 3 a3 ū²)/h, d²P/du² = (2 a2 + 6 a3 ū)/h².
    #[must_use]
    pub fn evaluate(&self, ubar: f64) -> HermitePoint {
        let [a0, a1, a2, a3] = self.a;
        HermitePoint {
            value: a0 + ubar * (a1 + ubar * (a2 + ubar * a3)),
            first: (a1 + ubar * (2.0 * a2 + ubar * 3.0 * a3)) / self.h,
            // Divided by h twice rather than by h², which underflows for h below 1e-154.
            second: (2.0 * a2 + 6.0 * ubar * a3) / self.h / self.h,
        }
    }

    /// The exact cubic Bézier of the interval, for drawing: B0 = P_i, B1 = P_i + h m_i/3,
    /// B2 = P_{i+1} - h m_{i+1}/3, B3 = P_{i+1}; from the coefficients B1 = a0 + a1/3,
    /// B2 = a0 + (2 a1 + a2)/3 and B3 = a0 + a1 + a2 + a3.
    #[must_use]
    pub fn bezier(&self) -> [DVec2; 4] {
        let [a0, a1, a2, a3] = self.a;
        [
            a0,
            a0 + a1 / 3.0,
            a0 + (2.0 * a1 + a2) / 3.0,
            a0 + a1 + a2 + a3,
        ]
    }

    /// Whether this interval can be drawn and evaluated without overflow: h, the coefficients, the
    /// Bézier points and P, dP/du, d²P/du² at every ū in [0, 1] are finite. Checked through bounds of
    /// every intermediate value: 2 Σ|a_k| for P and the Bézier points, 6 (|a1| + |a2| + |a3|) for the
    /// derivatives' numerators, and that bound / h², which is at least the bound / h when h < 1
    /// (compared as bound <= f64::MAX h h, which needs no division). The bounds add x and y rather
    /// than take the larger, so that a NaN in either is not dropped.
    #[inline]
    pub(crate) fn is_finite_on_the_interval(&self) -> bool {
        let [a0, a1, a2, a3] = self.a.map(DVec2::abs);
        let values = 2.0 * (a0 + a1 + a2 + a3).element_sum();
        let numerators = 6.0 * (a1 + a2 + a3).element_sum();
        let h = self.h;
        // `&`, not `&&`: no branches, as the check runs over every interval.
        h.is_finite()
            & values.is_finite()
            & numerators.is_finite()
            & (numerators <= f64::MAX * h * h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOLERANCE: f64 = 1e-12;

    fn interval() -> (DVec2, DVec2, DVec2, DVec2, f64) {
        (
            DVec2::new(1.0, -2.0),
            DVec2::new(4.0, 3.0),
            DVec2::new(0.5, 2.0),
            DVec2::new(-1.0, 0.25),
            2.5,
        )
    }

    #[test]
    fn coefficients_interpolate_the_ends_and_their_slopes() {
        let (start, end, start_slope, end_slope, h) = interval();
        let hermite = Hermite::new(start, end, start_slope, end_slope, h);
        let at_start = hermite.evaluate(0.0);
        let at_end = hermite.evaluate(1.0);
        assert!(at_start.value.abs_diff_eq(start, TOLERANCE));
        assert!(at_end.value.abs_diff_eq(end, TOLERANCE));
        assert!(at_start.first.abs_diff_eq(start_slope, TOLERANCE));
        assert!(at_end.first.abs_diff_eq(end_slope, TOLERANCE));
    }

    #[test]
    fn derivatives_match_finite_differences_of_the_value_in_u() {
        let (start, end, start_slope, end_slope, h) = interval();
        let hermite = Hermite::new(start, end, start_slope, end_slope, h);
        let (ubar, step) = (0.3, 1e-5);
        let value = |ubar: f64| hermite.evaluate(ubar).value;
        let first = |ubar: f64| hermite.evaluate(ubar).first;
        // d/du = (1/h) d/dū.
        let numeric_first = (value(ubar + step) - value(ubar - step)) / (2.0 * step * h);
        let numeric_second = (first(ubar + step) - first(ubar - step)) / (2.0 * step * h);
        assert!(hermite
            .evaluate(ubar)
            .first
            .abs_diff_eq(numeric_first, 1e-8));
        assert!(hermite
            .evaluate(ubar)
            .second
            .abs_diff_eq(numeric_second, 1e-8));
    }

    #[test]
    fn bezier_control_points_lie_a_third_of_the_tangents_inside() {
        let (start, end, start_slope, end_slope, h) = interval();
        let [b0, b1, b2, b3] = Hermite::new(start, end, start_slope, end_slope, h).bezier();
        assert!(b0.abs_diff_eq(start, TOLERANCE));
        assert!(b1.abs_diff_eq(start + h * start_slope / 3.0, TOLERANCE));
        assert!(b2.abs_diff_eq(end - h * end_slope / 3.0, TOLERANCE));
        assert!(b3.abs_diff_eq(end, TOLERANCE));
    }

    #[test]
    fn a_nan_or_infinite_coefficient_in_either_coordinate_is_not_finite() {
        let (start, end, start_slope, end_slope, h) = interval();
        let finite = Hermite::new(start, end, start_slope, end_slope, h);
        assert!(finite.is_finite_on_the_interval());
        for bad in [f64::NAN, f64::INFINITY] {
            for k in 0..4 {
                let mut hermite = finite;
                hermite.a[k].x = bad;
                assert!(!hermite.is_finite_on_the_interval(), "a{k}.x = {bad}");
            }
        }
        let steep = Hermite {
            h: 1e-160,
            ..finite
        };
        assert!(
            !steep.is_finite_on_the_interval(),
            "d²P/du² overflows for a tiny h"
        );
    }

    #[test]
    fn bezier_and_power_forms_agree_inside_the_interval() {
        let (start, end, start_slope, end_slope, h) = interval();
        let hermite = Hermite::new(start, end, start_slope, end_slope, h);
        let [b0, b1, b2, b3] = hermite.bezier();
        let t = 0.7;
        let s = 1.0 - t;
        let bernstein =
            s * s * s * b0 + 3.0 * s * s * t * b1 + 3.0 * s * t * t * b2 + t * t * t * b3;
        assert!(hermite.evaluate(t).value.abs_diff_eq(bernstein, TOLERANCE));
    }
}
