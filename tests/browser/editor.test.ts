/**
 * The interactive editor in Chromium: the canvas, its pointer (mouse and touch) and keyboard
 * input, the controls and the knot line. Every check of a curve compares the page's solution
 * with an independent solve() of the page's state in Node (the same core, another instance), and
 * the geometry of drags with the view transform the canvas exposes on its element.
 */
import type { Locator, Page } from 'playwright-core';
import { beforeAll, describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { loadSplineCore, type Solution, type SplineCore } from '../../web/src/core';
import { type EditorState, toSplineInput } from '../../web/src/state/state';
import type { ViewTransform } from '../../web/src/ui/view-transform';
import { appUrl, curvePixelCount, openMenu, type PageSession, pageXY, withPage } from './harness';

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

const CANVAS = '[data-testid="spline-canvas"]';
const ERROR = '[data-testid="spline-error"]';
const COEFFICIENTS = '[data-testid="coefficients"]';
const DESKTOP = { width: 1280, height: 800 };

/** The solution's arrays as plain numbers, as they cross from the page. */
interface SolutionNumbers {
  readonly intervalCount: number;
  readonly knots: number[];
  readonly slopes: number[];
  readonly coefficients: number[];
  readonly bezier: number[];
}

/** What the page's app shows: its state, the frame's solution and error. */
interface Snapshot {
  readonly state: EditorState;
  readonly stale: boolean;
  readonly error: { readonly code: string; readonly message: string; readonly points: readonly number[] } | null;
  readonly solution: SolutionNumbers;
  readonly canUndo: boolean;
}

function numbersOf(solution: Solution): SolutionNumbers {
  return {
    intervalCount: solution.intervalCount,
    knots: Array.from(solution.knots),
    slopes: Array.from(solution.slopes),
    coefficients: Array.from(solution.coefficients),
    bezier: Array.from(solution.bezier),
  };
}

/** The controls above the canvas (other panels have labels of their own). */
function controls(page: Page): Locator {
  return page.locator('#spline-lab [data-slot="controls"]');
}

/** Renders any pending frame, then reads the app's state, solution and error. */
function snapshot(page: Page): Promise<Snapshot> {
  return page.evaluate(() => {
    const lab = (document.getElementById('spline-lab') as HTMLElement & { splineLab: SplineLab }).splineLab;
    lab.flush();
    const { state, solution, error, stale } = lab.frame;
    return {
      state,
      stale,
      error: error === null ? null : { code: error.code, message: error.message, points: [...error.points] },
      solution: {
        intervalCount: solution.intervalCount,
        knots: Array.from(solution.knots),
        slopes: Array.from(solution.slopes),
        coefficients: Array.from(solution.coefficients),
        bezier: Array.from(solution.bezier),
      },
      canUndo: lab.store.canUndo,
    };
  });
}

/** The solution an independent solve() gives for the page's state. */
function solveInNode(state: EditorState): SolutionNumbers {
  return numbersOf(core.solve(toSplineInput(state.curve)));
}

/** Page coordinates of a place on the canvas away from the default curve and the tool buttons: low on the left. */
async function emptySpot(page: Page): Promise<[number, number]> {
  const box = await page.locator(CANVAS).boundingBox();
  if (box === null) throw new Error('the canvas has no box');
  return [box.x + 0.3 * box.width, box.y + 0.85 * box.height];
}

/** The view transform's scale (CSS pixels per world unit). */
function viewScale(page: Page): Promise<number> {
  return page.evaluate(
    () =>
      (document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & { viewTransform: ViewTransform }).viewTransform.scale,
  );
}

/** The point of interval `i`'s Bézier at t (B(t) = Σ C(3,k)(1−t)^(3−k) t^k B_k). */
function bezierPoint(bezier: readonly number[], interval: number, t: number): [number, number] {
  const o = interval * 8;
  const s = 1 - t;
  const w = [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t];
  const at = (k: number) => bezier[o + k] as number;
  return [0, 1].map((axis) => w.reduce((sum, weight, k) => sum + weight * at(2 * k + axis), 0)) as [number, number];
}

/** How many canvas pixels are "curve blue" (clearly bluer than red and green): the drawn curve. */
function canvasCurvePixels(page: Page): Promise<number> {
  return curvePixelCount(page.locator('[data-testid="spline-canvas"]'));
}

/** Moves a range slider to `value` as a pointer would: the value, then input and change events. */
/** Opens the controls' Settings menu (the mode and the method's parameters). */
function openSettings(page: Page): Promise<void> {
  return openMenu(controls(page).getByTestId('controls-settings'));
}

async function setRange(slider: Locator, value: number): Promise<void> {
  await slider.evaluate((element, to) => {
    (element as HTMLInputElement).value = String(to);
    element.dispatchEvent(new Event('input', { bubbles: true }));
    element.dispatchEvent(new Event('change', { bubbles: true }));
  }, value);
}

/** The number of pixels a drawn curve at least covers on the default 1280 × 800 page. */
const MIN_CURVE_PIXELS = 500;

/** Opens the editor (index.html) and, once the app is mounted, runs `run` on it (withPage: no page errors, the context closed). */
async function withEditor(run: (opened: PageSession) => Promise<void>, options: { hasTouch?: boolean } = {}): Promise<void> {
  await withPage({ viewport: DESKTOP, hasTouch: options.hasTouch ?? false }, async (opened) => {
    await opened.page.waitForFunction(
      () => (document.getElementById('spline-lab') as (HTMLElement & { splineLab?: unknown }) | null)?.splineLab !== undefined,
    );
    await opened.page.locator(CANVAS).waitFor();
    await run(opened);
  });
}

describe('the editor page', () => {
  test('loads without console errors, draws the curve and shows no error', async () => {
    await withEditor(async ({ page }) => {
      const { state, solution, error } = await snapshot(page);
      expect(error).toBeNull();
      expect(solution).toEqual(solveInNode(state));
      expect(await page.locator(ERROR).isHidden()).toBe(true);
      expect(await canvasCurvePixels(page)).toBeGreaterThan(MIN_CURVE_PIXELS);
      expect(await page.locator(CANVAS).getAttribute('tabindex')).toBe('0');
      // The keys are the canvas's description after the curve's (the hint shown over it while it has the focus).
      const hintId = (await page.locator(CANVAS).getAttribute('aria-describedby'))?.split(' ').at(-1);
      expect(await page.locator(`[id="${hintId}"]`).textContent()).toMatch(/\] and \[/);
    });
  });

  test('the canvas follows the colour scheme: light, then dark', async () => {
    await withEditor(async ({ page }) => {
      const cornerBrightness = () =>
        page.evaluate(
          () =>
            new Promise<number>((resolve) =>
              requestAnimationFrame(() => {
                const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement;
                const [r, g, b] = (canvas.getContext('2d') as CanvasRenderingContext2D).getImageData(1, 1, 1, 1).data;
                resolve(((r as number) + (g as number) + (b as number)) / 3);
              }),
            ),
        );
      await page.emulateMedia({ colorScheme: 'light' });
      await expect.poll(cornerBrightness).toBeGreaterThan(200);
      await page.emulateMedia({ colorScheme: 'dark' });
      await expect.poll(cornerBrightness).toBeLessThan(60);
      expect(await canvasCurvePixels(page)).toBeGreaterThan(MIN_CURVE_PIXELS);
    });
  });

  test('dragging a point with the mouse moves it, changes the curve and the coefficients, in one undo step', async () => {
    await withEditor(async ({ page }) => {
      const before = await snapshot(page);
      const coefficientsBefore = await page.locator(COEFFICIENTS).innerText();
      const [x, y] = before.state.curve.points[2] as [number, number];
      const target: [number, number] = [x + 0.8, y - 0.6];
      const start = await pageXY(page, x, y);
      const end = await pageXY(page, ...target);
      await page.mouse.move(...start);
      await page.mouse.down();
      await page.mouse.move(...end, { steps: 10 });
      await page.mouse.up();

      const after = await snapshot(page);
      const moved = after.state.curve.points[2] as [number, number];
      const tolerance = 1.5 / (await viewScale(page)); // within about a pixel
      expect(Math.abs(moved[0] - target[0])).toBeLessThan(tolerance);
      expect(Math.abs(moved[1] - target[1])).toBeLessThan(tolerance);
      expect(after.state.view.selectedPoint).toBe(2);
      expect(after.solution).toEqual(solveInNode(after.state));
      expect(after.solution.bezier).not.toEqual(before.solution.bezier);
      expect(await page.locator(COEFFICIENTS).innerText()).not.toBe(coefficientsBefore);

      // The whole drag is one undo step.
      await page.locator(CANVAS).press('Control+z');
      const undone = await snapshot(page);
      expect(undone.state.curve.points).toEqual(before.state.curve.points);
      expect(undone.solution).toEqual(before.solution);
      await page.locator(CANVAS).press('Control+Shift+z');
      expect((await snapshot(page)).state.curve.points).toEqual(after.state.curve.points);
    });
  });

  test('the keyboard path: ] and [ select points, arrows move them, Tab leaves the canvas', async () => {
    await withEditor(async ({ page }) => {
      const canvas = page.locator(CANVAS);
      const before = await snapshot(page);
      const coefficientsBefore = await page.locator(COEFFICIENTS).innerText();
      await canvas.focus();
      await page.keyboard.press(']');
      expect((await snapshot(page)).state.view.selectedPoint).toBe(0);
      await page.keyboard.press('PageDown');
      expect((await snapshot(page)).state.view.selectedPoint).toBe(1);
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowUp');
      const moved = await snapshot(page);
      const [x0, y0] = before.state.curve.points[1] as [number, number];
      const [x1, y1] = moved.state.curve.points[1] as [number, number];
      expect(x1).toBeGreaterThan(x0);
      expect(y1).toBeGreaterThan(y0);
      expect(x1 - x0).toBeCloseTo(y1 - y0, 12);
      expect(moved.solution).toEqual(solveInNode(moved.state));
      expect(moved.solution.bezier).not.toEqual(before.solution.bezier);
      expect(await page.locator(COEFFICIENTS).innerText()).not.toBe(coefficientsBefore);
      // The live region names the selected point and where it is.
      expect(await page.locator('[aria-live="polite"]', { hasText: 'selected' }).first().textContent()).toContain('P₁');

      // Shift: a finer step.
      await page.keyboard.press('Shift+ArrowRight');
      const fine = await snapshot(page);
      expect((fine.state.curve.points[1] as [number, number])[0] - x1).toBeGreaterThan(0);
      expect((fine.state.curve.points[1] as [number, number])[0] - x1).toBeLessThan(x1 - x0);

      // Delete removes the selected point, undo brings it back.
      await page.keyboard.press('Delete');
      expect((await snapshot(page)).state.curve.points).toHaveLength(before.state.curve.points.length - 1);
      await page.keyboard.press('Control+z');
      expect((await snapshot(page)).state.curve.points).toEqual(fine.state.curve.points);

      // [ goes back and stops at the first point; End and Home jump to the ends; ] stops at the last.
      await page.keyboard.press('[');
      expect((await snapshot(page)).state.view.selectedPoint).toBe(0);
      await page.keyboard.press('[');
      expect((await snapshot(page)).state.view.selectedPoint).toBe(0);
      const count = before.state.curve.points.length;
      await page.keyboard.press('End');
      expect((await snapshot(page)).state.view.selectedPoint).toBe(count - 1);
      await page.keyboard.press(']');
      expect((await snapshot(page)).state.view.selectedPoint).toBe(count - 1);
      await page.keyboard.press('Home');
      expect((await snapshot(page)).state.view.selectedPoint).toBe(0);

      // The canvas is one Tab stop: Tab and Shift+Tab leave it whatever is selected.
      await page.keyboard.press('Tab');
      expect(await canvas.evaluate((element) => document.activeElement === element)).toBe(false);
      await page.keyboard.press('Shift+Tab');
      expect(await canvas.evaluate((element) => document.activeElement === element)).toBe(true);
      await page.keyboard.press('Shift+Tab');
      expect(await canvas.evaluate((element) => document.activeElement === element)).toBe(false);
    });
  });

  test('double click adds a point at the end, or on the curve between the interval’s neighbours', async () => {
    await withEditor(async ({ page }) => {
      const before = await snapshot(page);
      const n = before.state.curve.points.length;
      const empty = await emptySpot(page);
      await page.mouse.dblclick(...empty);
      const appended = await snapshot(page);
      expect(appended.state.curve.points).toHaveLength(n + 1);
      expect(appended.state.view.selectedPoint).toBe(n);
      expect(appended.solution).toEqual(solveInNode(appended.state));

      // On the middle of interval 1 (from P1 to P2): inserted as the new P2.
      const onCurve = bezierPoint(appended.solution.bezier, 1, 0.5);
      await page.mouse.dblclick(...(await pageXY(page, ...onCurve)));
      const inserted = await snapshot(page);
      expect(inserted.state.curve.points).toHaveLength(n + 2);
      expect(inserted.state.view.selectedPoint).toBe(2);
      expect(inserted.state.curve.points[1]).toEqual(appended.state.curve.points[1]);
      expect(inserted.state.curve.points[3]).toEqual(appended.state.curve.points[2]);
      const [x, y] = inserted.state.curve.points[2] as [number, number];
      const tolerance = 1.5 / (await viewScale(page));
      expect(Math.abs(x - onCurve[0])).toBeLessThan(tolerance);
      expect(Math.abs(y - onCurve[1])).toBeLessThan(tolerance);
    });
  });

  test('touch: a finger drags a point, a double tap adds one, two fingers zoom', async () => {
    await withEditor(
      async ({ page }) => {
        const session = await page.context().newCDPSession(page);
        // `timestamp` (seconds since the epoch) is the event's own time, which the gestures read
        // (event.timeStamp): a double tap's two taps are 100 ms apart however slow the machine.
        const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', points: readonly (readonly [number, number])[], timestamp?: number) =>
          session.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })), timestamp });
        const before = await snapshot(page);
        const [x, y] = before.state.curve.points[3] as [number, number];
        const start = await pageXY(page, x, y);
        const end = await pageXY(page, x + 0.5, y + 0.5);
        await touch('touchStart', [start]);
        for (let step = 1; step <= 8; step++) {
          const t = step / 8;
          await touch('touchMove', [[start[0] + t * (end[0] - start[0]), start[1] + t * (end[1] - start[1])]]);
        }
        await touch('touchEnd', []);
        const dragged = await snapshot(page);
        const [mx, my] = dragged.state.curve.points[3] as [number, number];
        const tolerance = 1.5 / (await viewScale(page));
        expect(Math.abs(mx - (x + 0.5))).toBeLessThan(tolerance);
        expect(Math.abs(my - (y + 0.5))).toBeLessThan(tolerance);
        expect(dragged.solution).toEqual(solveInNode(dragged.state));

        const empty = await emptySpot(page);
        const firstTap = Date.now() / 1000;
        for (const tapAt of [firstTap, firstTap + 0.1]) {
          await touch('touchStart', [empty], tapAt);
          await touch('touchEnd', [], tapAt + 0.05);
        }
        expect((await snapshot(page)).state.curve.points).toHaveLength(before.state.curve.points.length + 1);

        // Two fingers spreading apart zoom in about their midpoint, and move no point.
        const box = await page.locator(CANVAS).boundingBox();
        if (box === null) throw new Error('the canvas has no box');
        const middle: [number, number] = [box.x + box.width / 2, box.y + box.height / 2];
        const worldAtMiddle = await page.evaluate(([x, y]) => {
          const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & { viewTransform: ViewTransform };
          const rect = canvas.getBoundingClientRect();
          return canvas.viewTransform.toWorld(x - rect.left, y - rect.top);
        }, middle);
        const scale = await viewScale(page);
        const pointsBefore = (await snapshot(page)).state.curve.points;
        const fingers = (spread: number): [number, number][] => [
          [middle[0] - spread, middle[1]],
          [middle[0] + spread, middle[1]],
        ];
        await touch('touchStart', fingers(40));
        for (const spread of [50, 60, 70, 80]) await touch('touchMove', fingers(spread));
        await touch('touchEnd', []);
        expect(await viewScale(page)).toBeCloseTo(2 * scale, 6);
        const stillThere = await pageXY(page, ...(worldAtMiddle as [number, number]));
        expect(Math.abs(stillThere[0] - middle[0])).toBeLessThan(1);
        expect(Math.abs(stillThere[1] - middle[1])).toBeLessThan(1);
        expect((await snapshot(page)).state.curve.points).toEqual(pointsBefore);
      },
      { hasTouch: true },
    );
  });

  test('the wheel zooms about the pointer, and Fit shows every point again', async () => {
    await withEditor(async ({ page }) => {
      const { state } = await snapshot(page);
      const [x, y] = state.curve.points[1] as [number, number];
      const at = await pageXY(page, x, y);
      const scale = await viewScale(page);
      await page.mouse.move(...at);
      await page.mouse.wheel(0, -400);
      await page.waitForFunction((previous) => {
        const canvas = document.querySelector('[data-testid="spline-canvas"]') as HTMLCanvasElement & { viewTransform: ViewTransform };
        return canvas.viewTransform.scale > previous;
      }, scale);
      const still = await pageXY(page, x, y);
      expect(Math.abs(still[0] - at[0])).toBeLessThan(1);
      expect(Math.abs(still[1] - at[1])).toBeLessThan(1);
      await page.getByRole('button', { name: 'Fit the view to the points' }).click();
      expect(await viewScale(page)).toBeCloseTo(scale, 9);
    });
  });
});

