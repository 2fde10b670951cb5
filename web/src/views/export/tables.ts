/**
 * The numbers of a solved curve as tables (the slopes, the coefficients, the Bézier control points,
 * the tridiagonal system; with the B-spline panel in use, the B-spline's knot vector, control
 * points and weights, Bézier spans and each cubic span's a0..a3)
 * and each table as CSV, JSON and LaTeX. Pure functions of the solution: CSV and JSON carry every
 * number at full precision (JavaScript's shortest round-trip form), LaTeX at LATEX_DIGITS
 * significant digits for a document.
 */
import type { BSplineCurve } from '../../core/bspline';
import { NUMBERS_PER_INTERVAL } from '../../core/layout';
import type { Solution } from '../../core/types';
import { type CurveState, methodOf } from '../../state/state';
import { formatExact } from '../../state/url';
import { formatNumber } from '../../ui/format';

export type TableId = 'slopes' | 'coefficients' | 'bezier' | 'system' | BSplineTableId;

/** The B-spline's tables. */
export type BSplineTableId = 'bspline-knots' | 'bspline-control' | 'bspline-bezier' | 'bspline-spans';

export const BSPLINE_TABLE_IDS: readonly BSplineTableId[] = ['bspline-knots', 'bspline-control', 'bspline-bezier', 'bspline-spans'];

export interface TableColumn {
  /** The CSV header and JSON key, e.g. "a1_x". */
  readonly key: string;
  /** The LaTeX header (math mode), e.g. "a_{1,x}". */
  readonly latex: string;
  /** Whole numbers (indices), written without digits limits in LaTeX too. */
  readonly index?: boolean;
}

export interface Table {
  readonly id: TableId;
  /** For people: "Slopes", "Coefficients", "Tridiagonal system". */
  readonly title: string;
  readonly columns: readonly TableColumn[];
  readonly rows: readonly (readonly number[])[];
  /** What the numbers are, e.g. "natural, uniform knots, open". */
  readonly description: string;
}

/** Significant digits of the numbers in LaTeX exports. */
export const LATEX_DIGITS = 6;

/** Up to this many unknowns the LaTeX system is the full augmented matrix; beyond, its three bands. */
export const DENSE_LATEX_LIMIT = 12;

const CUBIC_TERMS = 4;

/** "natural, chordal knots, closed": the curve in the exports' English comments and captions. */
export function describeCurve(curve: CurveState): string {
  const method = curve.family === 'cardinal' ? `cardinal (c = ${formatNumber(curve.tension)})` : methodOf(curve);
  return `${method}, ${curve.mode === 'function' ? 'knots u_i = x_i (function y(x))' : `${curve.parametrization} knots`}, ${curve.closed ? 'closed' : 'open'}`;
}

/** One row per control point: i, u_i, P_i and the slope m_i = dP/du, and m⁻_i where the method has incoming slopes of its own. */
export function slopesTable(curve: CurveState, solution: Solution): Table {
  const incoming = solution.incomingSlopes;
  const rows = Array.from({ length: solution.pointCount }, (_, i) => [
    i,
    at(solution.knots, i),
    curve.points[i]?.[0] ?? Number.NaN,
    curve.points[i]?.[1] ?? Number.NaN,
    at(solution.slopes, 2 * i),
    at(solution.slopes, 2 * i + 1),
    ...(incoming === null ? [] : [at(incoming, 2 * i), at(incoming, 2 * i + 1)]),
  ]);
  return {
    id: 'slopes',
    title: 'Slopes',
    description: describeCurve(curve),
    columns: [
      { key: 'i', latex: 'i', index: true },
      { key: 'u', latex: 'u_i' },
      { key: 'x', latex: 'x_i' },
      { key: 'y', latex: 'y_i' },
      { key: 'dx_du', latex: "x'_i" },
      { key: 'dy_du', latex: "y'_i" },
      ...(incoming === null
        ? []
        : [
            { key: 'dx_du_incoming', latex: "x'^-_i" },
            { key: 'dy_du_incoming', latex: "y'^-_i" },
          ]),
    ],
    rows,
  };
}

