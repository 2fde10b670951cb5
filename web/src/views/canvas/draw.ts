/**
 * Drawing one frame on the canvas, in CSS pixels: grid and axes, the selected and hovered
 * interval, the curve as each interval's exact cubic Bézier (Solution.bezier), the teaching
 * overlays, the tangent handles, the clamped end-slope handles and the control points with their
 * marks (selected, hovered, named by an error).
 *
 * For large n the detail follows what is visible: control points, tangents and labels are drawn
 * only while few enough of them are on screen to tell apart, and intervals that span less than a
 * pixel are drawn as straight lines; the marks of the selection, the hover and an error are
 * always drawn.
 *
 * What a drag does not change is drawn once and copied: the grid layer with its numbers (until the
 * view moves) and the control points' dot (a sprite; many small antialiased circles in one path
 * cost far more to rasterize than as many small copies). Tangents are hairlines, which rasterize
 * several times faster than wider strokes. (All measured in headless Chromium.)
 *
 * On screen (SceneRenderer.redraw) the canvas keeps what it drew: a frame redraws only the box
 * around what moved, clipped to it, and everything inside that box in full and in order, so the
 * picture there is the one a whole redraw gives. What moved is what the frame's intervals,
 * points, tangent handles and end-slope handles moved by more than a tolerance (in CSS pixels)
 * from where they were last drawn: 0 (exact) but during a drag, where it is DRAG_TOLERANCE_PX, so
 * that the far intervals of a C2 spline, whose change decays by about 0.27 per knot, are not
 * redrawn for a hundredth of a pixel; the frame after the drop redraws exactly. Anything else that
 * the picture shows changed (the view, the size, the colours, the hover, the selection, the
 * detail, a stale curve), or an overlay layer draws: the whole canvas is drawn.
 */

import { NUMBERS_PER_INTERVAL } from '../../core/layout';
import type { Vec2 } from '../../core/types';
import { formatNumber } from '../../ui/format';
import { pointLabel } from '../../ui/names';
import type { Palette } from '../../ui/palette';
import { type EndSlopeHandles, forEachTangentHandle } from '../../ui/scene';
import { niceStep, type ViewTransform } from '../../ui/view-transform';
import type { Frame, Target } from '../../view/frame';

/** Grid lines about this many CSS pixels apart (then rounded to a nice world step). */
const GRID_SPACING_PX = 80;
/** At most this many control points on screen are drawn one by one (else only their marks). */
export const POINT_DETAIL_LIMIT = 1500;
/** At most this many visible knots get tangent handles. */
export const TANGENT_DETAIL_LIMIT = 400;
/** At most this many visible points get labels P_i. */
const LABEL_LIMIT = 40;
/** Intervals whose control points are all within this many pixels of their chord are straight lines. */
const FLAT_TOLERANCE_PX = 0.35;
/** Things this far outside the canvas (pixels) may still reach into it (stroke widths, markers). */
const CULL_MARGIN_PX = 16;

export const POINT_RADIUS_PX = 4.5;
const POINT_OUTLINE_PX = 1.5;
const TANGENT_WIDTH_PX = 1;
const SELECTED_RING_PX = 9;
const HOVER_RING_PX = 8;
const ERROR_RING_PX = 11;
/** Half the side of the square at each tangent handle's tip. */
const HANDLE_TIP_PX = 2.5;
const END_HANDLE_PX = 6.5;
const CURVE_WIDTH_PX = 2.25;
const HIGHLIGHT_WIDTH_PX = 9;
const HOVER_HIGHLIGHT_WIDTH_PX = 7;
const HIGHLIGHT_ALPHA = 0.45;
/** The last valid curve, drawn while the state has an error: dashed and faded. */
const STALE_DASH: readonly number[] = [7, 5];
const STALE_ALPHA = 0.6;
const LABEL_FONT = '12px system-ui, sans-serif';
const AXIS_FONT = '11px system-ui, sans-serif';
const LABEL_OFFSET_PX = 8;
/**
 * How far beyond its geometry each thing may paint (stroke half-widths, rings, tips, antialiasing),
 * in CSS pixels: the box around what moved, and the culling of what is redrawn inside it.
 */
const CURVE_REACH_PX = HIGHLIGHT_WIDTH_PX / 2 + 2;
const POINT_REACH_PX = ERROR_RING_PX + 3;
const HANDLE_REACH_PX = HANDLE_TIP_PX + 2;
const END_HANDLE_REACH_PX = END_HANDLE_PX + 3;
/** A label's box beside its point (the text starts LABEL_OFFSET_PX right of it; "P₉₉₉₉" is about 35 px wide). */
const LABEL_BOX = { left: 2, right: LABEL_OFFSET_PX + 60, above: 28, below: 2 } as const;
/** What a dragged frame may leave up to this far (CSS pixels) from where a whole redraw would put it. */
export const DRAG_TOLERANCE_PX = 0.25;

