/**
 * Stage 3 of the C2 family, the system's rows (MATH.md, "Slopes"): one sub-step per row, each
 * derived from its condition (C2 at an inner knot or around a closed curve, the natural end,
 * the clamped end, not-a-knot, or the parabola of not-a-knot with 3 points), then the row as it
 * enters the matrix. Every result shown is the core's number; the substitutions only put the
 * inputs in.
 */

import { pointAt, secantSlope, spanAt } from '../../core/curve-parts';
import type { Vec2 } from '../../core/types';
import { PARABOLA_POINT_COUNT } from '../../state/state';
import { type Formula, frac, texNumber, texOperand, texPair } from '../../ui/tex';
import { coordinateLines, indexLabel, secantFormula } from './slope-parts';
import { block, math, type Paragraph, paragraph, type Step } from './step-types';
import type { SystemReader } from './system-reader';

/** The row's derivation: which condition it comes from, in symbols. */
interface RowDerivation {
  readonly title: string;
  readonly prose: Paragraph[];
  /** The condition and the row it becomes, in symbols. */
  readonly condition: Formula[];
  /** Each coefficient: its formula in h with the numbers put in (results are the core's). */
  readonly coefficients: Formula[];
  /** d_i for x and y. */
  readonly rhs: Formula;
  /** The secant slopes the right-hand side uses, if any. */
  readonly secants?: Formula[];
}

/** Row i of the system, derived from its condition (C2, natural end, clamped end or not-a-knot). */
export function systemRowStep(i: number, reader: SystemReader): Step {
  const derivation = rowDerivation(i, reader);
  const n = reader.n;
  const m = (j: number): string => `x'_{${indexLabel(j, n, reader.cyclic)}}`;
  const terms: string[] = [];
  if (reader.a(i) !== 0 || (reader.cyclic && i === 0)) terms.push(`${texNumber(reader.a(i))}\\,${m(i - 1)}`);
  terms.push(`${texOperand(reader.b(i))}\\,${m(i)}`);
  if (reader.c(i) !== 0 || (reader.cyclic && i === n - 1)) terms.push(`${texOperand(reader.c(i))}\\,${m(i + 1)}`);
  const assembled: Formula = {
    lhs: terms.join(' + '),
    symbols: `d_{${i}}`,
    lines: [
      { label: 'x', result: texNumber(reader.d(i)[0]) },
      { label: 'y', lhs: terms.join(' + ').replaceAll("x'", "y'"), result: texNumber(reader.d(i)[1]) },
    ],
  };
  const { t } = reader.input;
  return {
    title: derivation.title,
    prose: derivation.prose,
    blocks: [
      block(derivation.condition),
      block(derivation.coefficients, [t('stepper.rows.coefficients')]),
      ...(derivation.secants === undefined ? [] : [block(derivation.secants, [t('stepper.rows.secants')])]),
      block([derivation.rhs], [t('stepper.rows.rhs')]),
      block([assembled], paragraph(t, 'stepper.rows.assembled', { row: math(String(i)) })),
    ],
    values: [
      { key: 'system.lower', index: i, label: `a_{${i}}`, value: reader.a(i) },
      { key: 'system.diagonal', index: i, label: `b_{${i}}`, value: reader.b(i) },
      { key: 'system.upper', index: i, label: `c_{${i}}`, value: reader.c(i) },
      { key: 'system.rhs', index: i, label: `d_{${i}}`, value: reader.d(i) },
    ],
    evaluation: null,
  };
}

function rowDerivation(i: number, reader: SystemReader): RowDerivation {
  const { curve } = reader.input;
  const n = reader.n;
  if (reader.cyclic || (i > 0 && i < n - 1)) return interiorRow(i, reader);
  if (curve.end === 'clamped') return clampedRow(i, reader);
  if (curve.end === 'not-a-knot') return n === PARABOLA_POINT_COUNT ? parabolaRow(i, reader) : notAKnotRow(i, reader);
  return naturalEndRow(i, reader);
}

/** Shorthands for a derivation: labels with wrap-around, points, spans and coefficient formulas. */
function rowTools(reader: SystemReader) {
  const { curve, solution } = reader.input;
  const n = reader.n;
  const at = (j: number): string => indexLabel(j, n, reader.cyclic);
  const h = (j: number): number => spanAt(solution, j);
  const p = (j: number): Vec2 => pointAt(curve.points, j);
  const coefficient = (lhs: string, symbols: string, substituted: string | null, result: number): Formula => ({
    lhs,
    symbols,
    lines: [{ ...(substituted === null ? {} : { substituted }), result: texNumber(result) }],
  });
  return { at, h, p, coefficient };
}

