/**
 * Browser tests of the side panels (points and knots, coefficients, the system for the slopes).
 *
 * The panels are mounted on their own (mountSplineLab with only the three panel views) in a bare
 * page of the Vite dev server, so that the tests drive the store directly and compare what the
 * panels show (the exact data-value of each cell) with what the core's solve() returns for the
 * same state, and with independent truths: the course's matrix for uniform knots
 * (2 1 / 1 4 1 / ... / 1 2 with d_i = 3(x_{i+1} - x_{i-1})) and chord lengths for chordal knots.
 */

import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { EditorState } from '../../web/src/state/state';
import { type StateChange, stateParts, stateWith } from '../state-fixture';
import { devUrl, type PageSession, withPage } from './harness';

/** A bare page on the dev server's origin, so that the app's modules can be imported into it. */
const FIXTURE_PATH = 'panels-under-test.html';
const FIXTURE_HTML =
  '<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Panels under test</title></head>' +
  '<body><main id="root" class="spline-lab"></main></body></html>';

/** The side column is at most 34rem wide: test the panels at about that width. */
const VIEWPORT = { width: 540, height: 1400 };

/** Rows the virtual tables may render at most (the rows in view plus the overscan). */
const MAX_RENDERED_ROWS = 40;

/** What a row element of a panel is (spacer rows are excluded). */
const ROW = 'tr.sl-row';

type Pair = [number, number];

interface Reference {
  knots: number[];
  slopes: number[];
  coefficients: number[];
  pointCount: number;
  intervalCount: number;
  system: { lower: number[]; diagonal: number[]; upper: number[]; rhs: number[]; cyclic: boolean } | null;
}

const POINTS: Pair[] = [
  [-3, -1],
  [-1.5, 1.5],
  [0.5, 0.8],
  [2, 2.2],
  [3.5, -0.5],
];

/**
 * Opens the bare page (served by a route) with the three panels mounted on `overrides` of the
 * default state, and runs `body` on it (withPage: no page errors, the context closed).
 */
function withPanels(overrides: StateChange, body: (session: PageSession) => Promise<void>): Promise<void> {
  return withPage({ url: 'about:blank', viewport: VIEWPORT }, async (opened) => {
    const { page } = opened;
    await page.route(`**/${FIXTURE_PATH}`, (route) => route.fulfill({ status: 200, contentType: 'text/html', body: FIXTURE_HTML }));
    await page.goto(devUrl(FIXTURE_PATH), { waitUntil: 'load' });
    await page.evaluate(`(async () => {
      const { mountSplineLab } = await import('/src/app/mount.ts');
      const { loadSplineCore } = await import('/src/core/index.ts');
      const { adoptStyles, loadLaterStyles } = await import('/src/app/styles.ts');
      const { createPointsPanel } = await import('/src/views/panels/points-panel.ts');
      const { createCoefficientsPanel } = await import('/src/views/panels/coefficients-panel.ts');
      const { createMatrixPanel } = await import('/src/views/panels/matrix-panel.ts');
      const { DEFAULT_STATE, toSplineInput } = await import('/src/state/state.ts');
      // The panels' sheets come after the first paint (app/later-styles.ts), as in the app.
      await loadLaterStyles();
      adoptStyles(document);
      const core = await loadSplineCore();
      const parts = ${JSON.stringify(stateParts(overrides))};
      const state = { ...DEFAULT_STATE, curve: { ...DEFAULT_STATE.curve, ...parts.curve }, view: { ...DEFAULT_STATE.view, ...parts.view } };
      const views = [['points', createPointsPanel], ['coefficients', createCoefficientsPanel], ['matrix', createMatrixPanel]];
      window.panelsLab = mountSplineLab(document.getElementById('root'), { core, state, views });
      window.referenceSolve = () => {
        const s = core.solve(toSplineInput(window.panelsLab.store.state.curve));
        const list = (a) => Array.from(a);
        return {
          knots: list(s.knots), slopes: list(s.slopes), coefficients: list(s.coefficients),
          pointCount: s.pointCount, intervalCount: s.intervalCount,
          system: s.system && { lower: list(s.system.lower), diagonal: list(s.system.diagonal), upper: list(s.system.upper), rhs: list(s.system.rhs), cyclic: s.system.cyclic },
        };
      };
    })()`);
    await body(opened);
  });
}

