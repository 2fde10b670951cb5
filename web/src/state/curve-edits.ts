/**
 * Edits made on the canvas, the knot line and the controls: pure functions from a state to the
 * next one. Custom knots (n for an open curve, n + 1 for a closed one) are kept in step with the
 * points, and are never reordered: a knot that stops increasing is the core's error to report.
 * Every coordinate, slope and knot is clamped to the limit every entry shares (±1e9,
 * core/limits.ts), so that a drag or a key can carry nothing where a link could not follow.
 * (Deleting a point is deletePoint, in point-edits.ts.)
 */
import { clampToLimit } from '../core/limits';
import type { Vec2 } from '../core/types';
import { shapesWithPointInserted } from './family-edits';
import { type EditorState, editCurve, MAX_POINTS } from './state';

/** The knot step used after the last knot when there is no previous step to copy. */
const UNIT_KNOT_STEP = 1;

/** The number of knots a curve of `pointCount` points needs: n open, n + 1 closed. */
export function knotCount(pointCount: number, closed: boolean): number {
  return closed ? pointCount + 1 : pointCount;
}

/** `vector` with each coordinate clamped to ±MAX_MAGNITUDE. */
function clampVector(vector: Vec2): Vec2 {
  const [x, y] = vector;
  const clamped: Vec2 = [clampToLimit(x), clampToLimit(y)];
  return clamped[0] === x && clamped[1] === y ? vector : clamped;
}

/** The state with P_index at `point`, clamped to the limit (unchanged if it is there already). */
export function movePoint(state: EditorState, index: number, target: Vec2): EditorState {
  const point = clampVector(target);
  const current = state.curve.points[index];
  if (current === undefined || (current[0] === point[0] && current[1] === point[1])) return state;
  return editCurve(state, { points: state.curve.points.map((p, i) => (i === index ? point : p)) });
}

/**
 * The state with `point` added after the last point (of an open curve; of a closed one, on the
 * closing interval before P_0), selected. The new knot continues the last knot step.
 */
export function appendPoint(state: EditorState, point: Vec2): EditorState {
  const n = state.curve.points.length;
  if (!state.curve.closed || n === 0) {
    const knots = state.curve.knots;
    const last = knots[n - 1];
    const step = last !== undefined && knots[n - 2] !== undefined ? last - (knots[n - 2] as number) : UNIT_KNOT_STEP;
    const knot = last !== undefined ? last + step : 0;
    return withInsertedPoint(state, n, point, knot, n);
  }
  return insertPoint(state, n - 1, point, 1 / 2);
}

/**
 * The state with `point` inserted on interval `interval` (between P_i and P_{i+1}, or P_{n-1} and
 * P_0 when a closed curve wraps), selected. Its custom knot is u_i + ū h_i, where ū in (0, 1) is
 * where on the interval the point was put, so that the knots keep increasing.
 */
export function insertPoint(state: EditorState, interval: number, point: Vec2, ubar: number): EditorState {
  const start = state.curve.knots[interval];
  const end = state.curve.knots[interval + 1];
  const knot = start !== undefined && end !== undefined ? start + ubar * (end - start) : Number.NaN;
  return withInsertedPoint(state, interval + 1, point, knot, interval + 1);
}

/** Every added point comes through here; a curve of MAX_POINTS points takes no more (unchanged state). */
function withInsertedPoint(state: EditorState, index: number, target: Vec2, unclampedKnot: number, knotIndex: number): EditorState {
  const { curve } = state;
  const { points, knots } = curve;
  if (points.length >= MAX_POINTS) return state;
  const point = clampVector(target);
  const knot = clampToLimit(unclampedKnot);
  const keepKnots = knots.length === knotCount(points.length, curve.closed) && Number.isFinite(knot);
  return {
    ...state,
    curve: {
      ...curve,
      points: [...points.slice(0, index), point, ...points.slice(index)],
      knots: keepKnots ? [...knots.slice(0, knotIndex), knot, ...knots.slice(knotIndex)] : knots,
      knotShapes: shapesWithPointInserted(curve.knotShapes, index),
    },
    view: { ...state.view, selectedPoint: index, selectedInterval: null },
  };
}

/** The state with the clamped end slope at the first (`end` 0) or last (1) knot set to `slope`, within the limit (unchanged if it is that already). */
export function setEndSlope(state: EditorState, end: 0 | 1, target: Vec2): EditorState {
  const slope = clampVector(target);
  const [first, last] = state.curve.endSlopes;
  const current = state.curve.endSlopes[end];
  if (current[0] === slope[0] && current[1] === slope[1]) return state;
  return editCurve(state, { endSlopes: end === 0 ? [slope, last] : [first, slope] });
}

/** The state with component `axis` (0 for x′, 1 for y′) of the clamped end slope at `end` set to `value`. */
export function setEndSlopeComponent(state: EditorState, end: 0 | 1, axis: 0 | 1, value: number): EditorState {
  const [x, y] = state.curve.endSlopes[end];
  return setEndSlope(state, end, axis === 0 ? [value, y] : [x, value]);
}

/**
 * The point selected after stepping `step` points from the selection (the keyboard's previous and
 * next point): without a selection, the first point going forwards and the last going backwards;
 * the ends stop it (no wrapping, so a held key settles on the first or last point). Null when
 * there are no points.
 */
export function steppedSelection(selected: number | null, pointCount: number, step: -1 | 1): number | null {
  if (pointCount === 0) return null;
  if (selected === null || selected >= pointCount) return step > 0 ? 0 : pointCount - 1;
  return Math.min(Math.max(selected + step, 0), pointCount - 1);
}

/**
 * The state opened or closed. Custom knots keep their count right: closing adds the knot u_n of
 * the closing interval (one more step like the last), opening drops it.
 */
export function setClosed(state: EditorState, closed: boolean): EditorState {
  if (state.curve.closed === closed) return state;
  const { knots } = state.curve;
  const n = state.curve.points.length;
  let nextKnots = knots;
  if (knots.length === knotCount(n, state.curve.closed)) {
    if (closed) {
      const last = knots[knots.length - 1];
      const previous = knots[knots.length - 2];
      const step = last !== undefined && previous !== undefined ? last - previous : UNIT_KNOT_STEP;
      nextKnots = last === undefined ? knots : [...knots, last + step];
    } else {
      nextKnots = knots.slice(0, n);
    }
  }
  const intervals = closed ? n : n - 1;
  const { selectedInterval } = state.view;
  return {
    ...state,
    curve: { ...state.curve, closed, knots: nextKnots },
    view: selectedInterval !== null && selectedInterval >= intervals ? { ...state.view, selectedInterval: null } : state.view,
  };
}

/**
 * The state switched to custom knots, starting from `computed` (the knots the core computed for
 * the current parametrization) when they fit the points, else from uniform knots 0, 1, 2, ...
 */
export function useCustomKnots(state: EditorState, computed: ArrayLike<number> | null): EditorState {
  if (state.curve.parametrization === 'custom') return state;
  const count = knotCount(state.curve.points.length, state.curve.closed);
  const knots = computed !== null && computed.length === count ? Array.from(computed) : Array.from({ length: count }, (_, i) => i);
  return editCurve(state, { parametrization: 'custom', knots });
}

/** The state with custom knot u_index set to `target` within the limit (no reordering: the core names knots that stop increasing). */
export function setKnot(state: EditorState, index: number, target: number): EditorState {
  const value = clampToLimit(target);
  if (state.curve.knots[index] === undefined || state.curve.knots[index] === value) return state;
  return editCurve(state, { knots: state.curve.knots.map((knot, i) => (i === index ? value : knot)) });
}
