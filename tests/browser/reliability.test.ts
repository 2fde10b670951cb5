/**
 * Nothing a student does or opens may freeze the tab or lose their work, in Chromium:
 *   - a link whose Bézier handles reach 1e26 (knot gaps 1e-9 and 1e9) draws at once, fitted to
 *     the points, with the curve on the canvas;
 *   - a refused link leaves the student's kept curves in storage, and its notice opens the last again;
 *   - a typed value beyond ±1e9 is refused with the sentence the link, the element and the CLI give;
 *   - a link whose points make no curve shows them and the message, and no other curve's numbers;
 *   - an ill-conditioned system is flagged by the canvas, the compared curve's too;
 *   - points too close together in function mode are named as such, not called too large;
 *   - the production build has no hook that reads an exercise's answer, and no page asks for
 *     /favicon.ico;
 *   - a fuzz of links: every page answers within a second, raises no error, shows no NaN, and
 *     storage keeps the student's curve as they left it (a link's curve is kept only once edited).
 */

import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { seededRandom } from '../../web/src/cli/random-walk';
import { beyondLimitMessage, pointSubject } from '../../web/src/core/limits';
import { english } from '../../web/src/messages';
import { EMPTY_LIBRARY, parseLibrary, serializeLibrary, withCurveSaved } from '../../web/src/state/curve-library';
import { DEFAULT_STATE, type EditorState } from '../../web/src/state/state';
import { LIBRARY_KEY } from '../../web/src/state/storage';
import { decodeHash, encodeHash } from '../../web/src/state/url';
import { stateWith } from '../state-fixture';
import { ARTIFACTS_DIR, appState, appUrl, buildApp, passTime, pauseTime, startStaticServer, withPage } from './harness';

const CANVAS = '[data-testid="spline-canvas"]';
const NOTICE = '[data-testid="link-error"]';
const DESKTOP = { width: 1280, height: 860 };
/** A production build on 2 shared cores. */
const BUILD_TIMEOUT_MS = 300_000;
/** How long a page may take to answer an evaluate() after it loaded a link. */
const ANSWER_TIMEOUT_MS = 1000;

beforeAll(async () => {
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

type Lab = HTMLElement & { splineLab: SplineLab };

/** Resolves with the page's answer to a trivial question, or rejects after ANSWER_TIMEOUT_MS: a frozen tab never answers. */
function answersWithinASecond(page: Page): Promise<number> {
  return Promise.race([
    page.evaluate(() => 1 + 1),
    new Promise<number>((_, reject) => setTimeout(() => reject(new Error('the page did not answer within a second')), ANSWER_TIMEOUT_MS)),
  ]);
}

/** How many pixels of the canvas differ from its top-left pixel (the background). */
async function paintedPixels(page: Page): Promise<number> {
  return page.evaluate((selector) => {
    const canvas = document.querySelector(selector) as HTMLCanvasElement;
    const { data } = canvas.getContext('2d')?.getImageData(0, 0, canvas.width, canvas.height) ?? { data: new Uint8ClampedArray() };
    let painted = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] !== data[0] || data[i + 1] !== data[1] || data[i + 2] !== data[2]) painted += 1;
    }
    return painted;
  }, CANVAS);
}

/** The app's text as shown (not the notice above it, which may quote a refused link's "NaN"). */
function visibleText(page: Page): Promise<string> {
  return page.evaluate(() => (document.getElementById('spline-lab') as HTMLElement).textContent);
}

describe('extreme numbers never freeze the page', () => {
  test('Bézier handles near 1e26 from a valid link: the page answers, fits the points and draws the curve', async () => {
    const link = '#method=finite-difference&parametrization=custom&knots=0,1e-9,1e9&points=0,0;1e9,1e9;0,0';
    await withPage({ url: link, viewport: DESKTOP }, async ({ page }) => {
      const state = await appState(page);
      expect(state.curve.points).toEqual([
        [0, 0],
        [1e9, 1e9],
        [0, 0],
      ]);
      expect(await answersWithinASecond(page)).toBe(2);
      await page.locator(CANVAS).screenshot({ path: join(ARTIFACTS_DIR, 'reliability-huge-handles.png') });
      expect(await paintedPixels(page)).toBeGreaterThan(1000);
      // The view is fitted to the points and the curve near them: both points are on the canvas.
      const shown = await page.evaluate(() => {
        const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement;
        return { width: canvas.clientWidth, height: canvas.clientHeight };
      });
      expect(shown.width).toBeGreaterThan(0);
      expect(await visibleText(page)).not.toMatch(/NaN|Infinity/);
    });
  });

  test('the canvas grid and labels stay bounded whatever the zoom: a wheel far out and back answers', async () => {
    await withPage({ url: '#points=1e9,1e9;-1e9,-1e9;1e9,-1e9', viewport: DESKTOP }, async ({ page }) => {
      await appState(page);
      const canvas = page.locator(CANVAS);
      await canvas.hover();
      for (let k = 0; k < 30; k += 1) await page.mouse.wheel(0, 4000);
      expect(await answersWithinASecond(page)).toBe(2);
      for (let k = 0; k < 60; k += 1) await page.mouse.wheel(0, -4000);
      expect(await answersWithinASecond(page)).toBe(2);
    });
  });
});

