"""SplineLab: the Spline Lab editor in a notebook cell, its state in traitlets both ways.

The traits are the settings of a Spline Lab link and of the ``<spline-lab>`` element's attributes
(web/src/state/url.ts), under Python names (``end_slopes`` for ``end-slopes``). The front end
(web/src/app/widget.ts) applies a trait set here to the editor, and after each frame sets the
traits the student changed (a dragged point, a method chosen) and the core's results:
``coefficients``, ``slopes``, ``system`` and ``error``, which are read-only here.
"""

from __future__ import annotations

import math
import numbers
from pathlib import Path

import anywidget
import traitlets

#: The module ``npm run build:widget`` writes: the whole app, the wasm core inlined.
WIDGET_MODULE = Path(__file__).parent / "static" / "widget.js"

#: The slope method's family; for "natural", ``end`` is the C² spline's end condition.
METHODS = ("finite-difference", "cardinal", "natural", "kochanek-bartels", "monotone", "akima")
#: A parametric curve P(u), or a function y(x) whose knots are the points' x.
MODES = ("curve", "function")
END_CONDITIONS = ("natural", "clamped", "not-a-knot")
PARAMETRIZATIONS = ("uniform", "chordal", "centripetal", "custom")
PANELS = ("points", "coefficients", "matrix", "stepper", "plots", "forms")

#: The editor's limits (web/src/state/state.ts MAX_POINTS, web/src/core/limits.ts MAX_MAGNITUDE).
MIN_POINTS = 2
MAX_POINTS = 10_000
MAX_MAGNITUDE = 1e9

DEFAULT_POINTS = ((-3.0, -1.0), (-1.5, 1.5), (0.5, 0.8), (2.0, 2.2), (3.5, -0.5))
DEFAULT_END_SLOPES = ((1.0, 1.0), (1.0, -1.0))


def _widget_module() -> Path:
    """WIDGET_MODULE, which anywidget reads as the widget's ES module, if it was built."""
    if not WIDGET_MODULE.is_file():
        raise FileNotFoundError(
            f"Spline Lab's front end {WIDGET_MODULE} is missing: build it in the repository with "
            "`npm run build:widget`, then `pip install ./python` again."
        )
    return WIDGET_MODULE


def _number(value, what: str) -> float:
    """`value` as a float, if it is a real number within ±MAX_MAGNITUDE; else a TraitError naming `what`."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise traitlets.TraitError(f"{what} must be a number, not {value!r}.")
    number = float(value)
    if not math.isfinite(number):
        raise traitlets.TraitError(f"{what} must be a finite number, not {value!r}.")
    if abs(number) > MAX_MAGNITUDE:
        raise traitlets.TraitError(f"{what} is {value!r}, beyond ±{MAX_MAGNITUDE:g}: Spline Lab keeps numbers within it.")
    return number


def _pair(value, what: str) -> tuple[float, float]:
    """`value` as an (x, y) pair of floats; else a TraitError naming `what`."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 2:
        raise traitlets.TraitError(f"{what} must be a pair (x, y), not {value!r}.")
    return (_number(value[0], f"x of {what}"), _number(value[1], f"y of {what}"))


def _choice(value, name: str, allowed: tuple[str, ...], hint: str = "") -> str:
    if value not in allowed:
        names = ", ".join(repr(choice) for choice in allowed)
        raise traitlets.TraitError(f"{name} must be one of {names}, not {value!r}.{hint}")
    return value


def _unit_interval(value, what: str) -> float:
    number = _number(value, what)
    if not 0 <= number <= 1:
        raise traitlets.TraitError(f"{what} must be between 0 and 1, not {value!r}.")
    return number


def _signed_unit_interval(value, what: str) -> float:
    number = _number(value, what)
    if not -1 <= number <= 1:
        raise traitlets.TraitError(f"{what} must be between -1 and 1, not {value!r}.")
    return number


