"""SplineLab's traits in Python alone (no front end): values are kept as given, and every value
that is not allowed is refused with a sentence naming it and what is allowed.

Run with the installed package: `python -m unittest discover python/tests` (the repository's
tests/browser/jupyter.test.ts runs it in its virtual environment).
"""

import math
import unittest
from fractions import Fraction

import traitlets

from spline_lab import SplineLab


class FrontEnd(unittest.TestCase):
    def test_widgets_share_one_front_end_and_carry_only_the_loader(self):
        first, second = SplineLab(), SplineLab(points=[(0, 0), (2, 1), (4, 0)])
        self.assertIs(first._front_end, second._front_end)
        code = first._front_end.code
        self.assertGreater(len(code), 100_000)
        # A widget's own saved state names the front end's model; the code is in that model alone.
        state = first.get_state()
        self.assertEqual(state["_front_end"], f"IPY_MODEL_{first._front_end.model_id}")
        self.assertLess(len(state["_esm"]), 5_000)
        self.assertNotIn(code[:1000], str(state))
        # Closed (as Widget.close_all() closes it), it is made again for the next widget.
        first._front_end.close()
        self.assertIsNot(SplineLab()._front_end, first._front_end)


class Values(unittest.TestCase):
    def test_points_are_kept_as_pairs_of_floats(self):
        widget = SplineLab(points=[(0, 0), (Fraction(1, 2), 2), [3, 1.25]])
        self.assertEqual(widget.points, [(0.0, 0.0), (0.5, 2.0), (3.0, 1.25)])

    def test_settings_are_kept(self):
        widget = SplineLab(method="cardinal", tension=0.5, parametrization="centripetal", alpha=0.25, closed=True)
        self.assertEqual(
            (widget.method, widget.tension, widget.parametrization, widget.alpha, widget.closed),
            ("cardinal", 0.5, "centripetal", 0.25, True),
        )

    def test_the_help_line_shows_unless_welcome_is_false(self):
        self.assertIs(SplineLab().welcome, True)
        self.assertIs(SplineLab(welcome=False).welcome, False)

    def test_results_are_computed_in_the_kernel_without_a_front_end(self):
        widget = SplineLab(points=[(0, 0), (1, 2), (3, 1), (4, 3)], method="cardinal", tension=0.5)
        # Cardinal slopes (1 - c) (P_{i+1} - P_{i-1}) / 2 inside, one-sided (1 - c) (P_1 - P_0) at the ends (uniform knots).
        self.assertEqual(widget.slopes, [[0.5, 1.0], [0.75, 0.25], [0.75, 0.25], [0.5, 1.0]])
        self.assertEqual((widget.system, widget.error), (None, ""))
        widget.method = "natural"
        self.assertEqual(widget.system["diagonal"], [2.0, 4.0, 4.0, 2.0])
        # The natural spline's first row: 2 m_0 + m_1 = 3 (P1 - P0).
        m = widget.slopes
        self.assertAlmostEqual(2 * m[0][1] + m[1][1], 3 * 2, places=12)
        self.assertEqual(len(widget.coefficients), 3)

    def test_a_curve_the_core_cannot_solve_keeps_the_last_results_and_says_why(self):
        widget = SplineLab(points=[(0, 0), (1, 2), (3, 1)])
        slopes = widget.slopes
        with widget.hold_trait_notifications():
            widget.parametrization = "chordal"
            widget.points = [(0, 0), (0, 0), (1, 1)]
        self.assertIn("coincide", widget.error)
        self.assertEqual(widget.slopes, slopes)

    def test_traits_set_together_are_solved_once_for_the_last_of_them(self):
        widget = SplineLab(points=[(0, 0), (1, 2), (3, 1)])
        slopes = widget.slopes
        with widget.hold_sync():
            widget.parametrization = "chordal"  # alone, with these points, a curve of its own
            widget.points = [(0, 0), (0, 0), (1, 1)]
        self.assertIn("coincide", widget.error)
        self.assertEqual(widget.slopes, slopes)


