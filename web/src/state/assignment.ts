/**
 * An assignment in the editor's state: several exercises in an order, each with its weight, done
 * over several sittings. The item shown is the state's `exercise` (state/exercise.ts starts it,
 * grades it and withholds what shows its answer, as for one exercise); each item's progress is
 * kept under its own exercise key (state/progress.ts: local storage, or the LMS), and the
 * assignment holds a copy of every item's (`kept`), so that the list, the score and the summary
 * need no keeper. No state change gives an attempt back: the store's guard keeps the further on of
 * two copies (keepAssignmentProgress), as keepProgress does for the exercise.
 *
 * The score is the weighted fraction of the items answered right:
 *   score = Σ_i w_i · [item i right] / Σ_i w_i.
 * An item is done once it is right or its attempts are spent.
 */
import type { BSplineTarget } from '../core/bspline-exercise';
import type { ExerciseTarget } from '../core/exercise';
import { type AssignmentText, MAX_ASSIGNMENT_ITEMS, MAX_WEIGHT, perStudentSeed } from '../core/exercise-text';
import type { AssignmentState } from './assignment-setting';
import { workedStep } from './exercise';
import { type ExerciseSetting, type ExerciseState, isAhead, type KeptProgress, sameSetting } from './exercise-setting';
import type { EditorState } from './state';

export { perStudentSeed } from '../core/exercise-text';
export type { AssignmentItem, AssignmentState } from './assignment-setting';

/** Where an item stands. */
export type ItemStatus = 'not-started' | 'open' | 'right' | 'out-of-attempts';

/** What a course page receives after each graded attempt (the `spline-lab:assignment` event's detail): every item's result and the score. */
export interface AssignmentResult {
  readonly items: readonly AssignmentItemResult[];
  /** Items right or out of attempts. */
  readonly done: number;
  readonly correct: number;
  readonly total: number;
  /** The weighted fraction of the items right, from 0 to 1 (see the module's comment). */
  readonly score: number;
  /** The index of the item shown. */
  readonly current: number;
}

/** One item's result. */
export interface AssignmentItemResult {
  readonly exercise: ExerciseSetting['kind'];
  /** The seed the student's exercise is drawn from (their own for a per-student assignment). */
  readonly seed: number;
  readonly weight: number;
  readonly attemptsAllowed: number;
  readonly attempts: number;
  readonly correct: boolean;
  readonly status: ItemStatus;
  /** The last answer graded, or null. */
  readonly answer: readonly number[] | null;
}

/** The assignment of `text` for `student` (null: not known yet, or none needed), on its first item, nothing kept yet. */
export function assignmentOf(text: AssignmentText, student: string | null = null): AssignmentState {
  return {
    items: text.items,
    perStudent: text.perStudent,
    sharedCurve: text.sharedCurve,
    current: 0,
    student,
    kept: text.items.map(() => null),
  };
}

/**
 * The exercise of item `index` as the student gets it: its seed the student's own for a
 * per-student assignment; null beyond the items, or while a per-student assignment's student is
 * not known.
 */
export function itemSetting(assignment: AssignmentState, index: number): ExerciseSetting | null {
  const item = assignment.items[index];
  if (item === undefined) return null;
  if (assignment.perStudent && assignment.student === null) return null;
  const seed = assignment.perStudent ? perStudentSeed(item.seed, assignment.student ?? '') : item.seed;
  const setting: ExerciseSetting = { kind: item.kind, seed, attemptsAllowed: item.attemptsAllowed };
  const at = item.at ?? null;
  const targeted = at === null ? setting : { ...setting, at };
  return assignment.sharedCurve === null ? targeted : { ...targeted, sharedCurve: assignment.sharedCurve };
}

/** The exercise of the item shown, not started yet (the app starts it on the core's curve), or null. */
export function currentExercise(assignment: AssignmentState): ExerciseState | null {
  const setting = itemSetting(assignment, assignment.current);
  return setting === null ? null : { ...setting, progress: null };
}

/** Where an item stands, from what is kept of it and the attempts it allows. */
export function itemStatus(kept: KeptProgress | null, attemptsAllowed: number): ItemStatus {
  if (kept === null || kept.attempts === 0) return 'not-started';
  if (kept.correct) return 'right';
  return kept.attempts >= attemptsAllowed ? 'out-of-attempts' : 'open';
}

/** Whether an item is done: right, or its attempts spent. */
export function isDone(status: ItemStatus): boolean {
  return status === 'right' || status === 'out-of-attempts';
}

/** Each item's status, in order. */
export function itemStatuses(assignment: AssignmentState): ItemStatus[] {
  return assignment.items.map((item, i) => itemStatus(assignment.kept[i] ?? null, item.attemptsAllowed));
}

