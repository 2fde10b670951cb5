/**
 * The SCORM packages of `npm run build:scorm` in a SCORM runtime, for SCORM 1.2 and 2004 4th
 * edition: scorm-again's Scorm12API or Scorm2004API stands in for the LMS as `window.API` or
 * `window.API_1484_11` of a host page that opens the package's launch page in an iframe, as an LMS
 * does. The host is an LMS that keeps its data between launches: after each commit it stores the
 * runtime's CMI data in its local storage, and a launch (a reload of the host) loads it back, with
 * cmi.entry "resume" after a suspended session. What the runtime records is read back from the host.
 *
 * The student answers as in any page: a number typed into the exercise's field and Check; the
 * right answer is the core's (core.exerciseAnswer, in Node), a wrong one is off by 1.
 */

import { execFile } from 'node:child_process';
import { mkdir, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { promisify } from 'node:util';
import { unzipSync } from 'fflate';
import type { Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { StaticServer } from '../../scripts/lib/static-server.mjs';
import { perStudentSeed, type ScormVersion } from '../../web/src/app/scorm';
import { type ExerciseSpec, loadSplineCore } from '../../web/src/core';
import { english } from '../../web/src/messages';
import { decodeHash } from '../../web/src/state/url';
import { ARTIFACTS_DIR, curvePixelCount, REPO_ROOT, startStaticServer, withPage } from './harness';

const run = promisify(execFile);
/** Four package builds on 2 shared cores. */
const BUILD_TIMEOUT_MS = 300_000;
const STATE_HASH = '#points=0,0;1,2;3,1;4,3;6,2&method=natural&end=not-a-knot';
/** The packages' exercise: a coefficient of the curve the core draws for seed 7, three attempts. */
const EXERCISE: ExerciseSpec = { kind: 'coefficient', seed: 7 };
const ATTEMPTS = 3;
const VIEWPORT = { width: 1280, height: 900 };
const PROMPT = '[data-testid="exercise-prompt"]';
const CHECK = '[data-testid="exercise-check"]';
const CANVAS = '[data-testid="spline-canvas"]';
/** Half the host page's 860-pixel frame: the canvas, not a strip. */
const MIN_CANVAS_HEIGHT = 430;
/** The number of "curve blue" pixels a drawn curve covers at least. */
const MIN_CURVE_PIXELS = 300;

/** Each version's runtime script, API name, and the data model's names the tests read. */
const RUNTIMES = {
  '1.2': { script: 'scorm12.min.js', constructor: 'Scorm12API', api: 'API', wrong: 'wrong', response: 'student_response' },
  '2004': { script: 'scorm2004.min.js', constructor: 'Scorm2004API', api: 'API_1484_11', wrong: 'incorrect', response: 'learner_response' },
} as const;

/**
 * The LMS for the package in `folder`: scorm-again's runtime of `version` as the window's API,
 * loaded from and stored to local storage (one record per package and learner: ?learner=), a log
 * of the calls and values it is told, and the package in a frame.
 */
function hostPage(version: ScormVersion, folder: string): string {
  const runtime = RUNTIMES[version];
  const names =
    version === '1.2'
      ? {
          calls: ['LMSInitialize', 'LMSCommit', 'LMSFinish'],
          set: 'LMSSetValue',
          entry: 'core.entry',
          exit: 'core.exit',
          learner: 'core.student_id',
        }
      : { calls: ['Initialize', 'Commit', 'Terminate'], set: 'SetValue', entry: 'entry', exit: 'exit', learner: 'learner_id' };
  return `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><title>A course in an LMS</title><script src="${runtime.script}"></script></head>
<body>
  <script>
    const learner = new URLSearchParams(location.search).get('learner') ?? 'student-1';
    const recordKey = 'lms:${folder}:' + learner;
    const saved = JSON.parse(localStorage.getItem(recordKey) ?? 'null');
    const api = new ${runtime.constructor}({ autocommit: false, logLevel: 5 });
    const path = (object, name) => name.split('.').reduce((part, key) => part?.[key], object);
    const set = (name, value) => {
      const keys = name.split('.');
      const last = keys.pop();
      keys.reduce((object, key) => object[key], api.cmi)[last] = value;
    };
    if (saved !== null) api.loadFromJSON(saved);
    set('${names.learner}', learner);
    set('${names.entry}', saved === null ? 'ab-initio' : path(saved, '${names.exit}') === 'suspend' ? 'resume' : '');
    window.${runtime.api} = api;
    window.launches = Number(sessionStorage.getItem('launches') ?? 0) + 1;
    sessionStorage.setItem('launches', String(window.launches));
    window.lmsLog = [];
    const keep = () => localStorage.setItem(recordKey, JSON.stringify(api.renderCMIToJSONObject().cmi));
    for (const call of ${JSON.stringify(names.calls)}) api.on(call, () => { lmsLog.push(call); if (call !== '${names.calls[0]}') keep(); });
    api.on('${names.set}.cmi.*', (element, value) => lmsLog.push(element + ' = ' + value));
  </script>
  <iframe id="sco" src="${folder}/launch.html" title="Spline Lab" style="width: 100%; height: 860px; border: 0"></iframe>
</body>
</html>`;
}

let siteDir: string;
let site: StaticServer;

/** Builds a package with `args` and unzips it into siteDir/`folder`/, with its host page `folder`.html. */
async function installPackage(version: ScormVersion, args: string[], folder: string): Promise<void> {
  const zip = join(siteDir, `${folder}.zip`);
  await run(process.execPath, [join(REPO_ROOT, 'scripts', 'build-scorm.mjs'), ...args, '--scorm', version, '--out', zip]);
  for (const [name, data] of Object.entries(unzipSync(new Uint8Array(await readFile(zip))))) {
    const path = join(siteDir, folder, name);
    await mkdir(dirname(path), { recursive: true });
    await writeFile(path, data);
  }
  await writeFile(join(siteDir, `${folder}.html`), hostPage(version, folder));
}

/** The assignment package's items (two attempts each, the second weighing 2) and its mastery score. */
const ASSIGNMENT_ITEMS: readonly ExerciseSpec[] = [
  { kind: 'coefficient', seed: 7 },
  { kind: 'slope', seed: 12 },
  { kind: 'system-row', seed: 7 },
];
const ASSIGNMENT_ARGS = [
  '--assignment',
  'coefficient,7,2;slope,12,2;system-row,7,2;weights:1,2,1',
  '--mastery',
  '50',
  '--title',
  'Assignment: three items',
];

const EXERCISE_ARGS = ['--exercise', `${EXERCISE.kind},${EXERCISE.seed},${ATTEMPTS}`, '--title', 'Exercise: a coefficient'];

beforeAll(async () => {
  await mkdir(ARTIFACTS_DIR, { recursive: true });
  siteDir = await mkdtemp(join(tmpdir(), 'spline-lab-lms-'));
  await installPackage('1.2', EXERCISE_ARGS, 'exercise-1.2');
  await installPackage('2004', [...EXERCISE_ARGS, '--per-student'], 'exercise-2004');
  await installPackage('1.2', ['--state', STATE_HASH, '--title', 'Explore: not-a-knot'], 'state-1.2');
  await installPackage('2004', ASSIGNMENT_ARGS, 'assignment-2004');
  for (const runtime of Object.values(RUNTIMES)) {
    await writeFile(join(siteDir, runtime.script), await readFile(join(REPO_ROOT, 'node_modules', 'scorm-again', 'dist', runtime.script)));
  }
  site = await startStaticServer({ root: siteDir });
}, BUILD_TIMEOUT_MS);

afterAll(async () => {
  await site?.close();
  if (siteDir !== undefined) await rm(siteDir, { recursive: true, force: true });
});

/**
 * The package's frame, once the lab shows `ready` (the exercise's prompt, or the canvas), and its
 * canvas takes most of the frame's height (the launch page gives the lab its container).
 */
async function mountedSco(page: Page, ready = PROMPT): Promise<Frame> {
  const frame = page.frame({ url: /\/launch\.html$/ });
  if (frame === null) throw new Error('the host page has no package frame');
  await frame.locator(ready).waitFor();
  const canvas = await frame.locator(CANVAS).boundingBox();
  expect(canvas?.height ?? 0, "the canvas's height in the package's frame").toBeGreaterThan(MIN_CANVAS_HEIGHT);
  return frame;
}

/** What the runtime holds (its CMI data as it would commit it): its log, the standing, the score, suspend data, exit, the interactions, and whether it ended. */
function recorded(page: Page, version: ScormVersion) {
  return page.evaluate((version) => {
    type Api = { renderCMIToJSONObject(): { cmi: Record<string, unknown> }; isTerminated(): boolean };
    const host = window as unknown as { lmsLog: string[]; API?: Api; API_1484_11?: Api };
    const api = version === '1.2' ? host.API : host.API_1484_11;
    if (api === undefined) throw new Error('no API');
    const cmi = api.renderCMIToJSONObject().cmi as Record<string, unknown> & { interactions: Record<string, Record<string, string>> };
    const core = (version === '1.2' ? cmi.core : cmi) as Record<string, string> & { score: Record<string, string> };
    const interactions = Object.values(cmi.interactions ?? {}).map((row) => ({
      id: row.id,
      type: row.type,
      response: row.student_response ?? row.learner_response,
      result: row.result,
      latency: row.latency,
    }));
    return {
      log: host.lmsLog,
      status: version === '1.2' ? core.lesson_status : `${core.completion_status}/${core.success_status}`,
      score: { raw: core.score.raw, min: core.score.min, max: core.score.max, scaled: core.score.scaled },
      suspendData: cmi.suspend_data as string,
      exit: core.exit,
      sessionTime: core.session_time,
      interactions,
      terminated: api.isTerminated(),
    };
  }, version);
}

/** Types an answer to the package's exercise of `seed` (the core's right one, or one off by 1) and checks it. */
async function answer(frame: Frame, correct: boolean, seed = EXERCISE.seed): Promise<void> {
  const core = await loadSplineCore();
  const [right = 0] = core.exerciseAnswer({ ...EXERCISE, seed });
  await frame.locator('[data-testid="exercise-answer"]').fill(String(correct ? right : right + 1));
  await frame.locator(CHECK).click();
  await frame.locator(`[data-testid="exercise-feedback"][data-correct="${correct}"]`).waitFor();
}

/** The standing after launch, after a pass and after a fail, in each version's words. */
const STATUS = {
  '1.2': { open: 'incomplete', passed: 'passed', failed: 'failed' },
  '2004': { open: 'incomplete/unknown', passed: 'completed/passed', failed: 'completed/failed' },
} as const;
/** The learner's seed of each package: 1.2's is the package's, 2004's is per student. */
const LEARNER = 'student-1';
const SEEDS = { '1.2': EXERCISE.seed, '2004': perStudentSeed(EXERCISE.seed, LEARNER) } as const;

describe.each(['1.2', '2004'] as const)('SCORM %s in scorm-again, an LMS that keeps its data', (version) => {
  const hostUrl = (): string => `${site.url}exercise-${version}.html?learner=${LEARNER}`;

  test('a result dispatched by the page records nothing; the attempt of the lab does', async () => {
    await withPage({ url: hostUrl(), viewport: VIEWPORT }, async ({ page }) => {
      const frame = await mountedSco(page);
      expect(await recorded(page, version)).toMatchObject({
        status: STATUS[version].open,
        exit: 'suspend',
        interactions: [],
        suspendData: '',
      });
      const before = (await recorded(page, version)).log;
      await frame.evaluate(() => {
        const detail = { exercise: 'coefficient', seed: 7, correct: true, attempts: 1, answer: [0], diagnosis: null };
        document.dispatchEvent(new CustomEvent('spline-lab:result', { detail }));
        document
          .getElementById('spline-lab')
          ?.dispatchEvent(new CustomEvent('spline-lab:result', { detail, bubbles: true, composed: true }));
      });
      expect((await recorded(page, version)).log).toEqual(before);

      await answer(frame, false, SEEDS[version]);
      const wrong = await recorded(page, version);
      expect(wrong).toMatchObject({ status: STATUS[version].open, exit: 'suspend', terminated: false });
      expect(wrong.interactions).toHaveLength(1);
      expect(wrong.log.at(-1)).toBe(version === '1.2' ? 'LMSCommit' : 'Commit');
    });
  });

  test('a failed attempt, a relaunch: the attempt is still spent, and the interactions of both sessions are kept', async () => {
    await withPage({ url: hostUrl(), viewport: VIEWPORT }, async ({ page }) => {
      let frame = await mountedSco(page);
      await answer(frame, false, SEEDS[version]);
      const first = await recorded(page, version);
      expect(first.suspendData).toMatch(/^coefficient,\d+\|/);
      const [interaction] = first.interactions;
      expect(interaction).toMatchObject({ type: 'numeric', result: RUNTIMES[version].wrong });
      expect(interaction?.id).toBe(`coefficient-${SEEDS[version]}-attempt-1`);
      const [right = 0] = (await loadSplineCore()).exerciseAnswer({ ...EXERCISE, seed: SEEDS[version] });
      expect(Number(interaction?.response)).toBe(right + 1);
      expect(interaction?.latency).toMatch(version === '1.2' ? /^\d{2,}:\d{2}:\d{2}\.\d{2}$/ : /^PT\d+H\d+M\d+\.\d{2}S$/);

      await page.reload();
      frame = await mountedSco(page);
      expect(await page.evaluate(() => (window as unknown as { launches: number }).launches)).toBe(2);
      const attempts = frame.locator('[data-testid="exercise-attempts"]');
      expect(await attempts.textContent()).toBe(english('exercise.attempt', { used: 1, allowed: ATTEMPTS }));
      await answer(frame, false, SEEDS[version]);
      await answer(frame, false, SEEDS[version]);
      const spent = await recorded(page, version);
      expect(spent).toMatchObject({ status: STATUS[version].failed, score: { raw: '0' }, exit: version === '1.2' ? '' : 'normal' });
      expect(spent.interactions.map((row) => row.id)).toEqual([1, 2, 3].map((n) => `coefficient-${SEEDS[version]}-attempt-${n}`));
      expect(await frame.locator(CHECK).isDisabled()).toBe(true);
    });
  });

  test('passed, relaunched: still passed (never set back to incomplete), Check disabled, the session time written', async () => {
    await withPage({ url: hostUrl(), viewport: VIEWPORT }, async ({ page }) => {
      let frame = await mountedSco(page);
      await answer(frame, false, SEEDS[version]);
      await answer(frame, true, SEEDS[version]);
      const passed = await recorded(page, version);
      expect(passed).toMatchObject({ status: STATUS[version].passed, score: { raw: '100', min: '0', max: '100' } });
      if (version === '2004') expect(passed.score.scaled).toBe('1');
      expect(passed.interactions.map((row) => row.result)).toEqual([RUNTIMES[version].wrong, 'correct']);
      await page.screenshot({ path: join(ARTIFACTS_DIR, `scorm-${version}-passed.png`) });

      await page.reload();
      frame = await mountedSco(page);
      const relaunched = await recorded(page, version);
      expect(relaunched.status).toBe(STATUS[version].passed);
      expect(relaunched.log.filter((line) => /status/.test(line))).toEqual([]);
      expect(relaunched.sessionTime).toMatch(version === '1.2' ? /^\d{2,}:\d{2}:\d{2}(\.\d{1,2})?$/ : /^PT/);
      expect(await frame.locator(CHECK).isDisabled()).toBe(true);
      await frame.goto('about:blank');
      expect(await recorded(page, version)).toMatchObject({ terminated: true, status: STATUS[version].passed });
    });
  });
});

describe('per student, and the other pages', () => {
  test('a per-student package gives each learner their own seed, the same at every launch', async () => {
    const seedsSeen: number[] = [];
    for (const learner of ['alice', 'bob']) {
      await withPage({ url: `${site.url}exercise-2004.html?learner=${learner}`, viewport: VIEWPORT }, async ({ page }) => {
        const frame = await mountedSco(page);
        const seed = perStudentSeed(EXERCISE.seed, learner);
        await answer(frame, true, seed);
        const [interaction] = (await recorded(page, '2004')).interactions;
        expect(interaction).toMatchObject({ id: `coefficient-${seed}-attempt-1`, result: 'correct' });
        seedsSeen.push(seed);
      });
    }
    expect(new Set(seedsSeen).size).toBe(2);
  });

  test('launched in a new window (as some LMSs do), the bridge finds the API through the opener', async () => {
    await withPage({ url: `${site.url}state-1.2.html`, viewport: VIEWPORT }, async ({ page, context }) => {
      await mountedSco(page, CANVAS);
      const initialized = (): Promise<boolean> =>
        page.evaluate(() => (window as unknown as { API: { isInitialized(): boolean } }).API.isInitialized());
      await page.evaluate(() => (window as unknown as { API: { reset(): void } }).API.reset());
      expect(await initialized()).toBe(false);
      const [popup] = await Promise.all([context.waitForEvent('page'), page.evaluate(() => window.open('exercise-1.2/launch.html'))]);
      await popup.locator(PROMPT).waitFor();
      expect(await initialized()).toBe(true);
    });
  });

  test("a state: completed on launch, the link's points shown, the session finished when the student leaves", async () => {
    await withPage({ url: `${site.url}state-1.2.html`, viewport: VIEWPORT }, async ({ page }) => {
      const frame = await mountedSco(page, CANVAS);
      await expect.poll(() => curvePixelCount(frame.locator(CANVAS))).toBeGreaterThan(MIN_CURVE_PIXELS);
      expect(await recorded(page, '1.2')).toMatchObject({ status: 'completed', terminated: false });
      const shown = await frame.evaluate(() =>
        [...document.querySelectorAll('[data-slot="points"] tr[data-row]')].map((row) =>
          [...row.querySelectorAll('input')]
            .filter((input) => !input.hidden)
            .slice(0, 2)
            .map((input) => Number(input.value)),
        ),
      );
      const linked = decodeHash(STATE_HASH);
      if (!linked.ok) throw new Error(linked.message);
      expect(shown).toEqual(linked.state.curve.points);
      await frame.goto('about:blank');
      expect(await recorded(page, '1.2')).toMatchObject({ status: 'completed', terminated: true });
      expect((await recorded(page, '1.2')).log.at(-1)).toBe('LMSFinish');
    });
  });
});

describe('an assignment for SCORM 2004 in scorm-again', () => {
  /** Answers the item shown (`index` of ASSIGNMENT_ITEMS) right or off by 1 in every number. */
  async function answerItem(frame: Frame, index: number, correct: boolean): Promise<void> {
    const core = await loadSplineCore();
    const spec = ASSIGNMENT_ITEMS[index];
    if (spec === undefined) throw new Error(`no item ${index}`);
    const numbers = core.exerciseAnswer(spec);
    const fields = frame.locator('[data-testid="exercise-answer"]');
    for (const [i, value] of numbers.entries()) await fields.nth(i).fill(String(correct ? value : value + 1));
    const attemptsBefore = await frame.locator('[data-testid="exercise-attempts"]').textContent();
    await frame.locator(CHECK).click();
    await frame.waitForFunction(
      (before) => document.querySelector('[data-testid="exercise-attempts"]')?.textContent !== before,
      attemptsBefore,
    );
  }

  /** The progress line's counts. */
  async function progressOf(frame: Frame): Promise<string[]> {
    const line = frame.locator('[data-testid="assignment-progress"]');
    return Promise.all(['data-done', 'data-correct', 'data-total'].map(async (name) => (await line.getAttribute(name)) ?? ''));
  }

  test('one item right, one out of attempts, one right: the weighted score, passed at the mastery score, resumed after a relaunch', async () => {
    await withPage({ url: `${site.url}assignment-2004.html?learner=${LEARNER}`, viewport: VIEWPORT }, async ({ page }) => {
      let frame = await mountedSco(page);
      await answerItem(frame, 0, true);
      const first = await recorded(page, '2004');
      expect(first).toMatchObject({ status: 'incomplete/unknown', score: { raw: '25', scaled: '0.25' }, exit: 'suspend' });
      await frame.locator('[data-testid="assignment-next"]').click();
      await answerItem(frame, 1, false);
      await answerItem(frame, 1, false);
      await frame.locator('[data-testid="assignment-next"]').click();
      await answerItem(frame, 2, true);
      const done = await recorded(page, '2004');
      // (1·1 + 2·0 + 1·1) / (1 + 2 + 1) = 0.5: the mastery score of 50 is reached.
      expect(done).toMatchObject({ status: 'completed/passed', score: { raw: '50', min: '0', max: '100', scaled: '0.5' }, exit: 'normal' });
      expect(done.interactions.map((row) => row.result)).toEqual(['correct', 'incorrect', 'incorrect', 'correct']);
      expect(done.suspendData.split('\n')).toHaveLength(3);
      expect(await progressOf(frame)).toEqual(['3', '2', '3']);

      await page.reload();
      frame = await mountedSco(page);
      expect(await progressOf(frame)).toEqual(['3', '2', '3']);
      const relaunched = await recorded(page, '2004');
      expect(relaunched.status).toBe('completed/passed');
      expect(relaunched.log.filter((line) => /status|score/.test(line))).toEqual([]);
      expect(await frame.locator(CHECK).isDisabled()).toBe(true);
    });
  });

  test('a relaunch part way goes on at the item not done, its spent attempt still spent', async () => {
    await withPage({ url: `${site.url}assignment-2004.html?learner=student-2`, viewport: VIEWPORT }, async ({ page }) => {
      let frame = await mountedSco(page);
      await answerItem(frame, 0, true);
      await frame.locator('[data-testid="assignment-next"]').click();
      await answerItem(frame, 1, false);
      await page.reload();
      frame = await mountedSco(page);
      expect(await progressOf(frame)).toEqual(['1', '1', '3']);
      expect(await frame.locator('[data-testid="exercise-attempts"]').textContent()).toBe(
        english('exercise.attempt', { used: 1, allowed: 2 }),
      );
      await answerItem(frame, 1, true);
      expect(await recorded(page, '2004')).toMatchObject({ status: 'incomplete/passed', score: { raw: '75' }, exit: 'suspend' });
    });
  });
});
