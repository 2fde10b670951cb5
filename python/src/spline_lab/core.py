"""``solve``: Spline Lab's Rust core in Python, without a browser.

    >>> from spline_lab import solve
    >>> spline = solve([(0, 0), (1, 2), (3, 1), (4, 3)], method="natural")
    >>> spline.slopes        # m_i = dP/du at each knot, (x, y)
    >>> spline.coefficients  # per interval [a0, a1, a2, a3], each (x, y): P(ū) = a0 + a1 ū + a2 ū² + a3 ū³

The settings are the widget's traits (and the ``<spline-lab>`` element's attributes): the C²
spline is ``method="natural"`` with ``end`` one of "natural", "clamped" (with ``end_slopes``) or
"not-a-knot", which the core (and ``npm run solve``) calls the methods "natural", "clamped" and
"not-a-knot". The numbers are the core's, computed by the extension module ``spline_lab._core``
(crates/spline-python), the same Rust code as the editor's WebAssembly and the command line.
"""

from __future__ import annotations

from dataclasses import dataclass

from . import _core, settings
from .settings import DEFAULT_END_SLOPES, SettingError

Pair = tuple[float, float]


class SplineError(ValueError):
    """A curve the core cannot solve (two points too close, x not increasing, ...), with its sentence."""


@dataclass(frozen=True)
class Spline:
    """A solved spline: the knots, slopes, coefficients and (for the C² family) the system."""

    #: u_0 < u_1 < ...: n knots open, n + 1 closed.
    knots: list[float]
    #: m_i = dP/du at each knot, (x, y); m_i⁺ for Kochanek–Bartels.
    slopes: list[Pair]
    #: Kochanek–Bartels's m_i⁻ (the slope interval i - 1 ends with), or None.
    incoming_slopes: list[Pair] | None
    #: Per interval [a0, a1, a2, a3], each (x, y): P(ū) = a0 + a1 ū + a2 ū² + a3 ū³, ū in [0, 1].
    coefficients: list[list[Pair]]
    #: The C² family's system A m = d (row i: lower_i m_{i-1} + diagonal_i m_i + upper_i m_{i+1} = rhs_i)
    #: as {"lower", "diagonal", "upper", "rhs", "cyclic"}, or None for the local methods.
    system: dict | None


def _core_method(method: str, end: str) -> str:
    """The core's method name: the natural family's end condition is its own method there."""
    return end if method == "natural" else method


def _knot_shape_triples(count: int, tension: float, continuity: float, bias: float, shapes) -> list[tuple[float, float, float]]:
    """(t, c, b) of each of `count` knots: the knot's own values where `shapes` has them, else the curve's."""
    triples = [(tension, continuity, bias)] * count
    for knot, own_tension, own_continuity, own_bias in shapes:
        if knot >= count:
            raise SettingError(f"a knot shape's index must be below the number of points ({count}), not {knot}.")
        triples[knot] = (own_tension, own_continuity, own_bias)
    return triples


def solve(
    points,
    method: str = "natural",
    *,
    end: str = "natural",
    end_slopes=DEFAULT_END_SLOPES,
    tension: float = 0.0,
    parametrization: str = "uniform",
    alpha: float = 0.5,
    knots=(),
    closed: bool = False,
    mode: str = "curve",
    continuity: float = 0.0,
    bias: float = 0.0,
    knot_shapes=(),
) -> Spline:
    """The spline through `points` with the widget's settings (see the module's documentation).

    Raises SettingError (a ValueError) for a setting that is not allowed, with the sentence the
    widget says, and SplineError for a curve the core cannot solve, with the core's sentence.
    """
    pairs = settings.points(points)
    method = settings.method(method)
    end = settings.choice(end, "end", settings.END_CONDITIONS)
    mode = settings.choice(mode, "mode", settings.MODES)
    parametrization = settings.choice(parametrization, "parametrization", settings.PARAMETRIZATIONS)
    slopes = settings.end_slopes(end_slopes)
    tension = settings.unit_interval(tension, "tension")
    alpha = settings.unit_interval(alpha, "alpha")
    continuity = settings.signed_unit_interval(continuity, "continuity")
    bias = settings.signed_unit_interval(bias, "bias")
    custom_knots = settings.knots(knots)
    shapes = _knot_shape_triples(len(pairs), tension, continuity, bias, settings.knot_shapes(knot_shapes))
    if not isinstance(closed, bool):
        raise SettingError(f"closed must be True or False, not {closed!r}.")
    as_function = mode == "function"
    try:
        solved = _core.solve(
            pairs,
            method=_core_method(method, end),
            parametrization="function" if as_function else parametrization,
            closed=closed,
            alpha=alpha,
            knots=custom_knots if parametrization == "custom" and not as_function else [],
            tension=tension,
            end_slopes=(slopes[0], slopes[1]),
            knot_shapes=shapes,
        )
    except ValueError as refused:
        raise SplineError(str(refused)) from None
    knots_out, slopes_out, incoming, coefficients, system = solved
    return Spline(
        knots=list(knots_out),
        slopes=[tuple(slope) for slope in slopes_out],
        incoming_slopes=None if incoming is None else [tuple(slope) for slope in incoming],
        coefficients=[[tuple(a) for a in interval] for interval in coefficients],
        system=None
        if system is None
        else dict(zip(("lower", "diagonal", "upper", "rhs", "cyclic"), (*system[:3], [tuple(row) for row in system[3]], system[4]))),
    )
