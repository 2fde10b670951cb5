//! The B-spline exercises (issue 27): a value of a B-spline or NURBS computed by hand, graded by
//! [`spline_bspline`]'s own mathematics with the digit rule of [`crate::agrees_to_shown_digits`], a wrong
//! answer named by the usual [`BSplineSlip`] that gives it.
//!
//! - [`BSplineExerciseKind::BasisValue`]: N_{i,p}(u) by Cox–de Boor on the curve's knot vector;
//! - [`BSplineExerciseKind::DeBoorStep`]: one affine combination of de Boor's algorithm,
//!   α = (u - u_j)/(u_{j+p+1-r} - u_j) and d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}, given the
//!   span k, the level r and the two points of level r - 1 (a polynomial B-spline);
//! - [`BSplineExerciseKind::WeightEffect`]: where C(u) goes when one weight changes: a coordinate of
//!   C(u) = Σ N_{j,p}(u) w_j P_j / Σ N_{j,p}(u) w_j once w_i is the new weight, the N_{j,p}(u)
//!   given.
//!
//! Each is drawn from a seed, the same on every machine ([`BSplineExercise::from_seed`]); nothing
//! here formats a number.

use glam::DVec2;
use spline_bspline::{basis_function, BSpline, DeBoorStep, KnotKind};
use spline_core::Axis;

use crate::exercise::{distinct_slips, friendly_points, grade_by_slips, SplitMix64};
use crate::{Answer, ExerciseError};

/// What a B-spline exercise asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BSplineExerciseKind {
    /// One basis function's value N_{i,p}(u).
    BasisValue,
    /// One combination of de Boor's algorithm: α and d_j^r.
    DeBoorStep,
    /// A coordinate of C(u) once one weight changes.
    WeightEffect,
}

impl BSplineExerciseKind {
    /// Every kind, in the order of the enum.
    pub const ALL: [BSplineExerciseKind; 3] =
        [Self::BasisValue, Self::DeBoorStep, Self::WeightEffect];

    /// A stable kebab-case name: `"basis-value"`, `"de-boor-step"`, `"weight-effect"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::BasisValue => "basis-value",
            Self::DeBoorStep => "de-boor-step",
            Self::WeightEffect => "weight-effect",
        }
    }
}

/// The value an exercise asks for, at the exercise's parameter u.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BSplineTarget {
    /// N_{index,p}(u), p the curve's degree (one number).
    BasisValue {
        /// i.
        index: usize,
    },
    /// α_{j,r} and d_j^r of de Boor's algorithm (three numbers: α, x, y).
    DeBoorStep {
        /// r, 1..=p.
        level: usize,
        /// j, k-p+r..=k.
        index: usize,
    },
    /// The `axis` coordinate of C(u) once w_index = `weight` (one number).
    WeightEffect {
        /// i.
        index: usize,
        /// The new weight, > 0.
        weight: f64,
        /// x or y.
        axis: Axis,
    },
}

impl BSplineTarget {
    /// The kind of exercise the target belongs to.
    pub fn kind(&self) -> BSplineExerciseKind {
        match self {
            Self::BasisValue { .. } => BSplineExerciseKind::BasisValue,
            Self::DeBoorStep { .. } => BSplineExerciseKind::DeBoorStep,
            Self::WeightEffect { .. } => BSplineExerciseKind::WeightEffect,
        }
    }

    /// The index i (of N_i or w_i) or j (of d_j^r).
    pub fn index(&self) -> usize {
        match *self {
            Self::BasisValue { index }
            | Self::DeBoorStep { index, .. }
            | Self::WeightEffect { index, .. } => index,
        }
    }

    /// How many numbers the answer has: 3 for a de Boor step (α, x, y), otherwise 1.
    pub fn answer_count(&self) -> usize {
        match self {
            Self::DeBoorStep { .. } => 3,
            _ => 1,
        }
    }
}

