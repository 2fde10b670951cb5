//! Arc length of the cubics ([`Hermite::length`]): L_i = ∫ |P′(u)| du over [u_i, u_{i+1}] = ∫₀¹ |dP/dū| dū, by adaptive
//! Gauss–Legendre quadrature.

use crate::Hermite;

/// The 8-point Gauss–Legendre nodes on [-1, 1] (positive half; the rule is symmetric) and weights.
const GAUSS_NODES: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
const GAUSS_WEIGHTS: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];

/// A panel's estimate is taken when it and its two halves agree to this share of the length so
/// far (with an absolute floor for curves of length near 0).
const RELATIVE_TOLERANCE: f64 = 1e-13;

/// The deepest a panel is halved: 2^-30 of an interval, far below where |dP/dū| is not smooth
/// (a cusp, where P′ = 0) can matter.
const MAX_DEPTH: u32 = 30;

impl Hermite {
    /// The length of the interval's curve, ∫₀¹ |a1 + 2 a2 ū + 3 a3 ū²| dū (the same in u or ū:
    /// |dP/du| du = |dP/dū| dū). The 8-point Gauss–Legendre rule on [0, 1], each panel halved
    /// until the two halves agree with the whole to 1e-13 relative; exact for a straight segment
    /// at constant speed, and accurate near a cusp, where the speed is not smooth.
    pub fn length(&self) -> f64 {
        let [_, a1, a2, a3] = self.a;
        let speed = |ubar: f64| (a1 + ubar * (2.0 * a2 + ubar * 3.0 * a3)).length();
        let whole = gauss_legendre(&speed, 0.0, 1.0);
        let scale = (a1.length() + a2.length() + a3.length()).max(f64::MIN_POSITIVE);
        adaptive(&speed, 0.0, 1.0, whole, RELATIVE_TOLERANCE * scale, 0)
    }
}

/// ∫ speed over [a, b] by the 8-point Gauss–Legendre rule.
fn gauss_legendre(speed: &impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let (middle, half) = (0.5 * (a + b), 0.5 * (b - a));
    let sum: f64 = GAUSS_NODES
        .iter()
        .zip(GAUSS_WEIGHTS)
        .map(|(&node, weight)| weight * (speed(middle - half * node) + speed(middle + half * node)))
        .sum();
    half * sum
}

/// `whole` (the rule on [a, b]) refined by halving until the halves agree with it to `tolerance`.
fn adaptive(
    speed: &impl Fn(f64) -> f64,
    a: f64,
    b: f64,
    whole: f64,
    tolerance: f64,
    depth: u32,
) -> f64 {
    let middle = 0.5 * (a + b);
    let (left, right) = (
        gauss_legendre(speed, a, middle),
        gauss_legendre(speed, middle, b),
    );
    if depth >= MAX_DEPTH || ((left + right) - whole).abs() <= tolerance {
        return left + right;
    }
    adaptive(speed, a, middle, left, 0.5 * tolerance, depth + 1)
        + adaptive(speed, middle, b, right, 0.5 * tolerance, depth + 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn a_straight_segment_at_constant_speed_has_its_chord_length() {
        let hermite = Hermite::new(
            DVec2::new(1.0, 2.0),
            DVec2::new(4.0, 6.0),
            DVec2::new(1.5, 2.0),
            DVec2::new(1.5, 2.0),
            2.0,
        );
        assert!((hermite.length() - 5.0).abs() < 1e-14);
    }

    #[test]
    fn a_parabola_has_its_closed_form_length() {
        // P(ū) = (ū, ū²): L = ∫₀¹ √(1 + 4ū²) dū = √5/2 + asinh(2)/4.
        let hermite = Hermite {
            a: [DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ZERO],
            h: 1.0,
        };
        let exact = 5.0_f64.sqrt() / 2.0 + 2.0_f64.asinh() / 4.0;
        assert!((hermite.length() - exact).abs() < 1e-14);
    }

    #[test]
    fn a_cusp_where_the_speed_is_zero_is_measured() {
        // P(ū) = ((2ū - 1)², (2ū - 1)³): a cusp at ū = 1/2; each half is the curve (t², t³),
        // t in [0, 1], of length (13√13 - 8)/27.
        let hermite = Hermite {
            a: [
                DVec2::new(1.0, -1.0),
                DVec2::new(-4.0, 6.0),
                DVec2::new(4.0, -12.0),
                DVec2::new(0.0, 8.0),
            ],
            h: 1.0,
        };
        let half = (13.0 * 13.0_f64.sqrt() - 8.0) / 27.0;
        assert!((hermite.length() - 2.0 * half).abs() < 1e-12);
    }
}
