/**
 * An exercise in the editor's state: which one (kind and seed, as the core draws it), how many
 * attempts the student has, and how far they got. The state changes of an exercise are here:
 * starting it on the core's curve, recording a graded answer, showing the hint; and the rule that
 * keeps the curve as the core drew it while the exercise is open (keepExerciseCurve), since the
 * core grades the answer against that curve.
 *
 * An exercise is open until the answer is right or the attempts are used up. While it is open the
 * panels and overlays that would show the answer are withheld (views ask exerciseWithholdsNumbers);
 * when it closes without a right answer, the stepper opens at the worked step of the target.
 *
 * Kinds 5 and 6 (core/curve-exercise.ts) differ: "which one made this curve" also hides the
 * curve's settings (exerciseHidesSettings: the method menus, the tension, the end slopes' handles,
 * the description's method), and when it closes without a right pick the canvas compares the last
 * pick with the curve; "make it so" withholds nothing and lets the student change the one setting
 * its goal needs (the points, moved but not added or deleted, or the tension: editableSetting).
 */
import type { BSplineExercise, BSplineTarget } from '../core/bspline-exercise';
import type { AnyExercise, CurveChoice, EditableSetting } from '../core/curve-exercise';
import { SplineError } from '../core/error';
import type { CurveSlipCode, ExerciseGrade, ExerciseTarget, SlipCode } from '../core/exercise';
import { familyOfMethod } from '../core/methods';
import { type Message, message } from '../messages';
import { deBoorStepIndex, type StepPosition } from './derivation';
import { type ExerciseProgress, type ExerciseSetting, type ExerciseState, sameSetting } from './exercise-setting';
import { type CurveState, DEFAULT_CURVE, DEFAULT_VIEW, type EditorState, type PanelName, sameOr } from './state';

export type { ExerciseProgress, ExerciseSetting, ExerciseState } from './exercise-setting';

/** What a course page receives after each graded attempt (the `spline-lab:result` event's detail). */
export interface ExerciseResult {
  /** The kind of exercise. */
  readonly exercise: ExerciseSetting['kind'];
  readonly seed: number;
  readonly correct: boolean;
  readonly attempts: number;
  /**
   * The numbers the student gave in this attempt; for kind 5 the index of the pick, for kind 6
   * the tension set (a tension goal) or the points moved, interleaved.
   */
  readonly answer: readonly number[];
  /** The slip the answer shows (its code), or null (always null for kind 6, whose sentence says how far off it is). */
  readonly diagnosis: SlipCode | CurveSlipCode | null;
}

const NO_PROGRESS: ExerciseProgress = { attempts: 0, correct: false, answer: null, grade: null, hintShown: false, editable: null };

/** Whether the exercise (if any) is still to be answered: not right yet and attempts left. */
export function exerciseIsOpen(exercise: ExerciseState | null): boolean {
  if (exercise === null) return false;
  const progress = exercise.progress ?? NO_PROGRESS;
  return !progress.correct && progress.attempts < exercise.attemptsAllowed;
}

/** Whether an open exercise withholds the panels, overlays and exports that show the curve's numbers (every kind but "make it so"). */
export function exerciseWithholdsNumbers(exercise: ExerciseState | null): boolean {
  return exerciseIsOpen(exercise) && exercise?.kind !== 'make-it-so';
}

/** Whether an open exercise hides the curve's settings themselves ("which one made this curve"). */
export function exerciseHidesSettings(exercise: ExerciseState | null): boolean {
  return exerciseIsOpen(exercise) && exercise?.kind === 'which-curve';
}

/** What the student may change of the curve while the exercise is open ("make it so"), or null. */
export function editableSetting(exercise: ExerciseState | null): EditableSetting | null {
  return exerciseIsOpen(exercise) ? (exercise?.progress?.editable ?? null) : null;
}

/**
 * Why an open exercise refuses a move of the points, as the sentence the field or the canvas where
 * the student tried shows; null where the points may move (no exercise open, or a "make it so"
 * that asks for them). Nothing is refused silently.
 */
