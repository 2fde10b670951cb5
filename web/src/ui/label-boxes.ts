/**
 * Where the labels drawn on a canvas go (the knot line's, the overlays'): boxes in CSS pixels
 * that stay inside the canvas and never overlap. A label that finds no free place is left out
 * rather than drawn over another one.
 *
 * The boxes each drawing placed are kept on its canvas element (`labelBoxes`, by drawing name),
 * so that a test can check them.
 */

/** A label's box, in CSS pixels from the canvas's top left corner. */
export interface LabelBox {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

/** A canvas with the label boxes of its latest drawings (for tests). */
export type LabelledCanvas = HTMLCanvasElement & { labelBoxes?: Record<string, readonly LabelBox[]> };

/** Whether two boxes share interior points (boxes that only touch do not overlap). */
export function boxesOverlap(a: LabelBox, b: LabelBox): boolean {
  return a.left < b.left + b.width && b.left < a.left + a.width && a.top < b.top + b.height && b.top < a.top + a.height;
}

/**
 * `box` moved the least distance that brings it inside a `width` × `height` canvas; a box larger
 * than the canvas keeps its left or top edge at 0 (the start of the text stays readable).
 */
export function keepInside(box: LabelBox, width: number, height: number): LabelBox {
  const left = Math.max(0, Math.min(box.left, width - box.width));
  const top = Math.max(0, Math.min(box.top, height - box.height));
  return left === box.left && top === box.top ? box : { ...box, left, top };
}

/**
 * Places for a label wanted at `box`, best first: there, then `step` pixels below, above, two
 * steps below, two above, ..., `tries` steps each way.
 */
export function stackedPlaces(box: LabelBox, step: number, tries: number): LabelBox[] {
  const places = [box];
  for (let k = 1; k <= tries; k++) places.push({ ...box, top: box.top + k * step }, { ...box, top: box.top - k * step });
  return places;
}

/**
 * The first of `places`, kept inside the canvas, that overlaps none of `taken`; it is added to
 * `taken`. null when every place is taken: leave the label out.
 */
export function placeLabel(places: readonly LabelBox[], taken: LabelBox[], width: number, height: number): LabelBox | null {
  for (const place of places) {
    const inside = keepInside(place, width, height);
    if (taken.some((other) => boxesOverlap(inside, other))) continue;
    taken.push(inside);
    return inside;
  }
  return null;
}

/**
 * The boxes of the labels placed so far in a canvas's current drawing, shared by every layer that
 * draws on it, so that the labels of different overlays (de Casteljau's over compare's) keep off
 * each other as each one's do. The canvas view starts each drawing with startLabels.
 */
const drawingLabels = new WeakMap<HTMLCanvasElement | OffscreenCanvas, LabelBox[]>();

/** Starts a new drawing of `canvas`: no label placed yet. */
export function startLabels(canvas: HTMLCanvasElement | OffscreenCanvas): void {
  drawingLabels.set(canvas, []);
}

/** The boxes placed so far in the current drawing of `canvas` (placeLabel adds to them). */
export function labelsOf(canvas: HTMLCanvasElement | OffscreenCanvas): LabelBox[] {
  let labels = drawingLabels.get(canvas);
  if (labels === undefined) {
    labels = [];
    drawingLabels.set(canvas, labels);
  }
  return labels;
}

/** Keeps the boxes a drawing placed on its canvas, under `drawing` (for tests). */
export function publishLabelBoxes(canvas: HTMLCanvasElement, drawing: string, boxes: readonly LabelBox[]): void {
  const labelled = canvas as LabelledCanvas;
  labelled.labelBoxes = { ...labelled.labelBoxes, [drawing]: boxes };
}
