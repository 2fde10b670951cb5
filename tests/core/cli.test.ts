/**
 * `npm run solve` from the outside: scripts/solve.mjs run as a child process on files and standard
 * input, its output checked against the course's reference cases.
 */
import { execFile, spawn } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import type { Vec2 } from '../../web/src/core';
import { expectClose, type ReferenceCase, referenceCases } from './helpers';

const SOLVE_SCRIPT = fileURLToPath(new URL('../../scripts/solve.mjs', import.meta.url));
/** Each run starts Vite's module runner; the machine is shared. */
const CLI_TIMEOUT_MS = 60_000;
/** The byte of a line's end, and how much of a long output's end is kept to look at. */
const NEWLINE = 0x0a;
const TAIL_BYTES = 200;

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
    const bad = {
      name: 'bad',
      points: [
        [0, 0],
        [1, 1],
        [1, 1],
        [2, 0],
      ],
      parametrization: 'chordal',
      method: 'natural',
    };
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
    const run = await solve(
      ['-'],
      JSON.stringify({
        points: [
          [0, 0],
          [1, 2],
          [3, 1],
        ],
        knots: [0, 1, 4],
        method: 'finite-difference',
      }),
    );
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

  it('never loses a good case of a batch: objects, deep lists, nulls and out-of-range values are reported in place', async () => {
    // A method nested 5,000 lists deep, written by hand (JSON.stringify itself would overflow the stack).
    const DEEP = 5000;
    const deepMarker = '"deep-method"';
    const good = {
      name: 'good',
      points: [
        [0, 0],
        [1, 2],
        [3, 1],
      ],
      method: 'natural',
    };
    const cases = [
      { name: 'object', points: good.points, method: { toString: 1 } },
      good,
      { name: 'deep', points: good.points, method: 'deep-method' },
      { name: 'nulls', points: good.points, method: null, tension: null, alpha: null, closed: null, knots: null, end_slopes: null },
      { name: 'tension', points: good.points, method: 'cardinal', tension: 5 },
      { name: 'ignored', points: good.points, method: 'natural', tension: -3 },
      { name: 'huge name', points: good.points, method: 'x'.repeat(1_000_000) },
      {
        name: 'beyond',
        points: [
          [0, 0],
          [1e10, 1],
        ],
      },
      'not a case',
    ];
    const path = join(directory, 'hostile.json');
    writeFileSync(path, JSON.stringify({ cases }).replace(deepMarker, `${'['.repeat(DEEP)}"natural"${']'.repeat(DEEP)}`));
    const run = await solve([path]);
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    const printed = (JSON.parse(run.stdout) as { cases: PrintedCase[] }).cases;
    expect(printed.map((entry) => entry.error?.code ?? 'solved')).toEqual([
      'invalid-input',
      'solved',
      'invalid-input',
      'solved',
      'invalid-tension',
      'invalid-tension',
      'invalid-input',
      'beyond-limit',
      'invalid-input',
    ]);
    expect(printed[1]?.slopes).toEqual(printed[3]?.slopes);
    expect(printed[4]?.error?.message).toBe('The tension c is 5; it must be a number from 0 to 1.');
    expect(printed[6]?.error?.message.length).toBeLessThan(200);
    expect(printed[7]?.error?.message).toBe(
      'x of P1 is 10000000000, beyond ±1e9: Spline Lab takes coordinates, slopes and knots from -1e9 to 1e9.',
    );
  });

  it('a bad single case exits 1 with one line on stderr, never a stack trace', async () => {
    for (const entry of [
      {
        points: [
          [0, 0],
          [1, 1],
        ],
        method: { toString: 1 },
      },
      {
        points: [
          [0, 0],
          [1, 1],
        ],
        tension: 7,
      },
      [1, 2, 3],
    ]) {
      const run = await solve(['-'], JSON.stringify(entry));
      expect(run.status).toBe(1);
      expect(run.stdout).toBe('');
      expect(run.stderr.split('\n')).toHaveLength(2);
      expect(run.stderr).not.toMatch(/\n\s+at /);
    }
  });

  it('prints the digits an ill-conditioned system trusts, and a warning', async () => {
    const entry = {
      points: [
        [0, 0],
        [1, 2],
        [3, -1],
        [4, 1.5],
      ],
      method: 'not-a-knot',
      knots: [0, 1, 1 + 1e-10, 2],
    };
    const printed = JSON.parse((await solve(['-'], JSON.stringify(entry))).stdout) as PrintedCase & {
      trusted_digits: number;
      warning?: string;
    };
    expect(printed.trusted_digits).toBe(0);
    expect(printed.warning).toContain('ill-conditioned');
    const spread = JSON.parse((await solve(['-'], JSON.stringify({ ...entry, knots: undefined }))).stdout) as PrintedCase & {
      trusted_digits: number;
      warning?: string;
    };
    expect(spread.trusted_digits).toBeGreaterThanOrEqual(13);
    expect(spread.warning).toBeUndefined();
  });

  it('streams a solution of 2×10⁶ points, which no single string could hold', { timeout: 180_000 }, async () => {
    const n = 2_000_000;
    const points = Array.from({ length: n }, (_, i) => [i / 1000, Math.sin(i / 100)]);
    const path = writeCase('two-million.json', { points, method: 'natural' });
    const { status, bytes, lines, tail } = await new Promise<{ status: number | null; bytes: number; lines: number; tail: string }>(
      (resolve) => {
        const child = spawn(process.execPath, [SOLVE_SCRIPT, path]);
        let bytes = 0;
        let lines = 0;
        let tail: Buffer = Buffer.alloc(0);
        // Counted in the bytes as they come (the output is ASCII): decoding 600 MB into strings
        // and walking them a character at a time cost the test more than the solve itself.
        child.stdout.on('data', (chunk: Buffer) => {
          bytes += chunk.length;
          for (let at = chunk.indexOf(NEWLINE); at !== -1; at = chunk.indexOf(NEWLINE, at + 1)) lines += 1;
          tail = (chunk.length >= TAIL_BYTES ? chunk : Buffer.concat([tail, chunk])).subarray(-TAIL_BYTES);
        });
        child.on('close', (code) => resolve({ status: code, bytes, lines, tail: tail.toString('latin1') }));
      },
    );
    expect(status).toBe(0);
    expect(bytes).toBeGreaterThan(2 ** 29); // beyond V8's longest string
    // A slope and a right-hand side per point, four coefficient pairs per interval, each on a line.
    expect(lines).toBeGreaterThan(6 * n);
    expect(tail).toMatch(/"trusted_digits": \d+\n}\n$/);
  });
});
