/**
 * Browser-test harness: one server for the app and one Chromium for every test file, and pages
 * that fail their test when they report an error.
 *
 * The browser project's globalSetup (tests/browser/global-setup.ts, named in vite.config.ts) starts,
 * once before the first file, a server of the app's production build (builtApp(), with the tests'
 * hook), a Vite dev server over web/ (devUrl(): for pages that import the sources) and the system
 * Chromium, and closes them after the last, whether tests passed or not. Each test file connects
 * to that Chromium (tests/browser/setup.ts disconnects after the file). Usage in a test file under
 * tests/browser/ (run with `npx vitest run --project browser`):
 *
 *   import { expect, test } from 'vitest';
 *   import { appUrl, withPage } from './harness';
 *
 *   test('the page loads', async () => {
 *     await withPage({ viewport: { width: 1280, height: 800 } }, async ({ page }) => {   // the app: index.html
 *       await page.locator('[data-testid="spline-canvas"]').waitFor();
 *       expect(page.url()).toBe(appUrl());    // the built app, e.g. http://127.0.0.1:41234/
 *     });
 *   });
 *
 * withPage(options, body) opens `options.url` (default the app; a path such as 'embed.html' or
 * '#points=0,0;1,1' is taken relative to the app, an absolute URL as it is) in a page of a new
 * browser context made with the other options (viewport, permissions, ...: BrowserContextOptions),
 * runs the body, then fails the test if the page reported console errors or uncaught exceptions,
 * and always closes the context. A test that expects errors says which: `expectErrors: [/pattern/]`
 * lets through the errors that match one of the patterns (the body may check `errors` itself).
 *
 * To test the production build under real response headers (e.g. a CSP), serve it:
 *
 *   const distDir = await builtApp();         // vite build with vite.config.ts, once for the sources
 *   const site = await startStaticServer({ root: distDir, headers: { 'Content-Security-Policy': CSP } });
 *   try {
 *     await withPage({ url: site.url }, async ({ page }) => { ... });
 *   } finally {
 *     await site.close();
 *   }
 *
 * (scripts/lib/static-server.mjs: correct MIME types, application/wasm for .wasm, no caching).
 * builtApp() builds once per change of the sources (tests/build-cache.ts), so every file that
 * serves the build shares it: treat it as read-only (copy it to change it). buildApp(outDir)
 * builds afresh into a directory of the test's own.
 *
 * Chromium is $CHROMIUM_PATH or /usr/bin/chromium with the team's flags (scripts/lib/chromium.mjs);
 * every withPage() gets its own browser context (no shared storage, cookies or cache), and
 * a request for /favicon.ico (the pages link favicon.svg; a page without a link would ask) is
 * answered with 204 rather than a 404 error.
 * Screenshots for a human to look at go to tests/artifacts/ (ignored by git): see ARTIFACTS_DIR.
 */
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  type Browser,
  type BrowserContext,
  type BrowserContextOptions,
  type BrowserServer,
  chromium,
  type Download,
  type Frame,
  type Locator,
  type Page,
} from 'playwright-core';
import { build, createServer } from 'vite';
import { expect, inject } from 'vitest';
import { CHROMIUM_FLAGS, chromiumPath } from '../../scripts/lib/chromium.mjs';
import { type StaticServer, serveStatic } from '../../scripts/lib/static-server.mjs';
import type { SplineLab } from '../../web/src/app/mount';
import { HOOK_MODE } from '../../web/src/app/test-hook';
import type { EditorState } from '../../web/src/state/state';
import type { ViewTransform } from '../../web/src/ui/view-transform';
import { cachedBuild, SITE_SOURCES } from '../build-cache';
import { type StateChange, stateParts } from '../state-fixture';

/** A running server: `url` ends in "/" and serves index.html. */
export interface AppServer {
  readonly url: string;
  close(): Promise<void>;
}

/** What withPage() gives its body: a page in its own browser context, and every error it has reported so far. */
export interface PageSession {
  readonly page: Page;
  readonly context: BrowserContext;
  /** Console messages of type "error" and uncaught exceptions, in the order they happened. */
  readonly errors: string[];
}

