/**
 * The Forms panel's state: its ū (a named state change, kept in [0, 1]) and the link that carries
 * it and the open panel, written only when moved from the middle and refused outside [0, 1]; and
 * the uniform B-spline as compare's curve, which no state's solve makes and a link names.
 */
import { describe, expect, test } from 'vitest';
import { setFormsUbar } from '../web/src/state/forms';
import { setOverlays } from '../web/src/state/settings';
import {
  BSPLINE_COMPARE,
  comparedCurve,
  DEFAULT_FORMS_UBAR,
  DEFAULT_STATE,
  type EditorState,
  isBSplineCompare,
} from '../web/src/state/state';
import { decodeHash, encodeHash } from '../web/src/state/url';
import { stateWith } from './state-fixture';

describe('setFormsUbar', () => {
  test('sets ū and nothing else', () => {
    const after = setFormsUbar(DEFAULT_STATE, 0.3);
    expect(after).toEqual(stateWith({ formsUbar: 0.3 }));
  });

  test('keeps ū in [0, 1] and ignores what is not a number', () => {
    expect(setFormsUbar(DEFAULT_STATE, 1.7).view.formsUbar).toBe(1);
    expect(setFormsUbar(DEFAULT_STATE, -2).view.formsUbar).toBe(0);
    expect(setFormsUbar(DEFAULT_STATE, Number.NaN)).toBe(DEFAULT_STATE);
    expect(setFormsUbar(DEFAULT_STATE, Number.POSITIVE_INFINITY)).toBe(DEFAULT_STATE);
  });

  test('gives back the same state when ū does not change', () => {
    expect(setFormsUbar(DEFAULT_STATE, DEFAULT_FORMS_UBAR)).toBe(DEFAULT_STATE);
  });
});

describe('the link', () => {
  test('carries the open Forms panel and its ū exactly', () => {
    const state: EditorState = stateWith({ panels: ['forms'], formsUbar: 1 / 3, selectedInterval: 2 });
    const hash = encodeHash(state);
    expect(hash).toContain('panels=forms');
    expect(hash).toContain(`forms-ubar=${String(1 / 3)}`);
    const back = decodeHash(hash);
    expect(back.ok && back.state).toEqual(state);
  });

  test('leaves ū out while it is the middle, and an older link opens with the middle', () => {
    expect(encodeHash(DEFAULT_STATE)).not.toContain('forms-ubar');
    const older = decodeHash('#v=1&points=0,0;1,2;3,1;4,0&panels=points');
    expect(older.ok && older.state.view.formsUbar).toBe(DEFAULT_FORMS_UBAR);
  });

  test('refuses a ū outside [0, 1] with a sentence that names the setting', () => {
    for (const value of ['1.5', '-0.1', 'half']) {
      const result = decodeHash(`#v=1&forms-ubar=${value}`);
      expect(result.ok).toBe(false);
      if (!result.ok) expect(result.message).toContain('"forms-ubar"');
    }
  });
});

describe('the uniform B-spline as the compared curve', () => {
  const withBSpline = setOverlays(DEFAULT_STATE, { compare: BSPLINE_COMPARE });

  test('is no state of another method: the frame computes it from the points', () => {
    expect(isBSplineCompare(withBSpline.view.overlays.compare)).toBe(true);
    expect(comparedCurve(withBSpline.curve, withBSpline.view.overlays.compare)).toBeNull();
    const other = setOverlays(DEFAULT_STATE, { compare: { family: 'cardinal', end: 'natural', parametrization: 'chordal' } });
    expect(isBSplineCompare(other.view.overlays.compare)).toBe(false);
    expect(comparedCurve(other.curve, other.view.overlays.compare)?.family).toBe('cardinal');
  });

  test('goes into a link as compare=uniform-b-spline and comes back', () => {
    const hash = encodeHash(withBSpline);
    expect(hash).toContain('compare=uniform-b-spline');
    const back = decodeHash(hash);
    expect(back.ok && back.state).toEqual(withBSpline);
    const wrong = decodeHash('#v=1&compare=uniform-b-splines');
    expect(wrong.ok).toBe(false);
    if (!wrong.ok) expect(wrong.message).toContain('"uniform-b-spline"');
  });
});
