/**
 * Overshoot of a function y(x): where an interval's cubic leaves the range of its two data values,
 * y_i and y_{i+1}. A reading of the core's coefficients (no solve): the extremes of
 * y(ū) = a0 + a1 ū + a2 ū² + a3 ū³ on (0, 1) are at the roots of y′(ū) = a1 + 2 a2 ū + 3 a3 ū².
 */
import { coefficientsOf, type IntervalCoefficients } from './layout';
import type { Solution, Vec2 } from './types';

/** Where interval `interval` goes furthest beyond its data: at ū, the point there, and by how much in y. */
export interface Overshoot {
  readonly interval: number;
  readonly ubar: number;
  readonly point: Vec2;
  /** How far beyond max(y_i, y_{i+1}) or below min(y_i, y_{i+1}), > 0. */
  readonly beyond: number;
}

/**
 * Rounding that is not overshoot: a flat run of data gives a cubic that is flat to the last bit,
 * so less than this times the interval's largest |a_k| is taken as within the data.
 */
const ROUNDING = 1e-12;

/** Every interval that overshoots its data, with where it goes furthest beyond. */
export function overshootsOf(solution: Solution): Overshoot[] {
  const overshoots: Overshoot[] = [];
  for (let interval = 0; interval < solution.intervalCount; interval += 1) {
    const overshoot = intervalOvershoot(coefficientsOf(solution, interval), interval);
    if (overshoot !== null) overshoots.push(overshoot);
  }
  return overshoots;
}

/** The largest excursion of one interval beyond its two data values, or null if it stays within them. */
function intervalOvershoot({ a0, a1, a2, a3 }: IntervalCoefficients, interval: number): Overshoot | null {
  const y = (ubar: number): number => a0[1] + ubar * (a1[1] + ubar * (a2[1] + ubar * a3[1]));
  const [start, end] = [a0[1], y(1)];
  const [low, high] = [Math.min(start, end), Math.max(start, end)];
  const tolerance = ROUNDING * Math.max(Math.abs(a0[1]), Math.abs(a1[1]), Math.abs(a2[1]), Math.abs(a3[1]));
  let worst: Overshoot | null = null;
  for (const ubar of stationaryPoints(a1[1], 2 * a2[1], 3 * a3[1])) {
    const value = y(ubar);
    const beyond = Math.max(value - high, low - value);
    if (beyond > tolerance && (worst === null || beyond > worst.beyond)) {
      const x = a0[0] + ubar * (a1[0] + ubar * (a2[0] + ubar * a3[0]));
      worst = { interval, ubar, point: [x, value], beyond };
    }
  }
  return worst;
}

/** The roots in (0, 1) of c0 + c1 ū + c2 ū². */
function stationaryPoints(c0: number, c1: number, c2: number): number[] {
  let roots: number[];
  if (c2 === 0) roots = c1 === 0 ? [] : [-c0 / c1];
  else {
    const discriminant = c1 * c1 - 4 * c2 * c0;
    if (discriminant < 0) return [];
    // The root without cancellation first, the other from the product of the roots, c0/c2.
    const q = -(c1 + Math.sign(c1 || 1) * Math.sqrt(discriminant)) / 2;
    roots = q === 0 ? [0] : [q / c2, c0 / q];
  }
  return roots.filter((root) => root > 0 && root < 1);
}
