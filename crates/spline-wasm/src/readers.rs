//! Readers of a solved curve: its points and derivatives ([`evaluate`], [`sample`]), its arc lengths
//! ([`interval_lengths`], [`points_at_equal_lengths`]) and what it looks like ([`describe`],
//! [`overshoots_in_y`]).

use spline_core::{
    Axis, Continuity, DVec2, Description, Hermite, HermitePoint, Sample, Spline, Trend,
    NUMBERS_PER_INTERVAL,
};
use wasm_bindgen::prelude::wasm_bindgen;

/// P, dP/du and d²P/du² (interleaved: six numbers) at `ubar` on the
/// interval whose [`NUMBERS_PER_INTERVAL`] coefficients a0..a3 and two knots u_i, u_{i+1} are given.
///
/// Empty if fewer coefficients or knots are given.
#[wasm_bindgen]
pub fn evaluate(coefficients: &[f64], knots: &[f64], ubar: f64) -> Vec<f64> {
    intervals(coefficients, knots)
        .next()
        .map_or_else(Vec::new, |hermite| {
            let HermitePoint {
                value,
                first,
                second,
            } = hermite.evaluate(ubar);
            vec![value.x, value.y, first.x, first.y, second.x, second.y]
        })
}

/// The length of each interval of the spline given by its coefficients and knots
/// ([`Hermite::length`]: ∫ |P′(u)| du over [u_i, u_{i+1}], adaptive Gauss–Legendre); the curve's
/// length is their sum.
#[wasm_bindgen]
pub fn interval_lengths(coefficients: &[f64], knots: &[f64]) -> Vec<f64> {
    intervals(coefficients, knots)
        .map(|hermite| hermite.length())
        .collect()
}

/// [`spline_core::points_at_equal_lengths`] of the spline given by its coefficients and knots,
/// interleaved: `count` + 1 points at equal steps of its length.
#[wasm_bindgen]
pub fn points_at_equal_lengths(coefficients: &[f64], knots: &[f64], count: usize) -> Vec<f64> {
    let intervals: Vec<Hermite> = intervals(coefficients, knots).collect();
    spline_core::points_at_equal_lengths(&intervals, count)
        .iter()
        .flat_map(|point| point.to_array())
        .collect()
}

/// [`Spline::samples`] of the spline given by its coefficients and knots: `per_interval` samples
/// at ū = k / per_interval on each interval, then the end of the last one (ū = 1).
#[wasm_bindgen]
pub fn sample(coefficients: &[f64], knots: &[f64], per_interval: usize) -> Samples {
    // Sampling reads only the intervals and their knots.
    let spline = Spline {
        knots: knots.to_vec(),
        slopes: Vec::new(),
        incoming_slopes: None,
        intervals: intervals(coefficients, knots).collect(),
        system: None,
    };
    let mut samples = Samples::default();
    for Sample { interval, u, point } in spline.samples(per_interval) {
        samples.u.push(u);
        samples.value.extend([point.value.x, point.value.y]);
        samples.first.extend([point.first.x, point.first.y]);
        samples.second.extend([point.second.x, point.second.y]);
        samples.interval.push(interval as u32);
    }
    samples
}

/// Samples of a spline and its derivatives: u, then P, dP/du and d²P/du² interleaved.
#[wasm_bindgen]
#[derive(Default)]
pub struct Samples {
    u: Vec<f64>,
    value: Vec<f64>,
    first: Vec<f64>,
    second: Vec<f64>,
    interval: Vec<u32>,
}

#[wasm_bindgen]
impl Samples {
    /// The parameter u of each sample.
    pub fn u(&self) -> Vec<f64> {
        self.u.clone()
    }

    /// P(u), interleaved.
    pub fn value(&self) -> Vec<f64> {
        self.value.clone()
    }

    /// dP/du, interleaved.
    pub fn first(&self) -> Vec<f64> {
        self.first.clone()
    }

    /// d²P/du², interleaved.
    pub fn second(&self) -> Vec<f64> {
        self.second.clone()
    }

    /// The interval of each sample.
    pub fn interval(&self) -> Vec<u32> {
        self.interval.clone()
    }
}

