/**
 * An assignment in Chromium (web/src/state/assignment.ts, views/assignment): three items answered
 * through the exercise's own fields, one right, one with its attempts spent and one right; a reload
 * finds the same progress (2 of 3 right), the items' states and the score; the
 * `spline-lab:assignment` event carries every item's result and the weighted score after each
 * attempt. The right answers are the core's (in Node), a wrong one is off by 1.
 */
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { type ExerciseSpec, loadSplineCore, type SplineCore } from '../../web/src/core';
import { english } from '../../web/src/messages';
import type { AssignmentResult } from '../../web/src/state/assignment';
import { ARTIFACTS_DIR, appState, appUrl, flushApp, startStaticServer, withPage } from './harness';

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
      expect(shown.view.panels).toContain('stepper');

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
      // Each link opened as a student opens one: a page loaded afresh from it (a hash changed in
      // place is the app's to rewrite before a reload could read it).
      await page.goto('about:blank');
      await page.goto(appUrl('#assignment=coefficient,7,2;slope,x,2'));
      const notice = page.locator('[data-testid="link-error"]');
      await notice.waitFor();
      expect(await notice.textContent()).toContain('"assignment" (item 2)');
      await page.goto('about:blank');
      await page.goto(appUrl(LINK));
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

describe('delivered as an element and in embed.html', () => {
  test('<spline-lab assignment="…">: a spline-lab:assignment event after each attempt, with the score', async () => {
    await withPage({ url: 'test-pages/exercise-element.html', viewport: VIEWPORT }, async ({ page }) => {
      const element = page.locator('#exercise');
      await element.locator(PROMPT).waitFor();
      await page.evaluate(() => {
        const lab = document.getElementById('exercise');
        Object.assign(window, { scores: [] as unknown[] });
        document.addEventListener('spline-lab:assignment', (event) =>
          (window as unknown as { scores: unknown[] }).scores.push((event as CustomEvent).detail),
        );
        lab?.removeAttribute('exercise');
        lab?.setAttribute('assignment', 'coefficient,7,2;slope,12,2;weights:3,1');
      });
      await element.locator('[data-testid="assignment-progress"][data-total="2"]').waitFor();
      const [right = 0] = core.exerciseAnswer({ kind: 'coefficient', seed: 7 });
      await element.locator(ANSWER).fill(String(right));
      await element.locator(CHECK).click();
      await expect.poll(() => recordedScores(page).then((scores) => scores.length)).toBe(1);
      const [score] = await recordedScores(page);
      expect(score).toMatchObject({ done: 1, correct: 1, total: 2, score: 0.75, current: 0 });
      expect(score?.items.map((item) => item.status)).toEqual(['right', 'not-started']);
      await element.locator(NEXT).click();
      await expect.poll(async () => (await element.locator(PROMPT).textContent()) ?? '').toContain('slope');
    });
  });

  describe('embed.html', () => {
    let hostDir: string;
    let host: { url: string; close(): Promise<void> };

    beforeAll(async () => {
      hostDir = await mkdtemp(join(tmpdir(), 'spline-lab-assignment-host-'));
      await writeFile(
        join(hostDir, 'host.html'),
        `<!doctype html><title>Host</title><script>window.messages = []; addEventListener('message', (event) => { if (event.data?.type === 'spline-lab:assignment') messages.push({ origin: event.origin, data: event.data }); }); const frame = document.createElement('iframe'); frame.id = 'frame'; frame.width = 1200; frame.height = 800; frame.src = new URLSearchParams(location.search).get('src'); document.addEventListener('DOMContentLoaded', () => document.body.append(frame));</script>`,
      );
      host = await startStaticServer({ root: hostDir });
    });

    afterAll(async () => {
      await host?.close();
      if (hostDir !== undefined) await rm(hostDir, { recursive: true, force: true });
    });

    test('posts every item and the score to the parent after each attempt', async () => {
      const src = appUrl('embed.html#assignment=coefficient,7,2;slope,12,2');
      await withPage({ url: `${host.url}host.html?src=${encodeURIComponent(src)}`, viewport: VIEWPORT }, async ({ page }) => {
        const frame = page.frameLocator('#frame');
        await frame.locator(PROMPT).waitFor();
        const [right = 0] = core.exerciseAnswer({ kind: 'coefficient', seed: 7 });
        await frame.locator(ANSWER).fill(String(right + 1));
        await frame.locator(CHECK).click();
        await frame.locator(ANSWER).fill(String(right));
        await frame.locator(CHECK).click();
        await expect.poll(() => page.evaluate(() => (window as unknown as { messages: unknown[] }).messages.length)).toBe(2);
        const messages = await page.evaluate(
          () => (window as unknown as { messages: { origin: string; data: AssignmentResult }[] }).messages,
        );
        expect(messages.map((message) => [message.origin, message.data.score, message.data.done])).toEqual([
          [new URL(appUrl()).origin, 0, 0],
          [new URL(appUrl()).origin, 0.5, 1],
        ]);
        expect(messages[1]?.data.items[0]).toMatchObject({ exercise: 'coefficient', seed: 7, attempts: 2, correct: true, status: 'right' });
      });
    });
  });
});

