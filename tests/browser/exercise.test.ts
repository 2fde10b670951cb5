/**
 * Exercises in Chromium: a link `#exercise=kind,seed,attempts` opens the exercise; the student
 * answers by keyboard (Enter checks) or mouse; the page grades as the core does (the right answer,
 * a wrong one, each slip the core names, the unreadable answers), counts attempts, shows the hint
 * on request and the worked step when the attempts are used up; nothing on the page or in the URL
 * gives the answer away while the exercise is open; the CLI's answer key grades the same in the
 * page; the Share panel builds the exercise's link and element; results reach the course page as
 * a `spline-lab:result` event (the element) and a message (embed.html). Expected values come from
 * the core in Node (the answer key), never from the page.
 */
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { runExercise } from '../../web/src/cli/exercise';
import { type ExerciseKind, type ExerciseSpec, loadSplineCore, readAnswer, type SplineCore } from '../../web/src/core';
import type { ExerciseResult } from '../../web/src/state/exercise';
import { formatNumber } from '../../web/src/ui/format';
import {
  ARTIFACTS_DIR,
  afterFrames,
  appState,
  appUrl,
  flushApp,
  type PageSession,
  recordedResults,
  recordResults,
  startStaticServer,
  withPage,
} from './harness';

const SECTION = '[data-testid="exercise"]';
const PROMPT = '[data-testid="exercise-prompt"]';
const ANSWER = '[data-testid="exercise-answer"]';
const CHECK = '[data-testid="exercise-check"]';
const FEEDBACK = '[data-testid="exercise-feedback"]';
const ATTEMPTS = '[data-testid="exercise-attempts"]';
const VIEWPORT = { width: 1280, height: 900 };
/** Enough attempts for every slip of an exercise and the unreadable answers. */
const MANY_ATTEMPTS = 20;

/** Seeds of each kind with different methods, parametrizations and targets (see the first test). */
const SEEDS: Readonly<Record<ExerciseKind, readonly number[]>> = {
  coefficient: [1, 7, 12],
  slope: [2, 3, 9],
  'system-row': [4, 5, 11],
  'thomas-step': [2, 6, 13],
};
const KINDS = Object.keys(SEEDS) as ExerciseKind[];

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

/** Opens the exercise of `spec` with `attempts` on index.html (optionally `?locked`), and records the result events. */
function withExercise<T>(spec: ExerciseSpec, attempts: number, body: (session: PageSession) => Promise<T>, locked = false): Promise<T> {
  const url = `${locked ? '?locked' : ''}#exercise=${spec.kind},${spec.seed},${attempts}`;
  return withPage({ url, viewport: VIEWPORT }, async (session) => {
    await session.page.locator(PROMPT).waitFor();
    await recordResults(session.page);
    return body(session);
  });
}

/** Types `texts` into the answer fields and presses Enter in the last one. */
async function answer(page: Page, texts: readonly string[]): Promise<void> {
  const fields = page.locator(ANSWER);
  expect(await fields.count()).toBe(texts.length);
  for (const [i, text] of texts.entries()) await fields.nth(i).fill(text);
  await fields.nth(texts.length - 1).press('Enter');
  await flushApp(page);
}

/** A sentence in the course's notation as the page's text shows it: "m_{i-1}" is m with the subscript i-1. */
function asShown(text: string): string {
  return text.replace(/_(\{([^}]*)\}|(.))/gu, '$2$3');
}

async function feedback(page: Page): Promise<{ text: string; correct: string | null }> {
  const element = page.locator(FEEDBACK);
  return { text: (await element.textContent()) ?? '', correct: await element.getAttribute('data-correct') };
}

function results(page: Page): Promise<ExerciseResult[]> {
  return recordedResults<ExerciseResult>(page);
}

/** The answer's texts in full. */
function rightTexts(spec: ExerciseSpec): string[] {
  return core.exerciseAnswer(spec).map(String);
}

/** A wrong answer that shows no slip the core knows. */
function wrongTexts(spec: ExerciseSpec): string[] {
  const texts = core.exerciseAnswer(spec).map((value) => String(value + 1.234 * (Math.abs(value) + 1)));
  expect(core.gradeExercise(spec, texts).slip).toBeNull();
  return texts;
}

