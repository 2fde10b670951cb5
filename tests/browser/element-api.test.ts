/**
 * `<spline-lab>`'s public API in Chromium (web/src/app/element.ts), as a course page uses it
 * (web/test-pages/element-api.html records every `spline-lab:change` event):
 *   - `element.state` reads the curve's settings as the attributes gave them (the spline family's
 *     too: mode, Kochanek–Bartels continuity, bias and knot shapes);
 *   - a drag of many pointer moves sends one `spline-lab:change` once it has settled, whose
 *     settings hold the dropped point where the pointer left it;
 *   - setting `element.state` applies the settings given, validated as a link's (a refused value
 *     throws with its sentence and changes nothing) and sends no change event;
 *   - while an exercise is open, the settings can be neither read nor set, and no change is sent;
 *   - every attribute the element observes has its row in the package README's table.
 */
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { SplineLabChange, SplineLabElement, SplineLabSettings } from '../../web/src/app/element';
import type { Vec2 } from '../../web/src/core';
import type { ViewTransform } from '../../web/src/ui/view-transform';
import { REPO_ROOT, withPage } from './harness';

const PAGE = 'test-pages/element-api.html';
const VIEWPORT = { width: 1280, height: 1000 };
/** The point dragged, and where to (world coordinates). */
const DRAGGED = 1;
const TARGET: Vec2 = [1.5, 1.25];
const DRAG_STEPS = 12;

interface RecordedChange {
  readonly target: string;
  readonly bubbles: boolean;
  readonly composed: boolean;
  readonly detail: SplineLabChange;
}

function changes(page: Page): Promise<RecordedChange[]> {
  return page.evaluate(() => (window as unknown as { changes: RecordedChange[] }).changes);
}

/** `element.state` of the element `id`, once it is not null (the core has loaded). */
async function settingsOf(page: Page, id: string): Promise<SplineLabSettings> {
  await page.waitForFunction((elementId) => (document.getElementById(elementId) as SplineLabElement | null)?.state != null, id);
  return page.evaluate((elementId) => (document.getElementById(elementId) as SplineLabElement).state as SplineLabSettings, id);
}

/** Sets `element.state`; resolves to the error's message if it threw, else null. */
function setSettings(page: Page, id: string, settings: Partial<SplineLabSettings>): Promise<string | null> {
  return page.evaluate(
    ([elementId, given]) => {
      try {
        (document.getElementById(elementId) as SplineLabElement).state = given;
        return null;
      } catch (error) {
        return error instanceof Error ? error.message : String(error);
      }
    },
    [id, settings] as const,
  );
}

/** Page coordinates of the world point `at` on the canvas of the element `id`. */
function canvasPoint(page: Page, id: string, at: Vec2): Promise<[number, number]> {
  return page.locator(`#${id} [data-testid="spline-canvas"]`).evaluate((element, [x, y]) => {
    const canvas = element as HTMLCanvasElement & { viewTransform: ViewTransform; drawingScale: number };
    const rect = canvas.getBoundingClientRect();
    const [sx, sy] = canvas.viewTransform.toScreen(x, y);
    return [rect.left + sx * canvas.drawingScale, rect.top + sy * canvas.drawingScale] as [number, number];
  }, at);
}

