/**
 * The knot line under the canvas: the knots u_i on a horizontal axis. For custom knots the
 * active knot can be dragged (pointer), moved with the arrow keys (the axis is a slider for the
 * active knot; Shift for fine steps) and typed into a number field; a knot that stops increasing
 * is left as the student put it, and marked, while the core's message shows by the canvas. For
 * the other parametrizations the line shows the knots the core computed, read-only.
 *
 * The active knot follows the selected point (knot i belongs to P_i); the closing knot u_n of a
 * closed curve is chosen with the knot number field.
 */

import { knotSubject } from '../../core/limits';
import { setKnot } from '../../state/curve-edits';
import { exerciseWithholdsNumbers } from '../../state/exercise';
import { selectPoint } from '../../state/selection';
import { element, setAttribute, setText } from '../../ui/cells';
import { formatNumber } from '../../ui/format';
import { type LabelBox, placeLabel, publishLabelBoxes } from '../../ui/label-boxes';
import { PARAMETRIZATION_NAMES } from '../../ui/names';
import { parseNumber, refusalMessage } from '../../ui/number-input';
import { type Palette, readPalette, watchColourScheme } from '../../ui/palette';
import { niceStep, pointerInBox, roundToStepDecimals } from '../../ui/view-transform';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';
import { type CanvasSize, observeCanvasSize } from './canvas-size';
import { type GestureAction, GestureController, type GestureOptions, type PointerInput, precision } from './gestures';

/** The knot line's gestures (gestures.ts): a knot grabbed is dragged from the first move; no pan, pinch or tap. */
const GESTURES: GestureOptions = {
  dragThreshold: { fine: 0, coarse: 0 },
  doubleTap: null,
  panAndPinch: false,
  coalescePrefix: 'knot-drag',
};

/** A knot grabbed, with the axis's scale frozen at the press (so that the axis does not move under the pointer). */
interface KnotGrab {
  readonly knot: number;
  readonly axis: AxisScale;
}

/** Space left and right of the first and last knot, in CSS pixels (room for labels). */
const AXIS_PADDING_PX = 22;
/** A press within this many pixels of a knot grabs it (mouse or pen; a finger gets twice). */
const GRAB_RADIUS_PX = 10;
const TICK_HALF_HEIGHT_PX = 7;
const HANDLE_RADIUS_PX = 6;
/** The axis's vertical position, from the top of its canvas. */
const AXIS_Y_PX = 16;
const LABEL_FONT = '11px system-ui, sans-serif';
/** A label's box: the line height of LABEL_FONT, and the least space between two labels. */
const LABEL_HEIGHT_PX = 13;
const LABEL_SPACING_PX = 8;
/** The name the labels' boxes are kept under on the axis canvas (label-boxes.ts). */
export const KNOT_LINE_LABELS = 'knotLine';
/** An arrow key moves the knot by a nice step near this fraction of the knots' span (Shift: a tenth of it). */
const ARROW_STEP_FRACTION = 1 / 50;
const FINE_STEP_DIVISOR = 10;
/** The span shown when every knot is equal (or there is none). */
const DEGENERATE_SPAN = 1;

/** Where the knots are drawn: u ↦ x = left + (u − start) · scale. */
interface AxisScale {
  readonly start: number;
  readonly scale: number;
  readonly left: number;
}

export const createKnotLine: ViewFactory = (root, context) => new KnotLine(root, context);

