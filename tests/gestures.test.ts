/**
 * The pointer gestures (web/src/views/canvas/gestures.ts), without a DOM: pointer inputs in, the
 * actions the canvas and the knot line carry out, out.
 */
import { describe, expect, test } from 'vitest';
import type { Vec2 } from '../web/src/core/types';
import { type GestureAction, GestureController, type GestureOptions, type PointerInput } from '../web/src/views/canvas/gestures';

const CANVAS: GestureOptions = {
  dragThreshold: { fine: 3, coarse: 8 },
  doubleTap: { ms: 400, px: 12 },
  panAndPinch: true,
  coalescePrefix: 'canvas-drag',
};

const KNOT_LINE: GestureOptions = {
  dragThreshold: { fine: 0, coarse: 0 },
  doubleTap: null,
  panAndPinch: false,
  coalescePrefix: 'knot-drag',
};

type Actions = GestureAction<string, string>[];

/** A pointer input: the mouse's main button unless told otherwise. */
function at(position: Vec2, change: Partial<PointerInput> = {}): PointerInput {
  return { id: 1, type: 'mouse', button: 0, position, time: 0, ...change };
}

/** The kinds of `actions`, in order. */
function kinds(actions: Actions): string[] {
  return actions.map((action) => action.kind);
}

describe('a press on a grab', () => {
  test('grabs at once, drags once the pointer has moved past the threshold, in one coalesced step, and drops on release', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    expect(gestures.press(at([10, 10]), { grab: 'P2' })).toEqual([{ kind: 'grab', grab: 'P2', position: [10, 10] }]);
    expect(gestures.state).toBe('grabbed');
    expect(gestures.grab).toBe('P2');
    // 2.9 px: still a press (a click), not a drag.
    expect(gestures.move(at([12.9, 10]))).toEqual([]);
    const first = gestures.move(at([13, 10]));
    const second = gestures.move(at([20, 4]));
    expect(first).toEqual([{ kind: 'drag', grab: 'P2', start: [10, 10], position: [13, 10], coalesce: 'canvas-drag-1' }]);
    expect(second).toEqual([{ kind: 'drag', grab: 'P2', start: [10, 10], position: [20, 4], coalesce: 'canvas-drag-1' }]);
    expect(gestures.state).toBe('dragging');
    expect(gestures.release(at([20, 4]))).toEqual([{ kind: 'drop', grab: 'P2', released: true, moved: true }]);
    expect(gestures.state).toBe('idle');
    expect(gestures.grab).toBeNull();
    // The next drag is another undo step.
    gestures.press(at([0, 0]), { grab: 'P0' });
    expect(gestures.move(at([0, 50]))).toMatchObject([{ kind: 'drag', coalesce: 'canvas-drag-2' }]);
  });

  test('a finger needs a longer move (8 px) than a mouse or pen (3 px)', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    const finger = { type: 'touch' };
    gestures.press(at([0, 0], finger), { grab: 'P1' });
    expect(gestures.move(at([5, 5], finger))).toEqual([]);
    expect(kinds(gestures.move(at([6, 6], finger)))).toEqual(['drag']);
  });

  test('a cancel drops without a release, and a press not moved drops unmoved', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    gestures.press(at([0, 0]), { grab: 'P1' });
    gestures.move(at([10, 0]));
    expect(gestures.cancel(at([10, 0]))).toEqual([{ kind: 'drop', grab: 'P1', released: false, moved: true }]);
    gestures.press(at([0, 0]), { grab: 'P1' });
    expect(gestures.release(at([1, 0]))).toEqual([{ kind: 'drop', grab: 'P1', released: true, moved: false }]);
  });

  test('the knot line drags from the first move, takes only the main button and ignores a second finger', () => {
    const gestures = new GestureController<string, never>(KNOT_LINE);
    expect(gestures.accepts(at([0, 0], { button: 1 }))).toBe(false);
    expect(gestures.press(at([0, 0], { button: 1 }), { grab: 'u1' })).toEqual([]);
    gestures.press(at([0, 0]), { grab: 'u1' });
    expect(gestures.move(at([0.5, 0]))).toEqual([{ kind: 'drag', grab: 'u1', start: [0, 0], position: [0.5, 0], coalesce: 'knot-drag-1' }]);
    expect(gestures.press(at([40, 0], { id: 2, type: 'touch' }), null)).toEqual([]);
    expect(gestures.move(at([60, 0], { id: 2, type: 'touch' }))).toEqual([]);
    expect(gestures.release(at([60, 0], { id: 2, type: 'touch' }))).toEqual([]);
    expect(gestures.state).toBe('dragging');
    expect(kinds(gestures.release(at([0.5, 0])))).toEqual(['drop']);
  });
});

