/**
 * The B-spline chapter's teaching side in Chromium (issue 27): a de Boor step exercise answered
 * wrong (its slip named, its attempts counted), then closed on the stepper's worked step with the
 * core's numbers; a basis value answered right; and the stepper walking de Boor's algorithm one
 * combination at a time on the B-spline panel's curve, every α and point read from the page and
 * checked against de Boor's recursion computed here, the rational circle's division by W included
 * (and axe finds nothing to fix in the walking stepper).
 * Expected values come from the core in Node (the answer key) or from the definitions, never from
 * the page.
 */
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import { type BSplineExerciseSpec, loadBSplineCore, loadSplineCore, type SplineCore } from '../../web/src/core';
import { bsplineInput } from '../../web/src/state/bspline';
import { expectNoAxeViolations } from './axe';
import { ARTIFACTS_DIR, appState, flushApp, withPage } from './harness';

const VIEWPORT = { width: 1280, height: 900 };
const PROMPT = '[data-testid="exercise-prompt"]';
const ANSWER = '[data-testid="exercise-answer"]';
const FEEDBACK = '[data-testid="exercise-feedback"]';
const STEPPER = '[data-testid="stepper"]';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** Types `texts` into the answer fields and presses Enter in the last one. */
async function answer(page: Page, texts: readonly string[]): Promise<void> {
  const fields = page.locator(ANSWER);
  expect(await fields.count()).toBe(texts.length);
  for (const [i, text] of texts.entries()) await fields.nth(i).fill(text);
  await fields.nth(texts.length - 1).press('Enter');
  await flushApp(page);
}

/** The stepper's shown values: each entry's key and exact numbers. */
async function stepperValues(page: Page): Promise<Map<string, number[]>> {
  await page.locator(`${STEPPER} .sl-stepper__values [data-key]`).first().waitFor();
  const entries = await page.$$eval(`${STEPPER} .sl-stepper__values [data-key]`, (elements) =>
    elements.map((entry) => [(entry as HTMLElement).dataset.key ?? '', (entry as HTMLElement).dataset.values ?? ''] as const),
  );
  return new Map(entries.map(([key, values]) => [key, values.split(' ').map(Number)]));
}

/** The stepper's position, from its section. */
async function stepperPosition(page: Page): Promise<{ stage: number; index: number }> {
  const section = page.locator(STEPPER);
  const [stage, index] = await Promise.all([section.getAttribute('data-stage'), section.getAttribute('data-index')]);
  return { stage: Number(stage), index: Number(index) };
}

function close(actual: number | undefined, expected: number): boolean {
  return actual !== undefined && Math.abs(actual - expected) <= 1e-12 * Math.max(1, Math.abs(expected));
}

