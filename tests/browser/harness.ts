/**
 * Browser-test harness: a server for the app, the system Chromium, and pages that record errors.
 *
 * Usage in a test file under tests/browser/ (run with `npx vitest run --project browser`):
 *
 *   import { afterAll, beforeAll, expect, test } from 'vitest';
 *   import type { Browser } from 'playwright-core';
 *   import { launchBrowser, openPage, startServer, type AppServer } from './harness';
 *
 *   let server: AppServer;
 *   let browser: Browser;
 *   beforeAll(async () => {
 *     server = await startServer();          // Vite dev server over web/, e.g. http://127.0.0.1:41234/
 *     browser = await launchBrowser();
 *   });
 *   afterAll(async () => {
 *     await browser?.close();
 *     await server?.close();
 *   });
 *
 *   test('the page loads', async () => {
 *     const { page, errors, close } = await openPage(browser, server.url);   // or new URL('embed.html', server.url).href
 *     await page.locator('[data-testid="spline-canvas"]').waitFor();
 *     expect(errors).toEqual([]);             // console errors and uncaught page errors, as text
 *     await close();
 *   });
 *
 * To test the production build under real response headers (e.g. a CSP), build it and serve it:
 *
 *   const distDir = await buildApp();         // vite build with vite.config.ts into dist/
 *   const site = await startStaticServer({ root: distDir, headers: { 'Content-Security-Policy': CSP } });
 *   ... openPage(browser, site.url) ...; await site.close();
 *
 * (scripts/lib/static-server.mjs: correct MIME types, application/wasm for .wasm, no caching).
 *
 * Chromium is $CHROMIUM_PATH or /usr/bin/chromium with the team's flags (scripts/lib/chromium.mjs);
 * every openPage() gets its own browser context (no shared storage, cookies or cache), and
 * a request for /favicon.ico (the pages link favicon.svg; a page without a link would ask) is
 * answered with 204 rather than a 404 error.
 * Screenshots for a human to look at go to tests/artifacts/ (ignored by git): see ARTIFACTS_DIR.
 */
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type BrowserContextOptions, type Page } from 'playwright-core';
import { build, createServer } from 'vite';
import { CHROMIUM_FLAGS, chromiumPath } from '../../scripts/lib/chromium.mjs';
import { serveStatic, type StaticServer } from '../../scripts/lib/static-server.mjs';

/** A running server: `url` ends in "/" and serves index.html. */
export interface AppServer {
  readonly url: string;
  close(): Promise<void>;
}

/** A page in its own browser context, and every error it has reported so far. */
export interface OpenedPage {
  readonly page: Page;
  /** Console messages of type "error" and uncaught exceptions, in the order they happened. */
  readonly errors: string[];
  /** Closes the page and its context. */
  close(): Promise<void>;
}

/** The repository's root directory (ends in a path separator). */
export const REPO_ROOT = fileURLToPath(new URL('../../', import.meta.url));
const VITE_CONFIG = fileURLToPath(new URL('../../vite.config.ts', import.meta.url));

/** Where tests write screenshots for people to look at (git-ignored). */
export const ARTIFACTS_DIR = fileURLToPath(new URL('../artifacts/', import.meta.url));
/** The production build that `npx vite build` writes. */
export const DIST_DIR = fileURLToPath(new URL('../../dist/', import.meta.url));

/** The icon Chromium requests unasked, and the status it gets from openPage()'s pages. */
const FAVICON_PATTERN = '**/favicon.ico';
const HTTP_NO_CONTENT = 204;

/** Port 0: any free port, so test files and a running `npm start` never collide. */
const ANY_FREE_PORT = 0;

/**
 * Starts a Vite dev server with the repository's vite.config.ts (root web/) on 127.0.0.1 and a
 * free port. It does not watch files and logs only errors.
 */
export async function startServer(): Promise<AppServer> {
  const server = await createServer({
    configFile: VITE_CONFIG,
    logLevel: 'error',
    clearScreen: false,
    server: { port: ANY_FREE_PORT, strictPort: true, watch: null },
  });
  await server.listen();
  const url = server.resolvedUrls?.local[0];
  if (url === undefined) {
    await server.close();
    throw new Error('the Vite dev server started but reported no local URL');
  }
  return { url, close: () => server.close() };
}

/**
 * Builds the app for production with the repository's vite.config.ts (every page it lists) into
 * `outDir` (default dist/), and resolves to that directory.
 */
export async function buildApp(outDir: string = DIST_DIR): Promise<string> {
  await build({ configFile: VITE_CONFIG, logLevel: 'error', clearScreen: false, build: { outDir, emptyOutDir: true } });
  return outDir;
}

/**
 * Serves a built directory (default dist/) with node:http and the given extra response headers,
 * e.g. `{ 'Content-Security-Policy': "default-src 'self'; ..." }`.
 */
export function startStaticServer(options: { root?: string; headers?: Record<string, string> } = {}): Promise<StaticServer> {
  return serveStatic({ root: options.root ?? DIST_DIR, headers: options.headers ?? {} });
}

/** Launches the system Chromium headless, with a fresh temporary profile. */
export function launchBrowser(): Promise<Browser> {
  return chromium.launch({
    executablePath: chromiumPath(),
    args: [...CHROMIUM_FLAGS],
    // playwright-core adds its own --headless; ours is in CHROMIUM_FLAGS already.
    headless: true,
  });
}

/**
 * Opens `url` in a new context and page, recording console errors and uncaught page errors
 * from the start. Resolves once the page's load event has fired.
 */
export async function openPage(browser: Browser, url: string, contextOptions: BrowserContextOptions = {}): Promise<OpenedPage> {
  const context = await browser.newContext(contextOptions);
  // Chromium asks for /favicon.ico on its own when a page links no icon (the app's pages link
  // favicon.svg; test pages may not): answer "no content" instead of a 404 console error.
  await context.route(FAVICON_PATTERN, (route) => route.fulfill({ status: HTTP_NO_CONTENT }));
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') {
      const { url: source, lineNumber } = message.location();
      errors.push(`console.error: ${message.text()}${source ? ` (${source}:${lineNumber})` : ''}`);
    }
  });
  page.on('pageerror', (error) => errors.push(`uncaught: ${error.stack ?? error.message}`));
  await page.goto(url, { waitUntil: 'load' });
  return { page, errors, close: () => context.close() };
}
