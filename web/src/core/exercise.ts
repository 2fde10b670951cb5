/**
 * Exercises the tool checks (crates/spline-exercises/src/exercise.rs): an exercise is drawn by the core
 * from its kind and seed; the student computes one value of its curve; the core grades the answer
 * to the digits it shows and names the usual slip. This module reads the answer text, words the
 * feedback and keeps nothing alive in wasm: every call draws the exercise again from its spec.
 *
 * How an answer is read (readAnswer):
 * - one text per number (an array of texts, e.g. the four fields of a row, or one text for a
 *   one-number exercise): leading and trailing spaces are ignored, "−" is a minus, and a single
 *   comma with no point is a decimal comma ("1,5" is 1.5), since such a field holds one number;
 * - one text for a row's four numbers: the numbers are separated by spaces, commas or semicolons,
 *   so there the decimal separator is the point only;
 * - numbers: taken as they are, with the significant digits of their shortest form.
 * An empty field, a text that is not a number, a number beyond f64 (1e400) or one too small to tell
 * from 0 (1e-400), and the wrong count of numbers give one sentence and count as no attempt.
 */
import { english, type Message, type MessageKey, message } from '../messages';
import { fromWasmError, SplineError } from './error';
import { readCurveSettings } from './input';
import { laterBindings } from './later-bindings';
import { toPairs } from './layout';
import { echo } from './limits';
import type { SplineInput, Vec2 } from './types';
import type { ExerciseKindCode } from './wasm/spline_later_wasm.js';

/** What an exercise asks for; a 'slope' exercise asks for a slope m_i or a chordal or centripetal knot u_i. */
export type ExerciseKind = 'coefficient' | 'slope' | 'system-row' | 'thomas-step';

/** Each kind and the name of its code across the wasm boundary (the second module's ExerciseKindCode). */
const KIND_CODES: Readonly<Record<ExerciseKind, keyof typeof ExerciseKindCode>> = {
  coefficient: 'Coefficient',
  slope: 'Slope',
  'system-row': 'SystemRow',
  'thomas-step': 'ThomasStep',
};

/** The kinds, in the core's order. */
export const EXERCISE_KINDS = Object.keys(KIND_CODES) as readonly ExerciseKind[];

/** The largest seed: seeds are whole numbers from 0 to 2³² - 1. */
export const MAX_SEED = 0xffff_ffff;

/** An exercise in two numbers: the same spec gives the same exercise on every machine. */
export interface ExerciseSpec {
  readonly kind: ExerciseKind;
  readonly seed: number;
  /**
   * The instructor's interval, knot or row in place of the one the seed draws (the same curve and
   * the same value asked there); absent or null: the seed's. One the curve lacks is refused.
   */
  readonly at?: number | null;
  /**
   * A shared curve: the seed of the curve the system-row exercise of that seed has (open, C2), on
   * which this exercise's target is drawn from its own seed (an assignment's coefficient, system
   * row and Thomas step of one spline); absent or null: the seed's own curve. A slope is refused.
   */
  readonly sharedCurve?: number | null;
}

/** A coordinate: every formula acts on x and y separately. */
export type Axis = 'x' | 'y';

/** A value of the Thomas algorithm: w_i, c′_i, d′_i (forward sweep) or x′_i (back substitution). */
export type ThomasQuantity = 'pivot' | 'upper-prime' | 'rhs-prime' | 'solution';

/** The value an exercise asks for (see Target in exercise.rs for the formulas). */
export type ExerciseTarget =
  | { readonly type: 'coefficient'; readonly interval: number; readonly power: number; readonly axis: Axis }
  | { readonly type: 'slope'; readonly knot: number; readonly axis: Axis }
  | { readonly type: 'knot'; readonly index: number }
  | { readonly type: 'system-row'; readonly row: number; readonly axis: Axis }
  /** `axis` is null for w_i and c′_i, which x and y share. */
  | { readonly type: 'thomas-step'; readonly quantity: ThomasQuantity; readonly row: number; readonly axis: Axis | null };

