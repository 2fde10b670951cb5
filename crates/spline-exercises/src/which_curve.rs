//! Exercise kind 5, "which one made this curve": the curve is drawn, the settings that made it are
//! hidden, and the student picks one of a few choices (methods, end conditions, tensions or
//! parametrizations). A choice is right when its curve is the drawn curve, compared point by point
//! and not by name: on uniform knots finite differences and Catmull-Rom (cardinal, c = 0) make the
//! same curve, and so may two parametrizations of evenly spaced points. A wrong choice is named by
//! the usual confusion it shows ([`CurveSlip`]).
//!
//! Like [`crate::Exercise`], a [`WhichCurve`] is drawn from a seed ([`WhichCurve::from_seed`]), the
//! same on every machine, and carries fixed sentences only: nothing here formats a number.

use glam::DVec2;

use spline_core::{solve, Method, Options, Parametrization, Spline};

use crate::exercise::{friendly_points, SplitMix64};
use crate::ExerciseError;

/// Each interval is compared at ū = k / SAME_CURVE_SAMPLES, k = 0 ..= SAME_CURVE_SAMPLES.
pub const SAME_CURVE_SAMPLES: usize = 16;

/// Two curves are the same when no sample of one is further than this fraction of the points'
/// size from the other's: rounding (about 1e-15 relative) passes, anything a student could see
/// does not.
pub const SAME_CURVE_TOLERANCE: f64 = 1e-9;

/// A drawn exercise keeps only choices whose curves differ from the drawn one by at least this
/// fraction of the points' size, or not at all: a student must be able to see the difference.
pub const MIN_VISIBLE_DIFFERENCE: f64 = 0.04;

/// The tensions a tension question offers.
const TENSION_CHOICES: [f64; 4] = [0.0, 0.25, 0.5, 0.75];
/// The tension of the cardinal choice of a method question (the other is Catmull-Rom, c = 0).
const CARDINAL_CHOICE_TENSION: f64 = 0.5;
/// A drawn clamped end slope has integer components in -END_SLOPE_LIMIT ..= END_SLOPE_LIMIT.
const END_SLOPE_LIMIT: i64 = 3;
/// One method or tension question in this many is on a closed curve.
const CLOSED_ODDS: usize = 4;

/// What the student is asked to pick.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Question {
    /// The slope method: finite differences, Catmull-Rom, cardinal with c = 0.5, natural.
    Method,
    /// The end condition of the C2 spline: natural, not-a-knot, clamped with given end slopes.
    EndCondition,
    /// The cardinal tension c: 0, 0.25, 0.5 or 0.75.
    Tension,
    /// The knots: uniform, chordal or centripetal (α = 1/2).
    Parametrization,
}

impl Question {
    /// Every question, in the order of the enum.
    pub const ALL: [Question; 4] = [
        Self::Method,
        Self::EndCondition,
        Self::Tension,
        Self::Parametrization,
    ];

    /// A stable kebab-case name: `"method"`, `"end-condition"`, `"tension"`, `"parametrization"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::Method => "method",
            Self::EndCondition => "end-condition",
            Self::Tension => "tension",
            Self::Parametrization => "parametrization",
        }
    }
}

/// A usual confusion between two settings, recognised from the one picked and the one that made
/// the curve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveSlip {
    /// Natural taken for not-a-knot, or the other way round.
    EndsConfused,
    /// Clamped taken for natural or not-a-knot, or the other way round.
    ClampedConfused,
    /// Chordal taken for centripetal, or the other way round.
    ChordalCentripetal,
    /// Uniform knots taken for knots that follow the distances, or the other way round.
    UniformKnotsConfused,
    /// A lower tension than the curve's: the curve is tighter than that.
    TensionTooLow,
    /// A higher tension than the curve's: the curve is looser than that.
    TensionTooHigh,
    /// A local method (finite differences, cardinal) taken for a C2 one, or the other way round.
    LocalVersusC2,
    /// Finite differences taken for a cardinal spline with c ≠ 0, or the other way round, on knots
    /// that are not evenly spaced: the weights and the length of the tangents differ.
    AverageVersusCardinal,
    /// Finite differences taken for Catmull-Rom (c = 0), or the other way round, on knots that are
    /// not evenly spaced: only the weights of the two secant slopes differ.
    AverageVersusCatmullRom,
    /// Finite differences taken for a cardinal spline with c ≠ 0, or the other way round, on evenly
    /// spaced knots, where finite differences are Catmull-Rom: only the factor (1 - c) differs.
    TensionShortensTangents,
}

