/**
 * The curve as an SVG file: one path of the exact cubic Bézier segments the core computed
 * (Solution.bezier) and the control points as circles. y points up in the spline's coordinates
 * and down in SVG's, so every y is negated; coordinates keep full precision.
 */
import type { Solution, Vec2 } from '../core/types';
import { escapeMarkup } from './markup';

/** Width of the SVG in CSS pixels; the height follows the curve's aspect ratio. */
const SVG_WIDTH = 800;
/** Margin around the curve, as a fraction of its larger extent. */
const MARGIN_FRACTION = 0.05;
/** Radius of a control point, as a fraction of the larger extent of the drawing. */
const POINT_RADIUS_FRACTION = 0.01;
/** Extent used when everything is at one point, so that the drawing is not zero-sized. */
const MIN_EXTENT = 1;
/** Stroke width in pixels of the output (vector-effect keeps it independent of the viewBox). */
const STROKE_PX = 2;
/** Okabe-Ito blue and vermilion: distinguishable for colour-blind readers, on white and dark. */
const CURVE_COLOUR = '#0072b2';
const POINT_COLOUR = '#d55e00';

const NUMBERS_PER_INTERVAL = 8;

function exact(value: number): string {
  return Object.is(value, -0) ? '0' : String(value);
}

/** "M x y C ..." of the Bézier segments, y negated; closed curves end with Z. */
export function bezierPath(solution: Solution, closed: boolean): string {
  const { bezier, intervalCount } = solution;
  if (intervalCount === 0) return '';
  const point = (index: number): string => `${exact(bezier[2 * index] ?? 0)} ${exact(-(bezier[2 * index + 1] ?? 0))}`;
  const segments = Array.from({ length: intervalCount }, (_, i) => {
    const base = (NUMBERS_PER_INTERVAL * i) / 2;
    return `C ${point(base + 1)} ${point(base + 2)} ${point(base + 3)}`;
  });
  return `M ${point(0)} ${segments.join(' ')}${closed ? ' Z' : ''}`;
}

/** A standalone SVG document of the curve and its control points. */
export function curveSvg(points: readonly Vec2[], solution: Solution, closed: boolean, title: string): string {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  const include = (x: number, y: number): void => {
    minX = Math.min(minX, x);
    maxX = Math.max(maxX, x);
    minY = Math.min(minY, -y);
    maxY = Math.max(maxY, -y);
  };
  for (const [x, y] of points) include(x, y);
  for (let i = 0; i + 1 < solution.bezier.length; i += 2) include(solution.bezier[i] ?? 0, solution.bezier[i + 1] ?? 0);
  if (!Number.isFinite(minX)) {
    minX = minY = 0;
    maxX = maxY = 0;
  }
  const extent = Math.max(maxX - minX, maxY - minY, MIN_EXTENT);
  const margin = MARGIN_FRACTION * extent;
  const width = maxX - minX + 2 * margin;
  const height = maxY - minY + 2 * margin;
  const radius = POINT_RADIUS_FRACTION * extent;
  const circles = points.map(([x, y]) => `    <circle cx="${exact(x)}" cy="${exact(-y)}" r="${exact(radius)}"/>`);
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${SVG_WIDTH}" height="${Math.round((SVG_WIDTH * height) / width)}" viewBox="${exact(minX - margin)} ${exact(minY - margin)} ${exact(width)} ${exact(height)}">`,
    `  <title>${escapeMarkup(title)}</title>`,
    `  <path d="${bezierPath(solution, closed)}" fill="none" stroke="${CURVE_COLOUR}" stroke-width="${STROKE_PX}" vector-effect="non-scaling-stroke"/>`,
    `  <g fill="${POINT_COLOUR}">`,
    ...circles,
    '  </g>',
    '</svg>',
    '',
  ].join('\n');
}
