/**
 * The SCORM bridge of the launch page that `npm run build:scorm` writes (scripts/build-scorm.mjs),
 * for SCORM 1.2 and SCORM 2004 4th edition: it finds the LMS's API, opens the session, resumes
 * the exercise where the LMS kept it, and records each attempt. It hears only the lab it mounted
 * (app/scorm-launch.ts passes the session to mountSplineLab as the keeper of the exercise's
 * progress): a `spline-lab:result` event dispatched by anyone in the page records nothing.
 *
 * On launch (both versions; 1.2's names first, 2004's after the slash):
 *   LMSInitialize / Initialize
 *   read cmi.core.lesson_status / cmi.completion_status and cmi.success_status: the standing
 *   read cmi.core.entry / cmi.entry and cmi.suspend_data: the attempts to resume ("ab-initio" resumes none)
 *   read cmi.core.student_id / cmi.learner_id: the per-student seed (perStudentSeed)
 *   an exercise not attempted yet becomes "incomplete", a state to explore "completed"; a standing
 *   of passed, failed or completed is never set back
 * After each graded attempt:
 *   cmi.interactions.n: id, type, student_response / learner_response, result, latency, time / timestamp
 *   once the exercise closes (right, or the attempts spent): the score (raw 0 or 100 of 0..100;
 *   2004 also score.scaled 0 or 1) and passed or failed (2004: success_status, completion_status
 *   completed); passed is never lowered to failed
 *   cmi.suspend_data: the exercise's key and its kept progress (state/progress.ts)
 *   cmi.core.exit / cmi.exit: "suspend" while the exercise is open, then "" / "normal"
 *   cmi.core.session_time / cmi.session_time, and LMSCommit / Commit
 * On leaving the page (pagehide): the exit and the session time again, and LMSFinish / Terminate.
 *
 * An assignment (page "assignment") is one activity of several items: each attempt is an
 * interaction as above, cmi.suspend_data holds every item's key and progress (one line each), and
 * after each attempt recordScore writes the weighted score (raw 0..100, 2004 also scaled 0..1; the
 * score never goes down). The standing is passed once the score reaches the mastery score the
 * instructor set (a percentage; 1.2's manifest names it too), failed once every item is done below
 * it; the exit stays "suspend" until every item is done.
 *
 * The API is found as both run-time specifications describe: `window.API` (1.2) or
 * `window.API_1484_11` (2004) on this window or the nearest parent frame that has it (at most
 * MAX_PARENT_FRAMES up), then on the window that opened this one. A page outside any LMS finds
 * none and the lab works alone, keeping its progress in local storage.
 */

import { perStudentSeed } from '../core/exercise-text';
import type { AssignmentResult } from '../state/assignment';
import type { ExerciseResult } from '../state/exercise';
import type { ExerciseSetting } from '../state/exercise-setting';
import {
  formatKeptProgress,
  formerProgressKey,
  type KeptProgress,
  type ProgressKeeper,
  progressKey,
  readKeptProgress,
  withAttempt,
} from '../state/progress';

/** The SCORM versions a package is built for. */
export type ScormVersion = '1.2' | '2004';
export const SCORM_VERSIONS: readonly ScormVersion[] = ['1.2', '2004'];

/** The SCORM 1.2 API an LMS puts on a parent frame as `window.API` (every value is a string). */
export interface Scorm12Api {
  LMSInitialize(empty: ''): string;
  LMSFinish(empty: ''): string;
  LMSGetValue(element: string): string;
  LMSSetValue(element: string, value: string): string;
  LMSCommit(empty: ''): string;
  LMSGetLastError(): string;
}

/** The SCORM 2004 API an LMS puts on a parent frame as `window.API_1484_11`. */
export interface Scorm2004Api {
  Initialize(empty: ''): string;
  Terminate(empty: ''): string;
  GetValue(element: string): string;
  SetValue(element: string, value: string): string;
  Commit(empty: ''): string;
  GetLastError(): string;
}

/** The run-time calls, the same for both versions (each returns whether the LMS said "true"). */
export interface LmsCalls {
  initialize(): boolean;
  finish(): boolean;
  get(element: string): string;
  set(element: string, value: string): boolean;
  commit(): boolean;
}

/** How far the learner is, as the LMS holds it at launch. */
export type Standing = 'not-attempted' | 'incomplete' | 'completed' | 'passed' | 'failed';

