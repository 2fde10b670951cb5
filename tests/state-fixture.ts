/**
 * States for the tests, written as the settings that differ: `stateWith({ family: 'cardinal',
 * selectedPoint: 2 })` puts each setting in its part of the state (curve, view, exercise), so a
 * test names what it sets, not where the state keeps it.
 */
import { type CurveState, DEFAULT_CURVE, DEFAULT_STATE, type EditorState, type ViewState } from '../web/src/state/state';

/** Settings of any part, by their names in the parts. */
export type StateChange = Partial<CurveState> & Partial<ViewState> & { readonly exercise?: EditorState['exercise'] };

/** `change` cut into the parts of the state it changes. */
export interface StateParts {
  readonly curve: Partial<CurveState>;
  readonly view: Partial<ViewState>;
  readonly exercise?: EditorState['exercise'];
}

/** `change` by part: a curve setting is one DEFAULT_CURVE has, `exercise` is the exercise, the rest the view. */
export function stateParts(change: StateChange): StateParts {
  const curve: Record<string, unknown> = {};
  const view: Record<string, unknown> = {};
  for (const [name, value] of Object.entries(change)) {
    if (name === 'exercise') continue;
    (name in DEFAULT_CURVE ? curve : view)[name] = value;
  }
  return 'exercise' in change ? { curve, view, exercise: change.exercise ?? null } : { curve, view };
}

/** `base` (default: DEFAULT_STATE) with the settings of `change`, each in its part. */
export function stateWith(change: StateChange, base: EditorState = DEFAULT_STATE): EditorState {
  const parts = stateParts(change);
  return {
    curve: { ...base.curve, ...parts.curve },
    view: { ...base.view, ...parts.view },
    exercise: parts.exercise === undefined ? base.exercise : parts.exercise,
    assignment: base.assignment,
  };
}
