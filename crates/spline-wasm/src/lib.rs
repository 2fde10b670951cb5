//! The thin WebAssembly layer over `spline-core`: one [`solve()`] call per curve over flat arrays.
//!
//! Points, slopes and right-hand sides cross the boundary interleaved (x0, y0, x1, y1, ...). A
//! solved spline comes back as a [`SolveResult`] that tells where each [`Part`] lies in the
//! module's memory, so that JavaScript reads each part in place through a typed-array view (the
//! curve's parts lie back to back in one buffer; the system's are the core's own arrays, kept only
//! when the solve is asked for them) until it frees the result; bad input comes back as a thrown
//! [`SolveError`] carrying the core's stable code, its sentence template and the numbers for the
//! template's placeholders. Nothing here formats a number or a message: the TypeScript wrapper
//! (web/src/core/index.ts) fills the template, so the module carries no `core::fmt` for it (what
//! `core::fmt` it has is std's panic machinery).
//!
//! This is the first screen's module: [`mod@solve`] (the solve, its result and P, P', P'' at one
//! ū) and [`settings`] (a curve's settings as codes, one [`CurveSettings`] type read back). What
//! the page needs only after its first paint, the exercises and the readers of the views below the
//! first screen (samples, arc lengths, the description, the forms), is a second module
//! (`crates/spline-later-wasm`), which depends on this crate without its `curve` feature: then
//! only [`SolveError`], [`settings`] and the helpers below are built, what both modules share. No `web-sys` or `js-sys`: nothing here touches the browser
//! or JavaScript objects.
#![forbid(unsafe_code)]

use spline_core::{DVec2, Hermite, SplineError};
use wasm_bindgen::prelude::wasm_bindgen;

pub mod settings;
#[cfg(feature = "curve")]
pub mod solve;

pub use settings::{CurveSettings, MethodCode, ParametrizationCode};
#[cfg(feature = "curve")]
pub use solve::*;

/// Why a solve or an exercise failed, thrown to JavaScript: the core's [`SplineError`] (or the
/// exercises' error, in the exercise module) taken apart into its code, its template and the values of the
/// template's placeholders (`{index}`, `{next}`, `{needed}`, `{got}`), for the TypeScript wrapper
/// to turn into a sentence; or a coordinate beyond the limits ([`SolveError::beyond_limit`]).
#[wasm_bindgen]
#[derive(Debug)]
pub struct SolveError {
    code: &'static str,
    template: &'static str,
    index: Option<usize>,
    /// `{next}`, `{needed}` and `{got}`.
    details: [Option<usize>; 3],
    /// The coordinate refused (0 for x, 1 for y) and its value, for [`BEYOND_LIMIT`].
    refused: Option<(usize, f64)>,
}

/// The code of a point's coordinate beyond ±`max_magnitude` ([`SolveError::beyond_limit`]); the
/// TypeScript wrapper says it with the same sentence as for every other number beyond the limits.
pub const BEYOND_LIMIT: &str = "beyond-limit";

impl From<SplineError> for SolveError {
    fn from(error: SplineError) -> Self {
        Self::taken_apart(
            error.code(),
            error.template(),
            error.index(),
            error.details(),
        )
    }
}

impl SolveError {
    /// The error of `code` and `template` with the values of its `{index}` and of its `{next}`,
    /// `{needed}` and `{got}` placeholders (`details`).
    pub fn taken_apart(
        code: &'static str,
        template: &'static str,
        index: Option<usize>,
        details: [Option<usize>; 3],
    ) -> Self {
        Self {
            code,
            template,
            index,
            details,
            refused: None,
        }
    }

    /// Coordinate `axis` (0 for x, 1 for y) of point `index` is `value`, beyond the limit.
    #[must_use]
    pub fn beyond_limit(index: usize, axis: usize, value: f64) -> Self {
        Self {
            refused: Some((axis, value)),
            ..Self::taken_apart(
                BEYOND_LIMIT,
                "Coordinate {axis} of point P{index} is {value}, beyond the limit.",
                Some(index),
                [None; 3],
            )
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

    /// The coordinate beyond the limit (0 for x, 1 for y), for [`BEYOND_LIMIT`].
    pub fn axis(&self) -> Option<usize> {
        self.refused.map(|(axis, _)| axis)
    }

    /// The number beyond the limit, for [`BEYOND_LIMIT`].
    pub fn value(&self) -> Option<f64> {
        self.refused.map(|(_, value)| value)
    }
}

/// The points of `interleaved` (see [`to_points`]) once no finite number is beyond
/// ±`max_magnitude`, checked in one pass without a branch; only when one may be, a second look
/// names the first ([`SolveError::beyond_limit`]). NaN and infinities pass, for the core to name
/// as non-finite after its own first checks (the order of the errors the typed entry documents: a
/// number beyond the limit, then the core's).
///
/// # Errors
/// [`SolveError::beyond_limit`] for the first finite coordinate beyond ±`max_magnitude`.
pub fn points_within(interleaved: &[f64], max_magnitude: f64) -> Result<&[DVec2], SolveError> {
    let within = interleaved.iter().fold(true, |within, value| {
        within & (value.abs() <= max_magnitude)
    });
    if !within {
        let beyond = interleaved
            .iter()
            .position(|value| value.is_finite() && value.abs() > max_magnitude);
        if let Some(at) = beyond {
            return Err(SolveError::beyond_limit(at / 2, at % 2, interleaved[at]));
        }
    }
    Ok(to_points(interleaved))
}

/// Points as they cross the boundary, interleaved.
pub fn interleaved(points: &[DVec2]) -> Vec<f64> {
    flat_points(points).collect()
}

/// The numbers of `points`, interleaved (x0, y0, x1, y1, ...).
pub fn flat_points(points: &[DVec2]) -> impl Iterator<Item = f64> + '_ {
    points.iter().flat_map(|point| [point.x, point.y])
}

/// Interleaved x, y pairs read in place as points (`DVec2` is `repr(C)`: x then y, aligned as
/// f64), without a copy; a trailing odd number is dropped.
pub fn to_points(interleaved: &[f64]) -> &[DVec2] {
    let even = &interleaved[..interleaved.len() & !1];
    bytemuck::try_cast_slice(even).unwrap_or(&[])
}

/// The cubic of an interval from its [`spline_core::NUMBERS_PER_INTERVAL`] coefficients a0..a3
/// (interleaved) and the two knots u_i, u_{i+1} that bound it (h_i = u_{i+1} - u_i).
#[must_use]
pub fn hermite_of(numbers: &[f64], bounds: &[f64]) -> Hermite {
    Hermite {
        a: [
            DVec2::new(numbers[0], numbers[1]),
            DVec2::new(numbers[2], numbers[3]),
            DVec2::new(numbers[4], numbers[5]),
            DVec2::new(numbers[6], numbers[7]),
        ],
        h: bounds[1] - bounds[0],
    }
}
