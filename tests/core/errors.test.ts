/**
 * Every bad input gives its error through JavaScript: a SplineError with the stable code, the
 * offending index, the points the message names, and a sentence that names them.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { loadSplineCore, SplineError, type SplineCore, type SplineErrorCode, type SplineInput, type Vec2 } from '../../web/src/core';

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

const SQUARE: Vec2[] = [
  [0, 0],
  [1, 0],
  [1, 1],
  [0, 1],
];

/** What solve(input) must throw. */
interface Expected {
  readonly code: SplineErrorCode;
  readonly message: string;
  readonly index?: number | null;
  readonly points?: readonly number[];
}

function expectError(input: SplineInput, expected: Expected): void {
  let thrown: unknown;
  try {
    core.solve(input);
  } catch (error) {
    thrown = error;
  }
  expect(thrown).toBeInstanceOf(SplineError);
  expect(thrown).toBeInstanceOf(Error);
  const error = thrown as SplineError;
  expect(error.code).toBe(expected.code);
  expect(error.message).toBe(expected.message);
  expect(error.name).toBe('SplineError');
  expect(error.index).toBe(expected.index ?? null);
  expect(error.points).toEqual(expected.points ?? []);
}

describe('too few points', () => {
  it.each([
    ['finite-difference', false, 1, 2],
    ['cardinal', false, 1, 2],
    ['natural', false, 1, 2],
    ['clamped', false, 1, 2],
    ['not-a-knot', false, 2, 3],
    ['natural', true, 2, 3],
    ['cardinal', true, 2, 3],
    ['finite-difference', true, 0, 3],
  ] as const)('%s (closed: %s) with %i points needs %i', (method, closed, got, needed) => {
    expectError(
      { points: SQUARE.slice(0, got), closed, method, endSlopes: [[1, 0], [1, 0]] },
      { code: 'too-few-points', message: `This curve needs at least ${needed} points; it has ${got}.` },
    );
  });
});

describe('non-finite numbers', () => {
  it.each([Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY])('a coordinate %s names its point', (bad) => {
    expectError(
      { points: [[0, 0], [1, 1], [2, bad], [3, 0]] },
      { code: 'non-finite-coordinate', message: 'Point P2 has a coordinate that is not a finite number.', index: 2, points: [2] },
    );
  });

  it('a coordinate that is not a number names its point', () => {
    const points = [[0, 0], ['1', 1], [2, 0]] as unknown as Vec2[];
    expectError({ points }, { code: 'non-finite-coordinate', message: 'Point P1 has a coordinate that is not a finite number.', index: 1, points: [1] });
  });

  it('a custom knot', () => {
    expectError(
      { points: SQUARE, parametrization: 'custom', knots: [0, 1, Number.NaN, 3] },
      { code: 'non-finite-knot', message: 'Knot u2 is not a finite number.', index: 2 },
    );
  });

  it('the tension', () => {
    expectError({ points: SQUARE, method: 'cardinal', tension: Number.POSITIVE_INFINITY }, { code: 'non-finite-tension', message: 'The tension c is not a finite number.' });
  });

  it.each([0, 1])('end slope %i', (end) => {
    const endSlopes: [Vec2, Vec2] = [[1, 0], [1, 0]];
    endSlopes[end] = [Number.NaN, 0];
    expectError(
      { points: SQUARE, method: 'clamped', endSlopes },
      { code: 'non-finite-end-slope', message: `End slope ${end} has a component that is not a finite number.`, index: end },
    );
  });
});

describe('coincident points', () => {
  it.each(['chordal', 'centripetal'] as const)('under %s knots name both points', (parametrization) => {
    expectError(
      { points: [[0, 0], [1, 1], [1, 1], [2, 0]], parametrization },
      {
        code: 'coincident-points',
        message: 'Points P1 and P2 coincide, so the knot step between them would be zero. Move one of them or use uniform knots.',
        index: 1,
        points: [1, 2],
      },
    );
  });

  it.each(['chordal', 'centripetal'] as const)('under %s knots include the closing step of a closed curve', (parametrization) => {
    expectError(
      { points: [[0, 0], [1, 0], [1, 1], [0, 0]], parametrization, closed: true },
      {
        code: 'coincident-points',
        message: 'Points P3 and P0 coincide, so the knot step between them would be zero. Move one of them or use uniform knots.',
        index: 3,
        points: [3, 0],
      },
    );
  });

  it('are fine under uniform knots', () => {
    expect(core.solve({ points: [[0, 0], [1, 1], [1, 1], [2, 0]] }).intervalCount).toBe(3);
  });
});

