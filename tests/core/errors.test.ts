/**
 * Every bad input gives its error through JavaScript: a SplineError with the stable code, the
 * offending index, the points the message names, and a sentence that names them.
 */

import { beforeAll, describe, expect, it } from 'vitest';
import {
  accuracyWarning,
  loadSplineCore,
  MIN_TRUSTED_DIGITS,
  type SplineCore,
  SplineError,
  type SplineErrorCode,
  type SplineInput,
  type Vec2,
} from '../../web/src/core';
import { english } from '../../web/src/messages';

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
      {
        points: SQUARE.slice(0, got),
        closed,
        method,
        endSlopes: [
          [1, 0],
          [1, 0],
        ],
      },
      { code: 'too-few-points', message: `This curve needs at least ${needed} points; it has ${got}.` },
    );
  });
});

describe('non-finite numbers', () => {
  it.each([Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY])('a coordinate %s names its point', (bad) => {
    expectError(
      {
        points: [
          [0, 0],
          [1, 1],
          [2, bad],
          [3, 0],
        ],
      },
      { code: 'non-finite-coordinate', message: 'Point P2 has a coordinate that is not a finite number.', index: 2, points: [2] },
    );
  });

  it('a coordinate that is not a number names its point', () => {
    const points = [
      [0, 0],
      ['1', 1],
      [2, 0],
    ] as unknown as Vec2[];
    expectError(
      { points },
      { code: 'non-finite-coordinate', message: 'Point P1 has a coordinate that is not a finite number.', index: 1, points: [1] },
    );
  });

  it('a custom knot', () => {
    expectError(
      { points: SQUARE, parametrization: 'custom', knots: [0, 1, Number.NaN, 3] },
      { code: 'non-finite-knot', message: 'Knot u2 is not a finite number.', index: 2 },
    );
  });

  it('the tension', () => {
    expectError(
      { points: SQUARE, method: 'cardinal', tension: Number.POSITIVE_INFINITY },
      { code: 'non-finite-tension', message: 'The tension c is not a finite number.' },
    );
  });

  it.each([0, 1])('end slope %i', (end) => {
    const endSlopes: [Vec2, Vec2] = [
      [1, 0],
      [1, 0],
    ];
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
      {
        points: [
          [0, 0],
          [1, 1],
          [1, 1],
          [2, 0],
        ],
        parametrization,
      },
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
      {
        points: [
          [0, 0],
          [1, 0],
          [1, 1],
          [0, 0],
        ],
        parametrization,
        closed: true,
      },
      {
        code: 'coincident-points',
        message: 'Points P3 and P0 coincide, so the knot step between them would be zero. Move one of them or use uniform knots.',
        index: 3,
        points: [3, 0],
      },
    );
  });

  it('are fine under uniform knots', () => {
    expect(
      core.solve({
        points: [
          [0, 0],
          [1, 1],
          [1, 1],
          [2, 0],
        ],
      }).intervalCount,
    ).toBe(3);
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
    expectError(
      { points: SQUARE, parametrization: 'custom' },
      { code: 'knot-count-mismatch', message: 'There must be 4 knots for these points; 0 were given.' },
    );
  });
});

