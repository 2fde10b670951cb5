/**
 * The exercise's part of the editor's state (state.ts's `exercise`), apart from its state changes
 * (./exercise.ts) so that the state and the changes need not import each other.
 */
import type { AnyExerciseKind, EditableSetting } from '../core/curve-exercise';
import type { ExerciseGrade } from '../core/exercise';

// The attempts' default and limit belong to the exercise's text (core/exercise-text.ts).
export { DEFAULT_ATTEMPTS, MAX_ATTEMPTS } from '../core/exercise-text';

/** What the instructor sets: the exercise (kind and seed) and the attempts allowed. */
export interface ExerciseSetting {
  /** Any of the six kinds (core/exercise.ts's four, core/curve-exercise.ts's two). */
  readonly kind: AnyExerciseKind;
  /** The seed the core draws the exercise from (0 to MAX_SEED). */
  readonly seed: number;
  /** Kinds 1 to 4: the instructor's interval, knot or row in place of the seed's (core/exercise.ts's ExerciseSpec `at`); absent or null: the seed's. */
  readonly at?: number | null;
  /** Kinds coefficient, system-row and thomas-step: the seed of a curve an assignment's items share (core/exercise.ts's ExerciseSpec `sharedCurve`); absent or null: the seed's own. */
  readonly sharedCurve?: number | null;
  /** Graded attempts before the exercise closes and shows the worked step (1 to MAX_ATTEMPTS). */
  readonly attemptsAllowed: number;
}

/**
 * The exercise a setting asks, as text: its kind, seed, target and shared curve, and not the
 * attempts allowed, which say how long the exercise stays open, not what it asks (a link edited to
 * allow more attempts asks the same exercise, with the attempts spent on it still spent):
 * "coefficient,7", "coefficient,7,2" (a target), "coefficient,7,,5" (a shared curve, no target).
 * State/progress.ts keeps each exercise's progress under it.
 */
export function exerciseIdentity(setting: ExerciseSetting): string {
  const parts: (string | number)[] = [setting.kind, setting.seed];
  const at = setting.at ?? null;
  const curve = setting.sharedCurve ?? null;
  if (at !== null || curve !== null) parts.push(at ?? '');
  if (curve !== null) parts.push(curve);
  return parts.join(',');
}

/** Whether `a` and `b` ask the same exercise (exerciseIdentity), whatever attempts each allows. */
export function sameSetting(a: ExerciseSetting | null, b: ExerciseSetting | null): boolean {
  return a !== null && b !== null && exerciseIdentity(a) === exerciseIdentity(b);
}

/** How far the student got. */
export interface ExerciseProgress {
  /** Graded attempts so far (an answer that could not be read is none). */
  readonly attempts: number;
  readonly correct: boolean;
  /** The last answer graded, as the numbers read; null before the first. */
  readonly answer: readonly number[] | null;
  /** The last grade, or the sentence for an answer that could not be read; null before any answer. */
  readonly grade: ExerciseGrade | null;
  /** Whether the student asked for the hint of the last grade. */
  readonly hintShown: boolean;
  /** What the student may change while a "make it so" exercise is open (null: nothing of the curve). */
  readonly editable: EditableSetting | null;
}

/** An exercise of the state; `progress` is null until it is started on the core's curve (startExercise). */
export interface ExerciseState extends ExerciseSetting {
  readonly progress: ExerciseProgress | null;
}

/** What is kept of one exercise (state/progress.ts): every graded attempt's answer, in order, and whether the last was right. */
export interface KeptProgress {
  /** Graded attempts used (at most MAX_ATTEMPTS). */
  readonly attempts: number;
  readonly correct: boolean;
  /** The answers given, oldest first (ExerciseResult's `answer`); fewer than `attempts` where a keeper had to drop the oldest. */
  readonly answers: readonly (readonly number[])[];
}

/** Whether `a` is further on than `b`: more attempts used, or right where `b` is not (no keeper, undo or reload goes back). */
export function isAhead(a: Pick<KeptProgress, 'attempts' | 'correct'>, b: Pick<KeptProgress, 'attempts' | 'correct'>): boolean {
  return a.attempts > b.attempts || (a.correct && !b.correct);
}
