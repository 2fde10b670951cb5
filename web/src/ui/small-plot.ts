/**
 * A small function plot on a canvas: polylines (each drawn separately, so a jump between two of
 * them stays visible), vertical marks (knots, ū) and dots, with the axis range labelled. Crisp at
 * any device pixel ratio.
 *
 * Drawing never forces a style or layout pass (views render right after other views changed the
 * DOM): the width comes from a ResizeObserver, and the colours, given as roles of the app's
 * palette, are read once and again only when the colour scheme changes. Everything of one colour
 * (and dash) goes into one path, stroked or filled once: separate subpaths stay separate lines,
 * at a fraction of the cost of one stroke per line.
 */
import { formatNumber } from './format';
import { type OverlayPalette, overlayPalette } from './palette';
import { niceStep, roundToStepDecimals } from './view-transform';

/** A colour of the app's palette (app/layout.css). */
export type PlotColor = keyof OverlayPalette;

export interface PlotSeries {
  /** Interleaved (x, y) pairs in plot coordinates. */
  readonly points: ArrayLike<number>;
  readonly color: PlotColor;
}

export interface PlotMark {
  readonly x: number;
  readonly color: PlotColor;
  readonly dashed: boolean;
}

export interface PlotDot {
  readonly x: number;
  readonly y: number;
  readonly color: PlotColor;
}

export interface PlotSpec {
  readonly xRange: readonly [number, number];
  /** The y range; the series' own range (niceRange, including 0) when absent. */
  readonly yRange?: readonly [number, number];
  readonly series: readonly PlotSeries[];
  readonly marks: readonly PlotMark[];
  readonly dots: readonly PlotDot[];
}

/** Height of a plot in CSS pixels. */
const PLOT_HEIGHT_PX = 96;
/** Inner margins: room for the axis labels on the left and below. */
const MARGIN = { left: 44, right: 8, top: 8, bottom: 16 } as const;
/** Extra room above and below the data, as a fraction of its range. */
const Y_MARGIN_FRACTION = 0.08;
/** A range narrower than this (relative to its magnitude) is widened so the plot is not a smear. */
const MIN_RELATIVE_RANGE = 1e-9;
const LINE_WIDTH_PX = 1.75;
const FRAME_WIDTH_PX = 1;
const DOT_RADIUS_PX = 3.5;
const MARK_DASH: readonly number[] = [3, 3];
const AXIS_FONT = '10px system-ui, sans-serif';
/** Significant digits of the axis labels. */
const AXIS_DIGITS = 3;
const DARK_SCHEME_QUERY = '(prefers-color-scheme: dark)';

export class SmallPlot {
  readonly canvas: HTMLCanvasElement;
  #spec: PlotSpec | null = null;
  /** The canvas's width in CSS pixels, as last observed (0 before the first layout). */
  #width = 0;
  #palette: OverlayPalette | null = null;
  readonly #resize: ResizeObserver;
  readonly #scheme: MediaQueryList;
  readonly #onSchemeChange = (): void => {
    this.#palette = null;
    this.#paint();
  };

  constructor(label: string) {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'sl-small-plot';
    this.canvas.style.blockSize = `${PLOT_HEIGHT_PX}px`;
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', label);
    this.#resize = new ResizeObserver((entries) => {
      const width = entries[entries.length - 1]?.contentRect.width ?? 0;
      if (width === this.#width) return;
      this.#width = width;
      this.#paint();
    });
    this.#resize.observe(this.canvas);
    this.#scheme = window.matchMedia(DARK_SCHEME_QUERY);
    this.#scheme.addEventListener('change', this.#onSchemeChange);
  }

  /** The palette the plot draws with (read once). */
  get palette(): OverlayPalette {
    this.#palette ??= overlayPalette(this.canvas);
    return this.#palette;
  }

  /** Draws `spec` now if the canvas has been laid out, else as soon as it is. */
  draw(spec: PlotSpec): void {
    this.#spec = spec;
    this.#paint();
  }

  destroy(): void {
    this.#resize.disconnect();
    this.#scheme.removeEventListener('change', this.#onSchemeChange);
  }

  #paint(): void {
    const spec = this.#spec;
    const width = this.#width;
    if (spec === null || width === 0) return;
    const ratio = window.devicePixelRatio || 1;
    const pixelWidth = Math.round(width * ratio);
    const pixelHeight = Math.round(PLOT_HEIGHT_PX * ratio);
    if (this.canvas.width !== pixelWidth) this.canvas.width = pixelWidth;
    if (this.canvas.height !== pixelHeight) this.canvas.height = pixelHeight;
    const ctx = this.canvas.getContext('2d');
    if (ctx === null) return;
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    drawPlot(ctx, spec, width, PLOT_HEIGHT_PX, this.palette);
  }
}

/** The y range of the series, always including 0 (so the zero line is seen), as niceRange makes it. */
function dataRange(spec: PlotSpec): readonly [number, number] {
  let low = 0;
  let high = 0;
  for (const series of spec.series) {
    for (let k = 1; k < series.points.length; k += 2) {
      const y = series.points[k] ?? 0;
      if (!Number.isFinite(y)) continue;
      low = Math.min(low, y);
      high = Math.max(high, y);
    }
  }
  return niceRange(low, high);
}

