/**
 * One solve per frame, in Chromium: with every panel open, an edit makes exactly one wasm solve
 * (two with compare on: the compared curve), reading every part of the frame's solutions
 * afterwards makes none, and a frame that only moves the hover makes none; nor does a change of
 * the view alone (a selection, a stepper step, a panel or an overlay toggled): the frame solves
 * only when the state's curve, or compare's setting, is a new object. Counted at the wasm
 * boundary (core's wasmSolveCount), so that a solve hidden anywhere in a view would show.
 *
 * And no more rendering than the change asks for: a change of the view writes to the page only in
 * the views that show it (DOM changes counted per slot), and the canvas redraws only around what
 * moved: a mark painted on it far away survives a drag's frames, and after the drop its picture is
 * the one a whole redraw gives (at 50 and 10,000 points; screenshots in tests/artifacts/).
 */

import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { ALL_PANELS } from '../../web/src/state/state';
import { ARTIFACTS_DIR, afterFrames, appState, devUrl, pageXY, setAppState, setViewState, withPage } from './harness';

const DESKTOP = { width: 1400, height: 900 };

type Lab = HTMLElement & { splineLab: SplineLab };

/** The wasm solves made by an edit of P1 (and the frame it schedules), then by reading the whole frame, then by a hover. */
async function solvesOfOneEdit(page: Page): Promise<{ edit: number; reading: number; hover: number }> {
  await page.waitForFunction(() => (document.getElementById('spline-lab') as Lab | null)?.splineLab !== undefined);
  // The app's own core module (the dev server serves one instance, which the app uses: so these pages are the dev server's); a string, so that Vitest leaves the import alone.
  await page.evaluate(`import('/src/core/index.ts').then((core) => { window.wasmSolveCount = core.wasmSolveCount; })`);
  return page.evaluate(async () => {
    const { wasmSolveCount } = window as unknown as { wasmSolveCount: () => number };
    const lab = (document.getElementById('spline-lab') as Lab).splineLab;
    // Every panel has rendered the latest frame once a frame has been drawn and the page has been
    // idle after it (some panels render in idle time, or when an intersection observer, run with
    // the frame, finds them near the viewport).
    const settled = () => new Promise((resolve) => requestAnimationFrame(() => requestIdleCallback(resolve)));
    lab.flush();
    await settled();
    const before = wasmSolveCount();
    lab.store.update((state) => ({
      ...state,
      curve: { ...state.curve, points: state.curve.points.map((p, i) => (i === 1 ? ([p[0] + 0.25, p[1]] as const) : p)) },
    }));
    lab.flush();
    await settled();
    const afterEdit = wasmSolveCount();
    const { solution, compare } = lab.frame;
    const parts = [
      solution.knots,
      solution.slopes,
      solution.coefficients,
      solution.bezier,
      solution.system?.steps.pivot,
      compare?.solution?.bezier,
    ];
    for (const part of parts) void part?.length;
    const afterReading = wasmSolveCount();
    const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement;
    const box = canvas.getBoundingClientRect();
    canvas.dispatchEvent(
      new PointerEvent('pointermove', {
        clientX: box.left + box.width / 2,
        clientY: box.top + box.height / 2,
        pointerType: 'mouse',
        bubbles: true,
      }),
    );
    lab.flush();
    await settled();
    return { edit: afterEdit - before, reading: afterReading - afterEdit, hover: wasmSolveCount() - afterReading };
  });
}

/** The named state changes the test applies in the page, from the app's own modules. */
interface StateChanges {
  selectPoint: typeof import('../../web/src/state/selection').selectPoint;
  togglePanel: typeof import('../../web/src/state/selection').togglePanel;
  setOverlays: typeof import('../../web/src/state/settings').setOverlays;
  setTension: typeof import('../../web/src/state/settings').setTension;
  goToStep: typeof import('../../web/src/state/derivation').goToStep;
}

