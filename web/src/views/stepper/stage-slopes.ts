/**
 * Stage 3 of the pipeline: compute the slopes (MATH.md, "Slopes"). The phases and how many
 * sub-steps each has are the state's (state/derivation.ts); here each phase has its builder:
 * - finite differences and cardinal: the slope at a knot (./slopes-local.ts);
 * - the C2 family: a row of the system, derived from its condition (./slopes-rows.ts), then the
 *   Thomas algorithm, forward elimination and back substitution (./slopes-thomas.ts); for a
 *   closed curve the Sherman-Morrison parts on top (./slopes-sherman-morrison.ts).
 */
import { type RowPhase, type SinglePhase, type SlopePhase, slopePhaseAt } from '../../state/derivation';
import { FAMILY_STEPS } from './slopes-family';
import { cardinalStep, finiteDifferenceStep } from './slopes-local';
import { systemRowStep } from './slopes-rows';
import { correctedSlopeStep, correctionVectorStep, factorStep, shermanMorrisonSetupStep } from './slopes-sherman-morrison';
import { backStep, forwardStep } from './slopes-thomas';
import type { Step, StepInput } from './step-types';
import { SystemReader } from './system-reader';

/** A phase's builder: of the sub-step about a row, or of its single sub-step. */
type PhaseBuilder<P extends SlopePhase> = P extends RowPhase
  ? (row: number, input: StepInput) => Step
  : P extends SinglePhase
    ? (input: StepInput) => Step
    : never;

/** The reader of the C2 family's system (stage 3 has phases of the system only when there is one). */
function reader(input: StepInput): SystemReader {
  const system = input.solution.system;
  if (system === null) throw new Error('the phases of the C2 family need its system');
  return new SystemReader(system, input);
}

/** Each phase of stage 3 and the builder of its sub-steps. */
const PHASE_BUILDERS: { readonly [P in SlopePhase]: PhaseBuilder<P> } = {
  'finite-difference': finiteDifferenceStep,
  cardinal: cardinalStep,
  ...FAMILY_STEPS,
  row: (i, input) => systemRowStep(i, reader(input)),
  'sherman-morrison': (input) => shermanMorrisonSetupStep(reader(input)),
  forward: (i, input) => forwardStep(i, reader(input)),
  back: (i, input) => backStep(i, reader(input)),
  'correction-vector': (input) => correctionVectorStep(reader(input)),
  factor: (input) => factorStep(reader(input)),
  'corrected-slope': (i, input) => correctedSlopeStep(i, reader(input)),
};

/** Stage 3's sub-step `index` (in range), built by its phase's builder. */
export function buildSlopeStep(index: number, input: StepInput): Step {
  const step = slopePhaseAt(index, input);
  return step.row === null ? PHASE_BUILDERS[step.phase](input) : PHASE_BUILDERS[step.phase](step.row, input);
}