describe('the controls', () => {
  test('each method, end condition and tension preset gives the solution solve() gives for the state', async () => {
    await withEditor(async ({ page }) => {
      const method = controls(page).getByLabel('Method');
      let previous = (await snapshot(page)).solution.slopes;
      /** The page's solution after a change: solve()'s for the state, without error, with new slopes. */
      const check = async (expectation: (snapshot: Snapshot) => void): Promise<Snapshot> => {
        const now = await snapshot(page);
        expectation(now);
        expect(now.error).toBeNull();
        expect(now.solution).toEqual(solveInNode(now.state));
        expect(now.solution.slopes).not.toEqual(previous);
        previous = now.solution.slopes;
        return now;
      };

      await method.selectOption('finite-difference');
      const finiteDifferences = await check(({ state }) => expect(state.curve.family).toBe('finite-difference'));
      expect(await controls(page).getByLabel('Tension c').isHidden()).toBe(true);
      expect(await controls(page).getByLabel('End condition').isHidden()).toBe(true);

      await method.selectOption('cardinal');
      const catmullRom = await snapshot(page);
      expect(catmullRom.state.curve).toMatchObject({ family: 'cardinal', tension: 0 });
      expect(catmullRom.solution).toEqual(solveInNode(catmullRom.state));
      // With uniform knots the Catmull-Rom slope (c = 0) is the plain average of finite differences (MATH.md).
      for (const [i, slope] of catmullRom.solution.slopes.entries())
        expect(slope).toBeCloseTo(finiteDifferences.solution.slopes[i] as number, 12);
      await openSettings(page);
      await controls(page).getByRole('button', { name: 'Zigzag (c = 1)' }).click();
      await check(({ state, solution }) => {
        expect(state.curve.tension).toBe(1);
        // c = 1: every slope is zero.
        for (const slope of solution.slopes) expect(Math.abs(slope)).toBe(0);
      });
      await setRange(controls(page).getByLabel('Tension c'), 0.5);
      await check(({ state, solution }) => {
        expect(state.curve.tension).toBe(0.5);
        // The cardinal slope is (1 − c) times the Catmull-Rom slope.
        for (const [i, slope] of solution.slopes.entries()) expect(slope).toBeCloseTo(0.5 * (catmullRom.solution.slopes[i] as number), 12);
      });
      await openSettings(page);
      await controls(page).getByRole('button', { name: 'Catmull-Rom (c = 0)' }).click();
      await check(({ state, solution }) => {
        expect(state.curve.tension).toBe(0);
        expect(solution).toEqual(catmullRom.solution);
      });

      await method.selectOption('natural');
      const end = controls(page).getByLabel('End condition');
      await openSettings(page);
      await end.selectOption('not-a-knot');
      await check(({ state }) => expect([state.curve.family, state.curve.end]).toEqual(['natural', 'not-a-knot']));
      await end.selectOption('clamped');
      await check(({ state, solution }) => {
        expect(state.curve.end).toBe('clamped');
        // Clamped: the first and last slopes are the given end slopes.
        expect(solution.slopes.slice(0, 2)).toEqual([...state.curve.endSlopes[0]]);
        expect(solution.slopes.slice(-2)).toEqual([...state.curve.endSlopes[1]]);
      });
    });
  });

  test('each parametrization and the closed toggle give the solution solve() gives; custom starts from the computed knots', async () => {
    await withEditor(async ({ page }) => {
      const knots = controls(page).getByLabel('Knots');
      await knots.selectOption('chordal');
      const chordal = await snapshot(page);
      expect(chordal.state.curve.parametrization).toBe('chordal');
      expect(chordal.solution).toEqual(solveInNode(chordal.state));
      // Chordal: u_{i+1} − u_i = |P_{i+1} − P_i|.
      chordal.state.curve.points.slice(1).forEach(([x, y], i) => {
        const [px, py] = chordal.state.curve.points[i] as [number, number];
        expect((chordal.solution.knots[i + 1] as number) - (chordal.solution.knots[i] as number)).toBeCloseTo(
          Math.hypot(x - px, y - py),
          12,
        );
      });

      await knots.selectOption('centripetal');
      await setRange(controls(page).getByLabel('Exponent α'), 1);
      const centripetal = await snapshot(page);
      expect(centripetal.state.curve.alpha).toBe(1);
      // α = 1 is the chordal parametrization.
      for (let i = 0; i < chordal.solution.knots.length; i++)
        expect(centripetal.solution.knots[i]).toBeCloseTo(chordal.solution.knots[i] as number, 12);
      await setRange(controls(page).getByLabel('Exponent α'), 0.5);
      const half = await snapshot(page);
      expect(half.solution).toEqual(solveInNode(half.state));

      await knots.selectOption('custom');
      const custom = await snapshot(page);
      expect(custom.state.curve.parametrization).toBe('custom');
      expect(custom.state.curve.knots).toEqual(half.solution.knots);
      expect(custom.solution).toEqual(half.solution);

      await controls(page).getByLabel('Closed curve').check();
      const closed = await snapshot(page);
      expect(closed.state.curve.closed).toBe(true);
      expect(closed.state.curve.knots).toHaveLength(closed.state.curve.points.length + 1);
      expect(closed.solution.intervalCount).toBe(closed.state.curve.points.length);
      expect(closed.solution).toEqual(solveInNode(closed.state));
      // A closed curve ends where it starts.
      const [endX, endY] = closed.solution.bezier.slice(-2) as [number, number];
      expect(endX).toBeCloseTo(closed.solution.bezier[0] as number, 12);
      expect(endY).toBeCloseTo(closed.solution.bezier[1] as number, 12);
      expect(await controls(page).getByLabel('End condition').isHidden()).toBe(true);
      // The closed curve reaches beyond the view fitted to the open one: the view refits to show all of it.
      const box = await page.locator(CANVAS).boundingBox();
      if (box === null) throw new Error('the canvas has no box');
      for (let k = 0; k < closed.solution.bezier.length; k += 2) {
        const [x, y] = await pageXY(page, closed.solution.bezier[k] as number, closed.solution.bezier[k + 1] as number);
        expect(x).toBeGreaterThanOrEqual(box.x);
        expect(x).toBeLessThanOrEqual(box.x + box.width);
        expect(y).toBeGreaterThanOrEqual(box.y);
        expect(y).toBeLessThanOrEqual(box.y + box.height);
      }

      await controls(page).getByLabel('Closed curve').uncheck();
      await knots.selectOption('uniform');
      const uniform = await snapshot(page);
      expect(uniform.solution.knots).toEqual(uniform.state.curve.points.map((_, i) => i));
      expect(uniform.solution).toEqual(solveInNode(uniform.state));
    });
  });

  test('undo and redo buttons step through the edits', async () => {
    await withEditor(async ({ page }) => {
      const undo = controls(page).getByRole('button', { name: 'Undo', exact: true });
      const redo = controls(page).getByRole('button', { name: 'Redo', exact: true });
      expect(await undo.isDisabled()).toBe(true);
      await controls(page).getByLabel('Method').selectOption('finite-difference');
      await controls(page).getByLabel('Closed curve').check();
      await undo.click();
      expect((await snapshot(page)).state.curve).toMatchObject({ family: 'finite-difference', closed: false });
      await undo.click();
      expect((await snapshot(page)).state.curve).toMatchObject({ family: 'natural', closed: false });
      expect(await undo.isDisabled()).toBe(true);
      await redo.click();
      await redo.click();
      expect((await snapshot(page)).state.curve).toMatchObject({ family: 'finite-difference', closed: true });
    });
  });
});

