//! The thin WebAssembly layer over `spline-core`: one [`solve`] call per curve over flat arrays.
//!
//! Points, slopes and right-hand sides cross the boundary interleaved (x0, y0, x1, y1, ...). A
//! solved spline comes back as a [`SolveResult`] that tells where each [`Part`] lies in the
//! module's memory, so that JavaScript reads each part in place through a typed-array view (the
//! curve's parts lie back to back in one buffer; the system's are the core's own arrays, kept only
//! when the solve is asked for them) until it frees the result; bad input comes back as a thrown [`SolveError`] carrying the
//! core's stable code, its sentence template and the numbers for the template's placeholders.
//! Nothing here formats a number or a message: the TypeScript wrapper (web/src/core/index.ts) fills
//! the template, so the module carries no `core::fmt` for it (what `core::fmt` it has is std's
//! panic machinery). [`evaluate`] and [`sample`] are stateless: they take the
//! coefficients and knots a solve returned, so JavaScript never has to keep a wasm object alive.
//! So are the exercise exports ([`exercise_prompt`], [`grade_exercise`], [`exercise_answer`],
//! [`exercise_slips`]; and kinds 5 and 6 in [`curve_exercises`]): each draws the exercise again
//! from its kind and seed.
//! No `web-sys` or `js-sys`: nothing here touches the browser or JavaScript objects.
#![forbid(unsafe_code)]

use spline_core::{
    Axis, Basis, Continuity, Curve, DVec2, DeCasteljau, Description, Hermite, HermitePoint, Method,
    Options, Parametrization, Sample, Spline, SplineError, TensionContinuityBias, Trend,
    TridiagonalSystem, BEZIER_TO_POWER, BSPLINE_TO_BEZIER, DEFAULT_CENTRIPETAL_ALPHA,
    DEFAULT_TENSION, NUMBERS_PER_INTERVAL,
};
use spline_exercises::{Answer, Exercise, ExerciseError, ExerciseKind, Given, Grade, Target};
use std::slice;

mod curve_exercises;
pub use curve_exercises::*;

use wasm_bindgen::prelude::wasm_bindgen;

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
    /// [`Method::KochanekBartels`] with the given tension, continuity and bias per knot.
    KochanekBartels = 5,
    /// [`Method::Monotone`].
    Monotone = 6,
    /// [`Method::Akima`].
    Akima = 7,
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
    /// [`Parametrization::FunctionOfX`]: the function mode y(x).
    FunctionOfX = 4,
}

/// Solves the spline through `points` (interleaved x, y; a trailing odd number is ignored, the
/// TypeScript wrapper rejects it) in one call.
///
/// `alpha` is read only for centripetal knots (absent: [`DEFAULT_CENTRIPETAL_ALPHA`]), `knots` only
/// for custom ones, `tension` only for cardinal slopes (absent: [`DEFAULT_TENSION`]) and
/// `end_slopes` (m_0 then m_{n-1}, interleaved) only for clamped slopes, where fewer than four
/// numbers are [`SplineError::MissingEndSlopes`], and `knot_shapes` (t_i, c_i, b_i of each knot,
/// in threes) only for Kochanek–Bartels slopes, where a count that is not three per point is
/// [`SplineError::KnotShapeCountMismatch`].
///
/// With `with_system`, the C2 family's system and the Thomas (and Sherman–Morrison) steps are kept
/// for [`Part::Lower`] .. [`Part::CyclicSolution`] ([`spline_core::solve`]); without, only the curve
/// is computed and nothing of the derivation is stored ([`spline_core::solve_curve`]).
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
    knot_shapes: &[f64],
    with_system: bool,
) -> Result<SolveResult, SolveError> {
    let parametrization = match parametrization {
        ParametrizationCode::Uniform => Parametrization::Uniform,
        ParametrizationCode::Chordal => Parametrization::Chordal,
        ParametrizationCode::Centripetal => Parametrization::Centripetal {
            alpha: alpha.unwrap_or(DEFAULT_CENTRIPETAL_ALPHA),
        },
        ParametrizationCode::Custom => Parametrization::Custom(knots.to_vec()),
        ParametrizationCode::FunctionOfX => Parametrization::FunctionOfX,
    };
    let method = match method {
        MethodCode::FiniteDifference => Method::FiniteDifference,
        MethodCode::Cardinal => Method::Cardinal {
            tension: tension.unwrap_or(DEFAULT_TENSION),
        },
        MethodCode::Natural => Method::Natural,
        MethodCode::NotAKnot => Method::NotAKnot,
        MethodCode::KochanekBartels => Method::KochanekBartels(to_knot_shapes(knot_shapes)),
        MethodCode::Monotone => Method::Monotone,
        MethodCode::Akima => Method::Akima,
        MethodCode::Clamped => match *end_slopes {
            [start_x, start_y, end_x, end_y] => Method::Clamped {
                start: DVec2::new(start_x, start_y),
                end: DVec2::new(end_x, end_y),
            },
            _ => return Err(SplineError::MissingEndSlopes.into()),
        },
    };
    let points = to_points(points);
    let options = Options {
        closed,
        parametrization,
        method,
    };
    let result = if with_system {
        spline_core::solve(points, &options).map(SolveResult::with_system)
    } else {
        spline_core::solve_curve(points, &options).map(SolveResult::curve_only)
    };
    result.map_err(SolveError::from)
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
    /// m_i⁻, the slopes the intervals end with, interleaved, where they differ from
    /// [`Part::Slopes`] by method ([`Spline::incoming_slopes`]); empty otherwise.
    IncomingSlopes,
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
        Part::IncomingSlopes,
    ];
}

