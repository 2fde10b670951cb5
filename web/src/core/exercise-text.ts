/**
 * An exercise and an assignment as text: the one codec of `exercise=` and `assignment=` (the
 * link's settings, the element's attributes, `npm run exercise -- --assignment`), here below the
 * state so that the command line, which imports the core alone, reads them as the app does.
 *
 *   exercise     kind,seed[,attempts[,target[,curve]]]  e.g. "coefficient,7,3", "system-row,12,4,2"
 *   assignment   item;item;...[;weights:w,w,...][;curve:seed][;per-student]
 *                e.g. "coefficient,7,2;slope,12,2;system-row,7,2;weights:1,2,1"
 *
 * An assignment's items are written as exercises; `weights:` gives each item its weight in the
 * score (a whole number from 1 to MAX_WEIGHT, one per item; every item weighs 1 without it),
 * `curve:` gives every item one shared curve (core/exercise.ts's ExerciseSpec `sharedCurve`: the
 * coefficient, the system row and the Thomas step of one spline; an exercise's fifth part), and
 * `per-student` gives each student their own variant of every seed (state/assignment.ts). Reading
 * validates everything and returns the value or one sentence (a Message) naming what is wrong.
 */
import { type Message, type MessageKey, type MessageParams, message } from '../messages';
import { isBSplineKind } from './bspline-exercise';
import { ALL_EXERCISE_KINDS, type AnyExerciseKind, isCurveKind } from './curve-exercise';
import { MAX_SEED } from './exercise';
import { echo } from './limits';

/** The attempts a student has when the instructor names none. */
export const DEFAULT_ATTEMPTS = 3;
/** The most attempts an exercise allows. */
export const MAX_ATTEMPTS = 20;
/** The most items of one assignment. */
export const MAX_ASSIGNMENT_ITEMS = 50;
/** The largest weight of one item. */
export const MAX_WEIGHT = 100;

/** What an exercise's text says: the kind, the seed, the attempts allowed and the instructor's target (state/exercise-setting.ts's ExerciseSetting). */
export interface ExerciseText {
  readonly kind: AnyExerciseKind;
  readonly seed: number;
  readonly attemptsAllowed: number;
  /** Kinds 1 to 4: the interval, knot or row asked in place of the seed's; absent or null: the seed's. */
  readonly at?: number | null;
  /** Kinds coefficient, system-row and thomas-step: the seed of a shared curve (core/exercise.ts's ExerciseSpec); absent or null: the seed's own. */
  readonly sharedCurve?: number | null;
}

/** One item of an assignment: an exercise and its weight in the score. */
export interface AssignmentItemText extends ExerciseText {
  readonly weight: number;
}

/** What an assignment's text says: its items in order, and whether each student gets their own seeds. */
export interface AssignmentText {
  readonly items: readonly AssignmentItemText[];
  readonly perStudent: boolean;
  /** The seed of the curve every item shares, or null: each item on its own seed's curve. */
  readonly sharedCurve: number | null;
}

/** A text read: its value, or why it cannot be read. */
export type TextRead<T> = { readonly ok: true; readonly value: T } | { readonly ok: false; readonly reason: Message };

/** The part of an assignment's text that gives the weights ("weights:1,2,1"). */
const WEIGHTS_PREFIX = 'weights:';
/** The part of an assignment's text that gives each student their own seeds. */
const PER_STUDENT_PART = 'per-student';
/** The part of an assignment's text that gives the shared curve ("curve:7"). */
const CURVE_PREFIX = 'curve:';
/** The kinds that can be asked of a shared curve (an open C2 spline). */
export const SHARED_CURVE_KINDS: readonly AnyExerciseKind[] = ['coefficient', 'system-row', 'thomas-step'];
const WHOLE = /^\d{1,10}$/;

