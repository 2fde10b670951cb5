/**
 * Overshoot flags of a function y(x): where an interval's cubic goes beyond its two data values
 * (the C² spline at a step, for one), a marker at the furthest point with how far it goes, and a
 * dashed line at the data value it passes. Drawn in function mode only, whatever the method.
 */

import { formatNumber } from '../../ui/format';
import { overlayPalette } from '../../ui/palette';
import type { CanvasLayer } from '../../view/layer';
import { drawLabel, LABEL_FONT } from './overlay-support';

const MARKER_RADIUS_PX = 5;
const LABEL_OFFSET_PX = 10;
const LINE_WIDTH_PX = 1.5;
const DASH_PX = [4, 4];

export const overshootLayer: CanvasLayer = {
  draw(ctx, frame, transform, context) {
    if (frame.solvedCurve.mode !== 'function') return;
    const palette = overlayPalette(ctx.canvas);
    ctx.save();
    ctx.font = LABEL_FONT;
    for (const { interval, point, beyond } of frame.solution.overshoots()) {
      const [sx, sy] = transform.toScreen(point[0], point[1]);
      const data = frame.solvedCurve.points;
      const [start, end] = [data[interval], data[interval + 1]];
      if (start === undefined || end === undefined) continue;
      const above = point[1] > Math.max(start[1], end[1]);
      const limit = above ? Math.max(start[1], end[1]) : Math.min(start[1], end[1]);
      const [x0, ly] = transform.toScreen(start[0], limit);
      const [x1] = transform.toScreen(end[0], limit);
      ctx.strokeStyle = palette.compare;
      ctx.lineWidth = LINE_WIDTH_PX;
      ctx.setLineDash(DASH_PX);
      ctx.beginPath();
      ctx.moveTo(x0, ly);
      ctx.lineTo(x1, ly);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = palette.compare;
      ctx.beginPath();
      ctx.arc(sx, sy, MARKER_RADIUS_PX, 0, 2 * Math.PI);
      ctx.fill();
      drawLabel(
        ctx,
        context.t('canvas.overshoot', { beyond: formatNumber(beyond) }),
        sx + LABEL_OFFSET_PX,
        above ? sy - LABEL_OFFSET_PX : sy + 2 * LABEL_OFFSET_PX,
        palette.compare,
        palette.background,
      );
    }
    ctx.restore();
  },
};
