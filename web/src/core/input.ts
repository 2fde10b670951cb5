/**
 * The TypeScript half of input validation: what the wasm module cannot check because it only
 * sees numbers (names of methods and parametrizations, the shape of points, knots and end slopes).
 * Anything that is not a number becomes NaN, so that the core reports it as non-finite with the
 * index of the point, knot or end slope it belongs to.
 */
import { SplineError } from './error';
import { COORDINATES } from './interleaved';
import type { Method, Parametrization, SplineInput, Vec2 } from './types';
import { MethodCode, ParametrizationCode } from './wasm/spline_wasm.js';

/** The slope method when none is given. */
const DEFAULT_METHOD: Method = 'natural';
/** The parametrization when none is given. */
const DEFAULT_PARAMETRIZATION: Parametrization = 'uniform';

/** Each method's name (as in the reference file) and its code across the wasm boundary. */
const METHOD_CODES: Readonly<Record<Method, MethodCode>> = {
  'finite-difference': MethodCode.FiniteDifference,
  cardinal: MethodCode.Cardinal,
  natural: MethodCode.Natural,
  clamped: MethodCode.Clamped,
  'not-a-knot': MethodCode.NotAKnot,
};

/** Each parametrization's name and its code across the wasm boundary. */
const PARAMETRIZATION_CODES: Readonly<Record<Parametrization, ParametrizationCode>> = {
  uniform: ParametrizationCode.Uniform,
  chordal: ParametrizationCode.Chordal,
  centripetal: ParametrizationCode.Centripetal,
  custom: ParametrizationCode.Custom,
};

/** The method names solve() accepts. */
const METHODS = Object.keys(METHOD_CODES) as readonly Method[];
/** The parametrization names solve() accepts. */
const PARAMETRIZATIONS = Object.keys(PARAMETRIZATION_CODES) as readonly Parametrization[];

/** The clamped end slopes: one at the first knot and one at the last. */
const END_SLOPE_COUNT = 2;
const NO_NUMBERS = new Float64Array(0);

/** The arguments of the wasm solve, in its order. */
export interface WasmSolveArguments {
  readonly points: Float64Array;
  readonly closed: boolean;
  readonly parametrization: ParametrizationCode;
  /** Absent: the core's default, 1/2. */
  readonly alpha: number | undefined;
  readonly knots: Float64Array;
  readonly method: MethodCode;
  /** Absent: the core's default, 0 (Catmull-Rom). */
  readonly tension: number | undefined;
  readonly endSlopes: Float64Array;
}

/**
 * The wasm solve's arguments for `input`, with the defaults of SplineInput filled in (the core's
 * own for α and the tension).
 * Throws a SplineError (code 'invalid-input') for an unknown method or parametrization, a
 * `closed` that is not a boolean, a point that is not a pair, or an odd count of interleaved numbers.
 * Missing custom knots and missing clamped end slopes are passed on empty, for the core to report.
 */
export function toWasmArguments(input: SplineInput): WasmSolveArguments {
  const method = input.method ?? DEFAULT_METHOD;
  const parametrization = input.parametrization ?? DEFAULT_PARAMETRIZATION;
  const methodCode = lookUp(METHOD_CODES, method);
  if (methodCode === undefined) {
    throw invalidInput(`Unknown method "${String(method)}": use one of ${METHODS.join(', ')}.`);
  }
  const parametrizationCode = lookUp(PARAMETRIZATION_CODES, parametrization);
  if (parametrizationCode === undefined) {
    throw invalidInput(`Unknown parametrization "${String(parametrization)}": use one of ${PARAMETRIZATIONS.join(', ')}.`);
  }
  const closed = input.closed ?? false;
  if (typeof closed !== 'boolean') throw invalidInput('"closed" must be true or false.');
  return {
    points: interleavedPoints(input.points),
    closed,
    parametrization: parametrizationCode,
    alpha: optionalNumber(input.alpha),
    knots: parametrization === 'custom' && input.knots !== undefined ? numbers(input.knots) : NO_NUMBERS,
    method: methodCode,
    tension: optionalNumber(input.tension),
    endSlopes: method === 'clamped' ? endSlopes(input.endSlopes) : NO_NUMBERS,
  };
}

/** The points as interleaved x, y: pairs are flattened, an interleaved Float64Array is used as is. */
function interleavedPoints(points: SplineInput['points']): Float64Array {
  if (!isArrayLike(points)) throw invalidInput('The points must be a list of [x, y] pairs.');
  const first: unknown = points[0];
  if (points.length === 0 || typeof first === 'number') {
    if (points.length % COORDINATES !== 0) {
      throw invalidInput(`Interleaved points need an even count of numbers (x, y, x, y, ...); ${points.length} were given.`);
    }
    return points instanceof Float64Array ? points : numbers(points as ArrayLike<unknown>);
  }
  const pairs = points as ArrayLike<unknown>;
  const interleaved = new Float64Array(pairs.length * COORDINATES);
  for (let index = 0; index < pairs.length; index += 1) {
    const pair = pairs[index];
    if (!isArrayLike(pair) || pair.length !== COORDINATES) {
      throw new SplineError('invalid-input', `Point P${index} must be a pair of numbers [x, y].`, index, [index]);
    }
    interleaved[COORDINATES * index] = numberOrNaN(pair[0]);
    interleaved[COORDINATES * index + 1] = numberOrNaN(pair[1]);
  }
  return interleaved;
}

/** m_0 and m_{n-1} interleaved, or nothing (which the core reports as missing end slopes). */
function endSlopes(slopes: readonly [Vec2, Vec2] | undefined): Float64Array {
  if (!isArrayLike(slopes) || slopes.length !== END_SLOPE_COUNT) return NO_NUMBERS;
  const interleaved = new Float64Array(END_SLOPE_COUNT * COORDINATES).fill(Number.NaN);
  for (let end = 0; end < END_SLOPE_COUNT; end += 1) {
    const slope: unknown = slopes[end];
    if (isArrayLike(slope) && slope.length === COORDINATES) {
      interleaved[COORDINATES * end] = numberOrNaN(slope[0]);
      interleaved[COORDINATES * end + 1] = numberOrNaN(slope[1]);
    }
  }
  return interleaved;
}

/** Each entry as a number; anything else becomes NaN. */
function numbers(values: ArrayLike<unknown>): Float64Array {
  return Float64Array.from({ length: values.length }, (_, index) => numberOrNaN(values[index]));
}

/** `value` if it is a number, undefined (for the core's default) if it is absent, NaN otherwise. */
function optionalNumber(value: unknown): number | undefined {
  return value === undefined ? undefined : numberOrNaN(value);
}

function numberOrNaN(value: unknown): number {
  return typeof value === 'number' ? value : Number.NaN;
}

function isArrayLike(value: unknown): value is ArrayLike<unknown> {
  return typeof value === 'object' && value !== null && typeof (value as ArrayLike<unknown>).length === 'number';
}

/** The code of a name, or undefined for anything that is not one of the record's own keys. */
function lookUp<Name extends string, Code>(codes: Readonly<Record<Name, Code>>, name: unknown): Code | undefined {
  return typeof name === 'string' && Object.hasOwn(codes, name) ? codes[name as Name] : undefined;
}

function invalidInput(message: string): SplineError {
  return new SplineError('invalid-input', message);
}
