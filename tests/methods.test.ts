/**
 * The method registry (web/src/core/methods.ts) against the other owners of the methods: the Rust
 * core, read through the wasm entry (its MethodCode enum, and what a solve of each method does),
 * the reference cases (tests/fixtures, which the Rust tests also read) and the Python widget's
 * settings (python/src/spline_lab/settings.py, parsed from its source: no Python needed).
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';
import { loadSplineCore, type SplineCore, SplineError, type SplineInput } from '../web/src/core';
import { methodOf } from '../web/src/core/input';
import { END_CONDITIONS, FAMILIES, METHOD_ROWS, type MethodParameter, type MethodRow } from '../web/src/core/methods';
import { MethodCode } from '../web/src/core/wasm/spline_wasm.js';

const REPO_ROOT = join(import.meta.dirname, '..');

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

/** Five points with increasing x, not on one line, that every method takes in either mode. */
const POINTS: SplineInput['points'] = [
  [0, 0],
  [1, 2],
  [2.5, 1],
  [3, 3.5],
  [4.5, 0.5],
];

/** A solve of `row`'s method on POINTS, in the mode it can make (a function y(x) for those that make only functions). */
function solved(row: MethodRow, change: Partial<SplineInput> = {}) {
  const solver = core.solver();
  const solution = solver.solve(
    { points: POINTS, method: row.method as SplineInput['method'], mode: row.functionsOnly ? 'function' : 'curve', ...change },
    { system: true },
  );
  const copy = {
    slopes: Array.from(solution.slopes),
    incomingSlopes: solution.incomingSlopes === null ? null : Array.from(solution.incomingSlopes),
    system: solution.system !== null,
  };
  solver.release();
  return copy;
}

/** A setting of each parameter that is not its default, and would change the slopes of a method that reads it. */
const CHANGED: Readonly<Record<MethodParameter, Partial<SplineInput>>> = {
  tension: { tension: 0.6 },
  continuity: { continuity: 0.5 },
  bias: { bias: -0.4 },
  knotShapes: { knotShapes: [null, null, { tension: 0.3, continuity: -0.2, bias: 0.5 }, null, null] },
  endSlopes: {
    endSlopes: [
      [3, -1],
      [-2, 4],
    ],
  },
};

/** The base settings a parameter's change is measured against (clamped needs end slopes to solve at all). */
const BASE: Partial<SplineInput> = {
  endSlopes: [
    [1, 1],
    [1, -1],
  ],
};

/** `PascalCase` as `kebab-case`: the wasm enum's member name as the method's name. */
function kebab(name: string): string {
  return name.replace(/(?<!^)[A-Z]/g, (capital) => `-${capital}`).toLowerCase();
}

/** The string items of the Python tuple `name = (...)` in `source`. */
function pythonTuple(source: string, name: string): string[] {
  const found = new RegExp(`^${name}\\s*=\\s*\\(([^)]*)\\)`, 'm').exec(source);
  if (found === null) throw new Error(`no tuple ${name} in the Python source`);
  return [...(found[1] ?? '').matchAll(/"([^"]*)"/g)].map((item) => item[1] ?? '');
}

describe('the method registry', () => {
  test("has one row per method of the wasm core's MethodCode, under the method's own name", () => {
    const members = Object.entries(MethodCode).filter((entry): entry is [string, number] => typeof entry[1] === 'number');
    expect(METHOD_ROWS.map((row) => row.method).sort()).toEqual(members.map(([name]) => kebab(name)).sort());
    // Each code of the core reads back as the row of its own name.
    for (const [name, code] of members) expect(methodOf(code as MethodCode)).toBe(kebab(name));
    expect(new Set(METHOD_ROWS.map((row) => row.method)).size).toBe(METHOD_ROWS.length);
  });

  test('names every method of the reference cases, and each method has a reference case', () => {
    const named = new Set<string>();
    for (const file of ['reference-splines.json', 'family-splines.json']) {
      const cases = (JSON.parse(readFileSync(join(REPO_ROOT, 'tests/fixtures', file), 'utf8')) as { cases: { method: string }[] }).cases;
      for (const reference of cases) named.add(reference.method);
    }
    expect([...named].sort()).toEqual(METHOD_ROWS.map((row) => row.method).sort());
  });

  test.each(METHOD_ROWS.map((row): [string, MethodRow] => [row.method, row]))('%s: what the core does matches its row', (_, row) => {
    // Functions only: the core refuses a parametric curve, and takes a function y(x).
    if (row.functionsOnly) {
      expect(() => solved(row, { mode: 'curve' })).toThrow(SplineError);
    } else {
      expect(() => solved(row, { ...BASE, mode: 'curve' })).not.toThrow();
    }
    const base = solved(row, BASE);
    // The C2 family's slopes come from its tridiagonal system; every other method's are local.
    expect(base.system).toBe(row.stepperPhase === 'system');
    expect(row.end !== null).toBe(row.family === 'natural');
    // Two slopes per knot: the core gives an incoming slope beside the outgoing one.
    expect(base.incomingSlopes !== null).toBe(row.slopesPerKnot === 2);
    // Each parameter it reads changes its slopes; every other setting leaves them as they are.
    for (const [parameter, change] of Object.entries(CHANGED) as [MethodParameter, Partial<SplineInput>][]) {
      const changed = solved(row, { ...BASE, ...change });
      const moved = changed.slopes.some((slope, k) => Math.abs(slope - (base.slopes[k] ?? Number.NaN)) > 1e-12);
      expect({ parameter, moved }).toEqual({ parameter, moved: (row.parameters as readonly MethodParameter[]).includes(parameter) });
    }
  });

  test("agrees with the Python widget's methods and end conditions (python/src/spline_lab/settings.py)", () => {
    const source = readFileSync(join(REPO_ROOT, 'python/src/spline_lab/settings.py'), 'utf8');
    expect(pythonTuple(source, 'METHODS')).toEqual([...FAMILIES]);
    expect(pythonTuple(source, 'END_CONDITIONS')).toEqual([...END_CONDITIONS]);
  });
});