/** Replaces parts of the state (as an edit) and renders at once. */
async function setState(page: Page, overrides: StateChange): Promise<void> {
  await page.evaluate(`(() => {
    const parts = ${JSON.stringify(stateParts(overrides))};
    window.panelsLab.store.update((s) => ({ ...s, curve: { ...s.curve, ...parts.curve }, view: { ...s.view, ...parts.view } }));
    window.panelsLab.flush();
  })()`);
}

async function flush(page: Page): Promise<void> {
  await page.evaluate('window.panelsLab.flush()');
}

function referenceSolve(page: Page): Promise<Reference> {
  return page.evaluate('window.referenceSolve()') as Promise<Reference>;
}

function editorState(page: Page): Promise<EditorState> {
  return page.evaluate('window.panelsLab.store.state') as Promise<EditorState>;
}

/** The exact numbers (data-value) of the elements matching `selector`, in document order. */
function values(page: Page, selector: string): Promise<number[]> {
  return page.$$eval(selector, (elements) => elements.map((element) => Number((element as HTMLElement).dataset.value)));
}

/** The exact number in one cell, or null when the cell shows no number (a zero of the matrix). */
async function cellValue(page: Page, selector: string): Promise<number | null> {
  const value = await page.locator(selector).getAttribute('data-value');
  return value === null ? null : Number(value);
}

const points = '#root [data-testid="points"]';
const coefficients = '#root [data-testid="coefficients"]';
const matrix = '#root [data-testid="matrix"]';

/** A rendered row: its data-row (null for the closing row of a closed curve) and its cells' data-value by key. */
interface ShownRow {
  row: number | null;
  cells: Record<string, number | null>;
}

/**
 * The rendered rows of a panel, each cell keyed by `keyOf(cell)` (null: not read), with its
 * data-value (null when the cell shows no number).
 */
async function shownRows(page: Page, panel: string, key: 'points' | 'coefficients' | 'matrix'): Promise<ShownRow[]> {
  return page.$$eval(
    `${panel} .sl-scroller:not([hidden]) tr.sl-row`,
    (rows, kind) =>
      rows.map((row) => {
        const cells: Record<string, number | null> = {};
        const read = (name: string, element: Element | null): void => {
          if (element === null) return;
          const value = (element as HTMLElement).dataset.value;
          cells[name] = value === undefined ? null : Number(value);
        };
        if (kind === 'points') {
          for (const [name, column] of [
            ['u', 4],
            ['h', 5],
            ['slopeX', 6],
            ['slopeY', 7],
          ] as const) {
            // A slope cell holds its number in a span, beside the (hidden) input of a clamped end slope.
            const cell = row.querySelector(`:scope > td:nth-child(${column})`);
            read(name, cell?.querySelector('[data-value]') ?? cell);
          }
        } else if (kind === 'coefficients') {
          for (const element of row.querySelectorAll('[data-coefficient]'))
            read((element as HTMLElement).dataset.coefficient ?? '', element);
        } else {
          for (const element of row.querySelectorAll('td[data-col]')) read(`col${(element as HTMLElement).dataset.col}`, element);
          for (const element of row.querySelectorAll('[data-rhs], [data-axis]'))
            read(
              (element as HTMLElement).dataset.rhs
                ? `rhs${(element as HTMLElement).dataset.rhs}`
                : `slope${(element as HTMLElement).dataset.axis}`,
              element,
            );
        }
        const index = (row as HTMLElement).dataset.row;
        return { row: index === undefined ? null : Number(index), cells };
      }),
    key,
  );
}

/** A[i][j] of a tridiagonal system given by its three diagonals (corners when cyclic), else null. */
function entryOf(system: NonNullable<Reference['system']>, i: number, j: number): number | null {
  const n = system.diagonal.length;
  if (j === i) return system.diagonal[i] ?? null;
  if (j === i - 1) return system.lower[i] ?? null;
  if (j === i + 1) return system.upper[i] ?? null;
  if (system.cyclic && i === 0 && j === n - 1) return system.lower[0] ?? null;
  if (system.cyclic && i === n - 1 && j === 0) return system.upper[n - 1] ?? null;
  return null;
}

