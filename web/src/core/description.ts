/**
 * The curve's description as the core computes it (crates/spline-core/src/describe.rs): per
 * interval where x(u) and y(u) rise and fall (between the roots of x' = a1 + 2 a2 ū + 3 a3 ū²),
 * their extrema and inflection points (x'' = 2 a2 + 6 a3 ū = 0), where an interval leaves the range
 * of its two points, the continuity at each joint with the jumps of P, P' and P'' (left limit minus
 * right), the cusps (P' = 0) and the crossings (P_[i](s) = P_[j](t)). Plain data: no words, no
 * formatting (the views write the sentences).
 */
import type { Vec2 } from './types';
import type { CurveDescription as WasmDescription } from './wasm/spline_later_wasm.js';

/** A coordinate of the plane. */
export type DescribedAxis = 'x' | 'y';

/** What a coordinate does over part of an interval. */
export type Trend = 'rising' | 'falling' | 'constant';

/** Part of interval `interval`, ū from `from` to `to`, where coordinate `axis` has one trend. */
export interface TrendPiece {
  readonly interval: number;
  readonly axis: DescribedAxis;
  readonly from: number;
  readonly to: number;
  readonly trend: Trend;
}

/** A turning point of x(u) or y(u): a maximum (rising, then falling) or a minimum. */
export interface Extremum {
  readonly interval: number;
  readonly axis: DescribedAxis;
  readonly ubar: number;
  readonly value: number;
  readonly kind: 'maximum' | 'minimum';
}

/** Where x''(u) or y''(u) changes sign inside an interval. */
export interface Inflection {
  readonly interval: number;
  readonly axis: DescribedAxis;
  readonly ubar: number;
  readonly value: number;
}

/** Where an interval's coordinate is furthest outside the range of its two points, and by how much. */
export interface Overshoot {
  readonly interval: number;
  readonly axis: DescribedAxis;
  readonly ubar: number;
  readonly value: number;
  /** The distance outside the range (> 0). */
  readonly beyond: number;
}

/** The highest k for which P, ..., P^(k) agree from both sides of a knot (-1: not even P). */
export type ContinuityOrder = -1 | 0 | 1 | 2;

/** A knot where interval knot - 1 (the last one, for knot 0 of a closed curve) meets interval knot. */
export interface Joint {
  readonly knot: number;
  readonly continuity: ContinuityOrder;
  /** d²P/du² from the left and from the right. */
  readonly secondLeft: Vec2;
  readonly secondRight: Vec2;
  /** Left minus right, of d²P/du², dP/du and P. */
  readonly secondJump: Vec2;
  readonly firstJump: Vec2;
  readonly valueJump: Vec2;
}

/** A point inside an interval where P' = 0. */
export interface Cusp {
  readonly interval: number;
  readonly ubar: number;
  readonly point: Vec2;
}

/** A point the curve passes twice: on `first` at `firstUbar`, then on `second` at `secondUbar`. */
export interface Crossing {
  readonly first: number;
  readonly firstUbar: number;
  readonly second: number;
  readonly secondUbar: number;
  readonly point: Vec2;
}

export interface CurveDescription {
  readonly pieces: readonly TrendPiece[];
  readonly extrema: readonly Extremum[];
  readonly inflections: readonly Inflection[];
  readonly overshoots: readonly Overshoot[];
  readonly joints: readonly Joint[];
  readonly cusps: readonly Cusp[];
  readonly crossings: readonly Crossing[];
  /** Whether the curve crosses itself more often than `crossings` lists (the core stops at 64). */
  readonly moreCrossings: boolean;
}

/** The description of no curve. */
export const NO_DESCRIPTION: CurveDescription = {
  pieces: [],
  extrema: [],
  inflections: [],
  overshoots: [],
  joints: [],
  cusps: [],
  crossings: [],
  moreCrossings: false,
};

/** The numbers per record of each getter of the wasm CurveDescription (see crates/spline-wasm). */
const RECORD_SIZE = { pieces: 5, extrema: 5, inflections: 4, overshoots: 5, joints: 12, cusps: 4, crossings: 6 } as const;

const AXES: readonly DescribedAxis[] = ['x', 'y'];
const TRENDS: Readonly<Record<number, Trend>> = { 1: 'rising', [-1]: 'falling', 0: 'constant' };

/** The records of `numbers`, `size` numbers each, each turned into an object by `read`. */
function records<T>(numbers: Float64Array, size: number, read: (at: (k: number) => number) => T): T[] {
  return Array.from({ length: Math.floor(numbers.length / size) }, (_, index) => read((k) => numbers[size * index + k] ?? Number.NaN));
}

const axisOf = (code: number): DescribedAxis => AXES[code] ?? 'x';

/**
 * The wasm description's records as typed objects (the wasm object is freed by the caller).
 * @internal the core's own reader, not in the package's declarations
 */
export function readDescription(wasm: WasmDescription): CurveDescription {
  return {
    pieces: records(wasm.pieces(), RECORD_SIZE.pieces, (at) => ({
      interval: at(0),
      axis: axisOf(at(1)),
      from: at(2),
      to: at(3),
      trend: TRENDS[at(4)] ?? 'constant',
    })),
    extrema: records(wasm.extrema(), RECORD_SIZE.extrema, (at) => ({
      interval: at(0),
      axis: axisOf(at(1)),
      ubar: at(2),
      value: at(3),
      kind: at(4) === 1 ? 'maximum' : 'minimum',
    })),
    inflections: records(wasm.inflections(), RECORD_SIZE.inflections, (at) => ({
      interval: at(0),
      axis: axisOf(at(1)),
      ubar: at(2),
      value: at(3),
    })),
    overshoots: records(wasm.overshoots(), RECORD_SIZE.overshoots, (at) => ({
      interval: at(0),
      axis: axisOf(at(1)),
      ubar: at(2),
      value: at(3),
      beyond: at(4),
    })),
    joints: records(wasm.joints(), RECORD_SIZE.joints, (at) => ({
      knot: at(0),
      continuity: at(1) as ContinuityOrder,
      secondLeft: [at(2), at(3)],
      secondRight: [at(4), at(5)],
      secondJump: [at(6), at(7)],
      firstJump: [at(8), at(9)],
      valueJump: [at(10), at(11)],
    })),
    cusps: records(wasm.cusps(), RECORD_SIZE.cusps, (at) => ({ interval: at(0), ubar: at(1), point: [at(2), at(3)] })),
    crossings: records(wasm.crossings(), RECORD_SIZE.crossings, (at) => ({
      first: at(0),
      firstUbar: at(1),
      second: at(2),
      secondUbar: at(3),
      point: [at(4), at(5)],
    })),
    moreCrossings: wasm.more_crossings(),
  };
}
