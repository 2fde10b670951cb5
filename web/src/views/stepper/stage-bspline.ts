/**
 * The stepper's walk of a B-spline while the B-spline panel is in use (issue 27), on the same four
 * stages as the Hermite pipeline (state/derivation.ts's DeBoorPhase): 1. the degree and the knot
 * vector, with the Cox–de Boor table of the selected point's N_{i,p}(u); 2. the control points of
 * u's span, their basis values and, for a rational curve, their homogeneous points (w x, w y, w);
 * 3. de Boor's algorithm at the panel's u, one sub-step per affine combination
 * d_j^r = (1 − α) d_{j−1}^{r−1} + α d_j^{r−1} with α = (u − u_j)/(u_{j+p+1−r} − u_j) filled in, then
 * C(u) = d_k^p (divided by its weight for a rational curve); 4. the curve drawn span by span.
 * Every number is the B-spline core's (the frame's BSplineCurve and its de Boor construction).
 */
import type { Homogeneous } from '../../core/bspline';
import type { Vec2 } from '../../core/types';
import { deBoorCombinations, deBoorPhaseAt, type StepPosition } from '../../state/derivation';
import { type Formula, frac, texNumber, texOperand, texPair } from '../../ui/tex';
import { block, math, paragraph, type Step, type StepInput, type StepValue } from './step-types';

/** The B-spline walk the input carries (buildBSplineStep is called only with one). */
type Walk = NonNullable<StepInput['bspline']>;

/** A homogeneous point as TeX: (w x, w y, w), or (x, y) for a polynomial curve. */
function texPoint(point: Homogeneous, rational: boolean): string {
  const [x, y, w] = point;
  return rational ? `\\left(${texNumber(x)},\\ ${texNumber(y)},\\ ${texNumber(w)}\\right)` : texPair([x, y]);
}

/** The plane part (w x, w y) of a homogeneous point. */
function planePart(point: Homogeneous): Vec2 {
  return [point[0], point[1]];
}

/** The content of the B-spline walk's sub-step at `position` (in range). */
export function buildBSplineStep(position: StepPosition, input: StepInput, walk: Walk): Step {
  switch (position.stage) {
    case 1:
      return knotsStep(input, walk);
    case 2:
      return controlStep(input, walk);
    case 3: {
      const phase = deBoorPhaseAt(position.index, walk.curve.degree);
      if (phase.phase === 'span') return spanStep(input, walk);
      if (phase.phase === 'result') return resultStep(input, walk);
      return combinationStep(phase.step, input, walk);
    }
    default:
      return drawStep(input, walk);
  }
}

/** Stage 1: p, the knot vector and its domain; the Cox–de Boor table of the selected point's N_{i,p}(u). */
function knotsStep({ t }: StepInput, { curve, parameter, selected }: Walk): Step {
  const p = curve.degree;
  const n = curve.control.length;
  const [start, end] = curve.domain;
  const u = texNumber(parameter);
  const prose = [
    paragraph(t, 'stepper.bspline.knots.intro', {
      degree: p,
      points: n,
      count: curve.knots.length,
      domain: math(`[u_{${p}}, u_{${n}}] = [${texNumber(start)}, ${texNumber(end)}]`),
    }),
  ];
  const knotVector: Formula = {
    lhs: 'U',
    symbols: `(u_{0}, \\dots, u_{${n + p}})`,
    lines: [{ result: `(${curve.knots.map((knot) => texNumber(knot)).join(',\\ ')})` }],
  };
  const blocks = [block([knotVector])];
  const values: StepValue[] = curve.knots.map((knot, j) => ({ key: 'bspline.knots', index: j, label: `u_{${j}}`, value: knot }));
  if (selected === null || selected >= n) {
    prose.push(paragraph(t, 'stepper.bspline.knots.select'));
  } else {
    const i = selected;
    prose.push(
      paragraph(t, 'stepper.bspline.knots.table', {
        basis: math(`N_{${i},${p}}`),
        u: math(u),
        recursion: math(`N_{j,q} = \\frac{u - u_j}{u_{j+q} - u_j} N_{j,q-1} + \\frac{u_{j+q+1} - u}{u_{j+q+1} - u_{j+1}} N_{j+1,q-1}`),
      }),
    );
    const table = curve.coxDeBoor(i, parameter);
    const knot = (index: number): number => curve.knots[index] ?? Number.NaN;
    const rows: Formula[] = table.flatMap((row, q) =>
      row.map((value, r): Formula => {
        const j = i + r;
        if (q === 0) return { lhs: `N_{${j},0}(${u})`, symbols: `[u_{${j}} \\le u < u_{${j + 1}}]`, lines: [{ result: texNumber(value) }] };
        const below = table[q - 1] ?? [];
        const left = frac(`${u} - ${texOperand(knot(j))}`, `${texNumber(knot(j + q))} - ${texOperand(knot(j))}`);
        const right = frac(`${texNumber(knot(j + q + 1))} - ${u}`, `${texNumber(knot(j + q + 1))} - ${texOperand(knot(j + 1))}`);
        return {
          lhs: `N_{${j},${q}}(${u})`,
          symbols: `\\tfrac{u - u_{${j}}}{u_{${j + q}} - u_{${j}}} N_{${j},${q - 1}} + \\tfrac{u_{${j + q + 1}} - u}{u_{${j + q + 1}} - u_{${j + 1}}} N_{${j + 1},${q - 1}}`,
          lines: [
            {
              substituted: `${left}\\cdot ${texOperand(below[r] ?? 0)} + ${right}\\cdot ${texOperand(below[r + 1] ?? 0)}`,
              result: texNumber(value),
            },
          ],
        };
      }),
    );
    blocks.push(block(rows));
    values.push({ key: 'bspline.basis', index: i, label: `N_{${i},${p}}(u)`, value: table[p]?.[0] ?? Number.NaN });
  }
  return { title: t('stepper.bspline.knots.title', { degree: p, count: curve.knots.length }), prose, blocks, values, evaluation: null };
}