/** An interior (or periodic) row: C2 at u_i, x''_[i-1](1) = x''_[i](0). */
function interiorRow(i: number, reader: SystemReader): RowDerivation {
  const { at, h, p, coefficient } = rowTools(reader);
  const [l, r] = [at(i - 1), at(i)];
  const next = at(i + 1);
  const lhs = `h_{${r}} x'_{${l}} + 2(h_{${l}} + h_{${r}})\\,x'_{${r}} + h_{${l}} x'_{${next}}`;
  const rhsSymbols = (c: string): string =>
    `3${frac(`h_{${r}}`, `h_{${l}}`)}(${c}_{${r}} - ${c}_{${l}}) + 3${frac(`h_{${l}}`, `h_{${r}}`)}(${c}_{${next}} - ${c}_{${r}})`;
  const { t } = reader.input;
  const prose: Paragraph[] = [
    paragraph(t, 'stepper.rows.interior', {
      row: math(String(i)),
      point: math(`P_{${r}}`),
      before: math(l),
      after: math(r),
      factor: math(`h_{${l}} h_{${r}}/2`),
    }),
  ];
  if (reader.cyclic && i === 0)
    prose.push(
      paragraph(t, 'stepper.rows.cornerTop', { first: math('P_0'), interval: math(l), lower: math(`a_0`), unknown: math(`x'_{${l}}`) }),
    );
  if (reader.cyclic && i === reader.n - 1)
    prose.push(paragraph(t, 'stepper.rows.cornerBottom', { unknown: math(`x'_{${next}}`), first: math("x'_0"), upper: math(`c_{${i}}`) }));
  return {
    title: t('stepper.rows.interiorTitle', { row: i, knot: r }),
    prose,
    condition: [
      { lhs: `x''_{[${l}]}(1)`, symbols: `x''_{[${r}]}(0)`, lines: [] },
      { lhs, symbols: rhsSymbols('x'), lines: [] },
    ],
    coefficients: [
      coefficient(`a_{${i}}`, `h_{${r}}`, null, reader.a(i)),
      coefficient(`b_{${i}}`, `2(h_{${l}} + h_{${r}})`, `2(${texNumber(h(i - 1))} + ${texOperand(h(i))})`, reader.b(i)),
      coefficient(`c_{${i}}`, `h_{${l}}`, null, reader.c(i)),
    ],
    rhs: {
      lhs: `d_{${i}}`,
      symbols: rhsSymbols('x'),
      lines: coordinateLines(
        () => `d_{${i}}`,
        (_c, k) =>
          `3\\cdot${frac(texNumber(h(i)), texNumber(h(i - 1)))}(${texNumber(p(i)[k])} - ${texOperand(p(i - 1)[k])}) + 3\\cdot${frac(texNumber(h(i - 1)), texNumber(h(i)))}(${texNumber(p(i + 1)[k])} - ${texOperand(p(i)[k])})`,
        reader.d(i),
      ),
    },
  };
}

/** Row 0 or n-1 of the natural end condition: x'' = 0 at the end. */
function naturalEndRow(i: number, reader: SystemReader): RowDerivation {
  const { h, p, coefficient } = rowTools(reader);
  const first = i === 0;
  const j = first ? 0 : i - 1;
  const [a, b] = [j, j + 1];
  const rhsSymbols = (c: string): string => `3(${c}_{${b}} - ${c}_{${a}})`;
  const lhs = first ? `2h_{0} x'_{0} + h_{0} x'_{1}` : `h_{${j}} x'_{${j}} + 2h_{${j}} x'_{${i}}`;
  const coefficients = first
    ? [coefficient('b_{0}', '2h_{0}', `2\\cdot ${texOperand(h(0))}`, reader.b(0)), coefficient('c_{0}', 'h_{0}', null, reader.c(0))]
    : [
        coefficient(`a_{${i}}`, `h_{${j}}`, null, reader.a(i)),
        coefficient(`b_{${i}}`, `2h_{${j}}`, `2\\cdot ${texOperand(h(j))}`, reader.b(i)),
      ];
  const { t } = reader.input;
  return {
    title: t('stepper.rows.naturalTitle', { row: i }),
    prose: [
      paragraph(t, 'stepper.rows.natural', {
        point: math(`P_{${i}}`),
        condition: math(`x''_{[${j}]}(${first ? 0 : 1}) = 0`),
        factor: math(`h_{${j}}/2`),
      }),
    ],
    condition: [
      { lhs: `x''_{[${j}]}(${first ? 0 : 1})`, symbols: '0', lines: [] },
      { lhs, symbols: rhsSymbols('x'), lines: [] },
    ],
    coefficients,
    rhs: {
      lhs: `d_{${i}}`,
      symbols: rhsSymbols('x'),
      lines: coordinateLines(
        () => `d_{${i}}`,
        (_c, k) => `3(${texNumber(p(b)[k])} - ${texOperand(p(a)[k])})`,
        reader.d(i),
      ),
    },
  };
}

/** Row 0 or n-1 of a clamped end: m = s, the given end slope. */
function clampedRow(i: number, reader: SystemReader): RowDerivation {
  const { coefficient } = rowTools(reader);
  const first = i === 0;
  const s = first ? 's_0' : 's_1';
  const given = reader.input.curve.endSlopes[first ? 0 : 1];
  const { t } = reader.input;
  return {
    title: t('stepper.rows.clampedTitle', { row: i }),
    prose: [
      paragraph(t, 'stepper.rows.clamped', {
        point: math(`P_{${i}}`),
        given: math(`${s} = ${texPair(given)}`),
        row: math(`x'_{${i}} = ${s}`),
      }),
    ],
    condition: [{ lhs: `x'_{${i}}`, symbols: s, lines: [] }],
    coefficients: [coefficient(`b_{${i}}`, '1', null, reader.b(i))],
    rhs: { lhs: `d_{${i}}`, symbols: s, lines: coordinateLines(() => `d_{${i}}`, null, reader.d(i)) },
  };
}

