/**
 * What the step builders share: the two coordinates and a derivation line per coordinate, the
 * index labels of a closed curve, the slope value and the secant slope formula.
 */

import { isClosed, pointAt, secantSlope, slopeAt, spanAt, wrapIndex } from '../../core/curve-parts';
import type { Solution, Vec2 } from '../../core/types';
import { type DerivationLine, type Formula, frac, texNumber, texPair } from '../../ui/tex';
import { block, type Paragraph, type Step, type StepInput, type StepValue } from './step-types';

/** The two coordinates every formula acts on separately. */
export const COORDINATES = [
  ['x', 0],
  ['y', 1],
] as const;

export type Coordinate = (typeof COORDINATES)[number][0];

/** A derivation line per coordinate: `substitute` puts coordinate c's numbers in, `results` are the core's. */
export function coordinateLines(
  lhs: (c: Coordinate) => string,
  substitute: ((c: Coordinate, k: 0 | 1) => string) | null,
  results: Vec2,
): DerivationLine[] {
  return COORDINATES.map(([c, k]) => ({
    label: c,
    lhs: lhs(c),
    ...(substitute === null ? {} : { substituted: substitute(c, k) }),
    result: texNumber(results[k]),
  }));
}

/** Index labels of a curve: wrapped modulo n on a closed curve (P_{-1} is P_{n-1}). */
export function indexLabel(index: number, n: number, closed: boolean): string {
  return String(closed ? wrapIndex(index, n) : index);
}

/** m_knot, rounded with the scale the points panel gives it: the larger of |x′| and |y′|. */
/**
 * Stage 3's sub-step at knot k of a method whose slope is a formula of the secants: the secants it
 * takes (if shown), then the formula with the student's numbers; the value shown is the core's m_k.
 */
export function knotSlopeStep(k: number, input: StepInput, prose: Paragraph[], secants: Formula[], formula: Formula): Step {
  return {
    title: input.t('stepper.local.title', { knot: k }),
    prose,
    blocks: secants.length === 0 ? [block([formula])] : [block(secants), block([formula])],
    values: [slopeValue(input.solution, k)],
    evaluation: null,
  };
}

export function slopeValue(solution: Solution, knot: number): StepValue {
  const slope = slopeAt(solution, knot);
  const scale = Math.max(Math.abs(slope[0]), Math.abs(slope[1]));
  return { key: 'slopes', index: knot, label: `m_{${knot}}`, value: slope, scales: [scale, scale] };
}

/** v_j = (P_{j+1} - P_j)/h_j in symbols and with numbers (an input of the cardinal formula). */
export function secantFormula(j: number, { curve, solution }: StepInput): Formula {
  const n = solution.pointCount;
  const closed = isClosed(solution);
  const at = (i: number): string => indexLabel(i, n, closed);
  const secant = secantSlope(curve.points, solution, j) ?? [Number.NaN, Number.NaN];
  return {
    lhs: `v_{${at(j)}}`,
    symbols: frac(`P_{${at(j + 1)}} - P_{${at(j)}}`, `h_{${at(j)}}`),
    lines: [
      {
        substituted: frac(
          `${texPair(pointAt(curve.points, j + 1))} - ${texPair(pointAt(curve.points, j))}`,
          texNumber(spanAt(solution, j)),
        ),
        result: texPair(secant),
      },
    ],
  };
}
