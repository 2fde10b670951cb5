/**
 * Exercise kinds 5 and 6 in Chromium: a link `#exercise=which-curve,seed,attempts` or
 * `#exercise=make-it-so,seed,attempts` opens the exercise; the student answers by keyboard alone
 * (the choices, the tension slider) or by mouse (dragging a point); the core grades it and names
 * the confusion or says how far off the curve is; the result events carry what the course page
 * records; nothing on the page names the settings of "which one made this curve" while it is open;
 * axe finds nothing wrong with either open. Screenshots of each kind go to tests/artifacts/.
 */
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import { loadSplineCore, type MakeItSoExercise, type SplineCore, type WhichCurveExercise } from '../../web/src/core';
import { english } from '../../web/src/messages';
import type { ExerciseResult } from '../../web/src/state/exercise';
import { choiceWords } from '../../web/src/ui/exercise-prompt';
import { KNOTS_NAMES, SPLINE_NAMES } from '../../web/src/ui/names';
import { expectNoAxeViolations } from './axe';
import { ARTIFACTS_DIR, appState, appUrl, flushApp, type PageSession, pageXY, recordedResults, recordResults, withPage } from './harness';

const SECTION = '[data-testid="exercise"]';
const PROMPT = '[data-testid="exercise-prompt"]';
const CHOICE = '[data-testid="exercise-choice"]';
const CHECK = '[data-testid="exercise-check"]';
const FEEDBACK = '[data-testid="exercise-feedback"]';
const VIEWPORT = { width: 1280, height: 900 };

/** Seeds of kind 5 by question, and of kind 6 by goal (see `npm run exercise -- --kind … --count 16`). */
const WHICH = { endCondition: 5, method: 3, knots: 0, tension: 1 } as const;
const GOAL = { passThrough: 3, tangent: 5, noOvershoot: 2, secondDerivative: 0 } as const;

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

function which(seed: number): WhichCurveExercise {
  const exercise = core.curveExercise({ kind: 'which-curve', seed });
  if (exercise.kind !== 'which-curve') throw new Error('kind 5');
  return exercise;
}

function makeItSo(seed: number): MakeItSoExercise {
  const exercise = core.curveExercise({ kind: 'make-it-so', seed });
  if (exercise.kind !== 'make-it-so') throw new Error('kind 6');
  return exercise;
}

/** Opens `#exercise=kind,seed,attempts` and records the result events. */
function withExercise<T>(hash: string, body: (session: PageSession) => Promise<T>): Promise<T> {
  return withPage({ url: `#exercise=${hash}`, viewport: VIEWPORT }, async (session) => {
    await session.page.locator(PROMPT).waitFor();
    await recordResults(session.page);
    return body(session);
  });
}

function results(page: Page): Promise<ExerciseResult[]> {
  return recordedResults<ExerciseResult>(page);
}

async function feedback(page: Page): Promise<{ text: string; correct: string | null }> {
  const element = page.locator(FEEDBACK);
  return { text: (await element.textContent()) ?? '', correct: await element.getAttribute('data-correct') };
}

/** A sentence in the course's notation as the page shows it: "P_{2}" is P with the subscript 2. */
function asShown(text: string): string {
  return text.replace(/_(\{([^}]*)\}|(.))/gu, '$2$3');
}