/** How many parent frames the search climbs, as in the specifications' sample code. */
const MAX_PARENT_FRAMES = 7;
/** The score range reported: a right answer scores SCORE_MAX, a wrong one SCORE_MIN. */
const SCORE_MIN = 0;
const SCORE_MAX = 100;
/** The most characters of one interaction response (1.2's CMIString255; 2004's fill-in items are as long). */
const RESPONSE_LIMIT = 250;
/** What separates the key from the progress in cmi.suspend_data (no exercise key has it). */
const SUSPEND_SEPARATOR = '|';
/** What separates the items of an assignment in cmi.suspend_data (one line per item). */
const SUSPEND_LINE = '\n';

/** The names and vocabularies of one version's data model. */
interface Dialect {
  /** The window property the LMS's API is on. */
  readonly apiName: 'API' | 'API_1484_11';
  calls(api: unknown): LmsCalls;
  readonly learnerId: string;
  readonly entry: string;
  readonly exit: string;
  /** The exit of a finished exercise ("" in 1.2, "normal" in 2004). */
  readonly normalExit: string;
  readonly sessionTime: string;
  /** cmi.suspend_data's length limit (4,096 characters in 1.2, 64,000 in 2004 4th edition). */
  readonly suspendLimit: number;
  /** A duration of `milliseconds` in the version's format (CMITimespan HHHH:MM:SS.SS, or ISO 8601 PT#H#M#S). */
  duration(milliseconds: number): string;
  /** The interaction's time element and its value at `date`. */
  stamp(date: Date): readonly [element: string, value: string];
  /** The interaction's response element. */
  readonly response: string;
  /** The result vocabulary of a wrong answer. */
  readonly wrong: string;
  /** What separates the numbers of a fill-in response. */
  readonly separator: string;
  /** The type of an answer that is not one number: fill-in where it fits, else 1.2's performance or 2004's other. */
  readonly longType: string;
  standing(calls: LmsCalls): Standing;
  /** The writes that mark an exercise (or a state to explore: `explore`) started. */
  started(explore: boolean): readonly (readonly [string, string])[];
  /** The writes of a closed exercise's outcome. */
  outcome(passed: boolean): readonly (readonly [string, string])[];
  /** The writes of an assignment's `score` (0..1), its standing once decided, and whether every item is done. */
  scored(score: number, standing: 'passed' | 'failed' | null, allDone: boolean): readonly (readonly [string, string])[];
}

const TWO_DIGITS = (value: number): string => String(Math.floor(value)).padStart(2, '0');

/** Milliseconds as hours, minutes and seconds to hundredths. */
function clockParts(milliseconds: number): { hours: number; minutes: number; seconds: string } {
  const centiseconds = Math.max(0, Math.round(milliseconds / 10));
  const hours = Math.floor(centiseconds / 360_000);
  const minutes = Math.floor((centiseconds % 360_000) / 6000);
  const seconds = ((centiseconds % 6000) / 100).toFixed(2);
  return { hours, minutes, seconds };
}

const SCORM_12: Dialect = {
  apiName: 'API',
  calls(api) {
    const lms = api as Scorm12Api;
    return {
      initialize: () => lms.LMSInitialize('') === 'true',
      finish: () => lms.LMSFinish('') === 'true',
      get: (element) => String(lms.LMSGetValue(element) ?? ''),
      set: (element, value) => lms.LMSSetValue(element, value) === 'true',
      commit: () => lms.LMSCommit('') === 'true',
    };
  },
  learnerId: 'cmi.core.student_id',
  entry: 'cmi.core.entry',
  exit: 'cmi.core.exit',
  normalExit: '',
  sessionTime: 'cmi.core.session_time',
  suspendLimit: 4096,
  duration(milliseconds) {
    const { hours, minutes, seconds } = clockParts(milliseconds);
    return `${TWO_DIGITS(hours)}:${TWO_DIGITS(minutes)}:${seconds.padStart(5, '0')}`;
  },
  stamp: (date) => ['time', `${TWO_DIGITS(date.getHours())}:${TWO_DIGITS(date.getMinutes())}:${TWO_DIGITS(date.getSeconds())}`],
  response: 'student_response',
  wrong: 'wrong',
  separator: ',',
  longType: 'performance',
  standing(calls) {
    const status = calls.get('cmi.core.lesson_status');
    return status === 'passed' || status === 'failed' || status === 'completed' || status === 'incomplete' ? status : 'not-attempted';
  },
  started: (explore) => [['cmi.core.lesson_status', explore ? 'completed' : 'incomplete']],
  outcome: (passed) => [
    ['cmi.core.score.min', String(SCORE_MIN)],
    ['cmi.core.score.max', String(SCORE_MAX)],
    ['cmi.core.score.raw', String(passed ? SCORE_MAX : SCORE_MIN)],
    ['cmi.core.lesson_status', passed ? 'passed' : 'failed'],
  ],
  scored: (score, standing) => [
    ['cmi.core.score.min', String(SCORE_MIN)],
    ['cmi.core.score.max', String(SCORE_MAX)],
    ['cmi.core.score.raw', rawScore(score)],
    ...(standing === null ? [] : ([['cmi.core.lesson_status', standing]] as const)),
  ],
};

