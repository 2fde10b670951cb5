/**
 * The family of issue 15 outside the core: the state changes of the curve mode and of
 * Kochanek–Bartels's knot shapes, the link's settings for them, the overshoot of a function
 * y(x) against dense samples of the core's curve, and the SciPy export of a Kochanek–Bartels
 * curve (PPoly), evaluated here against the core.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { loadSplineCore, type SplineCore, type Vec2 } from '../web/src/core';
import { insertPoint } from '../web/src/state/curve-edits';
import { knotShapeAt, setBias, setContinuity, setCurveMode, setKnotShape } from '../web/src/state/family-edits';
import { deletePoint } from '../web/src/state/point-edits';
import { DEFAULT_STATE, type EditorState, toSplineInput } from '../web/src/state/state';
import { decodeHash, encodeHash } from '../web/src/state/url';
import { scipySnippet } from '../web/src/views/export/snippets';
import { slopesTable } from '../web/src/views/export/tables';
import { stateWith } from './state-fixture';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

const KB: EditorState = stateWith({ family: 'kochanek-bartels', tension: 0.2, continuity: 0.3, bias: -0.1 });

describe('the curve mode', () => {
  test('function mode sorts the points by x, opens the curve, and takes the selection and the knot shapes along', () => {
    const state: EditorState = stateWith(
      {
        closed: true,
        points: [
          [2, 0],
          [0, 1],
          [1, 3],
        ],
        selectedPoint: 0,
        knotShapes: [{ tension: 1, continuity: 0, bias: 0 }],
      },
      KB,
    );
    const function_ = setCurveMode(state, 'function');
    expect(function_.curve.points).toEqual([
      [0, 1],
      [1, 3],
      [2, 0],
    ]);
    expect(function_.curve.closed).toBe(false);
    expect(function_.view.selectedPoint).toBe(2);
    expect(function_.curve.knotShapes).toEqual([null, null, { tension: 1, continuity: 0, bias: 0 }]);
    expect(setCurveMode(function_, 'function')).toBe(function_);
    expect(setCurveMode(function_, 'curve').curve.points).toBe(function_.curve.points);
    // The core's input: no parametrization, the x values as knots.
    expect(toSplineInput(function_.curve)).toMatchObject({ mode: 'function', parametrization: undefined, knots: undefined });
  });
});

describe('Kochanek–Bartels knot shapes', () => {
  test('a knot takes its own values from the defaults; the others keep following the defaults', () => {
    const shaped = setKnotShape(KB, 2, { continuity: -1 });
    expect(shaped.curve.knotShapes).toEqual([null, null, { tension: 0.2, continuity: -1, bias: -0.1 }]);
    expect(knotShapeAt(setContinuity(shaped, 0.9).curve, 1)).toEqual({ tension: 0.2, continuity: 0.9, bias: -0.1 });
    expect(knotShapeAt(setContinuity(shaped, 0.9).curve, 2).continuity).toBe(-1);
    expect(setKnotShape(shaped, 2, { continuity: -1 })).toBe(shaped);
    expect(setKnotShape(shaped, 9, { bias: 1 })).toBe(shaped);
    expect(setBias(shaped, -0.1)).toBe(shaped);
  });

  test('inserting and deleting points keeps each knot’s shape with its point', () => {
    const shaped = setKnotShape(KB, 2, { bias: 1 });
    const inserted = insertPoint(shaped, 0, [-2, 0], 0.5);
    expect(inserted.curve.knotShapes[3]?.bias).toBe(1);
    expect(inserted.curve.knotShapes[1]).toBeNull();
    expect(deletePoint(inserted, 3).curve.knotShapes).toEqual([]);
    expect(deletePoint(inserted, 0).curve.knotShapes[2]?.bias).toBe(1);
  });

  test('a link carries the mode, continuity, bias and the knots’ own shapes, and names a bad one', () => {
    const state = setCurveMode(setKnotShape(KB, 1, { tension: 0.5, continuity: -0.25 }), 'function');
    const decoded = decodeHash(encodeHash(state));
    expect(decoded.ok && decoded.state).toEqual(state);
    expect(decodeHash('#method=kochanek-bartels&knot-shapes=1,0,2,0')).toMatchObject({
      ok: false,
      message: 'The continuity c at knot u1 is 2; it must be a number from -1 to 1.',
    });
    expect(decodeHash('#knot-shapes=7,0,0,0')).toMatchObject({ ok: false, message: expect.stringContaining('knot u7') });
    expect(decodeHash('#bias=-1.5')).toMatchObject({ ok: false, message: 'The bias b is -1.5; it must be a number from -1 to 1.' });
    // The course's links stay as they were: nothing of the family is written at its defaults.
    expect(encodeHash(DEFAULT_STATE)).not.toMatch(/mode|continuity|bias|knot-shapes/);
  });
});

describe('overshoot of a function y(x)', () => {
  const STEP: Vec2[] = [0, 0, 0, 1, 1, 1].map((y, x) => [x, y] as const);

  /** The largest excursion of interval i beyond its data, from 2000 samples of the core's curve. */
  function sampledBeyond(state: EditorState): number[] {
    const solution = core.solver().solve(toSplineInput(state.curve));
    const samples = solution.sample(2000);
    const beyond = Array.from({ length: solution.intervalCount }, () => 0);
    samples.interval.forEach((interval, k) => {
      const [start, end] = [state.curve.points[interval] as Vec2, state.curve.points[interval + 1] as Vec2];
      const y = samples.value[2 * k + 1] as number;
      const excursion = Math.max(y - Math.max(start[1], end[1]), Math.min(start[1], end[1]) - y);
      beyond[interval] = Math.max(beyond[interval] as number, excursion);
    });
    return beyond;
  }

  test('the natural spline at a step: each flagged interval is where the samples leave the data, by as much', () => {
    const state: EditorState = stateWith({ mode: 'function', points: STEP });
    const sampled = sampledBeyond(state);
    const flagged = core.solver().solve(toSplineInput(state.curve)).overshoots();
    expect(flagged.map((overshoot) => overshoot.interval)).toEqual(
      sampled.flatMap((beyond, interval) => (beyond > 1e-9 ? [interval] : [])),
    );
    for (const overshoot of flagged) expect(overshoot.beyond).toBeCloseTo(sampled[overshoot.interval] as number, 6);
  });

  test('the monotone cubic never overshoots; Akima keeps a straight run straight', () => {
    const monotone = core.solver().solve(toSplineInput(stateWith({ mode: 'function', family: 'monotone', points: STEP }).curve));
    expect(monotone.overshoots()).toEqual([]);
    const akima = core.solver().solve(toSplineInput(stateWith({ mode: 'function', family: 'akima', points: STEP }).curve));
    expect(akima.overshoots()).toEqual([]);
  });
});

