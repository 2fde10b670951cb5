/**
 * The B-spline panel's settings as the state holds them (the edits are in state/bspline.ts): the
 * curve's part (the degree, the knot vector's kind and the custom knots, a weight per point) and,
 * in the view, where de Boor's construction is shown (ViewState.bsplineAt).
 */
import type { KnotKind } from '../core/bspline';

export interface BSplineSettings {
  /** p, 1..5. */
  readonly degree: number;
  readonly kind: KnotKind;
  /** The knots of the 'custom' kind (the other kinds make their own). */
  readonly knots: readonly number[];
  /** w_i of point i (beyond the list: 1). */
  readonly weights: readonly number[];
}

export const DEFAULT_BSPLINE: BSplineSettings = { degree: 3, kind: 'clamped', knots: [], weights: [] };

/** Where de Boor's construction is shown until the student moves it: the middle of the domain. */
export const DEFAULT_BSPLINE_AT = 0.5;

/** The weights' range on the slider (a field takes any positive number). */
export const WEIGHT_SLIDER_RANGE = { min: 0.05, max: 5 } as const;
