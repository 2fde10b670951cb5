/**
 * A real Jupyter for the widget's tests (jupyter.test.ts): a virtual environment with JupyterLab
 * and anywidget from PyPI, the package in python/ beside it, a JupyterLab server on loopback,
 * nbconvert's HTML export of an executed notebook, and the CDN that such a static page loads its
 * widget runtime from, stood in for by the same packages from npm.
 *
 * The environment and the CDN's packages are made once per machine, outside the clone, in
 * `$XDG_CACHE_HOME/spline-lab/jupyter-<key>/` (default `~/.cache/spline-lab/`), where <key> is a
 * hash of what they are made from: python/pyproject.toml and any python/requirements*.txt, the
 * package's build requirements ([build-system] requires, read from pyproject.toml),
 * JUPYTER_PACKAGES, CDN_PACKAGES and the python3 version. A change to any of them makes a new
 * environment beside the old ones (a clone on other requirements keeps its own); one unused for
 * UNUSED_ENVIRONMENT_DAYS is deleted. Clones and runs share an environment read-only: it is made
 * under a lock, and only its package-free part is shared. The package itself is built for
 * each run as a wheel, as `pip install` builds it for a user, into the clone's
 * .cache/spline-lab-jupyter/wheel/ (git-ignored), from the freshly built widget module, offline
 * (`--no-deps --no-build-isolation`: maturin compiles crates/spline-python), then installed into
 * .cache/spline-lab-jupyter/package/ and put on the PYTHONPATH of every Python the tests start
 * (pythonEnv, jupyterEnv); builtWheel() names it for a test that installs it elsewhere. The first run on a machine
 * downloads JupyterLab (a minute or more); later runs, fresh clones included, take seconds.
 */
