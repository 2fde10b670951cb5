/**
 * The one table panel: a side panel (PanelShell) whose numbers are virtual tables of rows that
 * stand for knots or intervals. The points, coefficients and matrix panels are its configurations:
 * each declares its tables (columns, row count, how a row is drawn), what it shows above them,
 * and the frame fields its rows are drawn from (`redrawWhen`).
 *
 * For every frame the panel keeps the frame (a scroll redraws the rows from it), lets the shell
 * show or hide it, and skips it when none of the declared fields changed (compared element-wise,
 * by identity). Otherwise it shows the table the frame needs, scrolls a newly selected row into
 * view, and redraws the rows in the window. Hover, click, focus and the arrow keys link each
 * table's rows to the rest of the editor (row-linking.ts); rows with a `data-row` are highlighted
 * as the hover target, the selection, or related to them.
 */

import { selectedIndex } from '../../state/selection';
import type { EditorState, PanelName } from '../../state/state';
import { setProperty } from '../../ui/cells';
import type { Frame, View, ViewContext } from '../../view/frame';
import { PanelShell } from '../../view/panel-shell';
import { applyHighlight, linkRows, NO_HIGHLIGHT, type RowKind, rowHighlight } from './row-linking';
import { createVirtualTable, type VirtualRow, type VirtualRows, type VirtualTableOptions } from './virtual-rows';

/** One virtual table of a table panel. */
export interface PanelTable<R extends VirtualRow> {
  /** The table's names, header rows, row height and columns (the panel redraws on scrolls). */
  readonly table: Omit<VirtualTableOptions<R>, 'onWindowChange'>;
  /** What the rows stand for: knots or intervals (hover, selection, highlight). */
  readonly kind: RowKind;
  /** The rows that the arrow keys select among now; `latest` is the latest frame given to the panel. */
  selectableRows(latest: Frame | null): number;
  /** The rows `frame` shows (a newly selected one of them is scrolled into view). */
  rowCount(frame: Frame): number;
  /**
   * Prepares the table for drawing the rows of `frame` (its caption, header, columns) and returns
   * what draws one row; the panel then highlights the row.
   */
  draw(frame: Frame, rows: VirtualRows<R>): (row: R, index: number) => void;
}

/**
 * `table` as one of a panel's tables, whose rows' type the panel does not know: the panel hands
 * each table only the rows that table created.
 */
export function panelTable<R extends VirtualRow>(table: PanelTable<R>): PanelTable<VirtualRow> {
  return table as unknown as PanelTable<VirtualRow>;
}

/** What the panel gives a configuration's own listeners. */
export interface TablePanelAccess {
  /** The latest frame given to render. */
  readonly frame: Frame | null;
  /** The scroll containers of the tables, in the order of `tables`. */
  readonly scrollers: readonly HTMLElement[];
  /** Redraws the rows in the window from the latest frame. */
  redraw(): void;
}

/** A table panel's configuration. */
export interface TablePanelOptions {
  readonly name: PanelName;
  /** The heading (until `titleOf` gives another). */
  readonly title: string;
  /** A stable test hook on the section (data-testid). */
  readonly testId: string;
  /** The heading for `frame`, open or closed, when it depends on the frame. */
  readonly titleOf?: (frame: Frame) => string;
  /** What the body shows above the tables, in order (toolbars, captions, notes). */
  readonly above: readonly HTMLElement[];
  /** The tables, each made with panelTable (their rows' types differ). */
  readonly tables: readonly PanelTable<VirtualRow>[];
  /** The index in `tables` of the one table `frame` shows (the others are hidden); default 0. */
  readonly tableOf?: (frame: Frame) => number;
  /** The frame fields the rows and what surrounds them are drawn from: any change redraws them. */
  readonly redrawWhen: (frame: Frame) => readonly unknown[];
  /** Updates what the panel shows above the tables, for a frame that redraws the rows. */
  readonly beforeDraw?: (frame: Frame) => void;
  /** Adds the configuration's own listeners; returns what removes them. */
  readonly attach?: (panel: TablePanelAccess) => () => void;
  /** Whether the rows show the system or the Thomas records: the core computes them while the panel is open. */
  readonly showsSystem?: boolean;
}