describe('the B-spline exercises in a page', () => {
  test('a de Boor step answered wrong names its slip, and closes on the worked step of the stepper', async () => {
    // A seed whose α is not 1/2, so that α measured from the other end is a slip.
    const spec = Array.from({ length: 40 }, (_, seed): BSplineExerciseSpec => ({ kind: 'de-boor-step', seed })).find((candidate) =>
      core.bsplineExerciseSlips(candidate).some((slip) => slip.code === 'alpha-complement'),
    );
    if (spec === undefined) throw new Error('a seed with α ≠ 1/2');
    const right = core.bsplineExerciseAnswer(spec);
    const slip = core.bsplineExerciseSlips(spec).find((candidate) => candidate.code === 'alpha-complement');
    const exercise = core.bsplineExercise(spec);
    await withPage({ url: `#exercise=${spec.kind},${spec.seed},2`, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      expect(await page.locator(PROMPT).textContent()).toContain("de Boor's algorithm");
      // The canvas has the exercise's control points; nothing shows the answer.
      const state = await appState(page);
      expect(state.curve.points).toEqual(exercise.bspline.control);
      expect(await page.locator(`${STEPPER} .sl-stepper__values`).isVisible()).toBe(false);
      await answer(
        page,
        (slip?.values ?? []).map((value) => String(value)),
      );
      const feedback = page.locator(FEEDBACK);
      await expect.poll(() => feedback.getAttribute('data-slip')).toBe('alpha-complement');
      expect(await feedback.getAttribute('data-correct')).toBe('false');
      expect(await feedback.textContent()).toContain('1 - α');
      // A second wrong answer uses the attempts up: the stepper opens at the combination asked.
      await answer(page, ['0', '0', '0']);
      await page.locator(`${STEPPER} .sl-stepper__values [data-key]`).first().waitFor();
      const { target } = exercise;
      if (target.type !== 'de-boor-step') throw new Error('a de Boor step');
      const values = await stepperValues(page);
      expect(values.get(`bspline.alpha[${target.index}]`)).toEqual([right[0]]);
      expect(values.get(`bspline.point[${target.index}]`)).toEqual([right[1], right[2]]);
      await page.locator('[data-testid="spline-canvas"]').screenshot({ path: `${ARTIFACTS_DIR}bspline-worked-step.png` });
    });
  });

  test('a basis value answered right, to four digits', async () => {
    const spec: BSplineExerciseSpec = { kind: 'basis-value', seed: 4 };
    const [value = Number.NaN] = core.bsplineExerciseAnswer(spec);
    await withPage({ url: `#exercise=${spec.kind},${spec.seed},3`, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      expect(await page.locator(PROMPT).textContent()).toContain('Cox–de Boor');
      await answer(page, [value.toPrecision(4)]);
      await expect.poll(() => page.locator(FEEDBACK).getAttribute('data-correct')).toBe('true');
      expect((await appState(page)).exercise?.progress).toMatchObject({ correct: true, attempts: 1 });
    });
  });
});

describe('the instructor and the French page', () => {
  test('the Share panel previews a B-spline exercise and lists its slips; the French page asks it in French', async () => {
    const spec: BSplineExerciseSpec = { kind: 'weight-effect', seed: 6 };
    await withPage({ viewport: VIEWPORT }, async ({ page }) => {
      await page.locator('[data-testid="share"] summary').click();
      const section = page.locator('[data-testid="share-exercise"]');
      await section.locator('[data-testid="share-exercise-kind"]').selectOption(spec.kind);
      await section.locator('[data-testid="share-exercise-seed"]').fill(String(spec.seed));
      const list = section.locator('[data-testid="share-exercise-slips"]');
      await expect
        .poll(() => list.locator('[data-slip]').evaluateAll((items) => items.map((entry) => (entry as HTMLElement).dataset.slip)))
        .toEqual(core.bsplineExerciseSlips(spec).map(({ code }) => code));
      expect(await section.textContent()).toContain('NURBS');
    });
    await withPage({ url: `?lang=fr#exercise=${spec.kind},${spec.seed},2`, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      const prompt = (await page.locator(PROMPT).textContent()) ?? '';
      expect(prompt).toContain('Donnez la coordonnée');
      expect(prompt).not.toMatch(/\{|\}/);
    });
  });
});

/** De Boor's triangle from its definition on `knots` and homogeneous points: level[r][j - (k - p)] = d_j^r. */
function deBoorTriangle(knots: readonly number[], p: number, k: number, u: number, start: readonly (readonly number[])[]): number[][][] {
  const levels = [start.map((point) => [...point])];
  for (let r = 1; r <= p; r += 1) {
    const below = levels[r - 1] ?? [];
    const level = below.map((point) => [...point]);
    for (let j = k - p + r; j <= k; j += 1) {
      const alpha = (u - (knots[j] ?? 0)) / ((knots[j + p + 1 - r] ?? 0) - (knots[j] ?? 0));
      const left = below[j - 1 - (k - p)] ?? [];
      const right = below[j - (k - p)] ?? [];
      level[j - (k - p)] = left.map((value, c) => (1 - alpha) * value + alpha * (right[c] ?? 0));
    }
    levels.push(level);
  }
  return levels;
}

