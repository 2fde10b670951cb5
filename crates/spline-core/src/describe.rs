//! What a sighted student sees in a solved spline, as numbers a screen reader can speak: where each
//! coordinate rises and falls, its extrema and inflection points, where an interval overshoots its
//! two points, the continuity at each knot, loops and cusps.
//!
//! Everything is computed from the intervals' coefficients, interval i being
//! x_[i](ū) = a0 + a1 ū + a2 ū² + a3 ū³ on ū in [0, 1] (per coordinate; see [`Hermite`]), so
//! x' ∝ a1 + 2 a2 ū + 3 a3 ū² and x'' ∝ 2 a2 + 6 a3 ū: the turning points are the real roots of a
//! quadratic, the inflection points the root of a linear function.

use glam::DVec2;

use crate::{Hermite, Spline};

/// How close to zero, relative to the size of the numbers it is computed from, a derivative, a jump
/// or an excess counts as zero: far above the rounding of a solve (about 1e-15 relative), far below
/// anything a student could see.
pub const DESCRIPTION_TOLERANCE: f64 = 1e-9;

/// A coordinate of the curve: every formula acts on x and y separately.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// The x coordinate.
    X,
    /// The y coordinate.
    Y,
}

impl Axis {
    /// `"x"` or `"y"`.
    #[must_use]
    pub fn code(self) -> &'static str {
        match self {
            Self::X => "x",
            Self::Y => "y",
        }
    }

    /// This coordinate of `vector`.
    #[must_use]
    pub fn of(self, vector: DVec2) -> f64 {
        match self {
            Self::X => vector.x,
            Self::Y => vector.y,
        }
    }
}

/// Whether a coordinate rises, falls or stays constant over part of an interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trend {
    /// The derivative is positive.
    Rising,
    /// The derivative is negative.
    Falling,
    /// The derivative is zero throughout (the coordinate is constant on the interval).
    Constant,
}

/// Part of an interval, ū from `from` to `to`, where one coordinate has one [`Trend`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// The interval i.
    pub interval: usize,
    /// The coordinate.
    pub axis: Axis,
    /// Where the piece starts, ū in [0, 1].
    pub from: f64,
    /// Where it ends.
    pub to: f64,
    /// What the coordinate does on it.
    pub trend: Trend,
}

/// A point of an interval where a coordinate's derivative is zero and changes sign.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremum {
    /// The interval i.
    pub interval: usize,
    /// The coordinate.
    pub axis: Axis,
    /// Where, ū in (0, 1).
    pub ubar: f64,
    /// The coordinate's value there.
    pub value: f64,
    /// A maximum (rising, then falling) or a minimum.
    pub maximum: bool,
}

/// A point inside an interval where a coordinate's second derivative changes sign:
/// ū = -a2 / (3 a3), where 2 a2 + 6 a3 ū = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inflection {
    /// The interval i.
    pub interval: usize,
    /// The coordinate.
    pub axis: Axis,
    /// Where, ū in (0, 1).
    pub ubar: f64,
    /// The coordinate's value there.
    pub value: f64,
}

/// Where an interval's coordinate leaves the range of its two points P_i and P_{i+1}.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overshoot {
    /// The interval i.
    pub interval: usize,
    /// The coordinate.
    pub axis: Axis,
    /// Where the coordinate is furthest outside the range, ū in (0, 1).
    pub ubar: f64,
    /// The coordinate's value there.
    pub value: f64,
    /// How far outside: value - max(x_i, x_{i+1}) above, min(x_i, x_{i+1}) - value below (> 0).
    pub beyond: f64,
}

/// The highest order k for which P, P', ..., P^(k) agree from both sides of a knot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Continuity {
    /// Not even the points agree (not met by a Hermite spline; kept so a jump is never hidden).
    None,
    /// The points agree (C0).
    C0,
    /// And the first derivatives dP/du (C1).
    C1,
    /// And the second derivatives d²P/du² (C2).
    C2,
}

