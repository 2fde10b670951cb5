//! Cubic Hermite splines as the Spline Lab course teaches them (`docs/MATH.md` of the repository is the specification).
//!
//! The pipeline is the course's: choose knots u_i from the points ([`knots()`]), compute a slope
//! m_i = dP/du at every knot with one of the slope methods ([`Method`]), then turn each interval's
//! end points and slopes into the local cubic a0 + a1 ū + a2 ū² + a3 ū³ ([`Hermite`]).
//! The C2 methods also return the tridiagonal system they solved and the Thomas algorithm's
//! steps ([`TridiagonalSystem`], [`ThomasSteps`]), so that a front end can show them.
//! One interval's cubic also has a Hermite and a Bézier form, with the basis matrices between the
//! three and de Casteljau's construction ([`hermite_to_power`], [`de_casteljau`]); the uniform cubic
//! B-spline on the same points is the approximating curve to compare with ([`uniform_bspline`]).
//!
//! ```
//! use spline_core::{solve, DVec2, Method, Options, Parametrization};
//! let points = [DVec2::new(0.0, 0.0), DVec2::new(1.0, 2.0), DVec2::new(3.0, 1.0)];
//! let options = Options { closed: false, parametrization: Parametrization::Uniform, method: Method::Natural };
//! let spline = solve(&points, &options).unwrap();
//! assert_eq!(spline.intervals.len(), 2);
//! ```
#![forbid(unsafe_code)]
// Every pure function and constructor says that its result is the point of calling it, as glam's do.
#![warn(clippy::must_use_candidate)]

mod accuracy;
mod arc_length;
mod bspline;
mod curve;
mod describe;
mod error;
mod finite;
mod forms;
mod hermite;
mod knots;
mod slopes;
mod solve;
mod tridiagonal;

pub use accuracy::MAX_TRUSTED_DIGITS;
pub use arc_length::points_at_equal_lengths;
pub use bspline::{
    bspline_min_points, bspline_segment_points, uniform_bspline, BSPLINE_TO_BEZIER,
    BSPLINE_TO_POWER, MIN_POINTS_BSPLINE_CLOSED, MIN_POINTS_BSPLINE_OPEN,
};
pub use curve::{solve_curve, trusted_digits, Curve, NUMBERS_PER_INTERVAL};
pub use describe::{
    describe, describe_intervals, overshoots, quadratic_roots_inside, Axis, Continuity, Crossing,
    Cusp, Description, Extremum, Inflection, Joint, Overshoot, Piece, Trend, DESCRIPTION_TOLERANCE,
    MAX_COMPARISONS, MAX_CROSSINGS,
};
pub use error::{fill_template, SplineError};
pub use forms::{
    apply, bezier_to_hermite, de_casteljau, hermite_to_bezier, hermite_to_power, multiply, Basis,
    DeCasteljau, HermiteForm, BEZIER_TO_POWER, POWER_TO_BEZIER,
};
pub use glam::DVec2;
pub use hermite::{Hermite, HermitePoint};
pub use knots::{
    knots, Parametrization, DEFAULT_CENTRIPETAL_ALPHA, MIN_POINTS_CLOSED, MIN_POINTS_OPEN,
};
pub use slopes::{Method, TensionContinuityBias, DEFAULT_TENSION, MIN_POINTS_NOT_A_KNOT};
pub use solve::{solve, Options, Sample, Spline};
pub use tridiagonal::{CyclicCorrection, ThomasSteps, TridiagonalSystem};