describe('the instructor makes an assignment in the Share panel', () => {
  test('add, weigh and reorder items: the link opens the assignment, the key gives each answer', async () => {
    await withPage({ viewport: VIEWPORT }, async ({ page }) => {
      await page.locator('[data-testid="spline-canvas"]').waitFor();
      await page.locator('[data-testid="share"] summary').click();
      const exercise = page.locator('[data-testid="share-exercise"]');
      const section = page.locator('[data-testid="share-assignment"]');
      const add = async (kind: string, seed: number, attempts: number): Promise<void> => {
        await exercise.locator('[data-testid="share-exercise-kind"]').selectOption(kind);
        await exercise.locator('[data-testid="share-exercise-seed"]').fill(String(seed));
        await exercise.locator('[data-testid="share-exercise-attempts"]').fill(String(attempts));
        await section.locator('[data-testid="share-assignment-add"]').click();
      };
      await add('slope', 12, 2);
      await add('coefficient', 7, 2);
      await add('system-row', 7, 2);
      const items = section.locator('[data-testid="share-assignment-item"]');
      expect(await items.evaluateAll((rows) => rows.map((row) => row.getAttribute('data-exercise')))).toEqual([
        'slope,12,2',
        'coefficient,7,2',
        'system-row,7,2',
      ]);
      // The question as the student sees it (never its answer).
      const { target } = core.exercise({ kind: 'system-row', seed: 7 });
      expect(await items.nth(2).textContent()).toContain(`Fill row ${target.type === 'system-row' ? target.row : -1} of the system`);
      await items.nth(1).locator('[data-testid="share-assignment-up"]').click();
      await items.nth(1).locator('[data-testid="share-assignment-weight"]').fill('2');
      await items.nth(1).locator('[data-testid="share-assignment-weight"]').dispatchEvent('change');
      const link = await section.locator('[data-testid="share-assignment-link"]').inputValue();
      expect(link).toBe(appUrl('#assignment=coefficient,7,2;slope,12,2;system-row,7,2;weights:1,2,1'));
      expect(await section.locator('[data-testid="share-assignment-element"]').inputValue()).toContain(
        '<spline-lab assignment="coefficient,7,2;slope,12,2;system-row,7,2;weights:1,2,1"></spline-lab>',
      );
      const key = await section.locator('[data-testid="share-assignment-key-item"]').allTextContents();
      expect(key).toHaveLength(3);
      const [coefficient = 0] = core.exerciseAnswer({ kind: 'coefficient', seed: 7 });
      expect(key[0]).toBe(`1. ${Number(coefficient.toPrecision(6))}`);
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        section.locator('[data-testid="share-assignment-csv"]').click(),
      ]);
      expect(download.suggestedFilename()).toBe('spline-lab-assignment-key.csv');
      // A shared curve cannot carry the slope item: the section says why and hands nothing out.
      await section.locator('[data-testid="share-assignment-curve"]').fill('7');
      expect(await section.locator('[data-testid="share-assignment-refusal"]').textContent()).toContain('item 2 is a slope exercise');
      expect(await section.locator('[data-testid="share-assignment-link"]').isVisible()).toBe(false);
      await section.locator('[data-testid="share-assignment-curve"]').fill('');
      expect(await section.locator('[data-testid="share-assignment-refusal"]').textContent()).toBe('');
      await section.locator('[data-testid="share-assignment-items"] [data-testid="share-assignment-remove"]').first().click();
      expect(await items.count()).toBe(2);
      await page.screenshot({ path: `${ARTIFACTS_DIR}assignment-share.png` });
      // The link opens the assignment.
      await page.goto(link);
      await page.reload();
      await page.locator(PROGRESS).waitFor();
      expect(await page.locator(PROGRESS).getAttribute('data-total')).toBe('3');
    });
  });
});
