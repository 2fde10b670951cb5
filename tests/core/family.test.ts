/**
 * The spline family of issue 15 through the typed entry and `npm run solve`: every case of
 * tests/fixtures/family-splines.json (SciPy's PchipInterpolator and Akima1DInterpolator, and the
 * published Kochanek–Bartels tangents, arc lengths by SciPy's quad; written by
 * tests/fixtures/generate-family.py), the special cases of Kochanek–Bartels, and the sentences
 * for bad parameters.
 */
import { execFile } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { copySolution, loadSplineCore, type SplineCore, SplineError, type SplineInput, type Vec2 } from '../../web/src/core';
import { DEFAULT_STATE } from '../../web/src/state/state';
import { expectClose } from './helpers';

/** One case of the family's reference file, in the CLI's case format. */
interface FamilyCase {
  readonly name: string;
  readonly points: Vec2[];
  readonly closed?: boolean;
  readonly mode?: 'function';
  readonly parametrization?: 'uniform';
  readonly method: string;
  readonly tension?: number[];
  readonly continuity?: number[];
  readonly bias?: number[];
  readonly knots: number[];
  readonly slopes: Vec2[];
  readonly incoming_slopes?: Vec2[];
  readonly coefficients: Vec2[][];
  readonly length: true;
  readonly lengths: { intervals: number[]; total: number };
}

const FAMILY_FILE = fileURLToPath(new URL('../fixtures/family-splines.json', import.meta.url));
const CASES = (JSON.parse(readFileSync(FAMILY_FILE, 'utf8')) as { cases: FamilyCase[] }).cases;
/** The cases of the family's methods (the others are course cases with their arc lengths). */
const FAMILY_CASES = CASES.filter((reference) => ['monotone', 'akima', 'kochanek-bartels'].includes(reference.method));
/** quad's lengths aim at 1e-13; the core's too. */
const LENGTH_TOLERANCE = 1e-11;
const SOLVE_SCRIPT = fileURLToPath(new URL('../../scripts/solve.mjs', import.meta.url));
/** The CLI starts Vite's module runner; the machine is shared. */
const CLI_TIMEOUT_MS = 60_000;

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

/** The typed entry's input for a case: per-knot lists become knot shapes. */
function familyInput(reference: FamilyCase): SplineInput {
  const { tension = [], continuity = [], bias = [] } = reference;
  return {
    points: reference.points,
    closed: reference.closed,
    mode: reference.mode,
    parametrization: reference.parametrization,
    method: reference.method as SplineInput['method'],
    knotShapes: tension.map((t, i) => ({ tension: t, continuity: continuity[i], bias: bias[i] })),
  };
}

function expectCase(
  printed: { knots: ArrayLike<number>; slopes: ArrayLike<number>; incoming: ArrayLike<number> | null; coefficients: ArrayLike<number> },
  reference: FamilyCase,
): void {
  expectClose(printed.knots, reference.knots, `${reference.name} knots`);
  expectClose(printed.slopes, reference.slopes.flat(), `${reference.name} slopes`);
  if (reference.incoming_slopes !== undefined) {
    expectClose(printed.incoming ?? [], reference.incoming_slopes.flat(), `${reference.name} incoming slopes`);
  }
  expectClose(printed.coefficients, reference.coefficients.flat(2), `${reference.name} coefficients`);
}

describe('the family reference cases', () => {
  it('has 28 cases: monotone and Akima against SciPy, Kochanek–Bartels against its published tangents, 8 course cases for arc length', () => {
    expect(CASES).toHaveLength(28);
    expect(FAMILY_CASES).toHaveLength(20);
    expect(CASES.every((reference) => reference.length)).toBe(true);
  });

  it.each(FAMILY_CASES.map((reference) => [reference.name, reference] as const))('%s through wasm', (_, reference) => {
    const held = core.solver().solve(familyInput(reference));
    const solution = copySolution(held);
    expectCase({ ...solution, incoming: solution.incomingSlopes }, reference);
    const lengths = held.lengths();
    expectClose(lengths.intervals, reference.lengths.intervals, `${reference.name} lengths`, LENGTH_TOLERANCE);
    expectClose([lengths.total], [reference.lengths.total], `${reference.name} length`, LENGTH_TOLERANCE);
  });

  it(
    'npm run solve reproduces every case from the file as it is',
    async () => {
      const stdout = await new Promise<string>((resolve, reject) => {
        execFile(process.execPath, [SOLVE_SCRIPT, FAMILY_FILE], { timeout: CLI_TIMEOUT_MS, maxBuffer: 1 << 26 }, (error, out) =>
          error === null ? resolve(out) : reject(error),
        );
      });
      const printed = (
        JSON.parse(stdout) as {
          cases: {
            knots: number[];
            slopes: Vec2[];
            incoming_slopes?: Vec2[];
            coefficients: Vec2[][];
            lengths: { intervals: number[]; total: number };
          }[];
        }
      ).cases;
      expect(printed).toHaveLength(CASES.length);
      printed.forEach((result, index) => {
        const reference = CASES[index] as FamilyCase;
        expectCase(
          {
            knots: result.knots,
            slopes: result.slopes.flat(),
            incoming: result.incoming_slopes?.flat() ?? null,
            coefficients: result.coefficients.flat(2),
          },
          reference,
        );
        expectClose(result.lengths.intervals, reference.lengths.intervals, `${reference.name} lengths`, LENGTH_TOLERANCE);
        expectClose([result.lengths.total], [reference.lengths.total], `${reference.name} length`, LENGTH_TOLERANCE);
      });
    },
    CLI_TIMEOUT_MS,
  );
});

