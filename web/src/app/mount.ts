/**
 * Mounts one Spline Lab into an element: a store, the frame loop, and the views in their slots.
 * Flow of one edit: input -> store.update -> (next animation frame) the frame's solves -> every
 * view renders that frame. A frame solves only when the state's curve is a new object, or the
 * compared curve (the curve and compare's setting) is, or a view now asks for the system: a
 * selection, a stepper step or a panel toggle re-renders without a solve. Then it solves once
 * (twice with compare on: the compared curve, which needs no system), and no view solves. The core computes the system and the Thomas records only
 * while a view asks for them (View.needsSystem: the matrix panel or the stepper open, ...), and the
 * frame's Solutions are read in place in wasm memory (one core Solver per curve), valid until the
 * next frame's solve. Two instances on a page share nothing.
 */
import { type HeldSolution, NO_CURVE, type Solver, type SplineCore, SplineError } from '../core';
import { type Language, translatorFor } from '../messages';
import {
  type AssignmentResult,
  assignmentResult,
  currentItemKept,
  keepAssignmentProgress,
  openFirstUnfinished,
  recallAssignment,
  sameAssignment,
  withItemProgress,
} from '../state/assignment';
import { type ExerciseResult, exerciseWithholdsNumbers, keepExerciseCurve, withExerciseCurve } from '../state/exercise';
import type { ExerciseSetting, KeptProgress } from '../state/exercise-setting';
import { keepProgress, openProgressStorage, type ProgressKeeper, resumeProgress } from '../state/progress';
import {
  type CurveState,
  comparedCurve,
  DEFAULT_STATE,
  type EditorState,
  isBSplineCompare,
  type Overlays,
  toSplineInput,
} from '../state/state';
import { Store } from '../state/store';
import { uniqueId } from '../ui/cells';
import { showNotice } from '../ui/notice';
import { ASSIGNMENT_EVENT_TYPE, RESULT_EVENT_TYPE } from '../ui/share-links';
import {
  type ActionSlot,
  type Addresses,
  type ComparedCurve,
  type Frame,
  type MyCurves,
  type Picture,
  renderUnlessWaiting,
  type Target,
  type View,
  type ViewContext,
  type ViewFactory,
} from '../view/frame';
import { BSplineSolver } from './bspline-frame';
import { presentation } from './presentation';

export interface MountOptions {
  readonly core: SplineCore;
  /**
   * Initial state (default: DEFAULT_STATE). If it cannot be solved, the frames carry its error and
   * NO_CURVE (no numbers of another curve) until a state is solved.
   */
  readonly state?: EditorState;
  /**
   * Views by slot name, mounted in this order into `<div data-slot=NAME>` children of the root;
   * a slot with a region goes into the root's `<div data-region=REGION>` instead (made at the
   * place of its first slot), so that the layout can scroll a group of slots as one column.
   */
  readonly views: readonly (readonly [slot: string, factory: ViewFactory, region?: string])[];
  /** Where links and snippets point (default: this document, and no app directory). */
  readonly addresses?: Addresses;
  /** An exercise: method, parametrization and closed cannot be changed (see ViewContext). */
  readonly locked?: boolean;
  /** Whether views may keep small preferences in local storage (default true; see ViewContext). */
  readonly persistent?: boolean;
  /** The student's own curves, where the page keeps them (default none; see ViewContext). */
  readonly myCurves?: MyCurves;
  /** Whether the first visit's help line may show (default true; see ViewContext). */
  readonly welcome?: boolean;
  /** The language of every word the views show (default English; app/language.ts chooses it for a page or element). */
  readonly language?: Language;
  /** Called after each frame is rendered (e.g. to write the URL). */
  readonly onFrame?: (frame: Frame) => void;
  /**
   * Where each exercise's progress is kept and found again (state/progress.ts): default local
   * storage; null keeps nothing beyond the page. A SCORM package keeps it in the LMS (app/scorm.ts).
   */
  readonly progress?: ProgressKeeper | null;
  /**
   * Called with each graded attempt, once the progress is kept: the way for the code that mounted
   * this lab to hear its results (a `spline-lab:result` event, which any script can dispatch, is for pages).
   */
  readonly onResult?: (result: ExerciseResult) => void;
  /** Called after each graded attempt of an assignment's item, once it is kept: every item's result and the score. */
  readonly onAssignment?: (result: AssignmentResult) => void;
}

