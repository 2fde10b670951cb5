/**
 * Browser tests of the B-spline panel (issue 27): the first visit does not fetch the B-spline
 * module, opening the panel does; de Boor's steps follow the degree (p(p+1)/2 of them) and end on
 * the curve's point; Boehm's insertion keeps the curve; a weight typed for the selected point changes the curve; the circle preset's
 * point lies at radius 1; the cubic's spans show the Hermite coefficients; and axe finds nothing
 * to fix with the panel open, in English and in French. Screenshots go to tests/artifacts/.
 */

import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import { expectNoAxeViolations } from './axe';
import { ARTIFACTS_DIR, appState, withPage } from './harness';

const VIEWPORT = { width: 1280, height: 900 };
const PANEL = '[data-testid="bspline"]';
const STEPS = `${PANEL} [data-testid="bspline-steps"] li`;
const POINT = `${PANEL} [data-testid="bspline-point"]`;

/** Waits until de Boor's construction shows `count` steps (the module is fetched on first use). */
async function stepsShown(page: Page, count: number): Promise<void> {
  await page
    .locator(STEPS)
    .nth(count - 1)
    .waitFor();
  await expect.poll(() => page.locator(STEPS).count()).toBe(count);
}

/** Whether the page has fetched the B-spline module. */
function fetchedBSplineModule(page: Page): Promise<boolean> {
  return page.evaluate(() => performance.getEntriesByType('resource').some((entry) => entry.name.includes('spline_bspline_wasm')));
}

/** The exact C(u) the panel shows. */
async function shownPoint(page: Page): Promise<[number, number]> {
  const text = (await page.locator(POINT).getAttribute('data-values')) ?? '';
  const [x = Number.NaN, y = Number.NaN] = text.split(',').map(Number);
  return [x, y];
}

describe('the B-spline panel', () => {
  test('is fetched on first use only, and steps through de Boor with the degree', async () => {
    await withPage({ url: '#v=1&panels=points', viewport: VIEWPORT }, async ({ page }) => {
      await page.locator('[data-testid="spline-canvas"]').waitFor();
      expect(await fetchedBSplineModule(page)).toBe(false);
      await page.locator(`${PANEL} .sl-panel__toggle`).click();
      await stepsShown(page, 6);
      expect(await fetchedBSplineModule(page)).toBe(true);
      // The default five points, clamped cubic: two spans, each with its Hermite a0..a3.
      expect(await page.locator(`${PANEL} [data-testid="bspline-hermite"] tbody tr`).count()).toBe(2);
      await page.locator('[data-testid="spline-canvas"]').screenshot({ path: `${ARTIFACTS_DIR}bspline-canvas.png` });
      await page.locator(`${PANEL} [data-testid="bspline-degree"]`).selectOption('2');
      await stepsShown(page, 3);
      expect((await appState(page)).curve.bspline.degree).toBe(2);
      // A quadratic has no Hermite coefficients to show.
      expect(await page.locator(`${PANEL} [data-testid="bspline-hermite"] tbody tr`).count()).toBe(0);
      await page.setViewportSize({ width: VIEWPORT.width, height: 2400 });
      await page.locator(PANEL).screenshot({ path: `${ARTIFACTS_DIR}bspline-panel.png` });
    });
  });

  test("a weight pulls the curve, and the circle preset's point lies at radius 1", async () => {
    await withPage({ url: '#v=1&panels=bspline&selected-point=2', viewport: VIEWPORT }, async ({ page }) => {
      await stepsShown(page, 6);
      const before = await shownPoint(page);
      const field = page.locator(`${PANEL} [data-testid="bspline-weight"]`);
      await field.fill('4');
      await field.press('Enter');
      await expect.poll(async () => (await appState(page)).curve.bspline.weights[2]).toBe(4);
      // P2 = (0.5, 0.8) pulls C(u) towards it: the point moves, and the steps are homogeneous.
      await expect.poll(async () => (await shownPoint(page))[0] !== before[0]).toBe(true);
      const [x, y] = await shownPoint(page);
      expect(Math.hypot(x - 0.5, y - 0.8)).toBeLessThan(Math.hypot(before[0] - 0.5, before[1] - 0.8));
      await page.locator(`${PANEL} [data-testid="bspline-circle"]`).click();
      await expect.poll(async () => (await appState(page)).curve.points.length).toBe(9);
      await stepsShown(page, 3);
      const [cx, cy] = await shownPoint(page);
      expect(Math.abs(Math.hypot(cx, cy) - 1)).toBeLessThan(1e-12);
    });
  });

  test('inserts the knot u: one more control point, the same curve, until the knot is there p times', async () => {
    await withPage({ url: '#v=1&panels=bspline', viewport: VIEWPORT }, async ({ page }) => {
      await stepsShown(page, 6);
      const before = await shownPoint(page);
      const insert = page.locator(`${PANEL} [data-testid="bspline-insert"]`);
      for (let copies = 2; copies <= 3; copies += 1) {
        await insert.click();
        await expect.poll(async () => (await appState(page)).curve.points.length).toBe(4 + copies);
        const after = await shownPoint(page);
        expect(Math.hypot(after[0] - before[0], after[1] - before[1])).toBeLessThan(1e-12);
      }
      expect((await appState(page)).curve.bspline.knots.filter((u) => u === 1)).toHaveLength(3);
      await insert.click();
      await expect
        .poll(() => page.locator(`${PANEL} .sl-panel__message[role="alert"]`).last().textContent())
        .toBe('This knot is already there 3 times; inserting it again would exceed the 3 copies allowed.');
      expect((await appState(page)).curve.points).toHaveLength(7);
    });
  });

  test('refuses a decreasing knot vector with a sentence', async () => {
    await withPage({ url: '#v=1&panels=bspline', viewport: VIEWPORT }, async ({ page }) => {
      await stepsShown(page, 6);
      const knots = page.locator(`${PANEL} [data-testid="bspline-knots"]`);
      await knots.fill('0 0 0 0 2 1 2 2 2');
      await knots.press('Enter');
      await expect
        .poll(() => page.locator(`${PANEL} .sl-panel__message[role="status"]`).textContent())
        .toBe('A knot vector never decreases: u5 is smaller than u4.');
    });
  });

  test("an element takes the panel's settings as attributes", async () => {
    await withPage({ url: 'test-pages/bspline-element.html', viewport: VIEWPORT }, async ({ page }) => {
      await stepsShown(page, 3);
      expect(await page.locator(`${PANEL} [data-testid="bspline-kind"]`).inputValue()).toBe('uniform');
      expect(await page.locator(`${PANEL} [data-testid="bspline-weight"]`).inputValue()).toBe('3');
      // Uniform knots u_j = j, j = 0..n + p = 7, for five points of degree 2: the domain [2, 5].
      expect(await page.locator(`${PANEL} [data-testid="bspline-knots"]`).inputValue()).toBe('0 1 2 3 4 5 6 7');
    });
  });

  test.each(['en', 'fr'])('axe finds nothing to fix with the panel open, in %s', async (language) => {
    await withPage({ url: `?lang=${language}#v=1&panels=bspline&selected-point=1`, viewport: VIEWPORT }, async ({ page }) => {
      await stepsShown(page, 6);
      if (language === 'fr') {
        expect(await page.locator(`${PANEL} .sl-panel__toggle`).textContent()).toBe('B-splines et NURBS');
        await page.locator(PANEL).screenshot({ path: `${ARTIFACTS_DIR}bspline-panel-fr.png` });
      }
      await expectNoAxeViolations(page, `B-spline panel open, ${language}`);
    });
  });
});
