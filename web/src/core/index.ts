/**
 * The one typed entry to the spline core (see API.md): loads the wasm module once, in the browser
 * or in Node, and wraps its flat-array calls. Two ways to solve:
 *
 * - `core.solve()` returns plain data owned by the caller (each part copied out of wasm memory,
 *   the wasm result freed within the call): for the CLI, the tests and anything that keeps results.
 * - `core.solver().solve()` copies nothing: the HeldSolution's arrays are views of the wasm
 *   result, which the solver keeps alive until its next successful solve or `release()` (a failed
 *   solve keeps the previous one). This is what the frame loop uses, one solver per curve it draws.
 *   Reading its arrays calls no wasm; its getters only make new views when the module's memory has
 *   grown (growth detaches the old views, so read a getter again after any core call rather than
 *   keeping an array across one). Its readers (evaluate, sample, describe, lengths, forms, ...)
 *   are answered by the wasm result itself: nothing is copied out of wasm and back in. Reading it
 *   after its lifetime throws.
 */

import { message } from '../messages';
import {
  type BSplineExercise,
  type BSplineExerciseSpec,
  bsplineExerciseAnswer,
  bsplineExerciseSlips,
  gradeBSplineExercise,
  isBSplineKind,
  makeBSplineExercise,
} from './bspline-exercise';
import {
  type AnyExercise,
  type AnyExerciseSpec,
  type CurveExercise,
  type CurveExerciseKind,
  checkMakeItSo,
  curveExercise,
  gradeWhichCurve,
  isCurveKind,
  type MakeItSoExercise,
  makeItSoAnswer,
  type StudentCurve,
  whichCurveAnswer,
} from './curve-exercise';
import { spanAt } from './curve-parts';
import { type CurveDescription, NO_DESCRIPTION, readDescription } from './description';
import { fromWasmError, SplineError } from './error';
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
import {
  type BSplineSegmentBezier,
  type CubicForms,
  type DeCasteljauConstruction,
  type FourPoints,
  readBSplineSegmentBezier,
  readCubicForms,
  readDeCasteljau,
} from './forms';
import { beyondLimitOfPoint, methodOf, toWasmArguments, type WasmSolveArguments, writeSettings } from './input';
import { instantiateLaterModule, laterBindings } from './later-bindings';
import { bezierOf, COORDINATES, coefficientsOf, NUMBERS_PER_INTERVAL, pairAt, writeBezier } from './layout';
import { MAX_MAGNITUDE } from './limits';
import { methodRow } from './methods';
import type { CurvePoint, Solution, SplineInput, TridiagonalSystem, Vec2 } from './types';
import type { HeldCurve as LaterCurve, CurveSettings as LaterCurveSettings } from './wasm/spline_later_wasm.js';
import initWasm, {
  CurveSettings,
  initSync,
  Part,
  SolveError as WasmSolveError,
  type SolveResult as WasmSolveResult,
  solve as wasmSolve,
  uniform_bspline as wasmUniformBSpline,
} from './wasm/spline_wasm.js';

