/**
 * The coefficients panel: for each interval i (from P_i to P_{i+1}; P_n = P_0 when closed) the
 * local cubic x(ū) = a0 + a1 ū + a2 ū² + a3 ū³ and the same for y, with the Hermite formulas
 *   a0 = x_i,  a1 = x'_i h_i,  a2 = 3(x_{i+1} - x_i) - 2 x'_i h_i - x'_{i+1} h_i,
 *   a3 = 2(x_i - x_{i+1}) + x'_i h_i + x'_{i+1} h_i,
 * as the core computed them. Each cell carries the exact value in data-value.
 */
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';
import { element, largestMagnitude, NumberCell, setText, withSubscripts } from '../../ui/cells';
import { PanelShell } from '../../view/panel-shell';
import { applyHighlight, linkRows, rowHighlight } from './row-linking';
import { columnHeader, createVirtualTable, type VirtualRow, type VirtualRows } from './virtual-rows';

/** Two lines per row: the x coefficients above the y coefficients. */
const ROW_HEIGHT_PX = 48;

/** a0..a3: the coefficients of one coordinate. */
const COEFFICIENT_COUNT = 4;

/** Numbers per interval in Solution.coefficients: a0x, a0y, a1x, a1y, a2x, a2y, a3x, a3y. */
const NUMBERS_PER_INTERVAL = 2 * COEFFICIENT_COUNT;

/** The interval, the coordinate labels, then a0..a3. */
const COLUMN_COUNT = 2 + COEFFICIENT_COUNT;

const AXES = ['x', 'y'] as const;

/** The Hermite formulas, in the notation of the course. */
const FORMULAS = [
  'a_0 = x_i',
  'a_1 = x′_i h_i',
  'a_2 = 3(x_{i+1} − x_i) − 2x′_i h_i − x′_{i+1} h_i',
  'a_3 = 2(x_i − x_{i+1}) + x′_i h_i + x′_{i+1} h_i',
] as const;

interface IntervalRow extends VirtualRow {
  index: number;
  readonly label: HTMLTableCellElement;
  /** In the order of Solution.coefficients: a0x, a0y, a1x, ... */
  readonly cells: readonly NumberCell<HTMLDivElement>[];
}

export const createCoefficientsPanel: ViewFactory = (root, context) => new CoefficientsPanel(root, context);

class CoefficientsPanel implements View {
  readonly #shell: PanelShell;
  readonly #rows: VirtualRows<IntervalRow>;
  readonly #unlink: () => void;
  #frame: Frame | null = null;
  #drawn: Frame | null = null;
  #lastSelected: number | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#shell = new PanelShell(root, context, { name: 'coefficients', title: 'Coefficients', testId: 'coefficients', render: (frame) => this.render(frame) });
    const caption = element(
      'div',
      'sl-formula',
      element('p', null, withSubscripts('On interval i, from P_i to P_{i+1}: x(ū) = a_0 + a_1 ū + a_2 ū² + a_3 ū³ with ū = (u − u_i)/h_i, where')),
      element('ul', 'sl-formula__list', ...FORMULAS.map((formula) => element('li', null, withSubscripts(formula)))),
      element('p', null, 'and the same for y(ū) on the second line of each row.'),
    );
    const header = element('tr', null, columnHeader('i', 'Interval i, from P_i to P_{i+1}'), columnHeader('', 'The coordinate: x above, y below'));
    for (let k = 0; k < COEFFICIENT_COUNT; k++) header.append(columnHeader(withSubscripts(`a_${k}`), `a${k} of x (first line) and of y (second line)`));
    const { scroller, rows } = createVirtualTable<IntervalRow>({
      label: 'Hermite coefficients a0 to a3 of x and of y, one row per interval',
      scrollerLabel: 'Coefficients table: the arrow keys select an interval',
      className: 'sl-coefficients-table',
      headerRows: [header],
      rowHeight: ROW_HEIGHT_PX,
      columnCount: COLUMN_COUNT,
      createRow: createIntervalRow,
      onWindowChange: () => this.#redraw(),
    });
    this.#rows = rows;
    this.#unlink = linkRows({ container: scroller, context, kind: 'interval', rowCount: () => this.#frame?.solution.intervalCount ?? 0 });
    this.#shell.body.append(caption, scroller);
  }

  render(frame: Frame): void {
    this.#frame = frame;
    if (!this.#shell.update(frame)) return;
    const drawn = this.#drawn;
    if (
      drawn !== null &&
      drawn.solution === frame.solution &&
      drawn.state.closed === frame.state.closed &&
      drawn.state.points.length === frame.state.points.length &&
      drawn.state.selectedInterval === frame.state.selectedInterval &&
      drawn.hover === frame.hover
    ) {
      return;
    }
    this.#drawn = frame;
    const selected = frame.state.selectedInterval;
    if (selected !== null && selected !== this.#lastSelected) this.#rows.reveal(frame.solution.intervalCount, selected);
    this.#lastSelected = selected;
    this.#redraw();
  }

  destroy(): void {
    this.#unlink();
    this.#rows.destroy();
    this.#shell.destroy();
  }

  /** Renders the rows in the window from the last frame (also after a scroll). */
  #redraw(): void {
    const frame = this.#frame;
    if (frame === null) return;
    const { coefficients, intervalCount, pointCount } = frame.solution;
    this.#rows.render(intervalCount, (row, index) => {
      if (row.index !== index) {
        row.index = index;
        row.element.dataset.row = String(index);
        setText(row.label, String(index));
        row.label.title = `From P${index} to P${index + 1 < pointCount ? index + 1 : 0}`;
      }
      const offset = NUMBERS_PER_INTERVAL * index;
      const scales = [0, 1].map((axis) => largestMagnitude(coefficients, offset + axis, 2, COEFFICIENT_COUNT));
      row.cells.forEach((cell, k) => cell.set(coefficients[offset + k] ?? null, scales[k % 2]));
      applyHighlight(row.element, rowHighlight(frame, 'interval', index));
    });
  }
}

function createIntervalRow(): IntervalRow {
  const label = element('th', 'sl-index');
  label.scope = 'row';
  const axisLabels = element('td', 'sl-axis-labels', ...AXES.map((axis) => element('div', 'sl-line', `${axis}(ū)`)));
  // One column per a_k, with a line for x over a line for y (Solution.coefficients interleaves them).
  const cells = Array.from({ length: NUMBERS_PER_INTERVAL }, (_, k) => {
    const cell = new NumberCell(element('div', 'sl-line'));
    cell.element.dataset.coefficient = `a${Math.floor(k / 2)}${AXES[k % 2]}`;
    return cell;
  });
  const columns = Array.from({ length: COEFFICIENT_COUNT }, (_, k) =>
    element('td', 'sl-number', (cells[2 * k] as NumberCell<HTMLDivElement>).element, (cells[2 * k + 1] as NumberCell<HTMLDivElement>).element),
  );
  const tr = element('tr', 'sl-row', label, axisLabels, ...columns);
  tr.style.height = `${ROW_HEIGHT_PX}px`;
  return { element: tr, index: -1, label, cells };
}
