/**
 * The canvas first (issue 22), measured in Chromium at the screens students use:
 *   - laptops (1366×768, 1280×720, 1536×864), on a first visit with the help line shown, in English
 *     and French: the canvas is at least 55 % of the viewport's width and height and all of it on
 *     the first screen; a phone (390×844): the full width, at least 40 % of the height, on screen;
 *   - the curve in view: its own bounding box, from an independent solve and the core's samples in
 *     Node, mapped through the page's view transform, lies inside the canvas with a margin, after
 *     the first frame, a link, an element's attributes, points set from outside (as the widget's
 *     kernel sets them) and Fit; the zoom buttons cover no point;
 *   - a course page's 660 px column (at most 900 px tall, the panels as tabs) and a reveal.js
 *     slide's geometry, in English and French (the browser's language), `welcome="false"`,
 *     `panels=""`, `--sl-height`;
 *   - nothing overlaps: the rows of the main column (the canvas's legend, the knot line, the overlay
 *     and compare row), French at 1366×768 with every overlay on, the labels of different overlays;
 *   - presentation mode on 1920×1080, in English and French: the canvas at least 80 % of the width and height.
 * Screenshots go to tests/artifacts/; with UPDATE_SCREENSHOTS=1 the laptop and phone ones also
 * replace the README's (docs/screenshots/editor-laptop.png, editor-phone.png).
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import { loadSplineCore, type SplineCore } from '../../web/src/core';
import { DEFAULT_STATE, type EditorState, toSplineInput } from '../../web/src/state/state';
import { encodeHash } from '../../web/src/state/url';
import { stateWith } from '../state-fixture';
import { ARTIFACTS_DIR, appState, REPO_ROOT, withPage } from './harness';

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

const LAPTOPS = [
  { width: 1366, height: 768 },
  { width: 1280, height: 720 },
  { width: 1536, height: 864 },
] as const;
const PHONE = { width: 390, height: 844 } as const;
const LANGUAGES = ['en', 'fr'] as const;
/** The shares of the viewport the issue asks the canvas for. */
const LAPTOP_SHARE = 0.55;
const PHONE_HEIGHT_SHARE = 0.4;
const PRESENTATION_SHARE = 0.8;
/** Pixels the curve keeps from the canvas's edges after a fit (the fit keeps 36 around what it frames). */
const CURVE_MARGIN_PX = 8;
/** Samples per interval of the curve's own bounding box. */
const SAMPLES_PER_INTERVAL = 64;
const COURSE_PAGE = 'test-pages/course-column.html';
const SLIDE_PAGE = 'test-pages/slide.html';
const COURSE_COLUMN_MAX_HEIGHT = 900;
const UPDATE_SCREENSHOTS = process.env.UPDATE_SCREENSHOTS === '1';

interface Box {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

/** What the page shows of one app, in viewport CSS pixels: the canvas, its view transform, the boxes to check. */
interface Layout {
  readonly canvas: Box;
  readonly transform: { readonly scale: number; readonly offsetX: number; readonly offsetY: number };
  readonly drawingScale: number;
  readonly tools: readonly Box[];
  /** The main column's rows and the pieces of the canvas view, by name. */
  readonly rows: Readonly<Record<string, Box>>;
  readonly root: Box;
  readonly labels: Readonly<Record<string, readonly Box[]>>;
  readonly helpShown: boolean;
}

/** The layout of the app of `host` (an element's selector; the page's #spline-lab when absent). */
function layoutOf(page: Page, host: string | null = null): Promise<Layout> {
  return page.evaluate((hostSelector) => {
    const scope: ParentNode = hostSelector === null ? document : (document.querySelector(hostSelector)?.shadowRoot as ShadowRoot);
    const box = (element: Element): Box => {
      const { left, top, width, height } = element.getBoundingClientRect();
      return { left, top, width, height };
    };
    const canvas = scope.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & {
      viewTransform: { scale: number; offsetX: number; offsetY: number };
      drawingScale: number;
      labelBoxes?: Record<string, Box[]>;
    };
    const root = scope.querySelector('.spline-lab') as HTMLElement;
    const rows: Record<string, Box> = {};
    for (const slot of root.querySelectorAll(':scope > [data-slot]')) {
      const element = slot as HTMLElement;
      if (element.getBoundingClientRect().height > 0) rows[element.dataset.slot ?? ''] = box(element);
    }
    const side = root.querySelector(':scope > [data-region="side"]');
    if (side !== null && side.getBoundingClientRect().height > 0) rows.side = box(side);
    for (const [name, selector] of [
      ['canvas surface', '.sl-canvas'],
      ['canvas strip', '.sl-canvas-strip'],
    ] as const) {
      const element = root.querySelector(selector);
      if (element !== null) rows[name] = box(element);
    }
    const { scale, offsetX, offsetY } = canvas.viewTransform;
    return {
      canvas: box(canvas),
      transform: { scale, offsetX, offsetY },
      drawingScale: canvas.drawingScale,
      tools: [...root.querySelectorAll('.sl-canvas-tool')].map(box),
      rows,
      root: box(root),
      labels: canvas.labelBoxes ?? {},
      helpShown: root.querySelector('[data-testid="help"]') !== null,
    };
  }, host);
}

/** The curve's own bounding box in world coordinates: an independent solve of `state`, sampled by the core. */
function curveBounds(state: EditorState): { minX: number; minY: number; maxX: number; maxY: number } {
  const solver = core.solver();
  const samples = solver.solve(toSplineInput(state.curve)).sample(SAMPLES_PER_INTERVAL).value;
  solver.release();
  let [minX, minY, maxX, maxY] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let k = 0; k + 1 < samples.length; k += 2) {
    const [x, y] = [samples[k] as number, samples[k + 1] as number];
    [minX, maxX, minY, maxY] = [Math.min(minX, x), Math.max(maxX, x), Math.min(minY, y), Math.max(maxY, y)];
  }
  return { minX, minY, maxX, maxY };
}