export { accuracyWarning, MIN_TRUSTED_DIGITS } from './accuracy';
export type {
  BezierSpan,
  BSplineCore,
  BSplineCurve,
  BSplineEnd,
  BSplineInput,
  BSplineInterpolation,
  BSplineInterpolationInput,
  BSplinePoint,
  DeBoorConstruction,
  DeBoorStep,
  HermiteSpan,
  Homogeneous,
  KnotInsertion,
  KnotKind,
} from './bspline';
export {
  CIRCLE_CORNER_WEIGHT,
  KNOT_KINDS,
  largestSpanDifference,
  loadBSplineCore,
  MAX_BSPLINE_DEGREE,
  MIN_BSPLINE_DEGREE,
} from './bspline';
export type {
  BSplineExercise,
  BSplineExerciseCurve,
  BSplineExerciseKind,
  BSplineExerciseSpec,
  BSplineGiven,
  BSplineGivenQuantity,
  BSplineTarget,
} from './bspline-exercise';
export { answerLabels, BSPLINE_EXERCISE_KINDS, DE_BOOR_ENTRY_LABELS, isBSplineKind } from './bspline-exercise';
export type {
  AnyExercise,
  AnyExerciseKind,
  AnyExerciseSpec,
  CurveChoice,
  CurveExercise,
  CurveExerciseKind,
  CurveQuestion,
  EditableSetting,
  ExerciseCurve,
  Goal,
  MakeItSoExercise,
  StudentCurve,
  WhichCurveExercise,
} from './curve-exercise';
export { ALL_EXERCISE_KINDS, choiceInput, goalValues, isCurveKind } from './curve-exercise';
export type {
  ContinuityOrder,
  Crossing,
  CurveDescription,
  Cusp,
  DescribedAxis,
  Extremum,
  Inflection,
  Joint,
  Overshoot,
  Trend,
  TrendPiece,
} from './description';
export { NO_DESCRIPTION } from './description';
export { needsSecondModule, SplineError } from './error';
export type {
  AnswerInput,
  AnswerNumber,
  Axis,
  CurveSlipCode,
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
export { EXERCISE_KINDS, GIVEN_SYMBOLS, MAX_SEED, ROW_ENTRY_LABELS, readAnswer } from './exercise';
export type { Basis, BSplineSegmentBezier, CubicForms, DeCasteljauConstruction, FourPoints, HermiteForm } from './forms';
export { bsplineSegmentBeside, bsplineSegmentPoints, MIN_BSPLINE_POINTS_OPEN } from './forms';
export * from './layout';
export * from './limits';
export * from './types';

/** What a solve computes besides the curve. */
export interface SolveOptions {
  /**
   * The C2 family's system and the Thomas (and Sherman-Morrison) records (default true); without
   * them the core stores nothing of the derivation and `Solution.system` is null (the frame loop
   * while no open view shows the system, compare's second curve, the benchmarks' curve-only solves).
   */
  readonly system?: boolean;
}

/**
 * A Solution held in wasm memory by a solver, which answers the readers of its curve itself: each
 * is one call on the wasm result, which already holds the numbers (nothing is copied in). A range
 * that is not the curve's (an interval it lacks, ū outside [0, 1], a count below 1) is a RangeError.
 */
export interface HeldSolution extends Solution {
  /** P, dP/du, d²P/du² on `interval` at ū in [0, 1] (computed by the core). */
  evaluate(interval: number, ubar: number): CurvePoint;
  /** `perInterval` samples per interval (plus the end): u, P, P', P'' interleaved, computed by the core. */
  sample(perInterval: number): Samples;
  /** What the curve looks like (rises and falls, extrema, overshoots, continuity, cusps, loops), computed by the core. */
  describe(): CurveDescription;
  /** The arc length of each interval, ∫ |P′(u)| du over [u_i, u_{i+1}] (adaptive Gauss–Legendre in the core), and of the curve. */
  lengths(): ArcLengths;
  /** The arc lengths of intervals `from` to `to` - 1, as `lengths` computes them: for a table that shows a few rows of many. */
  intervalLengths(from: number, to: number): Float64Array;
  /** `count` + 1 points at equal steps of the curve's length, interleaved: where a point moving at constant speed is at equal times. */
  pointsAtEqualLengths(count: number): Float64Array;
  /** Where a function y(x) goes beyond its data: each interval whose cubic leaves the range of its two y values, at its furthest point (the core's overshoot finder, as in `describe`). */
  overshoots(): FunctionOvershoot[];
  /** `interval`'s Hermite, power and Bézier forms and the basis matrices between them, computed by the core. */
  forms(interval: number): CubicForms;
  /** De Casteljau's construction at ū in [0, 1] on `interval`'s Bézier points, computed by the core. */
  deCasteljau(interval: number, ubar: number): DeCasteljauConstruction;
}

/**
 * Solves one curve at a time and keeps its wasm result alive: the HeldSolution that solve()
 * returns reads the result in wasm memory, valid until this solver's next successful solve or
 * release().
 */
export interface Solver {
  /** One wasm solve; the previous result is freed once this one succeeds. */
  solve(input: SplineInput, options?: SolveOptions): HeldSolution;
  /** The uniform cubic B-spline on `input`'s points (its `closed` too; nothing else is read), held as a solve's result is. */
  bspline(input: SplineInput): HeldSolution;
  /** Frees the result held (the last Solution returned can no longer be read). */
  release(): void;
}

export interface SplineCore {
  /** One wasm solve, copied out as plain data: knots, slopes, coefficients, Bézier points, and the system when asked for. */
  solve(input: SplineInput, options?: SolveOptions): Solution;
  /** A solver whose HeldSolutions are read in place in wasm memory and answer the curve's readers (see Solver). */
  solver(): Solver;
  /**
   * The uniform cubic B-spline on `input`'s points (open: n - 3 segments, closed: n; nothing but the
   * points and `closed` is read), copied out as a Solution: a Hermite spline through its joints,
   * knots 0, 1, ..., no system.
   */
  bspline(input: SplineInput): Solution;
  /** The Bézier points of the B-spline segment drawn by the control points D_k .. D_{k+3}, and the matrix M_SB. */
  bsplineSegmentBezier(control: FourPoints): BSplineSegmentBezier;
  /**
   * Fetches the second wasm module (crates/spline-later-wasm) once; a failed fetch may be tried
   * again. It holds what the first screen does not need: the exercises (every exercise method
   * below), bsplineSegmentBezier, and the HeldSolution readers but evaluate (samples, arc lengths,
   * the description, the overshoots, the forms, de Casteljau). A browser's first visit does not
   * carry it (the app fetches it after its first frame); in Node it is loaded with the core. Until
   * it is loaded, those throw a 'module-not-loaded' SplineError (needsSecondModule tells it apart).
   */
  loadSecondModule(): Promise<void>;
  /** Whether the second module is loaded (see loadSecondModule). */
  readonly secondModuleLoaded: boolean;
  /** The exercise of a kind and seed as the student sees it (the curve, the target, the givens; never the answer). */
  exercise(spec: ExerciseSpec): Exercise;
  /** Grades an answer (texts or numbers) to the digits it shows, naming the slip it shows; an unreadable answer is no attempt. */
  gradeExercise(spec: ExerciseSpec, answer: AnswerInput): ExerciseGrade;
  /** The right value(s) of an exercise: for the answer key only. */
  exerciseAnswer(spec: ExerciseSpec): number[];
  /** The slips the core recognises in an exercise, in the order grading tries them, and the value(s) each gives. */
  exerciseSlips(spec: ExerciseSpec): SlipValues[];
  /** The exercise of any kind, as the student sees it (exercise(), curveExercise() or bsplineExercise()). */
  anyExercise(spec: AnyExerciseSpec): AnyExercise;
  /** A B-spline exercise (a basis value, a de Boor step, a weight's effect) as the student sees it (./bspline-exercise.ts). */
  bsplineExercise(spec: BSplineExerciseSpec): BSplineExercise;
  /** Grades an answer to a B-spline exercise as gradeExercise grades the others. */
  gradeBSplineExercise(spec: BSplineExerciseSpec, answer: AnswerInput): ExerciseGrade;
  /** The right value(s) of a B-spline exercise: for the answer key only. */
  bsplineExerciseAnswer(spec: BSplineExerciseSpec): number[];
  /** The slips the core recognises in a B-spline exercise and the value(s) each gives. */
  bsplineExerciseSlips(spec: BSplineExerciseSpec): { readonly code: SlipValues['code']; readonly values: number[] }[];
  /** Kind 5 or 6 of a seed as the student sees it (./curve-exercise.ts). */
  curveExercise(spec: { readonly kind: CurveExerciseKind; readonly seed: number }): CurveExercise;
  /** Grades a pick of kind 5 by comparing its curve with the drawn one; no pick (null) is no attempt. */
  gradeWhichCurve(seed: number, choice: number | null): ExerciseGrade;
  /** Every pick of kind 5 that makes the drawn curve: for the answer key only. */
  whichCurveAnswer(seed: number): number[];
  /** Checks the student's curve against the goal of kind 6 and says how far off it is. */
  checkMakeItSo(exercise: MakeItSoExercise, curve: StudentCurve): ExerciseGrade;
  /** A curve that meets the goal of kind 6: for the answer key only. */
  makeItSoAnswer(seed: number): StudentCurve;
}

export interface ArcLengths {
  /** L_i of each interval, in order. */
  readonly intervals: Float64Array;
  /** The length of the curve, the sum of the L_i. */
  readonly total: number;
}

/** Where interval `interval` of a function y(x) goes furthest beyond its data: at ū, the point there, and by how much in y. */
export interface FunctionOvershoot {
  readonly interval: number;
  readonly ubar: number;
  readonly point: Vec2;
  /** How far above max(y_i, y_{i+1}) or below min(y_i, y_{i+1}), > 0. */
  readonly beyond: number;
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
/** The second module, beside it: fetched after the first frame (loadSecondModule), not by a first visit. */
const LATER_WASM_URL = new URL('./wasm/spline_later_wasm_bg.wasm', import.meta.url);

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
    // The CLI and the tests read everything at once, and a file costs no round trip.
    await instantiateLaterModule({ bytes: fs.readFileSync(LATER_WASM_URL) });
    later = Promise.resolve();
    secondModuleLoaded = true;
  } else {
    memory = (await initWasm({ module_or_path: WASM_URL })).memory;
  }
}

