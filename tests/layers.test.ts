/**
 * scripts/check-layers.mjs run as `npm test` runs it, on small trees planted in a temporary
 * directory and laid out as web/src: a tree that keeps the layers passes; an import that goes up
 * the layers, one that names no file, and one into another view's folder each fail the check with
 * the importing file and the import in the message.
 */
import { execFile } from 'node:child_process';
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterEach, describe, expect, it } from 'vitest';

const CHECK_SCRIPT = fileURLToPath(new URL('../scripts/check-layers.mjs', import.meta.url));

/** A tree that keeps the rules: a view imports the state, the state the core, the core a generated wasm module not built yet. */
const LAWFUL_TREE: Record<string, string> = {
  'core/index.ts': "import { solve } from './wasm/spline_wasm.js';\nexport const core = solve;\n",
  'state/state.ts': "import { core } from '../core';\nexport const state = core;\n",
  'views/canvas/canvas-view.ts':
    "import { state } from '../../state/state.ts';\nimport type { Helper } from './helper';\nexport const view = state;\n",
  'views/canvas/helper.ts': 'export type Helper = number;\n',
  'app/mount.ts': "import { view } from '../views/canvas/canvas-view';\nexport const mount = view;\n",
};

interface CheckRun {
  readonly status: number;
  readonly stdout: string;
  readonly stderr: string;
}

let root: string | undefined;

afterEach(async () => {
  if (root !== undefined) await rm(root, { recursive: true, force: true });
  root = undefined;
});

/**
 * Writes `files` (paths relative to the tree, which is the folder src/ of a new temporary
 * directory: '../x.ts' is beside it) and runs the check on the tree.
 */
async function checkTree(files: Record<string, string>): Promise<CheckRun> {
  root = await mkdtemp(join(tmpdir(), 'spline-lab-layers-'));
  const tree = join(root, 'src');
  for (const [path, text] of Object.entries(files)) {
    await mkdir(dirname(join(tree, path)), { recursive: true });
    await writeFile(join(tree, path), text);
  }
  return new Promise((resolve) => {
    execFile(process.execPath, [CHECK_SCRIPT, tree], (error, stdout, stderr) => {
      resolve({ status: error === null ? 0 : typeof error.code === 'number' ? error.code : -1, stdout, stderr });
    });
  });
}

describe('the layer check', () => {
  it('passes a tree whose imports go down the layers or stay in their part', async () => {
    const run = await checkTree(LAWFUL_TREE);
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    expect(run.stdout).toContain('Layers kept: 5 modules');
  });

  it('fails on a view importing the app, written with .js as TypeScript allows', async () => {
    const run = await checkTree({ ...LAWFUL_TREE, 'views/canvas/canvas-view.ts': "import { mount } from '../../app/mount.js';\n" });
    expect(run.status).toBe(1);
    expect(run.stderr).toContain('views/canvas/canvas-view.ts imports ../../app/mount.js (app): views may import only');
  });

  it('fails on an import that names no file, naming the file and the import', async () => {
    const run = await checkTree({
      ...LAWFUL_TREE,
      'views/canvas/helper.ts': "import '../../app/missing.js';\nexport type Helper = number;\n",
    });
    expect(run.status).toBe(1);
    expect(run.stderr).toContain('views/canvas/helper.ts imports ../../app/missing.js, which names no file');
  });

  it('fails on a view importing another view, and on an import out of the tree', async () => {
    const run = await checkTree({
      ...LAWFUL_TREE,
      'views/stepper/stepper-view.ts': "import { view } from '../canvas/canvas-view';\nimport '../../../outside';\n",
      '../outside.ts': 'export {};\n',
    });
    expect(run.status).toBe(1);
    expect(run.stderr).toContain('views/stepper/stepper-view.ts imports ../canvas/canvas-view (views/canvas): a view imports another view');
    expect(run.stderr).toContain('views/stepper/stepper-view.ts imports ../../../outside, which is outside the source tree');
  });
});
