/**
 * A real MkDocs Material site with instant navigation (docs/examples/mkdocs/, built by `mkdocs
 * build` from PyPI's mkdocs-material in a virtual environment of its own, kept in
 * .cache/spline-lab-mkdocs/ and made again when MKDOCS_PACKAGES change), the element loaded from
 * a copy of the npm package's files (from its packed tarball, tests/package-fixture.ts) in
 * docs/spline-lab/, as the example's mkdocs.yml says. In Chromium: a student edits a point on the
 * first page, goes to the second page and back through the site's navigation (Material swaps the
 * page's content without loading a new document), and finds the edit there; the second page's
 * element keeps its own.
 */
import { execFile } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { cp, mkdir, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { StaticServer } from '../../scripts/lib/static-server.mjs';
import type { SplineLabElement } from '../../web/src/app/element';
import type { Vec2 } from '../../web/src/core';
import { type InstalledPackage, installPackedPackage, PACKAGE_TIMEOUT_MS } from '../package-fixture';
import { ARTIFACTS_DIR, REPO_ROOT, startStaticServer, withPage } from './harness';

const run = promisify(execFile);

/** What the site is built with: MkDocs and Material for MkDocs, from PyPI. */
const MKDOCS_PACKAGES = ['mkdocs-material~=9.8.1'];
const CACHE_DIR = join(REPO_ROOT, '.cache', 'spline-lab-mkdocs');
const VENV_DIR = join(CACHE_DIR, 'venv');
const STAMP_FILE = join(CACHE_DIR, 'stamp');
const EXAMPLE_DIR = join(REPO_ROOT, 'docs', 'examples', 'mkdocs');
/** The first run downloads MkDocs Material (a minute or so). */
const SETUP_TIMEOUT_MS = 15 * 60_000;
const VIEWPORT = { width: 1280, height: 1000 };
/** The edit: x of P1 on the first page. */
const EDITED_X = 1.75;

let installed: InstalledPackage;
let workDir: string;
let site: StaticServer;

/** The virtual environment with MkDocs Material, made when missing or when MKDOCS_PACKAGES changed. */
async function mkdocsTool(): Promise<string> {
  const stamp = createHash('sha256').update(MKDOCS_PACKAGES.join(' ')).digest('hex');
  const mkdocs = join(VENV_DIR, 'bin', 'mkdocs');
  const current = existsSync(STAMP_FILE) ? await readFile(STAMP_FILE, 'utf8') : null;
  if (current !== stamp || !existsSync(mkdocs)) {
    await rm(VENV_DIR, { recursive: true, force: true });
    await mkdir(CACHE_DIR, { recursive: true });
    await run('python3', ['-m', 'venv', VENV_DIR]);
    await run(join(VENV_DIR, 'bin', 'pip'), ['install', '--quiet', '--disable-pip-version-check', ...MKDOCS_PACKAGES], {
      timeout: SETUP_TIMEOUT_MS,
    });
    await writeFile(STAMP_FILE, stamp);
  }
  return mkdocs;
}

beforeAll(async () => {
  const mkdocs = await mkdocsTool();
  installed = await installPackedPackage();
  workDir = await mkdtemp(join(tmpdir(), 'spline-lab-mkdocs-'));
  const sourceDir = join(workDir, 'course');
  const siteDir = join(workDir, 'site');
  await mkdir(siteDir);
  // Served before it is built: Material's instant navigation follows the links of the site's own URL (site_url).
  site = await startStaticServer({ root: siteDir });
  await cp(EXAMPLE_DIR, sourceDir, { recursive: true });
  await cp(installed.packageDir, join(sourceDir, 'docs', 'spline-lab'), { recursive: true });
  const config = await readFile(join(sourceDir, 'mkdocs.yml'), 'utf8');
  await writeFile(join(sourceDir, 'mkdocs.yml'), `${config}site_url: ${site.url}\n`);
  await run(mkdocs, ['build', '--quiet', '--site-dir', siteDir], { cwd: sourceDir });
}, SETUP_TIMEOUT_MS + PACKAGE_TIMEOUT_MS);

afterAll(async () => {
  await site?.close();
  await installed?.remove();
  if (workDir !== undefined) await rm(workDir, { recursive: true, force: true });
});

/** The points of the page's element through its public API, once it has mounted. */
async function elementPoints(page: Page): Promise<Vec2[]> {
  await page.waitForFunction(() => (document.querySelector('spline-lab') as SplineLabElement | null)?.state != null);
  return page.evaluate(() => (document.querySelector('spline-lab') as SplineLabElement).state?.points as Vec2[]);
}

/** Follows the site's navigation link named `name`, as the student clicks it, and waits for its page's heading. */
async function navigate(page: Page, name: string): Promise<void> {
  await page.locator('.md-nav--primary').getByRole('link', { name, exact: true }).first().click();
  await page.getByRole('heading', { level: 1, name }).waitFor();
}

describe('MkDocs Material with instant navigation', () => {
  test("a student's edit survives going to another page and back", async () => {
    await withPage({ url: site.url, viewport: VIEWPORT }, async ({ page }) => {
      const first = await elementPoints(page);
      expect(first[1]).toEqual([1, 2]);
      // Marks this document: a navigation that loads a new one loses the mark.
      await page.evaluate(() => Object.assign(window, { sameDocument: true }));
      const x = page.locator('spline-lab').getByLabel('x of P1');
      await x.fill(String(EDITED_X));
      await x.press('Enter');
      await expect.poll(async () => (await elementPoints(page))[1]).toEqual([EDITED_X, 2]);

      await navigate(page, 'The cardinal spline');
      expect(new URL(page.url()).pathname).toMatch(/\/cardinal\/$/);
      expect(await page.evaluate(() => (window as { sameDocument?: boolean }).sameDocument)).toBe(true);
      await expect
        .poll(() => page.evaluate(() => (document.querySelector('spline-lab') as SplineLabElement).state?.method))
        .toBe('cardinal');

      await navigate(page, 'The natural spline');
      expect(await page.evaluate(() => (window as { sameDocument?: boolean }).sameDocument)).toBe(true);
      await expect.poll(async () => (await elementPoints(page))[1]).toEqual([EDITED_X, 2]);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'mkdocs-instant-navigation.png') });

      // The cardinal page's element kept its own state: its attributes' points, unedited.
      await navigate(page, 'The cardinal spline');
      await expect.poll(async () => (await elementPoints(page))[1]).toEqual([1, 2]);
    });
  });
});