/// A solved spline whose parts JavaScript reads straight out of the module's memory: each part is
/// a run of [`SolveResult::length`] f64s at [`SolveResult::pointer`] (points and vectors
/// interleaved, since `DVec2` is `repr(C)`), valid until the result is freed. The curve's parts,
/// [`Part::Knots`], [`Part::Slopes`], [`Part::IncomingSlopes`] and [`Part::Coefficients`], lie one
/// after the other in that order in one buffer ([`Curve`]); the system's parts are the core's own arrays. The Bézier points
/// are not stored: they are a0..a3 converted ([`Hermite::bezier`]), which the reader computes.
#[wasm_bindgen]
pub struct SolveResult {
    /// The knots, the slopes (both kinds) and a0..a3 of each interval, back to back.
    curve: Curve,
    /// The C2 family's system and the Thomas algorithm's steps, when asked for.
    system: Option<TridiagonalSystem>,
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
        self.curve.trusted_digits()
    }

    /// How many f64s `part` has (0 where the spline does not have it: the system of a cardinal
    /// spline or of a solve without it, the cyclic correction of an open one).
    pub fn length(&self, part: Part) -> usize {
        match self.part(part) {
            View::Numbers(numbers) => numbers.len(),
            View::Vectors(vectors) => 2 * vectors.len(),
        }
    }
}

impl SolveResult {
    /// The curve of `spline` laid out in one buffer (O(n)), and its system.
    fn with_system(spline: Spline) -> Self {
        Self {
            curve: Curve::of_spline(&spline),
            system: spline.system,
        }
    }

    /// A curve solved without its system.
    fn curve_only(curve: Curve) -> Self {
        Self {
            curve,
            system: None,
        }
    }

