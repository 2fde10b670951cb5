/**
 * Browser tests of what a new user hit (issue 9), on the full app page (the production build with the tests' hook)
 * (driven through the per-instance `splineLab` property of #spline-lab), at a phone's width and
 * two desktop widths:
 *
 * - every nonzero entry of the rows of the system in view is on screen: inside every clipping
 *   ancestor, and left of the right-hand sides (x′ = d_x d_y), for 5, 12 and many points;
 * - the stepper keeps the focus at its first and last step, and ← / → go on working;
 * - the 3-point not-a-knot system is described as the parabola's;
 * - a value that is rounding noise about an exact 0 reads 0, and a point's field shows the digits
 *   its a0 shows;
 * - labels on the knot line and of the slope inspector never overlap and stay in their canvas;
 * - the matrix panel's heading, the Share panel's disclosure marker, the points table's cue.
 *
 * Screenshots of the panels at each width, light and dark, go to tests/artifacts/.
 */
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import { loadSplineCore } from '../../web/src/core';
import { toSplineInput } from '../../web/src/state/state';
import type { LabelBox } from '../../web/src/ui/label-boxes';
import { ARTIFACTS_DIR, appState, flushApp, type PageSession, setAppState, withPage } from './harness';

/** A phone, a laptop and a desktop. */
const WIDTHS = [390, 1280, 1400] as const;
const VIEWPORT_HEIGHT = 1000;
const LAB = '#spline-lab';
const MATRIX = `${LAB} [data-testid="matrix"]`;
const STEPPER = `${LAB} [data-testid="stepper"]`;
const POINTS_PANEL = `${LAB} [data-testid="points"]`;
/** The longest walk through the stepper a test makes (a guard against a loop that never ends). */
const MAX_STEPS = 200;
/** "Many points": far more columns than any panel can show. */
const MANY_POINTS = 200;

type Pair = [number, number];

/** `count` points on a zigzag with uneven steps (so chordal knots give uneven entries). */
function zigzag(count: number): Pair[] {
  return Array.from({ length: count }, (_, i) => [i * 1.3 + (i % 3) * 0.4 - 4, i % 2 === 0 ? -1 - (i % 5) * 0.3 : 1.5 + (i % 4) * 0.2]);
}

beforeAll(() => {
  mkdirSync(ARTIFACTS_DIR, { recursive: true });
});

/**
 * Opens the app at `width`, sets `overrides` of its state (no undo step) and runs `body` on it
 * (withPage: no page errors, the context closed).
 */
function withApp(width: number, overrides: Record<string, unknown>, body: (session: PageSession) => Promise<void>): Promise<void> {
  return withPage({ viewport: { width, height: VIEWPORT_HEIGHT } }, async (opened) => {
    await opened.page.waitForFunction(
      () => (document.getElementById('spline-lab') as { splineLab?: unknown } | null)?.splineLab !== undefined,
    );
    await setAppState(opened.page, overrides);
    await body(opened);
  });
}

async function editorState(page: Page): Promise<{ step: { stage: number; index: number } }> {
  return page.evaluate(
    () =>
      (
        document.getElementById('spline-lab') as unknown as {
          splineLab: { store: { state: { view: { step: { stage: number; index: number } } } } };
        }
      ).splineLab.store.state.view,
  );
}

/**
 * Runs in the page: what is wrong with the system rows in view of the matrix panel `selector`.
 * For each row i fully in the scroller's view, each nonzero entry A[i][j] (j = i − 1, i, i + 1,
 * and the corners of a cyclic matrix) must be a drawn cell with a number, lie inside the
 * content box of every ancestor that clips (overflow other than visible), and end left of the
 * row's right-hand sides. Returns the problems and how many rows were checked.
 */
