/**
 * The stepper's position in the derivation (state.view.step): the four stages of the course's pipeline
 * ("inside the code GNURBS", MATH.md), each cut into sub-steps, how many sub-steps each stage has
 * for a solved curve, moving between them, and the point stage 4 evaluates. Stepping is a
 * selection, not an edit: the state changes here (goToStep, stepForward, stepBack, setUbar) are
 * applied without an undo step. Both the stepper and the canvas's evaluation point read it.
 */
import { familyRow, LOCAL_PHASES, type LocalPhase } from '../core/methods';
import type { Solution } from '../core/types';
import { type CurveState, type EditorState, editView, PIPELINE_STEPS, type ViewState } from './state';

/** A solution and the curve it was solved from (the stepper's numbers come from these). */
export interface Solved {
  readonly curve: CurveState;
  readonly solution: Solution;
  /**
   * The B-spline the stepper walks instead while the B-spline panel is in use (issue 27): the four
   * stages are then its own (see DE_BOOR_PHASES); absent or null: the Hermite pipeline's.
   */
  readonly deBoor?: DeBoorShape | null;
}

/** What the B-spline walk's step counts depend on: the degree p. */
export interface DeBoorShape {
  readonly degree: number;
}

/**
 * The B-spline walk, one sub-step each but in stage 3: 1. the degree and the knot vector, with
 * the Cox–de Boor table of the selected point's N_{i,p}(u); 2. the control points, weights and
 * homogeneous points d_j^0 of u's span; 3. de Boor's algorithm: the span k, then each affine
 * combination d_j^r = (1 − α) d_{j−1}^{r−1} + α d_j^{r−1}, level by level (j increasing within
 * a level), then the result C(u) = d_k^p (for a rational curve, the division by its weight);
 * 4. the curve drawn, span by span.
 */
export type DeBoorPhase =
  | { readonly phase: 'span' }
  | { readonly phase: 'combination'; readonly level: number; readonly offset: number; readonly step: number }
  | { readonly phase: 'result' };

/** The number of affine combinations of de Boor's algorithm of degree p: p(p+1)/2. */
export function deBoorCombinations(degree: number): number {
  return (degree * (degree + 1)) / 2;
}

/**
 * Stage 3's sub-step of the combination at level r (1..p), the `offset`-th of its level (j = k − p
 * + r + offset); level p + 1 is the result's step (after the p(p+1)/2 combinations).
 */
export function deBoorStepIndex(degree: number, level: number, offset: number): number {
  let index = 1;
  for (let q = 1; q < level; q += 1) index += degree + 1 - q;
  return index + offset;
}

/** Stage 3's sub-step `index` of the B-spline walk of degree `degree`. */
export function deBoorPhaseAt(index: number, degree: number): DeBoorPhase {
  if (index <= 0) return { phase: 'span' };
  if (index > deBoorCombinations(degree)) return { phase: 'result' };
  let first = 1;
  for (let level = 1; level <= degree; level += 1) {
    const count = degree + 1 - level;
    if (index < first + count) return { phase: 'combination', level, offset: index - first, step: index - 1 };
    first += count;
  }
  return { phase: 'result' };
}

/** A position in the pipeline: stage 1..4 and the 0-based sub-step within it. */
export interface StepPosition {
  readonly stage: number;
  readonly index: number;
}

/** ū of the evaluated point in stage 4 when the state names none: the middle of the interval. */
export const DEFAULT_UBAR = 0.5;

/** The knot (matrix row) or interval a sub-step is about: selecting it highlights it everywhere. */
type Focus = { readonly kind: 'point'; readonly index: number } | { readonly kind: 'interval'; readonly index: number };

/**
 * The phases of stage 3 (computing the slopes), in order. Finite differences and cardinal: one
 * sub-step per knot. The C2 family: one per row of the system, then the Thomas algorithm (forward
 * elimination, back substitution); a closed curve adds the Sherman-Morrison parts (the setup
 * before the elimination; z, the factor and the corrected slopes after it).
 */
export type SlopePhase = RowPhase | SinglePhase;

/** The phases with one sub-step per row (knot) of the curve, each about its row: a local method's formula (the registry's stepper phase), or the system's. */
export type RowPhase = LocalPhase | 'row' | 'forward' | 'back' | 'corrected-slope';

/** The phases of a single sub-step, about no row. */
export type SinglePhase = 'sherman-morrison' | 'correction-vector' | 'factor';

/** Which curves a phase belongs to: those of one local method, the C2 family's, or the closed C2 curve's. */
type PhaseCurves = LocalPhase | 'system' | 'cyclic';