/**
 * The performance mark made once the first frame with a curve has been rendered (the canvas has
 * drawn it): what `npm run bench:load` times from navigation start.
 */
export const FIRST_CURVE_MARK = 'spline-lab:first-curve';

/** How long the parts of one frame took, in milliseconds of performance.now() (benchmarks). */
export interface FrameTiming {
  /** The solve() call, or null when the frame needed none (e.g. only the hover changed). */
  readonly solve: number | null;
  /** Each view's render, by slot, in mount order. */
  readonly views: readonly (readonly [slot: string, milliseconds: number])[];
}

export interface SplineLab {
  readonly store: Store;
  /** The frame last rendered. */
  readonly frame: Frame;
  /** Solves and renders now instead of on the next animation frame (tests, exports). */
  flush(): void;
  /** Reports the timing of every later frame to `listener` (null stops it). */
  observeTiming(listener: ((timing: FrameTiming) => void) | null): void;
  /** Settles once every view loaded after the first paint (View.loaded) has arrived and is mounted, or could not be fetched. */
  readonly viewsLoaded: Promise<void>;
  destroy(): void;
}

export function mountSplineLab(root: HTMLElement, options: MountOptions): SplineLab {
  const { core } = options;
  const keeper = options.progress === undefined ? openProgressStorage() : options.progress;
  const recall = (setting: ExerciseSetting): KeptProgress | null => keeper?.recall(setting) ?? null;
  /** `state` with the kept progress of its exercise, where it is further on: the keeper's, or its assignment's copy. */
  const resumed = (state: EditorState): EditorState => {
    const kept = [state.exercise === null ? null : recall(state.exercise), currentItemKept(state)];
    return kept.reduce((next, progress) => (progress === null ? next : resumeProgress(next, progress)), state);
  };
  /** A new assignment (or a student named) on what is kept of each item, at the first item not done. */
  const recalled = (before: EditorState | null, state: EditorState): EditorState =>
    state.assignment === null || (before !== null && sameAssignment(before.assignment, state.assignment))
      ? state
      : openFirstUnfinished(recallAssignment(state, recall));
  // An exercise is started on the core's curve, which stays fixed while the exercise is open, and
  // on the progress kept for it; no update (undo and redo included) gives an attempt back.
  // Until the exercises' module has arrived (loadSecondModuleAfterFirstFrame) an exercise waits, unstarted.
  const startExercise = (state: EditorState): EditorState => {
    if (!core.secondModuleLoaded) return state;
    const started = withExerciseCurve(state, (spec) => core.anyExercise(spec));
    return started === state ? state : resumed(started);
  };
  const initial = withItemProgress(startExercise(recalled(null, options.state ?? DEFAULT_STATE)));
  const store = new Store(initial, (before, after) =>
    withItemProgress(
      startExercise(recalled(before, keepAssignmentProgress(before, keepProgress(before, keepExerciseCurve(before, after))))),
    ),
  );
  // Another tab's attempt at the same exercise (or another item of the assignment) moves this one on.
  const stopWatching = keeper?.watch?.(() => store.update((state) => resumed(recallAssignment(state, recall)), { history: false }));
  let solvedCurve = initial.curve;
  /** What the last solves were made from: the frame solves again only for what changes here. */
  let solved: SolveRequest | null = null;
  const curveSolver = core.solver();
  const comparedSolver = core.solver();
  let solution: HeldSolution = NO_CURVE;
  let error: SplineError | null = null;
  let compare: ComparedCurve | null = null;
  let hasValidCurve = false;
  let hover: Target | null = null;
  const bsplineSolver = new BSplineSolver(core);

  /** What `state` asks the frame to solve. */
  function requestOf(state: EditorState): SolveRequest {
    // An open exercise withholds the views that show the system (it holds the answers): none is computed.
    const withheld = exerciseWithholdsNumbers(state.exercise);
    const system = !withheld && views.some((view) => view.needsSystem?.(state) ?? false);
    return { curve: state.curve, compare: state.view.overlays.compare, system, withheld };
  }

  /**
   * The solves of one frame, for what `state` asks that the last solves did not give: its curve
   * when it is a new object, when a view now shows the system and it was not computed, or when it
   * was and an open exercise now withholds it (a system no longer shown stays: closing the matrix
   * panel costs no solve); the curve is kept as the last valid one if it cannot be solved. The
   * compared curve when the curve or compare's setting is new. Returns whether it solved.
   */
  function solveFrame(state: EditorState): boolean {
    const request = requestOf(state);
    const last = solved;
    const curveIsNew = last === null || last.curve !== request.curve;
    const solveCurve = curveIsNew || (request.system && !last.system) || (last.system && request.withheld);
    const solveCompare = curveIsNew || last.compare !== request.compare;
    if (!solveCurve && !solveCompare) return false;
    if (solveCurve) {
      try {
        solution = curveSolver.solve(toSplineInput(request.curve), { system: request.system });
        solvedCurve = request.curve;
        error = null;
        hasValidCurve = true;
      } catch (cause) {
        error = asSplineError(cause);
      }
    }
    if (solveCompare) compare = solveCompared(comparedSolver, request.curve, request.compare);
    solved = solveCurve || last === null ? request : { ...request, system: last.system };
    return true;
  }

  const frameOf = (state: EditorState): Frame => ({
    state,
    solution,
    solvedCurve,
    stale: error !== null,
    hasValidCurve,
    error,
    compare,
    hover,
    // Made again only for a new curve, or when the panel opens or its module arrives.
    bspline: bsplineSolver.solve(state, schedule),
  });
  let pending = 0;
  let markedFirstCurve = false;

  const context: ViewContext = {
    store,
    core,
    addresses: options.addresses ?? { page: document.baseURI, appDirectory: null },
    picture: pictureSlot(),
    playAudioTrace: actionSlot(),
    locked: options.locked ?? false,
    persistent: options.persistent ?? true,
    welcome: options.welcome ?? true,
    t: translatorFor(options.language ?? 'en'),
    myCurves: options.myCurves ?? null,
    curveDescriptionId: uniqueId('sl-curve-description'),
    setHover(target) {
      if (sameTarget(target, hover)) return;
      hover = target;
      schedule();
    },
    // The next frame asks every view's needsSystem again, and solves if the answer asks for the system.
    solveAgain: schedule,
    reportResult(result) {
      const setting = store.state.exercise;
      if (setting !== null) keeper?.keep(setting, result);
      options.onResult?.(result);
      root.dispatchEvent(new CustomEvent(RESULT_EVENT_TYPE, { detail: result, bubbles: true, composed: true }));
      const assignment = store.state.assignment;
      if (assignment === null) return;
      const scored = assignmentResult(assignment);
      options.onAssignment?.(scored);
      root.dispatchEvent(new CustomEvent(ASSIGNMENT_EVENT_TYPE, { detail: scored, bubbles: true, composed: true }));
    },
  };

  root.replaceChildren();
  root.lang = context.t.language;
  const regions = new Map<string, HTMLElement>();
  const slots = options.views.map(([slot]) => slot);
  const views: View[] = options.views.map(([slot, factory, region]) => {
    const element = document.createElement('div');
    element.dataset.slot = slot;
    regionElement(region).append(element);
    return factory(element, context);
  });
  solveFrame(initial);
  let frame = frameOf(initial);
  let timingListener: ((timing: FrameTiming) => void) | null = null;
  const presenting = presentation(root, store);

  function regionElement(region: string | undefined): HTMLElement {
    if (region === undefined) return root;
    let element = regions.get(region);
    if (element === undefined) {
      element = document.createElement('div');
      element.dataset.region = region;
      root.append(element);
      regions.set(region, element);
    }
    return element;
  }

  function schedule(): void {
    if (pending === 0) pending = requestAnimationFrame(flush);
  }

  function flush(): void {
    if (pending !== 0) cancelAnimationFrame(pending);
    pending = 0;
    const state = store.state;
    const timing = timingListener;
    let solveTime: number | null = null;
    const started = timing === null ? 0 : performance.now();
    if (solveFrame(state) && timing !== null) solveTime = performance.now() - started;
    frame = frameOf(state);
    if (timing === null) {
      for (const view of views) renderView(view, frame);
    } else {
      const viewTimes = views.map((view, i): readonly [string, number] => {
        const started = performance.now();
        renderView(view, frame);
        return [slots[i] ?? '', performance.now() - started];
      });
      timing({ solve: solveTime, views: viewTimes });
    }
    if (frame.hasValidCurve && !markedFirstCurve) {
      markedFirstCurve = true;
      performance.mark(FIRST_CURVE_MARK);
    }
    presenting.follow(frame.state.view.present);
    options.onFrame?.(frame);
  }

  /**
   * Renders `view`; one that reads the second module before it has arrived (or when it could not
   * be fetched) shows what it showed before, and the others render as usual: it renders again in
   * the frame after the module arrives.
   */
  function renderView(view: View, rendered: Frame): void {
    renderUnlessWaiting(() => view.render(rendered));
  }

  const unsubscribe = store.subscribe(schedule);
  let destroyed = false;
  flush();
  loadSecondModuleAfterFirstFrame();

  /**
   * Fetches the second module (the exercises and the readers below the first screen) once the
   * first frame is drawn (a first visit does not wait for it), then starts the exercise waiting in
   * the state, if any, and solves again so that every view reads the module; if it cannot be
   * fetched, a notice says what is missing, and the editor goes on without it.
   */
  function loadSecondModuleAfterFirstFrame(): void {
    if (core.secondModuleLoaded) return;
    // The frame after the first is painted: a task queued from an animation frame runs after its paint.
    requestAnimationFrame(() => setTimeout(fetchSecondModule));
  }

  function fetchSecondModule(): void {
    if (destroyed) return;
    core.loadSecondModule().then(
      () => {
        if (destroyed) return;
        // A new Solution: the views that redraw only for a new one read the module now.
        solved = null;
        store.update(startExercise, { history: false });
        schedule();
      },
      () => {
        if (!destroyed) showNotice(context.t, root, context.t('notice.secondModuleMissing'));
      },
    );
  }

  return {
    store,
    get frame() {
      return frame;
    },
    flush,
    observeTiming(listener) {
      timingListener = listener;
    },
    viewsLoaded: Promise.all(views.map((view) => view.loaded)).then(() => undefined),
    destroy() {
      destroyed = true;
      unsubscribe();
      stopWatching?.();
      if (pending !== 0) cancelAnimationFrame(pending);
      for (const view of views) view.destroy();
      curveSolver.release();
      comparedSolver.release();
      presenting.destroy();
      root.replaceChildren();
    },
  };
}

