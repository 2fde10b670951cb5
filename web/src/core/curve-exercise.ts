/**
 * Exercise kinds 5 and 6 (crates/spline-exercises/src/which_curve.rs and make_it_so.rs), drawn by the
 * core from their seed like kinds 1 to 4 (./exercise.ts):
 * - "which one made this curve": the curve of one of a few settings is drawn; the student picks
 *   the setting; the core grades the pick by comparing the curves (two settings may make the same
 *   curve) and names the usual confusion;
 * - "make it so": the student moves the points or sets the tension until a stated property holds;
 *   the core checks it on the student's curve, with a stated tolerance, and says how far off it is.
 * The grades have the shape of ./exercise.ts's ExerciseGrade, so that the state, the page and the
 * course page treat every kind alike. Nothing is kept alive in wasm.
 */
import { english, type Message, type MessageKey, message } from '../messages';
import { BSPLINE_EXERCISE_KINDS, type BSplineExercise, type BSplineExerciseKind } from './bspline-exercise';
import { SplineError } from './error';
import type { Axis, CurveSlipCode, Exercise, ExerciseGrade, ExerciseKind } from './exercise';
import { callingCore, EXERCISE_KINDS, MAX_SEED } from './exercise';
import { readCurveSettings } from './input';
import { laterBindings } from './later-bindings';
import { toPairs } from './layout';
import type { Method, Parametrization, SplineInput, Vec2 } from './types';
import type { check_make_it_so as wasmCheckMakeItSo } from './wasm/spline_later_wasm.js';

/** The kinds whose answer is a curve rather than a number: kind 5 and kind 6. */
export type CurveExerciseKind = 'which-curve' | 'make-it-so';

/** Every kind of exercise: the four that ask for a value (./exercise.ts), then these two, then the B-spline ones (./bspline-exercise.ts). */
export type AnyExerciseKind = ExerciseKind | CurveExerciseKind | BSplineExerciseKind;

/** Every kind, in the order of the issues' lists. */
export const ALL_EXERCISE_KINDS: readonly AnyExerciseKind[] = [...EXERCISE_KINDS, 'which-curve', 'make-it-so', ...BSPLINE_EXERCISE_KINDS];

/** Whether `kind` is one of the two curve kinds. */
export function isCurveKind(kind: AnyExerciseKind): kind is CurveExerciseKind {
  return kind === 'which-curve' || kind === 'make-it-so';
}

/** An exercise of any kind in two numbers (and, for kinds 1 to 4, the instructor's target: ExerciseSpec's `at`). */
export interface AnyExerciseSpec {
  readonly kind: AnyExerciseKind;
  readonly seed: number;
  readonly at?: number | null;
  /** Kinds 1, 3 and 4: a shared curve (./exercise.ts's ExerciseSpec `sharedCurve`). */
  readonly sharedCurve?: number | null;
}

/** A curve as solve() takes it, with its points as pairs. */
export type ExerciseCurve = SplineInput & { readonly points: readonly Vec2[] };

/** What a "which one made this curve" exercise asks to pick (Question::code). */
export type CurveQuestion = 'method' | 'end-condition' | 'tension' | 'parametrization';

/** One setting the student may pick: the curve's settings that the question is about. */
export interface CurveChoice {
  readonly method: Method;
  readonly tension: number | null;
  readonly endSlopes: readonly [Vec2, Vec2] | null;
  readonly parametrization: Parametrization;
  readonly alpha: number | null;
}

/** Kind 5 as the page shows it. */
export interface WhichCurveExercise {
  readonly kind: 'which-curve';
  readonly seed: number;
  /** The drawn curve: the page draws it and never names its settings. */
  readonly curve: ExerciseCurve;
  readonly question: CurveQuestion;
  readonly choices: readonly CurveChoice[];
}

/** What a "make it so" exercise asks (Goal::code in make_it_so.rs). */
export type Goal =
  | { readonly type: 'pass-through'; readonly target: Vec2 }
  | { readonly type: 'tangent-along'; readonly knot: number; readonly direction: Vec2 }
  | { readonly type: 'no-overshoot'; readonly interval: number; readonly axis: Axis }
  | { readonly type: 'second-derivative-continuous'; readonly knot: number; readonly axis: Axis };

/** What the student may change in a "make it so" exercise: move the points, or set the tension. */
export type EditableSetting = 'points' | 'tension';

/** Kind 6 as the page shows it. */
export interface MakeItSoExercise {
  readonly kind: 'make-it-so';
  readonly seed: number;
  /** The curve at the start. */
  readonly curve: ExerciseCurve;
  readonly goal: Goal;
  readonly editable: EditableSetting;
  /** How far off the goal may be, in the unit of its sentence (distance, degrees, jump). */
  readonly tolerance: number;
}

