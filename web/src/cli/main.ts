/**
 * The Node entry of `npm run solve` (scripts/solve.mjs imports it through Vite's module runner):
 * wires runSolve to the process's arguments, files and streams, and sets the exit status. Whatever
 * goes wrong ends in one line on stderr and exit status 1, never a stack trace.
 */
import { writeSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { text } from 'node:stream/consumers';
import { loadSplineCore } from '../core';
import { runSolve } from './solve';

/** The file descriptors of standard output and standard error. */
const STDOUT = 1;
const STDERR = 2;

/** Writes all of `output` to `descriptor` before returning (a pipe may take it in parts). */
function writeAll(descriptor: number, output: string): void {
  const bytes = Buffer.from(output);
  for (let written = 0; written < bytes.length; ) {
    try {
      written += writeSync(descriptor, bytes, written);
    } catch (cause) {
      // A non-blocking pipe that is full: wait for the reader, then go on.
      if ((cause as NodeJS.ErrnoException).code !== 'EAGAIN') throw cause;
    }
  }
}

try {
  process.exitCode = await runSolve(process.argv.slice(2), await loadSplineCore(), {
    readFile: (path) => readFile(path, 'utf8'),
    readStdin: () => text(process.stdin),
    writeOut: (output) => writeAll(STDOUT, output),
    writeError: (message) => writeAll(STDERR, message),
  });
} catch (cause) {
  const message = cause instanceof Error ? cause.message : String(cause);
  writeAll(STDERR, `npm run solve failed: ${message.split('\n', 1)[0]}\n`);
  process.exitCode = 1;
}
