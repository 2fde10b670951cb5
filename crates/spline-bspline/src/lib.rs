//! B-splines and NURBS as the Spline Lab course continues past the Hermite splines: the same four
//! steps (instantiate with a degree and a knot vector, set the control points and weights,
//! evaluate, draw).
//!
//! - Knot vectors ([`knot_vector`], [`KnotKind`]: clamped, uniform, periodic, custom) and their
//!   checks ([`check_knots`]).
//! - The basis N_{i,p}(u) by Cox–de Boor and its derivatives ([`basis_function`],
//!   [`basis_derivatives`], [`cox_de_boor_table`]).
//! - The curve, polynomial or rational through homogeneous coordinates ([`BSpline`]): values and
//!   derivatives, and de Boor's algorithm with each affine combination recorded
//!   ([`BSpline::de_boor`]).
//! - Boehm's knot insertion ([`BSpline::insert_knot`]), the piecewise Bézier form
//!   ([`BSpline::bezier_spans`]) and each cubic span's Hermite a0..a3 ([`BSpline::hermite_spans`]).
//! - The circle and the ellipse, exactly ([`circle`], [`ellipse`]).
//! - The bridge: the interpolating cubic B-spline, whose control points solve a tridiagonal
//!   system and which is spline-core's natural, clamped or not-a-knot spline ([`interpolate`]).
//!
//! ```
//! use spline_bspline::{BSpline, KnotKind, DVec2};
//! let control = vec![DVec2::new(0.0, 0.0), DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(4.0, 0.0)];
//! let curve = BSpline::with_kind(3, &KnotKind::Clamped, control, None).unwrap();
//! assert_eq!(curve.evaluate(0.0).unwrap(), DVec2::new(0.0, 0.0));
//! ```
#![forbid(unsafe_code)]
#![warn(clippy::must_use_candidate)]

mod basis;
mod curve;
mod de_boor;
mod error;
mod insert;
mod interpolate;
mod knots;
mod presets;

pub use basis::{basis_derivatives, basis_function, cox_de_boor_table, nonzero_basis};
pub use curve::{BSpline, CurvePoint};
pub use de_boor::{DeBoor, DeBoorStep};
pub use error::BSplineError;
pub use glam::DVec2;
pub use insert::{power_coefficients, BezierSpan, KnotInsertion};
pub use interpolate::{interpolate, EndCondition, Interpolation, MIN_POINTS_NOT_A_KNOT_BSPLINE};
pub use knots::{
    check_degree, check_knots, find_span, knot_vector, multiplicity, KnotKind, MAX_DEGREE,
};
pub use presets::{circle, ellipse, CORNER_WEIGHT};
