"""SplineLab: the Spline Lab editor in a notebook cell, its state in traitlets both ways.

The traits are the settings of a Spline Lab link and of the ``<spline-lab>`` element's attributes
(web/src/state/url.ts), under Python names (``end_slopes`` for ``end-slopes``). The front end
(web/src/app/widget.ts) applies a trait set here to the editor, and after each frame sets the
traits the student changed (a dragged point, a method chosen). The core's results,
``coefficients``, ``slopes``, ``system`` and ``error`` (read-only), are computed here in the
kernel by the Rust core (``spline_lab.solve``) the moment a curve trait changes, whether a cell
or the editor changed it: the next cell reads them, with or without a browser.
"""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import anywidget
import ipywidgets
import traitlets

from . import settings
from .core import SplineError, solve
from .settings import DEFAULT_END_SLOPES, END_CONDITIONS, METHODS, MODES, PARAMETRIZATIONS

#: The module ``npm run build:widget`` writes: the whole app, the wasm core inlined.
WIDGET_MODULE = Path(__file__).parent / "static" / "widget.js"
#: Each widget's own ES module: it imports WIDGET_MODULE's code from the kernel's one FrontEnd.
LOADER_MODULE = Path(__file__).parent / "loader.js"

PANELS = ("points", "coefficients", "matrix", "stepper", "plots", "forms")

DEFAULT_POINTS = ((-3.0, -1.0), (-1.5, 1.5), (0.5, 0.8), (2.0, 2.2), (3.5, -0.5))

#: The traits that make the curve: a change to any of them solves it again in the kernel.
CURVE_TRAITS = (
    "points",
    "method",
    "end",
    "end_slopes",
    "tension",
    "parametrization",
    "alpha",
    "knots",
    "closed",
    "mode",
    "continuity",
    "bias",
    "knot_shapes",
)


def _widget_module() -> Path:
    """WIDGET_MODULE, which anywidget reads as the widget's ES module, if it was built."""
    if not WIDGET_MODULE.is_file():
        raise FileNotFoundError(
            f"Spline Lab's front end {WIDGET_MODULE} is missing: build it in the repository with "
            "`npm run build:widget`, then `pip install ./python` again."
        )
    return WIDGET_MODULE


class FrontEnd(ipywidgets.Widget):
    """The widget's front end (WIDGET_MODULE's text) as the ``code`` of a model of its own, never
    displayed: one per kernel (front_end()), named by every SplineLab's ``_front_end``, so that a
    notebook's saved widget state (a static HTML export) carries the 1.7 MB front end once, not
    once per widget. Each widget's ``_esm`` is loader.js, which imports this code."""

    code = traitlets.Unicode("", help="The front end's ES module, as text.").tag(sync=True)


#: Checked at import, so that `import spline_lab` says what to run when the front end was not built.
_FRONT_END_FILE = _widget_module()

#: The kernel's FrontEnd, made by the first widget (front_end()).
_shared_front_end = None


def front_end() -> FrontEnd:
    """The kernel's one FrontEnd, made (again, after Widget.close_all()) when there is none open."""
    global _shared_front_end
    if _shared_front_end is None or _shared_front_end.comm is None:
        _shared_front_end = FrontEnd(code=_FRONT_END_FILE.read_text(encoding="utf-8"))
    return _shared_front_end