/// What a given number of a B-spline exercise is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BSplineQuantity {
    /// A knot u_index.
    Knot,
    /// A point d_index^level of de Boor's algorithm (one coordinate).
    DeBoorPoint,
    /// N_{index,p}(u).
    Basis,
    /// The weight w_index as the curve has it.
    Weight,
}

impl BSplineQuantity {
    /// A stable kebab-case name: `"knot"`, `"de-boor-point"`, `"basis"`, `"weight"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::Knot => "knot",
            Self::DeBoorPoint => "de-boor-point",
            Self::Basis => "basis",
            Self::Weight => "weight",
        }
    }
}

/// A number the student is given besides the curve (never the answer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BSplineGiven {
    /// What it is.
    pub quantity: BSplineQuantity,
    /// Its index.
    pub index: usize,
    /// The level r of a de Boor point.
    pub level: Option<usize>,
    /// The coordinate of a de Boor point.
    pub axis: Option<Axis>,
    /// The number.
    pub value: f64,
}

/// A usual slip of a B-spline exercise, recognised by the value it gives ([`BSplineExercise::slips`]).
/// Each variant's doc gives the wrong value's formula (docs/SLIPS.md lists them).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BSplineSlip {
    /// N_{i,p-1}(u): the recursion stopped one degree short.
    DegreeBelow,
    /// (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) alone: the second term of Cox–de Boor left out.
    LeftTermOnly,
    /// (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u) alone: the first term left out.
    RightTermOnly,
    /// N_{i-1,p}(u) or N_{i+1,p}(u): the neighbouring basis function.
    NeighbourBasis,
    /// 1 - α for α and d = α d_{j-1}^{r-1} + (1 - α) d_j^{r-1}: α measured from the other end.
    AlphaComplement,
    /// α right, but d = α d_{j-1}^{r-1} + (1 - α) d_j^{r-1}: the two weights put on the wrong points.
    PointsSwapped,
    /// α = (u - u_j)/(u_{j+p+1} - u_j), level 1's denominator at level r > 1, and its point.
    LevelLeftOut,
    /// Σ N_j w_j x_j, not divided by Σ N_j w_j.
    DenominatorLeftOut,
    /// The point before the change: C(u) with the old weight w_i.
    WeightUnchanged,
    /// The new weight put on the neighbouring point P_{i-1} or P_{i+1}.
    NeighbourWeight,
}

impl BSplineSlip {
    /// Every slip, in the order of the enum.
    pub const ALL: [BSplineSlip; 10] = [
        Self::DegreeBelow,
        Self::LeftTermOnly,
        Self::RightTermOnly,
        Self::NeighbourBasis,
        Self::AlphaComplement,
        Self::PointsSwapped,
        Self::LevelLeftOut,
        Self::DenominatorLeftOut,
        Self::WeightUnchanged,
        Self::NeighbourWeight,
    ];

