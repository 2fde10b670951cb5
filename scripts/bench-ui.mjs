/**
 * The editor's frame budget, measured in headless Chromium (`npm run bench:ui`).
 *
 * It builds the app for production (into a temporary directory) and serves it. For each case
 * (50 and 10,000 points with every panel open, with the side column at its top and scrolled to
 * the stepper and the plots; 10,000 points with every panel closed) it opens the app, loads the
 * points, fits the view, then drags the middle point with the mouse along a circle, one animation
 * frame per move. The app's frame loop reports, per frame (SplineLab.observeTiming,
 * performance.now() around each part):
 *   solve     the one core.solve() call
 *   canvas    the canvas view's render (drawing the curve, handles, points)
 *   panels    the side panels' renders (points, coefficients, matrix, stepper, plots, share)
 *   other     every other view: the controls, the knot line, the insight controls, the
 *             description, the Listen section, the exercise, ... (each listed)
 *   layout    style and layout forced right after the renders (what the DOM changes cost)
 *   frame     solve, every render and the layout (the canvas raster comes on top)
 * and, outside the frames, each idle callback the app ran during the drag (the stepper typesets
 * numbers that changed in idle time), timed by wrapping requestIdleCallback;
 * and, in the same page on the same canvas, the floor that drawing could reach: d3-shape's
 * curveNatural computing and stroking the same points (mapped to the same screen coordinates),
 * timed the same way. Beside it, like for like, the app's own curve pass alone (strokeCurve of
 * web/src/views/canvas/draw.ts, built for the page): the background and the curve's one path from the
 * frame's Bézier points, without the grid, tangents and points of the full canvas pass. Every
 * drawing is timed twice: recording the canvas commands, and with the rasterization forced by
 * reading one pixel back (getImageData), since Chromium records 2D canvas commands and
 * rasterizes them later.
 *
 * Targets: canvas within 1.5× of the floor; the whole frame's p95 under 8 ms (a 120 Hz display's
 * frame) in every case. With --json, one JSON object `{ "cases": [{ "name", "frames", "solve",
 * "canvas", "canvas_raster", "curve", "curve_raster", "panels", "frame", "floor", "floor_raster" }] }`
 * (each { "p50", "p95", "max" } in ms) instead of the tables.
 * Timing on a shared machine varies: run it on a quiet one, and read the numbers, not one run.
 */
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { build } from 'vite';
import { CHROMIUM_FLAGS, chromiumPath } from './lib/chromium.mjs';
import { serveStatic } from './lib/static-server.mjs';

const REPO_ROOT = fileURLToPath(new URL('../', import.meta.url));
const VITE_CONFIG = fileURLToPath(new URL('../vite.config.ts', import.meta.url));
const D3_SCRIPTS = ['node_modules/d3-path/dist/d3-path.min.js', 'node_modules/d3-shape/dist/d3-shape.min.js'];
/** The app's canvas drawing, built as a script for the page, where it is this global. */
const DRAW_MODULE = fileURLToPath(new URL('../web/src/views/canvas/draw.ts', import.meta.url));
const DRAW_GLOBAL = 'splineLabDraw';