impl CurveSlip {
    /// Every slip, in the order of the enum.
    pub const ALL: [CurveSlip; 10] = [
        Self::EndsConfused,
        Self::ClampedConfused,
        Self::ChordalCentripetal,
        Self::UniformKnotsConfused,
        Self::TensionTooLow,
        Self::TensionTooHigh,
        Self::LocalVersusC2,
        Self::AverageVersusCardinal,
        Self::AverageVersusCatmullRom,
        Self::TensionShortensTangents,
    ];

    /// A stable kebab-case name, e.g. `"ends-confused"`.
    pub fn code(self) -> &'static str {
        match self {
            Self::EndsConfused => "ends-confused",
            Self::ClampedConfused => "clamped-confused",
            Self::ChordalCentripetal => "chordal-centripetal",
            Self::UniformKnotsConfused => "uniform-knots-confused",
            Self::TensionTooLow => "tension-too-low",
            Self::TensionTooHigh => "tension-too-high",
            Self::LocalVersusC2 => "local-versus-c2",
            Self::AverageVersusCardinal => "average-versus-cardinal",
            Self::AverageVersusCatmullRom => "average-versus-catmull-rom",
            Self::TensionShortensTangents => "tension-shortens-tangents",
        }
    }

    /// What distinguishes the two settings, in a sentence.
    pub fn template(self) -> &'static str {
        match self {
            Self::EndsConfused => "Natural and not-a-knot differ most near the ends: a natural end has x″ = 0, so the curve runs straight into its end point; not-a-knot makes the first two pieces (and the last two) one cubic.",
            Self::ClampedConfused => "A clamped end leaves its end point along the given slope s_0 and arrives along s_1; natural and not-a-knot compute their end slopes from the points.",
            Self::ChordalCentripetal => "Chordal and centripetal knots both follow the distances between the points; centripetal takes their square root, so a long chord counts for less and the curve stays closer to the points there.",
            Self::UniformKnotsConfused => "Uniform knots give every interval the same length in u whatever the distance between its points; chordal and centripetal knots follow the distances.",
            Self::TensionTooLow => "This curve is tighter than that: its tangents are shorter, so its tension c is higher.",
            Self::TensionTooHigh => "This curve is looser than that: its tangents are longer, so its tension c is lower.",
            Self::LocalVersusC2 => "A local method (finite differences, cardinal) makes x″ jump at the knots; the natural family keeps x″ continuous.",
            Self::AverageVersusCardinal => "Finite differences take the plain average of the two secant slopes at full length; the cardinal slope weights each secant by the opposite interval and shortens it by (1 - c).",
            Self::AverageVersusCatmullRom => "Finite differences take the plain average of the two secant slopes; Catmull-Rom weights each secant by the opposite interval, and these knots are not evenly spaced.",
            Self::TensionShortensTangents => "On these evenly spaced knots finite differences make the Catmull-Rom curve; a cardinal spline with c > 0 shortens every tangent by (1 - c).",
        }
    }

    /// What to look at, in a sentence.
    pub fn hint(self) -> &'static str {
        match self {
            Self::EndsConfused => "Look at the first and the last interval: does the curve straighten out as it reaches the end point (natural), or keep bending (not-a-knot)?",
            Self::ClampedConfused => "Compare the curve's direction at P_0 and at the last point with the end slopes s_0 and s_1 given for clamped.",
            Self::ChordalCentripetal => "Look where a long chord meets a short one: chordal swings wider on the long side.",
            Self::UniformKnotsConfused => "Look at a short interval between long ones: on uniform knots the curve overshoots or loops there.",
            Self::TensionTooLow => "The tangents are (1 - c) times Catmull-Rom's: the higher c, the closer the curve stays to the polygon of the points.",
            Self::TensionTooHigh => "The tangents are (1 - c) times Catmull-Rom's: the lower c, the wider the curve swings around the points.",
            Self::LocalVersusC2 => "The Description gives x″ and y″ from both sides of each knot: a local method's jump there, a C² spline's agree.",
            Self::AverageVersusCardinal => "Look at the length of the tangents at the points, and at the direction of the curve where a short interval meets a long one.",
            Self::AverageVersusCatmullRom => "Look at the direction of the curve where a short interval meets a long one: Catmull-Rom weights the short side's secant by the long interval, finite differences take both alike.",
            Self::TensionShortensTangents => "Look at the length of the tangents at the points: the shorter they are, the higher c.",
        }
    }

    /// The confusion between `chosen` and `truth`, settings of the same points, if it is a known one;
    /// `evenly_spaced`: whether the drawn curve's knots are evenly spaced (every h_i the same), where
    /// finite differences are Catmull-Rom and only a tension tells them from a cardinal spline.
    pub fn between(chosen: &Options, truth: &Options, evenly_spaced: bool) -> Option<Self> {
        use Parametrization::{Centripetal, Chordal, Uniform};
        match (&chosen.parametrization, &truth.parametrization) {
            (Chordal, Centripetal { .. }) | (Centripetal { .. }, Chordal) => {
                return Some(Self::ChordalCentripetal)
            }
            (Uniform, Chordal | Centripetal { .. }) | (Chordal | Centripetal { .. }, Uniform) => {
                return Some(Self::UniformKnotsConfused)
            }
            _ => {}
        }
        let local =
            |method: &Method| matches!(method, Method::FiniteDifference | Method::Cardinal { .. });
        match (&chosen.method, &truth.method) {
            (Method::Natural, Method::NotAKnot) | (Method::NotAKnot, Method::Natural) => {
                Some(Self::EndsConfused)
            }
            (Method::Clamped { .. }, Method::Natural | Method::NotAKnot)
            | (Method::Natural | Method::NotAKnot, Method::Clamped { .. }) => {
                Some(Self::ClampedConfused)
            }
            (Method::Cardinal { tension: picked }, Method::Cardinal { tension })
                if picked < tension =>
            {
                Some(Self::TensionTooLow)
            }
            (Method::Cardinal { tension: picked }, Method::Cardinal { tension })
                if picked > tension =>
            {
                Some(Self::TensionTooHigh)
            }
            (Method::FiniteDifference, Method::Cardinal { tension })
            | (Method::Cardinal { tension }, Method::FiniteDifference) => {
                Some(match (evenly_spaced, *tension == 0.0) {
                    (true, _) => Self::TensionShortensTangents,
                    (false, true) => Self::AverageVersusCatmullRom,
                    (false, false) => Self::AverageVersusCardinal,
                })
            }
            (picked, made) if local(picked) != local(made) => Some(Self::LocalVersusC2),
            _ => None,
        }
    }
}

