/**
 * What the overlay layers share: their colours (the app's palette plus the compare colour), the
 * exact Bézier path of a curve's intervals, and the core's samples of a solution, computed once
 * per solution (a solution is immutable, so a WeakMap keyed by it never goes stale).
 */
import type { Samples, SplineCore } from '../core';
import type { Solution } from '../core/types';
import { readPalette, type Palette } from '../canvas/draw';
import type { ViewTransform } from '../canvas/layer';
import { BEZIER_STRIDE } from '../canvas/scene';

export interface OverlayPalette extends Palette {
  /** The second curve of "compare". */
  readonly compare: string;
}

const COMPARE_PROPERTY = '--sl-compare';
const COMPARE_FALLBACK = '#e69f00';

/** The overlay colours, read from the custom properties that apply to `element` (the canvas). */
export function overlayPalette(element: Element): OverlayPalette {
  const compare = getComputedStyle(element).getPropertyValue(COMPARE_PROPERTY).trim();
  return { ...readPalette(element), compare: compare === '' ? COMPARE_FALLBACK : compare };
}

/** Adds interval `interval` of `bezier` (B0..B3 per interval) to the current path. */
export function traceInterval(ctx: CanvasRenderingContext2D, bezier: Float64Array, interval: number, transform: ViewTransform, move: boolean): void {
  const o = interval * BEZIER_STRIDE;
  const at = (k: number): readonly [number, number] => transform.toScreen(bezier[o + 2 * k] ?? Number.NaN, bezier[o + 2 * k + 1] ?? Number.NaN);
  const [x0, y0] = at(0);
  const [x1, y1] = at(1);
  const [x2, y2] = at(2);
  const [x3, y3] = at(3);
  if (move) ctx.moveTo(x0, y0);
  ctx.bezierCurveTo(x1, y1, x2, y2, x3, y3);
}

/** Adds the whole curve of `solution` to the current path, one continuous stroke. */
export function traceCurve(ctx: CanvasRenderingContext2D, solution: Solution, transform: ViewTransform): void {
  for (let interval = 0; interval < solution.intervalCount; interval += 1) traceInterval(ctx, solution.bezier, interval, transform, interval === 0);
}

/** About this many samples of a curve in all, however many intervals it has. */
const TOTAL_SAMPLES = 2400;
/** At most this many samples per interval. */
const MAX_SAMPLES_PER_INTERVAL = 24;

/** Samples per interval for a curve of `intervalCount` intervals: fine for few, at least 1. */
function samplesPerInterval(intervalCount: number): number {
  return Math.max(1, Math.min(MAX_SAMPLES_PER_INTERVAL, Math.floor(TOTAL_SAMPLES / Math.max(1, intervalCount))));
}

const sampleCache = new WeakMap<Solution, Samples>();

/** core.sample(solution, samplesPerInterval(...)), computed once per solution. */
export function samplesOf(core: SplineCore, solution: Solution): Samples {
  let samples = sampleCache.get(solution);
  if (samples === undefined) {
    samples = core.sample(solution, samplesPerInterval(solution.intervalCount));
    sampleCache.set(solution, samples);
  }
  return samples;
}

/** The font of the overlays' labels. */
export const LABEL_FONT = '12px system-ui, sans-serif';
const LABEL_PADDING_PX = 3;
const LABEL_BACKGROUND_ALPHA = 0.85;

/** Draws `text` (in ctx.font) on a background of `background`, so it reads over the curve and the grid. */
export function drawLabel(ctx: CanvasRenderingContext2D, text: string, x: number, y: number, color: string, background: string): void {
  const metrics = ctx.measureText(text);
  const height = metrics.actualBoundingBoxAscent + metrics.actualBoundingBoxDescent;
  ctx.fillStyle = background;
  ctx.globalAlpha = LABEL_BACKGROUND_ALPHA;
  ctx.fillRect(x - LABEL_PADDING_PX, y - metrics.actualBoundingBoxAscent - LABEL_PADDING_PX, metrics.width + 2 * LABEL_PADDING_PX, height + 2 * LABEL_PADDING_PX);
  ctx.globalAlpha = 1;
  ctx.fillStyle = color;
  ctx.fillText(text, x, y);
}