describe('answering an exercise', () => {
  test('the seeds cover every method family and both kinds of slope targets', () => {
    const methods = new Set(KINDS.flatMap((kind) => SEEDS[kind].map((seed) => core.exercise({ kind, seed }).curve.method)));
    expect([...methods].sort()).toEqual(['cardinal', 'clamped', 'finite-difference', 'natural', 'not-a-knot']);
    const slopeTargets = new Set(SEEDS.slope.map((seed) => core.exercise({ kind: 'slope', seed }).target.type));
    expect([...slopeTargets].sort()).toEqual(['knot', 'slope']);
  });

  for (const kind of KINDS) {
    test(`${kind}: right, wrong and every slip, graded as the core grades them, each a result for the course page`, async () => {
      for (const seed of SEEDS[kind]) {
        const spec = { kind, seed };
        await withExercise(spec, MANY_ATTEMPTS, async ({ page }) => {
          const sent: ExerciseResult[] = [];
          const slips = core.exerciseSlips(spec);
          const wrong = wrongTexts(spec);
          await answer(page, wrong);
          expect(await feedback(page)).toEqual({ text: asShown(core.gradeExercise(spec, wrong).message), correct: 'false' });
          sent.push({ exercise: kind, seed, correct: false, attempts: 1, answer: wrong.map(Number), diagnosis: null });
          for (const slip of slips) {
            const texts = slip.values.map(String);
            await answer(page, texts);
            const grade = core.gradeExercise(spec, texts);
            expect(grade.slip?.code).toBe(slip.code);
            expect(await feedback(page)).toEqual({ text: asShown(grade.message), correct: 'false' });
            sent.push({ exercise: kind, seed, correct: false, attempts: sent.length + 1, answer: slip.values, diagnosis: slip.code });
          }
          await answer(page, rightTexts(spec));
          expect(await feedback(page)).toEqual({ text: 'Right.', correct: 'true' });
          sent.push({ exercise: kind, seed, correct: true, attempts: sent.length + 1, answer: core.exerciseAnswer(spec), diagnosis: null });
          expect(await results(page)).toEqual(sent);
          // Right: the fields take no more answers, and the panels are back.
          expect(await page.locator(CHECK).isDisabled()).toBe(true);
          expect(await page.locator('[data-testid="coefficients"]').isVisible()).toBe(true);
        });
      }
    });
  }

  test("an unreadable answer gets the core's sentence and is no attempt (and no result)", async () => {
    const spec = { kind: 'coefficient' as ExerciseKind, seed: 7 };
    await withExercise(spec, 2, async ({ page }) => {
      for (const text of ['', '   ', '1,5,2', '1e400', 'two', '0x10']) {
        await answer(page, [text]);
        const expected = readAnswer([text], 1);
        expect(typeof expected).toBe('string');
        expect(await feedback(page)).toEqual({ text: asShown(String(expected)), correct: null });
        expect(await page.locator(ATTEMPTS).textContent()).toBe('2 attempts.');
      }
      expect(await results(page)).toEqual([]);
      // A decimal comma in a field is read as a number (the core's rule): it is an attempt.
      await answer(page, ['1,5']);
      expect((await feedback(page)).correct).not.toBeNull();
      expect(await page.locator(ATTEMPTS).textContent()).toBe('Attempt 1 of 2.');
    });
  });

  test('a row has one field per number, named by the row; the hint comes on request', async () => {
    const spec = { kind: 'system-row' as ExerciseKind, seed: 5 };
    const { target } = core.exercise(spec);
    if (target.type !== 'system-row') throw new Error('expected a row');
    await withExercise(spec, 3, async ({ page }) => {
      const labels = await page.locator('.sl-exercise__field').allTextContents();
      expect(labels).toEqual(['lower', 'diagonal', 'upper', 'd'].map((name) => `${name}${target.row}`));
      const hintButton = page.locator('[data-testid="exercise-hint-button"]');
      expect(await hintButton.isVisible()).toBe(false);
      const wrong = wrongTexts(spec);
      await answer(page, wrong);
      expect(await hintButton.isVisible()).toBe(true);
      await hintButton.click();
      await flushApp(page);
      expect(await page.locator('[data-testid="exercise-hint"]').textContent()).toBe(
        asShown(`Hint: ${core.gradeExercise(spec, wrong).hint}`),
      );
      expect(await hintButton.isVisible()).toBe(false);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-hint.png') });
    });
  });

  test('by keyboard alone: Tab reaches the field, Enter checks; by mouse: the button checks', async () => {
    const spec = { kind: 'slope' as ExerciseKind, seed: 3 };
    await withExercise(spec, 3, async ({ page }) => {
      let focused = '';
      for (let presses = 0; presses < 60 && focused !== 'exercise-answer'; presses += 1) {
        await page.keyboard.press('Tab');
        focused = await page.evaluate(() => (document.activeElement as HTMLElement | null)?.dataset.testid ?? '');
      }
      expect(focused).toBe('exercise-answer');
      await page.keyboard.type(wrongTexts(spec)[0] ?? '');
      await page.keyboard.press('Enter');
      await flushApp(page);
      expect((await feedback(page)).correct).toBe('false');
      // The focus stays in the field, for the next try.
      expect(await page.evaluate(() => (document.activeElement as HTMLElement | null)?.dataset.testid)).toBe('exercise-answer');
      await page.locator(ANSWER).fill(rightTexts(spec)[0] ?? '');
      await page.locator(CHECK).click();
      await flushApp(page);
      expect(await feedback(page)).toEqual({ text: 'Right.', correct: 'true' });
    });
  });

  test("with the attempts used up, the exercise closes on the worked step in the stepper, with the student's answer", async () => {
    const spec = { kind: 'thomas-step' as ExerciseKind, seed: 6 };
    await withExercise(spec, 2, async ({ page }) => {
      const wrong = wrongTexts(spec);
      await answer(page, wrong);
      await answer(page, wrong);
      expect(await page.locator(ATTEMPTS).textContent()).toMatch(/^No attempts left \(2 used\)/);
      expect(await page.locator('.sl-exercise__closing').textContent()).toBe(`You answered ${formatNumber(Number(wrong[0]), 6)}.`);
      expect(await page.locator(CHECK).isDisabled()).toBe(true);
      const stepper = page.locator('[data-testid="stepper"]');
      expect(await stepper.isVisible()).toBe(true);
      // The stepper was scrolled into view (in the frame after the panels above it rendered), in the
      // side column that scrolls on its own and on the screen.
      await afterFrames(page);
      const inView = await stepper.evaluate((section) => {
        const box = section.getBoundingClientRect();
        const column = (section.closest('[data-region="side"]') as HTMLElement).getBoundingClientRect();
        return box.top >= column.top - 1 && box.top < column.bottom && box.top >= 0 && box.top < window.innerHeight;
      });
      expect(inView, 'the worked step is scrolled into view').toBe(true);
      const [value] = core.exerciseAnswer(spec);
      // The stepper renders once it comes near the viewport.
      await expect.poll(() => stepper.textContent()).toContain(formatNumber(value ?? Number.NaN));
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-worked-step.png'), fullPage: true });
    });
  });
});

