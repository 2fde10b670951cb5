/**
 * An assignment in Chromium (web/src/state/assignment.ts, views/assignment): three items answered
 * through the exercise's own fields, one right, one with its attempts spent and one right; a reload
 * finds the same progress (2 of 3 right), the items' states and the score; the
 * `spline-lab:assignment` event carries every item's result and the weighted score after each
 * attempt. The right answers are the core's (in Node), a wrong one is off by 1.
 */
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import { type ExerciseSpec, loadSplineCore, type SplineCore } from '../../web/src/core';
import { english } from '../../web/src/messages';
import type { AssignmentResult } from '../../web/src/state/assignment';
import { ARTIFACTS_DIR, appState, flushApp, withPage } from './harness';

const PROMPT = '[data-testid="exercise-prompt"]';
const ANSWER = '[data-testid="exercise-answer"]';
const CHECK = '[data-testid="exercise-check"]';
const FEEDBACK = '[data-testid="exercise-feedback"]';
const PROGRESS = '[data-testid="assignment-progress"]';
const NEXT = '[data-testid="assignment-next"]';
const PREVIOUS = '[data-testid="assignment-previous"]';
const ITEM = '[data-testid="assignment-item"]';
const VIEWPORT = { width: 1280, height: 900 };
/** Three items, two attempts each; the second weighs 2. */
const ITEMS: readonly ExerciseSpec[] = [
  { kind: 'coefficient', seed: 7 },
  { kind: 'slope', seed: 12 },
  { kind: 'system-row', seed: 7 },
];
const LINK = '#assignment=coefficient,7,2;slope,12,2;system-row,7,2;weights:1,2,1';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** Records every `spline-lab:assignment` event's detail (read with recordedScores). */
async function recordScores(page: Page): Promise<void> {
  await page.evaluate(() => {
    const recorded: unknown[] = [];
    Object.assign(window, { scores: recorded });
    document.addEventListener('spline-lab:assignment', (event) => recorded.push((event as CustomEvent).detail));
  });
}

function recordedScores(page: Page): Promise<AssignmentResult[]> {
  return page.evaluate(() => (window as unknown as { scores: AssignmentResult[] }).scores);
}

/** Answers item `index` (shown) right or off by 1 in every number, through the exercise's fields and Check. */
async function answer(page: Page, index: number, correct: boolean): Promise<void> {
  const spec = ITEMS[index];
  if (spec === undefined) throw new Error(`no item ${index}`);
  const numbers = core.exerciseAnswer(spec);
  const fields = page.locator(ANSWER);
  expect(await fields.count()).toBe(numbers.length);
  for (const [i, value] of numbers.entries()) await fields.nth(i).fill(String(correct ? value : value + 1));
  await page.locator(CHECK).click();
  await flushApp(page);
}

/** The progress line's counts. */
async function progress(page: Page): Promise<{ done: string | null; correct: string | null; total: string | null }> {
  await flushApp(page);
  const line = page.locator(PROGRESS);
  return {
    done: await line.getAttribute('data-done'),
    correct: await line.getAttribute('data-correct'),
    total: await line.getAttribute('data-total'),
  };
}

/** Each item's status, as the list shows it. */
function statuses(page: Page): Promise<(string | null)[]> {
  return page.locator(ITEM).evaluateAll((buttons) => buttons.map((button) => button.getAttribute('data-status')));
}

