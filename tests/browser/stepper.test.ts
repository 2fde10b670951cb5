/**
 * Browser tests of the step-through of the derivation, the continuity plots and the teaching
 * overlays, on the full app page (the production build with the tests' hook) (driven through the per-instance
 * `splineLab` property of #spline-lab).
 *
 * Independent truths: every number a step shows equals what the core's solve() / evaluate()
 * return for the same state; the Thomas values shown satisfy the algorithm's defining recurrences
 * (w_i = b_i - a_i c'_{i-1}, c'_i = c_i / w_i, d'_i = (d_i - a_i d'_{i-1}) / w_i,
 * x_i = d'_i - c'_i x_{i+1}, and Sherman-Morrison's m = y - f z for a closed curve) and the slopes
 * solve the system shown; the finite-difference and cardinal slopes shown follow MATH.md's formulas;
 * the plotted one-sided second derivatives equal x'' = (2a2 + 6a3 ū)/h² from the coefficients.
 */
import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import { loadSplineCore } from '../../web/src/core';
import { PRESETS } from '../../web/src/state/presets';
import { toSplineInput } from '../../web/src/state/state';
import { formatComputed } from '../../web/src/ui/format';
import { appState, builtApp, flushApp, openMenu, type PageSession, setAppState, startStaticServer, withPage } from './harness';

const VIEWPORT = { width: 1400, height: 1000 };
const STEPPER = '#spline-lab [data-testid="stepper"]';
const PLOTS = '#spline-lab [data-testid="plots"]';
const MATRIX = '#spline-lab [data-testid="matrix"]';
/** Relative tolerance of the recurrences (the core computes in f64; these are few operations). */
const RELATIVE_TOLERANCE = 1e-12;
/** The longest walk through the stepper that a test makes (a guard against a loop that never ends). */
const MAX_STEPS = 200;

type Pair = [number, number];

const POINTS: Pair[] = [
  [-3, -1],
  [-1.5, 1.5],
  [0.5, 0.8],
  [2, 2.2],
  [3.5, -0.5],
];

/** The methods of the course, each walked through from the first step to the last and back. */
const METHODS: readonly (readonly [string, Record<string, unknown>])[] = [
  ['finite differences, chordal', { family: 'finite-difference', parametrization: 'chordal', closed: false }],
  ['cardinal c = 0.3, centripetal', { family: 'cardinal', tension: 0.3, parametrization: 'centripetal', closed: false }],
  ['natural, uniform', { family: 'natural', end: 'natural', parametrization: 'uniform', closed: false }],
  ['clamped, chordal', { family: 'natural', end: 'clamped', parametrization: 'chordal', closed: false }],
  ['not-a-knot, uniform', { family: 'natural', end: 'not-a-knot', parametrization: 'uniform', closed: false }],
  [
    'not-a-knot with 3 points',
    { family: 'natural', end: 'not-a-knot', parametrization: 'uniform', closed: false, points: POINTS.slice(0, 3) },
  ],
  ['closed natural (periodic), chordal', { family: 'natural', end: 'natural', parametrization: 'chordal', closed: true }],
  ['closed cardinal, custom knots', { family: 'cardinal', tension: 0, parametrization: 'custom', closed: true, knots: [0, 1, 3, 4, 6, 7] }],
];

/**
 * Opens the app and sets `overrides` of its state (no undo step), with the stepper and the matrix
 * open, and runs `body` on it (withPage: no page errors, the context closed).
 */
function withApp(overrides: Record<string, unknown>, body: (session: PageSession) => Promise<void>): Promise<void> {
  return withPage({ viewport: VIEWPORT }, async (opened) => {
    await opened.page.waitForFunction(
      () => (document.getElementById('spline-lab') as { splineLab?: unknown } | null)?.splineLab !== undefined,
    );
    await setAppState(opened.page, { points: POINTS, panels: ['stepper', 'matrix'], ...overrides });
    await body(opened);
  });
}

function editorState(page: Page): Promise<{
  curve: { points: Pair[] };
  view: {
    step: { stage: number; index: number; ubar?: number };
    selectedPoint: number | null;
    selectedInterval: number | null;
    overlays: Record<string, unknown>;
  };
}> {
  return page.evaluate(() =>
    JSON.parse(
      JSON.stringify(
        (document.getElementById('spline-lab') as unknown as { splineLab: { store: { state: unknown } } }).splineLab.store.state,
      ),
    ),
  );
}

/** One value a step shows: its key into the solution, the exact numbers, and the text on screen. */
interface ShownValue {
  key: string;
  values: number[];
  shown: string;
}

