/**
 * `npm run build:package`: the npm package `spline-lab` in dist-package/ (or the directory given
 * with --out), ready for `npm pack` or `npm publish` from there, built in production mode whatever
 * NODE_ENV the caller has (scripts/lib/production-build.mjs):
 *
 *   spline-lab.js   import 'spline-lab'        defines <spline-lab> (web/src/app/element.ts)
 *   core.js         import 'spline-lab/core'   the typed core: loadSplineCore, solve, evaluate,
 *                                              sample, the data layout (web/src/core/index.ts)
 *   index.html, embed.html                     the app's pages, as `npm run build` writes them
 *                                              (the element's Share panel links to them)
 *   assets/                                    shared code, KaTeX (loaded on first use), the wasm
 *                                              module and the woff2 fonts, each a file of its own
 *   types/          the declarations of the public API: both entries and what their
 *                   declarations import (internals marked @internal are stripped, files no
 *                   entry reaches are left out)
 *   package.json (with a `files` list), README.md and CHANGELOG.md (packaging/npm/), LICENSE
 *   (the project's), LICENSE-KaTeX (KaTeX's, which the package bundles)
 *
 * Every module is a plain ES module with no bare imports (KaTeX is bundled, so the package has
 * no dependencies), and every asset URL is `new URL('assets/…', import.meta.url)`: the wasm is
 * read from its file: URL in Node and fetched next to the module in a browser, so the same files
 * work from node_modules through a bundler that follows such URLs (Vite, webpack), and from a CDN
 * path as <script type="module">; a bundler that does not (esbuild, Rollup) needs the files of
 * assets/ copied beside its output (packaging/npm/README.md).
 */
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { copyFile, mkdir, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { woff2FontsOnly } from './lib/katex-fonts.mjs';
import { productionBuild } from './lib/production-build.mjs';

const REPO_ROOT = fileURLToPath(new URL('..', import.meta.url));
const VITE_CONFIG = join(REPO_ROOT, 'vite.config.ts');
export const DEFAULT_PACKAGE_DIR = join(REPO_ROOT, 'dist-package');

/** The package's entry modules by output name (`<name>.js` at the package's root). */
export const PACKAGE_ENTRIES = Object.freeze({
  'spline-lab': join(REPO_ROOT, 'web', 'src', 'app', 'element.ts'),
  core: join(REPO_ROOT, 'web', 'src', 'core', 'index.ts'),
});

/** Where tsc writes the declarations, inside the package, and the entries' declaration files. */
const TYPES_DIR = 'types';
const ELEMENT_TYPES = `./${TYPES_DIR}/app/element.d.ts`;
const CORE_TYPES = `./${TYPES_DIR}/core/index.d.ts`;

/**
 * The app's pages, built beside the modules: the element's Share panel links to index.html and
 * embed.html in the module's own directory, so they must be there.
 */
const APP_PAGES = Object.freeze({
  index: join(REPO_ROOT, 'web', 'index.html'),
  embed: join(REPO_ROOT, 'web', 'embed.html'),
});

/** The licences the package carries: the project's, and KaTeX's (bundled into assets/). */
const LICENSES = Object.freeze({
  LICENSE: join(REPO_ROOT, 'LICENSE'),
  'LICENSE-KaTeX': join(REPO_ROOT, 'node_modules', 'katex', 'LICENSE'),
});
/** The package's own documents, from packaging/npm/. */
const DOCUMENTS = ['README.md', 'CHANGELOG.md'];
/** What `npm pack` takes (package.json and README.md always go in): never a tarball left beside them. */
const PACKAGE_FILES = [
  'spline-lab.js',
  'core.js',
  'index.html',
  'embed.html',
  'favicon.svg',
  'assets/',
  'types/',
  'CHANGELOG.md',
  ...Object.keys(LICENSES),
];

/** Vite's build options for the app's pages and `modules`, the modules at `<name>.js` beside them. */
function sitePlugin(modules) {
  return {
    name: 'spline-lab:site-with-modules',
    config(config) {
      config.build ??= {};
      // No preloading of a lazy chunk's imports (Vite's helper lists them by their file names): a
      // bundler that builds an app from the package names the chunks anew, and the old names
      // would be fetched in vain. Each chunk's own imports load it all the same.
      config.build.modulePreload = false;
      config.build.rollupOptions = {
        ...config.build.rollupOptions,
        input: { ...APP_PAGES, ...modules },
        // Keep every export of the modules (a library, not an app that uses only some).
        preserveEntrySignatures: 'strict',
        output: {
          ...config.build.rollupOptions?.output,
          entryFileNames: (chunk) => (Object.hasOwn(modules, chunk.name) ? '[name].js' : 'assets/[name]-[hash].js'),
        },
      };
    },
  };
}

/**
 * Builds the site (index.html, embed.html, as `npm run build` does) and `modules` (output name →
 * source module) as plain ES modules beside it into `outDir`, with the repository's
 * vite.config.ts: the same styles and assets as the app, in production mode, with KaTeX's woff2
 * fonts only. The SCORM build (scripts/build-scorm.mjs) uses it too.
 */
export async function buildSite(outDir, modules) {
  await productionBuild({
    configFile: VITE_CONFIG,
    logLevel: 'warn',
    clearScreen: false,
    plugins: [sitePlugin(modules), woff2FontsOnly()],
    build: { outDir, emptyOutDir: true },
  });
}

/** Writes the declarations of both entries (and what they import) under `outDir`/types. */
function writeDeclarations(outDir) {
  const result = spawnSync(
    'npx',
    ['tsc', '-p', join(REPO_ROOT, 'packaging', 'npm', 'tsconfig.json'), '--outDir', join(outDir, TYPES_DIR)],
    { cwd: REPO_ROOT, stdio: 'inherit' },
  );
  if (result.status !== 0) throw new Error(`tsc could not write the type declarations (exit ${result.status ?? result.signal})`);
}

/** A relative module specifier in a declaration file: `from './x'`, `import('../y')`. */
const RELATIVE_SPECIFIER = /((?:from|import)\s*\(?\s*)(['"])(\.{1,2}\/[^'"]*)\2/g;

/**
 * Gives every relative import in the declarations under `typesDir` its file: './layout' becomes
 * './layout.js' and '../core' '../core/index.js', as Node's ES module resolution (TypeScript's
 * "NodeNext") requires; tsc copies the extensionless specifiers of our Vite sources as they are.
 */
async function addDeclarationExtensions(typesDir) {
  const files = (await readdir(typesDir, { recursive: true })).filter((name) => name.endsWith('.d.ts'));
  for (const file of files) {
    const path = join(typesDir, file);
    const text = await readFile(path, 'utf8');
    const fixed = text.replace(RELATIVE_SPECIFIER, (whole, keyword, quote, specifier) => {
      if (/\.js$/.test(specifier)) return whole;
      const target = resolve(dirname(path), specifier);
      const withFile = existsSync(`${target}.d.ts`)
        ? `${specifier}.js`
        : existsSync(join(target, 'index.d.ts'))
          ? `${specifier}/index.js`
          : null;
      if (withFile === null) throw new Error(`${file} imports ${specifier}, which has no declaration file`);
      return `${keyword}${quote}${withFile}${quote}`;
    });
    if (fixed !== text) await writeFile(path, fixed);
  }
}

/** The declaration files that `entries` (paths) import, directly or not, the entries included. */
async function reachableDeclarations(entries) {
  const reached = new Set();
  const waiting = [...entries];
  while (waiting.length > 0) {
    const path = waiting.pop();
    if (reached.has(path)) continue;
    reached.add(path);
    const text = await readFile(path, 'utf8');
    for (const [, , , specifier] of text.matchAll(RELATIVE_SPECIFIER)) {
      waiting.push(resolve(dirname(path), specifier.replace(/\.js$/, '.d.ts')));
    }
  }
  return reached;
}

/**
 * Leaves in the package `outDir` only the declarations its entries reach: tsc writes one for
 * every module the entries' sources import (the whole app), most of which no public type names.
 */
async function keepPublicDeclarations(outDir) {
  const typesDir = join(outDir, TYPES_DIR);
  const reached = await reachableDeclarations([ELEMENT_TYPES, CORE_TYPES].map((entry) => join(outDir, entry)));
  for (const file of await readdir(typesDir, { recursive: true })) {
    const path = join(typesDir, file);
    if (path.endsWith('.d.ts') && !reached.has(path)) await rm(path);
  }
  // Directories left empty.
  const directories = (await readdir(typesDir, { recursive: true, withFileTypes: true })).filter((entry) => entry.isDirectory());
  for (const directory of directories
    .map((entry) => join(entry.parentPath, entry.name))
    .sort()
    .reverse()) {
    if ((await readdir(directory)).length === 0) await rm(directory, { recursive: true });
  }
}

/** The package's package.json: name, version, licence and description from the repository's. */
async function packageManifest() {
  const root = JSON.parse(await readFile(join(REPO_ROOT, 'package.json'), 'utf8'));
  return {
    name: root.name,
    version: root.version,
    description: root.description,
    license: root.license,
    type: 'module',
    main: './spline-lab.js',
    types: ELEMENT_TYPES,
    exports: {
      '.': { types: ELEMENT_TYPES, default: './spline-lab.js' },
      './core': { types: CORE_TYPES, default: './core.js' },
      './package.json': './package.json',
    },
    // Importing the element defines it: a bundler must keep that module even if nothing is used.
    sideEffects: ['./spline-lab.js', './assets/*.js'],
    files: PACKAGE_FILES,
    engines: root.engines,
    keywords: ['spline', 'hermite', 'catmull-rom', 'web-component', 'custom-element', 'webassembly', 'teaching'],
  };
}

/** Builds the whole package into `outDir` (emptied first); resolves to `outDir`. */
export async function buildPackage(outDir = DEFAULT_PACKAGE_DIR) {
  await rm(outDir, { recursive: true, force: true });
  await buildSite(outDir, PACKAGE_ENTRIES);
  writeDeclarations(outDir);
  // tsc writes no declarations for a .d.ts source: wasm-bindgen's, which core/error.ts imports.
  await mkdir(join(outDir, TYPES_DIR, 'core', 'wasm'));
  await copyFile(
    join(REPO_ROOT, 'web', 'src', 'core', 'wasm', 'spline_wasm.d.ts'),
    join(outDir, TYPES_DIR, 'core', 'wasm', 'spline_wasm.d.ts'),
  );
  await addDeclarationExtensions(join(outDir, TYPES_DIR));
  await keepPublicDeclarations(outDir);
  await writeFile(join(outDir, 'package.json'), `${JSON.stringify(await packageManifest(), null, 2)}\n`);
  for (const document of DOCUMENTS) await copyFile(join(REPO_ROOT, 'packaging', 'npm', document), join(outDir, document));
  for (const [name, source] of Object.entries(LICENSES)) await copyFile(source, join(outDir, name));
  return outDir;
}

/** `node scripts/build-package.mjs [--out DIR]` */
async function main() {
  const outIndex = process.argv.indexOf('--out');
  const outDir = outIndex > 0 && process.argv[outIndex + 1] !== undefined ? resolve(process.argv[outIndex + 1]) : DEFAULT_PACKAGE_DIR;
  await buildPackage(outDir);
  console.log(`wrote the package spline-lab to ${outDir}: check it with \`npm pack ${outDir}\``);
}

if (process.argv[1] !== undefined && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((error) => {
    console.error(`build:package failed: ${error instanceof Error ? error.message : String(error)}`);
    process.exit(1);
  });
}
