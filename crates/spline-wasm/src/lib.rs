//! The thin WebAssembly layer over `spline-core`: one [`solve`] call per curve over flat arrays.
//!
//! Points, slopes and right-hand sides cross the boundary interleaved (x0, y0, x1, y1, ...). A
//! solved spline comes back as a [`SolveResult`] that tells where each [`Part`] lies in the
//! module's memory, so that JavaScript copies each part it needs once (the knots, slopes and
//! coefficients, which lie back to back, in one copy; the system straight from the core's own
//! arrays), and then frees the result; bad input comes back as a thrown [`SolveError`] carrying the
//! core's stable code, its sentence template and the numbers for the template's placeholders.
//! Nothing here formats a number or a message: the TypeScript wrapper (web/src/core/index.ts) fills
//! the template, so the module carries no `core::fmt` for it (what `core::fmt` it has is std's
//! panic machinery). [`evaluate`] and [`sample`] are stateless: they take the
//! coefficients and knots a solve returned, so JavaScript never has to keep a wasm object alive.
//! No `web-sys` or `js-sys`: nothing here touches the browser or JavaScript objects.
#![forbid(unsafe_code)]

use spline_core::{
    DVec2, Hermite, HermitePoint, Method, Options, Parametrization, Sample, Spline, SplineError,
    TridiagonalSystem, DEFAULT_CENTRIPETAL_ALPHA, DEFAULT_TENSION,
};
use std::slice;

use wasm_bindgen::prelude::wasm_bindgen;

/// Numbers per interval in the coefficients ([`Part::Coefficients`]) and the Bézier points ([`Part::Bezier`]):
/// four (x, y) pairs.
pub const NUMBERS_PER_INTERVAL: usize = 8;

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
/// `alpha` is read only for centripetal knots (absent: [`DEFAULT_CENTRIPETAL_ALPHA`]), `knots` only
/// for custom ones, `tension` only for cardinal slopes (absent: [`DEFAULT_TENSION`]) and
/// `end_slopes` (m_0 then m_{n-1}, interleaved) only for clamped slopes, where fewer than four
/// numbers are [`SplineError::MissingEndSlopes`].
#[allow(clippy::too_many_arguments)]
#[wasm_bindgen]
pub fn solve(
    points: &[f64],
    closed: bool,
    parametrization: ParametrizationCode,
    alpha: Option<f64>,
    knots: &[f64],
    method: MethodCode,
    tension: Option<f64>,
    end_slopes: &[f64],
) -> Result<SolveResult, SolveError> {
    let parametrization = match parametrization {
        ParametrizationCode::Uniform => Parametrization::Uniform,
        ParametrizationCode::Chordal => Parametrization::Chordal,
        ParametrizationCode::Centripetal => Parametrization::Centripetal {
            alpha: alpha.unwrap_or(DEFAULT_CENTRIPETAL_ALPHA),
        },
        ParametrizationCode::Custom => Parametrization::Custom(knots.to_vec()),
    };
    let method = match method {
        MethodCode::FiniteDifference => Method::FiniteDifference,
        MethodCode::Cardinal => Method::Cardinal {
            tension: tension.unwrap_or(DEFAULT_TENSION),
        },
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
        .map(SolveResult::new)
        .map_err(|error| SolveError { error })
}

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

/// The parts of a solved spline, each read through [`SolveResult::pointer`] and [`SolveResult::length`].
#[wasm_bindgen]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// u_i: n knots open, n + 1 closed.
    Knots = 0,
    /// m_i = dP/du, interleaved.
    Slopes,
    /// a0x, a0y, a1x, a1y, a2x, a2y, a3x, a3y of each interval.
    Coefficients,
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
    /// The cubic Bézier control points B0..B3 of each interval ([`Hermite::bezier`]), interleaved.
    Bezier,
}

impl Part {
    /// Every part, in the order of the enum.
    pub const ALL: [Part; 16] = [
        Part::Knots,
        Part::Slopes,
        Part::Coefficients,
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
        Part::Bezier,
    ];
}

/// A solved spline whose parts JavaScript copies straight out of the module's memory: each part is
/// a run of [`SolveResult::length`] f64s at [`SolveResult::pointer`] (points and vectors
/// interleaved, since `DVec2` is `repr(C)`), valid until the result is freed. The parts a drawing
/// needs, [`Part::Knots`], [`Part::Slopes`], [`Part::Coefficients`] and [`Part::Bezier`], lie one
/// after the other in that order in one buffer, so that JavaScript copies them out at once; the
/// system's parts are the core's own arrays.
#[wasm_bindgen]
pub struct SolveResult {
    /// The knots, the slopes, a0..a3 and B0..B3 of each interval (all interleaved), back to back.
    curve: Vec<f64>,
    /// Where the slopes start in `curve` (the number of knots).
    slopes_start: usize,
    /// Where the coefficients start in `curve`.
    coefficients_start: usize,
    /// Where the Bézier points start in `curve`.
    bezier_start: usize,
    /// The C2 family's system and the Thomas algorithm's steps.
    system: Option<TridiagonalSystem>,
    /// [`TridiagonalSystem::trusted_digits`] of the system, if there is one.
    trusted_digits: Option<u32>,
}

