/**
 * The points and knots panel: one row per control point P_i = (x_i, y_i) with its knot u_i, the
 * step h_i = u_{i+1} - u_i of the interval that starts at P_i, and the slope m_i = (x'_i, y'_i).
 * The coordinates are text inputs: typing a number moves the point (the keyboard alternative to
 * dragging, WCAG 2.5.7); anything else is refused with a message and the point stays where it is.
 * A closed curve gets one more row, P_n = P_0 at u_n, and h_{n-1} runs from P_{n-1} back to P_0.
 */
import type { Frame, View, ViewContext, ViewFactory } from '../app/frame';
import { formatNumber } from '../format/number';
import { element, largestMagnitude, NumberCell, setClass, setProperty, setText, subscripted, uniqueId } from './cells';
import { parseNumber, refusalMessage } from './number-input';
import { PanelShell } from './panel-shell';
import { deletePoint, insertPointAfter, MIN_KEPT_POINTS, setCoordinate } from './point-edits';
import { applyHighlight, linkRows, rowHighlight } from './row-linking';
import { columnHeader, createVirtualTable, type VirtualRow, type VirtualRows } from './virtual-rows';

/** Row height in CSS pixels (fits a text input). */
const ROW_HEIGHT_PX = 32;

/** i, x, y, u, h, x', y'. */
const COLUMN_COUNT = 7;

const AXIS_NAMES = ['x', 'y'] as const;

type Axis = 0 | 1;

interface CoordinateField {
  readonly axis: Axis;
  readonly input: HTMLInputElement;
  /** Shown instead of the input on the closing row of a closed curve ("= x₀"). */
  readonly wrapText: HTMLElement;
  /** The text last written into the input by render. */
  shown: string | null;
  focused: boolean;
  /** The input holds refused text; render leaves it alone until it is fixed or escaped. */
  invalid: boolean;
}

interface PointRow extends VirtualRow {
  /** The point this row shows now (rows are reused as the window scrolls). */
  index: number;
  readonly label: HTMLTableCellElement;
  readonly fields: readonly [CoordinateField, CoordinateField];
  readonly knot: NumberCell;
  readonly step: NumberCell;
  readonly slopeX: NumberCell;
  readonly slopeY: NumberCell;
}

export const createPointsPanel: ViewFactory = (root, context) => new PointsPanel(root, context);

class PointsPanel implements View {
  readonly #context: ViewContext;
  readonly #shell: PanelShell;
  readonly #rows: VirtualRows<PointRow>;
  readonly #addButton: HTMLButtonElement;
  readonly #deleteButton: HTMLButtonElement;
  readonly #closedNote: HTMLElement;
  readonly #message: HTMLElement;
  readonly #messageId = uniqueId('sl-points-message');
  readonly #unlink: () => void;
  /** The field whose refusal the message explains. */
  #messageOwner: CoordinateField | null = null;
  #frame: Frame | null = null;
  /** The frame last drawn into the rows, to skip frames in which nothing shown changed. */
  #drawn: Frame | null = null;
  #lastSelected: number | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#context = context;
    this.#shell = new PanelShell(root, context, { name: 'points', title: 'Points and knots', testId: 'points', render: (frame) => this.render(frame) });

