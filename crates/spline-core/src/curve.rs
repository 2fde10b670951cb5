//! The curve alone: knots, slopes (both one-sided slopes of Kochanek–Bartels) and a0..a3 of every
//! interval in one flat buffer, with nothing
//! of the derivation kept. It is what drawing reads, and what a front end asks for while no view
//! shows the system or the Thomas steps ([`crate::solve`] keeps those). The Bézier points are not
//! stored either: they are the power form's conversion B0 = a0, B1 = a0 + a1/3,
//! B2 = a0 + (2 a1 + a2)/3, B3 = a0 + a1 + a2 + a3, which a reader computes as it draws
//! ([`crate::Hermite::bezier`] here, web/src/core/layout.ts in the front end).
//!
//! The numbers are the same, to the last bit, as those of [`crate::solve`]: the C2 slopes come from
//! the same Thomas recurrences in the same order of operations, fused with the assembly of the rows
//! so that the system is never stored (the scratch c′_i, and z′_i of a closed curve, live in the
//! part of the buffer the coefficients later fill); an open curve's back substitution builds each
//! interval as soon as its two slopes are known. The slopes' error bound is not part of the solve:
//! [`trusted_digits`] computes it apart, for what shows it.

use glam::DVec2;

use crate::accuracy::{trusted_digits_of, DominantBound};
use crate::knots::{check_point_count, check_points_finite, knot_count, write_checked_knots};
use crate::slopes::{for_each_row, natural_system, EndCondition, Intervals, Row};
use crate::solve::{
    check_method_input, each_hermite, end_condition, is_function, overflow_error, slope_source,
    SlopeSource,
};
use crate::{Hermite, Method, Options, Spline, SplineError};

/// Numbers per interval in the coefficients: a0x, a0y, ..., a3x, a3y.
pub const NUMBERS_PER_INTERVAL: usize = 8;

/// A solved curve in one buffer, back to back: the knots u_i, the slopes m_i (x, y interleaved),
/// for Kochanek–Bartels the incoming slopes m_i⁻ (interleaved; [`Spline::incoming_slopes`]), and
/// a0..a3 of each interval ([`NUMBERS_PER_INTERVAL`] numbers each).
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    numbers: Vec<f64>,
    knot_count: usize,
    slope_count: usize,
    /// slope_count for a method with one-sided slopes, otherwise 0.
    incoming_count: usize,
    /// The largest |coordinate| of the points, found in the pass that builds the intervals.
    largest_coordinate: f64,
}

/// The parts of a curve's buffer while it is filled: the knots (computed first, then read), the
/// slopes m⁺, the slopes m⁻ (empty but for a method with one-sided slopes) and the coefficients
/// (the sweeps' scratch before they are written).
struct Parts<'a> {
    knots: &'a [f64],
    slopes: &'a mut [f64],
    incoming: &'a mut [f64],
    coefficients: &'a mut [f64],
}

impl Curve {
    /// Every number, in the order of the type's documentation.
    #[must_use]
    pub fn numbers(&self) -> &[f64] {
        &self.numbers
    }

    /// u_0 < u_1 < ...: n knots open, n + 1 closed.
    #[must_use]
    pub fn knots(&self) -> &[f64] {
        &self.numbers[..self.knot_count]
    }

    /// m_i = dP/du at each knot, interleaved (a closed curve has n slopes); m_i⁺ for
    /// Kochanek–Bartels.
    #[must_use]
    pub fn slopes(&self) -> &[f64] {
        &self.numbers[self.knot_count..self.incoming_start()]
    }

    /// Kochanek–Bartels's m_i⁻ at each knot, interleaved; `None` for a method with one slope per
    /// knot.
    #[must_use]
    pub fn incoming_slopes(&self) -> Option<&[f64]> {
        (self.incoming_count > 0)
            .then(|| &self.numbers[self.incoming_start()..self.coefficients_start()])
    }

