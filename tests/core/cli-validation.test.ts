/**
 * `npm run solve` refuses what a link refuses (issue 21): a per-knot list of another length than the
 * points, a field of the wrong type even where the method ignores it, and every unknown field,
 * named with the nearest known name; and a reference file's results beside the input are ignored.
 * Run in-process through runSolve; the sentences are the catalogue's (web/src/messages/en.ts).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { runSolve, type SolveIo } from '../../web/src/cli/solve';
import { loadSplineCore } from '../../web/src/core';
import { nearestName } from '../../web/src/core/nearest-name';
import { english } from '../../web/src/messages';
import { decodeHash, SETTING_NAMES } from '../../web/src/state/url';

/** The command's exit status and its standard error for one case given on standard input. */
async function solveCase(entry: unknown): Promise<{ status: number; error: string; out: string }> {
  const core = await loadSplineCore();
  let out = '';
  let error = '';
  const io: SolveIo = {
    readFile: () => Promise.reject(new Error('no files here')),
    readStdin: () => Promise.resolve(JSON.stringify(entry)),
    writeOut: (chunk) => {
      out += chunk;
    },
    writeError: (chunk) => {
      error += chunk;
    },
  };
  const status = await runSolve(['-'], core, io);
  return { status, error: error.trim(), out };
}

const POINTS = [
  [0, 0],
  [1, 2],
  [3, 1],
  [4, 3],
];

describe('the nearest known name', () => {
  test.each([
    ['tenson', 'tension'],
    ['Tension', 'tension'],
    ['end-slopes', 'end_slopes'],
    ['contiunity', 'continuity'],
    ['pionts', 'points'],
    ['methd', 'method'],
  ])('%s → %s', (name, nearest) => {
    expect(nearestName(name, ['points', 'method', 'tension', 'continuity', 'end_slopes'])).toBe(nearest);
  });

  test('no suggestion for a name far from all of them, or for a short one two edits away', () => {
    expect(nearestName('colour', ['points', 'method', 'tension'])).toBeNull();
    expect(nearestName('ab', ['alpha'])).toBeNull();
  });
});

describe('unknown fields', () => {
  test('"tenson" is refused, exit 1, with the nearest name; a link with it too', async () => {
    const run = await solveCase({ points: POINTS, method: 'cardinal', tenson: 1 });
    expect(run.status).toBe(1);
    expect(run.error).toBe(english('cli.unknownFieldNear', { name: '"tenson"', nearest: 'tension' }));
    expect(run.error).toBe('A case has no field "tenson": did you mean "tension"?');
    const link = decodeHash('#points=0,0;1,2;3,1&method=cardinal&tenson=1');
    expect(link).toMatchObject({ ok: false, message: 'Spline Lab has no setting "tenson": did you mean "tension"?' });
  });

  test('a field far from every name is listed with the known ones; a link too', async () => {
    const run = await solveCase({ points: POINTS, method: 'natural', colour: 'red' });
    expect(run.status).toBe(1);
    expect(run.error).toMatch(/^A case has no field "colour" \(its fields: name, points, closed, /);
    expect(decodeHash('#points=0,0;1,2&colour=red')).toMatchObject({
      ok: false,
      message: `Spline Lab has no setting "colour" (known: ${SETTING_NAMES.join(', ')}).`,
    });
  });

  test("a reference file's cases, results beside the input, are all solved", async () => {
    for (const file of ['reference-splines.json', 'family-splines.json']) {
      const { cases } = JSON.parse(readFileSync(new URL(`../fixtures/${file}`, import.meta.url), 'utf8')) as { cases: unknown[] };
      const run = await solveCase({ cases });
      expect(run.status).toBe(0);
      expect(run.out).not.toContain('"error"');
    }
  });
});

describe('per-knot lists', () => {
  test('a Kochanek–Bartels continuity list shorter than the points is refused, not filled with 0', async () => {
    const run = await solveCase({ points: POINTS, method: 'kochanek-bartels', continuity: [0.5, -0.5] });
    expect(run.status).toBe(1);
    expect(run.error).toBe('"continuity" has 2 values for 4 points: give one per point, or one number for every knot.');
  });

  test('a longer list too, and each list of a case is checked', async () => {
    const longer = await solveCase({ points: POINTS, method: 'kochanek-bartels', bias: [0, 0, 0, 0, 0] });
    expect(longer.error).toBe('"bias" has 5 values for 4 points: give one per point, or one number for every knot.');
    const second = await solveCase({ points: POINTS, method: 'kochanek-bartels', tension: [0, 0, 0, 0], continuity: [0] });
    expect(second.error).toBe('"continuity" has 1 values for 4 points: give one per point, or one number for every knot.');
  });

  test('a list of the right length solves, knot by knot', async () => {
    const run = await solveCase({ points: POINTS, method: 'kochanek-bartels', continuity: [0, 0.5, -0.5, 0] });
    expect(run.status).toBe(0);
  });

  test('a list for a method without per-knot values is refused (it would be ignored silently)', async () => {
    const run = await solveCase({ points: POINTS, method: 'cardinal', tension: [0, 0.5, 0.5, 0] });
    expect(run.status).toBe(1);
    expect(run.error).toBe('"tension" is a list, one value per point, only for "kochanek-bartels": give one number for this method.');
  });
});

describe('the wrong type, also in a field the method ignores', () => {
  test.each([
    [
      'end slopes that are not two pairs, for natural',
      { end_slopes: [[1, 0]] },
      'The end slopes must be two [x, y] pairs: the slope at the first knot and at the last.',
    ],
    [
      'end slopes as a text',
      { end_slopes: '1,0;0,1' },
      'The end slopes must be two [x, y] pairs: the slope at the first knot and at the last.',
    ],
    ['a continuity that is a text, for natural', { continuity: 'half' }, 'The continuity c is not a finite number.'],
    ['an alpha that is a text, for uniform knots', { alpha: 'x' }, 'The centripetal exponent α is not a finite number.'],
    ['knots that are a text', { knots: '0,1,2,3' }, '"knots" must be a list of numbers.'],
    ['a name that is a number', { name: 5 }, '"name" must be a text.'],
    ['closed as a text', { closed: 'yes' }, '"closed" must be true or false.'],
  ])('%s', async (_, fields, sentence) => {
    const run = await solveCase({ points: POINTS, method: 'natural', ...fields });
    expect(run.status).toBe(1);
    expect(run.error).toBe(sentence);
  });
});
