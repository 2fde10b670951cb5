/**
 * B-splines and NURBS (crates/spline-bspline) through their own wasm module, which a browser
 * fetches only on first use (loadBSplineCore: the glue is a dynamic import, so neither it nor the
 * module is part of the first visit); Node reads the file. Every result is plain typed data read
 * out of the module's flat arrays (layouts: crates/spline-bspline-wasm/src/lib.rs); bad input is a
 * SplineError with the catalogue's sentence.
 */
import { fromWasmError } from './error';
import type { Parametrization, Vec2 } from './types';
import type * as Glue from './wasm/spline_bspline_wasm.js';

/** How the knot vector is made (crates/spline-bspline/src/knots.rs, KnotKind). */
export type KnotKind = 'clamped' | 'uniform' | 'periodic' | 'custom';

/** The knot kinds in the order the controls list them. */
export const KNOT_KINDS: readonly KnotKind[] = ['clamped', 'uniform', 'periodic', 'custom'];

/** The degrees a B-spline takes here: 1 (the control polygon) to 5. */
export const MIN_BSPLINE_DEGREE = 1;
export const MAX_BSPLINE_DEGREE = 5;

/** The weight of the circle's corner control points, √2/2. */
export const CIRCLE_CORNER_WEIGHT = Math.SQRT1_2;

/** The wasm module's codes of the knot kinds. */
const KNOT_KIND_CODES: Record<KnotKind, number> = { clamped: 0, uniform: 1, periodic: 2, custom: 3 };
const PARAMETRIZATION_CODES: Record<Parametrization, number> = { uniform: 0, chordal: 1, centripetal: 2, custom: 3 };
const END_CODES: Record<BSplineEnd, number> = { natural: 0, clamped: 1, 'not-a-knot': 2 };

/** A B-spline to make: C(u) = Σ N_{i,p}(u) w_i P_i / Σ N_{i,p}(u) w_i. */
export interface BSplineInput {
  /** p, 1..5. */
  readonly degree: number;
  readonly kind: KnotKind;
  /** The n + p + 1 knots, for 'custom' only (the other kinds make their own). */
  readonly knots?: readonly number[];
  /** P_0 .. P_{n-1}; 'periodic' closes them by repeating the first p. */
  readonly control: readonly Vec2[];
  /** w_i > 0, one per control point; absent: all 1 (the polynomial B-spline). */
  readonly weights?: readonly number[];
}

/** A homogeneous point (w x, w y, w); w = 1 for a polynomial curve. */
export type Homogeneous = readonly [number, number, number];

/** C(u) and its first two derivatives in u. */
export interface BSplinePoint {
  readonly value: Vec2;
  readonly first: Vec2;
  readonly second: Vec2;
}

/** One affine combination of de Boor's algorithm: d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}. */
export interface DeBoorStep {
  /** r, 1..p. */
  readonly level: number;
  /** j. */
  readonly index: number;
  /** α = (u - u_j)/(u_{j+p+1-r} - u_j): the indices j and j + p + 1 - r of its knots. */
  readonly leftKnot: number;
  readonly rightKnot: number;
  readonly alpha: number;
  /** d_{j-1}^{r-1}. */
  readonly left: Homogeneous;
  /** d_j^{r-1}. */
  readonly right: Homogeneous;
  /** d_j^r. */
  readonly point: Homogeneous;
}

/** De Boor's construction of C(u). */
export interface DeBoorConstruction {
  readonly parameter: number;
  /** The span k: u_k <= u < u_{k+1}. */
  readonly span: number;
  /** d_j^0 = (w_j P_j, w_j) for j = k-p..k. */
  readonly start: readonly Homogeneous[];
  /** p(p+1)/2 steps, level by level. */
  readonly steps: readonly DeBoorStep[];
  readonly point: Vec2;
}

/** One span of the piecewise Bézier form. */
export interface BezierSpan {
  readonly start: number;
  readonly end: number;
  /** B_0 .. B_p. */
  readonly points: readonly Vec2[];
  readonly weights: readonly number[];
}

