/**
 * The browser project's globalSetup (vite.config.ts): before the first browser test file, one
 * Vite dev server over web/ and one system Chromium; after the last, whether tests passed or
 * failed, both are closed. The files reach them through `inject('appUrl')` and
 * `inject('chromiumEndpoint')`, as tests/browser/harness.ts's withPage() and appUrl() do.
 */
import type { TestProject } from 'vitest/node';
import { launchBrowserServer, startServer } from './harness';

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const [server, chromium] = await Promise.allSettled([startServer(), launchBrowserServer()]);
  if (server.status === 'rejected' || chromium.status === 'rejected') {
    if (server.status === 'fulfilled') await server.value.close();
    if (chromium.status === 'fulfilled') await chromium.value.close();
    throw server.status === 'rejected' ? server.reason : (chromium as PromiseRejectedResult).reason;
  }
  project.provide('appUrl', server.value.url);
  project.provide('chromiumEndpoint', chromium.value.wsEndpoint());
  return async () => {
    await Promise.allSettled([chromium.value.close(), server.value.close()]);
  };
}
