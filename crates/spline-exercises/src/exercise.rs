//! Exercises the tool checks: the student computes one value of a curve by hand, the core grades
//! the answer against its own solve and names the usual slip when the answer is one.
//!
//! An [`Exercise`] is a curve (points and [`Options`]) and a [`Target`]: a coefficient a_k, a slope
//! m_i or a knot u_i, a row of the tridiagonal system, or one step of the Thomas algorithm. Its
//! right values come from [`solve`]; [`Exercise::givens`] are the numbers the student is given
//! besides the curve (never the answer); [`Exercise::grade`] applies the digit rule of
//! [`agrees_to_shown_digits`] and, for a wrong answer, tries each [`Slip`] of
//! [`Exercise::slips`] in order. [`Exercise::from_seed`] draws a friendly exercise of an
//! [`ExerciseKind`] from a seed, the same on every machine.
//!
//! Nothing here formats a number: slips carry fixed sentences ([`Slip::template`],
//! [`Slip::hint`]), like [`ExerciseError::template`].

use glam::DVec2;

use spline_core::{solve, Axis, Hermite, Method, Options, Parametrization, Spline};

use crate::ExerciseError;

/// The fewest significant digits an answer is graded to: "2" for 2.4 is not right, "2" for 2 is.
pub const MIN_GRADED_DIGITS: u32 = 3;

/// The most significant digits an answer is graded to: beyond them the core's own rounding (about
/// 1e-15 of the value) could decide.
pub const MAX_GRADED_DIGITS: u32 = 12;

/// A right value smaller than this fraction of the curve's size ([`Exercise::size`]) is taken as 0:
/// it is rounding left over from a cancellation (e.g. a2 of a straight piece).
const ZERO_FRACTION: f64 = 1e-9;

/// How far short of one unit of the last graded digit an answer must stay, as a fraction of the
/// unit, so that the core's own rounding of the right value does not decide an edge.
const UNIT_MARGIN: f64 = 1e-6;

/// The numbers of a system-row answer: lower_i, diagonal_i, upper_i and d_i.
pub const ROW_ANSWER_COUNT: usize = 4;

/// What an exercise asks for, as the generator draws it ([`Exercise::from_seed`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExerciseKind {
    /// A Hermite coefficient a_k of one interval ([`Target::Coefficient`]).
    Coefficient,
    /// A finite-difference or cardinal slope m_i, or a chordal or centripetal knot u_i
    /// ([`Target::Slope`], [`Target::Knot`]).
    Slope,
    /// One row of the tridiagonal system ([`Target::SystemRow`]).
    SystemRow,
    /// One value of the Thomas algorithm ([`Target::ThomasStep`]).
    ThomasStep,
}

impl ExerciseKind {
    /// Every kind, in the order of the enum.
    pub const ALL: [ExerciseKind; 4] = [
        Self::Coefficient,
        Self::Slope,
        Self::SystemRow,
        Self::ThomasStep,
    ];

    /// A stable kebab-case name: `"coefficient"`, `"slope"`, `"system-row"`, `"thomas-step"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::Coefficient => "coefficient",
            Self::Slope => "slope",
            Self::SystemRow => "system-row",
            Self::ThomasStep => "thomas-step",
        }
    }
}

/// A value the Thomas algorithm computes (see [`spline_core::ThomasSteps`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ThomasQuantity {
    /// w_i = b_i - a_i c'_{i-1}.
    Pivot,
    /// c'_i = c_i / w_i.
    UpperPrime,
    /// d'_i = (d_i - a_i d'_{i-1}) / w_i.
    RhsPrime,
    /// x'_i = d'_i - c'_i x'_{i+1}, the back substitution.
    Solution,
}

impl ThomasQuantity {
    /// Every quantity, in the order of the enum.
    pub const ALL: [ThomasQuantity; 4] = [
        Self::Pivot,
        Self::UpperPrime,
        Self::RhsPrime,
        Self::Solution,
    ];

    /// A stable kebab-case name: `"pivot"`, `"upper-prime"`, `"rhs-prime"`, `"solution"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::Pivot => "pivot",
            Self::UpperPrime => "upper-prime",
            Self::RhsPrime => "rhs-prime",
            Self::Solution => "solution",
        }
    }

    /// Whether the value differs between x and y (d'_i and x'_i do; w_i and c'_i are shared).
    pub fn has_axis(self) -> bool {
        matches!(self, Self::RhsPrime | Self::Solution)
    }
}

/// The value (or, for a row, the values) an exercise asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// a_k (k = `power`, 0..=3) of coordinate `axis` on `interval`:
    /// a0 = x_i, a1 = m_i h_i, a2 = 3(x_{i+1} - x_i) - 2 m_i h_i - m_{i+1} h_i,
    /// a3 = 2(x_i - x_{i+1}) + m_i h_i + m_{i+1} h_i.
    Coefficient {
        /// The interval i.
        interval: usize,
        /// k of a_k.
        power: usize,
        /// x or y.
        axis: Axis,
    },
    /// m_i of a local method: finite differences (v_{i-1} + v_i)/2, cardinal
    /// (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i); one-sided at the ends of an open curve.
    Slope {
        /// The knot i.
        knot: usize,
        /// x or y.
        axis: Axis,
    },
    /// u_i of chordal (u_{i+1} = u_i + |P_{i+1} - P_i|) or centripetal (+ |P_{i+1} - P_i|^α) knots.
    Knot {
        /// The knot i.
        index: usize,
    },
    /// Row i of A m = d: lower_i, diagonal_i, upper_i and d_i (of `axis`), in the course's scaling
    /// (MATH.md): interior [h_i, 2h_i + 2h_{i-1}, h_{i-1} | 3(h_i v_{i-1} + h_{i-1} v_i)], and the
    /// natural, clamped or not-a-knot end rows.
    SystemRow {
        /// The row i.
        row: usize,
        /// x or y (of d_i).
        axis: Axis,
    },
    /// One value of the Thomas algorithm on row i (see [`ThomasQuantity`]).
    ThomasStep {
        /// w_i, c'_i, d'_i or x'_i.
        quantity: ThomasQuantity,
        /// The row i.
        row: usize,
        /// x or y (read only for d'_i and x'_i).
        axis: Axis,
    },
}

impl Target {
    /// A stable kebab-case name: `"coefficient"`, `"slope"`, `"knot"`, `"system-row"`, `"thomas-step"`.
    pub fn code(&self) -> &'static str {
        match self {
            Self::Knot { .. } => "knot",
            _ => self.kind().code(),
        }
    }

    /// The coordinate asked for, where the value has one (not a knot, w_i or c'_i).
    pub fn axis(&self) -> Option<Axis> {
        match *self {
            Self::Coefficient { axis, .. }
            | Self::Slope { axis, .. }
            | Self::SystemRow { axis, .. } => Some(axis),
            Self::ThomasStep { quantity, axis, .. } => quantity.has_axis().then_some(axis),
            Self::Knot { .. } => None,
        }
    }

    /// The kind of exercise this target belongs to.
    pub fn kind(&self) -> ExerciseKind {
        match self {
            Self::Coefficient { .. } => ExerciseKind::Coefficient,
            Self::Slope { .. } | Self::Knot { .. } => ExerciseKind::Slope,
            Self::SystemRow { .. } => ExerciseKind::SystemRow,
            Self::ThomasStep { .. } => ExerciseKind::ThomasStep,
        }
    }

    /// The index of the interval, knot or row asked for.
    pub fn index(&self) -> usize {
        match *self {
            Self::Coefficient { interval, .. } => interval,
            Self::Slope { knot, .. } => knot,
            Self::Knot { index } => index,
            Self::SystemRow { row, .. } | Self::ThomasStep { row, .. } => row,
        }
    }

    /// The same target at `index` instead (the off-by-one slip's value).
    fn at(self, index: usize) -> Self {
        match self {
            Self::Coefficient { power, axis, .. } => Self::Coefficient {
                interval: index,
                power,
                axis,
            },
            Self::Slope { axis, .. } => Self::Slope { knot: index, axis },
            Self::Knot { .. } => Self::Knot { index },
            Self::SystemRow { axis, .. } => Self::SystemRow { row: index, axis },
            Self::ThomasStep { quantity, axis, .. } => Self::ThomasStep {
                quantity,
                row: index,
                axis,
            },
        }
    }

    /// How many numbers the answer has: [`ROW_ANSWER_COUNT`] for a row, otherwise one.
    pub fn answer_count(&self) -> usize {
        match self {
            Self::SystemRow { .. } => ROW_ANSWER_COUNT,
            _ => 1,
        }
    }
}

