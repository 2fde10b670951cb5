/**
 * Each exercise's progress (web/src/state/progress.ts), in Node with the real core: kept per
 * exercise key in a storage, found again by a new page, never lowered by a tab that is behind,
 * refused when damaged; and in the store (its guard as app/mount.ts builds it), no undo or redo
 * and no state from a link gives an attempt back.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { type ExerciseSpec, loadSplineCore, type SplineCore } from '../web/src/core';
import { movePoint } from '../web/src/state/curve-edits';
import { exerciseIsOpen, exerciseResult, keepExerciseCurve, recordAnswer, setExercise, withExerciseCurve } from '../web/src/state/exercise';
import type { ExerciseSetting } from '../web/src/state/exercise-setting';
import {
  formatKeptProgress,
  type KeptProgress,
  keepProgress,
  openProgressStorage,
  PROGRESS_KEY_PREFIX,
  progressKey,
  readKeptProgress,
  resumeProgress,
} from '../web/src/state/progress';
import { setTension } from '../web/src/state/settings';
import { DEFAULT_STATE, type EditorState } from '../web/src/state/state';
import { Store } from '../web/src/state/store';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** A Storage over a Map. */
function memoryStorage(): Storage {
  const items = new Map<string, string>();
  return {
    get length() {
      return items.size;
    },
    clear: () => items.clear(),
    getItem: (key) => items.get(key) ?? null,
    key: (index) => [...items.keys()][index] ?? null,
    removeItem: (key) => void items.delete(key),
    setItem: (key, value) => void items.set(key, value),
  };
}

const SPEC: ExerciseSpec = { kind: 'coefficient', seed: 7 };
const SETTING: ExerciseSetting = { ...SPEC, attemptsAllowed: 3 };

/** The state of a link to SETTING, started on the core's curve. */
function started(setting: ExerciseSetting = SETTING): EditorState {
  return withExerciseCurve(setExercise(DEFAULT_STATE, setting), (given) => core.anyExercise(given));
}

/** `state` after the core graded `texts`. */
function answered(state: EditorState, texts: readonly string[]): EditorState {
  const exercise = state.exercise;
  if (exercise === null) throw new Error('no exercise');
  const drawn = core.exercise({ kind: 'coefficient', seed: exercise.seed });
  const grade = core.gradeExercise({ kind: 'coefficient', seed: exercise.seed }, texts);
  return recordAnswer(state, grade, texts.map(Number), drawn.target);
}

/** A wrong answer (the core's, off by 1) and the right one. */
function answers(): { wrong: string; right: string } {
  const [right = 0] = core.exerciseAnswer(SPEC);
  return { wrong: String(right + 1), right: String(right) };
}

describe('kept in a storage, per exercise', () => {
  test("a keep is found again by a new keeper (a reload, a new tab), under the exercise's key only", () => {
    const storage = memoryStorage();
    const page = openProgressStorage(() => storage);
    const afterWrong = answered(started(), [answers().wrong]);
    const result = exerciseResult(afterWrong.exercise);
    if (result === null) throw new Error('no result');
    page.keep(SETTING, result);
    expect(storage.getItem(`${PROGRESS_KEY_PREFIX}coefficient,7`)).not.toBeNull();
    expect(progressKey({ ...SETTING, at: 2 })).toBe('coefficient,7,2');
    expect(progressKey({ ...SETTING, sharedCurve: 5 })).toBe('coefficient,7,,5');

    const reloaded = openProgressStorage(() => storage);
    const kept = { attempts: 1, correct: false, answers: [result.answer] };
    expect(reloaded.recall(SETTING)).toEqual(kept);
    // The link edited to allow more attempts asks the same exercise: the attempt spent is still spent.
    expect(reloaded.recall({ ...SETTING, attemptsAllowed: 9 })).toEqual(kept);
    // Another seed, another target, another shared curve: another exercise.
    expect(reloaded.recall({ ...SETTING, seed: 8 })).toBeNull();
    expect(reloaded.recall({ ...SETTING, at: 0 })).toBeNull();
    expect(reloaded.recall({ ...SETTING, sharedCurve: 5 })).toBeNull();
  });

  test('progress an earlier version kept under the whole exercise= text (attempts allowed in it) is found, and kept on under the new key', () => {
    const storage = memoryStorage();
    const former = { attempts: 2, correct: false, answers: [[1], [2]] };
    storage.setItem('spline-lab:exercise:coefficient,7,3', formatKeptProgress(former));
    const page = openProgressStorage(() => storage);
    expect(page.recall(SETTING)).toEqual(former);
    const third = { exercise: 'coefficient', seed: 7, correct: false, attempts: 3, answer: [3], diagnosis: null } as const;
    expect(page.keep(SETTING, third)).toEqual({ attempts: 3, correct: false, answers: [[1], [2], [3]] });
    expect(readKeptProgress(storage.getItem(`${PROGRESS_KEY_PREFIX}coefficient,7`))?.attempts).toBe(3);
  });

  test('every answer is kept in order; a tab that is behind does not lower what another kept', () => {
    const storage = memoryStorage();
    const tabA = openProgressStorage(() => storage);
    const tabB = openProgressStorage(() => storage);
    const first = { exercise: 'coefficient', seed: 7, correct: false, attempts: 1, answer: [1], diagnosis: null } as const;
    tabA.keep(SETTING, first);
    tabA.keep(SETTING, { ...first, attempts: 2, answer: [2] });
    // Tab B still thinks it is at its first attempt.
    expect(tabB.keep(SETTING, first)).toEqual({ attempts: 2, correct: false, answers: [[1], [2]] });
    expect(tabB.recall(SETTING)).toEqual({ attempts: 2, correct: false, answers: [[1], [2]] });
  });

  test('storage that is missing or refuses keeps nothing and throws nothing', () => {
    const refusing: Storage = {
      ...memoryStorage(),
      getItem: () => {
        throw new Error('SecurityError');
      },
      setItem: () => {
        throw new Error('QuotaExceededError');
      },
    };
    const result = { exercise: 'coefficient', seed: 7, correct: true, attempts: 1, answer: [1], diagnosis: null } as const;
    for (const storage of [() => refusing, () => null]) {
      const keeper = openProgressStorage(storage);
      expect(keeper.keep(SETTING, result)).toEqual({ attempts: 1, correct: true, answers: [[1]] });
      expect(keeper.recall(SETTING)).toBeNull();
    }
  });

  test('a kept text is read back only in the shape written', () => {
    const kept: KeptProgress = { attempts: 2, correct: false, answers: [[0.5], [1.25, -3]] };
    expect(readKeptProgress(formatKeptProgress(kept))).toEqual(kept);
    const refused = [
      null,
      '',
      'not json',
      'null',
      '[]',
      '{"v":2,"attempts":1,"correct":false,"answers":[]}',
      '{"v":1,"attempts":-1,"correct":false,"answers":[]}',
      '{"v":1,"attempts":1.5,"correct":false,"answers":[]}',
      '{"v":1,"attempts":21,"correct":false,"answers":[]}',
      '{"v":1,"attempts":1,"correct":"yes","answers":[]}',
      '{"v":1,"attempts":1,"correct":false,"answers":[[1],[2]]}',
      '{"v":1,"attempts":1,"correct":false,"answers":[["1"]]}',
      '{"v":1,"attempts":1,"correct":false,"answers":[[1e999]]}',
      '{"v":1,"attempts":1,"correct":false}',
    ];
    for (const text of refused) expect(readKeptProgress(text), String(text)).toBeNull();
  });
});

