/**
 * The npm package as a user gets it, for tests/package.test.ts (Node),
 * tests/browser/package.test.ts and tests/browser/examples.test.ts (Chromium): `npm run
 * build:package`'s script builds it, `npm pack` packs it (the tarball is cached by the digest of
 * its sources), and a fresh project installs the tarball (offline: the package has no
 * dependencies, so npm needs no registry). Nothing of the repository is on the
 * project's module path: what it imports comes from the tarball.
 *
 *   const installed = await installPackedPackage();
 *   installed.projectDir    // a temporary project with node_modules/spline-lab
 *   installed.packageDir    // that installed package, e.g. to serve as a CDN would
 *   await installed.remove();
 */
import { execFile } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, readdir, readFile, rename, rm, stat, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';

const run = promisify(execFile);

export const REPO_ROOT = fileURLToPath(new URL('../', import.meta.url));
const BUILD_SCRIPT = join(REPO_ROOT, 'scripts', 'build-package.mjs');
export const PACKAGE_NAME = 'spline-lab';

/** A build, a pack and an install: seconds each on 2 shared cores. */
export const PACKAGE_TIMEOUT_MS = 180_000;

export interface InstalledPackage {
  /** The tarball `npm pack` wrote. */
  readonly tarball: string;
  /** The files in the tarball, relative to the package's root (from `npm pack --json`). */
  readonly files: readonly string[];
  /** A fresh project ({ "type": "module" }) with the tarball installed. */
  readonly projectDir: string;
  /** The installed package: projectDir/node_modules/spline-lab. */
  readonly packageDir: string;
  /** Runs `node` on `script` (a file in projectDir) with `args`; resolves to its standard output. */
  runNode(script: string, args?: readonly string[]): Promise<string>;
  remove(): Promise<void>;
}

/**
 * Everything the package is built from: a change to any of these files makes a new tarball. The
 * digest names the cached tarball (node_modules/.cache/spline-lab-package/), so that the test
 * files of one run, and runs with no change in between, build and pack once.
 */
const PACKAGE_SOURCES = [
  'web/src',
  'web/public',
  'web/index.html',
  'web/embed.html',
  'packaging',
  'LICENSE',
  'scripts/build-package.mjs',
  'scripts/lib/katex-fonts.mjs',
  'scripts/lib/production-build.mjs',
  'vite.config.ts',
  'package.json',
  'package-lock.json',
];
const CACHE_DIR = join(REPO_ROOT, 'node_modules', '.cache', 'spline-lab-package');

/** SHA-256 of the paths and contents of every file under PACKAGE_SOURCES, in a fixed order. */
async function sourceDigest(): Promise<string> {
  const hash = createHash('sha256');
  for (const source of PACKAGE_SOURCES) {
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

interface PackedPackage {
  readonly tarball: string;
  readonly files: readonly string[];
}

/** The packed tarball of the current sources: from the cache, or built, packed and cached (moved in whole, so a reader never sees half). */
async function packedPackage(): Promise<PackedPackage> {
  const cached = join(CACHE_DIR, await sourceDigest());
  const manifest = join(cached, 'packed.json');
  if (!existsSync(manifest)) {
    const workDir = await mkdtemp(join(tmpdir(), 'spline-lab-pack-'));
    try {
      const builtDir = join(workDir, 'built');
      const packDir = join(workDir, 'packed');
      await mkdir(packDir);
      await run(process.execPath, [BUILD_SCRIPT, '--out', builtDir], { cwd: REPO_ROOT });
      const { stdout } = await run('npm', ['pack', builtDir, '--json', '--pack-destination', packDir], { cwd: workDir });
      const [packed] = JSON.parse(stdout) as [{ filename: string; files: { path: string }[] }];
      await writeFile(
        join(packDir, 'packed.json'),
        JSON.stringify({ tarball: packed.filename, files: packed.files.map((file) => file.path) }),
      );
      await mkdir(CACHE_DIR, { recursive: true });
      // Tarballs of older sources are of no more use.
      for (const old of await readdir(CACHE_DIR)) await rm(join(CACHE_DIR, old), { recursive: true, force: true });
      await rename(packDir, cached).catch((error: NodeJS.ErrnoException) => {
        if (!existsSync(manifest)) throw error; // another test file cached the same tarball first
      });
    } finally {
      await rm(workDir, { recursive: true, force: true });
    }
  }
  const { tarball, files } = JSON.parse(await readFile(manifest, 'utf8')) as { tarball: string; files: string[] };
  return { tarball: join(cached, tarball), files };
}

/** Packs the package (or takes the cached tarball) and installs it into a new project under the system's temporary directory. */
export async function installPackedPackage(): Promise<InstalledPackage> {
  const { tarball, files } = await packedPackage();
  const workDir = await mkdtemp(join(tmpdir(), 'spline-lab-package-'));
  try {
    const projectDir = join(workDir, 'project');
    await mkdir(projectDir);
    await writeFile(join(projectDir, 'package.json'), `${JSON.stringify({ name: 'course-site', private: true, type: 'module' })}\n`);
    await run('npm', ['install', tarball, '--offline', '--no-audit', '--no-fund', '--ignore-scripts'], { cwd: projectDir });
    return {
      tarball,
      files,
      projectDir,
      packageDir: join(projectDir, 'node_modules', PACKAGE_NAME),
      runNode: async (script, args = []) => (await run(process.execPath, [script, ...args], { cwd: projectDir })).stdout,
      remove: () => rm(workDir, { recursive: true, force: true }),
    };
  } catch (error) {
    await rm(workDir, { recursive: true, force: true });
    throw error;
  }
}