describe('an exercise', () => {
  test('a locked <spline-lab> hides and disables every control of the method: method, tension and its presets, end condition, parametrization, closed', async () => {
    await withEditor(async ({ page }) => {
      await page.evaluate(() =>
        document.body.insertAdjacentHTML('beforeend', '<spline-lab locked method="cardinal" tension="0.5"></spline-lab>'),
      );
      await page.addScriptTag({ type: 'module', url: appUrl('spline-lab.js') });
      const exercise = page.locator('spline-lab[locked] [data-slot="controls"]');
      await exercise.locator('form').waitFor();
      for (const selector of ['select', 'input', '.sl-control__preset']) {
        for (const control of await exercise.locator(selector).all()) {
          expect(await control.isDisabled()).toBe(true);
          expect(await control.isHidden()).toBe(true);
        }
      }
      // The tension is part of the exercise's method: fixed too.
      expect(await exercise.getByLabel('Tension c').isHidden()).toBe(true);
      // Compare with and the presets would show or set another method: hidden as well.
      const insight = page.locator('spline-lab[locked] [data-slot="insight"]');
      expect(await insight.getByTestId('overlay-compare').isHidden()).toBe(true);
      expect(await insight.getByTestId('presets').isHidden()).toBe(true);
      // The page's own editor is not locked.
      expect(await controls(page).getByLabel('Method').isEnabled()).toBe(true);
    });
  });
});