    /// A stable kebab-case name, e.g. `"degree-below"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::DegreeBelow => "degree-below",
            Self::LeftTermOnly => "left-term-only",
            Self::RightTermOnly => "right-term-only",
            Self::NeighbourBasis => "neighbour-basis",
            Self::AlphaComplement => "alpha-complement",
            Self::PointsSwapped => "points-swapped",
            Self::LevelLeftOut => "level-left-out",
            Self::DenominatorLeftOut => "denominator-left-out",
            Self::WeightUnchanged => "weight-unchanged",
            Self::NeighbourWeight => "neighbour-weight",
        }
    }

    /// What the student did, in a sentence.
    pub fn template(self) -> &'static str {
        match self {
            Self::DegreeBelow => "This is N_{i,p-1}(u): the recursion stopped one degree short of p.",
            Self::LeftTermOnly => "This is the first term of the recursion alone: the term of N_{i+1,p-1} is left out.",
            Self::RightTermOnly => "This is the second term of the recursion alone: the term of N_{i,p-1} is left out.",
            Self::NeighbourBasis => "This is the value of the neighbouring basis function, N_{i-1,p} or N_{i+1,p}: check the index.",
            Self::AlphaComplement => "This is 1 - α for α, with the point to match: α is measured from u_j, the left knot.",
            Self::PointsSwapped => "α is right, but the two weights are on the wrong points: 1 - α goes with d_{j-1}^{r-1}, α with d_j^{r-1}.",
            Self::LevelLeftOut => "This α uses the denominator of level 1, u_{j+p+1} - u_j; at level r it is u_{j+p+1-r} - u_j.",
            Self::DenominatorLeftOut => "This is the weighted sum Σ N_j w_j x_j, not divided by Σ N_j w_j.",
            Self::WeightUnchanged => "This is the point before the change: the new weight w_i is not in the sums.",
            Self::NeighbourWeight => "This puts the new weight on the neighbouring control point, P_{i-1} or P_{i+1}: check the index.",
        }
    }

    /// What to look at next, in a sentence.
    pub fn hint(self) -> &'static str {
        match self {
            Self::DegreeBelow | Self::LeftTermOnly | Self::RightTermOnly => "N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), from N_{j,0} up to degree p.",
            Self::NeighbourBasis => "N_{i,p} is nonzero on [u_i, u_{i+p+1}); counting starts at 0.",
            Self::AlphaComplement | Self::PointsSwapped | Self::LevelLeftOut => "α = (u - u_j)/(u_{j+p+1-r} - u_j) and d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.",
            Self::DenominatorLeftOut | Self::WeightUnchanged => "C(u) = Σ N_j w_j P_j / Σ N_j w_j, with the new w_i in both sums.",
            Self::NeighbourWeight => "Change w_i of P_i only; the other weights stay.",
        }
    }
}

/// The grade of an answer to a B-spline exercise.
#[derive(Clone, Debug, PartialEq)]
pub struct BSplineGrade {
    /// Every number agrees with its right value.
    pub correct: bool,
    /// Whether each number agrees, in order.
    pub entries: Vec<bool>,
    /// For a wrong answer, the slip that gives it, if one does.
    pub slip: Option<BSplineSlip>,
}

/// A B-spline (or NURBS), a parameter u of its domain and the value a student computes there.
#[derive(Clone, Debug, PartialEq)]
pub struct BSplineExercise {
    curve: BSpline,
    parameter: f64,
    target: BSplineTarget,
    span: usize,
}

impl BSplineExercise {
    /// The exercise asking for `target` of `curve` at u = `parameter`.
    ///
    /// # Errors
    /// [`ExerciseError::BSpline`] ([`spline_bspline::BSplineError::ParameterOutsideDomain`]) for u
    /// outside the domain; [`ExerciseError::TargetOutOfRange`] for a basis function, weight or de
    /// Boor point the curve does not have there (j outside k-p+r..=k, r outside 1..=p);
    /// [`ExerciseError::TargetNotInMethod`] for a de Boor step of a rational curve or a weight that
    /// is not positive.
    pub fn new(
        curve: BSpline,
        parameter: f64,
        target: BSplineTarget,
    ) -> Result<Self, ExerciseError> {
        let span = curve.span(parameter)?;
        let p = curve.degree();
        let count = curve.control().len();
        match target {
            BSplineTarget::BasisValue { index } if index >= count => {
                return Err(ExerciseError::TargetOutOfRange { index, got: count });
            }
            BSplineTarget::WeightEffect { index, .. } if index >= count => {
                return Err(ExerciseError::TargetOutOfRange { index, got: count });
            }
            BSplineTarget::WeightEffect { weight, .. } if !(weight.is_finite() && weight > 0.0) => {
                return Err(ExerciseError::TargetNotInMethod);
            }
            BSplineTarget::DeBoorStep { .. } if curve.is_rational() => {
                return Err(ExerciseError::TargetNotInMethod);
            }
            BSplineTarget::DeBoorStep { level, .. } if level == 0 || level > p => {
                return Err(ExerciseError::TargetOutOfRange {
                    index: level,
                    got: p + 1,
                });
            }
            BSplineTarget::DeBoorStep { level, index }
                if index + p < span + level || index > span =>
            {
                return Err(ExerciseError::TargetOutOfRange {
                    index,
                    got: span + 1,
                });
            }
            _ => {}
        }
        Ok(Self {
            curve,
            parameter,
            target,
            span,
        })
    }

