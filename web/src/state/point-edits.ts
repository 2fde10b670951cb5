/**
 * Edits of the control points made from the points table: pure functions from a state to the
 * next one, keeping custom knots (n open, n + 1 closed) in step with the points. Moving and
 * inserting are in curve-edits.ts; deleting is here.
 */

import type { Vec2 } from '../core/types';
import { appendPoint, insertPoint, knotCount, movePoint } from './curve-edits';
import { shapesWithPointDeleted } from './family-edits';
import type { EditorState } from './state';

/** The fewest points the table lets a student keep: a single straight segment. */
export const MIN_KEPT_POINTS = 2;

/** ū of the midpoint of an interval. */
const MIDPOINT_UBAR = 1 / 2;

/** Where a point is added when there is only one: this far to its right. */
const LONE_POINT_OFFSET: Vec2 = [1, 0];

/** The state with coordinate `axis` (0 for x, 1 for y) of P_index set to `value`. */
export function setCoordinate(state: EditorState, index: number, axis: 0 | 1, value: number): EditorState {
  const point = state.curve.points[index];
  if (point === undefined) return state;
  return movePoint(state, index, axis === 0 ? [value, point[1]] : [point[0], value]);
}

/**
 * The state with a point inserted after P_i (i = the selection, or the last point) and selected:
 * the midpoint (P_i + P_{i+1})/2, with the knot (u_i + u_{i+1})/2 (ū = 1/2). After the last point
 * of an open curve, which has no next point, it continues the last chord by half:
 * P_i + (P_i - P_{i-1})/2.
 */
export function insertPointAfter(state: EditorState, selected: number | null): EditorState {
  const { points } = state.curve;
  const n = points.length;
  if (n === 0) return state;
  const i = selected !== null && selected >= 0 && selected < n ? selected : n - 1;
  const current = points[i] as Vec2;
  const next = i + 1 < n ? points[i + 1] : state.curve.closed ? points[0] : undefined;
  if (next === undefined) return appendPoint(state, continueChord(points[i - 1], current));
  return insertPoint(state, i, midpoint(current, next), MIDPOINT_UBAR);
}

/**
 * The state without P_index and its knot u_index (when the knots are in step with the points, as
 * the canvas's edits keep them); the selection moves to the point after it.
 */
export function deletePoint(state: EditorState, index: number): EditorState {
  const n = state.curve.points.length;
  if (index < 0 || index >= n || n <= MIN_KEPT_POINTS) return state;
  const remaining = n - 1;
  const intervalCount = state.curve.closed ? remaining : remaining - 1;
  const { curve, view } = state;
  const { knots } = curve;
  const { selectedInterval } = view;
  return {
    ...state,
    curve: {
      ...curve,
      points: curve.points.filter((_, i) => i !== index),
      knots: knots.length === knotCount(n, curve.closed) ? knots.filter((_, i) => i !== index) : knots,
      knotShapes: shapesWithPointDeleted(curve.knotShapes, index),
    },
    view: {
      ...view,
      selectedPoint: Math.min(index, remaining - 1),
      selectedInterval: selectedInterval !== null && selectedInterval < intervalCount ? selectedInterval : null,
    },
  };
}

function midpoint(a: Vec2, b: Vec2): Vec2 {
  return [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
}

/** P + (P - previous)/2, or P moved by LONE_POINT_OFFSET when there is no previous point. */
function continueChord(previous: Vec2 | undefined, point: Vec2): Vec2 {
  if (previous === undefined) return [point[0] + LONE_POINT_OFFSET[0], point[1] + LONE_POINT_OFFSET[1]];
  return [point[0] + (point[0] - previous[0]) / 2, point[1] + (point[1] - previous[1]) / 2];
}