/** A phase, the curves it belongs to, and its sub-steps: one per row (knot), or a single one. */
type PhaseDeclaration =
  | {
      readonly phase: RowPhase;
      readonly curves: PhaseCurves;
      readonly perRow: true;
      /** Rows from the last to the first (back substitution runs upwards). */
      readonly upwards?: boolean;
    }
  | { readonly phase: SinglePhase; readonly curves: PhaseCurves; readonly perRow: false };

/** Stage 3's phases, in the order the stepper shows them. */
const SLOPE_PHASES: readonly PhaseDeclaration[] = [
  // Each local method's own phase, from the registry.
  ...LOCAL_PHASES.map((phase): PhaseDeclaration => ({ phase, curves: phase, perRow: true })),
  { phase: 'row', curves: 'system', perRow: true },
  { phase: 'sherman-morrison', curves: 'cyclic', perRow: false },
  { phase: 'forward', curves: 'system', perRow: true },
  { phase: 'back', curves: 'system', perRow: true, upwards: true },
  { phase: 'correction-vector', curves: 'cyclic', perRow: false },
  { phase: 'factor', curves: 'cyclic', perRow: false },
  { phase: 'corrected-slope', curves: 'cyclic', perRow: true },
];

/** Whether a phase of `curves` belongs to this solved curve. */
function phaseApplies(curves: PhaseCurves, { curve, solution }: Solved): boolean {
  const system = solution.system;
  switch (curves) {
    case 'system':
      return system !== null;
    case 'cyclic':
      return system?.cyclic === true;
    default:
      return system === null && familyRow(curve.family).stepperPhase === curves;
  }
}

/** How many sub-steps a phase has for a curve of n points. */
function phaseCount(declaration: PhaseDeclaration, n: number): number {
  return declaration.perRow ? n : 1;
}

/** A sub-step of stage 3: its phase, and the row (knot) it is about if the phase has one per row. */
export type SlopePhaseStep = { readonly phase: RowPhase; readonly row: number } | { readonly phase: SinglePhase; readonly row: null };

/** Stage 3's sub-step `index` as its phase and the row (knot) it is about. */
export function slopePhaseAt(index: number, solved: Solved): SlopePhaseStep {
  const n = solved.solution.pointCount;
  let start = 0;
  for (const declaration of SLOPE_PHASES) {
    if (!phaseApplies(declaration.curves, solved)) continue;
    const count = phaseCount(declaration, n);
    if (index < start + count) {
      if (!declaration.perRow) return { phase: declaration.phase, row: null };
      const offset = index - start;
      return { phase: declaration.phase, row: declaration.upwards === true ? n - 1 - offset : offset };
    }
    start += count;
  }
  throw new RangeError(`stage 3 has no sub-step ${index}`);
}

/** Stage 4's sub-steps per interval: its coefficients, then its point at ū. */
const PARTS_PER_INTERVAL = 2;
const EVALUATION_PART = 1;

/** The interval of stage 4's sub-step `index`. */
export function intervalOfDrawStep(index: number): number {
  return Math.floor(index / PARTS_PER_INTERVAL);
}

/** Whether stage 4's sub-step `index` is the evaluation at ū (not the coefficients). */
export function isEvaluationStep(index: number): boolean {
  return index % PARTS_PER_INTERVAL === EVALUATION_PART;
}

/** Stage 4's sub-step for `interval`, in the same part (coefficients or evaluation) as `index`. */
function drawStepOf(interval: number, index: number): number {
  return PARTS_PER_INTERVAL * interval + (index % PARTS_PER_INTERVAL);
}

/**
 * How many sub-steps `stage` has for this solved curve (at least 1): stage 1 one; stage 2 an
 * overview, then one per interval (its u_{i+1} and h_i); stage 3 its phases'; stage 4 two per
 * interval.
 */
export function stepCount(stage: number, solved: Solved): number {
  const { solution, deBoor } = solved;
  if (deBoor != null) return stage === 3 ? deBoorCombinations(deBoor.degree) + 2 : 1;
  switch (stage) {
    case 1:
      return 1;
    case 2:
      return 1 + solution.intervalCount;
    case 3:
      return SLOPE_PHASES.reduce(
        (sum, declaration) => sum + (phaseApplies(declaration.curves, solved) ? phaseCount(declaration, solution.pointCount) : 0),
        0,
      );
    default:
      return PARTS_PER_INTERVAL * solution.intervalCount;
  }
}

