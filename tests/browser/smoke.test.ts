/**
 * Smoke test: the app page loads in Chromium, reports no console or page errors, and has the
 * element the app mounts into.
 */
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchBrowser, openPage, startServer, type AppServer } from './harness';

let server: AppServer | undefined;
let browser: Browser | undefined;

beforeAll(async () => {
  server = await startServer();
  browser = await launchBrowser();
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

test('the app page loads without errors and has #spline-lab', async () => {
  if (server === undefined || browser === undefined) throw new Error('beforeAll did not start the server and browser');
  const { page, errors, close } = await openPage(browser, server.url);
  try {
    await page.waitForLoadState('networkidle');
    expect(await page.locator('#spline-lab').count()).toBe(1);
    expect(errors).toEqual([]);
  } finally {
    await close();
  }
});
