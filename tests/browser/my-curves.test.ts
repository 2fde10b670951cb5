/**
 * The student's own curves (web/src/app/my-curves.ts), in Chromium:
 *   - a state link, an exercise link, a hash set from a window of another origin and a course
 *     page's element (edited there) show their curve and keep nothing; a plain visit opens the
 *     curve the student last worked on;
 *   - a link's curve, once edited, is kept as a new curve; "My curves" opens, renames and deletes;
 *     Back from a link returns to the kept curve, whose next edit is saved to it;
 *   - two tabs: tab A moves P0, tab B (opened before) moves P1, and both edits are kept and shown;
 *   - storage that refuses a write says so, and what was kept stays as it was;
 *   - a `present=true` link asks for no full screen and leaves later plain visits out of
 *     presentation mode.
 * Whether nothing was written is read once the page is left: leaving writes any waiting save, so
 * no test waits for a time to pass.
 */

import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import { english } from '../../web/src/messages';
import { type CurveLibrary, parseLibrary } from '../../web/src/state/curve-library';
import type { EditorState } from '../../web/src/state/state';
import { LIBRARY_KEY } from '../../web/src/state/storage';
import { decodeHash } from '../../web/src/state/url';
import { ARTIFACTS_DIR, appState, appUrl, withPage } from './harness';

const DESKTOP = { width: 1280, height: 900 };
/** Tests that load the app five times or more, or in several tabs: room on 2 shared cores. */
const MANY_PAGES_TIMEOUT_MS = 180_000;
const NOTICE = '[data-testid="link-error"]';