    /// a0..a3 of each interval, interleaved.
    #[must_use]
    pub fn coefficients(&self) -> &[f64] {
        &self.numbers[self.coefficients_start()..]
    }

    /// The number of intervals: n - 1 open, n closed.
    #[must_use]
    pub fn interval_count(&self) -> usize {
        self.knot_count - 1
    }

    /// The largest magnitude of a coordinate of the points, max |x_i|, |y_i|: found by the pass
    /// that builds the intervals, for a front end to check its own limit on the points without a
    /// pass of its own (spline-wasm's `solve`).
    #[must_use]
    pub fn largest_coordinate(&self) -> f64 {
        self.largest_coordinate
    }

    /// The curve of a spline solved with its system through `points`, laid out the same way.
    #[must_use]
    pub fn of_spline(spline: &Spline, points: &[DVec2]) -> Self {
        let incoming = spline.incoming_slopes.as_deref();
        let mut curve = Self::zeroed(spline.knots.len(), spline.slopes.len(), incoming.is_some());
        curve.numbers[..curve.knot_count].copy_from_slice(&spline.knots);
        let parts = curve.parts();
        write_pairs(parts.slopes, &spline.slopes);
        if let Some(incoming) = incoming {
            write_pairs(parts.incoming, incoming);
        }
        for (i, hermite) in spline.intervals.iter().enumerate() {
            write_interval(parts.coefficients, i, hermite);
        }
        curve.largest_coordinate = points
            .iter()
            .fold(0.0, |largest, point| largest.max(point.abs().max_element()));
        curve
    }

    /// A buffer of zeros for `knot_count` knots and `slope_count` slopes (twice, if `one_sided`).
    fn zeroed(knot_count: usize, slope_count: usize, one_sided: bool) -> Self {
        let intervals = knot_count - 1;
        let incoming_count = if one_sided { slope_count } else { 0 };
        let slope_numbers = 2 * (slope_count + incoming_count);
        Self {
            numbers: vec![0.0; knot_count + slope_numbers + NUMBERS_PER_INTERVAL * intervals],
            knot_count,
            slope_count,
            incoming_count,
            largest_coordinate: 0.0,
        }
    }

    fn incoming_start(&self) -> usize {
        self.knot_count + 2 * self.slope_count
    }

    fn coefficients_start(&self) -> usize {
        self.incoming_start() + 2 * self.incoming_count
    }

    /// The buffer split into its parts.
    fn parts(&mut self) -> Parts<'_> {
        let (knots, rest) = self.numbers.split_at_mut(self.knot_count);
        let (slopes, rest) = rest.split_at_mut(2 * self.slope_count);
        let (incoming, coefficients) = rest.split_at_mut(2 * self.incoming_count);
        Parts {
            knots,
            slopes,
            incoming,
            coefficients,
        }
    }
}

impl Parts<'_> {
    /// A function y(x)'s slopes, both kinds: dx/du = 1 ([`crate::solve`]'s `as_function_slopes`).
    fn make_function_slopes(&mut self) {
        let xs = self.slopes.iter_mut().chain(self.incoming.iter_mut());
        for x in xs.step_by(2) {
            *x = 1.0;
        }
    }

    /// Writes a0..a3 of every interval from `points`, the knots and the slopes ([`each_hermite`]);
    /// returns whether all of them are finite, and the largest |coordinate| of the points.
    fn fill_intervals(&mut self, points: &[DVec2]) -> (bool, f64) {
        let (slopes, coefficients) = (&*self.slopes, &mut *self.coefficients);
        // m⁻ is its own part when the method has both, else it is the same slope.
        let incoming: &[f64] = if self.incoming.is_empty() {
            slopes
        } else {
            self.incoming
        };
        let (mut interval, mut largest) = (0, 0.0_f64);
        let finite = each_hermite(
            points,
            self.knots,
            |i| pair(slopes, i),
            |i| pair(incoming, i),
            |hermite| {
                largest = largest.max(hermite.a[0].abs().max_element());
                write_interval(coefficients, interval, &hermite);
                interval += 1;
            },
        );
        let last = points.last().map_or(0.0, |point| point.abs().max_element());
        (finite, largest.max(last))
    }
}

