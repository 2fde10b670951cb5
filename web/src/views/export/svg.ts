/**
 * The curve as an SVG file: one path of the exact cubic Bézier segments the core computed
 * (Solution.bezier) and the control points as circles; for a handout (`details`) also the x and
 * y axes with ticks at nice steps and their values, the labels P₀, P₁, … and the tangent handles
 * (the segments from B2 of one interval to B1 of the next, as on the canvas). With the B-spline
 * panel in use, also the B-spline (its exact Bézier spans for a polynomial curve of degree 1 to 3,
 * a fine polyline otherwise) and its control polygon, dashed, as the canvas draws them. y points up
 * in the spline's coordinates and down in SVG's, so every y is negated; coordinates keep full
 * precision.
 */

import type { BSplineCurve } from '../../core/bspline';
import { NUMBERS_PER_INTERVAL } from '../../core/layout';
import type { Solution, Vec2 } from '../../core/types';
import { escapeMarkup } from '../../ui/markup';
import { pointLabel } from '../../ui/names';
import { forEachTangentHandle } from '../../ui/scene';
import { niceStep, roundToStepDecimals } from '../../ui/view-transform';

export interface SvgOptions {
  /** Axes with ticks and values, point labels and tangent handles (for printed handouts). */
  readonly details: boolean;
  /** The B-spline panel's curve, drawn beside the Hermite curve with its control polygon (absent: none). */
  readonly bspline?: BSplineCurve | null;
}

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
/** Okabe-Ito bluish green, as the canvas's tangent handles; the axes a neutral grey. */
const TANGENT_COLOUR = '#009e73';
/** Okabe-Ito orange, as the canvas's B-spline (the compare colour). */
const BSPLINE_COLOUR = '#e69f00';
/** The control polygon's dash, in output pixels. */
const POLYGON_DASH = '4 4';
/** Points per span of a B-spline that no Bézier command draws exactly (rational, or degree 4 and 5). */
const BSPLINE_SAMPLES_PER_SPAN = 64;
/** The SVG path commands of a Bézier span of degree 1, 2 and 3. */
const BEZIER_COMMANDS: Readonly<Record<number, string>> = { 1: 'L', 2: 'Q', 3: 'C' };
const AXIS_COLOUR = '#6b7079';
const TEXT_COLOUR = '#1b1d21';
/** Thin strokes of the axes and the handles, in output pixels. */
const THIN_STROKE_PX = 1;
/** About this many ticks along the larger extent. */
const TICKS_PER_EXTENT = 8;
/** Tick length and label size, as fractions of the larger extent. */
const TICK_FRACTION = 0.008;
const FONT_FRACTION = 0.025;
/** A number in its shortest round-trip form, with -0 (a negated y of 0) written 0. */
function svgNumber(value: number): string {
  return Object.is(value, -0) ? '0' : String(value);
}

/** A point's label sits this far (a fraction of the larger extent) up and right of it. */
const LABEL_OFFSET_FRACTION = 0.015;

/** "M x y C ..." of the Bézier segments, y negated; closed curves end with Z. */
export function bezierPath(solution: Solution, closed: boolean): string {
  const { bezier, intervalCount } = solution;
  if (intervalCount === 0) return '';
  const point = (index: number): string => `${svgNumber(bezier[2 * index] ?? 0)} ${svgNumber(-(bezier[2 * index + 1] ?? 0))}`;
  const segments = Array.from({ length: intervalCount }, (_, i) => {
    const base = (NUMBERS_PER_INTERVAL * i) / 2;
    return `C ${point(base + 1)} ${point(base + 2)} ${point(base + 3)}`;
  });
  return `M ${point(0)} ${segments.join(' ')}${closed ? ' Z' : ''}`;
}

/** "x y" of a point, y negated. */
function svgPoint([x, y]: Vec2): string {
  return `${svgNumber(x)} ${svgNumber(-y)}`;
}

/**
 * The path of a B-spline, y negated: its Bézier spans as L, Q or C commands (exact) for a
 * polynomial curve of degree 1 to 3, otherwise BSPLINE_SAMPLES_PER_SPAN points a span joined by L.
 */
export function bsplinePath(curve: BSplineCurve): string {
  const command = BEZIER_COMMANDS[curve.degree];
  if (command === undefined || curve.rational) {
    const [first, ...rest] = curve.sample(BSPLINE_SAMPLES_PER_SPAN);
    return first === undefined ? '' : `M ${svgPoint(first)}${rest.map((point) => ` L ${svgPoint(point)}`).join('')}`;
  }
  const spans = curve.bezierSpans();
  const start = spans[0]?.points[0];
  if (start === undefined) return '';
  return `M ${svgPoint(start)} ${spans.map((span) => `${command} ${span.points.slice(1).map(svgPoint).join(' ')}`).join(' ')}`;
}

/** The B-spline's path and its control polygon (dashed), as the canvas draws them. */
function bsplineSvg(curve: BSplineCurve): string[] {
  const polygon = curve.control.map(svgPoint).join(' ');
  return [
    `  <g class="bspline" fill="none" stroke="${BSPLINE_COLOUR}">`,
    `    <polyline class="control-polygon" points="${polygon}" stroke-width="${THIN_STROKE_PX}" stroke-dasharray="${POLYGON_DASH}" vector-effect="non-scaling-stroke"/>`,
    `    <path class="bspline-curve" d="${bsplinePath(curve)}" stroke-width="${STROKE_PX}" vector-effect="non-scaling-stroke"/>`,
    '  </g>',
  ];
}

