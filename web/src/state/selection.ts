/**
 * What the student selects and opens, as pure functions from a state to the next one: the selected
 * point or interval (from the canvas, the knot line, a table row, its inputs or the arrow keys) and
 * the open panels (from a panel's heading). Neither is an edit: the views apply them without an
 * undo step.
 */
import { type EditorState, editView, type PanelName } from './state';

/** What a table row stands for: a knot (control point) or an interval. */
export type SelectionKind = 'point' | 'interval';

/** The state with P_index selected, or no point for null (the same state when it already is). */
export function selectPoint(state: EditorState, index: number | null): EditorState {
  return editView(state, { selectedPoint: index });
}

/** The state with interval `index` selected (the same state when it already is). */
export function selectInterval(state: EditorState, index: number): EditorState {
  return editView(state, { selectedInterval: index });
}

/** The state with `index` selected as a point or an interval. */
export function select(state: EditorState, kind: SelectionKind, index: number): EditorState {
  return kind === 'point' ? selectPoint(state, index) : selectInterval(state, index);
}

/** The selected index of `kind` in `state`. */
export function selectedIndex(state: EditorState, kind: SelectionKind): number | null {
  return kind === 'point' ? state.view.selectedPoint : state.view.selectedInterval;
}

/** The state with panel `name` opened when it is closed, and closed when it is open. */
export function togglePanel(state: EditorState, name: PanelName): EditorState {
  const panels = state.view.panels.includes(name) ? state.view.panels.filter((panel) => panel !== name) : [...state.view.panels, name];
  return editView(state, { panels });
}

/**
 * The panels as tabs (one shown at a time): the state with `name` the only open panel, or with
 * none when it already is (a second press on a tab closes it).
 */
export function selectPanelTab(state: EditorState, name: PanelName): EditorState {
  const { panels } = state.view;
  const alone = panels.length === 1 && panels[0] === name;
  return editView(state, { panels: alone ? [] : [name] });
}
