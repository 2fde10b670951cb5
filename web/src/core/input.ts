/**
 * The TypeScript half of input validation: what the wasm module cannot check because it only
 * sees numbers (names of methods and parametrizations, the shape of points, knots and end slopes),
 * and the limits every entry shares (limits.ts) on the numbers that are not the points: knots and
 * end slopes within ±MAX_MAGNITUDE, tension and α in [0, 1], continuity and bias in [-1, 1],
 * checked in every field given, also those the method ignores. The points, the one input as long
 * as the curve, are checked against ±MAX_MAGNITUDE inside the wasm solve, in its first pass over
 * them (crates/spline-wasm, `points_within`), with the same sentence (index.ts says it). `null` is
 * the same as absent. Anything else that is not a number becomes NaN, so that the core reports it
 * as non-finite with the index of the point, knot or end slope it belongs to.
 */
import { type Message, message } from '../messages';
import { SplineError } from './error';
import { COORDINATES, toPairs } from './layout';
import {
  ALPHA_SUBJECT,
  atKnotSubject,
  BIAS_SUBJECT,
  beyondLimitMessage,
  CONTINUITY_SUBJECT,
  echo,
  endSlopeSubject,
  isWithinLimit,
  KNOT_TENSION_SUBJECT,
  knotSubject,
  notFiniteMessage,
  outsideSignedUnitRangeMessage,
  outsideUnitRangeMessage,
  pointSubject,
  SIGNED_UNIT_RANGE,
  TENSION_SUBJECT,
  UNIT_RANGE,
} from './limits';
import { METHOD_ROWS, methodRow } from './methods';
import type { CurveMode, KnotShape, Method, Parametrization, SplineErrorCode, SplineInput } from './types';
import { type CurveSettings, MethodCode, ParametrizationCode } from './wasm/spline_wasm.js';

/** The slope method when none is given. */
const DEFAULT_METHOD: Method = 'natural';
/** The parametrization when none is given. */
const DEFAULT_PARAMETRIZATION: Parametrization = 'uniform';

/** Each method's name (as in the reference file) and its code across the wasm boundary, for every row of the registry. */
const METHOD_CODES = Object.fromEntries(METHOD_ROWS.map((row) => [row.method, wasmMethodCode(row.method)])) as Readonly<
  Record<Method, MethodCode>
>;

/** The wasm core's code of method `method`: its member of MethodCode, the name in PascalCase (finite-difference: FiniteDifference). */
function wasmMethodCode(method: string): MethodCode {
  const member = method.replace(/(?:^|-)([a-z])/g, (_, letter: string) => letter.toUpperCase());
  const code: unknown = MethodCode[member as keyof typeof MethodCode];
  if (typeof code !== 'number') throw new Error(`the registry's method ${method} is not one of the wasm core's (MethodCode.${member})`);
  return code as MethodCode;
}

/** The curve modes solve() accepts. */
const MODES: readonly CurveMode[] = ['curve', 'function'];

/** Each parametrization's name and its code across the wasm boundary. */
const PARAMETRIZATION_CODES: Readonly<Record<Parametrization, ParametrizationCode>> = {
  uniform: ParametrizationCode.Uniform,
  chordal: ParametrizationCode.Chordal,
  centripetal: ParametrizationCode.Centripetal,
  custom: ParametrizationCode.Custom,
};

/** The name of a method's wasm code (the inverse of METHOD_CODES). */
export function methodOf(code: MethodCode): Method {
  return nameOf(METHOD_CODES, code, 'method');
}

/** The name of a parametrization's wasm code (the inverse of PARAMETRIZATION_CODES). */
export function parametrizationOf(code: ParametrizationCode): Parametrization {
  return nameOf(PARAMETRIZATION_CODES, code, 'parametrization');
}

/** The numbers of one Kochanek–Bartels knot shape across the boundary: t, c, b. */
const NUMBERS_PER_KNOT_SHAPE = 3;

/**
 * A curve's settings as the core gives them back (an exercise's curve, a choice of "which one made
 * this curve"), as solve() takes them: the inverse of toWasmArguments but for the points. Frees
 * `settings`.
 */
