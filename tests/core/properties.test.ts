/**
 * Properties of solve(), evaluate() and sample() on seeded random inputs, each checked against the
 * defining equation in MATH.md or the course's matrices, not against the core's own output.
 */
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { naturalSystem, type PlainSystem, thomas } from '../../web/src/cli/plain-natural';
import { randomWalk, seededRandom } from '../../web/src/cli/random-walk';
import {
  type HeldSolution,
  loadSplineCore,
  type Method,
  type Parametrization,
  type Solution,
  type SplineCore,
  type SplineInput,
  type Vec2,
} from '../../web/src/core';
import { pairAt } from '../../web/src/core/layout';
import { initSync } from '../../web/src/core/wasm/spline_wasm.js';
import { expectClose } from './helpers';

/** Random inputs per property. */
const TRIALS = 40;
/** Points per random curve: at most this many. */
const MAX_POINTS = 25;
/** Agreement of quantities computed two ways, relative to the curve's scale. */
const TOLERANCE = 1e-9;
/** Second derivatives come from a solve, and not-a-knot rows are not diagonally dominant. */
const C2_TOLERANCE = 1e-7;
const METHODS: readonly Method[] = ['finite-difference', 'cardinal', 'natural', 'clamped', 'not-a-knot'];
const C2_METHODS: readonly Method[] = ['natural', 'clamped', 'not-a-knot'];
const PARAMETRIZATIONS: readonly Exclude<Parametrization, 'custom'>[] = ['uniform', 'chordal', 'centripetal'];

/** A coordinate of a Vec2: x or y. */
type Axis = 0 | 1;

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

/** One random case: points, curve and method drawn from `random`. */
interface Trial {
  readonly input: SplineInput & { readonly points: Float64Array };
  readonly solution: HeldSolution;
}

function pick<T>(random: () => number, items: readonly T[]): T {
  return items[Math.floor(random() * items.length)] as T;
}

function randomInput(
  random: () => number,
  methods: readonly Method[],
  closedToo: boolean,
): SplineInput & { readonly points: Float64Array } {
  const closed = closedToo && random() < 0.5;
  const count = 4 + Math.floor(random() * (MAX_POINTS - 3));
  const slope = (): Vec2 => [10 * random() - 5, 10 * random() - 5];
  return {
    points: randomWalk(random, count, 1 + 100 * random()),
    closed,
    method: pick(random, methods),
    parametrization: pick(random, PARAMETRIZATIONS),
    alpha: random(),
    tension: random(),
    endSlopes: [slope(), slope()],
  };
}

function trials(seed: number, methods: readonly Method[], closedToo = true): Trial[] {
  const random = seededRandom(seed);
  return Array.from({ length: TRIALS }, () => {
    const input = randomInput(random, methods, closedToo);
    return { input, solution: core.solver().solve(input) };
  });
}

/** The largest |coordinate| of the points: the scale that positions are compared at. */
function scaleOf(numbers: ArrayLike<number>): number {
  let largest = 1;
  for (let index = 0; index < numbers.length; index += 1) largest = Math.max(largest, Math.abs(numbers[index] ?? 0));
  return largest;
}

function expectNear(actual: Vec2, expected: Vec2, tolerance: number, label: string): void {
  const distance = Math.hypot(actual[0] - expected[0], actual[1] - expected[1]);
  if (!(distance <= tolerance))
    expect.fail(`${label}: (${actual.join(', ')}) is ${distance} from (${expected.join(', ')}), more than ${tolerance}`);
}

function describeTrial(trial: Trial): string {
  const { method, parametrization, closed, points } = trial.input;
  return `${method} ${parametrization} ${closed ? 'closed' : 'open'} n=${points.length / 2}`;
}

/** The interval after `interval`, wrapping on a closed curve; null at the end of an open one. */
function nextInterval(solution: Solution, interval: number, closed: boolean): number | null {
  if (interval + 1 < solution.intervalCount) return interval + 1;
  return closed ? 0 : null;
}

