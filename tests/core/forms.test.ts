/**
 * The core entry's forms of one cubic, de Casteljau and the uniform B-spline, against their
 * defining equations: the Hermite form is the curve's points and slopes, each matrix maps one form
 * onto the other, de Casteljau's point is the curve at ū, and the B-spline is C2 with the values
 * worked out by hand in the Rust tests (crates/spline-core/tests/forms.rs); and the CLI's
 * "bspline": true, which prints the B-spline's segments as Bézier points.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { runSolve, type SolveIo } from '../../web/src/cli/solve';
import {
  type Basis,
  bsplineSegmentBeside,
  bsplineSegmentPoints,
  type FourPoints,
  loadSplineCore,
  pairAt,
  type SplineCore,
  SplineError,
  type SplineInput,
  type Vec2,
  wasmSolveCount,
} from '../../web/src/core';
import { english } from '../../web/src/messages';
import { DEFAULT_STATE, toSplineInput } from '../../web/src/state/state';
import { texNumber, texOperand } from '../../web/src/ui/tex';
import { buildStep } from '../../web/src/views/stepper/steps';

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

/** The page's first curve: five unevenly spaced points. */
const POINTS = DEFAULT_STATE.curve.points;
/** Chordal knots, so that every h_i differs from 1. */
const CURVE: SplineInput = { points: POINTS, method: 'natural', parametrization: 'chordal' };
const DIGITS = 12;

/** M G, row by row, for x and y alike. */
function apply(matrix: Basis, column: FourPoints): Vec2[] {
  return matrix.map(
    (row): Vec2 => [
      row.reduce((sum, weight, j) => sum + weight * (column[j] as Vec2)[0], 0),
      row.reduce((sum, weight, j) => sum + weight * (column[j] as Vec2)[1], 0),
    ],
  );
}

function expectPointsClose(actual: readonly Vec2[], expected: readonly Vec2[]): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((point, k) => {
    expect(point[0]).toBeCloseTo((expected[k] as Vec2)[0], DIGITS);
    expect(point[1]).toBeCloseTo((expected[k] as Vec2)[1], DIGITS);
  });
}

describe('the forms of one interval', () => {
  it('are the points and slopes of the curve, and each matrix maps one form onto the next', () => {
    const solution = core.solver().solve(CURVE);
    for (let i = 0; i < solution.intervalCount; i += 1) {
      const forms = solution.forms(i);
      const [from, to] = [POINTS[i] as Vec2, POINTS[i + 1] as Vec2];
      // Chordal knots: h_i = |P_{i+1} - P_i|.
      expect(forms.h).toBeCloseTo(Math.hypot(to[0] - from[0], to[1] - from[1]), DIGITS);
      const { start, end, startSlope, endSlope } = forms.hermite;
      expectPointsClose([start, end], [from, to]);
      expectPointsClose([startSlope, endSlope], [pairAt(solution.slopes, i), pairAt(solution.slopes, i + 1)]);
      const hermite: FourPoints = [start, end, startSlope, endSlope];
      expectPointsClose(apply(forms.hermiteToPower, hermite), forms.power);
      expectPointsClose(apply(forms.hermiteToBezier, hermite), forms.bezier);
      expectPointsClose(apply(forms.bezierToPower, forms.bezier), forms.power);
      // The knots enter where MATH.md says: a1 = h m_i, B1 = P_i + h m_i / 3.
      expect(forms.hermiteToPower[1]).toEqual([0, 0, forms.h, 0]);
      expect(forms.hermiteToBezier[1]?.[2]).toBeCloseTo(forms.h / 3, DIGITS);
    }
  });

  it('name the slopes an interval starts and ends with where they are one-sided (Kochanek–Bartels)', () => {
    const solution = core.solver().solve({ points: POINTS, method: 'kochanek-bartels', continuity: 0.5 });
    const incoming = solution.incomingSlopes;
    expect(incoming).not.toBeNull();
    expect(Array.from(incoming ?? [])).not.toEqual(Array.from(solution.slopes));
    for (let i = 0; i < solution.intervalCount; i += 1) {
      const { startSlope, endSlope } = solution.forms(i).hermite;
      expectPointsClose([startSlope, endSlope], [pairAt(solution.slopes, i), pairAt(incoming ?? [], i + 1)]);
    }
  });

  it('refuses an interval the solution does not have', () => {
    const solution = core.solver().solve(CURVE);
    expect(() => solution.forms(4)).toThrow(RangeError);
    expect(() => solution.deCasteljau(0, 1.5)).toThrow(RangeError);
  });
});

