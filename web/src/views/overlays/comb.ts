/**
 * The curvature comb: at samples along the curve, a tooth along the normal whose length is the
 * signed curvature κ = (x'y'' - y'x'') / |P'|³ (derivatives in u, from solution.sample). Teeth on the
 * outside of a bend, their tips joined, so a jump of curvature at a knot (finite differences,
 * cardinal) shows as a step in the outline and a C2 curve's outline bends smoothly through it.
 */

import { overlayPalette } from '../../ui/palette';
import type { CanvasLayer } from '../../view/layer';
import { samplesOf } from './overlay-support';

/** The longest ordinary tooth, in CSS pixels (the 95th percentile of |κ| is scaled to it). */
const COMB_LENGTH_PX = 44;
/** Teeth are cut at this multiple of COMB_LENGTH_PX (near a cusp κ grows without bound). */
const MAX_TOOTH_FACTOR = 2;
/** The quantile of |κ| that sets the scale, so that one sharp spot does not flatten the rest. */
const SCALE_QUANTILE = 0.95;
/** |P'| below this fraction of its largest value counts as zero: κ is undefined there. */
const STATIONARY_FRACTION = 1e-9;
const TOOTH_ALPHA = 0.45;
const OUTLINE_WIDTH_PX = 1.25;
const TOOTH_WIDTH_PX = 1;

export const combLayer: CanvasLayer = {
  draw(ctx, frame, transform) {
    if (!frame.state.view.overlays.comb) return;
    const samples = samplesOf(frame.solution);
    const count = samples.u.length;
    const speed = new Float64Array(count);
    const curvature = new Float64Array(count);
    let fastest = 0;
    for (let k = 0; k < count; k += 1) {
      const dx = samples.first[2 * k] ?? 0;
      const dy = samples.first[2 * k + 1] ?? 0;
      speed[k] = Math.hypot(dx, dy);
      fastest = Math.max(fastest, speed[k] ?? 0);
    }
    const magnitudes: number[] = [];
    for (let k = 0; k < count; k += 1) {
      const v = speed[k] ?? 0;
      if (v <= STATIONARY_FRACTION * fastest) {
        curvature[k] = Number.NaN;
        continue;
      }
      const dx = samples.first[2 * k] ?? 0;
      const dy = samples.first[2 * k + 1] ?? 0;
      const ddx = samples.second[2 * k] ?? 0;
      const ddy = samples.second[2 * k + 1] ?? 0;
      const kappa = (dx * ddy - dy * ddx) / v ** 3;
      curvature[k] = kappa;
      if (Number.isFinite(kappa)) magnitudes.push(Math.abs(kappa));
    }
    if (magnitudes.length === 0) return;
    magnitudes.sort((a, b) => a - b);
    const reference = magnitudes[Math.min(magnitudes.length - 1, Math.floor(SCALE_QUANTILE * magnitudes.length))] ?? 0;
    if (reference === 0) return;
    const pixelsPerCurvature = COMB_LENGTH_PX / reference;
    const maxTooth = MAX_TOOTH_FACTOR * COMB_LENGTH_PX;
    const palette = overlayPalette(ctx.canvas);
    const tips = new Float64Array(2 * count);
    ctx.save();
    // Sky blue (--sl-hover): apart from the curve's blue and the tangent handles' green.
    ctx.strokeStyle = palette.hover;
    ctx.globalAlpha = TOOTH_ALPHA;
    ctx.lineWidth = TOOTH_WIDTH_PX;
    ctx.beginPath();
    for (let k = 0; k < count; k += 1) {
      const kappa = curvature[k] ?? Number.NaN;
      const v = speed[k] ?? 0;
      const [sx, sy] = transform.toScreen(samples.value[2 * k] ?? 0, samples.value[2 * k + 1] ?? 0);
      if (!Number.isFinite(kappa)) {
        tips[2 * k] = Number.NaN;
        continue;
      }
      // Unit normal to the left of the direction of travel, in screen space (y points down).
      const nx = -(samples.first[2 * k + 1] ?? 0) / v;
      const ny = (samples.first[2 * k] ?? 0) / v;
      const length = Math.max(-maxTooth, Math.min(maxTooth, kappa * pixelsPerCurvature));
      // Outward: away from the centre of curvature, which lies on the side of +κ n.
      const tx = sx - length * nx;
      const ty = sy + length * ny;
      tips[2 * k] = tx;
      tips[2 * k + 1] = ty;
      ctx.moveTo(sx, sy);
      ctx.lineTo(tx, ty);
    }
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.lineWidth = OUTLINE_WIDTH_PX;
    ctx.beginPath();
    let drawing = false;
    for (let k = 0; k < count; k += 1) {
      const tx = tips[2 * k] ?? Number.NaN;
      const ty = tips[2 * k + 1] ?? Number.NaN;
      if (!Number.isFinite(tx)) {
        drawing = false;
        continue;
      }
      if (!drawing) ctx.moveTo(tx, ty);
      else ctx.lineTo(tx, ty);
      drawing = true;
    }
    ctx.stroke();
    ctx.restore();
  },
};