/** What a given number is: a knot, a slope, a system entry a_i, b_i, c_i, d_i, or a Thomas value c′_i, d′_i, x′_i. */
export type GivenQuantity = 'knot' | 'slope' | 'lower' | 'diagonal' | 'upper' | 'rhs' | 'upper-prime' | 'rhs-prime' | 'solution';

/** The symbol of each given quantity, as the course writes it: u_i, m_i, a_i, b_i, c_i, d_i, c′_i, d′_i, x′_i. */
export const GIVEN_SYMBOLS: Readonly<Record<GivenQuantity, string>> = {
  knot: 'u',
  slope: 'm',
  lower: 'a',
  diagonal: 'b',
  upper: 'c',
  rhs: 'd',
  'upper-prime': 'c′',
  'rhs-prime': 'd′',
  solution: 'x′',
};

/** A number the student is given besides the curve (never the answer); show it to at least 6 significant digits. */
export interface Given {
  readonly quantity: GivenQuantity;
  readonly index: number;
  readonly axis: Axis | null;
  readonly value: number;
}

/** What the student sees of an exercise: the curve, the target and the givens. */
export interface Exercise extends ExerciseSpec {
  /** The curve, as solve() takes it: points as pairs, and every setting written out. */
  readonly curve: SplineInput & { readonly points: readonly Vec2[] };
  readonly target: ExerciseTarget;
  readonly givens: readonly Given[];
  /** 1, or 4 for a row (lower_i, diagonal_i, upper_i, d_i). */
  readonly answerCount: number;
}

/** The slips the core names, by their stable codes (Slip::code in exercise.rs; docs/SLIPS.md gives each one's formula). */
export type SlipCode =
  | BSplineSlipCode
  | 'swapped-a2-a3'
  | 'difference-reversed'
  | 'knot-gaps-left-out'
  | 'swapped-a2-a3-sign-flipped'
  | 'tension-factor-left-out'
  | 'plain-average'
  | 'same-interval-average'
  | 'opposite-interval-average'
  | 'finite-difference-slope'
  | 'average-not-divided'
  | 'uniform-knots'
  | 'chordal-for-centripetal'
  | 'centripetal-for-chordal'
  | 'distance-not-rooted'
  | 'step-not-summed'
  | 'natural-end-row'
  | 'gaps-swapped'
  | 'lower-upper-swapped'
  | 'factor-three-left-out'
  | 'gaps-swapped-sign-flipped'
  | 'diagonal-instead-of-pivot'
  | 'division-left-out'
  | 'sign-flipped'
  | 'off-by-one';

/** The slips the core names in the B-spline exercises (BSplineSlip::code in bspline.rs; see ./bspline-exercise.ts). */
export type BSplineSlipCode =
  | 'degree-below'
  | 'left-term-only'
  | 'right-term-only'
  | 'neighbour-basis'
  | 'alpha-complement'
  | 'points-swapped'
  | 'level-left-out'
  | 'denominator-left-out'
  | 'weight-unchanged'
  | 'neighbour-weight';

/** The confusions the core names in a wrong pick of kind 5 (CurveSlip::code in which_curve.rs; see ./curve-exercise.ts). */
export type CurveSlipCode =
  | 'ends-confused'
  | 'clamped-confused'
  | 'chordal-centripetal'
  | 'uniform-knots-confused'
  | 'tension-too-low'
  | 'tension-too-high'
  | 'local-versus-c2'
  | 'average-versus-cardinal'
  | 'average-versus-catmull-rom'
  | 'tension-shortens-tangents';

/** A slip the answer shows: what the student did and what to look at next. */
export interface Slip {
  readonly code: SlipCode | CurveSlipCode;
  readonly message: string;
  readonly hint: string;
  /** `message` and `hint` as messages of the catalogue, for the page to say in the student's language. */
  readonly reason: Message;
  readonly hintReason: Message;
}