/** Checks every number the three panels show against the core's solve() for the same state. */
async function expectPanelsToMatchSolve(page: Page): Promise<Reference> {
  const reference = await referenceSolve(page);
  const { knots, slopes, coefficients: expected, pointCount: n, intervalCount, system } = reference;

  const pointRows = await shownRows(page, points, 'points');
  expect(pointRows.length).toBeGreaterThan(0);
  for (const { row, cells } of pointRows) {
    if (row === null) {
      expect(cells.u).toBe(knots[n]); // the closing row: u_n
      continue;
    }
    expect(cells.u).toBe(knots[row]);
    expect(cells.h).toBe(row < intervalCount ? (knots[row + 1] as number) - (knots[row] as number) : null);
    expect(cells.slopeX).toBe(slopes[2 * row]);
    expect(cells.slopeY).toBe(slopes[2 * row + 1]);
  }

  const intervalRows = await shownRows(page, coefficients, 'coefficients');
  expect(intervalRows.length).toBe(Math.min(intervalCount, intervalRows.length));
  for (const { row, cells } of intervalRows) {
    const i = row as number;
    const names = ['a0x', 'a0y', 'a1x', 'a1y', 'a2x', 'a2y', 'a3x', 'a3y'];
    expect(names.map((name) => cells[name])).toEqual(expected.slice(8 * i, 8 * i + 8));
  }

  const systemRows = await shownRows(page, matrix, 'matrix');
  expect(systemRows.length).toBeGreaterThan(0);
  for (const { row, cells } of systemRows) {
    const i = row as number;
    if (system === null) {
      expect(cells.slopex).toBe(slopes[2 * i]);
      expect(cells.slopey).toBe(slopes[2 * i + 1]);
      continue;
    }
    const columns = Object.keys(cells).filter((name) => name.startsWith('col'));
    expect(columns.length).toBeGreaterThan(0);
    for (const name of columns) expect(cells[name]).toBe(entryOf(system, i, Number(name.slice(3))));
    expect(cells.rhsx).toBe(system.rhs[2 * i]);
    expect(cells.rhsy).toBe(system.rhs[2 * i + 1]);
  }
  return reference;
}

describe('the panels show what solve() returns', () => {
  const methods = [
    { family: 'finite-difference' },
    { family: 'cardinal', tension: 0.5 },
    { family: 'natural', end: 'natural' },
    { family: 'natural', end: 'clamped' },
    { family: 'natural', end: 'not-a-knot' },
  ] as const satisfies readonly StateChange[];
  for (const closed of [false, true]) {
    for (const parametrization of ['uniform', 'chordal', 'centripetal'] as const) {
      test(`every method, ${closed ? 'closed' : 'open'}, ${parametrization} knots`, async () => {
        await withPanels({ points: POINTS, closed, parametrization }, async ({ page }) => {
          for (const method of methods) {
            await setState(page, method);
            await expectPanelsToMatchSolve(page);
          }
        });
      });
    }
  }
});

test('a core call that grows the wasm memory while the rows are drawn leaves no cell empty: no view of it is kept across the call', async () => {
  await withPanels({ points: POINTS }, async ({ page }) => {
    // The lengths are the second module's: wait until it has arrived and filled them in.
    await expect.poll(() => page.locator(`${coefficients} [data-testid="interval-length"]`).first().innerText()).not.toBe('');
    // From here on every interval-length call (the second module's, on a copy of the held curve)
    // first grows the first module's memory by one page, which detaches every typed-array view of
    // the held result made before the call.
    await page.evaluate(`(async () => {
      const { memory } = await (await import('/src/core/wasm/spline_wasm.js')).default();
      const later = await import('/src/core/wasm/spline_later_wasm.js');
      const lengths = later.HeldCurve.prototype.interval_lengths;
      window.memoryGrowths = 0;
      later.HeldCurve.prototype.interval_lengths = function (from, to) {
        memory.grow(1);
        window.memoryGrowths += 1;
        return lengths.call(this, from, to);
      };
    })()`);
    await setState(page, { points: POINTS.map(([x, y]) => [x, y + 0.5]) });
    expect(await page.evaluate('window.memoryGrowths')).toBeGreaterThan(0);
    await expectPanelsToMatchSolve(page);
    const lengths = await values(page, `${coefficients} [data-testid="interval-length"]`);
    expect(lengths).toHaveLength(POINTS.length - 1);
    for (const length of lengths) expect(length).toBeGreaterThan(0);
  });
});