function bandProblems(selector: string): { problems: string[]; rows: number } {
  const panel = document.querySelector(selector) as HTMLElement;
  const scroller = panel.querySelector('.sl-system-table-scroller') as HTMLElement;
  const { points, closed: cyclic } = (
    document.getElementById('spline-lab') as unknown as {
      splineLab: { store: { state: { curve: { points: unknown[]; closed: boolean } } } };
    }
  ).splineLab.store.state.curve;
  const n = points.length;
  const clips: { left: number; right: number }[] = [];
  for (let element: HTMLElement | null = scroller; element !== null; element = element.parentElement) {
    if (getComputedStyle(element).overflowX === 'visible') continue;
    const rect = element.getBoundingClientRect();
    clips.push({ left: rect.left + element.clientLeft, right: rect.left + element.clientLeft + element.clientWidth });
  }
  const view = scroller.getBoundingClientRect();
  const headBottom = (scroller.querySelector('thead') as HTMLElement).getBoundingClientRect().bottom;
  const viewBottom = view.top + scroller.clientTop + scroller.clientHeight;
  const problems: string[] = [];
  let rows = 0;
  for (const row of scroller.querySelectorAll<HTMLElement>('tr.sl-row')) {
    const rect = row.getBoundingClientRect();
    if (rect.top < headBottom - 0.5 || rect.bottom > viewBottom + 0.5) continue;
    rows += 1;
    const i = Number(row.dataset.row);
    const columns = new Set([i - 1, i, i + 1].filter((j) => j >= 0 && j < n));
    if (cyclic && i === 0) columns.add(n - 1);
    if (cyclic && i === n - 1) columns.add(0);
    const equation = (row.querySelector('.sl-equation') as HTMLElement).getBoundingClientRect();
    for (const j of columns) {
      const cell = row.querySelector<HTMLElement>(`td[data-col="${j}"]`);
      if (cell === null || cell.dataset.value === undefined) {
        problems.push(`row ${i}: A[${i}][${j}] is not drawn`);
        continue;
      }
      const box = cell.getBoundingClientRect();
      for (const clip of clips) {
        if (box.left < clip.left - 0.5 || box.right > clip.right + 0.5)
          problems.push(`row ${i}: A[${i}][${j}] is clipped (${box.left}–${box.right} outside ${clip.left}–${clip.right})`);
      }
      if (box.right > equation.left + 0.5) problems.push(`row ${i}: A[${i}][${j}] is under the right-hand sides`);
      if ((cell.textContent ?? '').trim() === '') problems.push(`row ${i}: A[${i}][${j}] shows no number`);
    }
  }
  return { problems, rows };
}

/** The band problems of the rows in view, once the panel has settled on its layout. */
async function expectBandVisible(page: Page, label: string): Promise<void> {
  await flushApp(page);
  await expect
    .poll(
      async () => {
        const { problems, rows } = (await page.evaluate(`(${bandProblems.toString()})(${JSON.stringify(MATRIX)})`)) as {
          problems: string[];
          rows: number;
        };
        return rows === 0 ? ['no row in view'] : problems;
      },
      { message: label },
    )
    .toEqual([]);
}

async function screenshot(page: Page, selector: string, name: string): Promise<void> {
  await page.locator(selector).scrollIntoViewIfNeeded();
  await page.locator(selector).screenshot({ path: `${ARTIFACTS_DIR}${name}.png` });
}