/** A polynomial cubic span in the course's Hermite form: a0 + a1 ū + a2 ū² + a3 ū³, ū = (u - u_k)/h. */
export interface HermiteSpan {
  readonly h: number;
  readonly a: readonly [Vec2, Vec2, Vec2, Vec2];
}

/** Boehm's insertion of one knot. */
export interface KnotInsertion {
  readonly curve: BSplineCurve;
  /** The span k of the knot in the old vector. */
  readonly span: number;
  /** a_i = (ū - u_i)/(u_{i+p} - u_i) for i = k-p+1..k. */
  readonly factors: readonly number[];
}

/** A checked B-spline; each reader below is one call on the wasm module. */
export interface BSplineCurve {
  readonly degree: number;
  readonly knots: readonly number[];
  /** The control points (a periodic curve's n + p, the first p repeated). */
  readonly control: readonly Vec2[];
  readonly weights: readonly number[];
  /** [u_p, u_n]. */
  readonly domain: readonly [number, number];
  /** Whether some weight differs from 1. */
  readonly rational: boolean;
  /** C, C', C'' at each u of the domain. */
  points(at: readonly number[]): BSplinePoint[];
  /** `perSpan` + 1 points on each span of positive length, for drawing. */
  sample(perSpan: number): Vec2[];
  /** At each u, every basis function N_{0,p}(u) .. N_{n-1,p}(u). */
  basis(at: readonly number[]): number[][];
  /** The Cox–de Boor table of N_{i,p}(u): row q holds N_{i,q} .. N_{i+p-q,q}; the last row is [N_{i,p}(u)]. */
  coxDeBoor(i: number, u: number): number[][];
  deBoor(u: number): DeBoorConstruction;
  insertKnot(u: number): KnotInsertion;
  bezierSpans(): BezierSpan[];
  /** Each span's a0..a3 for a polynomial cubic; null for another degree or a rational curve. */
  hermiteSpans(): HermiteSpan[] | null;
}

/** How the interpolating cubic ends. */
export type BSplineEnd = 'natural' | 'clamped' | 'not-a-knot';

/** The points to interpolate and how. */
export interface BSplineInterpolationInput {
  readonly points: readonly Vec2[];
  readonly parametrization?: Parametrization;
  readonly alpha?: number;
  readonly knots?: readonly number[];
  readonly end?: BSplineEnd;
  /** m_0 and m_{n-1} for 'clamped'. */
  readonly endSlopes?: readonly [Vec2, Vec2];
}

/** The interpolating cubic B-spline and the tridiagonal system of its unknown control points. */
export interface BSplineInterpolation {
  readonly curve: BSplineCurve;
  /** The course's knots u_i of the points. */
  readonly parameters: readonly number[];
  readonly system: {
    readonly lower: readonly number[];
    readonly diagonal: readonly number[];
    readonly upper: readonly number[];
    readonly rhs: readonly Vec2[];
    /** The control points P_1 .. (all but the first and last). */
    readonly solution: readonly Vec2[];
  };
  /**
   * The curve's a0..a3 on each interval [u_i, u_(i+1)] of the course's knots, as the Hermite
   * methods write them (ū = (u − u_i)/h_i): its spans after inserting (Boehm) each u_i its knot
   * vector leaves out (not-a-knot leaves out u_1 and u_(n−2)), which changes no point of the curve.
   */
  intervalSpans(): HermiteSpan[];
}

/**
 * The largest |a_B − a_H| over every coordinate of every coefficient of two lists of spans' a0..a3
 * (the interpolating B-spline's and the Hermite spline's, interval by interval); Infinity when
 * their lengths differ.
 */
export function largestSpanDifference(spans: readonly HermiteSpan[], others: readonly (readonly [Vec2, Vec2, Vec2, Vec2])[]): number {
  if (spans.length !== others.length) return Number.POSITIVE_INFINITY;
  let largest = 0;
  spans.forEach((span, i) => {
    span.a.forEach(([x, y], k) => {
      const [ox, oy] = others[i]?.[k] ?? [Number.NaN, Number.NaN];
      largest = Math.max(largest, Math.abs(x - ox), Math.abs(y - oy));
    });
  });
  return largest;
}