/** One row per interval: a0..a3 of x, then of y (x_[i](ū) = a0 + a1 ū + a2 ū² + a3 ū³). */
export function coefficientsTable(curve: CurveState, solution: Solution): Table {
  const rows = Array.from({ length: solution.intervalCount }, (_, i) => {
    const start = NUMBERS_PER_INTERVAL * i;
    const term = (power: number, axis: number): number => at(solution.coefficients, start + 2 * power + axis);
    return [i, ...[0, 1, 2, 3].map((power) => term(power, 0)), ...[0, 1, 2, 3].map((power) => term(power, 1))];
  });
  const terms = (axis: 'x' | 'y'): TableColumn[] =>
    Array.from({ length: CUBIC_TERMS }, (_, power) => ({ key: `a${power}_${axis}`, latex: `a_{${power},${axis}}` }));
  return {
    id: 'coefficients',
    title: 'Coefficients',
    description: describeCurve(curve),
    columns: [{ key: 'interval', latex: 'i', index: true }, ...terms('x'), ...terms('y')],
    rows,
  };
}

/**
 * One row per interval: its Bézier form's control points B0..B3 (x then y of each), the power form
 * converted (B0 = a0, B1 = a0 + a1/3, B2 = a0 + (2 a1 + a2)/3, B3 = a0 + a1 + a2 + a3), as the
 * Forms panel shows them.
 */
export function bezierTable(curve: CurveState, solution: Solution): Table {
  const rows = Array.from({ length: solution.intervalCount }, (_, i) => {
    const start = NUMBERS_PER_INTERVAL * i;
    return [i, ...Array.from({ length: NUMBERS_PER_INTERVAL }, (_, k) => at(solution.bezier, start + k))];
  });
  const point = (k: number): TableColumn[] => [
    { key: `B${k}_x`, latex: `B_{${k},x}` },
    { key: `B${k}_y`, latex: `B_{${k},y}` },
  ];
  return {
    id: 'bezier',
    title: 'Bezier control points',
    description: describeCurve(curve),
    columns: [{ key: 'interval', latex: 'i', index: true }, ...[0, 1, 2, 3].flatMap(point)],
    rows,
  };
}

/**
 * The system A m = d in the course's scaling, one row per unknown m_i: its three entries
 * (lower_i m_{i-1} + diagonal_i m_i + upper_i m_{i+1}; on a closed curve lower_0 and upper_{n-1}
 * are the corner entries A[0][n-1] and A[n-1][0]) and the right-hand sides for x and y.
 * Null for finite differences and cardinal, which solve no system.
 */
export function systemTable(curve: CurveState, solution: Solution): Table | null {
  const { system } = solution;
  if (system === null) return null;
  const rows = Array.from({ length: system.diagonal.length }, (_, i) => [
    i,
    at(system.lower, i),
    at(system.diagonal, i),
    at(system.upper, i),
    at(system.rhs, 2 * i),
    at(system.rhs, 2 * i + 1),
  ]);
  return {
    id: 'system',
    title: 'Tridiagonal system',
    description: `${describeCurve(curve)}${system.cyclic ? '; cyclic: lower of row 0 and upper of the last row are the corner entries' : ''}`,
    columns: [
      { key: 'row', latex: 'i', index: true },
      { key: 'lower', latex: 'A_{i,i-1}' },
      { key: 'diagonal', latex: 'A_{i,i}' },
      { key: 'upper', latex: 'A_{i,i+1}' },
      { key: 'rhs_x', latex: 'd_{i,x}' },
      { key: 'rhs_y', latex: 'd_{i,y}' },
    ],
    rows,
  };
}

/**
 * "cubic B-spline through the points, natural, chordal knots" or "degree 2, custom knot vector,
 * rational": the B-spline panel's curve in the exports' English comments and captions.
 */
export function describeBSpline(curve: CurveState, bspline: BSplineCurve): string {
  const end = curve.bspline.interpolate;
  if (end !== null) {
    const knots = curve.mode === 'function' ? 'knots u_i = x_i (function y(x))' : `${curve.parametrization} knots`;
    return `cubic B-spline through the points, ${end}, ${knots}`;
  }
  return `degree ${bspline.degree}, ${curve.bspline.kind} knot vector, ${bspline.rational ? 'rational (NURBS)' : 'polynomial'}`;
}

