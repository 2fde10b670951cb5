/**
 * The Forms panel's state: its ū (a named state change, kept in [0, 1]) and the link that carries
 * it and the open panel, written only when moved from the middle and refused outside [0, 1].
 */
import { describe, expect, test } from 'vitest';
import { setFormsUbar } from '../web/src/state/forms';
import { DEFAULT_FORMS_UBAR, DEFAULT_STATE, type EditorState } from '../web/src/state/state';
import { decodeHash, encodeHash } from '../web/src/state/url';

describe('setFormsUbar', () => {
  test('sets ū and nothing else', () => {
    const after = setFormsUbar(DEFAULT_STATE, 0.3);
    expect(after).toEqual({ ...DEFAULT_STATE, formsUbar: 0.3 });
  });

  test('keeps ū in [0, 1] and ignores what is not a number', () => {
    expect(setFormsUbar(DEFAULT_STATE, 1.7).formsUbar).toBe(1);
    expect(setFormsUbar(DEFAULT_STATE, -2).formsUbar).toBe(0);
    expect(setFormsUbar(DEFAULT_STATE, Number.NaN)).toBe(DEFAULT_STATE);
    expect(setFormsUbar(DEFAULT_STATE, Number.POSITIVE_INFINITY)).toBe(DEFAULT_STATE);
  });

  test('gives back the same state when ū does not change', () => {
    expect(setFormsUbar(DEFAULT_STATE, DEFAULT_FORMS_UBAR)).toBe(DEFAULT_STATE);
  });
});

describe('the link', () => {
  test('carries the open Forms panel and its ū exactly', () => {
    const state: EditorState = { ...DEFAULT_STATE, panels: ['forms'], formsUbar: 1 / 3, selectedInterval: 2 };
    const hash = encodeHash(state);
    expect(hash).toContain('panels=forms');
    expect(hash).toContain(`forms-ubar=${String(1 / 3)}`);
    const back = decodeHash(hash);
    expect(back.ok && back.state).toEqual(state);
  });

  test('leaves ū out while it is the middle, and an older link opens with the middle', () => {
    expect(encodeHash(DEFAULT_STATE)).not.toContain('forms-ubar');
    const older = decodeHash('#v=1&points=0,0;1,2;3,1;4,0&panels=points');
    expect(older.ok && older.state.formsUbar).toBe(DEFAULT_FORMS_UBAR);
  });

  test('refuses a ū outside [0, 1] with a sentence that names the setting', () => {
    for (const value of ['1.5', '-0.1', 'half']) {
      const result = decodeHash(`#v=1&forms-ubar=${value}`);
      expect(result.ok).toBe(false);
      if (!result.ok) expect(result.message).toContain('"forms-ubar"');
    }
  });
});