/// A number the student is given besides the curve's points and options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Given {
    /// What it is.
    pub quantity: Quantity,
    /// Its index (knot, row; a slope m_n of a closed curve is m_0).
    pub index: usize,
    /// Its coordinate, for the values that have one.
    pub axis: Option<Axis>,
    /// The value, exact: shown to at least 6 significant digits, it keeps the answers gradeable.
    pub value: f64,
}

/// The quantities an exercise gives ([`Given`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// A knot u_i.
    Knot,
    /// A slope m_i.
    Slope,
    /// a_i, the coefficient of m_{i-1} in row i.
    Lower,
    /// b_i, the coefficient of m_i.
    Diagonal,
    /// c_i, the coefficient of m_{i+1}.
    Upper,
    /// d_i, the right-hand side.
    Rhs,
    /// c'_i of the forward sweep.
    UpperPrime,
    /// d'_i of the forward sweep.
    RhsPrime,
    /// x'_i of the back substitution.
    Solution,
}

impl Quantity {
    /// A stable kebab-case name, e.g. `"upper-prime"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::Knot => "knot",
            Self::Slope => "slope",
            Self::Lower => "lower",
            Self::Diagonal => "diagonal",
            Self::Upper => "upper",
            Self::Rhs => "rhs",
            Self::UpperPrime => "upper-prime",
            Self::RhsPrime => "rhs-prime",
            Self::Solution => "solution",
        }
    }
}

/// A usual slip, recognised by the value it gives ([`Exercise::slips`]): each variant's doc gives
/// the wrong value's formula, in the course's notation (x_i a coordinate of P_i, m_i its slope,
/// h_i = u_{i+1} - u_i, v_i = (x_{i+1} - x_i)/h_i). docs/SLIPS.md lists them per kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slip {
    /// a2 and a3 swapped (coefficients): a_{5-k} for a_k.
    SwappedA2A3,
    /// The difference of the points the wrong way round (coefficients a2, a3):
    /// 3(x_i - x_{i+1}) - 2 m_i h_i - m_{i+1} h_i for a2, 2(x_{i+1} - x_i) + m_i h_i + m_{i+1} h_i
    /// for a3.
    DifferenceReversed,
    /// The uniform formula on non-uniform knots, every h_i taken as 1 (coefficients, formula
    /// slopes, system rows). Uniform knots used for the slopes or rows of chordal knots give the
    /// same value and are named this, since the knots are given in those exercises.
    KnotGapsLeftOut,
    /// a2 and a3 swapped and the sign flipped (coefficients): -a_{5-k} for a_k.
    SwappedA2A3SignFlipped,
    /// The cardinal slope without its factor (1 - c): the Catmull-Rom slope
    /// (h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i), or v_0, v_{n-2} at the ends (cardinal slopes).
    TensionFactorLeftOut,
    /// The plain average (1 - c)(v_{i-1} + v_i)/2 instead of the weighted one (cardinal slopes).
    PlainAverage,
    /// The average weighted by the same interval, (x_{i+1} - x_{i-1})/(u_{i+1} - u_{i-1}), times
    /// (1 - c) for cardinal (finite-difference and cardinal slopes at inner knots).
    SameIntervalAverage,
    /// The Catmull-Rom weights, (h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i), where finite
    /// differences take the plain average (finite-difference slopes at inner knots).
    OppositeIntervalAverage,
    /// The finite-difference slope (v_{i-1} + v_i)/2, neither weighted nor shortened by (1 - c),
    /// where the cardinal one is asked (cardinal slopes at inner knots).
    FiniteDifferenceSlope,
    /// The sum of the average not divided: v_{i-1} + v_i (finite differences), or
    /// (1 - c)(h_i v_{i-1} + h_{i-1} v_i) without the division by h_{i-1} + h_i (cardinal).
    AverageNotDivided,
    /// u_i = i where chordal or centripetal knots were asked for (knots).
    UniformKnots,
    /// The chordal sum |P_1 - P_0| + ... + |P_i - P_{i-1}| where the knots are centripetal (knots).
    ChordalForCentripetal,
    /// The centripetal sum of |P_{j+1} - P_j|^(1/2) where the knots are chordal (knots).
    CentripetalForChordal,
    /// The squared distances (Δx² + Δy²)^α summed, the square root of the distance left out
    /// (knots; for centripetal α = 1/2 this is the chordal sum, named that first).
    DistanceNotRooted,
    /// The last step |P_i - P_{i-1}|^α alone, not added to u_{i-1} (knots).
    StepNotSummed,
    /// The natural end row [2h_0, h_0 | 3Δ_0] where the end is clamped (system rows 0 and n-1).
    NaturalEndRow,
    /// h_i and h_{i-1} swapped in an inner row: [h_{i-1}, 2h_i + 2h_{i-1}, h_i |
    /// 3(h_{i-1}/h_i)(x_i - x_{i-1}) + 3(h_i/h_{i-1})(x_{i+1} - x_i)], or with
    /// d_i = 3(h_{i-1} v_{i-1} + h_i v_i) (system rows).
    GapsSwapped,
    /// The entries left and right of the diagonal swapped, d_i right (system rows).
    LowerUpperSwapped,
    /// d_i without its factor 3 (system rows whose d_i has one: inner rows, natural end rows).
    FactorThreeLeftOut,
    /// h_i and h_{i-1} swapped ([`Slip::GapsSwapped`]) and d_i negated (system rows).
    GapsSwappedSignFlipped,
    /// Divided by the diagonal b_i instead of the pivot w_i (Thomas c'_i and d'_i).
    DiagonalInsteadOfPivot,
    /// Not divided by the pivot at all: c'_i = c_i, d'_i = d_i - a_i d'_{i-1} (Thomas steps).
    DivisionLeftOut,
    /// A sign flipped: the value negated (coefficients, slopes), d_i negated (rows), or a minus
    /// of the recurrence taken as a plus (Thomas steps).
    SignFlipped,
    /// The value of the neighbouring interval, knot or row (i - 1 or i + 1).
    OffByOne,
}

impl Slip {
    /// Every slip, in the order of the enum.
    pub const ALL: [Slip; 24] = [
        Self::SwappedA2A3,
        Self::DifferenceReversed,
        Self::KnotGapsLeftOut,
        Self::SwappedA2A3SignFlipped,
        Self::TensionFactorLeftOut,
        Self::PlainAverage,
        Self::SameIntervalAverage,
        Self::OppositeIntervalAverage,
        Self::FiniteDifferenceSlope,
        Self::AverageNotDivided,
        Self::UniformKnots,
        Self::ChordalForCentripetal,
        Self::CentripetalForChordal,
        Self::DistanceNotRooted,
        Self::StepNotSummed,
        Self::NaturalEndRow,
        Self::GapsSwapped,
        Self::LowerUpperSwapped,
        Self::FactorThreeLeftOut,
        Self::GapsSwappedSignFlipped,
        Self::DiagonalInsteadOfPivot,
        Self::DivisionLeftOut,
        Self::SignFlipped,
        Self::OffByOne,
    ];

