/**
 * The canvas view: draws each frame (see draw.ts) and turns pointer, wheel and keyboard input
 * into store updates. Pan and zoom are this view's own transient state; redrawing after them
 * uses the last frame, never a new solve.
 *
 * Pointer (mouse, touch, pen, via Pointer Events): drag a point (one undo step per drag); drag a
 * clamped end-slope handle; drag empty space (or with the middle button) to pan; wheel or pinch
 * to zoom about the pointer; click or tap to select a point or an interval; double click or
 * double tap adds a point, on the curve between the interval's neighbours, elsewhere at the end.
 * Keyboard (the canvas is one Tab stop, with roving selection inside it, so that Tab passes it
 * however many points there are): ] and [ (or Page Down and Page Up) select the next and previous
 * point, Home and End the first and last; arrows move the selected point (Shift: fine) or pan;
 * Delete or Backspace removes it, Escape clears the selection; Ctrl+Z undo, Ctrl+Shift+Z or
 * Ctrl+Y redo; + and − zoom, 0 fits. The keys are listed in a hint shown while the canvas has the
 * focus (its description), and the selected point is announced in a live region.
 *
 * Printing draws the canvas at PRINT_PIXEL_RATIO (sharp on paper), and the canvas element's
 * renderImage(pixelRatio) draws the current view into a new canvas at any resolution (the PNG
 * export at 2× and 3×).
 *
 * In an exercise (context.locked) the clamped end slopes are part of the fixed method: their
 * handles are neither drawn nor draggable.
 */

import { accuracyWarning } from '../../core/accuracy';
import { needsSecondModule } from '../../core/error';
import type { Vec2 } from '../../core/types';
import type { Message } from '../../messages';
import { appendPoint, insertPoint, movePoint, setEndSlope, steppedSelection } from '../../state/curve-edits';
import { exerciseHidesSettings, pointCountFixedReason, pointsFixedReason } from '../../state/exercise';
import { deletePoint } from '../../state/point-edits';
import { selectInterval, selectPoint } from '../../state/selection';
import type { CurveState } from '../../state/state';
import { element, setProperty, setText, uniqueId } from '../../ui/cells';
import { errorSentence } from '../../ui/error-text';
import { formatNumber } from '../../ui/format';
import { startLabels } from '../../ui/label-boxes';
import { pointLabel } from '../../ui/names';
import { type Palette, readPalette, watchColourScheme } from '../../ui/palette';
import { type EndSlopeHandles, endSlopeHandles, outerHandleTips } from '../../ui/scene';
import {
  anchorAt,
  type Bounds,
  boundsOf,
  fitTransform,
  makeTransform,
  niceStep,
  panBy,
  pointerInBox,
  roundToStepDecimals,
  type ViewTransform,
  withinReach,
  zoomAbout,
} from '../../ui/view-transform';
import type { Frame, Target, View, ViewContext, ViewFactory } from '../../view/frame';
import type { CanvasLayer } from '../../view/layer';
import { type CanvasSize, observeCanvasSize } from './canvas-size';
import { DRAG_TOLERANCE_PX, type SceneOptions, SceneRenderer } from './draw';
import { type GestureAction, GestureController, type GestureOptions, type PointerInput, type PressTarget, precision } from './gestures';
import { hitCurve, hitEndSlope, hitPoint } from './hit-test';

/** Grab radius around points and handles, in CSS pixels, for a mouse or pen and for a finger. */
const GRAB_RADIUS_PX = { fine: 9, coarse: 18 } as const;
/**
 * The canvas's gestures (gestures.ts): movement (CSS pixels) before a press becomes a drag rather
 * than a click or tap; two taps at most 400 ms and 12 px apart are a double tap.
 */
const GESTURES: GestureOptions = {
  dragThreshold: { fine: 3, coarse: 8 },
  doubleTap: { ms: 400, px: 12 },
  panAndPinch: true,
  coalescePrefix: 'canvas-drag',
};
/** Space kept free around the points when fitting the view. */
const FIT_MARGIN_PX = 36;
/** Zoom per wheel pixel (exponential, so that zooming in and out again returns to the start). */
const WHEEL_ZOOM_PER_PX = 0.0015;
/** Wheel deltas in lines or pages, in pixels. */
const WHEEL_LINE_PX = 16;
const WHEEL_PAGE_PX = 400;
/** Zoom per press of + or − and of the zoom buttons. */
const KEY_ZOOM_FACTOR = 1.25;
/** An arrow key moves the selected point by a nice step near this many pixels (Shift: the fine step). */
const ARROW_STEP_PX = 10;
const FINE_STEP_PX = 1;
/** An arrow key without a selected point pans the view by this many pixels. */
const ARROW_PAN_PX = 40;
/** In presentation mode everything on the canvas is drawn this many times larger (a projector's thick lines and large labels). */
const PRESENTATION_SCALE = 1.75;
/** Device pixels per CSS pixel while printing: about 300 dpi on paper. */
const PRINT_PIXEL_RATIO = 3;
const PRINT_QUERY = 'print';

