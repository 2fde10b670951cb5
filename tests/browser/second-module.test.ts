/**
 * The exercises' wasm module (crates/spline-exercises-wasm) is fetched after the first frame
 * (issue 26), so a first visit draws its curve without it. When it cannot be fetched (its address
 * blocked here), the first curve is still drawn with no error, the page says in the catalogue's
 * words (English and French) that the exercises are missing, and the editor goes on working; an
 * exercise link shows no broken question. When it arrives late, an exercise link starts then.
 */
import { describe, expect, test } from 'vitest';
import { english, translatorFor } from '../../web/src/messages';
import { appState, appUrl, curvePixelCount, type PageSession, withPage } from './harness';

const CANVAS = '[data-testid="spline-canvas"]';
const NOTICE = '[data-testid="link-error"]';
const EXERCISE = '[data-testid="exercise"]';
/** The exercises' module under the dev server and in a build (a hash in its name). */
const EXERCISES_MODULE = /spline_exercises_wasm_bg[^/]*\.wasm/;
/** What Chromium reports for the blocked fetch. */
const BLOCKED_FETCH = [/Failed to load resource/, /ERR_FAILED/];

/** Opens `address` of the app with the exercises' module blocked, once the canvas is there. */
async function withoutExercises(address: string, run: (session: PageSession) => Promise<void>): Promise<void> {
  await withPage({ url: 'about:blank', expectErrors: BLOCKED_FETCH }, async (session) => {
    await session.context.route(EXERCISES_MODULE, (route) => route.abort('failed'));
    await session.page.goto(appUrl(address), { waitUntil: 'load' });
    await session.page.locator(CANVAS).waitFor();
    await run(session);
  });
}

describe('the exercises module blocked', () => {
  test('the first curve is drawn, the notice says what is missing, and the editor edits', async () => {
    await withoutExercises('', async ({ page }) => {
      const notice = page.locator(NOTICE);
      await notice.waitFor();
      expect(await notice.innerText()).toContain(english('notice.exercisesMissing'));
      expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
      const before = await appState(page);
      await page.locator(CANVAS).focus();
      await page.keyboard.press(']');
      await page.keyboard.press('ArrowRight');
      const after = await appState(page);
      expect(after.curve.points[0]?.[0]).toBeGreaterThan(before.curve.points[0]?.[0] ?? Number.POSITIVE_INFINITY);
      expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
    });
  });

  test('in French, the notice is French', async () => {
    await withoutExercises('?lang=fr', async ({ page }) => {
      await page.locator(NOTICE).waitFor();
      expect(await page.locator(NOTICE).innerText()).toContain(translatorFor('fr')('notice.exercisesMissing'));
    });
  });

  test('an exercise link draws its curve and says the exercise is missing, with no empty question', async () => {
    await withoutExercises('#exercise=coefficient,7,3', async ({ page }) => {
      await page.locator(NOTICE).waitFor();
      expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
      expect(await page.locator(EXERCISE).isVisible()).toBe(false);
      expect((await appState(page)).exercise?.progress ?? null).toBeNull();
    });
  });
});

describe('the exercises module late', () => {
  test('the first curve does not wait for it, and an exercise opened meanwhile starts once it arrives', async () => {
    await withPage({ url: 'about:blank' }, async ({ context, page }) => {
      let release = (): void => undefined;
      const held = new Promise<void>((resolve) => {
        release = resolve;
      });
      await context.route(EXERCISES_MODULE, async (route) => {
        await held;
        await route.continue();
      });
      await page.goto(appUrl(''), { waitUntil: 'load' });
      await page.locator(CANVAS).waitFor();
      expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
      await page.evaluate(() => {
        location.hash = '#exercise=coefficient,7,3';
      });
      await expect.poll(async () => (await appState(page)).exercise?.seed ?? null).toBe(7);
      expect(await page.locator(EXERCISE).isVisible()).toBe(false);
      release();
      await page.locator(EXERCISE).waitFor();
      expect((await appState(page)).exercise?.progress).not.toBeNull();
    });
  });
});