class KnotLine implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #axis: HTMLCanvasElement;
  readonly #ctx: CanvasRenderingContext2D;
  readonly #mode: HTMLElement;
  readonly #index: HTMLInputElement;
  readonly #value: HTMLInputElement;
  readonly #valueName: HTMLElement;
  /** Why a typed knot was not taken, until the next entry. */
  readonly #refusal: HTMLElement;
  readonly #stopObservingSize: () => void;
  readonly #stopWatchingColourScheme: () => void;
  /** The colours, read from the CSS once and again when the colour scheme or the size changes. */
  #palette: Palette | null = null;
  #size: CanvasSize = { width: 0, height: 0, pixelRatio: 1 };
  #frame: Frame | null = null;
  /** The knot edited by the field, the keys and the handle. */
  #active = 0;
  #lastSelectedPoint: number | null = null;
  readonly #gestures = new GestureController<KnotGrab, never>(GESTURES);
  #gestureCount = 0;
  #keyboardMove: string | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    this.#context = context;
    this.#mode = element('span', 'sl-knots__mode');
    this.#index = document.createElement('input');
    this.#index.type = 'number';
    this.#index.min = '0';
    this.#index.step = '1';
    this.#index.className = 'sl-knots__index';
    this.#index.addEventListener('change', () => {
      const index = this.#index.valueAsNumber;
      if (Number.isInteger(index)) this.#activate(index);
    });
    this.#value = document.createElement('input');
    this.#value.type = 'text';
    this.#value.inputMode = 'decimal';
    this.#value.className = 'sl-knots__value';
    this.#value.addEventListener('change', () => {
      const text = this.#value.value;
      const parsed = parseNumber(text);
      // An empty or unreadable entry changes nothing, and says why; the knot is shown again.
      setText(this.#refusal, parsed.ok ? '' : refusalMessage(context.t, text, knotSubject(this.#active), parsed.reason));
      if (parsed.ok) this.#setKnot(this.#active, parsed.value);
      else this.#renderFields();
    });
    this.#valueName = element('span', 'sl-control__name');
    this.#refusal = element('p', 'sl-knots__refusal');
    this.#refusal.setAttribute('role', 'status');
    this.#axis = element('canvas', 'sl-knots__axis');
    this.#axis.dataset.testid = 'knot-line';
    this.#axis.setAttribute('role', 'slider');
    this.#axis.setAttribute('aria-orientation', 'horizontal');
    const ctx = this.#axis.getContext('2d');
    if (ctx === null) throw new Error('This browser cannot draw on a canvas (no 2D context).');
    this.#ctx = ctx;

    const { t } = context;
    const head = element(
      'div',
      'sl-knots__head',
      element('span', 'sl-knots__title', t('knotLine.title'), element('sub', null, 'i')),
      this.#mode,
      element('label', 'sl-control__label', element('span', 'sl-control__name', t('knotLine.knot')), this.#index),
      element('label', 'sl-control__label', this.#valueName, this.#value),
    );
    const section = element('section', 'sl-knots', head, this.#refusal, this.#axis);
    section.setAttribute('aria-label', t('knotLine.label'));
    root.replaceChildren(section);

    this.#axis.addEventListener('pointerdown', this.#onPointerDown);
    this.#axis.addEventListener('pointermove', this.#onPointerMove);
    this.#axis.addEventListener('pointerup', this.#onPointerUp);
    this.#axis.addEventListener('pointercancel', this.#onPointerUp);
    this.#axis.addEventListener('keydown', this.#onKeyDown);
    this.#axis.addEventListener('keyup', this.#onKeyUp);
    this.#axis.addEventListener('blur', this.#onKeyUp);
    this.#stopObservingSize = observeCanvasSize(this.#axis, (size) => {
      this.#size = size;
      this.#palette = null;
      this.#draw();
    });
    this.#stopWatchingColourScheme = watchColourScheme(() => {
      this.#palette = null;
      this.#draw();
    });
  }

  render(frame: Frame): void {
    // An open exercise may ask for a knot: the line waits until it is answered.
    const withheld = exerciseWithholdsNumbers(frame.state.exercise);
    this.#root.hidden = withheld;
    if (withheld) return;
    this.#frame = frame;
    const selected = frame.state.view.selectedPoint;
    if (selected !== this.#lastSelectedPoint) {
      this.#lastSelectedPoint = selected;
      if (selected !== null) this.#active = selected;
    }
    const count = this.#knots(frame).length;
    this.#active = Math.min(Math.max(this.#active, 0), Math.max(count - 1, 0));
    this.#renderFields();
    this.#draw();
  }

  destroy(): void {
    this.#stopObservingSize();
    this.#stopWatchingColourScheme();
    this.#root.replaceChildren();
  }

  /** The knots shown: the state's custom knots, or the ones the core computed. */
  #knots(frame: Frame): ArrayLike<number> {
    return this.#editable(frame) ? frame.state.curve.knots : frame.solution.knots;
  }

  #editable(frame: Frame): boolean {
    return frame.state.curve.parametrization === 'custom' && frame.state.curve.mode !== 'function';
  }

  #renderFields(): void {
    const frame = this.#frame;
    if (frame === null) return;
    const knots = this.#knots(frame);
    const editable = this.#editable(frame);
    const value = knots[this.#active];
    const { t } = this.#context;
    const computed = t(
      frame.stale ? (frame.hasValidCurve ? 'knotLine.computedLastValid' : 'knotLine.computedNoneYet') : 'knotLine.computed',
      {
        parametrization: t(PARAMETRIZATION_NAMES[frame.state.curve.parametrization]),
      },
    );
    setText(
      this.#mode,
      editable
        ? t('knotLine.customMode')
        : frame.state.curve.mode === 'function'
          ? t('knotLine.functionMode')
          : this.#context.locked
            ? computed
            : `${computed} ${t('knotLine.chooseCustom')}`,
    );
    setAttribute(this.#index, 'max', String(Math.max(knots.length - 1, 0)));
    // Leave the fields alone while the student is typing into them (a frame may come between a
    // keystroke and the change that commits it).
    if (document.activeElement !== this.#index && this.#index.valueAsNumber !== this.#active) this.#index.value = String(this.#active);
    setText(this.#valueName, `u${this.#active} =`);
    if (this.#value.readOnly === editable) this.#value.readOnly = !editable;
    if (document.activeElement !== this.#value || !editable) {
      // Rounded like every number in the panels (the u column, the point fields): the field only
      // changes the knot when the student types into it.
      const shown = value === undefined ? '' : formatNumber(value);
      if (this.#value.value !== shown) this.#value.value = shown;
    }
    setAttribute(this.#axis, 'tabindex', editable ? '0' : '-1');
    setAttribute(
      this.#axis,
      'aria-label',
      editable ? t('knotLine.axisEditable', { index: String(this.#active) }) : t('knotLine.axisReadOnly'),
    );
    setAttribute(this.#axis, 'aria-readonly', String(!editable));
    // The slider's range is the axis drawn: from the smallest knot to the largest.
    const [min, max] = knotRange(knots);
    setAttribute(this.#axis, 'aria-valuemin', String(Number.isFinite(min) ? min : 0));
    setAttribute(this.#axis, 'aria-valuemax', String(Number.isFinite(max) ? max : 0));
    setAttribute(this.#axis, 'aria-valuenow', String(value ?? 0));
    setAttribute(this.#axis, 'aria-valuetext', value === undefined ? t('knotLine.noKnot') : `u${this.#active} = ${formatNumber(value)}`);
  }

  #axisScale(knots: ArrayLike<number>): AxisScale {
    let [min, max] = knotRange(knots);
    if (!(min < max)) {
      const centre = Number.isFinite(min) ? min : 0;
      min = centre - DEGENERATE_SPAN / 2;
      max = centre + DEGENERATE_SPAN / 2;
    }
    const usable = Math.max(this.#size.width - 2 * AXIS_PADDING_PX, 1);
    return { start: min, scale: usable / (max - min), left: AXIS_PADDING_PX };
  }

  /** A nice step for the arrow keys, from the knots' span. */
  #step(knots: ArrayLike<number>, fine: boolean): number {
    const axis = this.#axisScale(knots);
    const span = (this.#size.width - 2 * AXIS_PADDING_PX) / axis.scale;
    return niceStep((span * ARROW_STEP_FRACTION) / (fine ? FINE_STEP_DIVISOR : 1));
  }

  #draw(): void {
    const frame = this.#frame;
    const { width, height, pixelRatio } = this.#size;
    if (frame === null || width === 0) return;
    const ctx = this.#ctx;
    this.#palette ??= readPalette(this.#axis);
    const palette = this.#palette;
    const knots = this.#knots(frame);
    const axis = this.#gestures.grab?.axis ?? this.#axisScale(knots);
    const x = (u: number) => axis.left + (u - axis.start) * axis.scale;
    ctx.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
    ctx.clearRect(0, 0, width, height);

    // The selected and hovered intervals [u_i, u_{i+1}] as bands.
    const bands: [number | null, string][] = [
      [frame.hover?.kind === 'interval' ? frame.hover.index : null, palette.hover],
      [frame.state.view.selectedInterval, palette.selection],
    ];
    for (const [interval, colour] of bands) {
      if (interval === null) continue;
      const start = knots[interval];
      const end = knots[interval + 1];
      if (start === undefined || end === undefined) continue;
      ctx.globalAlpha = 0.35;
      ctx.fillStyle = colour;
      ctx.fillRect(Math.min(x(start), x(end)), AXIS_Y_PX - TICK_HALF_HEIGHT_PX, Math.abs(x(end) - x(start)), 2 * TICK_HALF_HEIGHT_PX);
      ctx.globalAlpha = 1;
    }

    ctx.lineWidth = 1;
    ctx.strokeStyle = palette.axis;
    ctx.beginPath();
    ctx.moveTo(AXIS_PADDING_PX / 2, AXIS_Y_PX + 0.5);
    ctx.lineTo(width - AXIS_PADDING_PX / 2, AXIS_Y_PX + 0.5);
    ctx.stroke();

    // One tick per pixel column at most: thousands of knots draw as a solid band, not thousands of lines.
    const ticks = new Path2D();
    let lastColumn = Number.NaN;
    for (let i = 0; i < knots.length; i++) {
      const column = Math.round(x(knots[i] as number));
      if (column === lastColumn) continue;
      lastColumn = column;
      ticks.moveTo(column + 0.5, AXIS_Y_PX - TICK_HALF_HEIGHT_PX);
      ticks.lineTo(column + 0.5, AXIS_Y_PX + TICK_HALF_HEIGHT_PX);
    }
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = palette.point;
    ctx.stroke(ticks);

    this.#drawErrorKnots(ctx, frame, knots, x, palette);

    const hovered = frame.hover?.kind === 'point' ? knots[frame.hover.index] : undefined;
    if (hovered !== undefined) this.#handle(ctx, x(hovered), palette.hover, false);
    const active = knots[this.#active];
    if (active !== undefined) this.#handle(ctx, x(active), palette.selection, this.#editable(frame));

    // Labels: the active knot, then the first and the last (left- and right-aligned at the ends);
    // one that would overlap a label already drawn is left out, and none leaves the canvas.
    ctx.font = LABEL_FONT;
    ctx.fillStyle = palette.label;
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';
    const labelY = AXIS_Y_PX + TICK_HALF_HEIGHT_PX + 4;
    const last = knots.length - 1;
    const boxes: LabelBox[] = [];
    for (const i of new Set([this.#active, 0, last])) {
      const knot = knots[i];
      if (knot === undefined) continue;
      const text = `u${i} = ${formatNumber(knot)}`;
      const textWidth = ctx.measureText(text).width;
      const textLeft =
        i === 0 ? x(knot) - AXIS_PADDING_PX / 2 : i === last ? x(knot) + AXIS_PADDING_PX / 2 - textWidth : x(knot) - textWidth / 2;
      const wanted = { left: textLeft - LABEL_SPACING_PX / 2, top: labelY, width: textWidth + LABEL_SPACING_PX, height: LABEL_HEIGHT_PX };
      const box = placeLabel([wanted], boxes, width, height);
      if (box !== null) ctx.fillText(text, box.left + LABEL_SPACING_PX / 2, box.top);
    }
    publishLabelBoxes(this.#axis, KNOT_LINE_LABELS, boxes);
  }

  /** The two knots of a "knots must increase" error, in the error colour. */
  #drawErrorKnots(ctx: CanvasRenderingContext2D, frame: Frame, knots: ArrayLike<number>, x: (u: number) => number, palette: Palette): void {
    const error = frame.error;
    if (error === null || error.index === null || (error.code !== 'knots-not-increasing' && error.code !== 'non-finite-knot')) return;
    const offending = error.code === 'knots-not-increasing' ? [error.index, error.index + 1] : [error.index];
    ctx.lineWidth = 3;
    ctx.strokeStyle = palette.error;
    ctx.beginPath();
    for (const i of offending) {
      const knot = knots[i];
      if (knot === undefined || !Number.isFinite(knot)) continue;
      ctx.moveTo(x(knot), AXIS_Y_PX - TICK_HALF_HEIGHT_PX - 3);
      ctx.lineTo(x(knot), AXIS_Y_PX + TICK_HALF_HEIGHT_PX + 3);
    }
    ctx.stroke();
  }

  #handle(ctx: CanvasRenderingContext2D, at: number, colour: string, draggable: boolean): void {
    ctx.beginPath();
    ctx.arc(at, AXIS_Y_PX, HANDLE_RADIUS_PX, 0, 2 * Math.PI);
    ctx.lineWidth = 2.5;
    ctx.strokeStyle = colour;
    if (draggable) {
      ctx.fillStyle = colour;
      ctx.fill();
    }
    ctx.stroke();
  }

  /** Makes knot `index` the active one; a knot with a point also selects that point. */
  #activate(index: number): void {
    const frame = this.#frame;
    if (frame === null) return;
    const count = this.#knots(frame).length;
    if (index < 0 || index >= count) {
      this.#index.value = String(this.#active);
      this.#renderFields();
      return;
    }
    this.#active = index;
    const selectedPoint = index < frame.state.curve.points.length ? index : null;
    this.#lastSelectedPoint = selectedPoint;
    this.#context.store.update((state) => selectPoint(state, selectedPoint), { history: false });
    this.#renderFields();
    this.#draw();
  }

  #setKnot(index: number, value: number, coalesce?: string): void {
    this.#context.store.update((state) => setKnot(state, index, value), coalesce === undefined ? {} : { coalesce });
  }

  /** `event` as the gesture controller reads it. */
  #input(event: PointerEvent): PointerInput {
    const position = pointerInBox(this.#axis.getBoundingClientRect(), this.#size.width, this.#size.height, event.clientX, event.clientY);
    return { id: event.pointerId, type: event.pointerType, button: event.button, position, time: event.timeStamp };
  }

  /** The knot within grab reach of the pointer's x (the later of coinciding knots, as the canvas prefers the point on top), or null. */
  #knotAt(input: PointerInput, knots: ArrayLike<number>, axis: AxisScale): number | null {
    const sx = input.position[0];
    let nearest: number | null = null;
    let nearestDistance = precision(input.type) === 'coarse' ? 2 * GRAB_RADIUS_PX : GRAB_RADIUS_PX;
    for (let i = 0; i < knots.length; i++) {
      const distance = Math.abs(axis.left + ((knots[i] as number) - axis.start) * axis.scale - sx);
      if (distance <= nearestDistance) {
        nearest = i;
        nearestDistance = distance;
      }
    }
    return nearest;
  }

  readonly #onPointerDown = (event: PointerEvent): void => {
    const frame = this.#frame;
    const input = this.#input(event);
    if (frame === null || !this.#gestures.startsGesture(input)) return;
    const knots = this.#knots(frame);
    const axis = this.#axisScale(knots);
    const knot = this.#knotAt(input, knots, axis);
    if (knot === null) return;
    event.preventDefault();
    this.#activate(knot);
    if (!this.#editable(frame)) return;
    this.#axis.focus({ preventScroll: true });
    this.#axis.setPointerCapture(event.pointerId);
    this.#perform(this.#gestures.press(input, { grab: { knot, axis } }));
  };

  readonly #onPointerMove = (event: PointerEvent): void => {
    this.#perform(this.#gestures.move(this.#input(event)));
  };

  readonly #onPointerUp = (event: PointerEvent): void => {
    if (this.#axis.hasPointerCapture(event.pointerId)) this.#axis.releasePointerCapture(event.pointerId);
    this.#perform(event.type === 'pointercancel' ? this.#gestures.cancel(this.#input(event)) : this.#gestures.release(this.#input(event)));
  };

  /** Carries out the gesture controller's actions: a drag sets the knot under the pointer, a drop ends the undo step. */
  #perform(actions: readonly GestureAction<KnotGrab, never>[]): void {
    for (const action of actions) {
      if (action.kind === 'drag') {
        const { axis, knot } = action.grab;
        // Round to about a pixel's worth of u, so that dragged knots stay short decimals.
        const value = roundToStepDecimals(axis.start + (action.position[0] - axis.left) / axis.scale, niceStep(1 / axis.scale));
        this.#setKnot(knot, value, action.coalesce);
      } else if (action.kind === 'drop') {
        this.#context.store.endGesture();
        this.#draw();
      }
    }
  }

  readonly #onKeyDown = (event: KeyboardEvent): void => {
    const frame = this.#frame;
    if (frame === null || !this.#editable(frame) || event.ctrlKey || event.metaKey || event.altKey) return;
    const direction =
      event.key === 'ArrowRight' || event.key === 'ArrowUp' ? 1 : event.key === 'ArrowLeft' || event.key === 'ArrowDown' ? -1 : 0;
    if (direction === 0) return;
    event.preventDefault();
    const knots = frame.state.curve.knots;
    const knot = knots[this.#active];
    if (knot === undefined) return;
    const step = this.#step(knots, event.shiftKey);
    const value = roundToStepDecimals(knot + direction * step, step);
    const coalesce = this.#keyboardMove ?? `knot-keys-${++this.#gestureCount}`;
    this.#keyboardMove = coalesce;
    this.#setKnot(this.#active, value, coalesce);
  };

  readonly #onKeyUp = (): void => {
    if (this.#keyboardMove === null) return;
    this.#keyboardMove = null;
    this.#context.store.endGesture();
  };
}

/** The smallest and largest finite knot ([Infinity, −Infinity] when there is none). */
function knotRange(knots: ArrayLike<number>): [number, number] {
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < knots.length; i++) {
    const knot = knots[i] as number;
    if (!Number.isFinite(knot)) continue;
    min = Math.min(min, knot);
    max = Math.max(max, knot);
  }
  return [min, max];
}
