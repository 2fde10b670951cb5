/**
 * The slips of docs/SLIPS.md in Chromium, typed as a student makes them: for every kind and at
 * least the slips issue 23 lists, the test computes the slip's value itself (from the exercise's
 * points, settings and givens, with the slip's own formula: never the core's list of slips), types
 * it, and finds the slip's code on the feedback element (`data-slip`) and in the result event's
 * `diagnosis`. "Which one made this curve": a pick whose curve is the drawn one is right whatever
 * its name, and a wrong pick is named by the rule of docs/SLIPS.md. "Make it so": an edit the goal
 * does not allow is refused with a sentence where it was made.
 */
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import {
  type Axis,
  type Exercise,
  type ExerciseSpec,
  type Given,
  type GivenQuantity,
  loadSplineCore,
  type SplineCore,
  type WhichCurveExercise,
} from '../../web/src/core';
import { english } from '../../web/src/messages';
import type { ExerciseResult } from '../../web/src/state/exercise';
import { formatNumber } from '../../web/src/ui/format';
import { ARTIFACTS_DIR, appState, flushApp, type PageSession, pageXY, recordedResults, recordResults, withPage } from './harness';

const PROMPT = '[data-testid="exercise-prompt"]';
const ANSWER = '[data-testid="exercise-answer"]';
const CHOICE = '[data-testid="exercise-choice"]';
const CHECK = '[data-testid="exercise-check"]';
const FEEDBACK = '[data-testid="exercise-feedback"]';
const VIEWPORT = { width: 1280, height: 900 };
/** Enough attempts for every slip typed into one exercise. */
const ATTEMPTS = 20;

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** A slip as the student computes it: its code and the number(s) typed. */
interface Typed {
  readonly code: string;
  readonly values: readonly number[];
}

/** The given `quantity` at `index`. */
function given(exercise: Exercise, quantity: GivenQuantity, index: number): number {
  const found = exercise.givens.find((candidate: Given) => candidate.quantity === quantity && candidate.index === index);
  if (found === undefined) throw new Error(`${quantity}_${index} is not given`);
  return found.value;
}

/** Coordinate `axis` of P_index (P_n = P_0). */
function x(exercise: Exercise, axis: Axis, index: number): number {
  const points = exercise.curve.points;
  const point = points[index % points.length] ?? [Number.NaN, Number.NaN];
  return axis === 'x' ? point[0] : point[1];
}

/** The knots as given. */
function knots(exercise: Exercise): number[] {
  return exercise.givens
    .filter((candidate) => candidate.quantity === 'knot')
    .sort((a, b) => a.index - b.index)
    .map((candidate) => candidate.value);
}

/** Coefficient slips: the difference reversed, a2 and a3 swapped, the gaps left out, a sign (docs/SLIPS.md). */
function coefficientSlips(exercise: Exercise): Typed[] {
  const { target } = exercise;
  if (target.type !== 'coefficient') throw new Error('a coefficient');
  const { interval: i, power, axis } = target;
  const h = given(exercise, 'knot', i + 1) - given(exercise, 'knot', i);
  const [m0, m1] = [given(exercise, 'slope', i), given(exercise, 'slope', i + 1)];
  const [x0, x1] = [x(exercise, axis, i), x(exercise, axis, i + 1)];
  const hermite = (gap: number): number[] => [x0, m0 * gap, 3 * (x1 - x0) - 2 * m0 * gap - m1 * gap, 2 * (x0 - x1) + m0 * gap + m1 * gap];
  const a = hermite(h);
  const typed: Typed[] = [];
  if (power >= 2) {
    typed.push({ code: 'swapped-a2-a3', values: [a[5 - power] ?? Number.NaN] });
    const reversed = power === 2 ? 3 * (x0 - x1) - 2 * m0 * h - m1 * h : 2 * (x1 - x0) + m0 * h + m1 * h;
    typed.push({ code: 'difference-reversed', values: [reversed] });
  }
  if (h !== 1 && power >= 1) typed.push({ code: 'knot-gaps-left-out', values: [hermite(1)[power] ?? Number.NaN] });
  typed.push({ code: 'sign-flipped', values: [-(a[power] ?? Number.NaN)] });
  return typed;
}

