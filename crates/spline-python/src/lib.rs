//! `spline_lab._core`: spline-core's solve for Python, as the Jupyter widget's kernel and
//! `spline_lab.solve` call it (python/src/spline_lab/core.py names the settings and checks them
//! first, as the editor's link codec does).
//!
//! One function, [`solve`], with the core's names: `method` one of `finite-difference`,
//! `cardinal`, `natural`, `clamped`, `not-a-knot`, `kochanek-bartels`, `monotone`, `akima`;
//! `parametrization` one of `uniform`, `chordal`, `centripetal`, `custom` or `function` (the
//! function mode y(x)). A name the core does not know, or a curve it cannot solve, raises
//! `ValueError` with the core's sentence (spline-core's `SplineError` as it displays).

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use spline_core::{DVec2, Method, Options, Parametrization, Spline, TensionContinuityBias};

/// An (x, y) pair as Python sees it.
type Pair = (f64, f64);

/// The C² family's system: lower, diagonal, upper, rhs (one pair per row), cyclic.
type System = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<Pair>, bool);

/// What [`solve`] returns: knots; slopes m_i (m_i⁺ for Kochanek–Bartels); the incoming slopes
/// m_i⁻ of a method with one-sided slopes, else None; each interval's [a0, a1, a2, a3]; the
/// system, else None.
type Solved = (
    Vec<f64>,
    Vec<Pair>,
    Option<Vec<Pair>>,
    Vec<[Pair; 4]>,
    Option<System>,
);

fn pair(vector: DVec2) -> Pair {
    (vector.x, vector.y)
}

fn vector((x, y): Pair) -> DVec2 {
    DVec2::new(x, y)
}

/// `name` unknown among `known`: a ValueError that lists them.
fn unknown(what: &str, name: &str, known: &[&str]) -> PyErr {
    let names = known
        .iter()
        .map(|known| format!("'{known}'"))
        .collect::<Vec<_>>()
        .join(", ");
    PyValueError::new_err(format!("{what} must be one of {names}, not '{name}'."))
}

/// The core's parametrization of `name`.
fn parametrization_of(name: &str, alpha: f64, knots: Vec<f64>) -> PyResult<Parametrization> {
    Ok(match name {
        "uniform" => Parametrization::Uniform,
        "chordal" => Parametrization::Chordal,
        "centripetal" => Parametrization::Centripetal { alpha },
        "custom" => Parametrization::Custom(knots),
        "function" => Parametrization::FunctionOfX,
        _ => {
            let known = ["uniform", "chordal", "centripetal", "custom", "function"];
            return Err(unknown("parametrization", name, &known));
        }
    })
}

/// The core's method of `name`; `end_slopes` are read for `clamped`, `knot_shapes` (t, c, b per
/// knot) for `kochanek-bartels`.
fn method_of(
    name: &str,
    tension: f64,
    end_slopes: (Pair, Pair),
    knot_shapes: &[(f64, f64, f64)],
) -> PyResult<Method> {
    Ok(match name {
        "finite-difference" => Method::FiniteDifference,
        "cardinal" => Method::Cardinal { tension },
        "natural" => Method::Natural,
        "clamped" => Method::Clamped {
            start: vector(end_slopes.0),
            end: vector(end_slopes.1),
        },
        "not-a-knot" => Method::NotAKnot,
        "kochanek-bartels" => Method::KochanekBartels(
            knot_shapes
                .iter()
                .map(|&(tension, continuity, bias)| TensionContinuityBias {
                    tension,
                    continuity,
                    bias,
                })
                .collect(),
        ),
        "monotone" => Method::Monotone,
        "akima" => Method::Akima,
        _ => {
            let known = [
                "finite-difference",
                "cardinal",
                "natural",
                "clamped",
                "not-a-knot",
                "kochanek-bartels",
                "monotone",
                "akima",
            ];
            return Err(unknown("method", name, &known));
        }
    })
}

/// The spline's numbers as Python values ([`Solved`]).
fn solved(spline: Spline) -> Solved {
    let pairs = |vectors: &[DVec2]| vectors.iter().copied().map(pair).collect::<Vec<_>>();
    let coefficients = spline
        .intervals
        .iter()
        .map(|interval| interval.a.map(pair))
        .collect();
    let system = spline.system.map(|system| {
        let rhs = pairs(&system.rhs);
        (
            system.lower,
            system.diagonal,
            system.upper,
            rhs,
            system.cyclic,
        )
    });
    (
        spline.knots,
        pairs(&spline.slopes),
        spline.incoming_slopes.as_deref().map(pairs),
        coefficients,
        system,
    )
}

/// Solves the spline through `points` with spline-core (see the module's documentation for the
/// names); raises ValueError with the core's sentence when it cannot be solved.
#[pyfunction]
#[pyo3(signature = (points, *, method, parametrization, closed, alpha, knots, tension, end_slopes, knot_shapes))]
#[allow(clippy::too_many_arguments)] // Python's keywords, one per setting
fn solve(
    points: Vec<Pair>,
    method: &str,
    parametrization: &str,
    closed: bool,
    alpha: f64,
    knots: Vec<f64>,
    tension: f64,
    end_slopes: (Pair, Pair),
    knot_shapes: Vec<(f64, f64, f64)>,
) -> PyResult<Solved> {
    let options = Options {
        closed,
        parametrization: parametrization_of(parametrization, alpha, knots)?,
        method: method_of(method, tension, end_slopes, &knot_shapes)?,
    };
    let points: Vec<DVec2> = points.into_iter().map(vector).collect();
    spline_core::solve(&points, &options)
        .map(solved)
        .map_err(|error| PyValueError::new_err(error.to_string()))
}

/// The module `spline_lab._core`.
#[pymodule]
fn _core(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_function(wrap_pyfunction!(solve, module)?)
}