/** What the stepper shows now. */
interface ShownStep {
  stage: number;
  index: number;
  title: string;
  /** The visible text of the step: KaTeX's MathML copy (for screen readers, clipped) left out. */
  text: string;
  katex: number;
  /** Formulas with a MathML copy (and their HTML hidden from screen readers). */
  mathml: number;
  katexErrors: number;
  loading: number;
  values: ShownValue[];
  previousDisabled: boolean;
  nextDisabled: boolean;
}

/** What the stepper `section` shows (runs in the page). */
function snapshotStep(section: Element): ShownStep {
  const article = section.querySelector('.sl-stepper__step') as HTMLElement;
  const visible = article.cloneNode(true) as HTMLElement;
  for (const hidden of visible.querySelectorAll('.katex-mathml')) hidden.remove();
  return {
    stage: Number((section as HTMLElement).dataset.stage),
    index: Number((section as HTMLElement).dataset.index),
    title: article.querySelector('h3')?.textContent ?? '',
    text: visible.textContent ?? '',
    katex: article.querySelectorAll('.katex').length,
    // Each formula carries MathML for a screen reader, and hides its visual HTML from it.
    mathml: [...article.querySelectorAll('.katex')].filter(
      (formula) =>
        (formula.querySelector('.katex-mathml math annotation')?.textContent ?? '') !== '' &&
        formula.querySelector('.katex-html')?.getAttribute('aria-hidden') === 'true',
    ).length,
    katexErrors: article.querySelectorAll('.katex-error').length,
    loading: article.querySelectorAll('.is-loading').length,
    values: [...article.querySelectorAll<HTMLElement>('.sl-stepper__values [data-key]')].map((entry) => ({
      key: entry.dataset.key ?? '',
      values: (entry.dataset.values ?? '').split(' ').map(Number),
      shown: entry.querySelector('dd')?.textContent ?? '',
    })),
    previousDisabled: section.querySelector('[data-testid="stepper-previous"]')?.getAttribute('aria-disabled') === 'true',
    nextDisabled: section.querySelector('[data-testid="stepper-next"]')?.getAttribute('aria-disabled') === 'true',
  };
}

async function shownStep(page: Page): Promise<ShownStep> {
  await page.locator(`${STEPPER} .sl-stepper__step .katex`).first().waitFor();
  return page.evaluate(`(${snapshotStep.toString()})(document.querySelector('${STEPPER}'))`) as Promise<ShownStep>;
}

/** The rendered math is there, valid, and no TeX source is visible. */
function expectTypeset(step: ShownStep): void {
  expect(step.katex, `${step.title}: typeset formulas`).toBeGreaterThan(0);
  expect(step.katexErrors, `${step.title}: TeX errors`).toBe(0);
  expect(step.mathml, `${step.title}: formulas with MathML`).toBe(step.katex);
  expect(step.loading, `${step.title}: placeholders`).toBe(0);
  expect(step.text, `${step.title}: raw TeX on screen`).not.toMatch(/\\[a-zA-Z]|\\frac|\$/);
  expect(step.text, `${step.title}: NaN on screen`).not.toMatch(/NaN|undefined|Infinity|—/);
}

async function clickAndRender(page: Page, testId: 'stepper-next' | 'stepper-previous'): Promise<void> {
  await page.locator(`${STEPPER} [data-testid="${testId}"]`).click();
  await flushApp(page);
}

/** One number (or pair) to look up in the core's result: a key into the solution, and for
 * "evaluate.value" the interval and ū it is evaluated at. */
interface ReferenceRequest {
  key: string;
  evaluation: { interval: number; ubar: number } | null;
}

/**
 * What the core returns for each request in the current state (solve() again, by the same wasm core in Node): the
 * independent reference of every number a step shows, and how formatComputed writes it: with the
 * scale the panels round it with (an interval's largest |a0..a3| per coordinate for a coefficient,
 * the larger of |x′| and |y′| for a slope; none for the rest), so that noise about 0 reads 0.
 */
