/**
 * `npm run solve -- FILE` (or `-` for standard input): the spline core from the command line.
 * The command itself is TypeScript (web/src/cli/solve.ts); Vite's module runner runs it, so it
 * needs no build step and no dependency beyond Vite. It needs the wasm core built by
 * scripts/bootstrap.mjs (which `npm start` and `npm test` run).
 */
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const REPO_ROOT = fileURLToPath(new URL('..', import.meta.url));
/** The TypeScript entry; it sets process.exitCode when it is done. */
const ENTRY = fileURLToPath(new URL('../web/src/cli/main.ts', import.meta.url));
/** What wasm-bindgen writes for web/src/core to load. */
const WASM_OUTPUTS = ['spline_wasm.js', 'spline_wasm_bg.wasm'].map((name) => new URL(`../web/src/core/wasm/${name}`, import.meta.url));

if (WASM_OUTPUTS.every((output) => existsSync(output))) {
  await runnerImport(ENTRY, { root: REPO_ROOT, logLevel: 'error' });
} else {
  console.error('The wasm core is not built: run `node scripts/bootstrap.mjs` first (npm start and npm test run it).');
  process.exitCode = 1;
}
