/**
 * The points and knots panel: one row per control point P_i = (x_i, y_i) with its knot u_i, the
 * step h_i = u_{i+1} - u_i of the interval that starts at P_i, and the slope m_i = (x'_i, y'_i).
 * The coordinates are text inputs: typing a number moves the point (the keyboard alternative to
 * dragging, WCAG 2.5.7); anything else is refused with a message and the point stays where it is.
 * A closed curve gets one more row, P_n = P_0 at u_n, and h_{n-1} runs from P_{n-1} back to P_0.
 * With the clamped end condition the slopes of the first and last rows are the given end slopes
 * s_0 and s_1, and are inputs too (fixed in an exercise). In every input ↑ and ↓ step the value
 * (Shift: finer). A field shows the state's value, also while it has the focus, until the student
 * types into it: then it keeps their text until it loses the focus or Escape is pressed.
 * While an open exercise keeps the points (every kind but a "make it so" that moves them), the
 * coordinates are read-only fields that say why (the note above the table, their description, and
 * the message when a key tries to change one): no edit is dropped silently.
 * With Kochanek–Bartels slopes each row also has its knot's tension t_i, continuity c_i and bias
 * b_i (inputs: typing one gives the knot values of its own) and the incoming slope m⁻_i.
 */

import {
  atKnotSubject,
  BIAS_SUBJECT,
  CONTINUITY_SUBJECT,
  endSlopeSubject,
  KNOT_TENSION_SUBJECT,
  outsideSignedUnitRangeMessage,
  outsideUnitRangeMessage,
  pointSubject,
  SIGNED_UNIT_RANGE,
  UNIT_RANGE,
} from '../../core/limits';
import type { KnotShape } from '../../core/types';
import type { Message } from '../../messages';
import { setEndSlopeComponent } from '../../state/curve-edits';
import { exerciseIsOpen, pointsFixedReason } from '../../state/exercise';
import { knotShapeAt, setKnotShape } from '../../state/family-edits';
import { deletePoint, insertPointAfter, MIN_KEPT_POINTS, setCoordinate } from '../../state/point-edits';
import { type EditorState, readsEndSlopes } from '../../state/state';
import { element, largestMagnitude, NumberCell, setAttribute, setClass, setProperty, setText, subscripted, uniqueId } from '../../ui/cells';
import { formatNumber } from '../../ui/format';
import { pointLabel } from '../../ui/names';
import { parseNumber, refusalMessage } from '../../ui/number-input';
import { roundToStepDecimals } from '../../ui/view-transform';
import type { Frame, ViewContext, ViewFactory } from '../../view/frame';
import { createTablePanel, type PanelTable, panelTable } from './table-panel';
import { columnHeader, type VirtualRow } from './virtual-rows';

/** Row height in CSS pixels (fits a text input). */
const ROW_HEIGHT_PX = 32;

/** i, x, y, u, h, x', y', and Kochanek–Bartels's t, c, b and m⁻. */
const COLUMN_COUNT = 11;

/** Kochanek–Bartels's parameters of a knot, in the order of their columns, with their range and sentence subject. */
const SHAPE_PARAMETERS = [
  ['tension', KNOT_TENSION_SUBJECT, UNIT_RANGE, outsideUnitRangeMessage],
  ['continuity', CONTINUITY_SUBJECT, SIGNED_UNIT_RANGE, outsideSignedUnitRangeMessage],
  ['bias', BIAS_SUBJECT, SIGNED_UNIT_RANGE, outsideSignedUnitRangeMessage],
] as const;

/** The symbols of Kochanek–Bartels's columns. */
const SHAPE_SYMBOLS = { tension: 't', continuity: 'c', bias: 'b' } as const;

/** ↑ and ↓ in an input change its value by this much (Shift: by FINE_KEY_STEP). */
const KEY_STEP = 0.1;
const FINE_KEY_STEP = 0.01;

const AXIS_NAMES = ['x', 'y'] as const;

type Axis = 0 | 1;

