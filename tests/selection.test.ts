/**
 * Selections and open panels (web/src/state/selection.ts): what a table row, its inputs, the
 * arrow keys and a panel's heading change in the state, and nothing else.
 */
import { describe, expect, test } from 'vitest';
import { select, selectedIndex, selectInterval, selectPanelTab, selectPoint, togglePanel } from '../web/src/state/selection';
import type { EditorState } from '../web/src/state/state';
import { stateWith } from './state-fixture';

const STATE: EditorState = stateWith({ selectedPoint: 1, selectedInterval: 0 });

describe('selecting a point or an interval', () => {
  test('selecting a point changes the selected point only', () => {
    const next = selectPoint(STATE, 2);
    expect(next).toEqual(stateWith({ selectedPoint: 2 }, STATE));
    expect(next.curve).toBe(STATE.curve);
    expect(next.view.selectedInterval).toBe(0);
  });

  test('selecting an interval changes the selected interval only', () => {
    const next = selectInterval(STATE, 3);
    expect(next).toEqual(stateWith({ selectedInterval: 3 }, STATE));
    expect(next.curve).toBe(STATE.curve);
    expect(next.view.selectedPoint).toBe(1);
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
    const none = stateWith({ selectedPoint: null, selectedInterval: null }, STATE);
    expect(selectedIndex(none, 'point')).toBeNull();
    expect(selectedIndex(none, 'interval')).toBeNull();
  });
});

describe('opening and closing panels', () => {
  test('an open panel closes and the others stay in their order', () => {
    const state: EditorState = stateWith({ panels: ['points', 'coefficients', 'matrix'] });
    expect(togglePanel(state, 'coefficients').view.panels).toEqual(['points', 'matrix']);
  });

  test('a closed panel opens, after the open ones', () => {
    const state: EditorState = stateWith({ panels: ['matrix'] });
    expect(togglePanel(state, 'points').view.panels).toEqual(['matrix', 'points']);
  });

  test('as tabs, a pressed tab is the one open panel, and pressed again closes it', () => {
    const state: EditorState = stateWith({ panels: ['points', 'coefficients', 'matrix'] });
    const matrix = selectPanelTab(state, 'matrix');
    expect(matrix.view.panels).toEqual(['matrix']);
    expect(selectPanelTab(matrix, 'matrix').view.panels).toEqual([]);
    expect(selectPanelTab(matrix, 'stepper').view.panels).toEqual(['stepper']);
    const points = selectPanelTab(state, 'points');
    expect(points.curve).toBe(state.curve);
    expect(stateWith({ panels: state.view.panels }, points)).toEqual(state);
  });

  test('toggling twice gives the same panels, and nothing else changes', () => {
    const state: EditorState = stateWith({ panels: ['points'] });
    const twice = togglePanel(togglePanel(state, 'stepper'), 'stepper');
    expect(twice).toEqual(state);
  });
});