/** Slope slips at an inner knot: (1 − c) forgotten, the plain and the same-interval averages, the Catmull-Rom weights. */
function slopeSlips(exercise: Exercise): Typed[] {
  const { target, curve } = exercise;
  if (target.type !== 'slope') throw new Error('a slope');
  const u = knots(exercise);
  const i = target.knot;
  const [h0, h1] = [(u[i] ?? 0) - (u[i - 1] ?? 0), (u[i + 1] ?? 0) - (u[i] ?? 0)];
  const v0 = (x(exercise, target.axis, i) - x(exercise, target.axis, i - 1)) / h0;
  const v1 = (x(exercise, target.axis, i + 1) - x(exercise, target.axis, i)) / h1;
  const catmullRom = (h1 * v0 + h0 * v1) / (h0 + h1);
  const sameInterval = (h0 * v0 + h1 * v1) / (h0 + h1);
  if (curve.method === 'cardinal') {
    const keep = 1 - (curve.tension ?? 0);
    return [
      { code: 'tension-factor-left-out', values: [catmullRom] },
      { code: 'plain-average', values: [(keep * (v0 + v1)) / 2] },
      { code: 'same-interval-average', values: [keep * sameInterval] },
      { code: 'sign-flipped', values: [-keep * catmullRom] },
    ];
  }
  return [
    { code: 'same-interval-average', values: [sameInterval] },
    { code: 'opposite-interval-average', values: [catmullRom] },
    { code: 'average-not-divided', values: [v0 + v1] },
  ];
}

/** Knot slips: the chordal sum for a centripetal knot (or the square roots for a chordal one), u_i = i, the last step alone. */
function knotSlips(exercise: Exercise): Typed[] {
  const { target, curve } = exercise;
  if (target.type !== 'knot') throw new Error('a knot');
  const distance = (j: number): number =>
    Math.hypot(x(exercise, 'x', j + 1) - x(exercise, 'x', j), x(exercise, 'y', j + 1) - x(exercise, 'y', j));
  const steps = Array.from({ length: target.index }, (_, j) => distance(j));
  const sum = (power: number): number => steps.reduce((total, step) => total + step ** power, 0);
  const alpha = curve.parametrization === 'centripetal' ? (curve.alpha ?? 0.5) : 1;
  return [
    curve.parametrization === 'centripetal'
      ? { code: 'chordal-for-centripetal', values: [sum(1)] }
      : { code: 'centripetal-for-chordal', values: [sum(0.5)] },
    { code: 'uniform-knots', values: [target.index] },
    { code: 'step-not-summed', values: [(steps[steps.length - 1] ?? 0) ** alpha] },
  ];
}

/** Inner-row slips: h_i and h_{i−1} swapped, the factor 3 left out, lower and upper swapped. */
function rowSlips(exercise: Exercise): Typed[] {
  const { target } = exercise;
  if (target.type !== 'system-row') throw new Error('a row');
  const u = knots(exercise);
  const i = target.row;
  const [h0, h1] = [(u[i] ?? 0) - (u[i - 1] ?? 0), (u[i + 1] ?? 0) - (u[i] ?? 0)];
  const at = (j: number): number => x(exercise, target.axis, j);
  const d = 3 * (h1 / h0) * (at(i) - at(i - 1)) + 3 * (h0 / h1) * (at(i + 1) - at(i));
  const diagonal = 2 * h1 + 2 * h0;
  const swapped = 3 * (h0 / h1) * (at(i) - at(i - 1)) + 3 * (h1 / h0) * (at(i + 1) - at(i));
  return [
    { code: 'gaps-swapped', values: [h0, diagonal, h1, swapped] },
    { code: 'factor-three-left-out', values: [h1, diagonal, h0, d / 3] },
    { code: 'lower-upper-swapped', values: [h0, diagonal, h1, d] },
    { code: 'gaps-swapped-sign-flipped', values: [h0, diagonal, h1, -swapped] },
  ];
}

