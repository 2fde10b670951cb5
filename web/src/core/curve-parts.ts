/**
 * Reading the pieces of a solved spline by the course's names (P_i, u_i, h_i, m_i, a0..a3), with
 * the wrap-around of closed curves (P_n = P_0, indices of m, h, v modulo n). Nothing here
 * computes a result the core computes: it only reads the Solution and the points it came from.
 */
import { type IntervalCoefficients, pairAt } from './layout';
import type { Solution, Vec2 } from './types';

/** `index` modulo `count`, in [0, count). */
export function wrapIndex(index: number, count: number): number {
  return ((index % count) + count) % count;
}

/** P_index; on a closed curve the index wraps (P_n = P_0, P_{-1} = P_{n-1}). */
export function pointAt(points: readonly Vec2[], index: number): Vec2 {
  return points[wrapIndex(index, points.length)] ?? [Number.NaN, Number.NaN];
}

/** u_index, read from the core's knots (n open, n + 1 closed). */
export function knotAt(solution: Solution, index: number): number {
  return solution.knots[index] ?? Number.NaN;
}

/** h_i = u_{i+1} - u_i; on a closed curve i wraps modulo the interval count. */
export function spanAt(solution: Solution, interval: number): number {
  const i = solution.intervalCount === solution.pointCount ? wrapIndex(interval, solution.intervalCount) : interval;
  return knotAt(solution, i + 1) - knotAt(solution, i);
}

/** m_i = dP/du at u_i, as the core computed it; i wraps modulo n. */
export function slopeAt(solution: Solution, index: number): Vec2 {
  return pairAt(solution.slopes, wrapIndex(index, solution.pointCount));
}

/** m_i⁻, the slope interval i - 1 ends with at u_i: the incoming slope of a one-sided method, else m_i; i wraps modulo n. */
export function incomingSlopeAt(solution: Solution, index: number): Vec2 {
  return pairAt(solution.incomingSlopes ?? solution.slopes, wrapIndex(index, solution.pointCount));
}

/**
 * For x and for y, the largest |a0..a3| of `coefficients`: the scale the coefficients panel rounds
 * them with (formatComputed), so that the stepper shows the same numbers.
 */
export function coefficientScales(coefficients: IntervalCoefficients): Vec2 {
  const { a0, a1, a2, a3 } = coefficients;
  const largest = (k: 0 | 1): number => Math.max(Math.abs(a0[k]), Math.abs(a1[k]), Math.abs(a2[k]), Math.abs(a3[k]));
  return [largest(0), largest(1)];
}

/** Whether the solution is of a closed curve (as many intervals as points). */
export function isClosed(solution: Solution): boolean {
  return solution.intervalCount === solution.pointCount;
}

/** The secant slopes v_{i-1} = (P_i - P_{i-1})/h_{i-1} and v_i = (P_{i+1} - P_i)/h_i at knot i. */
export interface SecantSlopes {
  readonly before: Vec2 | null;
  readonly after: Vec2 | null;
}

/** v_i = Δ_i / h_i = (P_{i+1} - P_i)/h_i, or null where interval i does not exist. */
export function secantSlope(points: readonly Vec2[], solution: Solution, interval: number): Vec2 | null {
  const closed = isClosed(solution);
  if (!closed && (interval < 0 || interval >= solution.intervalCount)) return null;
  const from = pointAt(points, interval);
  const to = pointAt(points, interval + 1);
  const h = spanAt(solution, interval);
  return [(to[0] - from[0]) / h, (to[1] - from[1]) / h];
}

/** Both secant slopes at knot i (an end of an open curve has only one). */
export function secantSlopesAt(points: readonly Vec2[], solution: Solution, knot: number): SecantSlopes {
  return { before: secantSlope(points, solution, knot - 1), after: secantSlope(points, solution, knot) };
}
