"""spline_lab.solve, the Rust core in Python (crates/spline-python), against the course's reference
cases (tests/fixtures/reference-splines.json: SciPy's CubicSpline for the C² family, the course
formulas for the local methods), to the file's tolerance |a - b| <= 1e-9 max(1, |b|); and its
refusals, with the widget's sentences for a setting and the core's for a curve.

Run with the installed package: `python -m unittest discover python/tests` (the repository's
tests/browser/jupyter.test.ts runs it in its virtual environment).
"""

import json
import unittest
from pathlib import Path

from spline_lab import SettingError, SplineError, solve

REFERENCE_FILE = Path(__file__).resolve().parents[2] / "tests" / "fixtures" / "reference-splines.json"
TOLERANCE = 1e-9
#: The core's C² methods, which the widget (and solve) name as the natural family's end conditions.
END_CONDITIONS = ("natural", "clamped", "not-a-knot")


def settings_of(case):
    """solve()'s settings for a reference case (written with the core's method names)."""
    method = case["method"]
    settings = {"closed": case["closed"], "parametrization": case["parametrization"]}
    if method in END_CONDITIONS:
        settings.update(method="natural", end=method)
    else:
        settings["method"] = method
    if case.get("tension") is not None:
        settings["tension"] = case["tension"]
    if case.get("end_slopes") is not None:
        settings["end_slopes"] = case["end_slopes"]
    return settings


def flat(value):
    """The numbers of nested lists and tuples, in order."""
    if isinstance(value, (list, tuple)):
        return [number for item in value for number in flat(item)]
    return [value]


class ReferenceCases(unittest.TestCase):
    def assertClose(self, actual, expected, label):
        actual, expected = flat(actual), flat(expected)
        self.assertEqual(len(actual), len(expected), f"{label}: length")
        for index, (a, b) in enumerate(zip(actual, expected)):
            self.assertLessEqual(abs(a - b), TOLERANCE * max(1.0, abs(b)), f"{label}[{index}]: {a} is not {b}")

    def test_every_reference_case(self):
        cases = json.loads(REFERENCE_FILE.read_text())["cases"]
        self.assertGreater(len(cases), 50)
        for case in cases:
            with self.subTest(case=case["name"], method=case["method"]):
                spline = solve(case["points"], **settings_of(case))
                self.assertClose(spline.knots, case["knots"], "knots")
                self.assertClose(spline.slopes, case["slopes"], "slopes")
                self.assertClose(spline.coefficients, case["coefficients"], "coefficients")
                self.assertEqual(spline.system is not None, case["method"] in END_CONDITIONS)

    def test_the_natural_system_is_the_one_solved(self):
        # Uniform knots: rows 2 m_0 + m_1 = 3 (P1 - P0), m_{i-1} + 4 m_i + m_{i+1} = 3 (P_{i+1} - P_{i-1}), ...
        points = [(0, 0), (1, 2), (3, 1), (4, 3)]
        spline = solve(points)
        system = spline.system
        m = spline.slopes
        for row in range(len(points)):
            for axis in (0, 1):
                total = system["diagonal"][row] * m[row][axis]
                if row > 0:
                    total += system["lower"][row] * m[row - 1][axis]
                if row < len(points) - 1:
                    total += system["upper"][row] * m[row + 1][axis]
                self.assertAlmostEqual(total, system["rhs"][row][axis], places=12)
        self.assertEqual(system["cyclic"], False)


class Refusals(unittest.TestCase):
    def test_a_setting_not_allowed_is_named_with_the_widget_s_sentence(self):
        with self.assertRaises(SettingError) as refused:
            solve([(0, 0), (1, 1)], method="clamped")
        self.assertIn("set method='natural', end='clamped'", str(refused.exception))
        with self.assertRaises(ValueError):
            solve([(0, 0), (1, 1)], tension=2)

    def test_a_curve_the_core_cannot_solve_says_why(self):
        with self.assertRaises(SplineError) as refused:
            solve([(0, 0), (0, 0), (1, 1)], parametrization="chordal")
        self.assertIn("coincide", str(refused.exception))
        with self.assertRaises(SplineError):
            solve([(0, 0), (1, 1), (0.5, 2)], method="monotone", mode="function")


if __name__ == "__main__":
    unittest.main()