    this.#addButton = element('button', 'sl-button');
    this.#addButton.type = 'button';
    this.#addButton.addEventListener('click', () => {
      context.store.update((state) => insertPointAfter(state, state.selectedPoint));
    });
    this.#deleteButton = element('button', 'sl-button');
    this.#deleteButton.type = 'button';
    this.#deleteButton.addEventListener('click', () => {
      const selected = context.store.state.selectedPoint;
      if (selected !== null) context.store.update((state) => deletePoint(state, selected));
    });
    this.#message = element('p', 'sl-panel__message');
    this.#message.id = this.#messageId;
    this.#message.setAttribute('aria-live', 'polite');
    this.#message.hidden = true;
    this.#closedNote = element('p', 'sl-panel__note');
    this.#closedNote.hidden = true;

    const { scroller, rows } = createVirtualTable<PointRow>({
      label: 'Control points P_i with their knots u_i, steps h_i and slopes',
      scrollerLabel: 'Points table: the arrow keys select a point',
      className: 'sl-points-table',
      headerRows: [
        element(
          'tr',
          null,
          columnHeader('i', 'Index of the point'),
          columnHeader(subscripted('x', 'i'), 'x coordinate of P_i (editable)'),
          columnHeader(subscripted('y', 'i'), 'y coordinate of P_i (editable)'),
          columnHeader(subscripted('u', 'i'), 'Knot u_i'),
          columnHeader(subscripted('h', 'i'), 'h_i = u_{i+1} − u_i, the interval from P_i to the next point'),
          columnHeader(subscripted('x′', 'i'), 'Slope x′_i = dx/du at u_i'),
          columnHeader(subscripted('y′', 'i'), 'Slope y′_i = dy/du at u_i'),
        ),
      ],
      rowHeight: ROW_HEIGHT_PX,
      columnCount: COLUMN_COUNT,
      createRow: () => this.#createRow(),
      onWindowChange: () => this.#redraw(),
    });
    this.#rows = rows;
    this.#unlink = linkRows({ container: scroller, context, kind: 'point', rowCount: () => context.store.state.points.length });

    const toolbar = element('div', 'sl-toolbar', this.#addButton, this.#deleteButton);
    this.#shell.body.append(toolbar, this.#message, this.#closedNote, scroller);
  }

  render(frame: Frame): void {
    this.#frame = frame;
    if (!this.#shell.update(frame)) return;
    const drawn = this.#drawn;
    if (
      drawn !== null &&
      drawn.solution === frame.solution &&
      drawn.state.points === frame.state.points &&
      drawn.state.closed === frame.state.closed &&
      drawn.state.selectedPoint === frame.state.selectedPoint &&
      drawn.state.selectedInterval === frame.state.selectedInterval &&
      drawn.hover === frame.hover &&
      drawn.stale === frame.stale
    ) {
      return;
    }
    this.#drawn = frame;
    this.#updateToolbar(frame);
    const selected = frame.state.selectedPoint;
    if (selected !== null && selected !== this.#lastSelected) this.#rows.reveal(rowCount(frame), selected);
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
    this.#rows.render(rowCount(frame), (row, index) => this.#updateRow(row, index, frame));
  }

  #updateToolbar(frame: Frame): void {
    const { points, selectedPoint, closed } = frame.state;
    const n = points.length;
    const after = selectedPoint !== null && selectedPoint < n ? selectedPoint : n - 1;
    const next = after + 1 < n ? after + 1 : closed ? 0 : null;
    setProperty(this.#addButton, 'disabled', n === 0);
    setText(this.#addButton, n === 0 ? 'Add point' : `Add point after P${after}`);
    setProperty(this.#addButton, 'title', next === null ? `Continues the last chord beyond P${after}` : `Adds the midpoint of P${after} and P${next}`);
    const canDelete = selectedPoint !== null && selectedPoint < n && n > MIN_KEPT_POINTS;
    setText(this.#deleteButton, selectedPoint !== null && selectedPoint < n ? `Delete P${selectedPoint}` : 'Delete point');
    setProperty(this.#deleteButton, 'disabled', !canDelete);
    setProperty(
      this.#deleteButton,
      'title',
      canDelete
        ? `Removes P${selectedPoint}`
        : n <= MIN_KEPT_POINTS
          ? `A curve needs at least ${MIN_KEPT_POINTS} points`
          : 'Select a point first (click its row or the point on the canvas)',
    );
    setProperty(this.#closedNote, 'hidden', !closed);
    if (closed) {
      setText(
        this.#closedNote,
        `Closed curve: h${n - 1} is the interval from P${n - 1} back to P0, and the last row, u${n}, is the knot where the curve returns to P0.`,
      );
    }
  }

  #updateRow(row: PointRow, index: number, frame: Frame): void {
    const { state, solution } = frame;
    const n = state.points.length;
    const wraps = index === n;
    if (row.index !== index) {
      row.index = index;
      setText(row.label, String(index));
      if (wraps) delete row.element.dataset.row;
      else row.element.dataset.row = String(index);
      setClass(row.element, 'sl-wrap-row', wraps);
      for (const field of row.fields) {
        this.#clearRefusal(field);
        field.shown = null;
        field.input.setAttribute('aria-label', `${AXIS_NAMES[field.axis]} of P${index}`);
        field.input.hidden = wraps;
        field.wrapText.hidden = !wraps;
      }
    }
    const point = state.points[index];
    for (const field of row.fields) {
      if (point === undefined || field.focused || field.invalid) continue;
      const text = formatNumber(point[field.axis]);
      if (text !== field.shown) {
        field.input.value = text;
        field.shown = text;
      }
    }
    const { knots, slopes } = solution;
    const intervals = solution.intervalCount;
    row.knot.set(knots[index] ?? null);
    const from = knots[index];
    const to = knots[index + 1];
    row.step.set(index < intervals && from !== undefined && to !== undefined ? to - from : null);
    const hasSlope = !wraps && index < solution.pointCount;
    const scale = hasSlope ? largestMagnitude(slopes, 2 * index, 1, 2) : 0;
    row.slopeX.set(hasSlope ? (slopes[2 * index] ?? null) : null, scale);
    row.slopeY.set(hasSlope ? (slopes[2 * index + 1] ?? null) : null, scale);
    applyHighlight(row.element, wraps ? NO_HIGHLIGHT : rowHighlight(frame, 'point', index));
  }

  #createRow(): PointRow {
    const label = element('th', 'sl-index');
    label.scope = 'row';
    const fields = [this.#createField(0), this.#createField(1)] as const;
    const knot = new NumberCell();
    const step = new NumberCell();
    const slopeX = new NumberCell();
    const slopeY = new NumberCell();
    const cells = fields.map((field) => element('td', 'sl-input-cell', field.input, field.wrapText));
    const tr = element('tr', 'sl-row', label, ...cells, knot.element, step.element, slopeX.element, slopeY.element);
    tr.style.height = `${ROW_HEIGHT_PX}px`;
    const row: PointRow = { element: tr, index: -1, label, fields, knot, step, slopeX, slopeY };
    for (const field of fields) this.#listen(row, field);
    return row;
  }

  #createField(axis: Axis): CoordinateField {
    const input = element('input', 'sl-coordinate');
    input.type = 'text';
    input.inputMode = 'decimal';
    input.autocomplete = 'off';
    input.spellcheck = false;
    const wrapText = element('span', 'sl-wrap-text', '= ', subscripted(AXIS_NAMES[axis], '0'));
    wrapText.hidden = true;
    return { axis, input, wrapText, shown: null, focused: false, invalid: false };
  }

  /** Typing a valid number moves the point at once (one undo step per field edit). */
  #listen(row: PointRow, field: CoordinateField): void {
    const { store } = this.#context;
    const { input, axis } = field;
    input.addEventListener('focus', () => {
      field.focused = true;
    });
    input.addEventListener('blur', () => {
      field.focused = false;
      if (!field.invalid) this.#showStateValue(row, field);
    });
    input.addEventListener('input', () => {
      const parsed = parseNumber(input.value);
      if (!parsed.ok) return;
      this.#clearRefusal(field);
      const index = row.index;
      store.update((state) => setCoordinate(state, index, axis, parsed.value), { coalesce: `points-panel:P${index}.${axis}` });
    });
    input.addEventListener('change', () => {
      const parsed = parseNumber(input.value);
      if (parsed.ok) {
        store.endGesture();
        return;
      }
      this.#refuse(field, refusalMessage(input.value, `${AXIS_NAMES[axis]} of P${row.index}`, parsed.reason));
    });
    input.addEventListener('keydown', (event) => {
      if (event.key !== 'Escape') return;
      this.#clearRefusal(field);
      this.#showStateValue(row, field);
    });
  }

  /** Writes the state's coordinate into the field (after a blur or an escape). */
  #showStateValue(row: PointRow, field: CoordinateField): void {
    const point = this.#context.store.state.points[row.index];
    if (point === undefined) return;
    const text = formatNumber(point[field.axis]);
    field.input.value = text;
    field.shown = text;
  }

  #refuse(field: CoordinateField, message: string): void {
    field.invalid = true;
    field.input.setAttribute('aria-invalid', 'true');
    field.input.setAttribute('aria-describedby', this.#messageId);
    this.#messageOwner = field;
    this.#message.textContent = message;
    this.#message.hidden = false;
  }

  #clearRefusal(field: CoordinateField): void {
    if (!field.invalid) return;
    field.invalid = false;
    field.input.removeAttribute('aria-invalid');
    field.input.removeAttribute('aria-describedby');
    if (this.#messageOwner === field) {
      this.#messageOwner = null;
      this.#message.textContent = '';
      this.#message.hidden = true;
    }
  }
}

/** One row per point, and on a closed curve the closing row P_n = P_0. */
function rowCount(frame: Frame): number {
  const n = frame.state.points.length;
  return frame.state.closed ? n + 1 : n;
}

const NO_HIGHLIGHT = { hovered: false, selected: false, related: false };
