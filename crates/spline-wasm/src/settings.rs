//! A curve's settings across the boundary, both ways, as one type, [`CurveSettings`]: the codes
//! of its method and parametrization and the numbers they read, built by JavaScript for a solve
//! (and read into the core's [`Options`]) or made from an exercise's [`Options`] and read back.

use spline_core::{
    DVec2, Method, Options, Parametrization, SplineError, TensionContinuityBias,
    DEFAULT_CENTRIPETAL_ALPHA, DEFAULT_TENSION,
};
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

/// A curve's settings: everything of a curve but its points, as numbers and codes, the one type
/// that carries them across the boundary both ways. JavaScript builds one for a solve
/// ([`CurveSettings::new`] and the setters of the numbers a method or parametrization reads) and
/// passes it to [`crate::solve()`] (the typed entry keeps one and sets it again for each solve); an
/// exercise's curve, or one choice of "which one made this curve", comes back as one, read through
/// the getters.
#[wasm_bindgen]
#[derive(Clone, Debug, PartialEq)]
pub struct CurveSettings {
    closed: bool,
    parametrization: ParametrizationCode,
    /// Read only for centripetal knots (absent: the core's default α, 1/2).
    alpha: Option<f64>,
    /// Read only for custom knots.
    knots: Vec<f64>,
    method: MethodCode,
    /// Read only for cardinal slopes (absent: the core's default tension, 0).
    tension: Option<f64>,
    /// m_0 then m_{n-1}, interleaved; read only for clamped slopes.
    end_slopes: Vec<f64>,
    /// t_i, c_i, b_i of each knot, in threes; read only for Kochanek–Bartels slopes.
    knot_shapes: Vec<f64>,
}

#[wasm_bindgen]
impl CurveSettings {
    /// The settings of a curve that is `closed` or not, with `parametrization` and `method` and
    /// none of their numbers yet (the defaults of α and the tension; no knots, end slopes or knot
    /// shapes).
    #[wasm_bindgen(constructor)]
    #[must_use]
    pub fn new(
        closed: bool,
        parametrization: ParametrizationCode,
        method: MethodCode,
    ) -> CurveSettings {
        Self {
            closed,
            parametrization,
            alpha: None,
            knots: Vec::new(),
            method,
            tension: None,
            end_slopes: Vec::new(),
            knot_shapes: Vec::new(),
        }
    }

    /// Sets whether the curve is closed, its parametrization and its method, and forgets every
    /// number of the settings before (what [`CurveSettings::new`] makes, in place: one object
    /// serves solve after solve).
    pub fn reset(
        &mut self,
        closed: bool,
        parametrization: ParametrizationCode,
        method: MethodCode,
    ) {
        (self.closed, self.parametrization, self.method) = (closed, parametrization, method);
        (self.alpha, self.tension) = (None, None);
        self.knots.clear();
        self.end_slopes.clear();
        self.knot_shapes.clear();
    }

    /// Sets the centripetal exponent α.
    pub fn set_alpha(&mut self, alpha: f64) {
        self.alpha = Some(alpha);
    }

    /// Sets the custom knots.
    pub fn set_knots(&mut self, knots: &[f64]) {
        knots.clone_into(&mut self.knots);
    }

    /// Sets the cardinal tension c.
    pub fn set_tension(&mut self, tension: f64) {
        self.tension = Some(tension);
    }

    /// Sets the clamped end slopes m_0 and m_{n-1}, interleaved (anything but four numbers is
    /// [`spline_core::SplineError::MissingEndSlopes`] when a clamped curve is solved).
    pub fn set_end_slopes(&mut self, end_slopes: &[f64]) {
        end_slopes.clone_into(&mut self.end_slopes);
    }

    /// Sets the tension, continuity and bias of each knot, in threes (one or two trailing
    /// numbers are dropped, as in [`crate::to_points`]; the TypeScript wrapper rejects them).
    pub fn set_knot_shapes(&mut self, knot_shapes: &[f64]) {
        knot_shapes.clone_into(&mut self.knot_shapes);
    }

    /// Whether the curve is closed.
    pub fn closed(&self) -> bool {
        self.closed
    }

    /// The parametrization.
    pub fn parametrization(&self) -> ParametrizationCode {
        self.parametrization
    }

    /// The centripetal exponent α, for centripetal knots.
    pub fn alpha(&self) -> Option<f64> {
        self.alpha
            .filter(|_| self.parametrization == ParametrizationCode::Centripetal)
    }

    /// The custom knots (empty for the other parametrizations).
    pub fn knots(&self) -> Vec<f64> {
        if self.parametrization == ParametrizationCode::Custom {
            self.knots.clone()
        } else {
            Vec::new()
        }
    }

    /// The slope method.
    pub fn method(&self) -> MethodCode {
        self.method
    }

    /// The cardinal tension c, for cardinal slopes.
    pub fn tension(&self) -> Option<f64> {
        self.tension.filter(|_| self.method == MethodCode::Cardinal)
    }

    /// The clamped end slopes m_0 and m_{n-1}, interleaved (empty for the other methods).
    pub fn end_slopes(&self) -> Vec<f64> {
        if self.method == MethodCode::Clamped {
            self.end_slopes.clone()
        } else {
            Vec::new()
        }
    }

    /// The tension, continuity and bias of each knot in threes, for Kochanek–Bartels slopes (empty
    /// for the other methods).
    pub fn knot_shapes(&self) -> Vec<f64> {
        if self.method == MethodCode::KochanekBartels {
            self.knot_shapes.clone()
        } else {
            Vec::new()
        }
    }
}

