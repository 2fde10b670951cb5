/**
 * `npm run build:single`: Spline Lab as one self-contained HTML file, dist/spline-lab.html (or the
 * path given with --out), for an LMS upload or offline teaching. Opened from disk (file://), it
 * fetches nothing: a module script cannot be loaded from file: URLs, nor the wasm fetched.
 *
 * How: a Vite build of index.html alone, in mode "single", into a temporary directory, with
 *   - every dynamic import inlined, so there is one script (no chunks to load);
 *   - the wasm module and the woff2 fonts inlined as data: URLs (web/src/core fetches the wasm
 *     from its URL, and fetching a data: URL works from file://; the older font formats are
 *     only fallbacks after woff2 and are left out);
 * then that script is written into the HTML as an inline module script. In mode "single" the
 * share panel offers only the link (there is no embed.html beside the file). No Content-Security-
 * Policy applies to a file opened from disk; the build for web hosts is `npm run build`.
 */
import { mkdir, mkdtemp, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const REPO_ROOT = fileURLToPath(new URL('..', import.meta.url));
const VITE_CONFIG = join(REPO_ROOT, 'vite.config.ts');
const INDEX_HTML = join(REPO_ROOT, 'web', 'index.html');
const DEFAULT_OUT = join(REPO_ROOT, 'dist', 'spline-lab.html');
/** import.meta.env.MODE of the single-file build (web/src/app/boot.ts reads it). */
const SINGLE_MODE = 'single';
/** Assets written into the file as data: URLs; other assets (older font formats) are dropped. */
const INLINED_ASSET = /\.(wasm|woff2)$/i;
/** The page's icon link (web/public/favicon.svg, copied beside index.html), inlined as a data: URL. */
const ICON_LINK = /(<link rel="icon"[^>]*href=")\.\/favicon\.svg(")/;
const ICON_FILE = 'favicon.svg';
/** Vite warns about chunks above this many kB; the single file's one chunk is about 1 MB. */
const SINGLE_FILE_WARNING_KB = 4000;
/** The entry script tag Vite writes into index.html. */
const ENTRY_SCRIPT = /<script type="module"[^>]*\ssrc="\.\/([^"]+)"[^>]*><\/script>/;

/** Vite's build options for one inline script: only index.html, no code splitting, no preload. */
function singleFilePlugin() {
  return {
    name: 'spline-lab:single-file',
    config(config) {
      config.build ??= {};
      config.build.modulePreload = false;
      // One script of about a megabyte is the point of this build: no warning for its size.
      config.build.chunkSizeWarningLimit = SINGLE_FILE_WARNING_KB;
      config.build.assetsInlineLimit = (file) => INLINED_ASSET.test(file);
      config.build.rollupOptions = {
        ...config.build.rollupOptions,
        input: { index: INDEX_HTML },
        output: { codeSplitting: false, entryFileNames: 'assets/[name].js' },
      };
    },
  };
}

/**
 * A script's text made safe inside <script>...</script>: "</script" and "<!--" would end or
 * change the element's raw text; "<\/" and "<\!--" mean the same in JavaScript strings and regexps.
 */
function inlineScriptText(code) {
  return code.replace(/<\/script/gi, '<\\/script').replace(/<!--/g, '<\\!--');
}

/** Builds the single file at `outFile`; returns its size in bytes. */
export async function buildSingleFile(outFile = DEFAULT_OUT) {
  const workDir = await mkdtemp(join(tmpdir(), 'spline-lab-single-'));
  try {
    await build({
      configFile: VITE_CONFIG,
      mode: SINGLE_MODE,
      logLevel: 'warn',
      clearScreen: false,
      plugins: [singleFilePlugin()],
      build: { outDir: workDir, emptyOutDir: true },
    });
    const html = await readFile(join(workDir, 'index.html'), 'utf8');
    const entry = ENTRY_SCRIPT.exec(html);
    if (entry === null) throw new Error('the built index.html has no entry <script type="module" src="...">');
    const scripts = (await readdir(join(workDir, 'assets'))).filter((name) => name.endsWith('.js'));
    if (scripts.length !== 1) throw new Error(`expected one script after inlining dynamic imports, found ${scripts.join(', ')}`);
    if (/<link[^>]+rel="(?:stylesheet|modulepreload)"/.test(html))
      throw new Error('the built index.html links a stylesheet or preload that would not be inlined');
    const code = await readFile(join(workDir, entry[1]), 'utf8');
    const icon = await readFile(join(workDir, ICON_FILE));
    const single = html
      .replace(ENTRY_SCRIPT, () => `<script type="module">${inlineScriptText(code)}</script>`)
      .replace(ICON_LINK, (_, before, after) => `${before}data:image/svg+xml;base64,${icon.toString('base64')}${after}`);
    await mkdir(dirname(outFile), { recursive: true });
    await writeFile(outFile, single);
    return Buffer.byteLength(single);
  } finally {
    await rm(workDir, { recursive: true, force: true });
  }
}

/** `node scripts/build-single.mjs [--out FILE]` */
async function main() {
  const outIndex = process.argv.indexOf('--out');
  const outFile = outIndex > 0 && process.argv[outIndex + 1] !== undefined ? resolve(process.argv[outIndex + 1]) : DEFAULT_OUT;
  const bytes = await buildSingleFile(outFile);
  console.log(`wrote ${outFile} (${(bytes / 1000).toFixed(1)} kB): open it from disk, no server needed`);
}

if (process.argv[1] !== undefined && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((error) => {
    console.error(`build:single failed: ${error instanceof Error ? error.message : String(error)}`);
    process.exit(1);
  });
}