async function referenceValues(page: Page, requests: readonly ReferenceRequest[]): Promise<{ values: number[][]; formatted: string[] }> {
  const state = (await appState(page)).curve;
  const solution = (await loadSplineCore()).solver().solve(toSplineInput(state));
  const pair = (array: ArrayLike<number>, i: number): number[] => [array[2 * i] as number, array[2 * i + 1] as number];
  const system = solution.system;
  const resolve = ({ key, evaluation }: ReferenceRequest): number[] => {
    const match = /^([a-zA-Z.]+)(?:\[(\d+)\])?(?:\.(a[0-3]))?$/.exec(key);
    if (match === null) throw new Error(`unknown key ${key}`);
    const [, path = '', indexText, coefficient] = match;
    const i = Number(indexText);
    switch (path) {
      case 'pointCount':
        return [solution.pointCount];
      case 'intervalCount':
        return [solution.intervalCount];
      case 'tension':
        return [state.tension];
      case 'knots':
        return [solution.knots[i] as number];
      case 'h':
        return [(solution.knots[i + 1] as number) - (solution.knots[i] as number)];
      case 'slopes':
        return pair(solution.slopes, i);
      case 'coefficients': {
        const k = Number((coefficient ?? 'a0').slice(1));
        return [solution.coefficients[8 * i + 2 * k] as number, solution.coefficients[8 * i + 2 * k + 1] as number];
      }
      case 'evaluate.value':
        if (evaluation === null) throw new Error('an evaluation needs its interval and ū');
        return [...solution.evaluate(evaluation.interval, evaluation.ubar).value];
    }
    if (system === null) throw new Error(`${key}: the solution has no system`);
    const steps = system.steps;
    switch (path) {
      case 'system.lower':
        return [system.lower[i] as number];
      case 'system.diagonal':
        return [system.diagonal[i] as number];
      case 'system.upper':
        return [system.upper[i] as number];
      case 'system.rhs':
        return pair(system.rhs, i);
      case 'system.steps.pivot':
        return [steps.pivot[i] as number];
      case 'system.steps.upperPrime':
        return [steps.upperPrime[i] as number];
      case 'system.steps.rhsPrime':
        return pair(steps.rhsPrime, i);
      case 'system.steps.solution':
        return pair(steps.solution, i);
    }
    const cyclic = steps.cyclic;
    if (cyclic === null) throw new Error(`${key}: the system is not cyclic`);
    switch (path) {
      case 'system.steps.cyclic.gamma':
        return [cyclic.gamma];
      case 'system.steps.cyclic.z':
        return [cyclic.z[i] as number];
      case 'system.steps.cyclic.factor':
        return [...cyclic.factor];
      case 'system.steps.cyclic.solution':
        return pair(cyclic.solution, i);
    }
    throw new Error(`unknown key ${key}`);
  };
  const scales = ({ key }: ReferenceRequest, value: number[]): number[] => {
    const coefficient = /^coefficients\[(\d+)\]/.exec(key);
    if (coefficient !== null) {
      const base = 8 * Number(coefficient[1]);
      return [0, 1].map((axis) => Math.max(...[0, 1, 2, 3].map((k) => Math.abs(solution.coefficients[base + 2 * k + axis] as number))));
    }
    if (key.startsWith('slopes[')) return value.map(() => Math.max(...value.map(Math.abs)));
    return value.map(() => 0);
  };
  const values = requests.map(resolve);
  const formatted = values.map((value, r) => {
    const scale = scales(requests[r] as ReferenceRequest, value);
    const texts = value.map((v, k) => formatComputed(v, scale[k] as number));
    return texts.length === 1 ? (texts[0] as string) : `(${texts.join(', ')})`;
  });
  return { values, formatted };
}

/** The numbers a set of steps shows equal the core's, exactly, and on screen as formatComputed writes them. */
async function expectCoreNumbers(page: Page, steps: readonly ShownStep[], ubar: number): Promise<void> {
  const requests: ReferenceRequest[] = [];
  const shown: { step: ShownStep; value: ShownValue }[] = [];
  for (const step of steps) {
    for (const value of step.values) {
      requests.push({ key: value.key, evaluation: step.stage === 4 ? { interval: Math.floor(step.index / 2), ubar } : null });
      shown.push({ step, value });
    }
  }
  const reference = await referenceValues(page, requests);
  shown.forEach(({ step, value }, k) => {
    expect(value.values, `${step.title}: ${value.key}`).toEqual(reference.values[k]);
    expect(value.shown, `${step.title}: ${value.key} on screen`).toBe(reference.formatted[k]);
  });
}

/**
 * Walks from the first step to the last with Next, then back with Previous (buttons clicked in
 * the page, each step rendered at once); returns the steps seen going forwards and going back.
 */
async function walk(page: Page): Promise<ShownStep[]> {
  await setAppState(page, { step: { stage: 1, index: 0 } });
  await shownStep(page); // KaTeX is loaded: from here on every step renders at once
  const { forward, backward } = (await page.evaluate(`(() => {
    const snapshot = ${snapshotStep.toString()};
    const section = document.querySelector('${STEPPER}');
    const lab = document.getElementById('spline-lab').splineLab;
    const press = (testId) => { section.querySelector('[data-testid="' + testId + '"]').click(); lab.flush(); };
    const forward = [snapshot(section)];
    while (!forward[forward.length - 1].nextDisabled && forward.length <= ${MAX_STEPS}) { press('stepper-next'); forward.push(snapshot(section)); }
    const backward = [forward[forward.length - 1]];
    while (!backward[backward.length - 1].previousDisabled && backward.length <= ${MAX_STEPS}) { press('stepper-previous'); backward.push(snapshot(section)); }
    return { forward, backward };
  })()`)) as { forward: ShownStep[]; backward: ShownStep[] };
  expect(forward.length).toBeLessThanOrEqual(MAX_STEPS);
  expect(forward[0]?.previousDisabled).toBe(true);
  expect(forward[forward.length - 1]?.stage).toBe(4);
  const positions = (steps: readonly ShownStep[]): [number, number][] => steps.map((step) => [step.stage, step.index]);
  // Next visits each stage's sub-steps in order; Previous retraces them exactly.
  expect(new Set(positions(forward).map(String)).size).toBe(forward.length);
  expect(positions(backward)).toEqual(positions(forward).reverse());
  for (const step of [...forward, ...backward]) expectTypeset(step);
  return forward;
}

