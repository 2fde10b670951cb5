//! Exercise kind 6, "make it so": the student moves the points or sets the tension until a stated
//! property of the curve holds ([`Goal`]). The core checks the property on the student's curve
//! with a stated tolerance and says how far off it is ([`GoalCheck`]).
//!
//! A [`MakeItSo`] is drawn from a seed ([`MakeItSo::from_seed`]) so that its goal is reachable: the
//! draw keeps only goals that the curve does not meet at the start and that a known setting meets
//! ([`MakeItSo::solution`], the answer key's).

use glam::DVec2;

use spline_core::{describe, solve, Axis, Method, Options, Parametrization, Spline};

use crate::exercise::{friendly_points, SplitMix64};
use crate::ExerciseError;

/// The curve passes through the target when it comes this close (in the points' units).
pub const PASS_THROUGH_TOLERANCE: f64 = 0.05;
/// The tangent points along the asked direction when its angle to it is at most this (degrees).
pub const TANGENT_TOLERANCE_DEGREES: f64 = 2.0;
/// An interval does not overshoot when it goes beyond the range of its two points by at most this.
pub const OVERSHOOT_TOLERANCE: f64 = 0.01;
/// x″ (or y″) is continuous at a joint when its jump there is at most this (units per u²).
pub const SECOND_DERIVATIVE_TOLERANCE: f64 = 0.1;

/// A drawn goal is off at the start by at least this many tolerances, so that there is work to do.
const MIN_START_OFF: f64 = 6.0;
/// A no-overshoot goal's interval joins points at least this far apart, so that its dip is seen.
const MIN_OVERSHOOT_CHORD: f64 = 2.0;
/// The tensions a pass-through target is drawn on.
const TARGET_TENSIONS: [f64; 3] = [0.5, 0.7, 0.9];
/// A target point is written with this many decimals.
const TARGET_DECIMALS: i32 = 2;
/// The directions a tangent goal asks for.
const DIRECTIONS: [DVec2; 4] = [
    DVec2::new(1.0, 0.0),
    DVec2::new(0.0, 1.0),
    DVec2::new(1.0, 1.0),
    DVec2::new(1.0, -1.0),
];
/// The tension steps the answer key tries, 0, 1/TENSION_STEPS, ..., 1 (the slider's steps).
const TENSION_STEPS: usize = 100;
/// Samples per interval before the closest point to a target is refined.
const DISTANCE_SAMPLES: usize = 64;
/// Ternary-search steps that refine the closest point (each keeps 2/3 of the bracket).
const REFINE_STEPS: usize = 60;
/// A jump that changes by less than this when a coordinate moves by 1 does not depend on it.
const RATE_FLOOR: f64 = 1e-9;

/// What the curve must do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Goal {
    /// Pass through `target` (set the tension).
    PassThrough {
        /// The target point.
        target: DVec2,
    },
    /// The tangent at knot `knot` along `direction`, either way (move the points).
    TangentAlong {
        /// The knot i.
        knot: usize,
        /// The direction, not normalized (e.g. (1, 1)).
        direction: DVec2,
    },
    /// Interval `interval` stays, in `axis`, between the coordinates of its two points (set the
    /// tension).
    NoOvershoot {
        /// The interval i.
        interval: usize,
        /// x or y.
        axis: Axis,
    },
    /// The second derivative of `axis` continuous at knot `knot` (move the points).
    SecondDerivativeContinuous {
        /// The knot i, an inner one.
        knot: usize,
        /// x or y.
        axis: Axis,
    },
}

/// What the student may change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Editable {
    /// Move the points (not add or delete any).
    Points,
    /// Set the cardinal tension c.
    Tension,
}

impl Editable {
    /// `"points"` or `"tension"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::Points => "points",
            Self::Tension => "tension",
        }
    }
}

