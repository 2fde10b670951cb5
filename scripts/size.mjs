/**
 * `npm run size`: the gzipped size of what a first visit to dist/index.html loads before it draws
 * the first curve (HTML, JS, CSS, wasm; fonts apart), measured by loading it: dist/ is served by
 * scripts/lib/static-server.mjs, the system Chromium opens index.html in a fresh profile, and every
 * file it requests until the app marks its first curve (FIRST_CURVE_MARK of app/mount.ts) is
 * counted, gzipped here at level 9 (what a host that pre-compresses would send): the page, its entry
 * script, the app chunk (assets/app-*.js) and the first screen's wasm. What it fetches after that,
 * until the network is idle (the second module and its glue, the views loaded after the first
 * paint and their sheets: app/views.ts), is listed apart, and so are the files of dist/ it did not
 * load (chunks loaded on first use, e.g. KaTeX and the B-spline module, the other language, and
 * the other entries: embed.html, spline-lab.js). A second visit, to index.html?lang=fr, gives the
 * total of a page in the other language (its catalogue is fetched before its first curve).
 *
 * Run `npm run build` first. Exits 1 when the first visit is above TARGET_BYTES or its wasm above
 * WASM_TARGET_BYTES.
 */
import { readdir, readFile } from 'node:fs/promises';
import { extname, join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';
import { CHROMIUM_FLAGS, chromiumPath } from './lib/chromium.mjs';
import { serveStatic } from './lib/static-server.mjs';

const DIST_DIR = fileURLToPath(new URL('../dist/', import.meta.url));
/** The target for a first visit, gzipped (1 kB = 1000 bytes). */
const TARGET_BYTES = 120_000;
/** The target for the wasm of a first visit, gzipped. */
const WASM_TARGET_BYTES = 30_000;
/** The performance mark of the first drawn curve (FIRST_CURVE_MARK in web/src/app/mount.ts). */
const FIRST_CURVE_MARK = 'spline-lab:first-curve';
const BYTES_PER_KB = 1000;
/** The query of a page in the other language. */
const FRENCH_QUERY = 'lang=fr';
const GZIP_LEVEL = 9;
const FONT_EXTENSIONS = new Set(['.woff', '.woff2', '.ttf', '.otf']);
/** What a page loads besides fonts and images, for the list of files not loaded. */
const CODE_EXTENSIONS = new Set(['.html', '.js', '.mjs', '.css', '.wasm']);
/** How long the visit may take to reach an idle network. */
const VISIT_TIMEOUT_MS = 30_000;

/** Every file under `directory`, as paths relative to it with "/" separators. */
async function listFiles(directory) {
  const entries = await readdir(directory, { recursive: true, withFileTypes: true });
  return entries
    .filter((entry) => entry.isFile())
    .map((entry) => relative(directory, join(entry.parentPath, entry.name)).split(sep).join('/'));
}

/**
 * The paths (relative to dist/) that a fresh visit to index.html requests until it has drawn its
 * first curve (`first`), and after that until the network is idle (`after`).
 */
async function firstVisit(url) {
  const browser = await chromium.launch({ executablePath: chromiumPath(), args: [...CHROMIUM_FLAGS], headless: true });
  try {
    const context = await browser.newContext();
    const page = await context.newPage();
    await page.goto(url, { waitUntil: 'networkidle', timeout: VISIT_TIMEOUT_MS });
    await page.waitForFunction((mark) => performance.getEntriesByName(mark).length > 0, FIRST_CURVE_MARK, {
      timeout: VISIT_TIMEOUT_MS,
    });
    // The page's own clock: each resource's fetch start against the mark of the first curve.
    const { markedAt, resources } = await page.evaluate((mark) => {
      const entries = /** @type {PerformanceResourceTiming[]} */ (performance.getEntriesByType('resource'));
      return {
        markedAt: performance.getEntriesByName(mark)[0]?.startTime ?? 0,
        resources: entries.map((entry) => ({ name: entry.name, startTime: entry.startTime })),
      };
    }, FIRST_CURVE_MARK);
    const origin = new URL(url).origin;
    const asFile = (address) => {
      const path = decodeURIComponent(new URL(address).pathname);
      return (path.endsWith('/') ? `${path}index.html` : path).replace(/^\//, '');
    };
    const ours = resources.filter(({ name }) => new URL(name).origin === origin);
    const first = ['index.html', ...ours.filter(({ startTime }) => startTime < markedAt).map(({ name }) => asFile(name))];
    const after = ours.filter(({ startTime }) => startTime >= markedAt).map(({ name }) => asFile(name));
    return { first: [...new Set(first)], after: [...new Set(after)].filter((path) => !first.includes(path)) };
  } finally {
    await browser.close();
  }
}

async function gzippedSize(path) {
  return gzipSync(await readFile(join(DIST_DIR, path)), { level: GZIP_LEVEL }).length;
}

function kb(bytes) {
  return `${(bytes / BYTES_PER_KB).toFixed(1).padStart(7)} kB`;
}

async function main() {
  let files;
  try {
    files = await listFiles(DIST_DIR);
  } catch {
    throw new Error('dist/ is missing: run `npm run build` first');
  }
  const server = await serveStatic({ root: DIST_DIR });
  let visit;
  let frenchVisit;
  try {
    visit = await firstVisit(server.url);
    frenchVisit = await firstVisit(`${server.url}?${FRENCH_QUERY}`);
  } finally {
    await server.close();
  }
  const loaded = visit.first.filter((path) => files.includes(path));
  const afterFirstCurve = visit.after.filter((path) => files.includes(path));
  const fonts = loaded.filter((path) => FONT_EXTENSIONS.has(extname(path)));
  const counted = loaded.filter((path) => !FONT_EXTENSIONS.has(extname(path)));
  const later = files.filter((path) => CODE_EXTENSIONS.has(extname(path)) && !loaded.includes(path) && !afterFirstCurve.includes(path));

  console.log(`First visit to dist/index.html, until the first curve is drawn (gzip level ${GZIP_LEVEL}):`);
  let total = 0;
  let wasm = 0;
  for (const path of counted) {
    const size = await gzippedSize(path);
    total += size;
    if (extname(path) === '.wasm') wasm += size;
    console.log(`  ${kb(size)}  ${path}`);
  }
  console.log(
    `  ${kb(total)}  total (target ${kb(TARGET_BYTES).trim()}), of which wasm ${kb(wasm).trim()} (target ${kb(WASM_TARGET_BYTES).trim()})`,
  );
  const frenchCounted = frenchVisit.first.filter((path) => files.includes(path) && !FONT_EXTENSIONS.has(extname(path)));
  let frenchTotal = 0;
  for (const path of frenchCounted) frenchTotal += await gzippedSize(path);
  const frenchOnly = frenchCounted.filter((path) => !visit.first.includes(path) && !visit.after.includes(path));
  console.log(`  ${kb(frenchTotal)}  total of index.html?${FRENCH_QUERY}, which fetches ${frenchOnly.join(', ') || 'nothing more'} too`);
  if (fonts.length > 0) {
    console.log('Fonts loaded, not counted:');
    for (const path of fonts) console.log(`  ${kb(await gzippedSize(path))}  ${path}`);
  }
  if (afterFirstCurve.length > 0) {
    console.log('Fetched after the first curve (not counted):');
    for (const path of afterFirstCurve) console.log(`  ${kb(await gzippedSize(path))}  ${path}`);
  }
  if (later.length > 0) {
    console.log('Not loaded by the first visit (lazy chunks, other entries):');
    for (const path of later) console.log(`  ${kb(await gzippedSize(path))}  ${path}`);
  }
  let missed = false;
  if (total > TARGET_BYTES) {
    console.error(`The first visit is ${kb(total - TARGET_BYTES).trim()} above the target.`);
    missed = true;
  }
  if (wasm > WASM_TARGET_BYTES) {
    console.error(`Its wasm is ${kb(wasm - WASM_TARGET_BYTES).trim()} above the target.`);
    missed = true;
  }
  if (missed) process.exit(1);
}

main().catch((error) => {
  console.error(`size failed: ${error instanceof Error ? error.message : String(error)}`);
  process.exit(1);
});
