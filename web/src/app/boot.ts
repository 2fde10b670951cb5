/**
 * Starts the standalone page: loads the core, adopts the styles, and mounts the full app with
 * its state from the URL hash if it has a valid one, else from local storage, else the default.
 * A hash that cannot be read is named in a notice, and the default state is shown.
 *
 * As the user edits, the hash follows the state (history.replaceState, once it has rested for
 * HASH_WRITE_DELAY_MS), and an edit after a pause of HISTORY_ENTRY_INTERVAL_MS starts a new
 * history entry (history.pushState), so that Back returns to the state before it without one
 * entry per frame of a drag. Navigating (Back, Forward, or a new hash typed in) loads that
 * hash's state. The state is also saved to local storage (storage.ts). `index.html?locked` is an
 * exercise, as on embed.html: the method is fixed and its controls hidden.
 */
import { loadSplineCore } from '../core';
import { isLockedQuery } from '../export/share-links';
import { APP_DIRECTORY_ATTRIBUTE, LINK_PAGE_ATTRIBUTE } from '../export/share-panel';
import { DEFAULT_STATE, type EditorState } from '../state/state';
import { openStateStorage, type StateStorage } from '../state/storage';
import { decodeHash, encodeHash } from '../state/url';
import type { Frame } from './frame';
import { mountSplineLab, type SplineLab } from './mount';
import { linkRejectedMessage, linkUnreadMessage, showNotice } from './notice';
import { adoptStyles } from './styles';
import { APP_VIEWS } from './views';

/**
 * The hash is rewritten once the state has rested this long: a drag changes the state every
 * frame, and encoding 10,000 points takes about 15 ms, which must not land inside the drag.
 */
export const HASH_WRITE_DELAY_MS = 200;

/** An edit this long after the previous one starts a new history entry. */
export const HISTORY_ENTRY_INTERVAL_MS = 1000;

/**
 * Fields that change the view but are not edits of the curve (they are not undo steps either):
 * changing them rewrites the hash but never adds a history entry.
 */
const VIEW_FIELDS: readonly (keyof EditorState)[] = ['selectedPoint', 'selectedInterval', 'step', 'panels', 'overlays'];

export async function bootStandalone(root: HTMLElement): Promise<SplineLab> {
  const core = await loadSplineCore();
  adoptStyles(document);
  const page = new URL(location.href);
  page.hash = '';
  root.setAttribute(LINK_PAGE_ATTRIBUTE, page.href);
  // The single-file build has no embed.html or element script beside it to share.
  if (import.meta.env.MODE !== 'single') root.setAttribute(APP_DIRECTORY_ATTRIBUTE, new URL('.', page).href);

  const storage = openStateStorage();
  const { state, rejection } = initialState(location.hash, storage);
  if (rejection !== null) showNotice(root, linkRejectedMessage(rejection));

  const sync = new HistorySync(storage);
  const locked = isLockedQuery(page.searchParams);
  const lab = mountSplineLab(root, { core, state, views: APP_VIEWS, locked, onFrame: (frame) => sync.onFrame(frame) });

  const onNavigate = (): void => {
    const result = decodeHash(location.hash);
    if (!result.ok) {
      showNotice(root, linkUnreadMessage(result.message));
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

/** The state to start from, and why the hash was rejected (if it was). */
function initialState(hash: string, storage: StateStorage): { state: EditorState; rejection: string | null } {
  if (hash !== '' && hash !== '#') {
    const fromHash = decodeHash(hash);
    return fromHash.ok ? { state: fromHash.state, rejection: null } : { state: DEFAULT_STATE, rejection: fromHash.message };
  }
  const saved = storage.load();
  if (saved !== null) {
    // A saved state from another version, or damaged, is dropped without a word.
    const fromStorage = decodeHash(saved);
    if (fromStorage.ok) return { state: fromStorage.state, rejection: null };
  }
  return { state: DEFAULT_STATE, rejection: null };
}

function isEdit(before: EditorState, after: EditorState): boolean {
  return (Object.keys(after) as (keyof EditorState)[]).some((field) => !VIEW_FIELDS.includes(field) && before[field] !== after[field]);
}

/** Writes frames' states to the URL hash and to storage (see the module comment). */
class HistorySync {
  readonly #storage: StateStorage;
  #state: EditorState | null = null;
  /** A state loaded by navigation: writing it must not add a history entry. */
  #external: EditorState | null = null;
  #lastEditAt = Number.NEGATIVE_INFINITY;
  #pushNext = false;
  #timer: ReturnType<typeof setTimeout> | null = null;

  constructor(storage: StateStorage) {
    this.#storage = storage;
  }

  onFrame(frame: Frame): void {
    const previous = this.#state;
    if (frame.state === previous) return; // only the hover changed
    this.#state = frame.state;
    if (previous === null) {
      this.#write();
      return;
    }
    if (frame.state !== this.#external && isEdit(previous, frame.state)) {
      const now = performance.now();
      if (now - this.#lastEditAt >= HISTORY_ENTRY_INTERVAL_MS) {
        // The entry being left keeps the state just before this edit (a selection made a moment
        // ago may not be written yet): Back returns exactly there.
        if (this.#timer !== null) this.#replaceHash(encodeHash(previous));
        this.#pushNext = true;
      }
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
    if (state === null) return;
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