describe('bad states', () => {
  test('moving a point onto its neighbour under chordal knots names both points, keeps the last curve, and undo restores', async () => {
    await withEditor(async ({ page }) => {
      await controls(page).getByLabel('Knots').selectOption('chordal');
      const canvas = page.locator(CANVAS);
      await canvas.focus();
      await page.keyboard.press(']');
      await page.keyboard.press(']'); // P1
      let now = await snapshot(page);
      const [tx, ty] = now.state.curve.points[2] as [number, number];
      // Arrow keys (coarse, then fine steps) until P1 sits on P2; bounded.
      for (let presses = 0; presses < 400 && now.error === null; presses++) {
        const [x, y] = now.state.curve.points[1] as [number, number];
        const scale = await viewScale(page);
        const coarse = (10 / scale) * 0.7;
        const dx = tx - x;
        const dy = ty - y;
        const axisKey = Math.abs(dx) >= Math.abs(dy) ? (dx > 0 ? 'ArrowRight' : 'ArrowLeft') : dy > 0 ? 'ArrowUp' : 'ArrowDown';
        const remaining = Math.max(Math.abs(dx), Math.abs(dy));
        await page.keyboard.press(remaining > coarse ? axisKey : `Shift+${axisKey}`);
        now = await snapshot(page);
      }
      expect(now.state.curve.points[1]).toEqual(now.state.curve.points[2]);
      expect(now.error?.code).toBe('coincident-points');
      expect(now.error?.points).toEqual([1, 2]);
      expect(now.stale).toBe(true);
      const message = page.locator(ERROR);
      expect(await message.isVisible()).toBe(true);
      expect(await message.getAttribute('role')).toBe('alert');
      const text = await message.innerText();
      expect(text).toContain('P1');
      expect(text).toContain('P2');
      // The last valid curve is still drawn.
      expect(await canvasCurvePixels(page)).toBeGreaterThan(MIN_CURVE_PIXELS);

      // No edit is lost: undo returns to the last valid state, redo to the bad one.
      const bad = now.state.curve.points;
      await canvas.press('Control+z');
      const undone = await snapshot(page);
      expect(undone.error).toBeNull();
      expect(undone.solution).toEqual(solveInNode(undone.state));
      expect(await message.isHidden()).toBe(true);
      await canvas.press('Control+y');
      expect((await snapshot(page)).state.curve.points).toEqual(bad);
    });
  });

  test('a custom knot typed below its neighbour is kept as typed, marked, and reported', async () => {
    await withEditor(async ({ page }) => {
      await controls(page).getByLabel('Knots').selectOption('custom');
      const before = await snapshot(page);
      await page.locator('.sl-knots__index').fill('2');
      await page.locator('.sl-knots__index').press('Enter');
      const value = page.locator('.sl-knots__value');
      await value.fill('two');
      await value.press('Enter');
      expect((await snapshot(page)).state.curve.knots).toEqual(before.state.curve.knots);
      expect(await page.locator('.sl-knots__refusal').innerText()).toContain('not a number');
      await value.fill('0.5');
      await value.press('Enter');
      const now = await snapshot(page);
      expect(now.state.curve.knots).toEqual([0, 1, 0.5, 3, 4]);
      expect(now.error?.code).toBe('knots-not-increasing');
      expect(await page.locator(ERROR).innerText()).toMatch(/u2.*u1|u1.*u2/);
      expect(await canvasCurvePixels(page)).toBeGreaterThan(MIN_CURVE_PIXELS);
      await page.locator(CANVAS).press('Control+z');
      const undone = await snapshot(page);
      expect(undone.state.curve.knots).toEqual(before.state.curve.knots);
      expect(undone.error).toBeNull();
    });
  });

  test('the knot line moves a custom knot with the arrow keys', async () => {
    await withEditor(async ({ page }) => {
      await controls(page).getByLabel('Knots').selectOption('custom');
      await page.locator('.sl-knots__index').fill('1');
      await page.locator('.sl-knots__index').press('Enter');
      const axis = page.locator('[data-testid="knot-line"]');
      await axis.focus();
      await page.keyboard.press('ArrowRight');
      const now = await snapshot(page);
      expect(now.state.curve.knots[1]).toBeGreaterThan(1);
      expect(now.state.curve.knots[1]).toBeLessThan(2);
      expect(now.solution).toEqual(solveInNode(now.state));
    });
  });
  test('the knot line drags a custom knot with the mouse, in one undo step; a drag on a computed knot only selects it', async () => {
    await withEditor(async ({ page }) => {
      const axis = page.locator('[data-testid="knot-line"]');
      // The axis spans the knots between 22 px of padding on each side (knot-line.ts AXIS_PADDING_PX).
      const knotX = async (u: number, knots: readonly number[]): Promise<[number, number]> => {
        const box = await axis.boundingBox();
        if (box === null) throw new Error('the knot line is shown');
        const [first, last] = [knots[0] as number, knots[knots.length - 1] as number];
        return [box.x + 22 + ((u - first) * (box.width - 44)) / (last - first), box.y + box.height / 2];
      };
      const uniform = await snapshot(page);
      await page.mouse.move(...(await knotX(uniform.state.curve.knots[2] as number, uniform.state.curve.knots)));
      await page.mouse.down();
      await page.mouse.move(...(await knotX(2.5, uniform.state.curve.knots)), { steps: 4 });
      await page.mouse.up();
      const read = await snapshot(page);
      expect(read.state.curve.knots).toEqual(uniform.state.curve.knots);
      expect(read.state.view.selectedPoint).toBe(2);

      await controls(page).getByLabel('Knots').selectOption('custom');
      const before = await snapshot(page);
      const knots = before.state.curve.knots;
      await page.mouse.move(...(await knotX(knots[2] as number, knots)));
      await page.mouse.down();
      await page.mouse.move(...(await knotX(2.25, knots)), { steps: 3 });
      await page.mouse.move(...(await knotX(2.5, knots)), { steps: 3 });
      await page.mouse.up();
      const now = await snapshot(page);
      expect(now.state.curve.knots[2]).toBeCloseTo(2.5, 1);
      expect(now.state.curve.knots.filter((u, i) => u !== knots[i])).toHaveLength(1);
      expect(now.solution).toEqual(solveInNode(now.state));
      await controls(page).getByRole('button', { name: 'Undo', exact: true }).click();
      expect((await snapshot(page)).state.curve.knots).toEqual(knots);
    });
  });
});