/** Everything a frame's drawing needs besides the frame and the transform. */
export interface SceneOptions {
  readonly width: number;
  readonly height: number;
  /** Device pixels per CSS pixel of the canvas's backing store. */
  readonly pixelRatio: number;
  readonly palette: Palette;
  readonly endSlopes: EndSlopeHandles | null;
  /** Draws the teaching overlays, after the curve and before the handles and points; returns whether any of them drew. */
  readonly drawLayers: () => boolean;
}

/** A box in the canvas's CSS pixels. */
interface Box {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

/** What the canvas shows as last drawn on it, for the next frame's redraw of what moved. */
interface DrawnScene {
  readonly transform: ViewTransform;
  readonly width: number;
  readonly height: number;
  readonly pixelRatio: number;
  readonly palette: Palette;
  readonly hover: Target | null;
  readonly selectedPoint: number | null;
  readonly selectedInterval: number | null;
  readonly closed: boolean;
  readonly detail: Detail;
  /** Whether an overlay layer drew: then every frame draws the whole canvas. */
  readonly layersDrew: boolean;
  /** In world coordinates, as drawn: each interval's Bézier, each point, each knot's tangent handle (before, point, after), the end-slope handles. */
  readonly bezier: Float64Array;
  readonly points: Float64Array;
  readonly handles: Float64Array;
  readonly endSlopes: Float64Array | null;
}

/** What is drawn at the density on screen (see the limits above). */
interface Detail {
  readonly tangents: boolean;
  readonly points: boolean;
  readonly labels: boolean;
}

/**
 * Draws frames on one canvas, keeping between them the grid layer (for the last transform, size
 * and palette) and the control points' dot sprite (for the last palette and pixel ratio). One per
 * canvas view; nothing is shared between views.
 */
export class SceneRenderer {
  #pointSprite: Sprite | null = null;
  #grid: {
    readonly canvas: HTMLCanvasElement;
    readonly transform: ViewTransform;
    readonly width: number;
    readonly height: number;
    readonly pixelRatio: number;
    readonly palette: Palette;
  } | null = null;
  /** What the on-screen canvas shows (redraw), or null when it must be drawn whole. */
  #drawn: DrawnScene | null = null;

  /** Draws `frame` whole in a canvas of options.width × options.height CSS pixels (ctx scaled by the pixel ratio): a picture of its own (an export). */
  draw(ctx: CanvasRenderingContext2D, frame: Frame, transform: ViewTransform, options: SceneOptions): void {
    this.#drawScene(ctx, frame, transform, options, detailOf(frame, transform, options), null);
  }

  /**
   * Brings the on-screen canvas `ctx` (which shows what this renderer last drew on it, unless
   * invalidated) to `frame`: redraws the box around what moved by more than `tolerancePx`, or the
   * whole canvas (see the module comment).
   */
  redraw(ctx: CanvasRenderingContext2D, frame: Frame, transform: ViewTransform, options: SceneOptions, tolerancePx: number): void {
    const detail = detailOf(frame, transform, options);
    const drawn = this.#drawn;
    if (drawn !== null && showsTheSame(drawn, frame, transform, options, detail)) {
      const moved = movedBox(drawn, frame, transform, options, tolerancePx);
      if (!this.#drawInside(ctx, frame, transform, options, detail, moved)) return;
    }
    const layersDrew = this.#drawScene(ctx, frame, transform, options, detail, null);
    this.#drawn = frame.stale ? null : sceneOf(frame, transform, options, detail, layersDrew, drawn);
  }

  /** Forgets what the on-screen canvas shows (its backing store was reset): the next redraw draws it whole. */
  invalidate(): void {
    this.#drawn = null;
  }

  /**
   * Redraws the device pixels of `box` (none: an empty clip, in which the overlay layers are still
   * asked whether they draw), clipped to them. Returns true when an overlay layer drew, so that
   * the whole canvas must be drawn instead.
   */
  #drawInside(
    ctx: CanvasRenderingContext2D,
    frame: Frame,
    transform: ViewTransform,
    options: SceneOptions,
    detail: Detail,
    box: Box | null,
  ): boolean {
    const { pixelRatio, width, height } = options;
    const left = box === null ? 0 : Math.max(0, Math.floor(box.minX * pixelRatio));
    const top = box === null ? 0 : Math.max(0, Math.floor(box.minY * pixelRatio));
    const right = box === null ? 0 : Math.min(Math.round(width * pixelRatio), Math.ceil(box.maxX * pixelRatio));
    const bottom = box === null ? 0 : Math.min(Math.round(height * pixelRatio), Math.ceil(box.maxY * pixelRatio));
    const inside = right > left && bottom > top;
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.beginPath();
    ctx.rect(left, top, inside ? right - left : 0, inside ? bottom - top : 0);
    ctx.clip();
    ctx.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
    const cull: Box = { minX: left / pixelRatio, minY: top / pixelRatio, maxX: right / pixelRatio, maxY: bottom / pixelRatio };
    const layersDrew = inside ? this.#drawScene(ctx, frame, transform, options, detail, cull) : options.drawLayers();
    ctx.restore();
    return layersDrew;
  }

