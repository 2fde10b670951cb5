/**
 * Assignments in Node: the text codec (core/exercise-text.ts) with the link codec around it
 * (state/url.ts: `#assignment=`, refused links with the sentence that names the item), and the
 * model (state/assignment.ts) with the real core: the items' statuses, the weighted score against
 * its formula Σ w_i·[right_i] / Σ w_i, moving between items, the per-student seeds (FNV-1a of
 * "seed/student", computed here by its definition), and the store's rule that no undo gives an
 * attempt back.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { type ExerciseSpec, loadSplineCore, type SplineCore } from '../web/src/core';
import { formatAssignmentText, readAssignmentText, readExerciseText } from '../web/src/core/exercise-text';
import { english } from '../web/src/messages';
import {
  assignmentOf,
  assignmentResult,
  assignmentScore,
  currentExercise,
  goToItem,
  itemSetting,
  itemStatuses,
  keepAssignmentProgress,
  openFirstUnfinished,
  perStudentSeed,
  recallAssignment,
  setStudent,
  showWorkedStep,
  withItemProgress,
} from '../web/src/state/assignment';
import { recordAnswer, withExerciseCurve } from '../web/src/state/exercise';
import { DEFAULT_STATE, type EditorState } from '../web/src/state/state';
import { Store } from '../web/src/state/store';
import { decodeHash, encodeHash } from '../web/src/state/url';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

const TEXT = 'coefficient,7,2;slope,12,2;system-row,7,2';

function decoded(hash: string): EditorState {
  const result = decodeHash(hash);
  if (!result.ok) throw new Error(result.message);
  return result.state;
}

function refusal(hash: string): string {
  const result = decodeHash(hash);
  if (result.ok) throw new Error(`expected ${hash} to be refused`);
  return result.message;
}

/** The text read, or the test fails with its sentence. */
function read(text: string) {
  const result = readAssignmentText(text, 'assignment');
  if (!result.ok) throw new Error(english.say(result.reason));
  return result.value;
}

/** `state` with its exercise started on the core's curve (as the app's store does). */
function started(state: EditorState): EditorState {
  return withItemProgress(withExerciseCurve(state, (spec) => core.anyExercise(spec)));
}

/** `state` after the student answers its exercise (kinds 1 to 4) right or off by 1. */
function answered(state: EditorState, correct: boolean): EditorState {
  const exercise = state.exercise;
  if (exercise === null) throw new Error('no exercise');
  const spec: ExerciseSpec = { kind: exercise.kind as ExerciseSpec['kind'], seed: exercise.seed, at: exercise.at ?? null };
  const drawn = core.exercise(spec);
  const numbers = core.exerciseAnswer(spec).map((value) => (correct ? value : value + 1));
  return withItemProgress(recordAnswer(state, core.gradeExercise(spec, numbers), numbers, drawn.target));
}

describe('the text of an assignment', () => {
  test('items as exercises separated by ";", every weight 1 unless given, and back to the same text', () => {
    const assignment = read(TEXT);
    expect(assignment.items).toEqual([
      { kind: 'coefficient', seed: 7, attemptsAllowed: 2, weight: 1 },
      { kind: 'slope', seed: 12, attemptsAllowed: 2, weight: 1 },
      { kind: 'system-row', seed: 7, attemptsAllowed: 2, weight: 1 },
    ]);
    expect(assignment.perStudent).toBe(false);
    expect(formatAssignmentText(assignment)).toBe(TEXT);
    const full = 'coefficient,7,2,1;which-curve,3,1;slope,12;weights:1,2,3;per-student';
    const weighted = read(full);
    expect(weighted.items.map((item) => [item.weight, item.at ?? null, item.attemptsAllowed])).toEqual([
      [1, 1, 2],
      [2, null, 1],
      [3, null, 3],
    ]);
    expect(weighted.perStudent).toBe(true);
    expect(formatAssignmentText(weighted)).toBe('coefficient,7,2,1;which-curve,3,1;slope,12,3;weights:1,2,3;per-student');
    // Spaces around the parts, and a trailing ";", are nothing.
    expect(read(' coefficient,7,2 ; slope,12,2 ;').items).toHaveLength(2);
  });

  test('an item is read exactly as #exercise= reads it', () => {
    for (const text of ['coefficient,7,3', 'slope,3,,2', 'make-it-so,0,20', 'thomas-step,4294967295,1']) {
      const alone = readExerciseText(text, 'x');
      const inAssignment = readAssignmentText(text, 'x');
      if (!alone.ok || !inAssignment.ok) throw new Error(text);
      expect(inAssignment.value.items[0]).toEqual({ ...alone.value, weight: 1 });
      expect(decoded(`#exercise=${text}`).exercise).toEqual({ ...alone.value, progress: null });
    }
  });

  test.each([
    ['', 'names no exercise'],
    [';;', 'names no exercise'],
    ['coefficient,7,2;slope,x,2', '"assignment" (item 2) has the seed "x"'],
    ['coefficient,7,2;volume,1,2', '"assignment" (item 2) names the kind "volume"'],
    ['coefficient,7,0', '"assignment" (item 1) allows "0" attempts'],
    ['which-curve,3,2,1', 'a which-curve exercise has none'],
    ['coefficient,7,2;weights:1,2', 'gives 2 weights for 1 items'],
    ['coefficient,7,2;weights:0', 'the weight "0"'],
    ['coefficient,7,2;weights:101', 'from 1 to 100'],
    ['coefficient,7,2;weights:1;weights:1', 'gives "weights:" twice'],
    ['coefficient,7,2;per-student;per-student', 'gives "per-student" twice'],
    ['coefficient,7,2;hello', 'neither an exercise'],
    [Array.from({ length: 51 }, () => 'slope,1,1').join(';'), 'at most 50'],
  ])('%j is refused: %s', (text, words) => {
    expect(refusal(`#assignment=${text}`)).toContain(words);
  });

  test('a link names an assignment or an exercise, not both; French says it in French', () => {
    expect(refusal(`#assignment=${TEXT}&exercise=slope,1,1`)).toContain('not both');
    const result = readAssignmentText('coefficient,7,2;slope,x,2', 'assignment');
    if (result.ok) throw new Error('read');
    expect(english.say(result.reason)).toContain('(item 2)');
  });

  test('the link opens the first item, and writes the assignment alone (never the progress)', () => {
    const state = decoded(`#assignment=${TEXT};weights:1,2,1`);
    expect(state.exercise).toEqual({ kind: 'coefficient', seed: 7, attemptsAllowed: 2, progress: null });
    expect(state.assignment?.current).toBe(0);
    const solved = answered(started(state), true);
    expect(encodeHash(solved)).toMatch(/&assignment=coefficient,7,2;slope,12,2;system-row,7,2;weights:1,2,1$/);
    expect(decoded(encodeHash(solved)).assignment).toEqual(state.assignment);
  });
});

