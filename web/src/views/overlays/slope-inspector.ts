/**
 * The slope inspector at the selected knot P_i: the secants to its neighbours (dotted), the chord
 * through the two neighbours (dashed), and from P_i, on one scale, the plain average of the two
 * secant slopes (finite differences), the Catmull-Rom weighting, the chord's slope and the slope
 * of the curve on screen. The numbers are written out in the insight controls.
 */

import { pointAt } from '../../core/curve-parts';
import type { Vec2 } from '../../core/types';
import type { MessageKey } from '../../messages';
import { type LabelBox, publishLabelBoxes } from '../../ui/label-boxes';
import { type OverlayPalette, overlayPalette } from '../../ui/palette';
import type { ViewTransform } from '../../ui/view-transform';
import type { CanvasLayer } from '../../view/layer';
import { drawLabel, LABEL_FONT } from './overlay-support';
import { compareSlopes } from './slope-comparison';

/** An arrow shows slope m as m times this fraction of the mean of h_{i-1} and h_i (in u). */
const ARROW_REACH = 0.5;
const ARROW_WIDTH_PX = 2.25;
const GUIDE_WIDTH_PX = 1.25;
const ARROW_HEAD_PX = 8;
const SECANT_DASH: readonly number[] = [2, 4];
const CHORD_DASH: readonly number[] = [7, 5];
/** A label starts this far right of its arrow's tip (labels that would overlap move down or up). */
const LABEL_GAP_PX = 6;
/** The name its label boxes are kept under on the canvas (label-boxes.ts). */
export const SLOPE_INSPECTOR_LABELS = 'slopeInspector';

/** The arrows of the inspector: label, which colour of the palette, and the slope it shows. */
export const INSPECTED_SLOPES = [
  { key: 'average', label: 'slopeInspector.average', color: 'hover' },
  { key: 'catmullRom', label: 'slopeInspector.catmullRom', color: 'compare' },
  { key: 'chord', label: 'slopeInspector.chord', color: 'selection' },
  { key: 'slope', label: 'slopeInspector.slope', color: 'curve' },
] as const satisfies readonly { key: string; label: MessageKey; color: keyof OverlayPalette }[];

function arrow(ctx: CanvasRenderingContext2D, from: readonly [number, number], to: readonly [number, number]): void {
  const angle = Math.atan2(to[1] - from[1], to[0] - from[0]);
  ctx.beginPath();
  ctx.moveTo(from[0], from[1]);
  ctx.lineTo(to[0], to[1]);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(to[0], to[1]);
  ctx.lineTo(to[0] - ARROW_HEAD_PX * Math.cos(angle - Math.PI / 6), to[1] - ARROW_HEAD_PX * Math.sin(angle - Math.PI / 6));
  ctx.lineTo(to[0] - ARROW_HEAD_PX * Math.cos(angle + Math.PI / 6), to[1] - ARROW_HEAD_PX * Math.sin(angle + Math.PI / 6));
  ctx.closePath();
  ctx.fill();
}

function segment(ctx: CanvasRenderingContext2D, transform: ViewTransform, a: Vec2, b: Vec2, dash: readonly number[]): void {
  ctx.setLineDash(dash);
  ctx.beginPath();
  ctx.moveTo(...transform.toScreen(a[0], a[1]));
  ctx.lineTo(...transform.toScreen(b[0], b[1]));
  ctx.stroke();
  ctx.setLineDash([]);
}

export const slopeInspectorLayer: CanvasLayer = {
  draw(ctx, frame, transform, context) {
    const knot = frame.state.view.selectedPoint;
    if (!frame.state.view.overlays.slopeInspector || knot === null) return;
    const points = frame.solvedCurve.points;
    const comparison = compareSlopes(points, frame.solution, knot);
    if (comparison === null) return;
    const palette = overlayPalette(ctx.canvas);
    const at = pointAt(points, knot);
    ctx.save();
    ctx.lineWidth = GUIDE_WIDTH_PX;
    ctx.strokeStyle = palette.label;
    if (comparison.before !== null) segment(ctx, transform, pointAt(points, knot - 1), at, SECANT_DASH);
    if (comparison.after !== null) segment(ctx, transform, at, pointAt(points, knot + 1), SECANT_DASH);
    if (comparison.chord !== null) {
      ctx.strokeStyle = palette.selection;
      segment(ctx, transform, pointAt(points, knot - 1), pointAt(points, knot + 1), CHORD_DASH);
    }
    const spans = [comparison.spanBefore, comparison.spanAfter].filter((span): span is number => span !== null);
    const reach = (ARROW_REACH * spans.reduce((sum, span) => sum + span, 0)) / Math.max(1, spans.length);
    const origin = transform.toScreen(at[0], at[1]);
    ctx.lineWidth = ARROW_WIDTH_PX;
    ctx.font = LABEL_FONT;
    const labels: LabelBox[] = [];
    for (const { key, label, color } of INSPECTED_SLOPES) {
      const slope = comparison[key];
      if (slope === null) continue;
      const tip = transform.toScreen(at[0] + reach * slope[0], at[1] + reach * slope[1]);
      ctx.strokeStyle = palette[color];
      ctx.fillStyle = palette[color];
      arrow(ctx, origin, tip);
      drawLabel(ctx, context.t(label), tip[0] + LABEL_GAP_PX, tip[1], palette[color], palette.background, labels);
    }
    ctx.restore();
    publishLabelBoxes(ctx.canvas, SLOPE_INSPECTOR_LABELS, labels);
  },
};
