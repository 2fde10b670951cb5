/**
 * Runs a command of web/src/cli (TypeScript) with no build step of the user's: the command is
 * bundled by esbuild into one ES module the first time it runs for the current sources, kept under
 * node_modules/.cache/spline-lab-cli/<digest of web/src>/ with the wasm modules beside it (where
 * the core's `new URL('./wasm/…', import.meta.url)` finds them), and imported from there; every
 * later run of the same sources imports the kept bundle (a start of about 0.15 s of CPU instead of
 * a second for compiling the sources again). The command sets process.exitCode when it is done. It
 * needs the wasm core built by scripts/bootstrap.mjs (which `npm start` and `npm test` run).
 */
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { cp, mkdir, mkdtemp, readdir, readFile, rename, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { build } from 'esbuild';

const REPO_ROOT = fileURLToPath(new URL('../..', import.meta.url));
const SOURCES = join(REPO_ROOT, 'web', 'src');
const WASM_DIR = join(SOURCES, 'core', 'wasm');
/** What wasm-bindgen writes for web/src/core to load: all three modules (the CLI reads each). */
const WASM_OUTPUTS = ['spline_wasm', 'spline_later_wasm', 'spline_bspline_wasm'].flatMap((name) => [`${name}.js`, `${name}_bg.wasm`]);
const CACHE_DIR = join(REPO_ROOT, 'node_modules', '.cache', 'spline-lab-cli');
/** A bundle still being written is in a folder named so (then renamed into place whole). */
const BUILDING_PREFIX = '.building-';

/** SHA-256 of the paths and contents of every file under web/src, in a fixed order (16 hex digits). */
async function sourceDigest() {
  const hash = createHash('sha256');
  const files = (await readdir(SOURCES, { recursive: true, withFileTypes: true }))
    .filter((entry) => entry.isFile())
    .map((entry) => join(entry.parentPath, entry.name))
    .sort();
  for (const file of files) hash.update(`${file.slice(SOURCES.length)}\0`).update(await readFile(file));
  return hash.digest('hex').slice(0, 16);
}

/** The file name of `entry`'s bundle: web/src/cli/main.ts is main.mjs. */
function bundleName(entry) {
  return `${entry.split('/').at(-1).replace(/\.ts$/, '')}.mjs`;
}

/**
 * The folder of the current sources' bundles, made when missing: every command of web/src/cli is
 * bundled into it at once (they share the sources), with the wasm modules in its wasm/.
 */
async function bundleDir(entry) {
  const kept = join(CACHE_DIR, await sourceDigest());
  if (existsSync(join(kept, bundleName(entry)))) return kept;
  await mkdir(CACHE_DIR, { recursive: true });
  const work = await mkdtemp(join(CACHE_DIR, BUILDING_PREFIX));
  try {
    const commands = (await readdir(join(SOURCES, 'cli'))).filter((name) => name.endsWith('-main.ts') || name === 'main.ts');
    await build({
      entryPoints: Object.fromEntries(commands.map((name) => [name.replace(/\.ts$/, ''), join(SOURCES, 'cli', name)])),
      outdir: work,
      outExtension: { '.js': '.mjs' },
      bundle: true,
      platform: 'node',
      format: 'esm',
      target: 'node20',
      logLevel: 'error',
    });
    await cp(WASM_DIR, join(work, 'wasm'), { recursive: true, filter: (path) => !path.endsWith('.d.ts') });
    // Bundles of older sources are of no more use (another run's bundle in progress is left alone).
    for (const old of await readdir(CACHE_DIR)) {
      if (!old.startsWith(BUILDING_PREFIX) && join(CACHE_DIR, old) !== kept)
        await rm(join(CACHE_DIR, old), { recursive: true, force: true });
    }
    await rename(work, kept).catch((error) => {
      if (!existsSync(join(kept, bundleName(entry)))) throw error; // another run kept the same bundle first
    });
  } finally {
    await rm(work, { recursive: true, force: true });
  }
  return kept;
}

/** Runs the TypeScript command `entry` (a path from the repository's root, e.g. "web/src/cli/main.ts"). */
export async function runCli(entry) {
  if (WASM_OUTPUTS.every((output) => existsSync(join(WASM_DIR, output)))) {
    await import(pathToFileURL(join(await bundleDir(entry), bundleName(entry))).href);
  } else {
    console.error('The wasm core is not built: run `node scripts/bootstrap.mjs` first (npm start and npm test run it).');
    process.exitCode = 1;
  }
}