describe('resumed in the state', () => {
  test('a started exercise resumes the attempts kept (at most those allowed) and the last answer; spent, it is closed', () => {
    const fresh = started();
    const resumed = resumeProgress(fresh, { attempts: 2, correct: false, answers: [[1], [2]] });
    expect(resumed.exercise?.progress).toMatchObject({ attempts: 2, correct: false, answer: [2] });
    expect(exerciseIsOpen(resumed.exercise)).toBe(true);
    const spent = resumeProgress(fresh, { attempts: 9, correct: false, answers: [[3]] });
    expect(spent.exercise?.progress?.attempts).toBe(3);
    expect(exerciseIsOpen(spent.exercise)).toBe(false);
    // What is kept never takes the state back.
    expect(resumeProgress(resumed, { attempts: 1, correct: false, answers: [[1]] })).toBe(resumed);
  });

  test('the result after a resume counts the attempts spent before it', () => {
    const resumed = resumeProgress(started(), { attempts: 2, correct: false, answers: [[1], [2]] });
    const right = answered(resumed, [answers().right]);
    expect(exerciseResult(right.exercise)).toMatchObject({ correct: true, attempts: 3 });
  });
});

describe("the store's guard: no attempt given back", () => {
  /** A store with the guard of app/mount.ts (without its keeper). */
  function guardedStore(initial: EditorState): Store {
    const start = (state: EditorState): EditorState => withExerciseCurve(state, (spec) => core.anyExercise(spec));
    return new Store(initial, (before, after) => start(keepProgress(before, keepExerciseCurve(before, after))));
  }

  test('undo and redo across a graded attempt keep it (make it so: a point moved, checked, undone)', () => {
    const setting: ExerciseSetting = { kind: 'make-it-so', seed: 1, attemptsAllowed: 2 };
    const store = guardedStore(started(setting));
    const exercise = core.anyExercise(setting);
    if (exercise.kind !== 'make-it-so') throw new Error('not a make-it-so exercise');
    const editable = exercise.editable;
    store.update((state) => (editable === 'points' ? movePoint(state, 0, [state.curve.points[0]?.[0] ?? 0, 5]) : setTension(state, 0.9)));
    store.update(
      (state) => recordAnswer(state, core.checkMakeItSo(exercise, { points: state.curve.points, tension: state.curve.tension }), [1], null),
      { history: false },
    );
    expect(store.state.exercise?.progress?.attempts).toBe(1);
    store.undo();
    expect(store.state.exercise?.progress?.attempts).toBe(1);
    store.redo();
    expect(store.state.exercise?.progress?.attempts).toBe(1);
  });

  test('a state loaded from a link or Back (the same exercise, not started) resumes nothing lower', () => {
    const store = guardedStore(started());
    store.update((state) => answered(state, [answers().wrong]), { history: false });
    store.update(() => started());
    expect(store.state.exercise?.progress?.attempts).toBe(1);
    // Another exercise is another count.
    store.update(() => started({ ...SETTING, seed: 8 }));
    expect(store.state.exercise?.progress?.attempts).toBe(0);
  });
});
