/**
 * The slope inspector's numbers at knot i (MATH.md, "Note the three different averages"): the
 * secant slopes v_{i-1} and v_i beside the knot, their plain average (finite differences), the
 * Catmull-Rom average weighted by the opposite interval, the slope of the chord through the two
 * neighbours (weighted by the same interval), and the slope m_i the core computed for this curve.
 * The three averages agree when h_{i-1} = h_i.
 */

import { isClosed, pointAt, secantSlopesAt, slopeAt, spanAt } from '../../core/curve-parts';
import type { Solution, Vec2 } from '../../core/types';

export interface SlopeComparison {
  readonly knot: number;
  /** v_{i-1} and v_i (one of them null at an end of an open curve). */
  readonly before: Vec2 | null;
  readonly after: Vec2 | null;
  /** The three averages; null at an end of an open curve, where each is the one secant. */
  readonly average: Vec2 | null;
  readonly catmullRom: Vec2 | null;
  readonly chord: Vec2 | null;
  /** h_{i-1} and h_i (null where the interval does not exist). */
  readonly spanBefore: number | null;
  readonly spanAfter: number | null;
  /** m_i of the curve on screen, from the core. */
  readonly slope: Vec2;
}

/** The comparison at knot `knot` of `solution` (solved from `points`), or null if there is no such knot. */
export function compareSlopes(points: readonly Vec2[], solution: Solution, knot: number): SlopeComparison | null {
  if (knot < 0 || knot >= solution.pointCount || solution.intervalCount === 0) return null;
  const { before, after } = secantSlopesAt(points, solution, knot);
  const closed = isClosed(solution);
  const hasBefore = closed || knot > 0;
  const hasAfter = closed || knot < solution.pointCount - 1;
  const spanBefore = hasBefore ? spanAt(solution, knot - 1) : null;
  const spanAfter = hasAfter ? spanAt(solution, knot) : null;
  let average: Vec2 | null = null;
  let catmullRom: Vec2 | null = null;
  let chord: Vec2 | null = null;
  if (before !== null && after !== null && spanBefore !== null && spanAfter !== null) {
    const total = spanBefore + spanAfter;
    average = [(before[0] + after[0]) / 2, (before[1] + after[1]) / 2];
    catmullRom = [(spanAfter * before[0] + spanBefore * after[0]) / total, (spanAfter * before[1] + spanBefore * after[1]) / total];
    const previous = pointAt(points, knot - 1);
    const next = pointAt(points, knot + 1);
    chord = [(next[0] - previous[0]) / total, (next[1] - previous[1]) / total];
  }
  return { knot, before, after, average, catmullRom, chord, spanBefore, spanAfter, slope: slopeAt(solution, knot) };
}
