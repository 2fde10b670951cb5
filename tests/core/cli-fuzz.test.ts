/**
 * A fuzz of `npm run solve`'s cases, run in-process through runSolve (the command without its
 * process): for every input, hostile or not, no exception escapes, a batch gives every case a
 * result or an error in its place, an error is one line, and every number printed is finite.
 */
import { describe, expect, it } from 'vitest';
import { seededRandom } from '../../web/src/cli/random-walk';
import { runSolve, type SolveIo } from '../../web/src/cli/solve';
import { loadSplineCore } from '../../web/src/core';

const NUMBERS = [0, -0, 1, -1, 0.5, 1e9, -1e9, 1e10, 1e-9, 5e-324, 1e-300, 1e308, 2, 3.25];
const ODD_VALUES: unknown[] = [null, true, 'NaN', '1', [], {}, { toString: 1 }, [[1]], 'natural'];
const METHODS = ['finite-difference', 'cardinal', 'natural', 'clamped', 'not-a-knot'];
const PARAMETRIZATIONS = ['uniform', 'chordal', 'centripetal', 'custom'];
/** Names no case may have. */
const UNKNOWN_NAMES = ['bezier', '', 'Natural'];

/** How often a value is replaced by one of ODD_VALUES, and a number drawn from the extremes of NUMBERS. */
const ODD_CHANCE = 0.015;
const EXTREME_CHANCE = 0.15;

/** One random case: mostly well-formed, with a hostile value in some field now and then. */
function fuzzedCase(next: () => number): unknown {
  const pick = <T>(values: readonly T[]): T => values[Math.floor(next() * values.length)] as T;
  const maybeOdd = <T>(value: T): unknown => (next() < ODD_CHANCE ? pick(ODD_VALUES) : value);
  const number = (): unknown => maybeOdd(next() < EXTREME_CHANCE ? pick(NUMBERS) : (next() - 0.5) * 10 ** Math.floor(next() * 6));
  const count = next() < 0.1 ? Math.floor(next() * 3) : 2 + Math.floor(next() * 8);
  const points = maybeOdd(Array.from({ length: count }, () => maybeOdd([number(), number()])));
  const entry: Record<string, unknown> = { name: `case`, points };
  const name = (names: readonly string[]): unknown => maybeOdd(next() < ODD_CHANCE ? pick(UNKNOWN_NAMES) : pick(names));
  if (next() < 0.8) entry.method = name(METHODS);
  if (next() < 0.5) entry.parametrization = name(PARAMETRIZATIONS);
  if (next() < 0.4)
    entry.knots = maybeOdd(Array.from({ length: count + Math.floor(next() * 2) }, (_, i) => (next() < 0.9 ? i * (1 + next()) : number())));
  if (next() < 0.3) entry.tension = next() < EXTREME_CHANCE ? number() : next();
  if (next() < 0.3) entry.alpha = next() < EXTREME_CHANCE ? number() : next();
  if (next() < 0.3) entry.closed = maybeOdd(next() < 0.5);
  if (next() < 0.3)
    entry.end_slopes = maybeOdd([
      [number(), number()],
      [number(), number()],
    ]);
  return next() < 0.03 ? pick(ODD_VALUES) : entry;
}

/** Every number in a printed value, depth first. */
function numbersIn(value: unknown, into: unknown[] = []): unknown[] {
  if (Array.isArray(value)) for (const item of value) numbersIn(item, into);
  else if (typeof value === 'object' && value !== null) for (const item of Object.values(value)) numbersIn(item, into);
  else if (typeof value === 'number' || value === null) into.push(value);
  return into;
}

/** runSolve on `text` given as standard input, with its output collected. */
async function solveText(text: string): Promise<{ status: number; out: string; error: string }> {
  const core = await loadSplineCore();
  let out = '';
  let error = '';
  const io: SolveIo = {
    readFile: () => Promise.reject(new Error('no files in the fuzz')),
    readStdin: () => Promise.resolve(text),
    writeOut: (chunk) => {
      out += chunk;
    },
    writeError: (chunk) => {
      error += chunk;
    },
  };
  const status = await runSolve(['-'], core, io);
  return { status, out, error };
}

/** Cases per batch and batches: a few thousand cases in a few seconds. */
const CASES_PER_BATCH = 500;
const BATCHES = 6;
/** Single cases run one by one (each checks the exit status and stderr). */
const SINGLE_CASES = 300;

/** Generous: other test files (a 2×10⁶-point CLI run among them) share the 2 cores. */
const FUZZ_TIMEOUT_MS = 60_000;

describe('a fuzz of the CLI', { timeout: FUZZ_TIMEOUT_MS }, () => {
  it('every batch gives every case its result or its error, with finite numbers only', async () => {
    const next = seededRandom(8);
    let solved = 0;
    for (let batch = 0; batch < BATCHES; batch += 1) {
      const cases = Array.from({ length: CASES_PER_BATCH }, () => fuzzedCase(next));
      const { status, out, error } = await solveText(JSON.stringify({ cases }));
      expect(status).toBe(0);
      expect(error).toBe('');
      const printed = (JSON.parse(out) as { cases: Record<string, unknown>[] }).cases;
      expect(printed).toHaveLength(CASES_PER_BATCH);
      for (const [index, entry] of printed.entries()) {
        const failure = entry.error as { code: string; message: string } | undefined;
        if (failure !== undefined) {
          expect(failure.code, JSON.stringify(cases[index])).not.toBe('internal-error');
          expect(failure.message).not.toContain('\n');
          continue;
        }
        solved += 1;
        for (const value of numbersIn(entry)) expect(Number.isFinite(value), JSON.stringify(cases[index])).toBe(true);
      }
    }
    // The fuzz reaches the solver, not only the refusals.
    expect(solved).toBeGreaterThan((CASES_PER_BATCH * BATCHES) / 5);
  });

  it('every single case exits 0 with its result or 1 with one line on stderr', async () => {
    const next = seededRandom(15);
    for (let k = 0; k < SINGLE_CASES; k += 1) {
      const entry = fuzzedCase(next);
      const { status, out, error } = await solveText(JSON.stringify(entry));
      if (status === 0) {
        expect(error).toBe('');
        for (const value of numbersIn(JSON.parse(out))) expect(Number.isFinite(value), JSON.stringify(entry)).toBe(true);
      } else {
        expect(status, JSON.stringify(entry)).toBe(1);
        expect(out).toBe('');
        expect(error.split('\n'), JSON.stringify(entry)).toHaveLength(2);
      }
    }
  });
});