#[wasm_bindgen]
impl SolveResult {
    /// Where `part` starts in the module's memory (a byte address).
    pub fn pointer(&self, part: Part) -> *const f64 {
        match self.part(part) {
            View::Numbers(numbers) => numbers.as_ptr(),
            View::Vectors(vectors) => vectors.as_ptr().cast(),
        }
    }

    /// The significant digits of the slopes that the core's error bound guarantees
    /// ([`TridiagonalSystem::trusted_digits`]); none for the local methods, whose slopes are
    /// formulas rather than the solution of a system.
    pub fn trusted_digits(&self) -> Option<u32> {
        self.trusted_digits
    }

    /// How many f64s `part` has (0 where the spline does not have it: the system of a cardinal
    /// spline, the cyclic correction of an open one).
    pub fn length(&self, part: Part) -> usize {
        match self.part(part) {
            View::Numbers(numbers) => numbers.len(),
            View::Vectors(vectors) => 2 * vectors.len(),
        }
    }
}

impl SolveResult {
    /// Lays out the knots, slopes, coefficients and Bézier points of `spline` back to back (O(n)),
    /// and keeps its system.
    fn new(spline: Spline) -> Self {
        let Spline {
            knots,
            slopes,
            intervals,
            system,
        } = spline;
        let slopes_start = knots.len();
        let coefficients_start = slopes_start + 2 * slopes.len();
        let bezier_start = coefficients_start + NUMBERS_PER_INTERVAL * intervals.len();
        let mut curve = Vec::with_capacity(bezier_start + NUMBERS_PER_INTERVAL * intervals.len());
        curve.extend_from_slice(&knots);
        curve.extend(slopes.iter().flat_map(|slope| slope.to_array()));
        curve.extend(intervals.iter().flat_map(|hermite| interleaved(hermite.a)));
        curve.extend(
            intervals
                .iter()
                .flat_map(|hermite| interleaved(hermite.bezier())),
        );
        Self {
            curve,
            slopes_start,
            coefficients_start,
            bezier_start,
            trusted_digits: system.as_ref().map(TridiagonalSystem::trusted_digits),
            system,
        }
    }

    /// Where the numbers of `part` are.
    fn part(&self, part: Part) -> View<'_> {
        let system = self.system.as_ref();
        let steps = system.map(|system| &system.steps);
        let cyclic = steps.and_then(|steps| steps.cyclic.as_ref());
        match part {
            Part::Knots => View::Numbers(&self.curve[..self.slopes_start]),
            Part::Slopes => View::Numbers(&self.curve[self.slopes_start..self.coefficients_start]),
            Part::Coefficients => {
                View::Numbers(&self.curve[self.coefficients_start..self.bezier_start])
            }
            Part::Bezier => View::Numbers(&self.curve[self.bezier_start..]),
            Part::Lower => View::Numbers(system.map_or(&[], |system| &system.lower)),
            Part::Diagonal => View::Numbers(system.map_or(&[], |system| &system.diagonal)),
            Part::Upper => View::Numbers(system.map_or(&[], |system| &system.upper)),
            Part::Rhs => View::Vectors(system.map_or(&[], |system| &system.rhs)),
            Part::Pivot => View::Numbers(steps.map_or(&[], |steps| &steps.pivot)),
            Part::UpperPrime => View::Numbers(steps.map_or(&[], |steps| &steps.upper_prime)),
            Part::RhsPrime => View::Vectors(steps.map_or(&[], |steps| &steps.rhs_prime)),
            Part::Solution => View::Vectors(steps.map_or(&[], |steps| &steps.solution)),
            Part::CyclicGamma => {
                View::Numbers(cyclic.map_or(&[], |cyclic| slice::from_ref(&cyclic.gamma)))
            }
            Part::CyclicZ => View::Numbers(cyclic.map_or(&[], |cyclic| &cyclic.z)),
            Part::CyclicFactor => {
                View::Vectors(cyclic.map_or(&[], |cyclic| slice::from_ref(&cyclic.factor)))
            }
            Part::CyclicSolution => View::Vectors(cyclic.map_or(&[], |cyclic| &cyclic.solution)),
        }
    }
}

