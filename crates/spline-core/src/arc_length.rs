//! Arc length of the cubics ([`Hermite::length`]): L_i = ∫ |P′(u)| du over [u_i, u_{i+1}] = ∫₀¹ |dP/dū| dū, by adaptive
//! Gauss–Legendre quadrature.

use glam::DVec2;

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

/// Newton steps at most when finding ū at a length (each one at least halves the bracket).
const MAX_NEWTON_STEPS: u32 = 60;

impl Hermite {
    /// The length of the interval's curve, ∫₀¹ |a1 + 2 a2 ū + 3 a3 ū²| dū (the same in u or ū:
    /// |dP/du| du = |dP/dū| dū). The 8-point Gauss–Legendre rule, each panel halved until the two
    /// halves agree with the whole to 1e-13 relative; exact for a straight segment at constant
    /// speed, and accurate near a cusp, where the speed is not smooth.
    #[must_use]
    pub fn length(&self) -> f64 {
        self.length_to(1.0)
    }

    /// The length of the curve from ū = 0 to `ubar`, ∫₀^ū |dP/dū| dū, as [`Hermite::length`].
    #[must_use]
    pub fn length_to(&self, ubar: f64) -> f64 {
        let speed = |t: f64| self.speed_in_ubar(t);
        let whole = gauss_legendre(&speed, 0.0, ubar);
        let [_, a1, a2, a3] = self.a;
        let scale = (a1.length() + a2.length() + a3.length()).max(f64::MIN_POSITIVE);
        adaptive(&speed, 0.0, ubar, whole, RELATIVE_TOLERANCE * scale, 0)
    }

    /// The ū in [0, 1] at which the length from ū = 0 is `length` (clamped to the interval's own):
    /// Newton's method on length_to(ū) - length, whose derivative is the speed |dP/dū|, kept in a
    /// bracket that it halves where a step would leave it (at a cusp the speed is 0).
    #[must_use]
    pub fn ubar_at_length(&self, length: f64) -> f64 {
        let total = self.length();
        if length <= 0.0 || total <= 0.0 {
            return 0.0;
        }
        if length >= total {
            return 1.0;
        }
        let (mut low, mut high) = (0.0, 1.0);
        let mut ubar = length / total;
        for _ in 0..MAX_NEWTON_STEPS {
            let error = self.length_to(ubar) - length;
            if error.abs() <= RELATIVE_TOLERANCE * total {
                break;
            }
            if error > 0.0 {
                high = ubar;
            } else {
                low = ubar;
            }
            let step = ubar - error / self.speed_in_ubar(ubar);
            ubar = if step > low && step < high {
                step
            } else {
                0.5 * (low + high)
            };
        }
        ubar
    }

    /// |dP/dū| = |a1 + 2 a2 ū + 3 a3 ū²|.
    fn speed_in_ubar(&self, ubar: f64) -> f64 {
        let [_, a1, a2, a3] = self.a;
        (a1 + ubar * (2.0 * a2 + ubar * 3.0 * a3)).length()
    }
}

/// The points of a curve at `count` + 1 equal steps of its length, s_k = k L / count (k = 0 ..=
/// count): where a point moving along it at constant speed is at equal times (a point moving at
/// constant u is at the knots' equal steps instead). Each found in its interval with
/// [`Hermite::ubar_at_length`]. Empty for no intervals or a `count` of 0.
pub fn points_at_equal_lengths(intervals: &[Hermite], count: usize) -> Vec<DVec2> {
    if intervals.is_empty() || count == 0 {
        return Vec::new();
    }
    let lengths: Vec<f64> = intervals.iter().map(Hermite::length).collect();
    let total: f64 = lengths.iter().sum();
    let mut points = Vec::with_capacity(count + 1);
    let (mut interval, mut before) = (0, 0.0);
    for k in 0..=count {
        let target = total * k as f64 / count as f64;
        while interval + 1 < intervals.len() && before + lengths[interval] < target {
            before += lengths[interval];
            interval += 1;
        }
        let hermite = &intervals[interval];
        points.push(
            hermite
                .evaluate(hermite.ubar_at_length(target - before))
                .value,
        );
    }
    points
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
        // By symmetry half the length is at the cusp.
        assert!((hermite.ubar_at_length(half) - 0.5).abs() < 1e-9);
    }

    #[test]
    fn equal_lengths_are_evenly_spaced_on_a_line_traced_at_two_speeds() {
        // Two intervals of different speeds on a straight line: the points are evenly spaced in
        // space, not in u.
        let slow = Hermite::new(DVec2::ZERO, DVec2::X, DVec2::X, DVec2::X, 1.0);
        let fast = Hermite::new(DVec2::X, DVec2::new(4.0, 0.0), DVec2::X, DVec2::X, 3.0);
        let points = points_at_equal_lengths(&[slow, fast], 8);
        assert_eq!(points.len(), 9);
        for (k, point) in points.iter().enumerate() {
            assert!(
                point.abs_diff_eq(DVec2::new(0.5 * k as f64, 0.0), 1e-9),
                "{k}: {point}"
            );
        }
    }
}
