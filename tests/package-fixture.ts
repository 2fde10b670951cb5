/**
 * The npm package as a user gets it, for tests/package.test.ts (Node),
 * tests/browser/package.test.ts and tests/browser/examples.test.ts (Chromium): `npm run
 * build:package`'s script builds it, `npm pack` packs it (the tarball is cached by the digest of
 * its sources: tests/build-cache.ts), and a fresh project installs the tarball (offline: the package has no
 * dependencies, so npm needs no registry). Nothing of the repository is on the
 * project's module path: what it imports comes from the tarball.
 *
 *   const installed = await installPackedPackage();
 *   installed.projectDir    // a temporary project with node_modules/spline-lab
 *   installed.packageDir    // that installed package, e.g. to serve as a CDN would
 *   await installed.remove();
 */
import { execFile } from 'node:child_process';
import { mkdir, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { cachedBuild, REPO_ROOT, SITE_SOURCES } from './build-cache';

const run = promisify(execFile);

export { REPO_ROOT };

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
 * Everything the package is built from: a change to any of these files makes a new tarball, so
 * that the test files of one run, and runs with no change in between, build and pack once
 * (tests/build-cache.ts).
 */
const PACKAGE_SOURCES = [
  ...SITE_SOURCES,
  'packaging',
  'LICENSE',
  'scripts/build-package.mjs',
  'scripts/lib/katex-fonts.mjs',
  'scripts/lib/production-build.mjs',
];

interface PackedPackage {
  readonly tarball: string;
  readonly files: readonly string[];
}

/** The packed tarball of the current sources: from the cache, or built, packed and cached. */
async function packedPackage(): Promise<PackedPackage> {
  const packDir = await cachedBuild('package', PACKAGE_SOURCES, async (outDir) => {
    const workDir = await mkdtemp(join(tmpdir(), 'spline-lab-pack-'));
    try {
      const builtDir = join(workDir, 'built');
      await mkdir(outDir, { recursive: true });
      await run(process.execPath, [BUILD_SCRIPT, '--out', builtDir], { cwd: REPO_ROOT });
      const { stdout } = await run('npm', ['pack', builtDir, '--json', '--pack-destination', outDir], { cwd: workDir });
      const [packed] = JSON.parse(stdout) as [{ filename: string; files: { path: string }[] }];
      await writeFile(
        join(outDir, 'packed.json'),
        JSON.stringify({ tarball: packed.filename, files: packed.files.map((file) => file.path) }),
      );
    } finally {
      await rm(workDir, { recursive: true, force: true });
    }
  });
  const { tarball, files } = JSON.parse(await readFile(join(packDir, 'packed.json'), 'utf8')) as { tarball: string; files: string[] };
  return { tarball: join(packDir, tarball), files };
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