/** Thomas slips of c′_i or d′_i: the diagonal for the pivot, no division, a plus for a minus. */
function thomasSlips(exercise: Exercise): Typed[] {
  const { target } = exercise;
  if (target.type !== 'thomas-step') throw new Error('a Thomas step');
  const i = target.row;
  const [a, b, c, d] = (['lower', 'diagonal', 'upper', 'rhs'] as const).map((quantity) => given(exercise, quantity, i));
  const [cBefore, dBefore] = [given(exercise, 'upper-prime', i - 1), given(exercise, 'rhs-prime', i - 1)];
  const [lower, diagonal, upper, rhs] = [a ?? 0, b ?? 0, c ?? 0, d ?? 0];
  const pivot = diagonal - lower * cBefore;
  if (target.quantity === 'upper-prime') {
    return [
      { code: 'diagonal-instead-of-pivot', values: [upper / diagonal] },
      { code: 'division-left-out', values: [upper] },
      { code: 'sign-flipped', values: [upper / (diagonal + lower * cBefore)] },
    ];
  }
  return [
    { code: 'diagonal-instead-of-pivot', values: [(rhs - lower * dBefore) / diagonal] },
    { code: 'division-left-out', values: [rhs - lower * dBefore] },
    { code: 'sign-flipped', values: [(rhs + lower * dBefore) / pivot] },
  ];
}

/** The exercises of the links, and one of each other kind of target, with the slips computed here. */
const CASES: readonly { readonly spec: ExerciseSpec; readonly slips: (exercise: Exercise) => Typed[] }[] = [
  { spec: { kind: 'coefficient', seed: 2 }, slips: coefficientSlips },
  { spec: { kind: 'slope', seed: 12 }, slips: slopeSlips },
  { spec: { kind: 'slope', seed: 3 }, slips: knotSlips },
  { spec: { kind: 'system-row', seed: 7 }, slips: rowSlips },
  { spec: { kind: 'thomas-step', seed: 2 }, slips: thomasSlips },
  { spec: { kind: 'thomas-step', seed: 7 }, slips: thomasSlips },
];

/** A number as a student types it: 6 significant digits. */
function typed(value: number): string {
  return String(Number(value.toPrecision(6)));
}

/** Opens the exercise of `hash` (`kind,seed`) with enough attempts and records the result events. */
function withExercise<T>(hash: string, body: (session: PageSession) => Promise<T>): Promise<T> {
  return withPage({ url: `#exercise=${hash},${ATTEMPTS}`, viewport: VIEWPORT }, async (session) => {
    await session.page.locator(PROMPT).waitFor();
    await recordResults(session.page);
    return body(session);
  });
}

/** The slip on the feedback element and in the last result event. */
async function shownSlip(page: Page): Promise<{ slip: string | null; diagnosis: string | null }> {
  const sent = await recordedResults<ExerciseResult>(page);
  return { slip: await page.locator(FEEDBACK).getAttribute('data-slip'), diagnosis: sent[sent.length - 1]?.diagnosis ?? null };
}

describe('each slip typed by a student is named on the page and to the course page', () => {
  for (const { spec, slips } of CASES) {
    test(`${spec.kind} ${spec.seed}`, async () => {
      const exercise = core.exercise(spec);
      const expected = slips(exercise);
      expect(expected.length).toBeGreaterThan(1);
      await withExercise(`${spec.kind},${spec.seed}`, async ({ page }) => {
        for (const { code, values } of expected) {
          const fields = page.locator(ANSWER);
          expect(await fields.count()).toBe(values.length);
          for (const [i, value] of values.entries()) await fields.nth(i).fill(typed(value));
          await fields.nth(values.length - 1).press('Enter');
          await flushApp(page);
          expect(await shownSlip(page), `${code}: ${values.map(typed).join(' ')}`).toEqual({ slip: code, diagnosis: code });
        }
        // A right answer clears the slip.
        const right = core.exerciseAnswer(spec).map(typed);
        const fields = page.locator(ANSWER);
        for (const [i, text] of right.entries()) await fields.nth(i).fill(text);
        await page.locator(CHECK).click();
        await flushApp(page);
        expect(await shownSlip(page)).toEqual({ slip: null, diagnosis: null });
      });
    });
  }
});