/** One row per knot: j and u_j of the knot vector u_0 .. u_(n+p). */
export function bsplineKnotsTable(curve: CurveState, bspline: BSplineCurve): Table {
  return {
    id: 'bspline-knots',
    title: 'B-spline knot vector',
    description: describeBSpline(curve, bspline),
    columns: [
      { key: 'j', latex: 'j', index: true },
      { key: 'u', latex: 'u_j' },
    ],
    rows: bspline.knots.map((u, j) => [j, u]),
  };
}

/** One row per control point: i, P_i and its weight w_i (1 for a polynomial B-spline). */
export function bsplineControlTable(curve: CurveState, bspline: BSplineCurve): Table {
  return {
    id: 'bspline-control',
    title: 'B-spline control points and weights',
    description: describeBSpline(curve, bspline),
    columns: [
      { key: 'i', latex: 'i', index: true },
      { key: 'x', latex: 'x_i' },
      { key: 'y', latex: 'y_i' },
      { key: 'w', latex: 'w_i' },
    ],
    rows: bspline.control.map(([x, y], i) => [i, x, y, bspline.weights[i] ?? Number.NaN]),
  };
}

/** One row per Bézier span (Boehm's insertion of every inner knot p times): its u range and its points B_0 .. B_p with their weights. */
export function bsplineBezierTable(curve: CurveState, bspline: BSplineCurve): Table {
  const points = Array.from({ length: bspline.degree + 1 }, (_, k) => k);
  return {
    id: 'bspline-bezier',
    title: 'B-spline Bezier spans',
    description: describeBSpline(curve, bspline),
    columns: [
      { key: 'span', latex: 'k', index: true },
      { key: 'u_start', latex: 'u_{start}' },
      { key: 'u_end', latex: 'u_{end}' },
      ...points.flatMap((k) => [
        { key: `B${k}_x`, latex: `B_{${k},x}` },
        { key: `B${k}_y`, latex: `B_{${k},y}` },
        { key: `B${k}_w`, latex: `w_{${k}}` },
      ]),
    ],
    rows: bspline
      .bezierSpans()
      .map((span, s) => [
        s,
        span.start,
        span.end,
        ...points.flatMap((k) => [...(span.points[k] ?? [Number.NaN, Number.NaN]), span.weights[k] ?? Number.NaN]),
      ]),
  };
}

/**
 * One row per span of a polynomial cubic: its h and a0..a3 of x, then of y (C(u) = a0 + a1 ū +
 * a2 ū² + a3 ū³, ū = (u − u_k)/h), as the coefficients table has them; null for another degree or
 * a rational curve.
 */
export function bsplineSpansTable(curve: CurveState, bspline: BSplineCurve): Table | null {
  const spans = bspline.hermiteSpans();
  if (spans === null) return null;
  const terms = (axis: 'x' | 'y'): TableColumn[] =>
    Array.from({ length: CUBIC_TERMS }, (_, power) => ({ key: `a${power}_${axis}`, latex: `a_{${power},${axis}}` }));
  return {
    id: 'bspline-spans',
    title: 'B-spline spans a0..a3',
    description: describeBSpline(curve, bspline),
    columns: [{ key: 'span', latex: 'k', index: true }, { key: 'h', latex: 'h_k' }, ...terms('x'), ...terms('y')],
    rows: spans.map((span, k) => [k, span.h, ...span.a.map(([x]) => x), ...span.a.map(([, y]) => y)]),
  };
}

/** The B-spline panel's curve and the state's curve it was made from (the frame's state, which a stale solution's curve is not). */
export interface BSplineExport {
  readonly state: CurveState;
  readonly curve: BSplineCurve;
}

/**
 * The tables a solution has, in panel order (the system only for the natural family), and with
 * the B-spline panel's curve, its tables (the spans' a0..a3 only for a polynomial cubic).
 */
