/**
 * The tridiagonal system A m = d of the C2 family as a banded grid (and any other tridiagonal
 * system, with its own SystemNotation: the B-spline panel's control points). Row i is the equation of
 * knot i: lower_i x'_{i-1} + diagonal_i x'_i + upper_i x'_{i+1} = d_i (the same A for y' with d_y).
 * A closed curve's matrix is cyclic: the corner entries A[0][n-1] = lower_0 and
 * A[n-1][0] = upper_{n-1} sit at their real places, top right and bottom left.
 *
 * Only the columns near the rows in view are drawn: the band around them (and, for a cyclic
 * matrix, the first and last columns that hold the corners), with a gap column (⋯) standing for
 * the zeros left out. A small matrix is drawn whole. When even that is wider than the panel, the
 * band layout draws three columns, the coefficients of x'_{i-1}, x'_i and x'_{i+1} in row i (a
 * cyclic matrix's corners are row 0's x'_{n-1} and row n-1's x'_0), so that every nonzero entry
 * of the rows in view is on screen at any width.
 */

import type { MessageKey, Translator } from '../messages';
import { element, NumberCell, setClass, setText, withSubscripts } from './cells';
import { formatNumber } from './format';
import { columnHeader, type RowRange, type VirtualRow } from './table-rows';

/**
 * How a system's unknowns are written: row i solves for `symbol` with the index i + `first`; its
 * hints name them (the messages' {j} and {index} are that index).
 */
export interface SystemNotation {
  /** The unknown's symbol before its index, e.g. "x′". */
  readonly symbol: string;
  /** The index of row 0's unknown. */
  readonly first: number;
  readonly keys: {
    /** The row header's hint. */
    readonly rowHint: MessageKey;
    /** Column j's hint ({j}). */
    readonly column: MessageKey;
    /** A band cell's hint ({i}, {j}). */
    readonly entry: MessageKey;
    /** The equation column's hint. */
    readonly equation: MessageKey;
    /** A row's solved unknown ({index}, {x}, {y}). */
    readonly solved: MessageKey;
  };
}

/**
 * What the table reads of a tridiagonal system (a solve's TridiagonalSystem, or the B-spline
 * interpolation's): its three bands, its right-hand sides for x and y interleaved, and whether it
 * is cyclic (corner entries lower_0 and upper_(n−1)).
 */
export interface BandedSystem {
  readonly lower: ArrayLike<number>;
  readonly diagonal: ArrayLike<number>;
  readonly upper: ArrayLike<number>;
  readonly rhs: ArrayLike<number>;
  readonly cyclic: boolean;
}

/** The C2 family's system: the slopes x′_i (and y′_i with d_y), row i for knot i. */
export const SLOPE_NOTATION: SystemNotation = {
  symbol: 'x′',
  first: 0,
  keys: {
    rowHint: 'system.rowHeaderHint',
    column: 'system.columnHint',
    entry: 'system.entry',
    equation: 'system.equationHint',
    solved: 'system.solved',
  },
};

/** Up to this many unknowns the whole matrix is drawn. */
export const DENSE_MATRIX_LIMIT = 12;

/**
 * A drawn column: column j of A, a gap standing for columns of zeros, or (band layout) the column
 * at `offset` from the diagonal, j = i + offset in row i.
 */
export type MatrixColumn = WindowColumn | { readonly kind: 'diagonal'; readonly offset: BandOffset };

/** A column of the whole or windowed matrix (matrixColumns): column j of A, or a gap. */
export type WindowColumn = { readonly kind: 'column'; readonly index: number } | { readonly kind: 'gap' };

/** Where a band column sits relative to the diagonal: x'_{i-1}, x'_i or x'_{i+1} of row i. */
export type BandOffset = -1 | 0 | 1;

/**
 * How the matrix is drawn: whole, windowed (the columns near the rows in view, see matrixColumns),
 * or only its band (BAND_COLUMNS), from the widest to the narrowest.
 */
export type MatrixLayout = 'whole' | 'window' | 'band';

/** The widest layout worth trying for a size × size matrix: whole up to DENSE_MATRIX_LIMIT. */
export function widestLayout(size: number): MatrixLayout {
  return size <= DENSE_MATRIX_LIMIT ? 'whole' : 'window';
}

/** The next narrower layout than `layout` (the band is the narrowest). */
export function narrowerLayout(layout: MatrixLayout): MatrixLayout {
  return layout === 'whole' ? 'window' : 'band';
}

/** The band layout's columns: the coefficients of x'_{i-1}, x'_i and x'_{i+1} in row i. */
export const BAND_COLUMNS: readonly MatrixColumn[] = [-1, 0, 1].map((offset) => ({ kind: 'diagonal', offset: offset as BandOffset }));

