/**
 * The forms of one cubic as the core computes them (crates/spline-core/src/forms.rs and
 * bspline.rs): an interval's Hermite form G_H = (P_i, P_{i+1}, m_i, m_{i+1}), its power form a0..a3
 * and its Bézier form B0..B3, with the basis matrices between them (a = M_H(h) G_H,
 * B = M_HB(h) G_H, a = M_B B), de Casteljau's construction at ū, and the Bézier form of a uniform
 * cubic B-spline segment (B = M_SB D, the 1/3, 2/3 rule). Plain data read from the wasm module's
 * flat arrays: no words, no formatting.
 */
import { pairAt } from './layout';
import type { Vec2 } from './types';

/** Four points or vectors: one form of a cubic, a column of a basis matrix's product. */
export type FourPoints = readonly [Vec2, Vec2, Vec2, Vec2];

/** A 4×4 basis matrix, row by row: out_k = Σ_j M[k][j] in_j, for x and y alike. */
export type Basis = readonly (readonly number[])[];

/** The fewest control points of an open uniform cubic B-spline: its one segment takes four (the core's MIN_POINTS_BSPLINE_OPEN). */
export const MIN_BSPLINE_POINTS_OPEN = 4;

/** Numbers in one basis matrix. */
const MATRIX_NUMBERS = 16;
/** The size of a matrix's side, and the count of points in a form. */
const SIDE = 4;

/** An interval's Hermite form: its end points and the slopes dP/du it starts and ends with. */
export interface HermiteForm {
  /** P_i. */
  readonly start: Vec2;
  /** P_{i+1}. */
  readonly end: Vec2;
  /** m_i = dP/du at u_i. */
  readonly startSlope: Vec2;
  /** m_{i+1} = dP/du at u_{i+1}. */
  readonly endSlope: Vec2;
}

/** One interval's three forms and the matrices between them. */
export interface CubicForms {
  readonly interval: number;
  /** h_i = u_{i+1} - u_i, where the knots enter the matrices. */
  readonly h: number;
  readonly hermite: HermiteForm;
  /** a0..a3: P(ū) = a0 + a1 ū + a2 ū² + a3 ū³. */
  readonly power: FourPoints;
  /** B0..B3: P(ū) = (1-ū)³ B0 + 3(1-ū)²ū B1 + 3(1-ū)ū² B2 + ū³ B3. */
  readonly bezier: FourPoints;
  /** a = M_H(h) G_H. */
  readonly hermiteToPower: Basis;
  /** B = M_HB(h) G_H. */
  readonly hermiteToBezier: Basis;
  /** a = M_B B. */
  readonly bezierToPower: Basis;
}

/** De Casteljau's construction at ū: each level the points (1 - ū) B_k + ū B_{k+1} of the one before. */
export interface DeCasteljauConstruction {
  readonly interval: number;
  readonly ubar: number;
  /** B0..B3, the control polygon. */
  readonly control: FourPoints;
  /** On the three legs of the control polygon. */
  readonly first: readonly [Vec2, Vec2, Vec2];
  /** On the two legs of the first level. */
  readonly second: readonly [Vec2, Vec2];
  /** P(ū), on the leg of the second level. */
  readonly point: Vec2;
}

/** The Bézier form of a uniform cubic B-spline segment drawn by D_k .. D_{k+3}. */
export interface BSplineSegmentBezier {
  /** D_k .. D_{k+3}. */
  readonly control: FourPoints;
  /** B = M_SB D (the 1/3, 2/3 rule, with its sixths in). */
  readonly toBezier: Basis;
  readonly bezier: FourPoints;
}

/** Four pairs of interleaved `numbers` from pair `first` on. */
export function fourPointsAt(numbers: ArrayLike<number>, first: number): FourPoints {
  return [pairAt(numbers, first), pairAt(numbers, first + 1), pairAt(numbers, first + 2), pairAt(numbers, first + 3)];
}

/** The 4×4 matrix whose 16 numbers, row by row, start at `start` of `numbers`. */
export function matrixAt(numbers: ArrayLike<number>, start: number): Basis {
  return Array.from({ length: SIDE }, (_, k) => Array.from({ length: SIDE }, (_, j) => numbers[start + SIDE * k + j] ?? Number.NaN));
}

/**
 * The numbers of the wasm `cubic_forms`: the Hermite form (8 numbers), then M_H(h), M_HB(h) and
 * M_B (16 each), beside the power and Bézier forms the solution already holds.
 */
export function readCubicForms(numbers: ArrayLike<number>, interval: number, h: number, power: FourPoints, bezier: FourPoints): CubicForms {
  const [start, end, startSlope, endSlope] = fourPointsAt(numbers, 0);
  const matrices = 2 * SIDE;
  return {
    interval,
    h,
    hermite: { start, end, startSlope, endSlope },
    power,
    bezier,
    hermiteToPower: matrixAt(numbers, matrices),
    hermiteToBezier: matrixAt(numbers, matrices + MATRIX_NUMBERS),
    bezierToPower: matrixAt(numbers, matrices + 2 * MATRIX_NUMBERS),
  };
}

/** The numbers of the wasm `de_casteljau` (3 + 2 + 1 points) on `control` at ū. */
export function readDeCasteljau(numbers: ArrayLike<number>, interval: number, ubar: number, control: FourPoints): DeCasteljauConstruction {
  return {
    interval,
    ubar,
    control,
    first: [pairAt(numbers, 0), pairAt(numbers, 1), pairAt(numbers, 2)],
    second: [pairAt(numbers, 3), pairAt(numbers, 4)],
    point: pairAt(numbers, 5),
  };
}

/** The numbers of the wasm `bspline_segment_bezier` (M_SB, then B0..B3) for `control`. */
export function readBSplineSegmentBezier(numbers: ArrayLike<number>, control: FourPoints): BSplineSegmentBezier {
  return { control, toBezier: matrixAt(numbers, 0), bezier: fourPointsAt(numbers, MATRIX_NUMBERS / 2) };
}

/**
 * Which uniform B-spline segment lies beside interval i of the interpolating curve: segment k = i - 1,
 * drawn by D_{i-1} .. D_{i+2} (indices modulo n when closed); null where an open B-spline has no
 * segment (the first and last intervals, and curves of fewer than 4 points).
 */
export function bsplineSegmentBeside(pointCount: number, closed: boolean, interval: number): number | null {
  if (closed) return pointCount >= 3 ? (interval - 1 + pointCount) % pointCount : null;
  const segment = interval - 1;
  return segment >= 0 && segment + MIN_BSPLINE_POINTS_OPEN <= pointCount ? segment : null;
}

/** D_k .. D_{k+3}, the control points of B-spline segment k (indices modulo n). */
export function bsplineSegmentPoints(points: readonly Vec2[], segment: number): FourPoints {
  const at = (j: number): Vec2 => points[(segment + j) % points.length] ?? [Number.NaN, Number.NaN];
  return [at(0), at(1), at(2), at(3)];
}
