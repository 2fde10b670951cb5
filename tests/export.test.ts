/**
 * Exports (web/src/export): every table parses back to the core's numbers (CSV and JSON exactly,
 * LaTeX to its digits), the LaTeX matrix is the course's, the SVG path is the core's Bézier, the
 * SciPy snippet carries the exact knots, and the d3 curve it names draws what its note promises
 * (checked against d3-shape itself). Share snippets decode to the state they were made from.
 */

import * as d3 from 'd3-shape';
import { beforeAll, describe, expect, test } from 'vitest';
import { type HeldSolution, loadSplineCore, type SplineCore } from '../web/src/core';
import { DEFAULT_STATE, type EditorState, toSplineInput } from '../web/src/state/state';
import { decodeHash, decodeSettings } from '../web/src/state/url';
import { escapeMarkup } from '../web/src/ui/markup';
import { elementSnippet, embedUrl, iframeSnippet, isLockedQuery, shareLink } from '../web/src/ui/share-links';
import { chooseD3Curve, d3Snippet, scipySnippet } from '../web/src/views/export/snippets';
import { bezierPath, curveSvg } from '../web/src/views/export/svg';
import {
  bezierTable,
  coefficientsTable,
  DENSE_LATEX_LIMIT,
  exportTables,
  LATEX_DIGITS,
  slopesTable,
  systemTable,
  type Table,
  toCsv,
  toJson,
  toLatex,
} from '../web/src/views/export/tables';
import { stateWith } from './state-fixture';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** Unevenly spaced points, so that uniform, chordal and centripetal knots all differ. */
const POINTS = [
  [0, 0],
  [1, 2.5],
  [1.5, 2.7],
  [4, 1 / 3],
  [5.2, -1.1],
  [7, 0.4],
] as const;

const base: EditorState = stateWith({ points: POINTS, knots: [0, 1, 2, 3, 4, 5] });

/** A named state of each method, parametrization and closure the exports treat differently. */
const CASES: Record<string, EditorState> = {
  'natural, uniform, open': base,
  'clamped, chordal, open': stateWith(
    {
      end: 'clamped',
      parametrization: 'chordal',
      endSlopes: [
        [0.5, 2],
        [1, -0.25],
      ],
    },
    base,
  ),
  'not-a-knot, centripetal, open': stateWith({ end: 'not-a-knot', parametrization: 'centripetal' }, base),
  'natural, uniform, closed': stateWith({ closed: true, knots: [0, 1, 2, 3, 4, 5, 6] }, base),
  'natural, chordal, closed': stateWith({ closed: true, parametrization: 'chordal', knots: [0, 1, 2, 3, 4, 5, 6] }, base),
  'cardinal 0.5, uniform, open': stateWith({ family: 'cardinal', tension: 0.5 }, base),
  'cardinal 0.3, uniform, closed': stateWith({ family: 'cardinal', tension: 0.3, closed: true, knots: [0, 1, 2, 3, 4, 5, 6] }, base),
  'cardinal 0, centripetal, open': stateWith({ family: 'cardinal', tension: 0, parametrization: 'centripetal' }, base),
  'cardinal 0, chordal, closed': stateWith(
    {
      family: 'cardinal',
      tension: 0,
      parametrization: 'chordal',
      closed: true,
      knots: [0, 1, 2, 3, 4, 5, 6],
    },
    base,
  ),
  'cardinal 0.5, custom, open': stateWith(
    { family: 'cardinal', tension: 0.5, parametrization: 'custom', knots: [0, 0.5, 2, 2.25, 4, 7] },
    base,
  ),
  'finite differences, uniform, open': stateWith({ family: 'finite-difference' }, base),
  'finite differences, chordal, open': stateWith({ family: 'finite-difference', parametrization: 'chordal' }, base),
};

function solved(state: EditorState): HeldSolution {
  return core.solver().solve(toSplineInput(state.curve));
}

/** The cells of a CSV text (no quoting is needed for numbers and keys). */
function parseCsv(text: string): string[][] {
  expect(text.endsWith('\r\n')).toBe(true);
  return text
    .slice(0, -2)
    .split('\r\n')
    .map((line) => line.split(','));
}

/** Numbers of a LaTeX cell such as "$-1.5 \times 10^{-7}$". */
function latexValue(cell: string): number {
  const match = /^\$(-?\d+(?:\.\d+)?)(?: \\times 10\^\{(-?\d+)\})?\$$/.exec(cell.trim());
  if (match === null) throw new Error(`not a LaTeX number: ${cell}`);
  return Number(match[1]) * 10 ** Number(match[2] ?? 0);
}

