/**
 * The B-spline panel's edits (issue 27): the curve's degree, knot vector's kind (and custom
 * knots), a weight per point and the interpolate mode (the bridge to the course: the points as
 * data points of a cubic B-spline), and the view's parameter u of de Boor's construction. The control
 * points are the curve's points, and the selected point's basis function N_i,p is the one
 * highlighted. Every change is a named pure function of the state.
 */
import type { BSplineEnd, BSplineInput, BSplineInterpolationInput, KnotKind } from '../core/bspline';
import type { Vec2 } from '../core/types';
import type { BSplineSettings } from './bspline-settings';
import { type CurveState, type EditorState, editCurve, editView } from './state';

export {
  BSPLINE_ENDS,
  type BSplineSettings,
  DEFAULT_BSPLINE,
  DEFAULT_BSPLINE_AT,
  WEIGHT_SLIDER_RANGE,
} from './bspline-settings';

/** Whether the B-spline panel is open (its curve is drawn and computed only then). */
export function bsplineOpen(state: EditorState): boolean {
  return state.view.panels.includes('bspline');
}

/** The weight of point `index`. */
export function weightOf(settings: BSplineSettings, index: number): number {
  return settings.weights[index] ?? 1;
}

/** The core's input for the curve's B-spline: its points as control points, one weight each. */
export function bsplineInput(curve: CurveState): BSplineInput {
  const settings = curve.bspline;
  const weights = curve.points.map((_, index) => weightOf(settings, index));
  return {
    degree: settings.degree,
    kind: settings.kind,
    knots: settings.kind === 'custom' ? settings.knots : undefined,
    control: curve.points,
    weights: weights.every((w) => w === 1) ? undefined : weights,
  };
}

/**
 * The core's input for the interpolating cubic B-spline of the curve's points (interpolate mode):
 * the curve's own knots u_i (its parametrization, or x_i for a function y(x)), its end condition
 * `end` and, for 'clamped', the curve's clamped end slopes.
 */
export function bsplineInterpolationInput(curve: CurveState, end: BSplineEnd): BSplineInterpolationInput {
  const asFunction = curve.mode === 'function';
  return {
    points: curve.points,
    parametrization: asFunction ? 'custom' : curve.parametrization,
    alpha: curve.alpha,
    knots: asFunction ? curve.points.map(([x]) => x) : curve.parametrization === 'custom' ? curve.knots : undefined,
    end,
    endSlopes: curve.endSlopes,
  };
}

/**
 * The Hermite methods' curve that the interpolating B-spline equals: the C² spline of the same
 * points and knots with the end condition `end`, open.
 */
export function bridgeHermiteCurve(curve: CurveState, end: BSplineEnd): CurveState {
  return { ...curve, family: 'natural', end, closed: false };
}

function withSettings(state: EditorState, change: Partial<BSplineSettings>): EditorState {
  return editCurve(state, { bspline: { ...state.curve.bspline, ...change } });
}

export function setBSplineDegree(state: EditorState, degree: number): EditorState {
  return withSettings(state, { degree });
}

/**
 * Another kind of knot vector; for 'custom', `currentKnots` (the curve's knots now) become the
 * custom ones, so that the student edits from what they see.
 */
export function setBSplineKind(state: EditorState, kind: KnotKind, currentKnots: readonly number[]): EditorState {
  return withSettings(state, kind === 'custom' ? { kind, knots: [...currentKnots] } : { kind });
}

/** The student's own knot vector (the kind becomes 'custom'). */
export function setBSplineKnots(state: EditorState, knots: readonly number[]): EditorState {
  return withSettings(state, { kind: 'custom', knots: [...knots] });
}

/** w_i of point `index` (the list grows with 1s as needed). */
export function setBSplineWeight(state: EditorState, index: number, weight: number): EditorState {
  const settings = state.curve.bspline;
  const weights = Array.from({ length: Math.max(settings.weights.length, index + 1) }, (_, i) => weightOf(settings, i));
  weights[index] = weight;
  return withSettings(state, { weights });
}

/** The parameter u at `fraction` (0..1) of the domain [start, end]: where de Boor's construction is shown (ViewState.bsplineAt). */
export function parameterAt([start, end]: readonly [number, number], fraction: number): number {
  return fraction >= 1 ? end : start + (end - start) * fraction;
}

/** Interpolate mode with the end condition `end` (the points become data points), or null: the points are control points again. */
export function setBSplineInterpolate(state: EditorState, end: BSplineEnd | null): EditorState {
  return withSettings(state, { interpolate: end });
}

/** Where de Boor's construction is shown, 0..1 along the domain. */
export function setBSplineParameter(state: EditorState, at: number): EditorState {
  return editView(state, { bsplineAt: Math.min(1, Math.max(0, at)) });
}

/** A preset curve (the circle or the ellipse): its control points become the points. */
export interface BSplinePreset {
  readonly degree: number;
  readonly knots: readonly number[];
  readonly control: readonly Vec2[];
  readonly weights: readonly number[];
}

/**
 * Puts a curve's control points, degree, knots and weights on the canvas (one undo step): a preset
 * (the circle or the ellipse), the curve after a knot insertion, which is the same curve on one
 * more control point, or the interpolating B-spline's control points; the points are control
 * points from then on.
 */
export function applyBSplinePreset(state: EditorState, preset: BSplinePreset): EditorState {
  const edited = editCurve(state, {
    points: preset.control.map(([x, y]) => [x, y] as const),
    closed: false,
    knotShapes: [],
    bspline: { degree: preset.degree, kind: 'custom', knots: [...preset.knots], weights: [...preset.weights], interpolate: null },
  });
  return editView(edited, { selectedPoint: null, selectedInterval: null });
}
