/**
 * The settings of the spline family of issue 15: the curve mode (a parametric curve or a function
 * y(x)) and Kochanek–Bartels's tension, continuity and bias, for every knot and at one knot. Pure
 * functions from a state to the next one; each returns the same state when nothing changes.
 */
import type { CurveMode, KnotShape, Vec2 } from '../core/types';
import { type CurveState, type EditorState, editCurve } from './state';

/**
 * The state in `mode`. Entering function mode sorts the points by x (stably: the knots of y(x)
 * are the x values, left to right) and opens the curve; the selected point and each knot's own
 * shape go with their point. Equal x stay, for the core to name.
 */
export function setCurveMode(state: EditorState, mode: CurveMode): EditorState {
  if (state.curve.mode === mode) return state;
  if (mode === 'curve') return editCurve(state, { mode });
  const { curve, view } = state;
  const order = curve.points.map((_, index) => index).sort((a, b) => (curve.points[a] as Vec2)[0] - (curve.points[b] as Vec2)[0]);
  const moved = order.some((from, to) => from !== to);
  return {
    ...state,
    curve: {
      ...curve,
      mode,
      closed: false,
      points: moved ? order.map((from) => curve.points[from] as Vec2) : curve.points,
      knotShapes: moved && curve.knotShapes.length > 0 ? trimmed(order.map((from) => curve.knotShapes[from] ?? null)) : curve.knotShapes,
    },
    view: moved
      ? { ...view, selectedPoint: view.selectedPoint === null ? null : order.indexOf(view.selectedPoint), selectedInterval: null }
      : view,
  };
}

/** The state with Kochanek–Bartels's continuity c at every knot without its own. */
export function setContinuity(state: EditorState, continuity: number): EditorState {
  return editCurve(state, { continuity });
}

/** The state with Kochanek–Bartels's bias b at every knot without its own. */
export function setBias(state: EditorState, bias: number): EditorState {
  return editCurve(state, { bias });
}

/** Knot `index`'s tension, continuity and bias: its own, or the state's defaults. */
export function knotShapeAt(curve: CurveState, index: number): KnotShape {
  return curve.knotShapes[index] ?? { tension: curve.tension, continuity: curve.continuity, bias: curve.bias };
}

/**
 * The state with one of knot `index`'s parameters set: the knot takes its own shape, starting from
 * the defaults. A knot whose own shape comes back to the defaults keeps it as its own.
 */
export function setKnotShape(state: EditorState, index: number, change: Partial<KnotShape>): EditorState {
  if (index < 0 || index >= state.curve.points.length) return state;
  const current = knotShapeAt(state.curve, index);
  const next = { ...current, ...change };
  const own = state.curve.knotShapes[index] ?? null;
  if (own !== null && next.tension === own.tension && next.continuity === own.continuity && next.bias === own.bias) return state;
  const shapes = Array.from({ length: Math.max(state.curve.knotShapes.length, index + 1) }, (_, i) => state.curve.knotShapes[i] ?? null);
  shapes[index] = next;
  return editCurve(state, { knotShapes: shapes });
}

/** The knots' own shapes with a point inserted at `index` (it has none of its own). */
export function shapesWithPointInserted(shapes: CurveState['knotShapes'], index: number): CurveState['knotShapes'] {
  return index >= shapes.length ? shapes : [...shapes.slice(0, index), null, ...shapes.slice(index)];
}

/** The knots' own shapes without point `index`'s. */
export function shapesWithPointDeleted(shapes: CurveState['knotShapes'], index: number): CurveState['knotShapes'] {
  return index >= shapes.length ? shapes : trimmed(shapes.filter((_, i) => i !== index));
}

/** `shapes` without the nulls at the end, so that a state without own shapes has the empty list. */
function trimmed(shapes: readonly (KnotShape | null)[]): (KnotShape | null)[] {
  let end = shapes.length;
  while (end > 0 && shapes[end - 1] === null) end -= 1;
  return shapes.slice(0, end);
}
