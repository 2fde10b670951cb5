/**
 * The curve's description in Chromium: the canvas is described by it, the tree is walked with the
 * arrow keys, and a drag is announced once, after it ends, with the point's new place and what
 * changed in the curve; while "which one made this curve" is open it names no continuity class and
 * no method.
 */
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { formatNumber } from '../../web/src/ui/format';
import { SETTLE_MS } from '../../web/src/views/description/description-view';
import type { StateChange } from '../state-fixture';
import { appState, pageXY, passTime, pauseTime, setAppState, withPage } from './harness';

const DESKTOP = { width: 1280, height: 800 };
const DESCRIPTION = '[data-testid="curve-description"]';
const ANNOUNCEMENT = '[data-testid="curve-announcement"]';
/** The page's time between two moves of a drag: under SETTLE_MS, five of them over it. */
const MOVE_GAP_MS = SETTLE_MS / 3;

/** A straight natural spline through three points on the x axis: x rises, y stays 0. */
const LINE = {
  points: [
    [-2, 0],
    [0, 0],
    [2, 0],
  ],
  family: 'natural',
  end: 'natural',
  parametrization: 'uniform',
  closed: false,
} as const satisfies StateChange;

/** The accessible name of the focused element (a tree item's label). */
function focusedLabel(page: Page): Promise<string | null> {
  return page.evaluate(() => document.activeElement?.getAttribute('aria-label') ?? null);
}

test('the canvas is described by the summary, and the arrow keys walk the spline, its knots and intervals', async () => {
  await withPage({ viewport: DESKTOP }, async ({ page }) => {
    await appState(page);
    await setAppState(page, LINE);
    const description = page.locator(DESCRIPTION);
    const describedBy = (await page.locator('[data-testid="spline-canvas"]').getAttribute('aria-describedby')) ?? '';
    expect(describedBy.split(' ')).toContain(await description.getAttribute('id'));
    const summary = 'Natural spline, uniform: 3 points, 2 intervals, open. No interval overshoots its two points.';
    // The first curve is described at once, the next once it settles (SETTLE_MS).
    await expect.poll(() => description.locator('.sl-description__summary').innerText()).toBe(summary);

    const root = 'Natural spline, uniform: its knots and intervals';
    await page.locator('[role="treeitem"][tabindex="0"]').focus();
    expect(await focusedLabel(page)).toBe(root);
    const walk: [key: string, label: string][] = [
      ['ArrowRight', root],
      ['ArrowDown', 'P0 at (-2, 0), u = 0; the curve starts here'],
      ['ArrowDown', 'Interval 0, P0 to P1: x rises; y stays constant'],
      ['ArrowRight', 'Interval 0, P0 to P1: x rises; y stays constant'],
      ['ArrowDown', 'x rises from ū = 0 to 1'],
      ['ArrowDown', 'y stays from ū = 0 to 1'],
      ['ArrowLeft', 'Interval 0, P0 to P1: x rises; y stays constant'],
      ['ArrowDown', 'x rises from ū = 0 to 1'],
      ['End', 'P2 at (2, 0), u = 2; the curve ends here'],
      ['Home', root],
    ];
    for (const [key, label] of walk) {
      await page.keyboard.press(key);
      expect(await focusedLabel(page), `after ${key}`).toBe(label);
    }
    // Left on an open item closes it: its children are gone.
    await page.keyboard.press('ArrowLeft');
    expect(await page.locator('[role="treeitem"]').count()).toBe(1);
  });
});

test('a drag is announced once, after it ends, with the new place of the point and the new overshoot', async () => {
  await withPage({ viewport: DESKTOP, clock: true }, async ({ page }) => {
    await appState(page);
    await setAppState(page, LINE);
    // The page's time moves only as the test lets it, not while a loaded machine is slow between two moves.
    await pauseTime(page);
    await passTime(page, SETTLE_MS + 200); // the change to LINE is announced first
    // Count every change of the live region's text from now on.
    await page.evaluate((selector) => {
      const region = document.querySelector(selector) as HTMLElement;
      const changes: string[] = [];
      (window as unknown as { announcements: string[] }).announcements = changes;
      new MutationObserver(() => changes.push(region.textContent ?? '')).observe(region, {
        childList: true,
        characterData: true,
        subtree: true,
      });
    }, ANNOUNCEMENT);
    const announcements = (): Promise<string[]> => page.evaluate(() => (window as unknown as { announcements: string[] }).announcements);

    await page.mouse.move(...(await pageXY(page, 2, 0)));
    await page.mouse.down();
    // Each move comes a fraction of SETTLE_MS after the last; the drag lasts longer than SETTLE_MS in all.
    for (const y of [-0.3, -0.6, -0.9, -1.2, -1.5]) {
      await page.mouse.move(...(await pageXY(page, 2, y)), { steps: 3 });
      await passTime(page, MOVE_GAP_MS);
    }
    expect(await announcements(), 'nothing is said during the drag').toEqual([]);
    await page.mouse.up();
    await passTime(page, SETTLE_MS + 400);

    const [x, y] = (await appState(page)).curve.points[2] as [number, number];
    const said = `P2 moved to (${formatNumber(x, 3)}, ${formatNumber(y, 3)}); interval 0 now overshoots.`;
    expect(await announcements()).toEqual([said]);
    expect(await page.locator(ANNOUNCEMENT).getAttribute('aria-live')).toBe('polite');
    expect(await page.locator(`${DESCRIPTION} .sl-description__summary`).innerText()).toContain('Overshoots in interval 0.');
  });
});

test('"which one made this curve" (which-curve 3): the description gives the evidence from both sides, and neither the continuity class nor the method', async () => {
  await withPage({ url: '#exercise=which-curve,3,9', viewport: DESKTOP }, async ({ page }) => {
    await page.locator('[data-testid="exercise-prompt"]').waitFor();
    const description = page.locator(DESCRIPTION);
    await expect.poll(() => description.textContent()).toContain('Each knot gives x″ and y″ from both sides.');
    // The tree opened: the spline, then its second knot P1 (root, P0, interval 0, P1).
    await page.locator(`${DESCRIPTION} [role="treeitem"][tabindex="0"]`).focus();
    await page.keyboard.press('ArrowRight');
    for (let step = 0; step < 3; step += 1) await page.keyboard.press('ArrowDown');
    expect(await focusedLabel(page)).toMatch(/^P1 at /);
    await page.keyboard.press('ArrowRight');
    const words = await description.evaluate((element) =>
      [
        element.textContent ?? '',
        ...[...element.querySelectorAll('[aria-label]')].map((item) => item.getAttribute('aria-label') ?? ''),
      ].join('\n'),
    );
    expect(words).toMatch(/x″ = -?[\d.]+ from the left and -?[\d.]+ from the right: a jump of -?[\d.]+/);
    expect(words).not.toMatch(/\bC[12]\b|C¹|C²|only C1|[Cc]ardinal|[Nn]atural|Catmull|[Tt]ension|finite difference/);
  });
});