describe('custom knots', () => {
  it.each([
    [[0, 1, 1, 2], 1],
    [[0, 2, 1, 3], 1],
    [[0, 1, 2, -3], 2],
  ])('that do not increase (%j) name the pair', (knots, index) => {
    expectError(
      { points: SQUARE, parametrization: 'custom', knots },
      { code: 'knots-not-increasing', message: `Knots must increase: u${index + 1} is not greater than u${index}.`, index },
    );
  });

  it('must be as many as the points on an open curve', () => {
    expectError(
      { points: SQUARE, parametrization: 'custom', knots: [0, 1, 2] },
      { code: 'knot-count-mismatch', message: 'There must be 4 knots for these points; 3 were given.' },
    );
  });

  it('must be one more than the points on a closed curve', () => {
    expectError(
      { points: SQUARE, closed: true, parametrization: 'custom', knots: [0, 1, 2, 3] },
      { code: 'knot-count-mismatch', message: 'There must be 5 knots for these points; 4 were given.' },
    );
  });

  it('are required for the custom parametrization', () => {
    expectError({ points: SQUARE, parametrization: 'custom' }, { code: 'knot-count-mismatch', message: 'There must be 4 knots for these points; 0 were given.' });
  });
});

describe('parameters', () => {
  it('clamped needs both end slopes', () => {
    expectError({ points: SQUARE, method: 'clamped' }, { code: 'missing-end-slopes', message: 'The clamped end condition needs both end slopes.' });
    const oneSlope = [[1, 0]] as unknown as [Vec2, Vec2];
    expectError({ points: SQUARE, method: 'clamped', endSlopes: oneSlope }, { code: 'missing-end-slopes', message: 'The clamped end condition needs both end slopes.' });
  });

  it.each([-0.5, 1.5, Number.NaN])('the centripetal exponent α = %s is invalid', (alpha) => {
    expectError({ points: SQUARE, parametrization: 'centripetal', alpha }, { code: 'invalid-alpha', message: 'The centripetal exponent α must be a number between 0 and 1.' });
  });

  it('an unknown method is named', () => {
    const method = 'bezier' as SplineInput['method'];
    expectError(
      { points: SQUARE, method },
      { code: 'invalid-input', message: 'Unknown method "bezier": use one of finite-difference, cardinal, natural, clamped, not-a-knot.' },
    );
  });

  it('an unknown parametrization is named', () => {
    const parametrization = 'arc-length' as SplineInput['parametrization'];
    expectError(
      { points: SQUARE, parametrization },
      { code: 'invalid-input', message: 'Unknown parametrization "arc-length": use one of uniform, chordal, centripetal, custom.' },
    );
  });

  it('a point that is not a pair is named', () => {
    const points = [[0, 0], [1], [2, 0]] as unknown as Vec2[];
    expectError({ points }, { code: 'invalid-input', message: 'Point P1 must be a pair of numbers [x, y].', index: 1, points: [1] });
  });

  it('interleaved points need an even count of numbers', () => {
    expectError(
      { points: new Float64Array([0, 0, 1, 1, 2]) },
      { code: 'invalid-input', message: 'Interleaved points need an even count of numbers (x, y, x, y, ...); 5 were given.' },
    );
  });

  it('numbers too large for f64 overflow instead of giving infinities', () => {
    expectError(
      { points: [[-1e308, 0], [1e308, 0], [-1e308, 1]], parametrization: 'chordal' },
      { code: 'overflow', message: 'The numbers are too large to compute with: scale the points down.' },
    );
  });
});