export function pointsFixedReason(exercise: ExerciseState | null): Message | null {
  if (!exerciseIsOpen(exercise) || editableSetting(exercise) === 'points') return null;
  return message(editableSetting(exercise) === 'tension' ? 'exercise.fixedPoints.tension' : 'exercise.fixedPoints.other');
}

/**
 * Why an open exercise refuses a point added or deleted: it is graded on these points, and "make it
 * so" moves them but keeps their number (keepExerciseCurve). pointsFixedReason's sentence where the
 * points are fixed, else the count's; null with no exercise open.
 */
export function pointCountFixedReason(exercise: ExerciseState | null): Message | null {
  if (!exerciseIsOpen(exercise)) return null;
  return pointsFixedReason(exercise) ?? message('exercise.fixedPointCount');
}

/** `state` with `setting` as its exercise, not started yet (the app starts it on the core's curve). */
export function setExercise(state: EditorState, setting: ExerciseSetting | null): EditorState {
  return { ...state, exercise: setting === null ? null : { ...setting, progress: null } };
}

/**
 * `state` with the curve of the core's `exercise` (points and every setting), its overlays off,
 * the target's knot or interval selected (kinds 1 to 4), and the attempts counted from zero. A
 * B-spline exercise puts its control points on the canvas as the points, its degree, knots and
 * weights in the B-spline settings, opens the B-spline panel (which the exercise withholds while
 * it is open: the canvas draws the curve) at the exercise's u, and selects the point asked about.
 */
export function startExercise(state: EditorState, exercise: AnyExercise): EditorState {
  const setting = state.exercise;
  if (setting === null) return state;
  if ('bspline' in exercise) return startBSplineExercise(state, setting, exercise);
  const { curve } = exercise;
  const pointCount = curve.points.length;
  const knotCount = curve.closed ? pointCount + 1 : pointCount;
  const target = 'target' in exercise ? exercise.target : null;
  const selectedPoint = target === null || target.type === 'coefficient' || targetIndex(target) >= pointCount ? null : targetIndex(target);
  return {
    // An assignment stays as it is: this is its item shown.
    assignment: state.assignment,
    curve: {
      points: curve.points,
      closed: curve.closed ?? false,
      ...familyOfMethod(curve.method ?? 'natural', state.curve.end),
      tension: curve.tension ?? state.curve.tension,
      endSlopes: curve.endSlopes ?? state.curve.endSlopes,
      parametrization: curve.parametrization ?? 'uniform',
      alpha: curve.alpha ?? state.curve.alpha,
      knots: curve.knots === undefined ? Array.from({ length: knotCount }, (_, i) => i) : Array.from(curve.knots),
      // The core's exercise curves are parametric, with one slope per knot.
      mode: DEFAULT_CURVE.mode,
      continuity: DEFAULT_CURVE.continuity,
      bias: DEFAULT_CURVE.bias,
      knotShapes: DEFAULT_CURVE.knotShapes,
      bspline: DEFAULT_CURVE.bspline,
    },
    view: {
      ...state.view,
      selectedPoint,
      selectedInterval: target?.type === 'coefficient' ? target.interval : null,
      overlays: DEFAULT_VIEW.overlays,
    },
    exercise: { ...setting, progress: { ...NO_PROGRESS, editable: exercise.kind === 'make-it-so' ? exercise.editable : null } },
  };
}

function startBSplineExercise(state: EditorState, setting: ExerciseState, exercise: BSplineExercise): EditorState {
  const { degree, knots, control, weights } = exercise.bspline;
  const [start = 0, end = 1] = [knots[degree], knots[control.length]];
  const { target } = exercise;
  const panels: readonly PanelName[] = state.view.panels.includes('bspline') ? state.view.panels : [...state.view.panels, 'bspline'];
  return {
    assignment: state.assignment,
    curve: {
      ...DEFAULT_CURVE,
      points: control,
      knots: control.map((_, i) => i),
      bspline: { ...DEFAULT_CURVE.bspline, degree, kind: 'custom', knots: [...knots], weights: [...weights] },
    },
    view: {
      ...state.view,
      panels,
      bsplineAt: end > start ? (exercise.parameter - start) / (end - start) : 0,
      selectedPoint: target.type === 'de-boor-step' ? null : target.index,
      selectedInterval: null,
      overlays: DEFAULT_VIEW.overlays,
    },
    exercise: { ...setting, progress: { ...NO_PROGRESS, editable: null } },
  };
}