/**
 * The column j of A that band column `offset` shows in `row` of a size × size matrix: row + offset,
 * wrapped around for a cyclic matrix (row 0's x'_{-1} is column size - 1, a corner), or null
 * outside the matrix (row 0's x'_{-1} of an open curve).
 */
export function bandColumnIndex(size: number, cyclic: boolean, row: number, offset: BandOffset): number | null {
  const column = row + offset;
  if (column >= 0 && column < size) return column;
  return cyclic && size > 2 ? (column + size) % size : null;
}

/**
 * The columns drawn while rows `visible` of a size × size matrix are in view: all of them when
 * `whole` (by default, a small matrix), otherwise the band columns [first - 1, last + 1) plus,
 * when cyclic, columns 0 and size - 1, with a gap wherever columns are left out.
 */
export function matrixColumns(size: number, cyclic: boolean, visible: RowRange, whole = size <= DENSE_MATRIX_LIMIT): WindowColumn[] {
  const indices: number[] = [];
  if (whole) {
    for (let j = 0; j < size; j++) indices.push(j);
  } else {
    const from = Math.max(0, visible.first - 1);
    const to = Math.min(size, Math.max(visible.last, visible.first + 1) + 1);
    if (cyclic && from > 0) indices.push(0);
    for (let j = from; j < to; j++) indices.push(j);
    if (cyclic && to < size) indices.push(size - 1);
  }
  const columns: WindowColumn[] = [];
  let previous = -1;
  for (const index of indices) {
    if (index > previous + 1) columns.push({ kind: 'gap' });
    columns.push({ kind: 'column', index });
    previous = index;
  }
  if (previous < size - 1) columns.push({ kind: 'gap' });
  return columns;
}

/** A[i][j] of the system, or null where the matrix has a structural zero. */
export function matrixEntry(system: BandedSystem, i: number, j: number): number | null {
  const size = system.diagonal.length;
  if (j === i) return system.diagonal[i] ?? null;
  if (j === i - 1) return system.lower[i] ?? null;
  if (j === i + 1) return system.upper[i] ?? null;
  if (system.cyclic && i === 0 && j === size - 1) return system.lower[0] ?? null;
  if (system.cyclic && i === size - 1 && j === 0) return system.upper[size - 1] ?? null;
  return null;
}

/** A key that changes exactly when the drawn columns change. */
export function columnsKey(columns: readonly MatrixColumn[]): string {
  return columns
    .map((column) => (column.kind === 'gap' ? '~' : column.kind === 'diagonal' ? `d${column.offset}` : String(column.index)))
    .join(',');
}

/** Row height in CSS pixels. */
export const SYSTEM_ROW_HEIGHT_PX = 28;

/** One equation: its matrix cells (as many as drawn columns), its unknown and right-hand sides. */
export interface SystemRow extends VirtualRow {
  index: number;
  /** The columnsKey the matrix cells were laid out for. */
  columns: string;
  readonly label: HTMLTableCellElement;
  readonly matrixCells: NumberCell[];
  /**
   * "x'_i = d_x d_y" in one cell, right of the matrix (never over it: the layout fits the panel);
   * the solved x'_i and y'_i are in its title.
   */
  readonly equation: HTMLTableCellElement;
  readonly unknownIndex: HTMLElement;
  readonly rhsX: NumberCell<HTMLSpanElement>;
  readonly rhsY: NumberCell<HTMLSpanElement>;
}

export function createSystemRow(notation: SystemNotation = SLOPE_NOTATION): SystemRow {
  const label = element('th', 'sl-index');
  label.scope = 'row';
  const unknownIndex = element('sub', null);
  const rhsX = new NumberCell(element('span', 'sl-rhs'));
  const rhsY = new NumberCell(element('span', 'sl-rhs'));
  rhsX.element.dataset.rhs = 'x';
  rhsY.element.dataset.rhs = 'y';
  const equals = element('span', 'sl-equals', '=');
  equals.setAttribute('aria-hidden', 'true');
  const equation = element(
    'td',
    'sl-equation',
    element('span', 'sl-equation__grid', element('span', 'sl-unknown', notation.symbol, unknownIndex), equals, rhsX.element, rhsY.element),
  );
  const tr = element('tr', 'sl-row', label, equation);
  tr.style.height = `${SYSTEM_ROW_HEIGHT_PX}px`;
  return { element: tr, index: -1, columns: '', label, matrixCells: [], equation, unknownIndex, rhsX, rhsY };
}

/** What a system row shows: the system, the drawn columns, the solved unknowns (interleaved x, y), how they are written. */
export interface SystemRowInput {
  readonly system: BandedSystem;
  readonly columns: readonly MatrixColumn[];
  readonly columnsKey: string;
  readonly unknowns: ArrayLike<number>;
  /** Absent: SLOPE_NOTATION. */
  readonly notation?: SystemNotation;
}

