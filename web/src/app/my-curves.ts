/**
 * The standalone page's keeper of the student's own curves (state/curve-library.ts, in local
 * storage by state/storage.ts): what is kept, and when.
 *
 * - A plain visit (no hash) opens the curve the student last worked on; its edits are saved to it.
 * - A link's curve (a hash, typed, opened from elsewhere, or set by another window) is shown but
 *   not kept: its first edit keeps it as a new curve ("Curve 3"), and later edits save to that.
 *   Back and Forward return to the curve of their history entry (the entry's state names it).
 * - An exercise's curve is never kept, nor is presentation mode (a kept curve opens without it).
 * - Saves wait SAVE_DELAY_MS for the next change (a drag saves once, after it pauses); a save
 *   the browser refuses leaves every kept curve as it was and says so in a notice, once until a
 *   save succeeds again.
 * - Tabs agree: a save in one tab reaches the others (the storage event), and a tab showing that
 *   curve takes it in, so its next edit is made on the other's. Two tabs that save the same curve
 *   within SAVE_DELAY_MS of each other keep both versions: the later save keeps the other's as a
 *   copy ("Curve 3 (other tab)"), so no edit is lost silently.
 */
import type { Message, Translator } from '../messages';
import {
  type CurveLibrary,
  curveById,
  lastCurve,
  newCurveId,
  nextCurveNumber,
  type SavedCurve,
  withCurveRenamed,
  withCurveSaved,
  withLastCurve,
  withoutCurve,
} from '../state/curve-library';
import { DEFAULT_STATE, type EditorState, editView, isEdit, withLayoutOf } from '../state/state';
import { type CurveStorage, LIBRARY_KEY } from '../state/storage';
import type { Store } from '../state/store';
import { decodeHash, encodeHash } from '../state/url';
import type { MyCurves } from '../view/frame';

/** A save waits this long for the next change (a drag saves once, after it pauses). */
export const SAVE_DELAY_MS = 400;

/** Where the page starts: the state, why the hash was refused (if it was), and the kept curve a notice may offer. */
export interface PageStart {
  readonly state: EditorState;
  readonly rejection: Message | null;
  /** The curve a plain visit would have opened, when the page opened something else. */
  readonly kept: SavedCurve | null;
}

/** The history entry's state the page writes: which kept curve the entry shows (null: none). */
export interface EntryState {
  readonly curve: string | null;
}

