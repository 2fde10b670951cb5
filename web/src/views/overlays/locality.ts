/**
 * Locality: after a drag, each interval is shaded by how far it moved, comparing the curve at the
 * start of the gesture with the curve now (the same ū on the same interval, sampled by the core).
 * A cardinal or finite-difference curve moves only near the dragged point (local control); a C2
 * spline moves everywhere, less and less with distance (global control).
 *
 * A gesture is a run of edits that change the same thing (one point, the end slopes, the custom
 * knots); any other change of the curve (a method, any parameter, the number of points) ends it
 * without shading. The memory is kept per app instance, keyed by its store. A frame's Solution
 * lives only until the next frame's solve, so while the overlay is on the memory keeps a copy of
 * the curve last drawn and its samples, which become the baseline when a gesture begins.
 */

import { copySolution, type HeldSolution, type Samples } from '../../core';
import type { Solution, Vec2 } from '../../core/types';
import type { CurveState } from '../../state/state';
import type { Store } from '../../state/store';
import { formatNumber } from '../../ui/format';
import { overlayPalette } from '../../ui/palette';
import { subscriptDigits } from '../../ui/tex';
import type { Frame } from '../../view/frame';
import type { CanvasLayer } from '../../view/layer';
import { drawLabel, LABEL_FONT, samplesOf, traceCurve, traceInterval } from './overlay-support';

/** A curve as drawn: a copy of its solution (for its outline) and its samples (for how far it moved since). */
interface DrawnCurve {
  readonly solution: Solution;
  readonly samples: Samples;
}

interface LocalityMemory {
  /** The solved curve and how it was drawn (null while the overlay is off), as last drawn. */
  last: { readonly curve: CurveState; readonly drawn: DrawnCurve | null };
  /** The curve when the current gesture began, or null. */
  baseline: DrawnCurve | null;
  /** What the current gesture changes, e.g. "point 3"; null when there is none. */
  gesture: string | null;
}

const memories = new WeakMap<Store, LocalityMemory>();

/** A change that ends any gesture: the curve is another curve, not the same one moved. */
const RESET = 'reset';

const SHADE_WIDTH_PX = 12;
const MIN_SHADE_ALPHA = 0.15;
const SHADE_ALPHA_RANGE = 0.55;
const GHOST_DASH: readonly number[] = [3, 4];
const GHOST_ALPHA = 0.7;
const GHOST_WIDTH_PX = 1.25;
/** Significant digits of the "moved" labels. */
const MOVED_DIGITS = 2;
/** Movement below this fraction of the largest movement counts as none (rounding). */
const STILL_FRACTION = 1e-9;
/** Intervals get a "moved" label only while there are at most this many. */
const LABEL_LIMIT = 24;
const LABEL_OFFSET_PX = 8;
const MIDDLE_UBAR = 0.5;
/** Where the caption sits, from the canvas's top left corner (CSS pixels). */
const CAPTION_INSET_PX = 12;

function samePoint(a: Vec2 | undefined, b: Vec2 | undefined): boolean {
  return a !== undefined && b !== undefined && a[0] === b[0] && a[1] === b[1];
}

/**
 * What changed from `before` to `after`: null (the same curve), a gesture key (one point moved,
 * the end slopes, the custom knots), or RESET for any other change of any of the curve's settings
 * (read from the curve itself, so that a setting added to CurveState resets too).
 */
function changeOf(before: CurveState, after: CurveState): string | null {
  if (before === after) return null;
  const changes: string[] = [];
  for (const field of Object.keys(after) as (keyof CurveState)[]) {
    if (before[field] === after[field]) continue;
    if (field === 'points' && before.points.length === after.points.length) {
      for (let k = 0; k < after.points.length; k += 1) if (!samePoint(before.points[k], after.points[k])) changes.push(`point ${k}`);
    } else if (field === 'endSlopes') {
      if (!samePoint(before.endSlopes[0], after.endSlopes[0]) || !samePoint(before.endSlopes[1], after.endSlopes[1])) {
        changes.push('end slopes');
      }
    } else if (field === 'knots' && before.knots.length === after.knots.length) {
      if (after.parametrization === 'custom' && before.knots.some((u, k) => u !== after.knots[k])) changes.push('knots');
    } else {
      return RESET;
    }
  }
  if (changes.length === 0) return null;
  return changes.length === 1 ? (changes[0] ?? RESET) : RESET;
}

