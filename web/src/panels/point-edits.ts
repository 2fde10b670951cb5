/**
 * Edits of the control points made from the points table: pure functions from a state to the
 * next one, keeping custom knots (n open, n + 1 closed) in step with the points.
 */
import type { Vec2 } from '../core/types';
import type { EditorState } from '../state/state';

/** The fewest points the table lets a student keep: a single straight segment. */
export const MIN_KEPT_POINTS = 2;

/** Where a point is added when there is only one: this far to its right. */
const LONE_POINT_OFFSET: Vec2 = [1, 0];

/** The state with coordinate `axis` (0 for x, 1 for y) of P_index set to `value`. */
export function setCoordinate(state: EditorState, index: number, axis: 0 | 1, value: number): EditorState {
  const point = state.points[index];
  if (point === undefined || point[axis] === value) return state;
  const moved: Vec2 = axis === 0 ? [value, point[1]] : [point[0], value];
  return { ...state, points: state.points.map((p, i) => (i === index ? moved : p)) };
}

/**
 * The state with a point inserted after P_i (i = the selection, or the last point) and selected:
 * the midpoint (P_i + P_{i+1})/2 with the knot (u_i + u_{i+1})/2. After the last point of an open
 * curve, which has no next point, it continues the last chord by half: P_i + (P_i - P_{i-1})/2.
 */
export function insertPointAfter(state: EditorState, selected: number | null): EditorState {
  const { points, knots } = state;
  const n = points.length;
  if (n === 0) return state;
  const i = selected !== null && selected >= 0 && selected < n ? selected : n - 1;
  const current = points[i] as Vec2;
  const next = i + 1 < n ? points[i + 1] : state.closed ? points[0] : undefined;
  const inserted: Vec2 = next !== undefined ? midpoint(current, next) : continueChord(points[i - 1], current);
  const nextKnot = knots[i + 1];
  const knot = (knots[i] ?? 0) + (nextKnot !== undefined ? (nextKnot - (knots[i] ?? 0)) / 2 : halfPreviousStep(knots, i));
  return {
    ...state,
    points: [...points.slice(0, i + 1), inserted, ...points.slice(i + 1)],
    knots: state.parametrization === 'custom' ? [...knots.slice(0, i + 1), knot, ...knots.slice(i + 1)] : state.knots,
    selectedPoint: i + 1,
  };
}

/** The state without P_index (and its custom knot); the selection moves to the point after it. */
export function deletePoint(state: EditorState, index: number): EditorState {
  const n = state.points.length;
  if (index < 0 || index >= n || n <= MIN_KEPT_POINTS) return state;
  const remaining = n - 1;
  const intervalCount = state.closed ? remaining : remaining - 1;
  const { selectedInterval } = state;
  return {
    ...state,
    points: state.points.filter((_, i) => i !== index),
    knots: state.parametrization === 'custom' ? state.knots.filter((_, i) => i !== index) : state.knots,
    selectedPoint: Math.min(index, remaining - 1),
    selectedInterval: selectedInterval !== null && selectedInterval < intervalCount ? selectedInterval : null,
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

/** Half the knot step before u_i (1/2 when there is none), for a knot after the last one. */
function halfPreviousStep(knots: readonly number[], i: number): number {
  const current = knots[i];
  const previous = knots[i - 1];
  return current !== undefined && previous !== undefined ? (current - previous) / 2 : 1 / 2;
}