describe('clamped end slopes', () => {
  test('dragging the end handle sets the slope at the first knot', async () => {
    await withEditor(async ({ page }) => {
      await openSettings(page);
      await controls(page).getByLabel('End condition').selectOption('clamped');
      const before = await snapshot(page);
      const [px, py] = before.state.curve.points[0] as [number, number];
      const h0 = (before.solution.knots[1] as number) - (before.solution.knots[0] as number);
      const [s0x, s0y] = before.state.curve.endSlopes[0];
      // The handle's tip is P0 + h0 s0 / 3.
      const tip = await pageXY(page, px + (h0 * s0x) / 3, py + (h0 * s0y) / 3);
      const goal = await pageXY(page, px + 0.5, py - 0.25);
      await page.mouse.move(...tip);
      await page.mouse.down();
      await page.mouse.move(...goal, { steps: 6 });
      await page.mouse.up();
      const now = await snapshot(page);
      const [sx, sy] = now.state.curve.endSlopes[0];
      const tolerance = (3 * 1.5) / h0 / (await viewScale(page));
      expect(Math.abs(sx - (3 * 0.5) / h0)).toBeLessThan(tolerance);
      expect(Math.abs(sy - (3 * -0.25) / h0)).toBeLessThan(tolerance);
      expect(now.state.curve.points).toEqual(before.state.curve.points);
      expect(now.solution.slopes.slice(0, 2)).toEqual([sx, sy]);
      expect(now.solution).toEqual(solveInNode(now.state));
    });
  });
});