beforeAll(async () => {
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

/** The stored text of the student's curves, read from the context (so also while no app page is open). */
async function storedText(context: BrowserContext): Promise<string | null> {
  const origin = new URL(appUrl()).origin;
  const { origins } = await context.storageState();
  return origins.find((entry) => entry.origin === origin)?.localStorage.find((item) => item.name === LIBRARY_KEY)?.value ?? null;
}

async function stored(context: BrowserContext): Promise<CurveLibrary> {
  const library = parseLibrary(await storedText(context));
  if (library === null) throw new Error('the stored curves cannot be read');
  return library;
}

/** The state a kept curve holds. */
function stateOf(hash: string | undefined): EditorState {
  const decoded = decodeHash(hash ?? '');
  if (!decoded.ok) throw new Error(decoded.message);
  return decoded.state;
}

/** Types `value` into the points table's field named `label` ("y of P0") and enters it. */
async function typeInto(page: Page, label: string, value: string): Promise<void> {
  const field = page.getByLabel(label, { exact: true });
  await field.fill(value);
  await field.press('Enter');
}

/** Waits until the stored curves hold a curve whose text contains `fragment`. */
async function waitForKept(page: Page, fragment: string): Promise<void> {
  await page.waitForFunction(([key, text]) => localStorage.getItem(key)?.includes(text) === true, [LIBRARY_KEY, fragment] as const);
}

/** The y of point `index` in the page's state, once it is `y` (another tab's edit taken in). */
async function waitForY(page: Page, index: number, y: number): Promise<void> {
  await page.waitForFunction(
    ([i, value]) => {
      const lab = (document.getElementById('spline-lab') as HTMLElement & { splineLab?: { store: { state: EditorState } } }).splineLab;
      return lab?.store.state.curve.points[i]?.[1] === value;
    },
    [index, y] as const,
  );
}

describe("the student's own curves", () => {
  test('a state link, an exercise link, a hash set from another window and an element are shown and not kept; a plain visit opens the student’s curve', {
    timeout: MANY_PAGES_TIMEOUT_MS,
  }, async () => {
    await withPage({ viewport: DESKTOP }, async ({ page, context }) => {
      await appState(page);
      await typeInto(page, 'y of P0', '-2');
      await waitForKept(page, 'points=-3,-2');
      const kept = await storedText(context);
      const own = stateOf((await stored(context)).curves[0]?.hash);

      // A state link, opened afresh.
      await page.goto('about:blank');
      await page.goto(appUrl('#points=5,5;6,6;7,5'));
      expect((await appState(page)).curve.points).toEqual([
        [5, 5],
        [6, 6],
        [7, 5],
      ]);
      // An exercise link.
      await page.goto('about:blank');
      await page.goto(appUrl('#exercise=coefficient,7,3'));
      expect((await appState(page)).exercise?.kind).toBe('coefficient');
      await page.goto('about:blank');
      expect(await storedText(context)).toBe(kept);

      // A window of another origin (about:blank's is opaque) opens the app and changes its hash.
      const [popup] = await Promise.all([
        context.waitForEvent('page'),
        page.evaluate((url) => Object.assign(window, { lab: window.open(url) }), appUrl()),
      ]);
      expect((await appState(popup)).curve.points).toEqual(own.curve.points);
      // A window of another origin may not read the location, but may navigate it: to the same page, another hash.
      await page.evaluate((url) => {
        (window as unknown as { lab: Window }).lab.location.href = url;
      }, appUrl('#points=1,1;2,3;4,1'));
      await expect
        .poll(async () => (await appState(popup)).curve.points)
        .toEqual([
          [1, 1],
          [2, 3],
          [4, 1],
        ]);
      await popup.goto('about:blank');
      expect(await storedText(context)).toBe(kept);

      // A course page's element, made from its attributes and edited there: it keeps its own curve, never the student's.
      await page.goto(appUrl('test-pages/element-api.html'));
      const inElement = page.locator('#lab').getByLabel('y of P0', { exact: true });
      await inElement.fill('5');
      await inElement.press('Enter');
      await page.waitForFunction(
        () => (document.getElementById('lab') as HTMLElement & { state: { points: number[][] } | null }).state?.points[0]?.[1] === 5,
      );
      await page.goto('about:blank');
      expect(await storedText(context)).toBe(kept);

      // A plain visit opens the student's curve.
      await page.goto(appUrl());
      expect(await appState(page)).toEqual(own);
      expect(own.curve.points[0]).toEqual([-3, -2]);
    });
  });

  test("a link's curve is kept once edited, as a new curve; My curves opens, renames and deletes", {
    timeout: MANY_PAGES_TIMEOUT_MS,
  }, async () => {
    await withPage({ viewport: DESKTOP }, async ({ page, context }) => {
      await appState(page);
      await typeInto(page, 'y of P0', '-2');
      await waitForKept(page, 'points=-3,-2');
      await page.goto('about:blank');
      await page.goto(appUrl('#points=5,5;6,6;7,5&method=cardinal'));
      await appState(page);
      await typeInto(page, 'y of P1', '7');
      await waitForKept(page, 'points=5,5;6,7;7,5');
      const library = await stored(context);
      expect(library.curves.map((curve) => curve.name)).toEqual(['Curve 2', 'Curve 1']);
      expect(stateOf(library.curves[0]?.hash).curve.family).toBe('cardinal');

      await page.locator('[data-testid="share"] summary').click();
      const section = page.locator('[data-testid="my-curves"]');
      await expect
        .poll(() => section.locator('[data-testid="my-curves-shown"]').textContent())
        .toBe(english('curves.editing', { name: 'Curve 2' }));
      expect(await section.locator('li[aria-current="true"] [data-testid="my-curve-name"]').inputValue()).toBe('Curve 2');

      // Rename the first curve, and open it.
      const firstName = section.getByLabel('Name of Curve 1', { exact: true });
      await firstName.fill('Homework 3');
      await firstName.press('Tab');
      await expect.poll(async () => (await stored(context)).curves.map((curve) => curve.name)).toEqual(['Curve 2', 'Homework 3']);
      await section.getByRole('button', { name: 'Open Homework 3', exact: true }).click();
      expect((await appState(page)).curve.points[0]).toEqual([-3, -2]);
      expect((await stored(context)).last).toBe(library.curves[1]?.id);
      await section.screenshot({ path: join(ARTIFACTS_DIR, 'my-curves.png') });

      // Delete the link's curve (after the question); a plain visit opens the one opened last.
      page.once('dialog', (dialog) => void dialog.accept());
      await section.getByRole('button', { name: 'Delete Curve 2', exact: true }).click();
      await expect.poll(async () => (await stored(context)).curves.map((curve) => curve.name)).toEqual(['Homework 3']);
      await page.goto('about:blank');
      await page.goto(appUrl());
      expect((await appState(page)).curve.points[0]).toEqual([-3, -2]);
    });
  });

  test('Back from a link returns to the kept curve, and its next edit is saved to it, not as a new curve', async () => {
    await withPage({ viewport: DESKTOP }, async ({ page, context }) => {
      await appState(page);
      await typeInto(page, 'y of P0', '-2');
      await waitForKept(page, 'points=-3,-2');
      await page.evaluate(() => {
        location.hash = '#points=5,5;6,6;7,5';
      });
      await expect.poll(async () => (await appState(page)).curve.points.length).toBe(3);
      await page.goBack();
      await expect.poll(async () => (await appState(page)).curve.points[0]).toEqual([-3, -2]);
      await typeInto(page, 'y of P1', '3');
      await waitForKept(page, 'points=-3,-2;-1.5,3;');
      const { curves } = await stored(context);
      expect(curves.map((curve) => curve.name)).toEqual(['Curve 1']);
    });
  });

  test('two tabs: A moves P0, B (opened before) moves P1; each takes the other’s edit in, and both are kept', {
    timeout: MANY_PAGES_TIMEOUT_MS,
  }, async () => {
    await withPage({ viewport: DESKTOP }, async ({ page: tabB, context }) => {
      await appState(tabB);
      await typeInto(tabB, 'y of P2', '0');
      await waitForKept(tabB, 'points=-3,-1;-1.5,1.5;0.5,0;');
      const tabA = await context.newPage();
      await tabA.setViewportSize(DESKTOP);
      await tabA.goto(appUrl());
      expect((await appState(tabA)).curve.points[2]).toEqual([0.5, 0]);

      await typeInto(tabA, 'y of P0', '-2');
      await waitForY(tabB, 0, -2);
      await typeInto(tabB, 'y of P1', '3');
      await waitForY(tabA, 1, 3);

      const reopened = await context.newPage();
      await reopened.goto(appUrl());
      const points = (await appState(reopened)).curve.points;
      expect(points.slice(0, 3)).toEqual([
        [-3, -2],
        [-1.5, 3],
        [0.5, 0],
      ]);
      expect((await stored(context)).curves).toHaveLength(1);
    });
  });

  test('storage that refuses a write says so, and the curves kept before are unchanged', async () => {
    await withPage({ viewport: DESKTOP }, async ({ page, context }) => {
      await appState(page);
      await typeInto(page, 'y of P0', '-2');
      await waitForKept(page, 'points=-3,-2');
      const kept = await storedText(context);
      // The browser's storage is full from now on.
      await page.evaluate(() => {
        Storage.prototype.setItem = () => {
          throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
        };
      });
      await typeInto(page, 'y of P1', '4');
      const notice = page.locator(NOTICE);
      await notice.waitFor();
      expect(await notice.textContent()).toContain(english('notice.storageRefused'));
      expect((await appState(page)).curve.points[1]).toEqual([-1.5, 4]);
      expect(await storedText(context)).toBe(kept);
    });
  });
});

describe('presentation mode from a link', () => {
  test('a present=true link asks for no full screen, and a plain visit after it is not in presentation mode', async () => {
    await withPage({ url: 'about:blank', viewport: DESKTOP }, async ({ page }) => {
      const messages: string[] = [];
      page.on('console', (message) => messages.push(message.text()));
      await page.goto(appUrl('#points=0,0;1,2;2,0&present=true'));
      expect((await appState(page)).view.present).toBe(true);
      expect(await page.locator('#spline-lab').getAttribute('data-present')).toBe('');
      expect(await page.evaluate(() => document.fullscreenElement)).toBeNull();
      await typeInto(page, 'y of P1', '3');
      await waitForKept(page, 'points=0,0;1,3;2,0');
      await page.goto('about:blank');
      await page.goto(appUrl());
      const state = await appState(page);
      expect(state.curve.points[1]).toEqual([1, 3]);
      expect(state.view.present).toBe(false);
      expect(await page.locator('#spline-lab').getAttribute('data-present')).toBeNull();
      expect(messages.filter((text) => /full ?screen/i.test(text))).toEqual([]);
    });
  });
});
