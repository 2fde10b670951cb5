/**
 * The one typed entry to the spline core (see API.md): loads the wasm module once, in the browser
 * or in Node, and wraps its flat-array calls. Every wasm object is freed here, within the call
 * that made it or (the latest solve's result, see `Kept`) when the current task ends, so nothing
 * has to be kept alive or disposed of by the caller.
 */
import { SplineError } from './error';
import { toWasmArguments, type WasmSolveArguments } from './input';
import { COORDINATES, NUMBERS_PER_INTERVAL, pairAt } from './layout';
import type { CurvePoint, Solution, SplineInput, TridiagonalSystem, Vec2 } from './types';
import initWasm, {
  bezier as wasmBezier,
  evaluate as wasmEvaluate,
  initSync,
  Part,
  sample as wasmSample,
  solve as wasmSolve,
  SolveError as WasmSolveError,
  type SolveResult as WasmSolveResult,
} from './wasm/spline_wasm.js';

export * from './types';
export { SplineError } from './error';
export { accuracyWarning, MIN_TRUSTED_DIGITS } from './accuracy';
export * from './limits';

export interface SplineCore {
  /** One wasm call: knots, slopes, coefficients, Bézier, and the system for the C2 family (the last two computed by the core when first read). */
  solve(input: SplineInput): Solution;
  /** P, dP/du, d²P/du² on `interval` at ū in [0, 1] (computed by the core). */
  evaluate(solution: Solution, interval: number, ubar: number): CurvePoint;
  /** `perInterval` samples per interval (plus the end): u, P, P', P'' interleaved, computed by the core. */
  sample(solution: Solution, perInterval: number): Samples;
}

export interface Samples {
  readonly u: Float64Array;
  readonly value: Float64Array;
  readonly first: Float64Array;
  readonly second: Float64Array;
  /** interval of each sample */
  readonly interval: Uint32Array;
}

/** The module wasm-bindgen writes next to this file (web/src/core/wasm/, built by the bootstrap). */
const WASM_URL = new URL('./wasm/spline_wasm_bg.wasm', import.meta.url);

let loading: Promise<SplineCore> | null = null;
/** The memory of the loaded module, where solve() results are read. */
let memory: WebAssembly.Memory | null = null;

/** Loads and instantiates the wasm module once (browser: fetch via Vite's URL; Node: read the file). */
export function loadSplineCore(): Promise<SplineCore> {
  loading ??= instantiate().then(
    () => CORE,
    (cause: unknown) => {
      loading = null; // let a later call try again
      throw cause;
    },
  );
  return loading;
}

/**
 * Node (a file: URL, where fetch cannot go) reads the module from disk; a browser fetches it.
 * Node's fs comes from process.getBuiltinModule (Node 20.16+), not an import, so that the browser
 * build does not see it and the module works under any loader (Vite's module runner included).
 */
async function instantiate(): Promise<void> {
  if (WASM_URL.protocol === 'file:') {
    const fs = globalThis.process?.getBuiltinModule?.('node:fs');
    if (fs === undefined) throw new Error('Reading the wasm core from a file needs Node.js 20.16 or later');
    memory = initSync({ module: fs.readFileSync(WASM_URL) }).memory;
  } else {
    memory = (await initWasm({ module_or_path: WASM_URL })).memory;
  }
}

function wasmMemory(): WebAssembly.Memory {
  if (memory === null) throw new Error('the wasm core is not loaded: await loadSplineCore() first');
  return memory;
}

const CORE: SplineCore = { solve, evaluate, sample };

/**
 * One wasm solve; the knots, slopes and coefficients are copied out at once, in one copy (see copyCurve). The Bézier points and
 * the system are computed by the core when first read (and then kept): the Bézier points from the
 * coefficients; the system is copied from the wasm result while that is kept (see `Kept`), and
 * otherwise solved again from the same input. So a caller that only needs the curve copies 88
 * bytes per point out of wasm instead of 240.
 */
function solve(input: SplineInput): Solution {
  const args = toWasmArguments(input);
  const pointCount = args.points.length / COORDINATES;
  releaseKept();
  const result = solveInWasm(args);
  let curve: Curve;
  try {
    curve = copyCurve(result);
  } catch (cause) {
    result.free();
    throw cause;
  }
  const { knots, coefficients } = curve;
  const trustedDigits = result.trusted_digits() ?? null;
  const retained = result.length(Part.Diagonal) > 0 ? keep(result) : null;
  if (retained === null) result.free();
  // The points are not kept (the caller may change them): solving again takes them from the
  // coefficients, where a0 of interval i is P_i, and the last point of an open curve from here.
  const lastPoint = pairAt(args.points, pointCount - 1);
  let bezier: Float64Array | undefined;
  let system: TridiagonalSystem | undefined;
  return {
    pointCount,
    intervalCount: coefficients.length / NUMBERS_PER_INTERVAL,
    ...curve,
    trustedDigits,
    get bezier() {
      return (bezier ??= wasmBezier(coefficients, knots));
    },
    get system() {
      if (retained === null) return null;
      system ??=
        retained.result === null
          ? solveSystem({ ...args, points: pointsOf(coefficients, pointCount, lastPoint) })
          : readSystem(retained.result);
      return system;
    },
  };
}

/**
 * The wasm result of the latest solve() of a C2 method, kept until the current task ends or the
 * next solve() begins, whichever comes first: a frame that is rendered right after its solve
 * copies the system from it instead of solving again, and at most one result is alive at a time.
 */
interface Kept {
  result: WasmSolveResult | null;
}

let kept: Kept | null = null;

function keep(result: WasmSolveResult): Kept {
  const entry: Kept = { result };
  kept = entry;
  queueMicrotask(() => {
    if (kept === entry) releaseKept();
  });
  return entry;
}

