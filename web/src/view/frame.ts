/**
 * What every view renders from: one state, the solves made from it in one frame (the curve and,
 * with compare on, the compared curve), and the hover target. Views never solve (their context's
 * core reads a solution, it cannot solve one), never read each other, and change the state only
 * through the store.
 */
import type {
  BSplineCore,
  BSplineCurve,
  BSplineEnd,
  BSplineInterpolation,
  HeldSolution,
  HermiteSpan,
  SplineCore,
  SplineError,
  Vec2,
} from '../core';
import { needsSecondModule } from '../core/error';
import type { Translator } from '../messages';
import type { CurveLibrary } from '../state/curve-library';
import type { ExerciseResult } from '../state/exercise';
import type { CurveState, EditorState } from '../state/state';
import type { Store } from '../state/store';

/** A knot (control point) or an interval, hovered or selected in any view. */
export type Target = { readonly kind: 'point'; readonly index: number } | { readonly kind: 'interval'; readonly index: number };

export interface Frame {
  readonly state: EditorState;
  /**
   * The solution of `state`, or the last valid one when `error` is set (`stale` is then true), or,
   * when no state has been solved yet, NO_CURVE: no points, no numbers.
   */
  readonly solution: HeldSolution;
  /** The curve that `solution` was computed from (`state.curve` unless `stale`). */
  readonly solvedCurve: CurveState;
  readonly stale: boolean;
  /** False while no state has been solved yet: `solution` is then NO_CURVE, the last valid curve of nothing. */
  readonly hasValidCurve: boolean;
  /** Why `state` could not be solved, if it could not. */
  readonly error: SplineError | null;
  /** The second curve of compare (state.view.overlays.compare), or null when compare is off. */
  readonly compare: ComparedCurve | null;
  /** What the pointer is over in any view (transient, not part of the state). */
  readonly hover: Target | null;
  /** The B-spline of the state's points while the B-spline panel is open; null while it is closed. */
  readonly bspline: BSplineFrame | null;
}

/**
 * The B-spline panel's curve: `core` is null until its module is loaded (on the panel's first
 * opening); `curve` is null when the settings cannot make one, and `error` says why.
 */
export interface BSplineFrame {
  /** The loaded B-spline core, for the panel's readings of the curve and its presets (never the state's curve). */
  readonly core: BSplineCore | null;
  readonly curve: BSplineCurve | null;
  readonly error: SplineError | null;
  /** In interpolate mode (the state's bspline.interpolate), the bridge to the course once made (`curve` is its curve); otherwise null. */
  readonly bridge: BSplineBridge | null;
}

/**
 * The bridge to the course: the cubic B-spline through the points (the B-spline core's
 * interpolation, with its tridiagonal system) beside the Hermite methods' C² spline of the same
 * points, knots and end condition (the curve core's solve), interval by interval.
 */
export interface BSplineBridge {
  readonly end: BSplineEnd;
  readonly interpolation: BSplineInterpolation;
  /** The B-spline's a0..a3 on each interval [u_i, u_(i+1)] (interpolation.intervalSpans()). */
  readonly spans: readonly HermiteSpan[];
  /** The Hermite spline's a0..a3 on each interval, copied out of its solve. */
  readonly hermite: readonly (readonly [Vec2, Vec2, Vec2, Vec2])[];
  /** The largest |a_B − a_H| over every coefficient (largestSpanDifference). */
  readonly largestDifference: number;
}

/** The compared curve's solution, or why it cannot be computed. */
export type ComparedCurve =
  { readonly solution: HeldSolution; readonly error: null } | { readonly solution: null; readonly error: SplineError };

/**
 * What a view may ask of the core besides the frame's solutions (which answer the readers of their
 * curve themselves: P, P', P'' at ū, samples, `describe`, arc lengths, an interval's forms and de
 * Casteljau's construction): a B-spline segment's Bézier form, and an exercise's prompt, grade and
 * answer (for the instructor's key in the Share panel, withheld while an exercise is open), never a solve.
 */
export type CoreReader = Pick<
  SplineCore,
  | 'exercise'
  | 'gradeExercise'
  | 'exerciseSlips'
  | 'exerciseAnswer'
  | 'anyExercise'
  | 'gradeWhichCurve'
  | 'checkMakeItSo'
  | 'whichCurveAnswer'
  | 'makeItSoAnswer'
  | 'bsplineExercise'
  | 'gradeBSplineExercise'
  | 'bsplineExerciseAnswer'
  | 'bsplineExerciseSlips'
  | 'bsplineSegmentBezier'
>;