/** `solution` as drawn now, kept beyond its solver's next solve. */
function drawnCurve(solution: HeldSolution): DrawnCurve {
  return { solution: copySolution(solution), samples: samplesOf(solution) };
}

/** Follows the gestures of one app instance from frame to frame. */
function remember(store: Store, frame: Frame): LocalityMemory {
  let memory = memories.get(store);
  const last = { curve: frame.solvedCurve, drawn: frame.state.view.overlays.locality ? drawnCurve(frame.solution) : null };
  if (memory === undefined) {
    memory = { last, baseline: null, gesture: null };
    memories.set(store, memory);
    return memory;
  }
  const change = changeOf(memory.last.curve, frame.solvedCurve);
  if (change === RESET) {
    memory.baseline = null;
    memory.gesture = null;
  } else if (change !== null && change !== memory.gesture) {
    memory.baseline = memory.last.drawn;
    memory.gesture = change;
  }
  memory.last = last;
  return memory;
}

export const localityLayer: CanvasLayer = {
  draw(ctx, frame, transform, context) {
    const memory = remember(context.store, frame);
    const baseline = memory.baseline;
    const current = frame.solution;
    if (!frame.state.view.overlays.locality || baseline === null || baseline.solution.intervalCount !== current.intervalCount) return;
    const before = baseline.samples;
    const now = samplesOf(current);
    const moved = new Float64Array(current.intervalCount);
    for (let k = 0; k < now.u.length && k < before.u.length; k += 1) {
      const interval = now.interval[k] ?? 0;
      const distance = Math.hypot(
        (now.value[2 * k] ?? 0) - (before.value[2 * k] ?? 0),
        (now.value[2 * k + 1] ?? 0) - (before.value[2 * k + 1] ?? 0),
      );
      moved[interval] = Math.max(moved[interval] ?? 0, distance);
    }
    const largest = Math.max(...moved);
    if (!(largest > 0)) return;
    const palette = overlayPalette(ctx.canvas);
    ctx.save();
    ctx.lineCap = 'round';
    ctx.lineWidth = SHADE_WIDTH_PX;
    ctx.strokeStyle = palette.error;
    for (let interval = 0; interval < current.intervalCount; interval += 1) {
      const share = (moved[interval] ?? 0) / largest;
      if (share <= STILL_FRACTION) continue;
      ctx.globalAlpha = MIN_SHADE_ALPHA + SHADE_ALPHA_RANGE * share;
      ctx.beginPath();
      traceInterval(ctx, current.bezier, interval, transform, true);
      ctx.stroke();
    }
    ctx.globalAlpha = GHOST_ALPHA;
    ctx.lineWidth = GHOST_WIDTH_PX;
    ctx.lineCap = 'butt';
    ctx.strokeStyle = palette.label;
    ctx.setLineDash(GHOST_DASH);
    ctx.beginPath();
    traceCurve(ctx, baseline.solution, transform);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
    ctx.font = LABEL_FONT;
    if (current.intervalCount <= LABEL_LIMIT) {
      for (let interval = 0; interval < current.intervalCount; interval += 1) {
        const share = (moved[interval] ?? 0) / largest;
        const middle = current.evaluate(interval, MIDDLE_UBAR).value;
        const [sx, sy] = transform.toScreen(middle[0], middle[1]);
        drawLabel(
          ctx,
          share <= STILL_FRACTION
            ? context.t('locality.still')
            : context.t('locality.moved', { distance: formatNumber(moved[interval] ?? 0, MOVED_DIGITS) }),
          sx + LABEL_OFFSET_PX,
          sy + LABEL_OFFSET_PX,
          palette.label,
          palette.background,
        );
      }
    }
    const what =
      memory.gesture?.startsWith('point ') === true
        ? `P${subscriptDigits(Number(memory.gesture.slice('point '.length)))}`
        : context.t(memory.gesture === 'knots' ? 'locality.knots' : 'locality.endSlopes');
    drawLabel(
      ctx,
      context.t('locality.caption', { what }),
      CAPTION_INSET_PX,
      CAPTION_INSET_PX + LABEL_OFFSET_PX,
      palette.label,
      palette.background,
    );
    ctx.restore();
  },
};