describe('nothing gives the answer away while the exercise is open', () => {
  /** The renderings of `value` a panel or the exercise view would show, and which occur in `text` as a number of their own. */
  function renderingsIn(text: string, value: number): string[] {
    const renderings = new Set([formatNumber(value), formatNumber(value, 6), String(value)]);
    return [...renderings].filter((rendering) => new RegExp(`(?<![\\d.])${rendering.replace(/[.+-]/g, '\\$&')}(?![\\d])`).test(text));
  }

  /** The significant digits of a rendering ("-0.0525" has 3). */
  function significantDigits(rendering: string): number {
    return (
      rendering
        .split('e')[0]
        ?.replace(/[^0-9]/g, '')
        .replace(/^0+/, '').length ?? 0
    );
  }

  /** The given numbers (points, knots, slopes, system values) as the view shows them: the student may see these. */
  function givenRenderings(spec: ExerciseSpec): Set<string> {
    const exercise = core.exercise(spec);
    const numbers = [
      ...exercise.curve.points.flat(),
      ...exercise.givens.map((given) => given.value),
      ...(exercise.curve.endSlopes ?? []).flat(),
    ];
    return new Set(numbers.flatMap((value) => [formatNumber(value), formatNumber(value, 6)]));
  }

  for (const kind of KINDS) {
    test(`${kind}: the page's HTML, its text and its URL hold no rendering of the answer`, async () => {
      let checked = 0;
      for (const seed of SEEDS[kind]) {
        const spec = { kind, seed };
        // An answer that is itself a given (a0 = x_i), 0 blurred by rounding, or a one-digit number (0.5, 3: in every
        // slider and axis) tells nothing.
        const givens = givenRenderings(spec);
        const answers = core
          .exerciseAnswer(spec)
          .filter((value) => Math.abs(value) > 1e-9 && !givens.has(formatNumber(value)) && significantDigits(formatNumber(value)) >= 2);
        await withExercise(spec, 1, async ({ page }) => {
          await flushApp(page);
          // Open every disclosure and ask for every panel: an open exercise still withholds them.
          await page.locator('[data-testid="share"] summary').click();
          await page.evaluate(() => {
            const lab = (document.getElementById('spline-lab') as HTMLElement & { splineLab: import('../../web/src/app/mount').SplineLab })
              .splineLab;
            lab.store.update(
              (state) => ({ ...state, view: { ...state.view, panels: ['points', 'coefficients', 'matrix', 'stepper', 'plots'] } }),
              {
                history: false,
              },
            );
            lab.flush();
          });
          const html = await page.content();
          // Its text content: hidden text too.
          const text = (await page.evaluate(() => document.body.textContent)) ?? '';
          for (const value of answers) {
            expect(renderingsIn(html, value), `${kind} ${seed}: ${value} in the HTML`).toEqual([]);
            expect(renderingsIn(text, value), `${kind} ${seed}: ${value} in the text`).toEqual([]);
            expect(renderingsIn(decodeURIComponent(page.url()), value), `${kind} ${seed}: ${value} in the URL`).toEqual([]);
            checked += 1;
          }
          // The frame computed no system: the frame loop does not need what the panels would show.
          const state = await appState(page);
          expect(state.exercise?.progress?.attempts).toBe(0);
          const system = await page.evaluate(
            () =>
              (document.getElementById('spline-lab') as HTMLElement & { splineLab: import('../../web/src/app/mount').SplineLab }).splineLab
                .frame.solution.system,
          );
          expect(system).toBeNull();
          await page.locator(SECTION).screenshot({ path: join(ARTIFACTS_DIR, `exercise-${kind}-${seed}.png`) });
          if (seed === SEEDS[kind][0]) await page.screenshot({ path: join(ARTIFACTS_DIR, `exercise-${kind}-page.png`) });

          // The check can fail: once the exercise closes, the stepper shows the answer at the panels' digits.
          await answer(page, wrongTexts(spec));
          const stepper = page.locator('[data-testid="stepper"]');
          await stepper.scrollIntoViewIfNeeded();
          await expect
            .poll(async () => {
              const shown = (await stepper.textContent()) ?? '';
              return answers.filter((value) => renderingsIn(shown, value).length === 0);
            })
            .toEqual([]);
        });
      }
      expect(checked).toBeGreaterThan(0);
    });
  }
});