describe('Kochanek–Bartels', () => {
  const points: Vec2[] = [
    [0, 0],
    [1, 3],
    [4, 2],
    [5, -1],
    [8, 1],
  ];

  it('is the cardinal spline with continuity and bias 0, on any knots, and has no incoming slopes of its own then', () => {
    for (const parametrization of ['uniform', 'chordal', 'centripetal'] as const) {
      const kb = core.solve({ points, parametrization, method: 'kochanek-bartels', tension: 0.4 });
      const cardinal = core.solve({ points, parametrization, method: 'cardinal', tension: 0.4 });
      expect(kb.slopes).toEqual(cardinal.slopes);
      expect(kb.incomingSlopes).toEqual(cardinal.slopes);
      expect(cardinal.incomingSlopes).toBeNull();
    }
  });

  it('is Catmull-Rom with every parameter 0', () => {
    const kb = core.solve({ points, parametrization: 'centripetal', method: 'kochanek-bartels' });
    const catmullRom = core.solve({ points, parametrization: 'centripetal', method: 'cardinal', tension: 0 });
    expect(kb.coefficients).toEqual(catmullRom.coefficients);
  });

  it('takes a knot’s own values over the defaults', () => {
    const kb = core.solve({ points, method: 'kochanek-bartels', continuity: 0.5, knotShapes: [null, { tension: 1, continuity: 0 }] });
    expect(Array.from(kb.slopes.subarray(2, 4))).toEqual([0, 0]);
    const shaped = core.solve({ points, method: 'kochanek-bartels', continuity: 0.5 });
    expect(shaped.slopes[4]).not.toBe(shaped.incomingSlopes?.[4]);
  });

  it('names a continuity or bias outside [-1, 1], also at one knot', () => {
    const refused = (input: Partial<SplineInput>): SplineError => {
      try {
        core.solve({ points, method: 'kochanek-bartels', ...input });
      } catch (error) {
        if (error instanceof SplineError) return error;
      }
      throw new Error('expected a SplineError');
    };
    expect(refused({ continuity: 1.5 })).toMatchObject({
      code: 'invalid-continuity',
      message: 'The continuity c is 1.5; it must be a number from -1 to 1.',
    });
    expect(refused({ knotShapes: [null, null, { bias: -3 }] })).toMatchObject({
      code: 'invalid-bias',
      message: 'The bias b at knot u2 is -3; it must be a number from -1 to 1.',
    });
    expect(refused({ knotShapes: [{ tension: Number.NaN }] }).code).toBe('non-finite-knot-shape');
    expect(refused({ knotShapes: Array.from({ length: 6 }, () => null) }).code).toBe('invalid-input');
  });
});

describe('the function mode y(x)', () => {
  it('takes the x values as knots, and refuses a parametrization beside it', () => {
    const points: Vec2[] = [
      [-2, 1],
      [0.5, 3],
      [1, 0],
    ];
    expect(Array.from(core.solve({ points, mode: 'function', method: 'akima' }).knots)).toEqual([-2, 0.5, 1]);
    expect(() => core.solve({ points, mode: 'function', parametrization: 'chordal' })).toThrow(
      'A function y(x) takes its knots from the x values: leave "parametrization" out in function mode.',
    );
    expect(() => core.solve({ points, method: 'monotone' })).toThrow(
      'Monotone and Akima slopes interpolate a function y(x): switch to function mode.',
    );
  });
});

describe('arc length', () => {
  it('points at equal lengths are evenly spaced along a line traced at two speeds, unlike equal steps of u', () => {
    // Chordal knots on a line with uneven gaps: constant speed in u already; uniform knots: not.
    const points: Vec2[] = [
      [0, 0],
      [1, 0],
      [4, 0],
    ];
    const solution = core.solver().solve({ points, method: 'kochanek-bartels', continuity: -1 });
    const along = solution.pointsAtEqualLengths(8);
    expect(along).toHaveLength(18);
    expect(solution.lengths().total).toBeCloseTo(4, 12);
    for (let k = 0; k <= 8; k += 1) {
      expect(along[2 * k] as number).toBeCloseTo(0.5 * k, 9);
      expect(along[2 * k + 1] as number).toBeCloseTo(0, 12);
    }
  });

  it('the steps along a curve are equal: at 200 steps each chord is the step to the curvature’s 1 - κ²s²/24', () => {
    const solution = core.solver().solve({ points: DEFAULT_STATE.curve.points, method: 'natural' });
    const steps = 200;
    const along = solution.pointsAtEqualLengths(steps);
    const total = solution.lengths().total;
    // A chord of an arc s with curvature κ is s(1 - κ²s²/24 + ...): here within 0.5% of the step, and never longer.
    for (let k = 0; k < steps; k += 1) {
      const chord = Math.hypot(
        (along[2 * k + 2] as number) - (along[2 * k] as number),
        (along[2 * k + 3] as number) - (along[2 * k + 1] as number),
      );
      expect(chord / (total / steps)).toBeGreaterThan(0.995);
      expect(chord / (total / steps)).toBeLessThanOrEqual(1 + 1e-12);
    }
  });
});