  /**
   * Draws the frame's scene; with `cull`, only what reaches into that box (the caller clips to
   * it). Returns whether an overlay layer drew.
   */
  #drawScene(
    ctx: CanvasRenderingContext2D,
    frame: Frame,
    transform: ViewTransform,
    options: SceneOptions,
    detail: Detail,
    cull: Box | null,
  ): boolean {
    const { width, height, palette, pixelRatio } = options;
    this.#drawGridLayer(ctx, transform, options, cull);

    const { solution, state, error } = frame;
    const selectedInterval = frame.stale ? null : state.view.selectedInterval;
    const hoveredInterval = frame.stale || frame.hover?.kind !== 'interval' ? null : frame.hover.index;
    if (hoveredInterval !== null && hoveredInterval !== selectedInterval) {
      strokeInterval(ctx, solution.bezier, hoveredInterval, transform, palette.hover, HOVER_HIGHLIGHT_WIDTH_PX);
    }
    if (selectedInterval !== null) strokeInterval(ctx, solution.bezier, selectedInterval, transform, palette.selection, HIGHLIGHT_WIDTH_PX);

    ctx.save();
    if (frame.stale) {
      ctx.setLineDash(STALE_DASH);
      ctx.globalAlpha = STALE_ALPHA;
    }
    strokeCurve(ctx, solution.bezier, transform, width, height, palette.curve, cull);
    ctx.restore();

    const layersDrew = options.drawLayers();

    if (!frame.stale && detail.tangents) drawTangents(ctx, frame, transform, width, height, palette.tangent, cull);
    if (options.endSlopes !== null) drawEndSlopeHandles(ctx, options.endSlopes, transform, palette);
    if (detail.points) drawPoints(ctx, state.curve.points, transform, width, height, this.#pointSpriteFor(palette, pixelRatio), cull);
    drawMarks(ctx, frame.hover, state.view.selectedPoint, error?.points ?? [], state.curve.points, transform, palette);
    if (detail.labels) drawLabels(ctx, state.curve.points, transform, width, height, palette, cull);
    return layersDrew;
  }

  /**
   * Copies the grid layer (background, grid, axes and their numbers), drawing it first when the
   * view, the size or the palette changed: during a drag it is one copy instead of dozens of
   * lines and texts. With `cull`, only that box's device pixels are copied.
   */
  #drawGridLayer(ctx: CanvasRenderingContext2D, transform: ViewTransform, options: SceneOptions, cull: Box | null): void {
    const { width, height, pixelRatio, palette } = options;
    let layer = this.#grid;
    const current =
      layer?.transform === transform &&
      layer.width === width &&
      layer.height === height &&
      layer.pixelRatio === pixelRatio &&
      layer.palette === palette;
    if (!current || layer === null) {
      const canvas = layer?.canvas ?? document.createElement('canvas');
      canvas.width = Math.round(width * pixelRatio);
      canvas.height = Math.round(height * pixelRatio);
      const gridCtx = canvas.getContext('2d');
      if (gridCtx === null) return;
      // The background over every device pixel (a backing store a fraction of a CSS pixel taller
      // than width × height would keep an edge row half painted, showing what was drawn before).
      gridCtx.fillStyle = palette.background;
      gridCtx.fillRect(0, 0, canvas.width, canvas.height);
      gridCtx.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
      drawGrid(gridCtx, transform, width, height, palette);
      layer = { canvas, transform, width, height, pixelRatio, palette };
      this.#grid = layer;
    }
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (cull === null) {
      ctx.drawImage(layer.canvas, 0, 0);
    } else {
      const [x, y] = [cull.minX * pixelRatio, cull.minY * pixelRatio];
      const [w, h] = [(cull.maxX - cull.minX) * pixelRatio, (cull.maxY - cull.minY) * pixelRatio];
      ctx.drawImage(layer.canvas, x, y, w, h, x, y, w, h);
    }
    ctx.restore();
  }

  #pointSpriteFor(palette: Palette, pixelRatio: number): Sprite {
    const cached = this.#pointSprite;
    if (cached !== null && cached.palette === palette && cached.pixelRatio === pixelRatio) return cached;
    this.#pointSprite = makeSprite(POINT_RADIUS_PX, palette, pixelRatio);
    return this.#pointSprite;
  }
}

/** What `frame` shows at its density on screen. */
function detailOf(frame: Frame, transform: ViewTransform, options: SceneOptions): Detail {
  const visible = visiblePointCount(frame.state.curve.points, transform, options.width, options.height);
  return { tangents: visible <= TANGENT_DETAIL_LIMIT, points: visible <= POINT_DETAIL_LIMIT, labels: visible <= LABEL_LIMIT };
}

/**
 * Whether the canvas as `drawn` differs from `frame` only where things moved: the same view,
 * size, colours, hover, selection, detail and numbers of things, a current curve, no overlay drawn.
 * (The hover is a new object only when it changes: app/mount.ts.)
 */