/** Sub-steps per stage, by MATH.md's pipeline: 1; points + one per interval; slopes; two per interval. */
function expectedStepCount(n: number, closed: boolean, system: boolean): number {
  const intervals = closed ? n : n - 1;
  const slopes = !system ? n : closed ? 4 * n + 3 : 3 * n;
  return 1 + (1 + intervals) + slopes + 2 * intervals;
}

function relativelyEqual(actual: number, expected: number, scale: number): void {
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(RELATIVE_TOLERANCE * Math.max(1, Math.abs(scale)));
}

describe('stepping through the derivation', () => {
  for (const [name, overrides] of METHODS) {
    test(`${name}: every step, forwards and back, shows typeset math whose numbers are the core's`, async () => {
      await withApp(overrides, async ({ page }) => {
        const steps = await walk(page);
        const points = (overrides.points as Pair[] | undefined) ?? POINTS;
        const closed = overrides.closed === true;
        expect(steps.length).toBe(expectedStepCount(points.length, closed, overrides.family === 'natural'));
        const ubar = (await editorState(page)).view.step.ubar ?? 0.5;
        await expectCoreNumbers(page, steps, ubar);
        const shown = new Map<string, number[]>();
        for (const step of steps) for (const value of step.values) if (step.stage !== 4) shown.set(value.key, value.values);
        // Every slope was shown (stage 3 of finite differences and cardinal, or the solves of the C2 family).
        const n = points.length;
        for (let i = 0; i < n; i += 1) {
          const slope =
            shown.get(`slopes[${i}]`) ?? shown.get(closed ? `system.steps.cyclic.solution[${i}]` : `system.steps.solution[${i}]`);
          expect(slope, `slope ${i} shown`).toBeDefined();
        }
      });
    });
  }
});

