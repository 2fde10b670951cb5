//! A curve's settings across the boundary: the codes of its method and parametrization, read into
//! [`Options`] for a solve (`options_of`) and read back out of an exercise's [`Options`] through
//! one type, [`CurveSettings`], whatever the exercise.

use spline_core::{Method, Options, Parametrization};
#[cfg(feature = "curve")]
use spline_core::{TensionContinuityBias, DEFAULT_CENTRIPETAL_ALPHA, DEFAULT_TENSION};
use wasm_bindgen::prelude::wasm_bindgen;

#[cfg(feature = "curve")]
use crate::SolveError;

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

/// The numbers of a curve's settings as [`crate::solve()`] takes them.
#[cfg(feature = "curve")]
pub(crate) struct SettingNumbers<'a> {
    pub closed: bool,
    pub parametrization: ParametrizationCode,
    /// Read only for centripetal knots (absent: [`DEFAULT_CENTRIPETAL_ALPHA`]).
    pub alpha: Option<f64>,
    /// Read only for custom knots.
    pub knots: &'a [f64],
    pub method: MethodCode,
    /// Read only for cardinal slopes (absent: [`DEFAULT_TENSION`]).
    pub tension: Option<f64>,
    /// m_0 then m_{n-1}, interleaved; read only for clamped slopes.
    pub end_slopes: &'a [f64],
    /// t_i, c_i, b_i of each knot, in threes; read only for Kochanek–Bartels slopes.
    pub knot_shapes: &'a [f64],
}

/// The [`Options`] of `numbers`.
///
/// # Errors
/// [`spline_core::SplineError::MissingEndSlopes`] for clamped slopes without four end-slope numbers.
#[cfg(feature = "curve")]
pub(crate) fn options_of(numbers: &SettingNumbers<'_>) -> Result<Options, SolveError> {
    let parametrization = match numbers.parametrization {
        ParametrizationCode::Uniform => Parametrization::Uniform,
        ParametrizationCode::Chordal => Parametrization::Chordal,
        ParametrizationCode::Centripetal => Parametrization::Centripetal {
            alpha: numbers.alpha.unwrap_or(DEFAULT_CENTRIPETAL_ALPHA),
        },
        ParametrizationCode::Custom => Parametrization::Custom(numbers.knots.to_vec()),
        ParametrizationCode::FunctionOfX => Parametrization::FunctionOfX,
    };
    let method = match numbers.method {
        MethodCode::FiniteDifference => Method::FiniteDifference,
        MethodCode::Cardinal => Method::Cardinal {
            tension: numbers.tension.unwrap_or(DEFAULT_TENSION),
        },
        MethodCode::Natural => Method::Natural,
        MethodCode::NotAKnot => Method::NotAKnot,
        MethodCode::KochanekBartels => Method::KochanekBartels(to_knot_shapes(numbers.knot_shapes)),
        MethodCode::Monotone => Method::Monotone,
        MethodCode::Akima => Method::Akima,
        MethodCode::Clamped => match *numbers.end_slopes {
            [start_x, start_y, end_x, end_y] => Method::Clamped {
                start: glam::DVec2::new(start_x, start_y),
                end: glam::DVec2::new(end_x, end_y),
            },
            _ => return Err(spline_core::SplineError::MissingEndSlopes.into()),
        },
    };
    Ok(Options {
        closed: numbers.closed,
        parametrization,
        method,
    })
}

/// Numbers in threes (t, c, b) as one [`TensionContinuityBias`] per knot; one or two trailing
/// numbers are dropped (the TypeScript wrapper rejects them), as in [`crate::to_points`].
#[cfg(feature = "curve")]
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

/// A curve's settings (everything of a curve but its points), read through the getters that are
/// the arguments of [`crate::solve()`]: an exercise's curve, or one choice of "which one made this
/// curve".
#[wasm_bindgen]
pub struct CurveSettings {
    options: Options,
}

impl From<Options> for CurveSettings {
    fn from(options: Options) -> Self {
        Self { options }
    }
}

#[wasm_bindgen]
impl CurveSettings {
    /// Whether the curve is closed.
    pub fn closed(&self) -> bool {
        self.options.closed
    }

    /// The parametrization.
    pub fn parametrization(&self) -> ParametrizationCode {
        match self.options.parametrization {
            Parametrization::Uniform => ParametrizationCode::Uniform,
            Parametrization::Chordal => ParametrizationCode::Chordal,
            Parametrization::Centripetal { .. } => ParametrizationCode::Centripetal,
            Parametrization::Custom(_) => ParametrizationCode::Custom,
            Parametrization::FunctionOfX => ParametrizationCode::FunctionOfX,
        }
    }

    /// The centripetal exponent α, for centripetal knots.
    pub fn alpha(&self) -> Option<f64> {
        match self.options.parametrization {
            Parametrization::Centripetal { alpha } => Some(alpha),
            _ => None,
        }
    }

    /// The custom knots (empty for the other parametrizations).
    pub fn knots(&self) -> Vec<f64> {
        match &self.options.parametrization {
            Parametrization::Custom(knots) => knots.clone(),
            _ => Vec::new(),
        }
    }

    /// The slope method.
    pub fn method(&self) -> MethodCode {
        match self.options.method {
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

    /// The cardinal tension c, for cardinal slopes.
    pub fn tension(&self) -> Option<f64> {
        match self.options.method {
            Method::Cardinal { tension } => Some(tension),
            _ => None,
        }
    }

    /// The clamped end slopes m_0 and m_{n-1}, interleaved (empty for the other methods).
    pub fn end_slopes(&self) -> Vec<f64> {
        match self.options.method {
            Method::Clamped { start, end } => vec![start.x, start.y, end.x, end.y],
            _ => Vec::new(),
        }
    }

    /// The tension, continuity and bias of each knot in threes, for Kochanek–Bartels slopes (empty
    /// for the other methods).
    pub fn knot_shapes(&self) -> Vec<f64> {
        match &self.options.method {
            Method::KochanekBartels(shapes) => shapes
                .iter()
                .flat_map(|shape| [shape.tension, shape.continuity, shape.bias])
                .collect(),
            _ => Vec::new(),
        }
    }
}

#[cfg(all(test, feature = "curve"))]
mod tests {
    use super::*;

    #[test]
    fn settings_read_back_the_numbers_they_were_made_of() {
        let numbers = SettingNumbers {
            closed: true,
            parametrization: ParametrizationCode::Centripetal,
            alpha: Some(0.25),
            knots: &[],
            method: MethodCode::Clamped,
            tension: None,
            end_slopes: &[1.0, 2.0, 3.0, 4.0],
            knot_shapes: &[],
        };
        let settings = CurveSettings::from(options_of(&numbers).expect("four end-slope numbers"));
        assert!(settings.closed());
        assert_eq!(settings.parametrization(), ParametrizationCode::Centripetal);
        assert_eq!(settings.alpha(), Some(0.25));
        assert_eq!(settings.method(), MethodCode::Clamped);
        assert_eq!(settings.end_slopes(), [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(settings.tension(), None);
        assert!(settings.knots().is_empty() && settings.knot_shapes().is_empty());
        let shapes = SettingNumbers {
            method: MethodCode::KochanekBartels,
            knot_shapes: &[0.5, -0.5, 0.25, 0.0, 0.0, 0.0, 1.0],
            ..numbers
        };
        let settings = CurveSettings::from(options_of(&shapes).expect("no end slopes needed"));
        assert_eq!(settings.knot_shapes(), [0.5, -0.5, 0.25, 0.0, 0.0, 0.0]);
    }
}
