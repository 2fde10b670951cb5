/**
 * Arc length on the canvas: rings where a point moving along the curve at constant speed is at
 * equal times (equal steps of arc length, found by the core), and dots where a point moving at
 * constant u is (equal steps of u, evaluated by the core). Where the rings and dots part, the
 * parametrization speeds up and slows down; on uniform knots that is where the points are unevenly
 * spaced. A legend gives the curve's length.
 */

import type { HeldSolution } from '../../core';
import { knotAt } from '../../core/curve-parts';
import { formatNumber } from '../../ui/format';
import { overlayPalette } from '../../ui/palette';
import type { CanvasLayer } from '../../view/layer';
import { drawLabel, LABEL_FONT } from './overlay-support';

/** Equal steps along the whole curve: enough to see the two spacings part, few enough to tell them apart. */
const STEPS = 24;
const RING_RADIUS_PX = 5;
const DOT_RADIUS_PX = 2.5;
const RING_WIDTH_PX = 1.5;
const LEGEND_OFFSET_PX = 12;

/** The points of a solution, computed once per solution (a solution is immutable). */
const cache = new WeakMap<HeldSolution, { readonly equalLength: Float64Array; readonly equalU: Float64Array; readonly length: number }>();

/** Points at equal steps of u from u_0 to the last knot: each in its interval, at ū = (u - u_i)/h_i. */
function pointsAtEqualU(solution: HeldSolution): Float64Array {
  const first = knotAt(solution, 0);
  const last = knotAt(solution, solution.intervalCount);
  const points = new Float64Array(2 * (STEPS + 1));
  let interval = 0;
  for (let k = 0; k <= STEPS; k += 1) {
    const u = first + ((last - first) * k) / STEPS;
    while (interval + 1 < solution.intervalCount && knotAt(solution, interval + 1) < u) interval += 1;
    const start = knotAt(solution, interval);
    const ubar = Math.min(Math.max((u - start) / (knotAt(solution, interval + 1) - start), 0), 1);
    const { value } = solution.evaluate(interval, ubar);
    points.set(value, 2 * k);
  }
  return points;
}

function pointsOf(solution: HeldSolution) {
  let points = cache.get(solution);
  if (points === undefined) {
    points = {
      equalLength: solution.pointsAtEqualLengths(STEPS),
      equalU: pointsAtEqualU(solution),
      length: solution.lengths().total,
    };
    cache.set(solution, points);
  }
  return points;
}

export const arcLengthLayer: CanvasLayer = {
  draw(ctx, frame, transform, context) {
    if (!frame.state.view.overlays.arcLength || frame.solution.intervalCount === 0) return;
    const { equalLength, equalU, length } = pointsOf(frame.solution);
    const palette = overlayPalette(ctx.canvas);
    ctx.save();
    ctx.strokeStyle = palette.compare;
    ctx.lineWidth = RING_WIDTH_PX;
    for (let k = 0; k < equalLength.length; k += 2) {
      const [sx, sy] = transform.toScreen(equalLength[k] as number, equalLength[k + 1] as number);
      ctx.beginPath();
      ctx.arc(sx, sy, RING_RADIUS_PX, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.fillStyle = palette.selection;
    for (let k = 0; k < equalU.length; k += 2) {
      const [sx, sy] = transform.toScreen(equalU[k] as number, equalU[k + 1] as number);
      ctx.beginPath();
      ctx.arc(sx, sy, DOT_RADIUS_PX, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.font = LABEL_FONT;
    const [sx, sy] = transform.toScreen(equalLength[0] as number, equalLength[1] as number);
    drawLabel(
      ctx,
      context.t('canvas.arcLengthLegend', { length: formatNumber(length) }),
      sx + LEGEND_OFFSET_PX,
      sy + 2 * LEGEND_OFFSET_PX,
      palette.compare,
      palette.background,
    );
    ctx.restore();
  },
};
