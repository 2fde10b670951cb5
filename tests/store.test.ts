/**
 * The store (web/src/state/store.ts): one undo step per gesture, and every change, undo and redo
 * included, through the one guard; an undo gives the curve and the view of its step back but keeps
 * the exercise's progress, so that no undo returns an attempt.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { loadSplineCore, type SplineCore } from '../web/src/core';
import { movePoint } from '../web/src/state/curve-edits';
import { keepExerciseCurve, recordAnswer, setExercise, withExerciseCurve } from '../web/src/state/exercise';
import { selectPoint } from '../web/src/state/selection';
import { setTension } from '../web/src/state/settings';
import { DEFAULT_STATE, type EditorState } from '../web/src/state/state';
import { Store } from '../web/src/state/store';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** A "make it so" exercise whose goal lets the points move, started on the core's curve. */
function pointsExercise(): EditorState {
  for (let seed = 0; seed < 64; seed += 1) {
    const exercise = core.curveExercise({ kind: 'make-it-so', seed });
    if (exercise.kind !== 'make-it-so' || exercise.editable !== 'points') continue;
    return withExerciseCurve(setExercise(DEFAULT_STATE, { kind: 'make-it-so', seed, attemptsAllowed: 3 }), (spec) =>
      core.anyExercise(spec),
    );
  }
  throw new Error('a seed whose goal moves the points');
}

describe('undo and redo', () => {
  test('a coalesced gesture is one step; a selection is none; redo returns to the edit', () => {
    const store = new Store(DEFAULT_STATE);
    for (const y of [0.1, 0.2, 0.3]) store.update((state) => movePoint(state, 1, [0, y]), { coalesce: 'drag' });
    store.endGesture();
    store.update((state) => selectPoint(state, 2), { history: false });
    expect(store.stepCount).toBe(1);
    store.undo();
    expect(store.state.curve).toBe(DEFAULT_STATE.curve);
    expect(store.canUndo).toBe(false);
    store.redo();
    expect(store.state.curve.points[1]).toEqual([0, 0.3]);
  });

  test('an edit that changes nothing is no step, and the state stays the same object', () => {
    const store = new Store(DEFAULT_STATE);
    store.update((state) => setTension(state, DEFAULT_STATE.curve.tension));
    store.update((state) => ({ ...state }));
    expect(store.state).toBe(DEFAULT_STATE);
    expect(store.canUndo).toBe(false);
  });

  test('undo and redo pass the guard: what it refuses stays as it is, and the step stays to undo', () => {
    const noZeroTension = new Store(DEFAULT_STATE, (before, after) => (after.curve.tension === 0 ? before : after));
    noZeroTension.update((state) => setTension(state, 0.5));
    noZeroTension.undo();
    expect(noZeroTension.state.curve.tension).toBe(0.5);
    expect(noZeroTension.canUndo).toBe(true);
  });
});

describe('undo in an exercise', () => {
  test('a drag, a wrong check, then undo: the drag is undone, the attempt stays spent', () => {
    const started = pointsExercise();
    const store = new Store(started, keepExerciseCurve);
    const [x, y] = started.curve.points[1] ?? [0, 0];
    store.update((state) => movePoint(state, 1, [x + 0.5, y]), { coalesce: 'drag' });
    store.endGesture();
    expect(store.state.curve.points[1]).toEqual([x + 0.5, y]);
    const exercise = core.curveExercise({ kind: 'make-it-so', seed: started.exercise?.seed ?? 0 });
    if (exercise.kind !== 'make-it-so') throw new Error('kind 6');
    const grade = core.checkMakeItSo(exercise, { points: store.state.curve.points, tension: store.state.curve.tension });
    expect(grade.correct).toBe(false);
    store.update((state) => recordAnswer(state, grade, store.state.curve.points.flat(), null), { history: false });
    expect(store.state.exercise?.progress?.attempts).toBe(1);
    store.undo();
    expect(store.state.curve.points).toEqual(started.curve.points);
    expect(store.state.exercise?.progress?.attempts).toBe(1);
    store.redo();
    expect(store.state.curve.points[1]).toEqual([x + 0.5, y]);
    expect(store.state.exercise?.progress?.attempts).toBe(1);
  });
});
