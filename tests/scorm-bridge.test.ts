/**
 * The SCORM bridge (web/src/app/scorm.ts) against scorm-again's runtimes in Node, for both
 * versions, with a clock the test moves: what a launch reads and never writes back, what each
 * attempt writes (the interaction's type, response and times in the version's formats, suspend
 * data that fits the version's limit), and the per-student seed. The launch page in a browser,
 * with an LMS that keeps its data between launches: tests/browser/scorm.test.ts.
 */
import { Scorm12API, Scorm2004API } from 'scorm-again';
import { describe, expect, test } from 'vitest';
import {
  connectScorm,
  type LmsCalls,
  perStudentSeed,
  type Scorm12Api,
  type Scorm2004Api,
  type ScormSession,
  type ScormVersion,
} from '../web/src/app/scorm';
import { MAX_SEED } from '../web/src/core';
import { type AssignmentResult, assignmentOf, assignmentResult } from '../web/src/state/assignment';
import type { ExerciseResult } from '../web/src/state/exercise';
import type { ExerciseSetting } from '../web/src/state/exercise-setting';
import { readKeptProgress } from '../web/src/state/progress';

const SETTING: ExerciseSetting = { kind: 'coefficient', seed: 7, attemptsAllowed: 3 };
const RESULT: ExerciseResult = { exercise: 'coefficient', seed: 7, correct: false, attempts: 1, answer: [1.5], diagnosis: null };

/** A runtime of `version` holding `cmi` (its JSON, as an LMS loads it), and the calls the bridge makes on it. */
function runtime(version: ScormVersion, cmi: Record<string, unknown> = {}) {
  const api = version === '1.2' ? new Scorm12API({ logLevel: 5 }) : new Scorm2004API({ logLevel: 5 });
  api.loadFromJSON(cmi);
  const raw = api as unknown as Scorm12Api & Scorm2004Api;
  const calls: LmsCalls =
    version === '1.2'
      ? {
          initialize: () => raw.LMSInitialize('') === 'true',
          finish: () => raw.LMSFinish('') === 'true',
          get: (element) => raw.LMSGetValue(element),
          set: (element, value) => raw.LMSSetValue(element, value) === 'true',
          commit: () => raw.LMSCommit('') === 'true',
        }
      : {
          initialize: () => raw.Initialize('') === 'true',
          finish: () => raw.Terminate('') === 'true',
          get: (element) => raw.GetValue(element),
          set: (element, value) => raw.SetValue(element, value) === 'true',
          commit: () => raw.Commit('') === 'true',
        };
  const writes: string[] = [];
  const logged: LmsCalls = {
    ...calls,
    set(element, value) {
      writes.push(`${element} = ${value}`);
      const accepted = calls.set(element, value);
      if (!accepted) writes.push(`refused: ${element}`);
      return accepted;
    },
  };
  const data = (): Record<string, never> => api.renderCMIToJSONObject().cmi as Record<string, never>;
  return { calls: logged, writes, data };
}

/** A clock the test moves by hand. */
function clock(start = 1_000_000): { now: () => number; advance(milliseconds: number): void } {
  let time = start;
  return {
    now: () => time,
    advance(milliseconds) {
      time += milliseconds;
    },
  };
}

function connected(version: ScormVersion, calls: LmsCalls, now?: () => number): ScormSession {
  const session = connectScorm(calls, version, 'exercise', now);
  if (session === null) throw new Error('the runtime refused to initialize');
  return session;
}

const NAMES = {
  '1.2': { status: 'core.lesson_status', entry: 'core.entry', response: 'student_response', latency: '00:00:05.25', wrong: 'wrong' },
  '2004': { status: 'success_status', entry: 'entry', response: 'learner_response', latency: 'PT0H0M5.25S', wrong: 'incorrect' },
} as const;

/** The cmi JSON of a launch with `status` (passed or failed), `entry` and `suspend`. */
function launchData(version: ScormVersion, status: string, entry: string, suspend: string): Record<string, unknown> {
  return version === '1.2'
    ? { core: { lesson_status: status, entry }, suspend_data: suspend }
    : { success_status: status, completion_status: 'completed', entry, suspend_data: suspend };
}