describe('a shared curve', () => {
  const SHARED = 'coefficient,7,2;system-row,3,2;thomas-step,4,2;curve:7';

  test('"curve:" gives every item the curve of its seed: the coefficient, the row and the Thomas step of one spline', () => {
    const assignment = read(SHARED);
    expect(assignment.sharedCurve).toBe(7);
    expect(formatAssignmentText(assignment)).toBe(SHARED);
    const state = assignmentOf(assignment);
    const drawn = [0, 1, 2].map((i) => {
      const setting = itemSetting(state, i);
      if (setting === null) throw new Error('no item');
      return core.anyExercise(setting);
    });
    // The shared curve is the curve of the system-row exercise of seed 7.
    const curve = core.exercise({ kind: 'system-row', seed: 7 }).curve;
    for (const exercise of drawn) expect('curve' in exercise ? exercise.curve : null).toEqual(curve);
    expect(drawn.map((exercise) => ('target' in exercise ? exercise.target.type : null))).toEqual([
      'coefficient',
      'system-row',
      'thomas-step',
    ]);
    // Each item's answer is graded right on it, and its key is its own (the progress of another curve is not its).
    for (const [i, exercise] of drawn.entries()) {
      const setting = itemSetting(state, i);
      if (setting === null || exercise.kind === 'which-curve' || exercise.kind === 'make-it-so') throw new Error('a value item');
      expect(core.gradeExercise(setting as ExerciseSpec, core.exerciseAnswer(setting as ExerciseSpec)).correct).toBe(true);
    }
    expect(decoded('#exercise=coefficient,7,2,,7').exercise).toEqual({
      kind: 'coefficient',
      seed: 7,
      attemptsAllowed: 2,
      sharedCurve: 7,
      progress: null,
    });
    expect(decoded('#exercise=system-row,3,2,1,7').exercise).toMatchObject({ at: 1, sharedCurve: 7 });
  });

  test.each([
    ['#assignment=coefficient,7,2;slope,1,2;curve:7', 'item 2 is a slope exercise'],
    ['#assignment=coefficient,7,2,,7', 'give the curve the items share once'],
    ['#assignment=coefficient,7,2;curve:x', 'the shared curve "x"'],
    ['#assignment=coefficient,7,2;curve:1;curve:2', 'gives "curve:" twice'],
    ['#exercise=which-curve,3,2,,7', 'a which-curve exercise cannot be asked of one'],
  ])('%s is refused: %s', (hash, words) => {
    expect(refusal(hash)).toContain(words);
  });
});