/** A number input of a row: a coordinate of P_i, or a component of a clamped end slope. */
interface NumberField {
  readonly axis: Axis;
  readonly input: HTMLInputElement;
  /** The text last written into the input by render. */
  shown: string | null;
  /** The student has typed since the input got the focus: render leaves their text alone. */
  editing: boolean;
  /** The input holds refused text; render leaves it alone until it is fixed or escaped. */
  invalid: boolean;
}

interface CoordinateField extends NumberField {
  /** Shown instead of the input on the closing row of a closed curve ("= x₀"). */
  readonly wrapText: HTMLElement;
}

/** What a field shows and edits in the state, for the row it is in. */
interface FieldBinding {
  /** The field's name in messages, e.g. "x of P3" or "x′ of the end slope s0". */
  name(): Message;
  /** The state's value shown in the field (undefined: none). */
  value(state: EditorState): number | undefined;
  /** Why `value` cannot be taken (a sentence), or null; absent: every number within the limits is taken. */
  refusal?(value: number): Message | null;
  edit(state: EditorState, value: number): EditorState;
  /** The coalesce key: one undo step per field edit. */
  gesture(): string;
}

interface PointRow extends VirtualRow {
  /** The point this row shows now (rows are reused as the window scrolls). */
  index: number;
  readonly label: HTMLTableCellElement;
  readonly fields: readonly [CoordinateField, CoordinateField];
  readonly knot: NumberCell;
  readonly step: NumberCell;
  /** The slope m_i, shown as numbers, or on an end row of a clamped curve as the end slope's inputs. */
  readonly slopes: readonly [NumberCell<HTMLElement>, NumberCell<HTMLElement>];
  readonly slopeFields: readonly [NumberField, NumberField];
  /** Kochanek–Bartels: the knot's t, c, b inputs and its incoming slope m⁻, in cells shown only for that method. */
  readonly shapeFields: readonly [NumberField, NumberField, NumberField];
  readonly incoming: HTMLElement;
  readonly shapeCells: readonly HTMLElement[];
  /** What its Kochanek–Bartels cells show: nothing (another method), empty cells (a closed curve's closing row) or a knot's values; null before the first draw. */
  shapeView: 'hidden' | 'empty' | 'knot' | null;
}

export const createPointsPanel: ViewFactory = (root, context) => {
  const points = new PointsTable(context);
  return createTablePanel(root, context, {
    name: 'points',
    title: context.t('points.title'),
    testId: 'points',
    above: [points.toolbar, points.fixedNote, points.message, points.closedNote],
    tables: [panelTable(points)],
    redrawWhen: ({ solution, state, hover, stale }) => [
      solution,
      state.curve.points,
      state.curve.family,
      state.curve.knotShapes,
      state.curve.endSlopes,
      state.curve.closed,
      state.view.selectedPoint,
      state.view.selectedInterval,
      state.exercise,
      hover,
      stale,
    ],
    beforeDraw: (frame) => points.updateToolbar(frame),
  });
};

/** The points table with its toolbar (add, delete), its refusal message and the closed curve's note. */
class PointsTable implements PanelTable<PointRow> {
  readonly kind = 'point' as const;
  readonly toolbar: HTMLElement;
  readonly message: HTMLElement;
  readonly closedNote: HTMLElement;
  /** Why the coordinates are read-only, while an open exercise keeps the points. */
  readonly fixedNote: HTMLElement;
  readonly #fixedNoteId = uniqueId('sl-points-fixed');
  readonly table: PanelTable<PointRow>['table'];
  /** The header cells of Kochanek–Bartels's columns, shown only for that method. */
  readonly #shapeHeaders: readonly HTMLElement[];
  readonly #context: ViewContext;
  readonly #addButton: HTMLButtonElement;
  readonly #deleteButton: HTMLButtonElement;
  readonly #messageId = uniqueId('sl-points-message');
  /** The field whose refusal the message explains. */
  #messageOwner: NumberField | null = null;

