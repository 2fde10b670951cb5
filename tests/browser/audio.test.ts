/**
 * The audio trace rendered by Chromium's Web Audio in an OfflineAudioContext: the pitch measured
 * in the buffer (from its zero crossings) follows the schedule made from the core's samples, the
 * stereo position follows x, and for x'' the pitch jumps at a cardinal spline's knots and not at a
 * natural spline's. And the controls: S on the canvas and the buttons play, with a status line.
 */
import { describe, expect, test } from 'vitest';
import type { SplineInput } from '../../web/src/core';
import { appState, devUrl, setAppState, withPage } from './harness';

const SAMPLE_RATE = 44_100;
/** Pitch is measured over windows this long (s): about 7 to 26 periods of LOW_HZ..HIGH_HZ. */
const WINDOW_SECONDS = 0.03;
/** Windows this close to a knot or to the ends (fades) are left out of the comparison with the schedule. */
const KNOT_MARGIN_SECONDS = 0.03;

const POINTS: SplineInput['points'] = [
  [0, 0],
  [1, 2],
  [3, 1],
  [4, 3],
  [6, 0],
];

/** What the page rendered: both channels, and the schedule it played. */
interface Rendered {
  readonly left: number[];
  readonly right: number[];
  readonly times: number[];
  readonly frequencies: number[];
  readonly pans: number[];
  readonly ticks: number[];
}

/** Renders the trace of `input` for `quantity` without ticks (which would blur the pitch), in the page. */
function renderInPage(input: SplineInput, quantity: string): string {
  return `(async () => {
    const { loadSplineCore } = await import('/src/core/index.ts');
    const { traceSchedule, TRACE_SAMPLES_PER_INTERVAL } = await import('/src/views/audio/audio-schedule.ts');
    const { playTrace } = await import('/src/views/audio/audio-player.ts');
    const core = await loadSplineCore();
    // Sampling is the second module's (fetched after the first frame).
    await core.loadSecondModule();
    const solution = core.solver().solve(${JSON.stringify(input)});
    const schedule = traceSchedule(solution.sample(TRACE_SAMPLES_PER_INTERVAL), solution.knots, '${quantity}');
    const context = new OfflineAudioContext(2, Math.ceil(${SAMPLE_RATE} * schedule.duration), ${SAMPLE_RATE});
    playTrace(context, schedule, 0, false);
    const buffer = await context.startRendering();
    return {
      left: Array.from(buffer.getChannelData(0)),
      right: Array.from(buffer.getChannelData(1)),
      times: Array.from(schedule.times),
      frequencies: Array.from(schedule.frequencies),
      pans: Array.from(schedule.pans),
      ticks: schedule.ticks,
    };
  })()`;
}

/**
 * The pitch of `signal` over [from, to) seconds: the rising zero crossings, each placed by linear
 * interpolation between the two samples around it, and the mean period between the first and last.
 */
function measuredPitch(signal: readonly number[], from: number, to: number): number {
  const crossings: number[] = [];
  for (let k = Math.max(1, Math.round(from * SAMPLE_RATE)); k < Math.min(signal.length, Math.round(to * SAMPLE_RATE)); k += 1) {
    const [before, after] = [signal[k - 1] ?? 0, signal[k] ?? 0];
    if (before < 0 && after >= 0) crossings.push((k - 1 + before / (before - after)) / SAMPLE_RATE);
  }
  const [first, last] = [crossings[0] ?? 0, crossings[crossings.length - 1] ?? 0];
  return (crossings.length - 1) / (last - first);
}

/** The schedule's pitch at t, ramped linearly between its points (as the player ramps it). */
function scheduledAt(times: readonly number[], values: readonly number[], t: number): number {
  const k = Math.max(
    1,
    times.findIndex((time) => time >= t),
  );
  const [t0, t1, v0, v1] = [times[k - 1] ?? 0, times[k] ?? 0, values[k - 1] ?? 0, values[k] ?? 0];
  return t1 > t0 ? v0 + ((v1 - v0) * (t - t0)) / (t1 - t0) : v1;
}

/** RMS of `signal` over [from, to) seconds. */
function rms(signal: readonly number[], from: number, to: number): number {
  const part = signal.slice(Math.round(from * SAMPLE_RATE), Math.round(to * SAMPLE_RATE));
  return Math.sqrt(part.reduce((sum, value) => sum + value * value, 0) / part.length);
}