/** An exercise as "kind,seed,attempts", ",target" after them when the instructor names one, and ",curve" for a shared curve ("kind,seed,attempts,,curve" without a target). */
export function formatExerciseText(exercise: ExerciseText): string {
  const parts: (string | number)[] = [exercise.kind, exercise.seed, exercise.attemptsAllowed];
  const at = exercise.at ?? null;
  const curve = exercise.sharedCurve ?? null;
  if (at !== null || curve !== null) parts.push(at ?? '');
  if (curve !== null) parts.push(curve);
  return parts.join(',');
}

/**
 * "kind,seed", "kind,seed,attempts" or "kind,seed,attempts,target": a kind of ALL_EXERCISE_KINDS,
 * a whole seed from 0 to MAX_SEED, the attempts allowed, 1 to MAX_ATTEMPTS (default
 * DEFAULT_ATTEMPTS, also when left empty: "slope,3,,2"), and the instructor's interval, knot or row
 * (a whole number; only for the kinds that ask for a value). `subject` names the setting in the
 * sentence of a refusal (the url.exercise* messages' {name}).
 */
export function readExerciseText(text: string, subject: Message | string): TextRead<ExerciseText> {
  const refuse = (key: MessageKey, params: MessageParams): TextRead<ExerciseText> => ({
    ok: false,
    reason: message(key, { name: subject, ...params }),
  });
  const parts = text.trim().split(',');
  const [kindText = '', seedText = '', given = '', targetGiven, curveText] = parts;
  const attemptsText = given === '' ? String(DEFAULT_ATTEMPTS) : given;
  // A target left empty before a shared curve ("coefficient,7,2,,5"): the seed's.
  const targetText = targetGiven === '' && curveText !== undefined ? undefined : targetGiven;
  if (parts.length < 2 || parts.length > 5) return refuse('url.exerciseShape', { value: quote(text) });
  const kind = ALL_EXERCISE_KINDS.find((candidate) => candidate === kindText);
  if (kind === undefined) return refuse('url.exerciseKind', { value: quote(kindText), known: ALL_EXERCISE_KINDS.join(', ') });
  if (!WHOLE.test(seedText) || Number(seedText) > MAX_SEED) return refuse('url.exerciseSeed', { value: quote(seedText), max: MAX_SEED });
  const attemptsAllowed = Number(attemptsText);
  if (!WHOLE.test(attemptsText) || attemptsAllowed < 1 || attemptsAllowed > MAX_ATTEMPTS)
    return refuse('url.exerciseAttempts', { value: quote(attemptsText), max: MAX_ATTEMPTS });
  let value: ExerciseText = { kind, seed: Number(seedText), attemptsAllowed };
  if (targetText !== undefined) {
    if (!WHOLE.test(targetText) || Number(targetText) > MAX_SEED) return refuse('url.exerciseTarget', { value: quote(targetText) });
    if (isCurveKind(kind)) return refuse('url.exerciseTargetKind', { kind });
    if (isBSplineKind(kind)) return refuse('url.exerciseTargetBSpline', { kind });
    value = { ...value, at: Number(targetText) };
  }
  if (curveText === undefined) return { ok: true, value };
  if (!WHOLE.test(curveText) || Number(curveText) > MAX_SEED)
    return refuse('url.exerciseCurve', { value: quote(curveText), max: MAX_SEED });
  if (!SHARED_CURVE_KINDS.includes(kind)) return refuse('url.exerciseCurveKind', { kind, known: SHARED_CURVE_KINDS.join(', ') });
  return { ok: true, value: { ...value, sharedCurve: Number(curveText) } };
}

/** An assignment as its text: the items, then "weights:…" unless every weight is 1, then "per-student" if so. */
export function formatAssignmentText(assignment: AssignmentText): string {
  const parts = assignment.items.map(formatExerciseText);
  if (assignment.items.some((item) => item.weight !== 1))
    parts.push(`${WEIGHTS_PREFIX}${assignment.items.map((item) => item.weight).join(',')}`);
  if (assignment.sharedCurve !== null) parts.push(`${CURVE_PREFIX}${assignment.sharedCurve}`);
  if (assignment.perStudent) parts.push(PER_STUDENT_PART);
  return parts.join(';');
}

