//! Akima slopes (Akima 1970, in the form of SciPy's `Akima1DInterpolator`, method "akima").

use glam::DVec2;

use super::Intervals;

/// The share of the largest weight below which Akima's weights count as zero (SciPy's 1e-9).
const NEGLIGIBLE_WEIGHT: f64 = 1e-9;

/// The slopes of Akima's cubic, per coordinate, on an open curve.
///
/// The secant slopes v_0 .. v_{n-2} are extended by two on each side along straight lines,
/// v_{-1} = 2v_0 - v_1, v_{-2} = 2v_{-1} - v_0 (and the mirror image at the end); then
///   m_i = (|v_{i+1} - v_i| v_{i-1} + |v_{i-1} - v_{i-2}| v_i) / (|v_{i+1} - v_i| + |v_{i-1} - v_{i-2}|),
/// and where both weights are negligible (below 1e-9 of the largest sum of weights of the
/// coordinate) m_i = (v_{i-2} + v_{i+1})/2, as SciPy does. Two points: the line, m_0 = m_1 = v_0.
pub(crate) fn akima_slopes(intervals: &Intervals) -> Vec<DVec2> {
    let secants: Vec<DVec2> = intervals.iter().map(|interval| interval.secant).collect();
    let x = akima_coordinate(&secants.iter().map(|v| v.x).collect::<Vec<_>>());
    let y = akima_coordinate(&secants.iter().map(|v| v.y).collect::<Vec<_>>());
    x.into_iter()
        .zip(y)
        .map(|(x, y)| DVec2::new(x, y))
        .collect()
}

/// Akima's slopes of one coordinate from its secant slopes (at least one).
fn akima_coordinate(secants: &[f64]) -> Vec<f64> {
    let count = secants.len();
    if count == 1 {
        return vec![secants[0]; 2];
    }
    // extended[k + 2] = v_k for k in -2 ..= count + 1.
    let mut extended = Vec::with_capacity(count + 4);
    let (first, second) = (secants[0], secants[1]);
    let before = 2.0 * first - second;
    extended.extend([2.0 * before - first, before]);
    extended.extend_from_slice(secants);
    let (last, second_last) = (secants[count - 1], secants[count - 2]);
    let after = 2.0 * last - second_last;
    extended.extend([after, 2.0 * after - last]);
    let weights: Vec<(f64, f64)> = (0..=count)
        .map(|i| {
            let ahead = (extended[i + 3] - extended[i + 2]).abs();
            let behind = (extended[i + 1] - extended[i]).abs();
            (ahead, behind)
        })
        .collect();
    let largest = weights
        .iter()
        .map(|(ahead, behind)| ahead + behind)
        .fold(f64::NEG_INFINITY, f64::max);
    weights
        .iter()
        .enumerate()
        .map(|(i, &(ahead, behind))| {
            let sum = ahead + behind;
            if sum > NEGLIGIBLE_WEIGHT * largest {
                (ahead * extended[i + 1] + behind * extended[i + 2]) / sum
            } else {
                0.5 * (extended[i + 3] + extended[i])
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_run_of_data_keeps_its_slope_next_to_a_bend() {
        // Akima's defining property: three collinear points fix the slope of the middle one.
        let secants = [1.0, 1.0, 1.0, 5.0, -2.0];
        let slopes = akima_coordinate(&secants);
        assert_eq!(slopes[1], 1.0);
        assert_eq!(slopes[2], 1.0);
    }
}
