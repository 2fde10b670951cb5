//! The one entry point: validate once, then knots, slopes and Hermite coefficients.

use glam::DVec2;

use crate::knots::{check_point_count, check_points_finite, checked_knots};
use crate::slopes::{
    akima_slopes, cardinal_slopes, finite_difference_slopes, kochanek_bartels_slopes,
    monotone_slopes, natural_system, EndCondition, Intervals, OneSidedSlopes,
};
use crate::{Hermite, HermitePoint, Method, Parametrization, SplineError, TridiagonalSystem};

/// How to make the curve through the points.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Closed curve: an extra interval from the last point back to the first (P_n = P_0).
    pub closed: bool,
    /// How the knots u_i are chosen.
    pub parametrization: Parametrization,
    /// How the slopes m_i are computed.
    pub method: Method,
}

/// A solved spline: knots, slopes and one [`Hermite`] per interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline {
    /// u_0 < u_1 < ... (u_0 = 0 unless custom): n knots for an open curve, n + 1 for a closed one.
    pub knots: Vec<f64>,
    /// m_i = dP/du at each knot u_i, i in 0..n (a closed curve has n slopes): the slope interval i
    /// starts with, and, unless [`Spline::incoming_slopes`] says otherwise, the one interval i - 1
    /// ends with.
    pub slopes: Vec<DVec2>,
    /// For a method with one-sided tangents (Kochanek–Bartels), m_i⁻ at each knot: the slope
    /// interval i - 1 ends with (interval n - 1 ends with m_0⁻ on a closed curve), while
    /// [`Spline::slopes`] holds the m_i⁺ interval i starts with. `None`: one slope per knot.
    pub incoming_slopes: Option<Vec<DVec2>>,
    /// Interval i joins P_i and P_{i+1} (P_n = P_0 when closed): n - 1 open, n closed.
    pub intervals: Vec<Hermite>,
    /// For the C2 methods (natural, clamped, not-a-knot, closed natural): the system solved.
    pub system: Option<TridiagonalSystem>,
}

/// Computes the spline through `points`, validating the input first (see [`SplineError`]).
///
/// Closed curves with a C2 method are periodic: every row of the system is an interior row with
/// wrapped indices, whatever end condition the method names.
///
/// The course's pipeline: knots u_i ([`crate::knots()`]), slopes m_i by the method, then per interval
/// [`Hermite::new`]`(P_i, P_{i+1}, m_i, m_{i+1}, h_i)` (m_i⁺ and m_{i+1}⁻ for a method with one-sided
/// slopes, [`Spline::incoming_slopes`]). O(n) time and memory.
///
/// # Errors
/// In this order: [`SplineError::TooFewPoints`] (below [`Method::min_points`]),
/// [`SplineError::NonFiniteCoordinate`], [`SplineError::NonFiniteTension`],
/// [`SplineError::NonFiniteEndSlope`], [`SplineError::KnotShapeCountMismatch`] and
/// [`SplineError::NonFiniteKnotShape`] (Kochanek–Bartels), [`SplineError::NeedsFunctionMode`]
/// (monotone and Akima on a parametric curve), then the parametrization's errors (see
/// [`crate::knots()`]; the function mode's are [`SplineError::ClosedFunction`],
/// [`SplineError::EqualX`] and [`SplineError::XNotIncreasing`]), and
/// [`SplineError::PointsTooClose`] or [`SplineError::KnotsTooClose`] (a knot gap too small to compute
/// with), or [`SplineError::Overflow`], if any number of the result would not be finite (coordinates
/// or knots near the limits of f64). A result never holds a NaN or an infinity, and no input panics.
pub fn solve(points: &[DVec2], options: &Options) -> Result<Spline, SplineError> {
    let knots = checked_input(points, options)?;
    let intervals = Intervals::new(points, &knots);
    let (mut slopes, mut incoming_slopes, system) = match slope_source(&options.method, &intervals)
    {
        SlopeSource::Local(slopes) => (slopes, None, None),
        SlopeSource::OneSided(one_sided) => (one_sided.outgoing, Some(one_sided.incoming), None),
        SlopeSource::System(end) => {
            let (slopes, system) = c2_slopes(&intervals, end);
            (slopes, None, system)
        }
    };
    if is_function(options) {
        as_function_slopes(&mut slopes);
        if let Some(incoming) = incoming_slopes.as_mut() {
            as_function_slopes(incoming);
        }
    }
    let overflow = || overflow_error(points, &knots, &options.parametrization);
    if !system.as_ref().map_or(true, TridiagonalSystem::is_finite) {
        return Err(overflow());
    }
    let incoming = incoming_slopes.as_deref().unwrap_or(&slopes);
    let intervals = hermite_intervals(points, &knots, &slopes, incoming).ok_or_else(overflow)?;
    Ok(Spline {
        knots,
        slopes,
        incoming_slopes,
        intervals,
        system,
    })
}

