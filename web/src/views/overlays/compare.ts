/**
 * Compare: a second curve through the same points with another method or parametrization (the
 * course's "the result depends on the parametrization!"), or the uniform cubic B-spline on them
 * with its control polygon (the points themselves), dashed and labelled. The frame loop solves it
 * with the main curve (Frame.compare); it changes nothing else.
 */

import type { Translator } from '../../messages';
import { type EditorState, isBSplineCompare } from '../../state/state';
import { publishLabelBoxes } from '../../ui/label-boxes';
import { methodName, PARAMETRIZATION_NAMES } from '../../ui/names';
import { overlayPalette } from '../../ui/palette';
import type { CanvasLayer } from '../../view/layer';
import { drawLabel, LABEL_FONT, traceCurve } from './overlay-support';

const COMPARE_DASH: readonly number[] = [8, 6];
const COMPARE_WIDTH_PX = 2;
/** The B-spline's control polygon: thin and finely dotted, under its curve. */
const POLYGON_WIDTH_PX = 1;
const POLYGON_DASH: readonly number[] = [2, 4];
/** The label sits this far from the compared curve's middle, in CSS pixels. */
const LABEL_OFFSET_PX = 10;
/** The label is placed at the middle (this ū) of the middle interval. */
const MIDDLE_UBAR = 0.5;
/** The name its label's box is kept under on the canvas (label-boxes.ts). */
export const COMPARE_LABELS = 'compare';

/** "chordal, natural spline" or "uniform cubic B-spline (approximating)": what the second curve is. */
export function comparedLabel(t: Translator, state: EditorState): string {
  const compare = state.view.overlays.compare;
  if (compare === null) return '';
  if (isBSplineCompare(compare)) return t('compare.bspline');
  return t('compare.what', {
    parametrization: t(PARAMETRIZATION_NAMES[compare.parametrization]),
    method: methodName(t, compare.family, compare.end),
  });
}

export const compareLayer: CanvasLayer = {
  draw(ctx, frame, transform, context) {
    const curve = frame.compare;
    if (curve === null || curve.solution === null) return;
    const solution = curve.solution;
    const palette = overlayPalette(ctx.canvas);
    ctx.save();
    ctx.strokeStyle = palette.compare;
    if (isBSplineCompare(frame.state.view.overlays.compare)) {
      // The B-spline's control polygon: the points it approximates, in order (closed: back to the first).
      ctx.lineWidth = POLYGON_WIDTH_PX;
      ctx.setLineDash(POLYGON_DASH);
      ctx.beginPath();
      for (const [k, [x, y]] of frame.state.curve.points.entries()) {
        const [sx, sy] = transform.toScreen(x, y);
        if (k === 0) ctx.moveTo(sx, sy);
        else ctx.lineTo(sx, sy);
      }
      if (frame.state.curve.closed) ctx.closePath();
      ctx.stroke();
    }
    ctx.lineWidth = COMPARE_WIDTH_PX;
    ctx.setLineDash(COMPARE_DASH);
    ctx.beginPath();
    traceCurve(ctx, solution, transform);
    ctx.stroke();
    ctx.setLineDash([]);
    // The label at the middle of the middle interval, on the compared curve.
    const middle = Math.floor(solution.intervalCount / 2);
    const point = solution.evaluate(middle, MIDDLE_UBAR).value;
    const [sx, sy] = transform.toScreen(point[0], point[1]);
    ctx.font = LABEL_FONT;
    const label = drawLabel(
      ctx,
      context.t('compare.label', { what: comparedLabel(context.t, frame.state) }),
      sx + LABEL_OFFSET_PX,
      sy - LABEL_OFFSET_PX,
      palette.compare,
      palette.background,
    );
    ctx.restore();
    publishLabelBoxes(ctx.canvas, COMPARE_LABELS, label === null ? [] : [label]);
  },
};