import { type ChildProcess, execFile, spawn } from 'node:child_process';
import { createHash, randomBytes } from 'node:crypto';
import { existsSync } from 'node:fs';
import { mkdir, readdir, readFile, rm, stat, utimes, writeFile } from 'node:fs/promises';
import { createServer } from 'node:net';
import { homedir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import type { BrowserContext } from 'playwright-core';
import { REPO_ROOT } from './harness';

const run = promisify(execFile);

/**
 * What the environment holds besides the package's build requirements (pyproject.toml's
 * [build-system]): Jupyter itself. anywidget's front end is one minor version on PyPI and on npm
 * (CDN_PACKAGES).
 */
const JUPYTER_PACKAGES = ['jupyterlab', 'anywidget~=0.11.0', 'nbconvert'];
/**
 * What a static page exported by nbconvert loads from CDNs to render its widgets: RequireJS, the
 * widget manager for HTML pages (html-manager), and the front end of each widget's model module.
 */
const CDN_PACKAGES = ['requirejs@2.3.8', '@jupyter-widgets/html-manager@1.0.15', 'anywidget@0.11.0'];
export const PACKAGE_DIR = join(REPO_ROOT, 'python');
/** The package's name on PyPI (pyproject.toml). */
const PACKAGE_NAME = 'spline-lab';
/** The package's metadata: its dependencies and build requirements key the environment. */
const PYPROJECT = join(PACKAGE_DIR, 'pyproject.toml');
/** Where the shared environments live: one folder per key. */
const CACHE_ROOT = join(process.env.XDG_CACHE_HOME || join(homedir(), '.cache'), 'spline-lab');
const ENVIRONMENT_PREFIX = 'jupyter-';
/** An environment not used for this long is deleted when another is made. */
const UNUSED_ENVIRONMENT_DAYS = 14;
const MS_PER_DAY = 86_400_000;
/** This clone's wheel of the package, built afresh every run. */
const WHEEL_DIR = join(REPO_ROOT, '.cache', 'spline-lab-jupyter', 'wheel');
/** That wheel installed for the Jupyter tests, afresh every run (PYTHONPATH). */
const PACKAGE_TARGET = join(REPO_ROOT, '.cache', 'spline-lab-jupyter', 'package');
const PIP_TIMEOUT_MS = 15 * 60_000;
/** How long JupyterLab (or nbconvert's kernel) may take to start: generous, the cores are shared. */
const SERVER_START_MS = 180_000;
const POLL_MS = 250;
const LOCK_POLL_MS = 1_000;

/** The environment in use, set by prepareEnvironment(). */
let environmentDir: string | undefined;

function environment(): string {
  if (environmentDir === undefined) throw new Error('prepareEnvironment() has not run: there is no Jupyter environment yet');
  return environmentDir;
}

/** The CDN's stand-in: CDN_PACKAGES installed by npm. */
function cdnDir(): string {
  return join(environment(), 'cdn');
}

/** An executable of the environment, e.g. venvTool('jupyter'). */
export function venvTool(name: string): string {
  return join(environment(), 'venv', 'bin', name);
}

/** The environment for a Python of the tests' own (e.g. the package's unittest): this clone's package first on the path. */
export function pythonEnv(): NodeJS.ProcessEnv {
  const inherited = process.env.PYTHONPATH;
  return { ...process.env, PYTHONPATH: inherited ? `${PACKAGE_TARGET}:${inherited}` : PACKAGE_TARGET };
}

/** Fails with what to install when python3 or its venv module is missing. */
async function checkPython(): Promise<void> {
  if (!(await runs('python3', ['-m', 'venv', '--help']))) {
    throw new Error(
      'The Jupyter widget tests need python3 with its venv module (`python3 -m venv --help` failed): install Python 3.9 or later (Debian/Ubuntu: apt-get install python3 python3-venv).',
    );
  }
}

/** Whether `command args` runs and exits 0 (a venv moved or left half made does not). */
async function runs(command: string, args: readonly string[]): Promise<boolean> {
  try {
    await run(command, args);
    return true;
  } catch {
    return false;
  }
}

/** The strings of pyproject.toml's `[build-system] requires = [...]`, e.g. ['hatchling>=1.18']. */
function buildRequirements(pyproject: string): string[] {
  const table = /^\[build-system\]\s*$([\s\S]*?)(?=^\[|(?![\s\S]))/m.exec(pyproject)?.[1] ?? '';
  const list = /^requires\s*=\s*\[([^\]]*)\]/m.exec(table)?.[1] ?? '';
  return [...list.matchAll(/["']([^"']+)["']/g)].map((match) => match[1] ?? '');
}

/** What the environment is made from: the packages to install, and the key that names it. */
async function environmentRecipe(): Promise<{ packages: string[]; key: string }> {
  const pyproject = await readFile(PYPROJECT, 'utf8');
  const requirementFiles = (await readdir(PACKAGE_DIR)).filter((name) => /^requirements.*\.txt$/.test(name)).sort();
  const packages = [...JUPYTER_PACKAGES, ...buildRequirements(pyproject)];
  const hash = createHash('sha256').update(pyproject);
  for (const name of requirementFiles) hash.update(`\0${name}\0`).update(await readFile(join(PACKAGE_DIR, name)));
  const { stdout: python } = await run('python3', ['--version']);
  hash.update(`\0${packages.join(' ')}\0${CDN_PACKAGES.join(' ')}\0${python.trim()}`);
  const requirementArgs = requirementFiles.flatMap((name) => ['-r', join(PACKAGE_DIR, name)]);
  return { packages: [...packages, ...requirementArgs], key: hash.digest('hex').slice(0, 16) };
}

/** Whether a process with this id is running (a lock left by one that is not is stale). */
function processAlive(pid: number): boolean {
  try {
    process.kill(pid, 0);
    return true;
  } catch (error) {
    return (error as NodeJS.ErrnoException).code === 'EPERM';
  }
}

/**
 * Runs `body` holding the lock `lockDir` (a directory: making one is atomic), waiting while
 * another live process holds it; a lock whose process has died is taken over.
 */
async function withLock(lockDir: string, body: () => Promise<void>): Promise<void> {
  const deadline = Date.now() + PIP_TIMEOUT_MS;
  for (;;) {
    try {
      await mkdir(lockDir);
      break;
    } catch (error) {
      if ((error as NodeJS.ErrnoException).code !== 'EEXIST') throw error;
      const holder = Number(await readFile(join(lockDir, 'pid'), 'utf8').catch(() => 'NaN'));
      const age = Date.now() - (await stat(lockDir).catch(() => ({ mtimeMs: Date.now() }))).mtimeMs;
      // A lock without a pid yet is being taken (give it a moment); one whose process is gone is stale.
      if ((Number.isNaN(holder) && age > LOCK_POLL_MS * 10) || (!Number.isNaN(holder) && !processAlive(holder))) {
        await rm(lockDir, { recursive: true, force: true });
        continue;
      }
      if (Date.now() > deadline)
        throw new Error(`${lockDir} is held by process ${holder} for more than ${PIP_TIMEOUT_MS / 60_000} minutes`);
      await new Promise((resolve) => setTimeout(resolve, LOCK_POLL_MS));
    }
  }
  try {
    await writeFile(join(lockDir, 'pid'), String(process.pid));
    await body();
  } finally {
    await rm(lockDir, { recursive: true, force: true });
  }
}

/** Deletes the environments (other than `keep`) that no run has used for UNUSED_ENVIRONMENT_DAYS. */
async function pruneUnusedEnvironments(keep: string): Promise<void> {
  for (const name of await readdir(CACHE_ROOT)) {
    const dir = join(CACHE_ROOT, name);
    if (!name.startsWith(ENVIRONMENT_PREFIX) || name.endsWith('.lock') || dir === keep) continue;
    const lastUse = (await stat(join(dir, 'ready')).catch(() => stat(dir))).mtimeMs;
    if (Date.now() - lastUse > UNUSED_ENVIRONMENT_DAYS * MS_PER_DAY) await rm(dir, { recursive: true, force: true });
  }
}

/**
 * Makes the environment in `dir`: the venv with Jupyter, the build requirements and the package's
 * own dependencies (the package is installed with them, then uninstalled: what it depends on is
 * pip's reading of pyproject.toml, not ours), the CDN's npm packages, then the mark that it is whole.
 */
async function makeEnvironment(dir: string, packages: readonly string[]): Promise<void> {
  await rm(dir, { recursive: true, force: true });
  await mkdir(dir, { recursive: true });
  const venv = join(dir, 'venv');
  const pip = join(venv, 'bin', 'pip');
  await run('python3', ['-m', 'venv', venv]);
  await run(pip, ['install', '--quiet', '--disable-pip-version-check', ...packages, PACKAGE_DIR], { timeout: PIP_TIMEOUT_MS });
  await run(pip, ['uninstall', '--quiet', '--yes', PACKAGE_NAME]);
  const cdn = join(dir, 'cdn');
  await mkdir(cdn, { recursive: true });
  await writeFile(join(cdn, 'package.json'), '{ "private": true }\n');
  await run('npm', ['install', '--prefix', cdn, '--no-audit', '--no-fund', '--silent', ...CDN_PACKAGES], { timeout: PIP_TIMEOUT_MS });
  await writeFile(join(dir, 'ready'), `${new Date().toISOString()}\n`);
}

/**
 * The environment, found in the cache or made there (see the module comment), then this clone's
 * package built and installed beside it for this run.
 */
export async function prepareEnvironment(): Promise<void> {
  await checkPython();
  const { packages, key } = await environmentRecipe();
  const dir = join(CACHE_ROOT, `${ENVIRONMENT_PREFIX}${key}`);
  const usable = async (): Promise<boolean> =>
    existsSync(join(dir, 'ready')) && (await runs(join(dir, 'venv', 'bin', 'pip'), ['--version']));
  if (!(await usable())) {
    await mkdir(CACHE_ROOT, { recursive: true });
    await withLock(`${dir}.lock`, async () => {
      if (!(await usable())) await makeEnvironment(dir, packages);
    });
    await pruneUnusedEnvironments(dir);
  }
  const now = new Date();
  await utimes(join(dir, 'ready'), now, now);
  environmentDir = dir;
  await rm(WHEEL_DIR, { recursive: true, force: true });
  await run(
    venvTool('pip'),
    ['wheel', '--quiet', '--disable-pip-version-check', '--no-deps', '--no-build-isolation', '--wheel-dir', WHEEL_DIR, PACKAGE_DIR],
    { env: { ...process.env, PATH: `${join(dir, 'venv', 'bin')}:${process.env.PATH ?? ''}` }, timeout: PIP_TIMEOUT_MS },
  );
  await rm(PACKAGE_TARGET, { recursive: true, force: true });
  await run(
    venvTool('pip'),
    ['install', '--quiet', '--disable-pip-version-check', '--no-deps', '--target', PACKAGE_TARGET, await builtWheel()],
    {
      timeout: PIP_TIMEOUT_MS,
    },
  );
}

/** The wheel prepareEnvironment() built of python/ (its extension module compiled from crates/spline-python by maturin). */
export async function builtWheel(): Promise<string> {
  const wheels = (await readdir(WHEEL_DIR)).filter((name) => name.endsWith('.whl'));
  if (wheels.length !== 1) throw new Error(`${WHEEL_DIR} holds ${wheels.length} wheels, not one: has prepareEnvironment() run?`);
  return join(WHEEL_DIR, wheels[0] as string);
}

/** Jupyter's own directories (configuration, runtime files, settings, workspaces) inside `root`, so that nothing of the user's Jupyter or of a previous run is read. */
function jupyterEnv(root: string): NodeJS.ProcessEnv & Record<'JUPYTERLAB_SETTINGS_DIR', string> {
  const home = join(root, '.jupyter-home');
  return {
    ...pythonEnv(),
    JUPYTER_CONFIG_DIR: join(home, 'config'),
    JUPYTER_RUNTIME_DIR: join(home, 'runtime'),
    JUPYTERLAB_SETTINGS_DIR: join(home, 'settings'),
    JUPYTERLAB_WORKSPACES_DIR: join(home, 'workspaces'),
    IPYTHONDIR: join(home, 'ipython'),
  };
}

/**
 * Executes the notebook `root/name` and exports it as HTML with its widget state (nbconvert, as
 * Jupyter Book and the anywidget docs' pages do); resolves to the page's path.
 */
export async function exportStaticHtml(root: string, name: string): Promise<string> {
  const startup = `--ExecutePreprocessor.startup_timeout=${SERVER_START_MS / 1000}`;
  await run(venvTool('jupyter'), ['nbconvert', '--to', 'html', '--execute', startup, name], { cwd: root, env: jupyterEnv(root) });
  return join(root, name.replace(/\.ipynb$/, '.html'));
}

/** An executed notebook's cells, with the outputs read here (a stream's text). */
export interface ExecutedNotebook {
  readonly cells: readonly { readonly outputs?: readonly { readonly text?: readonly string[] }[] }[];
}

/** Executes the notebook `root/name` with nbconvert, as `jupyter nbconvert --execute` does in CI or nbgrader; resolves to the executed notebook. */
export async function executeNotebook(root: string, name: string): Promise<ExecutedNotebook> {
  const startup = `--ExecutePreprocessor.startup_timeout=${SERVER_START_MS / 1000}`;
  const output = name.replace(/\.ipynb$/, '.executed');
  await run(venvTool('jupyter'), ['nbconvert', '--to', 'notebook', '--execute', startup, '--output', output, name], {
    cwd: root,
    env: jupyterEnv(root),
  });
  return JSON.parse(await readFile(join(root, `${output}.ipynb`), 'utf8')) as ExecutedNotebook;
}

/** `@scope/name@version/path` or `name@version/path` in a CDN's URL path. */
const CDN_PATH = /^\/(?:npm\/)?((?:@[^/]+\/)?[^/@]+)@([^/]+)\/(.+)$/;

/**
 * Answers the browser context's requests to the CDNs a static widget page uses (unpkg, jsDelivr,
 * cdnjs's RequireJS) from CDN_PACKAGES, as those CDNs serve the same npm packages; MathJax, which
 * nbconvert's page also loads, gets an empty script (the page's cells have no formulas). A request
 * for a version other than the one installed fails, naming both.
 */
export async function serveCdnFromNpm(context: BrowserContext): Promise<void> {
  await context.route(/^https:\/\/cdnjs\.cloudflare\.com\//, (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path.includes('/require.js/')) return route.fulfill({ path: join(cdnDir(), 'node_modules', 'requirejs', 'require.js') });
    if (path.includes('/mathjax/')) return route.fulfill({ contentType: 'text/javascript', body: '' });
    return route.abort();
  });
  await context.route(/^https:\/\/(unpkg\.com|cdn\.jsdelivr\.net)\//, async (route) => {
    const match = CDN_PATH.exec(decodeURIComponent(new URL(route.request().url()).pathname));
    if (match === null) return route.abort();
    const [, name = '', range = '', file = ''] = match;
    const installed = JSON.parse(await readFile(join(cdnDir(), 'node_modules', name, 'package.json'), 'utf8')) as { version: string };
    if (!versionIn(installed.version, range)) {
      throw new Error(
        `The page asks the CDN for ${name}@${range}; the stand-in has ${installed.version} (CDN_PACKAGES in tests/browser/jupyter.ts)`,
      );
    }
    return route.fulfill({ path: join(cdnDir(), 'node_modules', name, file) });
  });
}