describe('every method', () => {
  it('interpolates the points at both ends of each interval', () => {
    for (const trial of trials(1, METHODS)) {
      const { points } = trial.input;
      const tolerance = TOLERANCE * scaleOf(points);
      const n = points.length / 2;
      for (let interval = 0; interval < trial.solution.intervalCount; interval += 1) {
        const label = `${describeTrial(trial)} interval ${interval}`;
        expectNear(trial.solution.evaluate(interval, 0).value, pairAt(points, interval), tolerance, `${label} at ū = 0`);
        expectNear(trial.solution.evaluate(interval, 1).value, pairAt(points, (interval + 1) % n), tolerance, `${label} at ū = 1`);
      }
    }
  });

  it('is C1: the slope at each knot is m_i from both sides', () => {
    for (const trial of trials(2, METHODS)) {
      const { solution } = trial;
      const tolerance = TOLERANCE * scaleOf(solution.slopes);
      const n = solution.slopes.length / 2;
      for (let interval = 0; interval < solution.intervalCount; interval += 1) {
        const label = `${describeTrial(trial)} interval ${interval}`;
        expectNear(solution.evaluate(interval, 0).first, pairAt(solution.slopes, interval), tolerance, `${label} start`);
        expectNear(solution.evaluate(interval, 1).first, pairAt(solution.slopes, (interval + 1) % n), tolerance, `${label} end`);
      }
    }
  });

  it('evaluates the local cubic a0 + a1 ū + a2 ū² + a3 ū³ and its u-derivatives', () => {
    for (const trial of trials(3, METHODS)) {
      const { solution } = trial;
      const tolerance = TOLERANCE * scaleOf(solution.coefficients);
      const interval = solution.intervalCount - 1;
      const h = (solution.knots[interval + 1] ?? Number.NaN) - (solution.knots[interval] ?? Number.NaN);
      const [a0, a1, a2, a3] = [0, 1, 2, 3].map((k) => pairAt(solution.coefficients, 4 * interval + k)) as [Vec2, Vec2, Vec2, Vec2];
      const ubar = 0.37;
      const cubic = (c: Axis): number => a0[c] + ubar * (a1[c] + ubar * (a2[c] + ubar * a3[c]));
      const first = (c: Axis): number => (a1[c] + 2 * a2[c] * ubar + 3 * a3[c] * ubar * ubar) / h;
      const second = (c: Axis): number => (2 * a2[c] + 6 * a3[c] * ubar) / (h * h);
      const point = solution.evaluate(interval, ubar);
      expectNear(point.value, [cubic(0), cubic(1)], tolerance, `${describeTrial(trial)} value`);
      expectNear(point.first, [first(0), first(1)], tolerance / h, `${describeTrial(trial)} first`);
      expectNear(point.second, [second(0), second(1)], tolerance / (h * h), `${describeTrial(trial)} second`);
    }
  });

  it('gives each interval the Bézier B0 = P_i, B1 = P_i + h m_i/3, B2 = P_{i+1} - h m_{i+1}/3, B3 = P_{i+1}', () => {
    for (const trial of trials(4, METHODS)) {
      const { solution, input } = trial;
      const tolerance = TOLERANCE * scaleOf(input.points);
      const n = solution.pointCount;
      for (let interval = 0; interval < solution.intervalCount; interval += 1) {
        const next = (interval + 1) % n;
        const h = (solution.knots[interval + 1] ?? Number.NaN) - (solution.knots[interval] ?? Number.NaN);
        const [start, end] = [pairAt(input.points, interval), pairAt(input.points, next)];
        const [startSlope, endSlope] = [pairAt(solution.slopes, interval), pairAt(solution.slopes, next)];
        const expected: Vec2[] = [
          start,
          [start[0] + (h * startSlope[0]) / 3, start[1] + (h * startSlope[1]) / 3],
          [end[0] - (h * endSlope[0]) / 3, end[1] - (h * endSlope[1]) / 3],
          end,
        ];
        for (const [k, point] of expected.entries())
          expectNear(pairAt(solution.bezier, 4 * interval + k), point, tolerance, `${describeTrial(trial)} B${k}`);
      }
    }
  });

  it('samples perInterval points per interval plus the end, as evaluate() gives them', () => {
    for (const trial of trials(5, METHODS).slice(0, 10)) {
      const { solution } = trial;
      const perInterval = 7;
      const samples = solution.sample(perInterval);
      const count = perInterval * solution.intervalCount + 1;
      expect(samples.u).toHaveLength(count);
      expect(samples.value).toHaveLength(2 * count);
      expect(samples.interval).toHaveLength(count);
      for (let index = 0; index < count; index += 1) {
        const interval = Math.min(Math.floor(index / perInterval), solution.intervalCount - 1);
        const ubar = index === count - 1 ? 1 : (index % perInterval) / perInterval;
        const start = solution.knots[interval] ?? Number.NaN;
        const h = (solution.knots[interval + 1] ?? Number.NaN) - start;
        const point = solution.evaluate(interval, ubar);
        expect(samples.interval[index]).toBe(interval);
        expect(samples.u[index]).toBeCloseTo(start + ubar * h, 9);
        expectNear(pairAt(samples.value, index), point.value, TOLERANCE * scaleOf(samples.value), 'value');
        expectNear(pairAt(samples.first, index), point.first, TOLERANCE * scaleOf(samples.first), 'first');
        expectNear(pairAt(samples.second, index), point.second, TOLERANCE * scaleOf(samples.second), 'second');
      }
    }
  });

  it('draws the straight segment through 2 points', () => {
    const random = seededRandom(6);
    for (let trial = 0; trial < TRIALS; trial += 1) {
      const points = randomWalk(random, 2, 10);
      const method = pick(random, ['finite-difference', 'cardinal', 'natural'] as const);
      const input: SplineInput = { points, method, parametrization: pick(random, PARAMETRIZATIONS), tension: random() };
      const solution = core.solver().solve(input);
      const [start, end] = [pairAt(points, 0), pairAt(points, 1)];
      const direction: Vec2 = [end[0] - start[0], end[1] - start[1]];
      const samples = solution.sample(16);
      for (let index = 0; index < samples.u.length; index += 1) {
        const [x, y] = pairAt(samples.value, index);
        const cross = (x - start[0]) * direction[1] - (y - start[1]) * direction[0];
        expect(Math.abs(cross), `${method}: sample ${index} off the line`).toBeLessThanOrEqual(TOLERANCE * scaleOf(points) ** 2);
      }
    }
  });
});

