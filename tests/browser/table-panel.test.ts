/**
 * Browser tests of the one table panel (web/src/views/panels/table-panel.ts) through its three
 * configurations: the table a frame needs is the one shown (the matrix panel's system or slope
 * formulas, with the heading and caption naming the method from ui/names.ts), the arrow keys
 * select among the rows that stand for a knot or interval, and a row that stands for nothing (the
 * closing row P_n = P_0 of a closed curve) is never highlighted.
 *
 * The panels are mounted on their own in a bare page of the Vite dev server, as in panels.test.ts.
 */
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { appUrl, type PageSession, withPage } from './harness';

/** A bare page on the dev server's origin, so that the app's modules can be imported into it. */
const FIXTURE_PATH = 'table-panel-under-test.html';
const FIXTURE_HTML =
  '<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Table panels under test</title></head>' +
  '<body><main id="root" class="spline-lab"></main></body></html>';

/** About the width of the side column. */
const VIEWPORT = { width: 540, height: 1400 };

const ROW = 'tr.sl-row';
const points = '#root [data-testid="points"]';
const coefficients = '#root [data-testid="coefficients"]';
const matrix = '#root [data-testid="matrix"]';

const POINTS = [
  [-3, -1],
  [-1.5, 1.5],
  [0.5, 0.8],
  [2, 2.2],
  [3.5, -0.5],
];

/**
 * Opens the bare page with the three table panels mounted on `overrides` of the default state, and
 * runs `body` on it (withPage: no page errors, the context closed).
 */
function withPanels(overrides: Record<string, unknown>, body: (session: PageSession) => Promise<void>): Promise<void> {
  return withPage({ url: 'about:blank', viewport: VIEWPORT }, async (opened) => {
    const { page } = opened;
    await page.route(`**/${FIXTURE_PATH}`, (route) => route.fulfill({ status: 200, contentType: 'text/html', body: FIXTURE_HTML }));
    await page.goto(appUrl(FIXTURE_PATH), { waitUntil: 'load' });
    await page.evaluate(`(async () => {
    const { mountSplineLab } = await import('/src/app/mount.ts');
    const { loadSplineCore } = await import('/src/core/index.ts');
    const { adoptStyles } = await import('/src/app/styles.ts');
    const { createPointsPanel } = await import('/src/views/panels/points-panel.ts');
    const { createCoefficientsPanel } = await import('/src/views/panels/coefficients-panel.ts');
    const { createMatrixPanel } = await import('/src/views/panels/matrix-panel.ts');
    const { DEFAULT_STATE } = await import('/src/state/state.ts');
    adoptStyles(document);
    const core = await loadSplineCore();
    const state = { ...DEFAULT_STATE, ...${JSON.stringify(overrides)} };
    const views = [['points', createPointsPanel], ['coefficients', createCoefficientsPanel], ['matrix', createMatrixPanel]];
    window.panelsLab = mountSplineLab(document.getElementById('root'), { core, state, views });
  })()`);
    await body(opened);
  });
}

/** Replaces parts of the state (as an edit) and renders at once. */
async function setState(page: Page, overrides: Record<string, unknown>): Promise<void> {
  await page.evaluate(`(() => {
    window.panelsLab.store.update((s) => ({ ...s, ...${JSON.stringify(overrides)} }));
    window.panelsLab.flush();
  })()`);
}

/** The matrix panel's heading, the lead of its caption, and which of its two tables is shown. */
async function matrixShows(page: Page): Promise<{ heading: string; lead: string; system: boolean; formulas: boolean }> {
  return {
    heading: (await page.locator(`${matrix} .sl-panel__toggle`).textContent()) ?? '',
    lead: (await page.locator(`${matrix} .sl-formula p`).first().textContent()) ?? '',
    system: await page.locator(`${matrix} .sl-system-table-scroller`).isVisible(),
    formulas: await page.locator(`${matrix} .sl-formula-table-scroller`).isVisible(),
  };
}

test('the matrix panel shows the table the method needs, named from the one table of method names', async () => {
  await withPanels({ points: POINTS, family: 'finite-difference' }, async ({ page }) => {
    expect(await matrixShows(page)).toEqual({
      heading: 'Formulas for the slopes',
      lead: 'Finite differences: no system to solve, each slope is a formula:',
      system: false,
      formulas: true,
    });
    expect(await page.locator(`${matrix} .sl-formula-table ${ROW}`).count()).toBe(POINTS.length);

    await setState(page, { family: 'cardinal', tension: 0.5 });
    expect(await matrixShows(page)).toEqual({
      heading: 'Formulas for the slopes',
      lead: 'Cardinal spline: no system to solve, each slope is a formula, here c = 0.5:',
      system: false,
      formulas: true,
    });

    await setState(page, { family: 'natural', end: 'natural' });
    const shown = await matrixShows(page);
    expect(shown).toMatchObject({ heading: 'System for the slopes', system: true, formulas: false });
    expect(shown.lead).toMatch(/^The system A x′ = d/);
    expect(await page.locator(`${matrix} .sl-system-table ${ROW}`).count()).toBe(POINTS.length);
  });
});

test('on a closed curve the closing row is never highlighted, and the arrow keys stop at the last point', async () => {
  await withPanels({ points: POINTS, family: 'natural', closed: true }, async ({ page }) => {
    const last = POINTS.length - 1;
    // The closing row P_n = P_0 is shown but stands for no knot of its own.
    expect(await page.locator(`${points} ${ROW}.sl-wrap-row`).count()).toBe(1);
    expect(await page.locator(`${points} ${ROW}.sl-wrap-row`).getAttribute('data-row')).toBeNull();

    // Interval n−1 runs from P_{n−1} back to P_0: those two knots are related, the closing row is not.
    await page.locator(`${coefficients} ${ROW}[data-row="${last}"] th`).hover();
    await page.evaluate('window.panelsLab.flush()');
    const related = await page
      .locator(`${points} ${ROW}.is-related`)
      .evaluateAll((rows) => rows.map((row) => (row as HTMLElement).dataset.row ?? 'closing'));
    expect(related.sort()).toEqual(['0', String(last)]);

    // End selects the last point, not the closing row.
    await page.locator(`${points} .sl-scroller`).focus();
    await page.keyboard.press('End');
    await page.evaluate('window.panelsLab.flush()');
    expect(await page.evaluate('window.panelsLab.store.state.selectedPoint')).toBe(last);
    await page.keyboard.press('ArrowDown');
    await page.evaluate('window.panelsLab.flush()');
    expect(await page.evaluate('window.panelsLab.store.state.selectedPoint')).toBe(last);
    expect(await page.locator(`${points} ${ROW}.sl-wrap-row`).getAttribute('class')).not.toMatch(/is-(selected|hovered|related)/);
  });
});
