/** Reading interleaved arrays (x0, y0, x1, y1, ...) as the pairs they hold. */
import type { Vec2 } from './types';

/** Numbers per point or vector when interleaved: x, y. */
export const COORDINATES = 2;

/** Pair `index` of interleaved `values` (NaN where `values` is too short). */
export function pairAt(values: ArrayLike<number>, index: number): Vec2 {
  return [values[COORDINATES * index] ?? Number.NaN, values[COORDINATES * index + 1] ?? Number.NaN];
}

/** All pairs of interleaved `values`. */
export function toPairs(values: ArrayLike<number>): Vec2[] {
  return Array.from({ length: Math.floor(values.length / COORDINATES) }, (_, index) => pairAt(values, index));
}