/** The confusion docs/SLIPS.md names for a pick of method `picked` when the curve's is `drawn`, on evenly spaced knots or not. */
function methodConfusion(picked: WhichCurveExercise['choices'][number], drawn: WhichCurveExercise['curve'], even: boolean): string {
  const tension = (choice: { method?: string; tension?: number | null }): number | null =>
    choice.method === 'cardinal' ? (choice.tension ?? 0) : null;
  const [mine, theirs] = [tension(picked), tension(drawn)];
  if (mine !== null && theirs !== null) return mine < theirs ? 'tension-too-low' : 'tension-too-high';
  const local = (method: string | undefined): boolean => method === 'finite-difference' || method === 'cardinal';
  if (local(picked.method) !== local(drawn.method)) return 'local-versus-c2';
  const c = mine ?? theirs ?? 0;
  return even ? 'tension-shortens-tangents' : c === 0 ? 'average-versus-catmull-rom' : 'average-versus-cardinal';
}

describe('which one made this curve', () => {
  test('which-curve 3: each wrong pick is named by its confusion, true of these uniform knots', async () => {
    const exercise = core.curveExercise({ kind: 'which-curve', seed: 3 }) as WhichCurveExercise;
    expect(exercise.question).toBe('method');
    expect(exercise.curve.parametrization).toBe('uniform');
    await withExercise('which-curve,3', async ({ page }) => {
      for (const [index, choice] of exercise.choices.entries()) {
        const same =
          choice.method === exercise.curve.method && (choice.tension ?? 0) === (exercise.curve.tension ?? 0) && choice.method !== 'natural';
        if (same || (choice.method === 'natural' && exercise.curve.method === 'natural')) continue;
        const expected = methodConfusion(choice, exercise.curve, true);
        await page.locator(CHOICE).nth(index).check();
        await page.locator(CHECK).click();
        await flushApp(page);
        expect(await shownSlip(page), choice.method).toEqual({ slip: expected, diagnosis: expected });
      }
    });
  });

  test('a pick whose curve is the drawn one is right, whatever its name: finite differences for Catmull-Rom on uniform knots', async () => {
    const seed = Array.from({ length: 400 }, (_, s) => s).find((candidate) => {
      const exercise = core.curveExercise({ kind: 'which-curve', seed: candidate }) as WhichCurveExercise;
      const { curve } = exercise;
      return exercise.question === 'method' && curve.parametrization === 'uniform' && curve.method === 'cardinal' && curve.tension === 0;
    });
    if (seed === undefined) throw new Error('no seed draws Catmull-Rom on uniform knots');
    const exercise = core.curveExercise({ kind: 'which-curve', seed }) as WhichCurveExercise;
    const finiteDifferences = exercise.choices.findIndex((choice) => choice.method === 'finite-difference');
    await withExercise(`which-curve,${seed}`, async ({ page }) => {
      await page.locator(CHOICE).nth(finiteDifferences).check();
      await page.locator(CHECK).click();
      await flushApp(page);
      expect(await page.locator(FEEDBACK).getAttribute('data-correct')).toBe('true');
      expect(await shownSlip(page)).toEqual({ slip: null, diagnosis: null });
    });
  });
});

describe('the instructor', () => {
  test('the Share panel lists the slips of the exercise being made, each with its value and code', async () => {
    await withPage({ viewport: VIEWPORT }, async ({ page }) => {
      await page.locator('[data-testid="share"] summary').click();
      const section = page.locator('[data-testid="share-exercise"]');
      await section.locator('[data-testid="share-exercise-kind"]').selectOption('coefficient');
      await section.locator('[data-testid="share-exercise-seed"]').fill('2');
      const list = section.locator('[data-testid="share-exercise-slips"]');
      const exercise = core.exercise({ kind: 'coefficient', seed: 2 });
      const reversed = coefficientSlips(exercise).find((slip) => slip.code === 'difference-reversed');
      const item = list.locator('[data-slip="difference-reversed"]');
      expect(await item.textContent()).toContain(formatNumber(reversed?.values[0] ?? Number.NaN, 6));
      const codes = await list.locator('[data-slip]').evaluateAll((items) => items.map((entry) => (entry as HTMLElement).dataset.slip));
      expect(codes).toEqual(core.exerciseSlips({ kind: 'coefficient', seed: 2 }).map(({ code }) => code));
      await section.locator('[data-testid="share-exercise-kind"]').selectOption('which-curve');
      await section.locator('[data-testid="share-exercise-seed"]').fill('3');
      expect(await list.locator('[data-slip]').evaluateAll((items) => items.map((entry) => (entry as HTMLElement).dataset.slip))).toEqual([
        'tension-shortens-tangents',
        'tension-too-low',
        'local-versus-c2',
      ]);
      await section.locator('[data-testid="share-exercise-kind"]').selectOption('coefficient');
      await section.locator('[data-testid="share-exercise-seed"]').fill('2');
      await section.screenshot({ path: join(ARTIFACTS_DIR, 'share-exercise-slips.png') });
    });
  });
});

