//! The forms of one interval of a held curve ([`HeldCurve::forms`]: Hermite, power and Bézier,
//! with the basis matrices between them), de Casteljau's construction on it
//! ([`HeldCurve::de_casteljau`]), and the Bézier form of a B-spline segment
//! ([`bspline_segment_bezier`]).

use spline_core::{Basis, DeCasteljau, BEZIER_TO_POWER, BSPLINE_TO_BEZIER};
use wasm_bindgen::prelude::wasm_bindgen;

use spline_wasm::{flat_points, to_points};

use crate::HeldCurve;

#[wasm_bindgen]
impl HeldCurve {
    /// The forms of interval `interval` (its power form is its coefficients a0..a3, its Bézier form
    /// B = M_B⁻¹ a), 56 numbers: its Hermite form P_i, P_{i+1}, m_i, m_{i+1} interleaved
    /// ([`spline_core::Hermite::hermite_form`]), then, row by row, M_H(h)
    /// ([`spline_core::hermite_to_power`]), M_HB(h) ([`spline_core::hermite_to_bezier`]) and M_B
    /// ([`BEZIER_TO_POWER`]). Empty beyond the last interval.
    pub fn forms(&self, interval: usize) -> Vec<f64> {
        self.interval(interval).map_or_else(Vec::new, |hermite| {
            let form = hermite.hermite_form();
            let matrices = [
                spline_core::hermite_to_power(hermite.h),
                spline_core::hermite_to_bezier(hermite.h),
                BEZIER_TO_POWER,
            ];
            flat_points(&form.column())
                .chain(matrices.iter().flat_map(flat_matrix))
                .collect()
        })
    }

    /// De Casteljau's construction at `t` on interval `interval`'s Bézier points B0..B3
    /// ([`spline_core::Hermite::bezier`]), 12 numbers: the first level's three points, the second
    /// level's two, and the point B(t) ([`spline_core::de_casteljau`]). Empty beyond the last
    /// interval.
    pub fn de_casteljau(&self, interval: usize, t: f64) -> Vec<f64> {
        self.interval(interval).map_or_else(Vec::new, |hermite| {
            let DeCasteljau {
                first,
                second,
                point,
            } = spline_core::de_casteljau(hermite.bezier(), t);
            flat_points(&first)
                .chain(flat_points(&second))
                .chain([point.x, point.y])
                .collect()
        })
    }
}

/// The Bézier form of one B-spline segment drawn by D_k .. D_{k+3} (interleaved, 8 numbers), 24
/// numbers: M_SB row by row ([`BSPLINE_TO_BEZIER`], the 1/3, 2/3 rule), then B0..B3 = M_SB D
/// interleaved. Empty if fewer than 8 numbers are given.
#[wasm_bindgen]
pub fn bspline_segment_bezier(control: &[f64]) -> Vec<f64> {
    to_points(control)
        .first_chunk::<4>()
        .map_or_else(Vec::new, |control| {
            let bezier = spline_core::apply(&BSPLINE_TO_BEZIER, *control);
            flat_matrix(&BSPLINE_TO_BEZIER)
                .chain(flat_points(&bezier))
                .collect()
        })
}

/// The 16 numbers of `matrix`, row by row.
fn flat_matrix(matrix: &Basis) -> impl Iterator<Item = f64> + '_ {
    matrix.iter().flatten().copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The held curve x(ū) = ū³, y = 0 on u in [2, 4] (a3 = 1, h = 2), made from its two points,
    /// its slopes and its knots with clamped end slopes: x'(u) = 3ū²/h, so m_0 = 0 and m_1 = 3/2.
    fn cube() -> HeldCurve {
        let mut settings = spline_wasm::CurveSettings::new(
            false,
            spline_wasm::ParametrizationCode::Custom,
            spline_wasm::MethodCode::Clamped,
        );
        settings.set_knots(&[2.0, 4.0]);
        settings.set_end_slopes(&[0.0, 0.0, 1.5, 0.0]);
        let solved = spline_wasm::solve(&[0.0, 0.0, 1.0, 0.0], &settings, f64::MAX, false);
        crate::readers::tests::held(&solved.expect("two points solve"))
    }

    #[test]
    fn the_forms_of_one_interval_come_as_the_hermite_form_then_three_matrices() {
        // P_i = 0, P_{i+1} = (1, 0), m_i = 0, m_{i+1} = 3/h = (1.5, 0).
        let forms = cube().forms(0);
        assert_eq!(forms.len(), 8 + 3 * 16);
        assert_eq!(&forms[..8], &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.5, 0.0]);
        // M_H(2)'s second row is (0, 0, h, 0); M_B's last row is (-1, 3, -3, 1).
        assert_eq!(&forms[12..16], &[0.0, 0.0, 2.0, 0.0]);
        assert_eq!(&forms[52..56], &[-1.0, 3.0, -3.0, 1.0]);
        assert!(cube().forms(1).is_empty());
    }

    #[test]
    fn de_casteljau_gives_three_then_two_then_one_point() {
        // x = ū³: B = (0, 0), (0, 0), (0, 0), (1, 0); at t = 1/2 the levels are 0, 0, 1/2; 0, 1/4; 1/8.
        let levels = cube().de_casteljau(0, 0.5);
        assert_eq!(
            levels,
            [0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.25, 0.0, 0.125, 0.0]
        );
        assert!(cube().de_casteljau(1, 0.5).is_empty());
    }

    #[test]
    fn a_bspline_segment_has_the_bezier_points_of_the_one_third_two_thirds_rule() {
        // D = (0,0), (6,0), (6,6), (0,6): B0 = (5, 1), B1 = (6, 2), B2 = (6, 4), B3 = (5, 5).
        let segment = bspline_segment_bezier(&[0.0, 0.0, 6.0, 0.0, 6.0, 6.0, 0.0, 6.0]);
        assert_eq!(segment.len(), 16 + 8);
        let bezier: Vec<f64> = segment[16..]
            .iter()
            .map(|x| (x * 1e9).round() / 1e9)
            .collect();
        assert_eq!(bezier, [5.0, 1.0, 6.0, 2.0, 6.0, 4.0, 5.0, 5.0]);
    }
}
