/**
 * Stage 3 of the local methods (MATH.md, "Slopes"): one sub-step per knot, the slope formula with
 * its numbers put in. Every result shown is the core's number; the substitutions only put the
 * inputs in.
 */

import { isClosed, pointAt, secantSlope, slopeAt, spanAt } from '../../core/curve-parts';
import type { Vec2 } from '../../core/types';
import { type Formula, frac, texNumber, texOperand } from '../../ui/tex';
import { coordinateLines, indexLabel, knotSlopeStep, secantFormula } from './slope-parts';
import { math, type Paragraph, paragraph, type Step, type StepInput } from './step-types';

/** Finite differences at knot k: the plain average of v_{k-1} and v_k, one-sided at open ends. */
export function finiteDifferenceStep(k: number, input: StepInput): Step {
  const { curve, solution } = input;
  const n = solution.pointCount;
  const closed = isClosed(solution);
  const at = (j: number): string => indexLabel(j, n, closed);
  const p = (j: number): Vec2 => pointAt(curve.points, j);
  const h = (j: number): number => spanAt(solution, j);
  const slope = slopeAt(solution, k);
  let formula: Formula;
  let prose: Paragraph;
  if (closed || (k > 0 && k < n - 1)) {
    const symbols = (c: string): string =>
      `${frac(`${c}_{${at(k + 1)}} - ${c}_{${at(k)}}`, `2h_{${at(k)}}`)} + ${frac(`${c}_{${at(k)}} - ${c}_{${at(k - 1)}}`, `2h_{${at(k - 1)}}`)}`;
    formula = {
      lhs: `x'_{${k}}`,
      symbols: symbols('x'),
      lines: coordinateLines(
        (c) => `${c}'_{${k}}`,
        (_c, i) =>
          `${frac(`${texNumber(p(k + 1)[i])} - ${texOperand(p(k)[i])}`, `2\\cdot ${texOperand(h(k))}`)} + ${frac(`${texNumber(p(k)[i])} - ${texOperand(p(k - 1)[i])}`, `2\\cdot ${texOperand(h(k - 1))}`)}`,
        slope,
      ),
    };
    prose = paragraph(input.t, 'stepper.local.innerAverage', { before: math(`v_{${at(k - 1)}}`), after: math(`v_{${at(k)}}`) });
  } else {
    const [a, b] = k === 0 ? [0, 1] : [n - 2, n - 1];
    formula = {
      lhs: `x'_{${k}}`,
      symbols: frac(`x_{${b}} - x_{${a}}`, `h_{${a}}`),
      lines: coordinateLines(
        (c) => `${c}'_{${k}}`,
        (_c, i) => frac(`${texNumber(p(b)[i])} - ${texOperand(p(a)[i])}`, texNumber(h(a))),
        slope,
      ),
    };
    prose = paragraph(input.t, k === 0 ? 'stepper.local.firstOneSided' : 'stepper.local.lastOneSided', { secant: math(`v_{${a}}`) });
  }
  return knotSlopeStep(k, input, [prose], [], formula);
}

/** Cardinal at knot k: (1-c) times the Catmull-Rom tangent, the secants weighted by the opposite interval. */
export function cardinalStep(k: number, input: StepInput): Step {
  const { curve, solution } = input;
  const n = solution.pointCount;
  const closed = isClosed(solution);
  const at = (j: number): string => indexLabel(j, n, closed);
  const h = (j: number): number => spanAt(solution, j);
  const slope = slopeAt(solution, k);
  const scale = texOperand(1 - curve.tension);
  const secantOf = (j: number): Vec2 => secantSlope(curve.points, solution, j) ?? [Number.NaN, Number.NaN];
  const prose: Paragraph[] = [];
  let secants: Formula[];
  let formula: Formula;
  if (closed || (k > 0 && k < n - 1)) {
    secants = [secantFormula(k - 1, input), secantFormula(k, input)];
    const [before, after] = [secantOf(k - 1), secantOf(k)];
    formula = {
      lhs: `x'_{${k}}`,
      symbols: `(1-c)${frac(`h_{${at(k)}} v_{${at(k - 1)}} + h_{${at(k - 1)}} v_{${at(k)}}`, `h_{${at(k - 1)}} + h_{${at(k)}}`)}`,
      lines: coordinateLines(
        (c) => `${c}'_{${k}}`,
        (_c, i) =>
          `${scale}${frac(`${texOperand(h(k))}\\cdot ${texOperand(before[i])} + ${texOperand(h(k - 1))}\\cdot ${texOperand(after[i])}`, `${texNumber(h(k - 1))} + ${texOperand(h(k))}`)}`,
        slope,
      ),
    };
    prose.push(paragraph(input.t, 'stepper.local.innerWeighted', { scale: math('1 - c') }));
    if (curve.parametrization === 'uniform')
      prose.push(
        paragraph(input.t, 'stepper.local.uniformNotes', {
          unit: math('h = 1'),
          formula: math(`(1-c)\\,${frac(`x_{${at(k + 1)}} - x_{${at(k - 1)}}`, '2')}`),
        }),
      );
  } else {
    const j = k === 0 ? 0 : n - 2;
    secants = [secantFormula(j, input)];
    const secant = secantOf(j);
    formula = {
      lhs: `x'_{${k}}`,
      symbols: `(1-c)\\,v_{${j}}`,
      lines: coordinateLines(
        (c) => `${c}'_{${k}}`,
        (_c, i) => `${scale}\\cdot ${texOperand(secant[i])}`,
        slope,
      ),
    };
    prose.push(paragraph(input.t, k === 0 ? 'stepper.local.firstScaled' : 'stepper.local.lastScaled', { scale: math('1 - c') }));
  }
  return knotSlopeStep(k, input, prose, secants, formula);
}