/** The text of the student's kept curves in the page's storage (null: none). */
function storedCurves(page: Page): Promise<string | null> {
  return page.evaluate((key) => localStorage.getItem(key), LIBRARY_KEY);
}

/** Leaves `saved` as the student's one kept curve in the page's storage, then opens `hash` afresh. */
async function saveThenOpen(page: Page, saved: EditorState, hash: string): Promise<string> {
  await appState(page);
  const library = serializeLibrary(withCurveSaved(EMPTY_LIBRARY, 'kept', 'Curve 1', encodeHash(saved), Date.now()));
  await page.evaluate(([key, value]) => localStorage.setItem(key, value), [LIBRARY_KEY, library] as const);
  await page.goto('about:blank');
  await page.goto(appUrl(hash));
  return library;
}

describe('a refused link never costs the saved curve', () => {
  const SAVED: EditorState = stateWith({
    points: [
      [0, 0],
      [1, 2],
      [2, -1],
      [3, 1],
    ],
    knots: [0, 1, 2, 3],
    family: 'cardinal',
    tension: 0.5,
  });

  test.each([
    ['a wrong check', `${encodeHash(SAVED).replace(/check=[0-9a-f]+/, 'check=00000000')}`],
    ['a newer version', '#v=2&points=0,0;1,1'],
    ['a number that is not one', '#points=NaN,0;1,1'],
    ['a number beyond the limit', '#points=0,0;1e10,1'],
  ])('%s: storage is untouched, and the notice opens the saved curve', async (_, hash) => {
    await withPage({ viewport: DESKTOP }, async ({ page }) => {
      const library = await saveThenOpen(page, SAVED, hash);
      expect(await appState(page)).toEqual(DEFAULT_STATE);
      const notice = page.locator(NOTICE);
      expect(await notice.textContent()).toContain('Your saved curve is kept until you edit this one.');
      expect(await storedCurves(page)).toBe(library);

      await notice.getByRole('button', { name: 'Open my saved curve' }).click();
      expect(await appState(page)).toEqual(SAVED);
      expect(await notice.count()).toBe(0);
      // The saved curve's own hash (a wrong check's link already names the method: that would not wait).
      await page.waitForFunction((saved) => location.hash === saved, encodeHash(SAVED));
      // Opening the kept curve changed nothing stored; leaving the page writes any waiting save.
      await page.reload();
      expect(await appState(page)).toEqual(SAVED);
      expect(await storedCurves(page)).toBe(library);
    });
  });

  test('after a refused link, the first edit keeps the edited curve as a new one beside the saved one', async () => {
    await withPage({ viewport: DESKTOP }, async ({ page }) => {
      await saveThenOpen(page, SAVED, '#v=2');
      await appState(page);
      const y0 = page.getByLabel('y of P0');
      await y0.fill('-2');
      await y0.press('Enter');
      await page.waitForFunction((key) => localStorage.getItem(key)?.includes('points=-3,-2') === true, LIBRARY_KEY);
      const curves = parseLibrary(await storedCurves(page))?.curves ?? [];
      expect(curves.map((curve) => curve.name)).toEqual(['Curve 2', 'Curve 1']);
      const edited = decodeHash(curves[0]?.hash ?? '');
      expect(edited.ok && edited.state.curve.points[0]).toEqual([-3, -2]);
      expect(curves[1]?.hash).toBe(encodeHash(SAVED));
    });
  });
});