/** withPage()'s options: where to go, what the page may report, and the browser context's own options. */
export interface PageOptions extends BrowserContextOptions {
  /** The address to open: a path relative to the app (e.g. 'embed.html', '#points=0,0;1,1'), or an absolute URL. Default: the app. */
  readonly url?: string;
  /** Errors the test expects: each error that matches one of these is let through. Default: none. */
  readonly expectErrors?: readonly RegExp[];
  /**
   * Whether the pages' timers run on Playwright's clock (context.clock.install(), before the first
   * page): time still passes as it does, and passTime() makes the page live through a delay at
   * once instead of the test sleeping through it. Default: false.
   */
  readonly clock?: boolean;
}

declare module 'vitest' {
  /** What tests/browser/global-setup.ts provides to the browser test files. */
  export interface ProvidedContext {
    /** The production build's URL (with the tests' hook: HOOK_MODE), ending in "/". */
    appUrl: string;
    /** The Vite dev server's URL, ending in "/": the sources as modules, and web/test-pages/. */
    devUrl: string;
    /** The shared Chromium's Playwright endpoint, for chromium.connect(). */
    chromiumEndpoint: string;
  }
}

/** The repository's root directory (ends in a path separator). */
export const REPO_ROOT = fileURLToPath(new URL('../../', import.meta.url));
const VITE_CONFIG = fileURLToPath(new URL('../../vite.config.ts', import.meta.url));

/** Where tests write screenshots for people to look at (git-ignored). */
export const ARTIFACTS_DIR = fileURLToPath(new URL('../artifacts/', import.meta.url));
/** The production build that `npx vite build` writes. */
export const DIST_DIR = fileURLToPath(new URL('../../dist/', import.meta.url));

/** The icon Chromium requests unasked, and the status it gets from withPage()'s pages. */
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
 * Builds the app with the repository's vite.config.ts (every page it lists, and the `extraPages`:
 * name → HTML file) into `outDir` (default dist/), and resolves to that directory. `mode` is
 * Vite's: by default the production build with the tests' hook kept (web/src/app/test-hook.ts,
 * HOOK_MODE), so that appState() reads it; 'production' is the build as shipped, with no hook.
 */
export async function buildApp(
  outDir: string = DIST_DIR,
  mode: string = HOOK_MODE,
  extraPages: Readonly<Record<string, string>> = {},
): Promise<string> {
  await build({
    configFile: VITE_CONFIG,
    mode,
    logLevel: 'error',
    clearScreen: false,
    build: { outDir, emptyOutDir: true, rollupOptions: { input: { ...extraPages } } },
  });
  return outDir;
}

/** The course pages of the tests (web/test-pages/*.html, each a host page for `<spline-lab>`), as build inputs named test-pages/NAME. */
function testPageInputs(): Record<string, string> {
  const folder = join(REPO_ROOT, 'web', 'test-pages');
  return Object.fromEntries(
    readdirSync(folder)
      .filter((file) => file.endsWith('.html'))
      .map((file) => [`test-pages/${file.slice(0, -'.html'.length)}`, join(folder, file)]),
  );
}

/**
 * The production build of the current sources, as buildApp() makes it, with the test pages beside
 * the app (web/test-pages/, at test-pages/NAME.html), built once and shared by every test file and
 * every run until a source changes (tests/build-cache.ts): read-only. The browser tests' pages
 * come from it (appUrl()).
 */
export function builtApp(): Promise<string> {
  return cachedBuild('site', SITE_SOURCES, async (outDir) => {
    await buildApp(outDir, HOOK_MODE, testPageInputs());
  });
}

/**
 * Serves a built directory (default dist/) with node:http and the given extra response headers,
 * e.g. `{ 'Content-Security-Policy': "default-src 'self'; ..." }`.
 */
export function startStaticServer(options: { root?: string; headers?: Record<string, string> } = {}): Promise<StaticServer> {
  return serveStatic({ root: options.root ?? DIST_DIR, headers: options.headers ?? {} });
}

/**
 * Launches the system Chromium headless, with a fresh temporary profile, for test files to
 * connect to (globalSetup does this once for the browser project).
 */
export function launchBrowserServer(): Promise<BrowserServer> {
  return chromium.launchServer({
    executablePath: chromiumPath(),
    args: [...CHROMIUM_FLAGS],
    // playwright-core adds its own --headless; ours is in CHROMIUM_FLAGS already.
    headless: true,
  });
}

/**
 * The app as built for production (builtApp(), with the tests' hook), on the shared server,
 * followed by `path` (e.g. 'embed.html' or '#points=0,0;1,1'), as text: what withPage() opens.
 */