let later: Promise<void> | null = null;
let secondModuleLoaded = false;

/** Fetches and instantiates the second module once (a failure lets a later call try again). */
function loadSecondModule(): Promise<void> {
  later ??= instantiateLaterModule({ url: LATER_WASM_URL }).then(
    () => {
      secondModuleLoaded = true;
    },
    (cause: unknown) => {
      later = null;
      throw cause;
    },
  );
  return later;
}

/** Throws the 'module-not-loaded' SplineError unless the second module is loaded. */
function requireSecondModule(): void {
  if (!secondModuleLoaded) throw new SplineError('module-not-loaded', message('error.module-not-loaded'));
}

/** `call` once the second module is loaded; before, a 'module-not-loaded' SplineError. */
function withSecondModule<A extends unknown[], R>(call: (...args: A) => R): (...args: A) => R {
  return (...args) => {
    requireSecondModule();
    return call(...args);
  };
}

function wasmMemory(): WebAssembly.Memory {
  if (memory === null) throw new Error('the wasm core is not loaded: await loadSplineCore() first');
  return memory;
}

const CORE: SplineCore = {
  solve,
  solver: createSolver,
  bspline,
  bsplineSegmentBezier: withSecondModule(bsplineSegmentBezier),
  loadSecondModule,
  get secondModuleLoaded() {
    return secondModuleLoaded;
  },
  exercise: withSecondModule(makeExercise),
  gradeExercise: withSecondModule(gradeExercise),
  exerciseAnswer: withSecondModule(exerciseAnswer),
  exerciseSlips: withSecondModule(exerciseSlips),
  anyExercise: withSecondModule(({ kind, seed, at, sharedCurve }: AnyExerciseSpec) => {
    if (isCurveKind(kind)) return curveExercise({ kind, seed });
    if (isBSplineKind(kind)) return makeBSplineExercise({ kind, seed });
    return makeExercise({ kind, seed, at, sharedCurve });
  }),
  bsplineExercise: withSecondModule(makeBSplineExercise),
  gradeBSplineExercise: withSecondModule(gradeBSplineExercise),
  bsplineExerciseAnswer: withSecondModule(bsplineExerciseAnswer),
  bsplineExerciseSlips: withSecondModule(bsplineExerciseSlips),
  curveExercise: withSecondModule(curveExercise),
  gradeWhichCurve: withSecondModule(gradeWhichCurve),
  whichCurveAnswer: withSecondModule(whichCurveAnswer),
  checkMakeItSo: withSecondModule(checkMakeItSo),
  makeItSoAnswer: withSecondModule(makeItSoAnswer),
};