export function readCurveSettings(settings: CurveSettings): Omit<SplineInput, 'points'> & { readonly closed: boolean } {
  try {
    const code = settings.parametrization();
    const parametrization = code === ParametrizationCode.FunctionOfX ? null : parametrizationOf(code);
    const [alpha, tension] = [settings.alpha(), settings.tension()];
    const [start, end] = toPairs(settings.end_slopes());
    const shapes = settings.knot_shapes();
    const knotShapes = Array.from({ length: shapes.length / NUMBERS_PER_KNOT_SHAPE }, (_, knot): KnotShape => {
      const [t = 0, c = 0, b = 0] = shapes.subarray(NUMBERS_PER_KNOT_SHAPE * knot, NUMBERS_PER_KNOT_SHAPE * (knot + 1));
      return { tension: t, continuity: c, bias: b };
    });
    return {
      closed: settings.closed(),
      ...(parametrization === null ? { mode: 'function' as const } : { parametrization }),
      ...(alpha === undefined ? {} : { alpha }),
      ...(parametrization === 'custom' ? { knots: Array.from(settings.knots()) } : {}),
      method: methodOf(settings.method()),
      ...(tension === undefined ? {} : { tension }),
      ...(start === undefined || end === undefined ? {} : { endSlopes: [start, end] as const }),
      ...(knotShapes.length === 0 ? {} : { knotShapes }),
    };
  } finally {
    settings.free();
  }
}

/** The name whose code is `code`; a code the record lacks is a bug between the two halves of the core. */
function nameOf<Name extends string, Code>(codes: Readonly<Record<Name, Code>>, code: Code, what: string): Name {
  const found = (Object.keys(codes) as Name[]).find((name) => codes[name] === code);
  if (found === undefined) throw new Error(`the wasm core returned an unknown ${what} code ${String(code)}`);
  return found;
}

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
  /** Kochanek–Bartels: t, c, b of each knot, in threes; empty for the other methods. */
  readonly knotShapes: Float64Array;
}

/**
 * The wasm solve's arguments for `input`, with the defaults of SplineInput filled in (the core's
 * own for α and the tension).
 * Throws a SplineError: 'invalid-input' for an unknown method or parametrization, a `closed` that
 * is not a boolean, a point that is not a pair, or an odd count of interleaved numbers;
 * 'beyond-limit' for a knot or end slope beyond ±MAX_MAGNITUDE (a point's coordinate is the wasm
 * solve's to refuse: beyondLimitOfPoint); 'invalid-tension' or 'invalid-alpha' outside
 * [0, 1]; 'invalid-continuity' or 'invalid-bias' outside [-1, 1] (defaults and each knot's own);
 * 'non-finite-knot' or 'non-finite-end-slope' in knots or end slopes the method ignores; end slopes
 * that are not two [x, y] pairs, for every method; for the function mode, a parametrization given
 * beside it.
 * Missing custom knots and missing clamped end slopes are passed on empty, for the core to report.
 */