    /// The curve.
    pub fn curve(&self) -> &BSpline {
        &self.curve
    }

    /// u.
    pub fn parameter(&self) -> f64 {
        self.parameter
    }

    /// What the student computes.
    pub fn target(&self) -> BSplineTarget {
        self.target
    }

    /// The span k of u (u_k <= u < u_{k+1}).
    pub fn span(&self) -> usize {
        self.span
    }

    /// The curve's size: max(1, the largest |coordinate|, |knot| and weight), the scale below which
    /// a right value counts as 0 ([`crate::agrees_to_shown_digits`]).
    pub fn size(&self) -> f64 {
        let coordinates = self
            .curve
            .control()
            .iter()
            .map(|point| point.abs().max_element());
        let knots = self.curve.knots().iter().map(|knot| knot.abs());
        let weights = self.curve.weights().iter().copied();
        coordinates.chain(knots).chain(weights).fold(1.0, f64::max)
    }

    /// The de Boor combination the target names (a de Boor step exercise).
    fn step(&self, level: usize, index: usize) -> DeBoorStep {
        let construction = self
            .curve
            .de_boor(self.parameter)
            .expect("the parameter was checked against this curve when the exercise was made");
        *construction
            .steps
            .iter()
            .find(|step| step.level == level && step.index == index)
            .expect("the level and index were checked against the span when the exercise was made")
    }

    /// C(u) of the curve with w_index = `weight` (the other weights its own), or `None` if that
    /// curve cannot be made.
    fn reweighted(&self, index: usize, weight: f64) -> Option<DVec2> {
        let mut weights = self.curve.weights().to_vec();
        *weights.get_mut(index)? = weight;
        let curve = BSpline::new(
            self.curve.degree(),
            self.curve.knots().to_vec(),
            self.curve.control().to_vec(),
            Some(weights),
        )
        .ok()?;
        point_at(&curve, self.parameter)
    }

    /// The right value(s): N_{i,p}(u); α, x and y of d_j^r; or the coordinate of the new C(u).
    pub fn answer(&self) -> Vec<f64> {
        match self.target {
            BSplineTarget::BasisValue { index } => {
                vec![basis_function(
                    self.curve.knots(),
                    index,
                    self.curve.degree(),
                    self.parameter,
                )]
            }
            BSplineTarget::DeBoorStep { level, index } => {
                let step = self.step(level, index);
                vec![step.alpha, step.point.x, step.point.y]
            }
            BSplineTarget::WeightEffect {
                index,
                weight,
                axis,
            } => {
                let point = self
                    .reweighted(index, weight)
                    .expect("the weight was checked positive when the exercise was made");
                vec![axis.of(point)]
            }
        }
    }

    /// The numbers the student is given besides the curve (its degree, knots, control points and
    /// weights) and u (never the answer):
    /// - basis value: nothing more;
    /// - de Boor step: u_j, u_{j+p+1-r} and d_{j-1}^{r-1}, d_j^{r-1} (x and y);
    /// - weight effect: N_{j,p}(u) for the p + 1 functions of u's span, j = k-p..=k.
    pub fn givens(&self) -> Vec<BSplineGiven> {
        let knots = self.curve.knots();
        match self.target {
            BSplineTarget::BasisValue { .. } => Vec::new(),
            BSplineTarget::DeBoorStep { level, index } => {
                let step = self.step(level, index);
                let knot = |index: usize| BSplineGiven {
                    quantity: BSplineQuantity::Knot,
                    index,
                    level: None,
                    axis: None,
                    value: knots[index],
                };
                let point = |index: usize, point: DVec2| {
                    [Axis::X, Axis::Y].map(|axis| BSplineGiven {
                        quantity: BSplineQuantity::DeBoorPoint,
                        index,
                        level: Some(level - 1),
                        axis: Some(axis),
                        value: axis.of(point),
                    })
                };
                let mut givens = vec![knot(step.left_knot), knot(step.right_knot)];
                givens.extend(point(index - 1, step.left.truncate()));
                givens.extend(point(index, step.right.truncate()));
                givens
            }
            BSplineTarget::WeightEffect { .. } => {
                let p = self.curve.degree();
                (self.span - p..=self.span)
                    .map(|j| BSplineGiven {
                        quantity: BSplineQuantity::Basis,
                        index: j,
                        level: None,
                        axis: None,
                        value: basis_function(knots, j, p, self.parameter),
                    })
                    .collect()
            }
        }
    }

