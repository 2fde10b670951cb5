/**
 * The audio trace as numbers: from samples of the curve (solution.sample of the Frame's solution) to
 * what the sound does over time. Time runs with the parameter u; the pitch follows the chosen
 * quantity q (y(u), x'(u) or x''(u)) on an exponential scale, so that equal steps of q are equal
 * musical intervals:
 *   f = LOW_HZ · (HIGH_HZ / LOW_HZ)^((q - q_min) / (q_max - q_min)),
 * the middle of the range, √(LOW_HZ · HIGH_HZ), when q is constant; the stereo position follows
 * x(u) from -1 (the leftmost x) to 1 (the rightmost); a tick sounds at every knot. A jump of q at a
 * knot (x'' of a cardinal spline) is a jump of pitch between the two samples beside the knot.
 * Pure: no Web Audio here (audio-player.ts plays a schedule), so it is tested in Node.
 */
import type { Samples } from '../../core';

/** What the pitch follows. */
export type TraceQuantity = 'y' | 'first' | 'second';

export const TRACE_QUANTITIES: readonly TraceQuantity[] = ['y', 'first', 'second'];

/** The lowest and highest pitch, in Hz: two octaves from A3. */
export const LOW_HZ = 220;
export const HIGH_HZ = 880;
/** Seconds of sound per interval of the curve. */
export const SECONDS_PER_INTERVAL = 0.8;
/** Samples per interval the trace is made from: smooth pitch glides, a jump at a knot kept sharp. */
export const TRACE_SAMPLES_PER_INTERVAL = 64;

/** The sound over time: at times[k] (seconds from the start) the pitch is frequencies[k] and the position pans[k]. */
export interface AudioSchedule {
  readonly duration: number;
  readonly times: Float64Array;
  readonly frequencies: Float64Array;
  readonly pans: Float64Array;
  /** When the trace passes a knot, in seconds (the first and last knot of the traced part included). */
  readonly ticks: readonly number[];
}

/** Which part to trace: every interval, or one (stepping through the curve). */
export type TracedPart = { readonly kind: 'curve' } | { readonly kind: 'interval'; readonly index: number };

/** The value of `quantity` at sample k: y, or x' or x'' (d/du). */
function quantityAt(samples: Samples, quantity: TraceQuantity, k: number): number {
  if (quantity === 'y') return samples.value[2 * k + 1] ?? Number.NaN;
  const values = quantity === 'first' ? samples.first : samples.second;
  return values[2 * k] ?? Number.NaN;
}

/**
 * The schedule of `samples` (u ascending, as solution.sample gives them) for `quantity`, over
 * `part`; the knots u_i give the ticks. Null when the part has fewer than two samples.
 */
export function traceSchedule(
  samples: Samples,
  knots: ArrayLike<number>,
  quantity: TraceQuantity,
  part: TracedPart = { kind: 'curve' },
): AudioSchedule | null {
  const chosen: number[] = [];
  for (let k = 0; k < samples.u.length; k += 1) {
    if (part.kind === 'curve' || samples.interval[k] === part.index) chosen.push(k);
  }
  const first = chosen[0];
  const last = chosen[chosen.length - 1];
  if (first === undefined || last === undefined || chosen.length < 2) return null;
  const uStart = samples.u[first] ?? 0;
  const uEnd = part.kind === 'interval' ? (knots[part.index + 1] ?? samples.u[last] ?? 0) : (samples.u[last] ?? 0);
  const intervals = part.kind === 'curve' ? Math.max(knots.length - 1, 1) : 1;
  const duration = SECONDS_PER_INTERVAL * intervals;
  const timeOf = (u: number): number => ((u - uStart) / (uEnd - uStart)) * duration;

  const values = chosen.map((k) => quantityAt(samples, quantity, k));
  const xs = chosen.map((k) => samples.value[2 * k] ?? Number.NaN);
  const [low, high] = [Math.min(...values), Math.max(...values)];
  const [left, right] = [Math.min(...xs), Math.max(...xs)];
  const middle = Math.sqrt(LOW_HZ * HIGH_HZ);
  const pitch = (value: number): number => (high > low ? LOW_HZ * (HIGH_HZ / LOW_HZ) ** ((value - low) / (high - low)) : middle);
  const pan = (x: number): number => (right > left ? (2 * (x - left)) / (right - left) - 1 : 0);

  const ticks = Array.from(knots)
    .filter((u) => u >= uStart && u <= uEnd)
    .map(timeOf);
  return {
    duration,
    times: Float64Array.from(chosen, (k) => timeOf(samples.u[k] ?? 0)),
    frequencies: Float64Array.from(values, pitch),
    pans: Float64Array.from(xs, pan),
    ticks,
  };
}

/** The schedule's pitch at time t (linear between its points, as audio-player.ts ramps it). */
export function frequencyAt(schedule: AudioSchedule, t: number): number {
  const { times, frequencies } = schedule;
  let k = 1;
  while (k < times.length - 1 && (times[k] ?? 0) < t) k += 1;
  const [t0, t1] = [times[k - 1] ?? 0, times[k] ?? 0];
  const [f0, f1] = [frequencies[k - 1] ?? 0, frequencies[k] ?? 0];
  return t1 > t0 ? f0 + ((f1 - f0) * (t - t0)) / (t1 - t0) : f1;
}
