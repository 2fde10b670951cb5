//! The thin WebAssembly layer over `spline-core`: one [`solve`] call per curve over flat arrays.
//!
//! Points, slopes and right-hand sides cross the boundary interleaved (x0, y0, x1, y1, ...); a
//! solved spline comes back as a [`SolveResult`] whose getters hand out flat `Vec<f64>`s, and bad
//! input as a thrown [`SolveError`] carrying the core's stable code, its sentence template and the
//! numbers for the template's placeholders. Nothing here formats a number or a message: the
//! TypeScript wrapper (web/src/core/index.ts) fills the template, so the module carries no
//! `core::fmt` for it. [`evaluate`] and [`sample`] are stateless: they take the coefficients and
//! knots a solve returned, so JavaScript never has to keep a wasm object alive.
#![forbid(unsafe_code)]

use spline_core::{
    DVec2, Hermite, HermitePoint, Method, Options, Parametrization, Sample, Spline, SplineError,
};
use std::slice;

use wasm_bindgen::prelude::wasm_bindgen;

/// Numbers per interval in [`SolveResult::coefficients`] and [`SolveResult::bezier`]: four (x, y) pairs.
pub const NUMBERS_PER_INTERVAL: usize = 8;
/// Numbers per point in [`evaluate`]'s result: P, dP/du, d²P/du², each an (x, y) pair.
pub const NUMBERS_PER_CURVE_POINT: usize = 6;

/// The slope method, as a number across the boundary.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MethodCode {
    /// [`Method::FiniteDifference`].
    FiniteDifference = 0,
    /// [`Method::Cardinal`] with the given tension.
    Cardinal = 1,
    /// [`Method::Natural`].
    Natural = 2,
    /// [`Method::Clamped`] with the given end slopes.
    Clamped = 3,
    /// [`Method::NotAKnot`].
    NotAKnot = 4,
}

/// The parametrization, as a number across the boundary.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParametrizationCode {
    /// [`Parametrization::Uniform`].
    Uniform = 0,
    /// [`Parametrization::Chordal`].
    Chordal = 1,
    /// [`Parametrization::Centripetal`] with the given α.
    Centripetal = 2,
    /// [`Parametrization::Custom`] with the given knots.
    Custom = 3,
}

/// Solves the spline through `points` (interleaved x, y; a trailing odd number is ignored, the
/// TypeScript wrapper rejects it) in one call.
///
/// `alpha` is read only for centripetal knots, `knots` only for custom ones, `tension` only for
/// cardinal slopes and `end_slopes` (m_0 then m_{n-1}, interleaved) only for clamped slopes, where
/// fewer than four numbers are [`SplineError::MissingEndSlopes`].
#[allow(clippy::too_many_arguments)]
#[wasm_bindgen]
pub fn solve(
    points: &[f64],
    closed: bool,
    parametrization: ParametrizationCode,
    alpha: f64,
    knots: &[f64],
    method: MethodCode,
    tension: f64,
    end_slopes: &[f64],
) -> Result<SolveResult, SolveError> {
    let parametrization = match parametrization {
        ParametrizationCode::Uniform => Parametrization::Uniform,
        ParametrizationCode::Chordal => Parametrization::Chordal,
        ParametrizationCode::Centripetal => Parametrization::Centripetal { alpha },
        ParametrizationCode::Custom => Parametrization::Custom(knots.to_vec()),
    };
    let method = match method {
        MethodCode::FiniteDifference => Method::FiniteDifference,
        MethodCode::Cardinal => Method::Cardinal { tension },
        MethodCode::Natural => Method::Natural,
        MethodCode::NotAKnot => Method::NotAKnot,
        MethodCode::Clamped => match *end_slopes {
            [start_x, start_y, end_x, end_y] => Method::Clamped {
                start: DVec2::new(start_x, start_y),
                end: DVec2::new(end_x, end_y),
            },
            _ => {
                return Err(SolveError {
                    error: SplineError::MissingEndSlopes,
                })
            }
        },
    };
    let points = to_points(points);
    let options = Options {
        closed,
        parametrization,
        method,
    };
    spline_core::solve(&points, &options)
        .map(|spline| SolveResult::new(&spline))
        .map_err(|error| SolveError { error })
}

/// P, dP/du and d²P/du² (interleaved, [`NUMBERS_PER_CURVE_POINT`] numbers) at `ubar` on the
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

