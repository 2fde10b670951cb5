/**
 * What a first visit fetches (issue 26): until it draws its first curve, the page fetches one
 * language and none of the views loaded after the first paint (app/views.ts, lazyView); those
 * follow at once after it, the other language never. Counted on the production build, by the
 * page's own clock (its resource timing against the first curve's performance mark), as
 * `npm run size` counts.
 *
 * And what a chunk that does not arrive does: while a view's chunk is on its way its slot says
 * so; if it cannot be fetched the slot says, in the page's language, what is missing, and the
 * first curve, the other views and the editing go on. A language whose words cannot be fetched
 * leaves the page in English with a notice that says so.
 */
import { readdir } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import { FIRST_CURVE_MARK } from '../../web/src/app/mount';
import { english, loadLanguage, type MessageKey, type Translator } from '../../web/src/messages';
import { appState, appUrl, builtApp, curvePixelCount, type PageSession, REPO_ROOT, startStaticServer, withPage } from './harness';

const CANVAS = '[data-testid="spline-canvas"]';
const NOTICE = '[data-testid="link-error"]';
const PLACEHOLDER = '[data-testid="lazy-view"]';
/** What Chromium reports for a blocked fetch. */
const BLOCKED_FETCH = [/Failed to load resource/, /ERR_FAILED/, /Failed to fetch dynamically imported module/];

/** The modules app/views.ts loads after the first paint, with the parts their slots name. */
const LAZY_VIEWS = {
  'points-panel': 'lazy.part.points',
  'coefficients-panel': 'lazy.part.coefficients',
  'matrix-panel': 'lazy.part.matrix',
  'stepper-panel': 'lazy.part.stepper',
  'plots-panel': 'lazy.part.plots',
  'forms-panel': 'lazy.part.forms',
  'bspline-panel': 'lazy.part.bspline',
  'share-panel': 'lazy.part.share',
  'description-view': 'lazy.part.description',
  'audio-view': 'lazy.part.audio',
  'exercise-view': 'lazy.part.exercise',
  'assignment-view': 'lazy.part.assignment',
} as const satisfies Record<string, MessageKey>;
/** The other chunks a first visit leaves for later: the later views' sheets and the second module's glue. */
const LATER_CHUNKS = ['later-styles', 'spline_later_wasm'];

/**
 * The address of module `name` (a file's name without its extension) as the page fetches it:
 * `/…/name.ts` from the dev server, `assets/name-HASH.js` from a build.
 */
function moduleAddress(name: string): RegExp {
  return new RegExp(`/(?:${name}\\.(?:ts|js)|assets/${name}-[\\w-]+\\.js)(?:\\?[^/]*)?$`);
}

/** The French catalogue's address. */
const FRENCH = moduleAddress('fr');

/** What the page fetched before its first curve was drawn and after (until now), by the page's own clock. */
async function fetchedAroundFirstCurve(page: Page): Promise<{ before: string[]; after: string[] }> {
  await page.waitForFunction((mark) => performance.getEntriesByName(mark).length > 0, FIRST_CURVE_MARK);
  return page.evaluate((mark) => {
    const markedAt = performance.getEntriesByName(mark)[0]?.startTime ?? 0;
    const resources = performance.getEntriesByType('resource') as PerformanceResourceTiming[];
    return {
      before: resources.filter((entry) => entry.startTime < markedAt).map((entry) => entry.name),
      after: resources.filter((entry) => entry.startTime >= markedAt).map((entry) => entry.name),
    };
  }, FIRST_CURVE_MARK);
}

/** The addresses among `addresses` that are one of the `modules`. */
function fetchedOf(addresses: readonly string[], modules: readonly string[]): string[] {
  return modules.filter((name) => addresses.some((address) => moduleAddress(name).test(address)));
}

/** Opens `path` of the production build (the test hook in) on a static server, with room for every resource timing. */
async function withBuild(path: string, run: (session: PageSession) => Promise<void>): Promise<void> {
  const site = await startStaticServer({ root: await builtApp() });
  try {
    await withPage({ url: 'about:blank' }, async (session) => {
      await session.context.addInitScript(() => performance.setResourceTimingBufferSize(10_000));
      await session.page.goto(`${site.url}${path}`, { waitUntil: 'load' });
      await run(session);
    });
  } finally {
    await site.close();
  }
}

/**
 * Opens `address` of the app with the fetches of `blocked` failing (or held until `release` is
 * called, with `hold`), once the canvas is there.
 */
async function withBlocked(
  address: string,
  blocked: readonly RegExp[],
  run: (session: PageSession, release: () => void) => Promise<void>,
  hold = false,
): Promise<void> {
  await withPage({ url: 'about:blank', expectErrors: BLOCKED_FETCH }, async (session) => {
    let release = (): void => undefined;
    const held = new Promise<void>((resolve) => {
      release = resolve;
    });
    for (const pattern of blocked) {
      await session.context.route(pattern, async (route) => {
        if (!hold) return route.abort('failed');
        await held;
        return route.continue();
      });
    }
    await session.page.goto(appUrl(address), { waitUntil: 'load' });
    await session.page.locator(CANVAS).waitFor();
    await run(session, release);
  });
}

/** The slot's sentence for a view that could not be fetched, in `t`'s language. */
function missingText(t: Translator, part: MessageKey): string {
  return t('lazy.missing', { part: t(part) });
}