/** Row 0 or n-1 of not-a-knot (n >= 4): x''' continuous at u_1 (or u_{n-2}), m_2 (or m_{n-3}) eliminated. */
function notAKnotRow(i: number, reader: SystemReader): RowDerivation {
  const { h, coefficient } = rowTools(reader);
  const { curve, solution } = reader.input;
  const first = i === 0;
  // Outer interval (at the end) and inner interval (next to it), as in the core.
  const [outer, inner] = first ? [0, 1] : [i - 1, i - 2];
  const [ho, hi] = [h(outer), h(inner)];
  const vOuter = secantSlope(curve.points, solution, outer) ?? [Number.NaN, Number.NaN];
  const vInner = secantSlope(curve.points, solution, inner) ?? [Number.NaN, Number.NaN];
  const joint = first ? 1 : i - 1;
  const span = `h_{${outer}} + h_{${inner}}`;
  const rhsSymbols = `${frac(`(h_{${outer}} + 2(${span}))\\,h_{${inner}} v_{${outer}} + h_{${outer}}^2 v_{${inner}}`, span)}`;
  const lhs = first ? `h_{1} x'_{0} + (h_{0} + h_{1})\\,x'_{1}` : `(${span})\\,x'_{${i - 1}} + h_{${inner}} x'_{${i}}`;
  const outerCoefficient = coefficient(`b_{${i}}`, `h_{${inner}}`, null, reader.b(i));
  const innerCoefficient = first
    ? coefficient('c_{0}', span, `${texNumber(ho)} + ${texOperand(hi)}`, reader.c(0))
    : coefficient(`a_{${i}}`, span, `${texNumber(ho)} + ${texOperand(hi)}`, reader.a(i));
  const { t } = reader.input;
  return {
    title: t('stepper.rows.notAKnotTitle', { row: i, knot: joint }),
    prose: [
      paragraph(t, 'stepper.rows.notAKnot', {
        knot: math(`u_{${joint}}`),
        first: math(String(Math.min(outer, inner))),
        second: math(String(Math.max(outer, inner))),
        eliminated: math(`x'_{${first ? 2 : i - 2}}`),
        row: math(String(joint)),
      }),
    ],
    condition: [
      { lhs: `x'''_{[${Math.min(outer, inner)}]}(1)`, symbols: `x'''_{[${Math.max(outer, inner)}]}(0)`, lines: [] },
      { lhs, symbols: rhsSymbols, lines: [] },
    ],
    coefficients: first ? [outerCoefficient, innerCoefficient] : [innerCoefficient, outerCoefficient],
    secants: [secantFormula(Math.min(outer, inner), reader.input), secantFormula(Math.max(outer, inner), reader.input)],
    rhs: {
      lhs: `d_{${i}}`,
      symbols: rhsSymbols,
      lines: coordinateLines(
        () => `d_{${i}}`,
        (_c, k) =>
          frac(
            `(${texNumber(ho)} + 2(${texNumber(ho)} + ${texOperand(hi)}))\\cdot ${texOperand(hi)}\\cdot ${texOperand(vOuter[k])} + ${texOperand(ho)}^2\\cdot ${texOperand(vInner[k])}`,
            `${texNumber(ho)} + ${texOperand(hi)}`,
          ),
        reader.d(i),
      ),
    },
  };
}

/** Not-a-knot with 3 points: the interpolating parabola, whose mean end slope on each interval is its secant. */
function parabolaRow(i: number, reader: SystemReader): RowDerivation {
  const { coefficient } = rowTools(reader);
  const { curve, solution } = reader.input;
  const j = i === 0 ? 0 : 1;
  const secant = secantSlope(curve.points, solution, j) ?? [Number.NaN, Number.NaN];
  const { t } = reader.input;
  return {
    title: t('stepper.rows.parabolaTitle', { row: i }),
    prose: [paragraph(t, 'stepper.rows.parabola', { u: math('u'), interval: math(String(j)) })],
    condition: [{ lhs: `x'_{${j}} + x'_{${j + 1}}`, symbols: `2 v_{${j}}`, lines: [] }],
    coefficients: [
      coefficient(`b_{${i}}`, '1', null, reader.b(i)),
      i === 0 ? coefficient('c_{0}', '1', null, reader.c(0)) : coefficient(`a_{${i}}`, '1', null, reader.a(i)),
    ],
    secants: [secantFormula(j, reader.input)],
    rhs: {
      lhs: `d_{${i}}`,
      symbols: `2 v_{${j}}`,
      lines: coordinateLines(
        () => `d_{${i}}`,
        (_c, k) => `2\\cdot ${texOperand(secant[k])}`,
        reader.d(i),
      ),
    },
  };
}
