/**
 * The JavaScript half of `npm run bench` (scripts/bench.mjs adds the native core and prints the
 * table): the open natural spline through n random-walk points, uniform knots, timed
 *   - wasm:  solve() of web/src/core (points copied in; knots, slopes, coefficients copied out),
 *            and the same with every part of the Solution read (Bézier points, system);
 *   - d3:    d3-shape's curveNatural drawing into a context that does nothing;
 *   - plain: the plain TypeScript system, Thomas solve and Hermite coefficients (plain-natural.ts).
 * Each time is the median of as many runs as fit a budget of points (the native benchmark's rule),
 * after one untimed run, in nanoseconds per point. The wasm solve copies the knots, slopes and
 * coefficients out; its Bézier points and system are computed only when read (see
 * web/src/core/index.ts), and are not read here.
 */
import { readFileSync } from 'node:fs';
import { curveNatural } from 'd3-shape';
import { loadSplineCore } from '../core';
import { initSync } from '../core/wasm/spline_wasm.js';
import { hermiteCoefficients, naturalSystem, thomas, uniformKnots } from './plain-natural';
import { randomWalk, seededRandom } from './random-walk';

const WASM_FILE = new URL('../core/wasm/spline_wasm_bg.wasm', import.meta.url);
/** Runs per size: as many as make this many points in all, within [MIN_RUNS, MAX_RUNS]. */
const POINTS_PER_SIZE = 20_000_000;
const MIN_RUNS = 7;
const MAX_RUNS = 1_001;
/** The same walk on every run. */
const SEED = 0x5eed;
const NANOSECONDS_PER_MILLISECOND = 1e6;

/** One size's timings in nanoseconds per point, and the wasm memory it needed. */
export interface JsTimings {
  readonly n: number;
  readonly runs: number;
  readonly wasm: number;
  /** The same, then reading the Bézier points and the system too (which solves again). */
  readonly wasmEverything: number;
  readonly d3: number;
  readonly plain: number;
  /** Growth of the wasm memory since the module was loaded, per point, after solving n points. */
  readonly wasmMemoryBytesPerPoint: number;
}

/** A path context that ignores what it is given, so that only the curve's computation is timed. */
const NO_PATH: Parameters<typeof curveNatural>[0] = {
  moveTo(): void {},
  closePath(): void {},
  lineTo(): void {},
  quadraticCurveTo(): void {},
  bezierCurveTo(): void {},
  arcTo(): void {},
  arc(): void {},
  rect(): void {},
  toString: () => '',
};

/** The wasm module's file as web/src/core loads it. */
export function wasmModuleBytes(): Uint8Array {
  return readFileSync(WASM_FILE);
}

/** Times each contender at each of `sizes`; `report` is called after each size. */
export async function measureJs(sizes: readonly number[], report: (timings: JsTimings) => void): Promise<void> {
  const core = await loadSplineCore();
  // Once loaded, initSync returns the instance web/src/core made (the bytes are not used again):
  // its memory is where solve() allocates.
  const { memory } = initSync({ module: wasmModuleBytes() });
  const loadedBytes = memory.buffer.byteLength;
  for (const n of sizes) {
    const points = randomWalk(seededRandom(SEED), n);
    const xs = points.filter((_, index) => index % 2 === 0);
    const ys = points.filter((_, index) => index % 2 === 1);
    const knots = uniformKnots(n);
    const runs = Math.min(MAX_RUNS, Math.max(MIN_RUNS, Math.floor(POINTS_PER_SIZE / n)));
    const [wasm, wasmEverything, d3, plain] = medianMilliseconds(runs, [
      () => core.solve({ points, method: 'natural' }),
      () => {
        const solution = core.solve({ points, method: 'natural' });
        return [solution.bezier, solution.system];
      },
      () => {
        const curve = curveNatural(NO_PATH);
        curve.lineStart();
        for (let index = 0; index < n; index += 1) curve.point(xs[index] as number, ys[index] as number);
        curve.lineEnd();
      },
      () => hermiteCoefficients(points, thomas(naturalSystem(points, knots)).solution, knots),
    ]).map((milliseconds) => milliseconds * (NANOSECONDS_PER_MILLISECOND / n)) as [number, number, number, number];
    report({ n, runs, wasm, wasmEverything, d3, plain, wasmMemoryBytesPerPoint: (memory.buffer.byteLength - loadedBytes) / n });
  }
}

/**
 * The median wall time of `runs` calls of each of `contenders`, in milliseconds, after one untimed
 * call of each. The contenders take turns within each run, so that a change in the machine's load
 * (it is shared) falls on all of them alike.
 */
function medianMilliseconds(runs: number, contenders: readonly (() => unknown)[]): number[] {
  for (const contender of contenders) contender();
  const times = contenders.map((): number[] => []);
  for (let run = 0; run < runs; run += 1) {
    contenders.forEach((contender, index) => {
      const start = performance.now();
      contender();
      times[index]?.push(performance.now() - start);
    });
  }
  return times.map((samples) => samples.sort((a, b) => a - b)[Math.floor(runs / 2)] ?? Number.NaN);
}
