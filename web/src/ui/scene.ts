/**
 * What the canvas shows, in world coordinates, shared by drawing and hit testing so that what is
 * drawn is exactly what can be grabbed: the tangent handles at each knot and the clamped end
 * slope handles.
 */

import { NUMBERS_PER_INTERVAL } from '../core/layout';
import type { Solution, Vec2 } from '../core/types';
import { type EditorState, readsEndSlopes } from '../state/state';

/**
 * Calls `visit` with the Bézier handles of every knot i, from the solution: `before` = B2 of
 * interval i − 1 = P_i − h_{i−1} m_i / 3 and `after` = B1 of interval i = P_i + h_i m_i / 3
 * (MATH.md, "Equivalent cubic Bézier"), and P_i itself. At the ends of an open curve the missing
 * side mirrors the other one. The tangent handle drawn at P_i is the segment from `before` to
 * `after`. Coordinates are world ones, passed as numbers so that nothing is allocated per knot.
 */
export function forEachTangentHandle(
  solution: Solution,
  closed: boolean,
  visit: (px: number, py: number, beforeX: number, beforeY: number, afterX: number, afterY: number) => void,
): void {
  const intervals = solution.intervalCount;
  const bezier = solution.bezier;
  for (let knot = 0; knot < solution.pointCount && intervals > 0; knot++) {
    const next = knot < intervals ? knot * NUMBERS_PER_INTERVAL : -1;
    const previousInterval = knot > 0 ? knot - 1 : closed ? intervals - 1 : -1;
    const previous = previousInterval >= 0 ? previousInterval * NUMBERS_PER_INTERVAL : -1;
    const px = next >= 0 ? (bezier[next] as number) : (bezier[previous + 6] as number);
    const py = next >= 0 ? (bezier[next + 1] as number) : (bezier[previous + 7] as number);
    let afterX = next >= 0 ? (bezier[next + 2] as number) : Number.NaN;
    let afterY = next >= 0 ? (bezier[next + 3] as number) : Number.NaN;
    const beforeX = previous >= 0 ? (bezier[previous + 4] as number) : 2 * px - afterX;
    const beforeY = previous >= 0 ? (bezier[previous + 5] as number) : 2 * py - afterY;
    if (next < 0) {
      afterX = 2 * px - beforeX;
      afterY = 2 * py - beforeY;
    }
    visit(px, py, beforeX, beforeY, afterX, afterY);
  }
}

/**
 * The tips of an open curve's tangent handles beyond its ends, which forEachTangentHandle mirrors
 * there: 2 P_0 − B1 of the first interval and 2 P_{n−1} − B2 of the last, interleaved [x, y, x, y]
 * (none for a closed curve, whose handles are all Bézier points, or without an interval).
 */
export function outerHandleTips(solution: Solution, closed: boolean): readonly number[] {
  const intervals = solution.intervalCount;
  if (closed || intervals === 0) return [];
  const bezier = solution.bezier;
  const last = (intervals - 1) * NUMBERS_PER_INTERVAL;
  const at = (k: number): number => bezier[k] as number;
  return [2 * at(0) - at(2), 2 * at(1) - at(3), 2 * at(last + 6) - at(last + 4), 2 * at(last + 7) - at(last + 5)];
}

/**
 * The draggable clamped end-slope handles, when the curve is an open natural-family spline with
 * clamped ends and its solution is current: the tip T_0 = P_0 + h_0 s_0 / 3 at the start and
 * T_1 = P_{n−1} + h_{n−2} s_1 / 3 at the end, both pointing along dP/du. `scale` holds h_0/3 and
 * h_{n−2}/3, which turn a dragged tip back into a slope: s = (T − P) / scale.
 */
export interface EndSlopeHandles {
  readonly anchors: readonly [Vec2, Vec2];
  readonly tips: readonly [Vec2, Vec2];
  readonly scale: readonly [number, number];
}

/** One third: the Bézier control points sit a third of h m away from the knot. */
const BEZIER_THIRD = 1 / 3;

export function endSlopeHandles(state: EditorState, solution: Solution, stale: boolean): EndSlopeHandles | null {
  if (stale || state.curve.closed || !readsEndSlopes(state.curve)) return null;
  const n = solution.pointCount;
  const knots = solution.knots;
  if (n < 2 || knots.length < n) return null;
  const firstScale = ((knots[1] as number) - (knots[0] as number)) * BEZIER_THIRD;
  const lastScale = ((knots[n - 1] as number) - (knots[n - 2] as number)) * BEZIER_THIRD;
  const first = state.curve.points[0] as Vec2;
  const last = state.curve.points[n - 1] as Vec2;
  const [s0, s1] = state.curve.endSlopes;
  return {
    anchors: [first, last],
    tips: [
      [first[0] + firstScale * s0[0], first[1] + firstScale * s0[1]],
      [last[0] + lastScale * s1[0], last[1] + lastScale * s1[1]],
    ],
    scale: [firstScale, lastScale],
  };
}
