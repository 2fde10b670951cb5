/**
 * Starts the standalone page: loads the core, adopts the styles, and mounts the full app with
 * its state from the URL hash if it has a valid one, else from local storage, else the default.
 * A hash that cannot be read is named in a notice, and the default state is shown; nothing is
 * written to the hash or to storage until the student edits, so a refused link never replaces
 * their saved curve, and the notice offers to open that curve instead.
 *
 * As the user edits, the hash follows the state (history.replaceState, once it has rested for
 * HASH_WRITE_DELAY_MS), and an edit after a pause of HISTORY_ENTRY_INTERVAL_MS starts a new
 * history entry (history.pushState), so that Back returns to the state before it without one
 * entry per frame of a drag. Navigating (Back, Forward, or a new hash typed in) loads that
 * hash's state. The state is also saved to local storage (storage.ts). `index.html?locked` is an
 * exercise, as on embed.html: the method is fixed and its controls hidden.
 */
import { loadSplineCore } from '../core';
import { type Message, translatorFor } from '../messages';
import { DEFAULT_STATE, type EditorState } from '../state/state';
import { openStateStorage, type StateStorage } from '../state/storage';
import { decodeHash, encodeHash } from '../state/url';
import { linkRejectedMessage, linkUnreadMessage, showNotice } from '../ui/notice';
import { isLockedQuery } from '../ui/share-links';
import type { Frame } from '../view/frame';
import { pageLanguage, setDocumentLanguage } from './language';
import { mountSplineLab, type SplineLab } from './mount';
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
  const core = await loadSplineCore();
  adoptStyles(document);
  const page = new URL(location.href);
  page.hash = '';
  // The single-file build has no embed.html or element script beside it to share.
  const addresses = { page: page.href, appDirectory: import.meta.env.MODE === 'single' ? null : new URL('.', page).href };

  const storage = openStateStorage();
  const { state, rejection, saved } = initialState(location.hash, storage);
  const sync = new HistorySync(storage, rejection !== null);
  const locked = isLockedQuery(page.searchParams);
  const language = pageLanguage(location);
  const t = translatorFor(language);
  setDocumentLanguage(language);
  // The first frame is rendered inside mountSplineLab, before `mounted` is set; it starts no entry.
  let mounted: SplineLab | null = null;
  const lab = mountSplineLab(root, {
    core,
    state,
    views: APP_VIEWS,
    locked,
    addresses,
    language,
    onFrame: (frame) => sync.onFrame(frame, mounted?.store.stepCount ?? 0),
  });
  mounted = lab;
  if (rejection !== null) {
    const openSaved = saved === null ? undefined : { label: t('notice.openSaved'), run: () => lab.store.update(() => saved) };
    showNotice(t, root, linkRejectedMessage(t, rejection, saved !== null), openSaved);
  }

  const onNavigate = (): void => {
    const result = decodeHash(location.hash);
    if (!result.ok) {
      showNotice(t, root, linkUnreadMessage(t, result.reason));
      return;
    }
    if (encodeHash(result.state) === encodeHash(lab.store.state)) return;
    sync.expectExternal(result.state);
    lab.store.update(() => result.state);
  };
  const onPageHide = (): void => storage.flush();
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
    destroy() {
      window.removeEventListener('hashchange', onNavigate);
      window.removeEventListener('popstate', onNavigate);
      window.removeEventListener('pagehide', onPageHide);
      sync.dispose();
      storage.flush();
      lab.destroy();
    },
  };
}

/** Where the page starts: the state, why the hash was rejected (if it was), and the saved state if there is one. */
interface InitialState {
  readonly state: EditorState;
  readonly rejection: Message | null;
  readonly saved: EditorState | null;
}

/** The state to start from: the hash's, else the saved one, else the default (a refused hash shows the default). */
function initialState(hash: string, storage: StateStorage): InitialState {
  const saved = savedState(storage);
  if (hash !== '' && hash !== '#') {
    const fromHash = decodeHash(hash);
    return fromHash.ok ? { state: fromHash.state, rejection: null, saved } : { state: DEFAULT_STATE, rejection: fromHash.reason, saved };
  }
  return { state: saved ?? DEFAULT_STATE, rejection: null, saved };
}

/** The state in storage, if it can be read (a saved state from another version, or damaged, is dropped without a word). */
function savedState(storage: StateStorage): EditorState | null {
  const saved = storage.load();
  if (saved === null) return null;
  const decoded = decodeHash(saved);
  return decoded.ok ? decoded.state : null;
}

/**
 * Whether `after` edits the curve or the exercise of `before`: a change of the view alone (a
 * selection, a panel, an overlay) rewrites the hash but never adds a history entry.
 */
function isEdit(before: EditorState, after: EditorState): boolean {
  return before.curve !== after.curve || before.exercise !== after.exercise;
}

/** Writes frames' states to the URL hash and to storage (see the module comment). */
class HistorySync {
  readonly #storage: StateStorage;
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

  constructor(storage: StateStorage, holdUntilEdit: boolean) {
    this.#storage = storage;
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
    if (this.#pushNext && location.hash !== hash) history.pushState(null, '', hash);
    else this.#replaceHash(hash);
    this.#pushNext = false;
    this.#storage.save(hash);
  }

  #replaceHash(hash: string): void {
    if (location.hash !== hash) history.replaceState(history.state, '', hash);
  }
}