    /// Where the numbers of `part` are.
    fn part(&self, part: Part) -> View<'_> {
        let system = self.system.as_ref();
        let steps = system.map(|system| &system.steps);
        let cyclic = steps.and_then(|steps| steps.cyclic.as_ref());
        match part {
            Part::Knots => View::Numbers(self.curve.knots()),
            Part::Slopes => View::Numbers(self.curve.slopes()),
            Part::Coefficients => View::Numbers(self.curve.coefficients()),
            Part::IncomingSlopes => View::Numbers(self.curve.incoming_slopes().unwrap_or(&[])),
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

/// Why a solve or an exercise failed, thrown to JavaScript: the core's [`SplineError`] (or the
/// exercises' [`ExerciseError`]) taken apart into its code, its template and the values of the
/// template's placeholders (`{index}`, `{next}`, `{needed}`, `{got}`), for the TypeScript wrapper
/// to turn into a sentence.
#[wasm_bindgen]
#[derive(Debug)]
pub struct SolveError {
    code: &'static str,
    template: &'static str,
    index: Option<usize>,
    /// `{next}`, `{needed}` and `{got}`.
    details: [Option<usize>; 3],
}

impl From<SplineError> for SolveError {
    fn from(error: SplineError) -> Self {
        Self {
            code: error.code(),
            template: error.template(),
            index: error.index(),
            details: error.details(),
        }
    }
}

impl From<ExerciseError> for SolveError {
    fn from(error: ExerciseError) -> Self {
        Self {
            code: error.code(),
            template: error.template(),
            index: error.index(),
            details: error.details(),
        }
    }
}

#[wasm_bindgen]
impl SolveError {
    /// The stable kebab-case code, e.g. `"coincident-points"`.
    pub fn code(&self) -> String {
        self.code.to_owned()
    }

    /// The sentence for students, with its placeholders unfilled.
    pub fn template(&self) -> String {
        self.template.to_owned()
    }

    /// `{index}`: the offending point, knot or end slope, where there is one.
    pub fn index(&self) -> Option<usize> {
        self.index
    }

    /// `{next}`: the second point of a pair, where there is one.
    pub fn next(&self) -> Option<usize> {
        self.details[0]
    }

    /// `{needed}`: how many points or knots were needed, where that is the problem.
    pub fn needed(&self) -> Option<usize> {
        self.details[1]
    }

    /// `{got}`: how many points or knots were given, where that is the problem.
    pub fn got(&self) -> Option<usize> {
        self.details[2]
    }
}

/// Points as they cross the boundary, interleaved.
pub(crate) fn interleaved(points: &[DVec2]) -> Vec<f64> {
    points.iter().flat_map(|point| point.to_array()).collect()
}

/// The tension c of a cardinal method, none for the others.
pub(crate) fn tension_of(method: &Method) -> Option<f64> {
    match *method {
        Method::Cardinal { tension } => Some(tension),
        _ => None,
    }
}

/// The code of a method across the boundary.
pub(crate) fn method_code(method: &Method) -> MethodCode {
    match method {
        Method::FiniteDifference => MethodCode::FiniteDifference,
        Method::Cardinal { .. } => MethodCode::Cardinal,
        Method::Natural => MethodCode::Natural,
        Method::Clamped { .. } => MethodCode::Clamped,
        Method::NotAKnot => MethodCode::NotAKnot,
        Method::KochanekBartels(_) => MethodCode::KochanekBartels,
        Method::Monotone => MethodCode::Monotone,
        Method::Akima => MethodCode::Akima,
    }
}

/// The code of a parametrization across the boundary.
pub(crate) fn parametrization_code(parametrization: &Parametrization) -> ParametrizationCode {
    match parametrization {
        Parametrization::Uniform => ParametrizationCode::Uniform,
        Parametrization::Chordal => ParametrizationCode::Chordal,
        Parametrization::Centripetal { .. } => ParametrizationCode::Centripetal,
        Parametrization::Custom(_) => ParametrizationCode::Custom,
        Parametrization::FunctionOfX => ParametrizationCode::FunctionOfX,
    }
}

/// The kind of exercise, as a number across the boundary ([`ExerciseKind`]).
#[wasm_bindgen]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExerciseKindCode {
    /// [`ExerciseKind::Coefficient`].
    Coefficient = 0,
    /// [`ExerciseKind::Slope`] (a slope or a knot).
    Slope = 1,
    /// [`ExerciseKind::SystemRow`].
    SystemRow = 2,
    /// [`ExerciseKind::ThomasStep`].
    ThomasStep = 3,
}

/// The exercise of `kind` drawn from `seed` ([`Exercise::from_seed`]), at the instructor's
/// `target` index if one is named ([`Exercise::from_seed_at`]): every export below draws it again
/// from these numbers, so that JavaScript keeps no exercise alive in wasm.
///
/// # Errors
/// [`ExerciseError::TargetOutOfRange`] if the seed's curve has no such interval, knot or row.
fn drawn(kind: ExerciseKindCode, seed: u32, target: Option<u32>) -> Result<Exercise, SolveError> {
    let kind = match kind {
        ExerciseKindCode::Coefficient => ExerciseKind::Coefficient,
        ExerciseKindCode::Slope => ExerciseKind::Slope,
        ExerciseKindCode::SystemRow => ExerciseKind::SystemRow,
        ExerciseKindCode::ThomasStep => ExerciseKind::ThomasStep,
    };
    match target {
        None => Ok(Exercise::from_seed(kind, u64::from(seed))),
        Some(index) => {
            Exercise::from_seed_at(kind, u64::from(seed), index as usize).map_err(SolveError::from)
        }
    }
}

/// What the student is given of the exercise of `kind`, `seed` and `target`: the curve, the
/// target and the [`Exercise::givens`], never the answer.
///
/// # Errors
/// Those of `drawn`: a target the curve does not have.
#[wasm_bindgen]
pub fn exercise_prompt(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
) -> Result<ExercisePrompt, SolveError> {
    drawn(kind, seed, target).map(|exercise| ExercisePrompt { exercise })
}

/// The right value(s) of the exercise of `kind` and `seed` ([`Exercise::answer`]): for the answer
/// key only.
///
/// # Errors
/// Those of `drawn`.
#[wasm_bindgen]
pub fn exercise_answer(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
) -> Result<Vec<f64>, SolveError> {
    drawn(kind, seed, target).map(|exercise| exercise.answer())
}

/// The slips the core recognises in the exercise of `kind` and `seed` and the value(s) each gives
/// ([`Exercise::slips`]), for an answer key's "usual wrong answers".
///
/// # Errors
/// Those of `drawn`.
#[wasm_bindgen]
pub fn exercise_slips(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
) -> Result<ExerciseSlips, SolveError> {
    let (codes, values) = drawn(kind, seed, target)?
        .slips()
        .into_iter()
        .map(|(slip, values)| (slip.code().to_owned(), values))
        .unzip::<_, _, Vec<String>, Vec<Vec<f64>>>();
    Ok(ExerciseSlips {
        codes,
        values: values.concat(),
    })
}

/// Grades an answer to the exercise of `kind` and `seed` ([`Exercise::grade`]): `values[i]`
/// written with `digits[i]` significant digits (a value without its count is graded to the
/// fewest digits, [`spline_exercises::MIN_GRADED_DIGITS`]).
///
/// # Errors
/// [`ExerciseError::AnswerCountMismatch`] unless there are as many values as the exercise needs;
/// those of `drawn`.
#[wasm_bindgen]
pub fn grade_exercise(
    kind: ExerciseKindCode,
    seed: u32,
    target: Option<u32>,
    values: &[f64],
    digits: &[u32],
) -> Result<ExerciseGrade, SolveError> {
    let answer: Vec<Answer> = values
        .iter()
        .enumerate()
        .map(|(index, &value)| Answer {
            value,
            digits: digits.get(index).copied().unwrap_or(0),
        })
        .collect();
    drawn(kind, seed, target)?
        .grade(&answer)
        .map(|grade| ExerciseGrade { grade })
        .map_err(SolveError::from)
}

/// An exercise's prompt, read through its getters: the curve in [`solve`]'s terms, the target,
/// and the givens as parallel lists.
#[wasm_bindgen]
pub struct ExercisePrompt {
    exercise: Exercise,
}

#[wasm_bindgen]
impl ExercisePrompt {
    /// The points, interleaved.
    pub fn points(&self) -> Vec<f64> {
        interleaved(self.exercise.points())
    }

