/**
 * Links, embedding, export and the production builds, in Chromium:
 *   - the standalone page keeps its state in the hash (history entries per edit, Back, reload)
 *     and in local storage, and a shared link opens exactly the state it was copied from;
 *   - every hostile hash leaves the page working, with its message shown and no script run;
 *   - two <spline-lab> elements on one page are independent and isolated from the page's styles;
 *   - embed.html reports its height to its parent's origin only;
 *   - exports downloaded from the page parse back to the page's numbers;
 *   - dist/ (served from a sub-path with the strict CSP) loads with no CSP violation, and the
 *     single-file build works from file://.
 * States are compared with the codec's decoding of what was shared, and numbers with the page's
 * own frame (the core's solution), never with stored snapshots.
 */
import { spawnSync } from 'node:child_process';
import { cp, mkdir, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { loadSplineCore } from '../../web/src/core';
import { DEFAULT_STATE, type EditorState, MAX_POINTS } from '../../web/src/state/state';
import { decodeHash, decodeSettings, encodeHash, MAX_HASH_LENGTH } from '../../web/src/state/url';
import { iframeSnippet } from '../../web/src/ui/share-links';
import { stateWith } from '../state-fixture';
import {
  ARTIFACTS_DIR,
  afterFrames,
  appState,
  appUrl,
  builtApp,
  downloaded,
  type PageSession,
  passTime,
  REPO_ROOT,
  startStaticServer,
  withPage,
} from './harness';

const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
const CANVAS = '[data-testid="spline-canvas"]';
const NOTICE = '[data-testid="link-error"]';
const DESKTOP = { width: 1280, height: 860 };
/** A build of several seconds on 2 shared cores. */
const BUILD_TIMEOUT_MS = 180_000;

beforeAll(async () => {
  await mkdir(ARTIFACTS_DIR, { recursive: true });
});

/** A state unlike the default in every kind of setting. */
const SHARED_STATE: EditorState = stateWith({
  points: [
    [0, 0],
    [1.25, 2],
    [3, 1 / 3],
    [4.5, 2.75],
    [6, -0.5],
  ],
  family: 'cardinal',
  tension: 0.25,
  parametrization: 'centripetal',
  alpha: 0.75,
  panels: ['coefficients', 'points'],
  selectedPoint: 2,
  step: { stage: 2, index: 1 },
});

type Lab = HTMLElement & { splineLab: SplineLab };

/** The state of the <spline-lab> element with this id, once mounted. */
async function elementState(page: Page, id: string): Promise<EditorState> {
  await page.waitForFunction(
    (elementId) => (document.getElementById(elementId) as (HTMLElement & { lab: SplineLab | null }) | null)?.lab != null,
    id,
  );
  return page.evaluate((elementId) => {
    const { lab } = document.getElementById(elementId) as HTMLElement & { lab: SplineLab };
    lab.flush();
    return lab.store.state;
  }, id);
}

/** A payload's marker: a hostile hash that ran would set window.__pwned (or open a dialog). */
const PWNED = 'window.__pwned=1';

describe('links: the state in the hash, history and storage', () => {
  test('edits rewrite the hash; one history entry per pause; Back, reload and a bare URL restore', async () => {
    await withPage({ viewport: DESKTOP, clock: true }, async ({ page }) => {
      expect(await appState(page)).toEqual(DEFAULT_STATE);
      await page.waitForFunction(() => location.hash.startsWith('#v=1&'));
      const startLength = await page.evaluate(() => history.length);

      // A burst of edits (one gesture) becomes one entry. They are made in one call so that a
      // loaded machine cannot stretch the burst past HISTORY_ENTRY_INTERVAL_MS.
      await page.evaluate(() => {
        const lab = (document.getElementById('spline-lab') as Lab).splineLab;
        for (const x of [-1.4, -1.3, -1.2]) {
          lab.store.update((state) => ({
            ...state,
            curve: { ...state.curve, points: state.curve.points.map((p, i) => (i === 1 ? ([x, p[1]] as const) : p)) },
          }));
          lab.flush();
        }
      });
      await page.waitForFunction(() => location.hash.includes('points=-3,-1;-1.2,1.5'));
      const afterFirst = await appState(page);
      expect(await page.evaluate(() => history.length)).toBe(startLength + 1);

      // After a pause, the next edit starts another entry.
      await passTime(page, 1200);
      await page.locator('[data-slot="controls"]').getByLabel('Method').selectOption('cardinal');
      await page.waitForFunction(() => location.hash.includes('method=cardinal'));
      expect(await page.evaluate(() => history.length)).toBe(startLength + 2);
      const afterSecond = await appState(page);
      expect(decodeHash(await page.evaluate(() => location.hash))).toEqual({ ok: true, state: afterSecond });

      await page.goBack();
      await page.waitForFunction(() => location.hash.includes('method=natural'));
      expect(await appState(page)).toEqual(afterFirst);
      await page.goBack();
      await page.waitForFunction(() => !location.hash.includes('-1.2,1.5'));
      expect(await appState(page)).toEqual(DEFAULT_STATE);
      await page.goForward();
      await page.waitForFunction(() => location.hash.includes('-1.2,1.5'));
      await page.goForward();
      await page.waitForFunction(() => location.hash.includes('method=cardinal'));
      expect(await appState(page)).toEqual(afterSecond);

      await page.reload();
      expect(await appState(page)).toEqual(afterSecond);

      // The same browser without a hash: the state saved in local storage.
      await passTime(page, 600);
      await page.goto(appUrl());
      expect(await appState(page)).toEqual(afterSecond);
    });
  });

  test('a link from the share control opens the state it was copied from', async () => {
    const permissions = { viewport: DESKTOP, permissions: ['clipboard-read', 'clipboard-write'] };
    await withPage({ url: encodeHash(SHARED_STATE), ...permissions }, async ({ page }) => {
      expect(await appState(page)).toEqual(SHARED_STATE);
      // Edit it, then share.
      const y3 = page.getByLabel('y of P3');
      await y3.fill('2.5');
      await y3.press('Enter');
      const edited = await appState(page);
      expect(edited.curve.points[3]).toEqual([4.5, 2.5]);
      await page.locator('[data-testid="share"] summary').click();
      await page.locator('[data-testid="share-link"]').click();
      await expect.poll(() => page.locator('[data-testid="share-status"]').textContent()).toBe('Copied the link.');
      const link = await page.evaluate(() => navigator.clipboard.readText());
      expect(new URL(link).origin).toBe(new URL(appUrl()).origin);

      await withPage({ url: link, viewport: DESKTOP }, async (opened) => {
        expect(await appState(opened.page)).toEqual(edited);
      });

      // The iframe snippet's embed.html opens the same state, locked when asked.
      await page.locator('[data-testid="share-locked"]').check();
      await page.locator('[data-testid="share-iframe"]').click();
      await expect.poll(() => page.locator('[data-testid="share-status"]').textContent()).toBe('Copied the iframe snippet.');
      const snippet = await page.evaluate(() => navigator.clipboard.readText());
      const src = (/<iframe src="([^"]*)"/.exec(snippet)?.[1] ?? '').replaceAll('&amp;', '&');
      expect(new URL(src).pathname).toBe('/embed.html');
      await withPage({ url: src, viewport: DESKTOP }, async (embedded) => {
        expect(await appState(embedded.page)).toEqual(edited);
        // Locked: the method cannot be changed.
        expect(await embedded.page.locator('[data-slot="controls"]').getByLabel('Method').isDisabled()).toBe(true);
      });
    });
  });

  test('without clipboard access the share control shows the text in a read-only field', async () => {
    await withPage({ viewport: DESKTOP }, async ({ page }) => {
      await appState(page);
      // No permission granted and the API removed: the fallback must carry the link.
      await page.evaluate(() => Object.defineProperty(navigator, 'clipboard', { value: undefined, configurable: true }));
      await page.locator('[data-testid="share"] summary').click();
      await page.locator('[data-testid="share-link"]').click();
      const field = page.locator('[data-testid="share-fallback"]');
      await field.waitFor();
      expect(await field.getAttribute('readonly')).not.toBeNull();
      const link = await field.inputValue();
      expect(decodeHash(new URL(link).hash)).toEqual({ ok: true, state: await appState(page) });
    });
  });
});

