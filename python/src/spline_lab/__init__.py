"""Spline Lab, the cubic Hermite spline editor, as a Jupyter widget, and its Rust core in Python.

    from spline_lab import SplineLab, solve
    SplineLab(points=[(0, 0), (1, 2), (3, 1)])        # the editor in a notebook cell
    solve([(0, 0), (1, 2), (3, 1)], method="natural")  # the numbers, without a browser
"""

from .core import Spline, SplineError, solve
from .settings import SettingError
from .widget import SplineLab

__all__ = ["SettingError", "Spline", "SplineError", "SplineLab", "solve"]
__version__ = "0.1.0"
