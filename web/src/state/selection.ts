/**
 * Selecting on the canvas, the knot line and the panels: pure functions from a state to the next
 * one. A selection is not an edit of the curve (the views update with `history: false`); each
 * function returns the same state when nothing changes, so that no frame is made for nothing.
 */
import type { EditorState } from './state';

/** The state with point `index` selected (null: none). */
export function selectPoint(state: EditorState, index: number | null): EditorState {
  return state.selectedPoint === index ? state : { ...state, selectedPoint: index };
}

/** The state with interval `index` selected and no point: a click on the curve. */
export function selectInterval(state: EditorState, index: number): EditorState {
  return state.selectedInterval === index && state.selectedPoint === null ? state : { ...state, selectedInterval: index, selectedPoint: null };
}