/** The student's curve as a "make it so" exercise checks it: the points and the tension. */
export interface StudentCurve {
  readonly points: readonly Vec2[];
  readonly tension: number;
}

/** An exercise of either curve kind. */
export type CurveExercise = WhichCurveExercise | MakeItSoExercise;

/** An exercise of any kind, as the student sees it. */
export type AnyExercise = Exercise | CurveExercise | BSplineExercise;

/** The seed checked (a whole number from 0 to MAX_SEED); throws an 'invalid-input' SplineError otherwise. */
function checkedSeed(seed: number): number {
  if (!Number.isInteger(seed) || seed < 0 || seed > MAX_SEED) {
    throw new SplineError('invalid-input', message('exercise.badSeed', { max: String(MAX_SEED) }));
  }
  return seed;
}

/** The "which one made this curve" exercise of `seed`. */
export function makeWhichCurve(seed: number): WhichCurveExercise {
  const prompt = laterBindings().which_curve_prompt(checkedSeed(seed));
  try {
    const choices = Array.from({ length: prompt.choice_count() }, (_, index): CurveChoice => {
      const settings = prompt.choice(index);
      if (settings === undefined) throw new Error(`the wasm core lists no choice ${index}`);
      const { method = 'natural', parametrization = 'uniform', tension, alpha, endSlopes } = readCurveSettings(settings);
      return { method, tension: tension ?? null, endSlopes: endSlopes ?? null, parametrization, alpha: alpha ?? null };
    });
    const drawn = choices[prompt.drawn()];
    if (drawn === undefined) throw new Error('the wasm core drew a choice it does not list');
    const curve = { points: toPairs(prompt.points()), closed: prompt.closed(), ...choiceInput(drawn) };
    return { kind: 'which-curve', seed, curve, question: prompt.question() as CurveQuestion, choices };
  } finally {
    prompt.free();
  }
}

/** Kind 5 or 6 of a seed as the student sees it. */
export function curveExercise(spec: { readonly kind: CurveExerciseKind; readonly seed: number }): CurveExercise {
  return spec.kind === 'which-curve' ? makeWhichCurve(spec.seed) : makeMakeItSo(spec.seed);
}

/** A choice's settings as solve() takes them. */
export function choiceInput(choice: CurveChoice): Omit<SplineInput, 'points'> {
  return {
    method: choice.method,
    parametrization: choice.parametrization,
    ...(choice.tension === null ? {} : { tension: choice.tension }),
    ...(choice.alpha === null ? {} : { alpha: choice.alpha }),
    ...(choice.endSlopes === null ? {} : { endSlopes: choice.endSlopes }),
  };
}

/** Every choice that makes the drawn curve (the drawn one among them): for the answer key only. */
export function whichCurveAnswer(seed: number): number[] {
  const prompt = laterBindings().which_curve_prompt(checkedSeed(seed));
  try {
    return Array.from(prompt.right_choices());
  } finally {
    prompt.free();
  }
}

/** Grades pick `choice` (an index of the exercise's choices); no pick (null) is no attempt. */
export function gradeWhichCurve(seed: number, choice: number | null): ExerciseGrade {
  if (choice === null) return graded({ attempted: false, correct: false, slip: null }, message('exercise.noChoice'), null);
  const grade = callingCore(() => laterBindings().grade_which_curve(checkedSeed(seed), choice));
  try {
    if (grade.correct()) return graded({ attempted: true, correct: true, slip: null }, message('exercise.right'), null);
    const code = grade.slip() as CurveSlipCode | undefined;
    if (code === undefined)
      return graded(
        { attempted: true, correct: false, slip: null },
        message('exercise.notThisCurve'),
        message('exercise.hint.compareCurves'),
      );
    const slip = {
      code,
      message: grade.slip_template() ?? '',
      hint: grade.slip_hint() ?? '',
      reason: message(`exercise.slip.${code}` as MessageKey),
      hintReason: message(`exercise.slipHint.${code}` as MessageKey),
    };
    return graded({ attempted: true, correct: false, slip }, slip.reason, slip.hintReason);
  } finally {
    grade.free();
  }
}

/** The "make it so" exercise of `seed`. */
export function makeMakeItSo(seed: number): MakeItSoExercise {
  const prompt = laterBindings().make_it_so_prompt(checkedSeed(seed));
  try {
    const curve = { points: toPairs(prompt.points()), ...readCurveSettings(prompt.curve()) };
    const goal = readGoal(prompt.goal(), prompt.goal_index(), prompt.goal_axis(), toPairs(prompt.goal_vector())[0]);
    return { kind: 'make-it-so', seed, curve, goal, editable: prompt.editable() as EditableSetting, tolerance: prompt.tolerance() };
  } finally {
    prompt.free();
  }
}