class SplineLab(anywidget.AnyWidget):
    """The Spline Lab editor in a notebook cell.

    >>> from spline_lab import SplineLab
    >>> w = SplineLab(points=[(0, 0), (1, 2), (3, 1)], method="cardinal", tension=0.5)
    >>> w  # shows the editor; drag a point, then read w.points, w.slopes, w.coefficients

    The curve's settings (both ways): ``points``, ``method``, ``end``, ``end_slopes``,
    ``tension``, ``parametrization``, ``alpha``, ``knots``, ``closed``, ``panels``, and the spline
    family's ``mode`` ("function" for y(x)), ``continuity``, ``bias`` and ``knot_shapes``, and
    the B-spline panel's ``bspline`` ([degree, kind]), ``bspline_knots``, ``bspline_weights`` and
    ``bspline_interpolate`` ("natural", "clamped" or "not-a-knot": the points as data points).
    ``welcome=False`` hides the editor's one-line help (read when the editor is displayed).
    The core's results (read-only, computed in the kernel whenever a curve trait changes):
    ``coefficients``, ``slopes``, ``system``, ``error`` (why the curve cannot be solved; the
    results are then the last solved curve's).
    """

    _esm = LOADER_MODULE
    _front_end = traitlets.Instance(FrontEnd).tag(sync=True, **ipywidgets.widget_serialization)

    @traitlets.default("_front_end")
    def _default_front_end(self):
        return front_end()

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
    bspline = traitlets.List(
        [3, "clamped"], help="The B-spline panel's degree p (1 to 5) and knot vector kind (clamped, uniform, periodic, custom)."
    ).tag(sync=True)
    bspline_knots = traitlets.List([], help="The B-spline's knot vector of the custom kind.").tag(sync=True)
    bspline_weights = traitlets.List([], help="The B-spline's weight w_i > 0 of each point (beyond the list: 1).").tag(sync=True)
    bspline_interpolate = traitlets.Unicode(
        "off",
        help="'off' (the points are the B-spline's control points), or 'natural', 'clamped' or 'not-a-knot': "
        "the points are data points of the cubic B-spline through them, the C² spline of that end condition.",
    ).tag(sync=True)

    welcome = traitlets.Bool(True, help="Whether the editor shows its one-line help when it is displayed.").tag(sync=True)

    # The list traits' own validation refuses a value that is not a list ("expected a list, not
    # the int 5"; a string becomes a list of one); the validators below check what is in the list
    # (spline_lab.settings, which solve() checks with too).

    @traitlets.validate("points")
    def _valid_points(self, proposal):
        return settings.points(proposal["value"])

    @traitlets.validate("method")
    def _valid_method(self, proposal):
        return settings.method(proposal["value"])

    @traitlets.validate("end")
    def _valid_end(self, proposal):
        return settings.choice(proposal["value"], "end", END_CONDITIONS)

    @traitlets.validate("parametrization")
    def _valid_parametrization(self, proposal):
        return settings.choice(proposal["value"], "parametrization", PARAMETRIZATIONS)

    @traitlets.validate("end_slopes")
    def _valid_end_slopes(self, proposal):
        return settings.end_slopes(proposal["value"])

    @traitlets.validate("tension")
    def _valid_tension(self, proposal):
        return settings.unit_interval(proposal["value"], "tension")

    @traitlets.validate("alpha")
    def _valid_alpha(self, proposal):
        return settings.unit_interval(proposal["value"], "alpha")

    @traitlets.validate("knots")
    def _valid_knots(self, proposal):
        return settings.knots(proposal["value"])

    @traitlets.validate("mode")
    def _valid_mode(self, proposal):
        return settings.choice(proposal["value"], "mode", MODES)

    @traitlets.validate("continuity", "bias")
    def _valid_signed_unit(self, proposal):
        return settings.signed_unit_interval(proposal["value"], proposal["trait"].name)

    @traitlets.validate("knot_shapes")
    def _valid_knot_shapes(self, proposal):
        return settings.knot_shapes(proposal["value"])

    @traitlets.validate("panels")
    def _valid_panels(self, proposal):
        return [settings.choice(panel, "each panel", PANELS) for panel in proposal["value"]]

    #: Open hold_sync blocks, during which a curve trait's change waits for the block's end.
    _solve_deferred = 0
    #: Whether a curve trait changed during them.
    _solve_pending = False

    def __init__(self, **traits):
        super().__init__(**traits)
        self._solve_in_kernel()

    @contextmanager
    def hold_sync(self):
        """ipywidgets' hold_sync (the traits set in the block reach the front end together), and the
        curve is solved once, for the traits as the block leaves them: not for each it sets (a
        new parametrization with the old points, say)."""
        with super().hold_sync():
            self._solve_deferred += 1
            try:
                yield
            finally:
                self._solve_deferred -= 1
            if self._solve_deferred == 0 and self._solve_pending:
                self._solve_in_kernel()

    @traitlets.observe(*CURVE_TRAITS)
    def _curve_changed(self, change):
        if self._solve_deferred > 0:
            self._solve_pending = True
        else:
            self._solve_in_kernel()

    def _solve_in_kernel(self) -> None:
        """Sets the results from the curve traits: the core's numbers, or the error (the results kept)."""
        self._solve_pending = False
        try:
            spline = solve(
                self.points,
                self.method,
                end=self.end,
                end_slopes=self.end_slopes,
                tension=self.tension,
                parametrization=self.parametrization,
                alpha=self.alpha,
                knots=self.knots,
                closed=self.closed,
                mode=self.mode,
                continuity=self.continuity,
                bias=self.bias,
                knot_shapes=self.knot_shapes,
            )
        except (SplineError, settings.SettingError) as refused:
            self.set_trait("error", str(refused))
            return
        with self.hold_trait_notifications():
            self.set_trait("coefficients", [[list(a) for a in interval] for interval in spline.coefficients])
            self.set_trait("slopes", [list(slope) for slope in spline.slopes])
            self.set_trait(
                "system", None if spline.system is None else {**spline.system, "rhs": [list(row) for row in spline.system["rhs"]]}
            )
            self.set_trait("error", "")