/** About this many steps of the nice step between the ends of a plot's y range. */
const NICE_STEPS = 4;

/**
 * The axis range of data from `low` to `high` (low ≤ 0 ≤ high): widened by Y_MARGIN_FRACTION of
 * the span on each side that is not at 0 (by 1 when the span is nothing), then out to multiples of
 * the nice step (1, 2 or 5 × 10^k) nearest a quarter of it, so that the labelled ends are round
 * numbers; a side at 0 stays at 0, so that a quantity never below 0 (the speed |P′|) gets no
 * negative label. All zero: [−1, 1].
 */
export function niceRange(low: number, high: number): readonly [number, number] {
  if (low === 0 && high === 0) return [-1, 1];
  const span = high - low;
  const smear = Math.max(Math.abs(low), Math.abs(high), 1) * MIN_RELATIVE_RANGE;
  const margin = span <= smear ? 1 : span * Y_MARGIN_FRACTION;
  const from = low === 0 ? 0 : low - margin;
  const to = high === 0 ? 0 : high + margin;
  const step = niceStep((to - from) / NICE_STEPS);
  return [roundToStepDecimals(Math.floor(from / step) * step, step), roundToStepDecimals(Math.ceil(to / step) * step, step)];
}

function drawPlot(ctx: CanvasRenderingContext2D, spec: PlotSpec, width: number, height: number, palette: OverlayPalette): void {
  ctx.clearRect(0, 0, width, height);
  const [x0, x1] = spec.xRange;
  const [y0, y1] = spec.yRange ?? dataRange(spec);
  const left = MARGIN.left;
  const right = width - MARGIN.right;
  const top = MARGIN.top;
  const bottom = height - MARGIN.bottom;
  const sx = (x: number): number => left + ((x - x0) / (x1 - x0 || 1)) * (right - left);
  const sy = (y: number): number => bottom - ((y - y0) / (y1 - y0 || 1)) * (bottom - top);

  ctx.lineWidth = FRAME_WIDTH_PX;
  ctx.strokeStyle = palette.axis;
  ctx.strokeRect(left, top, right - left, bottom - top);
  if (y0 < 0 && y1 > 0) {
    ctx.strokeStyle = palette.grid;
    ctx.beginPath();
    ctx.moveTo(left, sy(0));
    ctx.lineTo(right, sy(0));
    ctx.stroke();
  }
  ctx.fillStyle = palette.label;
  ctx.font = AXIS_FONT;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'top';
  ctx.fillText(formatNumber(y1, AXIS_DIGITS), left - 4, top);
  ctx.textBaseline = 'bottom';
  ctx.fillText(formatNumber(y0, AXIS_DIGITS), left - 4, bottom);
  ctx.textBaseline = 'top';
  ctx.textAlign = 'left';
  ctx.fillText(formatNumber(x0, AXIS_DIGITS), left, bottom + 2);
  ctx.textAlign = 'right';
  ctx.fillText(formatNumber(x1, AXIS_DIGITS), right, bottom + 2);

  ctx.save();
  ctx.beginPath();
  ctx.rect(left, top, right - left, bottom - top);
  ctx.clip();
  for (const color of colorsOf(spec.marks)) {
    for (const dashed of [false, true]) {
      if (!spec.marks.some((mark) => mark.color === color && mark.dashed === dashed)) continue;
      ctx.strokeStyle = palette[color];
      ctx.setLineDash(dashed ? MARK_DASH : []);
      ctx.beginPath();
      for (const mark of spec.marks) {
        if (mark.color !== color || mark.dashed !== dashed) continue;
        ctx.moveTo(sx(mark.x), top);
        ctx.lineTo(sx(mark.x), bottom);
      }
      ctx.stroke();
    }
  }
  ctx.setLineDash([]);
  ctx.lineWidth = LINE_WIDTH_PX;
  ctx.lineJoin = 'round';
  for (const color of colorsOf(spec.series)) {
    ctx.strokeStyle = palette[color];
    ctx.beginPath();
    for (const series of spec.series) {
      if (series.color !== color) continue;
      const points = series.points;
      for (let k = 0; k + 1 < points.length; k += 2) {
        const x = sx(points[k] ?? 0);
        const y = sy(points[k + 1] ?? 0);
        if (k === 0) ctx.moveTo(x, y);
        else ctx.lineTo(x, y);
      }
    }
    ctx.stroke();
  }
  for (const color of colorsOf(spec.dots)) {
    ctx.fillStyle = palette[color];
    ctx.beginPath();
    for (const dot of spec.dots) {
      if (dot.color !== color) continue;
      const x = sx(dot.x);
      const y = sy(dot.y);
      ctx.moveTo(x + DOT_RADIUS_PX, y);
      ctx.arc(x, y, DOT_RADIUS_PX, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
  ctx.restore();
}

/** The colours of `items`, each once, in the order they first appear. */
function colorsOf(items: readonly { readonly color: PlotColor }[]): PlotColor[] {
  const colors: PlotColor[] = [];
  for (const { color } of items) if (!colors.includes(color)) colors.push(color);
  return colors;
}
