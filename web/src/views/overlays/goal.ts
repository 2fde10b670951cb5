/**
 * The goal of a "make it so" exercise on the canvas (core/curve-exercise.ts's Goal): the target
 * point as a ring with its coordinates, the asked tangent as a dashed line through its knot, the
 * band an interval must stay in (the two points' coordinates, dashed, across the canvas), or a
 * ring around the knot where x″ or y″ must be continuous. The exercise is drawn again only when
 * its seed changes (kept per app instance, keyed by its store).
 */

import type { MakeItSoExercise, Vec2 } from '../../core';
import type { Store } from '../../state/store';
import { formatNumber } from '../../ui/format';
import { type OverlayPalette, overlayPalette } from '../../ui/palette';
import type { ViewTransform } from '../../ui/view-transform';
import type { CanvasLayer } from '../../view/layer';
import { drawLabel, LABEL_FONT } from './overlay-support';

const RING_RADIUS_PX = 9;
const CROSS_PX = 4;
const LINE_WIDTH_PX = 2;
const DASH: readonly number[] = [6, 5];
/** The dashed tangent reaches this far on each side of its knot. */
const TANGENT_REACH_PX = 90;
const LABEL_OFFSET_PX = 12;
/** The opacity of the band an interval must stay in. */
const BAND_ALPHA = 0.12;

const drawn = new WeakMap<Store, MakeItSoExercise>();

export const goalLayer: CanvasLayer = {
  draw(ctx, frame, transform, context) {
    const setting = frame.state.exercise;
    if (setting?.kind !== 'make-it-so' || setting.progress === null) return;
    let exercise = drawn.get(context.store);
    if (exercise?.seed !== setting.seed) {
      const made = context.core.anyExercise(setting);
      if (made.kind !== 'make-it-so') return;
      exercise = made;
      drawn.set(context.store, made);
    }
    const palette = overlayPalette(ctx.canvas);
    const { goal } = exercise;
    const { points } = frame.state.curve;
    ctx.save();
    ctx.strokeStyle = palette.selection;
    ctx.lineWidth = LINE_WIDTH_PX;
    ctx.font = LABEL_FONT;
    switch (goal.type) {
      case 'pass-through': {
        const [sx, sy] = transform.toScreen(goal.target[0], goal.target[1]);
        ring(ctx, sx, sy);
        ctx.beginPath();
        ctx.moveTo(sx - CROSS_PX, sy);
        ctx.lineTo(sx + CROSS_PX, sy);
        ctx.moveTo(sx, sy - CROSS_PX);
        ctx.lineTo(sx, sy + CROSS_PX);
        ctx.stroke();
        const label = context.t('format.pair', { x: formatNumber(goal.target[0]), y: formatNumber(goal.target[1]) });
        drawLabel(ctx, label, sx + LABEL_OFFSET_PX, sy - LABEL_OFFSET_PX, palette.selection, palette.background);
        break;
      }
      case 'tangent-along': {
        const knot = points[goal.knot];
        if (knot !== undefined) dashedThrough(ctx, transform, knot, goal.direction);
        break;
      }
      case 'no-overshoot': {
        const [start, end] = [points[goal.interval], points[goal.interval + 1]];
        if (start !== undefined && end !== undefined) band(ctx, transform, start, end, goal.axis, palette);
        break;
      }
      case 'second-derivative-continuous': {
        const knot = points[goal.knot];
        if (knot !== undefined) ring(ctx, ...transform.toScreen(knot[0], knot[1]));
        break;
      }
    }
    ctx.restore();
  },
};

function ring(ctx: CanvasRenderingContext2D, sx: number, sy: number): void {
  ctx.beginPath();
  ctx.arc(sx, sy, RING_RADIUS_PX, 0, 2 * Math.PI);
  ctx.stroke();
}

/** A dashed line through `point` along `direction` (y points down on screen). */
function dashedThrough(ctx: CanvasRenderingContext2D, transform: ViewTransform, point: Vec2, direction: Vec2): void {
  const length = Math.hypot(direction[0], direction[1]);
  if (length === 0) return;
  const [sx, sy] = transform.toScreen(point[0], point[1]);
  const dx = (direction[0] / length) * TANGENT_REACH_PX;
  const dy = (-direction[1] / length) * TANGENT_REACH_PX;
  ctx.setLineDash(DASH);
  ctx.beginPath();
  ctx.moveTo(sx - dx, sy - dy);
  ctx.lineTo(sx + dx, sy + dy);
  ctx.stroke();
}

/**
 * The range an interval must stay in: the two points' `axis` coordinates as dashed lines across
 * the whole canvas (horizontal for y, vertical for x), the band between them shaded.
 */
function band(
  ctx: CanvasRenderingContext2D,
  transform: ViewTransform,
  start: Vec2,
  end: Vec2,
  axis: 'x' | 'y',
  palette: OverlayPalette,
): void {
  const { width, height } = ctx.canvas.getBoundingClientRect();
  const index = axis === 'x' ? 0 : 1;
  const [low, high] = [Math.min(start[index], end[index]), Math.max(start[index], end[index])];
  // Screen positions of the two values: x along the canvas's width, y (downwards) along its height.
  const [from, to] = [low, high].map((value) => (axis === 'x' ? transform.toScreen(value, 0)[0] : transform.toScreen(0, value)[1])) as [
    number,
    number,
  ];
  ctx.fillStyle = palette.selection;
  ctx.globalAlpha = BAND_ALPHA;
  if (axis === 'x') ctx.fillRect(from, 0, to - from, height);
  else ctx.fillRect(0, to, width, from - to);
  ctx.globalAlpha = 1;
  ctx.setLineDash(DASH);
  ctx.beginPath();
  for (const position of [from, to]) {
    if (axis === 'x') {
      ctx.moveTo(position, 0);
      ctx.lineTo(position, height);
    } else {
      ctx.moveTo(0, position);
      ctx.lineTo(width, position);
    }
  }
  ctx.stroke();
}
