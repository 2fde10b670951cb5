/**
 * The tridiagonal system A m = d of the C2 family as a banded grid. Row i is the equation of
 * knot i: lower_i x'_{i-1} + diagonal_i x'_i + upper_i x'_{i+1} = d_i (the same A for y' with d_y).
 * A closed curve's matrix is cyclic: the corner entries A[0][n-1] = lower_0 and
 * A[n-1][0] = upper_{n-1} sit at their real places, top right and bottom left.
 *
 * Only the columns near the rows in view are drawn: the band around them (and, for a cyclic
 * matrix, the first and last columns that hold the corners), with a gap column (⋯) standing for
 * the zeros left out. A small matrix is drawn whole.
 */
import type { TridiagonalSystem } from '../core/types';
import { formatNumber } from '../format/number';
import { element, NumberCell, setClass, setText, withSubscripts } from './cells';
import { columnHeader, type RowRange, type VirtualRow } from './virtual-rows';

/** Up to this many unknowns the whole matrix is drawn. */
export const DENSE_MATRIX_LIMIT = 12;

/** A drawn column: column j of A, or a gap standing for columns of zeros. */
export type MatrixColumn = { readonly kind: 'column'; readonly index: number } | { readonly kind: 'gap' };

/**
 * The columns drawn while rows `visible` of a size × size matrix are in view: all of them for a
 * small matrix, otherwise the band columns [first - 1, last + 1) plus, when cyclic, columns 0 and
 * size - 1, with a gap wherever columns are left out.
 */
export function matrixColumns(size: number, cyclic: boolean, visible: RowRange): MatrixColumn[] {
  const indices: number[] = [];
  if (size <= DENSE_MATRIX_LIMIT) {
    for (let j = 0; j < size; j++) indices.push(j);
  } else {
    const from = Math.max(0, visible.first - 1);
    const to = Math.min(size, Math.max(visible.last, visible.first + 1) + 1);
    if (cyclic && from > 0) indices.push(0);
    for (let j = from; j < to; j++) indices.push(j);
    if (cyclic && to < size) indices.push(size - 1);
  }
  const columns: MatrixColumn[] = [];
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
export function matrixEntry(system: TridiagonalSystem, i: number, j: number): number | null {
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
  return columns.map((column) => (column.kind === 'gap' ? '~' : String(column.index))).join(',');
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
   * "x'_i = d_x d_y" in one cell that stays in view when the matrix scrolls sideways; the solved
   * x'_i and y'_i are in its title.
   */
  readonly equation: HTMLTableCellElement;
  readonly unknownIndex: HTMLElement;
  readonly rhsX: NumberCell<HTMLSpanElement>;
  readonly rhsY: NumberCell<HTMLSpanElement>;
}

export function createSystemRow(): SystemRow {
  const label = element('th', 'sl-index');
  label.scope = 'row';
  const unknownIndex = element('sub', null);
  const rhsX = new NumberCell(element('span', 'sl-rhs'));
  const rhsY = new NumberCell(element('span', 'sl-rhs'));
  rhsX.element.dataset.rhs = 'x';
  rhsY.element.dataset.rhs = 'y';
  const equals = element('span', 'sl-equals', '=');
  equals.setAttribute('aria-hidden', 'true');
  const equation = element('td', 'sl-equation sl-sticky-end', element('span', 'sl-equation__grid', element('span', 'sl-unknown', 'x′', unknownIndex), equals, rhsX.element, rhsY.element));
  const tr = element('tr', 'sl-row', label, equation);
  tr.style.height = `${SYSTEM_ROW_HEIGHT_PX}px`;
  return { element: tr, index: -1, columns: '', label, matrixCells: [], equation, unknownIndex, rhsX, rhsY };
}

/** What a system row shows: the system, the drawn columns, the slopes (the solved unknowns). */
export interface SystemRowInput {
  readonly system: TridiagonalSystem;
  readonly columns: readonly MatrixColumn[];
  readonly columnsKey: string;
  readonly slopes: ArrayLike<number>;
}

export function updateSystemRow(row: SystemRow, index: number, input: SystemRowInput): void {
  if (row.index !== index) {
    row.index = index;
    row.element.dataset.row = String(index);
    setText(row.label, String(index));
    setText(row.unknownIndex, String(index));
  }
  if (row.columns !== input.columnsKey) layOutMatrixCells(row, input.columns);
  const { system, columns } = input;
  columns.forEach((column, k) => {
    const cell = row.matrixCells[k] as NumberCell;
    if (column.kind === 'gap') return;
    const entry = matrixEntry(system, index, column.index);
    cell.set(entry);
    setClass(cell.element, 'is-zero', entry === null);
  });
  const solved = `solved: x′${index} = ${formatNumber(input.slopes[2 * index] ?? Number.NaN)}, y′${index} = ${formatNumber(input.slopes[2 * index + 1] ?? Number.NaN)}`;
  if (row.equation.title !== solved) row.equation.title = solved;
  row.rhsX.set(system.rhs[2 * index] ?? null);
  row.rhsY.set(system.rhs[2 * index + 1] ?? null);
}

/** Makes the row's matrix cells match the drawn columns (reusing the cells it has). */
function layOutMatrixCells(row: SystemRow, columns: readonly MatrixColumn[]): void {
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
      cell.element.setAttribute('aria-label', 'zeros left out');
      delete dataset.col;
    } else {
      cell.element.removeAttribute('aria-label');
      dataset.col = String(column.index);
    }
  });
}

/** The header row for the drawn columns: the row label, j for each column of A, then the equation. */
export function systemHeaderCells(columns: readonly MatrixColumn[]): HTMLTableCellElement[] {
  return [
    columnHeader('row', 'Row i: the equation of knot i'),
    ...columns.map((column) =>
      column.kind === 'gap'
        ? columnHeader('⋯', 'Columns of zeros left out', 'sl-gap')
        : columnHeader(String(column.index), `Column ${column.index}: the coefficient of x′${column.index}`),
    ),
    columnHeader(
      element('span', 'sl-equation__grid', element('span', 'sl-unknown', 'x′'), element('span', 'sl-equals'), element('span', 'sl-rhs', withSubscripts('d_x')), element('span', 'sl-rhs', withSubscripts('d_y'))),
      'The unknown x′_i and the right-hand sides d_x and d_y (the same matrix with d_y gives y′_i); hover a row for the solved slopes',
      'sl-equation sl-sticky-end',
    ),
  ];
}
