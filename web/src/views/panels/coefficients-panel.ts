/**
 * The coefficients panel: for each interval i (from P_i to P_{i+1}; P_n = P_0 when closed) the
 * local cubic x(ū) = a0 + a1 ū + a2 ū² + a3 ū³ and the same for y, with the Hermite formulas
 *   a0 = x_i,  a1 = x'_i h_i,  a2 = 3(x_{i+1} - x_i) - 2 x'_i h_i - x'_{i+1} h_i,
 *   a3 = 2(x_i - x_{i+1}) + x'_i h_i + x'_{i+1} h_i,
 * as the core computed them, and the interval's arc length L_i = ∫ |P′(u)| du over [u_i, u_{i+1}]
 * (the core's Gauss–Legendre, for the rows on screen). Each cell carries the exact value in data-value.
 */

import type { HeldSolution } from '../../core';
import { needsSecondModule } from '../../core/error';
import { NUMBERS_PER_INTERVAL, PAIRS_PER_INTERVAL } from '../../core/layout';
import { element, largestMagnitude, NumberCell, setText, withSubscripts } from '../../ui/cells';
import type { ViewFactory } from '../../view/frame';
import { createTablePanel, panelTable } from './table-panel';
import { columnHeader, type VirtualRow } from './virtual-rows';

/** Two lines per row: the x coefficients above the y coefficients. */
const ROW_HEIGHT_PX = 48;

/** a0..a3: the coefficients of one coordinate. */
const COEFFICIENT_COUNT = PAIRS_PER_INTERVAL;

/** The interval, the coordinate labels, a0..a3, then the arc length. */
const COLUMN_COUNT = 3 + COEFFICIENT_COUNT;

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
  /** L_i, on the row's first line. */
  readonly length: NumberCell<HTMLDivElement>;
}

export const createCoefficientsPanel: ViewFactory = (root, context) => {
  const { t } = context;
  const caption = element(
    'div',
    'sl-formula',
    element('p', null, withSubscripts(t('coefficients.caption'))),
    element('ul', 'sl-formula__list', ...FORMULAS.map((formula) => element('li', null, withSubscripts(formula)))),
    element('p', null, t('coefficients.sameForY')),
  );
  const header = element(
    'tr',
    null,
    columnHeader('i', t('coefficients.column.interval')),
    columnHeader(element('span', 'sl-visually-hidden', t('coefficients.column.coordinateName')), t('coefficients.column.coordinate')),
  );
  for (let k = 0; k < COEFFICIENT_COUNT; k++)
    header.append(columnHeader(withSubscripts(`a_${k}`), t('coefficients.column.a', { k: String(k) })));
  header.append(columnHeader(withSubscripts('L_i'), t('coefficients.column.length')));
  const table = panelTable<IntervalRow>({
    table: {
      label: t('coefficients.tableLabel'),
      scrollerLabel: t('coefficients.scrollerLabel'),
      className: 'sl-coefficients-table',
      headerRows: [header],
      rowHeight: ROW_HEIGHT_PX,
      columnCount: COLUMN_COUNT,
      createRow: createIntervalRow,
    },
    kind: 'interval',
    selectableRows: (latest) => latest?.solution.intervalCount ?? 0,
    rowCount: (frame) => frame.solution.intervalCount,
    draw: (frame) => {
      const { solution } = frame;
      const { pointCount } = solution;
      const lengthOf = lengthsInChunks(solution);
      return (row, index) => {
        if (row.index !== index) {
          row.index = index;
          row.element.dataset.row = String(index);
          setText(row.label, String(index));
          row.label.title = t('coefficients.rowTitle', { from: String(index), to: String(index + 1 < pointCount ? index + 1 : 0) });
        }
        // The length first: its core call may grow wasm memory, which detaches any view of it read
        // before, so the coefficients are read after it, and again for every row.
        row.length.set(lengthOf(index));
        const coefficients = solution.coefficients;
        const offset = NUMBERS_PER_INTERVAL * index;
        const scales = [0, 1].map((axis) => largestMagnitude(coefficients, offset + axis, 2, COEFFICIENT_COUNT));
        for (const [k, cell] of row.cells.entries()) cell.set(coefficients[offset + k] ?? null, scales[k % 2]);
      };
    },
  });
  return createTablePanel(root, context, {
    name: 'coefficients',
    title: t('coefficients.title'),
    testId: 'coefficients',
    above: [caption],
    tables: [table],
    redrawWhen: ({ solution, state, hover }) => [
      solution,
      state.curve.closed,
      state.curve.points.length,
      state.view.selectedInterval,
      hover,
    ],
  });
};

/** Intervals whose lengths one core call computes: about the rows a panel shows at once. */
const LENGTH_CHUNK = 16;

/**
 * L_i of the rows a frame draws, read from the core LENGTH_CHUNK intervals at a time from the first
 * row that needs them (the rows come in order: one call for a screen of rows); null (an empty cell)
 * while the core's second module, which computes them, has not arrived.
 */
function lengthsInChunks(solution: HeldSolution): (interval: number) => number | null {
  let from = 0;
  let chunk: Float64Array = new Float64Array(0);
  return (interval) => {
    if (interval < from || interval >= from + chunk.length) {
      from = interval;
      try {
        chunk = solution.intervalLengths(from, Math.min(from + LENGTH_CHUNK, solution.intervalCount));
      } catch (cause) {
        if (!needsSecondModule(cause)) throw cause;
        return null;
      }
    }
    return chunk[interval - from] ?? Number.NaN;
  };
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
    element(
      'td',
      'sl-number',
      (cells[2 * k] as NumberCell<HTMLDivElement>).element,
      (cells[2 * k + 1] as NumberCell<HTMLDivElement>).element,
    ),
  );
  const length = new NumberCell(element('div', 'sl-line'));
  length.element.dataset.testid = 'interval-length';
  const tr = element('tr', 'sl-row', label, axisLabels, ...columns, element('td', 'sl-number', length.element));
  tr.style.height = `${ROW_HEIGHT_PX}px`;
  return { element: tr, index: -1, label, cells, length };
}