/** The pitch ratio across each interior knot: a window just before it against one just after. */
function ratiosAtKnots(rendered: Rendered, mono: readonly number[]): number[] {
  return rendered.ticks.slice(1, -1).map((knot) => {
    const before = measuredPitch(mono, knot - 0.005 - WINDOW_SECONDS, knot - 0.005);
    const after = measuredPitch(mono, knot + 0.005, knot + 0.005 + WINDOW_SECONDS);
    return Math.max(before, after) / Math.min(before, after);
  });
}

describe('the audio trace in an OfflineAudioContext', () => {
  test('the rendered pitch follows y(u) as scheduled, and the stereo position follows x', async () => {
    await withPage({ url: devUrl() }, async ({ page }) => {
      const rendered = (await page.evaluate(renderInPage({ points: POINTS, method: 'natural' }, 'y'))) as Rendered;
      // Equal-power panning of one source: left ∝ cos θ, right ∝ sin θ with θ = π (pan + 1)/4, both ≥ 0,
      // so their sum crosses zero where the source does.
      const mono = rendered.left.map((value, k) => value + (rendered.right[k] ?? 0));
      const duration = rendered.left.length / SAMPLE_RATE;
      let compared = 0;
      for (let start = KNOT_MARGIN_SECONDS; start + WINDOW_SECONDS < duration - KNOT_MARGIN_SECONDS; start += WINDOW_SECONDS) {
        const middle = start + WINDOW_SECONDS / 2;
        if (rendered.ticks.some((knot) => Math.abs(knot - middle) < KNOT_MARGIN_SECONDS)) continue;
        const expected = scheduledAt(rendered.times, rendered.frequencies, middle);
        expect(Math.abs(measuredPitch(mono, start, start + WINDOW_SECONDS) / expected - 1), `pitch at ${middle.toFixed(3)} s`).toBeLessThan(
          0.03,
        );
        const pan =
          (4 / Math.PI) *
            Math.atan2(rms(rendered.right, start, start + WINDOW_SECONDS), rms(rendered.left, start, start + WINDOW_SECONDS)) -
          1;
        expect(Math.abs(pan - scheduledAt(rendered.times, rendered.pans, middle)), `pan at ${middle.toFixed(3)} s`).toBeLessThan(0.05);
        compared += 1;
      }
      expect(compared).toBeGreaterThan(60);
    });
  });

  test("for x'' the pitch jumps at a cardinal spline's knots and not at a natural spline's", async () => {
    await withPage({ url: devUrl() }, async ({ page }) => {
      const ratios = async (input: SplineInput): Promise<number[]> => {
        const rendered = (await page.evaluate(renderInPage(input, 'second'))) as Rendered;
        return ratiosAtKnots(
          rendered,
          rendered.left.map((value, k) => value + (rendered.right[k] ?? 0)),
        );
      };
      const cardinal = await ratios({ points: POINTS, method: 'cardinal', tension: 0.5 });
      const natural = await ratios({ points: POINTS, method: 'natural' });
      expect(cardinal.length).toBe(POINTS.length - 2);
      expect(Math.min(...cardinal)).toBeGreaterThan(1.15);
      expect(Math.max(...natural)).toBeLessThan(1.05);
    });
  });
});

test('S on the canvas and the buttons play the curve and its intervals, and say what plays', async () => {
  await withPage({ viewport: { width: 1280, height: 800 } }, async ({ page }) => {
    await appState(page);
    await setAppState(page, { points: POINTS });
    const status = page.getByTestId('audio-status');
    await page.getByTestId('spline-canvas').focus();
    await page.keyboard.press('s');
    await expect.poll(() => status.innerText()).toBe('Playing the curve: the pitch follows y(u).');
    await page.getByTestId('audio-quantity').selectOption('second');
    await page.getByTestId('audio-next').click();
    await expect.poll(() => status.innerText()).toBe('Playing interval 0, P0 to P1: the pitch follows x″(u).');
    await page.keyboard.press(']');
    await expect.poll(() => status.innerText()).toBe('Playing interval 1, P1 to P2: the pitch follows x″(u).');
    await page.getByTestId('audio-stop').click();
    await expect.poll(() => status.innerText()).toBe('Stopped.');
  });
});
