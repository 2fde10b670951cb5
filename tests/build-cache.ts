/**
 * Builds that tests share, made once for the sources they come from: the first test file (of this
 * run, or of any earlier run with the same sources) that asks for a build makes it, the others
 * find it. A build is named by a digest of the contents of its sources and kept under
 * node_modules/.cache/spline-lab-<name>/<digest>/build/ (npm empties node_modules/.cache when it
 * installs, which is what a change of packages needs anyway); a build of older sources is deleted
 * when a new one is made. Used for the site (tests/browser/harness.ts's builtApp) and the npm
 * package's tarball (tests/package-fixture.ts).
 *
 *   const dir = await cachedBuild('site', SITE_SOURCES, (outDir) => buildInto(outDir));
 *
 * Treat the directory as read-only: copy it to change it.
 */
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, readdir, readFile, rename, rm, stat, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const REPO_ROOT = fileURLToPath(new URL('../', import.meta.url));

/** What a build of the app is made from (besides the npm packages, in package-lock.json): a change to any of these makes a new build. */
export const SITE_SOURCES: readonly string[] = [
  'web/src',
  'web/public',
  'web/index.html',
  'web/embed.html',
  'web/test-pages',
  'vite.config.ts',
  'package.json',
  'package-lock.json',
];

/** The file written beside a build once it is finished, and the build's own folder. */
const COMPLETE_MARK = 'complete';
const BUILD_FOLDER = 'build';
/** The name of a build still in progress begins so. */
const BUILDING_PREFIX = '.building-';

/** SHA-256 of the paths and contents of every file under `sources` (paths from the repository's root), in a fixed order. */
export async function sourceDigest(sources: readonly string[]): Promise<string> {
  const hash = createHash('sha256');
  for (const source of sources) {
    const path = join(REPO_ROOT, source);
    const files = (await stat(path)).isDirectory()
      ? (await readdir(path, { recursive: true, withFileTypes: true }))
          .filter((entry) => entry.isFile())
          .map((entry) => join(entry.parentPath, entry.name))
      : [path];
    for (const file of files.sort()) hash.update(`${file.slice(REPO_ROOT.length)}\0`).update(await readFile(file));
  }
  return hash.digest('hex').slice(0, 16);
}

/**
 * The directory of the build `name` of the current `sources`: found, or made by `build(outDir)`
 * in a fresh directory that is then moved in whole (a reader never sees half a build; when two
 * test files build at once, the first to finish is kept).
 */
export async function cachedBuild(name: string, sources: readonly string[], build: (outDir: string) => Promise<void>): Promise<string> {
  const cacheDir = join(REPO_ROOT, 'node_modules', '.cache', `spline-lab-${name}`);
  const cached = join(cacheDir, await sourceDigest(sources));
  if (existsSync(join(cached, COMPLETE_MARK))) return join(cached, BUILD_FOLDER);
  await mkdir(cacheDir, { recursive: true });
  const workDir = await mkdtemp(join(cacheDir, BUILDING_PREFIX));
  try {
    await build(join(workDir, BUILD_FOLDER));
    await writeFile(join(workDir, COMPLETE_MARK), `${new Date().toISOString()}\n`);
    // Builds of older sources are of no more use (another file's build in progress is left alone).
    for (const old of await readdir(cacheDir)) {
      if (!old.startsWith(BUILDING_PREFIX) && join(cacheDir, old) !== cached)
        await rm(join(cacheDir, old), { recursive: true, force: true });
    }
    await rename(workDir, cached).catch((error: NodeJS.ErrnoException) => {
      if (!existsSync(join(cached, COMPLETE_MARK))) throw error; // another test file cached the same build first
    });
  } finally {
    await rm(workDir, { recursive: true, force: true });
  }
  return join(cached, BUILD_FOLDER);
}