const VIEWPORT = { width: 1280, height: 800 };
const NO_CONTENT = 204;
const CROSS_ORIGIN_ISOLATION = { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' };
/** Frames of the drag, and of the floor's drawing loop. */
const DRAG_FRAMES = 120;
/** Frames at the start of each run that are not counted (JIT warm-up). */
const WARM_UP_FRAMES = 10;
/** The drag's circle, in CSS pixels. */
const DRAG_RADIUS_PX = 60;
const ALL_PANELS = ['points', 'coefficients', 'matrix', 'stepper', 'plots'];
const SIDE_SLOTS = new Set(['points', 'coefficients', 'matrix', 'stepper', 'plots', 'share']);

/** The stepper's forward elimination of the middle row (sub-step n + i of stage 3): numbers the drag changes. */
const eliminationOfMiddleRow = (n) => ({ stage: 3, index: n + Math.floor(n / 2) });

const CASES = [
  { name: '50 points, every panel open', points: 50, panels: ALL_PANELS, frameTarget: 8 },
  // The panels below the fold on screen instead: the stepper at a step that the drag changes, and the plots.
  {
    name: '50 points, every panel open, scrolled to the stepper and plots',
    points: 50,
    panels: ALL_PANELS,
    scrollTo: 'stepper',
    step: eliminationOfMiddleRow(50),
    frameTarget: 8,
  },
  { name: '10,000 points, every panel open', points: 10_000, panels: ALL_PANELS, frameTarget: 8 },
  {
    name: '10,000 points, every panel open, scrolled to the stepper and plots',
    points: 10_000,
    panels: ALL_PANELS,
    scrollTo: 'stepper',
    step: eliminationOfMiddleRow(10_000),
    frameTarget: 8,
  },
  // The editor alone (canvas, controls, knot line): what the panels add is the difference.
  { name: '10,000 points, every panel closed', points: 10_000, panels: [], frameTarget: 8 },
];
/** Our canvas drawing may take at most this many times the d3 floor. */
const FLOOR_RATIO_TARGET = 1.5;

/** n points along a smooth wave over x in [−10, 10]: y = 2 sin(0.9x) + 0.6 cos(2.3x). */
function wave(n) {
  return Array.from({ length: n }, (_, i) => {
    const x = -10 + (20 * i) / (n - 1);
    return [x, 2 * Math.sin(0.9 * x) + 0.6 * Math.cos(2.3 * x)];
  });
}

function percentile(sorted, p) {
  if (sorted.length === 0) return NaN;
  const index = Math.min(sorted.length - 1, Math.ceil((p / 100) * sorted.length) - 1);
  return sorted[Math.max(index, 0)];
}

function summary(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return { p50: percentile(sorted, 50), p95: percentile(sorted, 95), max: sorted[sorted.length - 1] ?? NaN };
}

const ms = (value) => (Number.isFinite(value) ? value.toFixed(2).padStart(7) : '      —');

function row(label, values) {
  const { p50, p95, max } = summary(values);
  return `  ${label.padEnd(26)} ${ms(p50)} ${ms(p95)} ${ms(max)}`;
}

async function runCase(browser, url, benchCase) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  // Chromium asks for /favicon.ico on its own; the app links none.
  await context.route('**/favicon.ico', (route) => route.fulfill({ status: NO_CONTENT }));
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('spline-lab')?.splineLab !== undefined);

  // Load the points and panels, fit the view, and start recording frame timings.
  const points = wave(benchCase.points);
  await page.evaluate(
    ({ points, panels, step, scrollTo }) => {
      const root = document.getElementById('spline-lab');
      const lab = root.splineLab;
      lab.store.update((state) => ({
        ...state,
        curve: { ...state.curve, points, parametrization: 'uniform', family: 'natural', end: 'natural', closed: false },
        view: { ...state.view, panels, step: step ?? state.view.step, selectedPoint: null, selectedInterval: null },
      }));
      lab.flush();
      root.querySelector('button[aria-label="Fit the view to the points"]').click();
      lab.flush();
      if (scrollTo !== undefined) {
        const side = root.querySelector('[data-region="side"]');
        side.scrollTop += root.querySelector(`[data-slot="${scrollTo}"]`).getBoundingClientRect().top - side.getBoundingClientRect().top;
      }
      window.benchFrames = [];
      window.benchIdle = [];
      const requestIdle = window.requestIdleCallback.bind(window);
      window.requestIdleCallback = (callback, options) =>
        requestIdle((deadline) => {
          const started = performance.now();
          try {
            callback(deadline);
          } finally {
            window.benchIdle.push(performance.now() - started);
          }
        }, options);
      lab.observeTiming((timing) => {
        const started = performance.now();
        void root.offsetHeight; // style and layout of what the views changed
        const layout = performance.now() - started;
        const canvas = timing.views.find(([slot]) => slot === 'canvas')?.[1] ?? 0;
        const canvasElement = root.querySelector('[data-testid="spline-canvas"]');
        const rasterStarted = performance.now();
        canvasElement.getContext('2d').getImageData(0, 0, 1, 1);
        const raster = performance.now() - rasterStarted;
        window.benchFrames.push({ solve: timing.solve, views: timing.views, canvas, layout, raster });
      });
    },
    { points, panels: benchCase.panels, step: benchCase.step, scrollTo: benchCase.scrollTo },
  );

  // Drag the middle point around a circle, one frame per move.
  const middle = Math.floor(points.length / 2);
  const start = await page.evaluate((index) => {
    const root = document.getElementById('spline-lab');
    const canvas = root.querySelector('[data-testid="spline-canvas"]');
    const rect = canvas.getBoundingClientRect();
    const [sx, sy] = canvas.viewTransform.toScreen(...root.splineLab.store.state.curve.points[index]);
    return [rect.left + sx, rect.top + sy];
  }, middle);
  const nextFrame = () => page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => resolve())));
  await page.mouse.move(start[0], start[1]);
  await page.mouse.down();
  for (let frame = 0; frame <= DRAG_FRAMES + WARM_UP_FRAMES; frame++) {
    const angle = (2 * Math.PI * frame) / DRAG_FRAMES;
    await page.mouse.move(start[0] + DRAG_RADIUS_PX * Math.sin(angle), start[1] + DRAG_RADIUS_PX * (1 - Math.cos(angle)));
    await nextFrame();
  }
  await page.mouse.up();
  await nextFrame();
  const frames = (await page.evaluate(() => window.benchFrames)).filter((frame) => frame.solve !== null).slice(WARM_UP_FRAMES);
  const idle = await page.evaluate(() => window.benchIdle);
  const isolated = await page.evaluate(() => crossOriginIsolated);

  // The floor: d3's curveNatural on the same points, same canvas, same transform; and our own
  // curve pass alone, from the Bézier points of the last frame, timed in the same loop.
  for (const script of D3_SCRIPTS) await page.addScriptTag({ content: await readFile(new URL(script, `file://${REPO_ROOT}`), 'utf8') });
  await page.addScriptTag({ content: drawScript });
  const timeDrawing = (drawing) =>
    page.evaluate(
      ({ frames, warmUp, drawing, drawGlobal }) =>
        new Promise((resolve) => {
          const root = document.getElementById('spline-lab');
          const lab = root.splineLab;
          lab.observeTiming(null);
          const canvas = root.querySelector('[data-testid="spline-canvas"]');
          const ctx = canvas.getContext('2d');
          const transform = canvas.viewTransform;
          const width = canvas.getBoundingClientRect().width;
          const height = canvas.getBoundingClientRect().height;
          const ratio = canvas.width / width;
          const points = lab.store.state.curve.points;
          const bezier = lab.frame.solution.bezier;
          const line = window.d3.line().curve(window.d3.curveNatural).context(ctx);
          const { strokeCurve } = window[drawGlobal];
          const colour = '#0072b2';
          const record = [];
          const raster = [];
          let frame = 0;
          const step = () => {
            const started = performance.now();
            ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
            ctx.fillStyle = '#ffffff';
            ctx.fillRect(0, 0, width, height);
            if (drawing === 'd3') {
              const screen = points.map(([x, y]) => transform.toScreen(x, y));
              ctx.beginPath();
              line(screen);
              ctx.lineWidth = 2.25;
              ctx.strokeStyle = colour;
              ctx.stroke();
            } else {
              strokeCurve(ctx, bezier, transform, width, height, colour);
            }
            const drawn = performance.now();
            ctx.getImageData(0, 0, 1, 1);
            const flushed = performance.now();
            if (frame >= warmUp) {
              record.push(drawn - started);
              raster.push(flushed - drawn);
            }
            frame++;
            if (frame < frames + warmUp) requestAnimationFrame(step);
            else resolve({ record, raster });
          };
          requestAnimationFrame(step);
        }),
      { frames: DRAG_FRAMES, warmUp: WARM_UP_FRAMES, drawing, drawGlobal: DRAW_GLOBAL },
    );
  const floor = await timeDrawing('d3');
  const curveAlone = await timeDrawing('ours');
  await context.close();

  const sideTime = (frame) => frame.views.filter(([slot]) => SIDE_SLOTS.has(slot)).reduce((sum, [, time]) => sum + time, 0);
  const otherTime = (frame) =>
    frame.views.filter(([slot]) => slot !== 'canvas' && !SIDE_SLOTS.has(slot)).reduce((sum, [, time]) => sum + time, 0);
  const total = (frame) => frame.solve + frame.views.reduce((sum, [, time]) => sum + time, 0) + frame.layout;
  return {
    frames: frames.length,
    isolated,
    errors,
    solve: frames.map((frame) => frame.solve),
    canvas: frames.map((frame) => frame.canvas),
    canvasRaster: frames.map((frame) => frame.canvas + frame.raster),
    panels: frames.map(sideTime),
    other: frames.map(otherTime),
    layout: frames.map((frame) => frame.layout),
    frame: frames.map(total),
    idle,
    perSlot: Object.fromEntries((frames[0]?.views ?? []).map(([slot], i) => [slot, frames.map((frame) => frame.views[i][1])])),
    floor: floor.record,
    floorRaster: floor.record.map((time, i) => time + floor.raster[i]),
    curve: curveAlone.record,
    curveRaster: curveAlone.record.map((time, i) => time + curveAlone.raster[i]),
  };
}

