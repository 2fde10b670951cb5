/**
 * The standalone page's last state in local storage, so that the page opened again without a
 * hash resumes where the student left off; and each `<spline-lab>` element's state in session
 * storage, per page and element, so that a static site's instant navigation (the page's content
 * replaced, the element made anew when the student comes back) does not lose the student's edits.
 * It stores the link's hash text (url.ts), which is validated again when read. Storage may be
 * missing or refuse (private windows, sandboxed frames, a full quota): then nothing is saved and
 * nothing fails.
 */

/** The local-storage key of the saved state. */
export const STORAGE_KEY = 'spline-lab:state';
/** The start of an element's session-storage key (elementStorageKey). */
const ELEMENT_KEY_PREFIX = 'spline-lab:element:';

/** A save waits this long for the next one (a drag saves once, after it pauses). */
export const SAVE_DELAY_MS = 400;

export interface StateStorage {
  /** The saved text, or null when there is none or storage is unavailable. */
  load(): string | null;
  /** Saves `encoded` once SAVE_DELAY_MS have passed without another save. */
  save(encoded: string): void;
  /** Writes a waiting save now (e.g. when the page is hidden). */
  flush(): void;
  /** Drops a waiting save. */
  dispose(): void;
}

/** The page's local storage, or null where reading it throws (e.g. storage blocked in a frame). */
function pageLocalStorage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}

/** The page's session storage, or null where reading it throws. */
export function pageSessionStorage(): Storage | null {
  try {
    return globalThis.sessionStorage ?? null;
  } catch {
    return null;
  }
}

/**
 * The session-storage key of an element's state: the page's path and the element's place on it
 * (its id, else its index among the page's elements), so that each element of each page of a
 * site keeps its own.
 */
export function elementStorageKey(pagePath: string, place: string): string {
  return `${ELEMENT_KEY_PREFIX}${pagePath}#${place}`;
}

/**
 * What an element keeps: the hash of its state and the attributes it was made from (as text), so
 * that a page whose author changed the element's attributes since shows the new ones, not the
 * state kept from the old.
 */
export function keptElementState(attributes: string, hash: string): string {
  return JSON.stringify({ attributes, hash });
}

/** The hash kept by keptElementState, if it was kept for these `attributes`; else null (also for text of another shape). */
export function keptHashFor(text: string | null, attributes: string): string | null {
  if (text === null) return null;
  try {
    const kept: unknown = JSON.parse(text);
    if (typeof kept !== 'object' || kept === null) return null;
    const { attributes: keptAttributes, hash } = kept as Record<string, unknown>;
    return keptAttributes === attributes && typeof hash === 'string' ? hash : null;
  } catch {
    return null;
  }
}

/**
 * A debounced store of one text under `key` (default STORAGE_KEY) in `storage()` (default: local
 * storage).
 */
export function openStateStorage(storage: () => Storage | null = pageLocalStorage, key: string = STORAGE_KEY): StateStorage {
  let waiting: string | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;

  function write(): void {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    const encoded = waiting;
    waiting = null;
    if (encoded === null) return;
    try {
      storage()?.setItem(key, encoded);
    } catch {
      // Quota exceeded or storage refused: the state still lives in the link.
    }
  }

  return {
    load() {
      try {
        return storage()?.getItem(key) ?? null;
      } catch {
        return null;
      }
    },
    save(encoded) {
      waiting = encoded;
      if (timer !== null) clearTimeout(timer);
      timer = setTimeout(write, SAVE_DELAY_MS);
    },
    flush: write,
    dispose() {
      if (timer !== null) clearTimeout(timer);
      timer = null;
      waiting = null;
    },
  };
}
