/**
 * What is under a screen point: a control point, a clamped end-slope handle, or a place on an
 * interval of the curve. Distances are in CSS pixels, so that a grab radius is the same at any zoom.
 */

import { NUMBERS_PER_INTERVAL } from '../../core/layout';
import type { Vec2 } from '../../core/types';
import type { EndSlopeHandles } from '../../ui/scene';
import type { ViewTransform } from '../../ui/view-transform';

/** Samples per interval when measuring the distance to a Bézier (then refined once). */
const CURVE_SAMPLES = 24;
/** Refinement steps of ū around the nearest sample (each halves the search step). */
const CURVE_REFINEMENTS = 6;

/** The index of the control point nearest (sx, sy) within `radius` pixels, or null. */
export function hitPoint(points: readonly Vec2[], transform: ViewTransform, sx: number, sy: number, radius: number): number | null {
  const [wx, wy] = transform.toWorld(sx, sy);
  const worldRadius = radius / transform.scale;
  let best: number | null = null;
  let bestDistance = worldRadius * worldRadius;
  for (let i = 0; i < points.length; i++) {
    const point = points[i] as Vec2;
    const dx = point[0] - wx;
    const dy = point[1] - wy;
    const distance = dx * dx + dy * dy;
    // "<=" prefers the later point, which is drawn on top.
    if (distance <= bestDistance) {
      best = i;
      bestDistance = distance;
    }
  }
  return best;
}

/** The clamped end (0 first, 1 last) whose handle tip is within `radius` of (sx, sy), or null. */
export function hitEndSlope(
  handles: EndSlopeHandles | null,
  transform: ViewTransform,
  sx: number,
  sy: number,
  radius: number,
): 0 | 1 | null {
  if (handles === null) return null;
  for (const end of [1, 0] as const) {
    const [tx, ty] = transform.toScreen(...handles.tips[end]);
    if (Math.hypot(tx - sx, ty - sy) <= radius) return end;
  }
  return null;
}

/** A place on the curve: interval i at ū in [0, 1] (the Bézier parameter equals ū). */
export interface CurveHit {
  readonly interval: number;
  readonly ubar: number;
}

/** The interval of `bezier` nearest (sx, sy) within `radius` pixels, and where on it, or null. */
export function hitCurve(bezier: Float64Array, transform: ViewTransform, sx: number, sy: number, radius: number): CurveHit | null {
  const [wx, wy] = transform.toWorld(sx, sy);
  const worldRadius = radius / transform.scale;
  let best: CurveHit | null = null;
  let bestDistance = worldRadius;
  const intervals = Math.floor(bezier.length / NUMBERS_PER_INTERVAL);
  for (let i = 0; i < intervals; i++) {
    const o = i * NUMBERS_PER_INTERVAL;
    // The curve lies in the convex hull of its control points: skip boxes too far away.
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    for (let k = 0; k < NUMBERS_PER_INTERVAL; k += 2) {
      const x = bezier[o + k] as number;
      const y = bezier[o + k + 1] as number;
      minX = Math.min(minX, x);
      maxX = Math.max(maxX, x);
      minY = Math.min(minY, y);
      maxY = Math.max(maxY, y);
    }
    if (wx < minX - bestDistance || wx > maxX + bestDistance || wy < minY - bestDistance || wy > maxY + bestDistance) continue;
    const nearest = nearestOnBezier(bezier, o, wx, wy);
    if (nearest.distance < bestDistance) {
      bestDistance = nearest.distance;
      best = { interval: i, ubar: nearest.t };
    }
  }
  return best;
}

/** The parameter t of the point of Bézier `o` nearest (x, y), by sampling then bisection. */
function nearestOnBezier(bezier: Float64Array, o: number, x: number, y: number): { t: number; distance: number } {
  let bestT = 0;
  let bestDistance = Infinity;
  for (let s = 0; s <= CURVE_SAMPLES; s++) {
    const t = s / CURVE_SAMPLES;
    const distance = distanceAt(bezier, o, t, x, y);
    if (distance < bestDistance) {
      bestDistance = distance;
      bestT = t;
    }
  }
  let step = 1 / CURVE_SAMPLES / 2;
  for (let r = 0; r < CURVE_REFINEMENTS; r++, step /= 2) {
    for (const t of [bestT - step, bestT + step]) {
      if (t < 0 || t > 1) continue;
      const distance = distanceAt(bezier, o, t, x, y);
      if (distance < bestDistance) {
        bestDistance = distance;
        bestT = t;
      }
    }
  }
  return { t: bestT, distance: bestDistance };
}

/** |B(t) − (x, y)| for the cubic Bézier B at offset `o`: B(t) = Σ C(3,k) (1−t)^(3−k) t^k B_k. */
function distanceAt(bezier: Float64Array, o: number, t: number, x: number, y: number): number {
  const s = 1 - t;
  const w0 = s * s * s;
  const w1 = 3 * s * s * t;
  const w2 = 3 * s * t * t;
  const w3 = t * t * t;
  const bx = w0 * (bezier[o] as number) + w1 * (bezier[o + 2] as number) + w2 * (bezier[o + 4] as number) + w3 * (bezier[o + 6] as number);
  const by =
    w0 * (bezier[o + 1] as number) + w1 * (bezier[o + 3] as number) + w2 * (bezier[o + 5] as number) + w3 * (bezier[o + 7] as number);
  return Math.hypot(bx - x, by - y);
}