/** The wasm solves of each change, each applied as the views apply it and flushed in its own frame. */
async function solvesOfEachChange(page: Page): Promise<Record<string, number>> {
  await page.waitForFunction(() => (document.getElementById('spline-lab') as Lab | null)?.splineLab !== undefined);
  // Strings, so that Vitest leaves the imports alone: the dev server's one instance of each module.
  await page.evaluate(`Promise.all([
    import('/src/core/index.ts'), import('/src/state/selection.ts'), import('/src/state/settings.ts'), import('/src/state/derivation.ts'),
  ]).then(([core, selection, settings, derivation]) => {
    window.wasmSolveCount = core.wasmSolveCount;
    window.stateChanges = { ...selection, ...settings, ...derivation };
  })`);
  return page.evaluate(() => {
    const { wasmSolveCount, stateChanges: change } = window as unknown as { wasmSolveCount: () => number; stateChanges: StateChanges };
    const lab = (document.getElementById('spline-lab') as Lab).splineLab;
    lab.flush();
    const solved = () => ({ curve: lab.frame.solvedCurve, solution: lab.frame.solution });
    const changes: [string, Parameters<typeof lab.store.update>[0], boolean][] = [
      ['select a point', (state) => change.selectPoint(state, 2), false],
      ['a stepper step', (state) => change.goToStep(state, { stage: 3, index: 1 }, solved()), false],
      ['close a panel', (state) => change.togglePanel(state, 'points'), false],
      ['open it again', (state) => change.togglePanel(state, 'points'), false],
      ['close the matrix and the stepper', (state) => change.togglePanel(change.togglePanel(state, 'matrix'), 'stepper'), false],
      ['open them again', (state) => change.togglePanel(change.togglePanel(state, 'matrix'), 'stepper'), false],
      ['the comb on', (state) => change.setOverlays(state, { comb: true }), false],
      ['the tension', (state) => change.setTension(state, 0.25), true],
    ];
    const counts: Record<string, number> = {};
    for (const [name, edit, history] of changes) {
      const before = wasmSolveCount();
      lab.store.update(edit, { history });
      lab.flush();
      counts[name] = wasmSolveCount() - before;
    }
    return counts;
  });
}

describe('one solve per frame', () => {
  test('a selection, a stepper step, a panel or an overlay toggled: no solve; an edit of the curve: one', async () => {
    await withPage({ url: devUrl(`#panels=${ALL_PANELS.join(',')}&method=natural`), viewport: DESKTOP }, async ({ page }) => {
      expect(await solvesOfEachChange(page)).toEqual({
        'select a point': 0,
        'a stepper step': 0,
        'close a panel': 0,
        'open it again': 0,
        // The system computed for them stays while they are closed: opening them needs no solve.
        'close the matrix and the stepper': 0,
        'open them again': 0,
        'the comb on': 0,
        'the tension': 1,
      });
    });
  });

  test('every panel open: an edit is one wasm solve, reading the frame none, a hover none', async () => {
    await withPage(
      { url: devUrl(`#panels=${ALL_PANELS.join(',')}&method=natural&end=not-a-knot`), viewport: DESKTOP },
      async ({ page }) => {
        expect(await solvesOfOneEdit(page)).toEqual({ edit: 1, reading: 0, hover: 0 });
      },
    );
  });

  test('with compare on: two, the curve and the compared curve', async () => {
    const url = `#panels=${ALL_PANELS.join(',')}&compare=natural,natural,chordal&overlays=comb,slope-inspector`;
    await withPage({ url: devUrl(url), viewport: DESKTOP }, async ({ page }) => {
      expect(await solvesOfOneEdit(page)).toEqual({ edit: 2, reading: 0, hover: 0 });
    });
  });

  test('the core computes the system only while a view that shows it is open', async () => {
    await withPage({ url: devUrl('#panels=points,coefficients&method=natural'), viewport: DESKTOP }, async ({ page }) => {
      const hasSystem = () =>
        page.evaluate(() => {
          const lab = (document.getElementById('spline-lab') as Lab).splineLab;
          lab.flush();
          return lab.frame.solution.system !== null;
        });
      await page.waitForFunction(() => (document.getElementById('spline-lab') as Lab | null)?.splineLab !== undefined);
      expect(await hasSystem()).toBe(false);
      await page.getByTestId('matrix').getByRole('button', { name: 'System for the slopes' }).click();
      expect(await hasSystem()).toBe(true);
    });
  });
});

/** n points along a smooth wave over x in [−10, 10] (scripts/bench-ui.mjs drags the same). */
function wave(n: number): [number, number][] {
  return Array.from({ length: n }, (_, i) => {
    const x = -10 + (20 * i) / (n - 1);
    return [x, 2 * Math.sin(0.9 * x) + 0.6 * Math.cos(2.3 * x)];
  });
}