describe("the CLI's answer key against the page's grading", () => {
  for (const kind of KINDS) {
    test(`${kind}: each key's link opens its exercise; its answer is right there, and each usual wrong answer names its slip`, async () => {
      let out = '';
      expect(
        await runExercise(['--kind', kind, '--seed', '40', '--count', '2'], core, {
          writeOut: (text) => {
            out += text;
          },
          writeError: () => {},
        }),
      ).toBe(0);
      const { exercises } = JSON.parse(out) as {
        exercises: { spec: ExerciseSpec; link: string; answer: number[]; usual_wrong_answers: { slip: string; values: number[] }[] }[];
      };
      for (const printed of exercises) {
        const link = printed.link.replace(
          `exercise=${kind},${printed.spec.seed}`,
          `exercise=${kind},${printed.spec.seed},${MANY_ATTEMPTS}`,
        );
        await withPage({ url: link, viewport: VIEWPORT }, async ({ page }) => {
          await page.locator(PROMPT).waitFor();
          for (const wrong of printed.usual_wrong_answers) {
            await answer(page, wrong.values.map(String));
            const state = await appState(page);
            expect(state.exercise?.progress?.grade?.slip?.code, `${kind} ${printed.spec.seed}`).toBe(wrong.slip);
            expect((await feedback(page)).correct).toBe('false');
          }
          await answer(page, printed.answer.map(String));
          expect((await feedback(page)).correct).toBe('true');
        });
      }
    });
  }
});