export function appUrl(path = ''): string {
  return `${inject('appUrl')}${path}`;
}

/**
 * The shared Vite dev server, followed by `path`: for a test that imports the app's source
 * modules into its page (`import('/src/core/index.ts')`, the same module instances as the app's)
 * or opens one of web/test-pages/, which load the sources. Slower to open than appUrl(): every
 * module is a request of its own.
 */
export function devUrl(path = ''): string {
  return `${inject('devUrl')}${path}`;
}

/** This test file's connection to the shared Chromium, made on first use. */
let connection: Promise<Browser> | undefined;

/** The shared Chromium, connected to once per test file. */
export function browser(): Promise<Browser> {
  connection ??= chromium.connect(inject('chromiumEndpoint'));
  return connection;
}

/** Closes this test file's connection to the shared Chromium, if it has one (tests/browser/setup.ts, after each file). */
export async function disconnectBrowser(): Promise<void> {
  const open = connection;
  connection = undefined;
  if (open !== undefined) await (await open).close();
}

/**
 * The bytes of a finished download. (download.path() is not available to a browser connected
 * remotely, as the shared Chromium is: the file is streamed over the connection instead.)
 */
export async function downloaded(download: Download): Promise<Buffer> {
  const chunks: Buffer[] = [];
  for await (const chunk of await download.createReadStream()) chunks.push(chunk as Buffer);
  return Buffer.concat(chunks);
}

/** The app mounted on the page's #spline-lab (index.html, embed.html), as main.ts and embed.ts expose it. */
type LabElement = HTMLElement & { splineLab: SplineLab };

/**
 * Waits until the page's app is mounted with every view (the hook is set once the views loaded
 * after the first paint are there: web/src/app/test-hook.ts).
 */
async function labMounted(page: Page): Promise<void> {
  await page.waitForFunction(() => (document.getElementById('spline-lab') as LabElement | null)?.splineLab !== undefined);
}

/** The page's app state after the next frame, once the app is mounted. */
export async function appState(page: Page): Promise<EditorState> {
  await labMounted(page);
  return page.evaluate(() => {
    const lab = (document.getElementById('spline-lab') as LabElement).splineLab;
    lab.flush();
    return lab.store.state;
  });
}

/** Replaces settings of the page's app state, each in its part (a view change, no undo step), and renders at once. */
export async function setAppState(page: Page, overrides: StateChange): Promise<void> {
  await labMounted(page);
  await page.evaluate((parts) => {
    const lab = (document.getElementById('spline-lab') as LabElement).splineLab;
    lab.store.update(
      (state) => ({
        curve: { ...state.curve, ...parts.curve },
        view: { ...state.view, ...parts.view },
        exercise: parts.exercise === undefined ? state.exercise : parts.exercise,
        assignment: state.assignment,
      }),
      { history: false },
    );
    lab.flush();
  }, stateParts(overrides));
}

/**
 * Replaces settings of the view part of the page's app state alone, keeping the curve as the same
 * object (as the app's own view changes do: no solve), with no undo step, and renders at once.
 */
export async function setViewState(page: Page, view: Partial<EditorState['view']>): Promise<void> {
  await page.evaluate((overrides) => {
    const lab = (document.getElementById('spline-lab') as LabElement).splineLab;
    lab.store.update((state) => ({ ...state, view: { ...state.view, ...overrides } }), { history: false });
    lab.flush();
  }, view);
}

/**
 * How many pixels of a canvas (a locator: it reaches into an element's shadow root) are "curve
 * blue", clearly bluer than red and green: the drawn curve.
 */
export function curvePixelCount(canvas: Locator): Promise<number> {
  return canvas.evaluate((element) => {
    const surface = element as HTMLCanvasElement;
    const data = (surface.getContext('2d') as CanvasRenderingContext2D).getImageData(0, 0, surface.width, surface.height).data;
    let count = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i] as number, data[i + 1] as number, data[i + 2] as number];
      if (b - r > 60 && b > g + 15) count++;
    }
    return count;
  });
}

/**
 * Opens a toolbar's menu (ui/menu.ts: the controls' Settings, `controls-settings`, and the
 * overlays, `overlays-menu`), so that the controls in it can be used; it closes again when the
 * focus leaves it, as for a student.
 */