/// Computes the curve through `points` as [`crate::solve`] does, with the same errors in the same
/// order, but keeps only the curve: no system and no Thomas steps are stored. O(n) time; besides
/// the returned buffer, it allocates only the slopes of the local methods (and not-a-knot's
/// system), freed before it returns: the knots are computed in the buffer.
///
/// The points are not checked for NaN and infinities in a pass of their own: a point that is not
/// finite makes its interval's coefficients not finite, which the pass that builds them checks,
/// and on any error the points are looked at first, so that the error is the one [`crate::solve`]
/// gives ([`SplineError::NonFiniteCoordinate`] before every error but too few points).
///
/// # Errors
/// Those of [`crate::solve`].
pub fn solve_curve(points: &[DVec2], options: &Options) -> Result<Curve, SplineError> {
    check_point_count(points.len(), options.method.min_points(options.closed))?;
    curve_of(points, options).map_err(|error| check_points_finite(points).err().unwrap_or(error))
}

/// [`solve_curve`] for enough points, not yet checked to be finite.
fn curve_of(points: &[DVec2], options: &Options) -> Result<Curve, SplineError> {
    check_method_input(points, options)?;
    let one_sided = matches!(options.method, Method::KochanekBartels(_));
    let knot_count = knot_count(points.len(), options.closed);
    let mut curve = Curve::zeroed(knot_count, points.len(), one_sided);
    write_checked_knots(
        points,
        &options.parametrization,
        &mut curve.numbers[..knot_count],
    )?;
    let (finite, largest) = fill_curve(points, options, curve.parts());
    if !finite {
        return Err(overflow_error(
            points,
            curve.knots(),
            &options.parametrization,
        ));
    }
    curve.largest_coordinate = largest;
    Ok(curve)
}

/// Writes the slopes and the intervals into `parts`, whose knots are computed; returns whether
/// every number is finite, and the largest |coordinate| of the points.
fn fill_curve(points: &[DVec2], options: &Options, mut parts: Parts) -> (bool, f64) {
    let intervals = Intervals::new(points, parts.knots);
    let function = is_function(options);
    match slope_source(&options.method, &intervals) {
        SlopeSource::Local(slopes) => write_pairs(parts.slopes, &slopes),
        SlopeSource::OneSided(slopes) => {
            write_pairs(parts.slopes, &slopes.outgoing);
            write_pairs(parts.incoming, &slopes.incoming);
        }
        SlopeSource::System(end) if !intervals.closed() && end != EndCondition::NotAKnot => {
            return open_c2_curve(points, &intervals, end, function, parts);
        }
        SlopeSource::System(end) => {
            if !c2_slopes(&intervals, end, &mut parts) {
                return (false, 0.0);
            }
        }
    }
    if function {
        parts.make_function_slopes();
    }
    parts.fill_intervals(points)
}

/// Writes the C2 slopes of a closed curve, or of an open not-a-knot one, into `curve`; returns
/// whether every number of the system was finite. Not-a-knot's open system is solved with the
/// stored system (its sweep is `natural_system`'s); a closed curve's is swept without storing it.
/// No error bound: that is [`trusted_digits`], computed only when it is read.
fn c2_slopes(intervals: &Intervals, end: EndCondition, parts: &mut Parts) -> bool {
    if intervals.closed() {
        return sweep_cyclic(intervals, end, parts.slopes, parts.coefficients);
    }
    let system = natural_system(intervals, end);
    write_pairs(parts.slopes, system.solution());
    system.is_finite()
}

