/**
 * The one typed entry to the spline core (see API.md): loads the wasm module once, in the browser
 * or in Node, and wraps its flat-array calls. Every wasm object is freed here, within the call
 * that made it, so nothing has to be kept alive or disposed of by the caller, and what solve()
 * returns is plain data: reading any part of it, at any time, calls no wasm.
 */
import { fromWasmError } from './error';
import {
  type AnswerInput,
  type Exercise,
  type ExerciseGrade,
  type ExerciseSpec,
  exerciseAnswer,
  exerciseSlips,
  gradeExercise,
  makeExercise,
  type SlipValues,
} from './exercise';
import { toWasmArguments, type WasmSolveArguments } from './input';
import { COORDINATES, NUMBERS_PER_INTERVAL, pairAt } from './layout';
import type { CurvePoint, Solution, SplineInput, TridiagonalSystem } from './types';
import initWasm, {
  initSync,
  Part,
  SolveError as WasmSolveError,
  type SolveResult as WasmSolveResult,
  evaluate as wasmEvaluate,
  interval_lengths as wasmIntervalLengths,
  points_at_equal_lengths as wasmPointsAtEqualLengths,
  sample as wasmSample,
  solve as wasmSolve,
} from './wasm/spline_wasm.js';

export { accuracyWarning, MIN_TRUSTED_DIGITS } from './accuracy';
export { SplineError } from './error';
export type {
  AnswerInput,
  AnswerNumber,
  Axis,
  Exercise,
  ExerciseGrade,
  ExerciseKind,
  ExerciseSpec,
  ExerciseTarget,
  Given,
  GivenQuantity,
  Slip,
  SlipCode,
  SlipValues,
  ThomasQuantity,
} from './exercise';
export { EXERCISE_KINDS, MAX_SEED, readAnswer } from './exercise';
export * from './limits';
export * from './types';

/** What a solve copies out of wasm besides the curve. */
export interface SolveOptions {
  /**
   * The C2 family's system and the Thomas (and Sherman-Morrison) records (default true); without
   * them `Solution.system` is null (compare's second curve and the benchmarks' curve-only solves).
   */
  readonly system?: boolean;
}

export interface SplineCore {
  /** One wasm solve, copied out as plain data: knots, slopes, coefficients, Bézier points, and the system when asked for. */
  solve(input: SplineInput, options?: SolveOptions): Solution;
  /** P, dP/du, d²P/du² on `interval` at ū in [0, 1] (computed by the core). */
  evaluate(solution: Solution, interval: number, ubar: number): CurvePoint;
  /** `perInterval` samples per interval (plus the end): u, P, P', P'' interleaved, computed by the core. */
  sample(solution: Solution, perInterval: number): Samples;
  /** The arc length of each interval, ∫ |P′(u)| du over [u_i, u_{i+1}] (adaptive Gauss–Legendre in the core), and of the curve. */
  lengths(solution: Solution): ArcLengths;
  /** `count` + 1 points at equal steps of the curve's length, interleaved: where a point moving at constant speed is at equal times. */
  pointsAtEqualLengths(solution: Solution, count: number): Float64Array;
  /** The exercise of a kind and seed as the student sees it (the curve, the target, the givens; never the answer). */
  exercise(spec: ExerciseSpec): Exercise;
  /** Grades an answer (texts or numbers) to the digits it shows, naming the slip it shows; an unreadable answer is no attempt. */
  gradeExercise(spec: ExerciseSpec, answer: AnswerInput): ExerciseGrade;
  /** The right value(s) of an exercise: for the answer key only. */
  exerciseAnswer(spec: ExerciseSpec): number[];
  /** The slips the core recognises in an exercise, in the order grading tries them, and the value(s) each gives. */
  exerciseSlips(spec: ExerciseSpec): SlipValues[];
}