const ARROW_DIRECTIONS: Readonly<Record<string, Vec2>> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

/** Keys that select the previous and next point (the roving selection inside the one Tab stop). */
const SELECTION_STEPS: Readonly<Record<string, -1 | 1>> = {
  '[': -1,
  ']': 1,
  PageUp: -1,
  PageDown: 1,
};

/** What a press grabs: a point (with the world offset from the pointer to it) or a clamped end-slope handle. */
type Grab = { readonly kind: 'point'; readonly index: number; readonly offset: Vec2 } | { readonly kind: 'end-slope'; readonly end: 0 | 1 };

/** What is under a screen point: an end-slope handle, else a point or an interval (at ū), or nothing. */
interface Hit {
  readonly target: Target | null;
  readonly endSlope: 0 | 1 | null;
  readonly ubar: number;
}

/** What a tap on the canvas away from a grab selects (or, on a double tap, where it inserts): the interval under it (at ū) or nothing. */
type TapTarget = Pick<Hit, 'target' | 'ubar'>;

/** The factory of the canvas view, drawing `layers` (the teaching overlays) after the curve. */
export function createCanvasView(layers: readonly CanvasLayer[]): ViewFactory {
  return (root, context) => new CanvasView(root, context, layers);
}

class CanvasView implements View {
  readonly #context: ViewContext;
  readonly #layers: readonly CanvasLayer[];
  readonly #root: HTMLElement;
  readonly #canvas: HTMLCanvasElement;
  readonly #ctx: CanvasRenderingContext2D;
  /** The screen's context as the overlay layers get it (watchedContext). */
  readonly #screenLayers: { readonly ctx: CanvasRenderingContext2D; used: boolean };
  readonly #error: HTMLElement;
  /** The core's warning when the slopes keep few trusted digits (shown when there is no error). */
  readonly #warning: HTMLElement;
  readonly #announcer: HTMLElement;
  /** Why a move of a point was refused (an open exercise keeps the points), shown over the canvas. */
  readonly #refusal: HTMLElement;
  /** The points when the refusal was shown (null: none shown). */
  #refusedAt: CurveState['points'] | null = null;
  readonly #endSlopeLegend: HTMLElement;
  /** The legend's line under the canvas (its whole text also in its tooltip, since a narrow line cuts it). */
  readonly #legend: HTMLElement;
  readonly #stopObservingSize: () => void;
  readonly #gestures = new GestureController<Grab, TapTarget>(GESTURES);
  /** The world point under the fingers and the zoom when a pinch began. */
  #pinch: { readonly anchor: Vec2; readonly scale: number } | null = null;
  readonly #renderer = new SceneRenderer();
  readonly #stopWatchingColourScheme: () => void;
  readonly #printQuery = matchMedia(PRINT_QUERY);
  /** The colours, read from the CSS once and again when the colour scheme or the size changes. */
  #palette: Palette | null = null;
  #frame: Frame | null = null;
  /**
   * Whether the view showed all of the last frame's curve (null: not known, during the canvas's
   * own gestures, which never refit). Kept as a flag, since a frame's Solution is not readable
   * after the next frame's solve.
   */
  #showedAll: boolean | null = null;
  #transform: ViewTransform = makeTransform(1, 0, 0);
  #fitted = false;
  /** The canvas's size in CSS pixels as last measured, and its device pixels per CSS pixel. */
  #measured: CanvasSize = { width: 0, height: 0, pixelRatio: 1 };
  /** CSS pixels per drawing pixel: 1, or PRESENTATION_SCALE in presentation mode. */
  #scale = 1;
  /** Whether the next resize fits the view to the curve (after presentation mode changed the layout). */
  #fitOnResize = false;
  /** The drawing's size (the measured size / #scale) and device pixels per drawing pixel. */
  #width = 0;
  #height = 0;
  #pixelRatio = 1;
  #gestureCount = 0;
  #redraw = 0;
  #keyboardMove: string | null = null;

