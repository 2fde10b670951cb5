/**
 * The Node side of every command of web/src/cli: runs one command with the process's arguments,
 * files and streams, and sets the exit status. Whatever goes wrong ends in one line on stderr and
 * exit status 1, never a stack trace.
 */
import { writeSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { text } from 'node:stream/consumers';
import { loadSplineCore, type SplineCore } from '../core';
import type { SolveIo } from './solve';

/** The file descriptors of standard output and standard error. */
const STDOUT = 1;
const STDERR = 2;

/** A command: its arguments (the words after `npm run NAME --`), the core and the process's streams; returns the exit status. */
export type Command = (args: readonly string[], core: SplineCore, io: SolveIo) => Promise<number>;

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

/** Runs `command` (called `npm run name` in the one line of an unexpected failure) on the process. */
export async function runOnProcess(name: string, command: Command): Promise<void> {
  try {
    process.exitCode = await command(process.argv.slice(2), await loadSplineCore(), {
      readFile: (path) => readFile(path, 'utf8'),
      readStdin: () => text(process.stdin),
      writeOut: (output) => writeAll(STDOUT, output),
      writeError: (message) => writeAll(STDERR, message),
    });
  } catch (cause) {
    const message = cause instanceof Error ? cause.message : String(cause);
    writeAll(STDERR, `npm run ${name} failed: ${message.split('\n', 1)[0]}\n`);
    process.exitCode = 1;
  }
}
