/**
 * The B-spline panel's bridge to the course (interpolate mode, issue 27 item 4): the points are
 * data points Q_i at the curve's knots u_i, and the cubic B-spline through them is the C² spline
 * of the Hermite methods. It shows the knot vector, the tridiagonal system its unknown control
 * points solve (with live numbers, drawn by the matrix panel's own table, ui/system-table.ts),
 * the control points, and interval by interval the B-spline's a0..a3 beside the Hermite spline's
 * with the largest difference.
 *
 * Everything comes from the frame's bridge (frame.bspline.bridge: the B-spline core's
 * interpolation and the curve core's solve of the same points, made by the frame loop); a long
 * curve shows the rows near the selected point.
 */
import { type BSplineEnd, largestSpanDifference, type Vec2 } from '../../core';
import type { MessageKey } from '../../messages';
import { element, NumberCell, setProperty, setText, withSubscripts } from '../../ui/cells';
import { formatNumber, numberList } from '../../ui/format';
import { KNOTS_NAMES, SPLINE_NAMES } from '../../ui/names';
import {
  type BandedSystem,
  columnsKey,
  createSystemRow,
  DENSE_MATRIX_LIMIT,
  matrixColumns,
  type SystemNotation,
  type SystemRow,
  systemHeaderCells,
  updateSystemRow,
} from '../../ui/system-table';
import type { RowRange } from '../../ui/table-rows';
import type { BSplineBridge, Frame, ViewContext } from '../../view/frame';

/** The unknowns of the interpolation's system: the control points P_1, P_2, … (P_0 and the last are the end points). */
const CONTROL_NOTATION: SystemNotation = {
  symbol: 'P',
  first: 1,
  keys: {
    rowHint: 'bspline.system.rowHint',
    column: 'bspline.system.column',
    entry: 'bspline.system.entry',
    equation: 'bspline.system.equation',
    solved: 'bspline.system.solved',
  },
};

/** An interval the Hermite spline lacks (never, for the same points): no numbers. */
const MISSING_SPAN: readonly [Vec2, Vec2, Vec2, Vec2] = [
  [Number.NaN, Number.NaN],
  [Number.NaN, Number.NaN],
  [Number.NaN, Number.NaN],
  [Number.NaN, Number.NaN],
];

/** At most this many rows of each table; a longer curve shows the rows near the selection. */
const WINDOW_ROWS = DENSE_MATRIX_LIMIT;

/** Below this largest difference, relative to the largest coefficient, the two curves are the same to rounding. */
const SAME_CURVE_TOLERANCE = 1e-12;

const LEAD_KEYS: Readonly<Record<BSplineEnd, MessageKey>> = {
  natural: 'bspline.bridge.lead',
  clamped: 'bspline.bridge.lead',
  'not-a-knot': 'bspline.bridge.leadNotAKnot',
};

const ROWS_KEYS: Readonly<Record<BSplineEnd, MessageKey>> = {
  natural: 'bspline.bridge.rows.natural',
  clamped: 'bspline.bridge.rows.clamped',
  'not-a-knot': 'bspline.bridge.rows.notAKnot',
};

/** `size` rows, or the WINDOW_ROWS of them around `center`. */
function windowAround(size: number, center: number): RowRange {
  if (size <= WINDOW_ROWS) return { first: 0, last: size };
  const first = Math.min(Math.max(0, center - Math.floor(WINDOW_ROWS / 2)), size - WINDOW_ROWS);
  return { first, last: first + WINDOW_ROWS };
}

/** A point as "(x, y)". */
function pairText([x, y]: Vec2): string {
  return `(${formatNumber(x)}, ${formatNumber(y)})`;
}

/** A table cell with a pair and its exact numbers in data-values. */
function pairCell(point: Vec2): HTMLTableCellElement {
  const cell = element('td', null, pairText(point));
  cell.dataset.values = point.join(',');
  return cell;
}

function headerRow(...texts: (string | Node)[]): HTMLTableSectionElement {
  return element('thead', null, element('tr', null, ...texts.map((text) => element('th', null, text))));
}

