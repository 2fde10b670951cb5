/**
 * The system panel. For the natural family (natural, clamped, not-a-knot, closed periodic): the
 * tridiagonal system the core solved, in the course's scaling, as a banded grid with the unknowns
 * and the right-hand sides for x and y. For finite differences and cardinal splines, which solve
 * no system: the slope formula at each knot with its numbers substituted.
 *
 * Row i stands for knot i: it is highlighted when knot i is hovered or selected anywhere (the
 * stepper drives the active row of the Thomas algorithm this way, through the selection).
 */

import type { TridiagonalSystem } from '../../core/types';
import type { Translator } from '../../messages';
import { knotShapeAt } from '../../state/family-edits';
import { type EndCondition, PARABOLA_POINT_COUNT, solvesSystem } from '../../state/state';
import { element, setProperty, setText, withSubscripts } from '../../ui/cells';
import { formatNumber } from '../../ui/format';
import { FAMILY_TITLES } from '../../ui/names';
import {
  BAND_COLUMNS,
  columnsKey,
  createSystemRow,
  type MatrixLayout,
  matrixColumns,
  narrowerLayout,
  SYSTEM_ROW_HEIGHT_PX,
  type SystemRow,
  systemHeaderCells,
  updateSystemRow,
  widestLayout,
} from '../../ui/system-table';
import type { Frame, ViewFactory } from '../../view/frame';
import {
  createFormulaRow,
  FORMULA_ROW_HEIGHT_PX,
  type FormulaMethod,
  type FormulaRow,
  symbolicFormulas,
  updateFormulaRow,
} from './slope-formulas';
import { createTablePanel, type PanelTable, panelTable, type TablePanelAccess } from './table-panel';
import { columnHeader, type VirtualRow, type VirtualRows } from './virtual-rows';

/** Cells of a system row besides the matrix: the row label and the equation "x'_i = d_x d_y". */
const SYSTEM_EXTRA_COLUMNS = 2;

/** The interior row of the C2 system in the course's scaling (MATH.md). */
const INTERIOR_ROW =
  'h_i x′_{i−1} + 2(h_{i−1} + h_i) x′_i + h_{i−1} x′_{i+1} = 3(h_i/h_{i−1})(x_i − x_{i−1}) + 3(h_{i−1}/h_i)(x_{i+1} − x_i)';

/** The rows of the system for each end condition (a closed curve has only interior rows). */
function systemFormulas(t: Translator, system: TridiagonalSystem, end: EndCondition): readonly string[] {
  const interior = INTERIOR_ROW;
  if (system.cyclic) return [t('matrix.cyclic.rows', { interior }), t('matrix.cyclic.corners')];
  const interiorRow = t('matrix.interiorRow', { interior });
  switch (end) {
    case 'natural':
      return [t('matrix.natural.first'), interiorRow, t('matrix.natural.last'), t('matrix.natural.uniform')];
    case 'clamped':
      return [t('matrix.clamped.first'), interiorRow, t('matrix.clamped.last')];
    case 'not-a-knot':
      if (system.diagonal.length === PARABOLA_POINT_COUNT) {
        return [
          t('matrix.parabola.lead'),
          t('matrix.parabola.first'),
          t('matrix.parabola.middle', { interior }),
          t('matrix.parabola.last'),
        ];
      }
      return [t('matrix.notAKnot.first'), interiorRow, t('matrix.notAKnot.last')];
  }
}

export const createMatrixPanel: ViewFactory = (root, context) => {
  // Every knot's row can be selected, in both tables.
  const selectableRows = (): number => context.store.state.curve.points.length;
  const { t } = context;
  const system = new SystemTable(t, selectableRows);
  const formulas = formulaTable(t, system.caption, system.windowNote, selectableRows);
  return createTablePanel(root, context, {
    name: 'matrix',
    title: t('matrix.systemTitle'),
    testId: 'matrix',
    // Finite differences and cardinal splines solve no system: the heading says what is shown, open or closed.
    titleOf: (frame) => t(solvesSystem(frame.solvedCurve) ? 'matrix.systemTitle' : 'matrix.formulasTitle'),
    above: [system.caption.element, system.windowNote],
    tables: [panelTable(system), formulas],
    tableOf: (frame) => (solvesSystem(frame.solvedCurve) ? 0 : 1),
    showsSystem: true,
    redrawWhen: ({ solution, solvedCurve, state, hover }) => [solution, solvedCurve, state.view.selectedPoint, state.curve.closed, hover],
    attach: (panel) => system.fitToWidth(panel),
  });
};