describe('the numbers of the Thomas algorithm', () => {
  for (const closed of [false, true]) {
    test(`${closed ? 'closed (Sherman-Morrison)' : 'open'}: the values shown satisfy the recurrences, and the slopes solve the system shown`, async () => {
      await withApp({ family: 'natural', end: 'natural', parametrization: 'chordal', closed }, async ({ page }) => {
        const steps = await walk(page);
        const v = new Map<string, number[]>();
        for (const step of steps) for (const value of step.values) v.set(value.key, value.values);
        const get = (key: string): number[] => {
          const value = v.get(key);
          if (value === undefined) throw new Error(`${key} was not shown`);
          return value;
        };
        const n = POINTS.length;
        const a = (i: number): number => get(`system.lower[${i}]`)[0] as number;
        const b = (i: number): number => get(`system.diagonal[${i}]`)[0] as number;
        const c = (i: number): number => get(`system.upper[${i}]`)[0] as number;
        const d = (i: number): number[] => get(`system.rhs[${i}]`);
        const gamma = closed ? (get('system.steps.cyclic.gamma')[0] as number) : 0;
        if (closed) relativelyEqual(gamma, -b(0), b(0));
        // The band the elimination runs on: A (open) or A' (closed: no corners, two diagonal entries changed).
        const bandA = (i: number): number => (i === 0 ? 0 : a(i));
        const bandC = (i: number): number => (i === n - 1 ? 0 : c(i));
        const bandB = (i: number): number =>
          !closed ? b(i) : i === 0 ? b(0) - gamma : i === n - 1 ? b(i) - (a(0) * c(n - 1)) / gamma : b(i);
        const w = (i: number): number => get(`system.steps.pivot[${i}]`)[0] as number;
        const cp = (i: number): number => get(`system.steps.upperPrime[${i}]`)[0] as number;
        const dp = (i: number): number[] => get(`system.steps.rhsPrime[${i}]`);
        const x = (i: number): number[] => get(`system.steps.solution[${i}]`);
        for (let i = 0; i < n; i += 1) {
          relativelyEqual(w(i), bandB(i) - bandA(i) * (i === 0 ? 0 : cp(i - 1)), bandB(i));
          relativelyEqual(cp(i), bandC(i) / w(i), cp(i));
          for (const k of [0, 1])
            relativelyEqual(
              dp(i)[k] as number,
              ((d(i)[k] as number) - bandA(i) * (i === 0 ? 0 : (dp(i - 1)[k] as number))) / w(i),
              dp(i)[k] as number,
            );
        }
        for (let i = n - 1; i >= 0; i -= 1) {
          for (const k of [0, 1])
            relativelyEqual(
              x(i)[k] as number,
              (dp(i)[k] as number) - cp(i) * (i === n - 1 ? 0 : (x(i + 1)[k] as number)),
              x(i)[k] as number,
            );
        }
        const slope = (i: number): number[] => (closed ? get(`system.steps.cyclic.solution[${i}]`) : x(i));
        if (closed) {
          const z = (i: number): number => get(`system.steps.cyclic.z[${i}]`)[0] as number;
          const f = get('system.steps.cyclic.factor');
          for (let i = 0; i < n; i += 1)
            for (const k of [0, 1])
              relativelyEqual(slope(i)[k] as number, (x(i)[k] as number) - (f[k] as number) * z(i), slope(i)[k] as number);
        }
        // A m = d, row by row (with the corner entries of a closed curve).
        for (let i = 0; i < n; i += 1) {
          const previous = closed ? (i + n - 1) % n : i - 1;
          const next = closed ? (i + 1) % n : i + 1;
          for (const k of [0, 1]) {
            const left =
              (previous >= 0 ? a(i) * (slope(previous)[k] as number) : 0) +
              b(i) * (slope(i)[k] as number) +
              (next < n ? c(i) * (slope(next)[k] as number) : 0);
            relativelyEqual(left, d(i)[k] as number, d(i)[k] as number);
          }
        }
      });
    });
  }

  test('a row of the system is highlighted in the matrix panel while its step is shown', async () => {
    await withApp({ family: 'natural', end: 'natural', parametrization: 'uniform', closed: false }, async ({ page }) => {
      const n = POINTS.length;
      // Row 2, then forward elimination of row 3 (sub-step n + 3), then back substitution of row 1.
      for (const [index, row] of [
        [2, 2],
        [n + 3, 3],
        [2 * n + (n - 1 - 1), 1],
      ] as const) {
        await setAppState(page, { step: { stage: 3, index: index - 1 } });
        await clickAndRender(page, 'stepper-next');
        expect((await editorState(page)).view.selectedPoint).toBe(row);
        await expect.poll(() => page.locator(`${MATRIX} [data-row="${row}"].is-selected`).count()).toBe(1);
      }
    });
  });

  test('finite-difference and cardinal slopes shown follow their formulas (MATH.md)', async () => {
    await withApp({ family: 'finite-difference', parametrization: 'chordal' }, async ({ page }) => {
      const shownValues = async (): Promise<Map<string, number[]>> => {
        const map = new Map<string, number[]>();
        for (let index = 0; index < POINTS.length; index += 1) {
          await setAppState(page, { step: { stage: 3, index } });
          for (const value of (await shownStep(page)).values) map.set(value.key, value.values);
        }
        await setAppState(page, { step: { stage: 2, index: 0 } });
        for (let index = 0; index <= POINTS.length - 1; index += 1) {
          await setAppState(page, { step: { stage: 2, index } });
          for (const value of (await shownStep(page)).values) map.set(value.key, value.values);
        }
        return map;
      };
      const check = (map: Map<string, number[]>, tension: number | null): void => {
        const u = (i: number): number => map.get(`knots[${i}]`)?.[0] as number;
        const secant = (i: number, k: 0 | 1): number => ((POINTS[i + 1] as Pair)[k] - (POINTS[i] as Pair)[k]) / (u(i + 1) - u(i));
        const last = POINTS.length - 1;
        for (let i = 0; i <= last; i += 1) {
          for (const k of [0, 1] as const) {
            const shown = (map.get(`slopes[${i}]`) as number[])[k] as number;
            let expected: number;
            if (i === 0) expected = secant(0, k);
            else if (i === last) expected = secant(last - 1, k);
            else {
              const [h0, h1] = [u(i) - u(i - 1), u(i + 1) - u(i)];
              expected = tension === null ? (secant(i - 1, k) + secant(i, k)) / 2 : (h1 * secant(i - 1, k) + h0 * secant(i, k)) / (h0 + h1);
            }
            relativelyEqual(shown, (tension === null ? 1 : 1 - tension) * expected, expected);
          }
        }
      };
      check(await shownValues(), null);
      await setAppState(page, { family: 'cardinal', tension: 0.25 });
      check(await shownValues(), 0.25);
    });
  });
});

