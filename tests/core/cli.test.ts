/**
 * `npm run solve` from the outside: scripts/solve.mjs run as a child process on files and standard
 * input, its output checked against the course's reference cases.
 */
import { execFile } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import type { Vec2 } from '../../web/src/core';
import { expectClose, referenceCases, type ReferenceCase } from './helpers';

const SOLVE_SCRIPT = fileURLToPath(new URL('../../scripts/solve.mjs', import.meta.url));
/** Each run starts Vite's module runner; the machine is shared. */
const CLI_TIMEOUT_MS = 60_000;

const CASES = referenceCases();
const directory = mkdtempSync(join(tmpdir(), 'spline-solve-'));

afterAll(() => rmSync(directory, { recursive: true, force: true }));

interface Run {
  readonly status: number;
  readonly stdout: string;
  readonly stderr: string;
}

/** Runs `node scripts/solve.mjs ...args`, with `stdin` as its standard input. */
function solve(args: readonly string[], stdin = ''): Promise<Run> {
  return new Promise((resolve) => {
    const child = execFile(process.execPath, [SOLVE_SCRIPT, ...args], { timeout: CLI_TIMEOUT_MS }, (error, stdout, stderr) => {
      resolve({ status: error === null ? 0 : typeof error.code === 'number' ? error.code : -1, stdout, stderr });
    });
    child.stdin?.end(stdin);
  });
}

function writeCase(name: string, content: unknown): string {
  const path = join(directory, name);
  writeFileSync(path, JSON.stringify(content));
  return path;
}

interface PrintedCase {
  readonly name?: string;
  readonly knots: number[];
  readonly slopes: Vec2[];
  readonly coefficients: Vec2[][];
  readonly system?: { lower: number[]; diagonal: number[]; upper: number[]; rhs: Vec2[]; cyclic: boolean };
  readonly error?: { code: string; message: string };
}

function expectReference(printed: PrintedCase, reference: ReferenceCase): void {
  expect(printed.name).toBe(reference.name);
  expectClose(printed.knots, reference.knots, 'knots');
  expectClose(printed.slopes.flat(), reference.slopes.flat(), 'slopes');
  expect(printed.coefficients).toHaveLength(reference.coefficients.length);
  expectClose(printed.coefficients.flat(2), reference.coefficients.flat(2), 'coefficients');
}

/** A case of each kind: clamped (a system), cardinal (none), closed natural (a cyclic system). */
const [clamped, cardinal, closedNatural] = (['clamped', 'cardinal', 'natural'] as const).map((method) => {
  const found = CASES.find((reference) => reference.method === method && reference.closed === (method === 'natural'));
  if (found === undefined) throw new Error(`no reference case of ${method}`);
  return found;
}) as [ReferenceCase, ReferenceCase, ReferenceCase];

describe('npm run solve', { timeout: CLI_TIMEOUT_MS }, () => {
  it('solves a single case from a file, with the system of a C2 method', async () => {
    const run = await solve([writeCase('single.json', clamped)]);
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    const printed = JSON.parse(run.stdout) as PrintedCase;
    expectReference(printed, clamped);
    const n = clamped.points.length;
    expect(printed.system?.cyclic).toBe(false);
    expect(printed.system?.diagonal).toHaveLength(n);
    expect(printed.system?.rhs).toHaveLength(n);
  });

  it('solves many cases, printing an error in place of a bad one', async () => {
    const bad = { name: 'bad', points: [[0, 0], [1, 1], [1, 1], [2, 0]], parametrization: 'chordal', method: 'natural' };
    const run = await solve([writeCase('many.json', { cases: [cardinal, bad, closedNatural] })]);
    expect(run.status).toBe(0);
    const { cases } = JSON.parse(run.stdout) as { cases: PrintedCase[] };
    expect(cases).toHaveLength(3);
    const [first, second, third] = cases as [PrintedCase, PrintedCase, PrintedCase];
    expectReference(first, cardinal);
    expect(first.system).toBeUndefined();
    expect(second).toEqual({
      name: 'bad',
      error: {
        code: 'coincident-points',
        message: 'Points P1 and P2 coincide, so the knot step between them would be zero. Move one of them or use uniform knots.',
      },
    });
    expectReference(third, closedNatural);
    expect(third.system?.cyclic).toBe(true);
  });

  it('reads standard input for -, and takes given knots as the parametrization', async () => {
    const run = await solve(['-'], JSON.stringify({ points: [[0, 0], [1, 2], [3, 1]], knots: [0, 1, 4], method: 'finite-difference' }));
    expect(run.status).toBe(0);
    const printed = JSON.parse(run.stdout) as PrintedCase;
    expect(printed.knots).toEqual([0, 1, 4]);
    // m_1 = (v_0 + v_1)/2 with v_0 = (1, 2)/1, v_1 = (2, -1)/3.
    expectClose(printed.slopes.flat(), [1, 2, (1 + 2 / 3) / 2, (2 - 1 / 3) / 2, 2 / 3, -1 / 3], 'slopes');
  });

  it('exits non-zero with the message on stderr for a bad single case', async () => {
    const run = await solve(['-'], JSON.stringify({ points: [[0, 0]], method: 'natural' }));
    expect(run.status).not.toBe(0);
    expect(run.stdout).toBe('');
    expect(run.stderr).toBe('This curve needs at least 2 points; it has 1.\n');
  });

  it('exits non-zero for a file that does not exist or is not JSON', async () => {
    const missing = await solve([join(directory, 'missing.json')]);
    expect(missing.status).not.toBe(0);
    expect(missing.stderr).toMatch(/^Cannot read .*missing\.json/);
    const path = join(directory, 'broken.json');
    writeFileSync(path, '{"points": [[0, 0], ');
    const broken = await solve([path]);
    expect(broken.status).not.toBe(0);
    expect(broken.stderr).toMatch(/broken\.json is not valid JSON/);
  });
});
