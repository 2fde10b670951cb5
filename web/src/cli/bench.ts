/**
 * The JavaScript half of `npm run bench` (scripts/bench.mjs adds the native core and prints the
 * table): the open natural spline through n random-walk points, uniform knots, timed
 *   - wasm curve: a core Solver's solve without the system (points copied in; the knots, slopes and
 *                 coefficients read in place in wasm memory, as the editor reads them while no
 *                 view shows the system): what the solve computes, no more;
 *   - wasm + Bézier: the same, and the Bézier points read (computed from a0..a3 on that first
 *                 read, as the canvas reads them to stroke the curve);
 *   - wasm full:  the same with the system and the Thomas steps computed and kept;
 *   - d3:         d3-shape's curveNatural drawing into a context that does nothing;
 *   - plain:      the plain TypeScript system, Thomas solve and Hermite coefficients (plain-natural.ts).
 * Each time is the median of as many runs as fit a budget of points (the native benchmark's rule),
 * after one untimed run, in nanoseconds per point. wasmBytesPerPoint measures, in a module that
 * has solved nothing else, how much the wasm memory grows for one curve solve of n points.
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

/** One size's timings in nanoseconds per point. */
export interface JsTimings {
  readonly n: number;
  readonly runs: number;
  readonly wasmCurve: number;
  readonly wasmBezier: number;
  readonly wasmFull: number;
  readonly d3: number;
  readonly plain: number;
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

/** The walk of n points, interleaved and as the x and y columns d3 takes. */
function walkOf(n: number): { points: Float64Array; xs: Float64Array; ys: Float64Array } {
  const points = randomWalk(seededRandom(SEED), n);
  return { points, xs: points.filter((_, index) => index % 2 === 0), ys: points.filter((_, index) => index % 2 === 1) };
}

/** Times each contender at each of `sizes`; `report` is called after each size. */
export async function measureJs(sizes: readonly number[], report: (timings: JsTimings) => void): Promise<void> {
  const core = await loadSplineCore();
  const curveSolver = core.solver();
  const fullSolver = core.solver();
  for (const n of sizes) {
    const { points, xs, ys } = walkOf(n);
    const knots = uniformKnots(n);
    const runs = Math.min(MAX_RUNS, Math.max(MIN_RUNS, Math.floor(POINTS_PER_SIZE / n)));
    const [wasmCurve, wasmBezier, wasmFull, d3, plain] = medianMilliseconds(runs, [
      () => curveSolver.solve({ points, method: 'natural' }, { system: false }).coefficients,
      () => curveSolver.solve({ points, method: 'natural' }, { system: false }).bezier,
      () => fullSolver.solve({ points, method: 'natural' }).system,
      () => {
        const curve = curveNatural(NO_PATH);
        curve.lineStart();
        for (let index = 0; index < n; index += 1) curve.point(xs[index] as number, ys[index] as number);
        curve.lineEnd();
      },
      () => hermiteCoefficients(points, thomas(naturalSystem(points, knots)).solution, knots),
    ]).map((milliseconds) => milliseconds * (NANOSECONDS_PER_MILLISECOND / n)) as [number, number, number, number, number];
    report({ n, runs, wasmCurve, wasmBezier, wasmFull, d3, plain });
  }
  curveSolver.release();
  fullSolver.release();
}

/**
 * How many bytes of wasm memory one curve solve of n walk points needs, per point: the growth of
 * the module's memory from load to the end of the solve, its result still held. Meaningful only
 * in a process whose module has solved nothing else (scripts/bench.mjs runs one per size).
 */
export async function wasmBytesPerPoint(n: number): Promise<number> {
  const core = await loadSplineCore();
  // Once loaded, initSync returns the instance web/src/core made (the bytes are not used again).
  const { memory } = initSync({ module: wasmModuleBytes() });
  const loadedBytes = memory.buffer.byteLength;
  const { points } = walkOf(n);
  const solver = core.solver();
  solver.solve({ points, method: 'natural' }, { system: false });
  const grown = memory.buffer.byteLength - loadedBytes;
  solver.release();
  return grown / n;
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