/// A knot where two intervals meet: every interior knot of an open curve, every knot of a closed one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// The knot (and point) index i: interval i - 1 ends here and interval i starts
    /// (on a closed curve, knot 0 joins the last interval to the first).
    pub knot: usize,
    /// P_[i-1](1) - P_[i](0): the right limit subtracted from the left one, in value.
    pub value_jump: DVec2,
    /// The same for dP/du.
    pub first_jump: DVec2,
    /// The same for d²P/du²: x''_[i-1](1) - x''_[i](0) = (2 a2 + 6 a3)/h² on the left minus 2 a2/h² on the right.
    pub second_jump: DVec2,
    /// d²P/du² from the left, (2 a2 + 6 a3)/h_{i-1}² of interval i - 1.
    pub second_left: DVec2,
    /// d²P/du² from the right, 2 a2/h_i² of interval i.
    pub second_right: DVec2,
    /// The order of continuity the jumps show (each compared with [`DESCRIPTION_TOLERANCE`]).
    pub continuity: Continuity,
}

/// A point inside an interval where P' = 0 (both coordinates stop): the curve may turn back sharply.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cusp {
    /// The interval i.
    pub interval: usize,
    /// Where, ū in [0, 1].
    pub ubar: f64,
    /// P there.
    pub point: DVec2,
}

/// A point the curve passes twice: P_[i](s) = P_[j](t) with (i, s) before (j, t) along the curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    /// The interval of the first pass.
    pub first_interval: usize,
    /// Its ū.
    pub first_ubar: f64,
    /// The interval of the second pass (equal to the first for a loop within one interval).
    pub second_interval: usize,
    /// Its ū.
    pub second_ubar: f64,
    /// Where the curve crosses itself.
    pub point: DVec2,
}

/// Everything [`describe`] finds, each list in order of interval (and ū).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Description {
    /// Per interval and coordinate, the pieces where it rises, falls or stays.
    pub pieces: Vec<Piece>,
    /// The turning points of x(u) and y(u).
    pub extrema: Vec<Extremum>,
    /// The inflection points of x(u) and y(u).
    pub inflections: Vec<Inflection>,
    /// Where an interval leaves the range of its two points, at most one per interval and coordinate.
    pub overshoots: Vec<Overshoot>,
    /// The continuity at each joint.
    pub joints: Vec<Joint>,
    /// The points inside intervals where P' = 0.
    pub cusps: Vec<Cusp>,
    /// The self-intersections, within an interval and between two: at most [`MAX_CROSSINGS`].
    pub crossings: Vec<Crossing>,
    /// Whether the curve crosses itself more often than `crossings` holds (the search stopped at
    /// [`MAX_CROSSINGS`], or at [`MAX_COMPARISONS`] comparisons of pieces).
    pub more_crossings: bool,
}

/// The most crossings [`describe`] lists: a curve that crosses itself more often is a tangle, and
/// a listener needs to know that, not where each crossing lies.
pub const MAX_CROSSINGS: usize = 64;
/// The most pairs of pieces the search for crossings compares for the whole curve, which bounds its
/// time on a tangle of many intervals.
pub const MAX_COMPARISONS: u32 = 2_000_000;

/// Describes a solved spline (see [`describe_intervals`]).
#[must_use]
pub fn describe(spline: &Spline, closed: bool) -> Description {
    describe_intervals(&spline.intervals, closed)
}

/// Where coordinate `axis` of each interval leaves the range of its two points, at most once per
/// interval, in order: the [`Description::overshoots`] of [`describe_intervals`] for one
/// coordinate, without the rest of the description. For a function y(x), the overshoots in y.
#[must_use]
pub fn overshoots(intervals: &[Hermite], axis: Axis) -> Vec<Overshoot> {
    let mut found = Description::default();
    for (index, hermite) in intervals.iter().enumerate() {
        describe_coordinate(index, axis, hermite, &mut found);
    }
    found.overshoots
}