describe('hostile hashes', () => {
  const manyPoints = Array.from({ length: MAX_POINTS + 1 }, (_, i) => `${i},0`).join(';');
  const validHash = encodeHash(SHARED_STATE);
  const hostile: Record<string, string> = {
    'a script tag': `#v=1&points=${encodeURIComponent(`<script>${PWNED}</script>`)}`,
    'an image with onerror': `#v=1&method=${encodeURIComponent(`"><img src=x onerror="${PWNED}">`)}`,
    'an svg with onload, as a name': `#${encodeURIComponent(`<svg onload=${PWNED}>`)}=1`,
    'a javascript: URL': `#v=1&compare=${encodeURIComponent(`javascript:${PWNED}`)}`,
    'a huge number': '#v=1&tension=1e400',
    NaN: '#v=1&points=0,0;NaN,1;2,0',
    Infinity: '#v=1&alpha=Infinity',
    'more points than allowed': `#v=1&points=${manyPoints}`,
    'hundreds of kilobytes': `#v=1&points=${'9'.repeat(300_000)}`,
    'longer than any state': `#v=1&knots=${'1,'.repeat(MAX_HASH_LENGTH / 2 + 1)}`,
    'a truncated link': validHash.slice(0, Math.floor(validHash.length * 0.6)),
    'a broken escape': '#v=1&points=0,0%E0%A4%A',
    'a future version': '#v=2&points=0,0;1,1',
  };

  test.each(Object.entries(hostile))('%s: the page works, shows the message, runs nothing', async (_, hash) => {
    await withPage({ url: hash, viewport: DESKTOP }, async ({ page }) => {
      const dialogs: string[] = [];
      page.on('dialog', (dialog) => {
        dialogs.push(dialog.message());
        void dialog.dismiss();
      });
      expect(await appState(page)).toEqual(DEFAULT_STATE);
      const notice = page.locator(NOTICE);
      await notice.waitFor();
      const text = (await notice.textContent()) ?? '';
      expect(text).toContain('This link could not be opened.');
      expect(text).toContain(decodeHash(hash).ok ? 'unreachable' : (decodeHash(hash) as { message: string }).message);
      // Nothing of the hash became markup, and nothing ran.
      expect(await page.evaluate(() => (window as { __pwned?: number }).__pwned)).toBeUndefined();
      expect(await page.evaluate(() => document.querySelectorAll('img, svg, iframe, object, embed, script:not([src])').length)).toBe(0);
      expect(dialogs).toEqual([]);
      // The page still works: the canvas is drawn, an edit goes through, the notice dismisses.
      await page.locator(CANVAS).waitFor();
      const x0 = page.getByLabel('x of P0');
      await x0.fill('-2.5');
      await x0.press('Enter');
      expect((await appState(page)).curve.points[0]).toEqual([-2.5, -1]);
      await notice.getByRole('button', { name: 'Dismiss' }).click();
      expect(await page.locator(NOTICE).count()).toBe(0);
    });
  });

  test('a hostile hash typed in later leaves the curve as it was', async () => {
    await withPage({ url: encodeHash(SHARED_STATE), viewport: DESKTOP }, async ({ page }) => {
      expect(await appState(page)).toEqual(SHARED_STATE);
      await page.evaluate(
        (hash) => {
          location.hash = hash;
        },
        `#v=1&points=${encodeURIComponent(`<img src=x onerror=${PWNED}>`)}`,
      );
      await page.locator(NOTICE).waitFor();
      expect(await appState(page)).toEqual(SHARED_STATE);
      expect(await page.evaluate(() => (window as { __pwned?: number }).__pwned)).toBeUndefined();
    });
  });
});