/** Where links and snippets point, given by the app (the page, the element or embed.html). */
export interface Addresses {
  /** The page a shared link opens. */
  readonly page: string;
  /** The directory with embed.html and spline-lab.js, or null where there is none (the single file). */
  readonly appDirectory: string | null;
}

/** The canvas's picture for exports: the canvas view provides it, the share panel asks for it. */
export interface Picture {
  /**
   * How to draw the current view at `pixelRatio` device pixels per CSS pixel (null: the canvas as
   * the screen shows it); null when the canvas view goes.
   */
  provide(render: ((pixelRatio: number | null) => HTMLCanvasElement) | null): void;
  /** The picture, or null when no canvas view is mounted. */
  render(pixelRatio: number | null): HTMLCanvasElement | null;
}

/**
 * An action one view provides and others may ask for: the audio view plays the audio trace, the
 * canvas's S key asks for it.
 */
export interface ActionSlot {
  /** Sets the action (null when the providing view goes). */
  provide(run: (() => void) | null): void;
  /** Runs the action; false when no view provides it. */
  run(): boolean;
}

/**
 * The student's own curves, as the standalone page keeps them (app/my-curves.ts): the list, which
 * one is shown, and the changes a view may ask for. The element and embed.html keep none.
 */
export interface MyCurves {
  /** The kept curves, the most recently saved first (this tab's changes and other tabs'). */
  readonly library: CurveLibrary;
  /** The kept curve the page shows and saves edits to; null for a link's or an exercise's curve, kept only once edited. */
  readonly currentId: string | null;
  /** Shows curve `id` (its later edits are saved to it). */
  open(id: string): void;
  rename(id: string, name: string): void;
  /** Deletes curve `id` (a shown curve stays on screen, and is kept again, as a new curve, once edited). */
  remove(id: string): void;
  /** Calls `listener` after every change of the list or of the shown curve; returns the unsubscribe. */
  subscribe(listener: () => void): () => void;
}

/** What a view is given when it is mounted. */
export interface ViewContext {
  readonly store: Store;
  readonly core: CoreReader;
  readonly addresses: Addresses;
  readonly picture: Picture;
  /** Plays the curve as sound (the audio view provides it). */
  readonly playAudioTrace: ActionSlot;
  /** An exercise: the method, parametrization and closed controls are fixed and hidden. */
  readonly locked: boolean;
  /** Whether views may keep small preferences in local storage (embed.html keeps nothing there). */
  readonly persistent: boolean;
  /**
   * Whether the first visit's help line may show (the page's `?welcome=false`, the element's
   * `welcome="false"` and the widget's `welcome` trait turn it off, e.g. on a course page).
   */
  readonly welcome: boolean;
  /** The words of the app's language: every label and sentence a view shows comes from it. */
  readonly t: Translator;
  /** The student's own curves, where the page keeps them (the standalone page); null elsewhere. */
  readonly myCurves: MyCurves | null;
  /** The id of the curve's description (the description view's text), which the canvas names in aria-describedby. */
  readonly curveDescriptionId: string;
  /** Sets (or clears) the hover target shared by all views; causes a re-render, not a solve. */
  setHover(target: Target | null): void;
  /** Asks for a frame that asks needsSystem() again: for a view whose answer changed without a state change (it solves if the system is now needed). */
  solveAgain(): void;
  /**
   * Reports a graded attempt (the exercise view, after recording it in the store): the progress is
   * kept, the code that mounted the app hears it, and a `spline-lab:result` event leaves the app.
   */
  reportResult(result: ExerciseResult): void;
}

/** A mounted view: it renders frames into its element until destroyed. */
export interface View {
  render(frame: Frame): void;
  destroy(): void;
  /**
   * Whether this view shows the system or the Thomas records of `state`'s curve now (e.g. while it
   * is open): the frame loop asks the core for them only then. Absent: never.
   */
  needsSystem?(state: EditorState): boolean;
  /**
   * A view whose code arrives after the first paint (app/lazy-view.ts): settles once its code has
   * arrived and it is mounted, or once its code could not be fetched. Absent: mounted at once.
   */
  readonly loaded?: Promise<void>;
}

/** Mounts a view into `root`; the view owns `root`'s content and nothing else. */
export type ViewFactory = (root: HTMLElement, context: ViewContext) => View;

/**
 * Runs a view's `render`, in the frame loop or out of it (a panel come into view, its math
 * loaded, a control of its own). A render that reads the core's second module before it has
 * arrived (SplineCore.loadSecondModule), or when it could not be fetched, stops there and leaves
 * what it showed: the frame loop renders every view again once the module has arrived.
 */
export function renderUnlessWaiting(render: () => void): void {
  try {
    render();
  } catch (cause) {
    if (!needsSecondModule(cause)) throw cause;
  }
}