/// Describes the curve made of `intervals` (the last one joining the first when `closed`).
/// O(n) but for the crossings, which test the pairs of intervals whose bounding boxes overlap.
#[must_use]
pub fn describe_intervals(intervals: &[Hermite], closed: bool) -> Description {
    let mut description = Description::default();
    for (index, hermite) in intervals.iter().enumerate() {
        for axis in [Axis::X, Axis::Y] {
            describe_coordinate(index, axis, hermite, &mut description);
        }
        description.cusps.extend(cusps(index, hermite));
        description.crossings.extend(loop_within(index, hermite));
    }
    let joints = if closed {
        0..intervals.len()
    } else {
        1..intervals.len()
    };
    description.joints = joints
        .filter_map(|knot| {
            let left = intervals.get((knot + intervals.len() - 1) % intervals.len())?;
            Some(joint(knot, left, intervals.get(knot)?))
        })
        .collect();
    let (between, more) = crossings_between(intervals, closed);
    description.crossings.extend(between);
    description.more_crossings = more || description.crossings.len() > MAX_CROSSINGS;
    description.crossings.truncate(MAX_CROSSINGS);
    description
}

/// The pieces, extrema, inflection and overshoot of one coordinate x(ū) of one interval.
fn describe_coordinate(interval: usize, axis: Axis, hermite: &Hermite, into: &mut Description) {
    let [a0, a1, a2, a3] = hermite.a.map(|a| axis.of(a));
    let value = |ubar: f64| a0 + ubar * (a1 + ubar * (a2 + ubar * a3));
    let slope = |ubar: f64| a1 + ubar * (2.0 * a2 + ubar * 3.0 * a3);
    let slope_scale = a1.abs() + 2.0 * a2.abs() + 3.0 * a3.abs();
    let trend = |from: f64, to: f64| {
        let middle = slope(0.5 * (from + to));
        if middle.abs() <= DESCRIPTION_TOLERANCE * slope_scale {
            Trend::Constant
        } else if middle > 0.0 {
            Trend::Rising
        } else {
            Trend::Falling
        }
    };
    // Split [0, 1] at the roots of x' = a1 + 2 a2 ū + 3 a3 ū², then join neighbours of one trend
    // (a double root does not turn the coordinate back).
    let mut bounds = vec![0.0];
    bounds.extend(quadratic_roots_inside(a1, 2.0 * a2, 3.0 * a3));
    bounds.push(1.0);
    let mut pieces: Vec<Piece> = Vec::new();
    for pair in bounds.windows(2) {
        let trend = trend(pair[0], pair[1]);
        match pieces.last_mut() {
            Some(last) if last.trend == trend => last.to = pair[1],
            _ => pieces.push(Piece {
                interval,
                axis,
                from: pair[0],
                to: pair[1],
                trend,
            }),
        }
    }
    let extrema: Vec<Extremum> = pieces
        .windows(2)
        .filter(|pair| pair[0].trend != Trend::Constant && pair[1].trend != Trend::Constant)
        .map(|pair| Extremum {
            interval,
            axis,
            ubar: pair[0].to,
            value: value(pair[0].to),
            maximum: pair[0].trend == Trend::Rising,
        })
        .collect();
    // x'' = 2 a2 + 6 a3 ū changes sign at ū = -a2 / (3 a3) when a3 is not zero.
    if a3.abs() > DESCRIPTION_TOLERANCE * (a2.abs() + a3.abs()) {
        let ubar = -a2 / (3.0 * a3);
        if inside_the_interval(ubar) {
            into.inflections.push(Inflection {
                interval,
                axis,
                ubar,
                value: value(ubar),
            });
        }
    }
    // The range of x on [0, 1] is reached at an end or a turning point.
    let (start, end) = (a0, value(1.0));
    let (low, high) = (start.min(end), start.max(end));
    let value_scale = a0.abs() + a1.abs() + a2.abs() + a3.abs();
    let furthest = extrema
        .iter()
        .map(|extremum| {
            let beyond = if extremum.maximum {
                extremum.value - high
            } else {
                low - extremum.value
            };
            (extremum, beyond)
        })
        .filter(|(_, beyond)| *beyond > DESCRIPTION_TOLERANCE * value_scale)
        .max_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((extremum, beyond)) = furthest {
        into.overshoots.push(Overshoot {
            interval,
            axis,
            ubar: extremum.ubar,
            value: extremum.value,
            beyond,
        });
    }
    into.extrema.extend(extrema);
    into.pieces.extend(pieces);
}