    /// Whether the curve is closed.
    pub fn closed(&self) -> bool {
        self.exercise.options().closed
    }

    /// The parametrization.
    pub fn parametrization(&self) -> ParametrizationCode {
        parametrization_code(&self.exercise.options().parametrization)
    }

    /// The centripetal exponent α, for centripetal knots.
    pub fn alpha(&self) -> Option<f64> {
        match self.exercise.options().parametrization {
            Parametrization::Centripetal { alpha } => Some(alpha),
            _ => None,
        }
    }

    /// The custom knots (empty for the other parametrizations).
    pub fn knots(&self) -> Vec<f64> {
        match &self.exercise.options().parametrization {
            Parametrization::Custom(knots) => knots.clone(),
            _ => Vec::new(),
        }
    }

    /// The slope method.
    pub fn method(&self) -> MethodCode {
        method_code(&self.exercise.options().method)
    }

    /// The cardinal tension c, for cardinal slopes.
    pub fn tension(&self) -> Option<f64> {
        tension_of(&self.exercise.options().method)
    }

    /// The clamped end slopes m_0 and m_{n-1}, interleaved (empty for the other methods).
    pub fn end_slopes(&self) -> Vec<f64> {
        match self.exercise.options().method {
            Method::Clamped { start, end } => vec![start.x, start.y, end.x, end.y],
            _ => Vec::new(),
        }
    }

