/**
 * Stage 4 of the pipeline: draw with interpolation (MATH.md, "One interval: the cubic Hermite
 * form"). Two sub-steps per interval: a0..a3 from the Hermite formulas with the numbers put in;
 * then the point at ū, as the sum of the contributions of P_i, h_i m_i, P_{i+1} and h_i m_{i+1}
 * weighted by the Hermite basis functions, as the polynomial in ū, and as the Bézier form
 * (1-ū)³ B0 + 3(1-ū)²ū B1 + 3(1-ū)ū² B2 + ū³ B3 of the same cubic, whose de Casteljau construction
 * the Forms panel draws.
 */

import { coefficientScales, pointAt, slopeAt, spanAt, wrapIndex } from '../../core/curve-parts';
import { bezierOf, coefficientsOf } from '../../core/layout';
import type { Vec2 } from '../../core/types';
import { intervalOfDrawStep, isEvaluationStep } from '../../state/derivation';
import { type Formula, subscriptDigits, texNumber, texOperand } from '../../ui/tex';
import { COORDINATES } from './slope-parts';
import { block, math, paragraph, type Step, type StepInput, type StepValue } from './step-types';

export interface HermiteBasisFunction {
  /** "00", "10", "01" or "11". */
  readonly subscript: string;
  /** The polynomial in ū, as TeX. */
  readonly tex: string;
  /** What it weighs on interval i (from P_i to P_j), as TeX. */
  readonly weighs: (i: number, j: number) => string;
  readonly at: (ubar: number) => number;
}

/** The cubic Hermite basis on [0, 1]: h00, h10, h01, h11 (weights of P_i, h m_i, P_{i+1}, h m_{i+1}). */
export const HERMITE_BASIS: readonly HermiteBasisFunction[] = [
  { subscript: '00', tex: '2\\bar u^3 - 3\\bar u^2 + 1', weighs: (i) => `P_{${i}}`, at: (t) => 2 * t ** 3 - 3 * t ** 2 + 1 },
  { subscript: '10', tex: '\\bar u^3 - 2\\bar u^2 + \\bar u', weighs: (i) => `h_{${i}} m_{${i}}`, at: (t) => t ** 3 - 2 * t ** 2 + t },
  { subscript: '01', tex: '-2\\bar u^3 + 3\\bar u^2', weighs: (_i, j) => `P_{${j}}`, at: (t) => -2 * t ** 3 + 3 * t ** 2 },
  { subscript: '11', tex: '\\bar u^3 - \\bar u^2', weighs: (i, j) => `h_{${i}} m_{${j}}`, at: (t) => t ** 3 - t ** 2 },
];

/** The numbers of one interval, as the core computed them (points, slopes, h, coefficients). */
function intervalParts(interval: number, { curve, solution }: StepInput) {
  const j = wrapIndex(interval + 1, solution.pointCount);
  return {
    i: interval,
    j,
    h: spanAt(solution, interval),
    start: pointAt(curve.points, interval),
    end: pointAt(curve.points, j),
    slopeStart: slopeAt(solution, interval),
    slopeEnd: slopeAt(solution, j),
    coefficients: coefficientsOf(solution, interval),
  };
}

/** Stage 4's sub-step `index`: the coefficients of its interval, or the point at ū on it. */
export function buildDrawStep(index: number, input: StepInput): Step {
  const interval = intervalOfDrawStep(index);
  return isEvaluationStep(index) ? evaluationStep(interval, input) : coefficientStep(interval, input);
}

function coefficientValues(i: number, coefficients: ReturnType<typeof coefficientsOf>): StepValue[] {
  const scales = coefficientScales(coefficients);
  return (['a0', 'a1', 'a2', 'a3'] as const).map((name, k) => ({
    key: 'coefficients',
    index: i,
    coefficient: name,
    label: `a_{[${i}]${k}}`,
    value: coefficients[name],
    scales,
  }));
}

/** Interval i's a0..a3 for x and for y, from the Hermite formulas. */
function coefficientStep(interval: number, input: StepInput): Step {
  const { i, j, h, start, end, slopeStart, slopeEnd, coefficients } = intervalParts(interval, input);
  const { a0, a1, a2, a3 } = coefficients;
  const scales = coefficientScales(coefficients);
  const coordinate = (c: 'x' | 'y', k: 0 | 1): Formula[] => [
    { lhs: `a_{[${i}]0}^{${c}}`, symbols: `${c}_{${i}}`, lines: [{ result: texNumber(a0[k], scales[k]) }] },
    {
      lhs: `a_{[${i}]1}^{${c}}`,
      symbols: `${c}'_{${i}} h_{${i}}`,
      lines: [{ substituted: `${texOperand(slopeStart[k])}\\cdot ${texOperand(h)}`, result: texNumber(a1[k], scales[k]) }],
    },
    {
      lhs: `a_{[${i}]2}^{${c}}`,
      symbols: `3(${c}_{${j}} - ${c}_{${i}}) - 2${c}'_{${i}} h_{${i}} - ${c}'_{${j}} h_{${i}}`,
      lines: [
        {
          substituted: `3(${texNumber(end[k])} - ${texOperand(start[k])}) - 2\\cdot ${texOperand(slopeStart[k])}\\cdot ${texOperand(h)} - ${texOperand(slopeEnd[k])}\\cdot ${texOperand(h)}`,
          result: texNumber(a2[k], scales[k]),
        },
      ],
    },
    {
      lhs: `a_{[${i}]3}^{${c}}`,
      symbols: `2(${c}_{${i}} - ${c}_{${j}}) + ${c}'_{${i}} h_{${i}} + ${c}'_{${j}} h_{${i}}`,
      lines: [
        {
          substituted: `2(${texNumber(start[k])} - ${texOperand(end[k])}) + ${texOperand(slopeStart[k])}\\cdot ${texOperand(h)} + ${texOperand(slopeEnd[k])}\\cdot ${texOperand(h)}`,
          result: texNumber(a3[k], scales[k]),
        },
      ],
    },
  ];
  const { t } = input;
  return {
    title: t('stepper.draw.coefficientsTitle', { interval: i, from: `P${subscriptDigits(i)}`, to: `P${subscriptDigits(j)}` }),
    prose: [
      paragraph(t, 'stepper.draw.coefficients', {
        interval: math(String(i)),
        from: math(`P_{${i}}`),
        start: math('\\bar u = 0'),
        to: math(`P_{${j}}`),
        end: math('\\bar u = 1'),
        slopeFrom: math(`m_{${i}}`),
        slopeTo: math(`m_{${j}}`),
        u: math('u'),
        step: math(`h_{${i}} = ${texNumber(h)}`),
        ubar: math('\\bar u'),
        span: math(`h_{${i}}`),
      }),
    ],
    blocks: [block(coordinate('x', 0)), block(coordinate('y', 1))],
    values: coefficientValues(i, coefficients),
    evaluation: null,
  };
}