/// The grade of a choice.
#[derive(Clone, Debug, PartialEq)]
pub struct ChoiceGrade {
    /// The chosen setting makes the drawn curve.
    pub correct: bool,
    /// For a wrong choice, the confusion it shows, if it is a known one.
    pub slip: Option<CurveSlip>,
}

/// A curve drawn with one of a few settings, and the choices the student picks from.
#[derive(Clone, Debug, PartialEq)]
pub struct WhichCurve {
    points: Vec<DVec2>,
    question: Question,
    choices: Vec<Options>,
    drawn: usize,
    splines: Vec<Spline>,
}

impl WhichCurve {
    /// The exercise on `points` asking for `question`, its curve made by `choices[drawn]`.
    ///
    /// # Errors
    /// The errors of [`solve`] for any choice; [`ExerciseError::TargetOutOfRange`] if `drawn` is not
    /// the index of a choice (fewer than two choices are an exercise with nothing to pick:
    /// `TargetOutOfRange` too, with index 1).
    pub fn new(
        points: Vec<DVec2>,
        question: Question,
        choices: Vec<Options>,
        drawn: usize,
    ) -> Result<Self, ExerciseError> {
        if choices.len() < 2 {
            return Err(ExerciseError::TargetOutOfRange {
                index: 1,
                got: choices.len(),
            });
        }
        if drawn >= choices.len() {
            return Err(ExerciseError::TargetOutOfRange {
                index: drawn,
                got: choices.len(),
            });
        }
        let splines = choices
            .iter()
            .map(|options| solve(&points, options))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            points,
            question,
            choices,
            drawn,
            splines,
        })
    }

    /// The control points P_i.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// What the student picks.
    pub fn question(&self) -> Question {
        self.question
    }

    /// The settings offered, in the order shown.
    pub fn choices(&self) -> &[Options] {
        &self.choices
    }

    /// The setting that made the curve (what the page draws; a student never sees it by name).
    pub fn options(&self) -> &Options {
        &self.choices[self.drawn]
    }

    /// The index of that setting among the choices.
    pub fn drawn(&self) -> usize {
        self.drawn
    }

    /// The drawn curve.
    pub fn spline(&self) -> &Spline {
        &self.splines[self.drawn]
    }

    /// max(1, the largest |coordinate|): the scale of [`SAME_CURVE_TOLERANCE`] and
    /// [`MIN_VISIBLE_DIFFERENCE`].
    pub fn size(&self) -> f64 {
        self.points
            .iter()
            .map(|point| point.abs().max_element())
            .fold(1.0, f64::max)
    }

    /// How far the curve of choice `choice` strays from the drawn curve: the largest distance
    /// between the two at the same ū of the same interval (see [`curve_distance`]).
    pub fn distance(&self, choice: usize) -> Option<f64> {
        let spline = self.splines.get(choice)?;
        Some(curve_distance(spline, self.spline()))
    }

    /// Every choice whose curve is the drawn one (the drawn choice among them), in order.
    pub fn right_choices(&self) -> Vec<usize> {
        let tolerance = SAME_CURVE_TOLERANCE * self.size();
        (0..self.choices.len())
            .filter(|&choice| self.distance(choice).is_some_and(|d| d <= tolerance))
            .collect()
    }

    /// Whether the drawn curve's knots are evenly spaced: every h_i within [`SAME_CURVE_TOLERANCE`]
    /// of h_0, relative (uniform knots, or chordal knots of equally distant points).
    pub fn evenly_spaced(&self) -> bool {
        let knots = &self.spline().knots;
        let first = knots[1] - knots[0];
        knots
            .windows(2)
            .all(|pair| ((pair[1] - pair[0]) - first).abs() <= SAME_CURVE_TOLERANCE * first)
    }

    /// Grades choice `choice`: right when its curve is the drawn one ([`WhichCurve::right_choices`]);
    /// otherwise the confusion between it and the drawn setting, if known ([`CurveSlip::between`]).
    ///
    /// # Errors
    /// [`ExerciseError::TargetOutOfRange`] if `choice` is not the index of a choice.
    pub fn grade(&self, choice: usize) -> Result<ChoiceGrade, ExerciseError> {
        let Some(chosen) = self.choices.get(choice) else {
            return Err(ExerciseError::TargetOutOfRange {
                index: choice,
                got: self.choices.len(),
            });
        };
        let correct = self.right_choices().contains(&choice);
        let slip = if correct {
            None
        } else {
            CurveSlip::between(chosen, self.options(), self.evenly_spaced())
        };
        Ok(ChoiceGrade { correct, slip })
    }

    /// The exercise drawn from `seed`, the same on every machine (see [`crate::Exercise::from_seed`]
    /// for the random numbers and the friendly points). Each question is equally likely:
    /// - method: finite differences, Catmull-Rom, cardinal with c = 0.5 or natural, on uniform or
    ///   chordal knots, closed with odds 1 in 4;
    /// - end condition: natural, not-a-knot or clamped with integer end slopes in -3..=3 (not
    ///   zero), on an open curve, uniform or chordal knots;
    /// - tension: cardinal with c in {0, 0.25, 0.5, 0.75}, uniform or chordal knots, closed with
    ///   odds 1 in 4;
    /// - parametrization: uniform, chordal or centripetal (α = 1/2) knots, Catmull-Rom or natural,
    ///   open.
    ///
    /// The question is drawn first, and the drawn setting is any of the choices. A draw is kept
    /// when every choice solves, some choice is wrong, and every wrong one differs visibly
    /// ([`MIN_VISIBLE_DIFFERENCE`]); otherwise the next numbers of the same sequence are drawn for
    /// the same question.
    pub fn from_seed(seed: u64) -> Self {
        let mut random = SplitMix64::new(seed);
        let question = random.pick(&Question::ALL);
        loop {
            if let Some(exercise) = draw(&mut random, question) {
                return exercise;
            }
        }
    }
}