function showsTheSame(drawn: DrawnScene, frame: Frame, transform: ViewTransform, options: SceneOptions, detail: Detail): boolean {
  const { view, curve } = frame.state;
  return (
    !frame.stale &&
    !drawn.layersDrew &&
    drawn.transform === transform &&
    drawn.width === options.width &&
    drawn.height === options.height &&
    drawn.pixelRatio === options.pixelRatio &&
    drawn.palette === options.palette &&
    drawn.hover === frame.hover &&
    drawn.selectedPoint === view.selectedPoint &&
    drawn.selectedInterval === view.selectedInterval &&
    drawn.closed === curve.closed &&
    drawn.detail.tangents === detail.tangents &&
    drawn.detail.points === detail.points &&
    drawn.detail.labels === detail.labels &&
    drawn.bezier.length === frame.solution.bezier.length &&
    drawn.points.length === 2 * curve.points.length &&
    (drawn.endSlopes === null) === (options.endSlopes === null)
  );
}

/** The scene `frame` draws, as DrawnScene keeps it (reusing `previous`'s arrays where they fit). */
function sceneOf(
  frame: Frame,
  transform: ViewTransform,
  options: SceneOptions,
  detail: Detail,
  layersDrew: boolean,
  previous: DrawnScene | null,
): DrawnScene {
  const { solution, state } = frame;
  const points = state.curve.points;
  const pointNumbers = reuse(previous?.points, 2 * points.length);
  points.forEach(([x, y], k) => {
    pointNumbers[2 * k] = x;
    pointNumbers[2 * k + 1] = y;
  });
  const handles = reuse(previous?.handles, detail.tangents ? 6 * solution.pointCount : 0);
  if (detail.tangents) {
    let k = 0;
    forEachTangentHandle(solution, state.curve.closed, (...handle) => {
      handles.set(handle, 6 * k++);
    });
  }
  const bezier = reuse(previous?.bezier, solution.bezier.length);
  bezier.set(solution.bezier);
  return {
    transform,
    width: options.width,
    height: options.height,
    pixelRatio: options.pixelRatio,
    palette: options.palette,
    hover: frame.hover,
    selectedPoint: state.view.selectedPoint,
    selectedInterval: state.view.selectedInterval,
    closed: state.curve.closed,
    detail,
    layersDrew,
    bezier,
    points: pointNumbers,
    handles,
    endSlopes: options.endSlopes === null ? null : endSlopeNumbers(options.endSlopes),
  };
}

function reuse(array: Float64Array | undefined, length: number): Float64Array {
  return array !== undefined && array.length === length ? array : new Float64Array(length);
}

/** The end-slope handles' anchors and tips, [x, y] each. */
function endSlopeNumbers(handles: EndSlopeHandles): Float64Array {
  return Float64Array.from([...handles.anchors[0], ...handles.tips[0], ...handles.anchors[1], ...handles.tips[1]]);
}

/**
 * The box (CSS pixels) around everything of `frame` that moved more than `tolerancePx` from where
 * `drawn` has it, where it was and where it is, with what it paints around it; null when nothing
 * did. What moved is then kept in `drawn` as drawn where it is now.
 */
