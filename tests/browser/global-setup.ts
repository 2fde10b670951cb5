/**
 * The browser project's globalSetup (vite.config.ts): before the first browser test file, the
 * production build of the app served over HTTP (built once for the sources: tests/build-cache.ts),
 * one Vite dev server over web/ (for the tests that import source modules into a page, and the
 * test pages under web/test-pages/), and one system Chromium; after the last, whether tests passed
 * or failed, all are closed. The files reach them through `inject('appUrl')`, `inject('devUrl')`
 * and `inject('chromiumEndpoint')`, as tests/browser/harness.ts's withPage(), appUrl(), devUrl()
 * and browser() do.
 */
import type { TestProject } from 'vitest/node';
import { builtApp, launchBrowserServer, startServer, startStaticServer } from './harness';

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const started = await Promise.allSettled([
    builtApp().then((root) => startStaticServer({ root })),
    startServer(),
    launchBrowserServer(),
  ] as const);
  const [site, dev, chromium] = started;
  if (site.status === 'rejected' || dev.status === 'rejected' || chromium.status === 'rejected') {
    await Promise.allSettled(started.map((result) => (result.status === 'fulfilled' ? result.value.close() : undefined)));
    throw (started.find((result) => result.status === 'rejected') as PromiseRejectedResult).reason;
  }
  project.provide('appUrl', site.value.url);
  project.provide('devUrl', dev.value.url);
  project.provide('chromiumEndpoint', chromium.value.wsEndpoint());
  return async () => {
    await Promise.allSettled([chromium.value.close(), dev.value.close(), site.value.close()]);
  };
}
