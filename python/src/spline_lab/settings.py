"""The curve's settings as Spline Lab names and checks them, for the widget's traits and for
``solve``: the names allowed, the editor's limits, and the checks that refuse a value with a
sentence naming it and what is allowed (the sentences of the editor's link codec,
web/src/state/url.ts).

A refusal is a ``SettingError``: a ``ValueError`` for ``solve``'s callers, and a traitlets
``TraitError`` for the widget's.
"""

from __future__ import annotations

import math
import numbers

import traitlets

#: The slope method's family; for "natural", ``end`` is the C² spline's end condition.
METHODS = ("finite-difference", "cardinal", "natural", "kochanek-bartels", "monotone", "akima")
#: A parametric curve P(u), or a function y(x) whose knots are the points' x.
MODES = ("curve", "function")
END_CONDITIONS = ("natural", "clamped", "not-a-knot")
PARAMETRIZATIONS = ("uniform", "chordal", "centripetal", "custom")

#: The editor's limits (web/src/state/state.ts MAX_POINTS, web/src/core/limits.ts MAX_MAGNITUDE).
MIN_POINTS = 2
MAX_POINTS = 10_000
MAX_MAGNITUDE = 1e9

DEFAULT_END_SLOPES = ((1.0, 1.0), (1.0, -1.0))


class SettingError(traitlets.TraitError, ValueError):
    """A setting that is not allowed, with the sentence that says why."""


def number(value, what: str) -> float:
    """`value` as a float, if it is a real number within ±MAX_MAGNITUDE; else a SettingError naming `what`."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise SettingError(f"{what} must be a number, not {value!r}.")
    result = float(value)
    if not math.isfinite(result):
        raise SettingError(f"{what} must be a finite number, not {value!r}.")
    if abs(result) > MAX_MAGNITUDE:
        raise SettingError(f"{what} is {value!r}, beyond ±{MAX_MAGNITUDE:g}: Spline Lab keeps numbers within it.")
    return result


def pair(value, what: str) -> tuple[float, float]:
    """`value` as an (x, y) pair of floats; else a SettingError naming `what`."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 2:
        raise SettingError(f"{what} must be a pair (x, y), not {value!r}.")
    return (number(value[0], f"x of {what}"), number(value[1], f"y of {what}"))


def choice(value, name: str, allowed: tuple[str, ...], hint: str = "") -> str:
    """`value` if it is one of `allowed`; else a SettingError that lists them (and `hint`)."""
    if value not in allowed:
        names = ", ".join(repr(allowed_name) for allowed_name in allowed)
        raise SettingError(f"{name} must be one of {names}, not {value!r}.{hint}")
    return value


def method(value) -> str:
    """A slope method's name; an end condition given as one says where it goes."""
    hint = f" ('{value}' is an end condition: set method='natural', end='{value}'.)" if value in END_CONDITIONS else ""
    return choice(value, "method", METHODS, hint)


def unit_interval(value, what: str) -> float:
    result = number(value, what)
    if not 0 <= result <= 1:
        raise SettingError(f"{what} must be between 0 and 1, not {value!r}.")
    return result


def signed_unit_interval(value, what: str) -> float:
    result = number(value, what)
    if not -1 <= result <= 1:
        raise SettingError(f"{what} must be between -1 and 1, not {value!r}.")
    return result


def points(values) -> list[tuple[float, float]]:
    """The control points as (x, y) pairs, MIN_POINTS to MAX_POINTS of them."""
    pairs = [pair(point, f"point P{index}") for index, point in enumerate(values)]
    if not MIN_POINTS <= len(pairs) <= MAX_POINTS:
        raise SettingError(f"points must have between {MIN_POINTS} and {MAX_POINTS} points; it has {len(pairs)}.")
    return pairs


def end_slopes(values) -> list[tuple[float, float]]:
    """The clamped end slopes: two (x, y) pairs."""
    if len(values) != 2:
        raise SettingError(f"end_slopes must be two (x, y) pairs, at the first and the last knot, not {values!r}.")
    return [pair(values[0], "the first end slope"), pair(values[1], "the last end slope")]


def knots(values) -> list[float]:
    """Custom knots, strictly increasing."""
    result = [number(knot, f"knot u{index}") for index, knot in enumerate(values)]
    for index in range(1, len(result)):
        if result[index] <= result[index - 1]:
            raise SettingError(f"knots must increase: u{index} is not greater than u{index - 1}.")
    return result


def knot_shapes(values) -> list[list[float]]:
    """Kochanek–Bartels's own values of some knots, as [i, t, c, b]."""
    shapes = []
    for entry in values:
        if isinstance(entry, (str, bytes)) or not hasattr(entry, "__len__") or len(entry) != 4:
            raise SettingError(f"each knot shape must be (i, t, c, b), not {entry!r}.")
        knot = entry[0]
        if isinstance(knot, bool) or not isinstance(knot, numbers.Integral) or knot < 0:
            raise SettingError(f"a knot shape's index must be a whole number from 0, not {knot!r}.")
        shapes.append(
            [
                int(knot),
                unit_interval(entry[1], f"the tension t at knot u{knot}"),
                signed_unit_interval(entry[2], f"the continuity c at knot u{knot}"),
                signed_unit_interval(entry[3], f"the bias b at knot u{knot}"),
            ]
        )
    return shapes
