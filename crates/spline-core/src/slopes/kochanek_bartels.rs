//! Kochanek–Bartels slopes: tension, continuity and bias at each knot (Kochanek & Bartels 1984).

use glam::DVec2;

use super::{Intervals, OneSidedSlopes};

/// The shape parameters of one knot of a Kochanek–Bartels spline.
///
/// t = tension (the cardinal c: 0 Catmull-Rom, 1 zero slopes), c = continuity (0 a C¹ joint,
/// -1 "box corners", 1 "inverted corners"), b = bias (-1 the tangent follows the next chord, 1 the
/// previous one). All zero: the Catmull-Rom spline.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TensionContinuityBias {
    /// t.
    pub tension: f64,
    /// c.
    pub continuity: f64,
    /// b.
    pub bias: f64,
}

impl TensionContinuityBias {
    /// The cardinal spline's knot: tension c, continuity and bias 0.
    #[must_use]
    pub const fn cardinal(tension: f64) -> Self {
        Self {
            tension,
            continuity: 0.0,
            bias: 0.0,
        }
    }

    /// Whether t, c and b are all finite.
    pub(crate) fn is_finite(&self) -> bool {
        self.tension.is_finite() && self.continuity.is_finite() && self.bias.is_finite()
    }
}

/// The one-sided slopes at every knot, with t, c, b of knot i from `parameters[i]` (one per point).
///
/// Kochanek & Bartels's tangents, in MATH.md's notation with the chords Δ_{i-1}, Δ_i of uniform
/// knots replaced, as for the cardinal spline, by the secant slopes weighted by the opposite
/// interval (w = 1/(h_{i-1} + h_i)):
///   outgoing m_i⁺ = (1-t)[(1+b)(1+c) h_i v_{i-1} + (1-b)(1-c) h_{i-1} v_i] w   (interval i starts with it)
///   incoming m_i⁻ = (1-t)[(1+b)(1-c) h_i v_{i-1} + (1-b)(1+c) h_{i-1} v_i] w   (interval i-1 ends with it)
/// With uniform knots (h = 1) these are the published (1-t)(1±b)(1±c)/2 (P_i - P_{i-1}) + ...; with
/// c = b = 0 both are the cardinal slope (1-t)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i). The ends
/// of an open curve are one-sided as for cardinal: m_0 = (1-t_0) v_0, m_{n-1} = (1-t_{n-1}) v_{n-2}.
/// The caller guarantees one parameter set per point.
pub(crate) fn kochanek_bartels_slopes(
    intervals: &Intervals,
    parameters: &[TensionContinuityBias],
) -> OneSidedSlopes {
    let count = intervals.len();
    let closed = intervals.closed();
    let mut outgoing = Vec::with_capacity(parameters.len());
    let mut incoming = Vec::with_capacity(parameters.len());
    for (knot, shape) in parameters.iter().enumerate() {
        let (left, right) = if closed {
            (Some((knot + count - 1) % count), Some(knot))
        } else {
            (knot.checked_sub(1), (knot < count).then_some(knot))
        };
        let scale = 1.0 - shape.tension;
        let (out, into) = match (
            left.map(|i| intervals.get(i)),
            right.map(|i| intervals.get(i)),
        ) {
            (Some(left), Some(right)) => {
                let (c, b) = (shape.continuity, shape.bias);
                // In the cardinal formula's order, so that c = b = 0 gives its numbers exactly.
                let (back, ahead) = (right.h * left.secant, left.h * right.secant);
                let sum = left.h + right.h;
                (
                    scale * ((1.0 + b) * (1.0 + c) * back + (1.0 - b) * (1.0 - c) * ahead) / sum,
                    scale * ((1.0 + b) * (1.0 - c) * back + (1.0 - b) * (1.0 + c) * ahead) / sum,
                )
            }
            (one, other) => {
                let end = one
                    .or(other)
                    .map_or(DVec2::ZERO, |interval| scale * interval.secant);
                (end, end)
            }
        };
        outgoing.push(out);
        incoming.push(into);
    }
    OneSidedSlopes { outgoing, incoming }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_two_sides_differ_only_when_continuity_is_not_zero() {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(3.0, 1.0),
        ];
        let knots = [0.0, 1.0, 3.0];
        let intervals = Intervals::new(&points, &knots);
        let smooth = TensionContinuityBias {
            tension: 0.2,
            continuity: 0.0,
            bias: 0.5,
        };
        let slopes = kochanek_bartels_slopes(&intervals, &[smooth; 3]);
        assert_eq!(slopes.outgoing, slopes.incoming);
        let kinked = TensionContinuityBias {
            continuity: 0.5,
            ..smooth
        };
        let slopes = kochanek_bartels_slopes(&intervals, &[kinked; 3]);
        assert_ne!(slopes.outgoing[1], slopes.incoming[1]);
        assert_eq!(
            slopes.outgoing[0], slopes.incoming[0],
            "an end is one-sided"
        );
    }
}