describe('step 4 and the keys', () => {
  test('the ū slider moves the evaluated point to the value core.evaluate gives', async () => {
    await withApp(
      { family: 'natural', parametrization: 'chordal', step: { stage: 4, index: 3 }, selectedInterval: null },
      async ({ page }) => {
        const slider = page.locator(`${STEPPER} [data-testid="stepper-ubar"]`);
        for (const ubar of [0, 0.3, 0.85, 1]) {
          await slider.fill(String(ubar));
          await flushApp(page);
          const state = await editorState(page);
          expect(state.view.step.ubar).toBe(ubar);
          expect(state.view.selectedInterval ?? Math.floor(state.view.step.index / 2)).toBe(1);
          const step = await shownStep(page);
          const evaluated = step.values.find((value) => value.key === 'evaluate.value') as ShownValue;
          const reference = await referenceValues(page, [{ key: 'evaluate.value', evaluation: { interval: 1, ubar } }]);
          expect(evaluated.values).toEqual(reference.values[0]);
          expect(evaluated.shown).toBe(reference.formatted[0]);
          expectTypeset(step);
        }
        // At the ends of the interval the point is P_1 and P_2.
        await slider.fill('0');
        await flushApp(page);
        const start = (await shownStep(page)).values.find((value) => value.key === 'evaluate.value') as ShownValue;
        for (const [k, value] of start.values.entries()) relativelyEqual(value, (POINTS[1] as Pair)[k] as number, value);
        // The arrow keys on the slider move ū, not the step.
        await slider.focus();
        await page.keyboard.press('ArrowRight');
        await flushApp(page);
        const after = await editorState(page);
        expect(after.view.step.stage).toBe(4);
        expect(after.view.step.ubar).toBeGreaterThan(0);
      },
    );
  });

  test('← and → move between steps while the stepper has focus', async () => {
    await withApp({ step: { stage: 2, index: 0 } }, async ({ page }) => {
      await page.locator(`${STEPPER} .sl-stepper__step`).focus();
      await page.keyboard.press('ArrowRight');
      await flushApp(page);
      expect((await editorState(page)).view.step).toMatchObject({ stage: 2, index: 1 });
      expect((await shownStep(page)).index).toBe(1);
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowRight');
      await flushApp(page);
      expect((await editorState(page)).view.step).toMatchObject({ stage: 2, index: 3 });
      await page.keyboard.press('ArrowLeft');
      await flushApp(page);
      expect((await editorState(page)).view.step).toMatchObject({ stage: 2, index: 2 });
      // From the first sub-step of a stage, ← goes to the last of the one before.
      await setAppState(page, { step: { stage: 3, index: 0 } });
      await page.locator(`${STEPPER} .sl-stepper__step`).focus();
      await page.keyboard.press('ArrowLeft');
      await flushApp(page);
      expect((await editorState(page)).view.step).toMatchObject({ stage: 2, index: POINTS.length - 1 });
      // A step is not an edit: nothing to undo.
      expect(
        await page.evaluate(
          () =>
            (document.getElementById('spline-lab') as unknown as { splineLab: { store: { canUndo: boolean } } }).splineLab.store.canUndo,
        ),
      ).toBe(false);
    });
  });
});

/** The plotted data of the continuity plots panel (its per-instance property). */
interface PlottedData {
  knots: number[];
  runs: { firstInterval: number; lastInterval: number; samples: { u: number; second: Pair }[] }[];
  joins: { knot: number; u: number; left: { second: Pair }; right: { second: Pair } }[];
  ends: { start: { second: Pair }; end: { second: Pair } } | null;
}

async function plottedData(page: Page): Promise<PlottedData> {
  await flushApp(page);
  return page
    .locator(PLOTS)
    .evaluate((panel) => JSON.parse(JSON.stringify((panel as HTMLElement & { continuityData?: unknown }).continuityData ?? null)));
}

