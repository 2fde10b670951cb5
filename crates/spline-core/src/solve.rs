//! The one entry point: validate once, then knots, slopes and Hermite coefficients.

use glam::DVec2;

use crate::{Hermite, Method, Parametrization, SplineError, TridiagonalSystem};

/// How to make the curve through the points.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Closed curve: an extra interval from the last point back to the first (P_n = P_0).
    pub closed: bool,
    /// How the knots u_i are chosen.
    pub parametrization: Parametrization,
    /// How the slopes m_i are computed.
    pub method: Method,
}

/// A solved spline: knots, slopes and one [`Hermite`] per interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline {
    /// u_0 = 0 < u_1 < ...: n knots for an open curve, n + 1 for a closed one.
    pub knots: Vec<f64>,
    /// m_i = dP/du at each knot u_i, i in 0..n (a closed curve has n slopes).
    pub slopes: Vec<DVec2>,
    /// Interval i joins P_i and P_{i+1} (P_n = P_0 when closed): n - 1 open, n closed.
    pub intervals: Vec<Hermite>,
    /// For the C2 methods (natural, clamped, not-a-knot, closed natural): the system solved.
    pub system: Option<TridiagonalSystem>,
}

/// Computes the spline through `points`, validating the input first (see [`SplineError`]).
///
/// Closed curves with a C2 method are periodic: every row of the system is an interior row with
/// wrapped indices, whatever end condition the method names.
pub fn solve(points: &[DVec2], options: &Options) -> Result<Spline, SplineError> {
    unimplemented!("{points:?} {options:?}")
}