/** The point of interval i at ū: the four weighted contributions, and the polynomial. */
function evaluationStep(interval: number, input: StepInput): Step {
  const { i, j, h, start, end, slopeStart, slopeEnd, coefficients } = intervalParts(interval, input);
  const { a0, a1, a2, a3 } = coefficients;
  const scales = coefficientScales(coefficients);
  const ubar = input.ubar;
  const point = input.evaluate(interval, ubar);
  const [w00, w10, w01, w11] = HERMITE_BASIS.map((basis) => basis.at(ubar)) as [number, number, number, number];
  const scaledStart: Vec2 = [h * slopeStart[0], h * slopeStart[1]];
  const scaledEnd: Vec2 = [h * slopeEnd[0], h * slopeEnd[1]];
  const u = texNumber(ubar);
  const sum: Formula = {
    lhs: 'P(\\bar u)',
    symbols: `h_{00}P_{${i}} + h_{10}h_{${i}} m_{${i}} + h_{01}P_{${j}} + h_{11}h_{${i}} m_{${j}}`,
    lines: COORDINATES.map(([c, k]) => ({
      label: c,
      lhs: `${c}(${u})`,
      substituted: `${texNumber(w00)}\\cdot ${texOperand(start[k])} + ${texOperand(w10)}\\cdot ${texOperand(scaledStart[k])} + ${texOperand(w01)}\\cdot ${texOperand(end[k])} + ${texOperand(w11)}\\cdot ${texOperand(scaledEnd[k])}`,
      result: texNumber(point.value[k]),
    })),
  };
  const polynomial: Formula = {
    lhs: `x_{[${i}]}(\\bar u)`,
    symbols: `a_{[${i}]0} + a_{[${i}]1}\\bar u + a_{[${i}]2}\\bar u^2 + a_{[${i}]3}\\bar u^3`,
    lines: COORDINATES.map(([c, k]) => ({
      label: c,
      lhs: `${c}(${u})`,
      substituted: `${texNumber(a0[k], scales[k])} + ${texOperand(a1[k], scales[k])}\\cdot ${u} + ${texOperand(a2[k], scales[k])}\\cdot ${u}^2 + ${texOperand(a3[k], scales[k])}\\cdot ${u}^3`,
      result: texNumber(point.value[k]),
    })),
  };
  const bezier = bezierOf(input.solution, interval);
  const rest = 1 - ubar;
  const bernstein = [rest ** 3, 3 * rest ** 2 * ubar, 3 * rest * ubar ** 2, ubar ** 3];
  const bezierForm: Formula = {
    lhs: 'P(\\bar u)',
    symbols: '(1-\\bar u)^3 B_0 + 3(1-\\bar u)^2\\bar u\\, B_1 + 3(1-\\bar u)\\bar u^2 B_2 + \\bar u^3 B_3',
    lines: COORDINATES.map(([c, k]) => ({
      label: c,
      lhs: `${c}(${u})`,
      substituted: bernstein
        .map((weight, n) => `${n === 0 ? texNumber(weight) : texOperand(weight)}\\cdot ${texOperand((bezier[n] as Vec2)[k])}`)
        .join(' + '),
      result: texNumber(point.value[k]),
    })),
  };
  const { t } = input;
  return {
    title: t('stepper.draw.pointTitle', { interval: i, from: `P${subscriptDigits(i)}`, to: `P${subscriptDigits(j)}` }),
    prose: [
      paragraph(t, 'stepper.draw.point', {
        ubar: math('\\bar u'),
        span: math(`h_{${i}}`),
        start: math('\\bar u = 0'),
        from: math(`P_{${i}}`),
        end: math('\\bar u = 1'),
        to: math(`P_{${j}}`),
      }),
    ],
    blocks: [
      block([sum]),
      block([polynomial], [t('stepper.draw.samePoint')]),
      block([bezierForm], paragraph(t, 'stepper.draw.sameByBezier', { points: math('B_0, \\dots, B_3') })),
    ],
    values: [{ key: 'evaluate.value', label: `P(${u})`, value: point.value }],
    evaluation: { interval: i, next: j, ubar, point },
  };
}