/** Walks stage 3 from its first step to its last, checking each combination against the triangle. */
async function walkDeBoor(page: Page): Promise<Map<string, number[]>> {
  const bsplines = await loadBSplineCore();
  const state = await appState(page);
  const curve = bsplines.curve(bsplineInput(state.curve));
  const p = curve.degree;
  const [start, end] = curve.domain;
  const u = state.view.bsplineAt >= 1 ? end : start + (end - start) * state.view.bsplineAt;
  await page.locator(`${STEPPER} .sl-stepper__stage[data-stage="3"]`).click();
  await expect.poll(() => stepperPosition(page)).toEqual({ stage: 3, index: 0 });
  const [k = -1] = (await stepperValues(page)).get('bspline.span') ?? [];
  expect(curve.knots[k]).toBeLessThanOrEqual(u);
  const homogeneous = curve.control.slice(k - p, k + 1).map(([x, y], r) => {
    const w = curve.weights[k - p + r] ?? 1;
    return [w * x, w * y, w];
  });
  const triangle = deBoorTriangle(curve.knots, p, k, u, homogeneous);
  let combinations = 0;
  for (let r = 1; r <= p; r += 1) {
    for (let j = k - p + r; j <= k; j += 1) {
      await page.locator(`${STEPPER} [data-testid="stepper-next"]`).click();
      await expect.poll(async () => (await stepperValues(page)).has(`bspline.alpha[${j}]`)).toBe(true);
      const values = await stepperValues(page);
      const alpha = (u - (curve.knots[j] ?? 0)) / ((curve.knots[j + p + 1 - r] ?? 0) - (curve.knots[j] ?? 0));
      expect(close(values.get(`bspline.alpha[${j}]`)?.[0], alpha)).toBe(true);
      const made = triangle[r]?.[j - (k - p)] ?? [];
      const point = values.get(`bspline.point[${j}]`) ?? [];
      expect(close(point[0], made[0] ?? Number.NaN) && close(point[1], made[1] ?? Number.NaN)).toBe(true);
      combinations += 1;
    }
  }
  expect(combinations).toBe((p * (p + 1)) / 2);
  await page.locator(`${STEPPER} [data-testid="stepper-next"]`).click();
  await expect.poll(async () => (await stepperValues(page)).has('bspline.value')).toBe(true);
  const result = await stepperValues(page);
  const last = triangle[p]?.[p] ?? [];
  const value = result.get('bspline.value') ?? [];
  expect(close(value[0], (last[0] ?? 0) / (last[2] ?? 1)) && close(value[1], (last[1] ?? 0) / (last[2] ?? 1))).toBe(true);
  const [expected] = curve.points([u]);
  expect(close(value[0], expected?.value[0] ?? Number.NaN) && close(value[1], expected?.value[1] ?? Number.NaN)).toBe(true);
  return result;
}

describe("the stepper walks de Boor's algorithm on the B-spline panel's curve", () => {
  test('one combination at a time, with the numbers of the definitions; for the circle, the division by W', async () => {
    await withPage({ url: '#v=1&panels=bspline,stepper', viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(STEPPER).scrollIntoViewIfNeeded();
      await page.locator('[data-testid="stepper-bspline-note"]').waitFor();
      expect(await page.locator(`${STEPPER} .sl-stepper__stage[data-stage="3"]`).textContent()).toContain("De Boor's algorithm");
      const cubic = await walkDeBoor(page);
      expect(cubic.has('bspline.weightValue')).toBe(false);
      await expectNoAxeViolations(page, "the stepper walking de Boor's algorithm", STEPPER);
      await page.locator('[data-testid="spline-canvas"]').screenshot({ path: `${ARTIFACTS_DIR}bspline-stepper.png` });
      // The circle: a rational quadratic; the last step divides (X, Y) by W and lands at radius 1.
      await page.locator('[data-testid="bspline-circle"]').click();
      await expect.poll(async () => (await appState(page)).curve.points.length).toBe(9);
      const circle = await walkDeBoor(page);
      const [x = Number.NaN, y = Number.NaN] = circle.get('bspline.value') ?? [];
      const [hx = Number.NaN, hy = Number.NaN] = circle.get('bspline.homogeneousValue') ?? [];
      const [w = Number.NaN] = circle.get('bspline.weightValue') ?? [];
      expect(close(x, hx / w) && close(y, hy / w)).toBe(true);
      expect(Math.abs(Math.hypot(x, y) - 1)).toBeLessThan(1e-12);
      expect(await page.locator(`${STEPPER} .sl-stepper__step`).textContent()).toContain('by its weight W');
    });
  });
});
