/**
 * B-splines and NURBS through the typed entry (web/src/core/bspline.ts over the module
 * crates/spline-bspline-wasm): every case of tests/fixtures/bspline-scipy.json (SciPy's BSpline;
 * written by tests/fixtures/generate-bspline.py) to 1e-12 relative, the circle at radius 1, the
 * interpolating cubic against the solve() of the Hermite methods, and the sentences for bad input.
 */
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { runSolve, type SolveIo } from '../../web/src/cli/solve';
import {
  type BSplineCore,
  type BSplineCurve,
  loadBSplineCore,
  loadSplineCore,
  type SplineCore,
  SplineError,
  type Vec2,
} from '../../web/src/core';
import { expectClose } from './helpers';

/** One case of the SciPy reference file. */
interface ScipyCase {
  readonly kind: 'clamped' | 'uniform' | 'custom';
  readonly degree: number;
  readonly knots: number[];
  readonly control: Vec2[];
  readonly weights: number[] | null;
  readonly at: number[];
  readonly values: Vec2[];
  readonly first: Vec2[];
  readonly second: Vec2[];
  readonly basis: number[][];
  readonly basis_first: number[][];
}

const CASES = (JSON.parse(readFileSync(new URL('../fixtures/bspline-scipy.json', import.meta.url), 'utf8')) as { cases: ScipyCase[] })
  .cases;
const TOLERANCE = 1e-12;

let bsplines: BSplineCore;
let core: SplineCore;
beforeAll(async () => {
  [bsplines, core] = await Promise.all([loadBSplineCore(), loadSplineCore()]);
});

function referenceCurve(reference: ScipyCase): BSplineCurve {
  return bsplines.curve({
    degree: reference.degree,
    kind: 'custom',
    knots: reference.knots,
    control: reference.control,
    weights: reference.weights ?? undefined,
  });
}

describe("SciPy's BSpline", () => {
  it('has the 30 cases, half of them rational', () => {
    expect(CASES).toHaveLength(30);
    expect(CASES.filter((reference) => reference.weights !== null)).toHaveLength(15);
  });

  it.each(CASES.map((reference, number) => [number, reference] as const))(
    'case %i: values, derivatives and de Boor',
    (number, reference) => {
      const curve = referenceCurve(reference);
      const points = curve.points(reference.at);
      const label = `case ${number} (${reference.kind}, p = ${reference.degree})`;
      expectClose(
        points.flatMap((point) => point.value),
        reference.values.flat(),
        `${label} C`,
        TOLERANCE,
      );
      expectClose(
        points.flatMap((point) => point.first),
        reference.first.flat(),
        `${label} C'`,
        TOLERANCE,
      );
      if (reference.degree >= 2 || reference.weights !== null) {
        expectClose(
          points.flatMap((point) => point.second),
          reference.second.flat(),
          `${label} C''`,
          TOLERANCE,
        );
      }
      expectClose(
        reference.at.flatMap((u) => curve.deBoor(u).point),
        reference.values.flat(),
        `${label} de Boor`,
        TOLERANCE,
      );
      expectClose(curve.basis(reference.at).flat(), reference.basis.flat(), `${label} N_i,p`, TOLERANCE);
    },
  );
});

describe('the presets', () => {
  it('draws the circle at radius 1 within 1e-12, with weights √2/2 at the corners', () => {
    const circle = bsplines.circle([0, 0], 1);
    expect(circle.control).toHaveLength(9);
    expect(circle.weights[1]).toBe(Math.SQRT1_2);
    const at = Array.from({ length: 501 }, (_, k) => k / 500);
    for (const { value } of circle.points(at)) expect(Math.abs(Math.hypot(...value) - 1)).toBeLessThanOrEqual(1e-12);
  });

  it('draws the ellipse on its equation', () => {
    const ellipse = bsplines.ellipse([1, 2], [3, 0.5]);
    for (const [x, y] of ellipse.sample(16)) expect(Math.abs(((x - 1) / 3) ** 2 + ((y - 2) / 0.5) ** 2 - 1)).toBeLessThan(1e-12);
  });
});