/** `position` moved into range: stage in 1..4, index in 0..count-1. */
export function clampPosition(position: StepPosition, solved: Solved): StepPosition {
  const stage = Math.min(PIPELINE_STEPS, Math.max(1, Math.round(position.stage) || 1));
  const last = stepCount(stage, solved) - 1;
  const index = Math.min(last, Math.max(0, Math.round(position.index) || 0));
  return { stage, index };
}

/** The next position (into the next stage after a stage's last sub-step), or null at the end. */
export function nextPosition(position: StepPosition, solved: Solved): StepPosition | null {
  if (position.index + 1 < stepCount(position.stage, solved)) return { stage: position.stage, index: position.index + 1 };
  return position.stage < PIPELINE_STEPS ? { stage: position.stage + 1, index: 0 } : null;
}

/** The previous position (the previous stage's last sub-step before a stage's first), or null. */
export function previousPosition(position: StepPosition, solved: Solved): StepPosition | null {
  if (position.index > 0) return { stage: position.stage, index: position.index - 1 };
  if (position.stage <= 1) return null;
  return { stage: position.stage - 1, index: stepCount(position.stage - 1, solved) - 1 };
}

/**
 * The stepper's position for `state`: state.view.step clamped to the steps the solved curve has; in
 * stage 4 the selected interval (selected on the canvas or in a panel) is the one shown.
 */
export function currentPosition(state: EditorState, solved: Solved): StepPosition {
  const position = clampPosition(state.view.step, solved);
  const selected = state.view.selectedInterval;
  if (solved.deBoor == null && position.stage === PIPELINE_STEPS && selected !== null && selected < solved.solution.intervalCount)
    return { stage: position.stage, index: drawStepOf(selected, position.index) };
  return position;
}

/** ū of the state's step, in [0, 1]. */
export function ubarOf(step: ViewState['step']): number {
  const ubar = step.ubar ?? DEFAULT_UBAR;
  return Number.isFinite(ubar) ? Math.min(1, Math.max(0, ubar)) : DEFAULT_UBAR;
}

/**
 * The point the stepper evaluates now (stage 4, the sub-step with the ū slider), or null when the
 * stepper is closed or elsewhere.
 */
export function evaluationTarget(state: EditorState, solved: Solved): { readonly interval: number; readonly ubar: number } | null {
  if (!state.view.panels.includes('stepper') || solved.deBoor != null) return null;
  const position = currentPosition(state, solved);
  if (position.stage !== PIPELINE_STEPS || !isEvaluationStep(position.index)) return null;
  return { interval: intervalOfDrawStep(position.index), ubar: ubarOf(state.view.step) };
}

/** What the sub-step at `position` (in range) is about: stage 2's knot steps and stage 4 an interval, stage 3's per-row phases a knot. */
function focusOf(position: StepPosition, solved: Solved): Focus | null {
  // The B-spline walk keeps the selection: the selected point's basis function is stage 1's.
  if (solved.deBoor != null) return null;
  switch (position.stage) {
    case 1:
      return null;
    case 2:
      return position.index === 0 ? null : { kind: 'interval', index: position.index - 1 };
    case 3: {
      const { row } = slopePhaseAt(position.index, solved);
      return row === null ? null : { kind: 'point', index: row };
    }
    default:
      return { kind: 'interval', index: intervalOfDrawStep(position.index) };
  }
}

/** The state at `position` (clamped to the solved curve's steps, ū kept), with what its sub-step is about selected. */
export function goToStep(state: EditorState, position: StepPosition, solved: Solved): EditorState {
  const target = clampPosition(position, solved);
  const focus = focusOf(target, solved);
  const { view } = state;
  return editView(state, {
    step: view.step.ubar === undefined ? target : { ...target, ubar: view.step.ubar },
    selectedPoint: focus?.kind === 'point' ? focus.index : view.selectedPoint,
    selectedInterval: focus?.kind === 'interval' ? focus.index : view.selectedInterval,
  });
}

/** The state one sub-step on (into the next stage after a stage's last), or unchanged at the end. */
export function stepForward(state: EditorState, solved: Solved): EditorState {
  const target = nextPosition(currentPosition(state, solved), solved);
  return target === null ? state : goToStep(state, target, solved);
}

/** The state one sub-step back (to the previous stage's last before a stage's first), or unchanged at the start. */
export function stepBack(state: EditorState, solved: Solved): EditorState {
  const target = previousPosition(currentPosition(state, solved), solved);
  return target === null ? state : goToStep(state, target, solved);
}

/** The state with stage 4's ū set to `ubar` (unchanged if it is not a finite number). */
export function setUbar(state: EditorState, ubar: number): EditorState {
  if (!Number.isFinite(ubar)) return state;
  return editView(state, { step: { ...state.view.step, ubar } });
}
