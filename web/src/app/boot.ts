/**
 * Starts the standalone page: loads the core, adopts the styles, and mounts the full app with
 * its state from the URL hash if it has a valid one, else the student's last kept curve, else the
 * default (my-curves.ts keeps the student's curves: a link's curve becomes one of theirs only when
 * they edit it). A hash that cannot be read is named in a notice, and the default state is shown;
 * nothing is written to the hash until the student edits, and the notice offers to open their
 * kept curve instead.
 *
 * As the user edits, the hash follows the state (history.replaceState, once it has rested for
 * HASH_WRITE_DELAY_MS), and an edit after a pause of HISTORY_ENTRY_INTERVAL_MS starts a new
 * history entry (history.pushState), so that Back returns to the state before it without one
 * entry per frame of a drag. Navigating (Back, Forward, or a new hash typed in) loads that
 * hash's state (each entry's history state names the kept curve it shows). `index.html?locked` is an
 * exercise, as on embed.html: the method is fixed and its controls hidden; `index.html?welcome=false`
 * shows no help line.
 */
import { loadSplineCore } from '../core';
import { type EditorState, isEdit } from '../state/state';
import { openCurveStorage } from '../state/storage';
import { decodeHash, encodeHash } from '../state/url';
import { linkRejectedMessage, linkUnreadMessage, showNotice } from '../ui/notice';
import { isLockedQuery, WELCOME_PARAMETER, welcomeAllowed } from '../ui/share-links';
import type { Frame } from '../view/frame';
import { loadWords, missingLanguageText, pageLanguage, setDocumentLanguage } from './language';
import { mountSplineLab, type SplineLab } from './mount';
import { CurveKeeper } from './my-curves';
import { adoptStyles } from './styles';
import { APP_VIEWS } from './views';

/**
 * The hash is rewritten once the state has rested this long: a drag changes the state every
 * frame, and encoding 10,000 points takes about 15 ms, which must not land inside the drag.
 */
export const HASH_WRITE_DELAY_MS = 200;

/**
 * An edit this long after the previous one starts a new history entry; so does a new gesture once
 * the entry is this old, so that a student who never pauses still gets one Back step per gesture
 * (a drag is one gesture however long, a burst of edits within this time one entry).
 */
export const HISTORY_ENTRY_INTERVAL_MS = 1000;

export async function bootStandalone(root: HTMLElement): Promise<SplineLab> {
  // The page's language is fetched beside the core when it is not English (the only one in the script).
  const [core, { t, missing }] = await Promise.all([loadSplineCore(), loadWords(pageLanguage(location))]);
  adoptStyles(document);
  const page = new URL(location.href);
  page.hash = '';
  // The single-file build has no embed.html or element script beside it to share.
  const addresses = { page: page.href, appDirectory: import.meta.env.MODE === 'single' ? null : new URL('.', page).href };

  const locked = isLockedQuery(page.searchParams);
  const language = t.language;
  setDocumentLanguage(language);
  const keeper = new CurveKeeper(openCurveStorage(), t, () => showNotice(t, root, t('notice.storageRefused')));
  const { state, rejection, kept } = keeper.start(location.hash);
  // A link to an exercise shows it in the first frame; any other first visit does not wait for
  // the exercises' module (mountSplineLab fetches it after the first frame, and says if it fails).
  if (state.exercise !== null) await core.loadSecondModule().catch(() => undefined);
  const sync = new HistorySync(() => keeper.entryState(), rejection !== null);
  // The first frame is rendered inside mountSplineLab, before `mounted` is set; it starts no entry.
  let mounted: SplineLab | null = null;
  const lab = mountSplineLab(root, {
    core,
    state,
    views: APP_VIEWS,
    locked,
    welcome: welcomeAllowed(page.searchParams.get(WELCOME_PARAMETER)),
    addresses,
    language,
    myCurves: keeper,
    onFrame: (frame) => {
      sync.onFrame(frame, mounted?.store.stepCount ?? 0);
      keeper.onFrame(frame.state);
    },
  });
  mounted = lab;
  keeper.attach(lab.store);
  // The history entry names the kept curve it shows, also once a link's curve is first kept: Back and Forward return to it.
  const stopNamingEntries = keeper.subscribe(() => history.replaceState(keeper.entryState(), ''));
  if (missing !== null) showNotice(t, root, missingLanguageText(t, missing));
  if (rejection !== null) {
    const openKept = kept === null ? undefined : { label: t('notice.openSaved'), run: () => keeper.open(kept.id) };
    showNotice(t, root, linkRejectedMessage(t, rejection, kept !== null), openKept);
  }

  const onNavigate = (): void => {
    const result = decodeHash(location.hash);
    if (!result.ok) {
      showNotice(t, root, linkUnreadMessage(t, result.reason));
      return;
    }
    if (encodeHash(result.state) === encodeHash(lab.store.state)) return;
    sync.expectExternal(result.state);
    keeper.navigated(result.state, history.state);
  };
  const onPageHide = (): void => keeper.flush();
  // The URL and the page's lifetime belong to the window: these listeners are unavoidable there.
  window.addEventListener('hashchange', onNavigate);
  window.addEventListener('popstate', onNavigate);
  window.addEventListener('pagehide', onPageHide);

  return {
    store: lab.store,
    get frame() {
      return lab.frame;
    },
    flush: lab.flush,
    observeTiming: lab.observeTiming,
    viewsLoaded: lab.viewsLoaded,
    destroy() {
      window.removeEventListener('hashchange', onNavigate);
      window.removeEventListener('popstate', onNavigate);
      window.removeEventListener('pagehide', onPageHide);
      sync.dispose();
      stopNamingEntries();
      keeper.destroy();
      lab.destroy();
    },
  };
}