/** `state` showing item `index` (its exercise to be started); `state` itself for the item shown or one beyond the items. */
export function goToItem(state: EditorState, index: number): EditorState {
  const assignment = state.assignment;
  if (assignment === null || index === assignment.current || index < 0 || index >= assignment.items.length) return state;
  const moved = { ...assignment, current: index };
  return { ...state, assignment: moved, exercise: currentExercise(moved) };
}

/**
 * `state` with the per-student assignment's student named `name` (trimmed; an empty name changes
 * nothing, nor does a student already known): the student's own seeds, from the first item.
 */
export function setStudent(state: EditorState, name: string): EditorState {
  const assignment = state.assignment;
  const student = name.trim();
  if (assignment === null || !assignment.perStudent || assignment.student !== null || student === '') return state;
  const named = assignmentOf(assignment, student);
  return { ...state, assignment: named, exercise: currentExercise(named) };
}

/**
 * `state` showing item `index` with the stepper open at the worked step of its `target` on a curve
 * of `pointCount` points, a B-spline item's of `degree` (the summary's "Show the worked step"); `state` itself while that item
 * is not done (its exercise would withhold the stepper).
 */
export function showWorkedStep(
  state: EditorState,
  index: number,
  target: ExerciseTarget | BSplineTarget,
  pointCount: number,
  degree: number = state.curve.bspline.degree,
): EditorState {
  const assignment = state.assignment;
  const item = assignment?.items[index];
  if (assignment == null || item === undefined || !isDone(itemStatus(assignment.kept[index] ?? null, item.attemptsAllowed))) return state;
  const shown = goToItem(state, index);
  const { view } = shown;
  const panels = view.panels.includes('stepper') ? view.panels : [...view.panels, 'stepper' as const];
  return { ...shown, view: { ...view, panels, step: workedStep(target, pointCount, degree) } };
}

/** `kept`, or `other` where it is further on (null counts as nothing done). */
function furtherOf(kept: KeptProgress | null, other: KeptProgress | null): KeptProgress | null {
  if (other === null) return kept;
  if (kept === null) return other;
  return isAhead(other, kept) ? other : kept;
}

/** `state` with `kept` as the assignment's copies, or `state` itself when nothing changes. */
function withKept(state: EditorState, assignment: AssignmentState, kept: readonly (KeptProgress | null)[]): EditorState {
  return kept.every((progress, i) => progress === assignment.kept[i]) ? state : { ...state, assignment: { ...assignment, kept } };
}

/** `state` with every item's progress moved on to what `recall` finds kept for it (a reload, another tab, the LMS). */
export function recallAssignment(state: EditorState, recall: (setting: ExerciseSetting) => KeptProgress | null): EditorState {
  const assignment = state.assignment;
  if (assignment === null) return state;
  const kept = assignment.items.map((_, i) => {
    const setting = itemSetting(assignment, i);
    return furtherOf(assignment.kept[i] ?? null, setting === null ? null : recall(setting));
  });
  return withKept(state, assignment, kept);
}

/** `state` on its first item that is not done (the first item when all are): where a student who comes back goes on. */
export function openFirstUnfinished(state: EditorState): EditorState {
  const assignment = state.assignment;
  if (assignment === null) return state;
  const first = itemStatuses(assignment).findIndex((status) => !isDone(status));
  return goToItem(state, Math.max(first, 0));
}

/** What the assignment keeps of the item shown, or null (none shown, nothing kept). */
export function currentItemKept(state: EditorState): KeptProgress | null {
  const assignment = state.assignment;
  if (assignment === null || !sameSetting(state.exercise, itemSetting(assignment, assignment.current))) return null;
  return assignment.kept[assignment.current] ?? null;
}

/**
 * `state` with the progress of the item shown (its started exercise's) copied into the
 * assignment, where it is further on: a graded attempt appends its answer.
 */
export function withItemProgress(state: EditorState): EditorState {
  const { assignment, exercise } = state;
  const progress = exercise?.progress;
  if (assignment === null || progress == null || !sameSetting(exercise, itemSetting(assignment, assignment.current))) return state;
  const previous = assignment.kept[assignment.current] ?? null;
  if (previous !== null && !isAhead(progress, previous)) return state;
  if (previous === null && progress.attempts === 0) return state;
  const answers = previous?.answers ?? [];
  const answered = progress.answer !== null && progress.attempts > (previous?.attempts ?? 0);
  const item: KeptProgress = {
    attempts: progress.attempts,
    correct: progress.correct,
    answers: answered ? [...answers, progress.answer ?? []] : answers,
  };
  return withKept(
    state,
    assignment,
    assignment.kept.map((kept, i) => (i === assignment.current ? item : kept)),
  );
}

