/**
 * The npm package `spline-lab` in Node, installed from its packed tarball into a fresh project
 * (tests/package-fixture.ts): the tarball holds the entries, the app's pages, the wasm, the
 * woff2 fonts alone, the public declarations alone, the README, the CHANGELOG and both licences,
 * and only what its `files` list names (a tarball left in the package's folder is not packed
 * again); `npm publish --dry-run` warns of nothing but the missing login; `import { loadSplineCore }
 * from 'spline-lab/core'` solves a course reference case (SciPy's numbers) with the wasm read from
 * the package's file: URL; and the declarations type a TypeScript user's code under
 * `skipLibCheck: false` (a wrong call is an error, so the types are not `any`; the element's events
 * are typed with their details).
 */
import { execFile } from 'node:child_process';
import { copyFile, cp, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { expectClose, referenceCases, referenceInput } from './core/helpers';
import { type InstalledPackage, installPackedPackage, PACKAGE_TIMEOUT_MS, REPO_ROOT } from './package-fixture';

const run = promisify(execFile);
/** One tool run in the installed project (tsc, node), on 2 shared cores. */
const TOOL_TIMEOUT_MS = 60_000;
let installed: InstalledPackage;

beforeAll(async () => {
  installed = await installPackedPackage();
}, PACKAGE_TIMEOUT_MS);

afterAll(async () => {
  await installed?.remove();
});

/** A user's Node script: solves the input given as JSON and prints the solution's arrays as JSON. */
const SOLVE_SCRIPT = `
import { loadSplineCore, coefficientsOf } from 'spline-lab/core';
const core = await loadSplineCore();
const solution = core.solver().solve(JSON.parse(process.argv[2]));
const sampled = solution.sample(4);
console.log(JSON.stringify({
  knots: [...solution.knots],
  slopes: [...solution.slopes],
  coefficients: [...solution.coefficients],
  firstInterval: coefficientsOf(solution, 0),
  lastSample: [...sampled.value.slice(-2)],
}));
`;

/** A user's TypeScript: typed calls of the core and the element; the marked line must not type-check. */
const TYPED_USE = `
import type { SplineLabChange, SplineLabSettings } from 'spline-lab';
import { loadSplineCore, type Solution } from 'spline-lab/core';

const core = await loadSplineCore();
const solution: Solution = core.solve({ points: [[0, 0], [1, 2], [3, 1]], method: 'natural' });
const knots: Float64Array = solution.knots;
const element = document.createElement('spline-lab');
let correct: boolean | null = null;
element.addEventListener('spline-lab:result', (event) => {
  correct = event.detail.correct;
});
let changedPoints: number = 0;
element.addEventListener('spline-lab:change', (event: CustomEvent<SplineLabChange>) => {
  changedPoints = event.detail.settings.points.length;
});
const settings: SplineLabSettings | null = element.state;
element.state = { method: 'cardinal', tension: 0.5 };
// @ts-expect-error: the element's settings are validated as a link's, and typed: 'quintic' is no method
element.state = { method: 'quintic' };
// @ts-expect-error: 'quintic' is no method of the core
core.solve({ points: [[0, 0], [1, 1]], method: 'quintic' });
export { changedPoints, correct, knots, settings };
`;

const TYPED_USE_CONFIG = {
  compilerOptions: {
    target: 'ES2022',
    module: 'NodeNext',
    moduleResolution: 'NodeNext',
    lib: ['ES2023', 'DOM'],
    types: [],
    strict: true,
    noEmit: true,
    skipLibCheck: false,
  },
  files: ['use.ts'],
};

/** The declarations of the element's internals (the mounted app, its store, views and frames), which the public API names nowhere. */
const INTERNAL_DECLARATIONS = [
  'types/app/mount.d.ts',
  'types/state/store.d.ts',
  'types/view/frame.d.ts',
  'types/core/wasm/spline_wasm.d.ts',
];

describe('the npm package, installed from its tarball', () => {
  test("the tarball holds both entries, the app's pages, the wasm, the public declarations, the documents and both licences", () => {
    const files = installed.files;
    const entries = [
      'package.json',
      'README.md',
      'CHANGELOG.md',
      'LICENSE',
      'LICENSE-KaTeX',
      'spline-lab.js',
      'core.js',
      'index.html',
      'embed.html',
    ];
    for (const file of [...entries, 'types/app/element.d.ts', 'types/core/index.d.ts']) {
      expect(files, file).toContain(file);
    }
    // The core's modules: the first screen's, the second (the exercises and the readers below the
    // first screen), and the B-spline panel's, which a page fetches only when the panel opens.
    const modules = files.filter((file) => file.endsWith('.wasm')).map((file) => file.replace(/-[\w-]+\.wasm$/, ''));
    expect(modules.sort()).toEqual(['assets/spline_bspline_wasm_bg', 'assets/spline_later_wasm_bg', 'assets/spline_wasm_bg']);
    for (const internal of INTERNAL_DECLARATIONS) expect(files, internal).not.toContain(internal);
    const fonts = files.filter((file) => /\.(woff2?|ttf|otf|eot)$/.test(file));
    expect(fonts.length).toBeGreaterThan(0);
    expect(fonts.filter((file) => !file.endsWith('.woff2'))).toEqual([]);
  });

  test(
    "the package's files list leaves out a tarball packed before, and `npm publish --dry-run` warns of nothing but the login",
    async () => {
      const folder = await mkdtemp(join(tmpdir(), 'spline-lab-republish-'));
      try {
        await cp(installed.packageDir, folder, { recursive: true });
        await copyFile(installed.tarball, join(folder, 'spline-lab-0.0.0.tgz'));
        const { stdout } = await run('npm', ['pack', '--dry-run', '--json'], { cwd: folder });
        const [packed] = JSON.parse(stdout) as [{ files: { path: string }[] }];
        expect(packed.files.map((file) => file.path).sort()).toEqual([...installed.files].sort());
        const published = await run('npm', ['publish', '--dry-run'], { cwd: folder });
        const warnings = published.stderr.split('\n').filter((line) => /npm warn/i.test(line) && !/logged in/.test(line));
        expect(warnings).toEqual([]);
      } finally {
        await rm(folder, { recursive: true, force: true });
      }
    },
    TOOL_TIMEOUT_MS,
  );

  test("Node: 'spline-lab/core' solves a reference case to SciPy's numbers", async () => {
    const [reference] = referenceCases();
    if (reference === undefined) throw new Error('no reference case');
    await writeFile(join(installed.projectDir, 'solve.mjs'), SOLVE_SCRIPT);
    const solved = JSON.parse(await installed.runNode('solve.mjs', [JSON.stringify(referenceInput(reference))]));
    expectClose(solved.knots, reference.knots, 'knots');
    expectClose(solved.slopes, reference.slopes.flat(), 'slopes');
    expectClose(solved.coefficients, reference.coefficients.flat(2), 'coefficients');
    // The layout helpers: a0 of the first interval is P0, and the last sample is the last point.
    expectClose(solved.firstInterval.a0, reference.points[0] ?? [], 'a0 of interval 0');
    expectClose(solved.lastSample, reference.points.at(-1) ?? [], 'the last sample');
  });

  test(
    'TypeScript: the declarations type the core and the element',
    async () => {
      await writeFile(join(installed.projectDir, 'use.ts'), TYPED_USE);
      await writeFile(join(installed.projectDir, 'tsconfig.json'), JSON.stringify(TYPED_USE_CONFIG));
      const tsc = join(REPO_ROOT, 'node_modules', '.bin', 'tsc');
      const result = await run(tsc, ['-p', 'tsconfig.json'], { cwd: installed.projectDir }).then(
        () => 'no errors',
        (failure: { stdout: string }) => failure.stdout,
      );
      expect(result).toBe('no errors');
    },
    TOOL_TIMEOUT_MS,
  );
});