    /// The value(s) each slip that makes sense here gives, in the order grading tries them; a slip
    /// whose value is the right one, or that of a slip before it, or not finite, is left out:
    /// - basis value: [`BSplineSlip::DegreeBelow`], [`BSplineSlip::LeftTermOnly`],
    ///   [`BSplineSlip::RightTermOnly`], [`BSplineSlip::NeighbourBasis`] (i - 1, then i + 1);
    /// - de Boor step: [`BSplineSlip::AlphaComplement`], [`BSplineSlip::PointsSwapped`],
    ///   [`BSplineSlip::LevelLeftOut`] (r > 1);
    /// - weight effect: [`BSplineSlip::DenominatorLeftOut`], [`BSplineSlip::WeightUnchanged`],
    ///   [`BSplineSlip::NeighbourWeight`] (i - 1, then i + 1).
    pub fn slips(&self) -> Vec<(BSplineSlip, Vec<f64>)> {
        let knots = self.curve.knots();
        let p = self.curve.degree();
        let u = self.parameter;
        let mut slips = Vec::new();
        match self.target {
            BSplineTarget::BasisValue { index: i } => {
                let below = |j: usize| basis_function(knots, j, p - 1, u);
                slips.push((BSplineSlip::DegreeBelow, vec![below(i)]));
                let left = ratio(u - knots[i], knots[i + p] - knots[i]) * below(i);
                let right =
                    ratio(knots[i + p + 1] - u, knots[i + p + 1] - knots[i + 1]) * below(i + 1);
                slips.push((BSplineSlip::LeftTermOnly, vec![left]));
                slips.push((BSplineSlip::RightTermOnly, vec![right]));
                let count = self.curve.control().len();
                for j in [i.checked_sub(1), Some(i + 1).filter(|&j| j < count)]
                    .into_iter()
                    .flatten()
                {
                    slips.push((
                        BSplineSlip::NeighbourBasis,
                        vec![basis_function(knots, j, p, u)],
                    ));
                }
            }
            BSplineTarget::DeBoorStep { level, index } => {
                let step = self.step(level, index);
                let (left, right) = (step.left.truncate(), step.right.truncate());
                let combine = |alpha: f64| left * (1.0 - alpha) + right * alpha;
                let alpha = step.alpha;
                let swapped = combine(1.0 - alpha);
                slips.push((
                    BSplineSlip::AlphaComplement,
                    vec![1.0 - alpha, swapped.x, swapped.y],
                ));
                slips.push((
                    BSplineSlip::PointsSwapped,
                    vec![alpha, swapped.x, swapped.y],
                ));
                if level > 1 {
                    let first_level = (u - knots[index]) / (knots[index + p + 1] - knots[index]);
                    let point = combine(first_level);
                    slips.push((
                        BSplineSlip::LevelLeftOut,
                        vec![first_level, point.x, point.y],
                    ));
                }
            }
            BSplineTarget::WeightEffect {
                index,
                weight,
                axis,
            } => {
                let mut weights = self.curve.weights().to_vec();
                weights[index] = weight;
                let numerator: f64 = (self.span - p..=self.span)
                    .map(|j| {
                        basis_function(knots, j, p, u)
                            * weights[j]
                            * axis.of(self.curve.control()[j])
                    })
                    .sum();
                slips.push((BSplineSlip::DenominatorLeftOut, vec![numerator]));
                if let Some(before) = point_at(&self.curve, u) {
                    slips.push((BSplineSlip::WeightUnchanged, vec![axis.of(before)]));
                }
                let count = self.curve.control().len();
                for j in [index.checked_sub(1), Some(index + 1).filter(|&j| j < count)]
                    .into_iter()
                    .flatten()
                {
                    if let Some(point) = self.reweighted(j, weight) {
                        slips.push((BSplineSlip::NeighbourWeight, vec![axis.of(point)]));
                    }
                }
            }
        }
        distinct_slips(slips, &self.answer(), self.size())
    }