    /// [`Target::code`]: what the target is.
    pub fn target(&self) -> String {
        self.exercise.target().code().to_owned()
    }

    /// [`Target::index`]: the interval, knot or row.
    pub fn target_index(&self) -> usize {
        self.exercise.target().index()
    }

    /// k of a_k, for a coefficient.
    pub fn target_power(&self) -> Option<u32> {
        match self.exercise.target() {
            Target::Coefficient { power, .. } => u32::try_from(power).ok(),
            _ => None,
        }
    }

    /// `"x"` or `"y"`, where the value has a coordinate ([`Target::axis`]).
    pub fn target_axis(&self) -> Option<String> {
        self.exercise
            .target()
            .axis()
            .map(|axis| axis.code().to_owned())
    }

    /// [`ThomasQuantity::code`](spline_exercises::ThomasQuantity::code), for a Thomas step.
    pub fn target_quantity(&self) -> Option<String> {
        match self.exercise.target() {
            Target::ThomasStep { quantity, .. } => Some(quantity.code().to_owned()),
            _ => None,
        }
    }

    /// How many numbers the answer has ([`Target::answer_count`]).
    pub fn answer_count(&self) -> usize {
        self.exercise.target().answer_count()
    }

    /// [`Quantity::code`](spline_exercises::Quantity::code) of each given.
    pub fn given_quantities(&self) -> Vec<String> {
        self.givens(|given| given.quantity.code().to_owned())
    }

    /// The index of each given.
    pub fn given_indices(&self) -> Vec<u32> {
        self.givens(|given| u32::try_from(given.index).unwrap_or(u32::MAX))
    }

    /// The coordinate of each given, `"x"`, `"y"`, or `""` where it has none.
    pub fn given_axes(&self) -> Vec<String> {
        self.givens(|given| given.axis.map_or("", Axis::code).to_owned())
    }

    /// The value of each given.
    pub fn given_values(&self) -> Vec<f64> {
        self.givens(|given| given.value)
    }
}

impl ExercisePrompt {
    /// One field of every given, in order.
    fn givens<T>(&self, field: impl Fn(&Given) -> T) -> Vec<T> {
        self.exercise.givens().iter().map(field).collect()
    }
}

/// The slips of an exercise and their values: slip i gives the run of
/// [`ExercisePrompt::answer_count`] numbers at i · answer_count in [`ExerciseSlips::values`].
#[wasm_bindgen]
pub struct ExerciseSlips {
    codes: Vec<String>,
    values: Vec<f64>,
}

#[wasm_bindgen]
impl ExerciseSlips {
    /// [`Slip::code`](spline_exercises::Slip::code) of each slip, in the order grading tries them.
    pub fn codes(&self) -> Vec<String> {
        self.codes.clone()
    }

    /// Their values, back to back.
    pub fn values(&self) -> Vec<f64> {
        self.values.clone()
    }
}

/// The grade of an answer ([`Grade`]), with the slip's sentences for the TypeScript wrapper.
#[wasm_bindgen]
pub struct ExerciseGrade {
    grade: Grade,
}

#[wasm_bindgen]
impl ExerciseGrade {
    /// Whether every number is right.
    pub fn correct(&self) -> bool {
        self.grade.correct
    }

    /// 1 for each number that is right, 0 for each that is not.
    pub fn entries(&self) -> Vec<u8> {
        self.grade
            .entries
            .iter()
            .map(|&right| u8::from(right))
            .collect()
    }

    /// [`Slip::code`](spline_exercises::Slip::code) of the slip the answer shows, if it shows one.
    pub fn slip(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.code().to_owned())
    }