/** Stage 2: the p + 1 control points of u's span, their basis values N_{j,p}(u) and weights, as the homogeneous d_j^0. */
function controlStep({ t }: StepInput, { curve, parameter, construction }: Walk): Step {
  const p = curve.degree;
  const k = construction.span;
  const first = k - p;
  const rational = curve.rational;
  const basis = curve.basis([parameter])[0] ?? [];
  const prose = [
    paragraph(t, 'stepper.bspline.control.intro', {
      u: math(texNumber(parameter)),
      span: k,
      count: p + 1,
      functions: math(`N_{${first},${p}}, \\dots, N_{${k},${p}}`),
      points: math(`P_{${first}}, \\dots, P_{${k}}`),
    }),
    rational
      ? paragraph(t, 'stepper.bspline.control.rational', { homogeneous: math('d_j^0 = (w_j x_j,\\ w_j y_j,\\ w_j)') })
      : paragraph(t, 'stepper.bspline.control.polynomial', { start: math('d_j^0 = P_j') }),
  ];
  const points: Formula[] = construction.start.map((point, r) => {
    const j = first + r;
    return {
      lhs: `d_{${j}}^{0}`,
      symbols: rational ? `(w_{${j}} x_{${j}},\\ w_{${j}} y_{${j}},\\ w_{${j}})` : `P_{${j}}`,
      lines: [{ result: texPoint(point, rational) }],
    };
  });
  const basisRows: Formula[] = construction.start.map((_, r) => ({
    lhs: `N_{${first + r},${p}}(${texNumber(parameter)})`,
    symbols: `w_{${first + r}} = ${texNumber(curve.weights[first + r] ?? 1)}`,
    lines: [{ result: texNumber(basis[first + r] ?? Number.NaN) }],
  }));
  const values: StepValue[] = construction.start.flatMap((point, r): StepValue[] => {
    const j = first + r;
    return [
      { key: 'bspline.basis', index: j, label: `N_{${j},${p}}(u)`, value: basis[j] ?? Number.NaN },
      { key: 'bspline.weight', index: j, label: `w_{${j}}`, value: point[2] },
      { key: 'bspline.start', index: j, label: `d_{${j}}^{0}`, value: planePart(point) },
    ];
  });
  return {
    title: t('stepper.bspline.control.title', { span: k }),
    prose,
    blocks: [block(basisRows), block(points)],
    values,
    evaluation: null,
  };
}

/** Stage 3's first sub-step: the span k of u. */
function spanStep({ t }: StepInput, { curve, parameter, construction }: Walk): Step {
  const p = curve.degree;
  const k = construction.span;
  const knot = (index: number): string => texNumber(curve.knots[index] ?? Number.NaN);
  const u = texNumber(parameter);
  return {
    title: t('stepper.bspline.span.title', { u: parameter }),
    prose: [
      paragraph(t, 'stepper.bspline.span.intro', {
        condition: math(`u_{${k}} = ${knot(k)} \\le u = ${u} < u_{${k + 1}} = ${knot(k + 1)}`),
        count: p + 1,
        degree: p,
        total: deBoorCombinations(p),
      }),
    ],
    blocks: [],
    values: [{ key: 'bspline.span', label: 'k', value: k }],
    evaluation: null,
  };
}