describe('cardinal', () => {
  it('with c = 1 is the polyline: zero slopes, every sample on its segment', () => {
    for (const trial of trials(7, ['cardinal'])) {
      const input = { ...trial.input, tension: 1 };
      const solution = core.solver().solve(input);
      expect(Array.from(solution.slopes).every((slope) => slope === 0)).toBe(true);
      const samples = solution.sample(9);
      const n = solution.pointCount;
      const scale = scaleOf(input.points);
      for (let index = 0; index < samples.u.length; index += 1) {
        const interval = samples.interval[index] ?? 0;
        const [start, end] = [pairAt(input.points, interval), pairAt(input.points, (interval + 1) % n)];
        const [x, y] = pairAt(samples.value, index);
        const [dx, dy] = [end[0] - start[0], end[1] - start[1]];
        const cross = (x - start[0]) * dy - (y - start[1]) * dx;
        const along = ((x - start[0]) * dx + (y - start[1]) * dy) / (dx * dx + dy * dy);
        expect(Math.abs(cross)).toBeLessThanOrEqual(TOLERANCE * scale * scale);
        expect(along).toBeGreaterThanOrEqual(-TOLERANCE);
        expect(along).toBeLessThanOrEqual(1 + TOLERANCE);
      }
    }
  });

  it('on uniform knots has the course slopes (1-c)(x_{i+1} - x_{i-1})/2, ends (1-c)(x_1 - x_0) and (1-c)(x_{n-1} - x_{n-2})', () => {
    for (const trial of trials(8, ['cardinal'], false)) {
      const input = { ...trial.input, parametrization: 'uniform' as const };
      const solution = core.solver().solve(input);
      const c = input.tension ?? 0;
      const n = solution.pointCount;
      const x = (i: number, coordinate: number): number => input.points[2 * i + coordinate] ?? Number.NaN;
      const expected = Array.from({ length: n }, (_, i) =>
        [0, 1].map((k) => {
          if (i === 0) return (1 - c) * (x(1, k) - x(0, k));
          if (i === n - 1) return (1 - c) * (x(n - 1, k) - x(n - 2, k));
          return ((1 - c) * (x(i + 1, k) - x(i - 1, k))) / 2;
        }),
      ).flat();
      expectClose(solution.slopes, expected, `${describeTrial(trial)} slopes`);
    }
  });
});