describe('the system for the slopes', () => {
  const cases: readonly (readonly [string, Record<string, unknown>])[] = [
    ['5 points, uniform', { points: zigzag(5), parametrization: 'uniform' }],
    ['12 points, chordal', { points: zigzag(12), parametrization: 'chordal' }],
    ['12 points, closed chordal', { points: zigzag(12), parametrization: 'chordal', closed: true }],
    [`${MANY_POINTS} points, centripetal`, { points: zigzag(MANY_POINTS), parametrization: 'centripetal' }],
    [`${MANY_POINTS} points, closed uniform`, { points: zigzag(MANY_POINTS), parametrization: 'uniform', closed: true }],
  ];

  // At 390 px the panel is a tab whose section is `display: contents` (no box): the screenshot is of its body.
  for (const width of WIDTHS)
    test(`at ${width} px every entry of the band in the rows shown is visible, for 5, 12 and many points`, async () => {
      await withApp(width, { panels: ['matrix'], family: 'natural', end: 'natural' }, async ({ page }) => {
        for (const [name, overrides] of cases) {
          await setAppState(page, overrides);
          await page.locator(MATRIX).scrollIntoViewIfNeeded();
          await expectBandVisible(page, `${width} px, ${name}: the first rows`);
          const pointCount = (overrides.points as Pair[]).length;
          if (pointCount === MANY_POINTS) {
            // The middle and the end of the matrix (and a closed curve's bottom-left corner).
            for (const fraction of [0.5, 1]) {
              await page.locator(`${MATRIX} .sl-system-table-scroller`).evaluate((scroller, f) => {
                scroller.scrollTop = f * scroller.scrollHeight;
              }, fraction);
              await expectBandVisible(page, `${width} px, ${name}: scrolled to ${fraction}`);
            }
          }
          if (pointCount === 12) {
            for (const scheme of ['light', 'dark'] as const) {
              await page.emulateMedia({ colorScheme: scheme });
              await screenshot(page, `${MATRIX} .sl-panel__body`, `matrix-${width}-${name.replaceAll(/[ ,]+/g, '-')}-${scheme}`);
            }
            await page.emulateMedia({ colorScheme: 'light' });
          }
        }
      });
    });

  test('the heading names what the panel shows: the system, or the formulas of a method without one', async () => {
    await withApp(1400, { panels: ['matrix'], family: 'finite-difference' }, async ({ page }) => {
      const heading = page.locator(`${MATRIX} .sl-panel__toggle`);
      expect(await heading.textContent()).toBe('Formulas for the slopes');
      await setAppState(page, { family: 'cardinal' });
      expect(await heading.textContent()).toBe('Formulas for the slopes');
      await setAppState(page, { family: 'natural', end: 'clamped' });
      expect(await heading.textContent()).toBe('System for the slopes');
    });
  });

  test('3-point not-a-knot: the panel and the stepper say the rows are the parabola’s', async () => {
    await withApp(
      1400,
      {
        points: zigzag(3),
        panels: ['matrix', 'stepper'],
        family: 'natural',
        end: 'not-a-knot',
        parametrization: 'uniform',
        step: { stage: 1, index: 0 },
      },
      async ({ page }) => {
        const caption = (await page.locator(`${MATRIX} .sl-formula`).textContent()) ?? '';
        expect(caption).toContain('parabola');
        expect(caption).toContain('row 0: x′0 + x′1 = 2v0');
        expect(caption).toContain('row 2: x′1 + x′2 = 2v1');
        expect(caption).not.toContain('mirror image');
        // The rows shown are [1 1 | 2v_0] and [1 1 | 2v_1].
        for (const [row, columns] of [
          [0, [0, 1]],
          [2, [1, 2]],
        ] as const) {
          for (const j of columns)
            expect(await page.locator(`${MATRIX} tr[data-row="${row}"] td[data-col="${j}"]`).getAttribute('data-value')).toBe('1');
        }
        await page.locator(`${STEPPER} .sl-stepper__step .katex`).first().waitFor();
        const prose = (await page.locator(`${STEPPER} .sl-stepper__prose`).textContent()) ?? '';
        expect(prose).toContain('interpolating parabola');
        expect(prose).not.toContain('continuous at u1 and un−2');
      },
    );
  });
});