    /// [`Slip::template`](spline_exercises::Slip::template): what the student did.
    pub fn slip_template(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.template().to_owned())
    }

    /// [`Slip::hint`](spline_exercises::Slip::hint): what to look at next.
    pub fn slip_hint(&self) -> Option<String> {
        self.grade.slip.map(|slip| slip.hint().to_owned())
    }
}

/// Numbers in threes (t, c, b) as one [`TensionContinuityBias`] per knot; one or two trailing
/// numbers are dropped (the TypeScript wrapper rejects them), as in [`to_points`].
fn to_knot_shapes(numbers: &[f64]) -> Vec<TensionContinuityBias> {
    numbers
        .chunks_exact(3)
        .map(|shape| TensionContinuityBias {
            tension: shape[0],
            continuity: shape[1],
            bias: shape[2],
        })
        .collect()
}

/// Interleaved x, y pairs read in place as points (`DVec2` is `repr(C)`: x then y, aligned as
/// f64), without a copy; a trailing odd number is dropped.
fn to_points(interleaved: &[f64]) -> &[DVec2] {
    let even = &interleaved[..interleaved.len() & !1];
    bytemuck::try_cast_slice(even).unwrap_or(&[])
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

/// The forms of the interval whose [`NUMBERS_PER_INTERVAL`] coefficients a0..a3 and two knots u_i,
/// u_{i+1} are given (its power form is those coefficients, its Bézier form B = M_B⁻¹ a), 56 numbers:
/// its Hermite form P_i, P_{i+1}, m_i, m_{i+1} interleaved ([`Hermite::hermite_form`]), then, row by
/// row, M_H(h) ([`spline_core::hermite_to_power`]), M_HB(h) ([`spline_core::hermite_to_bezier`]) and
/// M_B ([`BEZIER_TO_POWER`]). Empty if fewer coefficients or knots are given.
#[wasm_bindgen]
pub fn cubic_forms(coefficients: &[f64], knots: &[f64]) -> Vec<f64> {
    intervals(coefficients, knots)
        .next()
        .map_or_else(Vec::new, |hermite| {
            let form = hermite.hermite_form();
            let matrices = [
                spline_core::hermite_to_power(hermite.h),
                spline_core::hermite_to_bezier(hermite.h),
                BEZIER_TO_POWER,
            ];
            flat_points(&form.column())
                .chain(matrices.iter().flat_map(flat_matrix))
                .collect()
        })
}

/// De Casteljau's construction at `t` on the Bézier points B0..B3 (interleaved, 8 numbers), 12
/// numbers: the first level's three points, the second level's two, and the point B(t)
/// ([`spline_core::de_casteljau`]). Empty if fewer than 8 numbers are given.
#[wasm_bindgen]
pub fn de_casteljau(bezier: &[f64], t: f64) -> Vec<f64> {
    to_points(bezier)
        .first_chunk::<4>()
        .map_or_else(Vec::new, |bezier| {
            let DeCasteljau {
                first,
                second,
                point,
            } = spline_core::de_casteljau(*bezier, t);
            flat_points(&first)
                .chain(flat_points(&second))
                .chain([point.x, point.y])
                .collect()
        })
}

/// The uniform cubic B-spline on the control points `points` (interleaved), read like a solve's
/// result: its joints' knots 0, 1, .., the slopes there and a0..a3 of each segment
/// ([`spline_core::uniform_bspline`]); no system.
#[wasm_bindgen]
pub fn uniform_bspline(points: &[f64], closed: bool) -> Result<SolveResult, SolveError> {
    spline_core::uniform_bspline(to_points(points), closed)
        .map(SolveResult::with_system)
        .map_err(SolveError::from)
}

/// The Bézier form of one B-spline segment drawn by D_k .. D_{k+3} (interleaved, 8 numbers), 24
/// numbers: M_SB row by row ([`BSPLINE_TO_BEZIER`], the 1/3, 2/3 rule), then B0..B3 = M_SB D
/// interleaved. Empty if fewer than 8 numbers are given.
#[wasm_bindgen]
pub fn bspline_segment_bezier(control: &[f64]) -> Vec<f64> {
    to_points(control)
        .first_chunk::<4>()
        .map_or_else(Vec::new, |control| {
            let bezier = spline_core::apply(&BSPLINE_TO_BEZIER, *control);
            flat_matrix(&BSPLINE_TO_BEZIER)
                .chain(flat_points(&bezier))
                .collect()
        })
}

/// The numbers of `points`, interleaved.
fn flat_points(points: &[DVec2]) -> impl Iterator<Item = f64> + '_ {
    points.iter().flat_map(|point| [point.x, point.y])
}

