/**
 * An exercise in the editor's state: which one (kind and seed, as the core draws it), how many
 * attempts the student has, and how far they got. The state changes of an exercise are here:
 * starting it on the core's curve, recording a graded answer, showing the hint; and the rule that
 * keeps the curve as the core drew it while the exercise is open (keepExerciseCurve), since the
 * core grades the answer against that curve.
 *
 * An exercise is open until the answer is right or the attempts are used up. While it is open the
 * panels and overlays that would show the answer are withheld (views ask exerciseIsOpen); when it
 * closes without a right answer, the stepper opens at the worked step of the target.
 */
import type { Exercise, ExerciseGrade, ExerciseSpec, ExerciseTarget, SlipCode } from '../core/exercise';
import type { StepPosition } from './derivation';
import type { ExerciseProgress, ExerciseSetting, ExerciseState } from './exercise-setting';
import type { EditorState, PanelName } from './state';

export type { ExerciseProgress, ExerciseSetting, ExerciseState } from './exercise-setting';

/** What a course page receives after each graded attempt (the `spline-lab:result` event's detail). */
export interface ExerciseResult {
  /** The kind of exercise. */
  readonly exercise: ExerciseSpec['kind'];
  readonly seed: number;
  readonly correct: boolean;
  readonly attempts: number;
  /** The numbers the student gave in this attempt. */
  readonly answer: readonly number[];
  /** The slip the answer shows (its code), or null. */
  readonly diagnosis: SlipCode | null;
}

const NO_PROGRESS: ExerciseProgress = { attempts: 0, correct: false, answer: null, grade: null, hintShown: false };

/** The fields of the state that make the curve: fixed while an exercise is open. */
const CURVE_FIELDS = [
  'points',
  'closed',
  'family',
  'tension',
  'end',
  'endSlopes',
  'parametrization',
  'alpha',
  'knots',
  'overlays',
] as const satisfies readonly (keyof EditorState)[];

/** Whether the exercise (if any) is still to be answered: not right yet and attempts left. */
export function exerciseIsOpen(exercise: ExerciseState | null): boolean {
  if (exercise === null) return false;
  const progress = exercise.progress ?? NO_PROGRESS;
  return !progress.correct && progress.attempts < exercise.attemptsAllowed;
}

/** `state` with `setting` as its exercise, not started yet (the app starts it on the core's curve). */
export function setExercise(state: EditorState, setting: ExerciseSetting | null): EditorState {
  return { ...state, exercise: setting === null ? null : { ...setting, progress: null } };
}

/**
 * `state` with the curve of the core's `exercise` (points and every setting), its overlays off,
 * the target's knot or interval selected, and the attempts counted from zero.
 */
export function startExercise(state: EditorState, exercise: Exercise): EditorState {
  const setting = state.exercise;
  if (setting === null) return state;
  const { curve, target } = exercise;
  const { method } = curve;
  const natural = method === 'natural' || method === 'clamped' || method === 'not-a-knot';
  const pointCount = curve.points.length;
  const knotCount = curve.closed ? pointCount + 1 : pointCount;
  return {
    ...state,
    points: curve.points,
    closed: curve.closed ?? false,
    family: natural ? 'natural' : (method ?? 'natural'),
    end: natural ? method : state.end,
    tension: curve.tension ?? state.tension,
    endSlopes: curve.endSlopes ?? state.endSlopes,
    parametrization: curve.parametrization ?? 'uniform',
    alpha: curve.alpha ?? state.alpha,
    knots: curve.knots === undefined ? Array.from({ length: knotCount }, (_, i) => i) : Array.from(curve.knots),
    selectedPoint: target.type === 'coefficient' || targetIndex(target) >= pointCount ? null : targetIndex(target),
    selectedInterval: target.type === 'coefficient' ? target.interval : null,
    overlays: { comb: false, compare: null, locality: false, slopeInspector: false, arcLength: false },
    exercise: { ...setting, progress: NO_PROGRESS },
  };
}

/** `state` with its exercise started by `exerciseOf` if it is not started yet; otherwise `state` itself. */
export function withExerciseCurve(state: EditorState, exerciseOf: (spec: ExerciseSpec) => Exercise): EditorState {
  const exercise = state.exercise;
  return exercise === null || exercise.progress !== null ? state : startExercise(state, exerciseOf(exercise));
}