describe('<spline-lab> elements', () => {
  const PAGE = 'test-pages/two-elements.html';

  test('two on one page are edited independently, and styles cross neither way', async () => {
    await withPage({ url: PAGE, viewport: { width: 1280, height: 1400 } }, async ({ page }) => {
      const first = await elementState(page, 'first');
      const second = await elementState(page, 'second');
      // The attributes, decoded as a link's settings would be.
      const declared = decodeSettings(
        [
          ['points', '0,0 1,2 3,1 4,3'],
          ['method', 'cardinal'],
          ['tension', '0.5'],
          ['panels', 'points,coefficients'],
        ],
        DEFAULT_STATE,
      );
      expect(declared.ok).toBe(true);
      expect({ ok: true, state: first }).toEqual(declared);
      expect(second.curve.family).toBe('natural');
      expect(second.curve.points).toEqual([
        [0, 0],
        [2, 1],
        [4, 0],
      ]);

      // Editing the first leaves the second alone, and the other way round.
      const firstX = page.locator('#first').getByLabel('x of P1');
      await firstX.fill('1.5');
      await firstX.press('Enter');
      expect((await elementState(page, 'first')).curve.points[1]).toEqual([1.5, 2]);
      expect(await elementState(page, 'second')).toEqual(second);
      await page.locator('#second').locator('[data-slot="controls"]').getByLabel('Method').selectOption('finite-difference');
      expect((await elementState(page, 'second')).curve.family).toBe('finite-difference');
      expect((await elementState(page, 'first')).curve.family).toBe('cardinal');
      // Undo in one is not undo in the other.
      await page.locator('#first').getByRole('button', { name: 'Undo' }).click();
      expect((await elementState(page, 'first')).curve.points[1]).toEqual([1, 2]);
      expect((await elementState(page, 'second')).curve.family).toBe('finite-difference');

      // The page's red Comic Sans with dashed borders does not reach inside; ours does not reach out.
      const inside = await page
        .locator('#first [data-slot="controls"] select')
        .first()
        .evaluate((select) => {
          const style = getComputedStyle(select);
          return { font: style.fontFamily, color: style.color, border: style.borderTopStyle };
        });
      expect(inside.font).not.toContain('Comic Sans');
      expect(inside.color).not.toBe('rgb(255, 0, 0)');
      expect(inside.border).not.toBe('dashed');
      const letterSpacing = await page
        .locator('#first [data-slot="controls"]')
        .evaluate((element) => getComputedStyle(element).letterSpacing);
      expect(letterSpacing).not.toBe('3px');
      const outside = await page
        .locator('.host-text')
        .evaluate((element) => ({ color: getComputedStyle(element).color, font: getComputedStyle(element).fontFamily }));
      expect(outside.color).toBe('rgb(0, 0, 255)');
      expect(outside.font).not.toContain('system-ui');
      expect(await page.evaluate(() => document.adoptedStyleSheets.length)).toBe(0);

      await page.screenshot({ path: join(ARTIFACTS_DIR, 'two-elements.png'), fullPage: true });
    });
  });

  test('attribute changes update the state; bad attributes show a message; removal destroys', async () => {
    await withPage({ url: PAGE, viewport: { width: 1280, height: 1400 } }, async ({ page }) => {
      await elementState(page, 'first');
      await page.evaluate(() => {
        const element = document.getElementById('first') as HTMLElement;
        element.setAttribute('tension', '0.8');
        element.setAttribute('closed', '');
      });
      await expect.poll(async () => (await elementState(page, 'first')).curve.tension).toBe(0.8);
      expect((await elementState(page, 'first')).curve.closed).toBe(true);

      await page.evaluate(
        (payload) => document.getElementById('second')?.setAttribute('method', payload),
        `<img src=x onerror="${PWNED}">`,
      );
      const notice = page.locator(`#second ${NOTICE}`);
      await notice.waitFor();
      expect(await notice.textContent()).toContain('could not be read');
      expect((await elementState(page, 'second')).curve.family).toBe('natural');
      expect(await page.evaluate(() => (window as { __pwned?: number }).__pwned)).toBeUndefined();

      // A new element with bad attributes from the start shows the default curve and the message.
      await page.evaluate(() => {
        const element = document.createElement('spline-lab');
        element.id = 'third';
        element.setAttribute('points', '0,0 1,NaN');
        document.body.append(element);
      });
      expect(await elementState(page, 'third')).toEqual(DEFAULT_STATE);
      expect(await page.locator(`#third ${NOTICE}`).textContent()).toContain('"points"');

      // `locked` remounts without the method control, keeping the state.
      const before = await elementState(page, 'first');
      await page.evaluate(() => document.getElementById('first')?.setAttribute('locked', ''));
      await expect.poll(() => page.locator('#first [data-slot="controls"]').getByLabel('Method').isDisabled()).toBe(true);
      expect(await elementState(page, 'first')).toEqual(before);

      const removed = await page.evaluate(() => {
        const element = document.getElementById('first') as HTMLElement & { lab: SplineLab | null };
        element.remove();
        return { lab: element.lab, children: element.shadowRoot?.querySelector('.spline-lab')?.childElementCount };
      });
      expect(removed).toEqual({ lab: null, children: 0 });
    });
  });
});