describe('de Boor, knot insertion and the Bézier form', () => {
  const control: Vec2[] = [
    [0, 0],
    [1, 2],
    [3, 2.5],
    [4, 0],
    [6, 1],
    [7, 3],
  ];

  it('records each affine combination with its numbers', () => {
    const curve = bsplines.curve({ degree: 3, kind: 'clamped', control });
    const u = 1.4;
    const construction = curve.deBoor(u);
    expect(construction.span).toBe(4);
    expect(construction.start).toHaveLength(4);
    expect(construction.steps).toHaveLength(6);
    for (const step of construction.steps) {
      const [left, right] = [curve.knots[step.leftKnot] ?? Number.NaN, curve.knots[step.rightKnot] ?? Number.NaN];
      expect(step.alpha).toBe((u - left) / (right - left));
      expectClose(
        step.point,
        [0, 1, 2].map((c) => (1 - step.alpha) * (step.left[c] ?? 0) + step.alpha * (step.right[c] ?? 0)),
        'd_j^r',
        1e-15,
      );
    }
  });

  it('keeps the curve when a knot is inserted, and splits it into Bézier spans', () => {
    const curve = bsplines.curve({ degree: 3, kind: 'uniform', control, weights: [1, 2, 0.5, 1, 1.5, 1] });
    const inserted = curve.insertKnot(4.5);
    expect(inserted.span).toBe(4);
    expect(inserted.factors).toHaveLength(3);
    const at = [3, 3.7, 4.5, 5.2, 6];
    expectClose(
      inserted.curve.points(at).flatMap((p) => p.value),
      curve.points(at).flatMap((p) => p.value),
      'inserted',
      1e-12,
    );
    const spans = curve.bezierSpans();
    expect(spans.map((span) => [span.start, span.end])).toEqual([
      [3, 4],
      [4, 5],
      [5, 6],
    ]);
    expect(curve.hermiteSpans()).toBeNull();
  });
});

describe('the bridge to the course', () => {
  const points: Vec2[] = [
    [0, 0],
    [1, 2.5],
    [2.5, 1],
    [4, 3],
    [5.5, -0.5],
  ];

  it.each([
    ['natural', 'natural'],
    ['clamped', 'clamped'],
    ['not-a-knot', 'not-a-knot'],
  ] as const)('the %s cubic B-spline is the %s spline of solve(), coefficient for coefficient', (end, method) => {
    const endSlopes: [Vec2, Vec2] = [
      [1, -2],
      [0.5, 3],
    ];
    const solution = core.solve({ points, parametrization: 'chordal', method, endSlopes });
    const interpolation = bsplines.interpolate({ points, parametrization: 'chordal', end, endSlopes });
    expectClose(interpolation.parameters, solution.knots, 'knots', 1e-15);
    const at = Array.from(solution.knots);
    expectClose(
      interpolation.curve.points(at).flatMap((p) => p.value),
      points.flat(),
      'through the points',
      1e-12,
    );
    if (end !== 'not-a-knot') {
      const spans = interpolation.curve.hermiteSpans() ?? [];
      expectClose(
        spans.flatMap((span) => span.a.flat()),
        solution.coefficients,
        'a0..a3',
        1e-12,
      );
    }
    expect(interpolation.system.diagonal).toHaveLength(end === 'not-a-knot' ? points.length - 2 : points.length);
    expectClose(interpolation.system.solution.flat(), interpolation.curve.control.slice(1, -1).flat(), 'the system solves for P_1..', 0);
  });
});