/** Fails unless the curve of `state` lies inside the canvas of `layout`, CURVE_MARGIN_PX from its edges. */
function expectCurveInside(layout: Layout, state: EditorState, what: string): void {
  const { minX, minY, maxX, maxY } = curveBounds(state);
  const { scale, offsetX, offsetY } = layout.transform;
  const zoom = layout.drawingScale;
  const [left, right] = [minX * scale + offsetX, maxX * scale + offsetX].map((x) => x * zoom) as [number, number];
  const [top, bottom] = [offsetY - maxY * scale, offsetY - minY * scale].map((y) => y * zoom) as [number, number];
  const { width, height } = layout.canvas;
  expect(left, `${what}: the curve's left edge`).toBeGreaterThanOrEqual(CURVE_MARGIN_PX);
  expect(top, `${what}: the curve's top edge`).toBeGreaterThanOrEqual(CURVE_MARGIN_PX);
  expect(right, `${what}: the curve's right edge`).toBeLessThanOrEqual(width - CURVE_MARGIN_PX);
  expect(bottom, `${what}: the curve's bottom edge`).toBeLessThanOrEqual(height - CURVE_MARGIN_PX);
}

/** Fails if a zoom button covers one of the state's points. */
function expectToolsCoverNoPoint(layout: Layout, state: EditorState, what: string): void {
  const { scale, offsetX, offsetY } = layout.transform;
  for (const [index, [x, y]] of state.curve.points.entries()) {
    const px = layout.canvas.left + (x * scale + offsetX) * layout.drawingScale;
    const py = layout.canvas.top + (offsetY - y * scale) * layout.drawingScale;
    for (const tool of layout.tools) {
      const covered = px >= tool.left && px <= tool.left + tool.width && py >= tool.top && py <= tool.top + tool.height;
      expect(covered, `${what}: a zoom button covers P${index}`).toBe(false);
    }
  }
}

function overlap(a: Box, b: Box): boolean {
  const EPSILON = 0.5;
  return (
    a.left + EPSILON < b.left + b.width &&
    b.left + EPSILON < a.left + a.width &&
    a.top + EPSILON < b.top + b.height &&
    b.top + EPSILON < a.top + a.height
  );
}

/** Fails if two of the main column's rows overlap, or a row leaves the app's box. */
function expectRowsApart(layout: Layout, what: string): void {
  const rows = Object.entries(layout.rows).filter(([name]) => name !== 'canvas surface' && name !== 'canvas strip');
  for (const [k, [name, row]] of rows.entries()) {
    for (const [other, otherRow] of rows.slice(k + 1)) expect(overlap(row, otherRow), `${what}: ${name} overlaps ${other}`).toBe(false);
    expect(row.top + row.height, `${what}: ${name} ends inside the app`).toBeLessThanOrEqual(layout.root.top + layout.root.height + 0.5);
  }
  const { canvas: slot } = layout.rows;
  for (const piece of ['canvas surface', 'canvas strip']) {
    const box = layout.rows[piece];
    if (box === undefined || slot === undefined) continue;
    expect(box.top + box.height, `${what}: the ${piece} stays in the canvas's row`).toBeLessThanOrEqual(slot.top + slot.height + 0.5);
  }
  const surface = layout.rows['canvas surface'];
  const strip = layout.rows['canvas strip'];
  if (surface !== undefined && strip !== undefined) expect(overlap(surface, strip), `${what}: the legend is over the canvas`).toBe(false);
}