/** A curve that meets the goal of the exercise of `seed`: for the answer key only. */
export function makeItSoAnswer(seed: number): StudentCurve {
  const prompt = laterBindings().make_it_so_prompt(checkedSeed(seed));
  try {
    return { points: toPairs(prompt.solution_points()), tension: prompt.solution_tension() ?? 0 };
  } finally {
    prompt.free();
  }
}

/**
 * Checks the student's curve against the goal of the exercise of `seed`: met when it is within the
 * goal's tolerance, and the sentence says how far off it is. A curve that cannot be solved (e.g.
 * a point added) is no attempt, with the core's sentence.
 */
export function checkMakeItSo(exercise: MakeItSoExercise, curve: StudentCurve): ExerciseGrade {
  const points = Float64Array.from(curve.points.flat());
  let check: ReturnType<typeof wasmCheckMakeItSo>;
  try {
    check = callingCore(() => laterBindings().check_make_it_so(checkedSeed(exercise.seed), points, curve.tension));
  } catch (cause) {
    if (!(cause instanceof SplineError) || cause.reason === null || cause.code === 'invalid-input') throw cause;
    return graded({ attempted: false, correct: false, slip: null }, cause.reason, null);
  }
  try {
    const met = check.met();
    const values = { ...goalValues(exercise.goal), off: shown(check.off()), tolerance: shown(check.tolerance()) };
    const key = `exercise.goal.${exercise.goal.type}.${met ? 'met' : 'off'}` as MessageKey;
    return graded(
      { attempted: true, correct: met, slip: null },
      message(key, values),
      met ? null : message(GOAL_HINTS[exercise.goal.type], values),
    );
  } finally {
    check.free();
  }
}

/** Each goal's hint. */
const GOAL_HINTS: Readonly<Record<Goal['type'], MessageKey>> = {
  'pass-through': 'exercise.goal.pass-through.hint',
  'tangent-along': 'exercise.goal.tangent-along.hint',
  'no-overshoot': 'exercise.goal.no-overshoot.hint',
  'second-derivative-continuous': 'exercise.goal.second-derivative-continuous.hint',
};

/** The placeholders a goal's sentences take: its knot and neighbours, interval, coordinate, target or direction. */
export function goalValues(goal: Goal): Record<string, string | number | Message> {
  switch (goal.type) {
    case 'pass-through':
      return { target: pair(goal.target) };
    case 'tangent-along':
      return { knot: String(goal.knot), before: String(goal.knot - 1), after: String(goal.knot + 1), direction: pair(goal.direction) };
    case 'no-overshoot':
      return { interval: goal.interval, next: String(goal.interval + 1), axis: goal.axis };
    case 'second-derivative-continuous':
      return { knot: String(goal.knot), before: String(goal.knot - 1), after: String(goal.knot + 1), axis: goal.axis };
  }
}

/** A vector in a sentence: "(1, 0.5)", its numbers written for the language. */
function pair([x, y]: Vec2): Message {
  return message('format.pair', { x, y });
}

/** A measure as a sentence shows it: two significant digits (0.43, 12, 0.0071). */
function shown(value: number): number {
  return Number(value.toPrecision(2));
}

/** A grade with its sentence and hint, in English and as messages (the shape of ExerciseGrade). */
function graded(
  grade: { attempted: boolean; correct: boolean; slip: ExerciseGrade['slip'] },
  reason: Message,
  hintReason: Message | null,
): ExerciseGrade {
  return {
    ...grade,
    entries: grade.attempted ? [grade.correct] : [],
    message: english.say(reason),
    hint: hintReason === null ? null : english.say(hintReason),
    reason,
    hintReason,
  };
}

function readGoal(type: string, index: number | undefined, axis: string | undefined, vector: Vec2 | undefined): Goal {
  const at = index ?? 0;
  const coordinate: Axis = axis === 'y' ? 'y' : 'x';
  switch (type) {
    case 'pass-through':
      return { type, target: vector ?? [0, 0] };
    case 'tangent-along':
      return { type, knot: at, direction: vector ?? [1, 0] };
    case 'no-overshoot':
      return { type, interval: at, axis: coordinate };
    case 'second-derivative-continuous':
      return { type, knot: at, axis: coordinate };
    default:
      throw new Error(`the wasm core returned an unknown goal ${type}`);
  }
}