export function toWasmArguments(input: SplineInput): WasmSolveArguments {
  if (!isRecord(input)) throw invalidInput(message('input.notAnObject'));
  const method = input.method ?? DEFAULT_METHOD;
  const mode = input.mode ?? 'curve';
  if (!MODES.includes(mode)) throw invalidInput(message('input.unknownMode', { known: MODES.join(', '), value: describe(mode) }));
  if (mode === 'function' && input.parametrization != null) {
    throw invalidInput(message('input.functionParametrization'));
  }
  const parametrization = input.parametrization ?? DEFAULT_PARAMETRIZATION;
  const methodCode = lookUp(METHOD_CODES, method);
  if (methodCode === undefined) {
    throw invalidInput(message('input.unknownMethod', { known: METHODS.join(', '), value: describe(method) }));
  }
  const parametrizationCode = lookUp(PARAMETRIZATION_CODES, parametrization);
  if (parametrizationCode === undefined) {
    throw invalidInput(message('input.unknownParametrization', { known: PARAMETRIZATIONS.join(', '), value: describe(parametrization) }));
  }
  const closed = input.closed ?? false;
  if (typeof closed !== 'boolean') throw invalidInput(message('input.closedNotBoolean'));
  const points = interleavedPoints(input.points);
  const knots = optionalNumbers(input.knots, message('input.knotsNotList'));
  const usesKnots = parametrization === 'custom';
  const knotNotFinite = (i: number): SplineError => notFinite('non-finite-knot', knotSubject(i), i);
  checkLimits(knots, (i) => beyondLimit(knotSubject(i), knots[i], i), usesKnots ? null : knotNotFinite);
  const slopes = input.endSlopes == null ? NO_NUMBERS : endSlopes(input.endSlopes);
  const { parameters } = methodRow(method);
  const usesSlopes = parameters.includes('endSlopes');
  const slopeSubject = (i: number): Message => endSlopeSubject(pairOf(i), axisOf(i));
  const slopeNotFinite = (i: number): SplineError => notFinite('non-finite-end-slope', slopeSubject(i), pairOf(i));
  checkLimits(slopes, (i) => beyondLimit(slopeSubject(i), slopes[i], pairOf(i)), usesSlopes ? null : slopeNotFinite);
  const shapes = knotShapes(input, points.length / COORDINATES, parameters.includes('knotShapes'));
  return {
    points,
    closed,
    parametrization: mode === 'function' ? ParametrizationCode.FunctionOfX : parametrizationCode,
    alpha: unitNumber(input.alpha, ALPHA_SUBJECT, 'invalid-alpha', 'invalid-alpha'),
    knots: usesKnots ? knots : NO_NUMBERS,
    method: methodCode,
    tension: unitNumber(input.tension, TENSION_SUBJECT, 'non-finite-tension', 'invalid-tension'),
    endSlopes: usesSlopes ? slopes : NO_NUMBERS,
    knotShapes: shapes,
  };
}

/** What a module's CurveSettings offers to be set for one solve (the first screen's and the second module's alike). */
interface SettableCurveSettings {
  reset(closed: boolean, parametrization: ParametrizationCode, method: MethodCode): void;
  set_alpha(alpha: number): void;
  set_knots(knots: Float64Array): void;
  set_tension(tension: number): void;
  set_end_slopes(endSlopes: Float64Array): void;
  set_knot_shapes(knotShapes: Float64Array): void;
}

/**
 * `settings` set to the settings of `args` (every number of the settings before forgotten), for
 * the wasm call that reads them; the numbers a method or parametrization does not read are empty
 * in `args` and not set.
 */
export function writeSettings<Settings extends SettableCurveSettings>(settings: Settings, args: WasmSolveArguments): Settings {
  settings.reset(args.closed, args.parametrization, args.method);
  if (args.alpha !== undefined) settings.set_alpha(args.alpha);
  if (args.tension !== undefined) settings.set_tension(args.tension);
  if (args.knots.length > 0) settings.set_knots(args.knots);
  if (args.endSlopes.length > 0) settings.set_end_slopes(args.endSlopes);
  if (args.knotShapes.length > 0) settings.set_knot_shapes(args.knotShapes);
  return settings;
}

/**
 * The SplineError of a point's coordinate beyond ±MAX_MAGNITUDE, as the wasm solve reports it
 * (point `index`, coordinate `axis`, `value`): the sentence of every number beyond the limits.
 */
export function beyondLimitOfPoint(index: number, axis: 0 | 1, value: number): SplineError {
  return beyondLimit(pointSubject(index, axis), value, index, [index]);
}

/** Kochanek–Bartels's tension, continuity and bias where no knot has its own. */
const DEFAULT_KNOT_SHAPE: KnotShape = { tension: 0, continuity: 0, bias: 0 };

/**
 * t, c, b of each of `count` knots in threes, for Kochanek–Bartels (`wanted`; otherwise none): the
 * knot's own values where `input.knotShapes` has them, else the input's tension, continuity and
 * bias, else 0. Every value given is checked, for every method: t in [0, 1], c and b in [-1, 1].
 * O(n) only for Kochanek–Bartels, and for the knots that have values of their own.
 */
