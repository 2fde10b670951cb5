/**
 * The audio trace's schedule (views/audio/audio-schedule.ts) from the real core's samples: the
 * pitch is the exponential map of the quantity onto LOW_HZ..HIGH_HZ, the pan the linear map of x
 * onto -1..1, time follows u, a tick at each knot; x'' jumps in pitch at a cardinal spline's
 * knots and not at a natural spline's.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { loadSplineCore, type SplineCore, type SplineInput } from '../web/src/core';
import { HIGH_HZ, LOW_HZ, SECONDS_PER_INTERVAL, TRACE_SAMPLES_PER_INTERVAL, traceSchedule } from '../web/src/views/audio/audio-schedule';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

const POINTS: SplineInput['points'] = [
  [0, 0],
  [1, 2],
  [3, 1],
  [4, 3],
  [6, 0],
];

function traced(input: SplineInput, quantity: 'y' | 'first' | 'second') {
  const solution = core.solver().solve(input);
  const samples = solution.sample(TRACE_SAMPLES_PER_INTERVAL);
  const schedule = traceSchedule(samples, solution.knots, quantity);
  if (schedule === null) throw new Error('a curve has a schedule');
  return { solution, samples, schedule };
}

/** The largest ratio of pitches on the two sides of each interior knot (the samples just before and at the knot). */
function jumpsAtKnots(input: SplineInput): number[] {
  const { samples, schedule } = traced(input, 'second');
  const ratios: number[] = [];
  for (let k = 1; k < samples.u.length; k += 1) {
    if (samples.interval[k] !== samples.interval[k - 1]) {
      const [before, after] = [schedule.frequencies[k - 1] ?? 0, schedule.frequencies[k] ?? 0];
      ratios.push(Math.max(before, after) / Math.min(before, after));
    }
  }
  return ratios;
}

describe('the audio schedule', () => {
  it('maps y onto two octaves, exponentially, x onto the stereo field and u onto time', () => {
    const { solution, samples, schedule } = traced({ points: POINTS, method: 'natural' }, 'y');
    const ys = Array.from({ length: samples.u.length }, (_, k) => samples.value[2 * k + 1] as number);
    const xs = Array.from({ length: samples.u.length }, (_, k) => samples.value[2 * k] as number);
    const [low, high] = [Math.min(...ys), Math.max(...ys)];
    const [left, right] = [Math.min(...xs), Math.max(...xs)];
    ys.forEach((y, k) => {
      const expected = LOW_HZ * (HIGH_HZ / LOW_HZ) ** ((y - low) / (high - low));
      expect(schedule.frequencies[k]).toBeCloseTo(expected, 9);
      expect(schedule.pans[k]).toBeCloseTo((2 * ((xs[k] as number) - left)) / (right - left) - 1, 12);
    });
    expect(Math.min(...schedule.frequencies)).toBeCloseTo(LOW_HZ, 9);
    expect(Math.max(...schedule.frequencies)).toBeCloseTo(HIGH_HZ, 9);
    const intervals = solution.intervalCount;
    expect(schedule.duration).toBeCloseTo(SECONDS_PER_INTERVAL * intervals, 12);
    // Uniform knots u_i = i: a tick every SECONDS_PER_INTERVAL seconds, and time proportional to u.
    expect(schedule.ticks).toEqual(Array.from({ length: intervals + 1 }, (_, i) => expect.closeTo(SECONDS_PER_INTERVAL * i, 12)));
    for (const [k, u] of samples.u.entries()) expect(schedule.times[k]).toBeCloseTo(u * SECONDS_PER_INTERVAL, 12);
  });

  it("jumps in pitch for x'' at a cardinal spline's knots, and not at a natural spline's", () => {
    const cardinal = jumpsAtKnots({ points: POINTS, method: 'cardinal', tension: 0.5 });
    const natural = jumpsAtKnots({ points: POINTS, method: 'natural' });
    expect(cardinal.length).toBe(POINTS.length - 2);
    expect(Math.min(...cardinal)).toBeGreaterThan(1.2);
    // The natural spline's x'' is continuous: beside a knot the pitch moves only as far as in one sample step.
    expect(Math.max(...natural)).toBeLessThan(1.05);
  });

  it('traces one interval alone, from its start, with a tick at both its knots', () => {
    const solution = core.solver().solve({ points: POINTS, method: 'natural' });
    const samples = solution.sample(TRACE_SAMPLES_PER_INTERVAL);
    const schedule = traceSchedule(samples, solution.knots, 'first', { kind: 'interval', index: 2 });
    expect(schedule?.duration).toBe(SECONDS_PER_INTERVAL);
    expect(schedule?.times[0]).toBe(0);
    expect(schedule?.times.length).toBe(TRACE_SAMPLES_PER_INTERVAL);
    expect(schedule?.ticks).toEqual([0, SECONDS_PER_INTERVAL]);
  });

  it('holds the middle pitch when the quantity is constant', () => {
    const { schedule } = traced(
      {
        points: [
          [0, 1],
          [1, 1],
          [2, 1],
        ],
        method: 'natural',
      },
      'y',
    );
    for (const frequency of schedule.frequencies) expect(frequency).toBeCloseTo(Math.sqrt(LOW_HZ * HIGH_HZ), 9);
  });
});