describe('make it so: nothing silent', () => {
  test('make-it-so 1 sets the tension: a point typed into or dragged is refused with the sentence, where it was tried', async () => {
    const exercise = core.curveExercise({ kind: 'make-it-so', seed: 1 });
    if (exercise.kind !== 'make-it-so') throw new Error('kind 6');
    expect(exercise.editable).toBe('tension');
    const why = english('exercise.fixedPoints.tension');
    await withExercise('make-it-so,1', async ({ page }) => {
      await flushApp(page);
      const before = await appState(page);
      const points = page.locator('[data-testid="points"]');
      const x1 = points.getByRole('textbox', { name: 'x of P1' });
      expect(await x1.evaluate((input) => (input as HTMLInputElement).readOnly)).toBe(true);
      expect(await points.locator('[data-testid="points-fixed"]').textContent()).toBe(why);
      // Its description says why, and a key that would change it says so there.
      const describedBy = (await x1.getAttribute('aria-describedby')) ?? '';
      expect(await page.locator(`[id="${describedBy}"]`).textContent()).toBe(why);
      await x1.focus();
      await page.keyboard.type('3');
      await flushApp(page);
      expect(await x1.inputValue()).toBe(formatNumber(before.curve.points[1]?.[0] ?? Number.NaN));
      expect(await x1.getAttribute('aria-invalid')).toBe('true');
      expect(await page.locator(`[id="${(await x1.getAttribute('aria-describedby')) ?? ''}"]`).textContent()).toBe(why);
      // A drag on the canvas: the point stays, and the canvas says why.
      const point = before.curve.points[1] ?? [0, 0];
      const [startX, startY] = await pageXY(page, point[0], point[1]);
      await page.mouse.move(startX, startY);
      await page.mouse.down();
      await page.mouse.move(startX + 60, startY + 40, { steps: 6 });
      await page.mouse.up();
      await flushApp(page);
      expect(await page.locator('[data-testid="canvas-refusal"]').textContent()).toBe(why);
      expect(await page.locator('[data-testid="canvas-refusal"]').isVisible()).toBe(true);
      expect((await appState(page)).curve.points).toEqual(before.curve.points);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'make-it-so-points-fixed.png') });
    });
  });
});