/** The B-spline core. */
export interface BSplineCore {
  curve(input: BSplineInput): BSplineCurve;
  /** The exact ellipse as a quadratic NURBS (nine control points, weights √2/2 at the corners). */
  ellipse(center: Vec2, radii: Vec2): BSplineCurve;
  /** The exact circle ({@link BSplineCore.ellipse} with equal radii). */
  circle(center: Vec2, radius: number): BSplineCurve;
  interpolate(input: BSplineInterpolationInput): BSplineInterpolation;
}

/** The module wasm-bindgen writes beside the first screen's (built by the bootstrap). */
const WASM_URL = new URL('./wasm/spline_bspline_wasm_bg.wasm', import.meta.url);

let loading: Promise<BSplineCore> | null = null;

/**
 * Loads the B-spline module once: a browser fetches its glue and module now (not with the first
 * visit), Node reads the file. A failure lets a later call try again.
 */
export function loadBSplineCore(): Promise<BSplineCore> {
  loading ??= instantiate().then(
    (glue) => bsplineCore(glue),
    (cause: unknown) => {
      loading = null;
      throw cause;
    },
  );
  return loading;
}

async function instantiate(): Promise<typeof Glue> {
  const glue = await import('./wasm/spline_bspline_wasm.js');
  if (WASM_URL.protocol === 'file:') {
    const fs = globalThis.process?.getBuiltinModule?.('node:fs');
    if (fs === undefined) throw new Error('Reading the wasm core from a file needs Node.js 20.16 or later');
    glue.initSync({ module: fs.readFileSync(WASM_URL) });
  } else {
    await glue.default({ module_or_path: WASM_URL });
  }
  return glue;
}

/** The loaded glue's error class, which `checked` recognises. */
let WasmErrorClass: typeof Glue.BSplineWasmError | null = null;

/** `call`'s result, or its wasm error as a SplineError. */
function checked<T>(call: () => T): T {
  try {
    return call();
  } catch (cause) {
    throw WasmErrorClass !== null && cause instanceof WasmErrorClass ? fromWasmError(cause) : cause;
  }
}

function pairs(numbers: ArrayLike<number>, start = 0, count = (numbers.length - start) / 2): Vec2[] {
  return Array.from({ length: count }, (_, i) => [numbers[start + 2 * i] ?? Number.NaN, numbers[start + 2 * i + 1] ?? Number.NaN] as const);
}

function triple(numbers: ArrayLike<number>, start: number): Homogeneous {
  return [numbers[start] ?? Number.NaN, numbers[start + 1] ?? Number.NaN, numbers[start + 2] ?? Number.NaN];
}

function flatPairs(points: readonly Vec2[]): Float64Array {
  return Float64Array.from(points.flat());
}

function bsplineCore(glue: typeof Glue): BSplineCore {
  WasmErrorClass = glue.BSplineWasmError;
  return {
    curve: (input) =>
      readCurve(
        checked(() =>
          glue.bspline(
            input.degree,
            KNOT_KIND_CODES[input.kind],
            Float64Array.from(input.knots ?? []),
            flatPairs(input.control),
            Float64Array.from(input.weights ?? []),
          ),
        ),
      ),
    ellipse: ([cx, cy], [rx, ry]) => readCurve(checked(() => glue.ellipse(cx, cy, rx, ry))),
    circle: ([cx, cy], radius) => readCurve(checked(() => glue.ellipse(cx, cy, radius, radius))),
    interpolate: (input) => {
      const result = checked(() =>
        glue.interpolate(
          flatPairs(input.points),
          PARAMETRIZATION_CODES[input.parametrization ?? 'uniform'],
          input.alpha ?? 0.5,
          Float64Array.from(input.knots ?? []),
          END_CODES[input.end ?? 'natural'],
          flatPairs(input.endSlopes ?? []),
        ),
      );
      try {
        const curve = readCurve(result.curve());
        const parameters = [...result.parameters()];
        return {
          curve,
          parameters,
          intervalSpans: () =>
            checked(() => {
              const knots = new Set(curve.knots);
              let split = curve;
              for (const u of parameters.slice(1, -1)) if (!knots.has(u)) split = split.insertKnot(u).curve;
              return split.hermiteSpans() ?? [];
            }),
          system: {
            lower: [...result.lower()],
            diagonal: [...result.diagonal()],
            upper: [...result.upper()],
            rhs: pairs(result.rhs()),
            solution: pairs(result.solution()),
          },
        };
      } finally {
        result.free();
      }
    },
  };
}