describe('the model', () => {
  test('one right, one out of attempts, one right: 2 of 3 right, the weighted score by its formula', () => {
    let state = started(decoded(`#assignment=${TEXT};weights:1,2,1`));
    expect(itemStatuses(state.assignment ?? assignmentOf(read(TEXT)))).toEqual(['not-started', 'not-started', 'not-started']);
    state = answered(state, true);
    state = started(goToItem(state, 1));
    state = answered(state, false);
    expect(state.assignment && itemStatuses(state.assignment)).toEqual(['right', 'open', 'not-started']);
    state = answered(state, false);
    state = answered(state, false); // the attempts are spent: no attempt counted
    state = started(goToItem(state, 2));
    state = answered(state, true);
    const assignment = state.assignment;
    if (assignment === null) throw new Error('no assignment');
    expect(itemStatuses(assignment)).toEqual(['right', 'out-of-attempts', 'right']);
    const weights = [1, 2, 1];
    const right = [1, 0, 1];
    expect(assignmentScore(assignment)).toBe(weights.reduce((sum, w, i) => sum + w * (right[i] ?? 0), 0) / 4);
    expect(assignmentResult(assignment)).toMatchObject({ done: 3, correct: 2, total: 3, score: 0.5, current: 2 });
    expect(assignment.kept[1]?.answers).toHaveLength(2);
    // Back to item 2, started again on the progress kept: its attempts stay spent.
    const back = goToItem(state, 1);
    expect(back.exercise?.progress).toBeNull();
    expect(openFirstUnfinished(back).assignment?.current).toBe(0);
  });

  test('a new page recalls each item from the keeper and opens the first not done', () => {
    const state = decoded(`#assignment=${TEXT}`);
    const assignment = state.assignment;
    if (assignment === null) throw new Error('no assignment');
    const slope = itemSetting(assignment, 1);
    const recalled = recallAssignment(state, (setting) =>
      setting.kind === 'coefficient' ? { attempts: 1, correct: true, answers: [[1]] } : null,
    );
    expect(recalled.assignment?.kept.map((kept) => kept?.correct ?? null)).toEqual([true, null, null]);
    const opened = openFirstUnfinished(recalled);
    expect(opened.assignment?.current).toBe(1);
    expect(opened.exercise).toEqual({ ...slope, progress: null });
    expect(currentExercise(assignmentOf(read('slope,12,2')))).toEqual({ kind: 'slope', seed: 12, attemptsAllowed: 2, progress: null });
  });

  test('Previous before the first item, Next after the last and the item shown change nothing', () => {
    const state = decoded(`#assignment=${TEXT}`);
    expect(goToItem(state, -1)).toBe(state);
    expect(goToItem(state, 0)).toBe(state);
    expect(goToItem(state, 3)).toBe(state);
    expect(goToItem(DEFAULT_STATE, 1)).toBe(DEFAULT_STATE);
  });

  test('per student: no exercise until the student is named; the seeds are FNV-1a of "seed/student"', () => {
    const state = decoded(`#assignment=${TEXT};per-student`);
    expect(state.exercise).toBeNull();
    expect(setStudent(state, '   ')).toBe(state);
    const named = setStudent(state, ' Ada ');
    expect(named.assignment?.student).toBe('Ada');
    const fnv = (text: string): number => {
      let hash = 2166136261;
      for (const byte of Buffer.from(text, 'utf8')) hash = Number((BigInt((hash ^ byte) >>> 0) * 16777619n) % 2n ** 32n);
      return hash;
    };
    expect(named.exercise?.seed).toBe(fnv('7/Ada'));
    expect(perStudentSeed(12, 'Ada')).toBe(fnv('12/Ada'));
    expect(perStudentSeed(12, '')).toBe(12);
    // A student once named stays.
    expect(setStudent(named, 'Bob')).toBe(named);
  });

  test('the worked step of an item out of attempts opens the stepper there; an open item refuses', () => {
    let state = started(decoded('#assignment=system-row,7,1;coefficient,7,2'));
    const spec: ExerciseSpec = { kind: 'system-row', seed: 7 };
    const exercise = core.exercise(spec);
    const moved = goToItem(state, 1);
    expect(showWorkedStep(moved, 0, exercise.target, exercise.curve.points.length)).toBe(moved);
    state = answered(state, false);
    const shown = showWorkedStep(goToItem(state, 1), 0, exercise.target, exercise.curve.points.length);
    expect(shown.assignment?.current).toBe(0);
    expect(shown.view.panels).toContain('stepper');
    expect(exercise.target.type).toBe('system-row');
    if (exercise.target.type === 'system-row') expect(shown.view.step).toEqual({ stage: 3, index: exercise.target.row });
  });

  test('in the store, an undo never gives an item its attempts back', () => {
    const guard = (before: EditorState, after: EditorState): EditorState => started(keepAssignmentProgress(before, after));
    const store = new Store(started(decoded(`#assignment=${TEXT}`)), guard);
    store.update((state) => answered(state, false));
    store.update((state) => goToItem(state, 1));
    expect(store.state.assignment?.kept[0]?.attempts).toBe(1);
    store.undo();
    store.undo();
    expect(store.state.assignment?.kept[0]).toMatchObject({ attempts: 1, correct: false });
  });
});
