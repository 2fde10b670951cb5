/**
 * The B-spline exercises (crates/spline-exercises/src/bspline.rs), drawn by the core from their kind
 * and seed like the others (./exercise.ts): a basis function's value N_{i,p}(u) by Cox–de Boor,
 * one combination of de Boor's algorithm (α and d_j^r, three numbers), and a weight's effect (a
 * coordinate of C(u) once w_i takes a new value). They are served by the second wasm module, like
 * every exercise; their grades have the shape of ./exercise.ts's ExerciseGrade. Nothing is kept
 * alive in wasm.
 */
import { type Message, type MessageKey, message } from '../messages';
import { SplineError } from './error';
import {
  type AnswerInput,
  type Axis,
  type BSplineSlipCode,
  callingCore,
  type ExerciseGrade,
  graded,
  listed,
  MAX_SEED,
  readLabelledAnswer,
  slipOf,
} from './exercise';
import { laterBindings } from './later-bindings';
import { toPairs } from './layout';
import type { Vec2 } from './types';
import type { BSplineExerciseKindCode } from './wasm/spline_later_wasm.js';

/** What a B-spline exercise asks for. */
export type BSplineExerciseKind = 'basis-value' | 'de-boor-step' | 'weight-effect';

const KIND_CODES: Readonly<Record<BSplineExerciseKind, keyof typeof BSplineExerciseKindCode>> = {
  'basis-value': 'BasisValue',
  'de-boor-step': 'DeBoorStep',
  'weight-effect': 'WeightEffect',
};

/** The B-spline kinds, in the core's order. */
export const BSPLINE_EXERCISE_KINDS = Object.keys(KIND_CODES) as readonly BSplineExerciseKind[];

/** Whether `kind` is one of the B-spline kinds. */
export function isBSplineKind(kind: string): kind is BSplineExerciseKind {
  return Object.hasOwn(KIND_CODES, kind);
}

/** The value asked, at the exercise's u (see BSplineTarget in bspline.rs). */
export type BSplineTarget =
  | { readonly type: 'basis-value'; readonly index: number }
  /** `span`: k of u, so that j runs over k - p + r .. k. */
  | { readonly type: 'de-boor-step'; readonly level: number; readonly index: number; readonly span: number }
  | { readonly type: 'weight-effect'; readonly index: number; readonly weight: number; readonly axis: Axis };

/** What a given number is: a knot u_i, a point d_j^r of de Boor's algorithm (one coordinate), a basis value N_{j,p}(u), a weight. */
export type BSplineGivenQuantity = 'knot' | 'de-boor-point' | 'basis' | 'weight';

/** A number the student is given besides the curve (never the answer). */
export interface BSplineGiven {
  readonly quantity: BSplineGivenQuantity;
  readonly index: number;
  /** The level r of a de Boor point. */
  readonly level: number | null;
  readonly axis: Axis | null;
  readonly value: number;
}

/** The curve of a B-spline exercise, as the B-spline core takes it (custom knots). */
export interface BSplineExerciseCurve {
  readonly degree: number;
  readonly knots: readonly number[];
  readonly control: readonly Vec2[];
  readonly weights: readonly number[];
}

/** A B-spline exercise as the student sees it. */
export interface BSplineExercise {
  readonly kind: BSplineExerciseKind;
  readonly seed: number;
  readonly bspline: BSplineExerciseCurve;
  /** u. */
  readonly parameter: number;
  /** The span k of u. */
  readonly span: number;
  readonly target: BSplineTarget;
  readonly givens: readonly BSplineGiven[];
  /** 1, or 3 for a de Boor step (α, x, y). */
  readonly answerCount: number;
}

/** A B-spline exercise in two numbers. */
export interface BSplineExerciseSpec {
  readonly kind: BSplineExerciseKind;
  readonly seed: number;
}

/** The labels of a de Boor step's three numbers, as its fields read them. */
export const DE_BOOR_ENTRY_LABELS: readonly MessageKey[] = [
  'exercise.deBoorEntry.alpha',
  'exercise.deBoorEntry.x',
  'exercise.deBoorEntry.y',
];

/** The labels of the answer's numbers of `target` (none for one number). */
export function answerLabels(target: BSplineTarget): Message[] {
  if (target.type !== 'de-boor-step') return [];
  const values = { level: String(target.level), index: String(target.index) };
  return DE_BOOR_ENTRY_LABELS.map((key) => message(key, values));
}

/** The spec checked; throws an 'invalid-input' SplineError otherwise. */
function kindCode(spec: BSplineExerciseSpec): BSplineExerciseKindCode {
  if (typeof spec.kind !== 'string' || !isBSplineKind(spec.kind)) {
    throw new SplineError('invalid-input', message('exercise.unknownKind', { known: BSPLINE_EXERCISE_KINDS.join(', ') }));
  }
  if (!Number.isInteger(spec.seed) || spec.seed < 0 || spec.seed > MAX_SEED) {
    throw new SplineError('invalid-input', message('exercise.badSeed', { max: String(MAX_SEED) }));
  }
  return laterBindings().BSplineExerciseKindCode[KIND_CODES[spec.kind]];
}