/// Whether ū lies inside (0, 1) by more than [`DESCRIPTION_TOLERANCE`]: a root at a knot (x'' = 0
/// at a natural end, computed as 1e-17) belongs to the knot, not to the interval.
fn inside_the_interval(ubar: f64) -> bool {
    ubar > DESCRIPTION_TOLERANCE && ubar < 1.0 - DESCRIPTION_TOLERANCE
}

/// The real roots of c0 + c1 t + c2 t² inside (0, 1) (see [`inside_the_interval`]), ascending; a double root once.
/// A c2 negligible beside c0 and c1 is taken as zero (the linear case). The larger root in
/// magnitude comes from the formula with no cancellation, q = -(c1 + sign(c1) √D)/2, the other
/// from the product of the roots, c0/c2 (Numerical Recipes, §5.6).
pub fn quadratic_roots_inside(c0: f64, c1: f64, c2: f64) -> Vec<f64> {
    let scale = c0.abs() + c1.abs() + c2.abs();
    let inside = |t: &f64| inside_the_interval(*t);
    if scale == 0.0 {
        return Vec::new();
    }
    let mut roots = if c2.abs() <= f64::EPSILON * scale {
        if c1 == 0.0 {
            Vec::new()
        } else {
            vec![-c0 / c1]
        }
    } else {
        let discriminant = c1 * c1 - 4.0 * c2 * c0;
        if discriminant < -f64::EPSILON * c1 * c1 {
            Vec::new()
        } else {
            let root = discriminant.max(0.0).sqrt();
            let q = -0.5 * (c1 + root.copysign(c1));
            if q == 0.0 {
                vec![0.0]
            } else if root == 0.0 {
                vec![q / c2]
            } else {
                vec![q / c2, c0 / q]
            }
        }
    };
    roots.retain(inside);
    roots.sort_by(f64::total_cmp);
    roots
}

/// The points of `hermite` strictly inside the interval where P' = 0: the roots of x' of which
/// y' is zero as well (or of y' when x is constant).
fn cusps(interval: usize, hermite: &Hermite) -> Vec<Cusp> {
    let [_, a1, a2, a3] = hermite.a;
    let derivative = |ubar: f64| a1 + ubar * (2.0 * a2 + ubar * 3.0 * a3);
    let scale = (a1.abs() + 2.0 * a2.abs() + 3.0 * a3.abs()).max_element();
    let roots =
        |axis: Axis| quadratic_roots_inside(axis.of(a1), 2.0 * axis.of(a2), 3.0 * axis.of(a3));
    let x_constant = (a1.x.abs() + a2.x.abs() + a3.x.abs()) <= DESCRIPTION_TOLERANCE * scale;
    let candidates = if x_constant {
        roots(Axis::Y)
    } else {
        roots(Axis::X)
    };
    candidates
        .into_iter()
        .filter(|&ubar| derivative(ubar).abs().max_element() <= DESCRIPTION_TOLERANCE * scale)
        .map(|ubar| Cusp {
            interval,
            ubar,
            point: hermite.evaluate(ubar).value,
        })
        .collect()
}

