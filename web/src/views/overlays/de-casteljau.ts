/**
 * De Casteljau's construction on the canvas while the Forms panel is open: on the interval the
 * panel shows, the control polygon B0 B1 B2 B3, the first level (three points on its legs, at ū),
 * the second (two points), and the point P(ū) they end on, computed by the core
 * (solution.deCasteljau) from the frame's solution; it moves with the panel's ū slider.
 */

import type { Vec2 } from '../../core/types';
import { exerciseIsOpen } from '../../state/exercise';
import { formsAreOpen, formsInterval } from '../../state/forms';
import { formatNumber } from '../../ui/format';
import { publishLabelBoxes } from '../../ui/label-boxes';
import { overlayPalette } from '../../ui/palette';
import type { ViewTransform } from '../../ui/view-transform';
import type { CanvasLayer } from '../../view/layer';
import { drawLabel, LABEL_FONT } from './overlay-support';

const POLYGON_WIDTH_PX = 1.25;
const POLYGON_DASH: readonly number[] = [4, 4];
const LEVEL_WIDTH_PX = 2;
/** The side of the square marking an inner control point B1 or B2. */
const CONTROL_SIDE_PX = 7;
const LEVEL_POINT_RADIUS_PX = 4;
const POINT_RADIUS_PX = 6;
const RING_WIDTH_PX = 2;
const LABEL_OFFSET_PX = 12;
/** The name its label's box is kept under on the canvas (label-boxes.ts). */
export const DE_CASTELJAU_LABELS = 'deCasteljau';

/** A polyline through `points`, stroked in the current style (de Casteljau's and de Boor's levels). */
export function polyline(ctx: CanvasRenderingContext2D, transform: ViewTransform, points: readonly Vec2[]): void {
  ctx.beginPath();
  for (const [k, [x, y]] of points.entries()) {
    const [sx, sy] = transform.toScreen(x, y);
    if (k === 0) ctx.moveTo(sx, sy);
    else ctx.lineTo(sx, sy);
  }
  ctx.stroke();
}

/** Filled dots of `radius` at `points`. */
function dots(ctx: CanvasRenderingContext2D, transform: ViewTransform, points: readonly Vec2[], radius: number): void {
  for (const [x, y] of points) {
    const [sx, sy] = transform.toScreen(x, y);
    ctx.beginPath();
    ctx.arc(sx, sy, radius, 0, 2 * Math.PI);
    ctx.fill();
  }
}

export const deCasteljauLayer: CanvasLayer = {
  draw(ctx, frame, transform, context) {
    const { state, solution } = frame;
    const interval = formsInterval(state, solution.intervalCount);
    const shown = formsAreOpen(state) && !exerciseIsOpen(state.exercise) && interval !== null;
    if (!shown) {
      publishLabelBoxes(ctx.canvas, DE_CASTELJAU_LABELS, []);
      return;
    }
    const construction = solution.deCasteljau(interval, state.view.formsUbar);
    const { control, first, second, point } = construction;
    const palette = overlayPalette(ctx.canvas);
    ctx.save();
    // The control polygon, dashed, with the inner control points as squares.
    ctx.strokeStyle = palette.label;
    ctx.lineWidth = POLYGON_WIDTH_PX;
    ctx.setLineDash(POLYGON_DASH);
    polyline(ctx, transform, control);
    ctx.setLineDash([]);
    ctx.fillStyle = palette.label;
    for (const [x, y] of [control[1], control[2]]) {
      const [sx, sy] = transform.toScreen(x, y);
      ctx.fillRect(sx - CONTROL_SIDE_PX / 2, sy - CONTROL_SIDE_PX / 2, CONTROL_SIDE_PX, CONTROL_SIDE_PX);
    }
    // The first level on the polygon's legs, the second on the first's.
    ctx.lineWidth = LEVEL_WIDTH_PX;
    for (const [level, color] of [
      [first, palette.hover],
      [second, palette.compare],
    ] as const) {
      ctx.strokeStyle = color;
      ctx.fillStyle = color;
      polyline(ctx, transform, level);
      dots(ctx, transform, level, LEVEL_POINT_RADIUS_PX);
    }
    // The point of the curve: dark, ringed in the background colour so that it reads on the curve.
    const [sx, sy] = transform.toScreen(point[0], point[1]);
    ctx.fillStyle = palette.point;
    ctx.strokeStyle = palette.background;
    ctx.lineWidth = RING_WIDTH_PX;
    ctx.beginPath();
    ctx.arc(sx, sy, POINT_RADIUS_PX, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.font = LABEL_FONT;
    const label = drawLabel(
      ctx,
      context.t('forms.casteljauLabel', { ubar: formatNumber(construction.ubar) }),
      sx + LABEL_OFFSET_PX,
      sy + LABEL_OFFSET_PX + POINT_RADIUS_PX,
      palette.point,
      palette.background,
    );
    ctx.restore();
    publishLabelBoxes(ctx.canvas, DE_CASTELJAU_LABELS, label === null ? [] : [label]);
  },
};