/** The panel's caption: a lead sentence and one line per formula, replaced when what it explains changes. */
class Caption {
  readonly element = element('div', 'sl-formula');
  #key = '';

  /** Replaces the caption when `key` changes. */
  set(key: string, lead: string, formulas: readonly string[]): void {
    if (key === this.#key) return;
    this.#key = key;
    this.element.replaceChildren(
      element('p', null, lead),
      element('ul', 'sl-formula__list', ...formulas.map((formula) => element('li', null, withSubscripts(formula)))),
    );
  }
}

/** The tridiagonal system as a table: one row per knot, in the layout that fits the panel's width. */
class SystemTable implements PanelTable<SystemRow> {
  readonly kind = 'point' as const;
  readonly caption = new Caption();
  readonly windowNote = element('p', 'sl-panel__note');
  readonly #header = element('tr', null);
  readonly table: PanelTable<SystemRow>['table'];
  readonly #t: Translator;
  #headerKey = '';
  /**
   * The system's layout: the widest that fits the scroller's width. The last narrowing happened
   * for `#narrowedSize` unknowns at the scroller width `#narrowedWidth`; a wider scroller or
   * another size starts again from the widest (so the layout cannot flip back and forth at one
   * width).
   */
  #layout: MatrixLayout = 'whole';
  #narrowedSize = 0;
  #narrowedWidth = 0;
  readonly selectableRows: () => number;