export class CurveKeeper implements MyCurves {
  readonly #storage: CurveStorage;
  readonly #t: Translator;
  /** Says that a save was refused (a notice on the page). */
  readonly #onRefused: () => void;
  #library: CurveLibrary;
  #currentId: string | null = null;
  /** The hash of the current curve as this tab last saved or took it in (another tab's newer save differs). */
  #keptHash: string | null = null;
  /** A plain visit with no kept curve yet: it follows the curve another tab keeps first. */
  #followsOtherTabs = false;
  #store: Store | null = null;
  /** The state of the last frame. */
  #shown: EditorState | null = null;
  /** A state this keeper put in the store (a kept curve opened, another tab's save, a navigation): no edit. */
  #placed: EditorState | null = null;
  #waiting: EditorState | null = null;
  #timer: ReturnType<typeof setTimeout> | null = null;
  #refusalShown = false;
  readonly #listeners = new Set<() => void>();
  readonly #onStorage = (event: StorageEvent): void => {
    if (event.key === LIBRARY_KEY || event.key === null) this.#takeInOtherTabs();
  };

  constructor(storage: CurveStorage, t: Translator, onRefused: () => void) {
    this.#storage = storage;
    this.#t = t;
    this.#onRefused = onRefused;
    this.#library = storage.read();
  }

  get library(): CurveLibrary {
    return this.#library;
  }

  get currentId(): string | null {
    return this.#currentId;
  }

  /**
   * The state the page opens with `hash` (location.hash): a valid hash's state, not kept; no hash,
   * the last kept curve (or the default); a refused hash, the default, and the kept curve to offer.
   * An earlier version's one saved state is kept first as a curve of its own.
   */
  start(hash: string): PageStart {
    this.#keepLegacyState();
    const kept = lastCurve(this.#library);
    const keptState = kept === null ? null : stateOf(kept);
    if (hash !== '' && hash !== '#') {
      const fromHash = decodeHash(hash);
      const offered = keptState === null ? null : kept;
      return fromHash.ok
        ? { state: fromHash.state, rejection: null, kept: offered }
        : { state: DEFAULT_STATE, rejection: fromHash.reason, kept: offered };
    }
    if (kept === null || keptState === null) {
      this.#followsOtherTabs = true;
      return { state: DEFAULT_STATE, rejection: null, kept: null };
    }
    this.#currentId = kept.id;
    this.#keptHash = kept.hash;
    return { state: keptState, rejection: null, kept: null };
  }

  /** Starts keeping `store`'s edits and hearing other tabs. */
  attach(store: Store): void {
    this.#store = store;
    window.addEventListener('storage', this.#onStorage);
  }

  /** The page rendered `frame`'s state: an edit of a kept curve, or the first edit of a link's, is saved (after SAVE_DELAY_MS). */
  onFrame(state: EditorState): void {
    const previous = this.#shown;
    if (state === previous) return;
    this.#shown = state;
    if (previous === null || state === this.#placed) return;
    if (state.exercise !== null) return;
    const kept = this.#currentId !== null || this.#waiting !== null;
    if (!kept && !isEdit(previous, state)) return;
    this.#waiting = state;
    if (this.#timer !== null) clearTimeout(this.#timer);
    this.#timer = setTimeout(() => this.flush(), SAVE_DELAY_MS);
  }

  /** The page navigated to `state` (Back, Forward, a hash typed or set from elsewhere); `entry` is the history entry's state. */
  navigated(state: EditorState, entry: unknown): void {
    this.flush();
    const named = isEntryState(entry) ? curveById(this.#library, entry.curve) : null;
    this.#currentId = named?.id ?? null;
    this.#keptHash = named?.hash ?? null;
    this.#followsOtherTabs = false;
    this.#place(state);
    this.#emit();
  }

  /** The history entry's state for what the page shows now. */
  entryState(): EntryState {
    return { curve: this.#currentId };
  }

  /** Writes a waiting save now (the page is hidden, another curve is opened). */
  flush(): void {
    if (this.#timer !== null) clearTimeout(this.#timer);
    this.#timer = null;
    const state = this.#waiting;
    this.#waiting = null;
    if (state === null) return;
    const hash = encodeHash(editView(state, { present: false }));
    const now = Date.now();
    const id = this.#currentId ?? newCurveId(this.#storage.read(), now);
    const keptHash = this.#keptHash;
    const outcome = this.#storage.change((library) => {
      const stored = curveById(library, id);
      if (stored?.hash === hash && library.last === id) return library;
      const name = this.#t('curves.defaultName', { number: nextCurveNumber(library) });
      // Another tab saved this curve since this one took it in: keep its version as a copy.
      const theirs =
        stored !== null && keptHash !== null && stored.hash !== keptHash
          ? withCurveSaved(
              library,
              newCurveId(library, now),
              this.#t('curves.otherTabName', { name: stored.name }),
              stored.hash,
              stored.savedAt,
            )
          : library;
      return withCurveSaved(theirs, id, name, hash, now);
    });
    if (outcome === 'refused') {
      if (!this.#refusalShown) this.#onRefused();
      this.#refusalShown = true;
      return;
    }
    this.#refusalShown = false;
    this.#currentId = id;
    this.#keptHash = hash;
    this.#followsOtherTabs = false;
    this.#library = this.#storage.read();
    this.#emit();
  }

  open(id: string): void {
    this.flush();
    const curve = curveById(this.#storage.read(), id);
    const state = curve === null ? null : stateOf(curve);
    if (curve === null || state === null) return;
    this.#currentId = id;
    this.#keptHash = curve.hash;
    this.#followsOtherTabs = false;
    this.#change((library) => withLastCurve(library, id));
    this.#place(state);
    this.#emit();
  }

  rename(id: string, name: string): void {
    this.#change((library) => withCurveRenamed(library, id, name));
    this.#emit();
  }

  remove(id: string): void {
    if (id === this.#currentId) {
      this.flush();
      this.#currentId = null;
      this.#keptHash = null;
    }
    this.#change((library) => withoutCurve(library, id));
    this.#emit();
  }

  subscribe(listener: () => void): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  destroy(): void {
    this.flush();
    window.removeEventListener('storage', this.#onStorage);
    this.#listeners.clear();
  }

  /** Another tab changed the library: the list follows, and so does the curve shown when it is the one that tab saved. */
  #takeInOtherTabs(): void {
    this.#library = this.#storage.read();
    const current = curveById(this.#library, this.#currentId);
    if (this.#currentId !== null && current === null) {
      // Deleted in another tab: the curve stays on screen, kept again as a new curve once edited.
      this.#currentId = null;
      this.#keptHash = null;
    }
    const followed = current ?? (this.#followsOtherTabs ? lastCurve(this.#library) : null);
    const state = followed === null || followed.hash === this.#keptHash || this.#waiting !== null ? null : stateOf(followed);
    if (followed !== null && state !== null) {
      this.#currentId = followed.id;
      this.#keptHash = followed.hash;
      this.#followsOtherTabs = false;
      const shown = this.#store?.state;
      this.#place(shown === undefined ? state : withLayoutOf(state, shown));
    }
    this.#emit();
  }

  /** Puts `state` in the store as one undo step, not to be saved again. */
  #place(state: EditorState): void {
    const store = this.#store;
    if (store === null) return;
    store.update(() => state);
    this.#placed = store.state;
  }

  #change(edit: (library: CurveLibrary) => CurveLibrary): void {
    if (this.#storage.change(edit) === 'refused') this.#onRefused();
    this.#library = this.#storage.read();
  }

  /** Keeps the state an earlier version saved as the first curve of an empty library. */
  #keepLegacyState(): void {
    const legacy = this.#storage.readLegacy();
    if (legacy === null || this.#library.curves.length > 0 || !decodeHash(legacy).ok) return;
    const now = Date.now();
    const name = this.#t('curves.defaultName', { number: 1 });
    this.#change((library) => (library.curves.length > 0 ? library : withCurveSaved(library, newCurveId(library, now), name, legacy, now)));
  }

  #emit(): void {
    for (const listener of this.#listeners) listener();
  }
}

/** The state a kept curve holds, or null when its text no longer decodes (a damaged entry is left as it is). */
function stateOf(curve: SavedCurve): EditorState | null {
  const decoded = decodeHash(curve.hash);
  return decoded.ok ? decoded.state : null;
}

function isEntryState(value: unknown): value is EntryState {
  return typeof value === 'object' && value !== null && typeof (value as { curve?: unknown }).curve === 'string';
}