describe('the instructor', () => {
  test('the Share panel builds an exercise: its link opens it (locked), its element snippet names it', async () => {
    await withPage({ viewport: VIEWPORT }, async ({ page }) => {
      // No exercise asked: no exercise section.
      await page.locator('[data-testid="spline-canvas"]').waitFor();
      expect(await page.locator(SECTION).isVisible()).toBe(false);
      await page.locator('[data-testid="share"] summary').click();
      const section = page.locator('[data-testid="share-exercise"]');
      await section.locator('[data-testid="share-exercise-kind"]').selectOption('system-row');
      await section.locator('[data-testid="share-exercise-seed"]').fill('12');
      await section.locator('[data-testid="share-exercise-attempts"]').fill('4');
      await section.locator('[data-testid="share-exercise-locked"]').check();
      const link = await section.locator('[data-testid="share-exercise-link"]').inputValue();
      expect(link).toBe(appUrl('?locked#exercise=system-row,12,4'));
      const snippet = await section.locator('[data-testid="share-exercise-element"]').inputValue();
      expect(snippet).toContain('<spline-lab exercise="system-row,12,4" locked></spline-lab>');
      expect(snippet).toContain(`src="${appUrl('spline-lab.js')}"`);
      const preview = (await section.locator('[data-testid="share-exercise-preview"]').textContent()) ?? '';
      const { target } = core.exercise({ kind: 'system-row', seed: 12 });
      expect(preview).toMatch(
        new RegExp(`^The student is asked: Fill row ${target.type === 'system-row' ? target.row : -1} of the system`),
      );
      // A seed out of range says so and offers no link.
      await section.locator('[data-testid="share-exercise-seed"]').fill('-3');
      expect(await section.locator('[data-testid="share-exercise-preview"]').textContent()).toBe(
        'The seed must be a whole number from 0 to 4294967295.',
      );
      expect(await section.locator('[data-testid="share-exercise-link"]').inputValue()).toBe('');
      await section.locator('[data-testid="share-exercise-seed"]').fill('12');
      await section.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-share-section.png') });
    });
    await withPage({ url: appUrl('?locked#exercise=system-row,12,4'), viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      expect(await page.locator(ATTEMPTS).textContent()).toBe('4 attempts.');
      expect(await page.locator(ANSWER).count()).toBe(4);
      // Locked: the method's controls are hidden.
      expect(await page.getByRole('combobox', { name: 'Method', exact: true }).count()).toBe(0);
      expect(await page.locator('.sl-controls select').first().isVisible()).toBe(false);
    });
  });

  test("the curve stays the core's while the exercise is open: an edit of the points is refused", async () => {
    await withExercise({ kind: 'coefficient', seed: 7 }, 3, async ({ page }) => {
      const before = await appState(page);
      await page.evaluate(() => {
        const lab = (document.getElementById('spline-lab') as HTMLElement & { splineLab: import('../../web/src/app/mount').SplineLab })
          .splineLab;
        lab.store.update((state) => ({ ...state, curve: { ...state.curve, points: [...state.curve.points, [9, 9]] } }));
      });
      const after = await appState(page);
      expect(after.curve.points).toEqual(before.curve.points);
      expect(await page.locator('[data-testid="knot-line"]').isVisible()).toBe(false);
    });
  });
});