describe('embed.html in an iframe', () => {
  let hostDir: string;
  let host: { url: string; close(): Promise<void> };

  /**
   * The host page: another origin (a second server on another port; both on the loopback
   * address, since Chromium blocks public pages from framing local ones), with the iframe, and a
   * record of the messages it receives.
   */
  beforeAll(async () => {
    hostDir = await mkdtemp(join(tmpdir(), 'spline-lab-host-'));
    await writeFile(
      join(hostDir, 'host.html'),
      `<!doctype html><title>Host</title><script>window.messages = []; addEventListener('message', (event) => messages.push({ origin: event.origin, data: event.data })); const frame = document.createElement('iframe'); frame.id = 'frame'; frame.width = 900; frame.height = 500; frame.src = new URLSearchParams(location.search).get('src'); document.addEventListener('DOMContentLoaded', () => document.body.append(frame));</script>`,
    );
    // A course page made of the share control's iframe snippet, listener included.
    await writeFile(
      join(hostDir, 'snippet.html'),
      `<!doctype html><title>Course</title><h1>Lecture 7</h1>\n${iframeSnippet(new URL(appUrl()), SHARED_STATE, { locked: false })}`,
    );
    host = await startStaticServer({ root: hostDir });
  });

  afterAll(async () => {
    await host?.close();
    if (hostDir !== undefined) await rm(hostDir, { recursive: true, force: true });
  });

  /** Runs `body` on the host page with `src` in its iframe. */
  function withHost(src: string, body: (session: PageSession) => Promise<void>): Promise<void> {
    return withPage({ url: `${host.url}host.html?src=${encodeURIComponent(src)}`, viewport: DESKTOP }, body);
  }

  test('reports its height to the parent origin taken from the referrer, and answers requests', async () => {
    await withHost(appUrl(`embed.html${encodeHash(SHARED_STATE)}`), async ({ page }) => {
      await expect
        .poll(() => page.evaluate(() => (window as unknown as { messages: unknown[] }).messages.length), { timeout: 20_000 })
        .toBeGreaterThan(0);
      const messages = await page.evaluate(
        () => (window as unknown as { messages: { origin: string; data: { type: string; height: number } }[] }).messages,
      );
      const frame = page.frameLocator('#frame');
      const contentHeight = await frame.locator('html').evaluate((html) => Math.ceil(html.getBoundingClientRect().height));
      const last = messages.at(-1);
      expect(last?.origin).toBe(new URL(appUrl()).origin);
      expect(new URL(host.url).origin).not.toBe(new URL(appUrl()).origin);
      expect(last?.data).toEqual({ type: 'spline-lab:height', height: contentHeight });
      expect(contentHeight).toBeGreaterThan(200);
      expect(await frame.locator(CANVAS).count()).toBe(1);

      // The host sets the frame's height from the message; asking again gives the height again.
      const count = messages.length;
      await page.evaluate(() => {
        const iframe = document.getElementById('frame') as HTMLIFrameElement;
        iframe.contentWindow?.postMessage({ type: 'spline-lab:request-height' }, '*');
      });
      await expect.poll(() => page.evaluate(() => (window as unknown as { messages: unknown[] }).messages.length)).toBe(count + 1);
    });
  });

  test("the share control's iframe snippet, pasted into a page, takes the height of its content", async () => {
    await withPage({ url: `${host.url}snippet.html`, viewport: DESKTOP }, async ({ page }) => {
      const frame = page.frameLocator('iframe');
      await frame.locator(CANVAS).waitFor();
      const contentHeight = await frame.locator('html').evaluate((html) => Math.ceil(html.getBoundingClientRect().height));
      await expect.poll(() => page.locator('iframe').evaluate((iframe) => iframe.clientHeight)).toBe(contentHeight);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'iframe-snippet.png'), fullPage: true });
    });
  });

  test('results come from its own lab only: a result event dispatched in the frame posts nothing, an attempt posts one', async () => {
    const spec = { kind: 'coefficient', seed: 7 } as const;
    const core = await loadSplineCore();
    const [right = 0] = core.exerciseAnswer(spec);
    const diagnosis = core.gradeExercise(spec, String(right + 1)).slip?.code ?? null;
    await withHost(appUrl(`embed.html#exercise=${spec.kind},${spec.seed},3`), async ({ page }) => {
      const frame = page.frameLocator('#frame');
      await frame.locator('[data-testid="exercise-prompt"]').waitFor();
      const embed = page.frame({ url: /embed\.html/ });
      if (embed === null) throw new Error('the host page has no embed frame');
      // Anyone in the frame's document may dispatch the element's event: the embed does not hear it.
      await embed.evaluate(() => {
        const detail = { exercise: 'coefficient', seed: 7, correct: true, attempts: 1, answer: [0], diagnosis: null };
        document.dispatchEvent(new CustomEvent('spline-lab:result', { detail }));
        document.getElementById('spline-lab')?.dispatchEvent(new CustomEvent('spline-lab:result', { detail, bubbles: true }));
      });
      await frame.locator('[data-testid="exercise-answer"]').fill(String(right + 1));
      await frame.locator('[data-testid="exercise-check"]').click();
      const results = (): Promise<unknown[]> =>
        page.evaluate(() =>
          (window as unknown as { messages: { data: { type?: string } }[] }).messages
            .filter((message) => message.data?.type === 'spline-lab:result')
            .map((message) => message.data),
        );
      await expect.poll(async () => (await results()).length).toBeGreaterThan(0);
      await afterFrames(embed);
      await afterFrames(page);
      expect(await results()).toEqual([
        { type: 'spline-lab:result', exercise: 'coefficient', seed: 7, correct: false, attempts: 1, answer: [right + 1], diagnosis },
      ]);
    });
  });

  test('with ?parent= naming another origin, this host receives nothing', async () => {
    await withHost(
      appUrl(`embed.html?parent=${encodeURIComponent('https://elsewhere.test')}${encodeHash(SHARED_STATE)}`),
      async ({ page }) => {
        await page.frameLocator('#frame').locator(CANVAS).waitFor();
        // The embed posts its height when its resize observer first runs: a frame or two after
        // it is laid out; a message it sent would be here once the host has rendered after that.
        const embed = page.frame({ url: /embed\.html/ });
        if (embed === null) throw new Error('the host page has no embed frame');
        await afterFrames(embed);
        await afterFrames(page);
        expect(await page.evaluate(() => (window as unknown as { messages: unknown[] }).messages)).toEqual([]);
      },
    );
  });
});