/** Whether `version` (x.y.z) has the major and minor version of a CDN range ("*" takes any): "~0.11.*" takes 0.11.z. */
function versionIn(version: string, range: string): boolean {
  if (range === '*') return true;
  const [major, minor] = range.replace(/^[~^]/, '').split('.');
  return version.startsWith(`${major}.${minor}.`);
}

/** A running JupyterLab: its address with the token, and how to stop it. */
export interface JupyterServer {
  /** The notebook's address in JupyterLab, e.g. http://127.0.0.1:41234/lab/tree/widget.ipynb?token=... */
  notebookUrl(name: string): string;
  /** Resolves once a kernel is idle with a client connected (the opened notebook's). */
  kernelConnected(): Promise<void>;
  /** Everything the server printed, for a failure's message. */
  log(): string;
  close(): Promise<void>;
}

/** What /api/kernels tells of a kernel (the fields read here). */
interface KernelModel {
  readonly execution_state: string;
  readonly connections: number;
}

/** A free TCP port on loopback (JupyterLab takes a port, not 0). */
function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const address = server.address();
      server.close(() => (typeof address === 'object' && address !== null ? resolve(address.port) : reject(new Error('no port'))));
    });
  });
}

/**
 * Starts JupyterLab on 127.0.0.1 over `root`, with a random token, no browser, and Jupyter's
 * directories inside `root` (jupyterEnv), and resolves once it answers.
 */
