/**
 * The named state changes of the controls and the overlays' controls (web/src/state/settings.ts),
 * with a panel toggled (state/selection.ts) among them: each changes its one field, keeps the rest,
 * and gives back the same state when nothing changes (so that no frame is made for nothing).
 */
import { describe, expect, test } from 'vitest';
import { togglePanel } from '../web/src/state/selection';
import {
  setAlpha,
  setEndCondition,
  setFamily,
  setOverlays,
  setParametrization,
  setPresenting,
  setTension,
} from '../web/src/state/settings';
import { comparedCurve, DEFAULT_STATE, type EditorState } from '../web/src/state/state';

/** The fields of the parts of `after` that differ from `before`'s; a part that is `before`'s own object has none. */
function changedFields(before: EditorState, after: EditorState): string[] {
  return (['curve', 'view'] as const).flatMap((part) => {
    const [was, now] = [before[part] as unknown as Record<string, unknown>, after[part] as unknown as Record<string, unknown>];
    return was === now ? [] : Object.keys(now).filter((field) => was[field] !== now[field]);
  });
}

describe('settings', () => {
  test.each([
    ['family', (state: EditorState) => setFamily(state, 'cardinal')],
    ['end', (state: EditorState) => setEndCondition(state, 'not-a-knot')],
    ['tension', (state: EditorState) => setTension(state, 0.5)],
    ['parametrization', (state: EditorState) => setParametrization(state, 'chordal')],
    ['alpha', (state: EditorState) => setAlpha(state, 0.25)],
    ['overlays', (state: EditorState) => setOverlays(state, { comb: true })],
    ['panels', (state: EditorState) => togglePanel(state, 'stepper')],
    ['present', (state: EditorState) => setPresenting(state, true)],
  ])('%s: only that field changes', (field, edit) => {
    expect(changedFields(DEFAULT_STATE, edit(DEFAULT_STATE))).toEqual([field]);
  });

  test('a setting of the view keeps the curve object, and one of the curve keeps the view object', () => {
    for (const edit of [
      setOverlays(DEFAULT_STATE, { comb: true }),
      togglePanel(DEFAULT_STATE, 'stepper'),
      setPresenting(DEFAULT_STATE, true),
    ]) {
      expect(edit.curve).toBe(DEFAULT_STATE.curve);
    }
    for (const edit of [setFamily(DEFAULT_STATE, 'cardinal'), setTension(DEFAULT_STATE, 0.5), setAlpha(DEFAULT_STATE, 0.25)]) {
      expect(edit.view).toBe(DEFAULT_STATE.view);
    }
  });

  test('the value a state has already gives back the same state', () => {
    expect(setFamily(DEFAULT_STATE, DEFAULT_STATE.curve.family)).toBe(DEFAULT_STATE);
    expect(setEndCondition(DEFAULT_STATE, DEFAULT_STATE.curve.end)).toBe(DEFAULT_STATE);
    expect(setTension(DEFAULT_STATE, DEFAULT_STATE.curve.tension)).toBe(DEFAULT_STATE);
    expect(setAlpha(DEFAULT_STATE, DEFAULT_STATE.curve.alpha)).toBe(DEFAULT_STATE);
    expect(setParametrization(DEFAULT_STATE, 'uniform')).toBe(DEFAULT_STATE);
    expect(setPresenting(DEFAULT_STATE, false)).toBe(DEFAULT_STATE);
  });

  test('a panel toggled twice is closed again, the others kept in order', () => {
    const opened = togglePanel(DEFAULT_STATE, 'plots');
    expect(opened.view.panels).toEqual([...DEFAULT_STATE.view.panels, 'plots']);
    expect(togglePanel(opened, 'plots').view.panels).toEqual(DEFAULT_STATE.view.panels);
    expect(togglePanel(DEFAULT_STATE, 'points').view.panels).toEqual(DEFAULT_STATE.view.panels.filter((panel) => panel !== 'points'));
  });

  test('overlays change one flag and keep the others and the compared curve', () => {
    const compare = { family: 'cardinal', end: 'natural', parametrization: 'chordal' } as const;
    const state = setOverlays(setOverlays(DEFAULT_STATE, { compare }), { locality: true });
    expect(state.view.overlays).toEqual({ ...DEFAULT_STATE.view.overlays, compare, locality: true });
    expect(comparedCurve(state.curve, state.view.overlays.compare)).toEqual({
      ...state.curve,
      family: 'cardinal',
      end: 'natural',
      parametrization: 'chordal',
    });
    expect(comparedCurve(DEFAULT_STATE.curve, DEFAULT_STATE.view.overlays.compare)).toBeNull();
  });
});