/**
 * `state` with its exercise started by `exerciseOf` if it is not started yet; otherwise `state`
 * itself. A target the seed's curve does not have (a link edited by hand: the Share panel and the
 * CLI refuse one with the core's sentence) gives way to the seed's own.
 */
export function withExerciseCurve(state: EditorState, exerciseOf: (setting: ExerciseSetting) => AnyExercise): EditorState {
  const exercise = state.exercise;
  if (exercise === null || exercise.progress !== null) return state;
  try {
    return startExercise(state, exerciseOf(exercise));
  } catch (cause) {
    if (!(cause instanceof SplineError) || cause.code !== 'target-out-of-range' || exercise.at == null) throw cause;
    const seedsOwn = { ...exercise, at: null };
    return startExercise({ ...state, exercise: seedsOwn }, exerciseOf(seedsOwn));
  }
}

/**
 * `state` after the student answered `answer` (the numbers read) and the core graded it `grade`:
 * an answer that could not be read only shows its sentence; a graded one counts as an attempt.
 * When the exercise closes without a right answer, the stepper opens at the worked step of
 * `target` (none for kinds 5 and 6, whose answer is a curve: see recordPick).
 */
export function recordAnswer(
  state: EditorState,
  grade: ExerciseGrade,
  answer: readonly number[] | null,
  target: ExerciseTarget | BSplineTarget | null,
): EditorState {
  const exercise = state.exercise;
  if (exercise === null || !exerciseIsOpen(exercise)) return state;
  const progress = exercise.progress ?? NO_PROGRESS;
  if (!grade.attempted) return withProgress(state, exercise, { ...progress, grade, hintShown: false });
  const next: ExerciseProgress = { ...progress, attempts: progress.attempts + 1, correct: grade.correct, answer, grade, hintShown: false };
  const answered = withProgress(state, exercise, next);
  if (next.correct || next.attempts < exercise.attemptsAllowed || target === null) return answered;
  const { view } = answered;
  const panels: readonly PanelName[] = view.panels.includes('stepper') ? view.panels : [...view.panels, 'stepper'];
  return { ...answered, view: { ...view, panels, step: workedStep(target, state.curve.points.length, state.curve.bspline.degree) } };
}

/**
 * `state` after the student picked choice `choice` (`picked`, or null for no pick) of a "which one
 * made this curve" exercise and the core graded it `grade`. When the exercise closes without a
 * right pick, the canvas compares the last pick with the curve, where compare can draw it (another
 * method, end condition or parametrization; a tension differs only in words).
 */
export function recordPick(state: EditorState, grade: ExerciseGrade, choice: number | null, picked: CurveChoice | null): EditorState {
  const answered = recordAnswer(state, grade, choice === null ? null : [choice], null);
  if (picked === null || exerciseIsOpen(answered.exercise) || answered.exercise?.progress?.correct !== false) return answered;
  const { curve, view } = answered;
  const compare = { ...familyOfMethod(picked.method, curve.end), parametrization: picked.parametrization };
  const same = compare.family === curve.family && compare.end === curve.end && compare.parametrization === curve.parametrization;
  return same ? answered : { ...answered, view: { ...view, overlays: { ...view.overlays, compare } } };
}

/** `state` with the hint of the last grade shown (nothing changes before a wrong answer). */
export function showHint(state: EditorState): EditorState {
  const exercise = state.exercise;
  const progress = exercise?.progress;
  if (exercise === null || progress === null || progress === undefined || progress.grade?.hint == null || progress.hintShown) return state;
  return withProgress(state, exercise, { ...progress, hintShown: true });
}

/** What the course page is told of the last graded attempt; null before one. */
export function exerciseResult(exercise: ExerciseState | null): ExerciseResult | null {
  const progress = exercise?.progress;
  if (exercise === null || progress === null || progress === undefined || progress.answer === null) return null;
  return {
    exercise: exercise.kind,
    seed: exercise.seed,
    correct: progress.correct,
    attempts: progress.attempts,
    answer: progress.answer,
    diagnosis: progress.grade?.slip?.code ?? null,
  };
}

