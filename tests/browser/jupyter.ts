/**
 * A real Jupyter for the widget's tests (jupyter.test.ts): a virtual environment with JupyterLab
 * and anywidget from PyPI and the package in python/, a JupyterLab server on loopback, nbconvert's
 * HTML export of an executed notebook, and the CDN that such a static page loads its widget
 * runtime from, stood in for by the same packages from npm.
 *
 * Both are kept in .cache/spline-lab-jupyter/ (git-ignored; not under node_modules/, which npm
 * empties when it installs) between runs and made again only when python/pyproject.toml (the
 * package's dependencies), JUPYTER_PACKAGES or CDN_PACKAGES change: the first run downloads
 * JupyterLab (a minute or more), later runs reinstall only the package, from the freshly built
 * widget module, without the network (`--no-deps --no-build-isolation`).
 */
import { type ChildProcess, execFile, spawn } from 'node:child_process';
import { createHash, randomBytes } from 'node:crypto';
import { existsSync } from 'node:fs';
import { mkdir, readFile, rm, writeFile } from 'node:fs/promises';
import { createServer } from 'node:net';
import { join } from 'node:path';
import { promisify } from 'node:util';
import type { BrowserContext } from 'playwright-core';
import { REPO_ROOT } from './harness';

const run = promisify(execFile);

/**
 * What the environment holds besides the package: Jupyter itself, and maturin to build the
 * package (its Rust extension module, with cargo) offline. anywidget's front end is one minor version on PyPI and on npm (CDN_PACKAGES).
 */
const JUPYTER_PACKAGES = ['jupyterlab', 'anywidget~=0.11.0', 'nbconvert', 'maturin~=1.16.0'];
/**
 * What a static page exported by nbconvert loads from CDNs to render its widgets: RequireJS, the
 * widget manager for HTML pages (html-manager), and the front end of each widget's model module.
 */
const CDN_PACKAGES = ['requirejs@2.3.8', '@jupyter-widgets/html-manager@1.0.15', 'anywidget@0.11.0'];
const CACHE_DIR = join(REPO_ROOT, '.cache', 'spline-lab-jupyter');
const VENV_DIR = join(CACHE_DIR, 'venv');
const CDN_DIR = join(CACHE_DIR, 'cdn');
/** The hash of what the environment was made from; a different one makes it again. */
const STAMP_FILE = join(CACHE_DIR, 'stamp');
export const PACKAGE_DIR = join(REPO_ROOT, 'python');
const PIP_TIMEOUT_MS = 15 * 60_000;
/** How long JupyterLab (or nbconvert's kernel) may take to start: generous, the cores are shared. */
const SERVER_START_MS = 180_000;
const POLL_MS = 250;

/** An executable of the environment, e.g. venvTool('jupyter'). */
export function venvTool(name: string): string {
  return join(VENV_DIR, 'bin', name);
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

async function stampOf(): Promise<string> {
  const pyproject = await readFile(join(PACKAGE_DIR, 'pyproject.toml'));
  return createHash('sha256').update(pyproject).update(JUPYTER_PACKAGES.join(' ')).update(CDN_PACKAGES.join(' ')).digest('hex');
}

/**
 * The environment, made or brought up to date: created with JupyterLab and the package when the
 * stamp differs, else the package alone reinstalled (its Python, its Rust and its widget module may be new).
 */
export async function prepareEnvironment(): Promise<void> {
  await checkPython();
  const stamp = await stampOf();
  const current = existsSync(STAMP_FILE) ? await readFile(STAMP_FILE, 'utf8') : null;
  const pip = venvTool('pip');
  if (current !== stamp || !(await runs(pip, ['--version']))) {
    await rm(VENV_DIR, { recursive: true, force: true });
    await mkdir(CACHE_DIR, { recursive: true });
    await run('python3', ['-m', 'venv', VENV_DIR]);
    await run(pip, ['install', '--quiet', '--disable-pip-version-check', ...JUPYTER_PACKAGES], { timeout: PIP_TIMEOUT_MS });
    await installPackage();
    await rm(CDN_DIR, { recursive: true, force: true });
    await mkdir(CDN_DIR, { recursive: true });
    await writeFile(join(CDN_DIR, 'package.json'), '{ "private": true }\n');
    await run('npm', ['install', '--prefix', CDN_DIR, '--no-audit', '--no-fund', '--silent', ...CDN_PACKAGES], { timeout: PIP_TIMEOUT_MS });
    await writeFile(STAMP_FILE, stamp);
    return;
  }
  await installPackage();
}

/**
 * Builds and installs the package in python/ into the environment, without the network: maturin
 * (from the environment, on its PATH) compiles the extension module with cargo from the Rust
 * sources, and the package takes the freshly built widget module.
 */
async function installPackage(): Promise<void> {
  const args = ['install', '--quiet', '--disable-pip-version-check', '--no-deps', '--no-build-isolation', '--force-reinstall', PACKAGE_DIR];
  const env = { ...process.env, PATH: `${join(VENV_DIR, 'bin')}:${process.env.PATH ?? ''}` };
  await run(venvTool('pip'), args, { env, timeout: PIP_TIMEOUT_MS });
}

/** Jupyter's own directories (configuration, runtime files, settings, workspaces) inside `root`, so that nothing of the user's Jupyter or of a previous run is read. */
function jupyterEnv(root: string): NodeJS.ProcessEnv & Record<'JUPYTERLAB_SETTINGS_DIR', string> {
  const home = join(root, '.jupyter-home');
  return {
    ...process.env,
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
    if (path.includes('/require.js/')) return route.fulfill({ path: join(CDN_DIR, 'node_modules', 'requirejs', 'require.js') });
    if (path.includes('/mathjax/')) return route.fulfill({ contentType: 'text/javascript', body: '' });
    return route.abort();
  });
  await context.route(/^https:\/\/(unpkg\.com|cdn\.jsdelivr\.net)\//, async (route) => {
    const match = CDN_PATH.exec(decodeURIComponent(new URL(route.request().url()).pathname));
    if (match === null) return route.abort();
    const [, name = '', range = '', file = ''] = match;
    const installed = JSON.parse(await readFile(join(CDN_DIR, 'node_modules', name, 'package.json'), 'utf8')) as { version: string };
    if (!versionIn(installed.version, range)) {
      throw new Error(
        `The page asks the CDN for ${name}@${range}; the stand-in has ${installed.version} (CDN_PACKAGES in tests/browser/jupyter.ts)`,
      );
    }
    return route.fulfill({ path: join(CDN_DIR, 'node_modules', name, file) });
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