/// The joint of `left` (interval knot - 1) and `right` (interval knot) at their shared knot.
fn joint(knot: usize, left: &Hermite, right: &Hermite) -> Joint {
    let (from_left, from_right) = (left.evaluate(1.0), right.evaluate(0.0));
    let jump = |a: DVec2, b: DVec2, scale: f64| {
        let difference = a - b;
        let agrees = difference.abs().max_element() <= DESCRIPTION_TOLERANCE * scale;
        (difference, agrees)
    };
    // Each derivative is compared relative to the size of the numbers it is computed from, on both
    // sides: Σ|a_k| / h^k for the k-th (its rounding error is a few ulps of that, also where the
    // derivative itself is zero, as on a straight line).
    let size = |hermite: &Hermite, power: i32| {
        let [a0, a1, a2, a3] = hermite.a.map(DVec2::abs);
        (a0 + a1 + a2 + a3).max_element() / hermite.h.powi(power)
    };
    let scale = |power: i32| size(left, power).max(size(right, power));
    let (value_jump, c0) = jump(from_left.value, from_right.value, scale(0));
    let (first_jump, c1) = jump(from_left.first, from_right.first, scale(1));
    let (second_jump, c2) = jump(from_left.second, from_right.second, scale(2));
    let continuity = match (c0, c1, c2) {
        (false, _, _) => Continuity::None,
        (true, false, _) => Continuity::C0,
        (true, true, false) => Continuity::C1,
        (true, true, true) => Continuity::C2,
    };
    Joint {
        knot,
        value_jump,
        first_jump,
        second_jump,
        second_left: from_left.second,
        second_right: from_right.second,
        continuity,
    }
}

/// The loop of one interval, if it has one: P(s) = P(t) with 0 <= s < t <= 1.
///
/// Dividing P(s) - P(t) = a1 (s - t) + a2 (s² - t²) + a3 (s³ - t³) by s - t leaves, with σ = s + t
/// and π = s t, a1 + a2 σ + a3 (σ² - π) = 0 in both coordinates. Eliminating π:
/// σ = -(a1 × a3)/(a2 × a3) (× the 2-D cross product), then π = σ² + (a1 + a2 σ)/a3 in the coordinate
/// with the larger |a3|, and s, t are the roots of z² - σ z + π, distinct and both in [0, 1].
fn loop_within(interval: usize, hermite: &Hermite) -> Option<Crossing> {
    let [_, a1, a2, a3] = hermite.a;
    let cross = |a: DVec2, b: DVec2| a.x * b.y - a.y * b.x;
    let denominator = cross(a2, a3);
    let scale = a2.length() * a3.length();
    if denominator.abs() <= DESCRIPTION_TOLERANCE * scale || scale == 0.0 {
        return None;
    }
    let sum = -cross(a1, a3) / denominator;
    let axis = if a3.x.abs() >= a3.y.abs() {
        Axis::X
    } else {
        Axis::Y
    };
    let product = sum * sum + (axis.of(a1) + axis.of(a2) * sum) / axis.of(a3);
    let discriminant = sum * sum - 4.0 * product;
    if discriminant <= DESCRIPTION_TOLERANCE {
        return None;
    }
    let root = discriminant.sqrt();
    let (s, t) = (0.5 * (sum - root), 0.5 * (sum + root));
    ((0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t)).then(|| Crossing {
        first_interval: interval,
        first_ubar: s,
        second_interval: interval,
        second_ubar: t,
        point: hermite.evaluate(s).value,
    })
}

/// How deep [`crossings_of`] splits two intervals before it takes overlapping pieces as a crossing:
/// 2^-40 of an interval in ū.
const MAX_SPLIT_DEPTH: u32 = 40;
/// Crossings of two intervals this close in ū on both are one crossing (the subdivision finds a
/// crossing in every piece that touches it).
const SAME_CROSSING: f64 = 1e-6;
/// A joint's own point is not a crossing: pieces within this distance in ū of both sides of the
/// shared knot of two neighbouring intervals are left out.
const NEAR_JOINT: f64 = 1e-4;
/// At most this many crossings are reported for one pair of intervals (two intervals that run
/// along each other meet everywhere).
const MAX_CROSSINGS_PER_PAIR: usize = 8;
/// At most this many pairs of pieces are compared for one pair of intervals: two intervals that
/// run along each other overlap in every piece, and the splitting would never end.
const MAX_COMPARISONS_PER_PAIR: u32 = 20_000;

