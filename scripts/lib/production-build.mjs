/**
 * Vite's production build, whatever NODE_ENV the caller has: Vite takes `import.meta.env.DEV`
 * from NODE_ENV, and Vitest sets it to "test", under which a build would keep its development
 * branches (a package tested that way is not the one a user gets). NODE_ENV is "production" for
 * the build and restored after it.
 */
import { build } from 'vite';

/** `build(options)` in production mode, with NODE_ENV=production for its duration. */
export async function productionBuild(options) {
  const before = process.env.NODE_ENV;
  process.env.NODE_ENV = 'production';
  try {
    return await build({ ...options, mode: 'production' });
  } finally {
    if (before === undefined) delete process.env.NODE_ENV;
    else process.env.NODE_ENV = before;
  }
}
