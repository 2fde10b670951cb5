/**
 * What the continuity plots show: x(u), y(u) and their first and second derivatives in u along the
 * curve, sampled by the core, and at every knot where two intervals join the values from the left
 * (interval i-1 at ū = 1) and from the right (interval i at ū = 0), evaluated by the core. A
 * Hermite spline is always C¹ (P and P' agree at a join); x'' jumps for finite differences and
 * cardinal curves and is continuous for the C2 family, whose natural ends have x'' = 0.
 */
import type { SplineCore, Solution } from '../core';
import type { CurvePoint } from '../core/types';

/** x and y, and their first and second derivatives in u, at one parameter value. */
export interface CurveSample {
  readonly u: number;
  readonly value: readonly [number, number];
  readonly first: readonly [number, number];
  readonly second: readonly [number, number];
}

/** One interval's samples, from its start to its end. */
export interface IntervalSamples {
  readonly interval: number;
  readonly samples: readonly CurveSample[];
}

/** Where intervals `interval - 1` and `interval` meet at knot u (a closed curve's last join is at u_n). */
export interface Join {
  readonly knot: number;
  readonly u: number;
  readonly left: CurveSample;
  readonly right: CurveSample;
}

export interface ContinuityData {
  readonly knots: readonly number[];
  readonly intervals: readonly IntervalSamples[];
  /** Every join, or none when there are too many intervals to evaluate each end (see MAX_JOINS). */
  readonly joins: readonly Join[];
  /** The curve at its first and last knot (an open curve's ends), else null. */
  readonly ends: { readonly start: CurveSample; readonly end: CurveSample } | null;
}

/** About this many samples in all, however many intervals there are (at least one per interval). */
const TOTAL_SAMPLES = 1200;
/** At most this many intervals get their ends evaluated one by one (joins and exact interval ends). */
export const MAX_JOINS = 400;

function fromCurvePoint(u: number, point: CurvePoint): CurveSample {
  return { u, value: [...point.value], first: [...point.first], second: [...point.second] };
}

/** The plotted data of `solution`: core.sample along every interval, core.evaluate at its ends. */
export function continuityData(core: SplineCore, solution: Solution): ContinuityData {
  const count = solution.intervalCount;
  const perInterval = Math.max(1, Math.floor(TOTAL_SAMPLES / count));
  const sampled = core.sample(solution, perInterval);
  const exactEnds = count <= MAX_JOINS;
  const intervals: { interval: number; samples: CurveSample[] }[] = Array.from({ length: count }, (_, interval) => ({ interval, samples: [] }));
  for (let k = 0; k < sampled.u.length; k += 1) {
    const interval = sampled.interval[k] ?? 0;
    const sample: CurveSample = {
      u: sampled.u[k] ?? Number.NaN,
      value: [sampled.value[2 * k] ?? Number.NaN, sampled.value[2 * k + 1] ?? Number.NaN],
      first: [sampled.first[2 * k] ?? Number.NaN, sampled.first[2 * k + 1] ?? Number.NaN],
      second: [sampled.second[2 * k] ?? Number.NaN, sampled.second[2 * k + 1] ?? Number.NaN],
    };
    intervals[interval]?.samples.push(sample);
    // Without exact ends, each interval's polyline runs on to the next interval's first sample.
    if (!exactEnds && interval > 0 && k > 0 && sampled.interval[k - 1] !== interval) intervals[interval - 1]?.samples.push(sample);
  }
  const knots = Array.from(solution.knots);
  const joins: Join[] = [];
  if (exactEnds) {
    // The end of each interval but the last (which core.sample ends with): the limit from the left.
    const ends = Array.from({ length: count }, (_, interval) => fromCurvePoint(knots[interval + 1] ?? Number.NaN, core.evaluate(solution, interval, 1)));
    for (let interval = 0; interval + 1 < count; interval += 1) {
      const end = ends[interval];
      if (end !== undefined) intervals[interval]?.samples.push(end);
    }
    const closed = count === solution.pointCount;
    for (let knot = 1; knot < count + (closed ? 1 : 0); knot += 1) {
      const left = ends[knot - 1];
      const rightInterval = knot % count;
      const right = fromCurvePoint(knots[rightInterval] ?? Number.NaN, core.evaluate(solution, rightInterval, 0));
      if (left !== undefined) joins.push({ knot, u: knots[knot] ?? Number.NaN, left, right });
    }
  }
  const closed = count === solution.pointCount;
  const ends = closed
    ? null
    : {
        start: fromCurvePoint(knots[0] ?? Number.NaN, core.evaluate(solution, 0, 0)),
        end: fromCurvePoint(knots[count] ?? Number.NaN, core.evaluate(solution, count - 1, 1)),
      };
  return { knots, intervals, joins, ends };
}

/** The largest |x''(u+) - x''(u-)| over the joins, and where it is. */
export function largestSecondDerivativeJump(data: ContinuityData, coordinate: 0 | 1): { readonly jump: number; readonly join: Join | null } {
  let largest = 0;
  let where: Join | null = null;
  for (const join of data.joins) {
    const jump = Math.abs(join.right.second[coordinate] - join.left.second[coordinate]);
    if (jump > largest || where === null) {
      largest = jump;
      where = join;
    }
  }
  return { jump: largest, join: where };
}

/** The largest |x''| over the samples: the scale a jump is compared with. */
export function secondDerivativeScale(data: ContinuityData, coordinate: 0 | 1): number {
  let scale = 0;
  for (const { samples } of data.intervals) for (const sample of samples) scale = Math.max(scale, Math.abs(sample.second[coordinate]));
  return scale;
}