describe.each(['1.2', '2004'] as const)('SCORM %s', (version) => {
  test('each attempt: the interaction with its latency and time, suspend data, exit suspend, the session time, a commit', () => {
    const { calls, writes, data } = runtime(version);
    const time = clock();
    const session = connected(version, calls, time.now);
    time.advance(5250);
    session.keep(SETTING, RESULT);
    const cmi = data() as Record<string, Record<string, Record<string, string>>>;
    const interaction = cmi.interactions?.['0'];
    expect(interaction).toMatchObject({
      id: 'coefficient-7-attempt-1',
      type: 'numeric',
      [NAMES[version].response]: '1.5',
      result: NAMES[version].wrong,
      latency: NAMES[version].latency,
    });
    expect(writes.filter((line) => line.startsWith('refused'))).toEqual([]);
    expect(writes).toContain(version === '1.2' ? 'cmi.core.exit = suspend' : 'cmi.exit = suspend');
    expect(writes).toContain(version === '1.2' ? 'cmi.core.session_time = 00:00:05.25' : 'cmi.session_time = PT0H0M5.25S');
    const suspend = String((cmi as unknown as Record<string, string>).suspend_data);
    expect(suspend.startsWith('coefficient,7|')).toBe(true);
    expect(readKeptProgress(suspend.slice(suspend.indexOf('|') + 1))).toEqual({ attempts: 1, correct: false, answers: [[1.5]] });
  });

  test('answers that are not one plain number: several (fill-in), a pick (choice), tiny and huge numbers', () => {
    const { calls, writes } = runtime(version);
    const session = connected(version, calls);
    const answers: [ExerciseResult['exercise'], number[]][] = [
      ['system-row', [1, 4, 1, -0.5]],
      ['which-curve', [2]],
      ['coefficient', [1e-7]],
      ['coefficient', [1e12]],
    ];
    answers.forEach(([exercise, answer], i) => {
      session.keep({ ...SETTING, kind: exercise, attemptsAllowed: 20 }, { ...RESULT, exercise, attempts: i + 1, answer });
    });
    const sep = version === '1.2' ? ',' : '[,]';
    const response = NAMES[version].response;
    const typed = (n: number): [string | undefined, string | undefined] => [
      writes.find((line) => line.startsWith(`cmi.interactions.${n}.type = `))?.split(' = ')[1],
      writes.find((line) => line.startsWith(`cmi.interactions.${n}.${response} = `))?.split(' = ')[1],
    ];
    expect([0, 1, 2, 3].map(typed)).toEqual([
      ['fill-in', ['1', '4', '1', '-0.5'].join(sep)],
      ['choice', '2'],
      ['numeric', '0.0000001'],
      ['fill-in', '1000000000000'],
    ]);
    expect(writes.filter((line) => line.startsWith('refused'))).toEqual([]);
  });

  test('a launch that passed: nothing written back, a failed attempt does not lower it, suspend data of another exercise is not resumed', () => {
    const { calls, writes, data } = runtime(
      version,
      launchData(version, 'passed', 'resume', 'slope,3,2|{"v":1,"attempts":2,"correct":true,"answers":[]}'),
    );
    const session = connected(version, calls);
    expect(session.launch).toMatchObject({ standing: 'passed', entry: 'resume' });
    expect(session.recall(SETTING)).toBeNull();
    expect(session.recall({ kind: 'slope', seed: 3, attemptsAllowed: 2 })).toEqual({ attempts: 2, correct: true, answers: [] });
    expect(writes.some((line) => /status/.test(line))).toBe(false);
    for (let attempts = 1; attempts <= 3; attempts++) session.keep(SETTING, { ...RESULT, attempts });
    expect(writes.some((line) => /status|score/.test(line))).toBe(false);
    const cmi = data() as Record<string, Record<string, string>>;
    expect(version === '1.2' ? cmi.core?.lesson_status : (cmi as unknown as Record<string, string>).success_status).toBe('passed');
  });

  test('a launch after a failure is raised by a pass; ab-initio resumes nothing', () => {
    // Kept by an earlier version, under the former key (the attempts allowed in it): still resumed.
    const kept = 'coefficient,7,3|{"v":1,"attempts":1,"correct":false,"answers":[[2]]}';
    expect(connected(version, runtime(version, launchData(version, 'failed', 'ab-initio', kept)).calls).recall(SETTING)).toBeNull();
    const { calls, writes } = runtime(version, launchData(version, 'failed', 'resume', kept));
    const session = connected(version, calls);
    expect(session.recall(SETTING)).toEqual({ attempts: 1, correct: false, answers: [[2]] });
    session.keep(SETTING, { ...RESULT, attempts: 2, correct: true });
    expect(writes).toContain(version === '1.2' ? 'cmi.core.lesson_status = passed' : 'cmi.success_status = passed');
  });

  test("suspend data fits the version's limit: the oldest answers go first", () => {
    const { calls, data } = runtime(version);
    const session = connected(version, calls);
    const long = Array.from({ length: 40 }, (_, i) => i + 0.123456789012);
    for (let attempts = 1; attempts <= 20; attempts++) {
      session.keep({ ...SETTING, kind: 'make-it-so', attemptsAllowed: 20 }, { ...RESULT, exercise: 'make-it-so', attempts, answer: long });
    }
    const suspend = String((data() as Record<string, string>).suspend_data);
    expect(suspend.length).toBeLessThanOrEqual(version === '1.2' ? 4096 : 64_000);
    const progress = readKeptProgress(suspend.slice(suspend.indexOf('|') + 1));
    expect(progress?.attempts).toBe(20);
    expect(progress?.answers.at(-1)).toEqual(long);
  });
});

/** An assignment's result with `kept` (per item: attempts, right) of items of `weights`, each allowing 2 attempts. */
function scored(weights: readonly number[], kept: readonly (readonly [number, boolean])[]): AssignmentResult {
  const assignment = assignmentOf({
    items: weights.map((weight, i) => ({ kind: 'coefficient', seed: i, attemptsAllowed: 2, weight })),
    perStudent: false,
    sharedCurve: null,
  });
  return assignmentResult({ ...assignment, kept: kept.map(([attempts, correct]) => ({ attempts, correct, answers: [] })) });
}