/** A slip the core recognises in an exercise and the value(s) it gives: an answer key's usual wrong answers. */
export interface SlipValues {
  readonly code: SlipCode;
  readonly values: readonly number[];
}

/** What grading says. */
export interface ExerciseGrade {
  /** False when the answer could not be read (empty, not a number, the wrong count): it counts as no attempt. */
  readonly attempted: boolean;
  readonly correct: boolean;
  /** Whether each number is right, in order (empty when not attempted). */
  readonly entries: readonly boolean[];
  readonly slip: Slip | null;
  /** The sentence for the student. */
  readonly message: string;
  /** What to look at next; null when the answer is right. */
  readonly hint: string | null;
  /** `message` and `hint` as messages of the catalogue (they are their English), for the page to say in the student's language. */
  readonly reason: Message;
  readonly hintReason: Message | null;
}

/** An answer: one text per number, one text for all of them, or the numbers. */
export type AnswerInput = string | readonly string[] | readonly number[];

/** One number of an answer and the significant digits it was written with. */
export interface AnswerNumber {
  readonly value: number;
  readonly digits: number;
}

/**
 * The labels of a row answer's numbers, in order, as its fields read them ("lower_{1}", shown
 * lower₁; in French "inférieur_{1}"): the sentences about an answer name its numbers so.
 */
export const ROW_ENTRY_LABELS: readonly MessageKey[] = [
  'exercise.rowEntry.lower',
  'exercise.rowEntry.diagonal',
  'exercise.rowEntry.upper',
  'exercise.rowEntry.rhs',
];

/** The label of number `index` of a row answer of row `row` (the index i where the row is not known). */
function rowEntryLabel(index: number, row: number | null): Message | undefined {
  const key = ROW_ENTRY_LABELS[index];
  return key === undefined ? undefined : message(key, { row: row === null ? 'i' : String(row) });
}

/** "a", "a and b", "a, b and c" of the labels, in the language the message is said in. */
export function listed(items: readonly Message[]): Message | string {
  const [first, ...rest] = items;
  if (first === undefined) return '';
  return rest.reduce<Message>(
    (list, item, i) => message(i === rest.length - 1 ? 'exercise.list.last' : 'exercise.list.next', { first: list, next: item }),
    first,
  );
}

/** A number as a field may hold it: sign, digits with at most one point, an optional exponent. */
const NUMBER_SYNTAX = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
/** What separates the numbers of a row written in one text. */
const ROW_SEPARATORS = /[\s,;]+/;

/** The instructor's target across the boundary: a whole number, or undefined for the seed's own. */
function namedIndex(spec: ExerciseSpec): number | undefined {
  const { at } = spec;
  if (at === undefined || at === null) return undefined;
  if (!Number.isInteger(at) || at < 0 || at > MAX_SEED) {
    throw new SplineError('invalid-input', message('exercise.badTarget', { max: String(MAX_SEED) }));
  }
  return at;
}

/** A wasm call of the exercises, its refusal (a target the curve lacks, say) rethrown as a SplineError with the core's sentence. */
export function callingCore<T>(call: () => T): T {
  try {
    return call();
  } catch (cause) {
    throw cause instanceof laterBindings().SolveError ? fromWasmError(cause) : cause;
  }
}

/** The shared curve's seed across the boundary, or undefined for the seed's own curve. */
function sharedCurve(spec: ExerciseSpec): number | undefined {
  const curve = spec.sharedCurve;
  if (curve === undefined || curve === null) return undefined;
  if (!Number.isInteger(curve) || curve < 0 || curve > MAX_SEED) {
    throw new SplineError('invalid-input', message('exercise.badSeed', { max: String(MAX_SEED) }));
  }
  return curve;
}