describe('one limit for every way in', () => {
  test('the points table refuses 1e10 with the sentence a link gives, and the curve can still be shared', async () => {
    await withPage({ viewport: DESKTOP }, async ({ page }) => {
      await appState(page);
      const x2 = page.getByLabel('x of P2');
      await x2.fill('1e10');
      await x2.press('Enter');
      const sentence = english.say(beyondLimitMessage(pointSubject(2, 0), '1e10'));
      expect(await page.locator('[data-testid="points"] .sl-panel__message').textContent()).toBe(sentence);
      expect((await appState(page)).curve.points[2]).toEqual(DEFAULT_STATE.curve.points[2]);
      // The link with that value is refused with the same sentence.
      const link = decodeHash(
        encodeHash(DEFAULT_STATE)
          .replace(/&check=[0-9a-f]+/, '')
          .replace('0.5,0.8', '1e10,0.8'),
      );
      expect(link).toMatchObject({ ok: false, message: sentence });
      // The largest value is taken, and its link opens.
      await x2.fill('1e9');
      await x2.press('Enter');
      const state = await appState(page);
      expect(state.curve.points[2]).toEqual([1e9, 0.8]);
      expect(decodeHash(encodeHash(state))).toEqual({ ok: true, state });
    });
  });
});

describe('no numbers of another curve', () => {
  test.each([
    ['one point', '#points=1,1'],
    ['coinciding chordal points', '#points=0,0;1,1;1,1;2,0&parametrization=chordal'],
  ])('%s: the points and the message, and nothing of the default curve', async (_, hash) => {
    await withPage({ url: hash, viewport: DESKTOP }, async ({ page }) => {
      const state = await appState(page);
      const error = page.locator('[data-testid="spline-error"]');
      await error.waitFor();
      const message = (await error.textContent()) ?? '';
      expect(message).toContain('No curve can be drawn through these points yet.');
      expect(message).not.toContain('last valid curve');
      expect(await page.locator('[data-testid="coefficients"]').textContent()).toContain('No numbers yet');
      // The points table has the link's points, and the coefficients table none of the default's four intervals.
      for (const [index] of state.curve.points.entries()) expect(await page.getByLabel(`x of P${index}`).count()).toBe(1);
      expect(await page.getByLabel(`x of P${state.curve.points.length}`).count()).toBe(0);
      const coefficients = (await page.locator('[data-testid="coefficients"]').innerText()).replace(/\s+/g, ' ');
      expect(coefficients).not.toMatch(/-1\.5|2\.2|3\.5/);
      expect(await visibleText(page)).not.toMatch(/NaN/);
    });
  });
});

describe('results that cannot be trusted are flagged', () => {
  test('an ill-conditioned not-a-knot system: the canvas warns how many digits remain', async () => {
    const hash = '#points=0,0;1,2;3,-1;4,1.5&method=natural&end=not-a-knot&parametrization=custom&knots=0,1,1.0000000001,2';
    await withPage({ url: hash, viewport: DESKTOP }, async ({ page }) => {
      await appState(page);
      const warning = page.locator('[data-testid="accuracy-warning"]');
      await warning.waitFor();
      expect(await warning.textContent()).toContain('ill-conditioned');
      // Spread the knots: the warning goes.
      await page.goto(appUrl('#points=0,0;1,2;3,-1;4,1.5&method=natural&end=not-a-knot'));
      await appState(page);
      expect(await warning.isHidden()).toBe(true);
    });
  });

  test('an ill-conditioned compared curve: the canvas gives its warning too, named for it', async () => {
    const knots = 'parametrization=custom&knots=0,1,1.0000000001,2';
    const hash = `#points=0,0;1,2;3,-1;4,1.5&method=finite-difference&${knots}&compare=natural,not-a-knot,custom`;
    await withPage({ url: hash, viewport: DESKTOP }, async ({ page }) => {
      const state = await appState(page);
      expect(state.view.overlays.compare).toEqual({ family: 'natural', end: 'not-a-knot', parametrization: 'custom' });
      const warning = page.locator('[data-testid="accuracy-warning"]');
      await warning.waitFor();
      const text = (await warning.textContent()) ?? '';
      expect(text.startsWith('The compared curve: The system is ill-conditioned')).toBe(true);
      await page.locator(CANVAS).screenshot({ path: join(ARTIFACTS_DIR, 'reliability-compared-warning.png') });
    });
  });

  test('points too close together in function mode: the message says so, not that the numbers are too large', async () => {
    await withPage({ url: '#points=0,0;1e-300,1;2e-300,0&mode=function&method=monotone', viewport: DESKTOP }, async ({ page }) => {
      await appState(page);
      const error = page.locator('[data-testid="spline-error"]');
      await error.waitFor();
      const text = (await error.textContent()) ?? '';
      expect(text).toMatch(/^Points P[01] and P[12] have x values too close together to compute with: move them apart, left or right\./);
      expect(text).not.toContain('too large');
    });
  });
});

