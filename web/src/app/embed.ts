/**
 * embed.html: the app for an iframe in a course page (an LMS page that allows only iframes).
 *
 *   <iframe src="https://example.org/spline-lab/embed.html?locked#v=1&points=0,0;1,2;3,1"></iframe>
 *
 * The state comes from the hash (the settings of a link, url.ts), `?welcome=false` hides the help line, `?locked` fixes the controls
 * for an exercise. The page posts its content height to the host page as
 * `{ type: 'spline-lab:height', height }` whenever it changes, to one origin only: the one in
 * `?parent=https://host.example`, else the origin of document.referrer; with neither it posts
 * nothing. A host may ask again with `{ type: 'spline-lab:request-height' }`, which is answered
 * only from that origin and from the parent window. An exercise (`#exercise=kind,seed,attempts`)
 * posts each graded attempt to the same origin as `{ type: 'spline-lab:result', exercise, seed,
 * correct, attempts, answer, diagnosis }` (the fields of the element's `spline-lab:result` event),
 * read from the lab's own store, never from events in the page, which any script could dispatch.
 * An assignment (`#assignment=…`) posts, after each of those, `{ type: 'spline-lab:assignment',
 * items, done, correct, total, score, current }` (the element's `spline-lab:assignment` event).
 * The embed never writes its own hash or history
 * (that would add entries to the host page's Back button) nor local storage, but for the
 * exercise's progress (state/progress.ts: a reload gives no attempt back).
 */

import { loadSplineCore } from '../core';
import { type ExerciseResult, exerciseResult } from '../state/exercise';
import { DEFAULT_STATE } from '../state/state';
import { decodeHash } from '../state/url';
import { linkRejectedMessage, linkUnreadMessage, showNotice } from '../ui/notice';
import {
  ASSIGNMENT_EVENT_TYPE,
  HEIGHT_MESSAGE_TYPE,
  isLockedQuery,
  RESULT_EVENT_TYPE,
  WELCOME_PARAMETER,
  welcomeAllowed,
} from '../ui/share-links';
import { loadWords, missingLanguageText, pageLanguage, setDocumentLanguage } from './language';
import { mountSplineLab, type SplineLab } from './mount';
import { adoptStyles } from './styles';
import { exposeForTests } from './test-hook';
import { APP_VIEWS } from './views';

/** The message a host page may send to be told the height again. */
export const HEIGHT_REQUEST_TYPE = 'spline-lab:request-height';
/** The query parameter naming the host page's origin. */
export const PARENT_PARAMETER = 'parent';

const root = document.getElementById('spline-lab');
if (root === null) throw new Error('embed.html has no #spline-lab element');
void bootEmbed(root);

async function bootEmbed(root: HTMLElement): Promise<void> {
  const [core, { t, missing }] = await Promise.all([loadSplineCore(), loadWords(pageLanguage(location))]);
  adoptStyles(document);
  const query = new URLSearchParams(location.search);
  const locked = isLockedQuery(query);
  const appDirectory = new URL('.', location.href).href;
  const language = t.language;
  setDocumentLanguage(language);
  if (missing !== null) showNotice(t, root, missingLanguageText(t, missing));

  const fromHash = location.hash === '' ? null : decodeHash(location.hash);
  if (fromHash !== null && !fromHash.ok) showNotice(t, root, linkRejectedMessage(t, fromHash.reason, false));
  const parentOrigin = hostOrigin(query);
  const state = fromHash?.ok === true ? fromHash.state : DEFAULT_STATE;
  // An exercise is shown in the first frame (any other curve does not wait for the exercises' module).
  if (state.exercise !== null) await core.loadSecondModule().catch(() => undefined);
  const lab = mountSplineLab(root, {
    core,
    state,
    views: APP_VIEWS,
    locked,
    welcome: welcomeAllowed(query.get(WELCOME_PARAMETER)),
    persistent: false,
    language,
    addresses: { page: appDirectory, appDirectory },
    // The lab's own results (never an event in the page): the assignment's score after each attempt.
    onAssignment: (result) => {
      if (parentOrigin !== null) window.parent.postMessage({ type: ASSIGNMENT_EVENT_TYPE, ...result }, parentOrigin);
    },
  });
  // As on index.html (main.ts): the tests' hook, under the dev server only (test-hook.ts).
  exposeForTests(root, lab);

  // The host may switch the state by changing the frame's hash.
  window.addEventListener('hashchange', () => {
    const result = decodeHash(location.hash);
    if (result.ok) lab.store.update(() => result.state);
    else showNotice(t, root, linkUnreadMessage(t, result.reason));
  });

  if (parentOrigin !== null) {
    reportHeight(parentOrigin);
    reportResults(lab, parentOrigin);
  }
}

/**
 * Posts each graded attempt of the lab's exercise to the parent at `origin`, read from the lab's own
 * store: a `spline-lab:result` event in the page could have been dispatched by any script.
 */
function reportResults(lab: SplineLab, origin: string): void {
  let reported = exerciseResult(lab.store.state.exercise);
  lab.store.subscribe((state) => {
    const result = exerciseResult(state.exercise);
    if (result === null || (reported !== null && isSameAttempt(result, reported))) return;
    reported = result;
    window.parent.postMessage({ type: RESULT_EVENT_TYPE, ...result }, origin);
  });
}

/** Whether two results are of the same attempt at the same exercise (a hint shown changes the progress, not the attempt). */
function isSameAttempt(a: ExerciseResult, b: ExerciseResult): boolean {
  return a.exercise === b.exercise && a.seed === b.seed && a.attempts === b.attempts;
}

/** The host page's origin: ?parent=, else the referrer's; null when unknown or not in a frame. */
function hostOrigin(query: URLSearchParams): string | null {
  if (window.parent === window) return null;
  return webOrigin(query.get(PARENT_PARAMETER)) ?? webOrigin(document.referrer);
}

/** The origin of an http(s) URL, or null (opaque origins such as "null" or file: are refused). */
function webOrigin(url: string | null): string | null {
  if (url === null || url === '') return null;
  try {
    const parsed = new URL(url);
    return parsed.protocol === 'http:' || parsed.protocol === 'https:' ? parsed.origin : null;
  } catch {
    return null;
  }
}

/** Posts the document's height to `origin` now and on every change, and when asked. */
function reportHeight(origin: string): void {
  let reported = -1;
  const post = (force: boolean): void => {
    const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
    if (height === reported && !force) return;
    reported = height;
    window.parent.postMessage({ type: HEIGHT_MESSAGE_TYPE, height }, origin);
  };
  new ResizeObserver(() => post(false)).observe(document.documentElement);
  window.addEventListener('message', (event: MessageEvent<unknown>) => {
    if (event.origin !== origin || event.source !== window.parent) return;
    const data = event.data;
    if (typeof data === 'object' && data !== null && (data as { type?: unknown }).type === HEIGHT_REQUEST_TYPE) post(true);
  });
}