/// Checks the input in the order [`solve`] documents (the point count, the coordinates, the
/// method's own numbers, whether it needs the function mode, then the parametrization) and returns
/// the knots u_i.
pub(crate) fn checked_input(points: &[DVec2], options: &Options) -> Result<Vec<f64>, SplineError> {
    check_point_count(points.len(), options.method.min_points(options.closed))?;
    check_points_finite(points)?;
    check_method_input(points, options)?;
    checked_knots(points, options.closed, &options.parametrization)
}

/// The checks of [`checked_input`] between the points' and the parametrization's: the method's
/// own numbers, and whether it needs the function mode.
pub(crate) fn check_method_input(points: &[DVec2], options: &Options) -> Result<(), SplineError> {
    check_method(&options.method, points.len())?;
    if options.method.is_for_functions_only() && !is_function(options) {
        return Err(SplineError::NeedsFunctionMode);
    }
    Ok(())
}

/// Whether the curve is a function y(x) ([`Parametrization::FunctionOfX`]).
pub(crate) fn is_function(options: &Options) -> bool {
    options.parametrization == Parametrization::FunctionOfX
}

/// Where a method's slopes come from: a local formula (computed here), or the C2 system with its
/// end condition (solved by the caller, which decides what of it to keep).
pub(crate) enum SlopeSource {
    /// The finite-difference, cardinal, monotone or Akima slopes: one per knot.
    Local(Vec<DVec2>),
    /// Kochanek–Bartels's two slopes per knot.
    OneSided(OneSidedSlopes),
    /// The C2 family's end condition (a closed curve's system is periodic whatever it names).
    System(EndCondition),
}

/// The slopes of `method` on `intervals`, or the end condition of its system.
pub(crate) fn slope_source(method: &Method, intervals: &Intervals) -> SlopeSource {
    match method {
        Method::FiniteDifference => SlopeSource::Local(finite_difference_slopes(intervals)),
        Method::Cardinal { tension } => SlopeSource::Local(cardinal_slopes(intervals, *tension)),
        Method::Natural => SlopeSource::System(EndCondition::Natural),
        Method::Clamped { start, end } => SlopeSource::System(EndCondition::Clamped {
            start: *start,
            end: *end,
        }),
        Method::NotAKnot => SlopeSource::System(EndCondition::NotAKnot),
        Method::KochanekBartels(shapes) => {
            SlopeSource::OneSided(kochanek_bartels_slopes(intervals, shapes))
        }
        Method::Monotone => SlopeSource::Local(monotone_slopes(intervals)),
        Method::Akima => SlopeSource::Local(akima_slopes(intervals)),
    }
}

/// The end condition of a C2 method's system (as [`slope_source`] gives it); None for the local methods.
pub(crate) fn end_condition(method: &Method) -> Option<EndCondition> {
    match *method {
        Method::Natural => Some(EndCondition::Natural),
        Method::Clamped { start, end } => Some(EndCondition::Clamped { start, end }),
        Method::NotAKnot => Some(EndCondition::NotAKnot),
        _ => None,
    }
}

/// The slopes of a function y(x), whose curve is (u, y(u)) with u = x: dx/du = 1 exactly at every
/// knot (every method gives 1 for the x of points whose knots are their x, up to rounding; the
/// clamped end slopes give dy/dx in their y and nothing in their x), dy/du = dy/dx as computed.
pub(crate) fn as_function_slopes(slopes: &mut [DVec2]) {
    for slope in slopes {
        slope.x = 1.0;
    }
}

/// Interval i = [`Hermite::new`]`(P_i, P_{i+1}, m_i⁺, m_{i+1}⁻, u_{i+1} - u_i)` for each of the
/// `knots.len() - 1` intervals (P_n = P_0 and m_n = m_0 on a closed curve's last interval), with
/// m⁺ from `outgoing` and m⁻ from `incoming` (the same slice for a method with one slope per knot),
/// or `None` if a slope is not finite or an interval is not finite on [0, 1].
fn hermite_intervals(
    points: &[DVec2],
    knots: &[f64],
    outgoing: &[DVec2],
    incoming: &[DVec2],
) -> Option<Vec<Hermite>> {
    let mut intervals = Vec::with_capacity(knots.len() - 1);
    each_hermite(
        points,
        knots,
        |i| outgoing[i],
        |i| incoming[i],
        |hermite| intervals.push(hermite),
    )
    .then_some(intervals)
}

