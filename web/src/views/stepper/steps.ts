/**
 * The stepper's model: the content of one sub-step of the pipeline, built from the solved state
 * (the position and how many sub-steps each stage has are state: state/derivation.ts). Only the
 * current sub-step is ever built, so a curve with 10,000 points costs no more than one with 5.
 */
import type { MessageKey } from '../../messages';
import type { StepPosition } from '../../state/derivation';
import { buildBSplineStep } from './stage-bspline';
import { buildDrawStep } from './stage-draw';
import { buildSetupStep } from './stage-setup';
import { buildSlopeStep } from './stage-slopes';
import type { Step, StepInput } from './step-types';

/** The names of the pipeline's stages 1..4, as in the course notes. */
export const STAGE_TITLES: readonly MessageKey[] = ['stepper.stage.1', 'stepper.stage.2', 'stepper.stage.3', 'stepper.stage.4'];

/** The names of the B-spline walk's stages 1..4 (./stage-bspline.ts). */
export const BSPLINE_STAGE_TITLES: readonly MessageKey[] = [
  'stepper.bspline.stage.1',
  'stepper.bspline.stage.2',
  'stepper.bspline.stage.3',
  'stepper.bspline.stage.4',
];

/** The content of the sub-step at `position` (which must be in range: see clampPosition). */
export function buildStep(position: StepPosition, input: StepInput): Step {
  const walk = input.bspline ?? null;
  if (walk !== null) return buildBSplineStep(position, input, walk);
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
