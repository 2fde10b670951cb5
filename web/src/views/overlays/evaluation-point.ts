/**
 * The point of the stepper's step 4 on the canvas: P(ū) on the shown interval, evaluated by the
 * core, with its tangent direction; it moves with the ū slider.
 */

import { evaluationTarget } from '../../state/derivation';
import { formatNumber } from '../../ui/format';
import { overlayPalette } from '../../ui/palette';
import type { CanvasLayer } from '../../view/layer';
import { drawLabel, LABEL_FONT } from './overlay-support';

const POINT_RADIUS_PX = 6;
const RING_RADIUS_PX = 10;
const TANGENT_LENGTH_PX = 36;
const LABEL_OFFSET_PX = 12;
const TANGENT_WIDTH_PX = 2;
const RING_WIDTH_PX = 1.5;

export const evaluationPointLayer: CanvasLayer = {
  draw(ctx, frame, transform, context) {
    const target = evaluationTarget(frame.state, { curve: frame.solvedCurve, solution: frame.solution });
    if (target === null) return;
    const point = frame.solution.evaluate(target.interval, target.ubar);
    const [sx, sy] = transform.toScreen(point.value[0], point.value[1]);
    const palette = overlayPalette(ctx.canvas);
    ctx.save();
    const speed = Math.hypot(point.first[0], point.first[1]);
    if (speed > 0) {
      // y points down on screen.
      const dx = (point.first[0] / speed) * TANGENT_LENGTH_PX;
      const dy = (-point.first[1] / speed) * TANGENT_LENGTH_PX;
      ctx.strokeStyle = palette.selection;
      ctx.lineWidth = TANGENT_WIDTH_PX;
      ctx.beginPath();
      ctx.moveTo(sx - dx, sy - dy);
      ctx.lineTo(sx + dx, sy + dy);
      ctx.stroke();
    }
    ctx.fillStyle = palette.selection;
    ctx.beginPath();
    ctx.arc(sx, sy, POINT_RADIUS_PX, 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = palette.point;
    ctx.lineWidth = RING_WIDTH_PX;
    ctx.beginPath();
    ctx.arc(sx, sy, RING_RADIUS_PX, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.font = LABEL_FONT;
    drawLabel(
      ctx,
      context.t('evaluationPoint.label', { ubar: formatNumber(target.ubar), interval: target.interval }),
      sx + LABEL_OFFSET_PX,
      sy - LABEL_OFFSET_PX,
      palette.point,
      palette.background,
    );
    ctx.restore();
  },
};
