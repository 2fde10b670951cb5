/**
 * Stages 1 and 2 of the pipeline: instantiate the curve (method and its parameters), then set the
 * control points and the knots u_i with the chosen parametrization (MATH.md, "Parametrizations").
 */

import { isClosed, knotAt, pointAt, spanAt, wrapIndex } from '../../core/curve-parts';
import { familyRow } from '../../core/methods';
import type { MessageKey, Translator } from '../../messages';
import { type CurveState, PARABOLA_POINT_COUNT, readsEndSlopes } from '../../state/state';
import { type Formula, sub, subscriptDigits, texNumber, texOperand, texPair, texText } from '../../ui/tex';
import { block, type FormulaBlock, math, type Paragraph, paragraph, type Step, type StepInput, type StepValue } from './step-types';

/** How many control points stage 2's overview lists before "…". */
const MAX_LISTED_POINTS = 8;

/** Stage 1's one sub-step; stage 2's overview, then one per interval (its u_{i+1} and h_i). */
export function buildSetupStep(stage: number, index: number, input: StepInput): Step {
  if (stage === 1) return instantiateStep(input);
  return index === 0 ? pointsOverviewStep(input) : knotStep(index - 1, input);
}

/** What the method does, in one sentence per family (the course's words), after the function mode's. */
function methodProse(t: Translator, curve: CurveState): Paragraph[] {
  const prose = familyProse(t, curve);
  return curve.mode === 'function' ? [paragraph(t, 'stepper.method.functionMode'), ...prose] : prose;
}

function familyProse(t: Translator, curve: CurveState): Paragraph[] {
  const closed = curve.closed;
  // A method whose explanation needs no numbers has it in the registry.
  const { stepperProse } = familyRow(curve.family);
  if (stepperProse !== null) return stepperProse.map((key) => paragraph(t, key));
  switch (curve.family) {
    case 'kochanek-bartels':
      return [
        paragraph(t, 'stepper.method.kochanekBartels', {
          tension: math(`t = ${texNumber(curve.tension)}`),
          continuity: math(`c = ${texNumber(curve.continuity)}`),
          bias: math(`b = ${texNumber(curve.bias)}`),
        }),
        paragraph(t, 'stepper.method.kochanekBartelsSlopes'),
        paragraph(t, 'stepper.method.kochanekBartelsCases'),
      ];
    case 'finite-difference':
      return [paragraph(t, closed ? 'stepper.method.finiteDifferenceClosed' : 'stepper.method.finiteDifference', { slope: math("x'_i") })];
    case 'cardinal':
      return [
        paragraph(t, 'stepper.method.cardinal', { tension: math(`c = ${texNumber(curve.tension)}`), scale: math('(1-c)') }),
        paragraph(t, 'stepper.method.cardinalExtremes', { catmullRom: math('c = 0'), zigzag: math('c = 1') }),
      ];
    case 'natural':
      if (closed) return [paragraph(t, 'stepper.method.periodic', { second: math("x''") })];
      switch (curve.end) {
        case 'natural':
          return [paragraph(t, 'stepper.method.natural', { second: math("x''") })];
        case 'clamped':
          return [paragraph(t, 'stepper.method.clamped')];
        case 'not-a-knot':
          if (curve.points.length === PARABOLA_POINT_COUNT) {
            return [
              paragraph(t, 'stepper.method.parabola', { knot: math('u_1 = u_{n-2}'), third: math("x'''") }),
              paragraph(t, 'stepper.method.parabolaRows', {
                first: math("x'_0 + x'_1 = 2 v_0"),
                last: math("x'_1 + x'_2 = 2 v_1"),
                u: math('u'),
              }),
            ];
          }
          return [paragraph(t, 'stepper.method.notAKnot', { third: math("x'''"), first: math('u_1'), last: math('u_{n-2}') })];
      }
      break;
    default:
      break;
  }
  // Every other family's words are its registry row's stepperProse, read above.
  return [];
}