/// The largest distance between two curves of the same points at the same ū of the same interval,
/// ū = k / [`SAME_CURVE_SAMPLES`]; infinite if they have different numbers of intervals. Comparing
/// at the same ū rather than the same u makes two parametrizations whose knots are proportional
/// (evenly spaced points) the same curve, as they are.
pub fn curve_distance(a: &Spline, b: &Spline) -> f64 {
    if a.intervals.len() != b.intervals.len() {
        return f64::INFINITY;
    }
    a.intervals
        .iter()
        .zip(&b.intervals)
        .flat_map(|(a, b)| {
            (0..=SAME_CURVE_SAMPLES).map(move |k| {
                let ubar = k as f64 / SAME_CURVE_SAMPLES as f64;
                a.evaluate(ubar).value.distance(b.evaluate(ubar).value)
            })
        })
        .fold(0.0, f64::max)
}

/// One draw for `question` (see [`WhichCurve::from_seed`]), or `None` to draw again.
fn draw(random: &mut SplitMix64, question: Question) -> Option<WhichCurve> {
    let closed =
        matches!(question, Question::Method | Question::Tension) && random.one_in(CLOSED_ODDS);
    let count = random.pick(&[4, 5]);
    let points = friendly_points(random, count, closed);
    let knots = random.pick(&[Parametrization::Uniform, Parametrization::Chordal]);
    let with = |parametrization: &Parametrization, method: Method| Options {
        closed,
        parametrization: parametrization.clone(),
        method,
    };
    let choices: Vec<Options> = match question {
        Question::Method => [
            Method::FiniteDifference,
            Method::Cardinal { tension: 0.0 },
            Method::Cardinal {
                tension: CARDINAL_CHOICE_TENSION,
            },
            Method::Natural,
        ]
        .into_iter()
        .map(|method| with(&knots, method))
        .collect(),
        Question::EndCondition => {
            let mut slope = || loop {
                let slope = DVec2::new(
                    random.integer(END_SLOPE_LIMIT),
                    random.integer(END_SLOPE_LIMIT),
                );
                if slope != DVec2::ZERO {
                    return slope;
                }
            };
            let clamped = Method::Clamped {
                start: slope(),
                end: slope(),
            };
            [Method::Natural, Method::NotAKnot, clamped]
                .into_iter()
                .map(|method| with(&knots, method))
                .collect()
        }
        Question::Tension => TENSION_CHOICES
            .into_iter()
            .map(|tension| with(&knots, Method::Cardinal { tension }))
            .collect(),
        Question::Parametrization => {
            let method = random.pick(&[Method::Cardinal { tension: 0.0 }, Method::Natural]);
            [
                Parametrization::Uniform,
                Parametrization::Chordal,
                Parametrization::Centripetal { alpha: 0.5 },
            ]
            .iter()
            .map(|parametrization| with(parametrization, method.clone()))
            .collect()
        }
    };
    let drawn = random.below(choices.len());
    let exercise = WhichCurve::new(points, question, choices, drawn).ok()?;
    let (size, right) = (exercise.size(), exercise.right_choices());
    let visible = (0..exercise.choices.len())
        .filter(|choice| !right.contains(choice))
        .all(|choice| {
            exercise
                .distance(choice)
                .is_some_and(|d| d >= MIN_VISIBLE_DIFFERENCE * size)
        });
    (right.len() < exercise.choices.len() && visible).then_some(exercise)
}