export function updateSystemRow(t: Translator, row: SystemRow, index: number, input: SystemRowInput): void {
  const notation = input.notation ?? SLOPE_NOTATION;
  if (row.index !== index) {
    row.index = index;
    row.element.dataset.row = String(index);
    setText(row.label, String(index));
    setText(row.unknownIndex, String(index + notation.first));
  }
  if (row.columns !== input.columnsKey) layOutMatrixCells(t, row, input.columns);
  const { system, columns } = input;
  const size = system.diagonal.length;
  columns.forEach((column, k) => {
    const cell = row.matrixCells[k] as NumberCell;
    if (column.kind === 'gap') return;
    const j = column.kind === 'column' ? column.index : bandColumnIndex(size, system.cyclic, index, column.offset);
    if (column.kind === 'diagonal') placeBandCell(t, notation, cell, index, j);
    const entry = j === null ? null : matrixEntry(system, index, j);
    cell.set(entry);
    setClass(cell.element, 'is-zero', j !== null && entry === null);
  });
  const solved = t(notation.keys.solved, {
    index: String(index + notation.first),
    x: formatNumber(input.unknowns[2 * index] ?? Number.NaN),
    y: formatNumber(input.unknowns[2 * index + 1] ?? Number.NaN),
  });
  if (row.equation.title !== solved) row.equation.title = solved;
  row.rhsX.set(system.rhs[2 * index] ?? null);
  row.rhsY.set(system.rhs[2 * index + 1] ?? null);
}

/** Names the column j of A that a band cell of row i shows (data-col and its tooltip); none outside A. */
function placeBandCell(t: Translator, notation: SystemNotation, cell: NumberCell, i: number, j: number | null): void {
  const { dataset } = cell.element;
  const column = j === null ? undefined : String(j);
  if (dataset.col === column) return;
  if (column === undefined) delete dataset.col;
  else dataset.col = column;
  cell.element.title = j === null ? '' : t(notation.keys.entry, { i: String(i), j: String(j + notation.first) });
}

/** Makes the row's matrix cells match the drawn columns (reusing the cells it has). */
function layOutMatrixCells(t: Translator, row: SystemRow, columns: readonly MatrixColumn[]): void {
  row.columns = columnsKey(columns);
  while (row.matrixCells.length > columns.length) row.matrixCells.pop()?.element.remove();
  while (row.matrixCells.length < columns.length) {
    const cell = new NumberCell();
    row.element.insertBefore(cell.element, row.equation);
    row.matrixCells.push(cell);
  }
  columns.forEach((column, k) => {
    const cell = row.matrixCells[k] as NumberCell;
    const { classList, dataset } = cell.element;
    classList.toggle('sl-matrix-start', k === 0);
    classList.toggle('sl-matrix-end', k === columns.length - 1);
    classList.toggle('sl-gap', column.kind === 'gap');
    if (column.kind === 'gap') {
      cell.showText('⋯');
      classList.remove('is-zero');
      cell.element.setAttribute('aria-label', t('system.zerosLeftOut'));
      delete dataset.col;
    } else {
      cell.element.removeAttribute('aria-label');
      cell.element.removeAttribute('title');
      if (column.kind === 'column') dataset.col = String(column.index);
      else delete dataset.col;
    }
  });
}

/** The band columns' headers: their column index in row i. */
const BAND_COLUMN_NAMES = ['i−1', 'i', 'i+1'] as const;

/**
 * The header row for the drawn columns: the row label, the index of each column's unknown (j for
 * column j of the slopes' A), then the equation.
 */
export function systemHeaderCells(
  t: Translator,
  columns: readonly MatrixColumn[],
  notation: SystemNotation = SLOPE_NOTATION,
): HTMLTableCellElement[] {
  const { symbol, first, keys } = notation;
  return [
    columnHeader(t('system.rowHeader'), t(keys.rowHint)),
    ...columns.map((column) => {
      if (column.kind === 'gap') return columnHeader('⋯', t('system.gapHint'), 'sl-gap');
      if (column.kind === 'column') {
        const unknown = String(column.index + first);
        return columnHeader(unknown, t(keys.column, { j: unknown }));
      }
      const name = BAND_COLUMN_NAMES[column.offset + 1] ?? '';
      return columnHeader(name, t('system.bandColumnHint', { name, unknown: `${symbol}${name === 'i' ? 'i' : `(${name})`}` }));
    }),
    columnHeader(
      element(
        'span',
        'sl-equation__grid',
        element('span', 'sl-unknown', symbol),
        element('span', 'sl-equals'),
        element('span', 'sl-rhs', withSubscripts('d_x')),
        element('span', 'sl-rhs', withSubscripts('d_y')),
      ),
      t(keys.equation),
      'sl-equation',
    ),
  ];
}