  constructor(root: HTMLElement, context: ViewContext, layers: readonly CanvasLayer[]) {
    this.#root = root;
    this.#context = context;
    this.#layers = layers;
    const wrapper = element('div', 'sl-canvas');
    this.#canvas = element('canvas', 'sl-canvas-surface');
    this.#canvas.dataset.testid = 'spline-canvas';
    this.#canvas.tabIndex = 0;
    this.#canvas.setAttribute('role', 'application');
    const { t } = context;
    this.#canvas.setAttribute('aria-roledescription', t('canvas.roleDescription'));
    this.#canvas.setAttribute('aria-label', t('canvas.label'));
    // The canvas's description, also shown over it while it has the focus.
    const keysHint = element('p', 'sl-canvas-keys', t('canvas.keys'));
    keysHint.id = uniqueId('sl-canvas-keys');
    this.#canvas.setAttribute('aria-describedby', `${context.curveDescriptionId} ${keysHint.id}`);
    const ctx = this.#canvas.getContext('2d');
    if (ctx === null) throw new Error('This browser cannot draw on a canvas (no 2D context).');
    this.#ctx = ctx;
    this.#screenLayers = watchedContext(ctx);

    const tools = element('div', 'sl-canvas-tools');
    tools.append(
      button('+', t('canvas.zoomIn'), () => this.#zoomCentre(KEY_ZOOM_FACTOR)),
      button('−', t('canvas.zoomOut'), () => this.#zoomCentre(1 / KEY_ZOOM_FACTOR)),
      button(t('canvas.fit'), t('canvas.fitLabel'), () => this.fit()),
    );
    this.#endSlopeLegend = element('span', null, ` ${t('canvas.endSlopeLegend')}`);
    this.#endSlopeLegend.hidden = true;
    const legend = element('p', 'sl-canvas-legend', t('canvas.tangentLegend'), this.#endSlopeLegend);
    this.#error = element('div', 'sl-canvas-error');
    this.#error.dataset.testid = 'spline-error';
    this.#error.setAttribute('role', 'alert');
    this.#error.hidden = true;
    this.#warning = element('div', 'sl-canvas-error sl-canvas-error--warning');
    this.#warning.dataset.testid = 'accuracy-warning';
    this.#warning.setAttribute('role', 'status');
    this.#warning.hidden = true;
    this.#announcer = element('div', 'sl-visually-hidden');
    this.#announcer.setAttribute('aria-live', 'polite');
    this.#refusal = element('div', 'sl-canvas-error sl-canvas-error--warning');
    this.#refusal.dataset.testid = 'canvas-refusal';
    this.#refusal.setAttribute('role', 'status');
    this.#refusal.hidden = true;
    this.#legend = legend;
    wrapper.append(this.#canvas, keysHint, this.#error, this.#warning, this.#refusal, this.#announcer);
    root.replaceChildren(element('div', 'sl-canvas-view', wrapper, element('div', 'sl-canvas-strip', legend, tools)));

    // Test and benchmark hook, per instance: where the world is on this canvas.
    Object.defineProperty(this.#canvas, 'viewTransform', { get: () => this.#transform, configurable: true });
    // CSS pixels per pixel of the view transform's screen (1, larger in presentation mode).
    Object.defineProperty(this.#canvas, 'drawingScale', { get: () => this.#scale, configurable: true });
    // The picture the exports take: as on screen, or drawn again at another resolution.
    context.picture.provide((pixelRatio) => (pixelRatio === null ? this.#canvas : this.#renderImage(pixelRatio)));

    this.#canvas.addEventListener('pointerdown', this.#onPointerDown);
    this.#canvas.addEventListener('pointermove', this.#onPointerMove);
    this.#canvas.addEventListener('pointerup', this.#onPointerUp);
    this.#canvas.addEventListener('pointercancel', this.#onPointerCancel);
    this.#canvas.addEventListener('pointerleave', this.#onPointerLeave);
    this.#canvas.addEventListener('wheel', this.#onWheel, { passive: false });
    this.#canvas.addEventListener('keydown', this.#onKeyDown);
    this.#canvas.addEventListener('keyup', this.#onKeyUp);
    this.#canvas.addEventListener('blur', this.#onBlur);
    this.#stopObservingSize = observeCanvasSize(this.#canvas, this.#onResize);
    this.#stopWatchingColourScheme = watchColourScheme(this.#onColourScheme);
    this.#printQuery.addEventListener('change', this.#onPrint);
  }

  render(frame: Frame): void {
    const previous = this.#frame;
    // A change made elsewhere (a control, a preset, the points table, a link) that takes the
    // curve out of a view that showed all of it refits the view; a view the student zoomed into,
    // and the canvas's own drags and keys, are left alone.
    const refit =
      previous !== null &&
      previous.solution !== frame.solution &&
      this.#changedElsewhere() &&
      this.#showedAll === true &&
      !this.#showsAll(frame);
    this.#frame = frame;
    const scale = frame.state.view.present ? PRESENTATION_SCALE : 1;
    if (scale !== this.#scale) {
      this.#scale = scale;
      this.#applySize();
      this.fit();
      // Presentation mode also changes the layout: fit again once the canvas has its new size.
      this.#fitOnResize = true;
    }
    if ((!this.#fitted || refit) && this.#width > 0) this.fit();
    // Not yet measured: unknown, the first size fits anyway.
    this.#showedAll = this.#gestures.state === 'idle' && this.#width > 0 ? this.#showsAll(frame) : null;
    this.#draw();
    this.#showError(frame);
    // A refusal stays until the points change or the exercise no longer refuses.
    if (
      this.#refusedAt !== null &&
      (pointCountFixedReason(frame.state.exercise) === null || frame.state.curve.points !== this.#refusedAt)
    ) {
      setProperty(this.#refusal, 'hidden', true);
      this.#refusedAt = null;
    }
    const endSlopesShown = this.#endSlopeHandles(frame) !== null;
    setProperty(this.#endSlopeLegend, 'hidden', !endSlopesShown);
    const { t } = this.#context;
    setProperty(this.#legend, 'title', `${t('canvas.tangentLegend')}${endSlopesShown ? ` ${t('canvas.endSlopeLegend')}` : ''}`);
    if (this.#gestures.state === 'idle') this.#announce(frame);
  }

  destroy(): void {
    this.#context.picture.provide(null);
    this.#stopObservingSize();
    this.#stopWatchingColourScheme();
    this.#printQuery.removeEventListener('change', this.#onPrint);
    if (this.#redraw !== 0) cancelAnimationFrame(this.#redraw);
    this.#root.replaceChildren();
  }

  /** Fits the view to the points and the curve (the Bézier control points hold the curve). */
  fit(): void {
    const frame = this.#frame;
    if (frame === null || this.#width === 0) return;
    this.#transform = fitTransform(this.#contentBounds(frame), this.#width, this.#height, FIT_MARGIN_PX);
    this.#fitted = true;
    // What a fit shows (all but a curve beyond withinReach's reach), also before the next render.
    this.#showedAll = this.#showsAll(frame);
    this.#requestRedraw();
  }

  /** True when the last change was not made on this canvas (which has the focus while it is used). */
  #changedElsewhere(): boolean {
    return this.#gestures.state === 'idle' && !this.#canvas.matches(':focus');
  }

  /** True when the frame's points and curve are all inside the canvas. */
  #showsAll(frame: Frame): boolean {
    const bounds = this.#contentBounds(frame);
    if (bounds === null) return true;
    const [left, top] = this.#transform.toScreen(bounds.minX, bounds.maxY);
    const [right, bottom] = this.#transform.toScreen(bounds.maxX, bounds.minY);
    return left >= 0 && top >= 0 && right <= this.#width && bottom <= this.#height;
  }

  /**
   * The box of what the student placed (the points and the end-slope handles' tips), and of the
   * curve with its tangent handles within reach of it (withinReach; the Bézier control points hold
   * the curve and the handles' inner tips, outerHandleTips the two drawn beyond an open curve's ends).
   */
  #contentBounds(frame: Frame): Bounds | null {
    const points = boundsOf(frame.state.curve.points.flat());
    if (frame.stale) return points;
    const handles = this.#endSlopeHandles(frame);
    const placed = handles === null ? points : boundsOf(handles.tips.flat(), points);
    const curve = boundsOf(outerHandleTips(frame.solution, frame.solvedCurve.closed), boundsOf(frame.solution.bezier, placed));
    return withinReach(curve, placed);
  }

  /** The clamped end-slope handles that this canvas shows and lets be dragged (none in an exercise, nor where they would name its answer). */
  #endSlopeHandles(frame: Frame): EndSlopeHandles | null {
    const hidden = this.#context.locked || exerciseHidesSettings(frame.state.exercise);
    return hidden ? null : endSlopeHandles(frame.state, frame.solution, frame.stale);
  }

  #draw(): void {
    if (this.#frame === null || this.#width === 0) return;
    if (this.#redraw !== 0) cancelAnimationFrame(this.#redraw);
    this.#redraw = 0;
    let pixelRatio = this.#pixelRatio;
    if (this.#printQuery.matches) {
      pixelRatio = Math.max(pixelRatio, PRINT_PIXEL_RATIO);
      this.#canvas.width = Math.round(this.#width * pixelRatio);
      this.#canvas.height = Math.round(this.#height * pixelRatio);
      this.#renderer.invalidate();
    }
    this.#drawInto(this.#ctx, pixelRatio, true);
  }

  /**
   * Draws the last frame into `ctx`, whose canvas is the view's size times `pixelRatio`: on
   * screen, only what moved since the last time (exactly, or within DRAG_TOLERANCE_PX while a
   * point or handle is dragged: see draw.ts); a picture of its own, whole.
   */
  #drawInto(ctx: CanvasRenderingContext2D, pixelRatio: number, onScreen: boolean): void {
    const frame = this.#frame;
    if (frame === null) return;
    const transform = this.#transform;
    ctx.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
    this.#palette ??= readPalette(this.#canvas);
    const layerContext = onScreen ? this.#screenLayers : watchedContext(ctx);
    const options: SceneOptions = {
      width: this.#width,
      height: this.#height,
      pixelRatio,
      palette: this.#palette,
      endSlopes: this.#endSlopeHandles(frame),
      drawLayers: () => {
        startLabels(ctx.canvas);
        layerContext.used = false;
        for (const layer of this.#layers) {
          ctx.save();
          try {
            layer.draw(layerContext.ctx, frame, transform, this.#context);
          } catch (cause) {
            // A layer that reads the second module draws nothing until it arrives (mount.ts draws again then).
            if (!needsSecondModule(cause)) throw cause;
          } finally {
            ctx.restore();
          }
        }
        return layerContext.used;
      },
    };
    if (!onScreen) this.#renderer.draw(ctx, frame, transform, options);
    else this.#renderer.redraw(ctx, frame, transform, options, this.#gestures.state === 'dragging' ? DRAG_TOLERANCE_PX : 0);
  }

  #renderImage(pixelRatio: number): HTMLCanvasElement {
    const image = document.createElement('canvas');
    image.width = Math.round(this.#width * pixelRatio);
    image.height = Math.round(this.#height * pixelRatio);
    const ctx = image.getContext('2d');
    if (ctx !== null) this.#drawInto(ctx, pixelRatio, false);
    return image;
  }

  #requestRedraw(): void {
    if (this.#redraw === 0) this.#redraw = requestAnimationFrame(() => this.#draw());
  }

  #showError(frame: Frame): void {
    const { t } = this.#context;
    const shown = t(frame.hasValidCurve ? 'canvas.lastValidShown' : 'canvas.noCurveYet');
    const message = frame.error === null ? '' : `${errorSentence(t, frame.error)} ${shown}`;
    setText(this.#error, message);
    setProperty(this.#error, 'hidden', frame.error === null);
    // The compared curve's numbers can be as untrustworthy as the curve's: the same warning, named for it.
    const own = frame.error === null ? accuracyWarning(frame.solution) : null;
    const compared = frame.compare?.solution == null ? null : accuracyWarning(frame.compare.solution);
    const warnings = [own === null ? '' : t.say(own), compared === null ? '' : t('canvas.comparedWarning', { warning: compared })];
    const warning = warnings.filter((text) => text !== '').join(' ');
    setText(this.#warning, warning);
    setProperty(this.#warning, 'hidden', warning === '');
  }

  /** Whether an open exercise keeps the points; if so the canvas says why, where the move was tried. */
  #refusedMove(): boolean {
    return this.#refused(pointsFixedReason(this.#context.store.state.exercise));
  }

  /** Whether an open exercise keeps the number of points; if so the canvas says why, where the point was added or deleted. */
  #refusedPointCount(): boolean {
    return this.#refused(pointCountFixedReason(this.#context.store.state.exercise));
  }

  /** Shows `reason` over the canvas, if there is one: the edit tried is refused. */
  #refused(reason: Message | null): boolean {
    if (reason === null) return false;
    setText(this.#refusal, this.#context.t.say(reason));
    setProperty(this.#refusal, 'hidden', false);
    this.#refusedAt = this.#context.store.state.curve.points;
    return true;
  }

  /** Tells screen readers which point is selected and where (only when that changes). */
  #announce(frame: Frame): void {
    const index = frame.state.view.selectedPoint;
    const point = index === null ? undefined : frame.state.curve.points[index];
    const text =
      index === null || point === undefined
        ? ''
        : this.#context.t('canvas.selected', {
            point: pointLabel(index),
            count: frame.state.curve.points.length,
            x: formatNumber(point[0]),
            y: formatNumber(point[1]),
          });
    setText(this.#announcer, text);
  }

  /** Printing starts or ends: draw at the print resolution, or back at the screen's. */
  readonly #onPrint = (): void => {
    if (!this.#printQuery.matches) {
      this.#canvas.width = Math.round(this.#width * this.#pixelRatio);
      this.#canvas.height = Math.round(this.#height * this.#pixelRatio);
      this.#renderer.invalidate();
    }
    this.#draw();
  };

  readonly #onColourScheme = (): void => {
    this.#palette = null;
    this.#requestRedraw();
  };

  /**
   * A new size keeps the view's centre; a view that showed all of the curve and would now cut it
   * (the layout gave the canvas less room: a window made smaller, a font loaded) fits again.
   */
  readonly #onResize = (size: CanvasSize): void => {
    const showedAll = this.#showedAll;
    this.#measured = size;
    this.#applySize();
    const frame = this.#frame;
    if (this.#fitOnResize || (showedAll === true && frame !== null && !this.#showsAll(frame))) {
      this.#fitOnResize = false;
      this.fit();
    }
  };

  /**
   * The drawing's size from the measured one and the drawing scale: #scale CSS pixels per drawing
   * pixel, so that lines, points and labels are drawn #scale times larger and as sharp.
   */
  #applySize(): void {
    const { width: measuredWidth, height: measuredHeight, pixelRatio: measuredRatio } = this.#measured;
    const [width, height, pixelRatio] = [measuredWidth / this.#scale, measuredHeight / this.#scale, measuredRatio * this.#scale];
    this.#palette = null;
    // observeCanvasSize has set the backing store's size, which clears it.
    this.#renderer.invalidate();
    // Keep the world point at the centre where it was.
    if (this.#width > 0) this.#transform = panBy(this.#transform, (width - this.#width) / 2, (height - this.#height) / 2);
    this.#width = width;
    this.#height = height;
    this.#pixelRatio = pixelRatio;
    if (!this.#fitted) this.fit();
    this.#draw();
  }

  // ── pointer input ────────────────────────────────────────────────────────────────────────

  /** The pointer in the canvas's CSS pixels, also when a slide deck scales the page (see pointerInBox). */
  #position(event: PointerEvent | WheelEvent): Vec2 {
    return pointerInBox(this.#canvas.getBoundingClientRect(), this.#width, this.#height, event.clientX, event.clientY);
  }

  /** What is under a screen point, in drawing order from the top: handle, point, curve. */
  #hit(position: Vec2, pointerType: string): Hit {
    const frame = this.#frame;
    if (frame === null) return { target: null, endSlope: null, ubar: 0 };
    const radius = GRAB_RADIUS_PX[precision(pointerType)];
    const [sx, sy] = position;
    const endSlope = hitEndSlope(this.#endSlopeHandles(frame), this.#transform, sx, sy, radius);
    if (endSlope !== null) return { target: null, endSlope, ubar: 0 };
    const point = hitPoint(frame.state.curve.points, this.#transform, sx, sy, radius);
    if (point !== null) return { target: { kind: 'point', index: point }, endSlope: null, ubar: 0 };
    const curve = frame.stale ? null : hitCurve(frame.solution.bezier, this.#transform, sx, sy, radius);
    if (curve !== null) return { target: { kind: 'interval', index: curve.interval }, endSlope: null, ubar: curve.ubar };
    return { target: null, endSlope: null, ubar: 0 };
  }

  /** `event` as the gesture controller reads it. */
  #input(event: PointerEvent): PointerInput {
    return { id: event.pointerId, type: event.pointerType, button: event.button, position: this.#position(event), time: event.timeStamp };
  }

  /** What a press at `input` is on: an end-slope handle or a point to grab, else what a tap there selects. */
  #pressTarget(input: PointerInput): PressTarget<Grab, TapTarget> {
    const hit = this.#hit(input.position, input.type);
    if (hit.endSlope !== null) return { grab: { kind: 'end-slope', end: hit.endSlope } };
    const point = hit.target?.kind === 'point' ? this.#frame?.state.curve.points[hit.target.index] : undefined;
    if (hit.target?.kind === 'point' && point !== undefined) {
      const [wx, wy] = this.#transform.toWorld(...input.position);
      return { grab: { kind: 'point', index: hit.target.index, offset: [point[0] - wx, point[1] - wy] } };
    }
    return { tap: { target: hit.target, ubar: hit.ubar } };
  }

  readonly #onPointerDown = (event: PointerEvent): void => {
    const input = this.#input(event);
    if (!this.#gestures.accepts(input)) return;
    event.preventDefault();
    this.#canvas.focus({ preventScroll: true });
    this.#canvas.setPointerCapture(event.pointerId);
    this.#perform(this.#gestures.press(input, this.#gestures.startsGesture(input) ? this.#pressTarget(input) : null), input);
  };

  readonly #onPointerMove = (event: PointerEvent): void => {
    const input = this.#input(event);
    this.#perform(this.#gestures.move(input), input);
  };

  readonly #onPointerUp = (event: PointerEvent): void => {
    const input = this.#input(event);
    this.#releaseCapture(event.pointerId);
    this.#perform(this.#gestures.release(input), input);
  };

  readonly #onPointerCancel = (event: PointerEvent): void => {
    const input = this.#input(event);
    this.#releaseCapture(event.pointerId);
    this.#perform(this.#gestures.cancel(input), input);
  };

  readonly #onPointerLeave = (): void => {
    if (this.#gestures.state === 'idle') this.#context.setHover(null);
  };

  #releaseCapture(pointerId: number): void {
    if (this.#canvas.hasPointerCapture(pointerId)) this.#canvas.releasePointerCapture(pointerId);
  }

  /** Carries out the gesture controller's actions for the pointer input `input`, then sets the cursor. */
  #perform(actions: readonly GestureAction<Grab, TapTarget>[], input: PointerInput): void {
    let hovered: Hit | undefined;
    for (const action of actions) {
      switch (action.kind) {
        case 'grab':
          if (action.grab.kind === 'point') this.#select(action.grab.index);
          break;
        case 'drag':
          this.#drag(action.grab, action.position, action.coalesce);
          break;
        case 'drop':
          this.#context.store.endGesture();
          // What the drag's frames left within DRAG_TOLERANCE_PX of its place is drawn exactly.
          this.#requestRedraw();
          if (action.released && this.#frame !== null) this.#announce(this.#frame);
          break;
        case 'pan':
          this.#transform = panBy(this.#transform, action.dx, action.dy);
          this.#requestRedraw();
          break;
        case 'pinch-start':
          this.#pinch = { anchor: this.#transform.toWorld(...action.middle), scale: this.#transform.scale };
          break;
        case 'pinch':
          if (this.#pinch !== null) {
            const [mx, my] = action.middle;
            this.#transform = anchorAt(this.#pinch.anchor[0], this.#pinch.anchor[1], mx, my, this.#pinch.scale * action.ratio);
            this.#requestRedraw();
          }
          break;
        case 'tap':
          this.#tap(action.target.target);
          break;
        case 'double-tap':
          this.#addPoint(action.position, action.target.target, action.target.ubar);
          break;
        case 'hover':
          hovered = this.#hit(action.position, input.type);
          this.#context.setHover(hovered.target);
          break;
      }
    }
    this.#setCursor(hovered);
  }

  /** A drag of `grab` with the pointer at `position`: the point or the end slope follows it, rounded to a pixel's decimals. */
  #drag(grab: Grab, position: Vec2, coalesce: string): void {
    const store = this.#context.store;
    const [wx, wy] = this.#transform.toWorld(...position);
    if (grab.kind === 'point') {
      if (this.#refusedMove()) return;
      const point: Vec2 = [this.#toPixel(wx + grab.offset[0]), this.#toPixel(wy + grab.offset[1])];
      store.update((state) => movePoint(state, grab.index, point), { coalesce });
      return;
    }
    const handles = this.#frame === null ? null : this.#endSlopeHandles(this.#frame);
    if (handles === null) return;
    const [ax, ay] = handles.anchors[grab.end];
    const scale = handles.scale[grab.end];
    if (!(scale > 0)) return;
    const slope: Vec2 = [this.#toPixel((wx - ax) / scale), this.#toPixel((wy - ay) / scale)];
    store.update((state) => setEndSlope(state, grab.end, slope), { coalesce });
  }

  /**
   * A dragged coordinate rounded to the decimals of one CSS pixel at this zoom: the same point to
   * the eye, and a number a link, an export and the fields write as short as the student sees it
   * (-1.24, not -1.2386058981233243).
   */
  #toPixel(value: number): number {
    return roundToStepDecimals(value, niceStep(1 / this.#transform.scale));
  }

  readonly #onWheel = (event: WheelEvent): void => {
    event.preventDefault();
    const unit =
      event.deltaMode === WheelEvent.DOM_DELTA_LINE ? WHEEL_LINE_PX : event.deltaMode === WheelEvent.DOM_DELTA_PAGE ? WHEEL_PAGE_PX : 1;
    const [sx, sy] = this.#position(event);
    this.#transform = zoomAbout(this.#transform, Math.exp(-event.deltaY * unit * WHEEL_ZOOM_PER_PX), sx, sy);
    this.#requestRedraw();
  };

  #zoomCentre(factor: number): void {
    this.#transform = zoomAbout(this.#transform, factor, this.#width / 2, this.#height / 2);
    this.#requestRedraw();
  }

  /** A click or tap without a drag: select the interval under it, or clear the point selection. */
  #tap(target: Target | null): void {
    if (target?.kind === 'interval') {
      this.#context.store.update((state) => selectPoint(selectInterval(state, target.index), null), { history: false });
    } else {
      this.#context.store.update((state) => selectPoint(state, null), { history: false });
    }
  }

  /** Double click or tap: insert on the interval under the pointer, else add after the last point. */
  #addPoint(position: Vec2, target: Target | null, ubar: number): void {
    if (this.#refusedPointCount()) return;
    const point = this.#transform.toWorld(...position);
    const store = this.#context.store;
    if (target?.kind === 'interval') store.update((state) => insertPoint(state, target.index, point, ubar));
    else store.update((state) => appendPoint(state, point));
  }

  #select(index: number | null): void {
    this.#context.store.update((state) => selectPoint(state, index), { history: false });
  }

  #setCursor(hit?: Hit): void {
    const gesture = this.#gestures.state;
    let cursor = 'crosshair';
    if (gesture !== 'idle') cursor = gesture === 'pressed' ? 'crosshair' : 'grabbing';
    else if (hit?.endSlope !== null && hit?.endSlope !== undefined) cursor = 'grab';
    else if (hit?.target?.kind === 'point') cursor = 'grab';
    else if (hit?.target?.kind === 'interval') cursor = 'pointer';
    if (this.#canvas.style.cursor !== cursor) this.#canvas.style.cursor = cursor;
  }

  // ── keyboard input ───────────────────────────────────────────────────────────────────────

  readonly #onKeyDown = (event: KeyboardEvent): void => {
    const store = this.#context.store;
    const state = store.state;
    const selected =
      state.view.selectedPoint !== null && state.view.selectedPoint < state.curve.points.length ? state.view.selectedPoint : null;
    const command = event.ctrlKey || event.metaKey;
    if (command && !event.altKey && (event.key === 'z' || event.key === 'Z' || event.key === 'y' || event.key === 'Y')) {
      event.preventDefault();
      const redo = event.key === 'y' || event.key === 'Y' || event.shiftKey;
      if (redo) store.redo();
      else store.undo();
      return;
    }
    if (command || event.altKey) return;
    const direction = ARROW_DIRECTIONS[event.key];
    if (direction !== undefined) {
      event.preventDefault();
      if (selected === null) {
        this.#transform = panBy(this.#transform, -direction[0] * ARROW_PAN_PX, direction[1] * ARROW_PAN_PX);
        this.#requestRedraw();
        return;
      }
      if (this.#refusedMove()) return;
      const step = niceStep((event.shiftKey ? FINE_STEP_PX : ARROW_STEP_PX) / this.#transform.scale);
      const [x, y] = state.curve.points[selected] as Vec2;
      const moved: Vec2 = [roundToStepDecimals(x + direction[0] * step, step), roundToStepDecimals(y + direction[1] * step, step)];
      const coalesce = this.#keyboardMove ?? `canvas-keys-${++this.#gestureCount}`;
      this.#keyboardMove = coalesce;
      store.update((current) => movePoint(current, selected, moved), { coalesce });
      return;
    }
    const selectionStep = SELECTION_STEPS[event.key];
    if (selectionStep !== undefined) {
      event.preventDefault();
      this.#select(steppedSelection(selected, state.curve.points.length, selectionStep));
      return;
    }
    switch (event.key) {
      case 's':
      case 'S':
        if (this.#context.playAudioTrace.run()) event.preventDefault();
        return;
      case 'Home':
      case 'End':
        if (state.curve.points.length === 0) return;
        event.preventDefault();
        this.#select(event.key === 'Home' ? 0 : state.curve.points.length - 1);
        return;
      case 'Delete':
      case 'Backspace':
        if (selected === null) return;
        event.preventDefault();
        if (this.#refusedPointCount()) return;
        store.update((current) => deletePoint(current, selected));
        return;
      case 'Escape':
        if (selected === null) return;
        event.preventDefault();
        this.#select(null);
        return;
      case '+':
      case '=':
        event.preventDefault();
        this.#zoomCentre(KEY_ZOOM_FACTOR);
        return;
      case '-':
        event.preventDefault();
        this.#zoomCentre(1 / KEY_ZOOM_FACTOR);
        return;
      case '0':
        event.preventDefault();
        this.fit();
        return;
    }
  };

  /** Releasing an arrow key ends its undo step: holding an arrow down is one edit. */
  readonly #onKeyUp = (event: KeyboardEvent): void => {
    if (ARROW_DIRECTIONS[event.key] !== undefined && this.#keyboardMove !== null) this.#endKeyboardMove();
  };

  readonly #onBlur = (): void => {
    if (this.#keyboardMove !== null) this.#endKeyboardMove();
  };

  #endKeyboardMove(): void {
    this.#keyboardMove = null;
    this.#context.store.endGesture();
  }
}

function button(text: string, label: string, onClick: () => void): HTMLButtonElement {
  const created = element('button', 'sl-canvas-tool', text);
  created.type = 'button';
  created.title = label;
  created.setAttribute('aria-label', label);
  created.addEventListener('click', onClick);
  return created;
}

/**
 * `ctx` as the overlay layers get it, noting whether one used it (anything but reading its
 * canvas): a layer whose overlay is off returns before it touches the context, so an unused
 * context means that no overlay is on the picture.
 */
function watchedContext(ctx: CanvasRenderingContext2D): { readonly ctx: CanvasRenderingContext2D; used: boolean } {
  const methods = new Map<PropertyKey, unknown>();
  const watched = {
    used: false,
    ctx: new Proxy(ctx, {
      get(target, key) {
        if (key !== 'canvas') watched.used = true;
        const value: unknown = Reflect.get(target, key, target);
        if (typeof value !== 'function') return value;
        let bound = methods.get(key);
        if (bound === undefined) {
          bound = value.bind(target);
          methods.set(key, bound);
        }
        return bound;
      },
      set(target, key, value) {
        watched.used = true;
        return Reflect.set(target, key, value, target);
      },
    }),
  };
  return watched;
}
