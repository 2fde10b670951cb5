/**
 * The editor's point edits (web/src/canvas/curve-edits.ts): custom knots kept in step with the
 * points, and the editor's limit of MAX_POINTS points.
 */
import { describe, expect, test } from 'vitest';
import { appendPoint, insertPoint, setEndSlopeComponent, steppedSelection } from '../web/src/canvas/curve-edits';
import { DEFAULT_STATE, MAX_POINTS, type EditorState } from '../web/src/state/state';

function withPoints(count: number): EditorState {
  const points = Array.from({ length: count }, (_, i) => [i, (i * 7) % 3] as const);
  return { ...DEFAULT_STATE, points, knots: points.map((_, i) => i), parametrization: 'custom' };
}

describe('adding points', () => {
  test('inserting on an interval puts the point and its knot between the neighbours', () => {
    const next = insertPoint(withPoints(3), 1, [1.5, 9], 0.25);
    expect(next.points).toEqual([[0, 0], [1, 1], [1.5, 9], [2, 2]]);
    expect(next.knots).toEqual([0, 1, 1.25, 2]);
    expect(next.selectedPoint).toBe(2);
  });

  test('appending continues the last knot step', () => {
    const next = appendPoint(withPoints(3), [5, 5]);
    expect(next.points.at(-1)).toEqual([5, 5]);
    expect(next.knots).toEqual([0, 1, 2, 3]);
  });

  test(`a curve of MAX_POINTS (${MAX_POINTS}) points takes no more`, () => {
    const full = withPoints(MAX_POINTS);
    expect(appendPoint(full, [1, 1])).toBe(full);
    expect(insertPoint(full, 0, [0.5, 0.5], 0.5)).toBe(full);
    expect(appendPoint(withPoints(MAX_POINTS - 1), [1, 1]).points).toHaveLength(MAX_POINTS);
  });
});

describe('the keyboard’s selection inside the canvas', () => {
  test('the next and previous point start at the first or last, and stop at the ends', () => {
    expect(steppedSelection(null, 5, 1)).toBe(0);
    expect(steppedSelection(null, 5, -1)).toBe(4);
    expect(steppedSelection(2, 5, 1)).toBe(3);
    expect(steppedSelection(2, 5, -1)).toBe(1);
    expect(steppedSelection(4, 5, 1)).toBe(4);
    expect(steppedSelection(0, 5, -1)).toBe(0);
    // A selection left over from more points counts as none.
    expect(steppedSelection(7, 5, 1)).toBe(0);
    expect(steppedSelection(null, 0, 1)).toBeNull();
  });
});

describe('typed end slopes', () => {
  test('one component of s0 or s1 changes, the other and the other end stay; the same value changes nothing', () => {
    const state: EditorState = { ...DEFAULT_STATE, end: 'clamped', endSlopes: [[1, 1], [1, -1]] };
    expect(setEndSlopeComponent(state, 0, 1, 0).endSlopes).toEqual([[1, 0], [1, -1]]);
    expect(setEndSlopeComponent(state, 1, 0, -2.5).endSlopes).toEqual([[1, 1], [-2.5, -1]]);
    expect(setEndSlopeComponent(state, 0, 0, 1)).toBe(state);
  });
});
