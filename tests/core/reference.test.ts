/**
 * Every case of the course's reference file (tests/fixtures/reference-splines.json), solved through
 * the wasm module, matches its knots, slopes and coefficients to 1e-9 relative.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { loadSplineCore, type SplineCore } from '../../web/src/core';
import { expectClose, referenceCases, referenceInput } from './helpers';

const CASES = referenceCases();
let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

describe('reference cases through wasm', () => {
  it('has the 60 cases of the course file', () => {
    expect(CASES).toHaveLength(60);
  });

  it.each(
    CASES.map(
      (reference) =>
        [
          `${reference.name} (${reference.method}, ${reference.parametrization}, ${reference.closed ? 'closed' : 'open'})`,
          reference,
        ] as const,
    ),
  )('%s', (_, reference) => {
    const solution = core.solve(referenceInput(reference));
    expectClose(solution.knots, reference.knots, 'knots');
    expectClose(solution.slopes, reference.slopes.flat(), 'slopes');
    expectClose(solution.coefficients, reference.coefficients.flat(2), 'coefficients');
    expect(solution.pointCount).toBe(reference.points.length);
    expect(solution.intervalCount).toBe(reference.coefficients.length);
  });
});