/// Calls `take` with interval i = [`Hermite::new`]`(P_i, P_{i+1}, m_i⁺, m_{i+1}⁻, u_{i+1} - u_i)`
/// for each of the `knots.len() - 1` intervals in order (P_n = P_0 and m_n = m_0 on a closed
/// curve's last interval), `outgoing(i)` giving m_i⁺ and `incoming(i)` m_i⁻ (the same slope for a
/// method with one slope per knot); returns whether every slope is finite and every interval finite
/// on [0, 1] ([`Hermite::is_finite_on_the_interval`]). One indexed pass that checks as it builds;
/// every slope is checked, since each one starts or ends an interval.
pub(crate) fn each_hermite(
    points: &[DVec2],
    knots: &[f64],
    outgoing: impl Fn(usize) -> DVec2,
    incoming: impl Fn(usize) -> DVec2,
    mut take: impl FnMut(Hermite),
) -> bool {
    let count = knots.len() - 1;
    let mut start_slope = outgoing(0);
    let mut finite = start_slope.is_finite() & incoming(0).is_finite();
    for start in 0..count {
        let end = if start + 1 == points.len() {
            0
        } else {
            start + 1
        };
        let end_slope = incoming(end);
        let hermite = Hermite::new(
            points[start],
            points[end],
            start_slope,
            end_slope,
            knots[start + 1] - knots[start],
        );
        start_slope = outgoing(end);
        // `&`, not `&&`: no branches in the loop.
        finite &= start_slope.is_finite() & end_slope.is_finite();
        finite &= hermite.is_finite_on_the_interval();
        take(hermite);
    }
    finite
}

/// The largest ratio of two knot gaps that the C2 rows take: h_{i-1}/h_i and its square stay
/// within f64 (about 1e308) with room for the factors of the right-hand side.
const MAX_KNOT_GAP_RATIO: f64 = 1e150;

/// Points and knots no larger than this cannot overflow a solve by their size alone: the largest
/// products a solve forms of them (squares, and the cubes of the Hermite terms over ū) stay within
/// f64 (about 1e308). A solve of such numbers that overflows divides by a knot gap too small.
const MAX_MAGNITUDE_WITHOUT_OVERFLOW: f64 = 1e100;

/// Why a solve overflowed: two points or knots too close together, named by the smallest gap (it
/// is subnormal, or far smaller than the largest gap: [`MAX_KNOT_GAP_RATIO`], or the points and
/// knots are too small to overflow by their size: [`MAX_MAGNITUDE_WITHOUT_OVERFLOW`]); otherwise
/// [`SplineError::Overflow`], numbers too large. In function mode the knots are the points' x, and
/// the error is [`SplineError::XTooClose`].
pub(crate) fn overflow_error(
    points: &[DVec2],
    knots: &[f64],
    parametrization: &Parametrization,
) -> SplineError {
    let gaps = knots.windows(2).map(|pair| pair[1] - pair[0]);
    let largest = gaps.clone().fold(0.0_f64, f64::max);
    let Some((index, smallest)) = gaps.enumerate().min_by(|a, b| a.1.total_cmp(&b.1)) else {
        return SplineError::Overflow;
    };
    let magnitude = points
        .iter()
        .map(|point| point.abs().max_element())
        .chain(knots.iter().map(|knot| knot.abs()))
        .fold(0.0_f64, f64::max);
    let gaps_in_range = smallest >= f64::MIN_POSITIVE && largest / smallest <= MAX_KNOT_GAP_RATIO;
    if gaps_in_range && magnitude > MAX_MAGNITUDE_WITHOUT_OVERFLOW {
        return SplineError::Overflow;
    }
    match parametrization {
        Parametrization::Chordal | Parametrization::Centripetal { .. } => {
            SplineError::PointsTooClose {
                index,
                next: (index + 1) % points.len(),
            }
        }
        Parametrization::FunctionOfX => SplineError::XTooClose {
            index,
            next: index + 1,
        },
        _ => SplineError::KnotsTooClose { index },
    }
}

/// The method's own numbers must be finite: the tension c, the clamped end slopes s_0 and s_1, and
/// Kochanek–Bartels's tension, continuity and bias, one set for each of the `point_count` points.
fn check_method(method: &Method, point_count: usize) -> Result<(), SplineError> {
    match *method {
        Method::KochanekBartels(ref parameters) if parameters.len() != point_count => {
            Err(SplineError::KnotShapeCountMismatch {
                needed: point_count,
                got: parameters.len(),
            })
        }
        Method::KochanekBartels(ref parameters) => {
            match parameters.iter().position(|shape| !shape.is_finite()) {
                Some(index) => Err(SplineError::NonFiniteKnotShape { index }),
                None => Ok(()),
            }
        }
        Method::Cardinal { tension } if !tension.is_finite() => Err(SplineError::NonFiniteTension),
        Method::Clamped { start, .. } if !start.is_finite() => {
            Err(SplineError::NonFiniteEndSlope { index: 0 })
        }
        Method::Clamped { end, .. } if !end.is_finite() => {
            Err(SplineError::NonFiniteEndSlope { index: 1 })
        }
        _ => Ok(()),
    }
}

