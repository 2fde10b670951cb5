//! Readers of a solved curve held in this module ([`HeldCurve`]: its knots and coefficients, copied
//! in from the first screen's module once per curve): its samples ([`HeldCurve::sample`]), its arc
//! lengths ([`HeldCurve::interval_lengths`], [`HeldCurve::points_at_equal_lengths`]) and what it
//! looks like ([`HeldCurve::describe`], [`HeldCurve::overshoots_in_y`]). P, P', P'' at one ū is
//! the first screen's (`SolveResult::evaluate` in spline-wasm). Beside them, the error bound of a
//! C2 solve's slopes ([`trusted_digits`]), which the first screen's solve does not compute.

use spline_core::{
    Axis, Continuity, Description, Hermite, Sample, Spline, Trend, NUMBERS_PER_INTERVAL,
};
use spline_wasm::{hermite_of, interleaved, to_points, CurveSettings};
use wasm_bindgen::prelude::wasm_bindgen;

/// The significant digits of a C2 solve's slopes that the core's forward error bound guarantees
/// ([`spline_core::trusted_digits`]), for the curve solved through `points` (interleaved) with
/// `settings`, whose result had `knots` and `slopes` (interleaved); none for the local methods and
/// for numbers that are not one solve's. Asked for only by what shows the bound (the accuracy
/// warning), so that a solve does not pay for it.
#[wasm_bindgen]
pub fn trusted_digits(
    points: &[f64],
    knots: &[f64],
    slopes: &[f64],
    settings: &CurveSettings,
) -> Option<u32> {
    let options = settings.options().ok()?;
    spline_core::trusted_digits(to_points(points), knots, to_points(slopes), &options)
}

/// A solved curve as the readers below the first screen read it: the knots u_i and a0..a3 of each
/// interval (interleaved, [`NUMBERS_PER_INTERVAL`] numbers each), as a solve's result lays them
/// out, and whether its last interval joins the last point to the first.
#[wasm_bindgen]
pub struct HeldCurve {
    knots: Vec<f64>,
    coefficients: Vec<f64>,
    closed: bool,
}

#[wasm_bindgen]
impl HeldCurve {
    /// The curve of `knots` and `coefficients` (copied); an interval without its two knots or its
    /// eight numbers is left out.
    #[wasm_bindgen(constructor)]
    pub fn new(knots: &[f64], coefficients: &[f64], closed: bool) -> HeldCurve {
        HeldCurve {
            knots: knots.to_vec(),
            coefficients: coefficients.to_vec(),
            closed,
        }
    }

    /// The length of intervals `from` to `to` - 1, as many as there are ([`Hermite::length`]:
    /// ∫ |P′(u)| du over [u_i, u_{i+1}], adaptive Gauss–Legendre); the curve's length is the sum
    /// over all of them.
    pub fn interval_lengths(&self, from: usize, to: usize) -> Vec<f64> {
        self.intervals()
            .take(to)
            .skip(from)
            .map(|hermite| hermite.length())
            .collect()
    }

    /// [`spline_core::points_at_equal_lengths`], interleaved: `count` + 1 points at equal steps of
    /// the curve's length.
    pub fn points_at_equal_lengths(&self, count: usize) -> Vec<f64> {
        let intervals: Vec<Hermite> = self.intervals().collect();
        interleaved(&spline_core::points_at_equal_lengths(&intervals, count))
    }