/**
 * The state change allowed while an exercise is open: `after` with the curve and the overlays of
 * `before`, so that the curve stays the core's, but for the setting a "make it so" exercise lets
 * the student change (the tension, or the points moved: as many as before); `before` itself when
 * nothing else changed (no undo step), and `after` when no exercise is open or `after` closes it.
 */
export function keepExerciseCurve(before: EditorState, after: EditorState): EditorState {
  const exercise = before.exercise;
  if (exercise === null || exercise.progress === null || !exerciseIsOpen(exercise) || after.exercise?.progress == null) return after;
  // Another exercise (an undo past an attribute that changed it) brings its own curve.
  if (!sameSetting(exercise, after.exercise)) return after;
  // The answer that closes the exercise may show its worked step on the curve (compare a pick).
  if (!exerciseIsOpen(after.exercise)) return after;
  const curve = allowedCurve(before.curve, after.curve, editableSetting(exercise));
  const { overlays } = before.view;
  const view = after.view.overlays === overlays ? after.view : { ...after.view, overlays };
  if (curve === after.curve && view === after.view) return after;
  return sameOr(before, { ...after, curve, view: sameOr(before.view, view) });
}

/**
 * `after` when it changes at most the setting `editable` names (the points: moved, as many as
 * before); otherwise `before` with only that setting taken from `after`.
 */
function allowedCurve(before: CurveState, after: CurveState, editable: EditableSetting | null): CurveState {
  if (after === before) return after;
  const free = editable === 'points' && after.points.length !== before.points.length ? null : editable;
  const fixedChanged = (Object.keys(after) as (keyof CurveState)[]).some((field) => field !== free && after[field] !== before[field]);
  if (!fixedChanged) return after;
  return free === null || after[free] === before[free] ? before : { ...before, [free]: after[free] };
}

/**
 * The stepper's sub-step that works out `target` on a curve of `pointCount` points (state/derivation.ts's
 * order): a knot u_i is stage 2's step i (from u_{i-1}), a slope or a row of the system stage 3's
 * step i, a Thomas value of the forward sweep the step n + i after the n rows, one of the back
 * substitution the step 2n + (n - 1 - i) (it runs upwards), a coefficient stage 4's step 2i. The
 * B-spline targets are the de Boor walk's (a B-spline of degree `degree`): a basis value its stage 1
 * (the Cox–de Boor table of the selected point's N_{i,p}), a de Boor step its combination in
 * stage 3, a weight's effect stage 3's last step (the division by the weight).
 */
export function workedStep(target: ExerciseTarget | BSplineTarget, pointCount: number, degree: number): StepPosition {
  const n = pointCount;
  switch (target.type) {
    case 'basis-value':
      return { stage: 1, index: 0 };
    case 'de-boor-step':
      return { stage: 3, index: deBoorStepIndex(degree, target.level, target.index - target.span + degree - target.level) };
    case 'weight-effect':
      return { stage: 3, index: deBoorStepIndex(degree, degree + 1, 0) };
    case 'knot':
      return { stage: 2, index: Math.max(target.index, 1) };
    case 'slope':
      return { stage: 3, index: target.knot };
    case 'system-row':
      return { stage: 3, index: target.row };
    case 'thomas-step':
      return { stage: 3, index: target.quantity === 'solution' ? 2 * n + (n - 1 - target.row) : n + target.row };
    case 'coefficient':
      return { stage: 4, index: 2 * target.interval };
  }
}

/** The knot or row a target is about (the interval of a coefficient). */
export function targetIndex(target: ExerciseTarget): number {
  switch (target.type) {
    case 'coefficient':
      return target.interval;
    case 'slope':
      return target.knot;
    case 'knot':
      return target.index;
    case 'system-row':
    case 'thomas-step':
      return target.row;
  }
}

function withProgress(state: EditorState, exercise: ExerciseState, progress: ExerciseProgress): EditorState {
  return { ...state, exercise: { ...exercise, progress } };
}