const CANVAS = '[data-testid="spline-canvas"]';

/** Keeps the canvas's pixels in the page under `name`. */
async function keepPixels(page: Page, name: string): Promise<void> {
  await page.locator(CANVAS).evaluate((canvas, key) => {
    const surface = canvas as HTMLCanvasElement;
    const data = (surface.getContext('2d') as CanvasRenderingContext2D).getImageData(0, 0, surface.width, surface.height).data;
    Object.assign(window, { [`pixels-${key}`]: data });
  }, name);
}

/**
 * The pixels of those kept as `a` and `b` (a canvas `width` device pixels wide) where a channel
 * differs by more than `levels`, but the mark's (0, 0): how many, and their box in device pixels.
 */
function differingPixels(
  page: Page,
  a: string,
  b: string,
  width: number,
  levels: number,
): Promise<{ count: number; box: number[] | null }> {
  return page.evaluate(
    ([first, second, columns, most]) => {
      const kept = window as unknown as Record<string, Uint8ClampedArray>;
      const [x, y] = [kept[`pixels-${first}`] as Uint8ClampedArray, kept[`pixels-${second}`] as Uint8ClampedArray];
      if (x.length !== y.length) return { count: Math.max(x.length, y.length) / 4, box: null };
      let count = 0;
      const box = [Number.POSITIVE_INFINITY, Number.POSITIVE_INFINITY, -1, -1];
      for (let pixel = 1; pixel < x.length / 4; pixel++) {
        let differs = false;
        for (let channel = 4 * pixel; channel < 4 * pixel + 4; channel++)
          differs ||= Math.abs((x[channel] as number) - (y[channel] as number)) > most;
        if (!differs) continue;
        count++;
        const [px, py] = [pixel % columns, Math.floor(pixel / columns)];
        box[0] = Math.min(box[0] as number, px);
        box[1] = Math.min(box[1] as number, py);
        box[2] = Math.max(box[2] as number, px);
        box[3] = Math.max(box[3] as number, py);
      }
      return { count, box: count === 0 ? null : box };
    },
    [a, b, width, levels] as const,
  );
}

/** Whether the canvas's top-left device pixel is pure red (the mark the test paints there). */
function markIsThere(page: Page): Promise<boolean> {
  return page.locator(CANVAS).evaluate((canvas) => {
    const [r, g, b] = (canvas as HTMLCanvasElement).getContext('2d')?.getImageData(0, 0, 1, 1).data ?? [];
    return r === 255 && g === 0 && b === 0;
  });
}

/** Draws the whole canvas again: a new palette (the colour scheme changes and back) draws it whole. */
async function redrawWhole(page: Page): Promise<void> {
  await page.emulateMedia({ colorScheme: 'dark' });
  await afterFrames(page);
  await page.emulateMedia({ colorScheme: 'light' });
  await afterFrames(page);
}

describe('the canvas redraws what moved', () => {
  for (const count of [50, 10_000]) {
    test(`${count} points: a drag redraws only around what moved, and after the drop the picture is a whole redraw's`, async () => {
      await withPage({ viewport: DESKTOP }, async ({ page }) => {
        await appState(page);
        await setAppState(page, {
          points: wave(count),
          family: 'natural',
          end: 'natural',
          parametrization: 'uniform',
          closed: false,
          panels: [],
          selectedPoint: null,
        });
        await page.getByRole('button', { name: 'Fit the view to the points' }).click();
        await afterFrames(page);
        const middle = Math.floor(count / 2);
        const [x, y] = wave(count)[middle] as [number, number];
        const start = await pageXY(page, x, y);
        await page.mouse.move(...start);
        await page.mouse.down();
        // A mark on the canvas, far from the point: a frame that redraws only around what moved leaves it.
        await page.locator(CANVAS).evaluate((canvas) => {
          const ctx = (canvas as HTMLCanvasElement).getContext('2d') as CanvasRenderingContext2D;
          ctx.save();
          ctx.setTransform(1, 0, 0, 1, 0, 0);
          ctx.fillStyle = '#ff0000';
          ctx.fillRect(0, 0, 1, 1);
          ctx.restore();
        });
        for (let step = 1; step <= 12; step++) {
          const angle = (2 * Math.PI * step) / 12;
          await page.mouse.move(start[0] + 40 * Math.sin(angle), start[1] + 40 * (1 - Math.cos(angle)) + 30);
          await afterFrames(page, 1);
        }
        expect(await markIsThere(page)).toBe(true);
        await page.mouse.up();
        await afterFrames(page);
        mkdirSync(ARTIFACTS_DIR, { recursive: true });
        await page.locator(CANVAS).screenshot({ path: `${ARTIFACTS_DIR}canvas-after-drag-${count}.png` });
        await keepPixels(page, 'dropped');
        await redrawWhole(page);

        expect(await markIsThere(page)).toBe(false);
        await page.locator(CANVAS).screenshot({ path: `${ARTIFACTS_DIR}canvas-whole-${count}.png` });
        await keepPixels(page, 'whole');
        // Every pixel but the mark's (which only the whole redraw paints over) is the same. At
        // 10,000 points the curve's path in the redrawn box starts where the box does, and the
        // antialiasing of its subpixel segments differs by up to 3 levels of 255 in a few pixels.
        const width = await page.locator(CANVAS).evaluate((canvas) => (canvas as HTMLCanvasElement).width);
        expect(await differingPixels(page, 'dropped', 'whole', width, count > 50 ? 4 : 0)).toEqual({ count: 0, box: null });
      });
    });
  }
});

