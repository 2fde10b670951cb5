/**
 * The Jupyter widget (python/, web/src/app/widget.ts) in a real JupyterLab: installed from PyPI
 * into a virtual environment (tests/browser/jupyter.ts), started on loopback, a notebook opened in
 * Chromium, its cells run. A point dragged on the canvas arrives in the kernel's `w.points`, under
 * the pointer (the canvas's view transform); `w.method = "natural"` set in Python changes the
 * curve, and the results the kernel then reads satisfy the defining equations of MATH.md (the
 * cardinal slopes' formula, the natural spline's rows, the Hermite form's ends). The README's one
 * line, executed and exported by nbconvert with its widget state beside a second widget, renders
 * in a static page (served over HTTP, the CDN it loads html-manager and anywidget from answered by
 * the same npm packages) and can be edited there without a kernel; the export carries the front
 * end once, not once per widget. Points set from Python are framed on the canvas. The package's
 * own Python tests run in the environment, and again in a fresh virtual environment that pip
 * installs the package's wheel into, with its dependencies from PyPI, as a user's `pip install`.
 *
 * The first run on a machine downloads JupyterLab into ~/.cache/spline-lab/ (minutes); later
 * runs, from any clone with the same requirements, take seconds plus JupyterLab's start.
 */
import { execFile } from 'node:child_process';
import { mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { promisify } from 'node:util';
import type { Locator, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { Vec2 } from '../../web/src/core';
import type { ViewTransform } from '../../web/src/ui/view-transform';
import { ARTIFACTS_DIR, REPO_ROOT, startStaticServer, withPage } from './harness';
import {
  builtWheel,
  executeNotebook,
  exportStaticHtml,
  type JupyterServer,
  notebookOf,
  PACKAGE_DIR,
  prepareEnvironment,
  pythonEnv,
  serveCdnFromNpm,
  startJupyterLab,
  venvTool,
} from './jupyter';

const run = promisify(execFile);

/** The first run installs JupyterLab from PyPI. */
const SETUP_TIMEOUT_MS = 20 * 60_000;
const NOTEBOOK_TEST_TIMEOUT_MS = 300_000;
/** How long a cell may take to start after Ctrl+Enter before the key press counts as dropped. */
const RUN_START_MS = 3_000;
/** How long a cell's output may take to show what the widget sent. */
const KERNEL_WAIT_MS = 60_000;

const POINTS: readonly Vec2[] = [
  [0, 0],
  [1, 2],
  [3, 1],
  [4, 3],
];
const TENSION = 0.5;
/** No matrix panel or stepper, which would ask the core for the system: the kernel asks for it itself. */
const PANELS = ['points', 'coefficients'];
/** The point the test drags, and where to. */
const DRAGGED = 1;
const TARGET: Vec2 = [1.5, 1.25];

const NOTEBOOK = 'widget.ipynb';
/** Points far from the default view, set from Python: the canvas frames them. */
const FAR_POINTS: readonly Vec2[] = [
  [100, 40],
  [130, 95],
  [135, 20],
  [170, 60],
];
/** The notebook's cells: make the widget; print what the kernel reads (JSON); set the method; make a curve the core cannot solve. */
const CELLS = [
  `import json\nfrom spline_lab import SplineLab\nw = SplineLab(points=${JSON.stringify(POINTS)}, method="cardinal", tension=${TENSION}, panels=${JSON.stringify(PANELS)})\nw`,
  'print(json.dumps({"method": w.method, "points": w.points, "slopes": w.slopes, "coefficients": w.coefficients, "system": w.system, "error": w.error}))',
  'w.method = "natural"',
  'with w.hold_sync():\n    w.parametrization = "chordal"\n    w.points = [(0, 0), (0, 0), (1, 1)]',
  `w.points = ${JSON.stringify(FAR_POINTS)}`,
];
const [MAKE_WIDGET, READ_KERNEL, SET_NATURAL, MAKE_UNSOLVABLE, SET_FAR] = [0, 1, 2, 3, 4];

/**
 * html-manager asks the page's own directory for a widget's module (RequireJS: ./anywidget.js)
 * before it falls back to the CDN, as on every static site: that first 404 is expected.
 */
const LOCAL_MODULE_MISS = /404 \(Not Found\) \(http:\/\/127\.0\.0\.1:\d+\/anywidget\.js/;

/** The static page's notebook: the README's one line. */
const STATIC_NOTEBOOK = 'static.ipynb';
const README_SNIPPET = 'from spline_lab import SplineLab; SplineLab(points=[(0,0),(1,2),(3,1)])';
const README_POINTS: readonly Vec2[] = [
  [0, 0],
  [1, 2],
  [3, 1],
];
/** A second widget in the static page's notebook: the front end they share is exported once. */
const SECOND_WIDGET = 'SplineLab(points=[(0, 0), (2, 1), (4, 0)], welcome=False)';
/** The front end's module (npm run build:widget), which the export must carry once. */
const FRONT_END = join(PACKAGE_DIR, 'src', 'spline_lab', 'static', 'widget.js');

/** What cell READ_KERNEL prints. */
interface KernelValues {
  readonly method: string;
  readonly points: Vec2[];
  readonly slopes: Vec2[];
  readonly coefficients: [Vec2, Vec2, Vec2, Vec2][];
  readonly system: { lower: number[]; diagonal: number[]; upper: number[]; rhs: Vec2[]; cyclic: boolean } | null;
  readonly error: string;
}

const CANVAS = '[data-testid="spline-canvas"]';
/** Pixels a framed point keeps from the canvas's edges (the fit keeps more). */
const FRAME_MARGIN_PX = 8;
const TOLERANCE = 1e-9;

let root: string;
let jupyter: JupyterServer;
/** The static page's export, made while the JupyterLab test runs (a kernel start of its own). */
let staticPage: Promise<string>;

beforeAll(async () => {
  await run(process.execPath, [join(REPO_ROOT, 'scripts', 'build-widget.mjs')], { cwd: REPO_ROOT });
  await prepareEnvironment();
  root = await mkdtemp(join(tmpdir(), 'spline-lab-jupyter-'));
  await writeFile(join(root, NOTEBOOK), notebookOf(CELLS));
  await writeFile(join(root, STATIC_NOTEBOOK), notebookOf([README_SNIPPET, SECOND_WIDGET]));
  staticPage = exportStaticHtml(root, STATIC_NOTEBOOK);
  staticPage.catch(() => undefined); // awaited (and reported) by its test
  jupyter = await startJupyterLab(root);
}, SETUP_TIMEOUT_MS);

afterAll(async () => {
  await jupyter?.close();
  await staticPage?.catch(() => undefined);
  if (root !== undefined) await rm(root, { recursive: true, force: true });
});

function cell(page: Page, index: number): Locator {
  return page.locator('.jp-Notebook .jp-Cell').nth(index);
}

/**
 * Runs cell `index` as a student does (click into it, Ctrl+Enter: run and stay) and waits until its
 * prompt shows a new execution count. A key press that JupyterLab drops (it can, while the page is
 * still settling) leaves the prompt as it was, not "[*]": then the cell is clicked and run again.
 */
async function runCell(page: Page, index: number): Promise<void> {
  const prompt = cell(page, index).locator('.jp-InputPrompt');
  const before = await prompt.innerText();
  await expect
    .poll(
      async () => {
        await cell(page, index).locator('.cm-content').click();
        await page.locator('.jp-Notebook.jp-mod-editMode').waitFor();
        await page.keyboard.press('Control+Enter');
        await expect
          .poll(() => prompt.innerText(), { timeout: RUN_START_MS })
          .not.toBe(before)
          .catch(() => undefined);
        return prompt.innerText();
      },
      { timeout: KERNEL_WAIT_MS },
    )
    .not.toBe(before);
  await expect.poll(() => prompt.innerText(), { timeout: KERNEL_WAIT_MS }).toMatch(/\[\d+\]/);
}

/** Runs READ_KERNEL until what it prints satisfies `accept` (the widget's messages may still be on their way). */
async function kernelValues(page: Page, accept: (values: KernelValues) => boolean): Promise<KernelValues> {
  let values: KernelValues | null = null;
  await expect
    .poll(
      async () => {
        await runCell(page, READ_KERNEL);
        values = JSON.parse(await cell(page, READ_KERNEL).locator('.jp-OutputArea-output').innerText()) as KernelValues;
        return accept(values);
      },
      { timeout: KERNEL_WAIT_MS, interval: 200 },
    )
    .toBe(true);
  return values as unknown as KernelValues;
}

/** Page coordinates of the world point `at` on the widget's canvas (inside its shadow root). */
function pageXY(canvas: Locator, at: Vec2): Promise<[number, number]> {
  return canvas.evaluate((element, [x, y]) => {
    const rect = element.getBoundingClientRect();
    const [sx, sy] = (element as HTMLCanvasElement & { viewTransform: ViewTransform }).viewTransform.toScreen(x, y);
    return [rect.left + sx, rect.top + sy] as [number, number];
  }, at);
}

/** P_index as the points panel's inputs of the widget in `scope` show it ("x of P1", "y of P1"). */
async function pointShown(scope: Locator, index: number): Promise<Vec2> {
  const coordinate = async (axis: string) => Number(await scope.getByLabel(`${axis} of P${index}`, { exact: true }).inputValue());
  return [await coordinate('x'), await coordinate('y')];
}

/** Whether every one of `points` is drawn inside the canvas, at least `margin` pixels from its edges. */
async function allInside(canvas: Locator, points: readonly Vec2[], margin: number): Promise<boolean> {
  const box = await canvas.boundingBox();
  if (box === null || box.width === 0) return false;
  for (const point of points) {
    const [x, y] = await pageXY(canvas, point);
    if (x < box.x + margin || x > box.x + box.width - margin || y < box.y + margin || y > box.y + box.height - margin) return false;
  }
  return true;
}

/** The pairs of the app's rows (its root's slots: the toolbar, the canvas with its caption, the knot line, the overlay and compare row, the side column) whose boxes overlap. */
function overlappingRows(canvas: Locator): Promise<string[]> {
  return canvas.evaluate((element) => {
    const root = element.closest('.spline-lab');
    if (root === null) throw new Error('the canvas is in no .spline-lab');
    const rows = [...root.querySelectorAll(':scope > [data-slot], :scope > [data-region]')]
      .map((row) => ({
        name: (row as HTMLElement).dataset.slot ?? (row as HTMLElement).dataset.region ?? '',
        box: row.getBoundingClientRect(),
      }))
      .filter(({ box }) => box.height > 0);
    if (rows.length < 4) throw new Error(`the app shows ${rows.length} rows: ${rows.map(({ name }) => name).join(', ')}`);
    const EPSILON = 0.5;
    const overlaps: string[] = [];
    for (const [k, a] of rows.entries()) {
      for (const b of rows.slice(k + 1)) {
        const apart =
          a.box.right <= b.box.left + EPSILON ||
          b.box.right <= a.box.left + EPSILON ||
          a.box.bottom <= b.box.top + EPSILON ||
          b.box.bottom <= a.box.top + EPSILON;
        if (!apart) overlaps.push(`${a.name} over ${b.name}`);
      }
    }
    return overlaps;
  });
}

/**
 * A run of 60 letters and spaces that occurs once in `text` (a sentence of the message
 * catalogue, say): a mark of the front end's code that JSON does not escape.
 */
function uniqueMark(text: string): string {
  for (const [mark] of text.matchAll(/[A-Za-z ]{60}/g)) if (text.indexOf(mark) === text.lastIndexOf(mark)) return mark;
  throw new Error('the front end has no unique run of 60 letters');
}

/** The uniform cardinal slopes of MATH.md: (1-c)(P_{i+1} - P_{i-1})/2 inside, (1-c) times the secant at the ends. */
function cardinalSlopes(points: readonly Vec2[], c: number): Vec2[] {
  const last = points.length - 1;
  return points.map((_, i) => {
    const [a, b, scale] = i === 0 ? [0, 1, 1] : i === last ? [last - 1, last, 1] : [i - 1, i + 1, 0.5];
    const p = points[a] as Vec2;
    const q = points[b] as Vec2;
    return [(1 - c) * scale * (q[0] - p[0]), (1 - c) * scale * (q[1] - p[1])];
  });
}

/** Row i of the uniform natural spline's system (MATH.md) minus its right-hand side, for x and y. */
function naturalResidual(points: readonly Vec2[], slopes: readonly Vec2[], i: number): Vec2 {
  const last = points.length - 1;
  const m = (k: number) => slopes[k] as Vec2;
  const p = (k: number) => points[k] as Vec2;
  return ([0, 1] as const).map((axis) => {
    if (i === 0) return 2 * m(0)[axis] + m(1)[axis] - 3 * (p(1)[axis] - p(0)[axis]);
    if (i === last) return m(last - 1)[axis] + 2 * m(last)[axis] - 3 * (p(last)[axis] - p(last - 1)[axis]);
    return m(i - 1)[axis] + 4 * m(i)[axis] + m(i + 1)[axis] - 3 * (p(i + 1)[axis] - p(i - 1)[axis]);
  }) as unknown as Vec2;
}

/** Pairs equal to within TOLERANCE. */
function expectClose(actual: readonly Vec2[], expected: readonly Vec2[]): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach(([x, y], i) => {
    const [ex, ey] = expected[i] as Vec2;
    expect(Math.abs(x - ex)).toBeLessThan(TOLERANCE);
    expect(Math.abs(y - ey)).toBeLessThan(TOLERANCE);
  });
}

/** Every interval's Hermite form starts at P_i (a0) and ends at P_{i+1} (a0 + a1 + a2 + a3). */
function expectInterpolates(values: KernelValues): void {
  expect(values.coefficients).toHaveLength(values.points.length - 1);
  values.coefficients.forEach(([a0, a1, a2, a3], i) => {
    const [start, end] = [values.points[i] as Vec2, values.points[i + 1] as Vec2];
    for (const axis of [0, 1] as const) {
      expect(Math.abs(a0[axis] - start[axis])).toBeLessThan(TOLERANCE);
      expect(Math.abs(a0[axis] + a1[axis] + a2[axis] + a3[axis] - end[axis])).toBeLessThan(TOLERANCE);
    }
  });
}

/**
 * Opens the notebook in JupyterLab and, once its kernel is idle and connected, runs `body`; if that fails, the page
 * is saved as tests/artifacts/jupyter-failure.png and the error carries the server's log.
 */
async function withNotebook(body: (page: Page) => Promise<void>): Promise<void> {
  await withPage({ url: jupyter.notebookUrl(NOTEBOOK), viewport: { width: 1400, height: 1000 } }, async ({ page }) => {
    try {
      await jupyter.kernelConnected();
      await body(page);
    } catch (error) {
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'jupyter-failure.png') }).catch(() => undefined);
      const message = error instanceof Error ? error.message : String(error);
      throw new Error(`${message}\n(page: tests/artifacts/jupyter-failure.png) JupyterLab's log:\n${jupyter.log()}`, { cause: error });
    }
  });
}