/** Equal to LATEX_DIGITS significant digits (relative half a unit in the last digit, or absolute near 0). */
function expectRounded(actual: number, expected: number): void {
  const tolerance = 0.5 * 10 ** (1 - LATEX_DIGITS) * Math.max(Math.abs(expected), Number.MIN_VALUE) * (1 + 1e-9);
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(tolerance);
}

describe.each(Object.entries(CASES))('%s', (_, state) => {
  test('CSV, JSON and LaTeX of every table parse back to the same numbers', () => {
    const solution = solved(state);
    const tables = exportTables(state.curve, solution);
    expect(tables.map((table) => table.id)).toEqual(
      solution.system === null ? ['slopes', 'coefficients', 'bezier'] : ['slopes', 'coefficients', 'bezier', 'system'],
    );
    for (const table of tables) {
      const [header, ...lines] = parseCsv(toCsv(table));
      expect(header).toEqual(table.columns.map((column) => column.key));
      expect(lines.map((line) => line.map(Number))).toEqual(table.rows);

      const json = JSON.parse(toJson(table)) as { table: string; rows: Record<string, number>[] };
      expect(json.table).toBe(table.id);
      expect(json.rows.map((row) => table.columns.map((column) => row[column.key]))).toEqual(table.rows);

      if (table.id !== 'system') {
        const rows = toLatex(table)
          .split('\n')
          .filter((line) => line.trim().startsWith('$') && !line.includes('$i$') && line.trim().endsWith('\\\\'))
          .map((line) => line.trim().slice(0, -2).split(' & ').map(latexValue));
        expect(rows).toHaveLength(table.rows.length);
        for (const [i, row] of rows.entries())
          for (const [j, value] of row.entries()) expectRounded(value, table.rows[i]?.[j] ?? Number.NaN);
      }
    }
  });

  test('the tables hold the points, knots, slopes and Hermite coefficients of the core', () => {
    const solution = solved(state);
    const slopes = slopesTable(state.curve, solution);
    slopes.rows.forEach(([i = -1, u, x, y, dx, dy]) => {
      expect([u, x, y, dx, dy]).toEqual([
        solution.knots[i],
        POINTS[i]?.[0],
        POINTS[i]?.[1],
        solution.slopes[2 * i],
        solution.slopes[2 * i + 1],
      ]);
    });
    // a0 = x_i and a1 = x'_i h_i (MATH.md, the Hermite form), for x and for y.
    coefficientsTable(state.curve, solution).rows.forEach(([i = -1, a0x, a1x, , , a0y, a1y]) => {
      const h = (solution.knots[i + 1] ?? Number.NaN) - (solution.knots[i] ?? Number.NaN);
      expect(a0x).toBe(POINTS[i]?.[0]);
      expect(a0y).toBe(POINTS[i]?.[1]);
      expect(a1x).toBeCloseTo((solution.slopes[2 * i] ?? Number.NaN) * h, 12);
      expect(a1y).toBeCloseTo((solution.slopes[2 * i + 1] ?? Number.NaN) * h, 12);
    });
  });

  test("the Bézier table: each interval's B0..B3 in Bernstein form pass through the core's curve", () => {
    const solution = solved(state);
    for (const [i = -1, ...numbers] of bezierTable(state.curve, solution).rows) {
      for (const ubar of [0, 0.25, 0.5, 0.8, 1]) {
        const bernstein = [(1 - ubar) ** 3, 3 * ubar * (1 - ubar) ** 2, 3 * ubar ** 2 * (1 - ubar), ubar ** 3];
        const point = [0, 1].map((axis) => bernstein.reduce((sum, weight, k) => sum + weight * (numbers[2 * k + axis] ?? NaN), 0));
        const { value } = solution.evaluate(i, ubar);
        expect(point[0]).toBeCloseTo(value[0], 10);
        expect(point[1]).toBeCloseTo(value[1], 10);
      }
    }
  });

  test("the SVG path is the core's Bézier, y negated, with every control point", () => {
    const solution = solved(state);
    const svg = curveSvg(state.curve.points, solution, state.curve.closed, 'test');
    const path = /<path d="([^"]*)"/.exec(svg)?.[1] ?? '';
    expect(path).toBe(bezierPath(solution, state.curve.closed));
    const numbers = path.replace(/[MCZ]/g, ' ').trim().split(/\s+/).map(Number);
    const expected: number[] = [solution.bezier[0] ?? NaN, -(solution.bezier[1] ?? NaN)];
    for (let i = 0; i < solution.intervalCount; i++) {
      for (let k = 1; k < 4; k++) expected.push(solution.bezier[8 * i + 2 * k] ?? NaN, -(solution.bezier[8 * i + 2 * k + 1] ?? NaN));
    }
    expect(numbers).toEqual(expected.map((value) => (Object.is(value, -0) ? 0 : value)));
    expect(svg.match(/<circle /g)).toHaveLength(POINTS.length);
    expect(path.endsWith('Z')).toBe(state.curve.closed);
  });

  test('the handout SVG adds axes with their values, the labels P₀… and one tangent handle per knot; the plain one has none', () => {
    const solution = solved(state);
    const plain = curveSvg(state.curve.points, solution, state.curve.closed, 'test');
    expect(plain).not.toMatch(/<line |<text /);
    const handout = curveSvg(state.curve.points, solution, state.curve.closed, 'test', { details: true });
    // The curve is still the core's.
    expect(/<path d="([^"]*)"/.exec(handout)?.[1]).toBe(bezierPath(solution, state.curve.closed));
    const group = (name: string): string => new RegExp(`<g class="${name}"[^>]*>([\\s\\S]*?)</g>`).exec(handout)?.[1] ?? '';
    expect(group('point-labels').match(/<text /g)).toHaveLength(POINTS.length);
    expect(group('point-labels')).toContain('>P₀<');
    expect(group('tangent-handles').match(/<line /g)).toHaveLength(solution.pointCount);
    // Two axis lines and their ticks; the values are nice numbers, y the spline's (upwards).
    expect((group('axes').match(/<line /g) ?? []).length).toBeGreaterThan(2);
    const values = [...group('axis-values').matchAll(/>([^<]+)</g)].map((match) => Number(match[1]));
    expect(values.length).toBeGreaterThan(2);
    for (const value of values) expect(Number.isFinite(value)).toBe(true);
    // Every handle is the segment from B2 of the interval before the knot to B1 of the one after.
    const first = /<line x1="([^"]+)" y1="([^"]+)" x2="([^"]+)" y2="([^"]+)"/.exec(group('tangent-handles'))?.slice(1).map(Number);
    const b = solution.bezier;
    expect(first?.[2]).toBe(b[2]);
    expect(first?.[3]).toBe(-(b[3] as number));
  });

  test('the SciPy snippet has the exact knots, points, end condition or slopes', () => {
    const solution = solved(state);
    const { code } = scipySnippet(state.curve, solution);
    const u = /^u = np\.array\(\[(.*)\]\)$/m.exec(code)?.[1]?.split(', ').map(Number);
    expect(u).toEqual(Array.from(solution.knots));
    const arrays = [...code.matchAll(/= np\.array\(\[\n((?: {4}\[.*\],\n)+)\]\)/g)].map((match) =>
      (match[1] ?? '')
        .trim()
        .split('\n')
        .map((line) => JSON.parse(line.trim().replace(/,$/, '')) as number[]),
    );
    const closedPoints = state.curve.closed ? [...POINTS, POINTS[0]] : POINTS;
    expect(arrays[0]).toEqual(closedPoints);
    if (state.curve.family === 'natural') {
      const expected = state.curve.closed
        ? '"periodic"'
        : state.curve.end === 'clamped'
          ? '((1, [0.5, 2]), (1, [1, -0.25]))'
          : `"${state.curve.end}"`;
      expect(code).toContain(`CubicSpline(u, points, bc_type=${expected})`);
    } else {
      const slopes = Array.from({ length: POINTS.length }, (_, i) => [solution.slopes[2 * i], solution.slopes[2 * i + 1]]);
      expect(arrays[1]).toEqual(state.curve.closed ? [...slopes, slopes[0]] : slopes);
      expect(code).toContain('CubicHermiteSpline(u, points, slopes)');
    }
  });

  test('the d3 curve named in the snippet draws what its note says', () => {
    const solution = solved(state);
    const choice = chooseD3Curve(state.curve);
    const { code, note } = d3Snippet(state.curve, solution);
    const expression = choice.parameter === null ? choice.curve : `${choice.curve}.${choice.parameter.name}(${choice.parameter.value})`;
    expect(code).toContain(`line().curve(${expression})(points)`);
    expect(code).toContain(note);

    let factory: d3.CurveFactory = d3[choice.curve] as d3.CurveFactory;
    if (choice.parameter?.name === 'tension') factory = (d3[choice.curve] as d3.CurveCardinalFactory).tension(choice.parameter.value);
    if (choice.parameter?.name === 'alpha') factory = (d3[choice.curve] as d3.CurveCatmullRomFactory).alpha(choice.parameter.value);
    const drawn = d3Segments(factory, choice.repeatFirstPoint ? [...POINTS, POINTS[0]] : [...POINTS]);
    // d3's closed curves start drawing at another point: align the segment that ends at P_1.
    const offset = state.curve.closed
      ? Math.max(
          drawn.findIndex(([, , , , x, y]) => x === POINTS[1][0] && y === POINTS[1][1]),
          0,
        )
      : 0;
    const segments = drawn.map((_, i) => drawn[(i + offset) % drawn.length] ?? []);
    const ours = Array.from({ length: solution.intervalCount }, (_, i) => Array.from(solution.bezier.subarray(8 * i + 2, 8 * i + 8)));
    const compared =
      choice.agreement === 'all' ? ours.map((_, i) => i) : choice.agreement === 'interior' ? ours.map((_, i) => i).slice(1, -1) : [];
    expect(segments).toHaveLength(ours.length);
    for (const i of compared) for (const [k, value] of (segments[i] ?? []).entries()) expect(value).toBeCloseTo(ours[i]?.[k] ?? NaN, 9);
    if (choice.agreement !== 'all') {
      // The note is right that something differs: some segment is not ours.
      const differs = ours.some((segment, i) => segment.some((value, k) => Math.abs(value - (segments[i]?.[k] ?? NaN)) > 1e-6));
      expect(differs).toBe(true);
    }
  });

  test('the link, the iframe and the element snippet open the same state', () => {
    const app = new URL('https://course.example/spline-lab/');
    const link = new URL(shareLink(app, state, { locked: false }));
    expect(link.origin + link.pathname).toBe(app.href);
    expect(link.search).toBe('');
    expect(decodeHash(link.hash)).toEqual({ ok: true, state });
    // An exercise's link keeps the lock, beside the page's other parameters, and only once.
    const exercise = new URL(shareLink(new URL('https://course.example/spline-lab/index.html?lang=en&locked'), state, { locked: true }));
    expect(exercise.search).toBe('?lang=en&locked');
    expect(isLockedQuery(exercise.searchParams)).toBe(true);
    expect(new URL(shareLink(exercise, state, { locked: false })).search).toBe('?lang=en');
    expect(isLockedQuery(new URLSearchParams('locked=false'))).toBe(false);

    const iframe = iframeSnippet(app, state, { locked: true });
    const src = unescapeMarkup(/<iframe src="([^"]*)"/.exec(iframe)?.[1] ?? '');
    expect(src).toBe(embedUrl(app, state, { locked: true }));
    const frame = new URL(src);
    expect(frame.pathname).toBe('/spline-lab/embed.html');
    expect(frame.search).toBe('?locked');
    expect(decodeHash(frame.hash)).toEqual({ ok: true, state });
    expect(iframe).toContain('event.origin !== "https://course.example"');

    const element = elementSnippet(app, state, { locked: false });
    expect(element).toContain('<script type="module" src="https://course.example/spline-lab/spline-lab.js"></script>');
    const attributes = [...element.matchAll(/^ {2}([a-z-]+)="([^"]*)"$/gm)].map((match): [string, string] => [
      match[1] ?? '',
      unescapeMarkup(match[2] ?? ''),
    ]);
    expect(decodeSettings(attributes, DEFAULT_STATE)).toEqual({ ok: true, state });
    expect(element).not.toContain('locked');
  });
});

