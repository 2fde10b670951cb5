/**
 * The bridge to the course (issue 27, item 4) from Node: the interpolating cubic B-spline of the
 * B-spline core equals the C² spline that the curve core solves (natural, clamped, not-a-knot;
 * uniform, chordal, centripetal and custom knots; random points) to 1e-12, interval by interval
 * (its a0..a3) and at points inside the intervals (its values and first derivatives against the
 * Hermite cubic's own formula); the frame's bridge (app/bspline-frame.ts) says so with the largest
 * difference; and the description says what the B-spline is, in both languages.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { BSplineSolver } from '../../web/src/app/bspline-frame';
import { seededRandom } from '../../web/src/cli/random-walk';
import {
  type BSplineCore,
  type BSplineEnd,
  loadBSplineCore,
  loadSplineCore,
  type Parametrization,
  type SplineCore,
  type Vec2,
} from '../../web/src/core';
import { loadLanguage } from '../../web/src/messages';
import { setBSplineInterpolate } from '../../web/src/state/bspline';
import { DEFAULT_STATE, type EditorState, editView } from '../../web/src/state/state';
import type { BSplineFrame } from '../../web/src/view/frame';
import { bsplineText } from '../../web/src/views/description/bspline-text';
import { stateWith } from '../state-fixture';
import { expectClose } from './helpers';

const TOLERANCE = 1e-12;
const ENDS: readonly BSplineEnd[] = ['natural', 'clamped', 'not-a-knot'];
const PARAMETRIZATIONS: readonly Parametrization[] = ['uniform', 'chordal', 'centripetal', 'custom'];

let bsplines: BSplineCore;
let core: SplineCore;
beforeAll(async () => {
  [bsplines, core] = await Promise.all([loadBSplineCore(), loadSplineCore()]);
});

/** Random points (4 to 12) and, for 'custom', increasing knots with uneven steps. */
function randomCase(seed: number): { points: Vec2[]; knots: number[]; endSlopes: [Vec2, Vec2] } {
  const random = seededRandom(seed);
  const count = 4 + Math.floor(random() * 9);
  const points = Array.from({ length: count }, () => [10 * random() - 5, 10 * random() - 5] as const);
  let u = 0;
  const knots = points.map(() => (u += 0.25 + 2 * random()));
  return {
    points,
    knots,
    endSlopes: [
      [4 * random() - 2, 4 * random() - 2],
      [4 * random() - 2, 4 * random() - 2],
    ],
  };
}

/** The Hermite cubic a0 + a1 ū + a2 ū² + a3 ū³ and its dP/du = (a1 + 2 a2 ū + 3 a3 ū²)/h, one coordinate. */
function hermiteAt(a: readonly number[], ubar: number, h: number): [number, number] {
  const [a0 = 0, a1 = 0, a2 = 0, a3 = 0] = a;
  return [a0 + ubar * (a1 + ubar * (a2 + ubar * a3)), (a1 + ubar * (2 * a2 + 3 * a3 * ubar)) / h];
}

describe('the interpolating cubic B-spline is the C² spline of the Hermite methods', () => {
  test.each(ENDS.flatMap((end) => PARAMETRIZATIONS.map((parametrization) => [end, parametrization] as const)))(
    '%s, %s knots, on 20 random curves',
    (end, parametrization) => {
      for (let seed = 1; seed <= 20; seed += 1) {
        const { points, knots, endSlopes } = randomCase(seed * 97 + ENDS.indexOf(end));
        const custom = parametrization === 'custom' ? knots : undefined;
        const solution = core.solve({ points, parametrization, knots: custom, alpha: 0.5, method: end, endSlopes });
        const interpolation = bsplines.interpolate({ points, parametrization, knots: custom, alpha: 0.5, end, endSlopes });
        const label = `${end}, ${parametrization}, seed ${seed}`;
        expectClose(interpolation.parameters, solution.knots, `${label}: the knots u_i`, TOLERANCE);
        const spans = interpolation.intervalSpans();
        expect(spans).toHaveLength(points.length - 1);
        expectClose(
          spans.flatMap((span) => span.a.flat()),
          solution.coefficients,
          `${label}: a0..a3`,
          TOLERANCE,
        );
        // Inside each interval, C(u) and C'(u) of the B-spline (de Boor, the core's derivatives) against the Hermite cubic.
        const at: number[] = [];
        const expected: number[] = [];
        for (let i = 0; i + 1 < points.length; i += 1) {
          const [start = 0, end_ = 0] = [solution.knots[i], solution.knots[i + 1]];
          for (const ubar of [0.125, 0.5, 0.875]) {
            at.push(start + ubar * (end_ - start));
            const a = (axis: number): number[] => [0, 1, 2, 3].map((k) => solution.coefficients[8 * i + 2 * k + axis] ?? Number.NaN);
            const [x, dx] = hermiteAt(a(0), ubar, end_ - start);
            const [y, dy] = hermiteAt(a(1), ubar, end_ - start);
            expected.push(x, y, dx, dy);
          }
        }
        const shown = interpolation.curve.points(at).flatMap((point) => [...point.value, ...point.first]);
        expectClose(shown, expected, `${label}: C and C′ inside the intervals`, 1e-11);
      }
    },
  );
});

/** The frame's B-spline of `state` once the module is there (the solver loads it on its first call). */
async function bsplineFrame(state: EditorState): Promise<BSplineFrame> {
  const solver = new BSplineSolver(core);
  const opened = editView(state, { panels: [...state.view.panels, 'bspline'] });
  await new Promise<void>((resolve) => solver.solve(opened, resolve));
  const frame = solver.solve(opened, () => {});
  if (frame === null) throw new Error('the panel is open');
  return frame;
}