function movedBox(drawn: DrawnScene, frame: Frame, transform: ViewTransform, options: SceneOptions, tolerancePx: number): Box | null {
  const limit = tolerancePx / transform.scale;
  const box: Box = {
    minX: Number.POSITIVE_INFINITY,
    minY: Number.POSITIVE_INFINITY,
    maxX: Number.NEGATIVE_INFINITY,
    maxY: Number.NEGATIVE_INFINITY,
  };
  /** Adds the screen box [minX, maxX] × [minY, maxY] grown by `reach` and the tolerance. */
  const addBox = (minX: number, minY: number, maxX: number, maxY: number, reach: number): void => {
    if (![minX, minY, maxX, maxY].every(Number.isFinite)) return;
    box.minX = Math.min(box.minX, minX - reach - tolerancePx);
    box.maxX = Math.max(box.maxX, maxX + reach + tolerancePx);
    box.minY = Math.min(box.minY, minY - reach - tolerancePx);
    box.maxY = Math.max(box.maxY, maxY + reach + tolerancePx);
  };
  /** Adds the world points numbers[offset, offset + count) (x, y pairs), each grown by `reach`. */
  const add = (numbers: ArrayLike<number>, offset: number, count: number, reach: number): void => {
    for (let k = offset; k < offset + count; k += 2) {
      const [sx, sy] = transform.toScreen(numbers[k] as number, numbers[k + 1] as number);
      addBox(sx, sy, sx, sy, reach);
    }
  };
  /**
   * Whether numbers[from, from + count) moved from kept[at, at + count) (x, y pairs): if so, adds
   * both places, grown by `reach`, and keeps the new one as drawn.
   */
  const compare = (numbers: ArrayLike<number>, from: number, kept: Float64Array, at: number, count: number, reach: number): boolean => {
    let k = 0;
    while (k < count && Math.abs((numbers[from + k] as number) - (kept[at + k] as number)) <= limit) k++;
    if (k === count) return false;
    add(kept, at, count, reach);
    add(numbers, from, count, reach);
    for (let j = 0; j < count; j++) kept[at + j] = numbers[from + j] as number;
    return true;
  };
  /** The label beside a point at (sx, sy) on screen. */
  const addLabel = (sx: number, sy: number): void =>
    addBox(sx + LABEL_BOX.left, sy - LABEL_BOX.above, sx + LABEL_BOX.right, sy + LABEL_BOX.below, 0);

  const bezier = frame.solution.bezier;
  const keptBezier = drawn.bezier;
  for (let o = 0; o < bezier.length; o += NUMBERS_PER_INTERVAL) {
    // The common case inline: an interval that did not move (10,000 of them at every frame).
    let k = 0;
    while (k < NUMBERS_PER_INTERVAL && Math.abs((bezier[o + k] as number) - (keptBezier[o + k] as number)) <= limit) k++;
    if (k < NUMBERS_PER_INTERVAL) compare(bezier, o, keptBezier, o, NUMBERS_PER_INTERVAL, CURVE_REACH_PX);
  }

  const points = frame.state.curve.points;
  const point = new Float64Array(2);
  for (let k = 0; k < points.length; k++) {
    const [x, y] = points[k] as Vec2;
    const [keptX, keptY] = [drawn.points[2 * k] as number, drawn.points[2 * k + 1] as number];
    point[0] = x;
    point[1] = y;
    if (compare(point, 0, drawn.points, 2 * k, 2, POINT_REACH_PX) && drawn.detail.labels) {
      addLabel(...transform.toScreen(keptX, keptY));
      addLabel(...transform.toScreen(x, y));
    }
  }

  if (drawn.detail.tangents) {
    const handle = new Float64Array(6);
    let k = 0;
    forEachTangentHandle(frame.solution, frame.state.curve.closed, (...numbers) => {
      handle.set(numbers);
      compare(handle, 0, drawn.handles, 6 * k++, 6, HANDLE_REACH_PX);
    });
  }

  if (options.endSlopes !== null && drawn.endSlopes !== null) {
    compare(endSlopeNumbers(options.endSlopes), 0, drawn.endSlopes, 0, 8, END_HANDLE_REACH_PX);
  }
  return box.minX <= box.maxX ? box : null;
}

/** Whether the screen box [minX, maxX] × [minY, maxY] grown by `reach` meets `cull` (always, without one). */
function meets(cull: Box | null, minX: number, minY: number, maxX: number, maxY: number, reach: number): boolean {
  return (
    cull === null || (maxX + reach >= cull.minX && minX - reach <= cull.maxX && maxY + reach >= cull.minY && minY - reach <= cull.maxY)
  );
}

/** A dot drawn once at device resolution, copied centred on each position it marks. */
interface Sprite {
  readonly canvas: HTMLCanvasElement;
  /** Half its size in CSS pixels. */
  readonly half: number;
  readonly palette: Palette;
  readonly pixelRatio: number;
}

/** A control point's dot: a circle of `radius` CSS pixels, outlined in the background colour. */
function makeSprite(radius: number, palette: Palette, pixelRatio: number): Sprite {
  const half = Math.ceil(radius + POINT_OUTLINE_PX + 1);
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = Math.ceil(2 * half * pixelRatio);
  const ctx = canvas.getContext('2d');
  if (ctx !== null) {
    ctx.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
    ctx.beginPath();
    ctx.arc(half, half, radius, 0, 2 * Math.PI);
    ctx.lineWidth = POINT_OUTLINE_PX;
    ctx.strokeStyle = palette.background;
    ctx.stroke();
    ctx.fillStyle = palette.point;
    ctx.fill();
  }
  return { canvas, half, palette, pixelRatio };
}

/** Copies `sprite` centred on (sx, sy), snapped to the device pixel grid so that the copy is exact. */
function stamp(ctx: CanvasRenderingContext2D, sprite: Sprite, sx: number, sy: number): void {
  const ratio = sprite.pixelRatio;
  const size = sprite.canvas.width / ratio;
  ctx.drawImage(sprite.canvas, Math.round((sx - sprite.half) * ratio) / ratio, Math.round((sy - sprite.half) * ratio) / ratio, size, size);
}