function releaseKept(): void {
  if (kept === null) return;
  kept.result?.free();
  kept.result = null;
  kept = null;
}

/** P_0 .. P_{pointCount-1} interleaved: a0 of each interval, then `lastPoint` if there is no interval from it. */
function pointsOf(coefficients: Float64Array, pointCount: number, lastPoint: Vec2): Float64Array {
  const points = new Float64Array(COORDINATES * pointCount);
  const intervalCount = coefficients.length / NUMBERS_PER_INTERVAL;
  for (let interval = 0; interval < intervalCount; interval += 1) {
    points[COORDINATES * interval] = coefficients[NUMBERS_PER_INTERVAL * interval] ?? Number.NaN;
    points[COORDINATES * interval + 1] = coefficients[NUMBERS_PER_INTERVAL * interval + 1] ?? Number.NaN;
  }
  if (intervalCount < pointCount) points.set(lastPoint, COORDINATES * (pointCount - 1));
  return points;
}

/** The wasm solve of `args`; the core's error becomes a SplineError. */
function solveInWasm(args: WasmSolveArguments): WasmSolveResult {
  try {
    return wasmSolve(args.points, args.closed, args.parametrization, args.alpha, args.knots, args.method, args.tension, args.endSlopes);
  } catch (cause) {
    throw cause instanceof WasmSolveError ? fromWasmError(cause) : cause;
  }
}

/** The parts of a solution that drawing needs. */
interface Curve {
  readonly knots: Float64Array;
  readonly slopes: Float64Array;
  readonly coefficients: Float64Array;
}

/**
 * The knots, slopes and coefficients of a wasm result in one copy: the result keeps them back to
 * back in that order (see SolveResult in crates/spline-wasm), so one ArrayBuffer is copied out of
 * the module's memory and each part is a view of its own run in it.
 */
function copyCurve(result: WasmSolveResult): Curve {
  const lengths = [Part.Knots, Part.Slopes, Part.Coefficients].map((part) => result.length(part)) as [number, number, number];
  const [knotCount, slopeCount, coefficientCount] = lengths;
  const start = result.pointer(Part.Knots);
  const end = start + Float64Array.BYTES_PER_ELEMENT * (knotCount + slopeCount + coefficientCount);
  const buffer = wasmMemory().buffer.slice(start, end);
  return {
    knots: new Float64Array(buffer, 0, knotCount),
    slopes: new Float64Array(buffer, Float64Array.BYTES_PER_ELEMENT * knotCount, slopeCount),
    coefficients: new Float64Array(buffer, Float64Array.BYTES_PER_ELEMENT * (knotCount + slopeCount), coefficientCount),
  };
}

/** A copy of one part of a wasm result, read from the module's memory. */
function copyPart(result: WasmSolveResult, which: Part): Float64Array {
  return new Float64Array(wasmMemory().buffer, result.pointer(which), result.length(which)).slice();
}

/** The tridiagonal system of `args`, which solved before with a C2 method. */
function solveSystem(args: WasmSolveArguments): TridiagonalSystem {
  const result = solveInWasm(args);
  try {
    return readSystem(result);
  } finally {
    result.free();
  }
}

/** Copies the system out of a wasm result that has one. */
function readSystem(result: WasmSolveResult): TridiagonalSystem {
  const part = (which: Part): Float64Array => copyPart(result, which);
  const gamma = part(Part.CyclicGamma);
  const cyclic = gamma.length > 0;
  return {
    lower: part(Part.Lower),
    diagonal: part(Part.Diagonal),
    upper: part(Part.Upper),
    rhs: part(Part.Rhs),
    cyclic,
    steps: {
      pivot: part(Part.Pivot),
      upperPrime: part(Part.UpperPrime),
      rhsPrime: part(Part.RhsPrime),
      solution: part(Part.Solution),
      cyclic: cyclic
        ? { gamma: gamma[0] ?? Number.NaN, z: part(Part.CyclicZ), factor: pairAt(part(Part.CyclicFactor), 0), solution: part(Part.CyclicSolution) }
        : null,
    },
  };
}

function evaluate(solution: Solution, interval: number, ubar: number): CurvePoint {
  if (!Number.isInteger(interval) || interval < 0 || interval >= solution.intervalCount) {
    throw new RangeError(`interval ${interval} is not in 0..${solution.intervalCount - 1}`);
  }
  if (!(ubar >= 0 && ubar <= 1)) throw new RangeError(`ū = ${ubar} is not in [0, 1]`);
  const start = NUMBERS_PER_INTERVAL * interval;
  const numbers = wasmEvaluate(
    solution.coefficients.subarray(start, start + NUMBERS_PER_INTERVAL),
    solution.knots.subarray(interval, interval + 2),
    ubar,
  );
  return { value: pairAt(numbers, 0), first: pairAt(numbers, 1), second: pairAt(numbers, 2) };
}

function sample(solution: Solution, perInterval: number): Samples {
  if (!Number.isInteger(perInterval) || perInterval < 1) {
    throw new RangeError(`samples per interval must be a positive integer, not ${perInterval}`);
  }
  const samples = wasmSample(solution.coefficients, solution.knots, perInterval);
  try {
    return { u: samples.u(), value: samples.value(), first: samples.first(), second: samples.second(), interval: samples.interval() };
  } finally {
    samples.free();
  }
}

/** The core's error as a SplineError with its sentence filled in; frees the wasm object. */
function fromWasmError(error: WasmSolveError): SplineError {
  try {
    return SplineError.fromTemplate(error.code() as SplineError['code'], error.template(), {
      index: error.index(),
      next: error.next(),
      needed: error.needed(),
      got: error.got(),
    });
  } finally {
    error.free();
  }
}