describe('exports from the page', () => {
  test("CSV, JSON, LaTeX, PNG and SVG downloads parse back to the page's numbers", async () => {
    await withPage(
      { url: `${encodeHash(stateWith({ family: 'natural', end: 'clamped' }, SHARED_STATE))}`, viewport: DESKTOP, acceptDownloads: true },
      async ({ page }) => {
        await appState(page);
        // Open, the Share panel exports the system too: the frame after it solves with it.
        await page.locator('[data-testid="share"] summary').click();
        const frame = await page.evaluate(() => {
          const lab = (document.getElementById('spline-lab') as Lab).splineLab;
          lab.flush();
          const { solution } = lab.frame;
          return {
            coefficients: Array.from(solution.coefficients),
            slopes: Array.from(solution.slopes),
            knots: Array.from(solution.knots),
            diagonal: Array.from(solution.system?.diagonal ?? []),
            rhs: Array.from(solution.system?.rhs ?? []),
            bezier: Array.from(solution.bezier),
            canvas: (() => {
              const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement;
              return [canvas.width, canvas.height];
            })(),
          };
        });

        async function download(table: string, format: string): Promise<string> {
          await page.locator('[data-testid="export-table"]').selectOption(table);
          await page.locator('[data-testid="export-format"]').selectOption(format);
          const [file] = await Promise.all([page.waitForEvent('download'), page.locator('[data-testid="export-download"]').click()]);
          return (await downloaded(file)).toString('utf8');
        }

        const coefficientsCsv = (await download('coefficients', 'csv'))
          .trim()
          .split('\r\n')
          .slice(1)
          .map((line) => line.split(',').map(Number));
        expect(
          coefficientsCsv.flatMap(([, a0x = NaN, a1x = NaN, a2x = NaN, a3x = NaN, a0y = NaN, a1y = NaN, a2y = NaN, a3y = NaN]) => [
            a0x,
            a0y,
            a1x,
            a1y,
            a2x,
            a2y,
            a3x,
            a3y,
          ]),
        ).toEqual(frame.coefficients);

        const bezierCsv = (await download('bezier', 'csv'))
          .trim()
          .split('\r\n')
          .slice(1)
          .map((line) => line.split(',').map(Number));
        expect(bezierCsv.flatMap(([, ...points]) => points)).toEqual(frame.bezier);

        const slopesJson = JSON.parse(await download('slopes', 'json')) as { rows: { u: number; dx_du: number; dy_du: number }[] };
        expect(slopesJson.rows.flatMap((row) => [row.dx_du, row.dy_du])).toEqual(frame.slopes);
        expect(slopesJson.rows.map((row) => row.u)).toEqual(frame.knots);

        const systemCsv = (await download('system', 'csv'))
          .trim()
          .split('\r\n')
          .slice(1)
          .map((line) => line.split(',').map(Number));
        expect(systemCsv.map((row) => row[2])).toEqual(frame.diagonal);
        expect(systemCsv.flatMap((row) => [row[4], row[5]])).toEqual(frame.rhs);

        const latex = await download('coefficients', 'latex');
        expect(latex).toContain('\\begin{tabular}');
        const firstRow = latex.split('\n').find((line) => line.trim().startsWith('$0$')) ?? '';
        const a1x = Number(/\$([-\d.]+)\$/.exec(firstRow.split(' & ')[2] ?? '')?.[1]);
        expect(a1x).toBeCloseTo(frame.coefficients[2] ?? NaN, 4);

        const [png] = await Promise.all([page.waitForEvent('download'), page.locator('[data-testid="export-png"]').click()]);
        const pngBytes = await downloaded(png);
        expect(pngBytes.subarray(1, 4).toString('latin1')).toBe('PNG');
        expect([pngBytes.readUInt32BE(16), pngBytes.readUInt32BE(20)]).toEqual(frame.canvas);

        const [svg] = await Promise.all([page.waitForEvent('download'), page.locator('[data-testid="export-svg"]').click()]);
        const path = /<path d="([^"]*)"/.exec((await downloaded(svg)).toString('utf8'))?.[1] ?? '';
        const numbers = path.replace(/[MCZ]/g, ' ').trim().split(/\s+/).map(Number);
        // y is negated (SVG's y points down); + 0 turns -0 into the 0 the file writes.
        expect(numbers.slice(0, 2)).toEqual([frame.bezier[0], -(frame.bezier[1] ?? NaN) + 0]);
        expect(numbers.slice(-2)).toEqual([frame.bezier.at(-2), -(frame.bezier.at(-1) ?? NaN) + 0]);

        await page.locator('[data-testid="share"]').screenshot({ path: join(ARTIFACTS_DIR, 'share-panel.png') });
      },
    );
  });
});