/// The whole curve of an open natural or clamped spline in two passes, storing no system: the
/// forward sweep fused with the assembly of the rows ([`sweep_open`]), then the back substitution
/// fused with the intervals ([`back_substitute_with_intervals`]). Returns whether every entry,
/// pivot, step, slope and interval is finite, and the largest |coordinate| of the points.
fn open_c2_curve(
    points: &[DVec2],
    intervals: &Intervals,
    end: EndCondition,
    function: bool,
    parts: Parts,
) -> (bool, f64) {
    let Parts {
        knots,
        slopes,
        coefficients,
        ..
    } = parts;
    let system_finite = sweep_open(intervals, end, slopes, coefficients);
    let (curve_finite, largest) =
        back_substitute_with_intervals(points, knots, slopes, coefficients, function);
    (system_finite & curve_finite, largest)
}

/// From the last row of an open system up: x_{n-1} = d′_{n-1}, x_i = d′_i - c′_i x_{i+1} in place
/// (`slopes` holds d′, interleaved; c′_i is the first number of interval i's place in
/// `coefficients`, where [`sweep_open`] left it), and as soon as m_i and m_{i+1} are known,
/// interval i's a0..a3 ([`Hermite::new`]), written over that c′_i once it is read. For a
/// function y(x) each slope's x is 1 (dx/du; `make_function_slopes`), while the substitution runs
/// on the system's own x. The operations of `back_substitute` and [`each_hermite`], in their order,
/// so that the numbers are the full solve's to the bit. Returns whether every slope and every
/// interval is finite ([`Hermite::is_finite_on_the_interval`]), and the largest |coordinate| of
/// the points.
fn back_substitute_with_intervals(
    points: &[DVec2],
    knots: &[f64],
    slopes: &mut [f64],
    coefficients: &mut [f64],
    function: bool,
) -> (bool, f64) {
    let as_slope = |x: DVec2| if function { DVec2::new(1.0, x.y) } else { x };
    let (Some((&last_point, _)), Some((earlier, last))) =
        (points.split_last(), slopes.split_last_chunk_mut::<2>())
    else {
        return (false, 0.0);
    };
    let mut next = DVec2::from_array(*last);
    let mut next_slope = as_slope(next);
    *last = next_slope.to_array();
    let mut finite = next_slope.is_finite();
    let mut largest = last_point.abs().max_element();
    // Interval i with its numbers (c′_i first, then a0..a3), m_i, P_i and P_{i+1}, u_i and u_{i+1}.
    let intervals = coefficients
        .chunks_exact_mut(NUMBERS_PER_INTERVAL)
        .zip(earlier.chunks_exact_mut(2))
        .zip(points.windows(2).zip(knots.windows(2)));
    for ((numbers, slope), (ends, bounds)) in intervals.rev() {
        let (&[start, end], &[from, to], &[upper_prime, ..], &mut [x, y]) =
            (ends, bounds, &*numbers, &mut *slope)
        else {
            return (false, largest);
        };
        let x = DVec2::new(x, y) - next * upper_prime;
        let m = as_slope(x);
        slope.copy_from_slice(&m.to_array());
        let hermite = Hermite::new(start, end, m, next_slope, to - from);
        finite &= m.is_finite() & hermite.is_finite_on_the_interval();
        largest = largest.max(start.abs().max_element());
        numbers.copy_from_slice(&interval_numbers(&hermite));
        (next, next_slope) = (x, m);
    }
    (finite, largest)
}