describe('an assignment of three items', () => {
  test('one right, one out of attempts, one right; after a reload the same progress: 2 of 3 right', async () => {
    await withPage({ url: LINK, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      await recordScores(page);
      expect(await progress(page)).toEqual({ done: '0', correct: '0', total: '3' });
      expect(await page.locator(PREVIOUS).isDisabled()).toBe(true);

      await answer(page, 0, true);
      await page.locator(`${FEEDBACK}[data-correct="true"]`).waitFor();
      expect(await progress(page)).toEqual({ done: '1', correct: '1', total: '3' });

      await page.locator(NEXT).click();
      await flushApp(page);
      expect((await appState(page)).exercise).toMatchObject({ kind: 'slope', seed: 12, attemptsAllowed: 2 });
      await answer(page, 1, false);
      expect(await statuses(page)).toEqual(['right', 'open', 'not-started']);
      await answer(page, 1, false);
      expect(await page.locator(CHECK).isDisabled()).toBe(true);
      expect(await progress(page)).toEqual({ done: '2', correct: '1', total: '3' });

      await page.locator(NEXT).click();
      await flushApp(page);
      await answer(page, 2, true);
      expect(await progress(page)).toEqual({ done: '3', correct: '2', total: '3' });
      expect(await statuses(page)).toEqual(['right', 'out-of-attempts', 'right']);
      // The weighted score: (1 + 0 + 1) / (1 + 2 + 1).
      expect(await page.locator(PROGRESS).textContent()).toBe(english('assignment.progress', { done: 3, total: 3, correct: 2, score: 50 }));
      const scores = await recordedScores(page);
      expect(scores.map((score) => score.score)).toEqual([0.25, 0.25, 0.25, 0.5]);
      expect(scores.at(-1)?.items.map((item) => [item.exercise, item.attempts, item.correct])).toEqual([
        ['coefficient', 1, true],
        ['slope', 2, false],
        ['system-row', 1, true],
      ]);
      // The summary names the slip of the last wrong answer where the core names one, and opens the worked step.
      const summary = page.locator('[data-testid="assignment-summary"]');
      await summary.waitFor();
      await page.screenshot({ path: `${ARTIFACTS_DIR}assignment-done.png` });
      await summary.locator('[data-testid="assignment-worked-step"]').click();
      await flushApp(page);
      const shown = await appState(page);
      expect(shown.assignment?.current).toBe(1);
      expect(shown.panels).toContain('stepper');

      await page.reload();
      await page.locator(PROMPT).waitFor();
      expect(await progress(page)).toEqual({ done: '3', correct: '2', total: '3' });
      expect(await statuses(page)).toEqual(['right', 'out-of-attempts', 'right']);
      expect(await page.locator(CHECK).isDisabled()).toBe(true);
      // Moving back: each item keeps its own progress; none gives an attempt back.
      await page.locator(ITEM).nth(1).click();
      await flushApp(page);
      expect((await appState(page)).exercise?.progress).toMatchObject({ attempts: 2, correct: false });
      expect(await page.locator(CHECK).isDisabled()).toBe(true);
    });
  });

  test('a reload part way goes on at the first item not done, with its attempts spent still spent', async () => {
    await withPage({ url: LINK, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      await answer(page, 0, true);
      await page.locator(NEXT).click();
      await flushApp(page);
      await answer(page, 1, false);
      await page.reload();
      await page.locator(PROMPT).waitFor();
      const state = await appState(page);
      expect(state.assignment?.current).toBe(1);
      expect(state.exercise?.progress).toMatchObject({ attempts: 1, correct: false });
      expect(await statuses(page)).toEqual(['right', 'open', 'not-started']);
    });
  });

  test('a link that cannot be read says why, and keeps the work done', async () => {
    await withPage({ url: LINK, viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(PROMPT).waitFor();
      await answer(page, 0, true);
      await page.goto(page.url().replace(/#.*$/, '#assignment=coefficient,7,2;slope,x,2'));
      await page.reload();
      const notice = page.locator('[data-testid="link-error"]');
      await notice.waitFor();
      expect(await notice.textContent()).toContain('"assignment" (item 2)');
      await page.goto(page.url().replace(/#.*$/, LINK));
      await page.reload();
      await page.locator(PROMPT).waitFor();
      expect(await progress(page)).toEqual({ done: '1', correct: '1', total: '3' });
    });
  });

  test('a per-student assignment asks the name first, and draws that student’s seeds', async () => {
    await withPage({ url: '#assignment=coefficient,7,2;slope,12,2;per-student', viewport: VIEWPORT }, async ({ page }) => {
      const name = page.locator('[data-testid="assignment-student"]');
      await name.waitFor();
      expect(await page.locator(PROMPT).isVisible()).toBe(false);
      await name.fill('Ada');
      await page.locator('[data-testid="assignment-student-start"]').click();
      await page.locator(PROMPT).waitFor();
      const { perStudentSeed } = await import('../../web/src/state/assignment');
      expect((await appState(page)).exercise).toMatchObject({ kind: 'coefficient', seed: perStudentSeed(7, 'Ada') });
      await page.reload();
      await page.locator(PROMPT).waitFor();
      expect((await appState(page)).assignment?.student).toBe('Ada');
    });
  });
});
