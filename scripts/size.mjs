/**
 * `npm run size`: the gzipped size of what a first visit to dist/index.html loads (HTML, JS, CSS,
 * wasm; fonts apart), measured by loading it: dist/ is served by scripts/lib/static-server.mjs,
 * the system Chromium opens index.html in a fresh profile, and every file it requests until the
 * network is idle is counted, gzipped here at level 9 (what a host that pre-compresses would
 * send). Files of dist/ that the visit did not load (chunks loaded later, e.g. by the stepper,
 * and the other entries: embed.html, spline-lab.js) are listed separately.
 *
 * Run `npm run build` first. Exits 1 when the first visit is above TARGET_BYTES.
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
const TARGET_BYTES = 150_000;
const BYTES_PER_KB = 1000;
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

/** The paths (relative to dist/) that a fresh visit to index.html requests. */
async function firstVisit(url) {
  const browser = await chromium.launch({ executablePath: chromiumPath(), args: [...CHROMIUM_FLAGS], headless: true });
  try {
    const context = await browser.newContext();
    const page = await context.newPage();
    const requested = new Set();
    page.on('request', (request) => {
      const requestUrl = new URL(request.url());
      if (requestUrl.origin === new URL(url).origin) requested.add(decodeURIComponent(requestUrl.pathname));
    });
    await page.goto(url, { waitUntil: 'networkidle', timeout: VISIT_TIMEOUT_MS });
    await page.locator('[data-testid="spline-canvas"]').waitFor({ timeout: VISIT_TIMEOUT_MS });
    return [...requested].map((path) => (path.endsWith('/') ? `${path}index.html` : path).replace(/^\//, ''));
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
  let loaded;
  try {
    loaded = (await firstVisit(server.url)).filter((path) => files.includes(path));
  } finally {
    await server.close();
  }
  const fonts = loaded.filter((path) => FONT_EXTENSIONS.has(extname(path)));
  const counted = loaded.filter((path) => !FONT_EXTENSIONS.has(extname(path)));
  const later = files.filter((path) => CODE_EXTENSIONS.has(extname(path)) && !loaded.includes(path));

  console.log(`First visit to dist/index.html (gzip level ${GZIP_LEVEL}):`);
  let total = 0;
  for (const path of counted) {
    const size = await gzippedSize(path);
    total += size;
    console.log(`  ${kb(size)}  ${path}`);
  }
  console.log(`  ${kb(total)}  total (target ${kb(TARGET_BYTES).trim()})`);
  if (fonts.length > 0) {
    console.log('Fonts loaded, not counted:');
    for (const path of fonts) console.log(`  ${kb(await gzippedSize(path))}  ${path}`);
  }
  if (later.length > 0) {
    console.log('Not loaded by the first visit (lazy chunks, other entries):');
    for (const path of later) console.log(`  ${kb(await gzippedSize(path))}  ${path}`);
  }
  if (total > TARGET_BYTES) {
    console.error(`The first visit is ${kb(total - TARGET_BYTES).trim()} above the target.`);
    process.exit(1);
  }
}

main().catch((error) => {
  console.error(`size failed: ${error instanceof Error ? error.message : String(error)}`);
  process.exit(1);
});