describe('a press on empty space', () => {
  test('pans by the pointer’s movement once past the threshold, and is then no tap', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    expect(gestures.press(at([10, 10]), { tap: 'nothing' })).toEqual([]);
    expect(gestures.state).toBe('pressed');
    expect(gestures.move(at([11, 11]))).toEqual([]);
    expect(gestures.move(at([15, 10]))).toEqual([{ kind: 'pan', dx: 5, dy: 0 }]);
    expect(gestures.move(at([15, 30]))).toEqual([{ kind: 'pan', dx: 0, dy: 20 }]);
    expect(gestures.state).toBe('panning');
    expect(gestures.release(at([15, 30]))).toEqual([]);
  });

  test('the middle button pans at once and taps nothing', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    const middle = { button: 1 };
    expect(gestures.startsGesture(at([0, 0], middle))).toBe(false);
    gestures.press(at([0, 0], middle), null);
    expect(gestures.state).toBe('panning');
    expect(gestures.move(at([1, 0], middle))).toEqual([{ kind: 'pan', dx: 1, dy: 0 }]);
    expect(gestures.release(at([1, 0], middle))).toEqual([]);
  });

  test('a release without a move is a tap; a second within 400 ms and 12 px a double tap; a third a tap again', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    const click = (position: Vec2, time: number, target: string): Actions => {
      gestures.press(at(position, { time }), { tap: target });
      return gestures.release(at(position, { time: time + 50 }));
    };
    expect(click([100, 100], 0, 'interval 2')).toEqual([{ kind: 'tap', target: 'interval 2', position: [100, 100] }]);
    expect(click([108, 106], 300, 'interval 2')).toEqual([{ kind: 'double-tap', target: 'interval 2', position: [108, 106] }]);
    expect(kinds(click([108, 106], 500, 'interval 2'))).toEqual(['tap']);
    // Too late (more than 400 ms after the last tap's release) or too far (more than 12 px): taps.
    expect(kinds(click([108, 106], 1000, 'nothing'))).toEqual(['tap']);
    expect(kinds(click([130, 106], 1100, 'nothing'))).toEqual(['tap']);
  });

  test('a right click is not taken', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    expect(gestures.accepts(at([0, 0], { button: 2 }))).toBe(false);
    expect(gestures.press(at([0, 0], { button: 2 }), { tap: 'nothing' })).toEqual([]);
    expect(gestures.release(at([0, 0], { button: 2 }))).toEqual([]);
    expect(gestures.state).toBe('idle');
  });
});

describe('two fingers', () => {
  test('pinch by the ratio of their distances about their midpoint; the remaining finger does nothing until lifted', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    const finger = (id: number, position: Vec2): PointerInput => at(position, { id, type: 'touch' });
    gestures.press(finger(1, [100, 100]), { tap: 'nothing' });
    expect(gestures.startsGesture(finger(2, [200, 100]))).toBe(false);
    expect(gestures.press(finger(2, [200, 100]), null)).toEqual([{ kind: 'pinch-start', middle: [150, 100] }]);
    expect(gestures.state).toBe('pinching');
    expect(gestures.move(finger(2, [300, 100]))).toEqual([{ kind: 'pinch', middle: [200, 100], ratio: 2 }]);
    // A third finger is ignored.
    expect(gestures.press(finger(3, [0, 0]), null)).toEqual([]);
    expect(gestures.release(finger(3, [0, 0]))).toEqual([]);
    expect(gestures.release(finger(2, [300, 100]))).toEqual([]);
    expect(gestures.state).toBe('pinching');
    expect(gestures.move(finger(1, [140, 100]))).toEqual([]);
    expect(gestures.release(finger(1, [140, 100]))).toEqual([]);
    expect(gestures.state).toBe('idle');
  });

  test('a second finger during a drag drops it (no release) before the pinch', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    gestures.press(at([0, 0], { type: 'touch' }), { grab: 'P3' });
    gestures.move(at([20, 0], { type: 'touch' }));
    expect(gestures.press(at([40, 0], { id: 2, type: 'touch' }), null)).toEqual([
      { kind: 'drop', grab: 'P3', released: false, moved: true },
      { kind: 'pinch-start', middle: [30, 0] },
    ]);
  });

  test('fingers on one spot divide by 1 px, not 0', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    gestures.press(at([5, 5], { type: 'touch' }), { tap: 'nothing' });
    gestures.press(at([5, 5], { id: 2, type: 'touch' }), null);
    expect(gestures.move(at([8, 9], { id: 2, type: 'touch' }))).toEqual([{ kind: 'pinch', middle: [6.5, 7], ratio: 5 }]);
  });
});

describe('no button pressed', () => {
  test('a move is a hover; a move of a pointer not pressed during a gesture is nothing', () => {
    const gestures = new GestureController<string, string>(CANVAS);
    expect(gestures.move(at([3, 4]))).toEqual([{ kind: 'hover', position: [3, 4] }]);
    gestures.press(at([0, 0]), { grab: 'P0' });
    expect(gestures.move(at([50, 50], { id: 7, type: 'pen' }))).toEqual([]);
  });
});