/** Light grid lines at a nice world step, the axes, and their numbers. */
function drawGrid(ctx: CanvasRenderingContext2D, transform: ViewTransform, width: number, height: number, palette: Palette): void {
  const step = niceStep(GRID_SPACING_PX / transform.scale);
  const [left, top] = transform.toWorld(0, 0);
  const [right, bottom] = transform.toWorld(width, height);
  const columns = gridMultiples(left, right, step, lineLimit(width));
  const rows = gridMultiples(bottom, top, step, lineLimit(height));
  ctx.lineWidth = 1;
  ctx.strokeStyle = palette.grid;
  ctx.beginPath();
  for (const value of columns) {
    const x = Math.round(transform.toScreen(value, 0)[0]) + 0.5;
    ctx.moveTo(x, 0);
    ctx.lineTo(x, height);
  }
  for (const value of rows) {
    const y = Math.round(transform.toScreen(0, value)[1]) + 0.5;
    ctx.moveTo(0, y);
    ctx.lineTo(width, y);
  }
  ctx.stroke();

  const [originX, originY] = transform.toScreen(0, 0);
  ctx.strokeStyle = palette.axis;
  ctx.beginPath();
  if (originX >= 0 && originX <= width) {
    ctx.moveTo(Math.round(originX) + 0.5, 0);
    ctx.lineTo(Math.round(originX) + 0.5, height);
  }
  if (originY >= 0 && originY <= height) {
    ctx.moveTo(0, Math.round(originY) + 0.5);
    ctx.lineTo(width, Math.round(originY) + 0.5);
  }
  ctx.stroke();

  // Numbers along the axes, or along the edges when an axis is off screen.
  const labelY = Math.min(Math.max(originY, 0), height - 14) + 3;
  const labelX = Math.min(Math.max(originX, 0), width - 40) + 4;
  ctx.fillStyle = palette.label;
  ctx.font = AXIS_FONT;
  ctx.textBaseline = 'top';
  ctx.textAlign = 'left';
  // A number that would run past the right edge is left out rather than cut.
  for (const value of columns) {
    if (value === 0) continue;
    const text = formatNumber(value);
    const x = transform.toScreen(value, 0)[0] + 3;
    if (x + ctx.measureText(text).width <= width) ctx.fillText(text, x, labelY);
  }
  for (const value of rows) {
    if (value !== 0) ctx.fillText(formatNumber(value), labelX, transform.toScreen(0, value)[1] + 2);
  }
}

/**
 * The most grid lines across `pixels`: a nice step is at least half of GRID_SPACING_PX on screen,
 * so this bounds every loop over the screen by the pixels it draws, whatever the numbers.
 */
function lineLimit(pixels: number): number {
  return Math.ceil((2 * pixels) / GRID_SPACING_PX) + 2;
}

/**
 * The distinct multiples k·step in [from, to], at most `limit` of them. Counting k itself would
 * never end once k passes 2^53 (where k + 1 = k), or step is below the spacing of the doubles there;
 * stepping an index bounded by `limit` always ends, and equal values are kept once.
 */
export function gridMultiples(from: number, to: number, step: number, limit: number): number[] {
  const first = Math.ceil(from / step);
  const values: number[] = [];
  for (let index = 0; index < limit; index += 1) {
    const value = (first + index) * step;
    if (!(value <= to)) break;
    if (value !== values[values.length - 1]) values.push(value);
  }
  return values;
}

/**
 * The whole curve as one path: each interval's Bézier, straight when flat within a fraction of a
 * pixel; with `cull`, only the intervals that reach into that box. (Exported for `npm run bench:ui`, which times it alone beside d3-shape's curveNatural.)
 */
export function strokeCurve(
  ctx: CanvasRenderingContext2D,
  bezier: Float64Array,
  transform: ViewTransform,
  width: number,
  height: number,
  colour: string,
  cull: Box | null = null,
): void {
  const { scale, offsetX, offsetY } = transform;
  const intervals = Math.floor(bezier.length / NUMBERS_PER_INTERVAL);
  ctx.beginPath();
  let penDown = false;
  for (let i = 0; i < intervals; i++) {
    const o = i * NUMBERS_PER_INTERVAL;
    const x0 = (bezier[o] as number) * scale + offsetX;
    const y0 = offsetY - (bezier[o + 1] as number) * scale;
    const x1 = (bezier[o + 2] as number) * scale + offsetX;
    const y1 = offsetY - (bezier[o + 3] as number) * scale;
    const x2 = (bezier[o + 4] as number) * scale + offsetX;
    const y2 = offsetY - (bezier[o + 5] as number) * scale;
    const x3 = (bezier[o + 6] as number) * scale + offsetX;
    const y3 = offsetY - (bezier[o + 7] as number) * scale;
    const minX = Math.min(x0, x1, x2, x3);
    const maxX = Math.max(x0, x1, x2, x3);
    const minY = Math.min(y0, y1, y2, y3);
    const maxY = Math.max(y0, y1, y2, y3);
    const outside = maxX < -CULL_MARGIN_PX || minX > width + CULL_MARGIN_PX || maxY < -CULL_MARGIN_PX || minY > height + CULL_MARGIN_PX;
    if (outside || !meets(cull, minX, minY, maxX, maxY, CURVE_REACH_PX)) {
      penDown = false;
      continue;
    }
    if (!penDown) {
      ctx.moveTo(x0, y0);
      penDown = true;
    }
    if (isFlat(x0, y0, x1, y1, x2, y2, x3, y3)) ctx.lineTo(x3, y3);
    else ctx.bezierCurveTo(x1, y1, x2, y2, x3, y3);
  }
  ctx.lineWidth = CURVE_WIDTH_PX;
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  ctx.strokeStyle = colour;
  ctx.stroke();
}

