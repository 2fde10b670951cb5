/**
 * `npm run exercise` from the outside: scripts/exercise.mjs run as a child process, its answer key
 * checked against the core's own grading (every printed answer is graded right, every printed
 * usual wrong answer names a slip), its links against the editor's URL codec.
 */
import { execFile } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  ALL_EXERCISE_KINDS,
  EXERCISE_KINDS,
  type ExerciseKind,
  type ExerciseSpec,
  loadSplineCore,
  type SplineCore,
  type SplineInput,
  type Vec2,
} from '../../web/src/core';
import { decodeHash } from '../../web/src/state/url';

const EXERCISE_SCRIPT = fileURLToPath(new URL('../../scripts/exercise.mjs', import.meta.url));
/** Each run starts Vite's module runner; the machine is shared. */
const CLI_TIMEOUT_MS = 60_000;
/** Exercises per kind in the JSON runs. */
const COUNT = 12;

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

interface Run {
  readonly status: number;
  readonly stdout: string;
  readonly stderr: string;
}

/** Runs `node scripts/exercise.mjs ...args`. */
function exercise(args: readonly string[]): Promise<Run> {
  return new Promise((resolve) => {
    execFile(process.execPath, [EXERCISE_SCRIPT, ...args], { timeout: CLI_TIMEOUT_MS }, (error, stdout, stderr) => {
      resolve({ status: error === null ? 0 : typeof error.code === 'number' ? error.code : -1, stdout, stderr });
    });
  });
}

interface PrintedExercise {
  readonly spec: ExerciseSpec;
  readonly link: string;
  readonly question: string;
  readonly curve: SplineInput & { readonly points: Vec2[] };
  readonly answer: number[];
  readonly usual_wrong_answers: { readonly slip: string; readonly values: number[] }[];
}

describe('npm run exercise', { timeout: CLI_TIMEOUT_MS }, () => {
  for (const kind of EXERCISE_KINDS) {
    it(`prints ${kind} exercises whose answers the core grades right, with links that open their curves`, async () => {
      const run = await exercise(['--kind', kind, '--seed', '7', '--count', String(COUNT)]);
      expect(run.stderr).toBe('');
      expect(run.status).toBe(0);
      const { exercises } = JSON.parse(run.stdout) as { exercises: PrintedExercise[] };
      expect(exercises.map((printed) => printed.spec)).toEqual(Array.from({ length: COUNT }, (_, i) => ({ kind, seed: 7 + i })));
      for (const printed of exercises) {
        expect(core.gradeExercise(printed.spec, printed.answer.map(String)).correct, printed.question).toBe(true);
        expect(printed.curve).toEqual(core.exercise(printed.spec).curve);
        for (const wrong of printed.usual_wrong_answers) {
          const grade = core.gradeExercise(printed.spec, wrong.values.map(String));
          expect(grade.correct).toBe(false);
          expect(grade.slip).not.toBeNull();
        }
        const decoded = decodeHash(printed.link);
        if (!decoded.ok) throw new Error(`${printed.link}: ${decoded.message}`);
        expect(decoded.state.exercise).toMatchObject({ kind, seed: printed.spec.seed });
        expect(decoded.state.curve.points).toEqual(printed.curve.points);
        expect(decoded.state.curve.closed).toBe(printed.curve.closed);
        expect(decoded.state.curve.parametrization).toBe(printed.curve.parametrization);
        const method = printed.curve.method ?? 'natural';
        const local = method === 'finite-difference' || method === 'cardinal';
        expect([decoded.state.curve.family, local ? null : decoded.state.curve.end]).toEqual([
          local ? method : 'natural',
          local ? null : method,
        ]);
      }
    });
  }

  it('prints the key as CSV, one line per exercise, with answers the core grades right', async () => {
    const run = await exercise(['--kind', 'system-row', '--seed', '100', '--count', '5', '--format', 'csv']);
    expect(run.status).toBe(0);
    const [header, ...lines] = run.stdout.trimEnd().split('\n');
    expect(header).toBe('kind,seed,question,answer,link,spec');
    expect(lines).toHaveLength(5);
    for (const line of lines) {
      const [kind, seed, , answer] = csvFields(line);
      const spec = { kind: kind as ExerciseKind, seed: Number(seed) };
      expect(core.gradeExercise(spec, answer ?? '').correct, line).toBe(true);
    }
  });

  it('prints a LaTeX sheet with one question per exercise and a key to six digits that grades right', async () => {
    const run = await exercise(['--kind', 'coefficient', '--seed', '0', '--count', '4', '--format', 'latex']);
    expect(run.status).toBe(0);
    const sheet = run.stdout;
    expect(sheet).toMatch(/^\\documentclass\{article\}/);
    expect(sheet.trimEnd()).toMatch(/\\end\{document\}$/);
    const [questions = '', key = ''] = sheet.split('\\section*{Answer key}');
    expect(questions.match(/\\item /g)).toHaveLength(4);
    expect(questions).not.toMatch(/#/); // nothing unescaped
    const answers = [...key.matchAll(/\\item \(seed (\d+)\) \$([^$]+)\$/g)];
    expect(answers).toHaveLength(4);
    for (const [, seed, answer] of answers) {
      expect(core.gradeExercise({ kind: 'coefficient', seed: Number(seed) }, answer ?? '').correct).toBe(true);
    }
  });

  it('--help and -h print the kinds, the options and the formats, and exit 0', async () => {
    for (const args of [['--help'], ['-h'], ['--kind', 'slope', '--help']]) {
      const run = await exercise(args);
      expect(run.status, args.join(' ')).toBe(0);
      expect(run.stderr).toBe('');
      expect(run.stdout).toMatch(/^usage: npm run exercise -- --kind /);
      for (const kind of ALL_EXERCISE_KINDS) expect(run.stdout).toMatch(new RegExp(`\\n  ${kind} +\\S`));
      for (const option of ['--kind', '--seed', '--count', '--target', '--format', '--help']) expect(run.stdout).toContain(`  ${option}`);
      for (const format of ['json', 'csv', 'latex']) expect(run.stdout).toMatch(new RegExp(`\\n  ${format} +\\S`));
    }
  });

  it('refuses a wrong command line with a sentence and the usage', async () => {
    for (const args of [
      [],
      ['--kind', 'spline', '--seed', '1'],
      ['--kind', 'slope'],
      ['--kind', 'slope', '--seed', '-1'],
      ['--kind', 'slope', '--seed', '1', '--count', '0'],
      ['--kind', 'slope', '--seed', '1', '--format', 'pdf'],
      ['--kind', 'slope', '--seed', '1', '--seed', '2'],
    ]) {
      const run = await exercise(args);
      expect(run.status, args.join(' ')).toBe(2);
      expect(run.stdout).toBe('');
      expect(run.stderr).toMatch(/\nusage: npm run exercise -- --kind/);
    }
  });
});

/** The fields of one CSV line (quoted fields with doubled quotes). */
function csvFields(line: string): string[] {
  return [...line.matchAll(/("(?:[^"]|"")*"|[^,]*)(?:,|$)/g)]
    .slice(0, 6)
    .map(([, field = '']) => (field.startsWith('"') ? field.slice(1, -1).replaceAll('""', '"') : field));
}
