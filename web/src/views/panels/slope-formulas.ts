/**
 * The slope formulas of finite differences and cardinal splines, which need no system: at each
 * knot the formula with the curve's numbers substituted, then the slope the core computed.
 *
 * Finite differences (MATH.md): x'_i = (x_{i+1} - x_i)/(2h_i) + (x_i - x_{i-1})/(2h_{i-1}),
 *   one-sided at the ends of an open curve: x'_0 = (x_1 - x_0)/h_0, x'_{n-1} = (x_{n-1} - x_{n-2})/h_{n-2}.
 * Cardinal with tension c: x'_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i) with the
 *   secant slopes v_i = (x_{i+1} - x_i)/h_i, ends (1 - c) v_0 and (1 - c) v_{n-2}.
 * Kochanek–Bartels with t, c, b at knot i: the outgoing slope
 *   m⁺_i = (1 − t)((1 + b)(1 + c) h_i v_{i−1} + (1 − b)(1 − c) h_{i−1} v_i)/(h_{i−1} + h_i), ends (1 − t) v;
 *   its incoming slopes are in the points table.
 * The methods whose formula is not linear in the points (the registry's `substituted: false`: the
 * cubics of a function y(x)): their formulas in symbols, the slopes as the core computed them.
 * On a closed curve every knot is interior and the indices wrap modulo n.
 */

import { type FormulaFamily, familyRow } from '../../core/methods';
import type { KnotShape, Vec2 } from '../../core/types';
import type { Translator } from '../../messages';
import { element, largestMagnitude, NumberCell, setText } from '../../ui/cells';
import { formatNumber } from '../../ui/format';
import type { VirtualRow } from './virtual-rows';

/** The methods whose slopes are explicit formulas (the registry's rows with formulas). */
export type FormulaMethod = FormulaFamily;

/** What the substitution needs: points, knots (n open, n + 1 closed), closed, tension, and Kochanek–Bartels's t, c, b of knot i. */
export interface FormulaInput {
  readonly method: FormulaMethod;
  readonly points: readonly Vec2[];
  readonly knots: ArrayLike<number>;
  readonly closed: boolean;
  readonly tension: number;
  readonly shapeAt: (knot: number) => KnotShape;
}

/** The symbolic formulas, in the course's notation (for withSubscripts). */
export function symbolicFormulas(t: Translator, method: FormulaMethod, closed: boolean): readonly string[] {
  const formulas = familyRow(method).formulas;
  if (formulas === null) return [];
  // A closed curve has no ends; the cubics of a function y(x) are never closed.
  const ends = closed && formulas.substituted ? t('formulas.closed') : t(formulas.ends);
  return [t(formulas.formula), ends];
}

/**
 * The right-hand side of the slope formula at knot i for coordinate `axis` with the numbers put
 * in, e.g. "(0.5 − (−1.5))/(2·1) + (−1.5 − (−3))/(2·1)".
 */
export function substitutedSlope(input: FormulaInput, i: number, axis: 0 | 1): string {
  const { points, knots, closed } = input;
  const n = points.length;
  const x = (j: number): number => (points[(j + n) % n] as Vec2)[axis];
  const h = (j: number): number => {
    const k = closed ? (j + n) % n : j;
    return (knots[k + 1] ?? Number.NaN) - (knots[k] ?? Number.NaN);
  };
  const difference = (j: number): string => `(${formatNumber(x(j + 1))} − ${signed(x(j))})`;
  const first = !closed && i === 0;
  const last = !closed && i === n - 1;
  if (input.method === 'finite-difference') {
    if (first) return `${difference(0)}/${signed(h(0))}`;
    if (last) return `${difference(n - 2)}/${signed(h(n - 2))}`;
    return `${difference(i)}/(2·${signed(h(i))}) + ${difference(i - 1)}/(2·${signed(h(i - 1))})`;
  }
  if (familyRow(input.method).formulas?.substituted !== true) return '';
  const shape = input.method === 'kochanek-bartels' ? input.shapeAt(i) : { tension: input.tension, continuity: 0, bias: 0 };
  const scale = `${signed(1 - shape.tension)}·`;
  if (first) return `${scale}${difference(0)}/${signed(h(0))}`;
  if (last) return `${scale}${difference(n - 2)}/${signed(h(n - 2))}`;
  const v = (j: number): number => (x(j + 1) - x(j)) / h(j);
  const before = h(i - 1);
  const after = h(i);
  const [back, ahead] =
    input.method === 'kochanek-bartels'
      ? [`(1 + ${signed(shape.bias)})(1 + ${signed(shape.continuity)})·`, `(1 − ${signed(shape.bias)})(1 − ${signed(shape.continuity)})·`]
      : ['', ''];
  return `${scale}(${back}${formatNumber(after)}·${signed(v(i - 1))} + ${ahead}${formatNumber(before)}·${signed(v(i))})/(${formatNumber(before)} + ${formatNumber(after)})`;
}

/** A number in a product or difference: negative ones in parentheses. */
function signed(value: number): string {
  const text = formatNumber(value);
  return text.startsWith('-') ? `(${text})` : text;
}

/** Row height in CSS pixels: two lines, x' and y'. */
export const FORMULA_ROW_HEIGHT_PX = 48;

/** One knot's row: x'_i = ... = value and y'_i = ... = value. */
export interface FormulaRow extends VirtualRow {
  index: number;
  readonly label: HTMLTableCellElement;
  readonly lines: readonly [FormulaLine, FormulaLine];
}

interface FormulaLine {
  /** The i of x'_i. */
  readonly subscript: HTMLElement;
  readonly substitution: HTMLElement;
  readonly value: NumberCell<HTMLSpanElement>;
}

const SLOPE_SYMBOLS = ['x′', 'y′'] as const;

export function createFormulaRow(): FormulaRow {
  const label = element('th', 'sl-index');
  label.scope = 'row';
  const formulaCell = element('td', 'sl-formula-cell');
  const valueCell = element('td', 'sl-number sl-sticky-end');
  const createLine = (axis: 0 | 1): FormulaLine => {
    const subscript = element('sub', null);
    const substitution = element('span', 'sl-substitution');
    const value = new NumberCell(element('span', null));
    value.element.dataset.axis = axis === 0 ? 'x' : 'y';
    formulaCell.append(element('div', 'sl-line', element('span', 'sl-symbol', SLOPE_SYMBOLS[axis], subscript), ' = ', substitution, ' ='));
    valueCell.append(element('div', 'sl-line', value.element));
    return { subscript, substitution, value };
  };
  const lines = [createLine(0), createLine(1)] as const;
  const tr = element('tr', 'sl-row', label, formulaCell, valueCell);
  tr.style.height = `${FORMULA_ROW_HEIGHT_PX}px`;
  return { element: tr, index: -1, label, lines };
}

/** Fills a formula row for knot `index` from `input` and the core's slopes. */
export function updateFormulaRow(row: FormulaRow, index: number, input: FormulaInput, slopes: ArrayLike<number>): void {
  if (row.index !== index) {
    row.index = index;
    row.element.dataset.row = String(index);
    setText(row.label, String(index));
    for (const line of row.lines) setText(line.subscript, String(index));
  }
  const scale = largestMagnitude(slopes, 2 * index, 1, 2);
  row.lines.forEach((line, axis) => {
    setText(line.substitution, index < input.points.length ? substitutedSlope(input, index, axis as 0 | 1) : '');
    line.value.set(slopes[2 * index + axis] ?? null, scale);
  });
}