describe("de Casteljau's construction", () => {
  it('ends on the curve at ū, each level dividing the legs of the one before at ū', () => {
    const solution = core.solver().solve(CURVE);
    for (const ubar of [0, 0.2, 0.5, 0.9, 1]) {
      const construction = solution.deCasteljau(2, ubar);
      expectPointsClose([construction.point], [solution.evaluate(2, ubar).value]);
      const between = (a: Vec2, b: Vec2): Vec2 => [(1 - ubar) * a[0] + ubar * b[0], (1 - ubar) * a[1] + ubar * b[1]];
      const [b0, b1, b2, b3] = construction.control;
      expectPointsClose(construction.first, [between(b0, b1), between(b1, b2), between(b2, b3)]);
      const [f0, f1, f2] = construction.first;
      expectPointsClose(construction.second, [between(f0, f1), between(f1, f2)]);
    }
  });
});

describe("the stepper's point at ū", () => {
  it('is also written as the Bézier form of the interval, with its B0..B3 and Bernstein weights', () => {
    const { curve } = DEFAULT_STATE;
    const solution = core.solver().solve(toSplineInput(curve));
    const input = { curve, solution, t: english, ubar: 0.3, evaluate: (i: number, t: number) => solution.evaluate(i, t) };
    // Sub-step 3 of stage 4 is the point at ū on interval 1.
    const step = buildStep({ stage: 4, index: 3 }, input);
    const [x] = step.blocks[2]?.formulas[0]?.lines ?? [];
    const b = [0, 1, 2, 3].map((k) => pairAt(solution.bezier, 4 + k)[0]);
    // (1 - ū)³, 3(1 - ū)²ū, 3(1 - ū)ū², ū³ at ū = 0.3: 0.343, 0.441, 0.189, 0.027.
    const weights = [0.343, 0.441, 0.189, 0.027];
    expect(x?.substituted).toBe(
      weights.map((w, k) => `${k === 0 ? texNumber(w) : texOperand(w)}\\cdot ${texOperand(b[k] as number)}`).join(' + '),
    );
    expect(x?.result).toBe(texNumber(solution.evaluate(1, 0.3).value[0]));
    expect(weights.reduce((sum, w, k) => sum + w * (b[k] as number), 0)).toBeCloseTo(solution.evaluate(1, 0.3).value[0], 12);
  });
});