/** One wasm solve copied out as plain data; the wasm result is freed before it returns. */
function solve(input: SplineInput, options: SolveOptions = {}): Solution {
  const args = toWasmArguments(input);
  const result = solveInWasm(args, options);
  try {
    return copySolution(new ResultView(result, { buffer: new Float64Array(0) }, args));
  } finally {
    result.free();
  }
}

function createSolver(): Solver {
  let held: { readonly result: WasmSolveResult; readonly view: ResultView } | null = null;
  /** The Bézier points' buffer, kept from solve to solve (grown when a curve needs more). */
  const bezier = { buffer: new Float64Array(0) };
  const release = (): void => {
    if (held === null) return;
    held.view.release();
    held.result.free();
    held = null;
  };
  /** Keeps `result` (freeing the one held before) and returns its HeldSolution. */
  const hold = (result: WasmSolveResult, args: WasmSolveArguments | null): HeldSolution => {
    release();
    held = { result, view: new ResultView(result, bezier, args) };
    return held.view;
  };
  return {
    solve(input, options = {}) {
      const args = toWasmArguments(input);
      return hold(solveInWasm(args, options), args);
    },
    bspline(input) {
      return hold(bsplineInWasm(toWasmArguments(input)), null);
    },
    release,
  };
}

/** How many wasm solves this module has made: the count tests and benchmarks compare per frame. */
let wasmSolves = 0;

