/**
 * Where the system Chromium is, and how we launch it: shared by scripts/test.mjs (which makes
 * sure it exists before the browser tests) and tests/browser/harness.ts (which launches it).
 */
import { existsSync } from 'node:fs';

/** Debian's package `chromium` installs here. */
export const DEFAULT_CHROMIUM_PATH = '/usr/bin/chromium';

/** Headless, sandbox-free (CI runs as root), and quiet: no updates, sync or first-run UI. */
export const CHROMIUM_FLAGS = Object.freeze([
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
]);

/** The Chromium executable to use: $CHROMIUM_PATH when set, else the Debian default. */
export function chromiumPath() {
  const fromEnv = process.env.CHROMIUM_PATH;
  return fromEnv !== undefined && fromEnv !== '' ? fromEnv : DEFAULT_CHROMIUM_PATH;
}

/** True when chromiumPath() names an existing file. */
export function chromiumExists() {
  return existsSync(chromiumPath());
}
