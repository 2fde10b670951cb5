/**
 * Shared by the core's unit tests: the reference cases of the course and a closeness check in
 * the reference file's sense.
 */
import { readFileSync } from 'node:fs';
import { expect } from 'vitest';
import type { Method, Parametrization, SplineInput, Vec2 } from '../../web/src/core';

/** One case of tests/fixtures/reference-splines.json (a copy of the course's reference file). */
export interface ReferenceCase {
  readonly name: string;
  readonly points: Vec2[];
  readonly closed: boolean;
  readonly parametrization: Exclude<Parametrization, 'custom'>;
  readonly method: Method;
  readonly tension?: number;
  readonly end_slopes?: [Vec2, Vec2];
  readonly knots: number[];
  readonly slopes: Vec2[];
  readonly coefficients: Vec2[][];
}

const REFERENCE_FILE = new URL('../fixtures/reference-splines.json', import.meta.url);

export function referenceCases(): readonly ReferenceCase[] {
  return (JSON.parse(readFileSync(REFERENCE_FILE, 'utf8')) as { cases: ReferenceCase[] }).cases;
}

/** The core's input for a reference case. */
export function referenceInput(reference: ReferenceCase): SplineInput {
  return {
    points: reference.points,
    closed: reference.closed,
    parametrization: reference.parametrization,
    method: reference.method,
    tension: reference.tension,
    endSlopes: reference.end_slopes,
  };
}

/** The reference file's tolerance: |a - b| <= 1e-9 max(1, |b|). */
const REFERENCE_TOLERANCE = 1e-9;

/** Whether |actual - expected| <= tolerance max(1, |expected|). */
function isClose(actual: number, expected: number, tolerance: number = REFERENCE_TOLERANCE): boolean {
  return Math.abs(actual - expected) <= tolerance * Math.max(1, Math.abs(expected));
}

/** Asserts that two lists of numbers have the same length and agree to `tolerance` (relative). */
export function expectClose(
  actual: ArrayLike<number>,
  expected: ArrayLike<number>,
  label: string,
  tolerance: number = REFERENCE_TOLERANCE,
): void {
  expect(actual.length, `${label}: length`).toBe(expected.length);
  for (let index = 0; index < expected.length; index += 1) {
    const [a, b] = [actual[index] ?? Number.NaN, expected[index] ?? Number.NaN];
    if (!isClose(a, b, tolerance)) expect.fail(`${label}[${index}]: ${a} is not within ${tolerance} (relative) of ${b}`);
  }
}
