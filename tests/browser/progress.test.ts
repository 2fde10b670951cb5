/**
 * An exercise's progress in Chromium (web/src/state/progress.ts): the attempts spent are spent
 * after a reload, in a second tab, and in a tab that was already open; the result event counts the
 * attempts spent before the reload; Back from an exercise brings the student's own curve back.
 * The wrong answer is the core's (in Node) off by 1.
 */
import type { BrowserContext, Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import { type ExerciseSpec, loadSplineCore, type SplineCore } from '../../web/src/core';
import { english } from '../../web/src/messages';
import type { ExerciseResult } from '../../web/src/state/exercise';
import { LIBRARY_KEY } from '../../web/src/state/storage';
import { ARTIFACTS_DIR, appState, appUrl, flushApp, recordedResults, recordResults, withPage } from './harness';

const PROMPT = '[data-testid="exercise-prompt"]';
const ANSWER = '[data-testid="exercise-answer"]';
const CHECK = '[data-testid="exercise-check"]';
const ATTEMPTS = '[data-testid="exercise-attempts"]';
const VIEWPORT = { width: 1280, height: 900 };
const SPEC: ExerciseSpec = { kind: 'coefficient', seed: 7 };

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** The link of SPEC with `attempts` allowed. */
function exerciseLink(attempts: number): string {
  return `#exercise=${SPEC.kind},${SPEC.seed},${attempts}`;
}

/** Opens `link` in a new tab of `context`, once its exercise is shown, recording its results. */
async function openTab(context: BrowserContext, link: string): Promise<Page> {
  const page = await context.newPage();
  await page.goto(appUrl(link));
  await page.locator(PROMPT).waitFor();
  await recordResults(page);
  return page;
}

/** Types the core's answer (or one off by 1) and presses Enter. */
async function answer(page: Page, correct: boolean): Promise<void> {
  const [right = 0] = core.exerciseAnswer(SPEC);
  await page.locator(ANSWER).fill(String(correct ? right : right + 1));
  await page.locator(ANSWER).press('Enter');
  await flushApp(page);
}

/** Whether Check is disabled, and the attempts line. */
async function checkState(page: Page): Promise<{ disabled: boolean; attempts: string }> {
  await flushApp(page);
  return { disabled: await page.locator(CHECK).isDisabled(), attempts: (await page.locator(ATTEMPTS).textContent()) ?? '' };
}

describe("an exercise's attempts, once spent, stay spent", () => {
  test('spent: Check stays disabled after a reload and in a second tab', async () => {
    await withPage({ url: exerciseLink(2), viewport: VIEWPORT }, async ({ page, context }) => {
      await page.locator(PROMPT).waitFor();
      await recordResults(page);
      await answer(page, false);
      await answer(page, false);
      const spent = { disabled: true, attempts: english('exercise.outOfAttempts', { allowed: 2 }) };
      expect(await checkState(page)).toEqual(spent);
      expect((await recordedResults<ExerciseResult>(page)).map((result) => result.attempts)).toEqual([1, 2]);

      await page.reload();
      await page.locator(PROMPT).waitFor();
      expect(await checkState(page)).toEqual(spent);
      expect(await page.locator(ANSWER).isDisabled()).toBe(true);
      await page.screenshot({ path: `${ARTIFACTS_DIR}progress-spent-reloaded.png` });

      const second = await openTab(context, exerciseLink(2));
      expect(await checkState(second)).toEqual(spent);
    });
  });

  test('a wrong attempt, a reload, then the right answer: the result counts both attempts', async () => {
    await withPage({ url: exerciseLink(3), viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      await answer(page, false);
      await page.reload();
      await page.locator(PROMPT).waitFor();
      await recordResults(page);
      expect(await checkState(page)).toEqual({ disabled: false, attempts: english('exercise.attempt', { used: 1, allowed: 3 }) });
      await answer(page, true);
      expect(await recordedResults<ExerciseResult>(page)).toEqual([expect.objectContaining({ correct: true, attempts: 2 })]);
    });
  });

  test('the link edited to allow more attempts opens the same exercise with the attempts spent still spent', async () => {
    await withPage({ url: exerciseLink(2), viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      await answer(page, false);
      await answer(page, false);
      await page.goto(appUrl(exerciseLink(5)));
      await page.reload();
      await page.locator(PROMPT).waitFor();
      await recordResults(page);
      expect(await checkState(page)).toEqual({ disabled: false, attempts: english('exercise.attempt', { used: 2, allowed: 5 }) });
      await answer(page, false);
      expect(await recordedResults<ExerciseResult>(page)).toEqual([expect.objectContaining({ correct: false, attempts: 3 })]);
    });
  });

  test("Back leaves the exercise for the student's own curve before it; Forward opens it again with its attempt spent", async () => {
    await withPage({ viewport: VIEWPORT }, async ({ page }) => {
      // The student's own curve: P0 moved, and kept.
      await appState(page);
      const own = page.getByLabel('y of P0', { exact: true });
      await own.fill('-2');
      await own.press('Enter');
      await page.waitForFunction((key) => localStorage.getItem(key)?.includes('points=-3,-2') === true, LIBRARY_KEY);
      const before = (await appState(page)).curve.points;
      expect(before[0]).toEqual([-3, -2]);
      await page.evaluate((link) => {
        location.hash = link;
      }, exerciseLink(3));
      await page.locator(PROMPT).waitFor();
      await answer(page, false);
      await page.goBack();
      await page.locator(PROMPT).waitFor({ state: 'hidden' });
      expect((await appState(page)).curve.points).toEqual(before);
      await page.goForward();
      await page.locator(PROMPT).waitFor();
      expect(await checkState(page)).toEqual({ disabled: false, attempts: english('exercise.attempt', { used: 1, allowed: 3 }) });
    });
  });

  test('a tab opened before hears the attempts of another: the last attempt spent in one closes both', async () => {
    await withPage({ url: exerciseLink(2), viewport: VIEWPORT }, async ({ page: first, context }) => {
      await first.locator(PROMPT).waitFor();
      const second = await openTab(context, exerciseLink(2));
      await answer(first, false);
      await second.waitForFunction(([selector, words]) => document.querySelector(selector)?.textContent === words, [
        ATTEMPTS,
        english('exercise.attempt', { used: 1, allowed: 2 }),
      ] as const);
      await answer(second, false);
      expect((await recordedResults<ExerciseResult>(second)).map((result) => result.attempts)).toEqual([2]);
      await first.waitForFunction((selector) => (document.querySelector(selector) as HTMLButtonElement | null)?.disabled === true, CHECK);
      expect(await checkState(first)).toEqual({ disabled: true, attempts: english('exercise.outOfAttempts', { allowed: 2 }) });
    });
  });
});
