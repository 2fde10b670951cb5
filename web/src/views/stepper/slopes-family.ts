/**
 * Stage 3 of the family of issue 15, one sub-step per knot with the student's numbers: the two
 * Kochanek–Bartels slopes m⁻ and m⁺, the monotone cubic's harmonic mean (or its 0 where the data
 * turn) and Akima's weighted secants. Every result shown is the core's number; the substitutions
 * only put the inputs in.
 */

import { incomingSlopeAt, isClosed, secantSlope, slopeAt, spanAt } from '../../core/curve-parts';
import type { LocalPhase } from '../../core/methods';
import type { Vec2 } from '../../core/types';
import { knotShapeAt } from '../../state/family-edits';
import { type Formula, frac, texNumber, texOperand } from '../../ui/tex';
import { coordinateLines, indexLabel, knotSlopeStep, secantFormula, slopeValue } from './slope-parts';
import { block, type Paragraph, paragraph, type Step, type StepInput, type StepValue } from './step-types';

/** Whether knot k has an interval on both sides (every knot of a closed curve). */
function isInner(k: number, input: StepInput): boolean {
  return isClosed(input.solution) || (k > 0 && k < input.solution.pointCount - 1);
}

/** v_j, NaN where the curve has no interval j. */
function secantOf(j: number, { curve, solution }: StepInput): Vec2 {
  return secantSlope(curve.points, solution, j) ?? [Number.NaN, Number.NaN];
}

/** m⁻_k as the core computed it, rounded as m⁺ is. */
function incomingValue(k: number, input: StepInput): StepValue {
  const slope = incomingSlopeAt(input.solution, k);
  const scale = Math.max(Math.abs(slope[0]), Math.abs(slope[1]));
  return { key: 'incomingSlopes', index: k, label: `m^-_{${k}}`, value: slope, scales: [scale, scale] };
}

/**
 * Kochanek–Bartels at knot k: m⁺_k = (1-t)[(1+b)(1+c) h_k v_{k-1} + (1-b)(1-c) h_{k-1} v_k]/(h_{k-1} + h_k)
 * and m⁻_k the same with (1-c) and (1+c) exchanged; (1-t) v at an open end.
 */
export function kochanekBartelsStep(k: number, input: StepInput): Step {
  const { curve, solution } = input;
  const n = solution.pointCount;
  const at = (j: number): string => indexLabel(j, n, isClosed(solution));
  const { tension: t, continuity: c, bias: b } = knotShapeAt(curve, k);
  const own = (curve.knotShapes[k] ?? null) !== null;
  const h = (j: number): string => texOperand(spanAt(solution, j));
  const one = (sign: '+' | '-', value: number): string => `(1 ${sign} ${texOperand(value)})`;
  const prose: Paragraph[] = [];
  let secants: Formula[];
  let formulas: Formula[];
  if (isInner(k, input)) {
    secants = [secantFormula(k - 1, input), secantFormula(k, input)];
    const [before, after] = [secantOf(k - 1, input), secantOf(k, input)];
    const side = (lhs: string, back: string, ahead: string, backNumbers: string, aheadNumbers: string, result: Vec2): Formula => ({
      lhs: `${lhs}_{${k}}`,
      symbols: `(1-t)${frac(`${back}\\,h_{${at(k)}} v_{${at(k - 1)}} + ${ahead}\\,h_{${at(k - 1)}} v_{${at(k)}}`, `h_{${at(k - 1)}} + h_{${at(k)}}`)}`,
      lines: coordinateLines(
        (coordinate) => `${coordinate}${lhs === 'm^+' ? "'^+" : "'^-"}_{${k}}`,
        (_coordinate, i) =>
          `${one('-', t)}${frac(
            `${backNumbers}\\cdot ${h(k)}\\cdot ${texOperand(before[i])} + ${aheadNumbers}\\cdot ${h(k - 1)}\\cdot ${texOperand(after[i])}`,
            `${texNumber(spanAt(solution, k - 1))} + ${h(k)}`,
          )}`,
        result,
      ),
    });
    formulas = [
      side('m^+', '(1+b)(1+c)', '(1-b)(1-c)', `${one('+', b)}${one('+', c)}`, `${one('-', b)}${one('-', c)}`, slopeAt(solution, k)),
      side('m^-', '(1+b)(1-c)', '(1-b)(1+c)', `${one('+', b)}${one('-', c)}`, `${one('-', b)}${one('+', c)}`, incomingSlopeAt(solution, k)),
    ];
    prose.push(paragraph(input.t, own ? 'stepper.kochanekBartels.innerOwn' : 'stepper.kochanekBartels.inner'));
    if (c !== 0) prose.push(paragraph(input.t, 'stepper.kochanekBartels.corner'));
  } else {
    const j = k === 0 ? 0 : n - 2;
    secants = [secantFormula(j, input)];
    const secant = secantOf(j, input);
    formulas = [
      {
        lhs: `m_{${k}}`,
        symbols: `(1-t)\\,v_{${j}}`,
        lines: coordinateLines(
          (coordinate) => `${coordinate}'_{${k}}`,
          (_coordinate, i) => `${one('-', t)}\\cdot ${texOperand(secant[i])}`,
          slopeAt(solution, k),
        ),
      },
    ];
    prose.push(paragraph(input.t, k === 0 ? 'stepper.kochanekBartels.first' : 'stepper.kochanekBartels.last'));
  }
  return {
    title: input.t('stepper.kochanekBartels.title', { knot: k }),
    prose,
    blocks: [block(secants), block(formulas)],
    values: [slopeValue(solution, k), incomingValue(k, input)],
    evaluation: null,
  };
}

