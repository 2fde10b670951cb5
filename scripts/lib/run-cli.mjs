/**
 * Runs a command of web/src/cli (TypeScript) through Vite's module runner, so that it needs no
 * build step and no dependency beyond Vite; the command sets process.exitCode when it is done. It
 * needs the wasm core built by scripts/bootstrap.mjs (which `npm start` and `npm test` run).
 */
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const REPO_ROOT = fileURLToPath(new URL('../..', import.meta.url));
/** What wasm-bindgen writes for web/src/core to load: both modules (the CLI reads the second too). */
const WASM_OUTPUTS = ['spline_wasm.js', 'spline_wasm_bg.wasm', 'spline_later_wasm.js', 'spline_later_wasm_bg.wasm'].map(
  (name) => new URL(`../../web/src/core/wasm/${name}`, import.meta.url),
);

/** Imports the TypeScript entry `entry` (a path from the repository's root, e.g. "web/src/cli/main.ts"). */
export async function runCli(entry) {
  if (WASM_OUTPUTS.every((output) => existsSync(output))) {
    await runnerImport(fileURLToPath(new URL(`../../${entry}`, import.meta.url)), { root: REPO_ROOT, logLevel: 'error' });
  } else {
    console.error('The wasm core is not built: run `node scripts/bootstrap.mjs` first (npm start and npm test run it).');
    process.exitCode = 1;
  }
}