/** Presses Tab until the focused element is the first of `testId`; fails after many presses. */
async function tabTo(page: Page, testId: string): Promise<void> {
  for (let presses = 0; presses < 80; presses += 1) {
    const focused = await page.evaluate(() => (document.activeElement as HTMLElement | null)?.dataset.testid);
    if (focused === testId) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached ${testId}`);
}

/** Which radio has the keyboard focus, by its index among the choices. */
function focusedChoice(page: Page): Promise<number> {
  return page.evaluate((selector) => [...document.querySelectorAll(selector)].indexOf(document.activeElement as Element), CHOICE);
}

describe('which one made this curve', () => {
  test('by keyboard alone: a wrong pick names the confusion, the right one closes it; each pick goes to the course page', async () => {
    const seed = WHICH.endCondition;
    const exercise = which(seed);
    const right = core.whichCurveAnswer(seed);
    const wrong = exercise.choices.findIndex((_, i) => !right.includes(i));
    const wrongGrade = core.gradeWhichCurve(seed, wrong);
    await withExercise(`which-curve,${seed},3`, async ({ page }) => {
      await flushApp(page);
      expect(await page.locator(CHOICE).count()).toBe(exercise.choices.length);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-which-curve-page.png') });
      await tabTo(page, 'exercise-choice');
      // Arrow keys move the pick within the group; Enter checks it.
      for (let presses = 0; presses < exercise.choices.length && (await focusedChoice(page)) !== wrong; presses += 1)
        await page.keyboard.press('ArrowDown');
      expect(await focusedChoice(page)).toBe(wrong);
      await page.keyboard.press('Space');
      await page.keyboard.press('Enter');
      await flushApp(page);
      expect(await feedback(page)).toEqual({ text: asShown(wrongGrade.message), correct: 'false' });
      await page.locator(SECTION).screenshot({ path: join(ARTIFACTS_DIR, 'exercise-which-curve-slip.png') });
      const target = right[0] ?? 0;
      for (let presses = 0; presses < exercise.choices.length && (await focusedChoice(page)) !== target; presses += 1)
        await page.keyboard.press('ArrowDown');
      await page.keyboard.press('Enter');
      await flushApp(page);
      expect(await feedback(page)).toEqual({ text: 'Right.', correct: 'true' });
      expect(await results(page)).toEqual([
        { exercise: 'which-curve', seed, correct: false, attempts: 1, answer: [wrong], diagnosis: wrongGrade.slip?.code ?? null },
        { exercise: 'which-curve', seed, correct: true, attempts: 2, answer: [target], diagnosis: null },
      ]);
      // Closed: the view names the setting that made the curve; the controls are back.
      expect(
        await page
          .locator('.sl-controls')
          .getByRole('combobox', { name: english('controls.method'), exact: true })
          .isVisible(),
      ).toBe(true);
      const closing = (await page.locator('.sl-exercise__closing').textContent()) ?? '';
      const made = exercise.choices[target];
      if (made === undefined) throw new Error('a right choice');
      expect(closing).toContain(`The curve was made with: ${choiceWords(english, made, exercise.question)}.`);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-which-curve-done.png'), fullPage: true });
    });
  });

  test('with the attempts used up, the canvas compares the last pick with the curve and the view names both', async () => {
    const seed = WHICH.knots;
    const exercise = which(seed);
    const right = core.whichCurveAnswer(seed);
    const wrong = exercise.choices.findIndex((_, i) => !right.includes(i));
    const picked = exercise.choices[wrong];
    const made = exercise.choices[right[0] ?? 0];
    if (picked === undefined || made === undefined) throw new Error('a wrong and a right choice');
    await withExercise(`which-curve,${seed},1`, async ({ page }) => {
      await page.locator(CHOICE).nth(wrong).check();
      await page.locator(CHECK).click();
      await flushApp(page);
      const state = await appState(page);
      expect(state.view.overlays.compare).toMatchObject({ parametrization: picked.parametrization });
      const closing = (await page.locator('.sl-exercise__closing').textContent()) ?? '';
      expect(closing).toBe(
        `You picked: ${choiceWords(english, picked, exercise.question)}. The curve was made with: ${choiceWords(english, made, exercise.question)}. The canvas shows your pick beside the curve (compare).`,
      );
      expect(await page.locator(CHOICE).nth(0).isDisabled()).toBe(true);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-which-curve-worked.png') });
    });
  });

  // One test per question: each loads the app and runs axe (about 10 s and 3 s at a load of 30),
  // four of them in one test took the whole of its 60 s.
  for (const [question, seed] of Object.entries(WHICH)) {
    test(`while it asks for the ${question}, the page names none of the settings asked, the link holds the exercise alone, and axe passes`, async () => {
      const exercise = which(seed);
      const drawn = exercise.choices[core.whichCurveAnswer(seed)[0] ?? 0];
      if (drawn === undefined) throw new Error('a drawn choice');
      await withExercise(`which-curve,${seed},3`, async ({ page }) => {
        await flushApp(page);
        // The visible text outside the question (the controls, the description, the Share panel but
        // its exercise builder, which previews another exercise for the instructor).
        await page.locator('[data-testid="share"] summary').click();
        const outside = await page.evaluate(
          (selectors) => {
            const parts = selectors.map((selector) => document.querySelector(selector) as HTMLElement);
            for (const part of parts) part.hidden = true;
            // biome-ignore lint/performance/useDomNodeTextContent: the text shown is what is asked, not hidden menus' options
            const text = document.body.innerText;
            for (const part of parts) part.hidden = false;
            return text;
          },
          [SECTION, '[data-testid="share-exercise"]'],
        );
        const names = [
          choiceWords(english, drawn, exercise.question),
          ...Object.values(SPLINE_NAMES).map((key) => english(key)),
          ...Object.values(KNOTS_NAMES).map((key) => english(key)),
          'Catmull-Rom',
        ];
        for (const name of names) expect(outside.toLowerCase(), `seed ${seed}: "${name}" on the page`).not.toContain(name.toLowerCase());
        const controls = page.locator('.sl-controls');
        for (const name of [english('controls.method'), english('controls.end'), english('controls.knots')])
          expect(await controls.getByRole('combobox', { name, exact: true }).isVisible(), name).toBe(false);
        expect(await controls.getByRole('slider', { name: english('controls.tension'), exact: true }).isVisible()).toBe(false);
        await expect
          .poll(() => page.evaluate(() => decodeURIComponent(location.hash)))
          .toMatch(new RegExp(`exercise=which-curve,${seed},3$`));
        expect(await page.evaluate(() => location.hash)).not.toMatch(/method|tension|parametrization|end=/);
        await page.screenshot({ path: join(ARTIFACTS_DIR, `exercise-which-curve-${exercise.question}.png`) });
        await expectNoAxeViolations(page, `which-curve ${seed} open`);
      });
    });
  }
});

describe('make it so', () => {
  test('by keyboard alone: the tension slider until the curve passes through the target; Check says how far off it was', async () => {
    const seed = GOAL.passThrough;
    const exercise = makeItSo(seed);
    const key = core.makeItSoAnswer(seed);
    await withExercise(`make-it-so,${seed},3`, async ({ page }) => {
      await flushApp(page);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-make-it-so-page.png') });
      await expectNoAxeViolations(page, 'make-it-so open');
      await tabTo(page, 'exercise-check');
      await page.keyboard.press('Enter');
      await flushApp(page);
      const start = await feedback(page);
      expect(start.correct).toBe('false');
      expect(start.text).toMatch(/^The curve passes [0-9.]+ from the target \(-?[0-9.]+, -?[0-9.]+\); it must come within 0\.05\.$/);
      const slider = page.getByRole('slider', { name: /tension/i });
      expect(
        await page
          .getByTestId('controls-settings')
          .getByRole('slider', { name: english('controls.tension'), exact: true, includeHidden: true })
          .count(),
      ).toBe(0);
      await slider.focus();
      for (let step = 0; step < Math.round(key.tension * 100); step += 1) await page.keyboard.press('ArrowRight');
      expect((await appState(page)).curve.tension).toBeCloseTo(key.tension, 9);
      await tabTo(page, 'exercise-check');
      await page.keyboard.press('Enter');
      await flushApp(page);
      const done = await feedback(page);
      expect(done.correct).toBe('true');
      expect(done.text).toMatch(/^Done: the curve passes [0-9.e-]+ from the target/);
      // Open, the exercise showed the tension in the toolbar's row; closed, it is back in the Settings menu.
      await flushApp(page);
      expect(
        await page
          .getByTestId('controls-settings')
          .getByRole('slider', { name: english('controls.tension'), exact: true, includeHidden: true })
          .count(),
      ).toBe(1);
      const recorded = await results(page);
      expect(recorded.map(({ correct, attempts }) => [correct, attempts])).toEqual([
        [false, 1],
        [true, 2],
      ]);
      expect(recorded[1]).toEqual({
        exercise: 'make-it-so',
        seed,
        correct: true,
        attempts: 2,
        answer: [expect.closeTo(key.tension, 9)],
        diagnosis: null,
      });
      expect(exercise.goal.type).toBe('pass-through');
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-make-it-so-done.png') });
    });
  });

  test('by mouse: dragging a point until the tangent points along the dashed line; nothing else of the curve can change', async () => {
    const seed = GOAL.tangent;
    const exercise = makeItSo(seed);
    const key = core.makeItSoAnswer(seed);
    const moved = key.points.findIndex(([x, y], i) => x !== exercise.curve.points[i]?.[0] || y !== exercise.curve.points[i]?.[1]);
    const [from, to] = [exercise.curve.points[moved], key.points[moved]];
    if (from === undefined || to === undefined) throw new Error('the key moves a point');
    await withExercise(`make-it-so,${seed},3`, async ({ page }) => {
      await flushApp(page);
      // Fit the view to the key's point as well, so that the drag stays on the canvas.
      await page.evaluate(() => document.querySelector<HTMLElement>('[data-testid="spline-canvas"]')?.focus());
      expect(await page.getByRole('slider', { name: /tension/i }).isVisible()).toBe(false);
      // The points can move but not be added or deleted: the points table's buttons say so.
      const points = page.locator('[data-testid="points"]');
      await points.getByRole('row').nth(2).click();
      expect(await points.getByRole('button', { name: /^Add point/ }).isDisabled()).toBe(true);
      expect(await points.getByRole('button', { name: /^Delete/ }).isDisabled()).toBe(true);
      const [startX, startY] = await pageXY(page, from[0], from[1]);
      const [endX, endY] = await pageXY(page, to[0], to[1]);
      await page.mouse.move(startX, startY);
      await page.mouse.down();
      await page.mouse.move(endX, endY, { steps: 12 });
      await page.mouse.up();
      const state = await appState(page);
      expect(state.curve.points[moved]?.[0]).toBeCloseTo(to[0], 1);
      expect(state.curve.points[moved]?.[1]).toBeCloseTo(to[1], 1);
      await page.locator(CHECK).click();
      await flushApp(page);
      const checked = await feedback(page);
      expect(checked.text, checked.text).toMatch(/^Done: the tangent at P\d is [0-9.e-]+° off the direction/);
      expect(checked.correct).toBe('true');
      const [result] = await results(page);
      expect(result).toMatchObject({ exercise: 'make-it-so', seed, correct: true, attempts: 1, diagnosis: null });
      expect(result?.answer).toEqual(state.curve.points.flat());
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-make-it-so-tangent.png') });
    });
  });

  test('a drag, a wrong Check, then Ctrl+Z: the drag is undone and the attempt stays spent', async () => {
    const seed = GOAL.tangent;
    const exercise = makeItSo(seed);
    const key = core.makeItSoAnswer(seed);
    const moved = key.points.findIndex(([x, y], i) => x !== exercise.curve.points[i]?.[0] || y !== exercise.curve.points[i]?.[1]);
    const [from, to] = [exercise.curve.points[moved], key.points[moved]];
    if (from === undefined || to === undefined) throw new Error('the key moves a point');
    await withExercise(`make-it-so,${seed},3`, async ({ page }) => {
      await flushApp(page);
      // Halfway to the key's point: a drag, but not the answer.
      const halfway: [number, number] = [(from[0] + to[0]) / 2, (from[1] + to[1]) / 2];
      await page.mouse.move(...(await pageXY(page, from[0], from[1])));
      await page.mouse.down();
      await page.mouse.move(...(await pageXY(page, ...halfway)), { steps: 8 });
      await page.mouse.up();
      const dragged = await appState(page);
      expect(dragged.curve.points[moved]).not.toEqual(from);
      await page.locator(CHECK).click();
      await flushApp(page);
      expect((await feedback(page)).correct).toBe('false');
      expect((await appState(page)).exercise?.progress?.attempts).toBe(1);

      await page.locator('[data-testid="spline-canvas"]').press('Control+z');
      await flushApp(page);
      const undone = await appState(page);
      expect(undone.curve.points[moved]).toEqual(from);
      expect(undone.exercise?.progress?.attempts).toBe(1);
      expect((await feedback(page)).correct).toBe('false');
      // The next Check is the second attempt, as the course page hears.
      await page.locator(CHECK).click();
      await flushApp(page);
      expect((await results(page)).map(({ attempts }) => attempts)).toEqual([1, 2]);
    });
  });

  test('the other goals are drawn on the canvas and read out in the question', async () => {
    for (const seed of [GOAL.noOvershoot, GOAL.secondDerivative]) {
      const exercise = makeItSo(seed);
      await withExercise(`make-it-so,${seed},3`, async ({ page }) => {
        await flushApp(page);
        const prompt = (await page.locator(PROMPT).textContent()) ?? '';
        expect(prompt).toMatch(exercise.goal.type === 'no-overshoot' ? /does not overshoot/ : /is continuous at P\d/);
        // "Make it so" withholds no panel: the points and coefficients are there to help.
        expect(await page.locator('[data-testid="points"]').isVisible()).toBe(true);
        await page.screenshot({ path: join(ARTIFACTS_DIR, `exercise-make-it-so-${exercise.goal.type}.png`) });
      });
    }
  });
});

describe("the Share panel's Exercise section", () => {
  test('offers kinds 5 and 6 and names a target for the others; a target the curve lacks gets the core sentence', async () => {
    await withPage({ url: '', viewport: VIEWPORT }, async ({ page }) => {
      await page.locator('[data-testid="share"] summary').click();
      const section = page.locator('[data-testid="share-exercise"]');
      const field = (name: string) => section.locator(`[data-testid="share-exercise-${name}"]`);
      await field('kind').selectOption('which-curve');
      expect(await field('target').isDisabled()).toBe(true);
      expect(await field('link').inputValue()).toBe(appUrl('#exercise=which-curve,1,3'));
      expect(await field('preview').textContent()).toMatch(/^The student is asked: This .* Which one\?$/);
      await field('kind').selectOption('system-row');
      await field('seed').fill('12');
      await field('target').fill('2');
      expect(await field('link').inputValue()).toBe(appUrl('#exercise=system-row,12,3,2'));
      expect(await field('preview').textContent()).toContain('Fill row 2 of the system');
      await field('target').fill('9');
      expect(await field('preview').textContent()).toBe(
        'The exercise asks for number 9, but this curve has only 5 of them (counted from 0).',
      );
      expect(await field('link').inputValue()).toBe('');
      await field('target').fill('');
      expect(await field('link').inputValue()).toBe(appUrl('#exercise=system-row,12,3'));
      await section.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-share-target.png') });
    });
  });
});

describe('<spline-lab exercise="make-it-so,…" locked>', () => {
  test('the tension a goal needs stays shown and enabled though the element is locked; the result leaves the element', async () => {
    const seed = GOAL.passThrough;
    const key = core.makeItSoAnswer(seed);
    await withPage({ url: 'test-pages/exercise-element.html', viewport: VIEWPORT }, async ({ page }) => {
      const element = page.locator('#exercise');
      await element.locator(PROMPT).waitFor();
      await page.evaluate((value) => document.getElementById('exercise')?.setAttribute('exercise', value), `make-it-so,${seed},3`);
      await expect.poll(() => element.locator('.sl-exercise__title').textContent()).toBe('Exercise: Make it so');
      const slider = element.getByRole('slider', { name: english('controls.tension'), exact: true });
      expect(await slider.isVisible()).toBe(true);
      expect(await slider.isEnabled()).toBe(true);
      // No field of the exercise before: the curve is the answer.
      expect(await element.locator('[data-testid="exercise-answer"]').count()).toBe(0);
      // Locked: the method menu stays hidden.
      expect(await element.getByRole('combobox', { name: english('controls.method'), exact: true }).isVisible()).toBe(false);
      await slider.focus();
      for (let step = 0; step < Math.round(key.tension * 100); step += 1) await page.keyboard.press('ArrowRight');
      await element.locator(CHECK).click();
      await expect.poll(() => page.evaluate(() => (window as unknown as { results: unknown[] }).results.length)).toBe(1);
      const [recorded] = await page.evaluate(() => (window as unknown as { results: unknown[] }).results);
      expect(recorded).toEqual({
        target: 'exercise',
        bubbles: true,
        composed: true,
        detail: { exercise: 'make-it-so', seed, correct: true, attempts: 1, answer: [expect.closeTo(key.tension, 9)], diagnosis: null },
      });
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-make-it-so-element.png') });
    });
  });
});

describe('in French', () => {
  test('both kinds ask, answer and grade in French, and axe passes', async () => {
    await withPage({ url: `#exercise=which-curve,${WHICH.endCondition},3&lang=fr`, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      expect(await page.locator(PROMPT).textContent()).toBe(
        'Cette spline C² ouverte sur nœuds uniformes a l’une de ces conditions aux bords. Laquelle\u202f?',
      );
      await page.locator(CHECK).click();
      expect(await page.locator(FEEDBACK).textContent()).toBe('Choisissez d’abord l’une des propositions.');
      await expectNoAxeViolations(page, 'which-curve in French');
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-which-curve-fr.png') });
    });
    await withPage({ url: `#exercise=make-it-so,${GOAL.passThrough},3&lang=fr`, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      await page.locator(CHECK).click();
      // The numbers and the pair in French, each ";" after a narrow no-break space.
      expect(await page.locator(FEEDBACK).textContent()).toMatch(
        /^La courbe passe à \d+,\d+ de la cible \(3,37\u202f; -2,46\)\u202f; elle doit en passer à moins de 0,05\.$/,
      );
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-make-it-so-fr.png') });
    });
  });
});