describe('make it so, the points to move: nothing silent', () => {
  test('a point added or deleted on the canvas is refused with the sentence, where it was tried; a move is made and clears it', async () => {
    const seed = Array.from({ length: 100 }, (_, s) => s).find((candidate) => {
      const drawn = core.curveExercise({ kind: 'make-it-so', seed: candidate });
      return drawn.kind === 'make-it-so' && drawn.editable === 'points';
    });
    if (seed === undefined) throw new Error('no make-it-so seed asks for the points');
    const why = english('exercise.fixedPointCount');
    await withExercise(`make-it-so,${seed}`, async ({ page }) => {
      await flushApp(page);
      const before = await appState(page);
      const refusal = page.locator('[data-testid="canvas-refusal"]');
      expect(await refusal.isVisible()).toBe(false);
      // A double click away from the points would add one: refused, said on the canvas.
      const box = await page.locator('[data-testid="spline-canvas"]').boundingBox();
      if (box === null) throw new Error('the canvas has no box');
      const onScreen = await Promise.all(before.curve.points.map((point) => pageXY(page, point[0], point[1])));
      const candidates = [0.3, 0.5, 0.7].flatMap((fx) =>
        [0.15, 0.5, 0.85].map((fy) => [box.x + fx * box.width, box.y + fy * box.height] as const),
      );
      const away = candidates.find(([cx, cy]) => onScreen.every(([sx, sy]) => Math.hypot(cx - sx, cy - sy) > 40));
      if (away === undefined) throw new Error('no spot on the canvas away from the points');
      await page.mouse.dblclick(...away);
      await flushApp(page);
      expect(await refusal.textContent()).toBe(why);
      expect(await refusal.isVisible()).toBe(true);
      expect((await appState(page)).curve.points).toEqual(before.curve.points);
      // Delete on a selected point: the same.
      const point = before.curve.points[1] ?? [0, 0];
      const [px, py] = await pageXY(page, point[0], point[1]);
      await page.mouse.click(px, py);
      await flushApp(page);
      expect((await appState(page)).view.selectedPoint).toBe(1);
      await page.keyboard.press('Delete');
      await flushApp(page);
      expect(await refusal.isVisible()).toBe(true);
      expect((await appState(page)).curve.points).toEqual(before.curve.points);
      // A move is what the goal asks: it is made, and the sentence goes.
      await page.mouse.move(px, py);
      await page.mouse.down();
      await page.mouse.move(px + 30, py - 20, { steps: 5 });
      await page.mouse.up();
      await flushApp(page);
      expect((await appState(page)).curve.points[1]).not.toEqual(point);
      expect(await refusal.isVisible()).toBe(false);
    });
  });
});

describe('the notation of the panel', () => {
  test("a row's numbers are named as its fields read (diagonal₁, not diagonal_i), and the system is A x′ = d", async () => {
    await withExercise('system-row,7', async ({ page }) => {
      expect(await page.locator(PROMPT).textContent()).toContain('A x′ = d');
      expect(await page.locator(PROMPT).textContent()).not.toContain('A m = d');
      const fields = page.locator(ANSWER);
      for (const [i, text] of ['1.5', '8', '3', '-22'].entries()) await fields.nth(i).fill(text);
      await fields.nth(3).press('Enter');
      await flushApp(page);
      expect(await page.locator(FEEDBACK).textContent()).toBe('Not right yet: diagonal1, upper1 and d1 are off.');
      expect(await page.locator(`${FEEDBACK} sub`).allTextContents()).toEqual(['1', '1', '1']);
    });
  });
});

describe('in French', () => {
  test("a row's numbers are named as its fields read, the slip is the same code, and the stepper's readouts have the decimal comma", async () => {
    await withPage({ url: `#exercise=system-row,7,${ATTEMPTS}&lang=fr`, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      await recordResults(page);
      expect(await page.locator(PROMPT).textContent()).toContain('A x′ = d');
      const fields = page.locator(ANSWER);
      for (const [i, text] of ['1,5', '8', '3', '-22'].entries()) await fields.nth(i).fill(text);
      await fields.nth(3).press('Enter');
      await flushApp(page);
      expect(await page.locator(FEEDBACK).textContent()).toBe('Pas encore juste\u00a0: diagonale1, supérieur1 et d1 sont faux.');
      const exercise = core.exercise({ kind: 'system-row', seed: 7 });
      const [swapped] = rowSlips(exercise);
      for (const [i, value] of (swapped?.values ?? []).entries()) await fields.nth(i).fill(typed(value).replace('.', ','));
      await fields.nth(3).press('Enter');
      await flushApp(page);
      expect(await shownSlip(page)).toEqual({ slip: 'gaps-swapped', diagnosis: 'gaps-swapped' });
      expect(await page.locator(FEEDBACK).textContent()).toMatch(/^hi et hi-1 sont intervertis/);
    });
    await withPage({ url: '#panels=stepper&step=3,2&lang=fr', viewport: VIEWPORT }, async ({ page }) => {
      const values = page.locator('[data-testid="stepper-values"]');
      await values.waitFor();
      const text = (await values.textContent()) ?? '';
      expect(text).toMatch(/\d,\d/);
      expect(text).not.toMatch(/\d\.\d/);
    });
  });
});