describe('the C2 family', () => {
  it('is C2: the second derivative is continuous at every inner knot', () => {
    for (const trial of trials(9, C2_METHODS)) {
      const { solution } = trial;
      const closed = trial.input.closed ?? false;
      const ends: Vec2[] = [];
      for (let interval = 0; interval < solution.intervalCount; interval += 1) {
        ends.push(solution.evaluate(interval, 0).second, solution.evaluate(interval, 1).second);
      }
      const tolerance = C2_TOLERANCE * scaleOf(ends.flat());
      for (let interval = 0; interval < solution.intervalCount; interval += 1) {
        const next = nextInterval(solution, interval, closed);
        if (next === null) continue;
        expectNear(
          solution.evaluate(interval, 1).second,
          solution.evaluate(next, 0).second,
          tolerance,
          `${describeTrial(trial)} knot ${interval + 1}`,
        );
      }
    }
  });

  it('natural: zero curvature at both ends of an open curve', () => {
    for (const trial of trials(10, ['natural'], false)) {
      const { solution } = trial;
      const last = solution.intervalCount - 1;
      const inner = Array.from({ length: solution.intervalCount }, (_, interval) => solution.evaluate(interval, 0.5).second).flat();
      const tolerance = C2_TOLERANCE * scaleOf(inner);
      expectNear(solution.evaluate(0, 0).second, [0, 0], tolerance, `${describeTrial(trial)} start`);
      expectNear(solution.evaluate(last, 1).second, [0, 0], tolerance, `${describeTrial(trial)} end`);
    }
  });

  it('clamped: the end slopes are the given ones', () => {
    for (const trial of trials(11, ['clamped'], false)) {
      const { solution, input } = trial;
      const [start, end] = input.endSlopes ?? [
        [Number.NaN, Number.NaN],
        [Number.NaN, Number.NaN],
      ];
      expectNear(pairAt(solution.slopes, 0), start, TOLERANCE * scaleOf(start), 'start slope');
      expectNear(pairAt(solution.slopes, solution.pointCount - 1), end, TOLERANCE * scaleOf(end), 'end slope');
    }
  });

  it('not-a-knot: the third derivative 6 a3 / h³ is continuous at u_1 and u_{n-2}', () => {
    for (const trial of trials(12, ['not-a-knot'], false)) {
      const { solution } = trial;
      const third = (interval: number): Vec2 => {
        const h = (solution.knots[interval + 1] ?? Number.NaN) - (solution.knots[interval] ?? Number.NaN);
        const a3 = pairAt(solution.coefficients, 4 * interval + 3);
        return [(6 * a3[0]) / h ** 3, (6 * a3[1]) / h ** 3];
      };
      const last = solution.intervalCount - 1;
      const tolerance = C2_TOLERANCE * scaleOf([...third(0), ...third(1), ...third(last - 1), ...third(last)]);
      expectNear(third(0), third(1), tolerance, `${describeTrial(trial)} at u_1`);
      expectNear(third(last - 1), third(last), tolerance, `${describeTrial(trial)} at u_{n-2}`);
    }
  });

  it('natural on uniform knots has the course matrix: rows [2 1], [1 4 1], [1 2] and d_i = 3(x_{i+1} - x_{i-1})', () => {
    for (const trial of trials(13, ['natural'], false)) {
      const input = { ...trial.input, parametrization: 'uniform' as const };
      const system = core.solve(input).system;
      const n = input.points.length / 2;
      const x = (i: number, coordinate: number): number => input.points[2 * i + coordinate] ?? Number.NaN;
      expect(system?.cyclic).toBe(false);
      expect(Array.from(system?.diagonal ?? [])).toEqual(Array.from({ length: n }, (_, i) => (i === 0 || i === n - 1 ? 2 : 4)));
      expect(Array.from(system?.lower ?? [])).toEqual(Array.from({ length: n }, (_, i) => (i === 0 ? 0 : 1)));
      expect(Array.from(system?.upper ?? [])).toEqual(Array.from({ length: n }, (_, i) => (i === n - 1 ? 0 : 1)));
      const rhs = Array.from({ length: n }, (_, i) =>
        [0, 1].map((k) => 3 * (x(Math.min(i + 1, n - 1), k) - x(Math.max(i - 1, 0), k))),
      ).flat();
      expectClose(system?.rhs ?? [], rhs, `${describeTrial(trial)} rhs`);
    }
  });

  it('closed natural on uniform knots has the cyclic matrix: rows [1 4 1] with corner entries 1', () => {
    for (const trial of trials(14, ['natural'])) {
      const input = { ...trial.input, closed: true, parametrization: 'uniform' as const };
      const system = core.solve(input).system;
      const n = input.points.length / 2;
      const x = (i: number, coordinate: number): number => input.points[2 * ((i + n) % n) + coordinate] ?? Number.NaN;
      expect(system?.cyclic).toBe(true);
      expect(Array.from(system?.diagonal ?? [])).toEqual(new Array<number>(n).fill(4));
      expect(Array.from(system?.lower ?? [])).toEqual(new Array<number>(n).fill(1));
      expect(Array.from(system?.upper ?? [])).toEqual(new Array<number>(n).fill(1));
      const rhs = Array.from({ length: n }, (_, i) => [0, 1].map((k) => 3 * (x(i + 1, k) - x(i - 1, k)))).flat();
      expectClose(system?.rhs ?? [], rhs, `${describeTrial(trial)} rhs`);
    }
  });

  it('natural on any knots has the general rows of MATH.md', () => {
    for (const trial of trials(15, ['natural'], false)) {
      const { solution, input } = trial;
      const expected = naturalSystem(input.points, solution.knots);
      const system = solution.system;
      const scale = scaleOf(expected.diagonal);
      expectClose(system?.lower ?? [], expected.lower, 'lower', TOLERANCE * scale);
      expectClose(system?.diagonal ?? [], expected.diagonal, 'diagonal', TOLERANCE * scale);
      expectClose(system?.upper ?? [], expected.upper, 'upper', TOLERANCE * scale);
      expectClose(system?.rhs ?? [], expected.rhs, 'rhs', TOLERANCE * scaleOf(expected.rhs));
    }
  });

  it('records Thomas steps that a plain Thomas solve reproduces, and whose solution is the slopes', () => {
    for (const trial of trials(16, C2_METHODS, false)) {
      const { solution } = trial;
      const system = solution.system;
      if (system === null) return expect.fail(`${describeTrial(trial)}: no system`);
      const steps = thomas(system);
      const label = describeTrial(trial);
      expectClose(system.steps.pivot, steps.pivot, `${label} pivot`, C2_TOLERANCE);
      expectClose(system.steps.upperPrime, steps.upperPrime, `${label} c'`, C2_TOLERANCE);
      expectClose(system.steps.rhsPrime, steps.rhsPrime, `${label} d'`, C2_TOLERANCE);
      expectClose(system.steps.solution, steps.solution, `${label} x`, C2_TOLERANCE);
      expectClose(solution.slopes, system.steps.solution, `${label} slopes`, C2_TOLERANCE);
      expect(system.steps.cyclic).toBeNull();
    }
  });

  it('closed: Sherman-Morrison on Thomas solves the cyclic system', () => {
    for (const trial of trials(17, ['natural'])) {
      const input = { ...trial.input, closed: true };
      const solution = core.solve(input);
      const system = solution.system;
      const cyclic = system?.steps.cyclic;
      if (system === null || cyclic === null || cyclic === undefined) return expect.fail(`${describeTrial(trial)}: no cyclic correction`);
      const n = system.diagonal.length;
      const label = describeTrial(trial);
      // A' = A without corners, b'_0 = b_0 - γ, b'_{n-1} = b_{n-1} - a_0 c_{n-1} / γ.
      const [a0, cLast, gamma] = [system.lower[0] ?? Number.NaN, system.upper[n - 1] ?? Number.NaN, cyclic.gamma];
      const diagonal = Float64Array.from(system.diagonal);
      diagonal[0] = (diagonal[0] ?? Number.NaN) - gamma;
      diagonal[n - 1] = (diagonal[n - 1] ?? Number.NaN) - (a0 * cLast) / gamma;
      const withoutCorners = (values: Float64Array, corner: number): Float64Array =>
        Float64Array.from(values, (value, i) => (i === corner ? 0 : value));
      const reduced: PlainSystem = {
        lower: withoutCorners(system.lower, 0),
        diagonal,
        upper: withoutCorners(system.upper, n - 1),
        rhs: system.rhs,
      };
      const y = thomas(reduced);
      expectClose(system.steps.pivot, y.pivot, `${label} pivot`, C2_TOLERANCE);
      expectClose(system.steps.solution, y.solution, `${label} y`, C2_TOLERANCE);
      // A' z = u with u = (γ, 0, .., 0, c_{n-1}) (solved as the x coordinate of a 2-D right-hand side).
      const u = new Float64Array(2 * n);
      u[0] = gamma;
      u[2 * (n - 1)] = cLast;
      const z = thomas({ ...reduced, rhs: u }).solution.filter((_, k) => k % 2 === 0);
      expectClose(cyclic.z, z, `${label} z`, C2_TOLERANCE);
      // m = y - (v·y)/(1 + v·z) z with v = (1, 0, .., 0, a_0/γ).
      const vz = (z[0] ?? Number.NaN) + (a0 / gamma) * (z[n - 1] ?? Number.NaN);
      const factor = [0, 1].map(
        (k) => ((y.solution[k] ?? Number.NaN) + (a0 / gamma) * (y.solution[2 * (n - 1) + k] ?? Number.NaN)) / (1 + vz),
      );
      expectClose(cyclic.factor, factor, `${label} factor`, C2_TOLERANCE);
      const slopes = Array.from(
        { length: 2 * n },
        (_, k) => (y.solution[k] ?? Number.NaN) - (factor[k % 2] ?? Number.NaN) * (z[Math.floor(k / 2)] ?? Number.NaN),
      );
      expectClose(cyclic.solution, slopes, `${label} m`, C2_TOLERANCE);
      expectClose(solution.slopes, cyclic.solution, `${label} slopes`, C2_TOLERANCE);
    }
  });

  it('its slopes satisfy A m = d, with the corner entries when closed', () => {
    for (const trial of trials(18, C2_METHODS)) {
      const { solution } = trial;
      const system = solution.system;
      if (system === null) return expect.fail(`${describeTrial(trial)}: no system`);
      const n = system.diagonal.length;
      const m = (i: number, k: number): number => solution.slopes[2 * ((i + n) % n) + k] ?? Number.NaN;
      const product = Array.from({ length: n }, (_, i) =>
        [0, 1].map((k) => {
          const below = i > 0 || system.cyclic ? (system.lower[i] ?? 0) * m(i - 1, k) : 0;
          const above = i < n - 1 || system.cyclic ? (system.upper[i] ?? 0) * m(i + 1, k) : 0;
          return below + (system.diagonal[i] ?? 0) * m(i, k) + above;
        }),
      ).flat();
      expectClose(product, system.rhs, `${describeTrial(trial)} A m`, C2_TOLERANCE * scaleOf(system.rhs));
    }
  });
});