/// [`spline_core::describe_intervals`] of the spline given by its coefficients and knots (the
/// last interval joining the first when `closed`), as flat records of numbers (see
/// [`CurveDescription`]); formatting them into sentences is the TypeScript side's work.
#[wasm_bindgen]
pub fn describe(coefficients: &[f64], knots: &[f64], closed: bool) -> CurveDescription {
    let intervals: Vec<Hermite> = intervals(coefficients, knots).collect();
    CurveDescription {
        description: spline_core::describe_intervals(&intervals, closed),
    }
}

/// Where the spline given by its coefficients and knots goes beyond the y of its two points on an
/// interval ([`spline_core::overshoots`] in y, for a function y(x)): per overshoot 5 numbers,
/// interval, ū, x and y of the point furthest beyond, and how far beyond.
#[wasm_bindgen]
pub fn overshoots_in_y(coefficients: &[f64], knots: &[f64]) -> Vec<f64> {
    let intervals: Vec<Hermite> = intervals(coefficients, knots).collect();
    spline_core::overshoots(&intervals, Axis::Y)
        .iter()
        .flat_map(|overshoot| {
            let point = intervals[overshoot.interval].evaluate(overshoot.ubar).value;
            [
                overshoot.interval as f64,
                overshoot.ubar,
                point.x,
                point.y,
                overshoot.beyond,
            ]
        })
        .collect()
}

/// What [`describe`] found. Each getter returns fixed-size records back to back; an axis is 0 for
/// x and 1 for y, a flag 1 or 0.
#[wasm_bindgen]
pub struct CurveDescription {
    description: Description,
}

/// An axis as a number: 0 for x, 1 for y.
fn axis_code(axis: Axis) -> f64 {
    match axis {
        Axis::X => 0.0,
        Axis::Y => 1.0,
    }
}

#[wasm_bindgen]
impl CurveDescription {
    /// Per piece 5 numbers: interval, axis, ū from, ū to, trend (1 rising, -1 falling, 0 constant).
    pub fn pieces(&self) -> Vec<f64> {
        let trend = |trend: Trend| match trend {
            Trend::Rising => 1.0,
            Trend::Falling => -1.0,
            Trend::Constant => 0.0,
        };
        let pieces = &self.description.pieces;
        pieces
            .iter()
            .flat_map(|p| {
                [
                    p.interval as f64,
                    axis_code(p.axis),
                    p.from,
                    p.to,
                    trend(p.trend),
                ]
            })
            .collect()
    }

    /// Per extremum 5 numbers: interval, axis, ū, value, maximum (1) or minimum (0).
    pub fn extrema(&self) -> Vec<f64> {
        let extrema = &self.description.extrema;
        extrema
            .iter()
            .flat_map(|e| {
                let maximum = f64::from(u8::from(e.maximum));
                [
                    e.interval as f64,
                    axis_code(e.axis),
                    e.ubar,
                    e.value,
                    maximum,
                ]
            })
            .collect()
    }

    /// Per inflection point 4 numbers: interval, axis, ū, value.
    pub fn inflections(&self) -> Vec<f64> {
        let inflections = &self.description.inflections;
        inflections
            .iter()
            .flat_map(|i| [i.interval as f64, axis_code(i.axis), i.ubar, i.value])
            .collect()
    }

    /// Per overshoot 5 numbers: interval, axis, ū, value, how far beyond the range of the two points.
    pub fn overshoots(&self) -> Vec<f64> {
        let overshoots = &self.description.overshoots;
        overshoots
            .iter()
            .flat_map(|o| {
                [
                    o.interval as f64,
                    axis_code(o.axis),
                    o.ubar,
                    o.value,
                    o.beyond,
                ]
            })
            .collect()
    }

    /// Per joint 12 numbers: knot, continuity (-1 none, 0 C0, 1 C1, 2 C2), d²P/du² from the left
    /// (x, y) and from the right, and the jumps (left minus right) of d²P/du², dP/du and P.
    pub fn joints(&self) -> Vec<f64> {
        let order = |continuity: Continuity| match continuity {
            Continuity::None => -1.0,
            Continuity::C0 => 0.0,
            Continuity::C1 => 1.0,
            Continuity::C2 => 2.0,
        };
        let joints = &self.description.joints;
        joints
            .iter()
            .flat_map(|j| {
                let vectors = [
                    j.second_left,
                    j.second_right,
                    j.second_jump,
                    j.first_jump,
                    j.value_jump,
                ];
                [j.knot as f64, order(j.continuity)]
                    .into_iter()
                    .chain(vectors.into_iter().flat_map(|v| [v.x, v.y]))
            })
            .collect()
    }

