//! The second wasm module, which the page fetches after its first paint (the first screen's
//! module, `spline-wasm`, holds only the solve): the exercises ([`exercises`], over
//! `spline-exercises`) and the readers of the views below the first screen ([`readers`]: arc
//! lengths, samples, the description and the overshoots of a curve; [`forms`]: one interval's
//! forms, de Casteljau, a B-spline segment), on a [`HeldCurve`] made from a solve's knots and
//! coefficients (copied in once per solved curve that such a view reads).
//!
//! It shares the boundary types of `spline-wasm` ([`spline_wasm::SolveError`],
//! [`spline_wasm::CurveSettings`]), built here without the solve. No `web-sys` or `js-sys`.
#![forbid(unsafe_code)]

pub mod exercises;
pub mod forms;
pub mod readers;

pub use exercises::*;
pub use forms::*;
pub use readers::*;
