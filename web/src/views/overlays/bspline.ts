/**
 * The B-spline on the canvas while the B-spline panel is open (issue 27): its control polygon,
 * dashed, the curve of the frame's B-spline (frame.bspline, never solved here), and the panel's
 * de Boor construction at u: the points d_j^r of each level r < p, joined, and C(u) = d_k^p.
 * While the stepper walks de Boor's algorithm (stage 3), the combination of its step is marked: the
 * two points d_{j−1}^{r−1} and d_j^{r−1} ringed, the new d_j^r between them. An open B-spline
 * exercise keeps the polygon and the curve but withholds the construction (it holds the answers);
 * any other open exercise withholds the whole layer. In interpolate mode the points are data
 * points, and the interpolating B-spline's own control points, the corners of its polygon, are
 * marked with small squares.
 */

import { isBSplineKind } from '../../core/bspline-exercise';
import type { Vec2 } from '../../core/types';
import { parameterAt } from '../../state/bspline';
import { deBoorPhaseAt } from '../../state/derivation';
import { exerciseIsOpen } from '../../state/exercise';
import { overlayPalette } from '../../ui/palette';
import type { CanvasLayer } from '../../view/layer';
import { polyline } from './de-casteljau';

const POLYGON_WIDTH_PX = 1.25;
const POLYGON_DASH: readonly number[] = [4, 4];
const CURVE_WIDTH_PX = 2.5;
const LEG_WIDTH_PX = 2;
const POINT_RADIUS_PX = 6;
const LEVEL_POINT_RADIUS_PX = 4;
const RING_WIDTH_PX = 2;
/** The stepper's current combination: the rings around its two points and its new point. */
const STEP_RING_RADIUS_PX = 9;
const STEP_POINT_RADIUS_PX = 5;
/** Half the side of an interpolating B-spline's control point mark. */
const CONTROL_MARK_PX = 3.5;
/** Samples per span of the drawn curve. */
const SAMPLES_PER_SPAN = 48;

export const bsplineLayer: CanvasLayer = {
  draw(ctx, frame, transform) {
    const curve = frame.bspline?.curve ?? null;
    const exercise = frame.state.exercise;
    const open = exerciseIsOpen(exercise);
    if (curve === null || (open && !isBSplineKind(exercise?.kind ?? ''))) return;
    const palette = overlayPalette(ctx.canvas);
    ctx.save();
    ctx.strokeStyle = palette.label;
    ctx.lineWidth = POLYGON_WIDTH_PX;
    ctx.setLineDash(POLYGON_DASH);
    polyline(ctx, transform, curve.control);
    ctx.setLineDash([]);
    if ((frame.bspline?.bridge ?? null) !== null) {
      for (const [x, y] of curve.control) {
        const [px, py] = transform.toScreen(x, y);
        ctx.strokeRect(px - CONTROL_MARK_PX, py - CONTROL_MARK_PX, 2 * CONTROL_MARK_PX, 2 * CONTROL_MARK_PX);
      }
    }
    ctx.strokeStyle = palette.compare;
    ctx.lineWidth = CURVE_WIDTH_PX;
    polyline(ctx, transform, curve.sample(SAMPLES_PER_SPAN));
    if (open) {
      ctx.restore();
      return;
    }
    const construction = curve.deBoor(parameterAt(curve.domain, frame.state.view.bsplineAt));
    // Each level r of de Boor's construction: the points d_j^r on the legs of the level below.
    const projected = (point: readonly [number, number, number]): Vec2 => [point[0] / point[2], point[1] / point[2]];
    const colors = [palette.hover, palette.tangent];
    for (let level = 1; level < curve.degree; level += 1) {
      const points = construction.steps.filter((step) => step.level === level).map((step) => projected(step.point));
      const color = colors[(level - 1) % colors.length] ?? palette.hover;
      ctx.strokeStyle = color;
      ctx.fillStyle = color;
      ctx.lineWidth = LEG_WIDTH_PX;
      polyline(ctx, transform, points);
      for (const [x, y] of points) {
        const [px, py] = transform.toScreen(x, y);
        ctx.beginPath();
        ctx.arc(px, py, LEVEL_POINT_RADIUS_PX, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    const [sx, sy] = transform.toScreen(construction.point[0], construction.point[1]);
    ctx.fillStyle = palette.point;
    ctx.strokeStyle = palette.background;
    ctx.lineWidth = RING_WIDTH_PX;
    ctx.beginPath();
    ctx.arc(sx, sy, POINT_RADIUS_PX, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    const { view } = frame.state;
    if (view.panels.includes('stepper') && view.step.stage === 3) {
      const phase = deBoorPhaseAt(view.step.index, curve.degree);
      const step = phase.phase === 'combination' ? construction.steps[phase.step] : undefined;
      if (step !== undefined) {
        const [left, right, made] = [step.left, step.right, step.point].map((point) => transform.toScreen(...projected(point)));
        ctx.strokeStyle = palette.selection;
        ctx.fillStyle = palette.selection;
        ctx.lineWidth = RING_WIDTH_PX;
        ctx.beginPath();
        ctx.moveTo(...(left ?? [0, 0]));
        ctx.lineTo(...(right ?? [0, 0]));
        ctx.stroke();
        for (const [x, y] of [left, right].filter((point) => point !== undefined)) {
          ctx.beginPath();
          ctx.arc(x, y, STEP_RING_RADIUS_PX, 0, 2 * Math.PI);
          ctx.stroke();
        }
        if (made !== undefined) {
          ctx.beginPath();
          ctx.arc(made[0], made[1], STEP_POINT_RADIUS_PX, 0, 2 * Math.PI);
          ctx.fill();
        }
      }
    }
    ctx.restore();
  },
};
