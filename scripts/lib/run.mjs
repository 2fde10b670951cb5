/**
 * Shared helpers for scripts/bootstrap.mjs and scripts/test.mjs: running tools from the repository
 * root, reporting one line per step, and comparing file times.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { homedir } from 'node:os';
import { delimiter, join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root (scripts/lib/../..); every command runs here. */
export const REPO_ROOT = fileURLToPath(new URL('../../', import.meta.url));

/** `cargo install` puts binaries here; a fresh shell may not have it on PATH yet. */
const CARGO_BIN_DIR = join(process.env.CARGO_HOME ?? join(homedir(), '.cargo'), 'bin');

/** The environment for child processes: ours, with cargo's bin directory on PATH. */
export const TOOL_ENV = Object.freeze({
  ...process.env,
  PATH: [process.env.PATH ?? '', CARGO_BIN_DIR].filter((part) => part !== '').join(delimiter),
});

/** Thrown when a required tool is not installed; `message` says which and how to get it. */
export class MissingToolError extends Error {}

/** Prints a step that is done or was already done: "✓ wasm-bindgen 0.2.130 present". */
export function reportDone(message) {
  console.log(`✓ ${message}`);
}

/** Prints a step that is about to do work (its tool's own output follows). */
export function reportStarting(message) {
  console.log(`→ ${message}`);
}

/** Prints a failure: "✗ message". */
export function reportFailure(message) {
  console.error(`✗ ${message}`);
}

/**
 * Runs `command args` in the repository root and returns its trimmed standard output, or null
 * when the command is not installed or exits non-zero. For questions such as `tool --version`.
 * @param {string} command
 * @param {readonly string[]} args
 * @returns {string | null}
 */
export function queryTool(command, args) {
  const result = spawnSync(command, args, { cwd: REPO_ROOT, env: TOOL_ENV, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  if (result.error !== undefined || result.status !== 0) return null;
  return result.stdout.trim();
}

/**
 * Runs `command args` in the repository root with its output shown, and throws when it cannot
 * start (MissingToolError, naming `installHint`) or exits non-zero.
 * @param {string} command
 * @param {readonly string[]} args
 * @param {{ installHint?: string, env?: NodeJS.ProcessEnv }} [options]
 */
export function runTool(command, args, options = {}) {
  const result = spawnSync(command, args, { cwd: REPO_ROOT, env: options.env ?? TOOL_ENV, stdio: ['ignore', 'inherit', 'inherit'] });
  const shown = [command, ...args].join(' ');
  if (result.error !== undefined) {
    if (/** @type {NodeJS.ErrnoException} */ (result.error).code === 'ENOENT') {
      throw new MissingToolError(
        `${command} is not installed (needed for \`${shown}\`)${options.installHint ? `: ${options.installHint}` : ''}`,
      );
    }
    throw new Error(`\`${shown}\` could not start: ${result.error.message}`);
  }
  if (result.status !== 0) {
    throw new Error(`\`${shown}\` failed (${result.signal ?? `exit code ${result.status}`})`);
  }
}

/**
 * The latest modification time (ms) of the given files and of every file below the given
 * directories; 0 when none exists.
 * @param {readonly string[]} paths absolute paths
 * @returns {number}
 */
export function newestModification(paths) {
  let newest = 0;
  for (const path of paths) {
    if (!existsSync(path)) continue;
    const info = statSync(path);
    if (info.isDirectory()) {
      const children = readdirSync(path).map((name) => join(path, name));
      newest = Math.max(newest, newestModification(children));
    } else {
      newest = Math.max(newest, info.mtimeMs);
    }
  }
  return newest;
}

/**
 * The earliest modification time (ms) of the given files, or null when any of them is missing.
 * @param {readonly string[]} paths absolute paths
 * @returns {number | null}
 */
export function oldestModification(paths) {
  let oldest = Infinity;
  for (const path of paths) {
    if (!existsSync(path)) return null;
    oldest = Math.min(oldest, statSync(path).mtimeMs);
  }
  return oldest;
}