/// The 16 numbers of `matrix`, row by row.
fn flat_matrix(matrix: &Basis) -> impl Iterator<Item = f64> + '_ {
    matrix.iter().flatten().copied()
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
            &[],
            true,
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
    }

    #[test]
    fn without_the_system_the_curve_is_the_same_and_no_system_is_kept() {
        let solved = |with_system| {
            solve(
                &SQUARE,
                true,
                ParametrizationCode::Chordal,
                None,
                &[],
                MethodCode::Natural,
                None,
                &[],
                &[],
                with_system,
            )
            .expect("a square solves")
        };
        let (full, curve) = (solved(true), solved(false));
        for which in [Part::Knots, Part::Slopes, Part::Coefficients] {
            assert_eq!(part(&curve, which), part(&full, which), "{which:?}");
        }
        assert_eq!(curve.trusted_digits(), full.trusted_digits());
        for &which in &Part::ALL[3..15] {
            assert!(part(&curve, which).is_empty(), "{which:?}");
            assert!(!part(&full, which).is_empty(), "{which:?}");
        }
    }

    #[test]
    fn kochanek_bartels_lays_out_its_incoming_slopes_between_the_slopes_and_the_coefficients() {
        let points = [0.0, 0.0, 1.0, 2.0, 3.0, 1.0];
        let solved = |method, shapes: &[f64]| {
            solve(
                &points,
                false,
                ParametrizationCode::Uniform,
                None,
                &[],
                method,
                None,
                &[],
                shapes,
                false,
            )
        };
        // Knot 1 has continuity 1/2: its two slopes differ.
        let shapes = [0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0];
        let result = solved(MethodCode::KochanekBartels, &shapes).expect("three points solve");
        let (outgoing, incoming) = (
            part(&result, Part::Slopes),
            part(&result, Part::IncomingSlopes),
        );
        assert_eq!(incoming.len(), outgoing.len());
        assert_ne!(incoming[2..4], outgoing[2..4]);
        let end = |part| result.pointer(part).wrapping_add(result.length(part));
        assert_eq!(result.pointer(Part::IncomingSlopes), end(Part::Slopes));
        assert_eq!(
            result.pointer(Part::Coefficients),
            end(Part::IncomingSlopes)
        );
        let natural = solved(MethodCode::Natural, &[]).expect("three points solve");
        assert!(part(&natural, Part::IncomingSlopes).is_empty());
        let short = solved(MethodCode::KochanekBartels, &shapes[..7]);
        assert_eq!(
            short.err().map(|error| error.code()),
            Some("knot-shape-count-mismatch".to_owned())
        );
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
            &[],
            true,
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
            &[],
            true,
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
            &[],
            true,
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
            &[],
            true,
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
            &[],
            true,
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
    #[test]
    fn an_exercise_is_drawn_again_from_its_kind_and_seed_and_grades_its_own_answer() {
        for kind in [
            ExerciseKindCode::Coefficient,
            ExerciseKindCode::Slope,
            ExerciseKindCode::SystemRow,
            ExerciseKindCode::ThomasStep,
        ] {
            let prompt = exercise_prompt(kind, 7, None).expect("drawn");
            assert_eq!(
                prompt.points(),
                exercise_prompt(kind, 7, None).expect("drawn").points()
            );
            let answer = exercise_answer(kind, 7, None).expect("drawn");
            assert_eq!(answer.len(), prompt.answer_count());
            let grade = grade_exercise(kind, 7, None, &answer, &[17; 4]).expect("the right count");
            assert!(grade.correct() && grade.slip().is_none());
            assert!(grade.entries().iter().all(|&right| right == 1));
            let slips = exercise_slips(kind, 7, None).expect("drawn");
            assert_eq!(slips.values().len(), slips.codes().len() * answer.len());
            let count = prompt.given_values().len();
            assert_eq!(prompt.given_quantities().len(), count);
            assert_eq!(prompt.given_axes().len(), count);
        }
    }

    #[test]
    fn a_slip_comes_with_its_sentences_and_a_wrong_count_is_an_error() {
        let slips = exercise_slips(ExerciseKindCode::Coefficient, 7, None).expect("drawn");
        let answer = &slips.values()[..1];
        let grade = grade_exercise(ExerciseKindCode::Coefficient, 7, None, answer, &[17])
            .expect("one number");
        assert!(!grade.correct());
        assert_eq!(grade.slip().as_deref(), Some(slips.codes()[0].as_str()));
        assert!(grade.slip_template().is_some() && grade.slip_hint().is_some());
        let error = grade_exercise(ExerciseKindCode::SystemRow, 7, None, &[1.0], &[3])
            .err()
            .expect("a row needs four numbers");
        assert_eq!(error.code(), "answer-count-mismatch");
        let beyond = exercise_prompt(ExerciseKindCode::Coefficient, 7, Some(99))
            .err()
            .expect("no interval 99");
        assert_eq!(beyond.code(), "target-out-of-range");
        let named = exercise_prompt(ExerciseKindCode::Coefficient, 7, Some(1)).expect("interval 1");
        assert_eq!(named.target_index(), 1);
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
    #[test]
    fn the_forms_of_one_interval_come_as_the_hermite_form_then_three_matrices() {
        // x(ū) = ū³ on u in [2, 4]: P_i = 0, P_{i+1} = (1, 0), m_i = 0, m_{i+1} = 3/h = (1.5, 0).
        let coefficients = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let forms = cubic_forms(&coefficients, &[2.0, 4.0]);
        assert_eq!(forms.len(), 8 + 3 * 16);
        assert_eq!(&forms[..8], &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.5, 0.0]);
        // M_H(2)'s second row is (0, 0, h, 0); M_B's last row is (-1, 3, -3, 1).
        assert_eq!(&forms[12..16], &[0.0, 0.0, 2.0, 0.0]);
        assert_eq!(&forms[52..56], &[-1.0, 3.0, -3.0, 1.0]);
        assert!(cubic_forms(&coefficients, &[2.0]).is_empty());
    }

    #[test]
    fn de_casteljau_gives_three_then_two_then_one_point() {
        let bezier = [0.0, 0.0, 0.0, 2.0, 2.0, 2.0, 2.0, 0.0];
        let levels = de_casteljau(&bezier, 0.5);
        assert_eq!(
            levels,
            [0.0, 1.0, 1.0, 2.0, 2.0, 1.0, 0.5, 1.5, 1.5, 1.5, 1.0, 1.5]
        );
        assert!(de_casteljau(&bezier[..6], 0.5).is_empty());
    }

    #[test]
    fn a_uniform_bspline_reads_like_a_curve_without_a_system() {
        let result = uniform_bspline(&SQUARE, true).expect("a closed square");
        assert_eq!(part(&result, Part::Knots), [0.0, 1.0, 2.0, 3.0, 4.0]);
        assert_eq!(
            part(&result, Part::Coefficients).len(),
            4 * NUMBERS_PER_INTERVAL
        );
        assert!(part(&result, Part::Diagonal).is_empty());
        let error = uniform_bspline(&SQUARE[..6], false)
            .err()
            .expect("three points are too few open");
        assert_eq!(
            (error.code(), error.needed()),
            ("too-few-points".into(), Some(4))
        );
        // D = (0,0), (6,0), (6,6), (0,6): B0 = (5, 1), B1 = (6, 2), B2 = (6, 4), B3 = (5, 5).
        let segment = bspline_segment_bezier(&[0.0, 0.0, 6.0, 0.0, 6.0, 6.0, 0.0, 6.0]);
        assert_eq!(segment.len(), 16 + 8);
        let bezier: Vec<f64> = segment[16..]
            .iter()
            .map(|x| (x * 1e9).round() / 1e9)
            .collect();
        assert_eq!(bezier, [5.0, 1.0, 6.0, 2.0, 6.0, 4.0, 5.0, 5.0]);
    }
}