    /// [`Spline::samples`]: `per_interval` samples at ū = k / per_interval on each interval, then
    /// the end of the last one (ū = 1).
    pub fn sample(&self, per_interval: usize) -> Samples {
        // Sampling reads only the intervals and their knots.
        let spline = Spline {
            knots: self.knots.clone(),
            slopes: Vec::new(),
            incoming_slopes: None,
            intervals: self.intervals().collect(),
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

    /// [`spline_core::describe_intervals`] of the curve (its last interval joining the first when it
    /// is closed), as flat records of numbers (see [`CurveDescription`]); formatting them into
    /// sentences is the TypeScript side's work.
    pub fn describe(&self) -> CurveDescription {
        let intervals: Vec<Hermite> = self.intervals().collect();
        CurveDescription {
            description: spline_core::describe_intervals(&intervals, self.closed),
        }
    }

    /// Where the curve goes beyond the y of its two points on an interval
    /// ([`spline_core::overshoots`] in y, for a function y(x)): per overshoot 5 numbers, interval,
    /// ū, x and y of the point furthest beyond, and how far beyond.
    pub fn overshoots_in_y(&self) -> Vec<f64> {
        let intervals: Vec<Hermite> = self.intervals().collect();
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
}

impl HeldCurve {
    /// Each interval's cubic, read in place from its coefficients and knots ([`hermite_of`]).
    pub(crate) fn intervals(&self) -> impl ExactSizeIterator<Item = Hermite> + '_ {
        self.coefficients
            .chunks_exact(NUMBERS_PER_INTERVAL)
            .zip(self.knots.windows(2))
            .map(|(numbers, bounds)| hermite_of(numbers, bounds))
    }

    /// Interval `index`'s cubic (none beyond the last).
    pub(crate) fn interval(&self, index: usize) -> Option<Hermite> {
        let numbers = self
            .coefficients
            .chunks_exact(NUMBERS_PER_INTERVAL)
            .nth(index)?;
        let bounds = self.knots.get(index..index + 2)?;
        Some(hermite_of(numbers, bounds))
    }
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

/// What [`SolveResult::describe`] found. Each getter returns fixed-size records back to back; an axis is 0 for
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

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use spline_wasm::{solve, MethodCode, ParametrizationCode, SolveResult};

    /// The settings of an open curve on uniform knots with `method`'s slopes (and `tension`).
    fn uniform(method: MethodCode, tension: Option<f64>) -> CurveSettings {
        let mut settings = CurveSettings::new(false, ParametrizationCode::Uniform, method);
        if let Some(tension) = tension {
            settings.set_tension(tension);
        }
        settings
    }

    /// The curve through `points` (interleaved) with `method`'s slopes on uniform knots, held here.
    fn solved(points: &[f64], method: MethodCode, tension: Option<f64>) -> HeldCurve {
        let result = solve(points, &uniform(method, tension), f64::MAX, false);
        held(&result.expect("a valid curve"))
    }

    #[test]
    fn the_error_bound_is_computed_apart_for_the_c2_methods_only() {
        let points = [0.0, 0.0, 1.0, 2.0, 3.0, 1.0, 4.0, 1.5];
        let natural = uniform(MethodCode::Natural, None);
        let options = natural.options().expect("no end slopes needed");
        let spline = spline_core::solve(to_points(&points), &options).expect("four points solve");
        let (knots, slopes) = (&spline.knots, interleaved(&spline.slopes));
        // Natural rows are strictly diagonally dominant: nearly every digit is good.
        let digits = trusted_digits(&points, knots, &slopes, &natural);
        assert_eq!(digits, spline.system.map(|system| system.trusted_digits()));
        assert!(digits.is_some_and(|digits| digits >= 13), "{digits:?}");
        let cardinal = uniform(MethodCode::Cardinal, None);
        assert_eq!(trusted_digits(&points, knots, &slopes, &cardinal), None);
        assert_eq!(
            trusted_digits(&points, &knots[..2], &slopes, &natural),
            None
        );
    }

    /// `result` copied into this module, as the page does.
    pub(crate) fn held(result: &SolveResult) -> HeldCurve {
        HeldCurve::new(result.knots(), result.coefficients(), result.closed())
    }

    /// Whether `numbers` are `expected` to within rounding.
    fn close_to(numbers: &[f64], expected: &[f64]) -> bool {
        numbers.len() == expected.len()
            && numbers
                .iter()
                .zip(expected)
                .all(|(a, b)| (a - b).abs() < 1e-12)
    }

    #[test]
    fn sample_and_lengths_read_the_held_intervals() {
        // Finite differences through (0, 0), (1, 0), (2, 0) on uniform knots: x(u) = u, y(u) = 0.
        let points = [0.0, 0.0, 1.0, 0.0, 2.0, 0.0];
        let result = solved(&points, MethodCode::FiniteDifference, None);
        let samples = result.sample(2);
        assert!(close_to(&samples.u(), &[0.0, 0.5, 1.0, 1.5, 2.0]));
        assert_eq!(samples.interval(), [0, 0, 1, 1, 1]);
        assert!(close_to(&samples.value()[2..4], &[0.5, 0.0]));
        assert!(close_to(&result.interval_lengths(0, 2), &[1.0, 1.0]));
        assert!(close_to(&result.interval_lengths(1, 9), &[1.0]));
        assert!(result.interval_lengths(2, 1).is_empty());
        assert!(close_to(
            &result.points_at_equal_lengths(4)[2..4],
            &[0.5, 0.0]
        ));
    }

    #[test]
    fn a_description_comes_as_records_of_fixed_size() {
        // Zigzag (tension 1) through (0,0), (2,2), (2,0), (0,2): segments 0 and 2 cross at (1, 1).
        let points = [0.0, 0.0, 2.0, 2.0, 2.0, 0.0, 0.0, 2.0];
        let description = solved(&points, MethodCode::Cardinal, Some(1.0)).describe();
        assert_eq!(description.joints().len(), 2 * 12);
        assert_eq!(description.pieces().len() % 5, 0);
        let crossings = description.crossings();
        assert_eq!(crossings.len(), 6);
        assert_eq!((crossings[0], crossings[2]), (0.0, 2.0));
        assert!((crossings[4] - 1.0).abs() < 1e-6 && (crossings[5] - 1.0).abs() < 1e-6);
    }

    #[test]
    fn a_function_that_overshoots_is_found_at_its_furthest_point() {
        // Catmull-Rom through (0, 0), (1, 0), (2, 1), (3, 1): interval 0 dips below y = 0.
        let points = [0.0, 0.0, 1.0, 0.0, 2.0, 1.0, 3.0, 1.0];
        let records = solved(&points, MethodCode::Cardinal, Some(0.0)).overshoots_in_y();
        assert_eq!(records.len() % 5, 0);
        assert_eq!(records[0], 0.0);
        assert!(records[4] > 0.0 && records[3] < 0.0);
    }
}