describe('continuity plots', () => {
  test('x″ jumps at the knots of a cardinal curve and is continuous, with zero ends, for the natural spline', async () => {
    await withApp({ panels: ['plots'], family: 'cardinal', tension: 0, parametrization: 'chordal' }, async ({ page }) => {
      const cardinal = await plottedData(page);
      expect(cardinal.joins.map((join) => join.knot)).toEqual([1, 2, 3]);
      // The one-sided values are those of the Hermite form: x''(1) = (2a2 + 6a3)/h² on the left, 2a2/h² on the right.
      const solution = (await loadSplineCore()).solve(toSplineInput((await appState(page)).curve));
      const coefficients = { coefficients: Array.from(solution.coefficients), knots: Array.from(solution.knots) };
      const a = (interval: number, k: number): number => coefficients.coefficients[8 * interval + 2 * k] as number;
      const h = (interval: number): number => (coefficients.knots[interval + 1] as number) - (coefficients.knots[interval] as number);
      let largestJump = 0;
      for (const join of cardinal.joins) {
        const left = (2 * a(join.knot - 1, 2) + 6 * a(join.knot - 1, 3)) / h(join.knot - 1) ** 2;
        const right = (2 * a(join.knot, 2)) / h(join.knot) ** 2;
        relativelyEqual(join.left.second[0], left, left * 1e3);
        relativelyEqual(join.right.second[0], right, right * 1e3);
        largestJump = Math.max(largestJump, Math.abs(join.right.second[0] - join.left.second[0]));
      }
      expect(largestJump).toBeGreaterThan(0.01);
      await expect.poll(() => page.locator(`${PLOTS} [data-testid="plots-verdict"]`).textContent()).toContain('jumps');

      await setAppState(page, { family: 'natural', end: 'natural' });
      const natural = await plottedData(page);
      const scale = Math.max(...natural.runs.flatMap(({ samples }) => samples.map((sample) => Math.abs(sample.second[0]))));
      expect(scale).toBeGreaterThan(0.01);
      for (const join of natural.joins) expect(Math.abs(join.right.second[0] - join.left.second[0])).toBeLessThan(1e-9 * scale);
      expect(natural.ends).not.toBeNull();
      for (const k of [0, 1] as const) {
        expect(Math.abs(natural.ends?.start.second[k] ?? Number.NaN)).toBeLessThan(1e-9 * scale);
        expect(Math.abs(natural.ends?.end.second[k] ?? Number.NaN)).toBeLessThan(1e-9 * scale);
      }
      // Each interval is plotted on its own, from its knot to the next one.
      expect(natural.runs.map((run) => [run.firstInterval, run.lastInterval])).toEqual(
        POINTS.slice(1).map((_, interval) => [interval, interval]),
      );
      for (const { firstInterval: interval, samples } of natural.runs) {
        expect(samples[0]?.u).toBe(natural.knots[interval]);
        expect(samples[samples.length - 1]?.u).toBeCloseTo(natural.knots[interval + 1] as number, 12);
      }
      await expect.poll(() => page.locator(`${PLOTS} [data-testid="plots-verdict"]`).textContent()).toContain('x″ is continuous');
      await page.locator(`${PLOTS} [data-testid="plots-coordinate"]`).selectOption('y');
      await expect.poll(() => page.locator(`${PLOTS} [data-testid="plots-verdict"]`).textContent()).toContain('y″ is continuous');
      expect(await page.locator(`${PLOTS} figcaption`).allTextContents()).toEqual(['x(u)', 'y(u)', 'y′(u)', 'y″(u)', '|P′(u)|']);
    });
  });
});

describe('overlays and presets', () => {
  for (const { id } of PRESETS) {
    test(`every overlay draws for the preset ${id} without an error, and the preset is one undo step`, async () => {
      await withApp({ panels: ['stepper', 'plots'], selectedPoint: 2 }, async ({ page }) => {
        const presets = page.locator('#spline-lab [data-testid="presets"]');
        const before = (await editorState(page)).curve.points;
        await presets.selectOption(id);
        await flushApp(page);
        const applied = await editorState(page);
        expect(applied.curve.points).not.toEqual(before);
        for (const toggle of ['comb', 'locality', 'slopeInspector']) {
          await openMenu(page.locator('#spline-lab [data-testid="overlays-menu"]'));
          await page.locator(`#spline-lab [data-testid="overlay-${toggle}"]`).check();
        }
        await flushApp(page);
        expect((await editorState(page)).view.overlays).toMatchObject({ comb: true, locality: true, slopeInspector: true });
        await setAppState(page, { selectedPoint: 1, step: { stage: 4, index: 1 } });
        // A drag of P1, for the locality shading: three moves merged into one gesture.
        await page.evaluate(() => {
          const lab = (
            document.getElementById('spline-lab') as unknown as {
              splineLab: {
                store: { update(edit: (s: { curve: { points: Pair[] } }) => object, options: object): void; endGesture(): void };
                flush(): void;
              };
            }
          ).splineLab;
          for (let k = 0; k < 3; k += 1) {
            lab.store.update(
              (s) => ({ ...s, curve: { ...s.curve, points: s.curve.points.map((p, i) => (i === 1 ? [p[0] + 0.1, p[1] + 0.2] : p)) } }),
              {
                coalesce: 'test-drag',
              },
            );
            lab.flush();
          }
          lab.store.endGesture();
        });
        await page.locator('#spline-lab [data-testid="overlay-compare"]').selectOption({ index: 1 });
        await flushApp(page);
        expect((await editorState(page)).view.overlays.compare).not.toBeNull();
        await expect.poll(() => page.locator('#spline-lab [data-testid="slope-inspector"]').textContent()).toContain('Slopes at P₁');
        // Undo: the drag, then the preset.
        await page.evaluate(() =>
          (document.getElementById('spline-lab') as unknown as { splineLab: { store: { undo(): void } } }).splineLab.store.undo(),
        );
        expect((await editorState(page)).curve.points).toEqual(applied.curve.points);
        await page.evaluate(() =>
          (document.getElementById('spline-lab') as unknown as { splineLab: { store: { undo(): void } } }).splineLab.store.undo(),
        );
        await flushApp(page);
        expect((await editorState(page)).curve.points).toEqual(before);
      });
    });
  }
});