/// The slopes of the C2 family (the solution of its system) and the system itself.
fn c2_slopes(intervals: &Intervals, end: EndCondition) -> (Vec<DVec2>, Option<TridiagonalSystem>) {
    let system = natural_system(intervals, end);
    (system.solution().to_vec(), Some(system))
}

/// One sample of a spline for plotting: the interval it lies on, its parameter u and P, P', P'' there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The interval i whose cubic is evaluated.
    pub interval: usize,
    /// u = u_i + ū h_i.
    pub u: f64,
    /// P(u), dP/du and d²P/du².
    pub point: HermitePoint,
}

impl Spline {
    /// `per_interval` samples on each interval at ū = k / per_interval, k = 0 .. per_interval - 1,
    /// then the end of the last interval (ū = 1): per_interval · intervals + 1 samples in order of u.
    /// A `per_interval` of 0 is taken as 1 (the knots alone).
    pub fn samples(&self, per_interval: usize) -> impl Iterator<Item = Sample> + '_ {
        let per_interval = per_interval.max(1);
        let step = 1.0 / per_interval as f64;
        let sample = |interval: usize, (hermite, &start): (&Hermite, &f64), ubar: f64| Sample {
            interval,
            u: start + ubar * hermite.h,
            point: hermite.evaluate(ubar),
        };
        let inner =
            self.intervals
                .iter()
                .zip(&self.knots)
                .enumerate()
                .flat_map(move |(interval, pair)| {
                    (0..per_interval).map(move |k| sample(interval, pair, k as f64 * step))
                });
        let last = self.intervals.len().checked_sub(1);
        let end = last.and_then(|interval| {
            let pair = (self.intervals.get(interval)?, self.knots.get(interval)?);
            Some(sample(interval, pair, 1.0))
        });
        inner.chain(end)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spline(closed: bool) -> Spline {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(3.0, -1.0),
        ];
        let options = Options {
            closed,
            parametrization: Parametrization::Chordal,
            method: Method::Natural,
        };
        solve(&points, &options).unwrap()
    }

    #[test]
    fn samples_cover_every_interval_in_order_and_end_on_the_last_knot() {
        for closed in [false, true] {
            let spline = spline(closed);
            let samples: Vec<Sample> = spline.samples(4).collect();
            assert_eq!(samples.len(), 4 * spline.intervals.len() + 1);
            assert!(samples.windows(2).all(|pair| pair[0].u < pair[1].u));
            assert_eq!(samples[0].u, spline.knots[0]);
            let last = samples.last().unwrap();
            assert_eq!(last.interval, spline.intervals.len() - 1);
            assert!((last.u - spline.knots.last().unwrap()).abs() < 1e-12);
            assert_eq!(samples[5].interval, 1);
            assert_eq!(samples[5].point, spline.intervals[1].evaluate(0.25));
        }
    }

    #[test]
    fn zero_samples_per_interval_give_the_knots() {
        let spline = spline(false);
        let u: Vec<f64> = spline.samples(0).map(|sample| sample.u).collect();
        assert_eq!(u.len(), spline.knots.len());
        assert!(u
            .iter()
            .zip(&spline.knots)
            .all(|(a, b)| (a - b).abs() < 1e-12));
    }

    #[test]
    fn the_slopes_of_a_c2_spline_are_its_system_solution() {
        for closed in [false, true] {
            let spline = spline(closed);
            assert_eq!(
                spline.system.as_ref().unwrap().solution(),
                &spline.slopes[..]
            );
        }
    }

    #[test]
    fn a_closed_c2_spline_is_periodic_whatever_end_condition_it_names() {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(3.0, -1.0),
            DVec2::new(1.0, -2.0),
        ];
        let solved = |method| {
            solve(
                &points,
                &Options {
                    closed: true,
                    parametrization: Parametrization::Uniform,
                    method,
                },
            )
            .unwrap()
        };
        let natural = solved(Method::Natural);
        assert_eq!(solved(Method::NotAKnot), natural);
        assert_eq!(
            solved(Method::Clamped {
                start: DVec2::X,
                end: DVec2::Y
            }),
            natural
        );
    }
}
