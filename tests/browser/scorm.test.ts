/**
 * The SCORM package of `npm run build:scorm` in a SCORM 1.2 runtime: scorm-again's Scorm12API
 * stands in for the LMS as `window.API` of a host page that opens the package's launch page in
 * an iframe, as an LMS does. What the runtime records (its CMI data model, its LMSInitialize,
 * LMSCommit and LMSFinish) is read back from the host page.
 *
 * The student answers the package's exercise as in any page: a number typed into the exercise's
 * field and Check; the right answer is the core's (core.exerciseAnswer), a wrong one is off by 1.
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
import { loadSplineCore } from '../../web/src/core';
import { decodeHash } from '../../web/src/state/url';
import { ARTIFACTS_DIR, REPO_ROOT, startStaticServer, withPage } from './harness';

const run = promisify(execFile);
/** Two package builds on 2 shared cores. */
const BUILD_TIMEOUT_MS = 180_000;
const STATE_HASH = '#points=0,0;1,2;3,1;4,3;6,2&method=natural&end=not-a-knot';

/** The LMS: scorm-again's SCORM 1.2 runtime as window.API, a log of what it is told, the package in a frame. */
function hostPage(scoPath: string): string {
  return `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><title>A course in an LMS</title><script src="scorm12.min.js"></script></head>
<body>
  <script>
    window.API = new Scorm12API({ autocommit: false });
    window.lmsLog = [];
    for (const call of ['LMSInitialize', 'LMSCommit', 'LMSFinish']) API.on(call, () => lmsLog.push(call));
    API.on('LMSSetValue.cmi.*', (element, value) => lmsLog.push(element + ' = ' + value));
  </script>
  <iframe id="sco" src="${scoPath}" title="Spline Lab" style="width: 100%; height: 860px; border: 0"></iframe>
</body>
</html>`;
}

let siteDir: string;
let site: StaticServer;

/** Builds a package with `args` and unzips it into siteDir/`folder`/. */
async function installPackage(args: string[], folder: string): Promise<void> {
  const zip = join(siteDir, `${folder}.zip`);
  await run(process.execPath, [join(REPO_ROOT, 'scripts', 'build-scorm.mjs'), ...args, '--out', zip]);
  for (const [name, data] of Object.entries(unzipSync(new Uint8Array(await readFile(zip))))) {
    const path = join(siteDir, folder, name);
    await mkdir(dirname(path), { recursive: true });
    await writeFile(path, data);
  }
}

beforeAll(async () => {
  await mkdir(ARTIFACTS_DIR, { recursive: true });
  siteDir = await mkdtemp(join(tmpdir(), 'spline-lab-lms-'));
  await installPackage(['--exercise', `${EXERCISE.kind},${EXERCISE.seed},3`, '--title', 'Exercise: a coefficient'], 'exercise');
  await installPackage(['--state', STATE_HASH, '--title', 'Explore: not-a-knot'], 'state');
  await writeFile(
    join(siteDir, 'scorm12.min.js'),
    await readFile(join(REPO_ROOT, 'node_modules', 'scorm-again', 'dist', 'scorm12.min.js')),
  );
  await writeFile(join(siteDir, 'exercise.html'), hostPage('exercise/launch.html'));
  await writeFile(join(siteDir, 'state.html'), hostPage('state/launch.html'));
  site = await startStaticServer({ root: siteDir });
}, BUILD_TIMEOUT_MS);

afterAll(async () => {
  await site?.close();
  if (siteDir !== undefined) await rm(siteDir, { recursive: true, force: true });
});

/** The package's frame, once its element has mounted. */
async function mountedSco(page: Page): Promise<Frame> {
  const frame = page.frame({ url: /\/launch\.html$/ });
  if (frame === null) throw new Error('the host page has no package frame');
  // Through the DOM: an exercise's element has no `lab` hook in the built package (it holds the answer).
  await frame.waitForFunction(
    () => document.querySelector('spline-lab')?.shadowRoot?.querySelector('[data-testid="spline-canvas"]') != null,
  );
  return frame;
}