test('uniform natural knots give the course’s matrix 2 1 / 1 4 1 / … / 1 2 with d_i = 3(x_{i+1} − x_{i−1})', async () => {
  await withPanels({ points: POINTS, family: 'natural', end: 'natural', parametrization: 'uniform' }, async ({ page }) => {
    const n = POINTS.length;
    const x = (i: number): number => (POINTS[i] as Pair)[0];
    const y = (i: number): number => (POINTS[i] as Pair)[1];
    for (let i = 0; i < n; i++) {
      const row = `${matrix} ${ROW}[data-row="${i}"]`;
      const expected = Array.from({ length: n }, (_, j) => (j === i ? (i === 0 || i === n - 1 ? 2 : 4) : Math.abs(j - i) === 1 ? 1 : null));
      const shown = [];
      for (let j = 0; j < n; j++) shown.push(await cellValue(page, `${row} td[data-col="${j}"]`));
      expect(shown).toEqual(expected);
      const previous = Math.max(i - 1, 0);
      const next = Math.min(i + 1, n - 1);
      expect(await cellValue(page, `${row} [data-rhs="x"]`)).toBeCloseTo(3 * (x(next) - x(previous)), 12);
      expect(await cellValue(page, `${row} [data-rhs="y"]`)).toBeCloseTo(3 * (y(next) - y(previous)), 12);
    }
    // Zeros are drawn as empty cells, not as numbers.
    expect(await page.locator(`${matrix} ${ROW}[data-row="0"] td[data-col="3"]`).textContent()).toBe('');
  });
});

test('a closed chordal curve shows the corner entries at their places: A[0][n−1] = h_0, A[n−1][0] = h_{n−2}', async () => {
  await withPanels({ points: POINTS, closed: true, family: 'natural', parametrization: 'chordal' }, async ({ page }) => {
    const n = POINTS.length;
    const chord = (i: number): number => {
      const [ax, ay] = POINTS[i] as Pair;
      const [bx, by] = POINTS[(i + 1) % n] as Pair;
      return Math.hypot(bx - ax, by - ay);
    };
    expect(await cellValue(page, `${matrix} ${ROW}[data-row="0"] td[data-col="${n - 1}"]`)).toBeCloseTo(chord(0), 12);
    expect(await cellValue(page, `${matrix} ${ROW}[data-row="${n - 1}"] td[data-col="0"]`)).toBeCloseTo(chord(n - 2), 12);
    // Interior row i: h_i, 2(h_{i-1} + h_i), h_{i-1}.
    const row = `${matrix} ${ROW}[data-row="2"]`;
    expect(await cellValue(page, `${row} td[data-col="1"]`)).toBeCloseTo(chord(2), 12);
    expect(await cellValue(page, `${row} td[data-col="2"]`)).toBeCloseTo(2 * (chord(1) + chord(2)), 12);
    expect(await cellValue(page, `${row} td[data-col="3"]`)).toBeCloseTo(chord(1), 12);
    // The points table has the closing row P_n = P_0 at u_n, the sum of the chords.
    const closing = page.locator(`${points} ${ROW}.sl-wrap-row`);
    expect(await closing.count()).toBe(1);
    const total = POINTS.reduce((sum, _, i) => sum + chord(i), 0);
    expect(Number(await closing.locator('td:nth-child(4)').getAttribute('data-value'))).toBeCloseTo(total, 12);
  });
});

test('the slope formulas of finite differences and cardinal splines evaluate to the slopes shown', async () => {
  await withPanels({ points: POINTS, parametrization: 'chordal' }, async ({ page }) => {
    for (const method of [{ family: 'finite-difference' }, { family: 'cardinal', tension: 0.25 }] as const) {
      await setState(page, method);
      const lines = await page.$$eval(`${matrix} ${ROW} .sl-substitution`, (elements) =>
        elements.map((element) => element.textContent ?? ''),
      );
      const reference = await referenceSolve(page);
      expect(lines).toHaveLength(reference.slopes.length);
      lines.forEach((line, k) => {
        // The substituted numbers are rounded to 4 digits: the result agrees to about 1e-3.
        const value = evaluateArithmetic(line);
        const slope = reference.slopes[k] as number;
        expect(Math.abs(value - slope)).toBeLessThan(2e-3 * Math.max(1, Math.abs(slope)));
      });
    }
  });
});

/** Evaluates "(0.5 − (-1.5))/(2·1) + ..." (numbers, + − · /, parentheses) as arithmetic. */
function evaluateArithmetic(text: string): number {
  const expression = text.replaceAll('·', '*').replaceAll('−', '-');
  if (!/^[-+*/().\de\s]+$/.test(expression)) throw new Error(`not plain arithmetic: ${text}`);
  return Number(new Function(`return (${expression});`)());
}

