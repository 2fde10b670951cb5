/**
 * The continuity plots' y axis (ui/small-plot.ts's niceRange): its labelled ends are round numbers
 * (a multiple of 1, 2 or 5 × 10^k) that hold the data with room to spare, and a side of the data
 * at 0 stays at 0, so that the speed |P′| (never negative) is never labelled below 0.
 */
import { describe, expect, test } from 'vitest';
import { niceRange } from '../web/src/ui/small-plot';

/** Whether `value` is k · m · 10^e for an integer k and m in {1, 2, 5}, up to rounding. */
function isRound(value: number): boolean {
  if (value === 0) return true;
  return [1, 2, 5].some((mantissa) =>
    Array.from({ length: 41 }, (_, k) => k - 20).some((exponent) => {
      const step = mantissa * 10 ** exponent;
      const multiple = value / step;
      return Math.abs(multiple) <= 50 && Math.abs(multiple - Math.round(multiple)) < 1e-9;
    }),
  );
}

describe('the plots’ nice ranges', () => {
  test.each([
    [-3.58, 4.005],
    [-0.0123, 0.0456],
    [0, 2.168],
    [-1082.5, 0],
    [-1e-7, 3e-7],
  ])('data from %d to %d: round ends that hold it', (low, high) => {
    const [from, to] = niceRange(low, high);
    expect(isRound(from), `${from} is round`).toBe(true);
    expect(isRound(to), `${to} is round`).toBe(true);
    expect(from).toBeLessThanOrEqual(low);
    expect(to).toBeGreaterThanOrEqual(high);
    // Not much more than the data: at most the margin and one step of about a quarter of the span on each side.
    expect(to - from).toBeLessThan(2.5 * (high - low));
  });

  test('a side at 0 stays at 0: the speed axis reads no negative value', () => {
    expect(niceRange(0, 2.168)[0]).toBe(0);
    expect(niceRange(0, 1e-9)[0]).toBe(0);
    expect(niceRange(-5.5, 0)[1]).toBe(0);
  });

  test('a constant 0 is shown about the zero line', () => {
    expect(niceRange(0, 0)).toEqual([-1, 1]);
  });
});
