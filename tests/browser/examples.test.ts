/**
 * The course-site examples of docs/examples/, served as an author would serve them: the example
 * files beside node_modules/reveal.js and node_modules/spline-lab (the package that
 * `npm run build:package` builds, installed from its tarball: tests/package-fixture.ts).
 *   - slides.html (reveal.js): at slide scales 0.5, 1 and 1.5 (CSS transforms) and under CSS zoom
 *     2, a point dragged to a screen position lands at that position in curve coordinates; with
 *     the canvas focused, ArrowRight moves the selected point and leaves the slide where it is;
 *     the element keeps its share of the slide at every scale.
 *   - course-page.html: the element taken out of the page and inserted again (a static site's
 *     instant navigation) keeps its state and makes one solve per frame, as before.
 * Screen positions of curve coordinates come from the canvas's view transform (its own CSS
 * pixels) and the rendered box the browser reports (getBoundingClientRect over offsetWidth).
 */

import { cp, mkdir, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { StaticServer } from '../../scripts/lib/static-server.mjs';
import type { SplineLabElement } from '../../web/src/app/element';
import type { SplineLab } from '../../web/src/app/mount';
import { type InstalledPackage, installPackedPackage, PACKAGE_NAME, PACKAGE_TIMEOUT_MS } from '../package-fixture';
import { ARTIFACTS_DIR, afterFrames, REPO_ROOT, startStaticServer, withPage } from './harness';

const EXAMPLES_DIR = join(REPO_ROOT, 'docs', 'examples');
/** The deck's slide size (slides.html's Reveal options). */
const SLIDE = { width: 1280, height: 800 };

let installed: InstalledPackage;
let siteDir: string;
let site: StaticServer;

beforeAll(async () => {
  await mkdir(ARTIFACTS_DIR, { recursive: true });
  siteDir = await mkdtemp(join(tmpdir(), 'spline-lab-examples-'));
  await cp(EXAMPLES_DIR, siteDir, { recursive: true });
  await cp(join(REPO_ROOT, 'node_modules', 'reveal.js', 'dist'), join(siteDir, 'node_modules', 'reveal.js', 'dist'), { recursive: true });
  installed = await installPackedPackage();
  await cp(installed.packageDir, join(siteDir, 'node_modules', PACKAGE_NAME), { recursive: true });
  site = await startStaticServer({ root: siteDir });
}, PACKAGE_TIMEOUT_MS);

afterAll(async () => {
  await site?.close();
  await installed?.remove();
  if (siteDir !== undefined) await rm(siteDir, { recursive: true, force: true });
});

type Vec2 = readonly [number, number];

/** The page's (first) <spline-lab>, once it has mounted. */
/** Waits until the page's element is mounted, with its views loaded after the first paint (SplineLab.viewsLoaded). */
async function waitForLab(page: Page): Promise<void> {
  await page.waitForFunction(() => document.querySelector('spline-lab')?.lab != null);
  await page.evaluate(() => document.querySelector('spline-lab')?.lab?.viewsLoaded);
}

/** The element's points after a flush. */
function labPoints(page: Page): Promise<readonly Vec2[]> {
  return page.evaluate(() => {
    const lab = document.querySelector('spline-lab')?.lab as SplineLab;
    lab.flush();
    return lab.store.state.curve.points;
  });
}

/**
 * Where the canvas is drawn: the rendered box, the layout size, and the view transform's CSS
 * pixels per curve unit; with `world`, that curve point's position on the screen.
 */
function canvasGeometry(page: Page, world: Vec2 = [0, 0]) {
  return page.evaluate((point) => {
    type Transform = { scale: number; toScreen(x: number, y: number): [number, number] };
    const element = document.querySelector('spline-lab') as HTMLElement;
    const canvas = element.shadowRoot?.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & { viewTransform: Transform };
    const box = canvas.getBoundingClientRect();
    const slide = (document.querySelector('.reveal .slides section.present') ?? document.body).getBoundingClientRect();
    const rendered = box.width / canvas.offsetWidth;
    const [sx, sy] = canvas.viewTransform.toScreen(point[0], point[1]);
    return {
      /** Rendered CSS pixels per layout pixel of the canvas: the slide's scale (times any zoom). */
      rendered,
      screen: [box.left + sx * rendered, box.top + sy * (box.height / canvas.offsetHeight)] as Vec2,
      pixelsPerUnit: canvas.viewTransform.scale * rendered,
      shareOfSlide: box.width / slide.width,
    };
  }, world);
}

/** The index of the slide on screen. */
function presentSlide(page: Page): Promise<number> {
  return page.evaluate(() =>
    [...document.querySelectorAll('.reveal .slides > section')].findIndex((section) => section.classList.contains('present')),
  );
}

/** Drags with the mouse from `from` to `to` (screen positions), in steps as a hand would. */
async function drag(page: Page, from: Vec2, to: Vec2): Promise<void> {
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move(...to, { steps: 8 });
  await page.mouse.up();
}

/**
 * The slide scales tested: reveal.js's transforms, and a CSS zoom on the element in a deck at 1
 * (at zoom 0.5 twice its size in its own pixels, so the app keeps its wide layout on the slide).
 */
const SCALES = [
  { name: 'scale 0.5', deck: 0.5, zoom: 1 },
  { name: 'scale 1', deck: 1, zoom: 1 },
  { name: 'scale 1.5', deck: 1.5, zoom: 1 },
  { name: 'zoom 0.5 in a deck at 1', deck: 1, zoom: 0.5 },
] as const;

describe('slides.html: <spline-lab> on a reveal.js slide', () => {
  test.each(SCALES)('$name: a drag lands under the pointer; ArrowRight moves the point, not the slide', async ({ name, deck, zoom }) => {
    // margin 0.02 of the window is kept free around the slide.
    const viewport = { width: Math.round((SLIDE.width * deck) / 0.98), height: Math.round((SLIDE.height * deck) / 0.98) };
    await withPage({ url: `${site.url}slides.html#/1`, viewport }, async ({ page }) => {
      await waitForLab(page);
      if (zoom !== 1) {
        // Its own size divided by the zoom, so that it is drawn as large as before.
        await page.evaluate((factor) => {
          const element = document.querySelector('spline-lab') as HTMLElement;
          const { width, height } = element.getBoundingClientRect();
          element.style.zoom = String(factor);
          element.style.width = `${width / factor}px`;
          element.style.height = `${height / factor}px`;
        }, zoom);
        await afterFrames(page); // the resize observer, then a frame
      }
      expect(await presentSlide(page)).toBe(1);
      const [, p1] = await labPoints(page);
      if (p1 === undefined) throw new Error('the deck has no P1');
      const before = await canvasGeometry(page, p1);
      expect(before.rendered, `${name}: the canvas is rendered at the slide's scale`).toBeCloseTo(deck * zoom, 1);

      const target: Vec2 = [p1[0] + 0.6, p1[1] - 0.5];
      const { screen } = await canvasGeometry(page, target);
      await drag(page, before.screen, screen);
      const [, moved] = await labPoints(page);
      // Drags round to about a pixel: within two rendered pixels of the pointer.
      const tolerance = 2 / before.pixelsPerUnit;
      expect(Math.abs((moved?.[0] ?? Number.NaN) - target[0]), `${name}: x of the dragged point`).toBeLessThan(tolerance);
      expect(Math.abs((moved?.[1] ?? Number.NaN) - target[1]), `${name}: y of the dragged point`).toBeLessThan(tolerance);
      await page.screenshot({ path: join(ARTIFACTS_DIR, `slides-${name.replaceAll(' ', '-')}.png`) });

      // The drag focused the canvas and selected P1: ArrowRight moves it right and stays on this slide.
      await page.keyboard.press('ArrowRight');
      const [, nudged] = await labPoints(page);
      expect(nudged?.[0] ?? Number.NaN).toBeGreaterThan(moved?.[0] ?? Number.NaN);
      expect(nudged?.[1]).toBe(moved?.[1]);
      expect(await presentSlide(page), `${name}: the deck stays on the slide`).toBe(1);
      // Away from the canvas, ArrowRight is the deck's again.
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction(() => document.querySelectorAll('.reveal .slides > section')[2]?.classList.contains('present'));
    });
  });

  test('keys typed into a field of the element stay in it: ArrowRight and Space in the Closed checkbox leave the slide', async () => {
    await withPage({ url: `${site.url}slides.html#/1`, viewport: { width: 1306, height: 816 } }, async ({ page }) => {
      await waitForLab(page);
      // Playwright's locators reach into the element's shadow root.
      await page.getByRole('checkbox', { name: 'Closed curve' }).focus();
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('Space');
      expect(await presentSlide(page)).toBe(1);
      expect(await page.evaluate(() => document.querySelector('spline-lab')?.lab?.store.state.curve.closed)).toBe(true);
    });
  });

  test('the window resized from scale 0.5 to 1.5 and back: the canvas keeps its share of the slide', async () => {
    const viewportAt = (deck: number) => ({
      width: Math.round((SLIDE.width * deck) / 0.98),
      height: Math.round((SLIDE.height * deck) / 0.98),
    });
    await withPage({ url: `${site.url}slides.html#/1`, viewport: viewportAt(1) }, async ({ page }) => {
      await waitForLab(page);
      const shares: number[] = [];
      for (const deck of [1, 0.5, 1.5, 1]) {
        await page.setViewportSize(viewportAt(deck));
        // reveal.js lays the deck out again on the window's resize event, the element on its resize observer.
        await page.waitForFunction((scale) => {
          const canvas = document.querySelector('spline-lab')?.shadowRoot?.querySelector('[data-testid="spline-canvas"]') as HTMLElement;
          return Math.abs(canvas.getBoundingClientRect().width / canvas.offsetWidth - scale) < 0.05;
        }, deck);
        shares.push((await canvasGeometry(page)).shareOfSlide);
      }
      for (const share of shares) expect(share).toBeCloseTo(shares[0] ?? Number.NaN, 2);
    });
  });
});

describe('course-page.html: the element taken out of the page and put back', () => {
  /** The solves that one edit (and the frames after it) makes, counted by the package's own core module. */
  async function solvesOfOneEdit(page: Page): Promise<number> {
    await page.evaluate(`import('./node_modules/spline-lab/core.js').then((core) => { window.wasmSolveCount = core.wasmSolveCount; })`);
    return page.evaluate(async () => {
      const lab = document.querySelector('spline-lab')?.lab as SplineLab;
      const { wasmSolveCount } = window as unknown as { wasmSolveCount: () => number };
      const frames = (count: number) =>
        new Promise<void>((resolve) => {
          const next = (left: number) => (left === 0 ? resolve() : requestAnimationFrame(() => next(left - 1)));
          next(count);
        });
      await frames(2);
      const before = wasmSolveCount();
      lab.store.update((state) => ({
        ...state,
        curve: { ...state.curve, points: state.curve.points.map(([x, y], i) => (i === 2 ? [x, y + 0.25] : [x, y])) },
      }));
      await frames(4);
      return wasmSolveCount() - before;
    });
  }

  /** The element's state after a flush, as plain data. */
  function labState(page: Page): Promise<unknown> {
    return page.evaluate(() => {
      const lab = document.querySelector('spline-lab')?.lab as SplineLab;
      lab.flush();
      return lab.store.state;
    });
  }

  /** Takes the element out of the document and, after a few frames, puts it back where it was. */
  async function removeAndReinsert(page: Page, whileOut: string | null = null): Promise<void> {
    await page.evaluate(async (method) => {
      const element = document.querySelector('spline-lab') as SplineLabElement;
      const [parent, next] = [element.parentNode as Node, element.nextSibling];
      element.remove();
      if (element.lab !== null) throw new Error('the element is still mounted out of the document');
      // A few frames out of the document: what a removal schedules has run.
      for (let frame = 0; frame < 3; frame += 1) await new Promise((resolve) => requestAnimationFrame(resolve));
      if (method !== null) element.setAttribute('method', method);
      parent.insertBefore(element, next);
    }, whileOut);
    await waitForLab(page);
  }

  test('its state is kept, one solve per edit as before, one key press one edit', async () => {
    await withPage({ url: `${site.url}course-page.html`, viewport: { width: 1280, height: 900 } }, async ({ page }) => {
      await waitForLab(page);
      expect(await solvesOfOneEdit(page)).toBe(1);
      // A student's work: P1 dragged, then nudged with the keyboard.
      const [, p1] = await labPoints(page);
      if (p1 === undefined) throw new Error('the page has no P1');
      const from = (await canvasGeometry(page, p1)).screen;
      await drag(page, from, [from[0] + 40, from[1] + 30]);
      const [, dragged] = await labPoints(page);
      await page.keyboard.press('ArrowRight');
      const [, nudged] = await labPoints(page);
      expect(nudged?.[0]).toBeGreaterThan(dragged?.[0] ?? Number.NaN);
      const before = await labState(page);

      for (let round = 0; round < 3; round++) await removeAndReinsert(page);
      expect(await labState(page)).toEqual(before);
      expect(await solvesOfOneEdit(page), 'one frame loop after three reinsertions').toBe(1);
      // One keydown listener on the new canvas: one Delete removes one point.
      const count = (await labPoints(page)).length;
      const [, p1Now] = await labPoints(page);
      await page.mouse.click(...(await canvasGeometry(page, p1Now ?? [0, 0])).screen);
      await page.keyboard.press('Delete');
      expect(await labPoints(page)).toHaveLength(count - 1);

      // An attribute changed while out of the page applies on return, on the kept points.
      const points = await labPoints(page);
      await removeAndReinsert(page, 'cardinal');
      expect(await labPoints(page)).toEqual(points);
      expect(await page.evaluate(() => document.querySelector('spline-lab')?.lab?.store.state.curve.family)).toBe('cardinal');
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'course-page-reinserted.png') });
    });
  });
});
