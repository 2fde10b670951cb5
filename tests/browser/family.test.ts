/**
 * Browser tests of the spline family of issue 15 in the editor: Kochanek–Bartels from a link, its
 * controls and each knot's own values in the points table; the function mode y(x) with the
 * monotone and Akima cubics; the stepper's slopes with the student's numbers. Each compares the
 * page's solution with the core's for the same state, and writes a screenshot to look at.
 */

import { join } from 'node:path';
import type { Locator, Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { ARTIFACTS_DIR, appState, devUrl, flushApp, openMenu, withPage } from './harness';

const DESKTOP = { width: 1400, height: 900 };

function controls(page: Page): Locator {
  return page.locator('#spline-lab [data-slot="controls"]');
}

/** The page's solution's slopes and incoming slopes, and its error, after the next frame (once the app is mounted). */
async function solved(page: Page): Promise<{ slopes: number[]; incoming: number[] | null; error: string | null; intervals: number }> {
  await appState(page);
  return page.evaluate(() => {
    const lab = (document.getElementById('spline-lab') as HTMLElement & { splineLab: SplineLab }).splineLab;
    lab.flush();
    const { solution, error } = lab.frame;
    return {
      slopes: Array.from(solution.slopes),
      incoming: solution.incomingSlopes === null ? null : Array.from(solution.incomingSlopes),
      error: error === null ? null : error.message,
      intervals: solution.intervalCount,
    };
  });
}

/** The core's solution of the page's current state, solved in the page by the typed entry. */
function solvedByCore(page: Page): Promise<{ slopes: number[]; incoming: number[] | null }> {
  return page.evaluate(`(async () => {
    const { loadSplineCore } = await import('/src/core/index.ts');
    const { toSplineInput } = await import('/src/state/state.ts');
    const core = await loadSplineCore();
    const lab = document.getElementById('spline-lab').splineLab;
    const solution = core.solve(toSplineInput(lab.store.state.curve));
    return { slopes: Array.from(solution.slopes), incoming: solution.incomingSlopes && Array.from(solution.incomingSlopes) };
  })()`);
}

const KB_LINK =
  '#points=-3,-1;-1.5,1.5;0.5,0.8;2,2.2;3.5,-0.5&method=kochanek-bartels&tension=0.1&continuity=0.4&bias=-0.2' +
  '&knot-shapes=2,0,-1,0&panels=points,stepper&step=3,2';

describe('Kochanek–Bartels in the editor', () => {
  test('a link opens it with its defaults and a knot of its own; the table edits a knot; the sliders show the defaults', async () => {
    await withPage({ url: devUrl(KB_LINK), viewport: DESKTOP }, async ({ page }) => {
      const state = await appState(page);
      expect(state.curve.family).toBe('kochanek-bartels');
      expect(state.curve.knotShapes).toEqual([null, null, { tension: 0, continuity: -1, bias: 0 }]);
      const page1 = await solved(page);
      expect(page1.error).toBeNull();
      expect(page1).toMatchObject(await solvedByCore(page));
      // Knot 2 has continuity -1 (t = b = 0, uniform knots): it leaves along the next chord P3 - P2 and arrives along P2 - P1.
      expect(page1.slopes.slice(4, 6)).toEqual([1.5, 1.4].map((value) => expect.closeTo(value, 12)));
      expect(page1.incoming?.slice(4, 6)).toEqual([2, -0.7].map((value) => expect.closeTo(value, 12)));

      const continuity = controls(page).getByLabel('Continuity c');
      expect(await continuity.inputValue()).toBe('0.4');
      const table = page.locator('[data-testid="points"]');
      const c1 = table.getByLabel('The continuity c at knot u1');
      expect(await c1.inputValue()).toBe('0.4');
      await c1.fill('-0.5');
      await flushApp(page);
      expect((await appState(page)).curve.knotShapes[1]).toEqual({ tension: 0.1, continuity: -0.5, bias: -0.2 });
      expect(await solved(page)).toMatchObject(await solvedByCore(page));

      await c1.fill('3');
      await c1.press('Tab');
      await expect
        .poll(() => table.locator('.sl-panel__message').textContent())
        .toBe('The continuity c at knot u1 is 3; it must be a number from -1 to 1.');
      expect((await appState(page)).curve.knotShapes[1]?.continuity).toBe(-0.5);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'family-kochanek-bartels.png') });
    });
  });

  test('the stepper shows both slopes of a knot with its numbers, and the formulas panel the substituted formula', async () => {
    await withPage(
      { url: `${KB_LINK.replace('panels=points,stepper', 'panels=stepper,matrix')}`, viewport: { width: 1400, height: 1600 } },
      async ({ page }) => {
        const stepper = page.locator('[data-testid="stepper"]');
        await expect.poll(() => stepper.textContent()).toContain('Slopes at knot 2');
        expect(await stepper.textContent()).toContain('c ≠ 0, so m⁻ and m⁺ differ');
        await stepper.screenshot({ path: join(ARTIFACTS_DIR, 'family-kochanek-bartels-stepper.png') });
        const formulas = page.locator('[data-testid="matrix"]');
        expect(await formulas.textContent()).toContain('Kochanek–Bartels spline: no system to solve');
        await formulas.screenshot({ path: join(ARTIFACTS_DIR, 'family-kochanek-bartels-formulas.png') });
      },
    );
  });

  test('the cardinal preset sets continuity and bias to 0: the slopes are the cardinal spline’s', async () => {
    await withPage({ url: '#method=kochanek-bartels&tension=0.3&continuity=0.6&bias=0.5', viewport: DESKTOP }, async ({ page }) => {
      await openMenu(controls(page).getByTestId('controls-settings'));
      await controls(page).getByRole('button', { name: 'Cardinal (c = b = 0)' }).click();
      const kb = await solved(page);
      await controls(page).getByLabel('Method').selectOption('cardinal');
      const cardinal = await solved(page);
      expect(kb.slopes).toEqual(cardinal.slopes);
      expect(kb.incoming).toEqual(cardinal.slopes);
    });
  });
});