describe("<spline-lab>'s API", () => {
  test("`state` reads the attributes' settings, the spline family's included", async () => {
    await withPage({ url: PAGE, viewport: VIEWPORT }, async ({ page }) => {
      const lab = await settingsOf(page, 'lab');
      expect(lab.points).toEqual([
        [0, 0],
        [1, 2],
        [3, 1],
        [4, 3],
      ]);
      expect([lab.method, lab.end, lab.panels]).toEqual(['natural', 'natural', ['points']]);
      const family = await settingsOf(page, 'family');
      expect([family.mode, family.method, family.tension, family.continuity, family.bias]).toEqual([
        'function',
        'kochanek-bartels',
        0.25,
        0.5,
        -0.25,
      ]);
      expect(family.knot_shapes).toEqual([[1, 0.5, -1, 0.75]]);
      expect(family.panels).toEqual([]);
    });
  });

  test('a drag sends one spline-lab:change once it has settled, with the dropped point', async () => {
    await withPage({ url: PAGE, viewport: VIEWPORT }, async ({ page }) => {
      const before = await settingsOf(page, 'lab');
      const from = await canvasPoint(page, 'lab', before.points[DRAGGED] as Vec2);
      const to = await canvasPoint(page, 'lab', TARGET);
      await page.mouse.move(...from);
      await page.mouse.down();
      await page.mouse.move(...to, { steps: DRAG_STEPS });
      await page.mouse.up();
      await expect.poll(async () => (await changes(page)).length).toBeGreaterThan(0);
      const dropped = (await settingsOf(page, 'lab')).points[DRAGGED] as Vec2;
      expect(dropped[0]).toBeCloseTo(TARGET[0], 1);
      expect(dropped[1]).toBeCloseTo(TARGET[1], 1);
      // A second edit (a typed x) sends the second event: the drag of DRAG_STEPS moves sent one.
      const field = page.locator('#lab').getByLabel('x of P2');
      await field.fill('3.5');
      await field.press('Enter');
      await expect.poll(async () => (await changes(page)).length).toBe(2);
      const [drag, typed] = await changes(page);
      expect(drag).toMatchObject({ target: 'lab', bubbles: true, composed: true });
      expect(drag?.detail.settings.points[DRAGGED]).toEqual(dropped);
      expect(drag?.detail.settings.points[2]).toEqual([3, 1]);
      expect(typed?.detail.settings.points[2]).toEqual([3.5, 1]);
      expect(typed?.detail.settings).toEqual(await settingsOf(page, 'lab'));
    });
  });

  test('setting `state` applies the settings given, validated as a link: a refused value throws and changes nothing', async () => {
    await withPage({ url: PAGE, viewport: VIEWPORT }, async ({ page }) => {
      const before = await settingsOf(page, 'lab');
      expect(await setSettings(page, 'lab', { method: 'cardinal', tension: 0.3 })).toBeNull();
      const after = await settingsOf(page, 'lab');
      expect(after).toEqual({ ...before, method: 'cardinal', tension: 0.3 });
      await expect.poll(() => page.locator('#lab').getByLabel('Method').first().inputValue()).toBe('cardinal');

      expect(await setSettings(page, 'lab', { tension: 2 })).toMatch(/could not be applied.*tension.*2/);
      expect(
        await setSettings(page, 'lab', {
          points: [
            [0, 0],
            [1e12, 0],
          ],
        }),
      ).toMatch(/could not be applied.*x of P1/);
      expect(await settingsOf(page, 'lab')).toEqual(after);
      // The core's `method: 'clamped'` is the element's natural spline with clamped ends.
      expect(await setSettings(page, 'lab', { method: 'clamped' as SplineLabSettings['method'] })).toMatch(/"method"/);
      expect(await setSettings(page, 'lab', { method: 'natural', end: 'clamped' })).toBeNull();
      expect((await settingsOf(page, 'lab')).end).toBe('clamped');
      // Settings set by the page are not the student's edits: no change event. A later edit, typed, is one.
      const field = page.locator('#lab').getByLabel('x of P0');
      await field.fill('-0.5');
      await field.press('Enter');
      await expect.poll(async () => (await changes(page)).length).toBe(1);
      expect((await changes(page))[0]?.detail.settings).toMatchObject({ method: 'natural', end: 'clamped', tension: 0.3 });
    });
  });

  test('while an exercise is open its settings can be neither read nor set, and no change is sent', async () => {
    await withPage({ url: PAGE, viewport: VIEWPORT }, async ({ page }) => {
      await settingsOf(page, 'lab'); // the core has loaded
      await page.locator('#exercise [data-slot="canvas"] canvas').waitFor();
      expect(await page.evaluate(() => (document.getElementById('exercise') as SplineLabElement).state)).toBeNull();
      expect(await setSettings(page, 'exercise', { tension: 0.5 })).toMatch(/open exercise/);
      expect(await changes(page)).toEqual([]);
    });
  });

  test("every attribute the element observes is documented in the package README's table", async () => {
    const readme = await readFile(join(REPO_ROOT, 'packaging', 'npm', 'README.md'), 'utf8');
    const table = readme.slice(readme.indexOf('### Attributes'), readme.indexOf('**Method names'));
    const documented = [...table.matchAll(/^\| (.+?) \|/gm)].flatMap(([, names]) =>
      [...(names ?? '').matchAll(/`([a-z-]+)`/g)].map(([, name]) => name),
    );
    await withPage({ url: PAGE, viewport: VIEWPORT }, async ({ page }) => {
      const observed = await page.evaluate(async () => {
        await customElements.whenDefined('spline-lab');
        return [...((customElements.get('spline-lab') as unknown as { observedAttributes: string[] }).observedAttributes ?? [])];
      });
      expect(observed.length).toBeGreaterThan(20);
      expect(observed.filter((name) => !documented.includes(name))).toEqual([]);
    });
  });
});