/// The crossings between different intervals: every pair whose Bézier control boxes overlap
/// (a sweep over the boxes sorted by their left edge), split until the overlapping pieces are
/// points; and whether the search stopped early ([`MAX_CROSSINGS`], [`MAX_COMPARISONS`]).
fn crossings_between(intervals: &[Hermite], closed: bool) -> (Vec<Crossing>, bool) {
    let pieces: Vec<BezierPiece> = intervals
        .iter()
        .map(|hermite| BezierPiece::new(hermite.bezier(), 0.0, 1.0))
        .collect();
    let mut order: Vec<usize> = (0..pieces.len()).collect();
    order.sort_by(|&a, &b| pieces[a].low.x.total_cmp(&pieces[b].low.x));
    let count = intervals.len();
    let mut found = Vec::new();
    let mut comparisons = MAX_COMPARISONS;
    let mut stopped = false;
    'sweep: for (rank, &a) in order.iter().enumerate() {
        for &b in &order[rank + 1..] {
            if pieces[b].low.x > pieces[a].high.x {
                break;
            }
            if found.len() > MAX_CROSSINGS || comparisons == 0 {
                stopped = true;
                break 'sweep;
            }
            let (first, second) = (a.min(b), a.max(b));
            // The knot the two share, as (ū on the first, ū on the second), if they are neighbours.
            let shared = if second == first + 1 {
                Some((1.0, 0.0))
            } else if closed && first == 0 && second == count - 1 {
                Some((0.0, 1.0))
            } else {
                None
            };
            // Neighbours along which x or y keeps rising (or falling) meet only at their knot.
            if shared.is_some()
                && [Axis::X, Axis::Y].into_iter().any(|axis| {
                    let trend = strict_trend(&intervals[first], axis);
                    trend.is_some() && trend == strict_trend(&intervals[second], axis)
                })
            {
                continue;
            }
            let mut search = Search {
                shared,
                budget: MAX_COMPARISONS_PER_PAIR.min(comparisons),
                hits: Vec::new(),
            };
            search.crossings_of(&pieces[first], &pieces[second], MAX_SPLIT_DEPTH);
            comparisons -= MAX_COMPARISONS_PER_PAIR.min(comparisons) - search.budget;
            let hits = search.hits;
            found.extend(hits.into_iter().map(|(s, t)| Crossing {
                first_interval: first,
                first_ubar: s,
                second_interval: second,
                second_ubar: t,
                point: intervals[first].evaluate(s).value,
            }));
        }
    }
    found.sort_by(|a, b| {
        (a.first_interval, a.second_interval)
            .cmp(&(b.first_interval, b.second_interval))
            .then(a.first_ubar.total_cmp(&b.first_ubar))
    });
    (found, stopped)
}

/// Rising or Falling when coordinate `axis` of `hermite` does so on the whole interval (x' has no
/// root inside it and is not zero throughout), else None.
fn strict_trend(hermite: &Hermite, axis: Axis) -> Option<Trend> {
    let [_, a1, a2, a3] = hermite.a.map(|a| axis.of(a));
    if !quadratic_roots_inside(a1, 2.0 * a2, 3.0 * a3).is_empty() {
        return None;
    }
    let middle = a1 + a2 + 0.75 * a3;
    let scale = a1.abs() + 2.0 * a2.abs() + 3.0 * a3.abs();
    if middle.abs() <= DESCRIPTION_TOLERANCE * scale {
        None
    } else if middle > 0.0 {
        Some(Trend::Rising)
    } else {
        Some(Trend::Falling)
    }
}

/// A piece of an interval's Bézier curve, ū from `from` to `to`, with its control points' box.
struct BezierPiece {
    points: [DVec2; 4],
    from: f64,
    to: f64,
    low: DVec2,
    high: DVec2,
}

