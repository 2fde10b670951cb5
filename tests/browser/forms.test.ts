/**
 * Browser tests of the Forms panel and its de Casteljau construction on the canvas: the panel
 * shows the selected interval's forms with the numbers the coefficients panel shows, the interval
 * chooser selects another interval, scrubbing ū moves the construction's point onto the curve at
 * ū (its pixels, where the power form a0 + a1 ū + a2 ū² + a3 ū³ puts it), and axe finds nothing
 * to fix with the panel open, in English and in French. Screenshots go to tests/artifacts/.
 */

import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import type { ViewTransform } from '../../web/src/ui/view-transform';
import { expectNoAxeViolations } from './axe';
import { ARTIFACTS_DIR, appState, flushApp, withPage } from './harness';

const VIEWPORT = { width: 1280, height: 900 };
const FORMS = '[data-testid="forms"]';
/** A formula of the panel, once KaTeX has typeset it. */
const typeset = (name: string): string => `${FORMS} [data-formula="${name}"] .katex`;

/** The exact numbers a formula of the panel carries. */
async function formulaValues(page: Page, name: string): Promise<number[]> {
  const text = await page.locator(`${FORMS} [data-formula="${name}"]`).getAttribute('data-values');
  return (text ?? '').split(' ').map(Number);
}

/** The coefficients panel's a0x, a0y, ..., a3y of interval `row`, as its cells carry them. */
async function coefficientCells(page: Page, row: number): Promise<number[]> {
  return page
    .locator(`[data-testid="coefficients"] tr[data-row="${row}"] [data-coefficient]`)
    .evaluateAll((cells) => cells.map((cell) => Number((cell as HTMLElement).dataset.value)));
}

/**
 * Where the power form of the frame's interval `interval` puts P(ū) on the canvas, in device
 * pixels, and the colour of the canvas there (the darkest pixel within 2 px, where the point sits).
 */
async function curvePointPixel(page: Page, interval: number, ubar: number): Promise<{ darkest: number }> {
  return page.evaluate(
    ([i, t]) => {
      type Lab = HTMLElement & { splineLab: SplineLab };
      const lab = (document.getElementById('spline-lab') as Lab).splineLab;
      const c = lab.frame.solution.coefficients;
      const at = (axis: number): number => {
        const a = (k: number): number => c[8 * i + 2 * k + axis] as number;
        return a(0) + t * (a(1) + t * (a(2) + t * a(3)));
      };
      const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & { viewTransform: ViewTransform };
      const [sx, sy] = canvas.viewTransform.toScreen(at(0), at(1));
      const ratio = canvas.width / canvas.getBoundingClientRect().width;
      const context = canvas.getContext('2d') as CanvasRenderingContext2D;
      const reach = 2;
      const data = context.getImageData(Math.round(sx * ratio) - reach, Math.round(sy * ratio) - reach, 2 * reach + 1, 2 * reach + 1).data;
      let darkest = 255;
      for (let k = 0; k < data.length; k += 4)
        darkest = Math.min(darkest, Math.max(data[k] as number, data[k + 1] as number, data[k + 2] as number));
      return { darkest };
    },
    [interval, ubar] as const,
  );
}

/** The point is drawn in --sl-point (#1b1d21): no channel above this where it is. */
const POINT_CHANNEL_MAX = 60;