impl Goal {
    /// A stable kebab-case name: `"pass-through"`, `"tangent-along"`, `"no-overshoot"`,
    /// `"second-derivative-continuous"`.
    pub fn code(&self) -> &'static str {
        match self {
            Self::PassThrough { .. } => "pass-through",
            Self::TangentAlong { .. } => "tangent-along",
            Self::NoOvershoot { .. } => "no-overshoot",
            Self::SecondDerivativeContinuous { .. } => "second-derivative-continuous",
        }
    }

    /// What the student may change to reach it.
    pub fn editable(&self) -> Editable {
        match self {
            Self::PassThrough { .. } | Self::NoOvershoot { .. } => Editable::Tension,
            Self::TangentAlong { .. } | Self::SecondDerivativeContinuous { .. } => Editable::Points,
        }
    }

    /// How far off the goal may be and still count as met, in the unit of [`Goal::off`].
    pub fn tolerance(&self) -> f64 {
        match self {
            Self::PassThrough { .. } => PASS_THROUGH_TOLERANCE,
            Self::TangentAlong { .. } => TANGENT_TOLERANCE_DEGREES,
            Self::NoOvershoot { .. } => OVERSHOOT_TOLERANCE,
            Self::SecondDerivativeContinuous { .. } => SECOND_DERIVATIVE_TOLERANCE,
        }
    }

    /// The jump x″_[i-1](1) - x″_[i](0) of a second-derivative goal, with its sign (`None` for the
    /// other goals, or where the knot has no joint).
    fn off_signed(&self, spline: &Spline, closed: bool) -> Option<f64> {
        let Self::SecondDerivativeContinuous { knot, axis } = *self else {
            return None;
        };
        describe(spline, closed)
            .joints
            .iter()
            .find(|joint| joint.knot == knot)
            .map(|joint| axis.of(joint.second_jump))
    }

    /// How far `spline` (a curve, `closed` or not) is from the goal:
    /// - pass through: the distance from the target to the nearest point of the curve;
    /// - tangent: the angle in degrees (0 to 90) between the slope m_i and the direction's line
    ///   (90 for a zero slope);
    /// - no overshoot: the largest distance the interval goes beyond [min, max] of its two points'
    ///   coordinates (0 within);
    /// - second derivative: |x″_[i-1](1) - x″_[i](0)| at the knot.
    ///
    /// `None` where the curve has no such knot or interval.
    pub fn off(&self, spline: &Spline, closed: bool) -> Option<f64> {
        match *self {
            Self::PassThrough { target } => Some(distance_to(spline, target)),
            Self::TangentAlong { knot, direction } => {
                let slope = *spline.slopes.get(knot)?;
                if slope == DVec2::ZERO || direction == DVec2::ZERO {
                    return Some(90.0);
                }
                // atan2(|m × d|, |m · d|): exact near 0°, where an arccosine loses half its digits.
                let angle = slope
                    .perp_dot(direction)
                    .abs()
                    .atan2(slope.dot(direction).abs());
                Some(angle.to_degrees())
            }
            Self::NoOvershoot { interval, axis } => {
                spline.intervals.get(interval)?;
                let beyond = describe(spline, closed)
                    .overshoots
                    .iter()
                    .filter(|overshoot| overshoot.interval == interval && overshoot.axis == axis)
                    .map(|overshoot| overshoot.beyond)
                    .fold(0.0, f64::max);
                Some(beyond)
            }
            Self::SecondDerivativeContinuous { .. } => {
                self.off_signed(spline, closed).map(f64::abs)
            }
        }
    }
}

/// A check of the student's curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoalCheck {
    /// `off` is within the tolerance.
    pub met: bool,
    /// How far off ([`Goal::off`]).
    pub off: f64,
    /// The goal's tolerance ([`Goal::tolerance`]).
    pub tolerance: f64,
}

/// A curve, a goal for it, and what the student may change.
#[derive(Clone, Debug, PartialEq)]
pub struct MakeItSo {
    points: Vec<DVec2>,
    options: Options,
    goal: Goal,
}

impl MakeItSo {
    /// The exercise that starts on the curve through `points` and asks for `goal`.
    ///
    /// # Errors
    /// The errors of [`solve`]; [`ExerciseError::TargetNotInMethod`] for a tension goal on a method
    /// other than cardinal; [`ExerciseError::TargetOutOfRange`] for a knot or interval the curve does
    /// not have (a second-derivative goal needs an inner knot: 1 to n - 2 open).
    pub fn new(points: Vec<DVec2>, options: Options, goal: Goal) -> Result<Self, ExerciseError> {
        let spline = solve(&points, &options)?;
        let cardinal = matches!(options.method, Method::Cardinal { .. });
        if goal.editable() == Editable::Tension && !cardinal {
            return Err(ExerciseError::TargetNotInMethod);
        }
        let (index, got) = match goal {
            Goal::PassThrough { .. } => (0, 1),
            Goal::TangentAlong { knot, .. } | Goal::SecondDerivativeContinuous { knot, .. } => {
                (knot, spline.slopes.len())
            }
            Goal::NoOvershoot { interval, .. } => (interval, spline.intervals.len()),
        };
        // A second-derivative goal at an end knot has no joint: `off` is None there.
        if index >= got || goal.off(&spline, options.closed).is_none() {
            return Err(ExerciseError::TargetOutOfRange { index, got });
        }
        Ok(Self {
            points,
            options,
            goal,
        })
    }

    /// The points the curve starts with.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// The curve's settings at the start (the tension is the one the student starts from).
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// What the curve must do.
    pub fn goal(&self) -> Goal {
        self.goal
    }

