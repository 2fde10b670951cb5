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
    ThomasSteps, TridiagonalSystem,
};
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
        .map(|spline| SolveResult { spline })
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

/// A solved spline, read by the TypeScript wrapper through its getters and then freed.
#[wasm_bindgen]
pub struct SolveResult {
    spline: Spline,
}

#[wasm_bindgen]
impl SolveResult {
    /// u_i: n knots open, n + 1 closed.
    pub fn knots(&self) -> Vec<f64> {
        self.spline.knots.clone()
    }

    /// m_i = dP/du, interleaved.
    pub fn slopes(&self) -> Vec<f64> {
        interleave(&self.spline.slopes)
    }

    /// a0x, a0y, a1x, a1y, a2x, a2y, a3x, a3y of each interval.
    pub fn coefficients(&self) -> Vec<f64> {
        self.spline
            .intervals
            .iter()
            .flat_map(|hermite| hermite.a)
            .flat_map(|a| [a.x, a.y])
            .collect()
    }

    /// The Bézier control points B0..B3 of each interval, interleaved.
    pub fn bezier(&self) -> Vec<f64> {
        self.spline
            .intervals
            .iter()
            .flat_map(Hermite::bezier)
            .flat_map(|b| [b.x, b.y])
            .collect()
    }

    /// Whether the slopes came from a tridiagonal system (the C2 family).
    pub fn has_system(&self) -> bool {
        self.spline.system.is_some()
    }

    /// Whether the system is cyclic (a closed C2 curve, with corner entries).
    pub fn cyclic(&self) -> bool {
        self.system().is_some_and(|system| system.cyclic)
    }

    /// The sub-diagonal (lower_0 is the corner A[0][n-1] when cyclic); empty without a system.
    pub fn lower(&self) -> Vec<f64> {
        self.system()
            .map_or_else(Vec::new, |system| system.lower.clone())
    }

    /// The main diagonal; empty without a system.
    pub fn diagonal(&self) -> Vec<f64> {
        self.system()
            .map_or_else(Vec::new, |system| system.diagonal.clone())
    }

    /// The super-diagonal (upper_{n-1} is the corner A[n-1][0] when cyclic); empty without a system.
    pub fn upper(&self) -> Vec<f64> {
        self.system()
            .map_or_else(Vec::new, |system| system.upper.clone())
    }

    /// The right-hand sides d_i, interleaved; empty without a system.
    pub fn rhs(&self) -> Vec<f64> {
        self.system()
            .map_or_else(Vec::new, |system| interleave(&system.rhs))
    }

    /// Thomas: the pivots w_i; empty without a system.
    pub fn pivot(&self) -> Vec<f64> {
        self.steps()
            .map_or_else(Vec::new, |steps| steps.pivot.clone())
    }

    /// Thomas: the eliminated super-diagonal c'_i; empty without a system.
    pub fn upper_prime(&self) -> Vec<f64> {
        self.steps()
            .map_or_else(Vec::new, |steps| steps.upper_prime.clone())
    }

    /// Thomas: the eliminated right-hand sides d'_i, interleaved; empty without a system.
    pub fn rhs_prime(&self) -> Vec<f64> {
        self.steps()
            .map_or_else(Vec::new, |steps| interleave(&steps.rhs_prime))
    }

    /// Thomas: the back substitution's x_i, interleaved; empty without a system.
    pub fn solution(&self) -> Vec<f64> {
        self.steps()
            .map_or_else(Vec::new, |steps| interleave(&steps.solution))
    }

    /// Sherman-Morrison's γ, for a cyclic system.
    pub fn cyclic_gamma(&self) -> Option<f64> {
        self.steps()
            .and_then(|steps| steps.cyclic.as_ref())
            .map(|cyclic| cyclic.gamma)
    }

    /// Sherman-Morrison's z (A' z = u); empty unless cyclic.
    pub fn cyclic_z(&self) -> Vec<f64> {
        self.steps()
            .and_then(|steps| steps.cyclic.as_ref())
            .map_or_else(Vec::new, |cyclic| cyclic.z.clone())
    }

    /// Sherman-Morrison's (v·y)/(1 + v·z) for x and y; empty unless cyclic.
    pub fn cyclic_factor(&self) -> Vec<f64> {
        self.steps()
            .and_then(|steps| steps.cyclic.as_ref())
            .map_or_else(Vec::new, |cyclic| interleave(&[cyclic.factor]))
    }

    /// Sherman-Morrison's corrected slopes m = y - factor z, interleaved; empty unless cyclic.
    pub fn cyclic_solution(&self) -> Vec<f64> {
        self.steps()
            .and_then(|steps| steps.cyclic.as_ref())
            .map_or_else(Vec::new, |cyclic| interleave(&cyclic.solution))
    }
}

impl SolveResult {
    fn system(&self) -> Option<&TridiagonalSystem> {
        self.spline.system.as_ref()
    }

    fn steps(&self) -> Option<&ThomasSteps> {
        self.system().map(|system| &system.steps)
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

/// Points or vectors as interleaved x, y.
fn interleave(vectors: &[DVec2]) -> Vec<f64> {
    vectors
        .iter()
        .flat_map(|vector| [vector.x, vector.y])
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