/**
 * The monotone cubic at knot k: 0 where v_{k-1} and v_k differ in sign or one is 0, else
 * (w_1 + w_2)/(w_1/v_{k-1} + w_2/v_k) with w_1 = 2h_k + h_{k-1}, w_2 = h_k + 2h_{k-1}; SciPy's
 * three-point estimate at the ends.
 */
export function monotoneStep(k: number, input: StepInput): Step {
  const { solution } = input;
  const n = solution.pointCount;
  const slope = slopeAt(solution, k);
  let secants: Formula[];
  let formula: Formula;
  let prose: Paragraph;
  if (k > 0 && k < n - 1) {
    secants = [secantFormula(k - 1, input), secantFormula(k, input)];
    const [before, after] = [secantOf(k - 1, input)[1], secantOf(k, input)[1]];
    const [hBefore, hAfter] = [spanAt(solution, k - 1), spanAt(solution, k)];
    const turns = Math.sign(before) !== Math.sign(after) || before === 0 || after === 0;
    const w1 = `2\\cdot ${texOperand(hAfter)} + ${texOperand(hBefore)}`;
    const w2 = `${texNumber(hAfter)} + 2\\cdot ${texOperand(hBefore)}`;
    formula = {
      lhs: `y'_{${k}}`,
      symbols: turns ? '0' : frac('w_1 + w_2', `w_1 / v_{${k - 1}} + w_2 / v_{${k}}`),
      lines: [
        {
          label: 'y',
          lhs: `y'_{${k}}`,
          ...(turns ? {} : { substituted: frac(`(${w1}) + (${w2})`, `(${w1}) / ${texOperand(before)} + (${w2}) / ${texOperand(after)}`) }),
          result: texNumber(slope[1]),
        },
      ],
    };
    prose = paragraph(input.t, turns ? 'stepper.monotone.turn' : 'stepper.monotone.mean');
  } else {
    const [end, next] = k === 0 ? [0, 1] : [n - 2, n - 3];
    secants = n > 2 ? [secantFormula(end, input), secantFormula(next, input)] : [secantFormula(end, input)];
    formula = {
      lhs: `y'_{${k}}`,
      symbols:
        n > 2 ? frac(`(2h_{${end}} + h_{${next}})\\,v_{${end}} - h_{${end}}\\,v_{${next}}`, `h_{${end}} + h_{${next}}`) : `v_{${end}}`,
      lines: [{ label: 'y', lhs: `y'_{${k}}`, result: texNumber(slope[1]) }],
    };
    prose = paragraph(input.t, k === 0 ? 'stepper.monotone.first' : 'stepper.monotone.last');
  }
  return knotSlopeStep(k, input, [prose], secants, formula);
}