describe('the solution', () => {
  it('keeps the system of the points it was solved for, even when the caller changes them later', () => {
    for (const trial of trials(20, C2_METHODS)) {
      const points = Float64Array.from(trial.input.points);
      const solution = core.solve({ ...trial.input, points });
      const expected = core.solve({ ...trial.input, points: Float64Array.from(points) }).system;
      points.fill(0);
      expect(solution.system, describeTrial(trial)).toEqual(expected);
    }
  });

  it('has the same system whether it is read at once, after the task that solved it, or after another solve', async () => {
    for (const trial of trials(23, C2_METHODS).slice(0, 10)) {
      const atOnce = core.solve(trial.input).system;
      const later = core.solve(trial.input);
      await Promise.resolve();
      expect(later.system, `${describeTrial(trial)}: after the task`).toEqual(atOnce);
      const beforeAnother = core.solve(trial.input);
      core.solve({
        points: [
          [0, 0],
          [1, 1],
          [2, 0],
        ],
      });
      expect(beforeAnother.system, `${describeTrial(trial)}: after another solve`).toEqual(atOnce);
    }
  });

  it('leaves nothing behind in wasm memory: solving again and again does not grow it', async () => {
    // Once loaded, initSync hands back the instance web/src/core made.
    const { memory } = initSync({ module: readFileSync(new URL('../../web/src/core/wasm/spline_wasm_bg.wasm', import.meta.url)) });
    const input = { points: randomWalk(seededRandom(24), 2_000), closed: true };
    // One solver: each solve frees the result before it, which its readers read in place.
    const solver = core.solver();
    const solveAndRead = (): void => {
      const solution = solver.solve(input);
      expect(solution.system?.cyclic).toBe(true);
      expect(solution.bezier).toHaveLength(solution.coefficients.length);
      solution.sample(2);
    };
    // Rounds before measuring: a solve makes its result before it frees the one held, and the
    // allocator settles its free lists over the first rounds; a leak would grow the memory by a
    // result (about 400 KB here) in every round after.
    for (let round = 0; round < 20; round += 1) solveAndRead();
    await Promise.resolve();
    const bytes = memory.buffer.byteLength;
    for (let round = 0; round < 50; round += 1) {
      solveAndRead();
      if (round % 10 === 0) await Promise.resolve();
    }
    expect(memory.buffer.byteLength).toBe(bytes);
    solver.release();
  });

  it('has no system for finite differences and cardinal splines', () => {
    for (const trial of trials(21, ['finite-difference', 'cardinal'])) expect(trial.solution.system).toBeNull();
  });
});