    /// A stable kebab-case name, e.g. `"swapped-a2-a3"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::SwappedA2A3 => "swapped-a2-a3",
            Self::DifferenceReversed => "difference-reversed",
            Self::KnotGapsLeftOut => "knot-gaps-left-out",
            Self::SwappedA2A3SignFlipped => "swapped-a2-a3-sign-flipped",
            Self::TensionFactorLeftOut => "tension-factor-left-out",
            Self::PlainAverage => "plain-average",
            Self::SameIntervalAverage => "same-interval-average",
            Self::OppositeIntervalAverage => "opposite-interval-average",
            Self::FiniteDifferenceSlope => "finite-difference-slope",
            Self::AverageNotDivided => "average-not-divided",
            Self::UniformKnots => "uniform-knots",
            Self::ChordalForCentripetal => "chordal-for-centripetal",
            Self::CentripetalForChordal => "centripetal-for-chordal",
            Self::DistanceNotRooted => "distance-not-rooted",
            Self::StepNotSummed => "step-not-summed",
            Self::NaturalEndRow => "natural-end-row",
            Self::GapsSwapped => "gaps-swapped",
            Self::LowerUpperSwapped => "lower-upper-swapped",
            Self::FactorThreeLeftOut => "factor-three-left-out",
            Self::GapsSwappedSignFlipped => "gaps-swapped-sign-flipped",
            Self::DiagonalInsteadOfPivot => "diagonal-instead-of-pivot",
            Self::DivisionLeftOut => "division-left-out",
            Self::SignFlipped => "sign-flipped",
            Self::OffByOne => "off-by-one",
        }
    }

    /// What the student did, in a sentence. It is true wherever the slip is offered: a slip is
    /// offered only where its value differs from the right one ([`Exercise::slips`]).
    pub fn template(self) -> &'static str {
        match self {
            Self::SwappedA2A3 => "This is the value of the other one of a2 and a3: the two are swapped.",
            Self::DifferenceReversed => "The difference of the two points is the wrong way round: x_i - x_{i+1} where the formula has x_{i+1} - x_i, or the other way.",
            Self::KnotGapsLeftOut => "This is what the uniform formula gives: the knot gaps h_i were left out, but these knots are not uniform.",
            Self::SwappedA2A3SignFlipped => "This is the other one of a2 and a3 with its sign flipped: the two are swapped, and a sign too.",
            Self::TensionFactorLeftOut => "This is the Catmull-Rom slope: the factor (1 - c) of the tension is left out.",
            Self::PlainAverage => "This is the plain average of the two secant slopes; the cardinal slope weights each one by the opposite interval.",
            Self::SameIntervalAverage => "This weights each secant slope by its own interval, (x_{i+1} - x_{i-1})/(u_{i+1} - u_{i-1}); on these knots the intervals on both sides differ, so that is another average.",
            Self::OppositeIntervalAverage => "This weights each secant slope by the opposite interval, as Catmull-Rom does; finite differences take the plain average.",
            Self::FiniteDifferenceSlope => "This is the finite-difference slope (the plain average at full length); the cardinal slope weights each secant by the opposite interval and multiplies by (1 - c).",
            Self::AverageNotDivided => "The sum of the two weighted secant slopes is not divided: the average is missing its denominator.",
            Self::UniformKnots => "These are uniform knots (u_i = i); this curve's knots add up the distances between the points.",
            Self::ChordalForCentripetal => "This is the chordal sum of the distances; centripetal knots add up their square roots.",
            Self::CentripetalForChordal => "This adds up the square roots of the distances, as centripetal knots do; chordal knots add up the distances themselves.",
            Self::DistanceNotRooted => "This adds up squared distances: the square root of Δx² + Δy² is left out.",
            Self::StepNotSummed => "This is the last step alone: u_i is u_{i-1} plus that step, the sum of every step from P_0.",
            Self::NaturalEndRow => "This is the natural end's row; this end is clamped, so its row fixes the slope.",
            Self::GapsSwapped => "h_i and h_{i-1} are swapped: in row i, h_i multiplies x′_{i-1} and h_{i-1} multiplies x′_{i+1}.",
            Self::LowerUpperSwapped => "The entries left and right of the diagonal are swapped.",
            Self::FactorThreeLeftOut => "d_i is missing its factor 3.",
            Self::GapsSwappedSignFlipped => "h_i and h_{i-1} are swapped, and the sign of d_i is flipped.",
            Self::DiagonalInsteadOfPivot => "This divides by the diagonal entry b_i; the forward sweep divides by the pivot w_i.",
            Self::DivisionLeftOut => "This is not divided by the pivot w_i.",
            Self::SignFlipped => "A sign is flipped: the value is right up to its sign, or a minus became a plus.",
            Self::OffByOne => "This is the value one interval, knot or row over: check the index.",
        }
    }

    /// What to look at next, in a sentence.
    pub fn hint(self) -> &'static str {
        match self {
            Self::SwappedA2A3 | Self::SwappedA2A3SignFlipped => "a2 = 3(x_{i+1} - x_i) - 2 m_i h_i - m_{i+1} h_i and a3 = 2(x_i - x_{i+1}) + m_i h_i + m_{i+1} h_i.",
            Self::DifferenceReversed => "a2 starts with 3(x_{i+1} - x_i) and a3 with 2(x_i - x_{i+1}): the next point first in a2, this one first in a3.",
            Self::KnotGapsLeftOut => "Put h_i = u_{i+1} - u_i back into the formula wherever the uniform case has a 1.",
            Self::TensionFactorLeftOut => "The cardinal slope is (1 - c) times the Catmull-Rom slope.",
            Self::PlainAverage | Self::SameIntervalAverage | Self::FiniteDifferenceSlope => "m_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i): v_{i-1} is weighted by h_i, v_i by h_{i-1}.",
            Self::OppositeIntervalAverage => "m_i = (v_{i-1} + v_i)/2, the plain average of the two secant slopes v_i = (x_{i+1} - x_i)/h_i.",
            Self::AverageNotDivided => "Divide by 2 for the plain average (v_{i-1} + v_i)/2, or by h_{i-1} + h_i for the weighted one.",
            Self::UniformKnots | Self::StepNotSummed => "u_0 = 0 and u_{i+1} = u_i + |P_{i+1} - P_i| (chordal), or its power α (centripetal).",
            Self::ChordalForCentripetal => "u_{i+1} = u_i + |P_{i+1} - P_i|^α with α = 1/2: the square root of each distance.",
            Self::CentripetalForChordal => "u_{i+1} = u_i + |P_{i+1} - P_i|: the distances themselves.",
            Self::DistanceNotRooted => "|P_{i+1} - P_i| = √(Δx² + Δy²).",
            Self::NaturalEndRow => "A clamped end's row is 1 · x′_0 = s_0 (and 1 · x′_{n-1} = s_1 at the other end).",
            Self::GapsSwapped | Self::GapsSwappedSignFlipped | Self::LowerUpperSwapped | Self::FactorThreeLeftOut => "Row i: h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).",
            Self::DiagonalInsteadOfPivot | Self::DivisionLeftOut => "First w_i = b_i - a_i c′_{i-1}, then c′_i = c_i / w_i and d′_i = (d_i - a_i d′_{i-1}) / w_i.",
            Self::SignFlipped => "Check the order of each difference (x_{i+1} - x_i, not x_i - x_{i+1}) and each minus of the formula.",
            Self::OffByOne => "Interval i runs from P_i to P_{i+1}; row i is the equation at knot u_i; counting starts at 0.",
        }
    }
}

/// One number of an answer: its value and the significant digits it was written with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Answer {
    /// The number.
    pub value: f64,
    /// Significant digits as written ("2.50" has 3, "0.05" has 1, "200" has 3).
    pub digits: u32,
}

/// The grade of an answer.
#[derive(Clone, Debug, PartialEq)]
pub struct Grade {
    /// Every number agrees with its right value.
    pub correct: bool,
    /// Whether each number agrees, in order (one, or four for a row).
    pub entries: Vec<bool>,
    /// For a wrong answer, the slip that gives it, if one does.
    pub slip: Option<Slip>,
}

/// Whether `answer` agrees with `right` to the digits it shows.
///
/// The rule: with d = the answer's significant digits kept within
/// [`MIN_GRADED_DIGITS`] ..= [`MAX_GRADED_DIGITS`] (so at least 3 are required), the answer is right
/// when |answer - right| is less than one unit in the d-th significant digit of `right`,
/// 10^(E - d + 1) with E = ⌊log10 |right|⌋: rounding and cutting off both pass ("2.34" and "2.35"
/// for 2.345), and so does any answer less than a unit away ("2.237" for 2.23607, 0.93 of a unit);
/// a unit or more away does not ("2.33" for 2.345). The unit is shortened by [`UNIT_MARGIN`] of
/// itself so that the core's rounding of `right` does not decide an edge. A right value within
/// [`ZERO_FRACTION`] of `size` is 0, and then the answer must be within one unit of the d-th digit
/// of a number of size one, 10^(1 - d). A non-finite answer never agrees.
pub fn agrees_to_shown_digits(answer: Answer, right: f64, size: f64) -> bool {
    let digits = answer.digits.clamp(MIN_GRADED_DIGITS, MAX_GRADED_DIGITS) as i32;
    let right = if right.abs() <= ZERO_FRACTION * size {
        0.0
    } else {
        right
    };
    let exponent = if right == 0.0 {
        0
    } else {
        right.abs().log10().floor() as i32
    };
    let unit = 10f64.powi(exponent - digits + 1) * (1.0 - UNIT_MARGIN);
    (answer.value - right).abs() < unit
}