class Refusals(unittest.TestCase):
    def assertRefused(self, message, **traits):
        with self.assertRaises(traitlets.TraitError) as refused:
            SplineLab(**traits)
        self.assertEqual(str(refused.exception), message)

    def test_a_method_that_does_not_exist_names_the_allowed_ones(self):
        self.assertRefused(
            "method must be one of 'finite-difference', 'cardinal', 'natural', 'kochanek-bartels', 'monotone', 'akima', "
            "not 'spline'.",
            method="spline",
        )

    def test_an_end_condition_given_as_method_says_where_it_goes(self):
        self.assertRefused(
            "method must be one of 'finite-difference', 'cardinal', 'natural', 'kochanek-bartels', 'monotone', 'akima', "
            "not 'clamped'. "
            "('clamped' is an end condition: set method='natural', end='clamped'.)",
            method="clamped",
        )

    def test_the_family_s_traits(self):
        self.assertRefused("mode must be one of 'curve', 'function', not 'graph'.", mode="graph")
        self.assertRefused("continuity must be between -1 and 1, not 2.0.", continuity=2)
        self.assertRefused("the bias b at knot u1 must be between -1 and 1, not -1.5.", knot_shapes=[(1, 0, 0, -1.5)])
        self.assertRefused("each knot shape must be (i, t, c, b), not (1, 0).", knot_shapes=[(1, 0)])
        widget = SplineLab(method="kochanek-bartels", knot_shapes=[(2, 0.5, -1, 0)])
        self.assertEqual(widget.knot_shapes, [[2, 0.5, -1.0, 0.0]])

    def test_points(self):
        self.assertRefused("points must have between 2 and 10000 points; it has 1.", points=[(0, 0)])
        self.assertRefused("point P0 must be a pair (x, y), not 'abc'.", points="abc")
        self.assertRefused("point P1 must be a pair (x, y), not (1, 2, 3).", points=[(0, 0), (1, 2, 3)])
        self.assertRefused("y of point P0 must be a number, not 'a'.", points=[(0, "a"), (1, 1)])
        self.assertRefused("y of point P0 must be a number, not True.", points=[(0, True), (1, 1)])
        self.assertRefused("x of point P1 must be a finite number, not nan.", points=[(0, 0), (math.nan, 1)])
        self.assertRefused(
            "x of point P1 is 10000000000.0, beyond ±1e+09: Spline Lab keeps numbers within it.", points=[(0, 0), (1e10, 1)]
        )

    def test_numbers_in_the_unit_interval(self):
        self.assertRefused("tension must be between 0 and 1, not 2.0.", tension=2)
        self.assertRefused("alpha must be between 0 and 1, not -0.5.", alpha=-0.5)

    def test_names(self):
        self.assertRefused("end must be one of 'natural', 'clamped', 'not-a-knot', not 'free'.", end="free")
        self.assertRefused(
            "parametrization must be one of 'uniform', 'chordal', 'centripetal', 'custom', not 'arc'.", parametrization="arc"
        )
        self.assertRefused(
            "each panel must be one of 'points', 'coefficients', 'matrix', 'stepper', 'plots', 'forms', not 'table'.", panels=["table"]
        )

    def test_knots_and_end_slopes(self):
        self.assertRefused("knots must increase: u2 is not greater than u1.", knots=[0, 1, 1])
        self.assertRefused(
            "end_slopes must be two (x, y) pairs, at the first and the last knot, not [(1, 1)].", end_slopes=[(1, 1)]
        )

    def test_results_are_read_only(self):
        widget = SplineLab()
        for name in ("coefficients", "slopes", "system", "error"):
            with self.assertRaises(traitlets.TraitError):
                setattr(widget, name, None)


if __name__ == "__main__":
    unittest.main()