describe('the stepper', () => {
  test('at the last and at the first step the focus stays in the stepper, and ← / → go on working', async () => {
    await withApp(1400, { points: zigzag(5), panels: ['stepper'], step: { stage: 4, index: 0 } }, async ({ page }) => {
      const next = page.locator(`${STEPPER} [data-testid="stepper-next"]`);
      const previous = page.locator(`${STEPPER} [data-testid="stepper-previous"]`);
      const focusInStepper = (): Promise<boolean> =>
        page.evaluate((selector) => document.activeElement?.closest(selector) !== null, STEPPER);
      await next.focus();
      for (let k = 0; k < MAX_STEPS && (await next.getAttribute('aria-disabled')) !== 'true'; k++) {
        await page.keyboard.press('Enter');
        await flushApp(page);
      }
      expect(await next.getAttribute('aria-disabled')).toBe('true');
      const last = (await editorState(page)).step;
      await page.keyboard.press('Enter');
      await flushApp(page);
      expect((await editorState(page)).step).toMatchObject(last);
      expect(await focusInStepper()).toBe(true);
      await page.keyboard.press('ArrowLeft');
      await flushApp(page);
      expect((await editorState(page)).step).toMatchObject({ stage: last.stage, index: last.index - 1 });
      expect(await next.getAttribute('aria-disabled')).toBe('false');

      await setAppState(page, { step: { stage: 2, index: 0 } });
      await previous.focus();
      for (let k = 0; k < MAX_STEPS && (await previous.getAttribute('aria-disabled')) !== 'true'; k++) {
        await page.keyboard.press('Enter');
        await flushApp(page);
      }
      expect((await editorState(page)).step).toMatchObject({ stage: 1, index: 0 });
      expect(await focusInStepper()).toBe(true);
      await page.keyboard.press('ArrowRight');
      await flushApp(page);
      expect((await editorState(page)).step).toMatchObject({ stage: 2, index: 0 });
    });
  });
});

describe('rounding', () => {
  test('noise about an exact 0 reads 0 in the stepper and the coefficients panel; a field shows its a0’s digits', async () => {
    await withApp(
      1400,
      { panels: ['points', 'coefficients', 'stepper'], family: 'natural', end: 'natural', parametrization: 'chordal' },
      async ({ page }) => {
        // A curve whose a2 on interval 0 (0 exactly, by the natural end) comes out as rounding
        // noise, found by the core in Node (the same wasm module as the page's).
        const core = await loadSplineCore();
        const { curve } = await appState(page);
        let noisy: { points: Pair[]; a2: number[] } | null = null;
        for (let k = 1; k < 400 && noisy === null; k++) {
          const points: Pair[] = [
            [0, 0],
            [1 + k / 97, 0.3 + k / 89],
            [2.5 + k / 53, -0.7],
            [4, 0.1 * k],
          ];
          const { coefficients } = core.solve(toSplineInput({ ...curve, points }));
          const a2 = [coefficients[4] as number, coefficients[5] as number];
          if (a2.some((value) => value !== 0 && Math.abs(value) < 1e-13)) noisy = { points, a2 };
        }
        expect(noisy, 'a curve with rounding noise in a2').not.toBeNull();
        if (noisy === null) return;
        await setAppState(page, { points: noisy.points, step: { stage: 4, index: 0 }, selectedInterval: 0 });
        await page.locator(`${STEPPER} .sl-stepper__step .katex`).first().waitFor();
        await expect.poll(() => page.locator(`${STEPPER} [data-key="coefficients[0].a2"] dd`).textContent()).toBe('(0, 0)');
        // Neither the coefficient step nor the evaluation step writes the noise (e.g. 5.551·10⁻¹⁷).
        const noise = /10−1[0-9]/u;
        expect((await page.locator(`${STEPPER} .sl-stepper__formulas`).textContent()) ?? '').not.toMatch(noise);
        await setAppState(page, { step: { stage: 4, index: 1 } });
        await expect.poll(() => page.locator(STEPPER).getAttribute('data-index')).toBe('1');
        await page.locator(`${STEPPER} .sl-stepper__formulas .katex`).first().waitFor();
        expect((await page.locator(`${STEPPER} .sl-stepper__formulas`).textContent()) ?? '').not.toMatch(noise);
        for (const axis of ['x', 'y']) {
          expect(
            await page.locator(`${LAB} [data-testid="coefficients"] tr[data-row="0"] [data-coefficient="a2${axis}"]`).textContent(),
          ).toBe('0');
        }
        // A point's field and its a0 show the same digits.
        await setAppState(page, {
          points: [
            [-3, -1],
            [-1.2386, 1.5],
            [0.5, 0.8],
            [2, 2.2],
          ],
        });
        const field = await page.locator(`${POINTS_PANEL} tr[data-row="1"] input.sl-coordinate`).first().inputValue();
        const a0 = await page.locator(`${LAB} [data-testid="coefficients"] tr[data-row="1"] [data-coefficient="a0x"]`).textContent();
        expect(field).toBe(a0);
        expect(field).toBe('-1.239');
        // So does the knot line's field for a custom knot, like the u column.
        await setAppState(page, { parametrization: 'custom', knots: [0, 1.23856, 2, 3], selectedPoint: 1 });
        expect(await page.locator(`${LAB} .sl-knots__value`).inputValue()).toBe('1.239');
        expect(await page.locator(`${POINTS_PANEL} tr[data-row="1"] td:nth-child(4)`).textContent()).toBe('1.239');
      },
    );
  });
});