/// A curve and the value of it a student is asked to compute.
#[derive(Clone, Debug, PartialEq)]
pub struct Exercise {
    points: Vec<DVec2>,
    options: Options,
    target: Target,
    spline: Spline,
}

impl Exercise {
    /// The exercise asking for `target` of the curve through `points`.
    ///
    /// # Errors
    /// The errors of [`solve`]; [`ExerciseError::TargetNotInMethod`] for a slope of a C2 method, a knot
    /// of uniform or custom knots, or a row or Thomas step of a local method or a closed curve;
    /// [`ExerciseError::TargetOutOfRange`] for an interval, knot, row or power k beyond the curve's.
    pub fn new(
        points: Vec<DVec2>,
        options: Options,
        target: Target,
    ) -> Result<Self, ExerciseError> {
        let spline = solve(&points, &options)?;
        let exercise = Self {
            points,
            options,
            target,
            spline,
        };
        exercise.check_target()?;
        Ok(exercise)
    }

    /// The control points P_i.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// Closed curve, parametrization and method.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// What the student computes.
    pub fn target(&self) -> Target {
        self.target
    }

    /// The core's solve of the curve.
    pub fn spline(&self) -> &Spline {
        &self.spline
    }

    /// The curve's size: max(1, the largest |coordinate| and |knot|), the scale below which a
    /// right value counts as 0 ([`agrees_to_shown_digits`]).
    pub fn size(&self) -> f64 {
        let coordinates = self.points.iter().map(|point| point.abs().max_element());
        let knots = self.spline.knots.iter().map(|knot| knot.abs());
        coordinates.chain(knots).fold(1.0, f64::max)
    }

    /// The right value(s): one number, or lower_i, diagonal_i, upper_i, d_i for a row.
    pub fn answer(&self) -> Vec<f64> {
        values_of(&self.spline, self.target)
            .expect("the target was checked against this spline when the exercise was made")
    }

    /// The numbers the student is given besides the points and the options (never the answer):
    /// - coefficient on interval i: u_i, u_{i+1}, m_i and m_{i+1} of the axis (m_n = m_0 closed);
    /// - slope: every knot u_i; knot: nothing more (α is in the options);
    /// - system row: every knot u_i (clamped end slopes are in the options);
    /// - w_i, c'_i or d'_i: row i (a_i, b_i, c_i, d_i of the axis) and c'_{i-1}, d'_{i-1} (i > 0);
    /// - x'_i: d'_i, c'_i and x'_{i+1} (i < n - 1).
    pub fn givens(&self) -> Vec<Given> {
        let spline = &self.spline;
        let given = |quantity, index, axis, value| Given {
            quantity,
            index,
            axis,
            value,
        };
        let every_knot = || {
            spline
                .knots
                .iter()
                .enumerate()
                .map(|(index, &knot)| given(Quantity::Knot, index, None, knot))
                .collect()
        };
        match self.target {
            Target::Coefficient { interval, axis, .. } => {
                let next = interval + 1;
                let slope = |index: usize| axis.of(spline.slopes[index % spline.slopes.len()]);
                vec![
                    given(Quantity::Knot, interval, None, spline.knots[interval]),
                    given(Quantity::Knot, next, None, spline.knots[next]),
                    given(Quantity::Slope, interval, Some(axis), slope(interval)),
                    given(Quantity::Slope, next, Some(axis), slope(next)),
                ]
            }
            Target::Slope { .. } | Target::SystemRow { .. } => every_knot(),
            Target::Knot { .. } => Vec::new(),
            Target::ThomasStep {
                quantity,
                row,
                axis,
            } => {
                let system = self.system();
                let steps = &system.steps;
                if quantity == ThomasQuantity::Solution {
                    let mut givens = vec![
                        given(
                            Quantity::RhsPrime,
                            row,
                            Some(axis),
                            axis.of(steps.rhs_prime[row]),
                        ),
                        given(Quantity::UpperPrime, row, None, steps.upper_prime[row]),
                    ];
                    if let Some(next) = steps.solution.get(row + 1) {
                        givens.push(given(
                            Quantity::Solution,
                            row + 1,
                            Some(axis),
                            axis.of(*next),
                        ));
                    }
                    return givens;
                }
                let mut givens = vec![
                    given(Quantity::Lower, row, None, system.lower[row]),
                    given(Quantity::Diagonal, row, None, system.diagonal[row]),
                    given(Quantity::Upper, row, None, system.upper[row]),
                    given(Quantity::Rhs, row, Some(axis), axis.of(system.rhs[row])),
                ];
                if let Some(previous) = row.checked_sub(1) {
                    givens.push(given(
                        Quantity::UpperPrime,
                        previous,
                        None,
                        steps.upper_prime[previous],
                    ));
                    let rhs_prime = axis.of(steps.rhs_prime[previous]);
                    givens.push(given(Quantity::RhsPrime, previous, Some(axis), rhs_prime));
                }
                givens
            }
        }
    }

    /// The value(s) each slip that makes sense for this exercise gives, in the order grading tries
    /// them, which is the order of likelihood: the slips of the kind's own formula first, then a
    /// flipped sign, then an interval, knot or row off by one (i - 1 before i + 1). A slip whose
    /// value is the right one, or the value of a slip listed before it, is left out, so that every
    /// slip listed is one an answer can show and its sentences are true of this curve (uniform
    /// knots, or equal intervals on both sides of a knot, make the slips of the knot gaps vanish).
    /// Per kind (each value's formula is at its [`Slip`]):
    /// - coefficient: [`Slip::SwappedA2A3`] and [`Slip::DifferenceReversed`] (a2, a3),
    ///   [`Slip::KnotGapsLeftOut`], [`Slip::SwappedA2A3SignFlipped`] (a2, a3);
    /// - slope, cardinal: [`Slip::TensionFactorLeftOut`], then at inner knots
    ///   [`Slip::PlainAverage`], [`Slip::SameIntervalAverage`], [`Slip::FiniteDifferenceSlope`],
    ///   [`Slip::AverageNotDivided`]; finite differences, at inner knots:
    ///   [`Slip::SameIntervalAverage`], [`Slip::OppositeIntervalAverage`],
    ///   [`Slip::AverageNotDivided`]; both: [`Slip::KnotGapsLeftOut`];
    /// - knot: [`Slip::UniformKnots`], [`Slip::ChordalForCentripetal`] or
    ///   [`Slip::CentripetalForChordal`], [`Slip::DistanceNotRooted`], [`Slip::StepNotSummed`];
    /// - system row: [`Slip::NaturalEndRow`] (clamped end rows), [`Slip::GapsSwapped`] (inner
    ///   rows, d_i in either form), [`Slip::LowerUpperSwapped`], [`Slip::FactorThreeLeftOut`],
    ///   [`Slip::KnotGapsLeftOut`] (the uniform rows), [`Slip::GapsSwappedSignFlipped`];
    /// - Thomas step: [`Slip::DiagonalInsteadOfPivot`] and [`Slip::DivisionLeftOut`] (c'_i, d'_i);
    ///
    /// then, every kind but knots, [`Slip::SignFlipped`] (the value negated; d_i negated in a row;
    /// every minus of a Thomas step's formula a plus: w_i = b_i + a_i c'_{i-1},
    /// c'_i = c_i/(b_i + a_i c'_{i-1}), d'_i = (d_i + a_i d'_{i-1})/w_i, x'_i = d'_i + c'_i x'_{i+1}),
    /// and [`Slip::OffByOne`].
    pub fn slips(&self) -> Vec<(Slip, Vec<f64>)> {
        let mut slips = match self.target {
            Target::Coefficient {
                interval,
                power,
                axis,
            } => self.coefficient_slips(interval, power, axis),
            Target::Slope { knot, axis } => self.slope_slips(knot, axis),
            Target::Knot { index } => self.knot_slips(index),
            Target::SystemRow { row, axis } => self.row_slips(row, axis),
            Target::ThomasStep {
                quantity,
                row,
                axis,
            } => self.thomas_slips(quantity, row, axis),
        };
        if let Some(values) = self.sign_flipped() {
            slips.push((Slip::SignFlipped, values));
        }
        for index in [
            self.target.index().checked_sub(1),
            Some(self.target.index() + 1),
        ] {
            if let Some(values) =
                index.and_then(|index| values_of(&self.spline, self.target.at(index)))
            {
                slips.push((Slip::OffByOne, values));
            }
        }
        distinct_slips(slips, &self.answer(), self.size())
    }

