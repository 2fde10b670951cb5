/**
 * What the continuity plots show: x(u), y(u) and their first and second derivatives in u along the
 * curve, sampled by the core, and at every knot where two intervals join the values from the left
 * (interval i-1 at ū = 1, evaluated by the core) and from the right (interval i at ū = 0, its
 * first sample). A Hermite spline is always C¹ (P and P' agree at a join); x'' jumps for finite
 * differences and cardinal curves and is continuous for the C2 family, whose natural ends have
 * x'' = 0.
 */
import type { HeldSolution, Samples } from '../../core';
import type { CurvePoint } from '../../core/types';

/** x and y, and their first and second derivatives in u, at one parameter value. */
export interface CurveSample {
  readonly u: number;
  readonly value: readonly [number, number];
  readonly first: readonly [number, number];
  readonly second: readonly [number, number];
}

/**
 * Samples drawn as one polyline: one interval from its start to its end, or, past MAX_JOINS
 * intervals, the whole curve (a jump at a knot is then below what a plot can show).
 */
export interface SampleRun {
  readonly firstInterval: number;
  readonly lastInterval: number;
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
  readonly runs: readonly SampleRun[];
  /** Every join, or none past MAX_JOINS intervals. */
  readonly joins: readonly Join[];
  /** The curve at its first and last knot (an open curve's ends), else null. */
  readonly ends: { readonly start: CurveSample; readonly end: CurveSample } | null;
}

/**
 * About this many samples in all, however many intervals there are: one every two CSS pixels
 * across a plot in the side column (at most 34rem wide), which a cubic between them cannot bend
 * away from by a visible amount. Up to MAX_JOINS intervals every interval has at least one.
 */
const TOTAL_SAMPLES = 240;
/** At most this many intervals are plotted one by one, with their ends and joins evaluated. */
export const MAX_JOINS = 400;

function fromCurvePoint(u: number, point: CurvePoint): CurveSample {
  return { u, value: [...point.value], first: [...point.first], second: [...point.second] };
}

function sampleAt(sampled: Samples, k: number): CurveSample {
  return {
    u: sampled.u[k] ?? Number.NaN,
    value: [sampled.value[2 * k] ?? Number.NaN, sampled.value[2 * k + 1] ?? Number.NaN],
    first: [sampled.first[2 * k] ?? Number.NaN, sampled.first[2 * k + 1] ?? Number.NaN],
    second: [sampled.second[2 * k] ?? Number.NaN, sampled.second[2 * k + 1] ?? Number.NaN],
  };
}

/**
 * The plotted data of `solution`: solution.sample along every interval (each from ū = 0, the last
 * one also at ū = 1) and solution.evaluate at the end of every other interval. Past MAX_JOINS
 * intervals: one run along the curve, solution.evaluate at the start of about TOTAL_SAMPLES evenly spread
 * intervals and at the end of the last.
 */
export function continuityData(solution: HeldSolution): ContinuityData {
  const count = solution.intervalCount;
  const knots = toArray(solution.knots);
  const closed = count === solution.pointCount;
  if (count > MAX_JOINS) {
    const stride = Math.ceil(count / TOTAL_SAMPLES);
    const samples: CurveSample[] = [];
    for (let interval = 0; interval < count; interval += stride)
      samples.push(fromCurvePoint(knots[interval] ?? Number.NaN, solution.evaluate(interval, 0)));
    const end = fromCurvePoint(knots[count] ?? Number.NaN, solution.evaluate(count - 1, 1));
    samples.push(end);
    const start = samples[0] ?? end;
    return { knots, runs: [{ firstInterval: 0, lastInterval: count - 1, samples }], joins: [], ends: closed ? null : { start, end } };
  }
  const perInterval = Math.max(1, Math.floor(TOTAL_SAMPLES / count));
  const sampled = solution.sample(perInterval);
  const last = sampled.u.length - 1;
  const ends = closed ? null : { start: sampleAt(sampled, 0), end: sampleAt(sampled, last) };
  const runs = Array.from({ length: count }, (_, interval) => ({
    firstInterval: interval,
    lastInterval: interval,
    samples: [] as CurveSample[],
  }));
  for (let k = 0; k < sampled.u.length; k += 1) runs[sampled.interval[k] ?? 0]?.samples.push(sampleAt(sampled, k));
  // The end of each interval, the limit from the left: evaluated, but for the last interval,
  // whose end solution.sample gives.
  const intervalEnds = Array.from({ length: count }, (_, interval) =>
    interval + 1 < count ? fromCurvePoint(knots[interval + 1] ?? Number.NaN, solution.evaluate(interval, 1)) : sampleAt(sampled, last),
  );
  for (let interval = 0; interval + 1 < count; interval += 1) {
    const end = intervalEnds[interval];
    if (end !== undefined) runs[interval]?.samples.push(end);
  }
  const joins: Join[] = [];
  for (let knot = 1; knot < count + (closed ? 1 : 0); knot += 1) {
    const left = intervalEnds[knot - 1];
    // The limit from the right: the first sample of the next interval, at ū = 0.
    const right = runs[knot % count]?.samples[0];
    if (left !== undefined && right !== undefined) joins.push({ knot, u: knots[knot] ?? Number.NaN, left, right });
  }
  return { knots, runs, joins, ends };
}

/** The numbers of `values` as an array (a loop: several times faster than Array.from on 10,000 knots). */
function toArray(values: Float64Array): number[] {
  const array = new Array<number>(values.length);
  for (let k = 0; k < values.length; k += 1) array[k] = values[k] ?? Number.NaN;
  return array;
}

/** The largest |x''(u+) - x''(u-)| over the joins, and where it is. */
export function largestSecondDerivativeJump(
  data: ContinuityData,
  coordinate: 0 | 1,
): { readonly jump: number; readonly join: Join | null } {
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
  for (const { samples } of data.runs) for (const sample of samples) scale = Math.max(scale, Math.abs(sample.second[coordinate]));
  return scale;
}