/** The spec checked: a known kind and a whole seed from 0 to MAX_SEED; throws an 'invalid-input' SplineError otherwise. */
function kindCode(spec: ExerciseSpec): ExerciseKindCode {
  const { kind, seed } = spec;
  if (typeof kind !== 'string' || !Object.hasOwn(KIND_CODES, kind)) {
    throw new SplineError('invalid-input', message('exercise.unknownKind', { known: EXERCISE_KINDS.join(', ') }));
  }
  if (!Number.isInteger(seed) || seed < 0 || seed > MAX_SEED) {
    throw new SplineError('invalid-input', message('exercise.badSeed', { max: String(MAX_SEED) }));
  }
  return laterBindings().ExerciseKindCode[KIND_CODES[kind]];
}

/** The exercise of `spec` as the student sees it; a target its curve lacks throws the core's 'target-out-of-range' SplineError. */
export function makeExercise(spec: ExerciseSpec): Exercise {
  const code = kindCode(spec);
  const prompt = callingCore(() => laterBindings().exercise_prompt(code, spec.seed, namedIndex(spec), sharedCurve(spec)));
  try {
    const curve = { points: toPairs(prompt.points()), ...readCurveSettings(prompt.curve()) };
    const [quantities, indices, axes, values] = [
      prompt.given_quantities(),
      prompt.given_indices(),
      prompt.given_axes(),
      prompt.given_values(),
    ];
    const givens = quantities.map(
      (quantity, i): Given => ({
        quantity: quantity as GivenQuantity,
        index: indices[i] ?? 0,
        axis: axisOrNull(axes[i] ?? ''),
        value: values[i] ?? Number.NaN,
      }),
    );
    const target = readTarget(
      prompt.target(),
      prompt.target_index(),
      prompt.target_power(),
      prompt.target_axis(),
      prompt.target_quantity(),
    );
    const at = namedIndex(spec);
    const shared = sharedCurve(spec);
    return {
      kind: spec.kind,
      seed: spec.seed,
      ...(at === undefined ? {} : { at }),
      ...(shared === undefined ? {} : { sharedCurve: shared }),
      curve,
      target,
      givens,
      answerCount: prompt.answer_count(),
    };
  } finally {
    prompt.free();
  }
}

/** The right value(s) of the exercise of `spec`: for the answer key only. */
export function exerciseAnswer(spec: ExerciseSpec): number[] {
  const code = kindCode(spec);
  return Array.from(callingCore(() => laterBindings().exercise_answer(code, spec.seed, namedIndex(spec), sharedCurve(spec))));
}

/** The slips the core recognises in the exercise of `spec`, in the order grading tries them, with their values. */
export function exerciseSlips(spec: ExerciseSpec): SlipValues[] {
  const code = kindCode(spec);
  const slips = callingCore(() => laterBindings().exercise_slips(code, spec.seed, namedIndex(spec), sharedCurve(spec)));
  try {
    const codes = slips.codes() as SlipCode[];
    const values = slips.values();
    const count = codes.length === 0 ? 0 : values.length / codes.length;
    return codes.map((code, i) => ({ code, values: Array.from(values.subarray(count * i, count * (i + 1))) }));
  } finally {
    slips.free();
  }
}

/**
 * Grades `answer` to the exercise of `spec` (an Exercise is a spec): right when every number
 * agrees with the core's value to the digits it shows (at least 3; see agrees_to_shown_digits in
 * exercise.rs), otherwise the slip it shows, if any. An answer that cannot be read is no attempt.
 */
