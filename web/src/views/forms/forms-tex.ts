/**
 * The TeX of the Forms panel: each form of the interval's cubic as a column of (x, y) pairs, the
 * basis matrices between them first in symbols (with h_i where the knots enter) and then with the
 * core's numbers, de Casteljau's levels, and a B-spline segment's Bézier conversion. Built only
 * from our templates and numbers formatted by ui/tex.ts.
 */
import type { Basis, BSplineSegmentBezier, CubicForms, DeCasteljauConstruction, Vec2 } from '../../core';
import { bmatrix, texNumber, texPair } from '../../ui/tex';

/** The largest |x| or |y| of `points`: the scale below which a computed value is rounding noise. */
function scaleOf(points: readonly Vec2[]): number {
  return Math.max(0, ...points.flatMap(([x, y]) => [Math.abs(x), Math.abs(y)]));
}

/** A column of symbols. */
function symbols(entries: readonly string[]): string {
  return bmatrix(entries.map((entry) => [entry]));
}

/** A column of (x, y) pairs, rounded as the panels round them. */
function pairs(points: readonly Vec2[]): string {
  const scale = scaleOf(points);
  return bmatrix(points.map((point) => [texPair(point, scale)]));
}

/** A matrix of the core's numbers. */
function numbers(matrix: Basis): string {
  const scale = Math.max(0, ...matrix.flat().map(Math.abs));
  return bmatrix(matrix.map((row) => row.map((value) => texNumber(value, scale))));
}

/** P_index, with the number in. */
function point(index: number): string {
  return `P_{${index}}`;
}

/**
 * The Hermite form's symbols: P_i, P_{i+1}, m_i, m_{i+1} (`next` is i + 1, or 0 where a closed
 * curve's last interval ends); with one-sided slopes (Kochanek–Bartels) m⁺_i and m⁻_{i+1}, the
 * slopes the interval starts and ends with.
 */
function hermiteSymbols(i: number, next: number, oneSided: boolean): string[] {
  const [start, end] = oneSided ? ['m^+', 'm^-'] : ['m', 'm'];
  return [point(i), point(next), `${start}_{${i}}`, `${end}_{${next}}`];
}

const POWER_SYMBOLS = ['a_0', 'a_1', 'a_2', 'a_3'];
const BEZIER_SYMBOLS = ['B_0', 'B_1', 'B_2', 'B_3'];

/** G_H = (P_i, P_{i+1}, m_i, m_{i+1}) with the curve's numbers. */
export function hermiteTex(forms: CubicForms, next: number, oneSided: boolean): string {
  const { start, end, startSlope, endSlope } = forms.hermite;
  const scale = scaleOf([start, end]);
  const slopeScale = scaleOf([startSlope, endSlope]);
  const column = bmatrix([
    [texPair(start, scale)],
    [texPair(end, scale)],
    [texPair(startSlope, slopeScale)],
    [texPair(endSlope, slopeScale)],
  ]);
  return `G_H = ${symbols(hermiteSymbols(forms.interval, next, oneSided))} = ${column}`;
}

/** h_i with its number: the interval's length in u. */
export function intervalLengthTex(forms: CubicForms): string {
  return `h_{${forms.interval}} = u_{${forms.interval + 1}} - u_{${forms.interval}} = ${texNumber(forms.h)}`;
}

/** a = M_H(h_i) G_H in symbols, M_H written out (MATH.md's coefficients as a matrix). */
export function hermiteToPowerSymbolsTex(i: number, next: number, oneSided: boolean): string {
  const h = `h_{${i}}`;
  const matrix = bmatrix([
    ['1', '0', '0', '0'],
    ['0', '0', h, '0'],
    ['-3', '3', `-2${h}`, `-${h}`],
    ['2', '-2', h, h],
  ]);
  return `${symbols(POWER_SYMBOLS)} = ${matrix} ${symbols(hermiteSymbols(i, next, oneSided))}`;
}

/** M_H(h_i) with the number of h_i in, and the coefficients it gives. */
export function hermiteToPowerNumbersTex(forms: CubicForms): string {
  return `M_H = ${numbers(forms.hermiteToPower)},\\quad ${symbols(POWER_SYMBOLS)} = ${pairs(forms.power)}`;
}

/** B = M_HB(h_i) G_H in symbols: B1 = P_i + h_i m_i / 3, B2 = P_{i+1} - h_i m_{i+1} / 3. */
export function hermiteToBezierSymbolsTex(i: number, next: number, oneSided: boolean): string {
  const third = `\\tfrac{h_{${i}}}{3}`;
  const matrix = bmatrix([
    ['1', '0', '0', '0'],
    ['1', '0', third, '0'],
    ['0', '1', '0', `-${third}`],
    ['0', '1', '0', '0'],
  ]);
  return `${symbols(BEZIER_SYMBOLS)} = ${matrix} ${symbols(hermiteSymbols(i, next, oneSided))}`;
}

/** M_HB(h_i) with its numbers, and the Bézier points it gives. */
export function hermiteToBezierNumbersTex(forms: CubicForms): string {
  return `M_{HB} = ${numbers(forms.hermiteToBezier)},\\quad ${symbols(BEZIER_SYMBOLS)} = ${pairs(forms.bezier)}`;
}

/** a = M_B B: the Bernstein polynomials in the power basis, the same for every interval. */
export function bezierToPowerTex(forms: CubicForms): string {
  return `${symbols(POWER_SYMBOLS)} = ${numbers(forms.bezierToPower)} ${symbols(BEZIER_SYMBOLS)}`;
}

/** The rule of every level: B_k^{(l+1)} = (1 - ū) B_k^{(l)} + ū B_{k+1}^{(l)}, with ū's number. */
export function deCasteljauRuleTex(ubar: number): string {
  return `B^{(l+1)}_k = (1 - \\bar u)\\, B^{(l)}_k + \\bar u\\, B^{(l)}_{k+1},\\quad \\bar u = ${texNumber(ubar)}`;
}

/** The two levels and the point, each as a row of pairs. */
export function deCasteljauLevelsTex(construction: DeCasteljauConstruction): string {
  const scale = scaleOf(construction.control);
  const row = (points: readonly Vec2[]): string => points.map((p) => texPair(p, scale)).join(',\\ ');
  return `\\begin{aligned}B^{(1)} &= ${row(construction.first)} \\\\ B^{(2)} &= ${row(construction.second)} \\\\ P(\\bar u) = B^{(3)} &= ${texPair(construction.point, scale)}\\end{aligned}`;
}

/** B = M_SB D for the B-spline segment drawn by P_{k}..P_{k+3} (n points), M_SB written with its sixths. */
export function bsplineBezierTex(segment: BSplineSegmentBezier, first: number, pointCount: number): string {
  const sixths = bmatrix(segment.toBezier.map((row) => row.map((value) => texNumber(6 * value))));
  const control = symbols([0, 1, 2, 3].map((j) => point((first + j) % pointCount)));
  return `${symbols(BEZIER_SYMBOLS)} = \\frac{1}{6} ${sixths} ${control}`;
}

/** The segment's control points and the Bézier points they give. */
export function bsplineNumbersTex(segment: BSplineSegmentBezier): string {
  return `${pairs(segment.control)} \\;\\mapsto\\; ${symbols(BEZIER_SYMBOLS)} = ${pairs(segment.bezier)}`;
}