/**
 * True when both inner control points are within FLAT_TOLERANCE_PX of the chord B0B3 (and
 * between its ends), so that the Bézier, which lies in their convex hull, is a line to the eye.
 */
function isFlat(x0: number, y0: number, x1: number, y1: number, x2: number, y2: number, x3: number, y3: number): boolean {
  const dx = x3 - x0;
  const dy = y3 - y0;
  const lengthSquared = dx * dx + dy * dy;
  if (lengthSquared === 0) return Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0), Math.abs(x2 - x0), Math.abs(y2 - y0)) <= FLAT_TOLERANCE_PX;
  const tolerance = FLAT_TOLERANCE_PX * FLAT_TOLERANCE_PX * lengthSquared;
  const cross1 = (x1 - x0) * dy - (y1 - y0) * dx;
  const cross2 = (x2 - x0) * dy - (y2 - y0) * dx;
  if (cross1 * cross1 > tolerance || cross2 * cross2 > tolerance) return false;
  const along1 = (x1 - x0) * dx + (y1 - y0) * dy;
  const along2 = (x2 - x0) * dx + (y2 - y0) * dy;
  return along1 >= 0 && along1 <= lengthSquared && along2 >= 0 && along2 <= lengthSquared;
}

/** One interval's Bézier stroked wide and translucent: the selected or hovered interval. */
function strokeInterval(
  ctx: CanvasRenderingContext2D,
  bezier: Float64Array,
  interval: number,
  transform: ViewTransform,
  colour: string,
  lineWidth: number,
): void {
  const o = interval * NUMBERS_PER_INTERVAL;
  if (o + NUMBERS_PER_INTERVAL > bezier.length || interval < 0) return;
  const screen = (k: number) => transform.toScreen(bezier[o + k] as number, bezier[o + k + 1] as number);
  const [x0, y0] = screen(0);
  ctx.save();
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.bezierCurveTo(...screen(2), ...screen(4), ...screen(6));
  ctx.globalAlpha = HIGHLIGHT_ALPHA;
  ctx.lineWidth = lineWidth;
  ctx.lineCap = 'round';
  ctx.strokeStyle = colour;
  ctx.stroke();
  ctx.restore();
}

/** The number of control points inside the canvas (with the cull margin). */
function visiblePointCount(points: readonly Vec2[], transform: ViewTransform, width: number, height: number): number {
  const [left, top] = transform.toWorld(-CULL_MARGIN_PX, -CULL_MARGIN_PX);
  const [right, bottom] = transform.toWorld(width + CULL_MARGIN_PX, height + CULL_MARGIN_PX);
  let count = 0;
  for (const [x, y] of points) if (x >= left && x <= right && y >= bottom && y <= top) count++;
  return count;
}

function onScreen(sx: number, sy: number, width: number, height: number): boolean {
  return sx >= -CULL_MARGIN_PX && sx <= width + CULL_MARGIN_PX && sy >= -CULL_MARGIN_PX && sy <= height + CULL_MARGIN_PX;
}

/**
 * At each visible knot, the segments from its two Bézier handles to the point (see
 * forEachTangentHandle): one straight segment where the knot has one slope, a corner where its
 * incoming and outgoing slopes differ (Kochanek–Bartels with continuity ≠ 0), with small squares at the tips. One CSS pixel wide: hairlines rasterize several times faster
 * than wider strokes, which matters with many knots.
 */
function drawTangents(
  ctx: CanvasRenderingContext2D,
  frame: Frame,
  transform: ViewTransform,
  width: number,
  height: number,
  colour: string,
  cull: Box | null,
): void {
  const { scale, offsetX, offsetY } = transform;
  const tips: number[] = [];
  ctx.beginPath();
  forEachTangentHandle(frame.solution, frame.state.curve.closed, (px, py, beforeX, beforeY, afterX, afterY) => {
    const sx = px * scale + offsetX;
    const sy = offsetY - py * scale;
    if (!onScreen(sx, sy, width, height)) return;
    const bx = beforeX * scale + offsetX;
    const by = offsetY - beforeY * scale;
    const ax = afterX * scale + offsetX;
    const ay = offsetY - afterY * scale;
    if (!meets(cull, Math.min(bx, sx, ax), Math.min(by, sy, ay), Math.max(bx, sx, ax), Math.max(by, sy, ay), HANDLE_REACH_PX)) return;
    ctx.moveTo(bx, by);
    ctx.lineTo(sx, sy);
    ctx.lineTo(ax, ay);
    tips.push(bx, by, ax, ay);
  });
  ctx.lineWidth = TANGENT_WIDTH_PX;
  ctx.strokeStyle = colour;
  ctx.stroke();
  ctx.fillStyle = colour;
  for (let k = 0; k < tips.length; k += 2) {
    ctx.fillRect((tips[k] as number) - HANDLE_TIP_PX, (tips[k + 1] as number) - HANDLE_TIP_PX, 2 * HANDLE_TIP_PX, 2 * HANDLE_TIP_PX);
  }
}