/** The browser's language for each of the app's: an element without `lang` speaks the browser's. */
const LOCALES = { en: 'en-US', fr: 'fr-FR' } as const;

/**
 * Opens the app at `path` with a fresh context (a first visit) at `viewport`, the browser's
 * language `language`'s, then runs `run`.
 */
function firstVisit(
  path: string,
  viewport: { width: number; height: number },
  run: (page: Page) => Promise<void>,
  language: (typeof LANGUAGES)[number] = 'en',
): Promise<void> {
  return withPage({ url: path, viewport, locale: LOCALES[language] }, async ({ page }) => {
    await page.locator('[data-testid="spline-canvas"]').first().waitFor();
    await run(page);
  });
}

/** Fails unless the app in `host` speaks `language` (its Settings menu's name). */
async function expectLanguage(page: Page, host: string, language: (typeof LANGUAGES)[number]): Promise<void> {
  const settings = page.locator(`${host} [data-testid="controls-settings"]`).first();
  await expect.poll(() => settings.innerText()).toMatch(language === 'fr' ? /Réglages/ : /Settings/);
}

/** The page's app rendered at once (its store's state). */
async function pageState(page: Page): Promise<EditorState> {
  return appState(page);
}

describe('the canvas takes the screen', () => {
  for (const language of LANGUAGES) {
    for (const viewport of LAPTOPS) {
      test(`${viewport.width}×${viewport.height}, ${language}: at least 55 % of the width and height, on the first screen, the curve in it`, async () => {
        await firstVisit(`?lang=${language}`, viewport, async (page) => {
          const state = await pageState(page);
          const layout = await layoutOf(page);
          const { canvas } = layout;
          expect(layout.helpShown, 'the help line is shown').toBe(true);
          expect(canvas.width / viewport.width, 'the canvas’s share of the width').toBeGreaterThanOrEqual(LAPTOP_SHARE);
          expect(canvas.height / viewport.height, 'the canvas’s share of the height').toBeGreaterThanOrEqual(LAPTOP_SHARE);
          expect(canvas.top).toBeGreaterThanOrEqual(0);
          expect(canvas.top + canvas.height, 'the canvas ends on the first screen').toBeLessThanOrEqual(viewport.height);
          expectCurveInside(layout, state, 'the first frame');
          expectToolsCoverNoPoint(layout, state, 'the first frame');
          expectRowsApart(layout, `${viewport.width}×${viewport.height} ${language}`);
          // The side column scrolls on its own: the page itself does not scroll.
          expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(viewport.height);
          console.info(`canvas at ${viewport.width}×${viewport.height} ${language}: ${JSON.stringify(canvas)}`);
          if (viewport.width === 1366 && language === 'en') {
            await page.screenshot({ path: join(ARTIFACTS_DIR, 'layout-laptop.png') });
            if (UPDATE_SCREENSHOTS) await page.screenshot({ path: join(REPO_ROOT, 'docs', 'screenshots', 'editor-laptop.png') });
          }
        });
      });
    }

    test(`390×844, ${language}: the full width, at least 40 % of the height, on the first screen; the points table fits`, async () => {
      await firstVisit(`?lang=${language}`, PHONE, async (page) => {
        const state = await pageState(page);
        const layout = await layoutOf(page);
        const { canvas, root } = layout;
        expect(layout.helpShown).toBe(true);
        // The full width: the app's own padding and the canvas's border aside.
        expect(canvas.width, 'the canvas spans the app').toBeGreaterThanOrEqual(root.width - 2 * 12);
        expect(canvas.height / PHONE.height).toBeGreaterThanOrEqual(PHONE_HEIGHT_SHARE);
        expect(canvas.top + canvas.height, 'the canvas ends on the first screen').toBeLessThanOrEqual(PHONE.height);
        expectCurveInside(layout, state, 'the phone’s first frame');
        expectToolsCoverNoPoint(layout, state, 'the phone’s first frame');
        expectRowsApart(layout, `phone ${language}`);
        // The panels are tabs under the canvas: one body shown; the points table without sideways scrolling.
        expect(await page.locator('[data-region="side"] .sl-panel__body:visible').count()).toBe(1);
        const table = await page
          .locator('[data-testid="points"] .sl-points-table-scroller')
          .evaluate((scroller) => ({ client: scroller.clientWidth, scroll: scroller.scrollWidth }));
        expect(table.scroll, 'the points table needs no sideways scrolling').toBeLessThanOrEqual(table.client);
        if (language === 'en') {
          await page.screenshot({ path: join(ARTIFACTS_DIR, 'layout-phone.png') });
          if (UPDATE_SCREENSHOTS) await page.screenshot({ path: join(REPO_ROOT, 'docs', 'screenshots', 'editor-phone.png') });
        }
      });
    });
  }

  test('on a phone a tab shows its panel alone', async () => {
    await firstVisit('', PHONE, async (page) => {
      await page.getByRole('button', { name: 'Coefficients', exact: true }).click();
      expect((await pageState(page)).view.panels).toEqual(['coefficients']);
      expect(await page.locator('[data-testid="coefficients"] .sl-panel__body').isVisible()).toBe(true);
      expect(await page.locator('[data-region="side"] .sl-panel__body:visible').count()).toBe(1);
    });
  });

  test.each(LANGUAGES)(
    'presentation mode on a 1920×1080 projector, %s: the canvas at least 80 % of the width and height',
    async (language) => {
      await firstVisit(`?lang=${language}${encodeHash(stateWith({ present: true }))}`, { width: 1920, height: 1080 }, async (page) => {
        const state = await pageState(page);
        await expect
          .poll(async () => {
            const { canvas } = await layoutOf(page);
            return Math.min(canvas.width / 1920, canvas.height / 1080);
          })
          .toBeGreaterThanOrEqual(PRESENTATION_SHARE);
        const layout = await layoutOf(page);
        expectCurveInside(layout, state, 'presentation mode');
        console.info(`canvas presenting at 1920×1080 ${language}: ${JSON.stringify(layout.canvas)}`);
      });
    },
  );
});

