/**
 * `npm run solve -- FILE` (or `-` for standard input): the spline core from the command line.
 * The command itself is TypeScript (web/src/cli/solve.ts); Vite's module runner runs it, so it
 * needs no build step and no dependency beyond Vite.
 */
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const REPO_ROOT = fileURLToPath(new URL('..', import.meta.url));
/** The TypeScript entry; it sets process.exitCode when it is done. */
const ENTRY = fileURLToPath(new URL('../web/src/cli/main.ts', import.meta.url));

await runnerImport(ENTRY, { root: REPO_ROOT, logLevel: 'error' });