/** The clamped end slopes: an arrow from each end point to its draggable diamond tip. */
function drawEndSlopeHandles(ctx: CanvasRenderingContext2D, handles: EndSlopeHandles, transform: ViewTransform, palette: Palette): void {
  for (const end of [0, 1] as const) {
    const [ax, ay] = transform.toScreen(...handles.anchors[end]);
    const [tx, ty] = transform.toScreen(...handles.tips[end]);
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(tx, ty);
    ctx.lineWidth = 2.5;
    ctx.strokeStyle = palette.tangent;
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(tx, ty - END_HANDLE_PX);
    ctx.lineTo(tx + END_HANDLE_PX, ty);
    ctx.lineTo(tx, ty + END_HANDLE_PX);
    ctx.lineTo(tx - END_HANDLE_PX, ty);
    ctx.closePath();
    ctx.fillStyle = palette.tangent;
    ctx.fill();
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = palette.background;
    ctx.stroke();
  }
}

/** Every visible control point as a dot with a ring of the background colour. */
function drawPoints(
  ctx: CanvasRenderingContext2D,
  points: readonly Vec2[],
  transform: ViewTransform,
  width: number,
  height: number,
  dot: Sprite,
  cull: Box | null,
): void {
  const { scale, offsetX, offsetY } = transform;
  for (const [x, y] of points) {
    const sx = x * scale + offsetX;
    const sy = offsetY - y * scale;
    if (onScreen(sx, sy, width, height) && meets(cull, sx, sy, sx, sy, POINT_REACH_PX)) stamp(ctx, dot, sx, sy);
  }
}

/**
 * The marks drawn at any density: points named by the error (a thick ring and a cross), the
 * hovered point (a ring) and the selected point (a thicker ring around a filled dot).
 */
function drawMarks(
  ctx: CanvasRenderingContext2D,
  hover: Target | null,
  selected: number | null,
  errorPoints: readonly number[],
  points: readonly Vec2[],
  transform: ViewTransform,
  palette: Palette,
): void {
  for (const index of errorPoints) {
    const point = points[index];
    if (point === undefined) continue;
    const [sx, sy] = transform.toScreen(...point);
    ring(ctx, sx, sy, ERROR_RING_PX, palette.error, 3);
    const arm = ERROR_RING_PX * Math.SQRT1_2;
    ctx.beginPath();
    ctx.moveTo(sx - arm, sy - arm);
    ctx.lineTo(sx + arm, sy + arm);
    ctx.moveTo(sx + arm, sy - arm);
    ctx.lineTo(sx - arm, sy + arm);
    ctx.lineWidth = 2;
    ctx.stroke();
  }
  const hovered = hover?.kind === 'point' ? points[hover.index] : undefined;
  if (hovered !== undefined && hover?.index !== selected) {
    const [sx, sy] = transform.toScreen(...hovered);
    ring(ctx, sx, sy, HOVER_RING_PX, palette.hover, 2.5);
  }
  const selectedPoint = selected === null ? undefined : points[selected];
  if (selectedPoint !== undefined) {
    const [sx, sy] = transform.toScreen(...selectedPoint);
    ctx.beginPath();
    ctx.arc(sx, sy, POINT_RADIUS_PX, 0, 2 * Math.PI);
    ctx.fillStyle = palette.point;
    ctx.fill();
    ring(ctx, sx, sy, SELECTED_RING_PX, palette.selection, 3.5);
  }
}

function ring(ctx: CanvasRenderingContext2D, x: number, y: number, radius: number, colour: string, lineWidth: number): void {
  ctx.beginPath();
  ctx.arc(x, y, radius, 0, 2 * Math.PI);
  ctx.lineWidth = lineWidth;
  ctx.strokeStyle = colour;
  ctx.stroke();
}

/** "P₀", "P₁", ... beside each visible point, on a halo of the background colour. */
function drawLabels(
  ctx: CanvasRenderingContext2D,
  points: readonly Vec2[],
  transform: ViewTransform,
  width: number,
  height: number,
  palette: Palette,
  cull: Box | null,
): void {
  ctx.font = LABEL_FONT;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  ctx.strokeStyle = palette.background;
  ctx.fillStyle = palette.point;
  points.forEach(([x, y], i) => {
    const [sx, sy] = transform.toScreen(x, y);
    if (
      !onScreen(sx, sy, width, height) ||
      !meets(cull, sx + LABEL_BOX.left, sy - LABEL_BOX.above, sx + LABEL_BOX.right, sy + LABEL_BOX.below, 0)
    )
      return;
    const label = pointLabel(i);
    ctx.strokeText(label, sx + LABEL_OFFSET_PX, sy - LABEL_OFFSET_PX / 2);
    ctx.fillText(label, sx + LABEL_OFFSET_PX, sy - LABEL_OFFSET_PX / 2);
  });
}