    /// Checks the curve the student made: the exercise's curve with `points` if the goal moves the
    /// points, and with tension `tension` if it sets the tension (the other one is ignored).
    ///
    /// # Errors
    /// [`ExerciseError::PointCountChanged`] if the points are moved and their number is not the
    /// exercise's; the errors of [`solve`] for the student's curve (e.g. two points dragged onto
    /// one with chordal knots).
    pub fn check(&self, points: &[DVec2], tension: f64) -> Result<GoalCheck, ExerciseError> {
        let (points, options) = self.student_curve(points, tension)?;
        let spline = solve(points, &options)?;
        let off = self
            .goal
            .off(&spline, options.closed)
            .expect("the goal's knot or interval is the exercise's, which has the same points");
        let tolerance = self.goal.tolerance();
        Ok(GoalCheck {
            met: off <= tolerance,
            off,
            tolerance,
        })
    }

    /// A curve that meets the goal, as the answer key gives it: the points and the tension.
    /// Tension goals, among the tensions 0, 0.01, ..., 1: the one that comes nearest the target, or
    /// the first without overshoot (every larger one has none either). Point goals: one point moved
    /// (see [`MakeItSo::from_seed`]).
    pub fn solution(&self) -> Option<(Vec<DVec2>, f64)> {
        let tension = self.tension();
        let meets = |points: &[DVec2], tension: f64| {
            self.check(points, tension).is_ok_and(|check| check.met)
        };
        let mut steps = (0..=TENSION_STEPS).map(|step| step as f64 / TENSION_STEPS as f64);
        match self.goal {
            Goal::PassThrough { .. } => steps
                .filter_map(|tension| Some((tension, self.check(&self.points, tension).ok()?)))
                .filter(|(_, check)| check.met)
                .min_by(|a, b| a.1.off.total_cmp(&b.1.off))
                .map(|(tension, _)| (self.points.clone(), tension)),
            Goal::NoOvershoot { .. } => steps
                .find(|&tension| meets(&self.points, tension))
                .map(|tension| (self.points.clone(), tension)),
            Goal::TangentAlong { knot, direction } => {
                // Finite differences on uniform knots: m_i = (P_{i+1} - P_{i-1})/2 at an inner knot.
                let (before, after) = (knot.checked_sub(1)?, knot + 1);
                let mut points = self.points.clone();
                let reach = points.get(after)?.distance(points[before]);
                points[after] = points[before] + direction.normalize() * reach;
                meets(&points, tension).then_some((points, tension))
            }
            Goal::SecondDerivativeContinuous { knot, axis } => {
                // The jump is affine in each coordinate. On Catmull-Rom it does not depend on P_i
                // itself (its weights -6 + 1 cancel on both sides), so a neighbour moves: P_{i+1},
                // or P_{i-1} where P_{i+1} is the end point, whose one-sided slope cancels it too.
                let moved = |index: usize, value: f64| {
                    let mut points = self.points.clone();
                    match axis {
                        Axis::X => points[index].x = value,
                        Axis::Y => points[index].y = value,
                    }
                    let spline = solve(&points, &self.options).ok()?;
                    let jump = self.goal.off_signed(&spline, self.options.closed)?;
                    Some((points, jump))
                };
                [knot + 1, knot.checked_sub(1)?]
                    .into_iter()
                    .filter(|&index| index < self.points.len())
                    .find_map(|index| {
                        let start = axis.of(self.points[index]);
                        let (_, at_start) = moved(index, start)?;
                        let (_, one_over) = moved(index, start + 1.0)?;
                        let rate = one_over - at_start;
                        if rate.abs() < RATE_FLOOR {
                            return None;
                        }
                        let (points, _) = moved(index, start - at_start / rate)?;
                        meets(&points, tension).then_some((points, tension))
                    })
            }
        }
    }

    /// The tension the curve starts with (0 for a method without one).
    fn tension(&self) -> f64 {
        match self.options.method {
            Method::Cardinal { tension } => tension,
            _ => 0.0,
        }
    }

