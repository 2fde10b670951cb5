/**
 * What the canvas shows, in world coordinates, shared by drawing and hit testing so that what is
 * drawn is exactly what can be grabbed: the tangent handles at each knot and the clamped end
 * slope handles.
 */
import type { Frame } from '../app/frame';
import type { Solution, Vec2 } from '../core/types';

/** Numbers per interval in Solution.bezier: B0..B3, interleaved. */
export const BEZIER_STRIDE = 8;

/**
 * The Bézier handles of knot i, from the solution: `before` = B2 of interval i − 1 =
 * P_i − h_{i−1} m_i / 3 and `after` = B1 of interval i = P_i + h_i m_i / 3 (MATH.md, "Equivalent
 * cubic Bézier"). At the ends of an open curve the missing side mirrors the other one.
 * The tangent handle drawn at P_i is the segment from `before` to `after`.
 */
export function tangentHandle(solution: Solution, knot: number, closed: boolean): { point: Vec2; before: Vec2; after: Vec2 } | null {
  const intervals = solution.intervalCount;
  if (intervals === 0 || knot < 0 || knot >= solution.pointCount) return null;
  const bezier = solution.bezier;
  const nextInterval = knot < intervals ? knot : null;
  const previousInterval = knot > 0 ? knot - 1 : closed ? intervals - 1 : null;
  let point: Vec2;
  let after: Vec2 | null = null;
  let before: Vec2 | null = null;
  if (nextInterval !== null) {
    const o = nextInterval * BEZIER_STRIDE;
    point = [bezier[o] as number, bezier[o + 1] as number];
    after = [bezier[o + 2] as number, bezier[o + 3] as number];
  } else {
    const o = (previousInterval as number) * BEZIER_STRIDE;
    point = [bezier[o + 6] as number, bezier[o + 7] as number];
  }
  if (previousInterval !== null) {
    const o = previousInterval * BEZIER_STRIDE;
    before = [bezier[o + 4] as number, bezier[o + 5] as number];
  }
  before ??= mirror(point, after as Vec2);
  after ??= mirror(point, before);
  return { point, before, after };
}

function mirror(centre: Vec2, of: Vec2): Vec2 {
  return [2 * centre[0] - of[0], 2 * centre[1] - of[1]];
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

export function endSlopeHandles(frame: Frame): EndSlopeHandles | null {
  const { state, solution } = frame;
  if (frame.stale || state.closed || state.family !== 'natural' || state.end !== 'clamped') return null;
  const n = solution.pointCount;
  const knots = solution.knots;
  if (n < 2 || knots.length < n) return null;
  const firstScale = ((knots[1] as number) - (knots[0] as number)) * BEZIER_THIRD;
  const lastScale = ((knots[n - 1] as number) - (knots[n - 2] as number)) * BEZIER_THIRD;
  const first = state.points[0] as Vec2;
  const last = state.points[n - 1] as Vec2;
  const [s0, s1] = state.endSlopes;
  return {
    anchors: [first, last],
    tips: [
      [first[0] + firstScale * s0[0], first[1] + firstScale * s0[1]],
      [last[0] + lastScale * s1[0], last[1] + lastScale * s1[1]],
    ],
    scale: [firstScale, lastScale],
  };
}