const outDir = await mkdtemp(join(tmpdir(), 'spline-lab-bench-'));
// The production build with the tests' hook kept (web/src/app/test-hook.ts, HOOK_MODE): the benchmark drives the app through it.
await build({ configFile: VITE_CONFIG, mode: 'instrumented', logLevel: 'error', clearScreen: false, build: { outDir, emptyOutDir: true } });
const drawOutDir = await mkdtemp(join(tmpdir(), 'spline-lab-bench-draw-'));
await build({
  configFile: false,
  logLevel: 'error',
  clearScreen: false,
  build: {
    outDir: drawOutDir,
    emptyOutDir: true,
    lib: { entry: DRAW_MODULE, formats: ['iife'], name: DRAW_GLOBAL, fileName: () => 'draw.js' },
  },
});
const drawScript = await readFile(join(drawOutDir, 'draw.js'), 'utf8');
await rm(drawOutDir, { recursive: true, force: true });
// Cross-origin isolation gives performance.now() a 5 µs resolution instead of 100 µs.
const server = await serveStatic({ root: outDir, headers: CROSS_ORIGIN_ISOLATION });
const url = server.url;
const browser = await chromium.launch({ executablePath: chromiumPath(), args: [...CHROMIUM_FLAGS], headless: true });
let failed = false;
const asJson = process.argv.includes('--json');
/** Each case's figures for --json. */
const cases = [];
/** The table's lines, or nothing with --json. */
const say = (line) => {
  if (!asJson) console.log(line);
};
try {
  say(
    `Spline Lab UI benchmark: headless Chromium ${browser.version()}, ${VIEWPORT.width}×${VIEWPORT.height}, ${DRAG_FRAMES} frames of a mouse drag per case.`,
  );
  for (const benchCase of CASES) {
    const result = await runCase(browser, url, benchCase);
    cases.push({
      name: benchCase.name,
      frames: result.frames,
      solve: summary(result.solve),
      canvas: summary(result.canvas),
      canvas_raster: summary(result.canvasRaster),
      curve: summary(result.curve),
      curve_raster: summary(result.curveRaster),
      panels: summary(result.panels),
      frame: summary(result.frame),
      floor: summary(result.floor),
      floor_raster: summary(result.floorRaster),
    });
    say(`\n${benchCase.name} (${result.frames} frames measured; timer resolution ${result.isolated ? '5 µs' : '100 µs'})`);
    say(`  ${'per frame, ms'.padEnd(26)} ${'p50'.padStart(7)} ${'p95'.padStart(7)} ${'max'.padStart(7)}`);
    say(row('solve (wasm)', result.solve));
    say(row('canvas: record', result.canvas));
    say(row('canvas: record + raster', result.canvasRaster));
    say(row('  curve alone: record', result.curve));
    say(row('  curve alone: + raster', result.curveRaster));
    say(row('panels', result.panels));
    for (const [slot, times] of Object.entries(result.perSlot)) if (SIDE_SLOTS.has(slot)) say(row(`  ${slot}`, times));
    say(row('other views', result.other));
    for (const [slot, times] of Object.entries(result.perSlot))
      if (slot !== 'canvas' && !SIDE_SLOTS.has(slot)) say(row(`  ${slot}`, times));
    say(row('layout', result.layout));
    say(row('whole frame', result.frame));
    say(row(`idle callbacks (${result.idle.length})`, result.idle));
    say(row('d3 curveNatural: record', result.floor));
    say(row('d3 curveNatural: + raster', result.floorRaster));
    const ratios = (ours, oursRaster) => {
      const recorded = summary(ours).p50 / summary(result.floor).p50;
      const rastered = summary(oursRaster).p50 / summary(result.floorRaster).p50;
      return `${recorded.toFixed(2)}× recorded, ${rastered.toFixed(2)}× with raster`;
    };
    const frameP95 = summary(result.frame).p95;
    say(`  canvas / floor (p50): ${ratios(result.canvas, result.canvasRaster)} (target ≤ ${FLOOR_RATIO_TARGET}×)`);
    say(`  curve alone / floor (p50): ${ratios(result.curve, result.curveRaster)}`);
    say(`  whole frame p95: ${frameP95.toFixed(2)} ms (target < ${benchCase.frameTarget} ms)`);
    if (result.errors.length > 0) console.error(`  page errors: ${result.errors.join(' | ')}`);
    if (result.frames === 0 || result.errors.length > 0) failed = true;
  }
  if (asJson) console.log(JSON.stringify({ cases }, null, 2));
} finally {
  await browser.close();
  await server.close();
  await rm(outDir, { recursive: true, force: true });
}
process.exitCode = failed ? 1 : 0;