/** The picture the canvas view provides, for the views that export it. */
function pictureSlot(): Picture {
  let draw: ((pixelRatio: number | null) => HTMLCanvasElement) | null = null;
  return {
    provide(render) {
      draw = render;
    },
    render: (pixelRatio) => draw?.(pixelRatio) ?? null,
  };
}

/** An action a view provides for the others (see ActionSlot). */
function actionSlot(): ActionSlot {
  let action: (() => void) | null = null;
  return {
    provide(run) {
      action = run;
    },
    run() {
      action?.();
      return action !== null;
    },
  };
}

/** What one frame's solves are made from; a frame that asks what the last solves gave solves nothing. */
interface SolveRequest {
  readonly curve: CurveState;
  readonly compare: Overlays['compare'];
  /** Whether a view shows the system or the Thomas records (View.needsSystem). */
  readonly system: boolean;
  /** Whether an open exercise withholds the system (exerciseWithholdsNumbers). */
  readonly withheld: boolean;
}

/** The compared curve of `curve` with compare's setting `setting` (null when compare is off), or why it cannot be computed. */
function solveCompared(solver: Solver, curve: CurveState, setting: Overlays['compare']): ComparedCurve | null {
  const bspline = isBSplineCompare(setting);
  const other = comparedCurve(curve, setting);
  if (other === null && !bspline) {
    solver.release();
    return null;
  }
  try {
    const solution = other === null ? solver.bspline(toSplineInput(curve)) : solver.solve(toSplineInput(other), { system: false });
    return { solution, error: null };
  } catch (cause) {
    return { solution: null, error: asSplineError(cause) };
  }
}

function sameTarget(a: Target | null, b: Target | null): boolean {
  return a === b || (a !== null && b !== null && a.kind === b.kind && a.index === b.index);
}

/** Anything solve() throws that is not a SplineError is a bug: rethrow it. */
function asSplineError(cause: unknown): SplineError {
  if (cause instanceof SplineError) return cause;
  throw cause;
}