test('typing a coordinate moves the point and updates the numbers; a non-number is refused with a message', async () => {
  await withPanels({ points: POINTS, family: 'natural', parametrization: 'chordal' }, async ({ page }) => {
    const x2 = page.getByRole('textbox', { name: 'x of P2' });
    await x2.fill('1.25');
    await flush(page);
    let state = await editorState(page);
    expect(state.curve.points[2]).toEqual([1.25, 0.8]);
    expect(await cellValue(page, `${coefficients} ${ROW}[data-row="2"] [data-coefficient="a0x"]`)).toBe(1.25);
    await expectPanelsToMatchSolve(page);

    await x2.fill('abc');
    await x2.press('Enter');
    await flush(page);
    const message = page.locator(`${points} .sl-panel__message`);
    expect(await message.isVisible()).toBe(true);
    expect(await message.textContent()).toContain('not a number');
    expect(await x2.getAttribute('aria-invalid')).toBe('true');
    state = await editorState(page);
    expect(state.curve.points[2]).toEqual([1.25, 0.8]);

    for (const [text, reason] of [
      ['', 'needs a number'],
      ['1e999', 'beyond ±1e9'],
      ['1e10', 'x of P2 is 1e10, beyond ±1e9: Spline Lab takes coordinates, slopes and knots from -1e9 to 1e9.'],
    ] as const) {
      await x2.fill(text);
      await x2.press('Enter');
      expect(await message.textContent()).toContain(reason);
      expect((await editorState(page)).curve.points[2]).toEqual([1.25, 0.8]);
    }

    // Escape restores the point's value; a valid number clears the message.
    await x2.press('Escape');
    expect(await x2.inputValue()).toBe('1.25');
    expect(await x2.getAttribute('aria-invalid')).toBeNull();
    expect(await message.isVisible()).toBe(false);
    const y0 = page.getByRole('textbox', { name: 'y of P0' });
    await y0.fill('−2'); // a typographic minus
    await flush(page);
    expect((await editorState(page)).curve.points[0]).toEqual([-3, -2]);
    await expectPanelsToMatchSolve(page);
  });
});

test('adding and deleting points from the table', async () => {
  await withPanels({ points: POINTS, selectedPoint: 1 }, async ({ page }) => {
    await page.getByRole('button', { name: 'Add point after P₁' }).click();
    await flush(page);
    let state = await editorState(page);
    expect(state.curve.points).toHaveLength(POINTS.length + 1);
    expect(state.curve.points[2]).toEqual([(-1.5 + 0.5) / 2, (1.5 + 0.8) / 2]);
    expect(state.view.selectedPoint).toBe(2);
    await expectPanelsToMatchSolve(page);
    await page.getByRole('button', { name: 'Delete P₂' }).click();
    await flush(page);
    state = await editorState(page);
    expect(state.curve.points).toEqual(POINTS);
    await expectPanelsToMatchSolve(page);
  });
});

test('hovering or selecting a row highlights the same knot or interval in the other panels', async () => {
  await withPanels({ points: POINTS, family: 'natural' }, async ({ page }) => {
    await page.locator(`${points} ${ROW}[data-row="3"] th`).hover();
    await flush(page);
    expect(await page.locator(`${points} ${ROW}[data-row="3"]`).getAttribute('class')).toContain('is-hovered');
    expect(await page.locator(`${matrix} ${ROW}[data-row="3"]`).getAttribute('class')).toContain('is-hovered');
    // The intervals that end at knot 3 are marked as related.
    expect(
      await page.locator(`${coefficients} ${ROW}.is-related`).evaluateAll((rows) => rows.map((row) => (row as HTMLElement).dataset.row)),
    ).toEqual(['2', '3']);

    await page.locator(`${coefficients} ${ROW}[data-row="1"] th`).hover();
    await flush(page);
    expect(await page.locator(`${coefficients} ${ROW}[data-row="1"]`).getAttribute('class')).toContain('is-hovered');
    expect(
      await page.locator(`${points} ${ROW}.is-related`).evaluateAll((rows) => rows.map((row) => (row as HTMLElement).dataset.row)),
    ).toEqual(['1', '2']);
    expect(
      await page.locator(`${matrix} ${ROW}.is-related`).evaluateAll((rows) => rows.map((row) => (row as HTMLElement).dataset.row)),
    ).toEqual(['1', '2']);

    // Clicking a matrix row selects the knot everywhere (no undo step); a marker, not only colour.
    await page.locator(`${matrix} ${ROW}[data-row="4"] th`).click();
    await flush(page);
    expect((await editorState(page)).view.selectedPoint).toBe(4);
    const selected = page.locator(`${points} ${ROW}[data-row="4"]`);
    expect(await selected.getAttribute('class')).toContain('is-selected');
    expect(await selected.getAttribute('aria-current')).toBe('true');
    expect(await page.locator(`${matrix} ${ROW}[data-row="4"]`).getAttribute('class')).toContain('is-selected');
    expect(await selected.locator('th').evaluate((cell) => getComputedStyle(cell, '::before').content)).toContain('▶');
    expect(await page.evaluate('window.panelsLab.store.canUndo')).toBe(false);

    // The arrow keys on a focused table move the selection.
    await page.locator(`${coefficients} .sl-scroller`).focus();
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('ArrowDown');
    await flush(page);
    expect((await editorState(page)).view.selectedInterval).toBe(1);
    expect(await page.locator(`${coefficients} ${ROW}[data-row="1"]`).getAttribute('class')).toContain('is-selected');

    // Leaving the table clears the hover.
    await page.mouse.move(VIEWPORT.width - 1, VIEWPORT.height - 1);
    await flush(page);
    expect(await page.locator('#root .is-hovered').count()).toBe(0);
  });
});

