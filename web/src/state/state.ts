/**
 * The editor's state: everything a link or an undo step must restore. Plain, immutable data;
 * every edit makes a new object. Transient view details (hover, pan and zoom) are not here.
 */
import type { CurveMode, KnotShape, Method, Parametrization, SplineInput, Vec2 } from '../core/types';
import { type BSplineSettings, DEFAULT_BSPLINE } from './bspline-settings';
import type { ExerciseState } from './exercise-setting';

/**
 * The three curve families the course teaches, and those of issue 15: Kochanek–Bartels, and for
 * a function y(x) the monotone cubic and Akima's.
 */
export type CurveFamily = 'finite-difference' | 'cardinal' | 'natural' | 'kochanek-bartels' | 'monotone' | 'akima';

/** End condition of the C2 (natural-family) spline on an open curve. */
export type EndCondition = 'natural' | 'clamped' | 'not-a-knot';

/**
 * With this many points the not-a-knot spline is the interpolating parabola: its one inner knot
 * joins nothing, and rows 0 and n-1 are x'_0 + x'_1 = 2v_0 and x'_1 + x'_2 = 2v_1 (MATH.md).
 */
export const PARABOLA_POINT_COUNT = 3;

/** Side panels that can be shown. */
export type PanelName = 'points' | 'coefficients' | 'matrix' | 'stepper' | 'plots' | 'forms' | 'bspline';

export const ALL_PANELS: readonly PanelName[] = ['points', 'coefficients', 'matrix', 'stepper', 'plots', 'forms', 'bspline'];

/** The most control points the editor takes (adding, loading a link, or an element attribute). */
export const MAX_POINTS = 10_000;

/** The ū of the Forms panel's de Casteljau construction until the student moves it: the middle of the interval. */
export const DEFAULT_FORMS_UBAR = 0.5;

/** The number of steps of the course's pipeline that the stepper follows. */
export const PIPELINE_STEPS = 4;

export interface EditorState {
  readonly points: readonly Vec2[];
  readonly closed: boolean;
  readonly family: CurveFamily;
  /** Cardinal tension c in [0, 1]; Kochanek–Bartels's tension t at every knot without its own. */
  readonly tension: number;
  /** Kochanek–Bartels's continuity c in [-1, 1] at every knot without its own. */
  readonly continuity: number;
  /** Kochanek–Bartels's bias b in [-1, 1] at every knot without its own. */
  readonly bias: number;
  /** Kochanek–Bartels: knot i's own t, c, b (null, or beyond the list: the defaults above); kept in step with the points. */
  readonly knotShapes: readonly (KnotShape | null)[];
  /** A parametric curve, or the function y(x) whose knots are the points' x. */
  readonly mode: CurveMode;
  readonly end: EndCondition;
  /** Clamped end slopes dP/du at the first and last knot. */
  readonly endSlopes: readonly [Vec2, Vec2];
  readonly parametrization: Parametrization;
  /** Centripetal exponent α in [0, 1]. */
  readonly alpha: number;
  /** Custom knots (n open, n + 1 closed); used when parametrization is 'custom'. */
  readonly knots: readonly number[];
  /** Selected control point, if any. */
  readonly selectedPoint: number | null;
  /** Selected interval, if any. */
  readonly selectedInterval: number | null;
  readonly panels: readonly PanelName[];
  /**
   * Stepper position: pipeline step 1..4 and the sub-step within it (0-based); `ubar` is the
   * ū in [0, 1] of the point evaluated in step 4 (absent: the middle of the interval).
   */
  readonly step: { readonly stage: number; readonly index: number; readonly ubar?: number };
  /** Teaching overlays on the canvas. */
  readonly overlays: Overlays;
  /** The exercise the page asks (state/exercise.ts), or null. */
  readonly exercise: ExerciseState | null;
  /** Presentation mode, for a projector: large type, thick lines, high contrast, the canvas large (full screen where allowed). */
  readonly present: boolean;
  /** The ū in [0, 1] of the de Casteljau construction the Forms panel shows on the selected interval. */
  readonly formsUbar: number;
  /** The B-spline panel's degree, knot vector, weights and de Boor parameter (state/bspline.ts). */
  readonly bspline: BSplineSettings;
}

/** Compare's interpolating curve: the same points with another method or parametrization. */
export interface SplineCompare {
  readonly family: CurveFamily;
  readonly end: EndCondition;
  readonly parametrization: Parametrization;
}

