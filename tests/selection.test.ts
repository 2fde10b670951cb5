/**
 * Selections and open panels (web/src/state/selection.ts): what a table row, its inputs, the
 * arrow keys and a panel's heading change in the state, and nothing else.
 */
import { describe, expect, test } from 'vitest';
import { select, selectedIndex, selectInterval, selectPanelTab, selectPoint, togglePanel } from '../web/src/state/selection';
import { DEFAULT_STATE, type EditorState } from '../web/src/state/state';

const STATE: EditorState = { ...DEFAULT_STATE, selectedPoint: 1, selectedInterval: 0 };

describe('selecting a point or an interval', () => {
  test('selecting a point changes the selected point only', () => {
    const next = selectPoint(STATE, 2);
    expect(next).toEqual({ ...STATE, selectedPoint: 2 });
    expect(next.selectedInterval).toBe(0);
  });

  test('selecting an interval changes the selected interval only', () => {
    const next = selectInterval(STATE, 3);
    expect(next).toEqual({ ...STATE, selectedInterval: 3 });
    expect(next.selectedPoint).toBe(1);
  });

  test('selecting what is already selected gives the same state (no new frame)', () => {
    expect(selectPoint(STATE, 1)).toBe(STATE);
    expect(selectInterval(STATE, 0)).toBe(STATE);
    expect(select(STATE, 'point', 1)).toBe(STATE);
    expect(select(STATE, 'interval', 0)).toBe(STATE);
  });

  test('select picks the point or the interval by the kind of row', () => {
    expect(select(STATE, 'point', 4)).toEqual(selectPoint(STATE, 4));
    expect(select(STATE, 'interval', 4)).toEqual(selectInterval(STATE, 4));
  });

  test('selectedIndex reads the selection of each kind, null when there is none', () => {
    expect(selectedIndex(STATE, 'point')).toBe(1);
    expect(selectedIndex(STATE, 'interval')).toBe(0);
    const none = { ...STATE, selectedPoint: null, selectedInterval: null };
    expect(selectedIndex(none, 'point')).toBeNull();
    expect(selectedIndex(none, 'interval')).toBeNull();
  });
});

describe('opening and closing panels', () => {
  test('an open panel closes and the others stay in their order', () => {
    const state: EditorState = { ...DEFAULT_STATE, panels: ['points', 'coefficients', 'matrix'] };
    expect(togglePanel(state, 'coefficients').panels).toEqual(['points', 'matrix']);
  });

  test('a closed panel opens, after the open ones', () => {
    const state: EditorState = { ...DEFAULT_STATE, panels: ['matrix'] };
    expect(togglePanel(state, 'points').panels).toEqual(['matrix', 'points']);
  });

  test('as tabs, a pressed tab is the one open panel, and pressed again closes it', () => {
    const state: EditorState = { ...DEFAULT_STATE, panels: ['points', 'coefficients', 'matrix'] };
    const matrix = selectPanelTab(state, 'matrix');
    expect(matrix.panels).toEqual(['matrix']);
    expect(selectPanelTab(matrix, 'matrix').panels).toEqual([]);
    expect(selectPanelTab(matrix, 'stepper').panels).toEqual(['stepper']);
    expect({ ...selectPanelTab(state, 'points'), panels: state.panels }).toEqual(state);
  });

  test('toggling twice gives the same panels, and nothing else changes', () => {
    const state: EditorState = { ...DEFAULT_STATE, panels: ['points'] };
    const twice = togglePanel(togglePanel(state, 'stepper'), 'stepper');
    expect(twice).toEqual(state);
  });
});
