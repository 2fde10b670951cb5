/**
 * Virtual rows: a fixed-height scroll container that holds only the rows in view (plus a small
 * overscan) between two spacers, so that a table of 10,000 rows has a few dozen row elements.
 *
 * Every row has the same height h (CSS pixels). Row i spans [header + i h, header + (i + 1) h] of
 * the scroller's content, where `header` is the height of the sticky header above the rows; with
 * scrollTop s and viewport height v the rows in view are
 *   floor(s / h) <= i < ceil((s + v - header) / h).
 * Row elements are reused: a row keeps its element while it stays in the window, and rows that
 * leave it are recycled for the rows that enter it. Scroll position and viewport height are cached
 * (scroll event, ResizeObserver), so that rendering never forces a layout.
 */

import type { RowRange, VirtualRow } from '../../ui/table-rows';

// The row pieces live in ui/ so that the system's table (ui/system-table.ts) shares them.
export { columnHeader, type RowRange, type VirtualRow } from '../../ui/table-rows';

/** Rows rendered beyond each edge of the viewport, so that small scrolls show no blank rows. */
export const OVERSCAN_ROWS = 3;

/** Height of a header row (one line of text), in CSS pixels. */
export const HEADER_ROW_HEIGHT_PX = 28;

/** Viewport height assumed before the ResizeObserver has reported one, in rows. */
const ASSUMED_VIEWPORT_ROWS = 12;

export interface VirtualRowsOptions<R extends VirtualRow> {
  /** The element with the fixed height and `overflow: auto`. */
  readonly scroller: HTMLElement;
  /** Where the rows go (a <tbody>); the helper owns its children. */
  readonly body: HTMLTableSectionElement;
  /** Height of every row, in CSS pixels. */
  readonly rowHeight: number;
  /** Height of the sticky header above the rows, in CSS pixels. */
  readonly headerHeight: number;
  /** Number of table columns, for the spacer rows. */
  readonly columnCount: number;
  readonly createRow: () => R;
  /** Called when scrolling or resizing changed the window: re-render the rows. */
  readonly onWindowChange: () => void;
}

export class VirtualRows<R extends VirtualRow> {
  readonly #options: VirtualRowsOptions<R>;
  readonly #topSpacer: HTMLTableRowElement;
  readonly #bottomSpacer: HTMLTableRowElement;
  readonly #resizeObserver: ResizeObserver;
  /** Rows in the window, by row index. */
  #rows = new Map<number, R>();
  /** Row objects out of the DOM, ready for reuse. */
  readonly #free: R[] = [];
  #scrollTop = 0;
  #viewportHeight: number;
  #rowCount = 0;
  /** The row count the spacers were sized for. */
  #placedCount = 0;
  #window: RowRange = { first: 0, last: 0 };