const SCORM_2004: Dialect = {
  apiName: 'API_1484_11',
  calls(api) {
    const lms = api as Scorm2004Api;
    return {
      initialize: () => lms.Initialize('') === 'true',
      finish: () => lms.Terminate('') === 'true',
      get: (element) => String(lms.GetValue(element) ?? ''),
      set: (element, value) => lms.SetValue(element, value) === 'true',
      commit: () => lms.Commit('') === 'true',
    };
  },
  learnerId: 'cmi.learner_id',
  entry: 'cmi.entry',
  exit: 'cmi.exit',
  normalExit: 'normal',
  sessionTime: 'cmi.session_time',
  suspendLimit: 64_000,
  duration(milliseconds) {
    const { hours, minutes, seconds } = clockParts(milliseconds);
    return `PT${hours}H${minutes}M${seconds}S`;
  },
  stamp: (date) => ['timestamp', date.toISOString()],
  response: 'learner_response',
  wrong: 'incorrect',
  separator: '[,]',
  longType: 'other',
  standing(calls) {
    const success = calls.get('cmi.success_status');
    if (success === 'passed' || success === 'failed') return success;
    const completion = calls.get('cmi.completion_status');
    return completion === 'completed' || completion === 'incomplete' ? completion : 'not-attempted';
  },
  started: (explore) => [['cmi.completion_status', explore ? 'completed' : 'incomplete']],
  outcome: (passed) => [
    ['cmi.score.scaled', passed ? '1' : '0'],
    ['cmi.score.min', String(SCORE_MIN)],
    ['cmi.score.max', String(SCORE_MAX)],
    ['cmi.score.raw', String(passed ? SCORE_MAX : SCORE_MIN)],
    ['cmi.success_status', passed ? 'passed' : 'failed'],
    ['cmi.completion_status', 'completed'],
  ],
  scored: (score, standing, allDone) => [
    ['cmi.score.scaled', String(Math.round(score * 10_000) / 10_000)],
    ['cmi.score.min', String(SCORE_MIN)],
    ['cmi.score.max', String(SCORE_MAX)],
    ['cmi.score.raw', rawScore(score)],
    ...(standing === null ? [] : ([['cmi.success_status', standing]] as const)),
    ...(allDone ? ([['cmi.completion_status', 'completed']] as const) : []),
  ],
};

/** A score of 0..1 as the raw score of SCORE_MIN..SCORE_MAX, to two decimals. */
function rawScore(score: number): string {
  return String(Math.round(score * (SCORE_MAX - SCORE_MIN) * 100) / 100 + SCORE_MIN);
}

const DIALECTS: Readonly<Record<ScormVersion, Dialect>> = { '1.2': SCORM_12, '2004': SCORM_2004 };

/** The API named `name` on `start` or on its nearest parent frame that has one, or null (a parent of another origin ends the search). */
function apiInFrames(start: Window, name: Dialect['apiName']): unknown {
  let current: Window = start;
  for (let climbed = 0; climbed <= MAX_PARENT_FRAMES; climbed++) {
    try {
      const api = (current as unknown as Record<string, unknown>)[name];
      if (api != null) return api;
    } catch {
      return null; // a frame of another origin: its properties cannot be read
    }
    if (current.parent === current) return null;
    current = current.parent;
  }
  return null;
}

/** The LMS's API of `version` for `view`: in its frames, else in its opener's; null outside an LMS. */
export function findScormApi(version: ScormVersion, view: Window = window): LmsCalls | null {
  const dialect = DIALECTS[version];
  const opener = view.opener as Window | null;
  const api = apiInFrames(view, dialect.apiName) ?? (opener != null ? apiInFrames(opener, dialect.apiName) : null);
  return api == null ? null : dialect.calls(api);
}

// The per-student seed is the assignment's rule too (core/exercise-text.ts).
export { perStudentSeed } from '../core/exercise-text';

