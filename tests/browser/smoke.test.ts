/**
 * Smoke test: the app page loads in Chromium, reports no console or page errors, and has the
 * element the app mounts into.
 */
import { expect, test } from 'vitest';
import { withPage } from './harness';

test('the app page loads without errors and has #spline-lab', async () => {
  await withPage({}, async ({ page }) => {
    await page.waitForLoadState('networkidle');
    expect(await page.locator('#spline-lab').count()).toBe(1);
  });
});
