/**
 * No barrier left: axe-core finds no violation with every panel open, on every step of the
 * stepper, in both colour schemes; the matrix is a table with row and column headers; Tab
 * reaches every control, each with a visible focus.
 */
import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import { ALL_PANELS } from '../../web/src/state/state';
import { expectNoAxeViolations } from './axe';
import { ARTIFACTS_DIR, appState, flushApp, setAppState, withPage } from './harness';

const DESKTOP = { width: 1280, height: 800 };
const SCHEMES = ['light', 'dark'] as const;
const STEPPER = '#spline-lab [data-testid="stepper"]';
/** More steps than any curve here has: the walk stops at the last. */
const MAX_STEPS = 80;
/** axe on each of some 30 steps, on 2 shared cores. */
const STEPPER_TIMEOUT_MS = 180_000;
/** More Tab stops than the page has: the walk stops when the focus comes back round. */
const MAX_TABS = 200;

/**
 * The app with every panel open and the teaching overlays on. A panel renders only near the
 * viewport, so each is scrolled to once (its content stays), and the page scrolled back up.
 */
async function everythingOpen(page: Page): Promise<void> {
  await appState(page);
  await setAppState(page, {
    panels: ALL_PANELS,
    overlays: {
      comb: true,
      compare: { family: 'cardinal', end: 'natural', parametrization: 'uniform' },
      locality: true,
      slopeInspector: true,
      arcLength: false,
    },
    selectedPoint: 2,
  });
  for (const section of await page.locator('#spline-lab [data-region="side"] > [data-slot]').all()) {
    // A slot with nothing to show (the exercise's, with no exercise open) has no place to scroll to.
    if (!(await section.isVisible())) continue;
    await section.scrollIntoViewIfNeeded();
    await flushApp(page);
  }
  await page.locator(`${STEPPER} .katex`).first().waitFor();
  await page.locator('#spline-lab [data-slot="description"]').scrollIntoViewIfNeeded();
}

describe('axe-core', () => {
  for (const colorScheme of SCHEMES) {
    test(`finds nothing with every panel open, ${colorScheme}`, async () => {
      await withPage({ viewport: DESKTOP, colorScheme }, async ({ page }) => {
        await everythingOpen(page);
        await expectNoAxeViolations(page, `every panel open, ${colorScheme}`);
      });
    });

    test(
      `finds nothing on any step of the stepper, ${colorScheme}`,
      async () => {
        await withPage({ viewport: DESKTOP, colorScheme }, async ({ page }) => {
          await everythingOpen(page);
          const next = page.locator(`${STEPPER} [data-testid="stepper-next"]`);
          for (let step = 0; step < MAX_STEPS; step += 1) {
            await page.locator(`${STEPPER} .sl-stepper__step .katex`).first().waitFor();
            await expectNoAxeViolations(page, `stepper step ${step}, ${colorScheme}`, STEPPER);
            if ((await next.getAttribute('aria-disabled')) === 'true') return;
            await next.click();
            await flushApp(page);
          }
          throw new Error(`the stepper has more than ${MAX_STEPS} steps`);
        });
      },
      STEPPER_TIMEOUT_MS,
    );
  }
});

test('the matrix is a table with a header for every column and every row', async () => {
  await withPage({ viewport: DESKTOP }, async ({ page }) => {
    await everythingOpen(page);
    const table = page.locator('#spline-lab [data-testid="matrix"] table').first();
    const shape = await table.evaluate((element) => {
      const table = element as HTMLTableElement;
      const header = [...(table.tHead?.rows[0]?.cells ?? [])];
      const rows = [...table.tBodies].flatMap((body) => [...body.rows]).filter((row) => row.offsetParent !== null);
      return {
        columns: header.length,
        columnHeaders: header.filter((cell) => cell.tagName === 'TH' && cell.scope === 'col').length,
        rows: rows.length,
        rowHeaders: rows.filter((row) => {
          const first = row.cells[0];
          return first?.tagName === 'TH' && first.scope === 'row';
        }).length,
        cellsPerRow: [...new Set(rows.map((row) => row.cells.length))],
      };
    });
    const { points } = (await appState(page)).curve;
    expect(shape.rows).toBe(points.length);
    expect(shape.rowHeaders).toBe(shape.rows);
    expect(shape.columnHeaders).toBe(shape.columns);
    expect(shape.cellsPerRow).toEqual([shape.columns]);
  });
});

test('Tab reaches every control, and each shows that it has the focus', async () => {
  await withPage({ viewport: DESKTOP }, async ({ page }) => {
    await everythingOpen(page);
    const seen: string[] = [];
    for (let press = 0; press < MAX_TABS; press += 1) {
      await page.keyboard.press('Tab');
      const focus = await page.evaluate(() => {
        const element = document.activeElement as HTMLElement | null;
        if (element === null || element === document.body) return null;
        // Each element is marked when first reached: reaching a marked one again ends the walk.
        const again = element.dataset.tabVisited === 'yes';
        element.dataset.tabVisited = 'yes';
        const style = getComputedStyle(element);
        const outlined = style.outlineStyle !== 'none' && Number.parseFloat(style.outlineWidth) > 0;
        const shadowed = style.boxShadow !== 'none';
        const label = (element.getAttribute('aria-label') ?? element.textContent ?? '').trim().slice(0, 40);
        return { again, name: element.dataset.testid ?? `${element.tagName.toLowerCase()} "${label}"`, visible: outlined || shadowed };
      });
      if (focus === null) continue;
      if (focus.again) break;
      seen.push(focus.name);
      expect(focus.visible, `the focus on ${focus.name} is visible`).toBe(true);
    }
    expect(seen.length).toBeGreaterThan(20);
    expect(seen).toContain('spline-canvas');
  });
});

describe('presentation mode', () => {
  for (const viewport of [
    { width: 1280, height: 720 },
    { width: 1920, height: 1080 },
  ]) {
    test(`the button presents full screen at ${viewport.width}×${viewport.height}, with nothing for axe to find, and leaving full screen leaves it`, async () => {
      await withPage({ viewport }, async ({ page }) => {
        await appState(page);
        await page.getByTestId('present').click();
        await page.waitForFunction(() => document.fullscreenElement?.id === 'spline-lab');
        expect((await appState(page)).view.present).toBe(true);
        expect(await page.locator('#spline-lab').getAttribute('data-present')).toBe('');
        expect(await page.getByRole('button', { name: 'Leave presentation' }).getAttribute('data-testid')).toBe('present');
        const scale = await page
          .locator('[data-testid="spline-canvas"]')
          .evaluate((canvas) => (canvas as unknown as { drawingScale: number }).drawingScale);
        expect(scale).toBeGreaterThan(1);
        await page.screenshot({ path: `${ARTIFACTS_DIR}present-${viewport.width}x${viewport.height}.png` });
        await expectNoAxeViolations(page, `presentation mode, ${viewport.width}×${viewport.height}`);
        await page.evaluate(() => document.exitFullscreen());
        await page.waitForFunction(() => document.fullscreenElement === null);
        expect((await appState(page)).view.present).toBe(false);
        expect(await page.locator('#spline-lab').getAttribute('data-present')).toBeNull();
      });
    });
  }

  test('a link in presentation mode presents in the window, and the button leaves it', async () => {
    await withPage({ viewport: DESKTOP, url: '#present=true' }, async ({ page }) => {
      expect((await appState(page)).view.present).toBe(true);
      expect(await page.locator('#spline-lab').getAttribute('data-present')).toBe('');
      await page.getByTestId('present').click();
      expect((await appState(page)).view.present).toBe(false);
    });
  });
});