function knotShapes(input: SplineInput, count: number, wanted: boolean): Float64Array {
  const defaults: KnotShape = {
    tension: unitNumber(input.tension, TENSION_SUBJECT, 'non-finite-tension', 'invalid-tension') ?? DEFAULT_KNOT_SHAPE.tension,
    continuity: signedUnitNumber(input.continuity, CONTINUITY_SUBJECT, 'invalid-continuity') ?? DEFAULT_KNOT_SHAPE.continuity,
    bias: signedUnitNumber(input.bias, BIAS_SUBJECT, 'invalid-bias') ?? DEFAULT_KNOT_SHAPE.bias,
  };
  const own: unknown = input.knotShapes ?? [];
  if (!Array.isArray(own)) throw invalidInput(message('input.knotShapesNotList'));
  if (own.length > count) throw invalidInput(message('input.tooManyKnotShapes', { got: own.length, count }));
  const shapes = wanted ? new Float64Array(3 * count) : NO_NUMBERS;
  for (let knot = 0; wanted && knot < count; knot += 1) {
    shapes[3 * knot] = defaults.tension;
    shapes[3 * knot + 1] = defaults.continuity;
    shapes[3 * knot + 2] = defaults.bias;
  }
  own.forEach((shape: unknown, knot) => {
    if (shape == null) return;
    if (!isRecord(shape)) throw invalidInput(message('input.knotShapeNotObject', { knot: String(knot) }));
    const at = (subject: Message): Message => atKnotSubject(subject, knot);
    const tension = unitNumber(shape.tension, at(KNOT_TENSION_SUBJECT), 'non-finite-knot-shape', 'invalid-tension');
    const continuity = signedUnitNumber(shape.continuity, at(CONTINUITY_SUBJECT), 'invalid-continuity');
    const bias = signedUnitNumber(shape.bias, at(BIAS_SUBJECT), 'invalid-bias');
    if (!wanted) return;
    shapes[3 * knot] = tension ?? defaults.tension;
    shapes[3 * knot + 1] = continuity ?? defaults.continuity;
    shapes[3 * knot + 2] = bias ?? defaults.bias;
  });
  return shapes;
}

/** A continuity or bias: absent, or a finite number in [-1, 1]. */
function signedUnitNumber(value: unknown, subject: Message, outsideCode: SplineErrorCode): number | undefined {
  if (value == null) return undefined;
  const number = numberOrNaN(value);
  if (!Number.isFinite(number)) throw new SplineError('non-finite-knot-shape', notFiniteMessage(subject));
  if (number < SIGNED_UNIT_RANGE.min || number > SIGNED_UNIT_RANGE.max) {
    throw new SplineError(outsideCode, outsideSignedUnitRangeMessage(subject, number));
  }
  return number;
}

/**
 * Throws the error `beyond(i)` makes for the first number beyond ±MAX_MAGNITUDE, and, when
 * `notFinite` is given, `notFinite(i)` for the first NaN or infinity (otherwise the core names those).
 */
function checkLimits(
  numbers: Float64Array,
  beyond: (index: number) => SplineError,
  notFinite: ((index: number) => SplineError) | null = null,
): void {
  for (let i = 0; i < numbers.length; i += 1) {
    const value = numbers[i] as number;
    if (isWithinLimit(value)) continue;
    if (Number.isFinite(value)) throw beyond(i);
    if (notFinite !== null) throw notFinite(i);
  }
}

function beyondLimit(subject: Message, value: number | undefined, index: number, points: readonly number[] = []): SplineError {
  return new SplineError('beyond-limit', beyondLimitMessage(subject, value ?? Number.NaN), index, points);
}

function notFinite(code: 'non-finite-knot' | 'non-finite-end-slope', subject: Message, index: number): SplineError {
  return new SplineError(code, notFiniteMessage(subject), index);
}