impl BezierPiece {
    fn new(points: [DVec2; 4], from: f64, to: f64) -> Self {
        let low = points.iter().copied().fold(points[0], DVec2::min);
        let high = points.iter().copied().fold(points[0], DVec2::max);
        Self {
            points,
            from,
            to,
            low,
            high,
        }
    }

    /// The two halves (de Casteljau at ½).
    fn halves(&self) -> [Self; 2] {
        let [p0, p1, p2, p3] = self.points;
        let (q0, q1, q2) = (p0.midpoint(p1), p1.midpoint(p2), p2.midpoint(p3));
        let (r0, r1) = (q0.midpoint(q1), q1.midpoint(q2));
        let middle = r0.midpoint(r1);
        let split = 0.5 * (self.from + self.to);
        [
            Self::new([p0, q0, r0, middle], self.from, split),
            Self::new([middle, r1, q2, p3], split, self.to),
        ]
    }

    fn overlaps(&self, other: &Self) -> bool {
        self.low.cmple(other.high).all() && other.low.cmple(self.high).all()
    }

    fn size(&self) -> f64 {
        (self.high - self.low).max_element()
    }
}

/// The search for the crossings of two intervals.
struct Search {
    /// The knot two neighbours share, as (ū on the first, ū on the second): not a crossing.
    shared: Option<(f64, f64)>,
    /// How many more pairs of pieces may be compared ([`MAX_COMPARISONS_PER_PAIR`]).
    budget: u32,
    /// The (ū, ū) found, one per crossing, at most [`MAX_CROSSINGS_PER_PAIR`].
    hits: Vec<(f64, f64)>,
}

impl Search {
    /// Finds where pieces `a` and `b` cross, by splitting both while their boxes overlap, down to
    /// pieces of a negligible size or `depth` more splits.
    fn crossings_of(&mut self, a: &BezierPiece, b: &BezierPiece, depth: u32) {
        if self.budget == 0 || self.hits.len() >= MAX_CROSSINGS_PER_PAIR || !a.overlaps(b) {
            return;
        }
        self.budget -= 1;
        let near = |from: f64, to: f64, knot: f64| {
            (from - knot).abs().max((to - knot).abs()) <= NEAR_JOINT
        };
        if let Some((on_a, on_b)) = self.shared {
            if near(a.from, a.to, on_a) && near(b.from, b.to, on_b) {
                return;
            }
        }
        let tiny = DESCRIPTION_TOLERANCE * (a.size() + b.size() + a.high.abs().max_element());
        if depth == 0 || (a.size() <= tiny && b.size() <= tiny) {
            let hit = (0.5 * (a.from + a.to), 0.5 * (b.from + b.to));
            let known = self.hits.iter().any(|&(s, t)| {
                (s - hit.0).abs() <= SAME_CROSSING && (t - hit.1).abs() <= SAME_CROSSING
            });
            if !known {
                self.hits.push(hit);
            }
            return;
        }
        for half_a in &a.halves() {
            for half_b in &b.halves() {
                self.crossings_of(half_a, half_b, depth - 1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_roots_are_found_inside_the_unit_interval_only() {
        // (t - 0.25)(t - 0.75) = t² - t + 3/16.
        assert_eq!(
            quadratic_roots_inside(3.0 / 16.0, -1.0, 1.0),
            vec![0.25, 0.75]
        );
        // (t - 0.5)(t - 2): one root inside.
        assert_eq!(quadratic_roots_inside(1.0, -2.5, 1.0), vec![0.5]);
        // t² + 1: none.
        assert!(quadratic_roots_inside(1.0, 0.0, 1.0).is_empty());
        // Linear: 1 - 4t.
        assert_eq!(quadratic_roots_inside(1.0, -4.0, 0.0), vec![0.25]);
        // A double root: (t - 0.5)².
        assert_eq!(quadratic_roots_inside(0.25, -1.0, 1.0), vec![0.5]);
        assert!(quadratic_roots_inside(0.0, 0.0, 0.0).is_empty());
    }
}