    /// Grades `answer` as [`crate::Exercise::grade`] does: right when every number agrees with its
    /// right value by [`crate::agrees_to_shown_digits`]; otherwise the first slip of
    /// [`BSplineExercise::slips`] whose values the answer agrees with, if any.
    ///
    /// # Errors
    /// [`ExerciseError::AnswerCountMismatch`] unless the answer has [`BSplineTarget::answer_count`]
    /// numbers.
    pub fn grade(&self, answer: &[Answer]) -> Result<BSplineGrade, ExerciseError> {
        let needed = self.target.answer_count();
        if answer.len() != needed {
            return Err(ExerciseError::AnswerCountMismatch {
                needed,
                got: answer.len(),
            });
        }
        let (entries, correct, slip) =
            grade_by_slips(answer, &self.answer(), self.size(), || self.slips());
        Ok(BSplineGrade {
            correct,
            entries,
            slip,
        })
    }
}

/// C(u) by de Boor's algorithm on the homogeneous points (the same point as [`BSpline::evaluate`],
/// without the derivatives' machinery in the wasm module that serves the exercises).
fn point_at(curve: &BSpline, u: f64) -> Option<DVec2> {
    curve.de_boor(u).ok().map(|construction| construction.point)
}

/// a / b, 0 where b = 0 (Cox–de Boor's convention).
fn ratio(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        0.0
    } else {
        a / b
    }
}

/// The degrees drawn for a basis value.
const BASIS_DEGREES: [usize; 3] = [1, 2, 3];
/// The degrees drawn for a de Boor step.
const STEP_DEGREES: [usize; 2] = [2, 3];
/// The degree of a weight exercise: the conics' degree, three basis functions at u.
const WEIGHT_DEGREE: usize = 2;
/// Control points beyond p + 1: 0 ..= EXTRA_POINTS.
const EXTRA_POINTS: usize = 2;
/// The gaps between a custom vector's inner knots (0: a repeated knot).
const INNER_GAPS: [f64; 4] = [0.0, 1.0, 1.0, 2.0];
/// The gap before the last knot of a custom vector.
const END_GAPS: [f64; 2] = [1.0, 2.0];
/// Where u lies in its span, as a fraction of the span.
const SPAN_FRACTIONS: [f64; 3] = [0.25, 0.5, 0.75];
/// The weights a weight exercise's curve starts with (1 most often).
const START_WEIGHTS: [f64; 4] = [1.0, 1.0, 1.0, 2.0];
/// The new weights of a weight exercise.
const NEW_WEIGHTS: [f64; 4] = [0.5, 2.0, 3.0, 4.0];