    /// Grades `answer` (one number, or four for a row): right when every number agrees with its
    /// right value by [`agrees_to_shown_digits`]; otherwise the first slip of [`Exercise::slips`]
    /// whose values the answer agrees with by the same rule, if any.
    ///
    /// # Errors
    /// [`ExerciseError::AnswerCountMismatch`] unless the answer has [`Target::answer_count`] numbers.
    pub fn grade(&self, answer: &[Answer]) -> Result<Grade, ExerciseError> {
        let needed = self.target.answer_count();
        if answer.len() != needed {
            return Err(ExerciseError::AnswerCountMismatch {
                needed,
                got: answer.len(),
            });
        }
        let (entries, correct, slip) =
            grade_by_slips(answer, &self.answer(), self.size(), || self.slips());
        Ok(Grade {
            correct,
            entries,
            slip,
        })
    }

    /// The system of a C2 exercise (checked by [`Exercise::new`]).
    fn system(&self) -> &spline_core::TridiagonalSystem {
        self.spline
            .system
            .as_ref()
            .expect("rows and Thomas steps are only asked of C2 splines")
    }

    /// [`ExerciseError::TargetNotInMethod`] or [`ExerciseError::TargetOutOfRange`] if the target is not
    /// a value of this spline.
    fn check_target(&self) -> Result<(), ExerciseError> {
        let options = &self.options;
        let in_method = match self.target {
            Target::Coefficient { .. } => true,
            Target::Slope { .. } => matches!(
                options.method,
                Method::FiniteDifference | Method::Cardinal { .. }
            ),
            Target::Knot { .. } => matches!(
                options.parametrization,
                Parametrization::Chordal | Parametrization::Centripetal { .. }
            ),
            Target::SystemRow { .. } | Target::ThomasStep { .. } => self
                .spline
                .system
                .as_ref()
                .is_some_and(|system| !system.cyclic),
        };
        if !in_method {
            return Err(ExerciseError::TargetNotInMethod);
        }
        if let Target::Coefficient { power, .. } = self.target {
            if power > 3 {
                return Err(ExerciseError::TargetOutOfRange {
                    index: power,
                    got: 4,
                });
            }
        }
        let index = self.target.index();
        let got = match self.target {
            Target::Coefficient { .. } => self.spline.intervals.len(),
            Target::Slope { .. } => self.spline.slopes.len(),
            Target::Knot { .. } => self.spline.knots.len(),
            Target::SystemRow { .. } | Target::ThomasStep { .. } => self.system().diagonal.len(),
        };
        if index >= got {
            return Err(ExerciseError::TargetOutOfRange { index, got });
        }
        Ok(())
    }

    /// The same exercise on another curve of the same points (another parametrization or method),
    /// if that curve solves.
    fn on_other_curve(&self, options: Options) -> Option<Vec<f64>> {
        let spline = solve(&self.points, &options).ok()?;
        values_of(&spline, self.target)
    }

    /// The target's value(s) on uniform knots (u_i = i), where this curve's are not uniform.
    fn on_uniform_knots(&self) -> Option<Vec<f64>> {
        if self.options.parametrization == Parametrization::Uniform {
            return None;
        }
        self.on_other_curve(Options {
            parametrization: Parametrization::Uniform,
            ..self.options.clone()
        })
    }

    /// P_i, P_{i+1}, m_i and m_{i+1} of interval i (P_n = P_0 and m_n = m_0 closed).
    fn interval_ends(&self, interval: usize) -> (DVec2, DVec2, DVec2, DVec2) {
        let next = (interval + 1) % self.points.len();
        let slopes = &self.spline.slopes;
        (
            self.points[interval],
            self.points[next],
            slopes[interval],
            slopes[(interval + 1) % slopes.len()],
        )
    }

    /// a_k of the interval with h_i = 1 and the curve's own slopes: Hermite::new(P_i, P_{i+1}, m_i,
    /// m_{i+1}, 1).
    fn coefficient_without_gap(&self, interval: usize, power: usize, axis: Axis) -> f64 {
        let (start, end, from, to) = self.interval_ends(interval);
        axis.of(Hermite::new(start, end, from, to, 1.0).a[power])
    }

    /// The slips of a coefficient a_k (see [`Exercise::slips`]).
    fn coefficient_slips(
        &self,
        interval: usize,
        power: usize,
        axis: Axis,
    ) -> Vec<(Slip, Vec<f64>)> {
        let a = |k: usize| axis.of(self.spline.intervals[interval].a[k]);
        let mut slips = Vec::new();
        if power >= 2 {
            slips.push((Slip::SwappedA2A3, vec![a(5 - power)]));
            let reversed = self.coefficient_with_difference_reversed(interval, power, axis);
            slips.push((Slip::DifferenceReversed, vec![reversed]));
        }
        let without_gap = self.coefficient_without_gap(interval, power, axis);
        slips.push((Slip::KnotGapsLeftOut, vec![without_gap]));
        // Combined, where the swap changes the value (else it is the sign flip alone).
        if power >= 2 && a(2) != a(3) {
            slips.push((Slip::SwappedA2A3SignFlipped, vec![-a(5 - power)]));
        }
        slips
    }

    /// a2 = 3(x_i - x_{i+1}) - 2 m_i h_i - m_{i+1} h_i or a3 = 2(x_{i+1} - x_i) + m_i h_i +
    /// m_{i+1} h_i ([`Slip::DifferenceReversed`]; `power` is 2 or 3).
    fn coefficient_with_difference_reversed(
        &self,
        interval: usize,
        power: usize,
        axis: Axis,
    ) -> f64 {
        let h = self.spline.intervals[interval].h;
        let (start, end, from, to) = self.interval_ends(interval);
        let (x0, x1) = (axis.of(start), axis.of(end));
        let (m0, m1) = (axis.of(from) * h, axis.of(to) * h);
        if power == 2 {
            3.0 * (x0 - x1) - 2.0 * m0 - m1
        } else {
            2.0 * (x1 - x0) + m0 + m1
        }
    }

    /// h_i of interval i.
    fn gap(&self, interval: usize) -> f64 {
        self.spline.intervals[interval].h
    }

    /// The secant slope v_i = (P_{i+1} - P_i)/h_i (P_n = P_0 closed).
    fn secant(&self, interval: usize) -> DVec2 {
        let next = (interval + 1) % self.points.len();
        (self.points[next] - self.points[interval]) / self.gap(interval)
    }

    /// The intervals i - 1 and i on both sides of knot i (interval n - 1 before knot 0 of a closed
    /// curve), or `None` at an end of an open curve.
    fn intervals_around(&self, knot: usize) -> Option<(usize, usize)> {
        let count = self.spline.intervals.len();
        if knot >= count {
            return None;
        }
        match knot.checked_sub(1) {
            Some(before) => Some((before, knot)),
            None if self.options.closed => Some((count - 1, knot)),
            None => None,
        }
    }

