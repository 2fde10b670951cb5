/**
 * The npm package `spline-lab` in Chromium, installed from its packed tarball into a fresh
 * project (tests/package-fixture.ts):
 *   - an app of that project that only says `import 'spline-lab'`, built for production as its
 *     author builds it (`vite build` with no NODE_ENV; esbuild's `--bundle --splitting --minify`
 *     with the package's assets copied beside the bundle, as packaging/npm/README.md says), draws
 *     the curve of the element's attributes;
 *   - the installed package's files, served under a deep path as a CDN serves them
 *     (/npm/spline-lab@0.1.0/), load as a plain <script type="module">, with no bundler: the
 *     element draws and `spline-lab/core`'s module solves in the page; the app's page beside
 *     them, where the element's Share panel links, opens a linked state.
 * "Draws" is read from the canvas's pixels; the element's points from its public `state`.
 */
import { execFile } from 'node:child_process';
import { cp, mkdir, readdir, readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { promisify } from 'node:util';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { decodeHash } from '../../web/src/state/url';
import { type InstalledPackage, installPackedPackage, PACKAGE_NAME, PACKAGE_TIMEOUT_MS } from '../package-fixture';
import { ARTIFACTS_DIR, curvePixelCount, REPO_ROOT, startStaticServer, withPage } from './harness';

const run = promisify(execFile);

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

/** Waits until the element's canvas has drawn a curve (its "curve blue" pixels); resolves to their count. */
async function drawnCurvePixels(page: Page): Promise<number> {
  const canvas = page.locator('spline-lab [data-testid="spline-canvas"]');
  await expect.poll(() => curvePixelCount(canvas)).toBeGreaterThan(MIN_CURVE_PIXELS);
  return curvePixelCount(canvas);
}

/** The element's points, read through its public API once the core has loaded. */
async function elementPoints(page: Page): Promise<readonly (readonly [number, number])[] | undefined> {
  await page.waitForFunction(() => document.querySelector('spline-lab')?.state != null);
  return page.evaluate(() => document.querySelector('spline-lab')?.state?.points);
}

/** The points the app's page shows in its points table (x and y of each row's fields). */
async function shownPoints(page: Page): Promise<number[][]> {
  const rows = page.locator('#spline-lab .sl-points-table tbody tr');
  await rows.first().waitFor({ state: 'attached' });
  // The virtual rows' spacer rows hold no fields.
  return rows.evaluateAll((found) =>
    found
      .map((row) => [...row.querySelectorAll('input')].slice(0, 2).map((input) => Number(input.value)))
      .filter((fields) => fields.length > 0),
  );
}

/** The course author's app: a page with the element and a module that imports the package. */
async function writeApp(appDir: string): Promise<void> {
  await mkdir(appDir, { recursive: true });
  await writeFile(join(appDir, 'main.js'), `import '${PACKAGE_NAME}';\n`);
  await writeFile(
    join(appDir, 'index.html'),
    `<!doctype html><html lang="en"><title>Course page</title><script type="module" src="./main.js"></script><body>${ELEMENT}</body></html>`,
  );
}

/** The environment of a build run by its author: no NODE_ENV (Vitest's "test" would make Vite build for development). */
function authorEnvironment(): NodeJS.ProcessEnv {
  const { NODE_ENV: _testRunners, ...environment } = process.env;
  return environment;
}

/**
 * The app built by `bundler` as its author runs it, into a directory of its own; resolves to that
 * directory. esbuild leaves `new URL('…', import.meta.url)` as it is, so the package's assets (the
 * wasm, the fonts) are copied beside the bundle's chunks, as packaging/npm/README.md says.
 */
async function buildApp(bundler: 'vite' | 'esbuild'): Promise<string> {
  const appDir = join(installed.projectDir, 'app');
  await writeApp(appDir);
  const outDir = join(installed.projectDir, `${bundler}-dist`);
  const env = authorEnvironment();
  if (bundler === 'vite') {
    const vite = join(REPO_ROOT, 'node_modules', 'vite', 'bin', 'vite.js');
    await run(process.execPath, [vite, 'build', '--base', './', '--outDir', outDir, '--emptyOutDir', '--logLevel', 'error'], {
      cwd: appDir,
      env,
    });
    return outDir;
  }
  const esbuild = join(REPO_ROOT, 'node_modules', 'esbuild', 'bin', 'esbuild');
  await run(esbuild, ['main.js', '--bundle', '--format=esm', '--splitting', '--minify', `--outdir=${outDir}`, '--log-level=error'], {
    cwd: appDir,
    env,
  });
  await cp(join(appDir, 'index.html'), join(outDir, 'index.html'));
  const assets = join(installed.packageDir, 'assets');
  for (const asset of (await readdir(assets)).filter((name) => !name.endsWith('.js'))) await cp(join(assets, asset), join(outDir, asset));
  return outDir;
}

describe('the npm package in a browser', () => {
  test.each(['vite', 'esbuild'] as const)(
    "an app that imports 'spline-lab', built for production by %s, draws the element's curve",
    async (bundler) => {
      const outDir = await buildApp(bundler);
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
          // The views loaded after the first paint, chunks the bundler made anew, are mounted: the points table shows them.
          await expect.poll(() => page.locator('spline-lab .sl-points-table tbody input').count()).toBeGreaterThanOrEqual(8);
          await page.screenshot({ path: join(ARTIFACTS_DIR, `package-${bundler}-app.png`) });
        });
      } finally {
        await site.close();
      }
    },
  );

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
        expect(await elementPoints(page)).toEqual([
          [0, 0],
          [1, 2],
          [3, 1],
          [4, 3],
        ]);
        // The core from the same path solves in the page: the natural spline through the attributes' points.
        const slopes = await page.evaluate(`import('/${cdnPath}/core.js').then(async ({ loadSplineCore }) => {
          const core = await loadSplineCore();
          return [...core.solve({ points: [[0, 0], [1, 2], [3, 1], [4, 3]], method: 'natural' }).slopes];
        })`);
        expect(slopes).toHaveLength(8);
      });
      // The Share panel's links point to the app beside the module: it opens the linked state,
      // read from what the page shows (a production page has no test hook: test-hook.ts).
      const linked = decodeHash(LINK_HASH);
      if (!linked.ok) throw new Error(linked.message);
      await withPage({ url: `${site.url}${cdnPath}/index.html${LINK_HASH}`, viewport: VIEWPORT }, async ({ page }) => {
        const controls = page.locator('#spline-lab [data-slot="controls"]');
        await expect.poll(() => controls.getByLabel('Method').inputValue()).toBe(linked.state.curve.family);
        expect(Number(await controls.getByLabel('Tension c').inputValue())).toBe(linked.state.curve.tension);
        expect(await shownPoints(page)).toEqual(linked.state.curve.points);
      });
    } finally {
      await site.close();
    }
  });
});
