//! Monotone cubic slopes (Fritsch–Carlson, in the form of SciPy's `PchipInterpolator`).

use glam::DVec2;

use super::Intervals;

/// The slopes of the monotone (PCHIP) cubic, per coordinate, on an open curve.
///
/// Interior knots: m_i = 0 where v_{i-1} and v_i differ in sign or either is 0 (a local extremum of
/// the data stays one of the curve), otherwise the weighted harmonic mean
///   m_i = (w_1 + w_2) / (w_1/v_{i-1} + w_2/v_i),  w_1 = 2h_i + h_{i-1},  w_2 = h_i + 2h_{i-1}.
/// Ends: the one-sided three-point estimate d = ((2h_0 + h_1) v_0 - h_0 v_1)/(h_0 + h_1), set to 0
/// if its sign is not v_0's, and to 3 v_0 if v_0 and v_1 differ in sign and |d| > 3|v_0| (and the
/// mirror image at the last knot). Two points: the line, m_0 = m_1 = v_0. Between two points the
/// curve stays between their values, so it never overshoots the data.
pub(crate) fn monotone_slopes(intervals: &Intervals) -> Vec<DVec2> {
    let count = intervals.len();
    let first = intervals.get(0);
    if count == 1 {
        return vec![first.secant; 2];
    }
    let last = intervals.get(count - 1);
    let mut slopes = Vec::with_capacity(count + 1);
    slopes.push(per_coordinate(
        first.secant,
        intervals.get(1).secant,
        |v0, v1| edge_slope(first.h, intervals.get(1).h, v0, v1),
    ));
    let mut previous = first;
    for next in intervals.iter().skip(1) {
        let w1 = 2.0 * next.h + previous.h;
        let w2 = next.h + 2.0 * previous.h;
        slopes.push(per_coordinate(
            previous.secant,
            next.secant,
            |before, after| {
                if before.signum() != after.signum() || before == 0.0 || after == 0.0 {
                    0.0
                } else {
                    (w1 + w2) / (w1 / before + w2 / after)
                }
            },
        ));
        previous = next;
    }
    let before_last = intervals.get(count - 2);
    slopes.push(per_coordinate(last.secant, before_last.secant, |v0, v1| {
        edge_slope(last.h, before_last.h, v0, v1)
    }));
    slopes
}

/// SciPy's end slope for the end interval (h_0, v_0) and its neighbour (h_1, v_1).
fn edge_slope(h0: f64, h1: f64, v0: f64, v1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * v0 - h0 * v1) / (h0 + h1);
    if sign(d) != sign(v0) {
        0.0
    } else if sign(v0) != sign(v1) && d.abs() > 3.0 * v0.abs() {
        3.0 * v0
    } else {
        d
    }
}

/// -1, 0 or 1, as NumPy's `sign` (0 for 0, unlike `f64::signum`).
fn sign(value: f64) -> f64 {
    if value == 0.0 {
        0.0
    } else {
        value.signum()
    }
}

/// `slope` applied to the x and to the y of `a` and `b`.
pub(super) fn per_coordinate(a: DVec2, b: DVec2, slope: impl Fn(f64, f64) -> f64) -> DVec2 {
    DVec2::new(slope(a.x, b.x), slope(a.y, b.y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_local_extremum_of_the_data_gets_a_flat_slope() {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(2.0, 0.0),
        ];
        let knots = [0.0, 1.0, 2.0];
        let slopes = monotone_slopes(&Intervals::new(&points, &knots));
        assert_eq!(slopes[1].y, 0.0);
        assert_eq!(
            slopes[1].x, 1.0,
            "the harmonic mean of equal secants is the secant"
        );
    }
}