/** Stage 1: the method, its parameters and the number of intervals. */
function instantiateStep({ t, curve, solution }: StepInput): Step {
  const n = solution.pointCount;
  const closed = isClosed(solution);
  const intervals: Formula = closed
    ? { lhs: texText(t('stepper.intervals')), symbols: 'n', lines: [{ substituted: String(n), result: String(solution.intervalCount) }] }
    : {
        lhs: texText(t('stepper.intervals')),
        symbols: 'n - 1',
        lines: [{ substituted: `${n} - 1`, result: String(solution.intervalCount) }],
      };
  const hermite: Formula = {
    lhs: 'x_{[i]}(\\bar u)',
    symbols: 'a_{[i]0} + a_{[i]1}\\bar u + a_{[i]2}\\bar u^2 + a_{[i]3}\\bar u^3,\\quad \\bar u = \\frac{u - u_i}{h_i} \\in [0, 1]',
    lines: [],
  };
  const blocks: FormulaBlock[] = [block([intervals]), block([hermite])];
  const values: StepValue[] = [
    { key: 'pointCount', label: 'n', value: n },
    { key: 'intervalCount', label: texText(t('stepper.intervals')), value: solution.intervalCount },
  ];
  if (curve.family === 'cardinal') {
    blocks.push(block([{ lhs: '1 - c', symbols: `1 - ${texOperand(curve.tension)}`, lines: [{ result: texNumber(1 - curve.tension) }] }]));
    values.push({ key: 'tension', label: 'c', value: curve.tension });
  }
  if (readsEndSlopes(curve) && !closed) {
    const [start, end] = curve.endSlopes;
    blocks.push(
      block(
        [
          { lhs: "P'(u_0)", symbols: 's_0', lines: [{ result: texPair(start) }] },
          { lhs: `P'(u_{${n - 1}})`, symbols: 's_1', lines: [{ result: texPair(end) }] },
        ],
        [t('stepper.givenEndSlopes')],
      ),
    );
  }
  const shape: Paragraph = closed
    ? paragraph(t, 'stepper.closedShape', { n, closing: math(`P_{${n}} = P_0`), intervals: solution.intervalCount })
    : paragraph(t, 'stepper.openShape', { n, intervals: solution.intervalCount });
  return {
    title: t('stepper.methodTitle'),
    prose: [...methodProse(t, curve), shape, paragraph(t, 'stepper.cubicPerInterval', { ubar: math('\\bar u') })],
    blocks,
    values,
    evaluation: null,
  };
}

/** The formula of the parametrization, in symbols. */
function parametrizationFormula(t: Translator, curve: CurveState): Formula {
  switch (curve.parametrization) {
    case 'uniform':
      return { lhs: 'u_i', symbols: 'i', lines: [] };
    case 'chordal':
      return { lhs: 'u_{i+1}', symbols: 'u_i + \\lVert P_{i+1} - P_i \\rVert', lines: [] };
    case 'centripetal':
      return {
        lhs: 'u_{i+1}',
        symbols: 'u_i + \\lVert P_{i+1} - P_i \\rVert^{\\alpha}',
        lines: [{ lhs: '\\alpha', result: texNumber(curve.alpha) }],
      };
    case 'custom':
      return { lhs: 'u_i', symbols: texText(t('stepper.knotsGivenIncreasing')), lines: [] };
  }
}

const PARAMETRIZATION_PROSE: Readonly<Record<CurveState['parametrization'], MessageKey>> = {
  uniform: 'stepper.knots.uniform',
  chordal: 'stepper.knots.chordal',
  centripetal: 'stepper.knots.centripetal',
  custom: 'stepper.knots.custom',
};

