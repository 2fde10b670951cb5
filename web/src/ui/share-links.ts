/**
 * What the share control copies, for a state and the URL of the app's directory (where index.html,
 * embed.html and spline-lab.js are): a link, an iframe snippet, and a `<spline-lab>` snippet.
 * Pure text; attribute values are escaped, and the settings are url.ts's, so a snippet opens
 * exactly the state it was made from.
 */
import { type AssignmentText, formatAssignmentText } from '../core/exercise-text';
import type { ExerciseSetting } from '../state/exercise-setting';
import type { EditorState } from '../state/state';
import { encodeHash, encodeSettings, formatExercise } from '../state/url';
import { escapeMarkup } from './markup';

/** The element's script, next to index.html in dist/. */
export const ELEMENT_SCRIPT = 'spline-lab.js';
/** The page for iframes, next to index.html. */
export const EMBED_PAGE = 'embed.html';
/** The message type embed.html posts to its parent with its content height. */
export const HEIGHT_MESSAGE_TYPE = 'spline-lab:height';
/**
 * The event an exercise sends after each graded attempt, from `<spline-lab>` (a CustomEvent that
 * bubbles and is composed; its detail is state/exercise.ts's ExerciseResult), and the type of the
 * message embed.html posts to its parent with the same fields.
 */
export const RESULT_EVENT_TYPE = 'spline-lab:result';
/**
 * The event an assignment sends after each graded attempt of one of its items (after that item's
 * `spline-lab:result`), with every item's result and the weighted score (state/assignment.ts's
 * AssignmentResult), and the message embed.html posts to its parent with the same fields.
 */
export const ASSIGNMENT_EVENT_TYPE = 'spline-lab:assignment';
/** The query parameter of embed.html that fixes the controls for an exercise. */
export const LOCKED_PARAMETER = 'locked';
/**
 * The query parameter of the pages (index.html, embed.html), and the attribute of `<spline-lab>`,
 * that turns the first visit's help line off: `?welcome=false`, `welcome="false"`.
 */
export const WELCOME_PARAMETER = 'welcome';
/** The height of the iframe before it reports its own (CSS pixels). */
const INITIAL_FRAME_HEIGHT = 720;

export interface ShareOptions {
  /** Fix the method and hide its controls (an exercise). */
  readonly locked: boolean;
}

/**
 * Whether the help line may show, by the value of the page's `welcome` parameter or the
 * element's `welcome` attribute (null when absent): anything but "false" or "0" lets it show.
 */
export function welcomeAllowed(value: string | null): boolean {
  return value === null || !['false', '0'].includes(value.trim().toLowerCase());
}

/** Whether a page's query asks for an exercise: `?locked`, with any value but "false". */
export function isLockedQuery(query: URLSearchParams): boolean {
  return query.has(LOCKED_PARAMETER) && query.get(LOCKED_PARAMETER) !== 'false';
}

/**
 * A link that opens `state` in the app at `page` (the app's page or directory; its hash is
 * replaced), as an exercise when `options.locked` (`?locked`, beside the page's other parameters).
 */
export function shareLink(page: URL, state: EditorState, options: ShareOptions): string {
  const url = new URL(page.href);
  setLocked(url, options.locked);
  url.hash = encodeHash(state);
  return url.href;
}

/** embed.html's URL for `state`. */
export function embedUrl(appDirectory: URL, state: EditorState, options: ShareOptions): string {
  const url = new URL(EMBED_PAGE, appDirectory);
  setLocked(url, options.locked);
  url.hash = encodeHash(state);
  return url.href;
}

/** Adds or removes `?locked` on `url`, keeping its other query parameters. */
function setLocked(url: URL, locked: boolean): void {
  const query = new URLSearchParams(url.search);
  query.delete(LOCKED_PARAMETER);
  const others = query.toString();
  url.search = locked ? [others, LOCKED_PARAMETER].filter((part) => part !== '').join('&') : others;
}

/**
 * An iframe of embed.html showing `state`, and an optional listener for the host page that sets
 * the frame's height from the messages embed.html posts (pages that allow no scripts, such as
 * many LMS pages, keep the fixed height).
 */
export function iframeSnippet(appDirectory: URL, state: EditorState, options: ShareOptions): string {
  const origin = appDirectory.origin;
  return [
    `<iframe src="${escapeMarkup(embedUrl(appDirectory, state, options))}" title="Spline Lab" width="100%" height="${INITIAL_FRAME_HEIGHT}" loading="lazy"></iframe>`,
    '<!-- Optional: let the frame take the height of its content. -->',
    '<script>',
    "  addEventListener('message', (event) => {",
    `    if (event.origin !== ${JSON.stringify(origin)} || event.data?.type !== ${JSON.stringify(HEIGHT_MESSAGE_TYPE)}) return;`,
    "    for (const frame of document.querySelectorAll('iframe')) {",
    '      if (frame.contentWindow === event.source) frame.style.height = `${event.data.height}px`;',
    '    }',
    '  });',
    '</script>',
    '',
  ].join('\n');
}

/** The script tag of the element and one `<spline-lab>` with every setting of `state`. */
export function elementSnippet(appDirectory: URL, state: EditorState, options: ShareOptions): string {
  const attributes = encodeSettings(state, ' ').map(([name, value]) => `  ${name}="${escapeMarkup(value)}"`);
  if (options.locked) attributes.push('  locked');
  return [elementScript(appDirectory), `<spline-lab\n${attributes.join('\n')}\n></spline-lab>`, ''].join('\n');
}

/**
 * A link to the exercise `setting` at `page`: "#exercise=kind,seed,attempts" and nothing else, since
 * the core draws the curve from the seed (`?locked` as for shareLink).
 */
export function exerciseLink(page: URL, setting: ExerciseSetting, options: ShareOptions): string {
  const url = new URL(page.href);
  setLocked(url, options.locked);
  url.hash = `exercise=${formatExercise(setting)}`;
  return url.href;
}

/** The script tag of the element and one `<spline-lab exercise="kind,seed,attempts">` (and `locked`). */
export function exerciseElementSnippet(appDirectory: URL, setting: ExerciseSetting, options: ShareOptions): string {
  const locked = options.locked ? ' locked' : '';
  return [elementScript(appDirectory), `<spline-lab exercise="${escapeMarkup(formatExercise(setting))}"${locked}></spline-lab>`, ''].join(
    '\n',
  );
}

/** The script tag that loads the element from `appDirectory`. */
function elementScript(appDirectory: URL): string {
  return `<script type="module" src="${escapeMarkup(new URL(ELEMENT_SCRIPT, appDirectory).href)}"></script>`;
}

/** A link to `assignment` at `page`: "#assignment=item;item;…" and nothing else (`?locked` as for shareLink). */
export function assignmentLink(page: URL, assignment: AssignmentText, options: ShareOptions): string {
  const url = new URL(page.href);
  setLocked(url, options.locked);
  url.hash = `assignment=${formatAssignmentText(assignment)}`;
  return url.href;
}

/** The script tag of the element and one `<spline-lab assignment="item;item;…">` (and `locked`). */
export function assignmentElementSnippet(appDirectory: URL, assignment: AssignmentText, options: ShareOptions): string {
  const locked = options.locked ? ' locked' : '';
  const text = escapeMarkup(formatAssignmentText(assignment));
  return [elementScript(appDirectory), `<spline-lab assignment="${text}"${locked}></spline-lab>`, ''].join('\n');
}
