/**
 * The locality overlay follows every setting of the curve, in Chromium: a drag shades the
 * intervals it moved; a change of any other setting (here Kochanek–Bartels's continuity, from its
 * slider) ends the gesture without shading, so that the next drag is shaded against the curve with
 * the new continuity, not the one before it. Kochanek–Bartels is local: a drag of P1 moves the
 * intervals up to P3 and none beyond, so shading beyond P3 would be the continuity's change mixed in.
 */
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { ARTIFACTS_DIR, appState, flushApp, openMenu, pageXY, withPage } from './harness';

const DESKTOP = { width: 1400, height: 900 };

/** Eight points in a zigzag along the x axis, P_i = (i - 4, i mod 2). */
const POINTS: readonly (readonly [number, number])[] = Array.from({ length: 8 }, (_, i) => [i - 4, i % 2] as const);

const URL = `#points=${POINTS.map(([x, y]) => `${x},${y}`).join(';')}&method=kochanek-bartels&overlays=locality&panels=`;

/**
 * The canvas's pixels of the shading (the palette's error colour, #d55e00, blended over the
 * background: clearly redder than blue, as no other layer draws), right of page x `fromX`.
 */
function shadedPixels(page: Page, fromX = Number.NEGATIVE_INFINITY): Promise<number> {
  return page.evaluate((left) => {
    const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement;
    const rect = canvas.getBoundingClientRect();
    const firstColumn = Math.max(0, Math.ceil(((left - rect.left) * canvas.width) / rect.width));
    const data = (canvas.getContext('2d') as CanvasRenderingContext2D).getImageData(0, 0, canvas.width, canvas.height).data;
    let count = 0;
    for (let row = 0; row < canvas.height; row++) {
      for (let column = firstColumn; column < canvas.width; column++) {
        const k = 4 * (row * canvas.width + column);
        const [r, g, b] = [data[k] as number, data[k + 1] as number, data[k + 2] as number];
        if (r - b > 60 && r - g > 30) count++;
      }
    }
    return count;
  }, fromX);
}

/** Drags P_index by (dx, dy) in the curve's coordinates with the mouse. */
async function drag(page: Page, index: number, dx: number, dy: number): Promise<void> {
  const [x, y] = (await appState(page)).curve.points[index] as readonly [number, number];
  await page.mouse.move(...(await pageXY(page, x, y)));
  await page.mouse.down();
  await page.mouse.move(...(await pageXY(page, x + dx, y + dy)), { steps: 5 });
  await page.mouse.up();
  await flushApp(page);
}

test('after a drag, moving the continuity ends the gesture: the next drag is shaded against the new curve only', async () => {
  await withPage({ url: URL, viewport: DESKTOP }, async ({ page }) => {
    await appState(page);
    // Past the shading (12 px wide) around P3, the end of the last interval P1 moves.
    const beyondP3 = (await pageXY(page, ...(POINTS[3] as [number, number])))[0] + 12;
    expect(await shadedPixels(page)).toBe(0);

    await drag(page, 1, 0, 0.5);
    expect(await shadedPixels(page)).toBeGreaterThan(0);
    expect(await shadedPixels(page, beyondP3)).toBe(0);

    // The slider is in the settings menu beside the method: opened for it, closed again for the next drag.
    const settings = page.locator('#spline-lab [data-slot="controls"]').getByTestId('controls-settings');
    await openMenu(settings);
    await settings.getByLabel('Continuity c').fill('0.6');
    await settings.evaluate((details) => {
      (details as HTMLDetailsElement).open = false;
    });
    await flushApp(page);
    expect((await appState(page)).curve.continuity).toBe(0.6);
    // Another setting of the curve: the gesture ends, nothing is shaded.
    expect(await shadedPixels(page)).toBe(0);

    await drag(page, 1, 0, -0.5);
    await page.locator('[data-testid="spline-canvas"]').screenshot({ path: join(ARTIFACTS_DIR, 'locality-after-continuity.png') });
    expect(await shadedPixels(page)).toBeGreaterThan(0);
    // Against the curve before the continuity changed, every interval would have moved.
    expect(await shadedPixels(page, beyondP3)).toBe(0);
  });
});