/** A standalone SVG document of the curve and its control points (and with `details`, the axes, labels and handles). */
export function curveSvg(
  points: readonly Vec2[],
  solution: Solution,
  closed: boolean,
  title: string,
  options: SvgOptions = { details: false },
): string {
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
  const bspline = options.bspline ?? null;
  // The curve lies in the convex hull of its control points (every weight is positive).
  for (const [x, y] of bspline?.control ?? []) include(x, y);
  if (!Number.isFinite(minX)) {
    minX = minY = 0;
    maxX = maxY = 0;
  }
  const extent = Math.max(maxX - minX, maxY - minY, MIN_EXTENT);
  const margin = MARGIN_FRACTION * extent;
  const width = maxX - minX + 2 * margin;
  const height = maxY - minY + 2 * margin;
  const radius = POINT_RADIUS_FRACTION * extent;
  const circles = points.map(([x, y]) => `    <circle cx="${svgNumber(x)}" cy="${svgNumber(-y)}" r="${svgNumber(radius)}"/>`);
  const details = options.details
    ? [
        ...axesSvg({ minX: minX - margin, maxX: maxX + margin, minY: minY - margin, maxY: maxY + margin }, extent),
        ...handlesSvg(solution, closed),
        ...labelsSvg(points, extent),
      ]
    : [];
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${SVG_WIDTH}" height="${Math.round((SVG_WIDTH * height) / width)}" viewBox="${svgNumber(minX - margin)} ${svgNumber(minY - margin)} ${svgNumber(width)} ${svgNumber(height)}">`,
    `  <title>${escapeMarkup(title)}</title>`,
    ...details,
    ...(bspline === null ? [] : bsplineSvg(bspline)),
    `  <path d="${bezierPath(solution, closed)}" fill="none" stroke="${CURVE_COLOUR}" stroke-width="${STROKE_PX}" vector-effect="non-scaling-stroke"/>`,
    `  <g fill="${POINT_COLOUR}">`,
    ...circles,
    '  </g>',
    '</svg>',
    '',
  ].join('\n');
}

/** The drawing's box in SVG coordinates (y down). */
interface SvgBox {
  readonly minX: number;
  readonly maxX: number;
  readonly minY: number;
  readonly maxY: number;
}

/**
 * The x axis (y = 0) and the y axis (x = 0) across the box, each kept at the box's edge when 0
 * is outside it, with ticks at multiples of a nice step and their values.
 */
function axesSvg(box: SvgBox, extent: number): string[] {
  const step = niceStep(extent / TICKS_PER_EXTENT);
  const tick = TICK_FRACTION * extent;
  const font = FONT_FRACTION * extent;
  const axisY = Math.min(Math.max(0, box.minY), box.maxY);
  const axisX = Math.min(Math.max(0, box.minX), box.maxX);
  const line = (x1: number, y1: number, x2: number, y2: number): string =>
    `    <line x1="${svgNumber(x1)}" y1="${svgNumber(y1)}" x2="${svgNumber(x2)}" y2="${svgNumber(y2)}" vector-effect="non-scaling-stroke"/>`;
  const lines = [line(box.minX, axisY, box.maxX, axisY), line(axisX, box.minY, axisX, box.maxY)];
  const labels: string[] = [];
  for (const value of multiplesWithin(box.minX, box.maxX, step)) {
    lines.push(line(value, axisY - tick, value, axisY + tick));
    if (value !== 0)
      labels.push(
        `    <text x="${svgNumber(value)}" y="${svgNumber(axisY + tick + font)}" text-anchor="middle">${roundToStepDecimals(value, step)}</text>`,
      );
  }
  for (const value of multiplesWithin(box.minY, box.maxY, step)) {
    lines.push(line(axisX - tick, value, axisX + tick, value));
    // SVG's y is the negated spline y: the label shows the spline's.
    if (value !== 0)
      labels.push(
        `    <text x="${svgNumber(axisX - 2 * tick)}" y="${svgNumber(value + font / 3)}" text-anchor="end">${roundToStepDecimals(-value, step)}</text>`,
      );
  }
  return [
    `  <g class="axes" stroke="${AXIS_COLOUR}" stroke-width="${THIN_STROKE_PX}">`,
    ...lines,
    '  </g>',
    `  <g class="axis-values" fill="${AXIS_COLOUR}" font-family="sans-serif" font-size="${svgNumber(font)}">`,
    ...labels,
    '  </g>',
  ];
}

/** The multiples of `step` from `min` to `max`. */
function multiplesWithin(min: number, max: number, step: number): number[] {
  const values: number[] = [];
  for (let k = Math.ceil(min / step); k * step <= max; k++) values.push(k * step);
  return values;
}

/** The tangent handle at each knot, from the solution's Bézier control points. */
function handlesSvg(solution: Solution, closed: boolean): string[] {
  const handles: string[] = [];
  forEachTangentHandle(solution, closed, (_px, _py, beforeX, beforeY, afterX, afterY) => {
    handles.push(
      `    <line x1="${svgNumber(beforeX)}" y1="${svgNumber(-beforeY)}" x2="${svgNumber(afterX)}" y2="${svgNumber(-afterY)}" vector-effect="non-scaling-stroke"/>`,
    );
  });
  return [`  <g class="tangent-handles" stroke="${TANGENT_COLOUR}" stroke-width="${THIN_STROKE_PX}">`, ...handles, '  </g>'];
}

/** P₀, P₁, … above and to the right of each point. */
function labelsSvg(points: readonly Vec2[], extent: number): string[] {
  const font = FONT_FRACTION * extent;
  const offset = LABEL_OFFSET_FRACTION * extent;
  const labels = points.map(([x, y], i) => `    <text x="${svgNumber(x + offset)}" y="${svgNumber(-y - offset)}">${pointLabel(i)}</text>`);
  return [`  <g class="point-labels" fill="${TEXT_COLOUR}" font-family="sans-serif" font-size="${svgNumber(font)}">`, ...labels, '  </g>'];
}
