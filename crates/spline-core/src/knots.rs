//! Parametrizations: the knots u_i at which the curve passes through the points.

use glam::DVec2;

use crate::SplineError;

/// The exponent α of the centripetal parametrization: steps of |P_{i+1} - P_i|^α with α = 1/2.
pub const DEFAULT_CENTRIPETAL_ALPHA: f64 = 0.5;

/// How the knots u_0 = 0 < u_1 < ... are chosen ("the result depends on the parametrization!").
#[derive(Clone, Debug, PartialEq)]
pub enum Parametrization {
    /// u_i = i.
    Uniform,
    /// u_{i+1} = u_i + |P_{i+1} - P_i|.
    Chordal,
    /// u_{i+1} = u_i + |P_{i+1} - P_i|^α, α in [0, 1] (α = 1/2 is the classic centripetal).
    Centripetal {
        /// The exponent α.
        alpha: f64,
    },
    /// Knots given by the user, strictly increasing; n + 1 of them for a closed curve.
    Custom(Vec<f64>),
}

/// The knots u_i for `points` (n of them open, n + 1 closed, where the last step returns to P_0).
pub fn knots(points: &[DVec2], closed: bool, parametrization: &Parametrization) -> Result<Vec<f64>, SplineError> {
    unimplemented!("{points:?} {closed} {parametrization:?}")
}