/// [`Spline::samples`] of the spline given by its coefficients and knots: `per_interval` samples
/// at ū = k / per_interval on each interval, then the end of the last one (ū = 1).
#[wasm_bindgen]
pub fn sample(coefficients: &[f64], knots: &[f64], per_interval: usize) -> Samples {
    // Sampling reads only the intervals and their knots.
    let spline = Spline {
        knots: knots.to_vec(),
        slopes: Vec::new(),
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

/// The parts of a solved spline in [`SolveResult::into_numbers`], in this order; a part the spline
/// does not have (the system of a cardinal spline, the cyclic correction of an open one) is empty.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// u_i: n knots open, n + 1 closed.
    Knots = 0,
    /// m_i = dP/du, interleaved.
    Slopes,
    /// a0x, a0y, a1x, a1y, a2x, a2y, a3x, a3y of each interval.
    Coefficients,
    /// The Bézier control points B0..B3 of each interval, interleaved.
    Bezier,
    /// The sub-diagonal (lower_0 is the corner A[0][n-1] when cyclic).
    Lower,
    /// The main diagonal.
    Diagonal,
    /// The super-diagonal (upper_{n-1} is the corner A[n-1][0] when cyclic).
    Upper,
    /// The right-hand sides d_i, interleaved.
    Rhs,
    /// Thomas: the pivots w_i.
    Pivot,
    /// Thomas: the eliminated super-diagonal c'_i.
    UpperPrime,
    /// Thomas: the eliminated right-hand sides d'_i, interleaved.
    RhsPrime,
    /// Thomas: the back substitution's x_i, interleaved.
    Solution,
    /// Sherman-Morrison's γ (one number).
    CyclicGamma,
    /// Sherman-Morrison's z (A' z = u).
    CyclicZ,
    /// Sherman-Morrison's (v·y)/(1 + v·z) for x and y.
    CyclicFactor,
    /// Sherman-Morrison's corrected slopes m = y - factor z, interleaved.
    CyclicSolution,
}

impl Part {
    /// Every part, in the order of [`SolveResult::into_numbers`].
    const ALL: [Part; 16] = [
        Part::Knots,
        Part::Slopes,
        Part::Coefficients,
        Part::Bezier,
        Part::Lower,
        Part::Diagonal,
        Part::Upper,
        Part::Rhs,
        Part::Pivot,
        Part::UpperPrime,
        Part::RhsPrime,
        Part::Solution,
        Part::CyclicGamma,
        Part::CyclicZ,
        Part::CyclicFactor,
        Part::CyclicSolution,
    ];

    /// Where this part's numbers are in `spline` (nothing, where the spline does not have the part).
    fn source(self, spline: &Spline) -> Source<'_> {
        let system = spline.system.as_ref();
        let steps = system.map(|system| &system.steps);
        let cyclic = steps.and_then(|steps| steps.cyclic.as_ref());
        match self {
            Part::Knots => Source::Numbers(&spline.knots),
            Part::Slopes => Source::Vectors(&spline.slopes),
            Part::Coefficients => Source::Coefficients(&spline.intervals),
            Part::Bezier => Source::Bezier(&spline.intervals),
            Part::Lower => Source::Numbers(system.map_or(&[], |system| &system.lower)),
            Part::Diagonal => Source::Numbers(system.map_or(&[], |system| &system.diagonal)),
            Part::Upper => Source::Numbers(system.map_or(&[], |system| &system.upper)),
            Part::Rhs => Source::Vectors(system.map_or(&[], |system| &system.rhs)),
            Part::Pivot => Source::Numbers(steps.map_or(&[], |steps| &steps.pivot)),
            Part::UpperPrime => Source::Numbers(steps.map_or(&[], |steps| &steps.upper_prime)),
            Part::RhsPrime => Source::Vectors(steps.map_or(&[], |steps| &steps.rhs_prime)),
            Part::Solution => Source::Vectors(steps.map_or(&[], |steps| &steps.solution)),
            Part::CyclicGamma => {
                Source::Numbers(cyclic.map_or(&[], |cyclic| slice::from_ref(&cyclic.gamma)))
            }
            Part::CyclicZ => Source::Numbers(cyclic.map_or(&[], |cyclic| &cyclic.z)),
            Part::CyclicFactor => {
                Source::Vectors(cyclic.map_or(&[], |cyclic| slice::from_ref(&cyclic.factor)))
            }
            Part::CyclicSolution => Source::Vectors(cyclic.map_or(&[], |cyclic| &cyclic.solution)),
        }
    }
}

/// A solved spline as one flat array of numbers, so that JavaScript copies it out in one piece
/// ([`SolveResult::into_numbers`]) and cuts it into its [`Part`]s at [`SolveResult::offsets`].
#[wasm_bindgen]
pub struct SolveResult {
    numbers: Vec<f64>,
    offsets: Vec<u32>,
}

