/**
 * What a new user hit (issue 9), in Chromium: the canvas as one Tab stop with roving selection,
 * the clamped end slopes typed and stepped in the points table and fitted into the view, a
 * points field that follows the canvas while merely focused, exercises that lock every control
 * of the method (also index.html?locked and its shared link), the title and the help line,
 * accessible names and contrast, two elements' landmarks, the icon, printing and the handout
 * exports. Screenshots of the pages at 390, 1280 and 1400 px, light and dark, go to
 * tests/artifacts/.
 */
import { join } from 'node:path';
import type { Locator } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { DEFAULT_STATE, type EditorState, MAX_POINTS } from '../../web/src/state/state';
import { encodeHash } from '../../web/src/state/url';
import type { ViewTransform } from '../../web/src/ui/view-transform';
import { stateWith } from '../state-fixture';
import { ARTIFACTS_DIR, appState, appUrl, downloaded, type PageSession, withPage } from './harness';

const CANVAS = '[data-testid="spline-canvas"]';
const DESKTOP = { width: 1280, height: 800 };
const CLAMPED: EditorState = stateWith({
  end: 'clamped',
  endSlopes: [
    [1, 1],
    [1, -1],
  ],
});
/** WCAG 2.x AA contrast for normal text. */
const AA_CONTRAST = 4.5;

/**
 * Opens index.html (or `path`) with `state` in the hash and, once the app is mounted, runs `run`
 * on it (withPage: no page errors, the context closed).
 */
async function withApp(
  state: EditorState | null,
  run: (opened: PageSession) => Promise<void>,
  options: { path?: string; viewport?: { width: number; height: number }; permissions?: string[] } = {},
): Promise<void> {
  const hash = state === null ? '' : encodeHash(state);
  await withPage(
    { url: `${options.path ?? ''}${hash}`, viewport: options.viewport ?? DESKTOP, permissions: options.permissions ?? [] },
    async (opened) => {
      await opened.page.waitForFunction(
        () => (document.getElementById('spline-lab') as (HTMLElement & { splineLab?: unknown }) | null)?.splineLab !== undefined,
      );
      await opened.page.locator(CANVAS).waitFor();
      await run(opened);
    },
  );
}

function isFocused(locator: Locator): Promise<boolean> {
  return locator.evaluate((element) => (element.getRootNode() as Document | ShadowRoot).activeElement === element);
}

/** The contrast ratio of an element's text colour against the opaque background behind it. */
function textContrast(locator: Locator): Promise<number> {
  return locator.evaluate((element) => {
    const rgb = (colour: string): number[] => {
      const probe = document.createElement('canvas').getContext('2d') as CanvasRenderingContext2D;
      probe.fillStyle = colour;
      probe.fillRect(0, 0, 1, 1);
      return Array.from(probe.getImageData(0, 0, 1, 1).data);
    };
    let node: Element | null = element;
    let background = [255, 255, 255, 255];
    for (; node !== null; node = node.parentElement) {
      const colour = rgb(getComputedStyle(node).backgroundColor);
      if ((colour[3] as number) === 255) {
        background = colour;
        break;
      }
    }
    const luminance = ([r, g, b]: number[]): number => {
      const [lr, lg, lb] = [r, g, b].map((c) => {
        const s = (c as number) / 255;
        return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
      }) as [number, number, number];
      return 0.2126 * lr + 0.7152 * lg + 0.0722 * lb;
    };
    const [a, b] = [luminance(rgb(getComputedStyle(element).color)), luminance(background)].sort((x, y) => y - x) as [number, number];
    return (a + 0.05) / (b + 0.05);
  });
}

describe('the keyboard', () => {
  test(`with ${MAX_POINTS.toLocaleString('en')} points, one Tab enters the canvas and the next leaves it; ] and [ rove, announced`, async () => {
    const points = Array.from({ length: MAX_POINTS }, (_, i): [number, number] => [i / 100, Math.sin(i / 10)]);
    await withApp(stateWith({ points, knots: points.map((_, i) => i) }), async ({ page }) => {
      const canvas = page.locator(CANVAS);
      // The last control before the canvas (Undo, Redo and Delete are disabled).
      await page.locator('[data-slot="controls"]').getByTestId('present').focus();
      await page.keyboard.press('Tab');
      expect(await isFocused(canvas)).toBe(true);
      // The keys are described (after the curve's description), and shown while the canvas has the keyboard focus.
      const keysHint = (await canvas.getAttribute('aria-describedby'))?.split(' ').at(-1);
      const hint = page.locator(`[id="${keysHint}"]`);
      expect(await hint.isVisible()).toBe(true);
      expect(await hint.textContent()).toContain('Tab leaves the canvas');
      await page.keyboard.press(']');
      await page.keyboard.press(']');
      expect((await appState(page)).view.selectedPoint).toBe(1);
      await expect
        .poll(() => page.locator('[aria-live="polite"]', { hasText: 'selected' }).first().textContent())
        .toContain('P₁ of 10000 selected');
      await page.keyboard.press('End');
      expect((await appState(page)).view.selectedPoint).toBe(MAX_POINTS - 1);
      await page.keyboard.press('Tab');
      expect(await isFocused(canvas)).toBe(false);
      expect(await page.getByRole('button', { name: 'Zoom in' }).evaluate((element) => document.activeElement === element)).toBe(true);
    });
  });
});