  constructor(context: ViewContext) {
    this.#context = context;
    const { t } = context;
    this.#shapeHeaders = [
      ...SHAPE_PARAMETERS.map(([parameter, subject]) =>
        columnHeader(subscripted(SHAPE_SYMBOLS[parameter], 'i'), t('points.column.knotShape', { subject })),
      ),
      columnHeader(subscripted('m⁻', 'i'), t('points.column.incomingSlope')),
    ];
    this.table = {
      label: t('points.tableLabel'),
      scrollerLabel: t('points.scrollerLabel'),
      className: 'sl-points-table',
      headerRows: [
        element(
          'tr',
          null,
          columnHeader('i', t('points.column.index')),
          columnHeader(subscripted('x', 'i'), t('points.column.x')),
          columnHeader(subscripted('y', 'i'), t('points.column.y')),
          columnHeader(subscripted('u', 'i'), t('points.column.u')),
          columnHeader(subscripted('h', 'i'), t('points.column.h')),
          columnHeader(subscripted('x′', 'i'), t('points.column.xSlope')),
          columnHeader(subscripted('y′', 'i'), t('points.column.ySlope')),
          ...this.#shapeHeaders,
        ),
      ],
      rowHeight: ROW_HEIGHT_PX,
      columnCount: COLUMN_COUNT,
      createRow: (): PointRow => this.#createRow(),
    };
    this.#addButton = element('button', 'sl-button');
    this.#addButton.type = 'button';
    this.#addButton.addEventListener('click', () => {
      context.store.update((state) => insertPointAfter(state, state.view.selectedPoint));
    });
    this.#deleteButton = element('button', 'sl-button');
    this.#deleteButton.type = 'button';
    this.#deleteButton.addEventListener('click', () => {
      const selected = context.store.state.view.selectedPoint;
      if (selected !== null) context.store.update((state) => deletePoint(state, selected));
    });
    this.toolbar = element('div', 'sl-toolbar', this.#addButton, this.#deleteButton);
    this.message = element('p', 'sl-panel__message');
    this.message.id = this.#messageId;
    this.message.setAttribute('aria-live', 'polite');
    this.message.hidden = true;
    this.closedNote = element('p', 'sl-panel__note');
    this.closedNote.hidden = true;
    this.fixedNote = element('p', 'sl-panel__note');
    this.fixedNote.id = this.#fixedNoteId;
    this.fixedNote.dataset.testid = 'points-fixed';
    this.fixedNote.hidden = true;
  }

  selectableRows(): number {
    return this.#context.store.state.curve.points.length;
  }

  /** One row per point, and on a closed curve the closing row P_n = P_0. */
  rowCount(frame: Frame): number {
    const n = frame.state.curve.points.length;
    return frame.state.curve.closed ? n + 1 : n;
  }

  draw(frame: Frame): (row: PointRow, index: number) => void {
    return (row, index) => this.#updateRow(row, index, frame);
  }

  /** Names the add and delete buttons after the selection, and explains a closed curve's last rows. */
  updateToolbar(frame: Frame): void {
    const { points, closed } = frame.state.curve;
    const { selectedPoint } = frame.state.view;
    const n = points.length;
    const after = selectedPoint !== null && selectedPoint < n ? selectedPoint : n - 1;
    const next = after + 1 < n ? after + 1 : closed ? 0 : null;
    // An open exercise keeps its points (a "make it so" lets the student move them, not add or delete one).
    const fixed = exerciseIsOpen(frame.state.exercise);
    setProperty(this.#addButton, 'disabled', n === 0 || fixed);
    const { t } = this.#context;
    setText(this.#addButton, n === 0 ? t('points.add') : t('points.addAfter', { point: pointLabel(after) }));
    setProperty(
      this.#addButton,
      'title',
      next === null
        ? t('points.addBeyond', { point: pointLabel(after) })
        : t('points.addMidpoint', { point: pointLabel(after), next: pointLabel(next) }),
    );
    const canDelete = selectedPoint !== null && selectedPoint < n && n > MIN_KEPT_POINTS;
    setText(
      this.#deleteButton,
      selectedPoint !== null && selectedPoint < n
        ? t('controls.deleteThis', { point: pointLabel(selectedPoint) })
        : t('controls.deletePoint'),
    );
    setProperty(this.#deleteButton, 'disabled', !canDelete || fixed);
    setProperty(
      this.#deleteButton,
      'title',
      canDelete
        ? t('points.removes', { point: pointLabel(selectedPoint) })
        : n <= MIN_KEPT_POINTS
          ? t('points.keepAtLeast', { count: MIN_KEPT_POINTS })
          : t('points.selectFirst'),
    );
    const fixedReason = pointsFixedReason(frame.state.exercise);
    setText(this.fixedNote, fixedReason === null ? '' : t.say(fixedReason));
    setProperty(this.fixedNote, 'hidden', fixedReason === null);
    const shaped = frame.state.curve.family === 'kochanek-bartels';
    for (const header of this.#shapeHeaders) setProperty(header, 'hidden', !shaped);
    setProperty(this.closedNote, 'hidden', !closed);
    if (closed) {
      setText(
        this.closedNote,
        t('points.closedNote', { last: String(n - 1), point: pointLabel(n - 1), first: pointLabel(0), n: String(n) }),
      );
    }
  }

  #updateRow(row: PointRow, index: number, frame: Frame): void {
    const { state, solution } = frame;
    const n = state.curve.points.length;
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
        field.input.setAttribute('aria-label', this.#context.t.say(pointSubject(index, field.axis)));
        field.input.hidden = wraps;
        field.wrapText.hidden = !wraps;
      }
    }
    const point = state.curve.points[index];
    const fixed = pointsFixedReason(state.exercise) !== null;
    for (const field of row.fields) {
      this.#setFixed(field, fixed);
      if (point !== undefined) this.#follow(field, point[field.axis]);
    }
    const { knots, slopes } = solution;
    const intervals = solution.intervalCount;
    row.knot.set(knots[index] ?? null);
    const from = knots[index];
    const to = knots[index + 1];
    row.step.set(index < intervals && from !== undefined && to !== undefined ? to - from : null);
    const hasSlope = !wraps && index < solution.pointCount;
    const scale = hasSlope ? largestMagnitude(slopes, 2 * index, 1, 2) : 0;
    const end = this.#editableEnd(state, index);
    for (const axis of [0, 1] as const) {
      const field = row.slopeFields[axis];
      const cell = row.slopes[axis];
      if (field.input.hidden !== (end === null)) {
        this.#clearRefusal(field);
        field.input.hidden = end === null;
        cell.element.hidden = end !== null;
        field.shown = null;
      }
      // The number stays current behind an end slope's input too (its data-value is the solution's).
      cell.set(hasSlope ? (slopes[2 * index + axis] ?? null) : null, scale);
      if (end !== null) {
        setAttribute(field.input, 'aria-label', this.#context.t.say(endSlopeSubject(end, axis)));
        this.#follow(field, state.curve.endSlopes[end][axis]);
      }
    }
    this.#updateShapeCells(row, index, frame);
  }

  /** Kochanek–Bartels's cells: the knot's t, c, b (its own marked, editable unless locked) and m⁻. */
  #updateShapeCells(row: PointRow, index: number, frame: Frame): void {
    const { state, solution } = frame;
    const view = state.curve.family !== 'kochanek-bartels' ? 'hidden' : index < state.curve.points.length ? 'knot' : 'empty';
    // Cells without a knot's values stay as they are: with another method a drag's frames write nothing to them.
    if (view !== 'knot' && view === row.shapeView) return;
    row.shapeView = view;
    for (const cell of row.shapeCells) setProperty(cell, 'hidden', view === 'hidden');
    if (view !== 'knot') {
      setText(row.incoming, '');
      for (const field of row.shapeFields) setProperty(field.input, 'hidden', true);
      return;
    }
    const shape = knotShapeAt(state.curve, index);
    const own = (state.curve.knotShapes[index] ?? null) !== null;
    SHAPE_PARAMETERS.forEach(([parameter, subject], k) => {
      const field = row.shapeFields[k] as NumberField;
      setProperty(field.input, 'hidden', false);
      setProperty(field.input, 'disabled', this.#context.locked);
      setAttribute(field.input, 'aria-label', this.#context.t.say(atKnotSubject(subject, index)));
      setClass(field.input, 'sl-coordinate--own', own);
      this.#follow(field, shape[parameter]);
    });
    const incoming = solution.incomingSlopes;
    setText(
      row.incoming,
      incoming === null || index >= solution.pointCount
        ? ''
        : `(${formatNumber(incoming[2 * index] ?? Number.NaN)}, ${formatNumber(incoming[2 * index + 1] ?? Number.NaN)})`,
    );
  }

  #createRow(): PointRow {
    const label = element('th', 'sl-index');
    label.scope = 'row';
    const fields = [this.#createCoordinateField(0), this.#createCoordinateField(1)] as const;
    const knot = new NumberCell();
    const step = new NumberCell();
    const slopes = [new NumberCell<HTMLElement>(element('span', null)), new NumberCell<HTMLElement>(element('span', null))] as const;
    const slopeFields = [this.#createField(0), this.#createField(1)] as const;
    for (const field of slopeFields) field.input.hidden = true;
    const cells = fields.map((field) => element('td', 'sl-input-cell', field.input, field.wrapText));
    const slopeCells = ([0, 1] as const).map((axis) =>
      element('td', 'sl-number sl-input-cell', slopes[axis].element, slopeFields[axis].input),
    );
    const shapeFields = [this.#createField(0), this.#createField(0), this.#createField(0)] as const;
    const incoming = element('span', null);
    const shapeCells = [
      ...shapeFields.map((field) => element('td', 'sl-input-cell sl-shape-cell', field.input)),
      element('td', 'sl-number', incoming),
    ];
    const tr = element('tr', 'sl-row', label, ...cells, knot.element, step.element, ...slopeCells, ...shapeCells);
    tr.style.height = `${ROW_HEIGHT_PX}px`;
    const row: PointRow = {
      element: tr,
      index: -1,
      label,
      fields,
      knot,
      step,
      slopes,
      slopeFields,
      shapeFields,
      incoming,
      shapeCells,
      shapeView: null,
    };
    SHAPE_PARAMETERS.forEach(([parameter, subject, range, outsideMessage], k) => {
      const name = (): Message => atKnotSubject(subject, row.index);
      this.#listen(shapeFields[k] as NumberField, {
        name,
        value: (state) => knotShapeAt(state.curve, row.index)[parameter],
        refusal: (value) => (value < range.min || value > range.max ? outsideMessage(name(), value) : null),
        edit: (state, value) => setKnotShape(state, row.index, { [parameter]: value } as Partial<KnotShape>),
        gesture: () => `points-panel:shape${row.index}.${parameter}`,
      });
    });
    for (const field of fields) {
      const { axis } = field;
      this.#listen(field, {
        name: () => pointSubject(row.index, axis),
        value: (state) => state.curve.points[row.index]?.[axis],
        edit: (state, value) => setCoordinate(state, row.index, axis, value),
        gesture: () => `points-panel:P${row.index}.${axis}`,
      });
    }
    for (const field of slopeFields) {
      const { axis } = field;
      // The field is shown only on an end row of a clamped curve: the end is the row's.
      const end = (): 0 | 1 => (row.index === 0 ? 0 : 1);
      this.#listen(field, {
        name: () => endSlopeSubject(end(), axis),
        value: (state) => state.curve.endSlopes[end()][axis],
        edit: (state, value) => setEndSlopeComponent(state, end(), axis, value),
        gesture: () => `points-panel:s${end()}.${axis}`,
      });
    }
    return row;
  }

  #createCoordinateField(axis: Axis): CoordinateField {
    const wrapText = element('span', 'sl-wrap-text', '= ', subscripted(AXIS_NAMES[axis], '0'));
    wrapText.hidden = true;
    return { ...this.#createField(axis), wrapText };
  }

  #createField(axis: Axis): NumberField {
    const input = element('input', 'sl-coordinate');
    input.type = 'text';
    input.inputMode = 'decimal';
    input.autocomplete = 'off';
    input.spellcheck = false;
    return { axis, input, shown: null, editing: false, invalid: false };
  }

  /** The end (0 first, 1 last) whose clamped slope row `index` edits, or null when its slopes are only shown. */
  #editableEnd(state: EditorState, index: number): 0 | 1 | null {
    const n = state.curve.points.length;
    if (this.#context.locked || state.curve.closed || !readsEndSlopes(state.curve)) return null;
    return index === 0 ? 0 : index === n - 1 ? 1 : null;
  }

  /** Makes a coordinate read-only while an open exercise keeps the points, described by the note that says why. */
  #setFixed(field: NumberField, fixed: boolean): void {
    if (field.input.readOnly === fixed) return;
    field.input.readOnly = fixed;
    this.#clearRefusal(field);
    if (fixed) field.input.setAttribute('aria-describedby', this.#fixedNoteId);
    else field.input.removeAttribute('aria-describedby');
  }

  /** Shows `value` in the field unless the student is typing into it or it holds refused text. */
  #follow(field: NumberField, value: number): void {
    if (field.editing || field.invalid) return;
    const text = formatNumber(value);
    if (text !== field.shown) {
      field.input.value = text;
      field.shown = text;
    }
  }

  /** Typing a valid number (or ↑ and ↓) edits the state at once (one undo step per field edit). */
  #listen(field: NumberField, binding: FieldBinding): void {
    const { store } = this.#context;
    const { input } = field;
    const showStateValue = (): void => {
      field.editing = false;
      const value = binding.value(store.state);
      if (value !== undefined) this.#follow(field, value);
    };
    const apply = (value: number): void => {
      this.#clearRefusal(field);
      store.update((state) => binding.edit(state, value), { coalesce: binding.gesture() });
    };
    input.addEventListener('blur', () => {
      field.editing = false;
      if (!field.invalid) showStateValue();
    });
    const refusalOf = (value: number): string | null => {
      const refused = binding.refusal?.(value) ?? null;
      return refused === null ? null : this.#context.t.say(refused);
    };
    input.addEventListener('input', () => {
      field.editing = true;
      const parsed = parseNumber(input.value);
      if (parsed.ok && refusalOf(parsed.value) === null) apply(parsed.value);
    });
    input.addEventListener('change', () => {
      const parsed = parseNumber(input.value);
      const refusal = parsed.ok ? refusalOf(parsed.value) : refusalMessage(this.#context.t, input.value, binding.name(), parsed.reason);
      if (refusal === null) {
        store.endGesture();
        return;
      }
      this.#refuse(field, refusal);
    });
    input.addEventListener('keydown', (event) => {
      // A read-only coordinate: a key that would change it says why it does not.
      if (input.readOnly) {
        const changes = event.key.length === 1 || ['Backspace', 'Delete', 'ArrowUp', 'ArrowDown'].includes(event.key);
        const reason = pointsFixedReason(store.state.exercise);
        if (changes && reason !== null && !event.ctrlKey && !event.metaKey) {
          event.preventDefault();
          this.#refuse(field, this.#context.t.say(reason));
        }
        return;
      }
      if (event.key === 'Escape') {
        this.#clearRefusal(field);
        field.shown = null;
        showStateValue();
        return;
      }
      if (event.key !== 'ArrowUp' && event.key !== 'ArrowDown') return;
      const current = binding.value(store.state);
      if (current === undefined) return;
      event.preventDefault();
      const step = event.shiftKey ? FINE_KEY_STEP : KEY_STEP;
      field.editing = false;
      const next = roundToStepDecimals(current + (event.key === 'ArrowUp' ? step : -step), step);
      if (refusalOf(next) === null) apply(next);
    });
    input.addEventListener('keyup', (event) => {
      if (event.key === 'ArrowUp' || event.key === 'ArrowDown') store.endGesture();
    });
  }

  #refuse(field: NumberField, message: string): void {
    field.invalid = true;
    field.input.setAttribute('aria-invalid', 'true');
    field.input.setAttribute('aria-describedby', this.#messageId);
    this.#messageOwner = field;
    this.message.textContent = message;
    this.message.hidden = false;
  }

  #clearRefusal(field: NumberField): void {
    if (!field.invalid) return;
    field.invalid = false;
    field.input.removeAttribute('aria-invalid');
    if (field.input.readOnly) field.input.setAttribute('aria-describedby', this.#fixedNoteId);
    else field.input.removeAttribute('aria-describedby');
    if (this.#messageOwner === field) {
      this.#messageOwner = null;
      this.message.textContent = '';
      this.message.hidden = true;
    }
  }
}
