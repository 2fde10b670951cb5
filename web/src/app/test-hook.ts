/**
 * The hook the browser tests and the UI benchmark drive the app with: the mounted app as its
 * root's `splineLab` property (never a global), and `<spline-lab>`'s `lab` while an exercise is open.
 * It reads everything, an exercise's solution and hidden settings too, so it exists only under the
 * dev server and in a build made in HOOK_MODE (the tests' and the benchmark's builds of dist/):
 * `vite build` (mode production) folds hooksInstalled() to false and drops the hook.
 */
import type { SplineLab } from './mount';

/** The Vite mode of a build that keeps the hook (`vite build --mode instrumented`). */
export const HOOK_MODE = 'instrumented';

/** The Vite mode of the dev server (`npm start`, the browser tests' server). */
const DEV_SERVER_MODE = 'development';

/**
 * Whether this build has the test hook: the dev server, or a build in HOOK_MODE. By the mode, not
 * by import.meta.env.DEV, which follows NODE_ENV: a build made inside the test runner
 * (NODE_ENV=test) would have it.
 */
export function hooksInstalled(): boolean {
  return import.meta.env.MODE === DEV_SERVER_MODE || import.meta.env.MODE === HOOK_MODE;
}

/**
 * Makes `lab` the `splineLab` property of `root` where the hook is installed, once every view that
 * arrives after the first paint is mounted (or could not be fetched: SplineLab.viewsLoaded), so
 * that what a test drives is all there; elsewhere does nothing.
 */
export function exposeForTests(root: HTMLElement, lab: SplineLab): void {
  if (!hooksInstalled()) return;
  void lab.viewsLoaded.then(() => Object.defineProperty(root, 'splineLab', { value: lab, configurable: true }));
}
