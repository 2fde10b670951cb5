/**
 * The B-spline's exports (issue 27, item 5) against the core: the tables carry the knot vector,
 * control points and weights exactly (CSV back to the same numbers); each Bézier span and each
 * span's a0..a3 agrees with the curve that de Boor's algorithm evaluates at the span's ends (an
 * independent reading of the same curve, to 1e-12); the SVG draws the cubic's exact Bézier spans
 * and the circle's points at radius 1; the SciPy code carries the exact knots and weights.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { type BSplineCore, type BSplineCurve, loadBSplineCore, loadSplineCore, type Vec2 } from '../web/src/core';
import { setBSplineInterpolate } from '../web/src/state/bspline';
import { DEFAULT_STATE } from '../web/src/state/state';
import { bsplineSnippet } from '../web/src/views/export/snippets';
import { bsplinePath, curveSvg } from '../web/src/views/export/svg';
import {
  bsplineBezierTable,
  bsplineControlTable,
  bsplineKnotsTable,
  bsplineSpansTable,
  exportTables,
  type Table,
  toCsv,
  toLatex,
} from '../web/src/views/export/tables';
import { expectClose } from './core/helpers';
import { stateWith } from './state-fixture';

const TOLERANCE = 1e-12;

let bsplines: BSplineCore;
beforeAll(async () => {
  bsplines = await loadBSplineCore();
});

const POINTS: readonly Vec2[] = [
  [0, 0],
  [1, 2.5],
  [1.5, -1],
  [4, 0.5],
  [5, 3],
  [7.5, 1],
];

/** The rows of a table's CSV, parsed back. */
function csvRows(table: Table): number[][] {
  return toCsv(table)
    .trim()
    .split('\r\n')
    .slice(1)
    .map((line) => line.split(',').map(Number));
}

/** C(u) of the curve by de Boor's algorithm. */
function deBoor(curve: BSplineCurve, u: number): Vec2 {
  return curve.deBoor(u).point;
}

describe('the B-spline tables', () => {
  test('knots, control points and weights come back exactly from CSV', () => {
    const curve = bsplines.curve({ degree: 2, kind: 'clamped', control: POINTS, weights: [1, 0.5, 2, 1, 1, 3] });
    expect(csvRows(bsplineKnotsTable(DEFAULT_STATE.curve, curve)).map(([, u]) => u)).toEqual(curve.knots);
    const control = csvRows(bsplineControlTable(DEFAULT_STATE.curve, curve));
    expect(control.map(([, x, y]) => [x, y])).toEqual(POINTS);
    expect(control.map(([, , , w]) => w)).toEqual([1, 0.5, 2, 1, 1, 3]);
    expect(toLatex(bsplineControlTable(DEFAULT_STATE.curve, curve))).toContain(
      '% B-spline control points and weights: degree 2, clamped knot vector, rational (NURBS) (Spline Lab)',
    );
  });

  test.each([1, 2, 3, 4, 5])('degree %i: each Bézier span starts and ends on the curve de Boor evaluates', (degree) => {
    const weights = POINTS.map((_, i) => 1 + 0.25 * i);
    const curve = bsplines.curve({ degree, kind: 'clamped', control: POINTS, weights });
    const rows = csvRows(bsplineBezierTable(DEFAULT_STATE.curve, curve));
    expect(rows).toHaveLength(curve.bezierSpans().length);
    for (const [, start = 0, end = 0, ...points] of rows) {
      const first = points.slice(0, 2);
      const last = points.slice(-3, -1);
      expectClose(first, deBoor(curve, start), `B_0 of the span from ${start}`, TOLERANCE);
      expectClose(
        last,
        end === curve.domain[1] ? (curve.points([end])[0]?.value ?? []) : deBoor(curve, end),
        `B_p of the span to ${end}`,
        TOLERANCE,
      );
    }
  });

  test("the interpolating cubic's a0..a3: C(u_k), h C′(u_k) and C(u_(k+1)) of its spans", () => {
    const state = setBSplineInterpolate(stateWith({ parametrization: 'chordal' }), 'not-a-knot');
    const curve = bsplines.interpolate({ points: POINTS, parametrization: 'chordal', end: 'not-a-knot' }).curve;
    const table = bsplineSpansTable(state.curve, curve);
    if (table === null) throw new Error('a polynomial cubic has spans');
    expect(table.description).toBe('cubic B-spline through the points, not-a-knot, chordal knots');
    const inner = [...new Set(curve.knots)];
    csvRows(table).forEach(([k = 0, h = 0, a0x = 0, a1x = 0, a2x = 0, a3x = 0, a0y = 0, a1y = 0, a2y = 0, a3y = 0]) => {
      const [start = 0, end = 0] = [inner[k], inner[k + 1]];
      expect(h).toBeCloseTo(end - start, 14);
      const [at] = curve.points([start]);
      const [to] = curve.points([end]);
      expectClose([a0x, a0y], at?.value ?? [], `a0 of span ${k}`, TOLERANCE);
      expectClose([a1x / h, a1y / h], at?.first ?? [], `a1/h of span ${k}`, 1e-11);
      expectClose([a0x + a1x + a2x + a3x, a0y + a1y + a2y + a3y], to?.value ?? [], `the end of span ${k}`, TOLERANCE);
    });
    // A rational curve has no a0..a3, and exportTables leaves the table out.
    const rational = bsplines.circle([0, 0], 1);
    expect(bsplineSpansTable(DEFAULT_STATE.curve, rational)).toBeNull();
  });

  test('exportTables adds the B-spline tables only with the B-spline', async () => {
    const solution = (await loadSplineCore()).solve({ points: POINTS });
    const curve = bsplines.curve({ degree: 3, kind: 'clamped', control: POINTS });
    expect(exportTables(DEFAULT_STATE.curve, solution).map((table) => table.id)).toEqual(['slopes', 'coefficients', 'bezier', 'system']);
    expect(exportTables(DEFAULT_STATE.curve, solution, { state: DEFAULT_STATE.curve, curve }).map((table) => table.id)).toEqual([
      'slopes',
      'coefficients',
      'bezier',
      'system',
      'bspline-knots',
      'bspline-control',
      'bspline-bezier',
      'bspline-spans',
    ]);
  });
});