class SplineLab(anywidget.AnyWidget):
    """The Spline Lab editor in a notebook cell.

    >>> from spline_lab import SplineLab
    >>> w = SplineLab(points=[(0, 0), (1, 2), (3, 1)], method="cardinal", tension=0.5)
    >>> w  # shows the editor; drag a point, then read w.points, w.slopes, w.coefficients

    The curve's settings (both ways): ``points``, ``method``, ``end``, ``end_slopes``,
    ``tension``, ``parametrization``, ``alpha``, ``knots``, ``closed``, ``panels``, and the spline
    family's ``mode`` ("function" for y(x)), ``continuity``, ``bias`` and ``knot_shapes``.
    ``welcome=False`` hides the editor's one-line help (read when the editor is displayed).
    The core's results (read-only, sent by the editor after each change once it is shown):
    ``coefficients``, ``slopes``, ``system``, ``error``.
    """

    _esm = _widget_module()

    points = traitlets.List(list(DEFAULT_POINTS), help="Control points P_0 .. P_{n-1} as (x, y) pairs.").tag(sync=True)
    method = traitlets.Unicode("natural", help=f"The slope method: one of {', '.join(METHODS)}.").tag(sync=True)
    end = traitlets.Unicode("natural", help=f"The C² spline's end condition: one of {', '.join(END_CONDITIONS)}.").tag(
        sync=True
    )
    end_slopes = traitlets.List(list(DEFAULT_END_SLOPES), help="Clamped end slopes dP/du at the first and last knot.").tag(
        sync=True
    )
    tension = traitlets.Float(0.0, help="Cardinal tension c (Kochanek–Bartels's t) in [0, 1] (0: Catmull-Rom).").tag(sync=True)
    parametrization = traitlets.Unicode("uniform", help=f"The knots: one of {', '.join(PARAMETRIZATIONS)}.").tag(sync=True)
    alpha = traitlets.Float(0.5, help="Centripetal exponent α in [0, 1].").tag(sync=True)
    knots = traitlets.List(
        [], help="Custom knots u_i (n open, n + 1 closed) for parametrization 'custom'; empty: computed."
    ).tag(sync=True)
    closed = traitlets.Bool(False, help="Whether the curve closes back to P_0.").tag(sync=True)
    panels = traitlets.List(["points", "coefficients", "matrix"], help=f"Side panels shown: any of {', '.join(PANELS)}.").tag(
        sync=True
    )

    coefficients = traitlets.List(
        [], read_only=True, help="Per interval [a0, a1, a2, a3], each (x, y): P(ū) = a0 + a1 ū + a2 ū² + a3 ū³."
    ).tag(sync=True)
    slopes = traitlets.List([], read_only=True, help="m_i = dP/du at each knot, as (x, y).").tag(sync=True)
    system = traitlets.Any(
        None,
        read_only=True,
        help="The C² family's system A m = d: lower, diagonal, upper, rhs (x, y per row), cyclic; None for local methods.",
    ).tag(sync=True)
    error = traitlets.Unicode("", read_only=True, help="Why the curve cannot be solved; '' when it can.").tag(sync=True)

    mode = traitlets.Unicode("curve", help=f"One of {', '.join(MODES)}: a curve P(u), or a function y(x).").tag(sync=True)
    continuity = traitlets.Float(0.0, help="Kochanek–Bartels's continuity c in [-1, 1] at every knot.").tag(sync=True)
    bias = traitlets.Float(0.0, help="Kochanek–Bartels's bias b in [-1, 1] at every knot.").tag(sync=True)
    knot_shapes = traitlets.List(
        [], help="Kochanek–Bartels's own values of some knots, as (i, t, c, b) for knot u_i."
    ).tag(sync=True)

    welcome = traitlets.Bool(True, help="Whether the editor shows its one-line help when it is displayed.").tag(sync=True)

    # The list traits' own validation refuses a value that is not a list ("expected a list, not
    # the int 5"; a string becomes a list of one); the validators below check what is in the list.

    @traitlets.validate("points")
    def _valid_points(self, proposal):
        pairs = [_pair(point, f"point P{index}") for index, point in enumerate(proposal["value"])]
        if not MIN_POINTS <= len(pairs) <= MAX_POINTS:
            raise traitlets.TraitError(f"points must have between {MIN_POINTS} and {MAX_POINTS} points; it has {len(pairs)}.")
        return pairs

    @traitlets.validate("method")
    def _valid_method(self, proposal):
        value = proposal["value"]
        hint = f" ('{value}' is an end condition: set method='natural', end='{value}'.)" if value in END_CONDITIONS else ""
        return _choice(value, "method", METHODS, hint)

    @traitlets.validate("end")
    def _valid_end(self, proposal):
        return _choice(proposal["value"], "end", END_CONDITIONS)

    @traitlets.validate("parametrization")
    def _valid_parametrization(self, proposal):
        return _choice(proposal["value"], "parametrization", PARAMETRIZATIONS)

    @traitlets.validate("end_slopes")
    def _valid_end_slopes(self, proposal):
        slopes = proposal["value"]
        if len(slopes) != 2:
            raise traitlets.TraitError(f"end_slopes must be two (x, y) pairs, at the first and the last knot, not {slopes!r}.")
        return [_pair(slopes[0], "the first end slope"), _pair(slopes[1], "the last end slope")]

    @traitlets.validate("tension")
    def _valid_tension(self, proposal):
        return _unit_interval(proposal["value"], "tension")

    @traitlets.validate("alpha")
    def _valid_alpha(self, proposal):
        return _unit_interval(proposal["value"], "alpha")

    @traitlets.validate("knots")
    def _valid_knots(self, proposal):
        values = [_number(knot, f"knot u{index}") for index, knot in enumerate(proposal["value"])]
        for index in range(1, len(values)):
            if values[index] <= values[index - 1]:
                raise traitlets.TraitError(f"knots must increase: u{index} is not greater than u{index - 1}.")
        return values

    @traitlets.validate("mode")
    def _valid_mode(self, proposal):
        return _choice(proposal["value"], "mode", MODES)

    @traitlets.validate("continuity", "bias")
    def _valid_signed_unit(self, proposal):
        return _signed_unit_interval(proposal["value"], proposal["trait"].name)

    @traitlets.validate("knot_shapes")
    def _valid_knot_shapes(self, proposal):
        shapes = []
        for entry in proposal["value"]:
            if isinstance(entry, (str, bytes)) or not hasattr(entry, "__len__") or len(entry) != 4:
                raise traitlets.TraitError(f"each knot shape must be (i, t, c, b), not {entry!r}.")
            knot = entry[0]
            if isinstance(knot, bool) or not isinstance(knot, numbers.Integral) or knot < 0:
                raise traitlets.TraitError(f"a knot shape's index must be a whole number from 0, not {knot!r}.")
            shapes.append(
                [
                    int(knot),
                    _unit_interval(entry[1], f"the tension t at knot u{knot}"),
                    _signed_unit_interval(entry[2], f"the continuity c at knot u{knot}"),
                    _signed_unit_interval(entry[3], f"the bias b at knot u{knot}"),
                ]
            )
        return shapes

    @traitlets.validate("panels")
    def _valid_panels(self, proposal):
        return [_choice(panel, "each panel", PANELS) for panel in proposal["value"]]