    /// The student's points and options: the exercise's, with what the goal lets them change.
    fn student_curve<'a>(
        &'a self,
        points: &'a [DVec2],
        tension: f64,
    ) -> Result<(&'a [DVec2], Options), ExerciseError> {
        let mut options = self.options.clone();
        match self.goal.editable() {
            Editable::Tension => {
                options.method = Method::Cardinal { tension };
                Ok((&self.points, options))
            }
            Editable::Points if points.len() != self.points.len() => {
                Err(ExerciseError::PointCountChanged {
                    needed: self.points.len(),
                    got: points.len(),
                })
            }
            Editable::Points => Ok((points, options)),
        }
    }

    /// The exercise drawn from `seed`, the same on every machine (the random numbers and friendly
    /// points of [`crate::Exercise::from_seed`]; 5 points, uniform knots, open). Each goal is
    /// equally likely:
    /// - pass through: Catmull-Rom (c = 0) at the start; the target is the middle (ū = 1/2) of a
    ///   drawn interval at a tension c in {0.5, 0.7, 0.9}, written to 2 decimals;
    /// - tangent: finite differences; an inner knot; the direction (1, 0), (0, 1), (1, 1) or
    ///   (1, -1); P_{i+1} moved onto the line through P_{i-1} along it meets the goal;
    /// - no overshoot: Catmull-Rom at the start; an interval (its points at least 2 apart) and a
    ///   coordinate that overshoot;
    /// - second derivative: Catmull-Rom; an inner knot, x or y; moving that coordinate of P_{i+1}
    ///   (of P_{i-1} at the last inner knot) meets it.
    ///
    /// The goal is drawn first; then a draw of the points and the goal's numbers is kept when the
    /// start is off by at least 6 tolerances and [`MakeItSo::solution`] meets the goal; otherwise
    /// the next numbers are drawn for the same goal.
    pub fn from_seed(seed: u64) -> Self {
        let mut random = SplitMix64::new(seed);
        let goal = random.below(GOAL_COUNT);
        loop {
            if let Some(exercise) = draw(&mut random, goal) {
                return exercise;
            }
        }
    }
}

/// The distance from `target` to the nearest point of `spline`: sampled, then refined by a ternary
/// search around the nearest sample (|P(ū) - T|² is smooth, and unimodal near its minimum).
fn distance_to(spline: &Spline, target: DVec2) -> f64 {
    let step = 1.0 / DISTANCE_SAMPLES as f64;
    spline
        .intervals
        .iter()
        .map(|hermite| {
            let distance = |ubar: f64| hermite.evaluate(ubar).value.distance(target);
            let nearest = (0..=DISTANCE_SAMPLES)
                .map(|k| k as f64 * step)
                .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
                .unwrap_or(0.0);
            let (mut low, mut high) = ((nearest - step).max(0.0), (nearest + step).min(1.0));
            for _ in 0..REFINE_STEPS {
                let (left, right) = (low + (high - low) / 3.0, high - (high - low) / 3.0);
                if distance(left) < distance(right) {
                    high = right;
                } else {
                    low = left;
                }
            }
            distance(nearest).min(distance((low + high) / 2.0))
        })
        .fold(f64::INFINITY, f64::min)
}

/// The number of goals [`MakeItSo::from_seed`] draws from.
const GOAL_COUNT: usize = 4;

/// One draw of goal number `goal` (see [`MakeItSo::from_seed`]), or `None` to draw again.
fn draw(random: &mut SplitMix64, goal: usize) -> Option<MakeItSo> {
    const COUNT: usize = 5;
    let points = friendly_points(random, COUNT, false);
    let options = |method| Options {
        closed: false,
        parametrization: Parametrization::Uniform,
        method,
    };
    let catmull_rom = options(Method::Cardinal { tension: 0.0 });
    let axis = |random: &mut SplitMix64| random.pick(&[Axis::X, Axis::Y]);
    let inner_knot = |random: &mut SplitMix64| 1 + random.below(COUNT - 2);
    let (options, goal) = match goal {
        0 => {
            let interval = random.below(COUNT - 1);
            let tension = random.pick(&TARGET_TENSIONS);
            let at = solve(&points, &options(Method::Cardinal { tension })).ok()?;
            let middle = at.intervals[interval].evaluate(0.5).value;
            let scale = 10f64.powi(TARGET_DECIMALS);
            let target = (middle * scale).round() / scale;
            (catmull_rom, Goal::PassThrough { target })
        }
        1 => {
            let goal = Goal::TangentAlong {
                knot: inner_knot(random),
                direction: random.pick(&DIRECTIONS),
            };
            (options(Method::FiniteDifference), goal)
        }
        2 => {
            let interval = random.below(COUNT - 1);
            if points[interval].distance(points[interval + 1]) < MIN_OVERSHOOT_CHORD {
                return None;
            }
            let goal = Goal::NoOvershoot {
                interval,
                axis: axis(random),
            };
            (catmull_rom, goal)
        }
        _ => {
            let goal = Goal::SecondDerivativeContinuous {
                knot: inner_knot(random),
                axis: axis(random),
            };
            (catmull_rom, goal)
        }
    };
    let exercise = MakeItSo::new(points, options, goal).ok()?;
    let start = exercise.check(&exercise.points, exercise.tension()).ok()?;
    let reachable = exercise.solution().is_some();
    (start.off >= MIN_START_OFF * start.tolerance && reachable).then_some(exercise)
}
