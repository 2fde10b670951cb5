//! Slope methods: each a pure function from points and knots to the slopes m_i = dP/du.

mod akima;
mod cardinal;
mod finite_difference;
mod kochanek_bartels;
mod monotone;
mod natural;

use glam::DVec2;

pub(crate) use akima::akima_slopes;
pub(crate) use cardinal::cardinal_slopes;
pub(crate) use finite_difference::finite_difference_slopes;
pub(crate) use kochanek_bartels::kochanek_bartels_slopes;
pub use kochanek_bartels::TensionContinuityBias;
pub(crate) use monotone::monotone_slopes;
pub(crate) use natural::{for_each_row, natural_system, EndCondition, Row};

use crate::knots::{MIN_POINTS_CLOSED, MIN_POINTS_OPEN};

/// Tension of the Catmull-Rom spline, the default cardinal spline.
pub const DEFAULT_TENSION: f64 = 0.0;

/// The fewest points of an open not-a-knot spline: with 3 it is the interpolating parabola.
pub const MIN_POINTS_NOT_A_KNOT: usize = 3;

/// How the slopes m_i at the knots are computed.
#[derive(Clone, Debug, PartialEq)]
pub enum Method {
    /// The plain average of the two secant slopes; one-sided at the ends.
    FiniteDifference,
    /// (1 - c) times the Catmull-Rom tangent: c = 0 Catmull-Rom, c = 1 the zigzag polyline.
    Cardinal {
        /// The tension c (the course's range is [0, 1]).
        tension: f64,
    },
    /// C2 spline with zero second derivative at both ends.
    Natural,
    /// C2 spline with given first derivatives dP/du at the first and last knot.
    Clamped {
        /// m_0.
        start: glam::DVec2,
        /// m_{n-1}.
        end: glam::DVec2,
    },
    /// C2 spline whose third derivative is continuous at u_1 and u_{n-2}.
    ///
    /// Needs [`MIN_POINTS_NOT_A_KNOT`] = 3 points on an open curve: with 3 the two conditions are
    /// one, and the curve is the interpolating parabola.
    NotAKnot,
    /// Kochanek–Bartels: tension, continuity and bias at each knot, one [`TensionContinuityBias`]
    /// per point. Continuity ≠ 0 makes the slope a knot's incoming interval ends with differ from
    /// the one its outgoing interval starts with ([`crate::Spline::incoming_slopes`]).
    /// All zero: Catmull-Rom; continuity and bias zero: cardinal with the knots' tension.
    KochanekBartels(Vec<TensionContinuityBias>),
    /// The monotone cubic (PCHIP): no overshoot between two data values. A function y(x) only
    /// ([`crate::Parametrization::FunctionOfX`]).
    Monotone,
    /// Akima's cubic: each slope from the four nearest secants, weighted by how they change. A
    /// function y(x) only ([`crate::Parametrization::FunctionOfX`]).
    Akima,
}

impl Method {
    /// The fewest points this method needs: [`MIN_POINTS_CLOSED`] for any closed curve, otherwise
    /// [`MIN_POINTS_NOT_A_KNOT`] for not-a-knot and [`MIN_POINTS_OPEN`] for the others.
    #[must_use]
    pub fn min_points(&self, closed: bool) -> usize {
        match (closed, self) {
            (true, _) => MIN_POINTS_CLOSED,
            (false, Method::NotAKnot) => MIN_POINTS_NOT_A_KNOT,
            (false, _) => MIN_POINTS_OPEN,
        }
    }

    /// Whether the method interpolates a function y(x) only (monotone and Akima): its slopes
    /// need [`crate::Parametrization::FunctionOfX`].
    #[must_use]
    pub fn is_for_functions_only(&self) -> bool {
        matches!(self, Method::Monotone | Method::Akima)
    }
}

/// Interval i of a curve in MATH.md's notation: h_i = u_{i+1} - u_i and the secant slope
/// v_i = Δ_i / h_i with Δ_i = P_{i+1} - P_i.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Interval {
    /// h_i.
    pub h: f64,
    /// v_i.
    pub secant: DVec2,
}

/// The intervals of a curve through `points` with `knots`: n - 1 open, n closed (P_n = P_0).
///
/// The caller guarantees n ≥ 2 points and n (open) or n + 1 (closed) strictly increasing knots.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Intervals<'a> {
    points: &'a [DVec2],
    knots: &'a [f64],
}

impl<'a> Intervals<'a> {
    /// The intervals between consecutive points and knots.
    pub fn new(points: &'a [DVec2], knots: &'a [f64]) -> Self {
        Self { points, knots }
    }

    /// The number of intervals, one fewer than the knots.
    pub fn len(&self) -> usize {
        self.knots.len() - 1
    }

    /// Whether the curve is closed (one knot more than points).
    pub fn closed(&self) -> bool {
        self.knots.len() > self.points.len()
    }

    /// Δ_i = P_{i+1} - P_i (P_n = P_0).
    #[inline]
    pub fn delta(&self, i: usize) -> DVec2 {
        let next = if i + 1 == self.points.len() { 0 } else { i + 1 };
        self.points[next] - self.points[i]
    }

    /// h_i and v_i of interval i.
    #[inline]
    pub fn get(&self, i: usize) -> Interval {
        let h = self.knots[i + 1] - self.knots[i];
        Interval {
            h,
            secant: self.delta(i) / h,
        }
    }

    /// Every interval in order.
    pub fn iter(&self) -> impl Iterator<Item = Interval> + '_ {
        (0..self.len()).map(|i| self.get(i))
    }
}

/// The two slopes at each knot of a method whose tangents are one-sided (Kochanek–Bartels).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct OneSidedSlopes {
    /// m_i⁺: the slope interval i starts with.
    pub outgoing: Vec<DVec2>,
    /// m_i⁻: the slope interval i - 1 ends with.
    pub incoming: Vec<DVec2>,
}

/// The slopes of a local method: m_i = interior(interval i - 1, interval i) at every knot with an
/// interval on both sides (all of them when closed, indices wrapping), and on an open curve the
/// one-sided ends m_0 = end(v_0), m_{n-1} = end(v_{n-2}).
fn local_slopes(
    intervals: &Intervals,
    interior: impl Fn(Interval, Interval) -> DVec2,
    end: impl Fn(DVec2) -> DVec2,
) -> Vec<DVec2> {
    let count = intervals.len();
    let first = intervals.get(0);
    let last = intervals.get(count - 1);
    let mut slopes = Vec::with_capacity(count + 1);
    slopes.push(if intervals.closed() {
        interior(last, first)
    } else {
        end(first.secant)
    });
    let mut previous = first;
    for next in intervals.iter().skip(1) {
        slopes.push(interior(previous, next));
        previous = next;
    }
    if !intervals.closed() {
        slopes.push(end(last.secant));
    }
    slopes
}