/** Whether `a` and `b` are the same assignment for the same student: the same items in the same order. */
export function sameAssignment(a: AssignmentState | null, b: AssignmentState | null): boolean {
  if (a === null || b === null || a.items.length !== b.items.length || a.perStudent !== b.perStudent || a.student !== b.student)
    return false;
  if (a.sharedCurve !== b.sharedCurve) return false;
  return a.items.every((item, i) => {
    const other = b.items[i];
    return other !== undefined && item.weight === other.weight && sameSetting(item, other);
  });
}

/**
 * The store's rule for an assignment's progress: `after`, but with each item's progress the further
 * on of `before`'s and `after`'s where both are the same assignment (an undo or redo, or a state
 * loaded by Back, never gives an attempt back).
 */
export function keepAssignmentProgress(before: EditorState, after: EditorState): EditorState {
  const kept = before.assignment;
  const asked = after.assignment;
  if (kept === null || asked === null || kept === asked || !sameAssignment(kept, asked)) return after;
  return withKept(
    after,
    asked,
    asked.kept.map((progress, i) => furtherOf(progress, kept.kept[i] ?? null)),
  );
}

/** The weighted fraction of the items right, from 0 to 1 (see the module's comment). */
export function assignmentScore(assignment: AssignmentState): number {
  const total = assignment.items.reduce((sum, item) => sum + item.weight, 0);
  const right = assignment.items.reduce((sum, item, i) => sum + (assignment.kept[i]?.correct === true ? item.weight : 0), 0);
  return total === 0 ? 0 : right / total;
}

/** What the course page is told of the assignment: every item's result and the score. */
export function assignmentResult(assignment: AssignmentState): AssignmentResult {
  const statuses = itemStatuses(assignment);
  const items = assignment.items.map((item, i): AssignmentItemResult => {
    const kept = assignment.kept[i] ?? null;
    const setting = itemSetting(assignment, i);
    return {
      exercise: item.kind,
      seed: setting?.seed ?? item.seed,
      weight: item.weight,
      attemptsAllowed: item.attemptsAllowed,
      attempts: kept?.attempts ?? 0,
      correct: kept?.correct ?? false,
      status: statuses[i] ?? 'not-started',
      answer: kept?.answers.at(-1) ?? null,
    };
  });
  return {
    items,
    done: statuses.filter(isDone).length,
    correct: statuses.filter((status) => status === 'right').length,
    total: items.length,
    score: assignmentScore(assignment),
    current: assignment.current,
  };
}

// The instructor's draft (the Share panel's "Make an assignment"): an assignment's text, changed
// one step at a time.

/** `draft` with `item` added last (weight 1); `draft` itself once it has MAX_ASSIGNMENT_ITEMS items. */
export function addItem(draft: AssignmentText, item: ExerciseSetting): AssignmentText {
  if (draft.items.length >= MAX_ASSIGNMENT_ITEMS) return draft;
  const { kind, seed, attemptsAllowed, at } = item;
  const added =
    at === undefined || at === null ? { kind, seed, attemptsAllowed, weight: 1 } : { kind, seed, attemptsAllowed, at, weight: 1 };
  return { ...draft, items: [...draft.items, added] };
}

/** `draft` with item `index` moved `step` places (-1 up, 1 down); `draft` itself at either end. */
export function moveItem(draft: AssignmentText, index: number, step: number): AssignmentText {
  const to = index + step;
  const item = draft.items[index];
  if (item === undefined || to < 0 || to >= draft.items.length) return draft;
  const items = draft.items.filter((_, i) => i !== index);
  items.splice(to, 0, item);
  return { ...draft, items };
}

/** `draft` without item `index`. */
export function removeItem(draft: AssignmentText, index: number): AssignmentText {
  return index < 0 || index >= draft.items.length ? draft : { ...draft, items: draft.items.filter((_, i) => i !== index) };
}

/** `draft` with item `index` weighing `weight` (a whole number from 1 to MAX_WEIGHT; another weight changes nothing). */
export function setWeight(draft: AssignmentText, index: number, weight: number): AssignmentText {
  if (!Number.isInteger(weight) || weight < 1 || weight > MAX_WEIGHT || draft.items[index] === undefined) return draft;
  return { ...draft, items: draft.items.map((item, i) => (i === index ? { ...item, weight } : item)) };
}

/** `draft` with its items on the shared curve of seed `curve` (null: each item on its own seed's curve). */
export function setSharedCurve(draft: AssignmentText, curve: number | null): AssignmentText {
  return draft.sharedCurve === curve ? draft : { ...draft, sharedCurve: curve };
}