describe('the curve is in view', () => {
  /** Points far from the default ones, with a curve that reaches beyond them (a natural spline's overshoot). */
  const FAR: EditorState = stateWith({
    points: [
      [100, 40],
      [130, 95],
      [135, 20],
      [170, 60],
    ],
    knots: [0, 1, 2, 3],
  });

  test('a link and Fit frame the whole curve; the zoom buttons cover no point', async () => {
    await firstVisit(encodeHash(FAR), { width: 1366, height: 768 }, async (page) => {
      expectCurveInside(await layoutOf(page), FAR, 'a link');
      const zoomIn = page.getByRole('button', { name: 'Zoom in' });
      for (let k = 0; k < 4; k++) await zoomIn.click();
      await page.getByRole('button', { name: 'Fit the view to the points' }).click();
      const layout = await layoutOf(page);
      expectCurveInside(layout, FAR, 'Fit');
      expectToolsCoverNoPoint(layout, FAR, 'Fit');
    });
  });

  test('points set from outside the canvas (as the widget’s kernel sets them) are framed, also when they come before the canvas has a size', async () => {
    await firstVisit(COURSE_PAGE, { width: 1280, height: 800 }, async (page) => {
      await page.waitForFunction(() => document.querySelector('spline-lab')?.lab != null);
      const set = (points: readonly (readonly [number, number])[]) =>
        page.evaluate((next) => {
          const lab = (
            document.querySelector('#lab') as HTMLElement & {
              lab: { store: { update(edit: (s: { curve: object }) => object): void }; flush(): void };
            }
          ).lab;
          lab.store.update((state) => ({ ...state, curve: { ...state.curve, points: next, knots: next.map((_, i) => i) } }));
          lab.flush();
        }, points);
      await set(FAR.curve.points);
      expectCurveInside(await layoutOf(page, '#lab'), FAR, 'points set on a shown element');

      // An element that is not laid out yet (a notebook's output before it is attached): its points
      // change, then it is shown.
      await page.evaluate(() => {
        const hidden = document.createElement('div');
        hidden.id = 'later';
        hidden.hidden = true;
        hidden.innerHTML = '<spline-lab id="second"></spline-lab>';
        document.querySelector('main')?.append(hidden);
      });
      await page.waitForFunction(() => (document.querySelector('#second') as HTMLElement & { lab?: unknown }).lab != null);
      await page.evaluate((next) => {
        const lab = (
          document.querySelector('#second') as HTMLElement & {
            lab: { store: { update(edit: (s: { curve: object }) => object): void }; flush(): void };
          }
        ).lab;
        lab.store.update((state) => ({ ...state, curve: { ...state.curve, points: next, knots: next.map((_, i) => i) } }));
        lab.flush();
        (document.getElementById('later') as HTMLElement).hidden = false;
      }, FAR.curve.points);
      await page.locator('#second [data-testid="spline-canvas"]').waitFor();
      await expect.poll(async () => (await layoutOf(page, '#second')).canvas.width).toBeGreaterThan(0);
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      expectCurveInside(await layoutOf(page, '#second'), FAR, 'points set before the element had a size');
    });
  });

  test('an element’s attributes frame their curve', async () => {
    await firstVisit(COURSE_PAGE, { width: 1280, height: 800 }, async (page) => {
      await page.evaluate(() => document.querySelector('#lab')?.setAttribute('points', '100,40 130,95 135,20 170,60'));
      await expect
        .poll(async () => (await page.evaluate(() => document.querySelector('spline-lab')?.lab?.store.state.curve.points.length)) ?? 0)
        .toBe(4);
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      expectCurveInside(await layoutOf(page, '#lab'), FAR, 'the points attribute');
    });
  });
});

