/** The types of the stepper's model (see ./steps.ts): a sub-step's prose, formulas and values. */
import type { Target } from '../../view/frame';
import type { CurvePoint, Solution } from '../../core/types';
import type { EditorState } from '../../state/state';
import type { Formula } from '../../ui/tex';

/** ū of the evaluated point in stage 4 when the state names none: the middle of the interval. */
export const DEFAULT_UBAR = 0.5;

/** Inline math inside a paragraph (TeX from ./tex.ts). */
export interface InlineMath {
  readonly tex: string;
}

/** A paragraph of prose: text and inline math. */
export type Paragraph = readonly (string | InlineMath)[];

/** One display block: formulas aligned on their "=" signs, with an optional lead-in paragraph. */
export interface FormulaBlock {
  readonly caption?: Paragraph;
  readonly formulas: readonly Formula[];
}

/**
 * A number the step produced, as the core computed it. `key` names where it lives in the
 * Solution (e.g. "steps.pivot[2]", "slopes[1]", "coefficients[0].a2") so that a test can compare it.
 */
export interface StepValue {
  readonly key: string;
  /** The symbol, as TeX (e.g. "w_{2}"). */
  readonly label: string;
  /** One number, or x and y. */
  readonly values: readonly number[];
  /**
   * For each value, the size of the numbers it was computed from (formatComputed's scale), so
   * that it is rounded as the panels round it; absent: shown as computed.
   */
  readonly scales?: readonly number[];
}

/** The evaluation point of stage 4. */
export interface StepEvaluation {
  readonly interval: number;
  /** The index of the interval's end point (0 for the closing interval of a closed curve). */
  readonly next: number;
  readonly ubar: number;
  readonly point: CurvePoint;
}

export interface Step {
  /** What this sub-step does, e.g. "Forward elimination, row 2". */
  readonly title: string;
  readonly prose: readonly Paragraph[];
  readonly blocks: readonly FormulaBlock[];
  readonly values: readonly StepValue[];
  /** The knot (matrix row) or interval the step is about: highlighted everywhere. */
  readonly focus: Target | null;
  /** Stage 4 only: the point evaluated at ū. */
  readonly evaluation: StepEvaluation | null;
}

/** What a step is built from: the state the solution was solved from, and that solution. */
export interface StepInput {
  readonly state: EditorState;
  readonly solution: Solution;
  /** The core's evaluation of the solution (for stage 4). */
  readonly evaluate: (interval: number, ubar: number) => CurvePoint;
}

/** A position in the pipeline: stage 1..4 and the 0-based sub-step within it. */
export interface StepPosition {
  readonly stage: number;
  readonly index: number;
}

/** A block of formulas, with the paragraph that leads into it. */
export function block(formulas: readonly Formula[], caption?: Paragraph): FormulaBlock {
  return caption === undefined ? { formulas } : { caption, formulas };
}

/** Inline math. */
export function math(tex: string): InlineMath {
  return { tex };
}