/**
 * `state` after the student answered `answer` (the numbers read) and the core graded it `grade`:
 * an answer that could not be read only shows its sentence; a graded one counts as an attempt.
 * When the exercise closes without a right answer, the stepper opens at the worked step of
 * `target` (on a curve of `pointCount` points).
 */
export function recordAnswer(
  state: EditorState,
  grade: ExerciseGrade,
  answer: readonly number[] | null,
  target: ExerciseTarget,
): EditorState {
  const exercise = state.exercise;
  if (exercise === null || !exerciseIsOpen(exercise)) return state;
  const progress = exercise.progress ?? NO_PROGRESS;
  if (!grade.attempted) return withProgress(state, exercise, { ...progress, grade, hintShown: false });
  const next: ExerciseProgress = { attempts: progress.attempts + 1, correct: grade.correct, answer, grade, hintShown: false };
  const answered = withProgress(state, exercise, next);
  if (next.correct || next.attempts < exercise.attemptsAllowed) return answered;
  const panels: readonly PanelName[] = answered.panels.includes('stepper') ? answered.panels : [...answered.panels, 'stepper'];
  return { ...answered, panels, step: workedStep(target, state.points.length) };
}

/** `state` with the hint of the last grade shown (nothing changes before a wrong answer). */
export function showHint(state: EditorState): EditorState {
  const exercise = state.exercise;
  const progress = exercise?.progress;
  if (exercise === null || progress === null || progress === undefined || progress.grade?.hint == null || progress.hintShown) return state;
  return withProgress(state, exercise, { ...progress, hintShown: true });
}

/** What the course page is told of the last graded attempt; null before one. */
export function exerciseResult(exercise: ExerciseState | null): ExerciseResult | null {
  const progress = exercise?.progress;
  if (exercise === null || progress === null || progress === undefined || progress.answer === null) return null;
  return {
    exercise: exercise.kind,
    seed: exercise.seed,
    correct: progress.correct,
    attempts: progress.attempts,
    answer: progress.answer,
    diagnosis: progress.grade?.slip?.code ?? null,
  };
}

/**
 * The state change allowed while an exercise is open: `after` with the curve of `before` (its
 * points, method, parametrization, knots and overlays), so that the curve stays the core's;
 * `before` itself when nothing else changed (no undo step), and `after` when no exercise is open.
 */
export function keepExerciseCurve(before: EditorState, after: EditorState): EditorState {
  const exercise = before.exercise;
  if (exercise === null || exercise.progress === null || !exerciseIsOpen(exercise) || after.exercise?.progress == null) return after;
  if (CURVE_FIELDS.every((field) => before[field] === after[field])) return after;
  const kept = { ...after };
  for (const field of CURVE_FIELDS) Object.assign(kept, { [field]: before[field] });
  const changed = (Object.keys(kept) as (keyof EditorState)[]).some((field) => kept[field] !== before[field]);
  return changed ? kept : before;
}

/**
 * The stepper's sub-step that works out `target` on a curve of `pointCount` points (state/derivation.ts's
 * order): a knot u_i is stage 2's step i (from u_{i-1}), a slope or a row of the system stage 3's
 * step i, a Thomas value of the forward sweep the step n + i after the n rows, one of the back
 * substitution the step 2n + (n - 1 - i) (it runs upwards), a coefficient stage 4's step 2i.
 */
export function workedStep(target: ExerciseTarget, pointCount: number): StepPosition {
  const n = pointCount;
  switch (target.type) {
    case 'knot':
      return { stage: 2, index: Math.max(target.index, 1) };
    case 'slope':
      return { stage: 3, index: target.knot };
    case 'system-row':
      return { stage: 3, index: target.row };
    case 'thomas-step':
      return { stage: 3, index: target.quantity === 'solution' ? 2 * n + (n - 1 - target.row) : n + target.row };
    case 'coefficient':
      return { stage: 4, index: 2 * target.interval };
  }
}

/** The knot or row a target is about (the interval of a coefficient). */
export function targetIndex(target: ExerciseTarget): number {
  switch (target.type) {
    case 'coefficient':
      return target.interval;
    case 'slope':
      return target.knot;
    case 'knot':
      return target.index;
    case 'system-row':
    case 'thomas-step':
      return target.row;
  }
}

function withProgress(state: EditorState, exercise: ExerciseState, progress: ExerciseProgress): EditorState {
  return { ...state, exercise: { ...exercise, progress } };
}
