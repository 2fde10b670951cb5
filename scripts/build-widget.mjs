/**
 * `npm run build:widget`: the Jupyter widget's front end (web/src/app/widget.ts) as the one ES
 * module that anywidget loads, python/src/spline_lab/static/widget.js. anywidget imports the module's text from a blob: URL, next to which nothing can be
 * fetched, so everything is inside it:
 *   - every dynamic import inlined (KaTeX, for the stepper), so there is one script;
 *   - the wasm core and the woff2 fonts as data: URLs (web/src/core fetches the wasm from its URL,
 *     and fetching a data: URL works anywhere); the older font formats are only fallbacks after
 *     woff2, never fetched, and are taken out of KaTeX's stylesheet: their URLs, relative to a
 *     blob: URL, could not even be resolved.
 * The module is built, not committed: build it before `pip install ./python` (the package's build
 * stops without it); tests/browser/jupyter.test.ts builds it first.
 */
import { copyFile, mkdir, mkdtemp, rm, stat } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { woff2FontsOnly } from './lib/katex-fonts.mjs';
import { productionBuild } from './lib/production-build.mjs';

const REPO_ROOT = fileURLToPath(new URL('..', import.meta.url));
const VITE_CONFIG = join(REPO_ROOT, 'vite.config.ts');
const WIDGET_ENTRY = join(REPO_ROOT, 'web', 'src', 'app', 'widget.ts');
const WIDGET_MODULE = join(REPO_ROOT, 'python', 'src', 'spline_lab', 'static', 'widget.js');
const WIDGET_FILE = 'widget.js';
/** Assets written into the module as data: URLs (woff2FontsOnly leaves no other fonts). */
const INLINED_ASSET = /\.(wasm|woff2)$/i;
/** Vite warns about chunks above this many kB; the widget's one chunk is about 1 MB. */
const WIDGET_WARNING_KB = 4000;

/** Vite's build options for one ES module of widget.ts that keeps its exports (anywidget reads `default`). */
function widgetModulePlugin() {
  return {
    name: 'spline-lab:widget-module',
    enforce: 'pre',
    config(config) {
      config.build ??= {};
      config.build.modulePreload = false;
      config.build.chunkSizeWarningLimit = WIDGET_WARNING_KB;
      config.build.assetsInlineLimit = (file) => INLINED_ASSET.test(file);
      config.build.rollupOptions = {
        ...config.build.rollupOptions,
        input: { widget: WIDGET_ENTRY },
        preserveEntrySignatures: 'exports-only',
        output: { format: 'es', codeSplitting: false, entryFileNames: WIDGET_FILE },
      };
    },
  };
}

/** Builds the widget's module at WIDGET_MODULE; returns its size in bytes. */
async function buildWidget() {
  const workDir = await mkdtemp(join(tmpdir(), 'spline-lab-widget-'));
  try {
    await productionBuild({
      configFile: VITE_CONFIG,
      logLevel: 'warn',
      clearScreen: false,
      plugins: [widgetModulePlugin(), woff2FontsOnly()],
      build: { outDir: workDir, emptyOutDir: true },
    });
    await mkdir(dirname(WIDGET_MODULE), { recursive: true });
    await copyFile(join(workDir, WIDGET_FILE), WIDGET_MODULE);
    return (await stat(WIDGET_MODULE)).size;
  } finally {
    await rm(workDir, { recursive: true, force: true });
  }
}

try {
  const bytes = await buildWidget();
  console.log(`wrote ${WIDGET_MODULE} (${(bytes / 1000).toFixed(1)} kB): the module anywidget loads (python/)`);
} catch (error) {
  console.error(`build:widget failed: ${error instanceof Error ? error.message : String(error)}`);
  process.exit(1);
}
