/**
 * The B-spline panel's settings as the state holds them (the edits are in state/bspline.ts): the
 * curve's part (the degree, the knot vector's kind and the custom knots, a weight per point, and
 * whether the points are data points to interpolate) and,
 * in the view, where de Boor's construction is shown (ViewState.bsplineAt).
 */
import type { BSplineEnd, KnotKind } from '../core/bspline';

export interface BSplineSettings {
  /** p, 1..5. */
  readonly degree: number;
  readonly kind: KnotKind;
  /** The knots of the 'custom' kind (the other kinds make their own). */
  readonly knots: readonly number[];
  /** w_i of point i (beyond the list: 1). */
  readonly weights: readonly number[];
  /**
   * The bridge to the course: null, the points are control points; an end condition, they are
   * data points, and the curve is the cubic B-spline through them at the curve's knots u_i with
   * that end condition (the C² spline of the Hermite methods), whose degree, knots and weights
   * are its own (the settings above wait until the points are control points again).
   */
  readonly interpolate: BSplineEnd | null;
}

export const DEFAULT_BSPLINE: BSplineSettings = { degree: 3, kind: 'clamped', knots: [], weights: [], interpolate: null };

/** The setting bspline-interpolate's (and the trait's) name for "the points are control points". */
export const BSPLINE_INTERPOLATE_OFF = 'off';

/** The interpolation's end conditions, in the order the panel lists them. */
export const BSPLINE_ENDS: readonly BSplineEnd[] = ['natural', 'clamped', 'not-a-knot'];

/** Where de Boor's construction is shown until the student moves it: the middle of the domain. */
export const DEFAULT_BSPLINE_AT = 0.5;

/** The weights' range on the slider (a field takes any positive number). */
export const WEIGHT_SLIDER_RANGE = { min: 0.05, max: 5 } as const;