/** Stage 3: one affine combination d_j^r = (1 − α) d_{j−1}^{r−1} + α d_j^{r−1}, α filled in. */
function combinationStep(index: number, { t }: StepInput, { curve, parameter, construction }: Walk): Step {
  const step = construction.steps[index];
  if (step === undefined) throw new RangeError(`de Boor has no combination ${index}`);
  const { level: r, index: j, leftKnot, rightKnot, alpha } = step;
  const rational = curve.rational;
  const u = texNumber(parameter);
  const knot = (at: number): number => curve.knots[at] ?? Number.NaN;
  const alphaName = `\\alpha_{${j},${r}}`;
  const point = `d_{${j}}^{${r}}`;
  const from = `d_{${j - 1}}^{${r - 1}}`;
  const to = `d_{${j}}^{${r - 1}}`;
  const alphaFormula: Formula = {
    lhs: alphaName,
    symbols: frac(`u - u_{${leftKnot}}`, `u_{${rightKnot}} - u_{${leftKnot}}`),
    lines: [
      {
        substituted: frac(`${u} - ${texOperand(knot(leftKnot))}`, `${texNumber(knot(rightKnot))} - ${texOperand(knot(leftKnot))}`),
        result: texNumber(alpha),
      },
    ],
  };
  const pointFormula: Formula = {
    lhs: point,
    symbols: `(1 - ${alphaName})\\, ${from} + ${alphaName}\\, ${to}`,
    lines: [
      {
        substituted: `${texOperand(1 - alpha)}\\cdot ${texPoint(step.left, rational)} + ${texOperand(alpha)}\\cdot ${texPoint(step.right, rational)}`,
        result: texPoint(step.point, rational),
      },
    ],
  };
  const prose = [
    paragraph(t, 'stepper.bspline.combination.intro', {
      level: r,
      alpha: math(alphaName),
      left: math(`u_{${leftKnot}} = ${texNumber(knot(leftKnot))}`),
      right: math(`u_{${rightKnot}} = ${texNumber(knot(rightKnot))}`),
      point: math(point),
      from: math(from),
      to: math(to),
    }),
  ];
  if (rational) prose.push(paragraph(t, 'stepper.bspline.combination.homogeneous'));
  const values: StepValue[] = [
    { key: 'bspline.alpha', index: j, label: alphaName, value: alpha },
    { key: 'bspline.left', index: j - 1, label: from, value: planePart(step.left) },
    { key: 'bspline.right', index: j, label: to, value: planePart(step.right) },
    { key: 'bspline.point', index: j, label: point, value: planePart(step.point) },
  ];
  if (rational) values.push({ key: 'bspline.pointWeight', index: j, label: `w(${point})`, value: step.point[2] });
  return {
    title: t('stepper.bspline.combination.title', { level: r, index: j }),
    prose,
    blocks: [block([alphaFormula, pointFormula])],
    values,
    evaluation: null,
  };
}

/** Stage 3's last sub-step: C(u) = d_k^p, divided by its weight for a rational curve. */
function resultStep({ t }: StepInput, { curve, parameter, construction }: Walk): Step {
  const p = curve.degree;
  const k = construction.span;
  const last = construction.steps.at(-1)?.point ?? construction.start[0] ?? ([Number.NaN, Number.NaN, 1] as const);
  const u = texNumber(parameter);
  const rational = curve.rational;
  const name = `d_{${k}}^{${p}}`;
  const formula: Formula = rational
    ? {
        lhs: `C(${u})`,
        symbols: `\\left(\\frac{X}{W},\\ \\frac{Y}{W}\\right)`,
        lines: [
          {
            substituted: `\\left(${frac(texNumber(last[0]), texNumber(last[2]))},\\ ${frac(texNumber(last[1]), texNumber(last[2]))}\\right)`,
            result: texPair(construction.point),
          },
        ],
      }
    : { lhs: `C(${u})`, symbols: name, lines: [{ result: texPair(construction.point) }] };
  const values: StepValue[] = [{ key: 'bspline.value', label: 'C(u)', value: construction.point }];
  if (rational) {
    values.unshift(
      { key: 'bspline.homogeneousValue', label: `(X, Y)`, value: planePart(last) },
      { key: 'bspline.weightValue', label: 'W', value: last[2] },
    );
  }
  const lastPoint = math(rational ? `${name} = (X, Y, W) = ${texPoint(last, true)}` : `${name} = ${texPoint(last, false)}`);
  return {
    title: t('stepper.bspline.result.title'),
    prose: [
      paragraph(t, rational ? 'stepper.bspline.result.rational' : 'stepper.bspline.result.polynomial', { degree: p, last: lastPoint }),
    ],
    blocks: [block([formula])],
    values,
    evaluation: null,
  };
}

/** Stage 4: the curve as one piece per span, and its point at u. */
function drawStep({ t }: StepInput, { curve, parameter, construction }: Walk): Step {
  const [start, end] = curve.domain;
  const inner = curve.knots.filter((knot) => knot >= start && knot <= end);
  const spans = inner.filter((knot, i) => i > 0 && knot !== inner[i - 1]).length;
  const symbols = curve.rational ? '\\frac{\\sum_i N_{i,p}(u)\\, w_i P_i}{\\sum_i N_{i,p}(u)\\, w_i}' : '\\sum_i N_{i,p}(u)\\, P_i';
  return {
    title: t('stepper.bspline.draw.title'),
    prose: [paragraph(t, 'stepper.bspline.draw.intro', { spans, degree: curve.degree })],
    blocks: [block([{ lhs: 'C(u)', symbols, lines: [{ lhs: `C(${texNumber(parameter)})`, result: texPair(construction.point) }] }])],
    values: [{ key: 'bspline.value', label: 'C(u)', value: construction.point }],
    evaluation: null,
  };
}