describe('exports of the family', () => {
  test('the SciPy snippet of a Kochanek–Bartels curve is PPoly of the core’s cubics', () => {
    const state = setKnotShape(KB, 2, { continuity: -0.8 });
    const solution = core.solver().solve(toSplineInput(state.curve));
    const { code } = scipySnippet(state.curve, solution);
    expect(code).toContain('spline = PPoly(c, u)');
    // Python's trailing commas dropped, the array is JSON.
    const array = /c = np\.array\((\[[\s\S]*?\n\])\)/.exec(code)?.[1] ?? '[]';
    const c = JSON.parse(array.replace(/,(\s*\])/g, '$1')) as Vec2[][];
    for (let interval = 0; interval < solution.intervalCount; interval += 1) {
      const h = (solution.knots[interval + 1] as number) - (solution.knots[interval] as number);
      for (const ubar of [0, 0.3, 1]) {
        const t = ubar * h;
        const value = ([0, 1] as const).map((axis) => c.reduce((sum, row) => sum * t + (row[interval] as Vec2)[axis], 0));
        const expected = solution.evaluate(interval, ubar).value;
        expect(value[0]).toBeCloseTo(expected[0], 12);
        expect(value[1]).toBeCloseTo(expected[1], 12);
      }
    }
  });

  test('the SciPy snippet of the monotone and Akima cubics names SciPy’s own interpolators', () => {
    for (const [family, name] of [
      ['monotone', 'PchipInterpolator'],
      ['akima', 'Akima1DInterpolator'],
    ] as const) {
      const state: EditorState = stateWith({ mode: 'function', family });
      expect(scipySnippet(state.curve, core.solve(toSplineInput(state.curve))).code).toContain(`spline = ${name}(u, points)`);
    }
  });

  test('the slopes table of a Kochanek–Bartels curve has its incoming slopes', () => {
    const state = setKnotShape(KB, 1, { continuity: 1 });
    const solution = core.solve(toSplineInput(state.curve));
    const table = slopesTable(state.curve, solution);
    expect(table.columns.map((column) => column.key)).toContain('dy_du_incoming');
    expect(table.rows[1]?.slice(-2)).toEqual(Array.from(solution.incomingSlopes?.subarray(2, 4) ?? []));
  });
});