test('10,000 points render a bounded number of rows, and scrolling shows the rows in view', async () => {
  const count = 10_000;
  const many = Array.from({ length: count }, (_, i): Pair => [i / 100, Math.sin(i / 10)]);
  await withPanels({ points: many, family: 'natural', closed: true }, async ({ page }) => {
    for (const panel of [points, coefficients, matrix]) {
      const rendered = await page.locator(`${panel} ${ROW}`).count();
      expect(rendered).toBeGreaterThan(0);
      expect(rendered).toBeLessThanOrEqual(MAX_RENDERED_ROWS);
    }
    // The matrix draws the band around the rows in view, never n columns.
    expect(await page.locator(`${matrix} td`).count()).toBeLessThan(MAX_RENDERED_ROWS * 20);
    await expectPanelsToMatchSolve(page);

    // Scroll the points table to the end: the last rows are there, still a bounded number.
    await page.locator(`${points} .sl-scroller`).evaluate((scroller) => {
      scroller.scrollTop = scroller.scrollHeight;
    });
    await page.waitForFunction((selector) => document.querySelector(`${selector} tr.sl-row[data-row="${9999}"]`) !== null, points);
    expect(await page.locator(`${points} ${ROW}`).count()).toBeLessThanOrEqual(MAX_RENDERED_ROWS);
    expect(await page.locator(`${points} ${ROW}.sl-wrap-row`).count()).toBe(1);

    // Selecting a knot far away brings its row into view in every panel (as the stepper does).
    await setState(page, { selectedPoint: 5000, selectedInterval: 5000 });
    for (const panel of [points, coefficients, matrix]) {
      expect(await page.locator(`${panel} ${ROW}[data-row="5000"]`).isVisible()).toBe(true);
    }
    // The bottom-left corner entry is drawn at column 0 of the last row.
    await setState(page, { selectedPoint: count - 1 });
    const corner = await cellValue(page, `${matrix} ${ROW}[data-row="${count - 1}"] td[data-col="0"]`);
    const reference = await referenceSolve(page);
    expect(corner).toBe(reference.system?.upper[count - 1]);
  });
});

test('a state that cannot be solved keeps the last valid numbers, dimmed, with a note', async () => {
  await withPanels({ points: POINTS, parametrization: 'chordal' }, async ({ page }) => {
    // P1 on top of P0: chordal knots stop increasing.
    const x1 = page.getByRole('textbox', { name: 'x of P1' });
    const y1 = page.getByRole('textbox', { name: 'y of P1' });
    await x1.fill('-3');
    await flush(page);
    const before = await referenceSolve(page); // the last valid curve
    await y1.fill('-1');
    await flush(page);
    expect(await page.evaluate('window.panelsLab.frame.stale')).toBe(true);
    for (const panel of [points, coefficients, matrix]) {
      const note = page.locator(`${panel} .sl-panel__stale`);
      expect(await note.isVisible()).toBe(true);
      expect(await note.textContent()).toContain('last valid curve');
    }
    expect(await values(page, `${coefficients} [data-coefficient]`)).toHaveLength(before.coefficients.length);
    expect(await cellValue(page, `${coefficients} ${ROW}[data-row="0"] [data-coefficient="a1x"]`)).toBe(before.coefficients[2]);
    // Dimmed, and set apart by more than colour: in italics.
    const style = await page
      .locator(`${coefficients} ${ROW}[data-row="0"] td.sl-number`)
      .first()
      .evaluate((cell) => getComputedStyle(cell).fontStyle);
    expect(style).toBe('italic');
    // The inputs keep what was typed (no edit is lost).
    expect(await x1.inputValue()).toBe('-3');
    expect(await page.locator('#root').textContent()).not.toContain('NaN');
  });
});