/** The number of wasm solves so far (solve() makes exactly one per call). */
export function wasmSolveCount(): number {
  return wasmSolves;
}

/** The settings each module's calls read, one object per module set again for each call (writeSettings). */
let solveSettings: CurveSettings | null = null;
let laterSettings: LaterCurveSettings | null = null;

/** The first screen's module's settings object, set to `args`. */
function settingsOf(args: WasmSolveArguments): CurveSettings {
  solveSettings ??= new CurveSettings(args.closed, args.parametrization, args.method);
  return writeSettings(solveSettings, args);
}

/** The wasm solve of `args`; the core's error becomes a SplineError. */
function solveInWasm(args: WasmSolveArguments, options: SolveOptions): WasmSolveResult {
  wasmSolves += 1;
  const withSystem = options.system ?? true;
  try {
    return wasmSolve(args.points, settingsOf(args), MAX_MAGNITUDE, withSystem);
  } catch (cause) {
    throw cause instanceof WasmSolveError ? solveError(cause) : cause;
  }
}

/** The wasm B-spline of `args`' points (counted as a solve: it is a curve of the frame); the core's error becomes a SplineError. */
function bsplineInWasm(args: WasmSolveArguments): WasmSolveResult {
  wasmSolves += 1;
  try {
    return wasmUniformBSpline(args.points, args.closed, MAX_MAGNITUDE);
  } catch (cause) {
    throw cause instanceof WasmSolveError ? solveError(cause) : cause;
  }
}

/** A solve's wasm error as a SplineError: a point beyond ±MAX_MAGNITUDE, or the core's own (fromWasmError). */
function solveError(error: WasmSolveError): SplineError {
  const [index, axis, value] = [error.index(), error.axis(), error.value()];
  if (error.code() !== 'beyond-limit' || index === undefined || axis === undefined || value === undefined) return fromWasmError(error);
  error.free();
  return beyondLimitOfPoint(index, axis === 0 ? 0 : 1, value);
}

/**
 * The trusted digits of a C2 solve's slopes (the core's error bound, computed by the second
 * module); null for the local methods, and while the second module has not arrived.
 */
function trustedDigitsOf(args: WasmSolveArguments, knots: Float64Array, slopes: Float64Array): number | null {
  if (methodRow(methodOf(args.method)).end === null || !secondModuleLoaded) return null;
  const later = laterBindings();
  laterSettings ??= new later.CurveSettings(args.closed, args.parametrization, args.method);
  return later.trusted_digits(args.points, knots, slopes, writeSettings(laterSettings, args)) ?? null;
}