/** The typed curve over the wasm one, which it keeps (wasm-bindgen frees it with the object). */
function readCurve(held: Glue.BSplineCurve): BSplineCurve {
  const degree = held.degree();
  const knots = [...held.knots()];
  const control = pairs(held.control());
  const weights = [...held.weights()];
  const [start = 0, end = 0] = held.domain();
  const n = control.length;
  const p = degree;
  return {
    degree,
    knots,
    control,
    weights,
    domain: [start, end],
    rational: weights.some((w) => w !== 1),
    points: (at) =>
      checked(() => {
        const numbers = held.points(Float64Array.from(at));
        return at.map((_, k) => {
          const [value, first, second] = pairs(numbers, 6 * k, 3) as [Vec2, Vec2, Vec2];
          return { value, first, second };
        });
      }),
    sample: (perSpan) => pairs(held.sample(perSpan)),
    basis: (at) =>
      checked(() => {
        const numbers = held.basis(Float64Array.from(at));
        return at.map((_, k) => Array.from(numbers.subarray(k * n, (k + 1) * n)));
      }),
    coxDeBoor: (i, u) =>
      checked(() => {
        const numbers = held.cox_de_boor(i, u);
        const rows: number[][] = [];
        let offset = 0;
        for (let q = 0; q <= p; q += 1) {
          rows.push(Array.from(numbers.subarray(offset, offset + p - q + 1)));
          offset += p - q + 1;
        }
        return rows;
      }),
    deBoor: (u) => checked(() => readDeBoor(held.de_boor(u), p, u)),
    insertKnot: (u) =>
      checked(() => {
        const [span = 0, ...factors] = held.insertion_factors(u);
        return { curve: readCurve(held.insert_knot(u)), span, factors };
      }),
    bezierSpans: () =>
      checked(() => {
        const numbers = held.bezier_spans();
        const stride = 2 + 3 * (p + 1);
        return Array.from({ length: numbers.length / stride }, (_, s) => {
          const base = s * stride;
          const corners = Array.from({ length: p + 1 }, (_, i) => triple(numbers, base + 2 + 3 * i));
          return {
            start: numbers[base] ?? Number.NaN,
            end: numbers[base + 1] ?? Number.NaN,
            points: corners.map(([x, y]) => [x, y] as const),
            weights: corners.map(([, , w]) => w),
          };
        });
      }),
    hermiteSpans: () =>
      checked(() => {
        if (degree !== 3 || weights.some((w) => w !== 1)) return null;
        const numbers = held.hermite_spans();
        return Array.from({ length: numbers.length / 9 }, (_, s) => ({
          h: numbers[9 * s] ?? Number.NaN,
          a: pairs(numbers, 9 * s + 1, 4) as unknown as readonly [Vec2, Vec2, Vec2, Vec2],
        }));
      }),
  };
}

/** De Boor's flat layout: [k, C.x, C.y], p + 1 triples d_j^0, then 14 numbers a step. */
function readDeBoor(numbers: Float64Array, p: number, parameter: number): DeBoorConstruction {
  const start = Array.from({ length: p + 1 }, (_, j) => triple(numbers, 3 + 3 * j));
  const first = 3 + 3 * (p + 1);
  const steps = Array.from({ length: (p * (p + 1)) / 2 }, (_, s) => {
    const base = first + 14 * s;
    const at = (offset: number): number => numbers[base + offset] ?? Number.NaN;
    return {
      level: at(0),
      index: at(1),
      leftKnot: at(2),
      rightKnot: at(3),
      alpha: at(4),
      left: triple(numbers, base + 5),
      right: triple(numbers, base + 8),
      point: triple(numbers, base + 11),
    };
  });
  return { parameter, span: numbers[0] ?? Number.NaN, start, steps, point: [numbers[1] ?? Number.NaN, numbers[2] ?? Number.NaN] };
}
