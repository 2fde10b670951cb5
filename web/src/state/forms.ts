/**
 * What the Forms panel changes: the ū of its de Casteljau construction. Like the stepper's ū, a
 * view setting rather than an edit of the curve: the panel applies it without an undo step.
 */
import { type EditorState, editView } from './state';

/** The state with the de Casteljau construction at ū = `ubar`, kept in [0, 1]; the same state for a value that is not a finite number. */
export function setFormsUbar(state: EditorState, ubar: number): EditorState {
  if (!Number.isFinite(ubar)) return state;
  const kept = Math.min(1, Math.max(0, ubar));
  return editView(state, { formsUbar: kept });
}

/** The interval the Forms panel shows: the selected one while it is on a curve of `intervalCount` intervals, else the first (null: no interval). */
export function formsInterval(state: EditorState, intervalCount: number): number | null {
  if (intervalCount <= 0) return null;
  const selected = state.view.selectedInterval;
  return selected !== null && selected < intervalCount ? selected : 0;
}

/** Whether the Forms panel, and with it the de Casteljau construction on the canvas, is open. */
export function formsAreOpen(state: EditorState): boolean {
  return state.view.panels.includes('forms');
}