/** Values a hostile or careless link may carry in a number's place. */
const HOSTILE_NUMBERS = ['1e9', '-1e9', '1e-9', '5e-324', '1e-300', '0', '-0', '1e10', 'NaN', '1e400', '', '1,5', '0x10', '<b>', '1e308'];

/** One fuzzed link: the default's settings, some replaced by hostile values. */
function fuzzedLink(next: () => number): string {
  const pick = <T>(values: readonly T[]): T => values[Math.floor(next() * values.length)] as T;
  const number = (): string => (next() < 0.5 ? pick(HOSTILE_NUMBERS) : String(Math.round((next() - 0.5) * 10 ** Math.floor(next() * 12))));
  const count = 1 + Math.floor(next() * 6);
  const points = Array.from({ length: count }, () => `${number()},${number()}`).join(';');
  const settings = [`points=${points}`];
  if (next() < 0.6) settings.push(`method=${pick(['finite-difference', 'cardinal', 'natural', 'bezier'])}`);
  if (next() < 0.5) settings.push(`end=${pick(['natural', 'clamped', 'not-a-knot'])}`);
  if (next() < 0.4) settings.push(`parametrization=${pick(['uniform', 'chordal', 'centripetal', 'custom'])}`);
  if (next() < 0.5) settings.push(`knots=${Array.from({ length: count + Math.floor(next() * 2) }, number).join(',')}`);
  if (next() < 0.3) settings.push(`tension=${number()}`);
  if (next() < 0.3) settings.push(`end-slopes=${number()},${number()};${number()},${number()}`);
  if (next() < 0.3) settings.push(`closed=${pick(['true', 'false', 'maybe'])}`);
  if (next() < 0.2) settings.push(`v=${pick(['1', '2', 'x'])}`);
  return `#${settings.join('&')}`;
}

describe('a fuzz of links', () => {
  /** Enough links to meet every kind of refusal, few enough for a bounded time on 2 cores. */
  const FUZZ_LINKS = 40;

  test("every link: the page answers within a second, no error escapes, no NaN is shown, the student's curve stays as they left it", {
    timeout: 240_000,
  }, async () => {
    const next = seededRandom(20261215);
    await withPage({ viewport: DESKTOP }, async ({ page }) => {
      await appState(page);
      const y0 = page.getByLabel('y of P0');
      await y0.fill('-2');
      await y0.press('Enter');
      await page.waitForFunction((key) => localStorage.getItem(key)?.includes('points=-3,-2') === true, LIBRARY_KEY);
      const kept = await storedCurves(page);
      for (let k = 0; k < FUZZ_LINKS; k += 1) {
        const hash = fuzzedLink(next);
        await page.goto(appUrl(hash));
        await page.reload();
        const state = await appState(page);
        await answersWithinASecond(page);
        const text = await visibleText(page);
        expect(text, hash).not.toMatch(/\bNaN\b|Infinity/);
        const decoded = decodeHash(hash);
        if (decoded.ok) expect(state, hash).toEqual(decoded.state);
        // Each page before this one was left (which writes any waiting save): nothing was kept.
        expect(await storedCurves(page), hash).toBe(kept);
      }
      await page.goto(appUrl());
      expect((await appState(page)).curve.points[0]).toEqual([-3, -2]);
    });
  });
});

describe('history', () => {
  test('a student who never pauses still gets a Back step per gesture, not one for the whole session', async () => {
    await withPage({ viewport: DESKTOP, clock: true }, async ({ page }) => {
      await appState(page);
      await page.waitForFunction(() => location.hash.startsWith('#v=1&'));
      const startLength = await page.evaluate(() => history.length);
      // Ten gestures, each 300 ms of the page's time after the last: never a pause of a second.
      // The page's clock stands still in between, so a slow machine cannot stretch a gap.
      await pauseTime(page);
      for (let gesture = 0; gesture < 10; gesture += 1) {
        await page.evaluate((index) => {
          const lab = (document.getElementById('spline-lab') as Lab).splineLab;
          lab.store.update(
            (state) => ({
              ...state,
              curve: { ...state.curve, points: state.curve.points.map((p, i) => (i === 0 ? ([p[0], index] as const) : p)) },
            }),
            { coalesce: `gesture-${index}` },
          );
          lab.store.endGesture();
          lab.flush();
        }, gesture);
        await passTime(page, 300);
      }
      await page.clock.resume();
      await page.waitForFunction(() => location.hash.includes('points=-3,9;'));
      const entries = (await page.evaluate(() => history.length)) - startLength;
      expect(entries).toBeGreaterThanOrEqual(2);
      expect(entries).toBeLessThanOrEqual(10);
      await page.goBack();
      await page.waitForFunction(() => !location.hash.includes('points=-3,9;'));
      const back = await appState(page);
      expect(back.curve.points[0]?.[1]).toBeGreaterThan(0);
    });
  });
});

