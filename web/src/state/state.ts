/**
 * The editor's state: everything a link or an undo step must restore, in three parts (the curve,
 * the view, the exercise). Plain, immutable data; every edit makes a new object of the parts it
 * changes and keeps the others. Transient view details (hover, pan and zoom) are not here.
 */

import { type CurveFamily, type EndCondition, methodOfFamily, methodRow } from '../core/methods';
import type { CurveMode, KnotShape, Method, Parametrization, SplineInput, Vec2 } from '../core/types';
import type { AssignmentState } from './assignment-setting';
import { type BSplineSettings, DEFAULT_BSPLINE, DEFAULT_BSPLINE_AT } from './bspline-settings';
import type { ExerciseState } from './exercise-setting';

/** The editor's families and the C2 spline's end conditions, as the method registry (core/methods.ts) has them. */
export type { CurveFamily, EndCondition } from '../core/methods';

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

/**
 * The curve: everything that changes the numbers, and nothing else. An edit that changes none of
 * them keeps the same object (withCurve), so `before.curve === after.curve` is the one check of
 * "did the curve change": the frame solves only then, an exercise keeps it fixed, the locality
 * overlay follows it.
 */
export interface CurveState {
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
  /** The B-spline panel's curve on the same points: degree, knot vector, weights (state/bspline.ts). */
  readonly bspline: BSplineSettings;
}

/** How the curve is looked at: what is selected, open and shown. A change here never solves. */
export interface ViewState {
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
  /** Teaching overlays on the canvas (with compare's second curve, which the frame solves beside the curve). */
  readonly overlays: Overlays;
  /** Presentation mode, for a projector: large type, thick lines, high contrast, the canvas large (full screen where allowed). */
  readonly present: boolean;
  /** The ū in [0, 1] of the de Casteljau construction the Forms panel shows on the selected interval. */
  readonly formsUbar: number;
  /** Where the B-spline panel shows de Boor's construction: 0 at the domain's start, 1 at its end. */
  readonly bsplineAt: number;
}

/** The editor's state in its three parts: the curve, the view of it, and the open exercise with its progress. */
export interface EditorState {
  readonly curve: CurveState;
  readonly view: ViewState;
  /** The exercise the page asks (state/exercise.ts), or null. */
  readonly exercise: ExerciseState | null;
  /** The assignment the page asks (state/assignment.ts): its items, the one shown as `exercise`; or null. */
  readonly assignment: AssignmentState | null;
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

export const DEFAULT_CURVE: CurveState = {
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
  bspline: DEFAULT_BSPLINE,
};

export const NO_OVERLAYS: Overlays = { comb: false, compare: null, locality: false, slopeInspector: false, arcLength: false };

export const DEFAULT_VIEW: ViewState = {
  selectedPoint: null,
  selectedInterval: null,
  panels: ['points', 'coefficients', 'matrix'],
  step: { stage: 1, index: 0 },
  overlays: NO_OVERLAYS,
  present: false,
  formsUbar: DEFAULT_FORMS_UBAR,
  bsplineAt: DEFAULT_BSPLINE_AT,
};

export const DEFAULT_STATE: EditorState = { curve: DEFAULT_CURVE, view: DEFAULT_VIEW, exercise: null, assignment: null };

/** `state` with `curve` as its curve: `state` itself when `curve` is its own (no change, no solve, no undo step). */
export function withCurve(state: EditorState, curve: CurveState): EditorState {
  return curve === state.curve ? state : { ...state, curve };
}

/** `state` with `view` as its view: `state` itself when `view` is its own. */
export function withView(state: EditorState, view: ViewState): EditorState {
  return view === state.view ? state : { ...state, view };
}

/** `state` with some of its curve's settings changed: `state` itself when each is the value it has. */
export function editCurve(state: EditorState, change: Partial<CurveState>): EditorState {
  return withCurve(state, sameOr(state.curve, { ...state.curve, ...change }));
}

/** `state` with some of its view's settings changed: `state` itself when each is the value it has. */
export function editView(state: EditorState, change: Partial<ViewState>): EditorState {
  return withView(state, sameOr(state.view, { ...state.view, ...change }));
}

/** `next`, or `previous` itself when every field of `next` is `previous`'s (the same values by identity). */
export function sameOr<T extends object>(previous: T, next: T): T {
  const keys = Object.keys(next) as (keyof T)[];
  const same = keys.length === Object.keys(previous).length && keys.every((key) => previous[key] === next[key]);
  return same ? previous : next;
}

/** Whether `curve`'s slopes come from the tridiagonal system (the C2 family: natural, clamped, not-a-knot). */
export function solvesSystem(curve: CurveState): boolean {
  return curve.family === 'natural';
}

/** The core method for a curve: a family, and for the natural family its end condition. */
export function methodOf(curve: Pick<CurveState, 'family' | 'end'>): Method {
  return methodOfFamily(curve.family, curve.end);
}

/** Whether `curve`'s method reads its end slopes (the clamped C2 spline): the registry's parameters. */
export function readsEndSlopes(curve: Pick<CurveState, 'family' | 'end'>): boolean {
  return methodRow(methodOf(curve)).parameters.includes('endSlopes');
}

/**
 * Compare's second curve: the same points and parameters, another method or parametrization; null
 * when compare is off or is the B-spline (which no curve's solve makes).
 */
export function comparedCurve(curve: CurveState, compare: Overlays['compare']): CurveState | null {
  return compare === null || isBSplineCompare(compare)
    ? null
    : { ...curve, family: compare.family, end: compare.end, parametrization: compare.parametrization };
}

/** The core's input for a curve: the one translation from editor state to solve(). */
export function toSplineInput(curve: CurveState): SplineInput {
  const asFunction = curve.mode === 'function';
  return {
    points: curve.points,
    closed: curve.closed,
    parametrization: asFunction ? undefined : curve.parametrization,
    alpha: curve.alpha,
    knots: curve.parametrization === 'custom' && !asFunction ? curve.knots : undefined,
    method: methodOf(curve),
    tension: curve.tension,
    endSlopes: curve.endSlopes,
    continuity: curve.continuity,
    bias: curve.bias,
    knotShapes: curve.knotShapes.slice(0, curve.points.length),
    mode: curve.mode,
  };
}

/**
 * Whether `after` edits the curve or the exercise of `before`: a change of the view alone (a
 * selection, a panel, an overlay) is no edit (no history entry, nothing kept by app/my-curves.ts
 * until the curve itself is edited).
 */
export function isEdit(before: EditorState, after: EditorState): boolean {
  return before.curve !== after.curve || before.exercise !== after.exercise;
}

/** `kept` with `layout`'s open panels and presentation mode: a curve another tab saved, taken in without changing this tab's layout. */
export function withLayoutOf(kept: EditorState, layout: EditorState): EditorState {
  return editView(kept, { panels: layout.view.panels, present: layout.view.present });
}
