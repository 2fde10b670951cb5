/**
 * One solve per frame, in Chromium: with every panel open, an edit makes exactly one wasm solve
 * (two with compare on: the compared curve), reading every part of the frame's solutions
 * afterwards makes none, and a frame that only moves the hover makes none. Counted at the wasm
 * boundary (core's wasmSolveCount), so that a solve hidden anywhere in a view would show.
 */
import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { ALL_PANELS } from '../../web/src/state/state';
import { withPage } from './harness';

const DESKTOP = { width: 1400, height: 900 };

type Lab = HTMLElement & { splineLab: SplineLab };

/** The wasm solves made by an edit of P1 (and the frame it schedules), then by reading the whole frame, then by a hover. */
async function solvesOfOneEdit(page: Page): Promise<{ edit: number; reading: number; hover: number }> {
  await page.waitForFunction(() => (document.getElementById('spline-lab') as Lab | null)?.splineLab !== undefined);
  // The app's own core module (the dev server serves one instance); a string, so that Vitest leaves the import alone.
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
    lab.store.update((state) => ({ ...state, points: state.points.map((p, i) => (i === 1 ? ([p[0] + 0.25, p[1]] as const) : p)) }));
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

describe('one solve per frame', () => {
  test('every panel open: an edit is one wasm solve, reading the frame none, a hover none', async () => {
    await withPage({ url: `#panels=${ALL_PANELS.join(',')}&method=natural&end=not-a-knot`, viewport: DESKTOP }, async ({ page }) => {
      expect(await solvesOfOneEdit(page)).toEqual({ edit: 1, reading: 0, hover: 0 });
    });
  });

  test('with compare on: two, the curve and the compared curve', async () => {
    const url = `#panels=${ALL_PANELS.join(',')}&compare=natural,natural,chordal&overlays=comb,slope-inspector`;
    await withPage({ url, viewport: DESKTOP }, async ({ page }) => {
      expect(await solvesOfOneEdit(page)).toEqual({ edit: 2, reading: 0, hover: 0 });
    });
  });

  test('the core computes the system only while a view that shows it is open', async () => {
    await withPage({ url: '#panels=points,coefficients&method=natural', viewport: DESKTOP }, async ({ page }) => {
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