test('the heading opens and closes a panel through the state', async () => {
  await withPanels({ points: POINTS }, async ({ page }) => {
    const toggle = page.getByRole('button', { name: 'Coefficients' });
    expect(await toggle.getAttribute('aria-expanded')).toBe('true');
    await toggle.click();
    await flush(page);
    expect((await editorState(page)).view.panels).not.toContain('coefficients');
    expect(await toggle.getAttribute('aria-expanded')).toBe('false');
    expect(await page.locator(`${coefficients} table`).isVisible()).toBe(false);
    await toggle.click();
    await flush(page);
    expect((await editorState(page)).view.panels).toContain('coefficients');
    expect(await page.locator(`${coefficients} table`).isVisible()).toBe(true);
    await expectPanelsToMatchSolve(page);
  });
});

describe('the panels’ pure helpers', () => {
  test('typed numbers: decimals, exponents, a typographic minus and a decimal comma; the rest is refused with a reason', async () => {
    const { parseNumber } = await import('../../web/src/ui/number-input');
    expect(parseNumber(' -1.25 ')).toEqual({ ok: true, value: -1.25 });
    expect(parseNumber('.5')).toEqual({ ok: true, value: 0.5 });
    expect(parseNumber('3e-2')).toEqual({ ok: true, value: 0.03 });
    expect(parseNumber('−2')).toEqual({ ok: true, value: -2 });
    expect(parseNumber('1,5')).toEqual({ ok: true, value: 1.5 });
    expect(parseNumber('')).toEqual({ ok: false, reason: 'empty' });
    for (const text of ['abc', '1.2.3', '0x10', '1,000.5', 'Infinity', 'NaN', '1e', '--1'])
      expect(parseNumber(text)).toEqual({ ok: false, reason: 'not-a-number' });
    for (const text of ['1e999', '1e10', '-1000000001']) expect(parseNumber(text)).toEqual({ ok: false, reason: 'beyond-limit' });
    expect(parseNumber('-1e9')).toEqual({ ok: true, value: -1e9 });
  });

  test('the drawn matrix columns: all of a small matrix; the band, gaps and, when cyclic, the corner columns of a large one', async () => {
    const { matrixColumns } = await import('../../web/src/ui/system-table');
    const shown = (columns: ReturnType<typeof matrixColumns>): string =>
      columns.map((column) => (column.kind === 'gap' ? '…' : column.index)).join(' ');
    expect(shown(matrixColumns(5, true, { first: 0, last: 5 }))).toBe('0 1 2 3 4');
    expect(shown(matrixColumns(1000, false, { first: 0, last: 4 }))).toBe('0 1 2 3 4 …');
    expect(shown(matrixColumns(1000, false, { first: 500, last: 503 }))).toBe('… 499 500 501 502 503 …');
    expect(shown(matrixColumns(1000, true, { first: 0, last: 3 }))).toBe('0 1 2 3 … 999');
    expect(shown(matrixColumns(1000, true, { first: 500, last: 503 }))).toBe('0 … 499 500 501 502 503 … 999');
    expect(shown(matrixColumns(1000, true, { first: 997, last: 1000 }))).toBe('0 … 996 997 998 999');
  });

  test('adding after a point inserts the midpoint (and the mid knot), after the last point of an open curve continues the chord; deleting keeps two points', async () => {
    const { deletePoint, insertPointAfter, MIN_KEPT_POINTS } = await import('../../web/src/state/point-edits');
    const base = stateWith({ points: POINTS, knots: [0, 1, 2, 3, 4], parametrization: 'custom' });
    const inserted = insertPointAfter(base, 1);
    expect(inserted.curve.points[2]).toEqual([-0.5, 1.15]);
    expect(inserted.curve.knots).toEqual([0, 1, 1.5, 2, 3, 4]);
    expect(inserted.view.selectedPoint).toBe(2);
    const appended = insertPointAfter(base, 4);
    expect(appended.curve.points[5]).toEqual([3.5 + 1.5 / 2, -0.5 - 2.7 / 2]);
    const closed = insertPointAfter(stateWith({ closed: true, knots: [0, 1, 2, 3, 4, 5] }, base), 4);
    expect(closed.curve.points[5]).toEqual([0.25, -0.75]); // the midpoint of P4 and P0
    expect(closed.curve.knots).toEqual([0, 1, 2, 3, 4, 4.5, 5]);
    const deleted = deletePoint(inserted, 2);
    expect(deleted.curve.points).toEqual(POINTS);
    expect(deleted.curve.knots).toEqual([0, 1, 2, 3, 4]);
    const two = stateWith({ points: POINTS.slice(0, MIN_KEPT_POINTS), knots: [0, 1] }, base);
    expect(deletePoint(two, 0)).toBe(two);
  });
});

