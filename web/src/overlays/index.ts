import type { CanvasLayer } from '../canvas/layer';

/** The teaching overlays, drawn after the curve in this order. */
export const overlayLayers: readonly CanvasLayer[] = [];