    /// The slips of a finite-difference or cardinal slope m_i (see [`Exercise::slips`]).
    fn slope_slips(&self, knot: usize, axis: Axis) -> Vec<(Slip, Vec<f64>)> {
        let keep = match self.options.method {
            Method::Cardinal { tension } => Some(1.0 - tension),
            _ => None,
        };
        let mut slips = Vec::new();
        let mut add = |slip: Slip, value: f64| slips.push((slip, vec![value]));
        match self.intervals_around(knot) {
            Some((before, after)) => {
                let (h0, h1) = (self.gap(before), self.gap(after));
                let (v0, v1) = (axis.of(self.secant(before)), axis.of(self.secant(after)));
                let plain = (v0 + v1) / 2.0;
                let opposite_sum = h1 * v0 + h0 * v1;
                let opposite = opposite_sum / (h0 + h1);
                let same = (h0 * v0 + h1 * v1) / (h0 + h1);
                if let Some(keep) = keep {
                    add(Slip::TensionFactorLeftOut, opposite);
                    add(Slip::PlainAverage, keep * plain);
                    add(Slip::SameIntervalAverage, keep * same);
                    add(Slip::FiniteDifferenceSlope, plain);
                    add(Slip::AverageNotDivided, keep * opposite_sum);
                } else {
                    add(Slip::SameIntervalAverage, same);
                    add(Slip::OppositeIntervalAverage, opposite);
                    add(Slip::AverageNotDivided, v0 + v1);
                }
            }
            // An end of an open curve: the one-sided secant v_0 or v_{n-2}.
            None if keep.is_some() => {
                add(
                    Slip::TensionFactorLeftOut,
                    axis.of(self.secant(knot.min(self.spline.intervals.len() - 1))),
                );
            }
            None => {}
        }
        if let Some(values) = self.on_uniform_knots() {
            slips.push((Slip::KnotGapsLeftOut, values));
        }
        slips
    }

    /// The slips of a chordal or centripetal knot u_i (see [`Exercise::slips`]).
    fn knot_slips(&self, index: usize) -> Vec<(Slip, Vec<f64>)> {
        let count = self.points.len();
        let distances: Vec<f64> = (0..index)
            .map(|j| self.points[(j + 1) % count].distance(self.points[j % count]))
            .collect();
        let sum = |power: f64| {
            distances
                .iter()
                .map(|distance| distance.powf(power))
                .sum::<f64>()
        };
        let alpha = match self.options.parametrization {
            Parametrization::Centripetal { alpha } => alpha,
            _ => 1.0,
        };
        let mut slips = vec![(Slip::UniformKnots, vec![index as f64])];
        match self.options.parametrization {
            Parametrization::Centripetal { .. } => {
                slips.push((Slip::ChordalForCentripetal, vec![sum(1.0)]));
            }
            _ => slips.push((Slip::CentripetalForChordal, vec![sum(0.5)])),
        }
        slips.push((Slip::DistanceNotRooted, vec![sum(2.0 * alpha)]));
        if let Some(last) = distances.last() {
            slips.push((Slip::StepNotSummed, vec![last.powf(alpha)]));
        }
        slips
    }

    /// The slips of a row of the system (see [`Exercise::slips`]).
    fn row_slips(&self, row: usize, axis: Axis) -> Vec<(Slip, Vec<f64>)> {
        let right = self.answer();
        let [lower, diagonal, upper, rhs] = [right[0], right[1], right[2], right[3]];
        let mut slips = Vec::new();
        if let Some(values) = self.natural_end_row(row) {
            slips.push((Slip::NaturalEndRow, values));
        }
        let swapped = self.row_with_gaps_swapped(row, axis);
        for values in &swapped {
            slips.push((Slip::GapsSwapped, values.to_vec()));
        }
        slips.push((Slip::LowerUpperSwapped, vec![upper, diagonal, lower, rhs]));
        if self.rhs_has_factor_three(row) {
            slips.push((
                Slip::FactorThreeLeftOut,
                vec![lower, diagonal, upper, rhs / 3.0],
            ));
        }
        if let Some(values) = self.on_uniform_knots() {
            slips.push((Slip::KnotGapsLeftOut, values));
        }
        for [lower, diagonal, upper, rhs] in swapped {
            slips.push((
                Slip::GapsSwappedSignFlipped,
                vec![lower, diagonal, upper, -rhs],
            ));
        }
        slips
    }

    /// Whether row i is an inner row (it has a row on both sides).
    fn is_inner_row(&self, row: usize) -> bool {
        row > 0 && row + 1 < self.points.len()
    }

    /// Whether d_i of row i carries the factor 3: every inner row and the natural end rows
    /// (3(x_1 - x_0)); not a clamped end (d = s) nor a not-a-knot end.
    fn rhs_has_factor_three(&self, row: usize) -> bool {
        self.is_inner_row(row) || self.options.method == Method::Natural
    }

    /// Inner row i with h_i and h_{i-1} swapped ([`Slip::GapsSwapped`]), its d_i in both of the
    /// course's forms: 3(h_{i-1}/h_i)(x_i - x_{i-1}) + 3(h_i/h_{i-1})(x_{i+1} - x_i), and
    /// 3(h_{i-1} v_{i-1} + h_i v_i). None for an end row, or where h_{i-1} = h_i (the swap changes
    /// nothing).
    fn row_with_gaps_swapped(&self, row: usize, axis: Axis) -> Vec<[f64; 4]> {
        if !self.is_inner_row(row) || self.gap(row - 1) == self.gap(row) {
            return Vec::new();
        }
        let (h0, h1) = (self.gap(row - 1), self.gap(row));
        let x = |index: usize| axis.of(self.points[index]);
        let (before, here, after) = (x(row - 1), x(row), x(row + 1));
        let diagonal = 2.0 * h1 + 2.0 * h0;
        let ratios = 3.0 * (h0 / h1) * (here - before) + 3.0 * (h1 / h0) * (after - here);
        let (v0, v1) = ((here - before) / h0, (after - here) / h1);
        let secants = 3.0 * (h0 * v0 + h1 * v1);
        vec![[h0, diagonal, h1, ratios], [h0, diagonal, h1, secants]]
    }

    /// Row 0 or n-1 of the natural end where this curve's end is clamped.
    fn natural_end_row(&self, row: usize) -> Option<Vec<f64>> {
        let Method::Clamped { .. } = self.options.method else {
            return None;
        };
        if self.is_inner_row(row) {
            return None;
        }
        self.on_other_curve(Options {
            method: Method::Natural,
            ..self.options.clone()
        })
    }

    /// The slips of a Thomas step (see [`Exercise::slips`]): c'_i = c_i / b_i or
    /// d'_i = (d_i - a_i d'_{i-1}) / b_i, the diagonal where the pivot belongs, and the same
    /// without any division.
    fn thomas_slips(
        &self,
        quantity: ThomasQuantity,
        row: usize,
        axis: Axis,
    ) -> Vec<(Slip, Vec<f64>)> {
        let system = self.system();
        let diagonal = system.diagonal[row];
        let undivided = match quantity {
            ThomasQuantity::UpperPrime => system.upper[row],
            ThomasQuantity::RhsPrime => self.eliminated_rhs(row, axis, -1.0),
            ThomasQuantity::Pivot | ThomasQuantity::Solution => return Vec::new(),
        };
        vec![
            (Slip::DiagonalInsteadOfPivot, vec![undivided / diagonal]),
            (Slip::DivisionLeftOut, vec![undivided]),
        ]
    }

    /// d_i + sign · a_i d'_{i-1} of the axis (d_i alone on row 0).
    fn eliminated_rhs(&self, row: usize, axis: Axis, sign: f64) -> f64 {
        let system = self.system();
        let rhs = axis.of(system.rhs[row]);
        match row.checked_sub(1) {
            Some(previous) => {
                rhs + sign * system.lower[row] * axis.of(system.steps.rhs_prime[previous])
            }
            None => rhs,
        }
    }

    /// b_i + sign · a_i c'_{i-1} (b_0 on row 0).
    fn eliminated_diagonal(&self, row: usize, sign: f64) -> f64 {
        let system = self.system();
        match row.checked_sub(1) {
            Some(previous) => {
                system.diagonal[row] + sign * system.lower[row] * system.steps.upper_prime[previous]
            }
            None => system.diagonal[row],
        }
    }

    /// The value with a sign flipped (see [`Slip::SignFlipped`]); none for a knot.
    fn sign_flipped(&self) -> Option<Vec<f64>> {
        let right = self.answer();
        match self.target {
            Target::Knot { .. } => None,
            Target::Coefficient { .. } | Target::Slope { .. } => Some(vec![-right[0]]),
            Target::SystemRow { .. } => Some(vec![
                right[0],
                right[1],
                right[2],
                -right[ROW_ANSWER_COUNT - 1],
            ]),
            Target::ThomasStep {
                quantity,
                row,
                axis,
            } => {
                let system = self.system();
                let steps = &system.steps;
                let value = match quantity {
                    ThomasQuantity::Pivot => self.eliminated_diagonal(row, 1.0),
                    ThomasQuantity::UpperPrime => {
                        system.upper[row] / self.eliminated_diagonal(row, 1.0)
                    }
                    ThomasQuantity::RhsPrime => {
                        self.eliminated_rhs(row, axis, 1.0) / steps.pivot[row]
                    }
                    ThomasQuantity::Solution => {
                        let next = steps
                            .solution
                            .get(row + 1)
                            .map_or(0.0, |next| axis.of(*next));
                        axis.of(steps.rhs_prime[row]) + steps.upper_prime[row] * next
                    }
                };
                Some(vec![value])
            }
        }
    }
}