function axisOrNull(axis: string | undefined): Axis | null {
  return axis === 'x' || axis === 'y' ? axis : null;
}

/** The B-spline exercise of `spec` as the student sees it. */
export function makeBSplineExercise(spec: BSplineExerciseSpec): BSplineExercise {
  const code = kindCode(spec);
  const prompt = laterBindings().bspline_exercise_prompt(code, spec.seed);
  try {
    const [quantities, indices, levels, axes, values] = [
      prompt.given_quantities(),
      prompt.given_indices(),
      prompt.given_levels(),
      prompt.given_axes(),
      prompt.given_values(),
    ];
    const givens = quantities.map(
      (quantity, i): BSplineGiven => ({
        quantity: quantity as BSplineGivenQuantity,
        index: indices[i] ?? 0,
        level: (levels[i] ?? 0xffff_ffff) === 0xffff_ffff ? null : (levels[i] ?? null),
        axis: axisOrNull(axes[i]),
        value: values[i] ?? Number.NaN,
      }),
    );
    const index = prompt.target_index();
    const type = prompt.target() as BSplineExerciseKind;
    const target: BSplineTarget =
      type === 'basis-value'
        ? { type, index }
        : type === 'de-boor-step'
          ? { type, index, level: prompt.target_level() ?? 1, span: prompt.span() }
          : { type, index, weight: prompt.target_weight() ?? 1, axis: axisOrNull(prompt.target_axis()) ?? 'x' };
    return {
      kind: spec.kind,
      seed: spec.seed,
      bspline: {
        degree: prompt.degree(),
        knots: Array.from(prompt.knots()),
        control: toPairs(prompt.control()),
        weights: Array.from(prompt.weights()),
      },
      parameter: prompt.parameter(),
      span: prompt.span(),
      target,
      givens,
      answerCount: prompt.answer_count(),
    };
  } finally {
    prompt.free();
  }
}

/** The right value(s): for the answer key only. */
export function bsplineExerciseAnswer(spec: BSplineExerciseSpec): number[] {
  return Array.from(laterBindings().bspline_exercise_answer(kindCode(spec), spec.seed));
}

/** The slips the core recognises, in the order grading tries them, with their values. */
export function bsplineExerciseSlips(spec: BSplineExerciseSpec): { readonly code: BSplineSlipCode; readonly values: number[] }[] {
  const slips = laterBindings().bspline_exercise_slips(kindCode(spec), spec.seed);
  try {
    const codes = slips.codes() as BSplineSlipCode[];
    const values = slips.values();
    const count = codes.length === 0 ? 0 : values.length / codes.length;
    return codes.map((code, i) => ({ code, values: Array.from(values.subarray(count * i, count * (i + 1))) }));
  } finally {
    slips.free();
  }
}

/** Each kind's formula, the hint of a wrong answer that shows no known slip. */
const FORMULAS: Readonly<Record<BSplineExerciseKind, MessageKey>> = {
  'basis-value': 'exercise.formula.basis',
  'de-boor-step': 'exercise.formula.deBoor',
  'weight-effect': 'exercise.formula.rational',
};

/**
 * Grades `answer` (one text per number, one text, or the numbers; read as ./exercise.ts reads
 * them): right when every number agrees with the core's to the digits it shows, otherwise the
 * slip it shows, if any. An answer that cannot be read is no attempt.
 */
export function gradeBSplineExercise(spec: BSplineExerciseSpec, answer: AnswerInput): ExerciseGrade {
  const code = kindCode(spec);
  const exercise = makeBSplineExercise(spec);
  const labels = answerLabels(exercise.target);
  const read = readLabelledAnswer(answer, exercise.answerCount, labels);
  if (!Array.isArray(read)) return graded({ attempted: false, correct: false, entries: [], slip: null }, read as Message, null);
  const grade = callingCore(() =>
    laterBindings().grade_bspline_exercise(
      code,
      spec.seed,
      Float64Array.from(read, (number) => number.value),
      Uint32Array.from(read, (number) => number.digits),
    ),
  );
  try {
    const entries = Array.from(grade.entries(), (entry) => entry === 1);
    if (grade.correct()) return graded({ attempted: true, correct: true, entries, slip: null }, message('exercise.right'), null);
    const slip = slipOf(grade.slip() as BSplineSlipCode | undefined, grade.slip_template() ?? '', grade.slip_hint() ?? '');
    const wrong = labels.filter((_, i) => entries[i] === false);
    const reason =
      slip?.reason ??
      (entries.length <= 1 || wrong.length === 0
        ? message('exercise.notRight')
        : message(wrong.length === 1 ? 'exercise.offOne' : 'exercise.offMany', { wrong: listed(wrong) }));
    return graded({ attempted: true, correct: false, entries, slip }, reason, slip?.hintReason ?? message(FORMULAS[exercise.kind]));
  } finally {
    grade.free();
  }
}
