/** A drawing pass on the canvas, in world coordinates, after the curve (overlays for teaching). */
import type { Frame } from '../app/frame';

/** World (spline) coordinates to CSS pixels of the canvas: screen = world * scale + offset, y up. */
export interface ViewTransform {
  /** CSS pixels per world unit. */
  readonly scale: number;
  /** Screen position (CSS pixels) of the world origin. */
  readonly offsetX: number;
  readonly offsetY: number;
  toScreen(x: number, y: number): readonly [number, number];
  toWorld(sx: number, sy: number): readonly [number, number];
}

export interface CanvasLayer {
  /** Draws with ctx set to CSS-pixel units (device pixel ratio already applied). */
  draw(ctx: CanvasRenderingContext2D, frame: Frame, transform: ViewTransform): void;
}