/// The value(s) `target` names in `spline`, or `None` where the spline has no such value.
fn values_of(spline: &Spline, target: Target) -> Option<Vec<f64>> {
    match target {
        Target::Coefficient {
            interval,
            power,
            axis,
        } => Some(vec![axis.of(*spline
            .intervals
            .get(interval)?
            .a
            .get(power)?)]),
        Target::Slope { knot, axis } => Some(vec![axis.of(*spline.slopes.get(knot)?)]),
        Target::Knot { index } => Some(vec![*spline.knots.get(index)?]),
        Target::SystemRow { row, axis } => {
            let system = spline.system.as_ref()?;
            Some(vec![
                *system.lower.get(row)?,
                *system.diagonal.get(row)?,
                *system.upper.get(row)?,
                axis.of(*system.rhs.get(row)?),
            ])
        }
        Target::ThomasStep {
            quantity,
            row,
            axis,
        } => {
            let steps = &spline.system.as_ref()?.steps;
            let value = match quantity {
                ThomasQuantity::Pivot => *steps.pivot.get(row)?,
                ThomasQuantity::UpperPrime => *steps.upper_prime.get(row)?,
                ThomasQuantity::RhsPrime => axis.of(*steps.rhs_prime.get(row)?),
                ThomasQuantity::Solution => axis.of(*steps.solution.get(row)?),
            };
            Some(vec![value])
        }
    }
}

/// The slips worth naming among `candidates`, in order: each whose values are all finite and
/// differ ([`same_values`]) from the `right` values and from every slip kept before it.
pub(crate) fn distinct_slips<S>(
    candidates: Vec<(S, Vec<f64>)>,
    right: &[f64],
    size: f64,
) -> Vec<(S, Vec<f64>)> {
    let mut kept: Vec<(S, Vec<f64>)> = Vec::with_capacity(candidates.len());
    for (slip, values) in candidates {
        let finite = values.iter().all(|value| value.is_finite());
        let known = same_values(&values, right, size)
            || kept
                .iter()
                .any(|(_, earlier)| same_values(&values, earlier, size));
        if finite && !known {
            kept.push((slip, values));
        }
    }
    kept
}

/// An answer graded against the `right` values: whether each number agrees by
/// [`agrees_to_shown_digits`], whether all do, and for a wrong answer the first of `slips` whose
/// values it agrees with by the same rule (the slips computed only then).
pub(crate) fn grade_by_slips<S>(
    answer: &[Answer],
    right: &[f64],
    size: f64,
    slips: impl FnOnce() -> Vec<(S, Vec<f64>)>,
) -> (Vec<bool>, bool, Option<S>) {
    let agreement = |values: &[f64]| -> Vec<bool> {
        answer
            .iter()
            .zip(values)
            .map(|(&answer, &value)| agrees_to_shown_digits(answer, value, size))
            .collect()
    };
    let entries = agreement(right);
    let correct = entries.iter().all(|&agrees| agrees);
    let slip = if correct {
        None
    } else {
        slips()
            .into_iter()
            .find(|(_, values)| agreement(values).iter().all(|&agrees| agrees))
            .map(|(slip, _)| slip)
    };
    (entries, correct, slip)
}

/// Whether two lists of values agree to [`MAX_GRADED_DIGITS`] (a slip that gives the right value
/// is no slip).
pub(crate) fn same_values(values: &[f64], right: &[f64], size: f64) -> bool {
    values.iter().zip(right).all(|(&value, &right)| {
        let answer = Answer {
            value,
            digits: MAX_GRADED_DIGITS,
        };
        agrees_to_shown_digits(answer, right, size)
    })
}

/// The number of points of a drawn exercise, each equally likely.
const POINT_COUNTS: [usize; 2] = [4, 5];
/// A drawn integer coordinate lies in -COORDINATE_LIMIT ..= COORDINATE_LIMIT.
const COORDINATE_LIMIT: i64 = 4;
/// One coordinate in this many has one decimal (k/10, within the same range); the others are integers.
const ONE_DECIMAL_ODDS: usize = 4;
/// One open-or-closed draw in this many is closed (coefficients and slopes only).
const CLOSED_ODDS: usize = 4;
/// One slope exercise in this many asks for a chordal or centripetal knot instead of a slope.
const KNOT_ODDS: usize = 4;
/// The cardinal tensions drawn.
const TENSIONS: [f64; 2] = [0.0, 0.5];
/// The steps u_{i+1} - u_i of drawn custom knots (u_0 = 0).
const KNOT_STEPS: [f64; 4] = [0.5, 1.0, 1.5, 2.0];
/// A drawn clamped end slope has integer components in -END_SLOPE_LIMIT ..= END_SLOPE_LIMIT.
const END_SLOPE_LIMIT: i64 = 2;

impl Exercise {
    /// The exercise of `kind` drawn from `seed`: the same seed gives the same exercise on every
    /// machine (SplitMix64, integer arithmetic only; every drawn number is an exact small decimal).
    ///
    /// The distribution, each choice uniform among its options:
    /// - 4 or 5 points; each coordinate an integer in -4..=4, or with odds 1 in 4 a one-decimal
    ///   number k/10 in -4.0..=4.0; a point equal to the one before it (or, closing a closed curve,
    ///   to the first) is drawn again;
    /// - coefficient: closed with odds 1 in 4; any method (finite differences, cardinal with
    ///   c in {0, 0.5}, natural, clamped with integer end slopes in -2..=2, not-a-knot); uniform,
    ///   chordal, centripetal (α = 1/2) or custom knots (steps in {0.5, 1, 1.5, 2}); any interval,
    ///   a0..a3, x or y;
    /// - slope: closed with odds 1 in 4; with odds 1 in 4 a knot u_1..u_last of chordal or
    ///   centripetal knots, otherwise m_i at any knot of finite differences or cardinal, on any of
    ///   the four parametrizations, x or y;
    /// - system row: open; natural, clamped or not-a-knot; uniform or custom knots; any row, x or y;
    /// - Thomas step: the same curves; w_i, d'_i at rows 1..n-1, c'_i at rows 1..n-2 (c'_{n-1} = 0),
    ///   x'_i at rows 0..n-2 (x'_{n-1} = d'_{n-1}), x or y.
    ///
    /// Should a draw not solve, the next numbers of the same sequence are drawn.
    pub fn from_seed(kind: ExerciseKind, seed: u64) -> Self {
        let mut random = SplitMix64::new(seed);
        loop {
            if let Ok(exercise) = draw(kind, &mut random) {
                return exercise;
            }
        }
    }
}

impl Exercise {
    /// The exercise of `kind` drawn from `seed` with the instructor's target `index` (the interval,
    /// knot or row) in place of the drawn one: the same curve, and the same value asked (the same
    /// coefficient a_k and axis, the same Thomas value) at that index.
    ///
    /// # Errors
    /// [`ExerciseError::TargetOutOfRange`] if the seed's curve has no such interval, knot or row.
    pub fn from_seed_at(
        kind: ExerciseKind,
        seed: u64,
        index: usize,
    ) -> Result<Self, ExerciseError> {
        Self::from_seed(kind, seed).at(index)
    }
}