/** What the LMS said at launch. */
export interface LaunchRecord {
  readonly standing: Standing;
  /** cmi.core.entry / cmi.entry: "ab-initio", "resume" or "". */
  readonly entry: string;
  readonly suspendData: string;
  readonly learnerId: string;
}

/** A session with the LMS, opened by connectScorm(): the keeper of the exercise's progress. */
export interface ScormSession extends ProgressKeeper {
  readonly launch: LaunchRecord;
  /**
   * An assignment's page: writes `result`'s weighted score and the standing it gives against
   * `mastery` (a percentage, 0 to 100), after the attempt kept (see the module's comment).
   */
  recordScore(result: AssignmentResult, mastery: number): void;
  /** Ends the session once (later calls do nothing). */
  finish(): void;
}

/** The page a session is for: a state to explore, an exercise, or an assignment. */
export type ScormPage = 'explore' | 'exercise' | 'assignment';

/**
 * Opens the session on `calls` (version `version`): reads the launch record and marks the page
 * started (see the module's comment). Returns null when the LMS refuses to start. `now` gives
 * the time in milliseconds (the session time and each attempt's latency are measured with it).
 */
export function connectScorm(calls: LmsCalls, version: ScormVersion, page: ScormPage, now: () => number = Date.now): ScormSession | null {
  const dialect = DIALECTS[version];
  if (!calls.initialize()) return null;
  const startedAt = now();
  let lastAttemptAt = startedAt;
  let open = true;
  const launch: LaunchRecord = {
    standing: dialect.standing(calls),
    entry: calls.get(dialect.entry),
    suspendData: calls.get('cmi.suspend_data'),
    learnerId: calls.get(dialect.learnerId),
  };
  let passed = launch.standing === 'passed';
  let exit = page !== 'explore' && launch.standing !== 'passed' && launch.standing !== 'failed' ? 'suspend' : dialect.normalExit;
  /** The progress resumed or kept since, by the key of its exercise (one exercise, or an assignment's items). */
  const kept = new Map<string, KeptProgress>(launch.entry === 'ab-initio' ? [] : readSuspendData(launch.suspendData));
  /** The best score written (an assignment's score never goes down). */
  let bestScore = -1;

  const explore = page === 'explore';
  if (launch.standing === 'not-attempted' || (explore && launch.standing === 'incomplete')) {
    for (const [element, value] of dialect.started(explore)) calls.set(element, value);
  }
  calls.set(dialect.exit, exit);
  calls.commit();

  /** The exit and the session time so far. */
  const writeTimes = (): boolean =>
    [calls.set(dialect.exit, exit), calls.set(dialect.sessionTime, dialect.duration(now() - startedAt))].every(Boolean);

  const recall = (setting: ExerciseSetting): KeptProgress | null =>
    kept.get(progressKey(setting)) ?? kept.get(formerProgressKey(setting)) ?? null;

  return {
    launch,
    recall,
    keep(setting, result) {
      const key = progressKey(setting);
      const progress = withAttempt(recall(setting), result);
      // One exercise keeps its own progress alone; an assignment every item's.
      if (page !== 'assignment') kept.clear();
      kept.set(key, progress);
      if (!open) return progress;
      const at = now();
      const closed = result.correct || result.attempts >= setting.attemptsAllowed;
      const writes: (readonly [string, string])[] = [...interactionWrites(dialect, calls, key, result, at - lastAttemptAt, new Date(at))];
      lastAttemptAt = at;
      if (page === 'exercise') {
        if (closed && (result.correct || !passed)) writes.push(...dialect.outcome(result.correct));
        passed ||= result.correct;
        if (closed) exit = dialect.normalExit;
      }
      writes.push(['cmi.suspend_data', suspendText(kept, dialect.suspendLimit)]);
      for (const [element, value] of writes) calls.set(element, value);
      writeTimes();
      calls.commit();
      return progress;
    },
    recordScore(result, mastery) {
      if (!open || page !== 'assignment') return;
      const score = Math.max(result.score, bestScore);
      const reached = score * 100 >= mastery;
      const allDone = result.done === result.total;
      const standing = reached && !passed ? 'passed' : allDone && !reached && !passed ? 'failed' : null;
      if (score === bestScore && standing === null && !allDone) return;
      bestScore = score;
      passed ||= reached;
      if (allDone) exit = dialect.normalExit;
      for (const [element, value] of dialect.scored(score, standing, allDone)) calls.set(element, value);
      writeTimes();
      calls.commit();
    },
    finish() {
      if (!open) return;
      open = false;
      writeTimes();
      calls.finish();
    },
  };
}

