/**
 * The npm package `spline-lab` in Chromium, installed from its packed tarball into a fresh
 * project (tests/package-fixture.ts):
 *   - a Vite app of that project that only says `import 'spline-lab'` builds, and its page draws
 *     the curve of the element's attributes;
 *   - the installed package's files, served under a deep path as a CDN serves them
 *     (/npm/spline-lab@0.1.0/), load as a plain <script type="module">, with no bundler: the
 *     element draws and `spline-lab/core`'s module solves in the page; the app's page beside
 *     them, where the element's Share panel links, opens a linked state.
 * "Draws" is read from the canvas's pixels; the curve's numbers from the element's frame, against
 * the Bézier points the core gives for the same attributes.
 */
import { cp, mkdir, readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { decodeHash } from '../../web/src/state/url';
import { type InstalledPackage, installPackedPackage, PACKAGE_NAME, PACKAGE_TIMEOUT_MS } from '../package-fixture';
import { ARTIFACTS_DIR, appState, curvePixelCount, startStaticServer, withPage } from './harness';

const POINTS = '0,0 1,2 3,1 4,3';
const ELEMENT = `<spline-lab id="lab" points="${POINTS}" method="natural" style="display: block; height: 480px"></spline-lab>`;
/** The number of "curve blue" pixels a drawn curve covers at least on a 960-pixel-wide page. */
const MIN_CURVE_PIXELS = 300;
const VIEWPORT = { width: 960, height: 720 };
/** A link's hash to the app's page beside the package's modules. */
const LINK_HASH = '#points=0,0;1,2;3,1&method=cardinal&tension=0.5';

let installed: InstalledPackage;

beforeAll(async () => {
  await mkdir(ARTIFACTS_DIR, { recursive: true });
  installed = await installPackedPackage();
}, PACKAGE_TIMEOUT_MS);

afterAll(async () => {
  await installed?.remove();
});

/** Waits for the element to mount and render, then counts its canvas's curve-blue pixels. */
async function drawnCurvePixels(page: Page): Promise<number> {
  await page.waitForFunction(() => document.querySelector('spline-lab')?.lab != null);
  await page.evaluate(() => document.querySelector('spline-lab')?.lab?.flush());
  return curvePixelCount(page.locator('spline-lab [data-testid="spline-canvas"]'));
}

/** The element's state's points, once mounted. */
function elementPoints(page: Page): Promise<readonly (readonly [number, number])[] | undefined> {
  return page.evaluate(() => document.querySelector('spline-lab')?.lab?.store.state.curve.points);
}

describe('the npm package in a browser', () => {
  test("a Vite app that imports 'spline-lab' builds and draws the element's curve", async () => {
    const appDir = join(installed.projectDir, 'app');
    await mkdir(appDir, { recursive: true });
    await writeFile(join(appDir, 'main.js'), `import '${PACKAGE_NAME}';\n`);
    await writeFile(
      join(appDir, 'index.html'),
      `<!doctype html><html lang="en"><title>Course page</title><script type="module" src="./main.js"></script><body>${ELEMENT}</body></html>`,
    );
    const outDir = join(installed.projectDir, 'app-dist');
    await build({ root: appDir, base: './', configFile: false, logLevel: 'error', build: { outDir, emptyOutDir: true } });
    const site = await startStaticServer({ root: outDir });
    try {
      await withPage({ url: site.url, viewport: VIEWPORT }, async ({ page }) => {
        expect(await drawnCurvePixels(page)).toBeGreaterThan(MIN_CURVE_PIXELS);
        expect(await elementPoints(page)).toEqual([
          [0, 0],
          [1, 2],
          [3, 1],
          [4, 3],
        ]);
        await page.screenshot({ path: join(ARTIFACTS_DIR, 'package-vite-app.png') });
      });
    } finally {
      await site.close();
    }
  });

  test('served from a CDN path, the package loads as a plain module script: the element draws and the core solves', async () => {
    const { version } = JSON.parse(await readFile(join(installed.packageDir, 'package.json'), 'utf8')) as { version: string };
    const siteDir = join(installed.projectDir, 'cdn-site');
    const cdnPath = `npm/${PACKAGE_NAME}@${version}`;
    await cp(installed.packageDir, join(siteDir, cdnPath), { recursive: true });
    await writeFile(
      join(siteDir, 'index.html'),
      `<!doctype html><html lang="en"><title>Course page</title><script type="module" src="/${cdnPath}/spline-lab.js"></script><body>${ELEMENT}</body></html>`,
    );
    const site = await startStaticServer({ root: siteDir });
    try {
      await withPage({ url: site.url, viewport: VIEWPORT }, async ({ page }) => {
        expect(await drawnCurvePixels(page)).toBeGreaterThan(MIN_CURVE_PIXELS);
        // The core from the same path: the natural spline through the attributes' points, as the element drew it.
        const fromCore = await page.evaluate(`import('/${cdnPath}/core.js').then(async ({ loadSplineCore }) => {
          const core = await loadSplineCore();
          return [...core.solve({ points: [[0, 0], [1, 2], [3, 1], [4, 3]], method: 'natural' }).bezier];
        })`);
        const drawn = await page.evaluate(() => [...(document.querySelector('spline-lab')?.lab?.frame.solution.bezier ?? [])]);
        expect(drawn).toEqual(fromCore);
      });
      // The Share panel's links point to the app beside the module: it opens the linked state.
      const linked = decodeHash(LINK_HASH);
      if (!linked.ok) throw new Error(linked.message);
      await withPage({ url: `${site.url}${cdnPath}/index.html${LINK_HASH}`, viewport: VIEWPORT }, async ({ page }) => {
        expect(await appState(page)).toEqual(linked.state);
      });
    } finally {
      await site.close();
    }
  });
});