describe('production builds', () => {
  let workDir: string;
  /** dist/ is built into a sub-path, to check that it works from any directory of a host. */
  const SUB_PATH = 'courses/numerics/spline-lab/';

  beforeAll(async () => {
    workDir = await mkdtemp(join(tmpdir(), 'spline-lab-dist-'));
    await cp(await builtApp(), join(workDir, SUB_PATH), { recursive: true });
  }, BUILD_TIMEOUT_MS);

  afterAll(async () => {
    if (workDir !== undefined) await rm(workDir, { recursive: true, force: true });
  });

  /** What a page of the CSP-served build gives: its session, its CSP violations and the Content-Types its .wasm came with. */
  interface CspSession extends PageSession {
    violations(): Promise<string[]>;
    readonly wasmTypes: string[];
  }

  /** Opens `url` of the CSP-served build, recording CSP violation events from the start, and runs `body` on it. */
  function withUnderCsp(
    url: string,
    body: (session: CspSession) => Promise<void>,
    setup?: (page: Page) => Promise<unknown>,
  ): Promise<void> {
    return withPage({ url: 'about:blank', viewport: DESKTOP, permissions: ['clipboard-read', 'clipboard-write'] }, async (opened) => {
      await opened.page.addInitScript(() => {
        const violations: string[] = [];
        (window as unknown as { cspViolations: string[] }).cspViolations = violations;
        document.addEventListener('securitypolicyviolation', (event) =>
          violations.push(`${event.violatedDirective}: ${event.blockedURI} ${event.sourceFile}:${event.lineNumber}`),
        );
      });
      const wasmTypes: string[] = [];
      opened.page.on('response', (response) => {
        if (response.url().endsWith('.wasm')) wasmTypes.push(response.headers()['content-type'] ?? '');
      });
      await setup?.(opened.page);
      await opened.page.goto(url, { waitUntil: 'load' });
      const violations = (): Promise<string[]> =>
        opened.page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations);
      await body({ ...opened, violations, wasmTypes });
    });
  }

  test('dist/ from a sub-path under the strict CSP: index.html with every panel, embed.html and the element', async () => {
    const host = await startStaticServer({ root: workDir, headers: { 'Content-Security-Policy': CSP } });
    try {
      const app = new URL(SUB_PATH, host.url).href;
      const allPanels: EditorState = stateWith(
        {
          panels: ['points', 'coefficients', 'matrix', 'stepper', 'plots'],
          step: { stage: 3, index: 1 },
        },
        SHARED_STATE,
      );
      await withUnderCsp(`${app}${encodeHash(allPanels)}`, async (index) => {
        expect(await appState(index.page)).toEqual(allPanels);
        await index.page.locator('[data-testid="share"] summary').click();
        await index.page.waitForLoadState('networkidle');
        await index.page.screenshot({ path: join(ARTIFACTS_DIR, 'dist-csp.png') });
        expect(await index.violations()).toEqual([]);
        expect(index.errors).toEqual([]);
        // The first screen's wasm module and the exercises' (fetched after the first frame).
        expect(index.wasmTypes).toEqual(['application/wasm', 'application/wasm']);
        // The icon the pages link is in the build, beside them (no /favicon.ico request, no 404).
        const icon = await index.page.locator('link[rel="icon"]').evaluate((link) => (link as HTMLLinkElement).href);
        expect(icon).toBe(`${app}favicon.svg`);
        expect((await index.page.request.get(icon)).status()).toBe(200);

        // The element snippet, pasted into a page of the same host, shows the same state.
        await index.page.locator('[data-testid="share-element"]').click();
        await expect.poll(() => index.page.locator('[data-testid="share-status"]').textContent()).toBe('Copied the <spline-lab> snippet.');
        const snippet = await index.page.evaluate(() => navigator.clipboard.readText());
        expect(snippet).toContain(`src="${app}spline-lab.js"`);
        const coursePage = new URL('course-page.html', host.url).href;
        await withUnderCsp(
          coursePage,
          async (element) => {
            expect(await elementState(element.page, 'lab')).toEqual(allPanels);
            await element.page.waitForLoadState('networkidle');
            expect(await element.violations()).toEqual([]);
          },
          (page) =>
            page.context().route(coursePage, (route) =>
              route.fulfill({
                contentType: 'text/html',
                headers: { 'Content-Security-Policy': CSP },
                body: `<!doctype html><title>Course</title><h1>Lecture 7</h1>\n${snippet.replace('<spline-lab', '<spline-lab id="lab"')}`,
              }),
            ),
        );
      });

      await withUnderCsp(`${app}embed.html?locked${encodeHash(SHARED_STATE)}`, async (embed) => {
        expect(await appState(embed.page)).toEqual(SHARED_STATE);
        await embed.page.waitForLoadState('networkidle');
        expect(await embed.violations()).toEqual([]);
      });

      const html = await readFile(join(workDir, SUB_PATH, 'index.html'), 'utf8');
      expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/);
      expect(html).not.toMatch(/<style|style="/);
    } finally {
      await host.close();
    }
  });

  test(
    'the single file works from file://, fetching nothing',
    async () => {
      const file = join(workDir, 'single', 'spline-lab.html');
      const result = spawnSync(process.execPath, [join(REPO_ROOT, 'scripts', 'build-single.mjs'), '--out', file], {
        encoding: 'utf8',
        timeout: BUILD_TIMEOUT_MS,
      });
      expect(result.status, result.stderr).toBe(0);
      const url = `${pathToFileURL(file).href}${encodeHash(SHARED_STATE)}`;
      await withPage({ url: 'about:blank', viewport: DESKTOP }, async (opened) => {
        const requests: string[] = [];
        opened.page.on('request', (request) => requests.push(request.url().slice(0, 40)));
        await opened.page.goto(url, { waitUntil: 'load' });
        await opened.page.locator(CANVAS).waitFor();
        // The file a student opens has no test hook (test-hook.ts: only the dev server and HOOK_MODE
        // builds): the link's state is read from the points table it shows.
        const points = opened.page.locator('[data-testid="points"]');
        await points.getByLabel('x of P0', { exact: true }).waitFor();
        expect(await opened.page.evaluate(() => 'splineLab' in (document.getElementById('spline-lab') ?? {}))).toBe(false);
        const shown = await Promise.all(
          SHARED_STATE.curve.points.map(async (_, index) =>
            Promise.all(
              ['x', 'y'].map(async (axis) => Number(await points.getByLabel(`${axis} of P${index}`, { exact: true }).inputValue())),
            ),
          ),
        );
        for (const [index, [x, y]] of SHARED_STATE.curve.points.entries()) {
          expect(shown[index]?.[0]).toBeCloseTo(x, 3);
          expect(shown[index]?.[1]).toBeCloseTo(y, 3);
        }
        expect(requests.filter((request) => !request.startsWith('file:') && !request.startsWith('data:'))).toEqual([]);
        // The icon is in the file too, as a data: URL.
        expect(await opened.page.locator('link[rel="icon"]').getAttribute('href')).toMatch(/^data:image\/svg\+xml;base64,/);
        // The stepper's formulas (KaTeX, its fonts inlined) render from the file too.
        await opened.page.locator('[data-slot="stepper"] button').first().click();
        await opened.page.locator('[data-slot="stepper"] .katex').first().waitFor();
        const katexFonts = await opened.page.evaluate(async () => {
          await document.fonts.ready;
          return [...document.fonts].filter((font) => font.family.includes('KaTeX') && font.status === 'loaded').length;
        });
        expect(katexFonts).toBeGreaterThan(0);
        await opened.page.screenshot({ path: join(ARTIFACTS_DIR, 'single-file.png') });
      });
    },
    BUILD_TIMEOUT_MS,
  );
});