describe('the Forms panel', () => {
  test("shows the selected interval's forms with the coefficients panel's numbers, and chooses another interval", async () => {
    await withPage({ url: '#v=1&panels=coefficients,forms&selected-interval=2', viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(typeset('power')).first().waitFor();
      const state = await appState(page);
      // M_H's 16 numbers, then a0..a3 interleaved: the same as the coefficients panel's row 2.
      const power = await formulaValues(page, 'power');
      expect(power.slice(16)).toEqual(await coefficientCells(page, 2));
      const hermite = await formulaValues(page, 'hermite');
      expect(hermite.slice(0, 4)).toEqual([...(state.curve.points[2] ?? []), ...(state.curve.points[3] ?? [])]);
      // Uniform knots: h_2 = 1, so M_H's second row is (0, 0, 1, 0).
      expect(power.slice(4, 8)).toEqual([0, 0, 1, 0]);
      // Tall enough for the whole panel in one picture.
      await page.setViewportSize({ width: VIEWPORT.width, height: 3000 });
      await page.locator(FORMS).screenshot({ path: `${ARTIFACTS_DIR}forms-panel.png` });
      await page.setViewportSize(VIEWPORT);

      await page.locator('[data-testid="forms-interval"]').fill('3');
      await page.locator('[data-testid="forms-interval"]').press('Enter');
      await flushApp(page);
      expect((await appState(page)).view.selectedInterval).toBe(3);
      // A number that is no interval of the curve leaves the selection and gives the field its interval back.
      await page.locator('[data-testid="forms-interval"]').fill('9');
      await page.locator('[data-testid="forms-interval"]').press('Enter');
      await flushApp(page);
      expect((await appState(page)).view.selectedInterval).toBe(3);
      expect(await page.locator('[data-testid="forms-interval"]').inputValue()).toBe('3');
      expect((await formulaValues(page, 'power')).slice(16)).toEqual(await coefficientCells(page, 3));
      // Interval 3 is the last of five points: an open B-spline has no piece beside it.
      await expect.poll(() => page.locator(FORMS).textContent()).toContain('no piece beside the first or the last interval');
    });
  });

  test('scrubbing ū moves the de Casteljau point onto the curve at ū', async () => {
    await withPage({ url: '#v=1&panels=forms&selected-interval=1', viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(typeset('casteljauLevels')).waitFor();
      const slider = page.locator('[data-testid="forms-ubar"]');
      for (const [ubar, elsewhere] of [
        [0.2, 0.8],
        [0.8, 0.2],
      ] as const) {
        await slider.fill(String(ubar));
        await flushApp(page);
        expect((await appState(page)).view.formsUbar).toBe(ubar);
        expect((await curvePointPixel(page, 1, ubar)).darkest).toBeLessThan(POINT_CHANNEL_MAX);
        expect((await curvePointPixel(page, 1, elsewhere)).darkest).toBeGreaterThan(POINT_CHANNEL_MAX);
        const levels = await formulaValues(page, 'casteljauLevels');
        // The last pair is P(ū): the power form at ū.
        const point = await page.evaluate(
          ([t]) => {
            const c = (document.getElementById('spline-lab') as HTMLElement & { splineLab: SplineLab }).splineLab.frame.solution
              .coefficients;
            return [0, 1].map((axis) => [0, 1, 2, 3].reduce((sum, k) => sum + (c[8 + 2 * k + axis] as number) * t ** k, 0));
          },
          [ubar] as const,
        );
        expect(levels[10]).toBeCloseTo(point[0] as number, 12);
        expect(levels[11]).toBeCloseTo(point[1] as number, 12);
      }
      await page.locator('[data-testid="spline-canvas"]').screenshot({ path: `${ARTIFACTS_DIR}forms-de-casteljau.png` });
      // Closing the panel takes the construction off the canvas.
      await page.locator(`${FORMS} .sl-panel__toggle`).click();
      await flushApp(page);
      expect((await curvePointPixel(page, 1, 0.8)).darkest).toBeGreaterThan(POINT_CHANNEL_MAX);
    });
  });

  test('compare draws the uniform B-spline of the points, where its basis puts it', async () => {
    // ū = 0.9 keeps the de Casteljau point off the B-spline's middle, where the test looks.
    await withPage({ url: '#v=1&panels=forms&selected-interval=1&forms-ubar=0.9', viewport: VIEWPORT }, async ({ page }) => {
      await page.locator('[data-testid="overlay-compare"]').selectOption('uniform-b-spline');
      await flushApp(page);
      const state = await appState(page);
      expect(state.view.overlays.compare).toEqual({ curve: 'uniform-b-spline' });
      const found = await page.evaluate(() => {
        type Lab = HTMLElement & { splineLab: SplineLab };
        const lab = (document.getElementById('spline-lab') as Lab).splineLab;
        const points = lab.frame.state.curve.points;
        // S_0(1/2) = (D0 + 23 D1 + 23 D2 + D3) / 48, the basis (1/6)[1 4 1 0; ...] at t = 1/2.
        const weights = [1, 23, 23, 1];
        const at = (axis: 0 | 1): number => weights.reduce((sum, w, k) => sum + w * (points[k]?.[axis] as number), 0) / 48;
        const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & { viewTransform: ViewTransform };
        const [sx, sy] = canvas.viewTransform.toScreen(at(0), at(1));
        const ratio = canvas.width / canvas.getBoundingClientRect().width;
        const reach = 4;
        const data = (canvas.getContext('2d') as CanvasRenderingContext2D).getImageData(
          Math.round(sx * ratio) - reach,
          Math.round(sy * ratio) - reach,
          2 * reach + 1,
          2 * reach + 1,
        ).data;
        let orange = 0;
        // The compare colour, #e69f00: much more red than blue.
        for (let k = 0; k < data.length; k += 4) if ((data[k] as number) - (data[k + 2] as number) > 120) orange += 1;
        return { segments: lab.frame.compare?.solution?.intervalCount ?? null, orange };
      });
      expect(found.segments).toBe(state.curve.points.length - 3);
      expect(found.orange).toBeGreaterThan(0);
      await expect.poll(() => page.locator(`${FORMS} [data-formula="bsplineNumbers"]`).getAttribute('data-values')).not.toBeNull();
      // The panel's Bézier points of the piece beside interval 1 (drawn by P0..P3): B0 = (P0 + 4 P1 + P2)/6.
      const numbers = await formulaValues(page, 'bsplineNumbers');
      const [p0, p1, p2] = state.curve.points as [readonly [number, number], readonly [number, number], readonly [number, number]];
      expect(numbers[8]).toBeCloseTo((p0[0] + 4 * p1[0] + p2[0]) / 6, 12);
      expect(numbers[9]).toBeCloseTo((p0[1] + 4 * p1[1] + p2[1]) / 6, 12);
      await page.locator('[data-testid="spline-canvas"]').screenshot({ path: `${ARTIFACTS_DIR}forms-bspline-compare.png` });
      await page
        .locator(`${FORMS} .sl-forms__section`)
        .last()
        .screenshot({ path: `${ARTIFACTS_DIR}forms-bspline-section.png` });
    });
  });

  test("the stepper's point at ū is written in the Bézier form too", async () => {
    await withPage({ url: '#v=1&panels=stepper&step=4,3,0.3', viewport: VIEWPORT }, async ({ page }) => {
      const stepper = page.locator('[data-testid="stepper"]');
      // KaTeX arrives on first use (and the Bézier form with the second module): wait for the third formula.
      const formulas = stepper.locator('.sl-stepper__formula .katex');
      await formulas.nth(2).waitFor();
      expect(await formulas.count()).toBe(3);
      expect(await stepper.textContent()).toContain('And from the interval’s Bézier points');
      await page.setViewportSize({ width: VIEWPORT.width, height: 2000 });
      await stepper.screenshot({ path: `${ARTIFACTS_DIR}forms-stepper-bezier.png` });
    });
  });

  test('axe finds nothing to fix with the panel open, in English and in French', async () => {
    for (const language of ['en', 'fr']) {
      await withPage({ url: `?lang=${language}#v=1&panels=forms&selected-interval=1`, viewport: VIEWPORT }, async ({ page }) => {
        await page.locator(typeset('bsplineNumbers')).waitFor();
        if (language === 'fr') {
          await expect.poll(() => page.locator(`${FORMS} .sl-panel__toggle`).textContent()).toBe('Les formes d’une cubique');
          expect(await page.locator(FORMS).textContent()).toContain('B-spline cubique uniforme');
          await page.locator(FORMS).screenshot({ path: `${ARTIFACTS_DIR}forms-panel-fr.png` });
        }
        await expectNoAxeViolations(page, `Forms panel open, ${language}`);
      });
    }
  });
});
