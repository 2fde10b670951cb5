/**
 * Vite (the app) and Vitest (the tests) in one file.
 *
 * - The app lives in web/: `npm start` serves web/index.html; `vite build` writes dist/.
 *   `base: './'` keeps every built URL relative, so dist/ works from any directory of a web host.
 * - Tests run in two Vitest projects, both in Node:
 *     unit     tests/**\/*.test.ts outside tests/browser   npx vitest run --project unit
 *     browser  tests/browser/**\/*.test.ts                 npx vitest run --project browser
 *   The browser tests drive the system Chromium through playwright-core (tests/browser/harness.ts).
 *   One server of the production build (with the tests' hook), one Vite dev server (for the pages
 *   that import sources) and one Chromium serve every browser file: the project's globalSetup
 *   (tests/browser/global-setup.ts) starts them before the first file and closes them after the
 *   last, and each file connects to them (setupFiles: tests/browser/setup.ts disconnects it).
 *   Two files run at a time (one per core; each waits on Chromium as much as it computes), with
 *   long timeouts.
 *
 * To add a page (e.g. embed.html), add it to `build.rollupOptions.input` below.
 */
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

const repoRoot = fileURLToPath(new URL('.', import.meta.url));
const webRoot = fileURLToPath(new URL('./web', import.meta.url));
const distDir = fileURLToPath(new URL('./dist', import.meta.url));
/** Vite would put its cache beside root (web/node_modules); keep it in the repository's node_modules. */
const cacheDir = fileURLToPath(new URL('./node_modules/.vite', import.meta.url));

/**
 * The <spline-lab> element's entry (web/src/app/element.ts) is written as dist/spline-lab.js, a name
 * that course pages can link to and that stays the same from build to build.
 */
const ELEMENT_ENTRY = 'spline-lab';

/**
 * The chunk every page shares, which holds the mounted app (app/mount.ts) and what the first screen
 * needs, is written as assets/app-HASH.js: by default a shared chunk is named after one of its
 * modules (it was test-hook-HASH.js). The chunks loaded later keep their module's name
 * (fr-HASH.js, stepper-panel-HASH.js, ...).
 */
const APP_CHUNK = 'app';
const MOUNT_MODULE = fileURLToPath(new URL('./web/src/app/mount.ts', import.meta.url));

/** The file name of a chunk that is not an entry (see APP_CHUNK). */
function chunkFileName(chunk: {
  readonly isEntry: boolean;
  readonly isDynamicEntry: boolean;
  readonly name: string;
  readonly moduleIds: readonly string[];
}): string {
  const shared = !chunk.isEntry && !chunk.isDynamicEntry && chunk.moduleIds.includes(MOUNT_MODULE);
  return `assets/${shared ? APP_CHUNK : chunk.name}-[hash].js`;
}

/** Browser tests drive a real Chromium (and some build the app): generous limits, since CI has 2 shared cores. */
const BROWSER_TEST_TIMEOUT_MS = 60_000;
/** How long expect.poll() retries its condition in a browser test. */
const BROWSER_POLL_TIMEOUT_MS = 15_000;
/** Browser test files run at once: CI's 2 cores, each file's Node side idle while Chromium works. */
const BROWSER_FILES_AT_ONCE = 2;

export default defineConfig({
  root: webRoot,
  base: './',
  cacheDir,
  server: { host: '127.0.0.1' },
  // KaTeX is imported lazily (the stepper); listed here so the dev server pre-bundles it at start
  // instead of discovering it mid-session and reloading open pages (which made browser tests flaky).
  optimizeDeps: { include: ['katex'] },
  preview: { host: '127.0.0.1' },
  build: {
    outDir: distDir,
    emptyOutDir: true,
    // The polyfill would be an inline <script>, and inlined assets data: URLs (e.g. fonts), both
    // of which the Content-Security-Policy forbids: every asset is a file of its own.
    modulePreload: { polyfill: false },
    assetsInlineLimit: 0,
    rollupOptions: {
      input: {
        index: fileURLToPath(new URL('./web/index.html', import.meta.url)),
        embed: fileURLToPath(new URL('./web/embed.html', import.meta.url)),
        [ELEMENT_ENTRY]: fileURLToPath(new URL('./web/src/app/element.ts', import.meta.url)),
      },
      output: {
        entryFileNames: (chunk) => (chunk.name === ELEMENT_ENTRY ? `${ELEMENT_ENTRY}.js` : 'assets/[name]-[hash].js'),
        chunkFileNames: chunkFileName,
      },
    },
  },
  test: {
    // Test files are found relative to the repository, not to web/.
    dir: repoRoot,
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          root: repoRoot,
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/browser/**', '**/node_modules/**'],
          environment: 'node',
        },
      },
      {
        extends: true,
        test: {
          name: 'browser',
          root: repoRoot,
          include: ['tests/browser/**/*.test.ts'],
          environment: 'node',
          testTimeout: BROWSER_TEST_TIMEOUT_MS,
          hookTimeout: BROWSER_TEST_TIMEOUT_MS,
          // expect.poll() gives up after 1 s by default: too soon for a lazy chunk on 2 busy cores
          // (a poll returns as soon as its condition holds, so a passing test is no slower).
          expect: { poll: { timeout: BROWSER_POLL_TIMEOUT_MS } },
          maxWorkers: BROWSER_FILES_AT_ONCE,
          globalSetup: ['tests/browser/global-setup.ts'],
          setupFiles: ['tests/browser/setup.ts'],
        },
      },
    ],
  },
});