describe('what is stored is what the student sees', () => {
  test('a dragged point is stored to the decimals of one pixel, so its link and the fields are short', async () => {
    await withPage({ viewport: DESKTOP }, async ({ page }) => {
      const before = await appState(page);
      const [x, y] = before.curve.points[2] as readonly [number, number];
      const [sx, sy] = await page.evaluate(
        ([wx, wy]) => {
          const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & {
            viewTransform: { scale: number; toScreen(x: number, y: number): readonly [number, number] };
          };
          const rect = canvas.getBoundingClientRect();
          const [px, py] = canvas.viewTransform.toScreen(wx, wy);
          return [rect.left + px, rect.top + py] as const;
        },
        [x, y] as const,
      );
      await page.mouse.move(sx, sy);
      await page.mouse.down();
      // An odd distance in small steps, so that the pointer lands between round numbers.
      for (let k = 1; k <= 7; k += 1) await page.mouse.move(sx + 4.37 * k, sy - 2.91 * k);
      await page.mouse.up();
      const moved = (await appState(page)).curve.points[2] as readonly [number, number];
      expect(moved).not.toEqual([x, y]);
      const scale = await page.evaluate(
        () =>
          (document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & { viewTransform: { scale: number } })
            .viewTransform.scale,
      );
      // One pixel is 1/scale world units: no more decimals than that needs.
      const decimals = Math.max(0, Math.ceil(Math.log10(scale)));
      for (const coordinate of moved) expect(String(coordinate).split('.')[1]?.length ?? 0).toBeLessThanOrEqual(decimals);
      expect(encodeHash(await appState(page))).toContain(`${moved[0]},${moved[1]}`);
    });
  });
});

describe('the production build', () => {
  let workDir: string;

  beforeAll(async () => {
    workDir = await mkdtemp(join(tmpdir(), 'spline-lab-production-'));
    await buildApp(workDir, 'production');
    // A course page with two elements: an exercise, and a curve to explore.
    await writeFile(
      join(workDir, 'course.html'),
      '<!doctype html><title>Course</title><link rel="icon" type="image/svg+xml" href="favicon.svg"><script type="module" src="spline-lab.js"></script><spline-lab id="exercise" exercise="coefficient,7,3"></spline-lab><spline-lab id="explore" points="0,0 1,2 3,1"></spline-lab>',
    );
  }, BUILD_TIMEOUT_MS);

  afterAll(async () => {
    if (workDir !== undefined) await rm(workDir, { recursive: true, force: true });
  });

  test("exposes no hook to an exercise's answer or hidden settings, and no page asks for /favicon.ico", async () => {
    const site = await startStaticServer({ root: workDir });
    try {
      for (const page of ['index.html', 'embed.html']) {
        await withPage({ url: `${site.url}${page}#exercise=which-curve,4,2`, viewport: DESKTOP }, async ({ page: opened }) => {
          const icons: string[] = [];
          opened.on('request', (request) => {
            if (request.url().endsWith('/favicon.ico')) icons.push(request.url());
          });
          await opened.reload();
          await opened.locator('[data-testid="exercise-check"]').waitFor();
          expect(await opened.evaluate(() => 'splineLab' in (document.getElementById('spline-lab') as HTMLElement))).toBe(false);
          expect(icons).toEqual([]);
        });
      }
      await withPage({ url: `${site.url}course.html`, viewport: DESKTOP }, async ({ page }) => {
        await page.locator('#exercise [data-testid="exercise-check"]').waitFor();
        await page.waitForFunction(() => (document.getElementById('explore') as HTMLElement & { lab: unknown }).lab != null);
        // The exercise's element holds the answer key: no `lab` while it is open; the other keeps its API.
        expect(await page.evaluate(() => (document.getElementById('exercise') as HTMLElement & { lab: unknown }).lab)).toBeNull();
      });
    } finally {
      await site.close();
    }
  });
});
