/**
 * The one table of method names (web/src/ui/names.ts): the forms in sentences and menus, and the
 * form at the start of a sentence that the system panel's caption uses.
 */
import { describe, expect, test } from 'vitest';
import { FAMILY_NAMES, FAMILY_TITLES, methodName } from '../web/src/ui/names';

describe('method names', () => {
  test('the families solving no system start the slope formulas’ caption with a capital', () => {
    expect(FAMILY_TITLES['finite-difference']).toBe('Finite differences');
    expect(FAMILY_TITLES.cardinal).toBe('Cardinal spline');
  });

  test('every family’s title names what its lower-case name names', () => {
    for (const [family, name] of Object.entries(FAMILY_NAMES)) {
      const title = FAMILY_TITLES[family as keyof typeof FAMILY_TITLES];
      expect(title.toLowerCase().startsWith(name.toLowerCase())).toBe(true);
    }
  });

  test('the names in sentences and menus stay as they were', () => {
    expect(methodName('finite-difference', 'natural')).toBe('finite differences');
    expect(methodName('cardinal', 'natural')).toBe('cardinal');
    expect(methodName('natural', 'not-a-knot')).toBe('not-a-knot spline');
  });
});