/** Every label box of `drawing` on the canvases of the app: inside its canvas, none overlapping another. */
async function labelBoxes(page: Page, selector: string, drawing: string): Promise<{ boxes: LabelBox[]; width: number; height: number }[]> {
  return page.locator(selector).evaluateAll(
    (canvases, name) =>
      canvases
        .map((canvas) => ({
          canvas: canvas as HTMLCanvasElement & { labelBoxes?: Record<string, LabelBox[]> },
          rect: canvas.getBoundingClientRect(),
        }))
        .filter(({ canvas }) => canvas.labelBoxes?.[name] !== undefined)
        .map(({ canvas, rect }) => ({ boxes: canvas.labelBoxes?.[name] ?? [], width: rect.width, height: rect.height })),
    drawing,
  );
}

function expectApart(drawn: { boxes: LabelBox[]; width: number; height: number }[], label: string): void {
  expect(drawn.length, `${label}: a canvas with these labels`).toBeGreaterThan(0);
  for (const { boxes, width, height } of drawn) {
    for (const [k, box] of boxes.entries()) {
      expect(box.left, `${label}: label ${k} inside the canvas`).toBeGreaterThanOrEqual(0);
      expect(box.top).toBeGreaterThanOrEqual(0);
      expect(box.left + box.width).toBeLessThanOrEqual(width + 0.5);
      expect(box.top + box.height).toBeLessThanOrEqual(height + 0.5);
      for (const other of boxes.slice(k + 1)) {
        const apart =
          box.left + box.width <= other.left ||
          other.left + other.width <= box.left ||
          box.top + box.height <= other.top ||
          other.top + other.height <= box.top;
        expect(apart, `${label}: labels ${JSON.stringify(box)} and ${JSON.stringify(other)} overlap`).toBe(true);
      }
    }
  }
}

describe('labels', () => {
  test.each(WIDTHS)('at %i px the knot line’s labels never overlap, whichever knot is active', async (width) => {
    const points = zigzag(40);
    await withApp(width, { points, parametrization: 'chordal' }, async ({ page }) => {
      for (const selectedPoint of [39, 0, 1, 20, 38]) {
        await setAppState(page, { selectedPoint });
        await flushApp(page);
        const drawn = await labelBoxes(page, `${LAB} [data-testid="knot-line"]`, 'knotLine');
        expectApart(drawn, `${width} px, u${selectedPoint} active`);
        // The active knot's label is the one always drawn.
        expect(drawn[0]?.boxes.length).toBeGreaterThanOrEqual(1);
      }
      await setAppState(page, { selectedPoint: 39 });
      await screenshot(page, `${LAB} [data-testid="knot-line"]`, `knot-line-${width}`);
    });
  });

  test.each(WIDTHS)('at %i px the slope inspector’s labels never overlap, even where its arrows coincide', async (width) => {
    // On a line every slope is the same: the four arrows end at one tip.
    const line: Pair[] = [
      [-3, -1],
      [-1, 0],
      [1, 1],
      [3, 2],
    ];
    await withApp(
      width,
      { points: line, selectedPoint: 1, overlays: { comb: false, compare: null, locality: false, slopeInspector: true } },
      async ({ page }) => {
        for (const points of [line, zigzag(5)]) {
          await setAppState(page, { points, selectedPoint: 1 });
          await flushApp(page);
          const drawn = await labelBoxes(page, `${LAB} canvas`, 'slopeInspector');
          expectApart(drawn, `${width} px`);
          expect(drawn[0]?.boxes.length, 'every arrow labelled').toBe(4);
        }
        await setAppState(page, { points: line });
        await screenshot(page, `${LAB} [data-testid="spline-canvas"]`, `slope-inspector-${width}`);
      },
    );
  });
});

