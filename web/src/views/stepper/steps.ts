/**
 * The stepper's model: the four stages of the course's pipeline ("inside the code GNURBS", MATH.md),
 * each cut into sub-steps, and the content of one sub-step built from the solved state. Only the
 * current sub-step is ever built, so a curve with 10,000 points costs no more than one with 5.
 */
import type { Solution } from '../../core/types';
import { PIPELINE_STEPS, type EditorState } from '../../state/state';
import type { Step, StepInput, StepPosition } from './step-types';
import { buildSetupStep, setupStepCount } from './stage-setup';
import { buildSlopeStep, slopeStepCount } from './stage-slopes';
import { buildDrawStep, drawStepCount, drawStepOf, intervalOfDrawStep, isEvaluationStep, ubarOf } from './stage-draw';

/** The names of the pipeline's stages 1..4, as in the course notes. */
export const STAGE_TITLES: readonly string[] = [
  'Instantiate the curve',
  'Set control points and u',
  'Compute the slopes',
  'Draw with interpolation',
];

/** How many sub-steps `stage` has for this state and solution (at least 1). */
export function stepCount(stage: number, input: Omit<StepInput, 'evaluate'>): number {
  switch (stage) {
    case 1:
    case 2:
      return setupStepCount(stage, input.solution);
    case 3:
      return slopeStepCount(input.solution);
    default:
      return drawStepCount(input.solution);
  }
}

/** `position` moved into range: stage in 1..4, index in 0..count-1. */
export function clampPosition(position: StepPosition, input: Omit<StepInput, 'evaluate'>): StepPosition {
  const stage = Math.min(PIPELINE_STEPS, Math.max(1, Math.round(position.stage) || 1));
  const last = stepCount(stage, input) - 1;
  const index = Math.min(last, Math.max(0, Math.round(position.index) || 0));
  return { stage, index };
}

/** The next position (into the next stage after a stage's last sub-step), or null at the end. */
export function nextPosition(position: StepPosition, input: Omit<StepInput, 'evaluate'>): StepPosition | null {
  if (position.index + 1 < stepCount(position.stage, input)) return { stage: position.stage, index: position.index + 1 };
  return position.stage < PIPELINE_STEPS ? { stage: position.stage + 1, index: 0 } : null;
}

/** The previous position (the previous stage's last sub-step before a stage's first), or null. */
export function previousPosition(position: StepPosition, input: Omit<StepInput, 'evaluate'>): StepPosition | null {
  if (position.index > 0) return { stage: position.stage, index: position.index - 1 };
  if (position.stage <= 1) return null;
  return { stage: position.stage - 1, index: stepCount(position.stage - 1, input) - 1 };
}

/** The content of the sub-step at `position` (which must be in range: see clampPosition). */
export function buildStep(position: StepPosition, input: StepInput): Step {
  switch (position.stage) {
    case 1:
    case 2:
      return buildSetupStep(position.stage, position.index, input);
    case 3:
      return buildSlopeStep(position.index, input);
    default:
      return buildDrawStep(position.index, input);
  }
}

/**
 * The stepper's position for `state`: state.step clamped to the steps this curve has; in stage 4
 * the selected interval (selected on the canvas or in a panel) is the one shown.
 */
export function currentPosition(state: EditorState, input: Omit<StepInput, 'evaluate'>): StepPosition {
  const position = clampPosition(state.step, input);
  const selected = state.selectedInterval;
  if (position.stage === PIPELINE_STEPS && selected !== null && selected < input.solution.intervalCount) return { stage: position.stage, index: drawStepOf(selected, position.index) };
  return position;
}

/**
 * The point the stepper evaluates now (stage 4, the sub-step with the ū slider), or null when the
 * stepper is closed or elsewhere. `solved` is the state `solution` was solved from.
 */
export function evaluationTarget(state: EditorState, solved: EditorState, solution: Solution): { readonly interval: number; readonly ubar: number } | null {
  if (!state.panels.includes('stepper')) return null;
  const position = currentPosition(state, { state: solved, solution });
  if (position.stage !== PIPELINE_STEPS || !isEvaluationStep(position.index)) return null;
  return { interval: intervalOfDrawStep(position.index), ubar: ubarOf(state.step) };
}
