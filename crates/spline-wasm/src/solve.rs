//! The solve: one call per curve ([`solve()`], [`uniform_bspline`]) whose [`SolveResult`] JavaScript
//! reads in place, part by part ([`Part`]), until it frees it.

use std::slice;

use spline_core::{
    Curve, DVec2, Hermite, HermitePoint, Spline, TridiagonalSystem, NUMBERS_PER_INTERVAL,
};
use wasm_bindgen::prelude::wasm_bindgen;

use crate::settings::CurveSettings;
use crate::{hermite_of, points_within, to_points, SolveError};

/// Solves the spline through `points` (interleaved x, y; a trailing odd number is ignored, the
/// TypeScript wrapper rejects it) with `settings` in one call. A coordinate beyond
/// ±`max_magnitude` is refused first ([`crate::BEYOND_LIMIT`], before the core's errors), but not
/// in a pass of its own: the curve solve finds the largest coordinate in the pass that builds the
/// intervals ([`Curve::largest_coordinate`]), and the points are looked at ([`points_within`])
/// only when it is beyond the limit or the solve fails.
///
/// With `with_system`, the C2 family's system and the Thomas (and Sherman–Morrison) steps are kept
/// for [`Part::Lower`] .. [`Part::CyclicSolution`] ([`spline_core::solve`]); without, only the curve
/// is computed and nothing of the derivation is stored ([`spline_core::solve_curve`]). The slopes'
/// error bound is not computed here: it is the second module's, asked for by the view that shows
/// it (`trusted_digits` in crates/spline-later-wasm).
///
/// # Errors
/// [`crate::BEYOND_LIMIT`], the settings' ([`CurveSettings::options`]) and the core's.
#[wasm_bindgen]
pub fn solve(
    interleaved: &[f64],
    settings: &CurveSettings,
    max_magnitude: f64,
    with_system: bool,
) -> Result<SolveResult, SolveError> {
    let points = to_points(interleaved);
    let options = settings.options();
    if with_system {
        points_within(interleaved, max_magnitude)?;
        let spline = spline_core::solve(points, &options?)?;
        return Ok(SolveResult::with_system(spline, points, settings.closed()));
    }
    match options.and_then(|options| spline_core::solve_curve(points, &options)) {
        Ok(curve) if curve.largest_coordinate() <= max_magnitude => {
            Ok(SolveResult::curve_only(curve, settings.closed()))
        }
        solved => {
            points_within(interleaved, max_magnitude)?;
            solved
                .map(|curve| SolveResult::curve_only(curve, settings.closed()))
                .map_err(SolveError::from)
        }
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
    /// The sub-diagonal (lower_0 is the corner `A[0][n-1]` when cyclic).
    Lower,
    /// The main diagonal.
    Diagonal,
    /// The super-diagonal (upper_{n-1} is the corner `A[n-1][0]` when cyclic).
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
/// are not stored: they are a0..a3 converted ([`spline_core::Hermite::bezier`]), which the reader computes.
#[wasm_bindgen]
pub struct SolveResult {
    /// The knots, the slopes (both kinds) and a0..a3 of each interval, back to back.
    curve: Curve,
    /// The C2 family's system and the Thomas algorithm's steps, when asked for.
    system: Option<TridiagonalSystem>,
    /// Whether the last interval joins the last point to the first.
    closed: bool,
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

    /// How many f64s `part` has (0 where the spline does not have it: the system of a cardinal
    /// spline or of a solve without it, the cyclic correction of an open one).
    pub fn length(&self, part: Part) -> usize {
        match self.part(part) {
            View::Numbers(numbers) => numbers.len(),
            View::Vectors(vectors) => 2 * vectors.len(),
        }
    }

    /// P, dP/du and d²P/du² (interleaved: six numbers) at `ubar` on interval `interval`; empty
    /// beyond the last interval. (The other readers of a curve are the second module's, on its
    /// knots and coefficients: crates/spline-later-wasm.)
    pub fn evaluate(&self, interval: usize, ubar: f64) -> Vec<f64> {
        self.interval(interval).map_or_else(Vec::new, |hermite| {
            let HermitePoint {
                value,
                first,
                second,
            } = hermite.evaluate(ubar);
            vec![value.x, value.y, first.x, first.y, second.x, second.y]
        })
    }
}

impl SolveResult {
    /// The curve of `spline` through `points` laid out in one buffer (O(n)), and its system.
    fn with_system(spline: Spline, points: &[DVec2], closed: bool) -> Self {
        Self {
            curve: Curve::of_spline(&spline, points),
            system: spline.system,
            closed,
        }
    }

    /// A curve solved without its system.
    fn curve_only(curve: Curve, closed: bool) -> Self {
        Self {
            curve,
            system: None,
            closed,
        }
    }

    /// The knots u_i.
    #[must_use]
    pub fn knots(&self) -> &[f64] {
        self.curve.knots()
    }

    /// a0..a3 of each interval, interleaved ([`NUMBERS_PER_INTERVAL`] numbers each).
    #[must_use]
    pub fn coefficients(&self) -> &[f64] {
        self.curve.coefficients()
    }

    /// Whether the curve is closed (its last interval joins the last point to the first).
    #[must_use]
    pub fn closed(&self) -> bool {
        self.closed
    }

    /// Interval `index`'s cubic (none beyond the last).
    pub(crate) fn interval(&self, index: usize) -> Option<Hermite> {
        let numbers = self
            .curve
            .coefficients()
            .chunks_exact(NUMBERS_PER_INTERVAL)
            .nth(index)?;
        let bounds = self.curve.knots().get(index..index + 2)?;
        Some(hermite_of(numbers, bounds))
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

/// The uniform cubic B-spline on the control points `points` (interleaved), read like a solve's
/// result: its joints' knots 0, 1, .., the slopes there and a0..a3 of each segment
/// ([`spline_core::uniform_bspline`]); no system. The points are checked against ±`max_magnitude`
/// first, as for [`solve()`].
///
/// # Errors
/// [`crate::BEYOND_LIMIT`] and the core's.
#[wasm_bindgen]
pub fn uniform_bspline(
    points: &[f64],
    closed: bool,
    max_magnitude: f64,
) -> Result<SolveResult, SolveError> {
    let points = points_within(points, max_magnitude)?;
    spline_core::uniform_bspline(points, closed)
        .map(|spline| SolveResult::with_system(spline, points, closed))
        .map_err(SolveError::from)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::{MethodCode, ParametrizationCode, BEYOND_LIMIT};

    pub(crate) const SQUARE: [f64; 8] = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];

    /// The typed entry's limit of every coordinate (web/src/core/limits.ts).
    pub(crate) const LIMIT: f64 = 1e9;

    /// The settings of a curve with none of its method's numbers ([`CurveSettings::new`]).
    pub(crate) fn settings(
        closed: bool,
        parametrization: ParametrizationCode,
        method: MethodCode,
    ) -> CurveSettings {
        CurveSettings::new(closed, parametrization, method)
    }

    /// The settings' setters, chained.
    trait Chained {
        fn with_tension(self, tension: f64) -> Self;
        fn with_end_slopes(self, end_slopes: &[f64]) -> Self;
        fn with_knot_shapes(self, knot_shapes: &[f64]) -> Self;
    }

    impl Chained for CurveSettings {
        fn with_tension(mut self, tension: f64) -> Self {
            self.set_tension(tension);
            self
        }

        fn with_end_slopes(mut self, end_slopes: &[f64]) -> Self {
            self.set_end_slopes(end_slopes);
            self
        }

        fn with_knot_shapes(mut self, knot_shapes: &[f64]) -> Self {
            self.set_knot_shapes(knot_shapes);
            self
        }
    }

    /// The numbers of `part`, as JavaScript reads them.
    pub(crate) fn part(result: &SolveResult, part: Part) -> Vec<f64> {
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
            &settings(false, ParametrizationCode::Uniform, MethodCode::Natural),
            LIMIT,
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
                &settings(true, ParametrizationCode::Chordal, MethodCode::Natural),
                LIMIT,
                with_system,
            )
            .expect("a square solves")
        };
        let (full, curve) = (solved(true), solved(false));
        for which in [Part::Knots, Part::Slopes, Part::Coefficients] {
            assert_eq!(part(&curve, which), part(&full, which), "{which:?}");
        }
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
                &settings(false, ParametrizationCode::Uniform, method).with_knot_shapes(shapes),
                LIMIT,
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
            &settings(true, ParametrizationCode::Uniform, MethodCode::Natural),
            LIMIT,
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
            &settings(true, ParametrizationCode::Chordal, MethodCode::Natural),
            LIMIT,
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
            &settings(false, ParametrizationCode::Uniform, MethodCode::Cardinal).with_tension(1.0),
            LIMIT,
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
            &settings(false, ParametrizationCode::Uniform, MethodCode::Clamped)
                .with_end_slopes(&[1.0, 0.0]),
            LIMIT,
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
            &settings(false, ParametrizationCode::Chordal, MethodCode::Natural),
            LIMIT,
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
    fn a_coordinate_beyond_the_limit_is_named_before_the_core_s_errors() {
        // Too few points, and P0 is NaN: the finite number beyond the limit is named first.
        let points = [f64::NAN, 0.0, 1.0, -2e9];
        let natural = settings(false, ParametrizationCode::Chordal, MethodCode::Natural);
        let error = solve(&points, &natural, LIMIT, false)
            .err()
            .expect("y of P1 is beyond ±1e9");
        assert_eq!(error.code(), BEYOND_LIMIT);
        assert_eq!(
            (error.index(), error.axis(), error.value()),
            (Some(1), Some(1), Some(-2e9))
        );
        let error = solve(&points[..2], &natural, LIMIT, false)
            .err()
            .expect("one point is too few");
        assert_eq!(
            (error.code(), error.axis()),
            ("too-few-points".into(), None)
        );
        let error = uniform_bspline(&[0.0, 0.0, 1.0, 1.0, 2.0, 0.0, 3e9, 1.0], false, LIMIT)
            .err()
            .expect("x of P3 is beyond ±1e9");
        assert_eq!((error.index(), error.axis()), (Some(3), Some(0)));
        let points = [0.0, 0.0, f64::INFINITY, 0.0, 2.0, 0.0];
        let error = solve(&points, &natural, LIMIT, false)
            .err()
            .expect("an infinite coordinate");
        assert_eq!(
            (error.code(), error.index()),
            ("non-finite-coordinate".into(), Some(1))
        );
    }

    #[test]
    fn a_uniform_bspline_reads_like_a_curve_without_a_system() {
        let result = uniform_bspline(&SQUARE, true, LIMIT).expect("a closed square");
        assert_eq!(part(&result, Part::Knots), [0.0, 1.0, 2.0, 3.0, 4.0]);
        assert_eq!(
            part(&result, Part::Coefficients).len(),
            4 * NUMBERS_PER_INTERVAL
        );
        assert!(part(&result, Part::Diagonal).is_empty());
        let error = uniform_bspline(&SQUARE[..6], false, LIMIT)
            .err()
            .expect("three points are too few open");
        assert_eq!(
            (error.code(), error.needed()),
            ("too-few-points".into(), Some(4))
        );
    }
}
