//! Slope methods: each a pure function from points and knots to the slopes m_i = dP/du.

mod cardinal;
mod finite_difference;
mod natural;

/// Tension of the Catmull-Rom spline, the default cardinal spline.
pub const DEFAULT_TENSION: f64 = 0.0;

/// How the slopes m_i at the knots are computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// The plain average of the two secant slopes; one-sided at the ends.
    FiniteDifference,
    /// (1 - c) times the Catmull-Rom tangent: c = 0 Catmull-Rom, c = 1 the zigzag polyline.
    Cardinal {
        /// The tension c (the course's range is [0, 1]).
        tension: f64,
    },
    /// C2 spline with zero second derivative at both ends.
    Natural,
    /// C2 spline with given first derivatives dP/du at the first and last knot.
    Clamped {
        /// m_0.
        start: glam::DVec2,
        /// m_{n-1}.
        end: glam::DVec2,
    },
    /// C2 spline whose third derivative is continuous at u_1 and u_{n-2}.
    NotAKnot,
}