describe('bad input', () => {
  function refusal(make: () => unknown): SplineError {
    try {
      make();
    } catch (error) {
      if (error instanceof SplineError) return error;
      throw error;
    }
    throw new Error('accepted');
  }

  it('refuses a decreasing knot vector, a multiplicity above the degree, the wrong length and a weight that is not positive', () => {
    const control: Vec2[] = [
      [0, 0],
      [1, 1],
      [2, 0],
      [3, 1],
    ];
    const decreasing = refusal(() => bsplines.curve({ degree: 2, kind: 'custom', knots: [0, 0, 0, 2, 1, 3, 3], control }));
    expect(decreasing.code).toBe('knots-decreasing');
    expect(decreasing.message).toBe('A knot vector never decreases: u4 is smaller than u3.');
    const repeated = refusal(() => bsplines.curve({ degree: 1, kind: 'custom', knots: [0, 0, 1, 1, 2, 2], control }));
    expect(repeated.code).toBe('knot-multiplicity');
    const length = refusal(() => bsplines.curve({ degree: 3, kind: 'custom', knots: [0, 1, 2], control }));
    expect(length.message).toBe('The knot vector needs 8 knots (control points + degree + 1); it has 3.');
    const weight = refusal(() => bsplines.curve({ degree: 3, kind: 'clamped', control, weights: [1, 0, 1, 1] }));
    expect([weight.code, weight.index]).toEqual(['non-positive-weight', 1]);
    const degree = refusal(() => bsplines.curve({ degree: 6, kind: 'clamped', control }));
    expect(degree.message).toBe('The degree must be a whole number from 1 to 5; it is 6.');
    const outside = refusal(() => bsplines.curve({ degree: 3, kind: 'clamped', control }).points([2]));
    expect(outside.code).toBe('parameter-outside-domain');
  });
});

/** `npm run solve` on one document given on standard input: its exit status, output and error. */
async function solveDocument(document: unknown): Promise<{ status: number; out: string; error: string }> {
  let out = '';
  let error = '';
  const io: SolveIo = {
    readFile: () => Promise.reject(new Error('no files here')),
    readStdin: () => Promise.resolve(JSON.stringify(document)),
    writeOut: (chunk) => {
      out += chunk;
    },
    writeError: (chunk) => {
      error += chunk;
    },
  };
  const status = await runSolve(['-'], core, io);
  return { status, out, error: error.trim() };
}

describe('the command line', () => {
  it("prints SciPy's values and first derivatives of every reference case, weights left out where they are 1", async () => {
    const cases = CASES.map((reference, number) => ({
      name: `case ${number}`,
      nurbs: { degree: reference.degree, knots: reference.knots, control: reference.control, weights: reference.weights ?? undefined },
      at: reference.at,
    }));
    const { status, out } = await solveDocument({ cases });
    expect(status).toBe(0);
    const printed = (JSON.parse(out) as { cases: { name: string; values: Vec2[]; derivatives: Vec2[] }[] }).cases;
    for (const [number, reference] of CASES.entries()) {
      const result = printed[number];
      expect(result?.name).toBe(`case ${number}`);
      expectClose(result?.values.flat() ?? [], reference.values.flat(), `case ${number} values`, TOLERANCE);
      expectClose(result?.derivatives.flat() ?? [], reference.first.flat(), `case ${number} derivatives`, TOLERANCE);
    }
  });

  it.each([
    [{ knots: [0, 0, 0, 2, 1, 3, 3] }, 'A knot vector never decreases: u4 is smaller than u3.'],
    [{ knots: [0, 0, 1, 1] }, 'The knot vector needs 7 knots (control points + degree + 1); it has 4.'],
    [{ weights: [1, -1, 1, 1] }, 'Weight w1 must be a number greater than 0.'],
    [{ degree: 2.5 }, '"degree" must be a whole number from 1 to 5.'],
    [{ control: [[0, 0], [1]] }, '"control" must be a list of [x, y] pairs of numbers.'],
  ])('refuses %j with a sentence', async (change, sentence) => {
    const nurbs = {
      degree: 2,
      knots: [0, 0, 0, 1, 2, 2, 2],
      control: [
        [0, 0],
        [1, 1],
        [2, 0],
        [3, 1],
      ],
      ...change,
    };
    expect(await solveDocument({ nurbs, at: [0.5] })).toEqual({ status: 1, out: '', error: sentence });
  });
});