describe('clamped end slopes', () => {
  test('typed in the points table, stepped with ↑, fitted into the view, and named in the legend', async () => {
    await withApp(CLAMPED, async ({ page }) => {
      const sx = page.getByRole('textbox', { name: 'x′ of the clamped end slope s₀' });
      const sy = page.getByRole('textbox', { name: 'y′ of the clamped end slope s₀' });
      expect(await sx.inputValue()).toBe('1');
      await sx.fill('1');
      await sy.fill('0');
      await sy.press('Enter');
      expect((await appState(page)).curve.endSlopes).toEqual([
        [1, 0],
        [1, -1],
      ]);
      await sy.press('ArrowUp');
      expect((await appState(page)).curve.endSlopes[0]).toEqual([1, 0.1]);
      await sy.press('Shift+ArrowDown');
      expect((await appState(page)).curve.endSlopes[0]).toEqual([1, 0.09]);
      // The middle rows' slopes are computed, not inputs.
      expect(await page.getByRole('textbox', { name: /end slope s₁/ }).count()).toBe(2);
      expect(await page.getByRole('textbox', { name: /end slope/ }).count()).toBe(4);
      expect(await page.locator('.sl-canvas-legend').innerText()).toContain('Diamonds: the clamped end slopes');

      // A far end slope: Fit brings its diamond into the canvas.
      const far = page.getByRole('textbox', { name: 'x′ of the clamped end slope s₁' });
      await far.fill('60');
      await far.press('Enter');
      await page.getByRole('button', { name: 'Fit the view to the points' }).click();
      const state = await appState(page);
      const inside = await page.evaluate((tipX) => {
        const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & { viewTransform: ViewTransform };
        const lab = (document.getElementById('spline-lab') as HTMLElement & { splineLab: SplineLab }).splineLab;
        const knots = lab.frame.solution.knots;
        const n = knots.length;
        const last = lab.frame.state.curve.points[n - 1] as [number, number];
        const h = ((knots[n - 1] as number) - (knots[n - 2] as number)) / 3;
        const [x, y] = canvas.viewTransform.toScreen(last[0] + h * tipX, last[1] + h * (lab.frame.state.curve.endSlopes[1][1] as number));
        const rect = canvas.getBoundingClientRect();
        return x >= 0 && y >= 0 && x <= rect.width && y <= rect.height;
      }, state.curve.endSlopes[1][0]);
      expect(inside).toBe(true);
    });
  });

  test('not clamped: the end rows show the computed slopes only', async () => {
    await withApp(DEFAULT_STATE, async ({ page }) => {
      expect(await page.getByRole('textbox', { name: /end slope/ }).count()).toBe(0);
      expect(await page.locator('.sl-canvas-legend').innerText()).not.toContain('Diamonds');
    });
  });
});

describe('the points table', () => {
  test('a focused field follows the canvas; a field being edited keeps the typed text until it loses the focus', async () => {
    await withApp(DEFAULT_STATE, async ({ page }) => {
      const x1 = page.getByRole('textbox', { name: 'x of P1' });
      await x1.focus();
      const moveP1 = (x: number): Promise<void> =>
        page.evaluate((to) => {
          const lab = (document.getElementById('spline-lab') as HTMLElement & { splineLab: SplineLab }).splineLab;
          lab.store.update((state) => ({
            ...state,
            curve: { ...state.curve, points: state.curve.points.map((p, i) => (i === 1 ? [to, p[1]] : p)) },
          }));
          lab.flush();
        }, x);
      await moveP1(-1.25);
      expect(await x1.inputValue()).toBe('-1.25');
      await x1.fill('-1.');
      await moveP1(-2);
      expect(await x1.inputValue()).toBe('-1.');
      await page.locator(CANVAS).focus();
      expect(await x1.inputValue()).toBe('-2');
      // One naming: P₂ in the table's buttons as in the controls.
      // (Focusing the row's field selected P1.)
      await page.locator(CANVAS).press(']');
      expect((await appState(page)).view.selectedPoint).toBe(2);
      expect(await page.locator('[data-testid="points"]').getByRole('button', { name: 'Delete P₂' }).count()).toBe(1);
      expect(await page.locator('[data-slot="controls"]').getByRole('button', { name: 'Delete P₂' }).count()).toBe(1);
    });
  });
});