/** The uniform cubic B-spline on `input`'s points, copied out; the wasm result is freed before it returns. */
function bspline(input: SplineInput): Solution {
  const result = bsplineInWasm(toWasmArguments(input));
  try {
    return copySolution(new ResultView(result, { buffer: new Float64Array(0) }, null));
  } finally {
    result.free();
  }
}

/**
 * A Solution read in place: each part a view of the wasm result's numbers in the module's memory.
 * The views are made again when the memory has grown (which detaches the old ones); after
 * release() every read throws, so that a Solution read beyond its lifetime cannot show another
 * curve's numbers. The Bézier points, which the core does not store, are computed from a0..a3 on
 * the first read (writeBezier) into a buffer the solver keeps from solve to solve; the slopes'
 * error bound (trustedDigits) on the first read too, by the second module, from the solve's input
 * (`args`, kept: its points are not read again before then). The readers are methods of the wasm
 * result, which holds the numbers they read.
 */
class ResultView implements HeldSolution {
  readonly pointCount: number;
  readonly intervalCount: number;
  readonly #result: WasmSolveResult;
  /** What was solved, for the error bound; null for a uniform B-spline, which solves no system. */
  readonly #args: WasmSolveArguments | null;
  /** The trusted digits once read (undefined: not yet asked for, or asked before the second module arrived). */
  #trustedDigits: number | null | undefined;
  readonly #hasSystem: boolean;
  readonly #hasIncomingSlopes: boolean;
  readonly #bezierBuffer: { buffer: Float64Array };
  #bezier: Float64Array | null = null;
  #buffer: ArrayBufferLike | null = null;
  #parts: Map<Part, Float64Array> = new Map();
  #system: TridiagonalSystem | null = null;
  /** This curve copied into the second module, for its readers: made on the first such read. */
  #later: LaterCurve | null = null;
  #released = false;

  constructor(result: WasmSolveResult, bezierBuffer: { buffer: Float64Array }, args: WasmSolveArguments | null) {
    this.#result = result;
    this.#bezierBuffer = bezierBuffer;
    this.#args = args;
    this.pointCount = result.length(Part.Slopes) / COORDINATES;
    this.intervalCount = result.length(Part.Coefficients) / NUMBERS_PER_INTERVAL;
    this.#hasSystem = result.length(Part.Diagonal) > 0;
    this.#hasIncomingSlopes = result.length(Part.IncomingSlopes) > 0;
  }

  get knots(): Float64Array {
    return this.#part(Part.Knots);
  }

  get slopes(): Float64Array {
    return this.#part(Part.Slopes);
  }

  get incomingSlopes(): Float64Array | null {
    return this.#hasIncomingSlopes ? this.#part(Part.IncomingSlopes) : null;
  }

  get coefficients(): Float64Array {
    return this.#part(Part.Coefficients);
  }