/** Compare's approximating curve: the uniform cubic B-spline on the same points (C2, near the points, not through them). */
export interface BSplineCompare {
  readonly curve: 'uniform-b-spline';
}

/** The B-spline as compare's choice. */
export const BSPLINE_COMPARE: BSplineCompare = { curve: 'uniform-b-spline' };

/** Whether compare's curve is the uniform cubic B-spline. */
export function isBSplineCompare(compare: Overlays['compare']): compare is BSplineCompare {
  return compare !== null && 'curve' in compare;
}

/** The canvas overlays that show why methods differ (issue: step through the derivation). */
export interface Overlays {
  /** Curvature comb along the curve. */
  readonly comb: boolean;
  /** A second curve on the same points: another method or parametrization, or the uniform cubic B-spline. */
  readonly compare: SplineCompare | BSplineCompare | null;
  /** Shade how far each interval moved in the last drag. */
  readonly locality: boolean;
  /** Secant slopes and the averages at the selected knot. */
  readonly slopeInspector: boolean;
  /** Points at equal steps of arc length beside points at equal steps of u. */
  readonly arcLength: boolean;
}

export const DEFAULT_STATE: EditorState = {
  points: [
    [-3, -1],
    [-1.5, 1.5],
    [0.5, 0.8],
    [2, 2.2],
    [3.5, -0.5],
  ],
  closed: false,
  family: 'natural',
  tension: 0,
  continuity: 0,
  bias: 0,
  knotShapes: [],
  mode: 'curve',
  end: 'natural',
  endSlopes: [
    [1, 1],
    [1, -1],
  ],
  parametrization: 'uniform',
  alpha: 0.5,
  knots: [0, 1, 2, 3, 4],
  selectedPoint: null,
  selectedInterval: null,
  panels: ['points', 'coefficients', 'matrix'],
  step: { stage: 1, index: 0 },
  overlays: { comb: false, compare: null, locality: false, slopeInspector: false, arcLength: false },
  exercise: null,
  present: false,
  formsUbar: DEFAULT_FORMS_UBAR,
  bspline: DEFAULT_BSPLINE,
};

/** Whether `state`'s slopes come from the tridiagonal system (the C2 family: natural, clamped, not-a-knot). */
export function solvesSystem(state: EditorState): boolean {
  return state.family === 'natural';
}

/** The core method for a state: a family, and for the natural family its end condition. */
export function methodOf(state: Pick<EditorState, 'family' | 'end'>): Method {
  return state.family === 'natural' ? state.end : state.family;
}

/**
 * The state of compare's second curve: the same points and parameters, another method or
 * parametrization; null when compare is off or is the B-spline (which no state's solve makes).
 */
export function comparedState(state: EditorState): EditorState | null {
  const compare = state.overlays.compare;
  return compare === null || isBSplineCompare(compare)
    ? null
    : { ...state, family: compare.family, end: compare.end, parametrization: compare.parametrization };
}

/** The core's input for a state: the one translation from editor state to solve(). */
export function toSplineInput(state: EditorState): SplineInput {
  const asFunction = state.mode === 'function';
  return {
    points: state.points,
    closed: state.closed,
    parametrization: asFunction ? undefined : state.parametrization,
    alpha: state.alpha,
    knots: state.parametrization === 'custom' && !asFunction ? state.knots : undefined,
    method: methodOf(state),
    tension: state.tension,
    endSlopes: state.endSlopes,
    continuity: state.continuity,
    bias: state.bias,
    knotShapes: state.knotShapes.slice(0, state.points.length),
    mode: state.mode,
  };
}

/**
 * The fields that change what is shown but not the curve: changing them is no edit (no history
 * entry, nothing kept by app/my-curves.ts until the curve itself is edited).
 */
export const VIEW_FIELDS: readonly (keyof EditorState)[] = ['selectedPoint', 'selectedInterval', 'step', 'panels', 'overlays', 'present'];

/** Whether `after` differs from `before` in a field that is not a view field (VIEW_FIELDS). */
export function isEdit(before: EditorState, after: EditorState): boolean {
  return (Object.keys(after) as (keyof EditorState)[]).some((field) => !VIEW_FIELDS.includes(field) && before[field] !== after[field]);
}

/** `curve` with `layout`'s open panels and presentation mode: a curve another tab saved, taken in without changing this tab's layout. */
export function withLayoutOf(curve: EditorState, layout: EditorState): EditorState {
  return { ...curve, panels: layout.panels, present: layout.present };
}