/** The case both computations of the kernel solve, and `npm run solve` too: the natural spline through POINTS, chordal knots. */
const NATURAL_CASE = { points: POINTS, method: 'natural', parametrization: 'chordal', closed: false };
/** The same case in Python's names (the natural family's end condition is the default, "natural"). */
const NATURAL_ARGUMENTS = `${JSON.stringify(POINTS)}, method="natural", parametrization="chordal"`;
/** A notebook that makes the widget in one cell and prints its slopes in the next, with no browser to compute them. */
const KERNEL_NOTEBOOK = 'kernel.ipynb';

/** The slopes `npm run solve` prints for NATURAL_CASE: the command line's numbers. */
async function cliSlopes(): Promise<Vec2[]> {
  const file = join(root, 'natural-case.json');
  await writeFile(file, JSON.stringify(NATURAL_CASE));
  const { stdout } = await run(process.execPath, [join(REPO_ROOT, 'scripts', 'solve.mjs'), file], { cwd: REPO_ROOT });
  return (JSON.parse(stdout) as { slopes: Vec2[] }).slopes;
}

describe('the kernel computes, with no browser', () => {
  test("a plain Python script prints the natural spline's slopes: the command line's numbers", async () => {
    const script = join(root, 'slopes.py');
    await writeFile(script, `import json\nfrom spline_lab import solve\nprint(json.dumps(solve(${NATURAL_ARGUMENTS}).slopes))\n`);
    const { stdout } = await run(venvTool('python'), [script], { cwd: root, env: pythonEnv() });
    expect(JSON.parse(stdout)).toEqual(await cliSlopes());
  });

  test(
    "nbconvert --execute: the cell after SplineLab(...) prints the natural spline's slopes, computed in the kernel",
    async () => {
      const cells = [
        `import json\nfrom spline_lab import SplineLab\nw = SplineLab(points=${NATURAL_ARGUMENTS})`,
        'print(json.dumps({"slopes": w.slopes, "error": w.error, "intervals": len(w.coefficients)}))',
      ];
      await writeFile(join(root, KERNEL_NOTEBOOK), notebookOf(cells));
      const executed = await executeNotebook(root, KERNEL_NOTEBOOK);
      const printed = JSON.parse(executed.cells[1]?.outputs?.[0]?.text?.join('') ?? 'null') as {
        slopes: Vec2[];
        error: string;
        intervals: number;
      };
      expect(printed).toEqual({ slopes: await cliSlopes(), error: '', intervals: POINTS.length - 1 });
    },
    NOTEBOOK_TEST_TIMEOUT_MS,
  );
});