/** The runtime's record: its log, the CMI values the bridge sets, and whether the session ended. */
function recorded(page: Page) {
  return page.evaluate(() => {
    type Cmi = { core: { lesson_status: string; score: { raw: string; min: string; max: string } } };
    const api = (window as unknown as { API: { cmi: Cmi; isTerminated(): boolean } }).API;
    const { core } = api.cmi;
    return {
      log: (window as unknown as { lmsLog: string[] }).lmsLog,
      status: core.lesson_status,
      score: { raw: core.score.raw, min: core.score.min, max: core.score.max },
      terminated: api.isTerminated(),
    };
  });
}

/** The package's exercise: a coefficient of the curve the core draws for seed 7. */
const EXERCISE = { kind: 'coefficient', seed: 7 } as const;

/** Types an answer to the package's exercise (the core's right one, or one off by 1) and checks it. */
async function answer(frame: Frame, correct: boolean): Promise<void> {
  const core = await loadSplineCore();
  const [right] = core.exerciseAnswer(EXERCISE);
  await frame
    .locator('[data-testid="exercise-answer"]')
    .first()
    .fill(String(correct ? right : (right ?? 0) + 1));
  await frame.locator('[data-testid="exercise-check"]').click();
  await frame.locator(`[data-testid="exercise-feedback"][data-correct="${correct}"]`).waitFor();
}

describe('the SCORM package in scorm-again, standing in for the LMS', () => {
  test('an exercise: initialized as incomplete; a wrong answer fails with 0 of 100; a right one passes with 100 and finishes', async () => {
    await withPage({ url: `${site.url}exercise.html`, viewport: { width: 1280, height: 900 } }, async ({ page }) => {
      const frame = await mountedSco(page);
      expect(await recorded(page)).toMatchObject({
        log: ['LMSInitialize', 'cmi.core.lesson_status = incomplete', 'LMSCommit'],
        status: 'incomplete',
        terminated: false,
      });
      expect(await frame.title()).toBe('Exercise: a coefficient');

      await answer(frame, false);
      const wrong = await recorded(page);
      expect(wrong).toMatchObject({ status: 'failed', score: { raw: '0', min: '0', max: '100' }, terminated: false });
      expect(wrong.log.slice(3)).toEqual([
        'cmi.core.score.min = 0',
        'cmi.core.score.max = 100',
        'cmi.core.score.raw = 0',
        'cmi.core.lesson_status = failed',
        'LMSCommit',
      ]);

      await answer(frame, true);
      const right = await recorded(page);
      expect(right).toMatchObject({ status: 'passed', score: { raw: '100', min: '0', max: '100' }, terminated: true });
      expect(right.log.slice(-3)).toEqual(['cmi.core.lesson_status = passed', 'LMSCommit', 'LMSFinish']);
      await page.screenshot({ path: join(ARTIFACTS_DIR, 'scorm-exercise.png') });
    });
  });

  test('launched in a new window (as some LMSs do), the bridge finds the API through the opener', async () => {
    await withPage({ url: `${site.url}state.html`, viewport: { width: 1280, height: 900 } }, async ({ page, context }) => {
      await mountedSco(page);
      await page.evaluate(() => (window as unknown as { API: { reset(): void } }).API.reset());
      const [popup] = await Promise.all([context.waitForEvent('page'), page.evaluate(() => window.open('exercise/launch.html'))]);
      await popup.waitForFunction(
        () => document.querySelector('spline-lab')?.shadowRoot?.querySelector('[data-testid="spline-canvas"]') != null,
      );
      expect(await recorded(page)).toMatchObject({ status: 'incomplete', terminated: false });
    });
  });

  test("a state: completed on launch, the link's state shown, the session finished when the student leaves", async () => {
    await withPage({ url: `${site.url}state.html`, viewport: { width: 1280, height: 900 } }, async ({ page }) => {
      const frame = await mountedSco(page);
      expect(await recorded(page)).toMatchObject({ status: 'completed', terminated: false });
      const shown = await frame.evaluate(() => document.querySelector('spline-lab')?.lab?.store.state);
      const linked = decodeHash(STATE_HASH);
      if (!linked.ok) throw new Error(linked.message);
      expect(shown).toEqual(linked.state);
      await frame.goto('about:blank');
      expect(await recorded(page)).toMatchObject({ status: 'completed', terminated: true });
      expect((await recorded(page)).log.at(-1)).toBe('LMSFinish');
    });
  });
});
