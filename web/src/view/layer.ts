/** A drawing pass on the canvas, in world coordinates, after the curve (overlays for teaching). */

import type { ViewTransform } from '../ui/view-transform';
import type { Frame, ViewContext } from './frame';

export interface CanvasLayer {
  /**
   * Draws with ctx set to CSS-pixel units (device pixel ratio already applied). `context` is the
   * canvas view's own ViewContext: a layer that needs the core (e.g. to solve a second curve) or
   * memory per app instance (keyed by `context.store`) takes it from there, never from a global.
   */
  draw(ctx: CanvasRenderingContext2D, frame: Frame, transform: ViewTransform, context: ViewContext): void;
}