export interface ArcLengths {
  /** L_i of each interval, in order. */
  readonly intervals: Float64Array;
  /** The length of the curve, the sum of the L_i. */
  readonly total: number;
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

const CORE: SplineCore = {
  solve,
  evaluate,
  sample,
  lengths,
  pointsAtEqualLengths,
  exercise: makeExercise,
  gradeExercise,
  exerciseAnswer,
  exerciseSlips,
};

/**
 * One wasm solve: the knots, slopes, coefficients and Bézier points are copied out in one copy
 * (see copyCurve), the system when `options.system` asks for it, and the wasm result is freed.
 */
function solve(input: SplineInput, options: SolveOptions = {}): Solution {
  const args = toWasmArguments(input);
  const result = solveInWasm(args);
  try {
    const curve = copyCurve(result);
    const wantsSystem = options.system ?? true;
    return {
      pointCount: args.points.length / COORDINATES,
      intervalCount: curve.coefficients.length / NUMBERS_PER_INTERVAL,
      ...curve,
      system: wantsSystem && result.length(Part.Diagonal) > 0 ? readSystem(result) : null,
      trustedDigits: result.trusted_digits() ?? null,
    };
  } finally {
    result.free();
  }
}

/** How many wasm solves this module has made: the count tests and benchmarks compare per frame. */
let wasmSolves = 0;

/** The number of wasm solves so far (solve() makes exactly one per call). */
export function wasmSolveCount(): number {
  return wasmSolves;
}

/** The wasm solve of `args`; the core's error becomes a SplineError. */
function solveInWasm(args: WasmSolveArguments): WasmSolveResult {
  wasmSolves += 1;
  try {
    return wasmSolve(
      args.points,
      args.closed,
      args.parametrization,
      args.alpha,
      args.knots,
      args.method,
      args.tension,
      args.endSlopes,
      args.knotShapes,
    );
  } catch (cause) {
    throw cause instanceof WasmSolveError ? fromWasmError(cause) : cause;
  }
}

/** The parts of a solution that drawing needs. */
interface Curve {
  readonly knots: Float64Array;
  readonly slopes: Float64Array;
  readonly coefficients: Float64Array;
  readonly bezier: Float64Array;
  readonly incomingSlopes: Float64Array | null;
}

/** The curve's parts, in the order the wasm result keeps them back to back. */
const CURVE_PARTS = [Part.Knots, Part.Slopes, Part.Coefficients, Part.Bezier, Part.IncomingSlopes] as const;

/**
 * The knots, slopes, coefficients, Bézier points and incoming slopes of a wasm result in one copy: the result keeps
 * them back to back in that order (see SolveResult in crates/spline-wasm), so one ArrayBuffer is
 * copied out of the module's memory and each part is a view of its own run in it.
 */
function copyCurve(result: WasmSolveResult): Curve {
  const lengths = CURVE_PARTS.map((part) => result.length(part));
  const start = result.pointer(Part.Knots);
  const total = lengths.reduce((sum, length) => sum + length, 0);
  const buffer = wasmMemory().buffer.slice(start, start + Float64Array.BYTES_PER_ELEMENT * total);
  let offset = 0;
  const [knots, slopes, coefficients, bezier, incomingSlopes] = lengths.map((length) => {
    const view = new Float64Array(buffer, Float64Array.BYTES_PER_ELEMENT * offset, length);
    offset += length;
    return view;
  }) as [Float64Array, Float64Array, Float64Array, Float64Array, Float64Array];
  return { knots, slopes, coefficients, bezier, incomingSlopes: incomingSlopes.length > 0 ? incomingSlopes : null };
}

/** A copy of one part of a wasm result, read from the module's memory. */
function copyPart(result: WasmSolveResult, which: Part): Float64Array {
  return new Float64Array(wasmMemory().buffer, result.pointer(which), result.length(which)).slice();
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
        ? {
            gamma: gamma[0] ?? Number.NaN,
            z: part(Part.CyclicZ),
            factor: pairAt(part(Part.CyclicFactor), 0),
            solution: part(Part.CyclicSolution),
          }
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

function lengths(solution: Solution): ArcLengths {
  const intervals = wasmIntervalLengths(solution.coefficients, solution.knots);
  return { intervals, total: intervals.reduce((sum, length) => sum + length, 0) };
}

function pointsAtEqualLengths(solution: Solution, count: number): Float64Array {
  if (!Number.isInteger(count) || count < 1) throw new RangeError(`the number of steps must be a positive integer, not ${count}`);
  return wasmPointsAtEqualLengths(solution.coefficients, solution.knots, count);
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
