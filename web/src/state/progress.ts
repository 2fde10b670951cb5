/**
 * Each exercise's progress, kept apart from the curve and from the undo history: the attempts
 * used, the answers given and whether one was right, under the exercise's key (kind, seed, target
 * and shared curve: exerciseIdentity, without the attempts allowed, so that a link edited to allow
 * more attempts resumes the attempts spent). A reload, a new tab or Back opens the same exercise
 * on the progress kept; undo and redo never give an attempt back (keepProgress, in the store's
 * guard); another tab's attempt reaches this one (watch). Progress kept by an earlier version, under
 * the link's whole `exercise=` text (formerProgressKey), is still found.
 *
 * Where it is kept is the keeper's business: local storage for a page (openProgressStorage), the
 * LMS's `cmi.suspend_data` for a SCORM package (app/scorm.ts). Kept progress is data from outside:
 * it is read back through readKeptProgress, which refuses anything but the shape written.
 */
import type { ExerciseResult } from './exercise';
import {
  type ExerciseProgress,
  type ExerciseSetting,
  exerciseIdentity,
  isAhead,
  type KeptProgress,
  MAX_ATTEMPTS,
  sameSetting,
} from './exercise-setting';
import type { EditorState } from './state';
import { formatExercise } from './url';

export type { KeptProgress } from './exercise-setting';

/** Where the progress of exercises is kept. */
export interface ProgressKeeper {
  /** The progress kept for `setting`, or null (none, or unreadable). */
  recall(setting: ExerciseSetting): KeptProgress | null;
  /** Keeps `result`, the latest graded attempt of `setting`; returns the progress now kept. */
  keep(setting: ExerciseSetting, result: ExerciseResult): KeptProgress;
  /** Calls `listener` when another tab keeps the progress of an exercise; returns the function that stops it. */
  watch?(listener: () => void): () => void;
}

/** The prefix of each exercise's local-storage key; the exercise's key follows it ("spline-lab:progress:coefficient,7"). */
export const PROGRESS_KEY_PREFIX = 'spline-lab:progress:';
/** The prefix an earlier version kept progress under, before formerProgressKey. */
const FORMER_KEY_PREFIX = 'spline-lab:exercise:';
/** The version of the kept text's shape: a text of another version is not read. */
const KEPT_VERSION = 1;

/** The key of an exercise's progress: exerciseIdentity (kind, seed, target, shared curve; not the attempts allowed). */
export function progressKey(setting: ExerciseSetting): string {
  return exerciseIdentity(setting);
}

/** The key an earlier version kept the progress of `setting` under: the link's `exercise=` text, attempts allowed included. */
export function formerProgressKey(setting: ExerciseSetting): string {
  return formatExercise(setting);
}

/** `previous` (or nothing) with `result`'s attempt added: its answer appended, the attempts and rightness `result`'s. */
export function withAttempt(previous: KeptProgress | null, result: ExerciseResult): KeptProgress {
  const answers = previous?.answers ?? [];
  return { attempts: result.attempts, correct: result.correct, answers: [...answers, result.answer] };
}

/**
 * `state` with its started exercise's progress moved on to `kept` (a reload, another tab, the
 * LMS): the attempts (at most those allowed), the rightness and the last answer; `state` itself
 * when `kept` is not further on. The grade's sentence of the last attempt is not kept (grade null).
 */
export function resumeProgress(state: EditorState, kept: KeptProgress): EditorState {
  const exercise = state.exercise;
  const progress = exercise?.progress;
  if (exercise == null || progress == null) return state;
  const attempts = Math.min(kept.attempts, exercise.attemptsAllowed);
  if (!isAhead({ attempts, correct: kept.correct }, progress)) return state;
  const resumed: ExerciseProgress = {
    ...progress,
    attempts,
    correct: kept.correct,
    answer: kept.answers.at(-1) ?? progress.answer,
    grade: null,
    hintShown: false,
  };
  return { ...state, exercise: { ...exercise, progress: resumed } };
}

/**
 * The store's rule for progress: `after`, but with `before`'s exercise where both are the same
 * exercise and `before`'s progress is further on (an undo or redo, or a state loaded by Back,
 * never gives an attempt back).
 */
export function keepProgress(before: EditorState, after: EditorState): EditorState {
  const kept = before.exercise;
  const asked = after.exercise;
  if (kept?.progress == null || asked?.progress == null || kept === asked || !sameSetting(kept, asked)) return after;
  return isAhead(kept.progress, asked.progress) ? { ...after, exercise: kept } : after;
}

/** The text a keeper stores for `kept` (JSON, with a version). */
export function formatKeptProgress(kept: KeptProgress): string {
  return JSON.stringify({ v: KEPT_VERSION, attempts: kept.attempts, correct: kept.correct, answers: kept.answers });
}

/**
 * The progress a keeper's `text` holds, or null if it is not the shape formatKeptProgress writes
 * (another version, damaged, edited by hand): whole attempts from 0 to MAX_ATTEMPTS, a boolean,
 * and at most that many answers of finite numbers.
 */
export function readKeptProgress(text: string | null): KeptProgress | null {
  if (text === null) return null;
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return null;
  }
  if (typeof value !== 'object' || value === null) return null;
  const { v, attempts, correct, answers } = value as Record<string, unknown>;
  if (v !== KEPT_VERSION || typeof correct !== 'boolean' || !Number.isInteger(attempts)) return null;
  const count = attempts as number;
  if (count < 0 || count > MAX_ATTEMPTS || !Array.isArray(answers) || answers.length > count) return null;
  const isAnswer = (answer: unknown): answer is number[] =>
    Array.isArray(answer) && answer.every((number) => typeof number === 'number' && Number.isFinite(number));
  if (!answers.every(isAnswer)) return null;
  return { attempts: count, correct, answers };
}

/** The page's local storage, or null where reading it throws (storage blocked in a frame). */
function localStorageOrNull(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}

/**
 * A keeper in `storage()` (default: local storage), one key per exercise (PROGRESS_KEY_PREFIX and
 * its key), written at once after each attempt. Storage that is missing or refuses keeps nothing
 * and fails nothing: the progress lives on in the page until it is left. A keep never lowers what
 * another tab kept meanwhile (the further on of the two is kept).
 */
export function openProgressStorage(storage: () => Storage | null = localStorageOrNull): ProgressKeeper {
  const storageKey = (setting: ExerciseSetting): string => PROGRESS_KEY_PREFIX + progressKey(setting);
  const recall = (setting: ExerciseSetting): KeptProgress | null => {
    try {
      const kept = storage();
      return readKeptProgress(kept?.getItem(storageKey(setting)) ?? kept?.getItem(FORMER_KEY_PREFIX + formerProgressKey(setting)) ?? null);
    } catch {
      return null;
    }
  };
  return {
    recall,
    keep(setting, result) {
      const previous = recall(setting);
      const next = withAttempt(previous, result);
      if (previous !== null && isAhead(previous, next)) return previous;
      try {
        storage()?.setItem(storageKey(setting), formatKeptProgress(next));
      } catch {
        // Quota exceeded or storage refused: the attempt still counts in this page.
      }
      return next;
    },
    watch(listener) {
      const target = globalThis.window;
      if (target === undefined) return () => {};
      const onStorage = (event: StorageEvent): void => {
        if (event.key === null || event.key.startsWith(PROGRESS_KEY_PREFIX)) listener();
      };
      target.addEventListener('storage', onStorage);
      return () => target.removeEventListener('storage', onStorage);
    },
  };
}