describe.each(['1.2', '2004'] as const)('SCORM %s, an assignment', (version) => {
  const status = version === '1.2' ? 'cmi.core.lesson_status' : 'cmi.success_status';
  const raw = version === '1.2' ? 'cmi.core.score.raw' : 'cmi.score.raw';
  const exitElement = version === '1.2' ? 'cmi.core.exit' : 'cmi.exit';
  const items: ExerciseSetting[] = [0, 1, 2].map((seed) => ({ kind: 'coefficient', seed, attemptsAllowed: 2 }));

  test('every item kept in suspend data and resumed by a relaunch; the weighted score, passed at the mastery score', () => {
    const first = runtime(version);
    const session = connectScorm(first.calls, version, 'assignment');
    if (session === null) throw new Error('refused');
    session.keep(items[0] as ExerciseSetting, { ...RESULT, seed: 0, attempts: 1, correct: true });
    session.recordScore(scored([1, 2, 1], [[1, true]]), 50);
    session.keep(items[1] as ExerciseSetting, { ...RESULT, seed: 1, attempts: 1 });
    session.recordScore(
      scored(
        [1, 2, 1],
        [
          [1, true],
          [1, false],
        ],
      ),
      50,
    );
    // Score 1/4: 25 of 100, below the mastery score of 50: no standing yet, the session suspended.
    expect(first.writes).toContain(`${raw} = 25`);
    expect(first.writes.filter((line) => line === `${status} = passed` || line === `${status} = failed`)).toEqual([]);
    if (version === '2004') expect(first.writes).toContain('cmi.score.scaled = 0.25');
    expect(first.writes.filter((line) => line.startsWith(exitElement)).at(-1)).toBe(`${exitElement} = suspend`);
    const suspend = String((first.data() as Record<string, string>).suspend_data);
    expect(suspend.split('\n').map((line) => line.slice(0, line.indexOf('|')))).toEqual(['coefficient,0', 'coefficient,1']);

    // A relaunch resumes both items.
    const cmi = first.data() as Record<string, unknown>;
    const again = runtime(version, {
      ...cmi,
      ...(version === '1.2' ? { core: { ...(cmi.core as object), entry: 'resume' } } : { entry: 'resume' }),
    });
    const relaunched = connectScorm(again.calls, version, 'assignment');
    if (relaunched === null) throw new Error('refused');
    expect(relaunched.recall(items[0] as ExerciseSetting)).toMatchObject({ attempts: 1, correct: true });
    expect(relaunched.recall(items[1] as ExerciseSetting)).toMatchObject({ attempts: 1, correct: false });
    expect(relaunched.recall(items[2] as ExerciseSetting)).toBeNull();
    relaunched.keep(items[2] as ExerciseSetting, { ...RESULT, seed: 2, attempts: 1, correct: true });
    relaunched.recordScore(
      scored(
        [1, 2, 1],
        [
          [1, true],
          [1, false],
          [1, true],
        ],
      ),
      50,
    );
    expect(again.writes).toContain(`${raw} = 50`);
    expect(again.writes).toContain(`${status} = passed`);
    expect(again.writes.filter((line) => line.startsWith('refused'))).toEqual([]);
  });

  test('every item done below the mastery score: failed, and the exit normal; a lower score is never written', () => {
    const { calls, writes } = runtime(version);
    const session = connectScorm(calls, version, 'assignment');
    if (session === null) throw new Error('refused');
    session.recordScore(scored([1, 1], [[1, true]]), 100);
    session.recordScore(
      scored(
        [1, 1],
        [
          [1, true],
          [2, false],
        ],
      ),
      100,
    );
    expect(writes).toContain(`${raw} = 50`);
    expect(writes).toContain(`${status} = failed`);
    expect(writes.filter((line) => line.startsWith(exitElement)).at(-1)).toBe(`${exitElement} = ${version === '1.2' ? '' : 'normal'}`);
    writes.length = 0;
    session.recordScore(
      scored(
        [1, 1],
        [
          [1, false],
          [2, false],
        ],
      ),
      100,
    );
    expect(writes.some((line) => line.startsWith(raw) && !line.endsWith('= 50'))).toBe(false);
  });
});

describe('the per-student seed', () => {
  test('the same learner always gets the same seed, every learner their own, each a seed the core takes', () => {
    expect(perStudentSeed(7, '')).toBe(7);
    expect(perStudentSeed(7, 'alice')).toBe(perStudentSeed(7, 'alice'));
    expect(perStudentSeed(7, 'alice')).not.toBe(perStudentSeed(8, 'alice'));
    const seeds = Array.from({ length: 1000 }, (_, i) => perStudentSeed(7, `student-${i}`));
    for (const seed of seeds) expect(Number.isInteger(seed) && seed >= 0 && seed <= MAX_SEED).toBe(true);
    expect(new Set(seeds).size).toBeGreaterThanOrEqual(999);
  });
});
