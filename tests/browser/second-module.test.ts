/**
 * The second wasm module (crates/spline-later-wasm: the exercises and the readers below the first
 * screen) is fetched after the first frame (issue 26), so a first visit draws its curve without
 * it. When it cannot be fetched (its address blocked here), the first curve and the coefficients
 * are still drawn with no error, the page says in the catalogue's words (English and French) what
 * is missing, and the editor goes on working; an exercise link shows no broken question. When it
 * arrives late, the arc lengths fill in and an exercise opened meanwhile starts.
 */
import { describe, expect, test } from 'vitest';
import { english, loadLanguage } from '../../web/src/messages';
import { appState, appUrl, curvePixelCount, type PageSession, withPage } from './harness';

const CANVAS = '[data-testid="spline-canvas"]';
const NOTICE = '[data-testid="link-error"]';
const EXERCISE = '[data-testid="exercise"]';
const COEFFICIENTS = '[data-testid="coefficients"]';
const LENGTH = `${COEFFICIENTS} [data-testid="interval-length"]`;
/** The second module under the dev server and in a build (a hash in its name). */
const SECOND_MODULE = /spline_later_wasm_bg[^/]*\.wasm/;
/** What Chromium reports for the blocked fetch. */
const BLOCKED_FETCH = [/Failed to load resource/, /ERR_FAILED/];

/** Opens `address` of the app with the second module blocked, once the canvas is there. */
async function withoutExercises(address: string, run: (session: PageSession) => Promise<void>): Promise<void> {
  await withPage({ url: 'about:blank', expectErrors: BLOCKED_FETCH }, async (session) => {
    await session.context.route(SECOND_MODULE, (route) => route.abort('failed'));
    await session.page.goto(appUrl(address), { waitUntil: 'load' });
    await session.page.locator(CANVAS).waitFor();
    await run(session);
  });
}

describe('the second module blocked', () => {
  test('the first curve is drawn, the notice says what is missing, and the editor edits', async () => {
    await withoutExercises('', async ({ page }) => {
      const notice = page.locator(NOTICE);
      await notice.waitFor();
      expect(await notice.innerText()).toContain(english('notice.secondModuleMissing'));
      expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
      // The coefficients are the first screen's; their arc lengths, the second module's, stay empty.
      expect(await page.locator(`${COEFFICIENTS} td`).count()).toBeGreaterThan(0);
      expect(await page.locator(LENGTH).first().innerText()).toBe('');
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
      expect(await page.locator(NOTICE).innerText()).toContain((await loadLanguage('fr'))('notice.secondModuleMissing'));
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

describe('the second module late', () => {
  /** Opens the app with the second module held back until `release` is called, once the canvas is there. */
  async function withHeldModule(run: (session: PageSession, release: () => void) => Promise<void>): Promise<void> {
    await withPage({ url: 'about:blank' }, async (session) => {
      let release = (): void => undefined;
      const held = new Promise<void>((resolve) => {
        release = resolve;
      });
      await session.context.route(SECOND_MODULE, async (route) => {
        await held;
        await route.continue();
      });
      await session.page.goto(appUrl(''), { waitUntil: 'load' });
      await session.page.locator(CANVAS).waitFor();
      await run(session, release);
    });
  }

  test('the first curve does not wait for it, and the arc lengths fill in once it arrives', async () => {
    await withHeldModule(async ({ page }, release) => {
      expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
      expect(await page.locator(LENGTH).first().innerText()).toBe('');
      release();
      await expect.poll(() => page.locator(LENGTH).first().innerText()).not.toBe('');
    });
  });

  test('an exercise opened meanwhile waits, unstarted, and starts once it arrives', async () => {
    await withHeldModule(async ({ page }, release) => {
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