/// The significant digits of the C2 slopes `slopes` (m̂_i, one per point, as a solve computed them
/// for `points`, `knots` and `options`) that the forward error bound guarantees (see
/// [`crate::TridiagonalSystem::trusted_digits`]): one pass over the rows with Varah's bound, or,
/// for an open not-a-knot system, whose end rows are not diagonally dominant, and for a function
/// y(x), whose slopes' x is not the system's, the system solved again and stored (Hager's estimator
/// where the rows are not dominant). None for the local methods, whose slopes are formulas rather than the
/// solution of a system, and for inputs that do not match (a slope count that is not the point
/// count, knots that are not one per interval bound). A separate call from the solve, so that a
/// curve whose bound no view shows does not pay for it.
#[must_use]
pub fn trusted_digits(
    points: &[DVec2],
    knots: &[f64],
    slopes: &[DVec2],
    options: &Options,
) -> Option<u32> {
    let closed = options.closed;
    let count_matches = knots.len() == points.len() + usize::from(closed);
    if points.len() < 2 || slopes.len() != points.len() || !count_matches {
        return None;
    }
    let end = end_condition(&options.method)?;
    let intervals = Intervals::new(points, knots);
    let stored = || natural_system(&intervals, end).trusted_digits();
    // A function's slopes have dx/du = 1 in place of the system's own x (`make_function_slopes`).
    if end == EndCondition::NotAKnot && !closed || is_function(options) {
        return Some(stored());
    }
    let mut dominant = DominantBound::new(|i| slopes[i], slopes.len());
    for_each_row(&intervals, end, |row| dominant.add(row));
    Some(
        dominant
            .finish(closed)
            .map_or_else(stored, trusted_digits_of),
    )
}

/// The forward elimination of an open system's Thomas sweep, fused with its assembly and
/// recording nothing: w_i = b_i - a_i c′_{i-1}, c′_i = c_i / w_i, d′_i = (d_i - a_i d′_{i-1}) / w_i
/// (the operations of `tridiagonal::sweep`, in its order; [`back_substitute_with_intervals`] goes
/// back up). The open rows have a_0 = c_{n-1} = 0. d′ is written into `slopes` (interleaved), c′_i
/// into the first number of interval i's place in `coefficients`. Returns whether every entry,
/// pivot and step is finite (what [`crate::TridiagonalSystem::is_finite`] checks of a stored
/// system).
fn sweep_open(
    intervals: &Intervals,
    end: EndCondition,
    slopes: &mut [f64],
    coefficients: &mut [f64],
) -> bool {
    let (mut previous_upper, mut previous_rhs) = (0.0, DVec2::ZERO);
    let mut finite = true;
    let (mut slope_slots, mut interval_slots) = (
        slopes.chunks_exact_mut(2),
        coefficients.chunks_exact_mut(NUMBERS_PER_INTERVAL),
    );
    for_each_row(intervals, end, |row| {
        let w = row.diagonal - row.lower * previous_upper;
        previous_upper = row.upper / w;
        previous_rhs = (row.rhs - previous_rhs * row.lower) * (1.0 / w);
        finite &= row_is_finite(&row) & w.is_finite() & previous_upper.is_finite();
        finite &= previous_rhs.is_finite();
        if let Some(slot) = slope_slots.next() {
            slot.copy_from_slice(&previous_rhs.to_array());
        }
        // c′_{n-1} (of the last row, whose c_{n-1} is 0) is not read: it has no interval's place.
        if let Some([upper_prime, ..]) = interval_slots.next() {
            *upper_prime = previous_upper;
        }
    });
    finite
}

