/**
 * Browser tests of the B-spline panel's bridge to the course (issue 27, items 4 and 5): in
 * interpolate mode the panel shows the tridiagonal system of the control points (the matrix
 * panel's table, with the core's numbers) and, interval by interval, the B-spline's a0..a3 beside
 * the coefficients of the Hermite methods' spline, which the core solves here independently; the
 * mode comes back from a link; the Share panel's B-spline tables and SVG carry the curve's numbers.
 * Screenshots go to tests/artifacts/.
 */

import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import type { SplineLab } from '../../web/src/app/mount';
import { loadSplineCore } from '../../web/src/core';
import { expectNoAxeViolations } from './axe';
import { ARTIFACTS_DIR, appState, downloaded, withPage } from './harness';

const VIEWPORT = { width: 1280, height: 900 };
const PANEL = '[data-testid="bspline"]';
const BRIDGE = `${PANEL} [data-testid="bspline-bridge"]`;
const TOLERANCE = 1e-12;

type Lab = HTMLElement & { splineLab: SplineLab };

/** The numbers cells of a locator's matches, exactly (data-value or data-values). */
async function values(page: Page, selector: string, attribute: 'data-value' | 'data-values'): Promise<number[]> {
  const texts = await page.locator(selector).evaluateAll((cells, name) => cells.map((cell) => cell.getAttribute(name) ?? ''), attribute);
  return texts.flatMap((text) => text.split(',').map(Number));
}

/** The largest |a_k − b_k| (NaN, and so no pass, where a number is missing). */
function largestDifference(a: readonly number[], b: readonly number[]): number {
  return Math.max(...a.map((value, k) => Math.abs(value - (b[k] ?? Number.NaN))));
}

/** The page's points' C² spline with end condition `end`, as the curve core solves it here in Node: a0..a3 interleaved. */
async function hermiteSpline(page: Page, end: 'natural' | 'clamped' | 'not-a-knot'): Promise<number[]> {
  const { curve } = await appState(page);
  const core = await loadSplineCore();
  const solution = core.solve({ points: curve.points, parametrization: curve.parametrization, method: end, endSlopes: curve.endSlopes });
  return Array.from(solution.coefficients);
}