/** Stage 2, overview: the points, and the parametrization that turns them into knots. */
function pointsOverviewStep({ t, curve, solution }: StepInput): Step {
  const n = solution.pointCount;
  const listed = curve.points.slice(0, MAX_LISTED_POINTS);
  const pointLines = listed.map((point, i) => ({ lhs: `P_{${i}}`, result: texPair(point) }));
  const points: Formula = {
    lhs: 'P_i',
    symbols: '(x_i,\\ y_i)',
    lines:
      n > MAX_LISTED_POINTS
        ? [...pointLines, { lhs: '\\vdots', result: texText(t('stepper.morePoints', { count: n - MAX_LISTED_POINTS })) }]
        : pointLines,
  };
  const spans: Formula = { lhs: 'h_i', symbols: 'u_{i+1} - u_i', lines: [] };
  const prose: Paragraph[] = [
    paragraph(t, 'stepper.pointsFill', { n, knots: math('u_0 < u_1 < \\dots'), first: math('u_0 = 0') }),
    [t(PARAMETRIZATION_PROSE[curve.parametrization]), ' ', t('stepper.dependsOnParametrization')],
  ];
  if (isClosed(solution))
    prose.push(paragraph(t, 'stepper.closedKnot', { knot: math(`u_{${n}}`), last: math(`P_{${n - 1}}`), first: math('P_0') }));
  return {
    title: t('stepper.pointsTitle'),
    prose,
    blocks: [block([points]), block([parametrizationFormula(t, curve), spans])],
    values: [{ key: 'knots', index: 0, label: 'u_{0}', value: knotAt(solution, 0) }],
    evaluation: null,
  };
}

/** \sqrt{(x_b - x_a)^2 + (y_b - y_a)^2} with the numbers of P_a and P_b put in. */
function chordTex(from: readonly [number, number], to: readonly [number, number]): string {
  return `\\sqrt{(${texNumber(to[0])} - ${texOperand(from[0])})^2 + (${texNumber(to[1])} - ${texOperand(from[1])})^2}`;
}

/** Stage 2, interval i: u_{i+1} from u_i by the parametrization, then h_i. */
function knotStep(interval: number, { t, curve, solution }: StepInput): Step {
  const n = solution.pointCount;
  const from = pointAt(curve.points, interval);
  const to = pointAt(curve.points, interval + 1);
  const a = interval;
  const b = wrapIndex(interval + 1, n);
  const next = knotAt(solution, interval + 1);
  const previous = knotAt(solution, interval);
  const h = spanAt(solution, interval);
  const lhs = sub('u', interval + 1);
  const chord = `\\lVert ${sub('P', b)} - ${sub('P', a)} \\rVert`;
  let knot: Formula;
  switch (curve.parametrization) {
    case 'uniform':
      knot = { lhs, symbols: `${sub('u', a)} + 1`, lines: [{ substituted: `${texNumber(previous)} + 1`, result: texNumber(next) }] };
      break;
    case 'chordal':
      knot = {
        lhs,
        symbols: `${sub('u', a)} + ${chord}`,
        lines: [{ substituted: `${texNumber(previous)} + ${chordTex(from, to)}`, result: texNumber(next) }],
      };
      break;
    case 'centripetal':
      knot = {
        lhs,
        symbols: `${sub('u', a)} + ${chord}^{\\alpha}`,
        lines: [
          {
            substituted: `${texNumber(previous)} + \\left(${chordTex(from, to)}\\right)^{${texNumber(curve.alpha)}}`,
            result: texNumber(next),
          },
        ],
      };
      break;
    case 'custom':
      knot = { lhs, symbols: texText(t('stepper.knotGiven')), lines: [{ result: texNumber(next) }] };
      break;
  }
  const span: Formula = {
    lhs: sub('h', a),
    symbols: `${sub('u', a + 1)} - ${sub('u', a)}`,
    lines: [{ substituted: `${texNumber(next)} - ${texOperand(previous)}`, result: texNumber(h) }],
  };
  const closing = b !== a + 1 ? [paragraph(t, 'stepper.closingInterval', { from: math(sub('P', a)), to: math(`P_{${b}}`) })] : [];
  return {
    title: t('stepper.knotTitle', { knot: `u${subscriptDigits(interval + 1)}`, span: `h${subscriptDigits(interval)}` }),
    prose: [
      paragraph(t, 'stepper.intervalJoins', {
        interval: math(String(interval)),
        from: math(sub('P', a)),
        to: math(sub('P', b)),
        span: math(sub('h', a)),
      }),
      ...closing,
    ],
    blocks: [block([knot, span])],
    values: [
      { key: 'knots', index: interval + 1, label: sub('u', interval + 1), value: next },
      { key: 'h', index: interval, label: sub('h', interval), value: h },
    ],
    evaluation: null,
  };
}
