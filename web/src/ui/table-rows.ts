/**
 * What the tables of rows share (views/panels' virtual rows, ui/system-table.ts's system, the
 * B-spline panel's): a row element, a range of rows, and a column header with its description.
 */

/** A row element that the helper positions; panels extend it with their cells. */
export interface VirtualRow {
  readonly element: HTMLTableRowElement;
}

/** A half-open range of row indices [first, last). */
export interface RowRange {
  readonly first: number;
  readonly last: number;
}

/** A column header cell (scope col) with a tooltip that spells out its symbol, and optional classes. */
export function columnHeader(content: Node | string, description: string, className: string | null = null): HTMLTableCellElement {
  const cell = document.createElement('th');
  cell.append(content);
  cell.scope = 'col';
  if (className !== null) cell.className = className;
  if (description !== '') cell.title = description;
  return cell;
}