/** A wide table in a region of its own that scrolls sideways (and takes the focus, for the keyboard). */
function scroll(table: HTMLTableElement, label: string): HTMLElement {
  const region = element('div', 'sl-bspline__scroll', table);
  region.tabIndex = 0;
  region.setAttribute('role', 'region');
  region.setAttribute('aria-label', label);
  return region;
}

export class BridgeSection {
  readonly element: HTMLElement;
  readonly #context: ViewContext;
  readonly #lead: HTMLElement;
  readonly #rows: HTMLElement;
  readonly #windowNote: HTMLElement;
  readonly #systemHead: HTMLTableRowElement;
  readonly #systemBody: HTMLTableSectionElement;
  readonly #systemRows: SystemRow[] = [];
  readonly #control: HTMLTableSectionElement;
  readonly #compareText: HTMLElement;
  readonly #compare: HTMLTableElement;
  readonly #largest: HTMLElement;
  /** What the tables were last drawn from: the bridge and the rows in view. */
  #drawn: { readonly bridge: BSplineBridge; readonly center: number } | null = null;

  /** `useControl`: makes the interpolating curve's control points the points (the panel's button). */
  constructor(context: ViewContext, useControl: () => void) {
    this.#context = context;
    const { t } = context;
    this.#lead = element('p', null);
    this.#rows = element('p', 'sl-bspline__help');
    this.#windowNote = element('p', 'sl-panel__note');
    this.#systemHead = element('tr', null);
    this.#systemBody = element('tbody', null);
    const system = element('table', 'sl-system-table sl-bspline__system', element('thead', null, this.#systemHead), this.#systemBody);
    system.dataset.testid = 'bspline-system';
    system.setAttribute('aria-label', t('bspline.bridge.systemLabel'));
    this.#control = element('tbody', null);
    const control = element('table', 'sl-bspline__hermite', headerRow('i', withSubscripts('P_i')), this.#control);
    control.dataset.testid = 'bspline-control';
    const use = element('button', null, t('bspline.bridge.useControl'));
    use.type = 'button';
    use.dataset.testid = 'bspline-use-control';
    use.addEventListener('click', useControl);
    this.#compareText = element('p', null);
    this.#compare = element(
      'table',
      'sl-bspline__hermite sl-bspline__compare',
      headerRow(
        t('bspline.bridge.intervalColumn'),
        t('bspline.bridge.curveColumn'),
        'a0',
        'a1',
        'a2',
        'a3',
        t('bspline.bridge.differenceColumn'),
      ),
    );
    this.#compare.dataset.testid = 'bspline-compare';
    this.#largest = element('p', 'sl-bspline__largest');
    this.#largest.dataset.testid = 'bspline-largest';
    this.element = element(
      'section',
      'sl-bspline__section',
      element('h3', 'sl-bspline__heading', t('bspline.bridge.heading')),
      this.#lead,
      this.#rows,
      this.#windowNote,
      scroll(system, t('bspline.bridge.systemLabel')),
      element('p', null, t('bspline.bridge.control')),
      control,
      element('p', 'sl-bspline__row', use),
      this.#compareText,
      scroll(this.#compare, t('bspline.bridge.compareLabel')),
      this.#largest,
    );
    this.element.dataset.testid = 'bspline-bridge';
  }

  render(frame: Frame): void {
    const bridge = frame.bspline?.bridge ?? null;
    setProperty(this.element, 'hidden', bridge === null);
    if (bridge === null) return;
    const { view } = frame.state;
    const center = view.selectedPoint ?? view.selectedInterval ?? 0;
    const drawn = this.#drawn;
    if (drawn !== null && drawn.bridge === bridge && drawn.center === center) return;
    this.#drawn = { bridge, center };
    this.#renderText(frame, bridge);
    const size = bridge.interpolation.system.diagonal.length;
    const rows = windowAround(size, center);
    this.#renderSystem(bridge, rows);
    this.#renderControl(bridge.interpolation.curve.control, windowAround(bridge.interpolation.curve.control.length, center));
    this.#renderComparison(bridge, windowAround(bridge.spans.length, center));
    const { t } = this.#context;
    setProperty(this.#windowNote, 'hidden', size <= WINDOW_ROWS);
    setText(this.#windowNote, t('bspline.bridge.window', { first: rows.first, last: rows.last - 1, count: size }));
  }

  #renderText(frame: Frame, bridge: BSplineBridge): void {
    const { t } = this.#context;
    const curve = frame.state.curve;
    const count = curve.points.length;
    const controls = bridge.interpolation.curve.control.length;
    const knots = t(curve.mode === 'function' ? 'bspline.bridge.functionKnots' : KNOTS_NAMES[curve.parametrization]);
    this.#lead.replaceChildren(
      withSubscripts(
        t(LEAD_KEYS[bridge.end], {
          count,
          last: count - 1,
          knots,
          controls,
          controlLast: controls - 1,
          unknownLast: controls - 2,
          vector: numberList(bridge.interpolation.curve.knots),
        }),
      ),
    );
    this.#rows.replaceChildren(withSubscripts(t(ROWS_KEYS[bridge.end])));
    const method = t(SPLINE_NAMES[bridge.end]);
    this.#compareText.replaceChildren(withSubscripts(t('bspline.bridge.compare', { method })));
  }

  /** The system's rows in `rows` (all of a small one), drawn as the matrix panel draws its system. */
  #renderSystem(bridge: BSplineBridge, rows: RowRange): void {
    const { t } = this.#context;
    const { lower, diagonal, upper, rhs, solution } = bridge.interpolation.system;
    const size = diagonal.length;
    const system: BandedSystem = { lower, diagonal, upper, rhs: rhs.flat(), cyclic: false };
    const columns = matrixColumns(size, false, rows, size <= WINDOW_ROWS);
    this.#systemHead.replaceChildren(...systemHeaderCells(t, columns, CONTROL_NOTATION));
    const count = rows.last - rows.first;
    while (this.#systemRows.length < count) this.#systemRows.push(createSystemRow(CONTROL_NOTATION));
    this.#systemRows.length = count;
    const input = { system, columns, columnsKey: columnsKey(columns), unknowns: solution.flat(), notation: CONTROL_NOTATION };
    for (const [k, row] of this.#systemRows.entries()) updateSystemRow(t, row, rows.first + k, input);
    this.#systemBody.replaceChildren(...this.#systemRows.map((row) => row.element));
  }

  #renderControl(control: readonly Vec2[], rows: RowRange): void {
    const items = control
      .slice(rows.first, rows.last)
      .map((point, k) => element('tr', null, element('td', null, String(rows.first + k)), pairCell(point)));
    this.#control.replaceChildren(...items);
  }

  /** Interval by interval: the B-spline's a0..a3 and the Hermite spline's, and their largest difference. */
  #renderComparison(bridge: BSplineBridge, rows: RowRange): void {
    const { t } = this.#context;
    const method = t(SPLINE_NAMES[bridge.end]);
    const bodies = bridge.spans.slice(rows.first, rows.last).map((span, k) => {
      const i = rows.first + k;
      const hermite = bridge.hermite[i] ?? MISSING_SPAN;
      const difference = largestSpanDifference([span], [hermite]);
      const index = element('th', null, String(i));
      index.scope = 'rowgroup';
      index.rowSpan = 2;
      const differenceCell = new NumberCell();
      differenceCell.set(difference);
      differenceCell.element.rowSpan = 2;
      const bspline = element(
        'tr',
        null,
        index,
        element('td', null, t('bspline.bridge.bspline')),
        ...span.a.map(pairCell),
        differenceCell.element,
      );
      bspline.dataset.curve = 'bspline';
      const spline = element('tr', null, element('td', null, method), ...hermite.map(pairCell));
      spline.dataset.curve = 'hermite';
      const body = element('tbody', null, bspline, spline);
      body.dataset.interval = String(i);
      return body;
    });
    this.#compare.replaceChildren(this.#compare.tHead ?? element('thead', null), ...bodies);
    let scale = 1;
    for (const a of bridge.hermite) for (const [x, y] of a) scale = Math.max(scale, Math.abs(x), Math.abs(y));
    const same = bridge.largestDifference <= SAME_CURVE_TOLERANCE * scale;
    const difference = formatNumber(bridge.largestDifference);
    setText(this.#largest, t(same ? 'bspline.bridge.same' : 'bspline.bridge.differs', { difference, method }));
    this.#largest.dataset.value = String(bridge.largestDifference);
  }
}