impl CurveSettings {
    /// The core's [`Options`] of these settings.
    ///
    /// # Errors
    /// [`spline_core::SplineError::MissingEndSlopes`] for clamped slopes without four end-slope
    /// numbers.
    pub fn options(&self) -> Result<Options, SplineError> {
        let parametrization = match self.parametrization {
            ParametrizationCode::Uniform => Parametrization::Uniform,
            ParametrizationCode::Chordal => Parametrization::Chordal,
            ParametrizationCode::Centripetal => Parametrization::Centripetal {
                alpha: self.alpha.unwrap_or(DEFAULT_CENTRIPETAL_ALPHA),
            },
            ParametrizationCode::Custom => Parametrization::Custom(self.knots.clone()),
            ParametrizationCode::FunctionOfX => Parametrization::FunctionOfX,
        };
        let method = match self.method {
            MethodCode::FiniteDifference => Method::FiniteDifference,
            MethodCode::Cardinal => Method::Cardinal {
                tension: self.tension.unwrap_or(DEFAULT_TENSION),
            },
            MethodCode::Natural => Method::Natural,
            MethodCode::NotAKnot => Method::NotAKnot,
            MethodCode::KochanekBartels => {
                Method::KochanekBartels(to_knot_shapes(&self.knot_shapes))
            }
            MethodCode::Monotone => Method::Monotone,
            MethodCode::Akima => Method::Akima,
            MethodCode::Clamped => match *self.end_slopes {
                [start_x, start_y, end_x, end_y] => Method::Clamped {
                    start: DVec2::new(start_x, start_y),
                    end: DVec2::new(end_x, end_y),
                },
                _ => return Err(SplineError::MissingEndSlopes),
            },
        };
        Ok(Options {
            closed: self.closed,
            parametrization,
            method,
        })
    }
}

impl From<Options> for CurveSettings {
    fn from(options: Options) -> Self {
        let (parametrization, alpha, knots) = match options.parametrization {
            Parametrization::Uniform => (ParametrizationCode::Uniform, None, Vec::new()),
            Parametrization::Chordal => (ParametrizationCode::Chordal, None, Vec::new()),
            Parametrization::Centripetal { alpha } => {
                (ParametrizationCode::Centripetal, Some(alpha), Vec::new())
            }
            Parametrization::Custom(knots) => (ParametrizationCode::Custom, None, knots),
            Parametrization::FunctionOfX => (ParametrizationCode::FunctionOfX, None, Vec::new()),
        };
        let mut settings = Self {
            alpha,
            knots,
            ..Self::new(options.closed, parametrization, MethodCode::Natural)
        };
        settings.method = match options.method {
            Method::FiniteDifference => MethodCode::FiniteDifference,
            Method::Cardinal { tension } => {
                settings.tension = Some(tension);
                MethodCode::Cardinal
            }
            Method::Natural => MethodCode::Natural,
            Method::Clamped { start, end } => {
                settings.end_slopes = vec![start.x, start.y, end.x, end.y];
                MethodCode::Clamped
            }
            Method::NotAKnot => MethodCode::NotAKnot,
            Method::KochanekBartels(shapes) => {
                settings.knot_shapes = shapes
                    .iter()
                    .flat_map(|shape| [shape.tension, shape.continuity, shape.bias])
                    .collect();
                MethodCode::KochanekBartels
            }
            Method::Monotone => MethodCode::Monotone,
            Method::Akima => MethodCode::Akima,
        };
        settings
    }
}

/// Numbers in threes (t, c, b) as one [`TensionContinuityBias`] per knot; one or two trailing
/// numbers are dropped (the TypeScript wrapper rejects them), as in [`crate::to_points`].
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_read_back_the_numbers_they_were_made_of() {
        let mut settings =
            CurveSettings::new(true, ParametrizationCode::Centripetal, MethodCode::Clamped);
        settings.set_alpha(0.25);
        settings.set_end_slopes(&[1.0, 2.0, 3.0, 4.0]);
        settings.set_tension(0.5);
        let read_back = CurveSettings::from(settings.options().expect("four end-slope numbers"));
        for settings in [&settings, &read_back] {
            assert!(settings.closed());
            assert_eq!(settings.parametrization(), ParametrizationCode::Centripetal);
            assert_eq!(settings.alpha(), Some(0.25));
            assert_eq!(settings.method(), MethodCode::Clamped);
            assert_eq!(settings.end_slopes(), [1.0, 2.0, 3.0, 4.0]);
            assert_eq!(settings.tension(), None, "clamped slopes read no tension");
            assert!(settings.knots().is_empty() && settings.knot_shapes().is_empty());
        }
        settings.reset(
            false,
            ParametrizationCode::Uniform,
            MethodCode::KochanekBartels,
        );
        settings.set_knot_shapes(&[0.5, -0.5, 0.25, 0.0, 0.0, 0.0, 1.0]);
        let options = settings.options().expect("no end slopes needed");
        assert_eq!(
            CurveSettings::from(options).knot_shapes(),
            [0.5, -0.5, 0.25, 0.0, 0.0, 0.0]
        );
        assert_eq!(settings.alpha(), None, "reset forgets α");
        settings.reset(false, ParametrizationCode::Uniform, MethodCode::Clamped);
        settings.set_end_slopes(&[1.0, 0.0]);
        assert_eq!(settings.options(), Err(SplineError::MissingEndSlopes));
    }
}