/**
 * The assignment of `text` (see the module's comment): 1 to MAX_ASSIGNMENT_ITEMS items, each read
 * as an exercise (a refusal names the item: `"assignment" (item 2)`), at most one `weights:` part
 * with one weight per item and at most one `per-student`. `name` is the setting's name.
 */
export function readAssignmentText(text: string, name: string): TextRead<AssignmentText> {
  const subject = message('format.quoted', { text: name });
  const refuse = (key: MessageKey, params: MessageParams = {}): TextRead<AssignmentText> => ({
    ok: false,
    reason: message(key, { name: subject, ...params }),
  });
  const items: ExerciseText[] = [];
  let weights: number[] | null = null;
  let perStudent = false;
  let sharedCurve: number | null = null;
  for (const raw of text.split(';')) {
    const part = raw.trim();
    if (part === '') continue;
    if (part === PER_STUDENT_PART) {
      if (perStudent) return refuse('url.assignmentPartTwice', { part: quote(part) });
      perStudent = true;
    } else if (part.startsWith(WEIGHTS_PREFIX)) {
      if (weights !== null) return refuse('url.assignmentPartTwice', { part: quote(WEIGHTS_PREFIX) });
      weights = [];
      for (const weightText of part.slice(WEIGHTS_PREFIX.length).split(',')) {
        const weight = Number(weightText.trim());
        if (!WHOLE.test(weightText.trim()) || weight < 1 || weight > MAX_WEIGHT)
          return refuse('url.assignmentWeight', { value: quote(weightText), max: MAX_WEIGHT });
        weights.push(weight);
      }
    } else if (part.startsWith(CURVE_PREFIX)) {
      if (sharedCurve !== null) return refuse('url.assignmentPartTwice', { part: quote(CURVE_PREFIX) });
      const seedText = part.slice(CURVE_PREFIX.length).trim();
      if (!WHOLE.test(seedText) || Number(seedText) > MAX_SEED)
        return refuse('url.exerciseCurve', { value: quote(seedText), max: MAX_SEED });
      sharedCurve = Number(seedText);
    } else if (/^[a-z-]+,/.test(part)) {
      const read = readExerciseText(part, message('url.assignmentItemName', { name: subject, index: items.length + 1 }));
      if (!read.ok) return read;
      if (read.value.sharedCurve != null) return refuse('url.assignmentItemCurve', { index: items.length + 1 });
      items.push(read.value);
      if (items.length > MAX_ASSIGNMENT_ITEMS) return refuse('url.assignmentTooMany', { max: MAX_ASSIGNMENT_ITEMS });
    } else {
      return refuse('url.assignmentPart', { value: quote(part) });
    }
  }
  if (items.length === 0) return refuse('url.assignmentEmpty');
  if (weights !== null && weights.length !== items.length)
    return refuse('url.assignmentWeights', { count: weights.length, items: items.length });
  if (sharedCurve !== null) {
    const unshared = items.findIndex((item) => !SHARED_CURVE_KINDS.includes(item.kind));
    const kind = items[unshared]?.kind;
    if (kind !== undefined) return refuse('url.assignmentCurveKind', { index: unshared + 1, kind, known: SHARED_CURVE_KINDS.join(', ') });
  }
  const weighted = items.map((item, i) => ({ ...item, weight: weights?.[i] ?? 1 }));
  return { ok: true, value: { items: weighted, perStudent, sharedCurve } };
}

/**
 * The seed of a per-student variant: FNV-1a (32 bits) of "seed/student", a whole number from 0 to
 * 2³² - 1 like every seed; `seed` itself for an empty student. Each student gets their own
 * exercise, the same at every launch; an instructor gets a student's with the same formula.
 */
export function perStudentSeed(seed: number, student: string): number {
  if (student === '') return seed;
  let hash = 0x811c9dc5;
  for (const byte of new TextEncoder().encode(`${seed}/${student}`)) {
    hash ^= byte;
    hash = Math.imul(hash, 0x01000193) >>> 0;
  }
  return hash;
}

/** `text` in quotes, cut short (./limits.ts's echo). */
function quote(text: string): string {
  return JSON.stringify(echo(text));
}