export async function startJupyterLab(root: string): Promise<JupyterServer> {
  const port = await freePort();
  const token = randomBytes(16).toString('hex');
  const base = `http://127.0.0.1:${port}`;
  const env = jupyterEnv(root);
  const args = [
    'lab',
    '--no-browser',
    '--ip=127.0.0.1',
    `--port=${port}`,
    '--ServerApp.port_retries=0',
    // CI runs as root; JupyterLab refuses that without the flag (it changes nothing for others).
    '--allow-root',
    `--IdentityProvider.token=${token}`,
    `--ServerApp.root_dir=${root}`,
    // No requests to the outside: the news feed and the update check.
    '--LabApp.news_url=None',
    '--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate',
  ];
  // Settings (JSON5) of the extension that would ask "get notified about Jupyter news?" in a toast.
  const notificationSettings = join(env.JUPYTERLAB_SETTINGS_DIR, '@jupyterlab', 'apputils-extension');
  await mkdir(notificationSettings, { recursive: true });
  await writeFile(join(notificationSettings, 'notification.jupyterlab-settings'), JSON.stringify({ fetchNews: 'false' }));
  const server: ChildProcess = spawn(venvTool('jupyter'), args, { cwd: root, env, stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  server.stdout?.on('data', (chunk: Buffer) => (output += chunk.toString()));
  server.stderr?.on('data', (chunk: Buffer) => (output += chunk.toString()));
  const exited = new Promise<void>((resolve) => server.once('exit', () => resolve()));
  const close = async (): Promise<void> => {
    if (server.exitCode === null) server.kill('SIGTERM');
    await exited;
  };

  const deadline = Date.now() + SERVER_START_MS;
  for (;;) {
    if (server.exitCode !== null) throw new Error(`JupyterLab exited (code ${server.exitCode}):\n${output}`);
    try {
      const response = await fetch(`${base}/api/status?token=${token}`);
      if (response.ok) break;
    } catch {
      // not listening yet
    }
    if (Date.now() > deadline) {
      await close();
      throw new Error(`JupyterLab did not answer within ${SERVER_START_MS / 1000} s:\n${output}`);
    }
    await new Promise((resolve) => setTimeout(resolve, POLL_MS));
  }
  return {
    async kernelConnected() {
      const deadline = Date.now() + SERVER_START_MS;
      for (;;) {
        const kernels = (await (await fetch(`${base}/api/kernels?token=${token}`)).json()) as KernelModel[];
        if (kernels.some((kernel) => kernel.connections > 0 && kernel.execution_state === 'idle')) return;
        if (Date.now() > deadline) throw new Error(`No kernel was idle and connected within ${SERVER_START_MS / 1000} s:\n${output}`);
        await new Promise((resolve) => setTimeout(resolve, POLL_MS));
      }
    },
    notebookUrl: (name) => `${base}/lab/tree/${encodeURIComponent(name)}?token=${token}`,
    log: () => output,
    close,
  };
}

/** A notebook of code cells (nbformat 4), as the file's text. */
export function notebookOf(cells: readonly string[]): string {
  return JSON.stringify({
    nbformat: 4,
    nbformat_minor: 5,
    metadata: { kernelspec: { name: 'python3', display_name: 'Python 3', language: 'python' } },
    cells: cells.map((source, index) => ({
      cell_type: 'code',
      id: `cell-${index}`,
      metadata: {},
      execution_count: null,
      outputs: [],
      source,
    })),
  });
}