export function gradeExercise(spec: ExerciseSpec, answer: AnswerInput): ExerciseGrade {
  const code = kindCode(spec);
  const exercise = makeExercise(spec);
  const row = exercise.target.type === 'system-row' ? exercise.target.row : null;
  const read = readAnswerNumbers(answer, exercise.answerCount, row);
  if (!Array.isArray(read)) return graded({ attempted: false, correct: false, entries: [], slip: null }, read as Message, null);
  const grade = callingCore(() =>
    laterBindings().grade_exercise(
      code,
      spec.seed,
      namedIndex(spec),
      sharedCurve(spec),
      Float64Array.from(read, (number) => number.value),
      Uint32Array.from(read, (number) => number.digits),
    ),
  );
  try {
    const entries = Array.from(grade.entries(), (entry) => entry === 1);
    if (grade.correct()) return graded({ attempted: true, correct: true, entries, slip: null }, message('exercise.right'), null);
    const slip = slipOf(grade.slip() as SlipCode | undefined, grade.slip_template() ?? '', grade.slip_hint() ?? '');
    return graded(
      { attempted: true, correct: false, entries, slip },
      slip?.reason ?? notRightMessage(entries, row),
      slip?.hintReason ?? formulaOf(exercise),
    );
  } finally {
    grade.free();
  }
}

/** A grade with its sentence and hint, in English and as messages (./bspline-exercise.ts's grades too). */
export function graded(
  grade: Omit<ExerciseGrade, 'message' | 'hint' | 'reason' | 'hintReason'>,
  reason: Message,
  hintReason: Message | null,
): ExerciseGrade {
  return { ...grade, message: english.say(reason), hint: hintReason === null ? null : english.say(hintReason), reason, hintReason };
}

/**
 * The slip of code `code`, with the core's sentences (`template`, `hint`): they are the English of
 * the catalogue's `exercise.slip.<code>` messages (tests/messages.test.ts checks it).
 */
export function slipOf(code: SlipCode | undefined, template: string, hint: string): Slip | null {
  if (code === undefined) return null;
  return {
    code,
    message: template,
    hint,
    reason: message(`exercise.slip.${code}` as MessageKey),
    hintReason: message(`exercise.slipHint.${code}` as MessageKey),
  };
}

/**
 * The numbers of `answer` with their significant digits, or the one sentence that says why it
 * cannot be read (see the module comment for the rules). `count` is how many numbers it needs;
 * `row`, the row of a row answer, names its numbers as its fields do (lower₁, ...).
 */
export function readAnswer(answer: AnswerInput, count: number, row: number | null = null): AnswerNumber[] | string {
  const read = readAnswerNumbers(answer, count, row);
  return Array.isArray(read) ? read : english.say(read as Message);
}

/** readAnswer, with the sentence as a message of the catalogue. */
function readAnswerNumbers(answer: AnswerInput, count: number, row: number | null): AnswerNumber[] | Message {
  const labels = count === 1 ? [] : ROW_ENTRY_LABELS.flatMap((_, i) => rowEntryLabel(i, row) ?? []);
  return readLabelledAnswer(answer, count, labels);
}

/**
 * The `count` numbers of `answer` read by the rules of readAnswer, each field named by its label
 * in `labels` (none for a one-number answer: "your answer"), or the sentence that says why it
 * cannot be read. The B-spline exercises (./bspline-exercise.ts) name their numbers so too.
 */
export function readLabelledAnswer(answer: AnswerInput, count: number, labels: readonly Message[]): AnswerNumber[] | Message {
  const fields: readonly (string | number)[] = typeof answer === 'string' ? splitAnswer(answer, count) : answer;
  if (fields.length !== count) {
    return count === 1
      ? message('exercise.oneNumber', { got: fields.length })
      : message('exercise.rowNumbers', { count, names: listed(labels), got: fields.length });
  }
  const numbers: AnswerNumber[] = [];
  for (const [index, field] of fields.entries()) {
    const label = count === 1 ? message('exercise.yourAnswer') : (labels[index] ?? message('exercise.number', { index: index + 1 }));
    const number = typeof field === 'number' ? fromNumber(field, label) : fromText(field, label, typeof answer !== 'string' || count === 1);
    if (!('value' in number)) return number;
    numbers.push(number);
  }
  return numbers;
}

/** The fields of one text: itself for a one-number answer, else its numbers split at spaces, commas and semicolons. */
function splitAnswer(text: string, count: number): string[] {
  if (count === 1) return [text];
  const trimmed = text.trim();
  return trimmed === '' ? [] : trimmed.split(ROW_SEPARATORS);
}