describe("the frame's bridge", () => {
  test.each(ENDS)('%s: the B-spline, the Hermite spline beside it and their largest difference', async (end) => {
    const state = setBSplineInterpolate(stateWith({ parametrization: 'centripetal' }), end);
    const frame = await bsplineFrame(state);
    const bridge = frame.bridge;
    if (bridge === null) throw new Error(`no bridge: ${frame.error?.message}`);
    expect(frame.curve).toBe(bridge.interpolation.curve);
    const { points, endSlopes } = state.curve;
    const solution = core.solve({ points, parametrization: 'centripetal', alpha: state.curve.alpha, method: end, endSlopes });
    expect(bridge.hermite.flatMap((a) => a.flat())).toEqual(Array.from(solution.coefficients));
    expectClose(
      bridge.spans.flatMap((span) => span.a.flat()),
      solution.coefficients,
      'the frame’s spans',
      TOLERANCE,
    );
    expect(bridge.largestDifference).toBeLessThan(TOLERANCE);
    expect(bridge.largestDifference).toBe(
      Math.max(
        ...bridge.spans.flatMap((span, i) =>
          span.a.flatMap((pair, k) => pair.map((v, c) => Math.abs(v - (bridge.hermite[i]?.[k]?.[c] ?? NaN)))),
        ),
      ),
    );
  });

  test('interpolate mode solves the Hermite spline once per new curve, and never for a change of the view', async () => {
    let solves = 0;
    const counting: Pick<SplineCore, 'solve'> = {
      solve(input, options) {
        solves += 1;
        return core.solve(input, options);
      },
    };
    const solver = new BSplineSolver(counting);
    const state = editView(setBSplineInterpolate(DEFAULT_STATE, 'natural'), { panels: ['bspline'] });
    await new Promise<void>((resolve) => solver.solve(state, resolve));
    const first = solver.solve(state, () => {});
    expect(solves).toBe(1);
    expect(solver.solve(editView(state, { selectedPoint: 2 }), () => {})).toBe(first);
    expect(solves).toBe(1);
    const moved = { ...state, curve: { ...state.curve, points: state.curve.points.map(([x, y], i) => [x, i === 1 ? y + 1 : y] as const) } };
    expect(solver.solve(moved, () => {})).not.toBe(first);
    expect(solves).toBe(2);
    solver.solve(setBSplineInterpolate(moved, null), () => {});
    expect(solves).toBe(2);
  });

  test('a closed curve is refused with a sentence, and control mode has no bridge', async () => {
    const closed = await bsplineFrame(setBSplineInterpolate(stateWith({ closed: true }), 'natural'));
    expect([closed.curve, closed.bridge]).toEqual([null, null]);
    expect(closed.error?.message).toBe(
      'The B-spline through the points is made for an open curve: open the curve, or choose “control points”.',
    );
    expect((await bsplineFrame(DEFAULT_STATE)).bridge).toBeNull();
  });
});

describe('the description of the B-spline', () => {
  test('says its degree, knots, whether it is rational and whether the points are control or data points, in English and French', async () => {
    const [en, fr] = await Promise.all([loadLanguage('en'), loadLanguage('fr')]);
    const control = await bsplineFrame(DEFAULT_STATE);
    expect(bsplineText(en, DEFAULT_STATE, control)).toBe(
      'B-spline panel: a polynomial B-spline of degree 3 with the 5 points as its control points; clamped knot vector 0 0 0 0 1 2 2 2 2.',
    );
    const weighted = stateWith({ bspline: { ...DEFAULT_STATE.curve.bspline, degree: 2, weights: [1, 0.5] } });
    expect(bsplineText(fr, weighted, await bsplineFrame(weighted))).toBe(
      'Panneau des B-splines : une B-spline rationnelle (NURBS) de degré 2 dont les 5 points sont les points de contrôle ; vecteur nodal ancré 0 0 0 1 2 3 3 3.',
    );
    const interpolating = setBSplineInterpolate(stateWith({ parametrization: 'uniform' }), 'natural');
    const frame = await bsplineFrame(interpolating);
    expect(bsplineText(en, interpolating, frame)).toBe(
      'B-spline panel: the cubic B-spline through the 5 points as data points, with 7 control points and the knot vector 0 0 0 0 1 2 3 4 4 4 4; it is the natural spline of the same points and knots.',
    );
    expect(bsplineText(fr, interpolating, frame)).toBe(
      'Panneau des B-splines : la B-spline cubique qui passe par les 5 points, pris comme données, avec 7 points de contrôle et le vecteur nodal 0 0 0 0 1 2 3 4 4 4 4 ; c’est la spline naturelle des mêmes points et des mêmes nœuds.',
    );
    expect(bsplineText(en, DEFAULT_STATE, null)).toBe('');
    // A long knot vector is listed by its ends.
    const long = setBSplineInterpolate(
      stateWith({ points: Array.from({ length: 20 }, (_, i) => [i, (i * 7) % 5] as const), parametrization: 'uniform' }),
      'natural',
    );
    expect(bsplineText(en, long, await bsplineFrame(long))).toContain('knot vector 0 0 0 0 1 2 3 4 … 15 16 17 18 19 19 19 19;');
    // An exercise that withholds the numbers withholds the knot vector too.
    const exercise = stateWith({ exercise: { kind: 'slope', seed: 3, attemptsAllowed: 2, progress: null } }, interpolating);
    expect(bsplineText(en, exercise, frame)).toBe('');
  });
});
