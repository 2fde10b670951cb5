/**
 * A solver's Solutions are read in place in wasm memory: the same numbers as core.solve()'s
 * copies (and the course's reference cases), views that survive the memory growing, a lifetime
 * that ends at the solver's next successful solve (a failed one keeps the curve), and a curve-only
 * solve that stores no system.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { coefficientsOf, loadSplineCore, type Solution, type SplineCore, SplineError, type SplineInput } from '../../web/src/core';
import { expectClose, referenceCases, referenceInput } from './helpers';

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

const CURVE: SplineInput = { points: [0, 0, 1, 2, 3, 1, 4, 3], method: 'natural', parametrization: 'chordal' };

/** Every number of a Solution, in one list (the system's too), to compare two of them. */
function numbersOf(solution: Solution): number[] {
  const system = solution.system;
  const parts = [solution.knots, solution.slopes, solution.coefficients, solution.bezier];
  if (system !== null) {
    const { steps } = system;
    parts.push(system.lower, system.diagonal, system.upper, system.rhs, steps.pivot, steps.upperPrime, steps.rhsPrime, steps.solution);
    if (steps.cyclic !== null)
      parts.push(steps.cyclic.z, steps.cyclic.solution, Float64Array.from([steps.cyclic.gamma, ...steps.cyclic.factor]));
  }
  return parts.flatMap((part) => Array.from(part));
}

describe('a solver', () => {
  it('reads every reference case in place with the numbers of the copying solve', () => {
    const solver = core.solver();
    for (const reference of referenceCases()) {
      const input = referenceInput(reference);
      const inPlace = solver.solve(input);
      expect(numbersOf(inPlace)).toEqual(numbersOf(core.solve(input)));
      expectClose(Array.from(inPlace.slopes), reference.slopes.flat(), reference.name);
    }
    solver.release();
  });

  it('keeps its views right when the wasm memory grows under them', () => {
    const solver = core.solver();
    const solution = solver.solve(CURVE);
    const before = numbersOf(solution);
    // A large solve elsewhere grows the module's memory, which detaches every view made before it.
    const large = Array.from({ length: 400_000 }, (_, k) => (k % 2 === 0 ? k : Math.sin(k)));
    core.solve({ points: large, method: 'natural' });
    expect(numbersOf(solution)).toEqual(before);
    solver.release();
  });

  it('ends a Solution at its next successful solve, and keeps it through a failed one', () => {
    const solver = core.solver();
    const first = solver.solve(CURVE);
    const slopes = Array.from(first.slopes);
    expect(() => solver.solve({ points: [0, 0, 0, 0], method: 'natural', parametrization: 'chordal' })).toThrow(SplineError);
    expect(Array.from(first.slopes)).toEqual(slopes);
    const second = solver.solve({ ...CURVE, method: 'cardinal', tension: 0.5 });
    expect(() => first.slopes).toThrow(/released/);
    expect(second.system).toBeNull();
    solver.release();
    expect(() => second.coefficients).toThrow(/released/);
  });

  it('solves the curve alone, with the same curve and no system, when the system is not asked for', () => {
    const solver = core.solver();
    for (const closed of [false, true]) {
      for (const method of ['natural', 'clamped', 'not-a-knot'] as const) {
        const input: SplineInput = {
          ...CURVE,
          closed,
          method,
          ...(method === 'clamped'
            ? {
                endSlopes: [
                  [1, 0],
                  [0, -1],
                ] as const,
              }
            : {}),
        };
        const full = core.solve(input);
        const curve = solver.solve(input, { system: false });
        expect(curve.system).toBeNull();
        expect(full.system).not.toBeNull();
        expect(numbersOf(curve)).toEqual(numbersOf({ ...full, system: null }));
        expect(curve.trustedDigits).toBe(full.trustedDigits);
      }
    }
    solver.release();
  });

  it('answers the readers of its curve from the held result: P(ū) = a0 + a1 ū + a2 ū² + a3 ū³, and none after it is released', () => {
    const solver = core.solver();
    const solution = solver.solve(CURVE);
    const { a0, a1, a2, a3 } = coefficientsOf(solution, 1);
    const ubar = 0.25;
    const power = ([0, 1] as const).map((axis) => a0[axis] + ubar * (a1[axis] + ubar * (a2[axis] + ubar * a3[axis])));
    expectClose(solution.evaluate(1, ubar).value, power, 'P(1/4) on interval 1');
    const samples = solution.sample(4);
    expectClose(samples.value.subarray(2 * 5, 2 * 6), power, 'the sample at ū = 1/4 of interval 1');
    solver.release();
    expect(() => solution.evaluate(1, ubar)).toThrow(/released/);
    expect(() => solution.lengths()).toThrow(/released/);
  });

  it('gives each interval the Bézier points of its Hermite form: P_i, P_i + h m_i/3, P_{i+1} - h m_{i+1}/3, P_{i+1}', () => {
    const solver = core.solver();
    for (const closed of [false, true]) {
      const solution = solver.solve({ ...CURVE, closed });
      const { knots, slopes, bezier } = solution;
      const point = (i: number) => [
        CURVE.points[(2 * i) % CURVE.points.length] as number,
        CURVE.points[(2 * i + 1) % CURVE.points.length] as number,
      ];
      for (let i = 0; i < solution.intervalCount; i += 1) {
        const h = (knots[i + 1] as number) - (knots[i] as number);
        const next = (i + 1) % solution.pointCount;
        for (let axis = 0; axis < 2; axis += 1) {
          const expected = [
            point(i)[axis] as number,
            (point(i)[axis] as number) + (h * (slopes[2 * i + axis] as number)) / 3,
            (point(next)[axis] as number) - (h * (slopes[2 * next + axis] as number)) / 3,
            point(next)[axis] as number,
          ];
          expected.forEach((value, k) => {
            expect(bezier[8 * i + 2 * k + axis]).toBeCloseTo(value, 12);
          });
        }
      }
    }
    solver.release();
  });
});