/** A tension or α: absent (the core's default), or a finite number in [0, 1]. */
function unitNumber(value: unknown, subject: Message, notFiniteCode: SplineErrorCode, outsideCode: SplineErrorCode): number | undefined {
  if (value == null) return undefined;
  const number = numberOrNaN(value);
  if (!Number.isFinite(number)) throw new SplineError(notFiniteCode, notFiniteMessage(subject));
  if (number < UNIT_RANGE.min || number > UNIT_RANGE.max) throw new SplineError(outsideCode, outsideUnitRangeMessage(subject, number));
  return number;
}

/** A list of numbers, or none when absent; anything else that is not a list is refused with `refusal`. */
function optionalNumbers(values: unknown, refusal: Message): Float64Array {
  if (values == null) return NO_NUMBERS;
  if (!isArrayLike(values) || typeof values === 'string') throw invalidInput(refusal);
  return numbers(values);
}

/** The pair (point or slope) that interleaved number `index` belongs to. */
function pairOf(index: number): number {
  return Math.floor(index / COORDINATES);
}

/** 0 for x, 1 for y: the coordinate of interleaved number `index`. */
function axisOf(index: number): 0 | 1 {
  return index % COORDINATES === 0 ? 0 : 1;
}

/** A value quoted back in a message without converting it (an object may throw on toString, a list may nest 5,000 deep). */
function describe(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(echo(value));
  if (typeof value === 'number' || typeof value === 'boolean') return String(value);
  if (Array.isArray(value)) return 'a list';
  return value === null ? 'null' : typeof value === 'object' ? 'an object' : `a ${typeof value}`;
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** The points as interleaved x, y: pairs are flattened, an interleaved Float64Array is used as is. */
function interleavedPoints(points: SplineInput['points']): Float64Array {
  if (!isArrayLike(points)) throw invalidInput(message('input.pointsNotList'));
  const first: unknown = points[0];
  if (points.length === 0 || typeof first === 'number') {
    if (points.length % COORDINATES !== 0) {
      throw invalidInput(message('input.oddInterleaved', { got: points.length }));
    }
    return points instanceof Float64Array ? points : numbers(points as ArrayLike<unknown>);
  }
  const pairs = points as ArrayLike<unknown>;
  const interleaved = new Float64Array(pairs.length * COORDINATES);
  for (let index = 0; index < pairs.length; index += 1) {
    const pair = pairs[index];
    if (!isArrayLike(pair) || pair.length !== COORDINATES) {
      throw new SplineError('invalid-input', message('input.pointNotPair', { index }), index, [index]);
    }
    interleaved[COORDINATES * index] = numberOrNaN(pair[0]);
    interleaved[COORDINATES * index + 1] = numberOrNaN(pair[1]);
  }
  return interleaved;
}

/**
 * m_0 and m_{n-1} interleaved, for every method (also one that ignores them): anything but two
 * [x, y] pairs is refused; a component that is not a number becomes NaN.
 */
function endSlopes(slopes: unknown): Float64Array {
  const isPair = (pair: unknown): pair is ArrayLike<unknown> =>
    isArrayLike(pair) && typeof pair !== 'string' && pair.length === COORDINATES;
  if (!isArrayLike(slopes) || typeof slopes === 'string' || slopes.length !== END_SLOPE_COUNT)
    throw invalidInput(message('input.endSlopesNotPairs'));
  const interleaved = new Float64Array(END_SLOPE_COUNT * COORDINATES);
  for (let end = 0; end < END_SLOPE_COUNT; end += 1) {
    const slope: unknown = slopes[end];
    if (!isPair(slope)) throw invalidInput(message('input.endSlopesNotPairs'));
    interleaved[COORDINATES * end] = numberOrNaN(slope[0]);
    interleaved[COORDINATES * end + 1] = numberOrNaN(slope[1]);
  }
  return interleaved;
}

/** Each entry as a number; anything else becomes NaN. */
function numbers(values: ArrayLike<unknown>): Float64Array {
  return Float64Array.from({ length: values.length }, (_, index) => numberOrNaN(values[index]));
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

function invalidInput(reason: Message): SplineError {
  return new SplineError('invalid-input', reason);
}