export async function openMenu(menu: Locator): Promise<void> {
  await menu.evaluate((details) => {
    (details as HTMLDetailsElement).open = true;
  });
}

/** Page coordinates (CSS pixels) of the world point (x, y) on the canvas. */
export async function pageXY(page: Page, x: number, y: number): Promise<[number, number]> {
  return page.evaluate(
    ([wx, wy]) => {
      const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & {
        viewTransform: ViewTransform;
        drawingScale: number;
      };
      const rect = canvas.getBoundingClientRect();
      const [sx, sy] = canvas.viewTransform.toScreen(wx, wy);
      return [rect.left + sx * canvas.drawingScale, rect.top + sy * canvas.drawingScale] as [number, number];
    },
    [x, y] as const,
  );
}

/** Starts recording the detail of every `spline-lab:result` event of the page (read with recordedResults). */
export async function recordResults(page: Page): Promise<void> {
  await page.evaluate(() => {
    const recorded: unknown[] = [];
    Object.assign(window, { results: recorded });
    document.addEventListener('spline-lab:result', (event) => recorded.push((event as CustomEvent).detail));
  });
}

/** The details recorded since recordResults, in order. */
export function recordedResults<T>(page: Page): Promise<T[]> {
  return page.evaluate(() => (window as unknown as { results: never[] }).results);
}

/**
 * Lets `ms` of the page's time pass at once, firing every timer and animation frame due in it in
 * order (a debounced write, a settle delay, a pause between gestures), in a page opened with
 * `clock: true`. The state the page is in afterwards is the one it would reach by waiting, without
 * a test's sleep that is too short on a loaded machine and too long on an idle one.
 */
export async function passTime(page: Page, ms: number): Promise<void> {
  await page.clock.runFor(ms);
}

/** How far ahead of the page's time pauseTime() stops its clock (more than a call to the page takes). */
const CLOCK_STOP_AHEAD_MS = 5000;

/**
 * Stops the clock of a page opened with `clock: true`, a moment ahead of the page's time (that
 * time runs on while the call travels; the timers due by then fire once): from then on the
 * page's time moves only by passTime(), so a slow machine cannot stretch the gap between two of a
 * test's actions into one of the app's delays. `page.clock.resume()` lets it run again.
 */
export async function pauseTime(page: Page): Promise<void> {
  await page.clock.pauseAt(await page.evaluate((ahead) => Date.now() + ahead, CLOCK_STOP_AHEAD_MS));
}

/**
 * Resolves once the page (or frame) has rendered `count` more frames: by then what the first one
 * laid out has been observed (resize observers run in the same rendering step, after the
 * animation frame callbacks) and what the observers scheduled has been drawn.
 */
export async function afterFrames(target: Page | Frame, count = 2): Promise<void> {
  await target.evaluate(async (frames) => {
    for (let k = 0; k < frames; k += 1) await new Promise((resolve) => requestAnimationFrame(resolve));
  }, count);
}

/** Renders the page's app at once instead of on the next animation frame. */
export async function flushApp(page: Page): Promise<void> {
  await labMounted(page);
  await page.evaluate(() => (document.getElementById('spline-lab') as LabElement).splineLab.flush());
}

/** An absolute URL as it is; anything else after the app's URL. */
function resolveUrl(url: string | undefined): string {
  return url !== undefined && /^[a-z][a-z0-9+.-]*:/i.test(url) ? url : appUrl(url);
}

/**
 * Opens `options.url` (default the app) in a new context and page, recording console errors and
 * uncaught page errors from the start, and once the load event has fired runs `body`. Then the
 * test fails if the page reported an error that `options.expectErrors` does not let through.
 * The context is closed in every case.
 */
export async function withPage<T>(options: PageOptions, body: (session: PageSession) => Promise<T>): Promise<T> {
  const { url, expectErrors = [], clock = false, ...contextOptions } = options;
  const context = await (await browser()).newContext(contextOptions);
  try {
    if (clock) await context.clock.install();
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
    await page.goto(resolveUrl(url), { waitUntil: 'load' });
    const result = await body({ page, context, errors });
    const unexpected = errors.filter((error) => !expectErrors.some((pattern) => error.search(pattern) !== -1));
    expect(unexpected, 'console errors and uncaught exceptions on the page').toEqual([]);
    return result;
  } finally {
    await context.close();
  }
}