describe('the uniform cubic B-spline', () => {
  const SQUARE: Vec2[] = [
    [0, 0],
    [6, 0],
    [6, 6],
    [0, 6],
  ];

  it('of a square starts at (5, 1), passes (5.75, 3) and ends at (5, 5)', () => {
    const bspline = core.solver().bspline({ points: SQUARE });
    expect(bspline.intervalCount).toBe(1);
    expectPointsClose(
      [0, 0.5, 1].map((t) => bspline.evaluate(0, t).value),
      [
        [5, 1],
        [5.75, 3],
        [5, 5],
      ],
    );
    // Its Bézier points by the 1/3, 2/3 rule are the Bézier form of its one segment.
    const segment = core.bsplineSegmentBezier(bsplineSegmentPoints(SQUARE, 0));
    expectPointsClose(segment.bezier, [
      [5, 1],
      [6, 2],
      [6, 4],
      [5, 5],
    ]);
    expectPointsClose(
      segment.bezier,
      [0, 1, 2, 3].map((k) => pairAt(bspline.bezier, k)),
    );
  });

  it('is C2 at every joint, open and closed, as the core describes it', () => {
    for (const closed of [false, true]) {
      const bspline = core.solver().bspline({ points: POINTS, closed, method: 'cardinal' });
      expect(bspline.intervalCount).toBe(closed ? POINTS.length : POINTS.length - 3);
      const joints = bspline.describe().joints;
      expect(joints.length).toBeGreaterThan(0);
      for (const joint of joints) expect(joint.continuity).toBe(2);
    }
  });

  it('lies beside the interpolating curve: segment i - 1 beside interval i, none at the ends of an open curve', () => {
    expect([0, 1, 2, 3].map((i) => bsplineSegmentBeside(5, false, i))).toEqual([null, 0, 1, null]);
    expect([0, 1, 4].map((i) => bsplineSegmentBeside(5, true, i))).toEqual([4, 0, 3]);
    expect(bsplineSegmentPoints(POINTS, 4)).toEqual([POINTS[4], POINTS[0], POINTS[1], POINTS[2]]);
  });

  it('names what is wrong with too few points, and counts as one solve', () => {
    const before = wasmSolveCount();
    const error = (() => {
      try {
        core.bspline({ points: SQUARE.slice(0, 3) });
      } catch (cause) {
        return cause;
      }
      return null;
    })();
    expect(error).toBeInstanceOf(SplineError);
    expect((error as SplineError).code).toBe('too-few-points');
    expect((error as SplineError).message).toBe('This curve needs at least 4 points; it has 3.');
    expect(core.bspline({ points: SQUARE.slice(0, 3), closed: true }).intervalCount).toBe(3);
    expect(wasmSolveCount() - before).toBe(2);
  });
});

describe('npm run solve with "bspline": true', () => {
  /** runSolve on `text` as standard input, with its output collected. */
  async function solveText(text: string): Promise<{ status: number; out: string; error: string }> {
    let out = '';
    let error = '';
    const io: SolveIo = {
      readFile: () => Promise.reject(new Error('no files here')),
      readStdin: () => Promise.resolve(text),
      writeOut: (chunk) => {
        out += chunk;
      },
      writeError: (chunk) => {
        error += chunk;
      },
    };
    return { status: await runSolve(['-'], core, io), out, error };
  }

  it("adds the B-spline's segments as Bézier points: the square's (5, 1), (6, 2), (6, 4), (5, 5)", async () => {
    const run = await solveText(
      JSON.stringify({
        cases: [
          {
            name: 'square',
            points: [
              [0, 0],
              [6, 0],
              [6, 6],
              [0, 6],
            ],
            bspline: true,
          },
        ],
      }),
    );
    expect(run.status).toBe(0);
    const [square] = (JSON.parse(run.out) as { cases: { name: string; bspline: { segments: Vec2[][] }; knots: number[] }[] }).cases;
    expect(square?.knots).toEqual([0, 1, 2, 3]);
    const [segment] = square?.bspline.segments ?? [];
    expectPointsClose(segment ?? [], [
      [5, 1],
      [6, 2],
      [6, 4],
      [5, 5],
    ]);
  });

  it('closed, a segment per point; a case without it has none; a flag that is not a boolean is named', async () => {
    const closed = await solveText(
      JSON.stringify({
        points: [
          [0, 0],
          [6, 0],
          [6, 6],
        ],
        closed: true,
        bspline: true,
      }),
    );
    expect((JSON.parse(closed.out) as { bspline: { segments: unknown[] } }).bspline.segments).toHaveLength(3);
    const plain = await solveText(
      JSON.stringify({
        points: [
          [0, 0],
          [6, 0],
          [6, 6],
        ],
      }),
    );
    expect(JSON.parse(plain.out)).not.toHaveProperty('bspline');
    const wrong = await solveText(
      JSON.stringify({
        points: [
          [0, 0],
          [6, 0],
          [6, 6],
        ],
        bspline: 'yes',
      }),
    );
    expect(wrong.status).toBe(1);
    expect(wrong.error).toBe('"bspline" must be true or false.\n');
    const few = await solveText(
      JSON.stringify({
        points: [
          [0, 0],
          [6, 0],
          [6, 6],
        ],
        bspline: true,
      }),
    );
    expect(few.error).toBe('This curve needs at least 4 points; it has 3.\n');
  });
});