  get bezier(): Float64Array {
    const coefficients = this.coefficients;
    if (this.#bezier === null) {
      const holder = this.#bezierBuffer;
      if (holder.buffer.length < coefficients.length) holder.buffer = new Float64Array(coefficients.length);
      this.#bezier = holder.buffer.subarray(0, coefficients.length);
      writeBezier(coefficients, this.#bezier);
    }
    return this.#bezier;
  }

  /** Computed on the first read (trustedDigitsOf), and again while the second module has not arrived. */
  get trustedDigits(): number | null {
    if (this.#trustedDigits !== undefined) return this.#trustedDigits;
    const digits = this.#args === null ? null : trustedDigitsOf(this.#args, this.knots, this.slopes);
    if (secondModuleLoaded || digits !== null) this.#trustedDigits = digits;
    return digits;
  }

  get system(): TridiagonalSystem | null {
    if (!this.#hasSystem) return null;
    this.#part(Part.Diagonal);
    this.#system ??= readSystem((which) => this.#part(which));
    return this.#system;
  }

  evaluate(interval: number, ubar: number): CurvePoint {
    checkUbar(ubar);
    const numbers = this.#live().evaluate(checkedInterval(this, interval), ubar);
    return { value: pairAt(numbers, 0), first: pairAt(numbers, 1), second: pairAt(numbers, 2) };
  }

  sample(perInterval: number): Samples {
    if (!Number.isInteger(perInterval) || perInterval < 1) {
      throw new RangeError(`samples per interval must be a positive integer, not ${perInterval}`);
    }
    const samples = this.#laterCurve().sample(perInterval);
    try {
      return { u: samples.u(), value: samples.value(), first: samples.first(), second: samples.second(), interval: samples.interval() };
    } finally {
      samples.free();
    }
  }

  describe(): CurveDescription {
    if (this.intervalCount === 0) return NO_DESCRIPTION;
    const description = this.#laterCurve().describe();
    try {
      return readDescription(description);
    } finally {
      description.free();
    }
  }

  lengths(): ArcLengths {
    const intervals = this.intervalLengths(0, this.intervalCount);
    return { intervals, total: intervals.reduce((sum, length) => sum + length, 0) };
  }

  intervalLengths(from: number, to: number): Float64Array {
    if (!Number.isInteger(from) || !Number.isInteger(to) || from < 0 || to > this.intervalCount || from > to) {
      throw new RangeError(`intervals ${from} to ${to} are not within 0..${this.intervalCount}`);
    }
    return this.#laterCurve().interval_lengths(from, to);
  }

  pointsAtEqualLengths(count: number): Float64Array {
    if (!Number.isInteger(count) || count < 1) throw new RangeError(`the number of steps must be a positive integer, not ${count}`);
    return this.#laterCurve().points_at_equal_lengths(count);
  }

  overshoots(): FunctionOvershoot[] {
    const records = this.#laterCurve().overshoots_in_y();
    return Array.from({ length: records.length / OVERSHOOT_RECORD }, (_, k) => {
      const at = (offset: number): number => records[OVERSHOOT_RECORD * k + offset] ?? Number.NaN;
      return { interval: at(0), ubar: at(1), point: [at(2), at(3)], beyond: at(4) };
    });
  }

  forms(interval: number): CubicForms {
    const numbers = this.#laterCurve().forms(checkedInterval(this, interval));
    const { a0, a1, a2, a3 } = coefficientsOf(this, interval);
    return readCubicForms(numbers, interval, spanAt(this, interval), [a0, a1, a2, a3], bezierOf(this, interval));
  }

  deCasteljau(interval: number, ubar: number): DeCasteljauConstruction {
    checkUbar(ubar);
    const numbers = this.#laterCurve().de_casteljau(checkedInterval(this, interval), ubar);
    return readDeCasteljau(numbers, interval, ubar, bezierOf(this, interval));
  }

  release(): void {
    this.#released = true;
    this.#parts.clear();
    this.#system = null;
    this.#bezier = null;
    this.#later?.free();
    this.#later = null;
  }

  /**
   * This curve in the second module (its knots and a0..a3 copied there once), whose readers answer
   * the ones below the first screen; a 'module-not-loaded' SplineError before it has arrived. The
   * curve is closed when it has as many intervals as points (its last joins the last to the first).
   */
  #laterCurve(): LaterCurve {
    this.#live();
    requireSecondModule();
    this.#later ??= new (laterBindings().HeldCurve)(this.knots, this.coefficients, this.intervalCount === this.pointCount);
    return this.#later;
  }

  /** The wasm result, while it is held; throws once it is released. */
  #live(): WasmSolveResult {
    if (this.#released) throw new Error('this Solution was released: its solver has solved again or been released');
    return this.#result;
  }

  /** The view of `which`, made again if the module's memory has grown since the last one. */
  #part(which: Part): Float64Array {
    const result = this.#live();
    const { buffer } = wasmMemory();
    if (buffer !== this.#buffer) {
      this.#buffer = buffer;
      this.#parts.clear();
      this.#system = null;
    }
    let view = this.#parts.get(which);
    if (view === undefined) {
      view = new Float64Array(buffer, result.pointer(which), result.length(which));
      this.#parts.set(which, view);
    }
    return view;
  }
}

/**
 * The HeldSolution of no curve: no points, no numbers, and readers that answer as for a curve of no
 * intervals (no samples, no length, NO_DESCRIPTION; any interval is a RangeError). What a frame
 * carries while no state has been solved yet (a link whose points cannot make a curve), so that no
 * view shows another curve's numbers beside them.
 */
export const NO_CURVE: HeldSolution = {
  pointCount: 0,
  intervalCount: 0,
  knots: new Float64Array(0),
  slopes: new Float64Array(0),
  coefficients: new Float64Array(0),
  bezier: new Float64Array(0),
  incomingSlopes: null,
  system: null,
  trustedDigits: null,
  evaluate: (interval) => {
    throw intervalOutside(interval, 0);
  },
  sample: () => ({
    u: new Float64Array(0),
    value: new Float64Array(0),
    first: new Float64Array(0),
    second: new Float64Array(0),
    interval: new Uint32Array(0),
  }),
  describe: () => NO_DESCRIPTION,
  lengths: () => ({ intervals: new Float64Array(0), total: 0 }),
  intervalLengths: () => new Float64Array(0),
  pointsAtEqualLengths: () => new Float64Array(0),
  overshoots: () => [],
  forms: (interval) => {
    throw intervalOutside(interval, 0);
  },
  deCasteljau: (interval) => {
    throw intervalOutside(interval, 0);
  },
};

/** A Solution's numbers copied out: plain data that outlives the wasm result (and a solver's next solve). */
export function copySolution(solution: Solution): Solution {
  const system = solution.system;
  return {
    pointCount: solution.pointCount,
    intervalCount: solution.intervalCount,
    knots: solution.knots.slice(),
    slopes: solution.slopes.slice(),
    incomingSlopes: solution.incomingSlopes?.slice() ?? null,
    coefficients: solution.coefficients.slice(),
    bezier: solution.bezier.slice(),
    system: system === null ? null : copySystem(system),
    trustedDigits: solution.trustedDigits,
  };
}

/** A copy of every array of `system`. */
function copySystem(system: TridiagonalSystem): TridiagonalSystem {
  const { steps } = system;
  return {
    lower: system.lower.slice(),
    diagonal: system.diagonal.slice(),
    upper: system.upper.slice(),
    rhs: system.rhs.slice(),
    cyclic: system.cyclic,
    steps: {
      pivot: steps.pivot.slice(),
      upperPrime: steps.upperPrime.slice(),
      rhsPrime: steps.rhsPrime.slice(),
      solution: steps.solution.slice(),
      cyclic: steps.cyclic === null ? null : { ...steps.cyclic, z: steps.cyclic.z.slice(), solution: steps.cyclic.solution.slice() },
    },
  };
}

/** The system from its parts, each read by `part` (a view of wasm memory, or a copy). */
function readSystem(part: (which: Part) => Float64Array): TridiagonalSystem {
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

/** The numbers per overshoot of the wasm result: interval, ū, x, y, beyond. */
const OVERSHOOT_RECORD = 5;

/** The interval index checked against `solution`: a whole number below its interval count. */
function checkedInterval(solution: Solution, interval: number): number {
  if (!Number.isInteger(interval) || interval < 0 || interval >= solution.intervalCount)
    throw intervalOutside(interval, solution.intervalCount);
  return interval;
}

/** The RangeError of an interval that a curve of `count` intervals lacks. */
function intervalOutside(interval: number, count: number): RangeError {
  return new RangeError(`interval ${interval} is not in 0..${count - 1}`);
}

/** Throws unless ū is in [0, 1]. */
function checkUbar(ubar: number): void {
  if (!(ubar >= 0 && ubar <= 1)) throw new RangeError(`ū = ${ubar} is not in [0, 1]`);
}

function bsplineSegmentBezier(control: FourPoints): BSplineSegmentBezier {
  return readBSplineSegmentBezier(laterBindings().bspline_segment_bezier(Float64Array.from(control.flat())), control);
}