#[wasm_bindgen]
impl SolveResult {
    /// Where each [`Part`] starts in [`SolveResult::into_numbers`], and after the last its end:
    /// part k is `numbers[offsets[k]..offsets[k + 1]]` (empty where the spline does not have it).
    pub fn offsets(&self) -> Vec<u32> {
        self.offsets.clone()
    }

    /// All the numbers, part after part; consumes the result (nothing is left to free).
    pub fn into_numbers(self) -> Vec<f64> {
        self.numbers
    }
}

impl SolveResult {
    /// Lays `spline` out part by part (O(n): every number is written once, into one allocation).
    fn new(spline: &Spline) -> Self {
        let sources = Part::ALL.map(|part| part.source(spline));
        let mut offsets = Vec::with_capacity(sources.len() + 1);
        let mut total = 0;
        for source in &sources {
            offsets.push(total as u32);
            total += source.len();
        }
        offsets.push(total as u32);
        let mut numbers = vec![0.0; total];
        for (source, bounds) in sources.iter().zip(offsets.windows(2)) {
            source.write(&mut numbers[bounds[0] as usize..bounds[1] as usize]);
        }
        Self { numbers, offsets }
    }
}

/// Where the numbers of one [`Part`] come from.
enum Source<'a> {
    Numbers(&'a [f64]),
    /// Interleaved.
    Vectors(&'a [DVec2]),
    /// a0..a3 of each interval, interleaved.
    Coefficients(&'a [Hermite]),
    /// B0..B3 of each interval, interleaved.
    Bezier(&'a [Hermite]),
}

impl Source<'_> {
    /// How many numbers the part has.
    fn len(&self) -> usize {
        match self {
            Self::Numbers(numbers) => numbers.len(),
            Self::Vectors(vectors) => 2 * vectors.len(),
            Self::Coefficients(intervals) | Self::Bezier(intervals) => {
                NUMBERS_PER_INTERVAL * intervals.len()
            }
        }
    }

    /// Writes the part into `slots` ([`Source::len`] of them).
    fn write(&self, slots: &mut [f64]) {
        match self {
            Self::Numbers(numbers) => slots.copy_from_slice(numbers),
            Self::Vectors(vectors) => write_vectors(slots, vectors.iter().copied()),
            Self::Coefficients(intervals) => {
                write_vectors(slots, intervals.iter().flat_map(|hermite| hermite.a))
            }
            Self::Bezier(intervals) => {
                write_vectors(slots, intervals.iter().flat_map(Hermite::bezier))
            }
        }
    }
}

/// Writes `vectors` interleaved into `slots`.
fn write_vectors(slots: &mut [f64], vectors: impl Iterator<Item = DVec2>) {
    for (pair, vector) in slots.chunks_exact_mut(2).zip(vectors) {
        pair.copy_from_slice(&vector.to_array());
    }
}

/// Why a solve failed, thrown to JavaScript: the core's [`SplineError`] taken apart into its code,
/// its template and the values of the template's placeholders (`{index}`, `{next}`, `{needed}`,
/// `{got}`), for the TypeScript wrapper to turn into a sentence.
#[wasm_bindgen]
#[derive(Debug)]
pub struct SolveError {
    error: SplineError,
}

#[wasm_bindgen]
impl SolveError {
    /// The stable kebab-case code, e.g. `"coincident-points"`.
    pub fn code(&self) -> String {
        self.error.code().to_owned()
    }

    /// The sentence for students, with its placeholders unfilled.
    pub fn template(&self) -> String {
        self.error.template().to_owned()
    }

    /// `{index}`: the offending point, knot or end slope, where there is one.
    pub fn index(&self) -> Option<usize> {
        self.error.index()
    }

    /// `{next}`: the second point of a pair, where there is one.
    pub fn next(&self) -> Option<usize> {
        self.error.details()[0]
    }

    /// `{needed}`: how many points or knots were needed, where that is the problem.
    pub fn needed(&self) -> Option<usize> {
        self.error.details()[1]
    }

    /// `{got}`: how many points or knots were given, where that is the problem.
    pub fn got(&self) -> Option<usize> {
        self.error.details()[2]
    }
}

/// Interleaved x, y pairs as points; a trailing odd number is dropped.
fn to_points(interleaved: &[f64]) -> Vec<DVec2> {
    interleaved
        .chunks_exact(2)
        .map(|pair| DVec2::new(pair[0], pair[1]))
        .collect()
}

/// The intervals described by flat coefficients ([`NUMBERS_PER_INTERVAL`] each) and the knots
/// u_0, u_1, ... that bound them (h_i = u_{i+1} - u_i), as many as both cover.
fn intervals<'a>(coefficients: &'a [f64], knots: &'a [f64]) -> impl Iterator<Item = Hermite> + 'a {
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

    const SQUARE: [f64; 8] = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];

    fn part<'a>(numbers: &'a [f64], offsets: &[u32], part: Part) -> &'a [f64] {
        let index = part as usize;
        &numbers[offsets[index] as usize..offsets[index + 1] as usize]
    }

    #[test]
    fn parts_are_listed_in_the_order_of_their_numbers() {
        for (index, part) in Part::ALL.into_iter().enumerate() {
            assert_eq!(part as usize, index);
        }
    }

    #[test]
    fn an_open_natural_spline_is_laid_out_part_by_part() {
        let points = [0.0, 0.0, 1.0, 2.0, 3.0, 1.0];
        let result = solve(
            &points,
            false,
            ParametrizationCode::Uniform,
            0.5,
            &[],
            MethodCode::Natural,
            0.0,
            &[],
        )
        .expect("three points solve");
        let offsets = result.offsets();
        let numbers = result.into_numbers();
        assert_eq!(offsets.len(), Part::ALL.len() + 1);
        assert_eq!(*offsets.last().unwrap() as usize, numbers.len());
        assert_eq!(part(&numbers, &offsets, Part::Knots), [0.0, 1.0, 2.0]);
        assert_eq!(
            part(&numbers, &offsets, Part::Coefficients).len(),
            2 * NUMBERS_PER_INTERVAL
        );
        assert_eq!(
            &part(&numbers, &offsets, Part::Coefficients)[..2],
            &points[..2]
        );
        assert_eq!(part(&numbers, &offsets, Part::Diagonal), [2.0, 4.0, 2.0]);
        // rhs = 3(x_1 - x_0), 3(x_2 - x_0), 3(x_2 - x_1), interleaved.
        assert_eq!(
            part(&numbers, &offsets, Part::Rhs),
            [3.0, 6.0, 9.0, 3.0, 6.0, -3.0]
        );
        assert_eq!(
            part(&numbers, &offsets, Part::Slopes),
            part(&numbers, &offsets, Part::Solution)
        );
        assert!(part(&numbers, &offsets, Part::CyclicGamma).is_empty());
    }

    #[test]
    fn a_closed_natural_spline_has_the_cyclic_correction() {
        let result = solve(
            &SQUARE,
            true,
            ParametrizationCode::Chordal,
            0.5,
            &[],
            MethodCode::Natural,
            0.0,
            &[],
        )
        .expect("a square solves");
        let offsets = result.offsets();
        let numbers = result.into_numbers();
        assert_eq!(
            part(&numbers, &offsets, Part::Knots),
            [0.0, 1.0, 2.0, 3.0, 4.0]
        );
        assert_eq!(part(&numbers, &offsets, Part::CyclicGamma).len(), 1);
        assert_eq!(part(&numbers, &offsets, Part::CyclicZ).len(), 4);
        assert_eq!(part(&numbers, &offsets, Part::CyclicFactor).len(), 2);
        assert_eq!(
            part(&numbers, &offsets, Part::Slopes),
            part(&numbers, &offsets, Part::CyclicSolution)
        );
    }

    #[test]
    fn a_cardinal_spline_has_no_system() {
        let result = solve(
            &SQUARE,
            false,
            ParametrizationCode::Uniform,
            0.5,
            &[],
            MethodCode::Cardinal,
            1.0,
            &[],
        )
        .expect("a square solves");
        let offsets = result.offsets();
        let numbers = result.into_numbers();
        assert_eq!(part(&numbers, &offsets, Part::Slopes), [0.0; 8]);
        assert!(part(&numbers, &offsets, Part::Lower).is_empty());
        assert!(part(&numbers, &offsets, Part::Solution).is_empty());
    }

    #[test]
    fn clamped_without_four_end_slope_numbers_is_missing_end_slopes() {
        let error = solve(
            &SQUARE,
            false,
            ParametrizationCode::Uniform,
            0.5,
            &[],
            MethodCode::Clamped,
            0.0,
            &[1.0, 0.0],
        )
        .err()
        .expect("clamped needs both end slopes");
        assert_eq!(error.code(), "missing-end-slopes");
        assert_eq!(error.index(), None);
    }

    #[test]
    fn errors_carry_the_values_of_their_placeholders() {
        let points = [0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
        let error = solve(
            &points,
            false,
            ParametrizationCode::Chordal,
            0.5,
            &[],
            MethodCode::Natural,
            0.0,
            &[],
        )
        .err()
        .expect("coincident points");
        assert_eq!(error.code(), "coincident-points");
        assert!(error.template().contains("P{index} and P{next}"));
        assert_eq!(
            (error.index(), error.next(), error.needed(), error.got()),
            (Some(1), Some(2), None, None)
        );
    }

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
}