/** Mounts a table panel into `root` (see the module comment). */
export function createTablePanel(root: HTMLElement, context: ViewContext, options: TablePanelOptions): View {
  return new TablePanel(root, context, options);
}

/** A table of the panel as mounted: its options, scroller and virtual rows. */
interface MountedTable {
  readonly spec: PanelTable<VirtualRow>;
  readonly scroller: HTMLElement;
  readonly rows: VirtualRows<VirtualRow>;
}

class TablePanel implements View, TablePanelAccess {
  readonly #options: TablePanelOptions;
  readonly #shell: PanelShell;
  readonly #tables: readonly MountedTable[];
  readonly #detach: readonly (() => void)[];
  #frame: Frame | null = null;
  /** The redraw keys of the frame last drawn into the rows, to skip frames that change none. */
  #drawn: readonly unknown[] | null = null;
  #lastSelected: number | null = null;

  constructor(root: HTMLElement, context: ViewContext, options: TablePanelOptions) {
    this.#options = options;
    const { name, title, testId } = options;
    this.#shell = new PanelShell(root, context, { name, title, testId, render: (frame) => this.render(frame) });
    this.#tables = options.tables.map((spec) => {
      const { scroller, rows } = createVirtualTable({ ...spec.table, onWindowChange: () => this.redraw() });
      return { spec, scroller, rows };
    });
    this.#shell.body.append(...options.above, ...this.scrollers);
    this.#detach = [
      ...this.#tables.map(({ spec, scroller }) => {
        return linkRows({ container: scroller, context, kind: spec.kind, rowCount: () => spec.selectableRows(this.#frame) });
      }),
      ...(options.attach === undefined ? [] : [options.attach(this)]),
    ];
  }

  get frame(): Frame | null {
    return this.#frame;
  }

  needsSystem(state: EditorState): boolean {
    return (this.#options.showsSystem ?? false) && state.view.panels.includes(this.#options.name);
  }

  get scrollers(): readonly HTMLElement[] {
    return this.#tables.map((table) => table.scroller);
  }

  render(frame: Frame): void {
    this.#frame = frame;
    if (this.#options.titleOf !== undefined) this.#shell.setTitle(this.#options.titleOf(frame));
    if (!this.#shell.update(frame)) return;
    const keys = this.#options.redrawWhen(frame);
    const drawn = this.#drawn;
    if (drawn !== null && drawn.length === keys.length && drawn.every((key, k) => key === keys[k])) return;
    this.#drawn = keys;
    this.#options.beforeDraw?.(frame);
    const shown = this.#shown(frame);
    for (const table of this.#tables) setProperty(table.scroller, 'hidden', table !== shown);
    const selected = selectedIndex(frame.state, shown.spec.kind);
    if (selected !== null && selected !== this.#lastSelected) shown.rows.reveal(shown.spec.rowCount(frame), selected);
    this.#lastSelected = selected;
    this.redraw();
  }

  /**
   * Renders the rows in the window of the table shown, from the latest frame (also after a scroll).
   * A closed panel draws nothing: its latest frame may lack what it shows (the system is solved
   * only while a view shows it), and the window of a panel being closed still reports a change.
   */
  redraw(): void {
    const frame = this.#frame;
    if (frame === null || !frame.state.view.panels.includes(this.#options.name)) return;
    const { spec, rows } = this.#shown(frame);
    const drawRow = spec.draw(frame, rows);
    rows.render(spec.rowCount(frame), (row, index) => {
      drawRow(row, index);
      const linked = row.element.dataset.row !== undefined;
      applyHighlight(row.element, linked ? rowHighlight(frame, spec.kind, index) : NO_HIGHLIGHT);
    });
  }

  destroy(): void {
    for (const detach of this.#detach) detach();
    for (const table of this.#tables) table.rows.destroy();
    this.#shell.destroy();
  }

  #shown(frame: Frame): MountedTable {
    const index = this.#options.tableOf?.(frame) ?? 0;
    return this.#tables[index] ?? (this.#tables[0] as MountedTable);
  }
}