describe('the compare label', () => {
  test('stays inside the canvas of embed.html (as in an iframe) when the compared curve runs along its edge', async () => {
    await withPage({ url: 'embed.html', viewport: { width: 480, height: 360 } }, async ({ page }) => {
      await page.waitForFunction(() => (document.getElementById('spline-lab') as { splineLab?: unknown } | null)?.splineLab !== undefined);
      // The middle of the middle interval (P1 to P2) is at the right edge of the fitted view.
      const edge: Pair[] = [
        [-3, 0],
        [3, 1],
        [3.2, -1],
        [-3, -1],
      ];
      await setAppState(page, {
        points: edge,
        overlays: {
          comb: false,
          compare: { family: 'cardinal', end: 'natural', parametrization: 'uniform' },
          locality: false,
          slopeInspector: false,
          arcLength: false,
        },
      });
      await flushApp(page);
      await expect.poll(async () => (await labelBoxes(page, `${LAB} canvas`, 'compare')).length).toBeGreaterThan(0);
      const drawn = await labelBoxes(page, `${LAB} canvas`, 'compare');
      expectApart(drawn, 'compare');
      expect(drawn[0]?.boxes.length, 'the label is drawn').toBe(1);
      await screenshot(page, `${LAB} [data-testid="spline-canvas"]`, 'compare-embed-480');
    });
  });
});

describe('panel chrome', () => {
  test('the Share panel has the other panels’ disclosure marker, open and closed', async () => {
    await withApp(1400, { panels: [] }, async ({ page }) => {
      const marker = (selector: string): Promise<string> =>
        page.locator(selector).evaluate((element) => getComputedStyle(element, '::before').content);
      const share = `${LAB} [data-testid="share"] summary`;
      const toggle = `${MATRIX} .sl-panel__toggle`;
      expect(await page.locator(share).evaluate((element) => getComputedStyle(element).display)).not.toBe('list-item');
      expect(await marker(share)).toBe(await marker(toggle));
      const height = (selector: string): Promise<number> =>
        page.locator(selector).evaluate((element) => element.getBoundingClientRect().height);
      expect(await height(`${LAB} [data-testid="share"]`), 'closed, as high as a closed panel').toBeCloseTo(await height(MATRIX), 0);
      await page.locator(share).click();
      await setAppState(page, { panels: ['matrix'] });
      expect(await marker(share)).toBe(await marker(toggle));
    });
  });

  test('on a phone the points table fits its width: every column, x′ and y′ included, is in view without scrolling sideways', async () => {
    await withApp(390, { points: zigzag(5), panels: ['points'] }, async ({ page }) => {
      const scroller = page.locator(`${POINTS_PANEL} .sl-scroller`);
      await scroller.scrollIntoViewIfNeeded();
      const fit = await scroller.evaluate((element) => {
        const view = element.getBoundingClientRect();
        const right = view.left + element.clientLeft + element.clientWidth + 0.5;
        const headers = [...element.querySelectorAll('thead th:not([hidden])')].map((cell) => cell.getBoundingClientRect());
        return {
          overflow: element.scrollWidth - element.clientWidth,
          inView: headers.length > 0 && headers.every((box) => box.left >= view.left - 0.5 && box.right <= right),
        };
      });
      expect(fit.overflow).toBeLessThanOrEqual(0);
      expect(fit.inView).toBe(true);
    });
  });
});
