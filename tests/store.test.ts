/**
 * The store (web/src/state/store.ts): one undo step per gesture, no step for an edit that changes
 * nothing, and every change, undo and redo included, through the one guard (undo in an exercise:
 * tests/progress.test.ts).
 */
import { describe, expect, test } from 'vitest';
import { movePoint } from '../web/src/state/curve-edits';
import { selectPoint } from '../web/src/state/selection';
import { setTension } from '../web/src/state/settings';
import { DEFAULT_STATE } from '../web/src/state/state';
import { Store } from '../web/src/state/store';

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
