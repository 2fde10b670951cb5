/**
 * The types of the stepper's model (see ./steps.ts): a sub-step's prose, formulas and values, as
 * plain data (TeX strings and numbers) that the panel renders; nothing here needs the DOM.
 */
import type { BSplineCurve, DeBoorConstruction } from '../../core/bspline';
import type { CurvePoint, Vec2 } from '../../core/types';
import type { MessageKey, MessageValue, Translator } from '../../messages';
import type { Solved } from '../../state/derivation';
import type { Formula } from '../../ui/tex';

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
 * Where a value lives: a path into the Solution (e.g. "system.steps.pivot" is
 * solution.system.steps.pivot); "h" is knots[i + 1] - knots[i], "tension" the state's c and
 * "evaluate.value" the core's evaluate() at the step's interval and ū.
 */
export type ValueKey =
  | 'pointCount'
  | 'intervalCount'
  | 'tension'
  | 'knots'
  | 'h'
  | 'slopes'
  | 'incomingSlopes'
  | 'coefficients'
  | 'evaluate.value'
  | 'system.lower'
  | 'system.diagonal'
  | 'system.upper'
  | 'system.rhs'
  | 'system.steps.pivot'
  | 'system.steps.upperPrime'
  | 'system.steps.rhsPrime'
  | 'system.steps.solution'
  | 'system.steps.cyclic.gamma'
  | 'system.steps.cyclic.z'
  | 'system.steps.cyclic.factor'
  | 'system.steps.cyclic.solution'
  // The B-spline walk (./stage-bspline.ts): the B-spline core's numbers, not the Solution's.
  | 'bspline.knots'
  | 'bspline.basis'
  | 'bspline.weight'
  | 'bspline.start'
  | 'bspline.span'
  | 'bspline.alpha'
  | 'bspline.left'
  | 'bspline.right'
  | 'bspline.point'
  | 'bspline.pointWeight'
  | 'bspline.homogeneousValue'
  | 'bspline.weightValue'
  | 'bspline.value';

/**
 * A number the step shows, as the core computed it, with the part of the Solution it is (`key`,
 * and `index` into it where it is one of many) so that a test can compare it.
 */
export interface StepValue {
  readonly key: ValueKey;
  /** The knot, row or interval (absent for a single number such as γ). */
  readonly index?: number;
  /** Which of an interval's coefficients (key "coefficients" only). */
  readonly coefficient?: 'a0' | 'a1' | 'a2' | 'a3';
  /** The symbol, as TeX (e.g. "w_{2}"). */
  readonly label: string;
  /** One number, or x and y. */
  readonly value: number | Vec2;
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
  /** Stage 4 only: the point evaluated at ū. */
  readonly evaluation: StepEvaluation | null;
}

/**
 * What a step is built from: the curve the solution was solved from, that solution, and for
 * stage 4 the ū of the evaluated point (the current state's: ubarOf) and the core's evaluation.
 */
export interface StepInput extends Solved {
  /** The words of the app's language (the TeX of the formulas is the same in every language). */
  readonly t: Translator;
  readonly ubar: number;
  readonly evaluate: (interval: number, ubar: number) => CurvePoint;
  /** While the B-spline panel is in use: the B-spline the stepper walks instead (state/derivation.ts's Solved.deBoor). */
  readonly bspline?: BSplineWalk | null;
}

/** The B-spline the stepper walks: the frame's curve, the panel's u and de Boor's construction there, the selected point. */
export interface BSplineWalk {
  readonly curve: BSplineCurve;
  readonly parameter: number;
  readonly construction: DeBoorConstruction;
  readonly selected: number | null;
}

/** Where `value` lives, as one string (e.g. "system.steps.pivot[2]", "coefficients[0].a2"): the key the panel shows it under. */
export function valuePath(value: StepValue): string {
  const indexed = value.index === undefined ? value.key : `${value.key}[${value.index}]`;
  return value.coefficient === undefined ? indexed : `${indexed}.${value.coefficient}`;
}

/** The numbers of `value`: one, or x and y. */
export function numbersOf(value: StepValue): readonly number[] {
  return typeof value.value === 'number' ? [value.value] : value.value;
}

/** A block of formulas, with the paragraph that leads into it. */
export function block(formulas: readonly Formula[], caption?: Paragraph): FormulaBlock {
  return caption === undefined ? { formulas } : { caption, formulas };
}

/** Inline math. */
export function math(tex: string): InlineMath {
  return { tex };
}

/** Marks a math placeholder's place in a translated sentence (a private-use character, which no message contains). */
const MATH_MARK = '\uE000';
const MATH_PLACE = /\uE000(\d+)\uE000/;

/**
 * The paragraph of message `key`: its words in `t`'s language, with each placeholder whose value
 * is inline math (`math(...)`) set as math, and the others filled as the translator fills them.
 * E.g. paragraph(t, 'stepper.setup.finiteDifference', { slope: math("x'_i") }).
 */
export function paragraph(t: Translator, key: MessageKey, parts: Readonly<Record<string, InlineMath | MessageValue>> = {}): Paragraph {
  const maths: InlineMath[] = [];
  const params: Record<string, MessageValue> = {};
  for (const [name, part] of Object.entries(parts)) {
    if (typeof part === 'object' && 'tex' in part) {
      params[name] = `${MATH_MARK}${maths.length}${MATH_MARK}`;
      maths.push(part);
    } else params[name] = part;
  }
  return t(key, params)
    .split(MATH_PLACE)
    .map((piece, k) => (k % 2 === 0 ? piece : (maths[Number(piece)] ?? piece)))
    .filter((piece) => piece !== '');
}