describe('the B-spline in the SVG and in SciPy code', () => {
  test("a cubic's path is its exact Bézier spans; the circle's points lie at radius 1", async () => {
    const cubic = bsplines.curve({ degree: 3, kind: 'clamped', control: POINTS });
    const numbers = bsplinePath(cubic).replace(/[MC]/g, ' ').trim().split(/\s+/).map(Number);
    const spans = cubic.bezierSpans();
    const expected = spans.flatMap((span, s) => (s === 0 ? span.points : span.points.slice(1))).flatMap(([x, y]) => [x, -y + 0]);
    expect(numbers).toEqual(expected);
    const circle = bsplines.circle([0, 0], 1);
    const path = bsplinePath(circle);
    expect(path.startsWith('M ')).toBe(true);
    const points = path.replace(/[ML]/g, ' ').trim().split(/\s+/).map(Number);
    expect(points.length).toBeGreaterThan(100);
    for (let k = 0; k < points.length; k += 2)
      expect(Math.abs(Math.hypot(points[k] ?? NaN, points[k + 1] ?? NaN) - 1)).toBeLessThan(TOLERANCE);
    const solution = (await loadSplineCore()).solve({ points: POINTS });
    const svg = curveSvg(POINTS, solution, false, 'curve', { details: false, bspline: cubic });
    expect(svg).toContain('<polyline class="control-polygon"');
    expect(curveSvg(POINTS, solution, false, 'curve')).not.toContain('bspline');
  });

  test('the SciPy code has the exact knots, control points and weights', () => {
    const circle = bsplines.circle([0, 0], 1);
    const { code } = bsplineSnippet(circle, DEFAULT_STATE.curve, null);
    expect(code).toContain(`t = np.array([${circle.knots.map(String).join(', ')}])`);
    expect(code).toContain(`w = np.array([${circle.weights.map(String).join(', ')}])`);
    expect(code).toContain('denominator = BSpline(t, w, k)');
    const state = setBSplineInterpolate(DEFAULT_STATE, 'natural');
    const interpolation = bsplines.interpolate({ points: POINTS, end: 'natural' });
    const natural = bsplineSnippet(interpolation.curve, { ...state.curve, points: POINTS }, interpolation.parameters).code;
    expect(natural).toContain(`u = np.array([${interpolation.parameters.map(String).join(', ')}])`);
    expect(natural).toContain('through = make_interp_spline(u, points, k=3, bc_type="natural")');
    expect(natural).not.toContain('denominator');
  });
});