/** The writes of `result` as the next interaction (its index the LMS's _count): id, type, response, result, latency, time. */
function interactionWrites(
  dialect: Dialect,
  calls: LmsCalls,
  key: string,
  result: ExerciseResult,
  latency: number,
  date: Date,
): (readonly [string, string])[] {
  const count = Number.parseInt(calls.get('cmi.interactions._count'), 10);
  const prefix = `cmi.interactions.${Number.isInteger(count) && count >= 0 ? count : result.attempts - 1}.`;
  const [type, response] = interactionResponse(dialect, result);
  const [timeElement, time] = dialect.stamp(date);
  return [
    [`${prefix}id`, `${key.replaceAll(',', '-')}-attempt-${result.attempts}`],
    [`${prefix}type`, type],
    [`${prefix}${dialect.response}`, response],
    [`${prefix}result`, result.correct ? 'correct' : dialect.wrong],
    [`${prefix}latency`, dialect.duration(latency)],
    [`${prefix}${timeElement}`, time],
  ];
}

/**
 * The interaction type and response of an answer: a choice (which one made this curve: the index
 * picked), one number (numeric), or several (fill-in, numbers separated as the version says;
 * past 2004's ten items or a number that is not a plain decimal, performance or other).
 */
function interactionResponse(dialect: Dialect, result: ExerciseResult): readonly [type: string, response: string] {
  if (result.exercise === 'which-curve') return ['choice', String(result.answer[0] ?? '')];
  const numbers = result.answer.map(decimalText);
  const plain = numbers.every((text) => PLAIN_DECIMAL.test(text));
  if (numbers.length === 1 && plain) return ['numeric', numbers[0] ?? ''];
  const response = numbers.join(dialect.separator).slice(0, RESPONSE_LIMIT);
  return numbers.length <= MAX_FILL_IN_ITEMS ? ['fill-in', response] : [dialect.longType, response];
}

/** A number both versions' numeric responses take (CMIDecimal: at most 10 digits before the point, 18 after). */
const PLAIN_DECIMAL = /^-?\d{1,10}(?:\.\d{1,18})?$/;
/** The most items of a 2004 fill-in response. */
const MAX_FILL_IN_ITEMS = 10;

/** `value` written without an exponent where it has at most 18 decimals (1e-7 is "0.0000001"), else as JavaScript writes it. */
function decimalText(value: number): string {
  const text = String(value);
  if (!/e/i.test(text)) return text;
  const fixed = value.toFixed(18).replace(/\.?0+$/, '');
  return Math.abs(value) < 1e10 && Number(fixed) !== 0 ? fixed : text;
}

/**
 * cmi.suspend_data for `kept`: one line per exercise, its key and its kept progress; the oldest
 * answers of the longest line dropped until it fits `limit` (the attempts and rightness stay).
 */
function suspendText(kept: ReadonlyMap<string, KeptProgress>, limit: number): string {
  const entries = [...kept].map(([key, progress]) => ({ key, progress }));
  const lineOf = ({ key, progress }: { key: string; progress: KeptProgress }): string =>
    `${key}${SUSPEND_SEPARATOR}${formatKeptProgress(progress)}`;
  let text = entries.map(lineOf).join(SUSPEND_LINE);
  while (text.length > limit) {
    const longest = entries.reduce<(typeof entries)[number] | undefined>(
      (found, entry) =>
        entry.progress.answers.length > 0 && (found === undefined || lineOf(entry).length > lineOf(found).length) ? entry : found,
      undefined,
    );
    if (longest === undefined) break;
    longest.progress = { ...longest.progress, answers: longest.progress.answers.slice(1) };
    text = entries.map(lineOf).join(SUSPEND_LINE);
  }
  return text;
}

/** The keys and progress cmi.suspend_data holds (none: empty, another package's, damaged lines left out). */
function readSuspendData(text: string): [string, KeptProgress][] {
  return text.split(SUSPEND_LINE).flatMap((line): [string, KeptProgress][] => {
    const at = line.indexOf(SUSPEND_SEPARATOR);
    if (at < 0) return [];
    const progress = readKeptProgress(line.slice(at + 1));
    return progress === null ? [] : [[line.slice(0, at), progress]];
  });
}

/** The setting of the exercise `setting` for the learner `learnerId`: its per-student variant where `perStudent`. */
export function learnersSetting(setting: ExerciseSetting, learnerId: string, perStudent: boolean): ExerciseSetting {
  return perStudent ? { ...setting, seed: perStudentSeed(setting.seed, learnerId) } : setting;
}