/// Sherman–Morrison on a cyclic system, fused with its assembly and recording nothing (see
/// [`crate::CyclicCorrection`]): γ = -b_0, the reduced diagonal b′_0 = b_0 - γ,
/// b′_{n-1} = b_{n-1} - a_0 c_{n-1}/γ; one forward sweep on A′ for both A′ y = d and A′ z = u with
/// u = (γ, 0, .., 0, c_{n-1}) (they share the pivots w_i and c′_i), the back substitutions, then
/// m = y - (v·y)/(1 + v·z) z with v = (1, 0, .., 0, a_0/γ). The operations of `cyclic_thomas`, in
/// its order. Writes m into `slopes`; c′ and z into `scratch`. Returns whether all is finite.
fn sweep_cyclic(
    intervals: &Intervals,
    end: EndCondition,
    slopes: &mut [f64],
    scratch: &mut [f64],
) -> bool {
    let count = slopes.len() / 2;
    let last = count - 1;
    let (upper_prime, rest) = scratch.split_at_mut(count);
    let z = &mut rest[..count];
    let (mut gamma, mut corner_top, mut corner_bottom) = (0.0, 0.0, 0.0);
    let (mut previous_upper, mut previous_rhs, mut previous_z) = (0.0, DVec2::ZERO, 0.0);
    let mut finite = true;
    let mut i = 0;
    for_each_row(intervals, end, |row| {
        let (a, c, diagonal) = if i == 0 {
            gamma = -row.diagonal;
            corner_top = row.lower;
            (0.0, row.upper, row.diagonal - gamma)
        } else if i == last {
            corner_bottom = row.upper;
            (
                row.lower,
                0.0,
                row.diagonal - corner_top * corner_bottom / gamma,
            )
        } else {
            (row.lower, row.upper, row.diagonal)
        };
        let u = if i == 0 {
            gamma
        } else if i == last {
            corner_bottom
        } else {
            0.0
        };
        let w = diagonal - a * previous_upper;
        previous_upper = c / w;
        previous_rhs = (row.rhs - previous_rhs * a) * (1.0 / w);
        previous_z = (u - previous_z * a) * (1.0 / w);
        finite &= row_is_finite(&row) & w.is_finite() & previous_upper.is_finite();
        finite &= previous_rhs.is_finite() & previous_z.is_finite();
        upper_prime[i] = previous_upper;
        set_pair(slopes, i, previous_rhs);
        z[i] = previous_z;
        i += 1;
    });
    back_substitute(slopes, upper_prime);
    for i in (0..last).rev() {
        z[i] -= z[i + 1] * upper_prime[i];
    }
    let v_last = corner_top / gamma;
    let factor = (pair(slopes, 0) + pair(slopes, last) * v_last) / (1.0 + z[0] + z[last] * v_last);
    finite &= factor.is_finite();
    for (i, &z) in z.iter().enumerate() {
        let m = pair(slopes, i) - factor * z;
        finite &= m.is_finite();
        set_pair(slopes, i, m);
    }
    finite
}

/// x_i = d′_i - c′_i x_{i+1} from the last row up, in place (`values` holds d′, interleaved).
fn back_substitute(values: &mut [f64], upper_prime: &[f64]) {
    for i in (0..upper_prime.len().saturating_sub(1)).rev() {
        let x = pair(values, i) - pair(values, i + 1) * upper_prime[i];
        set_pair(values, i, x);
    }
}

/// Writes interval i's a0..a3 into `coefficients` (interleaved).
fn write_interval(coefficients: &mut [f64], i: usize, hermite: &Hermite) {
    let start = NUMBERS_PER_INTERVAL * i;
    // One bounds check for the eight numbers.
    coefficients[start..start + NUMBERS_PER_INTERVAL].copy_from_slice(&interval_numbers(hermite));
}

/// a0x, a0y, ..., a3x, a3y of an interval.
fn interval_numbers(hermite: &Hermite) -> [f64; NUMBERS_PER_INTERVAL] {
    let [a0, a1, a2, a3] = hermite.a;
    [a0.x, a0.y, a1.x, a1.y, a2.x, a2.y, a3.x, a3.y]
}

/// Whether a row's entries and right-hand side are finite.
fn row_is_finite(row: &Row) -> bool {
    row.lower.is_finite() & row.diagonal.is_finite() & row.upper.is_finite() & row.rhs.is_finite()
}

/// Writes `values` interleaved into `numbers`.
fn write_pairs(numbers: &mut [f64], values: &[DVec2]) {
    for (i, value) in values.iter().enumerate() {
        set_pair(numbers, i, *value);
    }
}

/// Pair i of interleaved numbers.
#[inline]
fn pair(numbers: &[f64], i: usize) -> DVec2 {
    DVec2::new(numbers[2 * i], numbers[2 * i + 1])
}

/// Sets pair i of interleaved numbers.
#[inline]
fn set_pair(numbers: &mut [f64], i: usize, value: DVec2) {
    numbers[2 * i] = value.x;
    numbers[2 * i + 1] = value.y;
}
