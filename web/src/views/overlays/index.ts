/**
 * The teaching overlays, drawn after the curve in this order: the locality shading under
 * everything, the compared curve, the curvature comb, a function's overshoot flags, the arc
 * length's equal steps, the slope inspector, the B-spline panel's curve, de Casteljau's construction, and the point the
 * stepper evaluates on top, then the goal of a "make it so" exercise. Each draws only when its
 * toggle in state.view.overlays is on (de Casteljau's construction: while the Forms panel is open; the
 * evaluation point: while the stepper shows step 4's point at ū; the goal: while the exercise is
 * one).
 */
import type { CanvasLayer } from '../../view/layer';
import { arcLengthLayer } from './arc-length';
import { bsplineLayer } from './bspline';
import { combLayer } from './comb';
import { compareLayer } from './compare';
import { deCasteljauLayer } from './de-casteljau';
import { evaluationPointLayer } from './evaluation-point';
import { goalLayer } from './goal';
import { localityLayer } from './locality';
import { overshootLayer } from './overshoot';
import { slopeInspectorLayer } from './slope-inspector';

export const overlayLayers: readonly CanvasLayer[] = [
  localityLayer,
  compareLayer,
  combLayer,
  overshootLayer,
  arcLengthLayer,
  slopeInspectorLayer,
  bsplineLayer,
  deCasteljauLayer,
  evaluationPointLayer,
  goalLayer,
];