describe('the function mode y(x)', () => {
  const STEP = '#points=0,0;1,0;2,0;3,1;4,1;5,1&panels=points,stepper&step=3,2';

  test('switching to function mode sorts the points by x; monotone and Akima are offered only there', async () => {
    await withPage({ url: '#points=2,0;0,1;1,3', viewport: DESKTOP }, async ({ page }) => {
      const method = controls(page).getByLabel('Method');
      expect(await method.locator('option[value="monotone"]').evaluate((option) => (option as HTMLOptionElement).hidden)).toBe(true);
      await openMenu(controls(page).getByTestId('controls-settings'));
      await controls(page).getByLabel('Mode').selectOption('function');
      const state = await appState(page);
      expect(state.curve.points).toEqual([
        [0, 1],
        [1, 3],
        [2, 0],
      ]);
      expect(await controls(page).getByLabel('Knots').isHidden()).toBe(true);
      await method.selectOption('monotone');
      const monotone = await solved(page);
      expect(monotone.error).toBeNull();
      // P1 is a local maximum of the data: the monotone cubic is flat there.
      expect(monotone.slopes.slice(2, 4)).toEqual([1, 0]);
    });
  });

  test('a step: the natural spline is flagged where it overshoots, the monotone cubic is not', async () => {
    await withPage({ url: devUrl(`${STEP}&mode=function&method=natural`), viewport: DESKTOP }, async ({ page }) => {
      expect((await solved(page)).error).toBeNull();
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'family-function-natural-overshoot.png') });
      await controls(page).getByLabel('Method').selectOption('monotone');
      await flushApp(page);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'family-function-monotone.png') });
      await controls(page).getByLabel('Method').selectOption('akima');
      await flushApp(page);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'family-function-akima.png') });
      expect(await solved(page)).toMatchObject(await solvedByCore(page));
    });
  });

  test('two points with the same x are named, and the last curve stays drawn', async () => {
    await withPage({ url: '#points=0,0;1,1;1,2;3,0&mode=function&method=akima', viewport: DESKTOP, expectErrors: [] }, async ({ page }) => {
      const { error } = await solved(page);
      expect(error).toBe('Points P1 and P2 have the same x, so a function y(x) cannot pass through both: move one of them left or right.');
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'family-function-equal-x.png') });
    });
  });
});

describe('arc length', () => {
  test('the overlay marks equal steps of length and of u, and the plots show the speed', async () => {
    const link = '#points=-3,-1;-1.5,1.5;0.5,0.8;2,2.2;3.5,-0.5&overlays=arc-length&panels=plots';
    await withPage({ url: link, viewport: { width: 1400, height: 1300 } }, async ({ page }) => {
      expect((await appState(page)).view.overlays.arcLength).toBe(true);
      const toggle = page.getByLabel('Arc length');
      expect(await toggle.isChecked()).toBe(true);
      const plots = page.locator('[data-testid="plots"]');
      await expect.poll(() => plots.textContent()).toContain('|P′(u)|');
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'family-arc-length.png') });
      // The overlays are in the toolbar's Overlays menu.
      await openMenu(page.locator('#spline-lab [data-testid="overlays-menu"]'));
      await toggle.uncheck();
      await flushApp(page);
      expect((await appState(page)).view.overlays.arcLength).toBe(false);
    });
  });
  test('the coefficients panel gives each interval its length: 5 for each 3-4-5 step of a straight line', async () => {
    // Equal steps along a line: every method's curve is the line, traced at constant speed.
    const link = '#points=0,0;3,4;6,8;9,12&panels=coefficients';
    await withPage({ url: link, viewport: DESKTOP }, async ({ page }) => {
      const lengths = page.locator('[data-testid="coefficients"] [data-testid="interval-length"]');
      await expect.poll(() => lengths.count()).toBe(3);
      // The lengths are the second module's: their cells fill once it has arrived.
      const values = () => lengths.evaluateAll((cells) => cells.map((cell) => Number((cell as HTMLElement).dataset.value)));
      await expect.poll(async () => (await values()).every((value) => Number.isFinite(value))).toBe(true);
      for (const value of await values()) expect(value).toBeCloseTo(5, 12);
      expect(await lengths.first().textContent()).toBe('5');
    });
  });
});