describe('exercises', () => {
  test('index.html?locked fixes and hides every control of the method, and its Copy link keeps the lock', async () => {
    const cardinal: EditorState = stateWith({ family: 'cardinal', tension: 0.5 });
    await withApp(
      cardinal,
      async ({ page }) => {
        const controls = page.locator('[data-slot="controls"]');
        for (const control of await controls.locator('select, input, .sl-control__preset').all()) {
          expect(await control.isDisabled()).toBe(true);
          expect(await control.isHidden()).toBe(true);
        }
        expect(await page.getByTestId('overlay-compare').isHidden()).toBe(true);
        expect(await page.getByTestId('presets').isHidden()).toBe(true);
        await page.locator('[data-testid="share"] summary').click();
        expect(await page.getByTestId('share-locked').isChecked()).toBe(true);
        expect(await page.getByTestId('share-locked').isDisabled()).toBe(true);
        await page.getByTestId('share-link').click();
        await expect.poll(() => page.getByTestId('share-status').textContent()).toBe('Copied the link.');
        const link = new URL(await page.evaluate(() => navigator.clipboard.readText()));
        expect(link.search).toBe('?locked');
        await withApp(
          null,
          async (opened) => {
            expect(await opened.page.locator('[data-slot="controls"]').getByLabel('Tension c').isDisabled()).toBe(true);
            expect((await appState(opened.page)).curve.tension).toBe(0.5);
          },
          { path: `${link.pathname.slice(1)}${link.search}${link.hash}` },
        );
      },
      { path: '?locked', permissions: ['clipboard-read', 'clipboard-write'] },
    );
  });

  test('embed.html?locked hides the tension, its presets and Compare with too', async () => {
    await withApp(
      stateWith({ family: 'cardinal', end: 'clamped' }),
      async ({ page }) => {
        expect(await page.locator('[data-slot="controls"]').getByLabel('Tension c').isHidden()).toBe(true);
        expect(await page.getByRole('button', { name: 'Zigzag (c = 1)' }).count()).toBe(0);
        expect(await page.getByTestId('overlay-compare').isHidden()).toBe(true);
      },
      { path: 'embed.html?locked' },
    );
  });
});

describe('a first visit', () => {
  test('a title and a help line; dismissed, it stays dismissed; storage that fails is ignored', async () => {
    await withApp(null, async ({ page }) => {
      expect(await page.getByRole('heading', { level: 1 }).textContent()).toContain('Spline Lab');
      const help = page.getByTestId('help');
      expect(await help.textContent()).toContain('Double click');
      await page.getByRole('button', { name: 'Hide this help' }).click();
      expect(await help.count()).toBe(0);
      await page.reload();
      await page.locator(CANVAS).waitFor();
      expect(await page.getByRole('heading', { level: 1 }).count()).toBe(1);
      expect(await page.getByTestId('help').count()).toBe(0);
    });

    // Local storage that throws: the help line shows, and hides, without an error.
    await withPage({ url: 'about:blank', viewport: DESKTOP }, async ({ page, context }) => {
      await context.addInitScript(() => {
        const refuse = (): never => {
          throw new DOMException('blocked', 'SecurityError');
        };
        Storage.prototype.getItem = refuse;
        Storage.prototype.setItem = refuse;
      });
      await page.goto(appUrl());
      await page.getByTestId('help').waitFor();
      await page.getByRole('button', { name: 'Hide this help' }).click();
      expect(await page.getByTestId('help').count()).toBe(0);
    });
  });

  test('panel names without the triangle, stale numbers at AA contrast in light and dark, the knot slider’s range, the icon', async () => {
    await withApp(DEFAULT_STATE, async ({ page }) => {
      expect(await page.getByRole('region', { name: 'Points and knots', exact: true }).count()).toBe(1);
      expect(await page.getByRole('button', { name: 'Points and knots', exact: true }).count()).toBe(1);

      // Two points on one place under chordal knots: the state cannot be solved, the numbers go stale.
      await page.evaluate(() => {
        const lab = (document.getElementById('spline-lab') as HTMLElement & { splineLab: SplineLab }).splineLab;
        lab.store.update((state) => ({
          ...state,
          curve: {
            ...state.curve,
            parametrization: 'chordal',
            points: state.curve.points.map((p, i) => (i === 1 ? (state.curve.points[0] ?? p) : p)),
          },
        }));
        lab.flush();
      });
      const staleCell = page.locator('[data-testid="coefficients"].is-stale tbody td.sl-number').first();
      await staleCell.waitFor();
      for (const colorScheme of ['light', 'dark'] as const) {
        await page.emulateMedia({ colorScheme });
        expect(await textContrast(staleCell)).toBeGreaterThanOrEqual(AA_CONTRAST);
      }
      await page.emulateMedia({ colorScheme: 'light' });

      const slider = page.getByTestId('knot-line');
      expect(Number(await slider.getAttribute('aria-valuemin'))).toBe(0);
      expect(Number(await slider.getAttribute('aria-valuemax'))).toBeGreaterThan(0);

      const icon = await page.locator('link[rel="icon"]').getAttribute('href');
      const response = await page.request.get(new URL(icon ?? '', appUrl()).href);
      expect(response.status()).toBe(200);
      expect(await response.text()).toContain('<svg');
    });
  });

  test('two <spline-lab> elements on a page have distinct landmark names', async () => {
    await withApp(DEFAULT_STATE, async ({ page }) => {
      await page.evaluate(() =>
        document.body.insertAdjacentHTML('beforeend', '<spline-lab id="one"></spline-lab><spline-lab id="two" locked></spline-lab>'),
      );
      await page.addScriptTag({ type: 'module', url: appUrl('spline-lab.js') });
      await page.locator('#two [data-slot="canvas"] canvas').waitFor();
      const names = await page
        .locator('spline-lab')
        .evaluateAll((elements) =>
          elements.map((element) => element.shadowRoot?.querySelector('[role="region"]')?.getAttribute('aria-label')),
        );
      expect(names).toEqual(['Spline Lab 1', 'Spline Lab 2']);
    });
  });
});