describe('in a course page', () => {
  test.each(LANGUAGES)(
    'in a 660 px column, %s: at most 900 px tall with the default attributes, the panels as tabs, the curve in view',
    async (language) => {
      await firstVisit(
        COURSE_PAGE,
        { width: 1280, height: 800 },
        async (page) => {
          await page.waitForFunction(() => document.querySelector('spline-lab')?.lab != null);
          await expectLanguage(page, '#lab', language);
          await page.screenshot({ path: join(ARTIFACTS_DIR, `layout-course-column-${language}.png`), fullPage: true });
          const element = await page.locator('#lab').boundingBox();
          expect(element?.width).toBe(660);
          expect(element?.height ?? Infinity, 'the element’s height').toBeLessThanOrEqual(COURSE_COLUMN_MAX_HEIGHT);
          const layout = await layoutOf(page, '#lab');
          expect(layout.helpShown).toBe(true);
          expect(await page.locator('#lab [data-region="side"] .sl-panel__body:visible').count(), 'one tab’s body').toBe(1);
          expectCurveInside(layout, DEFAULT_STATE, 'the column');
          expectRowsApart(layout, 'the column');
          console.info(
            `element in a 660 px column, ${language}: ${element?.width}×${element?.height}, canvas ${JSON.stringify(layout.canvas)}`,
          );
        },
        language,
      );
    },
  );

  test('welcome="false" hides the help line', async () => {
    await firstVisit(COURSE_PAGE, { width: 1280, height: 800 }, async (page) => {
      await page.evaluate(() => document.querySelector('#lab')?.setAttribute('welcome', 'false'));
      await expect.poll(() => page.locator('#lab [data-testid="help"]').count()).toBe(0);
      expect(await page.locator('#lab [data-testid="spline-canvas"]').count()).toBe(1);
    });
  });

  for (const path of ['?welcome=false', 'embed.html?welcome=false']) {
    test(`${path} hides it on the page`, async () => {
      await firstVisit(path, { width: 1280, height: 800 }, async (page) => {
        expect(await page.getByTestId('help').count(), path).toBe(0);
        expect(await page.getByRole('heading', { level: 1 }).count()).toBe(1);
      });
    });
  }

  test('panels="" leaves out the side column: the canvas takes the width', async () => {
    await firstVisit(COURSE_PAGE, { width: 1280, height: 800 }, async (page) => {
      await page.evaluate(() => {
        const lab = document.querySelector('#lab') as HTMLElement;
        lab.style.width = '1100px';
        lab.setAttribute('panels', '');
      });
      await expect.poll(() => page.locator('#lab [data-region="side"]').isHidden()).toBe(true);
      const layout = await layoutOf(page, '#lab');
      expect(layout.rows.side).toBeUndefined();
      expect(layout.canvas.width).toBeGreaterThan(layout.root.width - 30);
      expectRowsApart(layout, 'panels=""');
    });
  });

  test('--sl-height is kept in a wide element, and a height too small for the rows grows the element instead of spilling', async () => {
    await firstVisit(COURSE_PAGE, { width: 1280, height: 800 }, async (page) => {
      for (const [height, kept] of [
        ['45rem', true],
        ['12rem', false],
      ] as const) {
        await page.evaluate((value) => {
          const lab = document.querySelector('#lab') as HTMLElement;
          lab.style.width = '1100px';
          lab.style.setProperty('--sl-height', value);
        }, height);
        await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
        const box = await page.locator('#lab').boundingBox();
        if (kept) expect(box?.height, `--sl-height: ${height}`).toBe(45 * 16);
        else expect(box?.height ?? 0, `--sl-height: ${height}`).toBeGreaterThan(12 * 16);
        const layout = await layoutOf(page, '#lab');
        expectRowsApart(layout, `--sl-height: ${height}`);
        expectCurveInside(layout, DEFAULT_STATE, `--sl-height: ${height}`);
      }
    });
  });

  test.each(LANGUAGES)(
    'on a reveal.js slide (docs/examples/slides.html’s element), %s: the canvas takes most of the slide',
    async (language) => {
      const tag = (html: string): string => html.match(/<spline-lab [^>]*>/)?.[0] ?? '';
      const example = readFileSync(join(REPO_ROOT, 'docs', 'examples', 'slides.html'), 'utf8');
      const mirror = readFileSync(join(REPO_ROOT, 'web', SLIDE_PAGE), 'utf8');
      expect(tag(mirror), 'the test page has the example’s element').toBe(tag(example));
      await firstVisit(
        SLIDE_PAGE,
        { width: 1200, height: 760 },
        async (page) => {
          await page.waitForFunction(() => document.querySelector('spline-lab')?.lab != null);
          await expectLanguage(page, 'spline-lab', language);
          const slide = await page.locator('.slide').boundingBox();
          const layout = await layoutOf(page, 'spline-lab');
          if (slide === null) throw new Error('no slide');
          const share = (layout.canvas.width * layout.canvas.height) / (slide.width * slide.height);
          expect(layout.canvas.width / slide.width, 'the canvas’s share of the slide’s width').toBeGreaterThanOrEqual(0.9);
          expect(share, 'the canvas’s share of the slide').toBeGreaterThanOrEqual(0.5);
          expectRowsApart(layout, 'the slide');
          const slideState = (await page.evaluate(() => document.querySelector('spline-lab')?.lab?.store.state)) as EditorState;
          expectCurveInside(layout, slideState, 'the slide');
          console.info(
            `canvas on a 1200×760 slide, ${language}: ${JSON.stringify(layout.canvas)}, ${(share * 100).toFixed(0)} % of the slide`,
          );
          await page.screenshot({ path: join(ARTIFACTS_DIR, `layout-slide-${language}.png`) });
        },
        language,
      );
    },
  );
});

