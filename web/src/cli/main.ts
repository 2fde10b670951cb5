/**
 * The Node entry of `npm run solve` (scripts/solve.mjs imports it through Vite's module runner):
 * wires runSolve to the process's arguments, files and streams, and sets the exit status.
 */
import { readFile } from 'node:fs/promises';
import { text } from 'node:stream/consumers';
import { loadSplineCore } from '../core';
import { runSolve } from './solve';

process.exitCode = await runSolve(process.argv.slice(2), await loadSplineCore(), {
  readFile: (path) => readFile(path, 'utf8'),
  readStdin: () => text(process.stdin),
  writeOut: (output) => process.stdout.write(output),
  writeError: (message) => process.stderr.write(message),
});