  constructor(options: VirtualRowsOptions<R>) {
    this.#options = options;
    this.#viewportHeight = options.headerHeight + ASSUMED_VIEWPORT_ROWS * options.rowHeight;
    this.#topSpacer = createSpacer(options.columnCount);
    this.#bottomSpacer = createSpacer(options.columnCount);
    options.body.replaceChildren(this.#topSpacer, this.#bottomSpacer);
    options.scroller.addEventListener('scroll', this.#onScroll, { passive: true });
    this.#resizeObserver = new ResizeObserver((entries) => {
      const entry = entries[entries.length - 1];
      if (entry === undefined) return;
      const height = entry.contentRect.height;
      // Layout is up to date here: a good moment to re-read the scroll position too (a hidden
      // scroller loses it).
      const scrollTop = options.scroller.scrollTop;
      if (height === this.#viewportHeight && scrollTop === this.#scrollTop) return;
      this.#viewportHeight = height;
      this.#scrollTop = scrollTop;
      if (this.#windowChanged()) options.onWindowChange();
    });
    this.#resizeObserver.observe(options.scroller);
  }

  /** The rows of `rowCount` at least partly in view (without the overscan). */
  visibleRange(rowCount: number): RowRange {
    return this.#visible(rowCount);
  }

  /**
   * Shows the rows of `rowCount` around the current scroll position and calls
   * `update(row, index)` for each row shown (each row decides itself what changed).
   */
  render(rowCount: number, update: (row: R, index: number) => void): void {
    this.#rowCount = rowCount;
    const next = this.#windowFor(rowCount);
    const moved = next.first !== this.#window.first || next.last !== this.#window.last;
    if (moved || rowCount !== this.#placedCount) this.#place(next);
    for (let index = next.first; index < next.last; index++) {
      const row = this.#rows.get(index);
      if (row !== undefined) update(row, index);
    }
  }

  /** Sets the number of table columns the spacer rows span (when the columns change). */
  setColumnCount(columnCount: number): void {
    for (const spacer of [this.#topSpacer, this.#bottomSpacer]) {
      const cell = spacer.firstElementChild;
      if (cell instanceof HTMLTableCellElement && cell.colSpan !== columnCount) cell.colSpan = columnCount;
    }
  }

  /**
   * Scrolls the least distance that brings row `index` of `rowCount` fully into view (sizing the
   * spacers for `rowCount` first, so that the scroll position exists). Call before render.
   */
  reveal(rowCount: number, index: number): void {
    if (index < 0 || index >= rowCount) return;
    this.#rowCount = rowCount;
    const { rowHeight, headerHeight, scroller } = this.#options;
    const top = index * rowHeight;
    const bottom = headerHeight + (index + 1) * rowHeight - this.#viewportHeight;
    let target = this.#scrollTop;
    if (top < target) target = top;
    else if (bottom > target) target = bottom;
    if (target === this.#scrollTop) return;
    if (this.#rowCount !== this.#placedCount) this.#place(this.#window);
    scroller.scrollTop = target;
    // Read back what the browser allowed (a layout, but only when the selection moves).
    this.#scrollTop = scroller.scrollTop;
  }

  destroy(): void {
    this.#options.scroller.removeEventListener('scroll', this.#onScroll);
    this.#resizeObserver.disconnect();
    this.#options.body.replaceChildren();
    this.#rows.clear();
    this.#free.length = 0;
  }

  readonly #onScroll = (): void => {
    this.#scrollTop = this.#options.scroller.scrollTop;
    if (this.#windowChanged()) this.#options.onWindowChange();
  };

  #windowChanged(): boolean {
    const next = this.#windowFor(this.#rowCount);
    return next.first !== this.#window.first || next.last !== this.#window.last;
  }

  #visible(rowCount: number): RowRange {
    const { rowHeight, headerHeight } = this.#options;
    const first = clamp(Math.floor(this.#scrollTop / rowHeight), 0, rowCount);
    const last = clamp(Math.ceil((this.#scrollTop + this.#viewportHeight - headerHeight) / rowHeight), first, rowCount);
    return { first, last };
  }

  #windowFor(rowCount: number): RowRange {
    const visible = this.#visible(rowCount);
    return {
      first: Math.max(0, visible.first - OVERSCAN_ROWS),
      last: Math.min(rowCount, visible.last + OVERSCAN_ROWS),
    };
  }

  /** Moves the DOM to the window `next`: recycles rows that left it, reuses or creates the rest. */
  #place(range: RowRange): void {
    const next = { first: Math.min(range.first, this.#rowCount), last: Math.min(range.last, this.#rowCount) };
    const kept = new Map<number, R>();
    for (const [index, row] of this.#rows) {
      if (index >= next.first && index < next.last) kept.set(index, row);
      else this.#free.push(row);
    }
    const ordered: HTMLTableRowElement[] = [];
    for (let index = next.first; index < next.last; index++) {
      let row = kept.get(index);
      if (row === undefined) {
        row = this.#free.pop() ?? this.#options.createRow();
        kept.set(index, row);
      }
      ordered.push(row.element);
    }
    this.#rows = kept;
    this.#window = next;
    this.#placedCount = this.#rowCount;
    const { rowHeight } = this.#options;
    this.#topSpacer.style.height = `${next.first * rowHeight}px`;
    this.#bottomSpacer.style.height = `${(this.#rowCount - next.last) * rowHeight}px`;
    this.#topSpacer.hidden = next.first === 0;
    this.#bottomSpacer.hidden = next.last === this.#rowCount;
    this.#options.body.replaceChildren(this.#topSpacer, ...ordered, this.#bottomSpacer);
  }
}

/** An empty row that stands in for the rows outside the window (hidden from assistive tech). */
function createSpacer(columnCount: number): HTMLTableRowElement {
  const row = document.createElement('tr');
  row.className = 'sl-spacer';
  row.setAttribute('aria-hidden', 'true');
  const cell = document.createElement('td');
  cell.colSpan = columnCount;
  row.append(cell);
  return row;
}

function clamp(value: number, low: number, high: number): number {
  return Math.min(Math.max(value, low), high);
}

export interface VirtualTableOptions<R extends VirtualRow> {
  /** The table's accessible name: what its rows and columns are. */
  readonly label: string;
  /** The scroll container's accessible name (it takes focus, for the arrow keys). */
  readonly scrollerLabel: string;
  readonly className: string;
  /** Header rows (th scope=col), each HEADER_ROW_HEIGHT_PX high. */
  readonly headerRows: readonly HTMLTableRowElement[];
  readonly rowHeight: number;
  readonly columnCount: number;
  readonly createRow: () => R;
  readonly onWindowChange: () => void;
}

/** A scroller holding a <table> whose body rows are virtual (see VirtualRows). */
export interface VirtualTable<R extends VirtualRow> {
  readonly scroller: HTMLElement;
  readonly rows: VirtualRows<R>;
}

export function createVirtualTable<R extends VirtualRow>(options: VirtualTableOptions<R>): VirtualTable<R> {
  const table = document.createElement('table');
  table.className = `sl-table ${options.className}`;
  table.setAttribute('aria-label', options.label);
  const head = document.createElement('thead');
  for (const row of options.headerRows) {
    row.style.height = `${HEADER_ROW_HEIGHT_PX}px`;
    head.append(row);
  }
  const body = document.createElement('tbody');
  table.append(head, body);
  const scroller = document.createElement('div');
  scroller.className = `sl-scroller ${options.className}-scroller`;
  scroller.tabIndex = 0;
  scroller.setAttribute('role', 'group');
  scroller.setAttribute('aria-label', options.scrollerLabel);
  scroller.append(table);
  const rows = new VirtualRows<R>({
    scroller,
    body,
    rowHeight: options.rowHeight,
    headerHeight: options.headerRows.length * HEADER_ROW_HEIGHT_PX,
    columnCount: options.columnCount,
    createRow: options.createRow,
    onWindowChange: options.onWindowChange,
  });
  return { scroller, rows };
}
