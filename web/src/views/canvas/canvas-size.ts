/**
 * Keeps a canvas's backing store at its CSS box times the device pixel ratio, so that drawing is
 * crisp at any zoom level and on any screen; shared by the canvas view and the knot line.
 */

/** The size of a canvas in CSS pixels and the device pixels per CSS pixel of its backing store. */
export interface CanvasSize {
  readonly width: number;
  readonly height: number;
  readonly pixelRatio: number;
}

/**
 * Calls `onResize` (before the next paint) whenever the canvas's CSS box or the device pixel
 * ratio changes, after setting canvas.width and canvas.height to match; returns the function that
 * stops observing. A box of zero size (e.g. hidden) is not reported.
 */
export function observeCanvasSize(canvas: HTMLCanvasElement, onResize: (size: CanvasSize) => void): () => void {
  const observer = new ResizeObserver((entries) => {
    const entry = entries[entries.length - 1];
    if (entry === undefined) return;
    const box = entry.contentBoxSize[0];
    const width = box?.inlineSize ?? entry.contentRect.width;
    const height = box?.blockSize ?? entry.contentRect.height;
    if (width === 0 || height === 0) return;
    // device-pixel-content-box is exact (no rounding guesses); older engines only have the ratio.
    const devicePixels = entry.devicePixelContentBoxSize?.[0];
    const deviceWidth = devicePixels?.inlineSize ?? Math.round(width * devicePixelRatio);
    const deviceHeight = devicePixels?.blockSize ?? Math.round(height * devicePixelRatio);
    canvas.width = deviceWidth;
    canvas.height = deviceHeight;
    onResize({ width, height, pixelRatio: deviceWidth / width });
  });
  try {
    observer.observe(canvas, { box: 'device-pixel-content-box' });
  } catch {
    observer.observe(canvas);
  }
  return () => observer.disconnect();
}