/** The first point moved with the keyboard on the canvas (] selects it, → moves it right), and the curve still drawn. */
async function expectEditing(page: Page): Promise<void> {
  const before = await appState(page);
  await page.locator(CANVAS).focus();
  await page.keyboard.press(']');
  await page.keyboard.press('ArrowRight');
  const after = await appState(page);
  expect(after.curve.points[0]?.[0]).toBeGreaterThan(before.curve.points[0]?.[0] ?? Number.POSITIVE_INFINITY);
  expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
}

describe('a first visit fetches what the first screen needs', () => {
  test('no other language and no later view before the first curve; the later views right after it, French never', async () => {
    await withBuild('', async ({ page }) => {
      const { before } = await fetchedAroundFirstCurve(page);
      expect(fetchedOf(before, [...Object.keys(LAZY_VIEWS), ...LATER_CHUNKS])).toEqual([]);
      expect(before.filter((address) => FRENCH.test(address))).toEqual([]);
      // The page's own scripts before it: the entry and the app chunk, nothing else.
      expect(
        before.filter((address) => address.endsWith('.js')).map((address) => new URL(address).pathname.replace(/-[\w-]+\.js$/, '')),
      ).toEqual(['/assets/index', '/assets/app']);
      await appState(page); // the hook comes once every later view is mounted
      const { after } = await fetchedAroundFirstCurve(page);
      expect(fetchedOf(after, Object.keys(LAZY_VIEWS)).sort()).toEqual(Object.keys(LAZY_VIEWS).sort());
      expect(after.filter((address) => FRENCH.test(address))).toEqual([]);
      expect(await page.locator(PLACEHOLDER).count()).toBe(0);
      // Every sheet of web/src is adopted once: the first screen's and, with the later views, theirs.
      const sheets = (await readdir(join(REPO_ROOT, 'web', 'src'), { recursive: true })).filter((file) => file.endsWith('.css'));
      expect(await page.evaluate(() => document.adoptedStyleSheets.length)).toBe(sheets.length);
    });
  });

  test('a French page fetches French before its first curve, and speaks it', async () => {
    await withBuild('?lang=fr', async ({ page }) => {
      const { before } = await fetchedAroundFirstCurve(page);
      expect(before.filter((address) => FRENCH.test(address))).toHaveLength(1);
      expect(fetchedOf(before, Object.keys(LAZY_VIEWS))).toEqual([]);
      await appState(page);
      const french = await loadLanguage('fr');
      expect(await page.getByRole('button', { name: french('points.title'), exact: true }).count()).toBe(1);
      expect(await page.locator('html').getAttribute('lang')).toBe('fr');
    });
  });
});

describe('a later view on its way, or missing', () => {
  test('while its chunk is held, the slot says it is loading; then the view is there', async () => {
    await withBlocked(
      '',
      [moduleAddress('stepper-panel')],
      async ({ page }, release) => {
        const slot = page.locator(`[data-slot="stepper"] ${PLACEHOLDER}`);
        await expect.poll(() => slot.innerText()).toBe(english('lazy.loading', { part: english('lazy.part.stepper') }));
        expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
        release();
        await page.getByRole('button', { name: english('stepper.title'), exact: true }).waitFor();
        expect(await page.locator(`[data-slot="stepper"] ${PLACEHOLDER}`).count()).toBe(0);
      },
      true,
    );
  });

  test('a chunk that fails: its slot says what is missing, the other views and the editing go on', async () => {
    await withBlocked('', [moduleAddress('stepper-panel'), moduleAddress('share-panel')], async ({ page }) => {
      for (const [slot, part] of [
        ['stepper', 'lazy.part.stepper'],
        ['share', 'lazy.part.share'],
      ] as const) {
        const placeholder = page.locator(`[data-slot="${slot}"] ${PLACEHOLDER}`);
        await expect.poll(() => placeholder.innerText()).toBe(missingText(english, part));
        expect(await placeholder.getAttribute('role')).toBe('alert');
      }
      // The first curve, the other panels (the coefficients read the first screen's module) and the editor.
      expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
      await appState(page);
      expect(await page.locator('[data-testid="coefficients"] td').count()).toBeGreaterThan(0);
      await expectEditing(page);
    });
  });

  test('in French, the slot says it in French', async () => {
    const french = await loadLanguage('fr');
    await withBlocked('?lang=fr', [moduleAddress('points-panel')], async ({ page }) => {
      const placeholder = page.locator(`[data-slot="points"] ${PLACEHOLDER}`);
      await expect.poll(() => placeholder.innerText()).toBe(missingText(french, 'lazy.part.points'));
      expect(await curvePixelCount(page.locator(CANVAS))).toBeGreaterThan(0);
    });
  });

  test('French words that cannot be fetched: the page speaks English, says so, and edits', async () => {
    await withBlocked('?lang=fr', [FRENCH], async ({ page }) => {
      const notice = page.locator(NOTICE);
      await notice.waitFor();
      expect(await notice.innerText()).toContain(english('language.missing', { language: english('language.name.fr') }));
      await appState(page);
      expect(await page.locator('html').getAttribute('lang')).toBe('en');
      expect(await page.getByRole('button', { name: english('points.title'), exact: true }).count()).toBe(1);
      await expectEditing(page);
    });
  });
});