/**
 * Starts counting, per slot of the app, the DOM changes (mutation records) made from now on: what
 * a view writes when it renders again (readRenders).
 */
async function countRenders(page: Page): Promise<void> {
  await page.evaluate(() => {
    const counts: Record<string, number> = {};
    const observers: MutationObserver[] = [];
    for (const slot of document.querySelectorAll<HTMLElement>('#spline-lab [data-slot]')) {
      const name = slot.dataset.slot as string;
      counts[name] = 0;
      const observer = new MutationObserver((records) => {
        counts[name] = (counts[name] ?? 0) + records.length;
      });
      observer.observe(slot, { subtree: true, childList: true, attributes: true, characterData: true });
      observers.push(observer);
    }
    Object.assign(window, { renderCounts: counts, renderObservers: observers });
  });
}

/** The slots that changed their DOM since countRenders, once the frame and the idle work after it are done. */
async function renderedSlots(page: Page): Promise<string[]> {
  return page.evaluate(async () => {
    await new Promise((resolve) => requestAnimationFrame(() => requestIdleCallback(resolve)));
    const { renderCounts, renderObservers } = window as unknown as {
      renderCounts: Record<string, number>;
      renderObservers: MutationObserver[];
    };
    for (const observer of renderObservers) {
      for (const record of observer.takeRecords()) void record;
      observer.disconnect();
    }
    return Object.entries(renderCounts)
      .filter(([, count]) => count > 0)
      .map(([slot]) => slot)
      .sort();
  });
}

describe('a change renders again only the views that show it', () => {
  test('every panel open: an overlay, a stepper step, a selection, a panel closed: only the views that show them write to the page', async () => {
    await withPage({ url: `#panels=${ALL_PANELS.join(',')}&method=natural`, viewport: DESKTOP }, async ({ page }) => {
      const state = await appState(page);
      const rendersOf = async (change: () => Promise<void>): Promise<string[]> => {
        await afterFrames(page);
        await countRenders(page);
        await change();
        return renderedSlots(page);
      };
      expect({
        // The canvas draws the comb (a canvas's drawing is no DOM change) and the overlay's box is ticked (a property).
        'the comb on': await rendersOf(() => setViewState(page, { overlays: { ...state.view.overlays, comb: true } })),
        // The stepper is below the side column's fold: it renders the step when it comes near the view.
        'a stepper step': await rendersOf(() => setViewState(page, { step: { stage: 3, index: 1 } })),
        'select a point': await rendersOf(() => setViewState(page, { selectedPoint: 2 })),
        'close the plots': await rendersOf(() => setViewState(page, { panels: ALL_PANELS.filter((panel) => panel !== 'plots') })),
      }).toEqual({
        'the comb on': [],
        'a stepper step': [],
        // The canvas's live region names the point; the controls show its own shape settings; the
        // knot line, the matrix and the points table highlight it.
        'select a point': ['canvas', 'controls', 'knot-line', 'matrix', 'points'],
        'close the plots': ['plots'],
      });
    });
  });
});