impl Exercise {
    /// The exercise of `kind` on a shared curve: the curve of the system-row exercise drawn from
    /// `curve_seed` (open; natural, clamped or not-a-knot; uniform or custom knots), its target
    /// drawn from `seed` as [`Exercise::from_seed`] draws the target of `kind`. An assignment's
    /// coefficient, system row and Thomas step of one spline share a `curve_seed`.
    ///
    /// # Errors
    /// [`ExerciseError::TargetNotInMethod`] for a slope or knot exercise: a C2 curve has no
    /// formula slope, and uniform or custom knots no computed knot.
    pub fn from_seed_on_curve(
        kind: ExerciseKind,
        seed: u64,
        curve_seed: u64,
    ) -> Result<Self, ExerciseError> {
        let curve = Self::from_seed(ExerciseKind::SystemRow, curve_seed);
        let count = curve.points.len();
        let mut random = SplitMix64::new(seed);
        let target = match kind {
            ExerciseKind::Coefficient => coefficient_target(&mut random, count),
            ExerciseKind::SystemRow | ExerciseKind::ThomasStep => {
                system_target(kind, &mut random, count)
            }
            ExerciseKind::Slope => return Err(ExerciseError::TargetNotInMethod),
        };
        Self::new(curve.points, curve.options, target)
    }

    /// This exercise with the instructor's target `index` in place of its own (the same value
    /// asked, at that interval, knot or row).
    ///
    /// # Errors
    /// [`ExerciseError::TargetOutOfRange`] if the curve has no such interval, knot or row.
    pub fn at(self, index: usize) -> Result<Self, ExerciseError> {
        let target = self.target.at(index);
        Self::new(self.points, self.options, target)
    }
}

/// SplitMix64 (Steele, Lea and Flood, 2014): state += 0x9E3779B97F4A7C15, then two xor-shift
/// multiplies of the state. Small, fast and the same everywhere.
pub(crate) struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The sequence of `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub(crate) fn next_bits(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// An integer in 0..count (count > 0) by Lemire's multiply-shift: ⌊bits · count / 2^64⌋, biased
    /// by less than count / 2^64.
    pub(crate) fn below(&mut self, count: usize) -> usize {
        ((u128::from(self.next_bits()) * count as u128) >> 64) as usize
    }

    /// One of `choices` (not empty).
    pub(crate) fn pick<T: Clone>(&mut self, choices: &[T]) -> T {
        choices[self.below(choices.len())].clone()
    }

    /// An integer in -limit..=limit.
    pub(crate) fn integer(&mut self, limit: i64) -> f64 {
        (self.below((2 * limit + 1) as usize) as i64 - limit) as f64
    }

    /// A friendly coordinate: an integer in -4..=4, or with odds 1 in 4 a one-decimal k/10 there.
    pub(crate) fn coordinate(&mut self) -> f64 {
        if self.below(ONE_DECIMAL_ODDS) == 0 {
            self.integer(10 * COORDINATE_LIMIT) / 10.0
        } else {
            self.integer(COORDINATE_LIMIT)
        }
    }

    /// Whether an event of odds 1 in `odds` happens.
    pub(crate) fn one_in(&mut self, odds: usize) -> bool {
        self.below(odds) == 0
    }
}

/// One draw of an exercise of `kind` (see [`Exercise::from_seed`]).
fn draw(kind: ExerciseKind, random: &mut SplitMix64) -> Result<Exercise, ExerciseError> {
    let count = random.pick(&POINT_COUNTS);
    let closed = matches!(kind, ExerciseKind::Coefficient | ExerciseKind::Slope)
        && random.one_in(CLOSED_ODDS);
    let points = friendly_points(random, count, closed);
    let knot_count = count + usize::from(closed);
    let axis = |random: &mut SplitMix64| random.pick(&[Axis::X, Axis::Y]);
    let (parametrization, method, target) = match kind {
        ExerciseKind::Coefficient => {
            let method = any_method(random);
            let parametrization = any_parametrization(random, knot_count);
            (
                parametrization,
                method,
                coefficient_target(random, knot_count),
            )
        }
        ExerciseKind::Slope if random.one_in(KNOT_ODDS) => {
            let parametrization = random.pick(&[
                Parametrization::Chordal,
                Parametrization::Centripetal { alpha: 0.5 },
            ]);
            let target = Target::Knot {
                index: 1 + random.below(knot_count - 1),
            };
            (parametrization, local_method(random), target)
        }
        ExerciseKind::Slope => {
            let method = local_method(random);
            let parametrization = any_parametrization(random, knot_count);
            let target = Target::Slope {
                knot: random.below(count),
                axis: axis(random),
            };
            (parametrization, method, target)
        }
        ExerciseKind::SystemRow | ExerciseKind::ThomasStep => {
            let method = c2_method(random);
            let parametrization = if random.one_in(2) {
                Parametrization::Uniform
            } else {
                custom_knots(random, knot_count)
            };
            (parametrization, method, system_target(kind, random, count))
        }
    };
    let options = Options {
        closed,
        parametrization,
        method,
    };
    Exercise::new(points, options, target)
}

/// The target of a coefficient exercise on a curve of `knot_count` knots: any interval, a0..a3, x or y.
fn coefficient_target(random: &mut SplitMix64, knot_count: usize) -> Target {
    Target::Coefficient {
        interval: random.below(knot_count - 1),
        power: random.below(4),
        axis: random.pick(&[Axis::X, Axis::Y]),
    }
}

/// The target of a system-row or Thomas-step exercise (`kind`) on an open curve of `count`
/// points: any row, x or y; w_i, d'_i at rows 1..n-1, c'_i at rows 1..n-2, x'_i at rows 0..n-2.
fn system_target(kind: ExerciseKind, random: &mut SplitMix64, count: usize) -> Target {
    if kind == ExerciseKind::SystemRow {
        return Target::SystemRow {
            row: random.below(count),
            axis: random.pick(&[Axis::X, Axis::Y]),
        };
    }
    let quantity = random.pick(&ThomasQuantity::ALL);
    let row = match quantity {
        ThomasQuantity::Pivot | ThomasQuantity::RhsPrime => 1 + random.below(count - 1),
        ThomasQuantity::UpperPrime => 1 + random.below(count - 2),
        ThomasQuantity::Solution => random.below(count - 1),
    };
    Target::ThomasStep {
        quantity,
        row,
        axis: random.pick(&[Axis::X, Axis::Y]),
    }
}

/// `count` friendly points, no two consecutive ones equal (nor the last and the first, closed).
pub(crate) fn friendly_points(random: &mut SplitMix64, count: usize, closed: bool) -> Vec<DVec2> {
    let mut points: Vec<DVec2> = Vec::with_capacity(count);
    while points.len() < count {
        let point = DVec2::new(random.coordinate(), random.coordinate());
        let closes = closed && points.len() + 1 == count;
        let repeats = points.last() == Some(&point) || (closes && points.first() == Some(&point));
        if !repeats {
            points.push(point);
        }
    }
    points
}

/// Finite differences or cardinal with a drawn tension.
fn local_method(random: &mut SplitMix64) -> Method {
    if random.one_in(2) {
        Method::FiniteDifference
    } else {
        Method::Cardinal {
            tension: random.pick(&TENSIONS),
        }
    }
}

/// Natural, clamped with drawn integer end slopes, or not-a-knot.
fn c2_method(random: &mut SplitMix64) -> Method {
    match random.below(3) {
        0 => Method::Natural,
        1 => {
            let mut slope = || {
                DVec2::new(
                    random.integer(END_SLOPE_LIMIT),
                    random.integer(END_SLOPE_LIMIT),
                )
            };
            Method::Clamped {
                start: slope(),
                end: slope(),
            }
        }
        _ => Method::NotAKnot,
    }
}

/// One of the five methods: two local (finite differences and cardinal count as one each) and
/// three C2 ones.
fn any_method(random: &mut SplitMix64) -> Method {
    if random.below(5) < 2 {
        local_method(random)
    } else {
        c2_method(random)
    }
}

/// Uniform, chordal, centripetal (α = 1/2) or custom knots.
fn any_parametrization(random: &mut SplitMix64, knot_count: usize) -> Parametrization {
    match random.below(4) {
        0 => Parametrization::Uniform,
        1 => Parametrization::Chordal,
        2 => Parametrization::Centripetal { alpha: 0.5 },
        _ => custom_knots(random, knot_count),
    }
}

/// u_0 = 0 and steps drawn from [`KNOT_STEPS`].
fn custom_knots(random: &mut SplitMix64, knot_count: usize) -> Parametrization {
    let mut knot = 0.0;
    let mut knots = vec![knot];
    for _ in 1..knot_count {
        knot += random.pick(&KNOT_STEPS);
        knots.push(knot);
    }
    Parametrization::Custom(knots)
}