describe('parameters', () => {
  it('clamped needs both end slopes', () => {
    expectError(
      { points: SQUARE, method: 'clamped' },
      { code: 'missing-end-slopes', message: 'The clamped end condition needs both end slopes.' },
    );
  });

  it('end slopes that are not two [x, y] pairs are refused, also by a method that ignores them', () => {
    const notPairs: Expected = {
      code: 'invalid-input',
      message: 'The end slopes must be two [x, y] pairs: the slope at the first knot and at the last.',
    };
    for (const endSlopes of [[[1, 0]], [[1, 0], [1]], [[1, 0], '1,1'], 'x', 5, {}]) {
      for (const method of ['clamped', 'natural'] as const) {
        expectError({ points: SQUARE, method, endSlopes: endSlopes as unknown as [Vec2, Vec2] }, notPairs);
      }
    }
  });

  it.each([-0.5, 1.5])('the centripetal exponent α = %s is invalid', (alpha) => {
    expectError(
      { points: SQUARE, parametrization: 'centripetal', alpha },
      { code: 'invalid-alpha', message: `The centripetal exponent α is ${alpha}; it must be a number from 0 to 1.` },
    );
  });

  it('a centripetal exponent that is not a number is invalid', () => {
    expectError(
      { points: SQUARE, parametrization: 'centripetal', alpha: Number.NaN },
      { code: 'invalid-alpha', message: 'The centripetal exponent α is not a finite number.' },
    );
  });

  it.each([5, -3])('the tension %s is refused, also by a method that ignores it', (tension) => {
    for (const method of ['cardinal', 'natural'] as const) {
      expectError(
        { points: SQUARE, method, tension },
        { code: 'invalid-tension', message: `The tension c is ${tension}; it must be a number from 0 to 1.` },
      );
    }
  });

  it('null is the same as a field left out', async () => {
    const core = await loadSplineCore();
    const absent = core.solve({ points: SQUARE });
    const nulls = {
      points: SQUARE,
      method: null,
      tension: null,
      alpha: null,
      knots: null,
      endSlopes: null,
      closed: null,
      parametrization: null,
    };
    expect(Array.from(core.solve(nulls as unknown as SplineInput).slopes)).toEqual(Array.from(absent.slopes));
  });

  it('an object where a name belongs is refused without converting it', () => {
    const method = { toString: 1 } as unknown as SplineInput['method'];
    expectError(
      { points: SQUARE, method },
      {
        code: 'invalid-input',
        message:
          '"method" must be one of finite-difference, cardinal, natural, clamped, not-a-knot, kochanek-bartels, monotone, akima; it is an object.',
      },
    );
  });

  it('a huge unknown name is echoed cut short', () => {
    const method = 'x'.repeat(10_000_000) as SplineInput['method'];
    expectError(
      { points: SQUARE, method },
      {
        code: 'invalid-input',
        message: `"method" must be one of finite-difference, cardinal, natural, clamped, not-a-knot, kochanek-bartels, monotone, akima; it is "${'x'.repeat(24)}…".`,
      },
    );
  });

  it('an unknown method is named', () => {
    const method = 'bezier' as SplineInput['method'];
    expectError(
      { points: SQUARE, method },
      {
        code: 'invalid-input',
        message:
          '"method" must be one of finite-difference, cardinal, natural, clamped, not-a-knot, kochanek-bartels, monotone, akima; it is "bezier".',
      },
    );
  });

  it('an unknown parametrization is named', () => {
    const parametrization = 'arc-length' as SplineInput['parametrization'];
    expectError(
      { points: SQUARE, parametrization },
      { code: 'invalid-input', message: '"parametrization" must be one of uniform, chordal, centripetal, custom; it is "arc-length".' },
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

  it('numbers beyond the limit of every entry are refused with the one sentence, naming the number', () => {
    const beyond = 'beyond ±1e9: Spline Lab takes coordinates, slopes and knots from -1e9 to 1e9.';
    expectError(
      {
        points: [
          [-1e308, 0],
          [1e308, 0],
          [-1e308, 1],
        ],
        parametrization: 'chordal',
      },
      { code: 'beyond-limit', message: `x of P0 is -1e+308, ${beyond}`, index: 0, points: [0] },
    );
    expectError(
      {
        points: [
          [0, 0],
          [1, 1e10],
        ],
      },
      { code: 'beyond-limit', message: `y of P1 is 10000000000, ${beyond}`, index: 1, points: [1] },
    );
    expectError(
      { points: SQUARE, parametrization: 'custom', knots: [0, 1, 2e9, 3e9] },
      { code: 'beyond-limit', message: `Knot u2 is 2000000000, ${beyond}`, index: 2 },
    );
    // In fields the method ignores too.
    expectError(
      { points: SQUARE, knots: [0, 1, 2, 1e12] },
      { code: 'beyond-limit', message: `Knot u3 is 1000000000000, ${beyond}`, index: 3 },
    );
    expectError(
      {
        points: SQUARE,
        endSlopes: [
          [0, 0],
          [2e9, 0],
        ],
      },
      { code: 'beyond-limit', message: `x′ of the clamped end slope s₁ is 2000000000, ${beyond}`, index: 1 },
    );
    expectError(
      { points: SQUARE, knots: [0, Number.NaN, 2, 3] },
      { code: 'non-finite-knot', message: 'Knot u1 is not a finite number.', index: 1 },
    );
  });

  it('points or knots too close together to compute with are named as such, not as numbers too large', () => {
    expectError(
      {
        points: [
          [0, 0],
          [5e-324, 0],
          [1e-323, 0],
        ],
        parametrization: 'chordal',
      },
      {
        code: 'points-too-close',
        message: 'Points P0 and P1 are too close together to compute with: move them apart or use uniform knots.',
        index: 0,
        points: [0, 1],
      },
    );
    expectError(
      { points: SQUARE, parametrization: 'custom', knots: [0, 1e-300, 1, 2] },
      {
        code: 'knots-too-close',
        message: 'Knots u0 and u1 are too close together to compute with, compared with the other knot gaps: move them apart.',
        index: 0,
      },
    );
  });

  it('an ill-conditioned not-a-knot system is flagged with the digits its bound trusts', async () => {
    const core = await loadSplineCore();
    const points: Vec2[] = [
      [0, 0],
      [1, 2],
      [3, -1],
      [4, 1.5],
    ];
    const illConditioned = core.solve({ points, method: 'not-a-knot', parametrization: 'custom', knots: [0, 1, 1 + 1e-10, 2] });
    expect(illConditioned.trustedDigits).toBe(0);
    const warning = accuracyWarning(illConditioned);
    expect(warning === null ? null : english.say(warning)).toBe(
      'The system is ill-conditioned (knot gaps of very different sizes): not even the first significant digit of the slopes can be trusted. Spread the knots more evenly.',
    );
    const wellSpread = core.solve({ points, method: 'not-a-knot' });
    expect(wellSpread.trustedDigits).toBeGreaterThanOrEqual(MIN_TRUSTED_DIGITS);
    expect(accuracyWarning(wellSpread)).toBeNull();
    expect(core.solve({ points, method: 'cardinal' }).trustedDigits).toBeNull();
  });
});
