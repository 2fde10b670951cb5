/**
 * Runs before every browser test file (the browser project's setupFiles in vite.config.ts):
 * after the file, its connection to the shared Chromium is closed. The Chromium itself and the
 * dev server belong to tests/browser/global-setup.ts.
 */
import { afterAll } from 'vitest';
import { disconnectBrowser } from './harness';

afterAll(disconnectBrowser);