  /** `selectableRows`: the rows the arrow keys select among now. */
  constructor(t: Translator, selectableRows: () => number) {
    this.#t = t;
    this.selectableRows = selectableRows;
    this.table = {
      label: t('matrix.tableLabel'),
      scrollerLabel: t('matrix.scrollerLabel'),
      className: 'sl-system-table',
      headerRows: [this.#header],
      rowHeight: SYSTEM_ROW_HEIGHT_PX,
      columnCount: SYSTEM_EXTRA_COLUMNS,
      createRow: createSystemRow,
    };
  }

  rowCount(frame: Frame): number {
    return frame.solution.system?.diagonal.length ?? 0;
  }

  /**
   * Narrows the system's layout while it is wider than the scroller (the right-hand sides would
   * cover the last columns, or the student would have to find a sideways scroll), and starts from
   * the widest again once the scroller has grown past the width that was too narrow. Returns
   * what stops watching the widths.
   */
  fitToWidth(panel: TablePanelAccess): () => void {
    const scroller = panel.scrollers[0] as HTMLElement;
    const fit = (): void => {
      const width = scroller.clientWidth;
      const size = panel.frame?.solution.system?.diagonal.length ?? 0;
      if (width === 0 || size === 0) return;
      if (width > this.#narrowedWidth && this.#layout !== widestLayout(size)) {
        this.#layout = widestLayout(size);
        panel.redraw();
      }
      // Narrower until it fits: measuring again after a redraw lays out at once, but only while the
      // layout narrows (a narrower layout may be no narrower, e.g. the window of a small matrix).
      while (scroller.scrollWidth > width && this.#layout !== 'band') {
        this.#layout = narrowerLayout(this.#layout);
        this.#narrowedSize = size;
        this.#narrowedWidth = width;
        panel.redraw();
      }
    };
    // Observers report after layout: reading the widths there forces none.
    const observer = new ResizeObserver(fit);
    observer.observe(scroller);
    const table = scroller.firstElementChild;
    if (table !== null) observer.observe(table);
    return () => observer.disconnect();
  }

  draw(frame: Frame, rows: VirtualRows<SystemRow>): (row: SystemRow, index: number) => void {
    const system = frame.solution.system;
    const t = this.#t;
    // No C² curve solved yet (a link whose points make none): no rows (rowCount is 0), no caption.
    if (system === null) {
      this.caption.set('none', '', []);
      return () => {};
    }
    const { end } = frame.solvedCurve;
    this.caption.set(`system:${end}:${system.cyclic}`, t('matrix.systemLead'), systemFormulas(t, system, end));
    const size = system.diagonal.length;
    if (size !== this.#narrowedSize) {
      this.#layout = widestLayout(size);
      this.#narrowedSize = size;
      this.#narrowedWidth = 0;
    }
    const visible = rows.visibleRange(size);
    const band = this.#layout === 'band';
    const columns = band ? BAND_COLUMNS : matrixColumns(size, system.cyclic, visible, this.#layout === 'whole');
    const key = columnsKey(columns);
    if (key !== this.#headerKey) {
      this.#headerKey = key;
      this.#header.replaceChildren(...systemHeaderCells(t, columns));
      rows.setColumnCount(columns.length + SYSTEM_EXTRA_COLUMNS);
    }
    setProperty(this.windowNote, 'hidden', this.#layout === 'whole');
    if (band) {
      setText(this.windowNote, t(system.cyclic ? 'matrix.bandNoteCyclic' : 'matrix.bandNote', { size }));
    } else if (this.#layout === 'window') {
      const near = { size, first: String(visible.first), last: String(Math.max(visible.first, visible.last - 1)) };
      setText(this.windowNote, t(system.cyclic ? 'matrix.windowNoteCyclic' : 'matrix.windowNote', near));
    }
    const input = { system, columns, columnsKey: key, unknowns: frame.solution.slopes };
    return (row, index) => updateSystemRow(t, row, index, input);
  }
}

/**
 * The slope formula at each knot with the numbers substituted, for the methods that solve no
 * system; it shares the system's caption and hides its window note.
 */
function formulaTable(t: Translator, caption: Caption, windowNote: HTMLElement, selectableRows: () => number): PanelTable<VirtualRow> {
  return panelTable<FormulaRow>({
    table: {
      label: t('matrix.formulaTableLabel'),
      scrollerLabel: t('matrix.formulaScrollerLabel'),
      className: 'sl-formula-table',
      headerRows: [
        element(
          'tr',
          null,
          columnHeader('i', t('matrix.column.knot')),
          columnHeader(withSubscripts(t('matrix.column.formula')), t('matrix.column.formulaHint')),
          columnHeader(t('matrix.column.value'), t('matrix.column.valueHint'), 'sl-sticky-end'),
        ),
      ],
      rowHeight: FORMULA_ROW_HEIGHT_PX,
      columnCount: 3,
      createRow: createFormulaRow,
    },
    kind: 'point',
    selectableRows,
    rowCount: (frame) => frame.solution.pointCount,
    draw: (frame) => {
      const { solvedCurve, solution } = frame;
      const method = solvedCurve.family as FormulaMethod;
      // No curve yet (a C² state never solved has no system either): no formulas to explain.
      if (solvedCurve.family === 'natural') {
        caption.set('formula:none', '', []);
        return () => {};
      }
      const family = t(FAMILY_TITLES[method]);
      const lead =
        method === 'cardinal'
          ? t('matrix.formulaLeadTension', { family, tension: formatNumber(solvedCurve.tension) })
          : method === 'kochanek-bartels'
            ? t('matrix.formulaLeadShapes', {
                family,
                tension: formatNumber(solvedCurve.tension),
                continuity: formatNumber(solvedCurve.continuity),
                bias: formatNumber(solvedCurve.bias),
              })
            : t('matrix.formulaLead', { family });
      caption.set(`formula:${method}:${solvedCurve.closed}:${lead}`, lead, symbolicFormulas(t, method, solvedCurve.closed));
      setProperty(windowNote, 'hidden', true);
      const input = {
        method,
        points: solvedCurve.points,
        knots: solution.knots,
        closed: solvedCurve.closed,
        tension: solvedCurve.tension,
        shapeAt: (knot: number) => knotShapeAt(solvedCurve, knot),
      };
      return (row, index) => updateFormulaRow(row, index, input, solution.slopes);
    },
  });
}