describe("the B-spline panel's bridge", () => {
  test('interpolate mode shows the system of the control points and equals the natural spline, and a link keeps it', async () => {
    await withPage({ url: '#v=1&panels=bspline&parametrization=chordal', viewport: VIEWPORT }, async ({ page }) => {
      await page.locator(`${PANEL} [data-testid="bspline-steps"] li`).first().waitFor();
      await page.locator(`${PANEL} [data-testid="bspline-mode"]`).selectOption('interpolate');
      await page.locator(`${BRIDGE} [data-testid="bspline-system"] tbody tr`).first().waitFor();
      expect((await appState(page)).curve.bspline.interpolate).toBe('natural');
      // Five points, natural: n + 2 = 7 control points, 5 unknowns P_1 .. P_5, a 5 × 5 matrix.
      const rows = page.locator(`${BRIDGE} [data-testid="bspline-system"] tbody tr`);
      expect(await rows.count()).toBe(5);
      const frame = await page.evaluate(() => {
        const lab = (document.getElementById('spline-lab') as Lab).splineLab;
        lab.flush();
        const interpolation = lab.frame.bspline?.bridge?.interpolation;
        return { diagonal: interpolation?.system.diagonal ?? [], control: interpolation?.curve.control ?? [] };
      });
      expect(frame.control).toHaveLength(7);
      const diagonal = await Promise.all(
        Array.from({ length: 5 }, (_, i) => rows.nth(i).locator(`td[data-col="${i}"]`).getAttribute('data-value')),
      );
      expect(diagonal.map(Number)).toEqual(frame.diagonal);
      // Row 0 is C''(u_0) = 0: its right-hand side is 0 - N''_0 P_0; its unknown is P_1.
      expect(await rows.nth(0).locator('.sl-unknown').textContent()).toBe('P1');
      expect(await values(page, `${BRIDGE} [data-testid="bspline-control"] td[data-values]`, 'data-values')).toEqual(frame.control.flat());

      // The B-spline's a0..a3 beside the natural spline's, which the core solves here on its own.
      const natural = await hermiteSpline(page, 'natural');
      const bsplineRows = `${BRIDGE} [data-testid="bspline-compare"] tr[data-curve="bspline"] td[data-values]`;
      const hermiteRows = `${BRIDGE} [data-testid="bspline-compare"] tr[data-curve="hermite"] td[data-values]`;
      const shownBSpline = await values(page, bsplineRows, 'data-values');
      const shownHermite = await values(page, hermiteRows, 'data-values');
      expect(shownHermite).toEqual(natural);
      expect(shownBSpline).toHaveLength(natural.length);
      expect(largestDifference(shownBSpline, natural)).toBeLessThan(TOLERANCE);
      const largest = Number(await page.locator(`${BRIDGE} [data-testid="bspline-largest"]`).getAttribute('data-value'));
      expect(largest).toBeLessThan(TOLERANCE);
      expect(await page.locator(`${BRIDGE} [data-testid="bspline-largest"]`).textContent()).toContain('natural spline, number for number');
      // The canvas draws the interpolating B-spline's control polygon, its corners marked.
      await page.locator('[data-testid="spline-canvas"]').screenshot({ path: `${ARTIFACTS_DIR}bspline-bridge-canvas.png` });
      // The description says what the B-spline is, for a screen reader.
      await expect
        .poll(() => page.locator('[data-testid="bspline-description"]').textContent())
        .toContain('the cubic B-spline through the 5 points as data points, with 7 control points');
      await page.setViewportSize({ width: VIEWPORT.width, height: 2400 });
      await page.locator(BRIDGE).screenshot({ path: `${ARTIFACTS_DIR}bspline-bridge.png` });
      await page.setViewportSize(VIEWPORT);

      // Not-a-knot: n - 2 unknowns, and the same curve as the Hermite not-a-knot spline.
      await page.locator(`${PANEL} [data-testid="bspline-end"]`).selectOption('not-a-knot');
      await expect.poll(() => rows.count()).toBe(3);
      const notAKnot = await hermiteSpline(page, 'not-a-knot');
      const shown = await values(page, bsplineRows, 'data-values');
      expect(shown).toHaveLength(notAKnot.length);
      expect(largestDifference(shown, notAKnot)).toBeLessThan(TOLERANCE);

      // The link keeps the mode: reloaded, the page shows the same system.
      await expect.poll(() => page.evaluate(() => location.hash)).toContain('bspline-interpolate=not-a-knot');
      await page.reload();
      await page.locator(`${BRIDGE} [data-testid="bspline-system"] tbody tr`).first().waitFor();
      expect((await appState(page)).curve.bspline.interpolate).toBe('not-a-knot');
      expect(await page.locator(`${PANEL} [data-testid="bspline-mode"]`).inputValue()).toBe('interpolate');
      expect(await page.locator(`${PANEL} [data-testid="bspline-end"]`).inputValue()).toBe('not-a-knot');
      await expect.poll(() => rows.count()).toBe(3);
    });
  });

  test("the Share panel exports the B-spline's tables and draws it in the SVG", async () => {
    await withPage(
      { url: '#v=1&panels=bspline&bspline-interpolate=clamped&parametrization=chordal', viewport: VIEWPORT, acceptDownloads: true },
      async ({ page }) => {
        await page.locator(`${BRIDGE} [data-testid="bspline-system"] tbody tr`).first().waitFor();
        await page.locator('[data-testid="share"] summary').click();
        const frame = await page.evaluate(() => {
          const lab = (document.getElementById('spline-lab') as Lab).splineLab;
          lab.flush();
          const curve = lab.frame.bspline?.curve;
          return {
            knots: curve?.knots ?? [],
            control: curve?.control ?? [],
            weights: curve?.weights ?? [],
            bezier: (curve?.bezierSpans() ?? []).map((span) => [span.start, span.end, ...span.points.flat()]),
            spans: (curve?.hermiteSpans() ?? []).map((span) => [span.h, ...span.a.flat()]),
          };
        });
        expect(frame.control).toHaveLength(7);

        async function download(table: string, format: string): Promise<string> {
          await page.locator('[data-testid="export-table"]').selectOption(table);
          await page.locator('[data-testid="export-format"]').selectOption(format);
          const [file] = await Promise.all([page.waitForEvent('download'), page.locator('[data-testid="export-download"]').click()]);
          expect(file.suggestedFilename()).toBe(`spline-lab-${table}.${format === 'latex' ? 'tex' : format}`);
          return (await downloaded(file)).toString('utf8');
        }
        const csvRows = (text: string): number[][] =>
          text
            .trim()
            .split('\r\n')
            .slice(1)
            .map((line) => line.split(',').map(Number));

        expect(csvRows(await download('bspline-knots', 'csv')).map(([, u]) => u)).toEqual(frame.knots);
        const control = csvRows(await download('bspline-control', 'csv'));
        expect(control.map(([, x, y]) => [x, y])).toEqual(frame.control);
        expect(control.map((row) => row[3])).toEqual(frame.weights);
        // Each span: start, end, then B_k as (x, y, w).
        const bezier = csvRows(await download('bspline-bezier', 'csv'));
        expect(bezier.map(([, start, end, ...points]) => [start, end, ...points.filter((_, k) => k % 3 !== 2)])).toEqual(frame.bezier);
        const spans = JSON.parse(await download('bspline-spans', 'json')) as { rows: Record<string, number>[] };
        expect(spans.rows.map((row) => [row.h, ...[0, 1, 2, 3].flatMap((k) => [row[`a${k}_x`], row[`a${k}_y`]])])).toEqual(frame.spans);
        expect(await download('bspline-control', 'latex')).toContain(
          '% B-spline control points and weights: cubic B-spline through the points, clamped, chordal knots',
        );

        const [svg] = await Promise.all([page.waitForEvent('download'), page.locator('[data-testid="export-svg"]').click()]);
        const text = (await downloaded(svg)).toString('utf8');
        const path = /<path class="bspline-curve" d="([^"]*)"/.exec(text)?.[1] ?? '';
        const numbers = path.replace(/[MC]/g, ' ').trim().split(/\s+/).map(Number);
        // The cubic's Bézier spans, y negated: M B_0 of the first span, then C B_1 B_2 B_3 of each.
        const expected = frame.bezier
          .flatMap(([, , ...points], s) => (s === 0 ? points : points.slice(2)))
          .map((v, k) => (k % 2 === 1 ? -v + 0 : v));
        expect(numbers).toEqual(expected);
        const polygon = /<polyline class="control-polygon" points="([^"]*)"/.exec(text)?.[1] ?? '';
        expect(polygon.split(/\s+/).map(Number)).toEqual(frame.control.flatMap(([x, y]) => [x, -y + 0]));

        await page.locator('[data-testid="export-code-target"]').selectOption('scipy-bspline');
        const [code] = await Promise.all([page.waitForEvent('download'), page.locator('[data-testid="export-code-download"]').click()]);
        const python = (await downloaded(code)).toString('utf8');
        expect(python).toContain(`t = np.array([${frame.knots.map(String).join(', ')}])`);
        expect(python).toContain('make_interp_spline(u, points, k=3, bc_type=([(1, ');

        // Closed, the B-spline panel takes its tables and code away again.
        await page.locator(`${PANEL} .sl-panel__toggle`).click();
        await expect.poll(() => page.locator('[data-testid="export-table"] option[value="bspline-knots"]').isDisabled()).toBe(true);
      },
    );
  });

  test('a long curve shows the rows near the selected point, and the point moves them', async () => {
    const points = Array.from({ length: 30 }, (_, i) => `${i},${(i * 7) % 5}`).join(';');
    await withPage(
      { url: `#v=1&panels=bspline&bspline-interpolate=natural&points=${points}&selected-point=20`, viewport: VIEWPORT },
      async ({ page }) => {
        const rows = page.locator(`${BRIDGE} [data-testid="bspline-system"] tbody tr`);
        await rows.first().waitFor();
        // 30 unknowns: the 12 rows 14 .. 25 around point 20, the band's columns with gaps for the zeros.
        expect(await rows.count()).toBe(12);
        expect(await rows.first().getAttribute('data-row')).toBe('14');
        expect(await page.locator(`${BRIDGE} .sl-panel__note`).textContent()).toBe(
          'Rows 14 to 25 of 30: select a point on the canvas to see the rows near it.',
        );
        expect(await page.locator(`${BRIDGE} [data-testid="bspline-compare"] tbody`).first().getAttribute('data-interval')).toBe('14');
        await page.evaluate(() => {
          const lab = (document.getElementById('spline-lab') as Lab).splineLab;
          lab.store.update((state) => ({ ...state, view: { ...state.view, selectedPoint: 0 } }));
        });
        await expect.poll(() => rows.first().getAttribute('data-row')).toBe('0');
        const largest = Number(await page.locator(`${BRIDGE} [data-testid="bspline-largest"]`).getAttribute('data-value'));
        expect(largest).toBeLessThan(TOLERANCE);
      },
    );
  });

  test.each(['en', 'fr'])('axe finds nothing to fix in interpolate mode, in %s', async (language) => {
    await withPage(
      { url: `?lang=${language}#v=1&panels=bspline&bspline-interpolate=natural&selected-point=1`, viewport: VIEWPORT },
      async ({ page }) => {
        await page.locator(`${BRIDGE} [data-testid="bspline-compare"] tbody`).first().waitFor();
        if (language === 'fr') {
          expect(await page.locator(`${BRIDGE} h3`).first().textContent()).toBe(
            'Le pont avec le cours\u00a0: la spline C² est une B-spline cubique',
          );
          await page.setViewportSize({ width: VIEWPORT.width, height: 2400 });
          await page.locator(BRIDGE).screenshot({ path: `${ARTIFACTS_DIR}bspline-bridge-fr.png` });
          await page.setViewportSize(VIEWPORT);
        }
        await expectNoAxeViolations(page, `B-spline panel in interpolate mode, ${language}`);
      },
    );
  });
});