describe('the wheel', () => {
  test(
    'installed by pip into a fresh virtual environment, with its dependencies from PyPI: its own tests pass there, on that copy',
    async () => {
      const home = await mkdtemp(join(tmpdir(), 'spline-lab-wheel-'));
      try {
        const venv = join(home, 'venv');
        await run('python3', ['-m', 'venv', venv]);
        const python = join(venv, 'bin', 'python');
        await run(python, ['-m', 'pip', 'install', '--quiet', '--disable-pip-version-check', await builtWheel()], {
          timeout: SETUP_TIMEOUT_MS,
        });
        // Outside the clone and with no PYTHONPATH: only the venv's copy of the package can be imported.
        const { PYTHONPATH: _, ...environment } = process.env;
        const { stdout: location } = await run(python, ['-c', 'import spline_lab, spline_lab._core; print(spline_lab._core.__file__)'], {
          cwd: home,
          env: environment,
        });
        expect(location.trim().startsWith(join(venv, 'lib'))).toBe(true);
        const { stderr } = await run(python, ['-m', 'unittest', 'discover', '-s', join(PACKAGE_DIR, 'tests')], {
          cwd: home,
          env: environment,
        });
        expect(stderr).toMatch(/^OK$/m);
      } finally {
        await rm(home, { recursive: true, force: true });
      }
    },
    SETUP_TIMEOUT_MS,
  );
});

