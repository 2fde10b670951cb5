/**
 * The SCORM launch page's script (scorm.js in the package `npm run build:scorm` writes): reads what
 * the page shows (its LaunchData, scorm-package.ts), opens the session with the LMS (scorm.ts),
 * and mounts the lab into #spline-lab with that session as the keeper of the exercise's progress:
 * the bridge records the attempts of this lab only, resumed where the LMS kept them. For a
 * per-student package the exercise's seed is the learner's variant. An assignment's package
 * reports its weighted score after each attempt (the session's recordScore, with the package's
 * mastery score); a per-student assignment's student is the learner. Outside an LMS the lab keeps
 * its progress in local storage, as any page does. No hook to the lab is left on the page.
 */
import { loadSplineCore } from '../core';
import { setStudent } from '../state/assignment';
import { setExercise } from '../state/exercise';
import { DEFAULT_STATE } from '../state/state';
import { type DecodeResult, decodeSettings } from '../state/url';
import { showNotice } from '../ui/notice';
import { loadWords, missingLanguageText, pageLanguage, setDocumentLanguage } from './language';
import { mountSplineLab } from './mount';
import { connectScorm, findScormApi, learnersSetting, type ScormSession } from './scorm';
import { LAUNCH_DATA_ID, type LaunchData, readAssignment, readExercise, readLaunchData } from './scorm-package';
import { adoptStyles } from './styles';
import { APP_VIEWS } from './views';

const root = document.getElementById('spline-lab');
if (root === null) throw new Error('the launch page has no #spline-lab element');
void launch(root);

async function launch(root: HTMLElement): Promise<void> {
  const { t, missing } = await loadWords(pageLanguage(location));
  const language = t.language;
  setDocumentLanguage(language);
  const data = readLaunchData(document.getElementById(LAUNCH_DATA_ID)?.textContent);
  if (data === null) throw new Error(`the launch page's #${LAUNCH_DATA_ID} cannot be read`);
  const calls = findScormApi(data.version);
  const page = data.assignment !== null ? 'assignment' : data.exercise !== null ? 'exercise' : 'explore';
  const session = calls === null ? null : connectScorm(calls, data.version, page);
  if (session !== null) window.addEventListener('pagehide', () => session.finish());

  const shown = contentState(data, session);
  const core = await loadSplineCore();
  const state = shown.ok ? shown.state : DEFAULT_STATE;
  // An exercise is shown in the first frame (any other curve does not wait for the exercises' module).
  if (state.exercise !== null) await core.loadSecondModule().catch(() => undefined);
  adoptStyles(document);
  const base = new URL('./', location.href).href;
  mountSplineLab(root, {
    core,
    state,
    views: APP_VIEWS,
    addresses: { page: base, appDirectory: base },
    language,
    // Outside an LMS (no session), local storage.
    ...(session === null ? {} : { progress: session }),
    onAssignment: (result) => session?.recordScore(result, data.mastery ?? 100),
  });
  if (missing !== null) showNotice(t, root, missingLanguageText(t, missing));
  if (!shown.ok) showNotice(t, root, t('element.attributesRejected', { reason: shown.reason }));
}

/** The state the page shows: its exercise (the learner's variant where the package is per student) or its settings. */
function contentState(data: LaunchData, session: ScormSession | null): DecodeResult {
  if (data.assignment !== null) {
    const read = readAssignment(data.assignment);
    // A per-student assignment's student is the learner (outside an LMS the student types a name).
    const learner = session?.launch.learnerId ?? '';
    return read.ok && learner !== '' ? { ok: true, state: setStudent(read.state, learner) } : read;
  }
  if (data.exercise === null) return decodeSettings(data.settings, DEFAULT_STATE);
  const read = readExercise(data.exercise);
  if (!read.ok || read.state.exercise === null) return read;
  const setting = learnersSetting(read.state.exercise, session?.launch.learnerId ?? '', data.perStudent);
  return { ok: true, state: setExercise(read.state, setting) };
}