/// The numbers of one [`Part`]: plain, or vectors read as interleaved numbers (`DVec2` is
/// `repr(C)`: x then y).
enum View<'a> {
    Numbers(&'a [f64]),
    Vectors(&'a [DVec2]),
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

/// Four vectors as [`NUMBERS_PER_INTERVAL`] interleaved numbers: x0, y0, x1, y1, x2, y2, x3, y3.
fn interleaved([v0, v1, v2, v3]: [DVec2; 4]) -> [f64; NUMBERS_PER_INTERVAL] {
    [v0.x, v0.y, v1.x, v1.y, v2.x, v2.y, v3.x, v3.y]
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

    /// The numbers of `part`, as JavaScript reads them.
    fn part(result: &SolveResult, part: Part) -> Vec<f64> {
        let numbers = match result.part(part) {
            View::Numbers(numbers) => numbers.to_vec(),
            View::Vectors(vectors) => vectors
                .iter()
                .flat_map(|vector| vector.to_array())
                .collect(),
        };
        assert_eq!(numbers.len(), result.length(part));
        numbers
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
            None,
            &[],
            MethodCode::Natural,
            None,
            &[],
        )
        .expect("three points solve");
        assert_eq!(part(&result, Part::Knots), [0.0, 1.0, 2.0]);
        assert_eq!(
            part(&result, Part::Coefficients).len(),
            2 * NUMBERS_PER_INTERVAL
        );
        assert_eq!(&part(&result, Part::Coefficients)[..2], &points[..2]);
        assert_eq!(part(&result, Part::Diagonal), [2.0, 4.0, 2.0]);
        // rhs = 3(x_1 - x_0), 3(x_2 - x_0), 3(x_2 - x_1), interleaved.
        assert_eq!(part(&result, Part::Rhs), [3.0, 6.0, 9.0, 3.0, 6.0, -3.0]);
        assert_eq!(part(&result, Part::Slopes), part(&result, Part::Solution));
        assert!(part(&result, Part::CyclicGamma).is_empty());
        // B0 = a0, B1 = a0 + a1/3, B2 = a0 + (2 a1 + a2)/3, B3 = a0 + a1 + a2 + a3 (P_1).
        let (coefficients, bezier) = (
            part(&result, Part::Coefficients),
            part(&result, Part::Bezier),
        );
        assert_eq!(bezier.len(), 2 * NUMBERS_PER_INTERVAL);
        for k in 0..2 {
            let a = |i: usize| coefficients[2 * i + k];
            let expected = [
                a(0),
                a(0) + a(1) / 3.0,
                a(0) + (2.0 * a(1) + a(2)) / 3.0,
                a(0) + a(1) + a(2) + a(3),
            ];
            for (i, value) in expected.into_iter().enumerate() {
                assert!((bezier[2 * i + k] - value).abs() < 1e-12, "B{i}");
            }
        }
        assert_eq!(&bezier[6..8], &points[2..4]);
    }

    #[test]
    fn knots_slopes_and_coefficients_lie_back_to_back() {
        let result = solve(
            &SQUARE,
            true,
            ParametrizationCode::Uniform,
            None,
            &[],
            MethodCode::Natural,
            None,
            &[],
        )
        .expect("a square solves");
        let end = |part| result.pointer(part).wrapping_add(result.length(part));
        assert_eq!(end(Part::Knots), result.pointer(Part::Slopes));
        assert_eq!(end(Part::Slopes), result.pointer(Part::Coefficients));
    }

    #[test]
    fn a_closed_natural_spline_has_the_cyclic_correction() {
        let result = solve(
            &SQUARE,
            true,
            ParametrizationCode::Chordal,
            None,
            &[],
            MethodCode::Natural,
            None,
            &[],
        )
        .expect("a square solves");
        assert_eq!(part(&result, Part::Knots), [0.0, 1.0, 2.0, 3.0, 4.0]);
        assert_eq!(part(&result, Part::CyclicGamma).len(), 1);
        assert_eq!(part(&result, Part::CyclicZ).len(), 4);
        assert_eq!(part(&result, Part::CyclicFactor).len(), 2);
        assert_eq!(
            part(&result, Part::Slopes),
            part(&result, Part::CyclicSolution)
        );
    }

    #[test]
    fn a_cardinal_spline_has_no_system() {
        let result = solve(
            &SQUARE,
            false,
            ParametrizationCode::Uniform,
            None,
            &[],
            MethodCode::Cardinal,
            Some(1.0),
            &[],
        )
        .expect("a square solves");
        assert_eq!(part(&result, Part::Slopes), [0.0; 8]);
        assert!(part(&result, Part::Lower).is_empty());
        assert!(part(&result, Part::Solution).is_empty());
    }

    #[test]
    fn clamped_without_four_end_slope_numbers_is_missing_end_slopes() {
        let error = solve(
            &SQUARE,
            false,
            ParametrizationCode::Uniform,
            None,
            &[],
            MethodCode::Clamped,
            None,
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
            None,
            &[],
            MethodCode::Natural,
            None,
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