export function exportTables(curve: CurveState, solution: Solution, bspline: BSplineExport | null = null): Table[] {
  const system = systemTable(curve, solution);
  const spans = bspline === null ? null : bsplineSpansTable(bspline.state, bspline.curve);
  return [
    slopesTable(curve, solution),
    coefficientsTable(curve, solution),
    bezierTable(curve, solution),
    ...(system === null ? [] : [system]),
    ...(bspline === null
      ? []
      : [
          bsplineKnotsTable(bspline.state, bspline.curve),
          bsplineControlTable(bspline.state, bspline.curve),
          bsplineBezierTable(bspline.state, bspline.curve),
        ]),
    ...(spans === null ? [] : [spans]),
  ];
}

function at(values: Float64Array, index: number): number {
  return values[index] ?? Number.NaN;
}

/** RFC 4180 CSV: a header of the column keys, one line per row, CRLF line ends. */
export function toCsv(table: Table): string {
  const lines = [table.columns.map((column) => column.key).join(','), ...table.rows.map((row) => row.map(formatExact).join(','))];
  return `${lines.join('\r\n')}\r\n`;
}

/** JSON: what the table is, and its rows as objects keyed by column (numbers at full precision). */
export function toJson(table: Table): string {
  const rows = table.rows.map((row) => Object.fromEntries(table.columns.map((column, j) => [column.key, row[j]])));
  return `${JSON.stringify({ table: table.id, description: table.description, rows }, null, 2)}\n`;
}

/** A number for LaTeX: LATEX_DIGITS significant digits, "1.5e-7" as "1.5 \times 10^{-7}". */
export function latexNumber(value: number): string {
  const [mantissa = '', exponent] = formatNumber(value, LATEX_DIGITS).split('e');
  return exponent === undefined ? mantissa : `${mantissa} \\times 10^{${Number(exponent)}}`;
}

function latexCell(value: number, column: TableColumn | undefined): string {
  return `$${column?.index === true ? String(value) : latexNumber(value)}$`;
}

/**
 * LaTeX: a tabular with the columns' symbols as its header; the system of up to
 * DENSE_LATEX_LIMIT unknowns as the augmented matrix [A | d_x d_y] instead.
 */
export function toLatex(table: Table): string {
  if (table.id === 'system' && table.rows.length <= DENSE_LATEX_LIMIT) return augmentedMatrixLatex(table);
  const header = table.columns.map((column) => `$${column.latex}$`).join(' & ');
  const body = table.rows.map((row) => `  ${row.map((value, j) => latexCell(value, table.columns[j])).join(' & ')} \\\\`);
  return [
    `% ${table.title}: ${table.description} (Spline Lab)`,
    `\\begin{tabular}{${'r'.repeat(table.columns.length)}}`,
    '  \\hline',
    `  ${header} \\\\`,
    '  \\hline',
    ...body,
    '  \\hline',
    '\\end{tabular}',
    '',
  ].join('\n');
}

/** [A | d_x d_y] with every entry of A, zeros included (rows: lower, diagonal, upper, rhs_x, rhs_y). */
function augmentedMatrixLatex(table: Table): string {
  const n = table.rows.length;
  const lines = table.rows.map((row, i) => {
    const [, lower = 0, diagonal = 0, upper = 0, rhsX = 0, rhsY = 0] = row;
    const entries = new Array<number>(n).fill(0);
    // On an open curve lower_0 = upper_{n-1} = 0; on a closed one they wrap to the corners.
    if (n > 1) {
      entries[(i - 1 + n) % n] = (entries[(i - 1 + n) % n] ?? 0) + lower;
      entries[(i + 1) % n] = (entries[(i + 1) % n] ?? 0) + upper;
    }
    entries[i] = diagonal;
    return `  ${[...entries, rhsX, rhsY].map(latexNumber).join(' & ')} \\\\`;
  });
  return [
    `% ${table.title} [A | d_x d_y]: ${table.description} (Spline Lab)`,
    `\\left[\\begin{array}{${'c'.repeat(n)}|cc}`,
    ...lines,
    '\\end{array}\\right]',
    '',
  ].join('\n');
}