describe('printing and handouts', () => {
  test('print hides the controls and draws the canvas at print resolution; PNG at 2× and 3×; SVG with axes, labels and handles', async () => {
    await withApp(
      DEFAULT_STATE,
      async ({ page }) => {
        const canvas = page.locator(CANVAS);
        await page.locator('[data-testid="share"] summary').click();
        for (const scale of [2, 3]) {
          await page.getByTestId('export-png-scale').selectOption(String(scale));
          const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-png').click()]);
          const png = await downloaded(download);
          const box = await canvas.evaluate((element) => [element.getBoundingClientRect().width, element.getBoundingClientRect().height]);
          // The view's CSS size may be fractional: the image is that size times the scale, rounded.
          const size = [png.readUInt32BE(16), png.readUInt32BE(20)];
          for (const [axis, css] of box.entries()) expect(Math.abs((size[axis] as number) - css * scale)).toBeLessThanOrEqual(1);
        }
        await page.getByTestId('export-svg-details').check();
        const [svgDownload] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-svg').click()]);
        const svg = (await downloaded(svgDownload)).toString('utf8');
        for (const group of ['axes', 'axis-values', 'tangent-handles', 'point-labels']) expect(svg).toContain(`<g class="${group}"`);

        await page.emulateMedia({ media: 'print' });
        await expect
          .poll(() => canvas.evaluate((element) => (element as HTMLCanvasElement).width / element.clientWidth))
          .toBeGreaterThanOrEqual(3);
        expect(await page.locator('[data-slot="controls"]').isHidden()).toBe(true);
        expect(await page.locator('[data-slot="share"]').isHidden()).toBe(true);
        expect(await page.getByTestId('help').isHidden()).toBe(true);
        expect(await page.locator('[data-testid="points"] table').isVisible()).toBe(true);
        await page.pdf({ path: join(ARTIFACTS_DIR, 'print.pdf') });
        await page.screenshot({ path: join(ARTIFACTS_DIR, 'print.png'), fullPage: true });
        await page.emulateMedia({ media: 'screen' });
        await expect
          .poll(() => canvas.evaluate((element) => Math.round((element as HTMLCanvasElement).width / element.clientWidth)))
          .toBe(1);
      },
      { viewport: DESKTOP },
    );
  });
});

describe('screenshots for people to look at', () => {
  for (const width of [390, 1280, 1400]) {
    for (const colorScheme of ['light', 'dark'] as const) {
      test(`${width} px wide, ${colorScheme}, clamped with the canvas focused`, async () => {
        await withApp(
          CLAMPED,
          async ({ page }) => {
            await page.emulateMedia({ colorScheme });
            await page.locator('[data-slot="controls"]').getByTestId('present').focus();
            await page.keyboard.press('Tab');
            await page.keyboard.press(']');
            await page.screenshot({ path: join(ARTIFACTS_DIR, `first-visit-${width}-${colorScheme}.png`), fullPage: width < 900 });
          },
          { viewport: { width, height: 820 } },
        );
      });
    }
  }
});