describe('loading the formulas', () => {
  test('KaTeX is not fetched until the stepper is opened', async () => {
    await withPage({ viewport: VIEWPORT }, async ({ page }) => {
      const requested: string[] = [];
      page.on('request', (request) => requested.push(request.url()));
      await page.waitForFunction(() => (document.getElementById('spline-lab') as { splineLab?: unknown } | null)?.splineLab !== undefined);
      await page.waitForLoadState('networkidle');
      expect((await editorState(page)).view as unknown as { panels: string[] }).not.toMatchObject({
        panels: expect.arrayContaining(['stepper']),
      });
      expect(requested.filter((url) => /katex/i.test(url))).toEqual([]);
      await page.locator(`${STEPPER} .sl-panel__toggle`).click();
      await page.locator(`${STEPPER} .katex`).first().waitFor();
      expect(requested.filter((url) => /katex/i.test(url)).length).toBeGreaterThan(0);
    });
  });

  test('two <spline-lab> elements typeset in their shadow roots and step independently; only fonts reach the page', async () => {
    await withPage({ url: 'test-pages/two-elements.html', viewport: VIEWPORT }, async ({ page }) => {
      type LabElement = HTMLElement & { lab?: { store: { state: { view: { step: { stage: number; index: number } } } } } };
      await page.waitForFunction(() =>
        ['first', 'second'].every((id) => (document.getElementById(id) as LabElement | null)?.lab !== undefined),
      );
      await page.evaluate(() => {
        for (const [id, step] of [
          ['first', '3,2'],
          ['second', '4,1'],
        ]) {
          const element = document.getElementById(id as string) as HTMLElement;
          element.setAttribute('panels', 'stepper');
          element.setAttribute('step', step as string);
        }
      });
      for (const id of ['first', 'second']) await page.locator(`#${id} [data-testid="stepper"] .sl-stepper__step .katex`).first().waitFor();
      await page.locator('#first [data-testid="stepper-next"]').click();
      const steps = async (): Promise<{ stage: number; index: number }[]> =>
        page.evaluate(() =>
          ['first', 'second'].map((id) => (document.getElementById(id) as LabElement).lab?.store.state.view.step ?? { stage: 0, index: 0 }),
        );
      await expect.poll(steps).toEqual([expect.objectContaining({ stage: 3, index: 3 }), expect.objectContaining({ stage: 4, index: 1 })]);
      const styles = await page.evaluate(async () => {
        await document.fonts.ready;
        const math = (document.getElementById('second') as HTMLElement).shadowRoot?.querySelector(
          '[data-testid="stepper"] .katex .mord',
        ) as HTMLElement;
        return {
          family: getComputedStyle(math).fontFamily,
          documentRules: document.adoptedStyleSheets.flatMap((sheet) => [...sheet.cssRules].map((rule) => rule.constructor.name)),
          loaded: [...document.fonts].filter((font) => font.status === 'loaded').map((font) => font.family),
        };
      });
      expect(styles.family).toMatch(/KaTeX/);
      expect(styles.documentRules.length).toBeGreaterThan(0);
      expect(new Set(styles.documentRules)).toEqual(new Set(['CSSFontFaceRule']));
      expect(styles.loaded).toContain('KaTeX_Main');
    });
  });

  test('the production build typesets under the CSP, with KaTeX fonts loaded', async () => {
    const outDir = await builtApp();
    const csp = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
    const site = await startStaticServer({ root: outDir, headers: { 'Content-Security-Policy': csp } });
    try {
      await withPage({ url: `${site.url}#panels=stepper&step=3,2`, viewport: VIEWPORT }, async ({ page }) => {
        await page.locator(`${STEPPER} .katex`).first().waitFor();
        const fonts = await page.evaluate(async () => {
          await document.fonts.ready;
          const element = document.querySelector('[data-testid="stepper"] .katex .mord') as HTMLElement;
          return {
            family: getComputedStyle(element).fontFamily,
            loaded: [...document.fonts]
              .filter((font) => font.family.includes('KaTeX') && font.status === 'loaded')
              .map((font) => font.family),
          };
        });
        expect(fonts.family).toMatch(/KaTeX/);
        expect(fonts.loaded).toContain('KaTeX_Main');
        expect(fonts.loaded).toContain('KaTeX_Math');
      });
    } finally {
      await site.close();
    }
  });
});