describe('results reach the course page', () => {
  test('<spline-lab exercise="…">: a spline-lab:result event from the element, bubbling and composed', async () => {
    await withPage({ url: 'test-pages/exercise-element.html', viewport: VIEWPORT }, async ({ page }) => {
      const element = page.locator('#exercise');
      await element.locator(PROMPT).waitFor();
      const spec = { kind: 'slope' as ExerciseKind, seed: 3 };
      const wrong = wrongTexts(spec);
      await element.locator(ANSWER).fill(wrong[0] ?? '');
      await element.locator(ANSWER).press('Enter');
      await element.locator(ANSWER).fill(rightTexts(spec)[0] ?? '');
      await element.locator(CHECK).click();
      await expect.poll(() => page.evaluate(() => (window as unknown as { results: unknown[] }).results.length)).toBe(2);
      const recorded = await page.evaluate(() => (window as unknown as { results: unknown[] }).results);
      expect(recorded).toEqual([
        {
          target: 'exercise',
          bubbles: true,
          composed: true,
          detail: { exercise: 'slope', seed: 3, correct: false, attempts: 1, answer: wrong.map(Number), diagnosis: null },
        },
        {
          target: 'exercise',
          bubbles: true,
          composed: true,
          detail: { exercise: 'slope', seed: 3, correct: true, attempts: 2, answer: core.exerciseAnswer(spec), diagnosis: null },
        },
      ]);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'exercise-element.png') });
      // A new exercise attribute starts that exercise, on its own curve, from its first attempt.
      await page.evaluate(() => document.getElementById('exercise')?.setAttribute('exercise', 'thomas-step,6,3'));
      await expect.poll(() => element.locator(ATTEMPTS).textContent()).toBe('3 attempts.');
      expect(await element.locator('.sl-exercise__title').textContent()).toBe('Exercise: A step of the Thomas algorithm');
      const state = await page.evaluate(
        () => (document.getElementById('exercise') as HTMLElement & { lab: { store: { state: unknown } } }).lab.store.state,
      );
      expect((state as { curve: { points: unknown } }).curve.points).toEqual(core.exercise({ kind: 'thomas-step', seed: 6 }).curve.points);
    });
  });

  describe('embed.html', () => {
    let hostDir: string;
    let host: { url: string; close(): Promise<void> };

    beforeAll(async () => {
      hostDir = await mkdtemp(join(tmpdir(), 'spline-lab-exercise-host-'));
      await writeFile(
        join(hostDir, 'host.html'),
        `<!doctype html><title>Host</title><script>window.messages = []; addEventListener('message', (event) => { if (event.data?.type === 'spline-lab:result') messages.push({ origin: event.origin, data: event.data }); }); const frame = document.createElement('iframe'); frame.id = 'frame'; frame.width = 1200; frame.height = 800; frame.src = new URLSearchParams(location.search).get('src'); document.addEventListener('DOMContentLoaded', () => document.body.append(frame));</script>`,
      );
      host = await startStaticServer({ root: hostDir });
    });

    afterAll(async () => {
      await host?.close();
      if (hostDir !== undefined) await rm(hostDir, { recursive: true, force: true });
    });

    test('posts each result to the parent, at the origin of its referrer only', async () => {
      const spec = { kind: 'coefficient' as ExerciseKind, seed: 1 };
      const src = appUrl(`embed.html?locked#exercise=coefficient,1,3`);
      await withPage({ url: `${host.url}host.html?src=${encodeURIComponent(src)}`, viewport: VIEWPORT }, async ({ page }) => {
        const frame = page.frameLocator('#frame');
        await frame.locator(PROMPT).waitFor();
        const [slip] = core.exerciseSlips(spec);
        if (slip === undefined) throw new Error('expected a slip');
        await frame.locator(ANSWER).fill(String(slip.values[0]));
        await frame.locator(ANSWER).press('Enter');
        await expect.poll(() => page.evaluate(() => (window as unknown as { messages: unknown[] }).messages.length)).toBe(1);
        const messages = await page.evaluate(() => (window as unknown as { messages: unknown[] }).messages);
        expect(messages).toEqual([
          {
            origin: new URL(appUrl()).origin,
            data: {
              type: 'spline-lab:result',
              exercise: 'coefficient',
              seed: 1,
              correct: false,
              attempts: 1,
              answer: slip.values,
              diagnosis: slip.code,
            },
          },
        ]);
      });
    });
  });
});
