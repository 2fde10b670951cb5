/**
 * `npm run exercise -- --assignment …` from the outside: scripts/exercise.mjs run as a child
 * process; every item's printed answer is graded right by the core, its link opens it in the
 * editor's URL codec, the assignment's link opens the assignment, the weights and a student's seeds
 * (perStudentSeed) are those of the text, and a text that cannot be read is refused with the
 * sentence that names the item.
 */
import { execFile } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { type ExerciseSpec, loadSplineCore, type SplineCore } from '../../web/src/core';
import { perStudentSeed } from '../../web/src/core/exercise-text';
import { decodeHash } from '../../web/src/state/url';

const EXERCISE_SCRIPT = fileURLToPath(new URL('../../scripts/exercise.mjs', import.meta.url));
const CLI_TIMEOUT_MS = 60_000;
const TEXT = 'coefficient,7,2;slope,12,2;system-row,7,3,1;weights:1,2,1';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

function exercise(args: readonly string[]): Promise<{ status: number; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [EXERCISE_SCRIPT, ...args], { timeout: CLI_TIMEOUT_MS }, (error, stdout, stderr) => {
      resolve({ status: error === null ? 0 : typeof error.code === 'number' ? error.code : -1, stdout, stderr });
    });
  });
}

interface PrintedItem {
  readonly item: number;
  readonly weight: number;
  readonly attempts: number;
  readonly seed: number;
  readonly spec: ExerciseSpec;
  readonly link: string;
  readonly answer: number[];
}

describe('npm run exercise -- --assignment', { timeout: CLI_TIMEOUT_MS }, () => {
  it('prints each item with its weight, an answer the core grades right and a link that opens it; the assignment has its link', async () => {
    const run = await exercise(['--assignment', TEXT, '--format', 'json']);
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    const key = JSON.parse(run.stdout) as { assignment: string; link: string; items: PrintedItem[] };
    expect(key.assignment).toBe(TEXT);
    expect(key.items.map((item) => [item.item, item.weight, item.attempts, item.spec.kind, item.seed])).toEqual([
      [1, 1, 2, 'coefficient', 7],
      [2, 2, 2, 'slope', 12],
      [3, 1, 3, 'system-row', 7],
    ]);
    expect(key.items[2]?.spec.at).toBe(1);
    for (const item of key.items) {
      expect(core.gradeExercise(item.spec, item.answer).correct).toBe(true);
      const opened = decodeHash(item.link);
      if (!opened.ok) throw new Error(opened.message);
      expect(opened.state.exercise).toMatchObject({ kind: item.spec.kind, seed: item.seed });
    }
    const assignment = decodeHash(key.link);
    if (!assignment.ok) throw new Error(assignment.message);
    expect(assignment.state.assignment?.items.map((item) => item.weight)).toEqual([1, 2, 1]);
  });

  it('prints CSV (one line per item) and a LaTeX sheet with its key', async () => {
    const csv = await exercise(['--assignment', TEXT, '--format', 'csv']);
    const lines = csv.stdout.trimEnd().split('\n');
    expect(lines[0]).toBe('item,weight,attempts,kind,seed,question,answer,link,spec');
    expect(lines.slice(1).map((line) => line.split(',').slice(0, 5).join(','))).toEqual([
      '1,1,2,coefficient,7',
      '2,2,2,slope,12',
      '3,1,3,system-row,7',
    ]);
    const latex = await exercise(['--assignment', TEXT, '--format', 'latex']);
    expect(latex.stdout).toContain('\\section*{Answer key}');
    expect(latex.stdout).toContain('(item 2, weight 2 of 4, 2 attempts)');
    expect(latex.stdout.match(/\\item \(item \d, seed/g)).toHaveLength(3);
  });

  it("prints a student's seeds of a per-student assignment", async () => {
    const run = await exercise(['--assignment', 'coefficient,7,2;slope,12,2;per-student', '--student', 'Ada']);
    const key = JSON.parse(run.stdout) as { student: string; items: PrintedItem[] };
    expect(key.student).toBe('Ada');
    expect(key.items.map((item) => item.seed)).toEqual([perStudentSeed(7, 'Ada'), perStudentSeed(12, 'Ada')]);
    for (const item of key.items) expect(core.gradeExercise(item.spec, item.answer).correct).toBe(true);
  });

  it('refuses a text it cannot read, naming the item, and --student without per-student', async () => {
    const bad = await exercise(['--assignment', 'coefficient,7,2;slope,x']);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toContain('"assignment" (item 2) has the seed "x"');
    expect(bad.stdout).toBe('');
    const student = await exercise(['--assignment', TEXT, '--student', 'Ada']);
    expect(student.status).toBe(2);
    expect(student.stderr).toContain('--student is for a per-student assignment');
    const target = await exercise(['--assignment', 'coefficient,7,2,99']);
    expect(target.status).toBe(2);
    expect(target.stderr).toContain('Item 1 (coefficient, seed 7)');
  });
});