describe('nothing overlaps', () => {
  test('French at 1366×768 with every overlay on and the Forms panel open: the rows apart, no label over another', async () => {
    const everything: EditorState = stateWith({
      selectedPoint: 2,
      selectedInterval: 1,
      panels: ['forms', 'points'],
      overlays: {
        comb: true,
        locality: true,
        slopeInspector: true,
        arcLength: true,
        compare: { family: 'cardinal', end: 'natural', parametrization: 'uniform' },
      },
    });
    await firstVisit(`?lang=fr${encodeHash(everything)}`, { width: 1366, height: 768 }, async (page) => {
      // The app with every view (those loaded after the first paint, whose chunks the second module's shares the network with).
      await pageState(page);
      await expect.poll(async () => Object.keys((await layoutOf(page)).labels).length).toBeGreaterThanOrEqual(3);
      const layout = await layoutOf(page);
      expectRowsApart(layout, 'French, every overlay');
      // The slope inspector's lines take a row of their own under the canvas: the canvas stays large.
      expect(layout.canvas.height / 768).toBeGreaterThanOrEqual(0.45);
      const labels = Object.entries(layout.labels).flatMap(([drawing, boxes]) => boxes.map((box) => ({ drawing, box })));
      expect(
        labels.some(({ drawing }) => drawing.toLowerCase().includes('casteljau')),
        'de Casteljau’s label is drawn',
      ).toBe(true);
      for (const [k, a] of labels.entries()) {
        for (const b of labels.slice(k + 1)) expect(overlap(a.box, b.box), `${a.drawing}’s label over ${b.drawing}’s`).toBe(false);
      }
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'layout-french-overlays.png') });
    });
  });
});