/** The matrix panel's heading, the lead of its caption, and which of its two tables is shown. */
async function matrixShows(page: Page): Promise<{ heading: string; lead: string; system: boolean; formulas: boolean }> {
  return {
    heading: (await page.locator(`${matrix} .sl-panel__toggle`).textContent()) ?? '',
    lead: (await page.locator(`${matrix} .sl-formula p`).first().textContent()) ?? '',
    system: await page.locator(`${matrix} .sl-system-table-scroller`).isVisible(),
    formulas: await page.locator(`${matrix} .sl-formula-table-scroller`).isVisible(),
  };
}

/**
 * The one table panel (web/src/views/panels/table-panel.ts) through its configurations: the table
 * a frame needs is the one shown (the matrix panel's system or slope formulas, with the heading and
 * caption naming the method from ui/names.ts), the arrow keys select among the rows that stand for
 * a knot or interval, and a row that stands for nothing (the closing row P_n = P_0 of a closed
 * curve) is never highlighted.
 */
describe('the one table panel', () => {
  test('the matrix panel shows the table the method needs, named from the one table of method names', async () => {
    await withPanels({ points: POINTS, family: 'finite-difference' }, async ({ page }) => {
      expect(await matrixShows(page)).toEqual({
        heading: 'Formulas for the slopes',
        lead: 'Finite differences: no system to solve, each slope is a formula:',
        system: false,
        formulas: true,
      });
      expect(await page.locator(`${matrix} .sl-formula-table ${ROW}`).count()).toBe(POINTS.length);

      await setState(page, { family: 'cardinal', tension: 0.5 });
      expect(await matrixShows(page)).toEqual({
        heading: 'Formulas for the slopes',
        lead: 'Cardinal spline: no system to solve, each slope is a formula, here c = 0.5:',
        system: false,
        formulas: true,
      });

      await setState(page, { family: 'natural', end: 'natural' });
      const shown = await matrixShows(page);
      expect(shown).toMatchObject({ heading: 'System for the slopes', system: true, formulas: false });
      expect(shown.lead).toMatch(/^The system A x′ = d/);
      expect(await page.locator(`${matrix} .sl-system-table ${ROW}`).count()).toBe(POINTS.length);
    });
  });

  test('on a closed curve the closing row is never highlighted, and the arrow keys stop at the last point', async () => {
    await withPanels({ points: POINTS, family: 'natural', closed: true }, async ({ page }) => {
      const last = POINTS.length - 1;
      // The closing row P_n = P_0 is shown but stands for no knot of its own.
      expect(await page.locator(`${points} ${ROW}.sl-wrap-row`).count()).toBe(1);
      expect(await page.locator(`${points} ${ROW}.sl-wrap-row`).getAttribute('data-row')).toBeNull();

      // Interval n−1 runs from P_{n−1} back to P_0: those two knots are related, the closing row is not.
      await page.locator(`${coefficients} ${ROW}[data-row="${last}"] th`).hover();
      await flush(page);
      const related = await page
        .locator(`${points} ${ROW}.is-related`)
        .evaluateAll((rows) => rows.map((row) => (row as HTMLElement).dataset.row ?? 'closing'));
      expect(related.sort()).toEqual(['0', String(last)]);

      // End selects the last point, not the closing row.
      await page.locator(`${points} .sl-scroller`).focus();
      await page.keyboard.press('End');
      await flush(page);
      expect(await page.evaluate('window.panelsLab.store.state.view.selectedPoint')).toBe(last);
      await page.keyboard.press('ArrowDown');
      await flush(page);
      expect(await page.evaluate('window.panelsLab.store.state.view.selectedPoint')).toBe(last);
      expect(await page.locator(`${points} ${ROW}.sl-wrap-row`).getAttribute('class')).not.toMatch(/is-(selected|hovered|related)/);
    });
  });
});