/** A number given as a number: finite, with the significant digits of its shortest form. */
function fromNumber(value: number, label: Message | string): AnswerNumber | Message {
  if (!Number.isFinite(value)) return message('exercise.notFinite', { label });
  return { value, digits: significantDigits(String(value).split('e')[0] ?? '') };
}

/** A number typed in a field; `decimalComma`: a single comma with no point is the decimal separator. */
function fromText(field: string, label: Message | string, decimalComma: boolean): AnswerNumber | Message {
  let text = field.trim().replace(/\u2212/g, '-');
  if (text === '') return message('exercise.empty', { label });
  if (decimalComma && !text.includes('.') && text.split(',').length === 2) text = text.replace(',', '.');
  if (!NUMBER_SYNTAX.test(text))
    return message('exercise.notANumber', { label, text: message('format.quoted', { text: echo(field.trim()) }) });
  const value = Number(text);
  const mantissa = text.split(/[eE]/)[0] ?? '';
  if (!Number.isFinite(value)) return message('exercise.tooLarge', { label, text: echo(text) });
  if (value === 0 && /[1-9]/.test(mantissa)) return message('exercise.tooSmall', { label, text: echo(text) });
  return { value, digits: significantDigits(mantissa) };
}

/** The significant digits of a written number's mantissa: every digit after the leading zeros ("0.050" has 2, "200" has 3). */
function significantDigits(mantissa: string): number {
  return mantissa.replace(/[^0-9]/g, '').replace(/^0+/, '').length;
}

/** The sentence for a wrong answer that shows no known slip: the numbers that are off, by their fields' labels. */
function notRightMessage(entries: readonly boolean[], row: number | null): Message {
  if (entries.length <= 1) return message('exercise.notRight');
  const wrong = entries.flatMap((right, i) => (right ? [] : (rowEntryLabel(i, row) ?? [])));
  return message(wrong.length === 1 ? 'exercise.offOne' : 'exercise.offMany', { wrong: listed(wrong) });
}

/** The formula of the exercise's value, as the hint for a wrong answer without a known slip. */
function formulaOf(exercise: Exercise): Message {
  const { target, curve } = exercise;
  switch (target.type) {
    case 'coefficient':
      return message('exercise.formula.coefficient');
    case 'slope':
      return message(curve.method === 'cardinal' ? 'exercise.formula.cardinalSlope' : 'exercise.formula.finiteDifferenceSlope');
    case 'knot':
      return message('exercise.formula.knot');
    case 'system-row':
      return message('exercise.formula.systemRow');
    case 'thomas-step':
      return message(THOMAS_FORMULAS[target.quantity]);
  }
}

/** Each Thomas value's recurrence. */
const THOMAS_FORMULAS: Readonly<Record<ThomasQuantity, MessageKey>> = {
  pivot: 'exercise.formula.pivot',
  'upper-prime': 'exercise.formula.upperPrime',
  'rhs-prime': 'exercise.formula.rhsPrime',
  solution: 'exercise.formula.solution',
};

/** The target from the prompt's getters. */
function readTarget(
  type: string,
  index: number,
  power: number | undefined,
  axis: string | undefined,
  quantity: string | undefined,
): ExerciseTarget {
  const coordinate = axisOrNull(axis ?? '') ?? 'x';
  switch (type) {
    case 'coefficient':
      return { type, interval: index, power: power ?? 0, axis: coordinate };
    case 'slope':
      return { type, knot: index, axis: coordinate };
    case 'knot':
      return { type, index };
    case 'system-row':
      return { type, row: index, axis: coordinate };
    case 'thomas-step':
      return { type, quantity: quantity as ThomasQuantity, row: index, axis: axisOrNull(axis ?? '') };
    default:
      throw new Error(`the wasm core returned an unknown exercise target ${type}`);
  }
}

function axisOrNull(axis: string): Axis | null {
  return axis === 'x' || axis === 'y' ? axis : null;
}
