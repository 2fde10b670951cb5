/**
 * One solve per frame, in Chromium: with every panel open, an edit makes exactly one wasm solve
 * (two with compare on: the compared curve), reading every part of the frame's solutions
 * afterwards makes none, and a frame that only moves the hover makes none; nor does a change of
 * the view alone (a selection, a stepper step, a panel or an overlay toggled): the frame solves
 * only when the state's curve, or compare's setting, is a new object. Counted at the wasm
 * boundary (core's wasmSolveCount), so that a solve hidden anywhere in a view would show.
 */
import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { ALL_PANELS } from '../../web/src/state/state';
import { devUrl, withPage } from './harness';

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
