/**
 * The typed surface of the spline core, as the app, the CLI and the tests see it.
 * Every array is a flat Float64Array; "interleaved" means x0, y0, x1, y1, ...
 */

import type { Method } from './methods';

/** How the slopes are computed: a method of the registry (core/methods.ts), by its name in the reference file. */
export type { Method } from './methods';

/** A parametric curve P(u) through the points, or a function y(x) whose knots are the points' x (sorted, all different, open). */
export type CurveMode = 'curve' | 'function';

/** Kochanek–Bartels's tension t, continuity c and bias b at one knot. */
export interface KnotShape {
  readonly tension: number;
  readonly continuity: number;
  readonly bias: number;
}

/** How the knots u_i are chosen. */
export type Parametrization = 'uniform' | 'chordal' | 'centripetal' | 'custom';

/** A point or a vector (x, y). */
export type Vec2 = readonly [number, number];

/** What to solve. Defaults: open, uniform, natural, tension 0, α = 1/2. */
export interface SplineInput {
  /** Control points P_0 .. P_{n-1}, as pairs or interleaved. */
  readonly points: readonly Vec2[] | ArrayLike<number>;
  readonly closed?: boolean;
  readonly parametrization?: Parametrization;
  /** Centripetal exponent α in [0, 1]. */
  readonly alpha?: number;
  /** Custom knots u_i (n open, n + 1 closed), strictly increasing; required for 'custom'. */
  readonly knots?: ArrayLike<number>;
  readonly method?: Method;
  /** Cardinal tension c (0 Catmull-Rom, 1 zigzag); Kochanek–Bartels's tension t at every knot without its own. */
  readonly tension?: number;
  /** Kochanek–Bartels's continuity c in [-1, 1] at every knot without its own (default 0). */
  readonly continuity?: number;
  /** Kochanek–Bartels's bias b in [-1, 1] at every knot without its own (default 0). */
  readonly bias?: number;
  /** Kochanek–Bartels: knot i's own t, c, b where entry i is given (null or absent: the defaults above); at most one per point. */
  readonly knotShapes?: readonly (Partial<KnotShape> | null | undefined)[];
  /** 'function': the function mode y(x) (default 'curve'); the knots are the x values, and no parametrization may be given. */
  readonly mode?: CurveMode;
  /** Clamped end slopes dP/du at the first and last knot; required for 'clamped'. */
  readonly endSlopes?: readonly [Vec2, Vec2];
}

/** Sherman-Morrison correction of a cyclic system (see ThomasSteps). */
export interface CyclicCorrection {
  readonly gamma: number;
  /** z, the solution of A' z = u (one per row). */
  readonly z: Float64Array;
  /** (v·y)/(1 + v·z) for x and y. */
  readonly factor: Vec2;
  /** m = y - factor z, interleaved. */
  readonly solution: Float64Array;
}

/**
 * The Thomas algorithm's intermediate values. Forward: w_i = b_i - a_i c'_{i-1},
 * c'_i = c_i / w_i, d'_i = (d_i - a_i d'_{i-1}) / w_i. Back: x_i = d'_i - c'_i x_{i+1}.
 */
export interface ThomasSteps {
  readonly pivot: Float64Array;
  readonly upperPrime: Float64Array;
  /** d'_i, interleaved. */
  readonly rhsPrime: Float64Array;
  /** x_i, interleaved. */
  readonly solution: Float64Array;
  readonly cyclic: CyclicCorrection | null;
}

/**
 * A m = d in the course's scaling: row i is lower_i m_{i-1} + diagonal_i m_i + upper_i m_{i+1} = rhs_i.
 * Open: lower_0 = upper_{n-1} = 0. Cyclic: lower_0 = A[0][n-1], upper_{n-1} = A[n-1][0].
 */
export interface TridiagonalSystem {
  readonly lower: Float64Array;
  readonly diagonal: Float64Array;
  readonly upper: Float64Array;
  /** d_i for x and y, interleaved. */
  readonly rhs: Float64Array;
  readonly cyclic: boolean;
  readonly steps: ThomasSteps;
}

/** The solved spline. */
export interface Solution {
  readonly pointCount: number;
  /** n - 1 open, n closed. */
  readonly intervalCount: number;
  /** u_i: n open, n + 1 closed. */
  readonly knots: Float64Array;
  /** m_i = dP/du, interleaved (n of them): the slope interval i starts with (m_i⁺ where incomingSlopes is given). */
  readonly slopes: Float64Array;
  /**
   * Kochanek–Bartels: m_i⁻, the slope interval i - 1 ends with at knot i, interleaved (n of them);
   * it differs from slopes where the continuity is not 0. Null for the methods with one slope per knot.
   */
  readonly incomingSlopes: Float64Array | null;
  /** Per interval 8 numbers: a0x, a0y, a1x, a1y, a2x, a2y, a3x, a3y. */
  readonly coefficients: Float64Array;
  /** Per interval 8 numbers: the cubic Bézier B0..B3, interleaved. */
  readonly bezier: Float64Array;
  /** Present for natural, clamped and not-a-knot (and closed natural). */
  readonly system: TridiagonalSystem | null;
  /**
   * For the C2 family: the significant digits of the largest slopes that the core's forward error
   * bound guarantees (0 to 15; see crates/spline-core/src/accuracy.rs). Null for the local methods,
   * whose slopes are formulas rather than the solution of a system. Not part of the solve: a held
   * Solution computes it on its first read, in the second wasm module (null until that module has
   * arrived: SplineCore.loadSecondModule); a copied one carries the number.
   */
  readonly trustedDigits: number | null;
}

/** P(u), dP/du and d²P/du² at one parameter value. */
export interface CurvePoint {
  readonly value: Vec2;
  readonly first: Vec2;
  readonly second: Vec2;
}

/** Stable error codes, the same as the Rust core's `SplineError::code`. */
export type SplineErrorCode =
  | 'too-few-points'
  | 'non-finite-coordinate'
  | 'non-finite-knot'
  | 'knots-not-increasing'
  | 'knot-count-mismatch'
  | 'coincident-points'
  | 'non-finite-tension'
  | 'invalid-alpha'
  | 'missing-end-slopes'
  | 'non-finite-end-slope'
  | 'knots-too-close'
  | 'points-too-close'
  | 'x-too-close'
  | 'overflow'
  | 'target-out-of-range'
  | 'target-not-in-method'
  | 'answer-count-mismatch'
  | 'point-count-changed'
  | 'beyond-limit'
  | 'invalid-tension'
  | 'invalid-continuity'
  | 'invalid-bias'
  | 'non-finite-knot-shape'
  | 'knot-shape-count-mismatch'
  | 'closed-function'
  | 'equal-x'
  | 'x-not-increasing'
  | 'needs-function-mode'
  | 'degree-out-of-range'
  | 'too-few-control-points'
  | 'non-finite-control-point'
  | 'knot-vector-length'
  | 'knots-decreasing'
  | 'knot-multiplicity'
  | 'empty-domain'
  | 'weight-count-mismatch'
  | 'non-positive-weight'
  | 'parameter-outside-domain'
  | 'insertion-too-many-copies'
  | 'invalid-input'
  /** The second wasm module is not loaded (SplineCore.loadSecondModule): still on its way, or it could not be fetched. */
  | 'module-not-loaded';
