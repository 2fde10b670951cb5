/**
 * What the overlay layers share: their colours (the app's palette plus the compare colour), the
 * exact Bézier path of a curve's intervals, and the core's samples of a solution, computed once
 * per solution (a solution is immutable, so a WeakMap keyed by it never goes stale).
 */
import type { HeldSolution, Samples } from '../../core';
import { NUMBERS_PER_INTERVAL } from '../../core/layout';
import type { Solution } from '../../core/types';
import { type LabelBox, labelsOf, placeLabel, stackedPlaces } from '../../ui/label-boxes';
import type { ViewTransform } from '../../ui/view-transform';

/** Adds interval `interval` of `bezier` (B0..B3 per interval) to the current path. */
export function traceInterval(
  ctx: CanvasRenderingContext2D,
  bezier: Float64Array,
  interval: number,
  transform: ViewTransform,
  move: boolean,
): void {
  const o = interval * NUMBERS_PER_INTERVAL;
  const at = (k: number): readonly [number, number] =>
    transform.toScreen(bezier[o + 2 * k] ?? Number.NaN, bezier[o + 2 * k + 1] ?? Number.NaN);
  const [x0, y0] = at(0);
  const [x1, y1] = at(1);
  const [x2, y2] = at(2);
  const [x3, y3] = at(3);
  if (move) ctx.moveTo(x0, y0);
  ctx.bezierCurveTo(x1, y1, x2, y2, x3, y3);
}

/** Adds the whole curve of `solution` to the current path, one continuous stroke. */
export function traceCurve(ctx: CanvasRenderingContext2D, solution: Solution, transform: ViewTransform): void {
  for (let interval = 0; interval < solution.intervalCount; interval += 1)
    traceInterval(ctx, solution.bezier, interval, transform, interval === 0);
}

/** About this many samples of a curve in all, however many intervals it has. */
const TOTAL_SAMPLES = 2400;
/** At most this many samples per interval. */
const MAX_SAMPLES_PER_INTERVAL = 24;

/** Samples per interval for a curve of `intervalCount` intervals: fine for few, at least 1. */
function samplesPerInterval(intervalCount: number): number {
  return Math.max(1, Math.min(MAX_SAMPLES_PER_INTERVAL, Math.floor(TOTAL_SAMPLES / Math.max(1, intervalCount))));
}

const sampleCache = new WeakMap<HeldSolution, Samples>();

/** solution.sample(samplesPerInterval(...)), computed once per solution. */
export function samplesOf(solution: HeldSolution): Samples {
  let samples = sampleCache.get(solution);
  if (samples === undefined) {
    samples = solution.sample(samplesPerInterval(solution.intervalCount));
    sampleCache.set(solution, samples);
  }
  return samples;
}

/** The font of the overlays' labels. */
export const LABEL_FONT = '12px system-ui, sans-serif';
const LABEL_PADDING_PX = 3;
const LABEL_BACKGROUND_ALPHA = 0.85;
/** A label that would overlap one drawn before it tries this many steps of its height down and up. */
const LABEL_TRIES = 4;

/**
 * Draws `text` (in ctx.font), starting at x on the baseline y, on a background of `background`
 * so that it reads over the curve and the grid. The label is kept inside the canvas and off every
 * label drawn before it on the canvas in this drawing, by any layer (labelsOf; moved down or up by
 * its height, else left out); returns its box, which is also added to `taken` (a layer's own list,
 * e.g. to publish), or null when it was left out.
 */
export function drawLabel(
  ctx: CanvasRenderingContext2D,
  text: string,
  x: number,
  y: number,
  color: string,
  background: string,
  taken: LabelBox[] = [],
): LabelBox | null {
  const metrics = ctx.measureText(text);
  const ascent = metrics.actualBoundingBoxAscent;
  const wanted: LabelBox = {
    left: x - LABEL_PADDING_PX,
    top: y - ascent - LABEL_PADDING_PX,
    width: metrics.width + 2 * LABEL_PADDING_PX,
    height: ascent + metrics.actualBoundingBoxDescent + 2 * LABEL_PADDING_PX,
  };
  // ctx is in CSS pixels: its transform's scale is the device pixel ratio.
  const ratio = ctx.getTransform().a || 1;
  const drawn = labelsOf(ctx.canvas);
  const box = placeLabel(stackedPlaces(wanted, wanted.height, LABEL_TRIES), drawn, ctx.canvas.width / ratio, ctx.canvas.height / ratio);
  if (box === null) return null;
  if (taken !== drawn) taken.push(box);
  ctx.fillStyle = background;
  ctx.globalAlpha = LABEL_BACKGROUND_ALPHA;
  ctx.fillRect(box.left, box.top, box.width, box.height);
  ctx.globalAlpha = 1;
  ctx.fillStyle = color;
  ctx.fillText(text, box.left + LABEL_PADDING_PX, box.top + LABEL_PADDING_PX + ascent);
  return box;
}
