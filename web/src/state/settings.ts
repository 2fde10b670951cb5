/**
 * The settings the controls and the overlays' controls change: pure functions from a state to the
 * next one. Each returns the same state when the value is the one it has.
 */
import type { Parametrization } from '../core/types';
import { type CurveFamily, type EditorState, type EndCondition, editCurve, editView, type Overlays } from './state';

/** The state with the slope method's family (finite differences, cardinal, the C² spline). */
export function setFamily(state: EditorState, family: CurveFamily): EditorState {
  return editCurve(state, { family });
}

/** The state with the C² spline's end condition. */
export function setEndCondition(state: EditorState, end: EndCondition): EditorState {
  return editCurve(state, { end });
}

/** The state with the cardinal tension c (0 Catmull-Rom, 1 the zigzag). */
export function setTension(state: EditorState, tension: number): EditorState {
  return editCurve(state, { tension });
}

/**
 * The state with a parametrization that computes its knots (uniform, chordal, centripetal);
 * switching to custom knots is useCustomKnots (curve-edits.ts), which also chooses their values.
 */
export function setParametrization(state: EditorState, parametrization: Exclude<Parametrization, 'custom'>): EditorState {
  return editCurve(state, { parametrization });
}

/** The state with the centripetal exponent α. */
export function setAlpha(state: EditorState, alpha: number): EditorState {
  return editCurve(state, { alpha });
}

/** The state with some of the teaching overlays changed (comb, compare, locality, slope inspector). */
export function setOverlays(state: EditorState, change: Partial<Overlays>): EditorState {
  return editView(state, { overlays: { ...state.view.overlays, ...change } });
}

/** The state in presentation mode (for a projector) or out of it. */
export function setPresenting(state: EditorState, present: boolean): EditorState {
  return editView(state, { present });
}