describe('defaults', () => {
  it('are open, uniform knots, natural; centripetal α = 1/2 steps |P_{i+1} - P_i|^(1/2); cardinal c = 0 is Catmull-Rom', () => {
    const random = seededRandom(22);
    const points = randomWalk(random, 9, 3);
    const plain = core.solve({ points });
    expect(Array.from(plain.knots)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
    expect(plain.intervalCount).toBe(8);
    expect(plain.system?.cyclic).toBe(false);
    expectClose(plain.slopes, core.solve({ points, method: 'natural', parametrization: 'uniform', closed: false }).slopes, 'natural');
    const centripetal = core.solve({ points, parametrization: 'centripetal' });
    for (let i = 0; i + 1 < 9; i += 1) {
      const [start, end] = [pairAt(points, i), pairAt(points, i + 1)];
      const step = (centripetal.knots[i + 1] ?? Number.NaN) - (centripetal.knots[i] ?? Number.NaN);
      expect(step).toBeCloseTo(Math.hypot(end[0] - start[0], end[1] - start[1]) ** 0.5, 12);
    }
    expectClose(
      core.solve({ points, method: 'cardinal' }).slopes,
      core.solve({ points, method: 'cardinal', tension: 0 }).slopes,
      'cardinal',
    );
  });
});