/** The cubic segments a d3 curve draws: per segment [B1x, B1y, B2x, B2y, B3x, B3y]. */
function d3Segments(curve: d3.CurveFactory, points: [number, number][] | readonly (readonly [number, number])[]): number[][] {
  const segments: number[][] = [];
  let current: [number, number] = [NaN, NaN];
  const context = {
    moveTo: (x: number, y: number) => {
      current = [x, y];
    },
    lineTo: (x: number, y: number) => {
      // A straight segment (closing lines of zero length are skipped).
      if (x !== current[0] || y !== current[1]) segments.push([current[0], current[1], x, y, x, y]);
      current = [x, y];
    },
    bezierCurveTo: (x1: number, y1: number, x2: number, y2: number, x: number, y: number) => {
      segments.push([x1, y1, x2, y2, x, y]);
      current = [x, y];
    },
    closePath: () => undefined,
  };
  d3
    .line()
    .curve(curve)
    .context(context as unknown as CanvasRenderingContext2D)(points.map(([x, y]) => [x, y]));
  return segments;
}

function unescapeMarkup(text: string): string {
  return text.replace(/&(amp|lt|gt|quot|#39);/g, (_, name: string) => ({ amp: '&', lt: '<', gt: '>', quot: '"', '#39': "'" })[name] ?? '');
}

describe('LaTeX of the system', () => {
  test("the uniform natural spline is the course's matrix [2 1; 1 4 1; ...; 1 2] with d = 3(x_{i+1} - x_{i-1})", () => {
    const table = systemTable(base.curve, solved(base)) as Table;
    const latex = toLatex(table);
    expect(latex).toContain(`\\left[\\begin{array}{${'c'.repeat(POINTS.length)}|cc}`);
    const rows = latex
      .split('\n')
      .filter((line) => line.trim().endsWith('\\\\'))
      .map((line) =>
        line
          .trim()
          .slice(0, -2)
          .split(' & ')
          .map((cell) => latexValue(`$${cell.trim()}$`)),
      );
    const n = POINTS.length;
    const x = POINTS.map(([px]) => px);
    const y = POINTS.map(([, py]) => py);
    rows.forEach((row, i) => {
      const expected: number[] = Array.from({ length: n }, (_, j) =>
        j === i ? (i === 0 || i === n - 1 ? 2 : 4) : Math.abs(i - j) === 1 ? 1 : 0,
      );
      const previous = Math.max(i - 1, 0);
      const next = Math.min(i + 1, n - 1);
      expected.push(3 * ((x[next] ?? NaN) - (x[previous] ?? NaN)), 3 * ((y[next] ?? NaN) - (y[previous] ?? NaN)));
      for (const [j, value] of row.entries()) expectRounded(value, expected[j] ?? NaN);
    });
    expect(rows).toHaveLength(n);
  });

  test('a closed curve has its corner entries', () => {
    const state = CASES['natural, uniform, closed'] as EditorState;
    const rows = toLatex(systemTable(state.curve, solved(state)) as Table)
      .split('\n')
      .filter((line) => line.trim().endsWith('\\\\'))
      .map((line) =>
        line
          .trim()
          .slice(0, -2)
          .split(' & ')
          .map((cell) => latexValue(`$${cell.trim()}$`)),
      );
    const n = POINTS.length;
    expect(rows[0]?.slice(0, n)).toEqual([4, 1, 0, 0, 0, 1]);
    expect(rows[n - 1]?.slice(0, n)).toEqual([1, 0, 0, 0, 1, 4]);
  });

  test(`beyond ${DENSE_LATEX_LIMIT} unknowns it is a table of the bands, which parses back`, () => {
    const points = Array.from({ length: DENSE_LATEX_LIMIT + 8 }, (_, i) => [i, Math.sin(i) * 1e-5] as const);
    const state: EditorState = stateWith({ points, knots: points.map((_, i) => i) });
    const table = systemTable(state.curve, solved(state)) as Table;
    const rows = toLatex(table)
      .split('\n')
      .filter((line) => line.trim().startsWith('$') && !line.includes('$i$'))
      .map((line) => line.trim().slice(0, -2).split(' & ').map(latexValue));
    expect(rows).toHaveLength(points.length);
    for (const [i, row] of rows.entries()) for (const [j, value] of row.entries()) expectRounded(value, table.rows[i]?.[j] ?? NaN);
  });

  test('finite differences and cardinal have no system to export', () => {
    const state = CASES['cardinal 0.5, uniform, open'] as EditorState;
    expect(systemTable(state.curve, solved(state))).toBeNull();
  });
});

test('markup escaping covers every character that could end an attribute or start a tag', () => {
  expect(escapeMarkup(`<a href="x" title='y'>&</a>`)).toBe('&lt;a href=&quot;x&quot; title=&#39;y&#39;&gt;&amp;&lt;/a&gt;');
});