/** Writes frames' states to the URL hash (see the module comment). */
class HistorySync {
  /** The history state of an entry written now. */
  readonly #entryState: () => unknown;
  /** Nothing is written until the first edit (the page opened on a refused link). */
  #holding: boolean;
  #state: EditorState | null = null;
  /** A state loaded by navigation: writing it must not add a history entry. */
  #external: EditorState | null = null;
  #lastEditAt = Number.NEGATIVE_INFINITY;
  /** When the current history entry's first edit was made, and the store's step count then. */
  #entryStartedAt = Number.NEGATIVE_INFINITY;
  #entryStep = 0;
  #pushNext = false;
  #timer: ReturnType<typeof setTimeout> | null = null;

  constructor(entryState: () => unknown, holdUntilEdit: boolean) {
    this.#entryState = entryState;
    this.#holding = holdUntilEdit;
  }

  /** `stepCount`: the store's undo steps so far (a new one is a new gesture). */
  onFrame(frame: Frame, stepCount: number): void {
    const previous = this.#state;
    if (frame.state === previous) return; // only the hover changed
    this.#state = frame.state;
    if (previous === null) {
      this.#write();
      return;
    }
    if (frame.state !== this.#external && isEdit(previous, frame.state)) {
      this.#holding = false;
      const now = performance.now();
      const paused = now - this.#lastEditAt >= HISTORY_ENTRY_INTERVAL_MS;
      const newGestureOfAnOldEntry = stepCount !== this.#entryStep && now - this.#entryStartedAt >= HISTORY_ENTRY_INTERVAL_MS;
      if (paused || newGestureOfAnOldEntry) {
        this.#entryStartedAt = now;
        // The entry being left keeps the state just before this edit (a selection made a moment
        // ago may not be written yet): Back returns exactly there.
        if (this.#timer !== null) this.#replaceHash(encodeHash(previous));
        this.#pushNext = true;
      }
      this.#entryStep = stepCount;
      this.#lastEditAt = now;
    }
    this.#schedule();
  }

  /** `state` comes from the URL (navigation): write it without a new entry, and drop waiting writes. */
  expectExternal(state: EditorState): void {
    this.#external = state;
    this.#state = state;
    this.#pushNext = false;
    this.#schedule();
  }

  dispose(): void {
    if (this.#timer !== null) clearTimeout(this.#timer);
    this.#timer = null;
  }

  #schedule(): void {
    if (this.#timer !== null) clearTimeout(this.#timer);
    this.#timer = setTimeout(() => {
      this.#timer = null;
      this.#write();
    }, HASH_WRITE_DELAY_MS);
  }

  #write(): void {
    const state = this.#state;
    if (state === null || this.#holding) return;
    const hash = encodeHash(state);
    if (this.#pushNext && location.hash !== hash) history.pushState(this.#entryState(), '', hash);
    else this.#replaceHash(hash);
    this.#pushNext = false;
  }

  #replaceHash(hash: string): void {
    history.replaceState(this.#entryState(), '', hash);
  }
}