impl BSplineExercise {
    /// The exercise of `kind` drawn from `seed`, the same on every machine (SplitMix64, as
    /// [`crate::Exercise::from_seed`]; every drawn number an exact small decimal):
    /// - degree 1 to 3 (basis value), 2 or 3 (de Boor step), 2 (weight effect); p + 1 to p + 3
    ///   friendly control points (integers in -4..=4, one in four with one decimal);
    /// - a clamped, uniform or custom knot vector (custom: clamped ends, inner gaps in
    ///   {0, 1, 2}, a repeated knot at most p times, the last gap 1 or 2);
    /// - u at 1/4, 1/2 or 3/4 of a span of positive length;
    /// - basis value: one of the p + 1 functions nonzero at u; de Boor step: any level r and
    ///   index j of the construction; weight effect: weights 1 (or, one in four each, 2), one of
    ///   the p + 1 points that pull at u takes a new weight in {0.5, 2, 3, 4} (not its own), x or y.
    pub fn from_seed(kind: BSplineExerciseKind, seed: u64) -> Self {
        let mut random = SplitMix64::new(seed);
        loop {
            if let Ok(exercise) = draw(kind, &mut random) {
                return exercise;
            }
        }
    }
}

/// One draw of an exercise of `kind` (see [`BSplineExercise::from_seed`]).
fn draw(
    kind: BSplineExerciseKind,
    random: &mut SplitMix64,
) -> Result<BSplineExercise, ExerciseError> {
    let degree = match kind {
        BSplineExerciseKind::BasisValue => random.pick(&BASIS_DEGREES),
        BSplineExerciseKind::DeBoorStep => random.pick(&STEP_DEGREES),
        BSplineExerciseKind::WeightEffect => WEIGHT_DEGREE,
    };
    let count = degree + 1 + random.below(EXTRA_POINTS + 1);
    let control = friendly_points(random, count, false);
    let kind_of_knots = match random.below(3) {
        0 => KnotKind::Clamped,
        1 => KnotKind::Uniform,
        _ => KnotKind::Custom(custom_knots(random, degree, count)),
    };
    let weights = (kind == BSplineExerciseKind::WeightEffect).then(|| {
        (0..count)
            .map(|_| random.pick(&START_WEIGHTS))
            .collect::<Vec<f64>>()
    });
    let curve = BSpline::with_kind(degree, &kind_of_knots, control, weights)?;
    let knots = curve.knots();
    let spans: Vec<usize> = (degree..count)
        .filter(|&k| knots[k] < knots[k + 1])
        .collect();
    let span = random.pick(&spans);
    let parameter = knots[span] + random.pick(&SPAN_FRACTIONS) * (knots[span + 1] - knots[span]);
    let first = span - degree;
    let target = match kind {
        BSplineExerciseKind::BasisValue => BSplineTarget::BasisValue {
            index: first + random.below(degree + 1),
        },
        BSplineExerciseKind::DeBoorStep => {
            let level = 1 + random.below(degree);
            BSplineTarget::DeBoorStep {
                level,
                index: first + level + random.below(degree + 1 - level),
            }
        }
        BSplineExerciseKind::WeightEffect => {
            let index = first + random.below(degree + 1);
            let own = curve.weights()[index];
            let choices: Vec<f64> = NEW_WEIGHTS.into_iter().filter(|&w| w != own).collect();
            BSplineTarget::WeightEffect {
                index,
                weight: random.pick(&choices),
                axis: random.pick(&[Axis::X, Axis::Y]),
            }
        }
    };
    BSplineExercise::new(curve, parameter, target)
}

/// A clamped custom knot vector: p + 1 zeros, inner knots a gap of [`INNER_GAPS`] apart (a knot
/// repeated at most p times, the first inner one above 0), p + 1 copies of the last knot, a gap of
/// [`END_GAPS`] above the last inner one.
fn custom_knots(random: &mut SplitMix64, degree: usize, count: usize) -> Vec<f64> {
    let mut knots = vec![0.0; degree + 1];
    let mut copies = 0;
    while knots.len() < count {
        let last = knots[knots.len() - 1];
        let gap = random.pick(&INNER_GAPS);
        if gap == 0.0 && (last == 0.0 || copies >= degree) {
            continue;
        }
        copies = if gap == 0.0 { copies + 1 } else { 1 };
        knots.push(last + gap);
    }
    let end = knots[knots.len() - 1] + random.pick(&END_GAPS);
    knots.extend(std::iter::repeat(end).take(degree + 1));
    knots
}
