/**
 * The editor's point edits (web/src/state/curve-edits.ts and point-edits.ts): custom knots kept in
 * step with the points, the editor's limit of MAX_POINTS points, and the limit of every number.
 */
import { describe, expect, test } from 'vitest';
import { beyondLimitMessage, MAX_MAGNITUDE, pointSubject } from '../web/src/core/limits';
import { english } from '../web/src/messages';
import {
  appendPoint,
  insertPoint,
  movePoint,
  setClosed,
  setEndSlope,
  setEndSlopeComponent,
  setKnot,
  steppedSelection,
  useCustomKnots,
} from '../web/src/state/curve-edits';
import { deletePoint, insertPointAfter, setCoordinate } from '../web/src/state/point-edits';
import { type EditorState, MAX_POINTS } from '../web/src/state/state';
import { decodeHash, encodeHash } from '../web/src/state/url';
import { refusalMessage } from '../web/src/ui/number-input';
import { stateWith } from './state-fixture';

function withPoints(count: number): EditorState {
  const points = Array.from({ length: count }, (_, i) => [i, (i * 7) % 3] as const);
  return stateWith({ points, knots: points.map((_, i) => i), parametrization: 'custom' });
}

describe('adding points', () => {
  test('inserting on an interval puts the point and its knot between the neighbours', () => {
    const next = insertPoint(withPoints(3), 1, [1.5, 9], 0.25);
    expect(next.curve.points).toEqual([
      [0, 0],
      [1, 1],
      [1.5, 9],
      [2, 2],
    ]);
    expect(next.curve.knots).toEqual([0, 1, 1.25, 2]);
    expect(next.view.selectedPoint).toBe(2);
  });

  test('appending continues the last knot step', () => {
    const next = appendPoint(withPoints(3), [5, 5]);
    expect(next.curve.points.at(-1)).toEqual([5, 5]);
    expect(next.curve.knots).toEqual([0, 1, 2, 3]);
  });

  test(`a curve of MAX_POINTS (${MAX_POINTS}) points takes no more`, () => {
    const full = withPoints(MAX_POINTS);
    expect(appendPoint(full, [1, 1])).toBe(full);
    expect(insertPoint(full, 0, [0.5, 0.5], 0.5)).toBe(full);
    expect(appendPoint(withPoints(MAX_POINTS - 1), [1, 1]).curve.points).toHaveLength(MAX_POINTS);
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
    const state: EditorState = stateWith({
      end: 'clamped',
      endSlopes: [
        [1, 1],
        [1, -1],
      ],
    });
    expect(setEndSlopeComponent(state, 0, 1, 0).curve.endSlopes).toEqual([
      [1, 0],
      [1, -1],
    ]);
    expect(setEndSlopeComponent(state, 1, 0, -2.5).curve.endSlopes).toEqual([
      [1, 1],
      [-2.5, -1],
    ]);
    expect(setEndSlopeComponent(state, 0, 0, 1)).toBe(state);
  });
});

describe('one limit for every way in', () => {
  test('a drag or a key carries a point, a slope or a knot no further than ±MAX_MAGNITUDE', () => {
    const state = withPoints(3);
    expect(movePoint(state, 1, [5e12, -Infinity]).curve.points[1]).toEqual([MAX_MAGNITUDE, -MAX_MAGNITUDE]);
    expect(appendPoint(state, [-2e9, 3]).curve.points[3]).toEqual([-MAX_MAGNITUDE, 3]);
    expect(setEndSlope(state, 1, [1e300, 0]).curve.endSlopes[1]).toEqual([MAX_MAGNITUDE, 0]);
    expect(setKnot(state, 2, 1e25).curve.knots[2]).toBe(MAX_MAGNITUDE);
    // Within the limit, a value is taken as it is.
    expect(movePoint(state, 1, [-MAX_MAGNITUDE, 0.5]).curve.points[1]).toEqual([-MAX_MAGNITUDE, 0.5]);
  });

  test('the typed field and the link refuse the same value with the same sentence', () => {
    const sentence = english.say(beyondLimitMessage(pointSubject(2, 0), '1e10'));
    expect(sentence).toBe('x of P2 is 1e10, beyond ±1e9: Spline Lab takes coordinates, slopes and knots from -1e9 to 1e9.');
    expect(refusalMessage(english, '1e10', pointSubject(2, 0), 'beyond-limit')).toBe(sentence);
    const link = encodeHash(withPoints(3))
      .replace(/&check=[0-9a-f]+/, '')
      .replace('points=0,0;1,1;2,2', 'points=0,0;1,1;1e10,2');
    expect(decodeHash(link)).toMatchObject({ ok: false, message: sentence });
    // The edge itself is taken, and its link opens.
    const edge = movePoint(withPoints(3), 2, [MAX_MAGNITUDE, 2]);
    expect(decodeHash(encodeHash(edge))).toEqual({ ok: true, state: edge });
  });

  test('tension and α out of [0, 1] in a link get the sentence the core gives', () => {
    expect(decodeHash('#tension=5')).toMatchObject({ ok: false, message: 'The tension c is 5; it must be a number from 0 to 1.' });
    expect(decodeHash('#alpha=-1')).toMatchObject({
      ok: false,
      message: 'The centripetal exponent α is -1; it must be a number from 0 to 1.',
    });
  });
});

describe('the points table’s edits and opening or closing', () => {
  test('a coordinate typed changes that coordinate only', () => {
    const state = withPoints(3);
    expect(setCoordinate(state, 1, 0, 7).curve.points).toEqual([
      [0, 0],
      [7, 1],
      [2, 2],
    ]);
    expect(setCoordinate(state, 1, 1, 7).curve.points).toEqual([
      [0, 0],
      [1, 7],
      [2, 2],
    ]);
    expect(setCoordinate(state, 9, 0, 7)).toBe(state);
  });

  test('inserting after a point puts the midpoint and the middle knot there, selected', () => {
    const next = insertPointAfter(withPoints(3), 0);
    expect(next.curve.points[1]).toEqual([0.5, 0.5]);
    expect(next.curve.knots).toEqual([0, 0.5, 1, 2]);
    expect(next.view.selectedPoint).toBe(1);
    // After the last point of an open curve: the last chord continued by half.
    expect(insertPointAfter(withPoints(3), 2).curve.points[3]).toEqual([2.5, 2.5]);
  });

  test('deleting a point drops its knot and keeps at least two points', () => {
    const next = deletePoint(withPoints(4), 1);
    expect(next.curve.points).toEqual([
      [0, 0],
      [2, 2],
      [3, 0],
    ]);
    expect(next.curve.knots).toEqual([0, 2, 3]);
    expect(next.view.selectedPoint).toBe(1);
    const two = withPoints(2);
    expect(deletePoint(two, 0)).toBe(two);
  });

  test('closing adds the knot of the closing interval, opening drops it', () => {
    const closed = setClosed(withPoints(3), true);
    expect(closed.curve.knots).toEqual([0, 1, 2, 3]);
    expect(setClosed(closed, false).curve.knots).toEqual([0, 1, 2]);
  });

  test('custom knots start from the computed ones when they fit the points, else from 0, 1, 2, ...', () => {
    const uniform: EditorState = stateWith({ parametrization: 'chordal' }, withPoints(3));
    expect(useCustomKnots(uniform, [0, 1.5, 4]).curve.knots).toEqual([0, 1.5, 4]);
    expect(useCustomKnots(uniform, [0, 1]).curve.knots).toEqual([0, 1, 2]);
    expect(useCustomKnots(uniform, null).curve.parametrization).toBe('custom');
  });
});