    /// Per cusp 4 numbers: interval, ū, x, y.
    pub fn cusps(&self) -> Vec<f64> {
        let cusps = &self.description.cusps;
        cusps
            .iter()
            .flat_map(|c| [c.interval as f64, c.ubar, c.point.x, c.point.y])
            .collect()
    }

    /// Whether the curve crosses itself more often than [`CurveDescription::crossings`] lists.
    pub fn more_crossings(&self) -> bool {
        self.description.more_crossings
    }

    /// Per crossing 6 numbers: the first interval and its ū, the second and its ū, x, y.
    pub fn crossings(&self) -> Vec<f64> {
        let crossings = &self.description.crossings;
        crossings
            .iter()
            .flat_map(|c| {
                [
                    c.first_interval as f64,
                    c.first_ubar,
                    c.second_interval as f64,
                    c.second_ubar,
                    c.point.x,
                    c.point.y,
                ]
            })
            .collect()
    }
}

/// The intervals described by flat coefficients ([`NUMBERS_PER_INTERVAL`] each) and the knots
/// u_0, u_1, ... that bound them (h_i = u_{i+1} - u_i), as many as both cover.
pub(crate) fn intervals<'a>(
    coefficients: &'a [f64],
    knots: &'a [f64],
) -> impl Iterator<Item = Hermite> + 'a {
    coefficients
        .chunks_exact(NUMBERS_PER_INTERVAL)
        .zip(knots.windows(2))
        .map(|(numbers, bounds)| Hermite {
            a: [
                DVec2::new(numbers[0], numbers[1]),
                DVec2::new(numbers[2], numbers[3]),
                DVec2::new(numbers[4], numbers[5]),
                DVec2::new(numbers[6], numbers[7]),
            ],
            h: bounds[1] - bounds[0],
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::tests::part;
    use crate::{solve, MethodCode, ParametrizationCode, Part};

    #[test]
    fn evaluate_and_sample_read_the_coefficients_they_are_given() {
        // x(ū) = ū³ on u in [2, 4]: a3 = 1, h = 2.
        let coefficients = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let knots = [2.0, 4.0];
        assert_eq!(
            evaluate(&coefficients, &knots, 0.5),
            [0.125, 0.0, 0.75 / 2.0, 0.0, 3.0 / 4.0, 0.0]
        );
        assert!(evaluate(&coefficients[..4], &knots, 0.5).is_empty());
        let samples = sample(&coefficients, &knots, 2);
        assert_eq!(samples.u(), [2.0, 3.0, 4.0]);
        assert_eq!(samples.value(), [0.0, 0.0, 0.125, 0.0, 1.0, 0.0]);
        assert_eq!(samples.interval(), [0, 0, 0]);
    }

    #[test]
    fn a_description_comes_as_records_of_fixed_size() {
        // Zigzag (tension 1) through (0,0), (2,2), (2,0), (0,2): segments 0 and 2 cross at (1, 1).
        let points = [0.0, 0.0, 2.0, 2.0, 2.0, 0.0, 0.0, 2.0];
        let result = solve(
            &points,
            false,
            ParametrizationCode::Uniform,
            None,
            &[],
            MethodCode::Cardinal,
            Some(1.0),
            &[],
            &[],
            true,
        )
        .expect("a valid curve");
        let (knots, coefficients) = (
            part(&result, Part::Knots),
            part(&result, Part::Coefficients),
        );
        let description = describe(&coefficients, &knots, false);
        assert_eq!(description.joints().len(), 2 * 12);
        assert_eq!(description.pieces().len() % 5, 0);
        let crossings = description.crossings();
        assert_eq!(crossings.len(), 6);
        assert_eq!((crossings[0], crossings[2]), (0.0, 2.0));
        assert!((crossings[4] - 1.0).abs() < 1e-6 && (crossings[5] - 1.0).abs() < 1e-6);
    }
}