describe('the Jupyter widget', () => {
  test("the installed package's own tests pass: its values, and a sentence for each it refuses (python -m unittest)", async () => {
    const { stderr } = await run(venvTool('python'), ['-m', 'unittest', 'discover', '-s', join(PACKAGE_DIR, 'tests')], {
      cwd: REPO_ROOT,
      env: pythonEnv(),
    });
    expect(stderr).toMatch(/^OK$/m);
  });

  test(
    'in JupyterLab, a dragged point arrives in w.points; w.method = "natural" in Python changes the curve; w.error says why a curve cannot be solved; points set from Python are framed',
    async () => {
      await withNotebook(async (page) => {
        await runCell(page, MAKE_WIDGET);
        const canvas = cell(page, MAKE_WIDGET).locator(CANVAS);
        await canvas.waitFor({ timeout: KERNEL_WAIT_MS });

        // The editor's first frame reaches the kernel: the cardinal slopes of the given points.
        const shown = await kernelValues(page, (values) => values.slopes.length === POINTS.length);
        expect(shown.points).toEqual(POINTS);
        expect(shown.method).toBe('cardinal');
        expect(shown.system).toBeNull();
        expect(shown.error).toBe('');
        expectClose(shown.slopes, cardinalSlopes(POINTS, TENSION));

        // A drag on the canvas: the kernel's P1 is where the pointer let go (to a pixel), the others as they were.
        await canvas.scrollIntoViewIfNeeded();
        const start = await pageXY(canvas, POINTS[DRAGGED] as Vec2);
        const end = await pageXY(canvas, TARGET);
        const pixel = Math.abs((await pageXY(canvas, [1, 0]))[0] - (await pageXY(canvas, [0, 0]))[0]);
        await page.mouse.move(...start);
        await page.mouse.down();
        await page.mouse.move(...end, { steps: 8 });
        await page.mouse.up();
        const dragged = await kernelValues(page, (values) => values.points[DRAGGED]?.[0] !== POINTS[DRAGGED]?.[0]);
        const moved = dragged.points[DRAGGED] as Vec2;
        expect(Math.abs(moved[0] - TARGET[0])).toBeLessThan(1.5 / pixel);
        expect(Math.abs(moved[1] - TARGET[1])).toBeLessThan(1.5 / pixel);
        dragged.points.forEach((point, i) => {
          if (i !== DRAGGED) expect(point).toEqual(POINTS[i]);
        });
        expectClose(dragged.slopes, cardinalSlopes(dragged.points, TENSION));
        expectInterpolates(dragged);

        // Python sets the method: the editor solves the natural spline and sends its system back.
        await runCell(page, SET_NATURAL);
        const natural = await kernelValues(page, (values) => values.system !== null);
        expect(natural.method).toBe('natural');
        expect(natural.points).toEqual(dragged.points);
        expect(natural.system?.diagonal).toEqual([2, 4, 4, 2]);
        for (let i = 0; i < natural.points.length; i++) {
          const [rx, ry] = naturalResidual(natural.points, natural.slopes, i);
          expect(Math.abs(rx)).toBeLessThan(TOLERANCE);
          expect(Math.abs(ry)).toBeLessThan(TOLERANCE);
        }
        expectInterpolates(natural);
        await cell(page, MAKE_WIDGET).screenshot({ path: join(ARTIFACTS_DIR, 'jupyter-widget.png') });
        expect(
          await overlappingRows(canvas),
          "the widget's rows that overlap (the canvas's caption, the knot line, the overlay and compare row)",
        ).toEqual([]);
        expect(natural.coefficients).not.toEqual(dragged.coefficients);

        // Points the core refuses (a zero chordal step; both traits in one message): the kernel reads why, and the last valid curve's results.
        await runCell(page, MAKE_UNSOLVABLE);
        const refused = await kernelValues(page, (values) => values.error !== '');
        expect(refused.error).toBe(
          'Points P0 and P1 coincide, so the knot step between them would be zero. Move one of them or use uniform knots.',
        );
        expect(refused.coefficients).toEqual(natural.coefficients);
        await cell(page, MAKE_WIDGET).screenshot({ path: join(ARTIFACTS_DIR, 'jupyter-widget-refused.png') });

        // Points set from Python far from the view: the canvas frames them.
        await runCell(page, SET_FAR);
        await expect.poll(() => allInside(canvas, FAR_POINTS, FRAME_MARGIN_PX), { timeout: KERNEL_WAIT_MS }).toBe(true);
        await cell(page, MAKE_WIDGET).screenshot({ path: join(ARTIFACTS_DIR, 'jupyter-widget-far.png') });
      });
    },
    NOTEBOOK_TEST_TIMEOUT_MS,
  );

  test(
    "the README's line renders in a static page exported with its widget state, and edits there without a kernel; the export carries the front end once for two widgets",
    async () => {
      // The export carries the front end once for its two widgets.
      const exported = await readFile(await staticPage, 'utf8');
      const code = await readFile(FRONT_END, 'utf8');
      expect(exported.split(uniqueMark(code)).length - 1, 'copies of the front end in the export').toBe(1);
      expect(exported.length).toBeLessThan(1.5 * JSON.stringify(code).length);
      const site = await startStaticServer({ root });
      try {
        const pageUrl = new URL(basename(await staticPage), site.url).href;
        const options = { url: 'about:blank', viewport: { width: 1280, height: 1000 }, expectErrors: [LOCAL_MODULE_MISS] };
        await withPage(options, async ({ page, context }) => {
          await serveCdnFromNpm(context);
          await page.goto(pageUrl);
          // Both widgets render from the one front end; the first is the README's.
          await expect.poll(() => page.locator(`.jupyter-widgets ${CANVAS}`).count(), { timeout: KERNEL_WAIT_MS }).toBe(2);
          const first = page.locator('.jp-Cell').first();
          const canvas = first.locator(`.jupyter-widgets ${CANVAS}`);
          expect(await Promise.all(README_POINTS.map((_, i) => pointShown(first, i)))).toEqual(README_POINTS);
          // The second widget's welcome=False hides the help line the first one shows.
          expect(await first.locator('[data-testid="help"]').count()).toBe(1);
          expect(await page.locator('.jp-Cell').nth(1).locator('[data-testid="help"]').count()).toBe(0);

          const end = await pageXY(canvas, TARGET);
          await page.mouse.move(...(await pageXY(canvas, README_POINTS[DRAGGED] as Vec2)));
          await page.mouse.down();
          await page.mouse.move(...end, { steps: 8 });
          await page.mouse.up();
          const pixel = Math.abs((await pageXY(canvas, [1, 0]))[0] - (await pageXY(canvas, [0, 0]))[0]);
          const moved = await pointShown(first, DRAGGED);
          expect(Math.abs(moved[0] - TARGET[0])).toBeLessThan(1.5 / pixel);
          expect(Math.abs(moved[1] - TARGET[1])).toBeLessThan(1.5 / pixel);
          await page.screenshot({ path: join(ARTIFACTS_DIR, 'jupyter-static-page.png') });
        });
      } finally {
        await site.close();
      }
    },
    NOTEBOOK_TEST_TIMEOUT_MS,
  );
});