/**
 * The y of secant slope v_j, continued along straight lines beyond the ends as Akima does:
 * v_{-1} = 2v_0 - v_1, v_{-2} = 2v_{-1} - v_0, v_{n-1} = 2v_{n-2} - v_{n-3}, v_n = 2v_{n-1} - v_{n-2}
 * (with one interval, every v_j is v_0). These are the inputs of the formula, not its result.
 */
function akimaSecant(j: number, input: StepInput): number {
  const last = input.solution.pointCount - 2;
  if (j >= 0 && j <= last) return secantOf(j, input)[1];
  if (last === 0) return secantOf(0, input)[1];
  return j < 0 ? 2 * akimaSecant(j + 1, input) - akimaSecant(j + 2, input) : 2 * akimaSecant(j - 1, input) - akimaSecant(j - 2, input);
}

/** Akima's weights count as 0 below this share of the largest sum of weights (SciPy's, and the core's, 1e-9). */
const AKIMA_NEGLIGIBLE_WEIGHT = 1e-9;

/** |v_{i+1} - v_i| + |v_{i-1} - v_{i-2}|, the sum of Akima's two weights at knot i. */
function akimaWeightSum(i: number, input: StepInput): number {
  const v = (j: number): number => akimaSecant(j, input);
  return Math.abs(v(i + 1) - v(i)) + Math.abs(v(i - 1) - v(i - 2));
}

/**
 * Akima at knot k: m_k = (|v_{k+1} - v_k| v_{k-1} + |v_{k-1} - v_{k-2}| v_k)/(|v_{k+1} - v_k| + |v_{k-1} - v_{k-2}|),
 * with the secants continued along straight lines beyond the ends.
 */
export function akimaStep(k: number, input: StepInput): Step {
  const { solution } = input;
  const n = solution.pointCount;
  const secants = [k - 1, k].filter((j) => j >= 0 && j < n - 1).map((j) => secantFormula(j, input));
  const v = (j: number): string => texOperand(akimaSecant(j, input));
  const ahead = `|${v(k + 1)} - ${v(k)}|`;
  const behind = `|${v(k - 1)} - ${v(k - 2)}|`;
  // The weights of every knot, as the core compares them with the largest (SciPy's rule).
  const weights = Array.from({ length: n }, (_, i) => akimaWeightSum(i, input));
  const negligible = (weights[k] ?? 0) <= AKIMA_NEGLIGIBLE_WEIGHT * Math.max(...weights);
  const formula: Formula = negligible
    ? {
        lhs: `y'_{${k}}`,
        symbols: frac(`v_{${k - 2}} + v_{${k + 1}}`, '2'),
        lines: [
          { label: 'y', lhs: `y'_{${k}}`, substituted: frac(`${v(k - 2)} + ${v(k + 1)}`, '2'), result: texNumber(slopeAt(solution, k)[1]) },
        ],
      }
    : {
        lhs: `y'_{${k}}`,
        symbols: frac(
          `|v_{${k + 1}} - v_{${k}}|\\,v_{${k - 1}} + |v_{${k - 1}} - v_{${k - 2}}|\\,v_{${k}}`,
          `|v_{${k + 1}} - v_{${k}}| + |v_{${k - 1}} - v_{${k - 2}}|`,
        ),
        lines: [
          {
            label: 'y',
            lhs: `y'_{${k}}`,
            substituted: frac(`${ahead}\\cdot ${v(k - 1)} + ${behind}\\cdot ${v(k)}`, `${ahead} + ${behind}`),
            result: texNumber(slopeAt(solution, k)[1]),
          },
        ],
      };
  const prose: Paragraph[] = [paragraph(input.t, negligible ? 'stepper.akima.flat' : 'stepper.akima.knot')];
  if (k < 2 || k > n - 3) prose.push(paragraph(input.t, 'stepper.akima.ends'));
  return knotSlopeStep(k, input, prose, secants, formula);
}

/** The sub-step builders of the family of issue 15's stepper phases (core/methods.ts's stepperPhase), one sub-step per knot. */
export const FAMILY_STEPS = {
  'kochanek-bartels': kochanekBartelsStep,
  monotone: monotoneStep,
  akima: akimaStep,
} as const satisfies Partial<Record<LocalPhase, (row: number, input: StepInput) => Step>>;
