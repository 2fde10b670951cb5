/**
 * The standalone page's last state in local storage, so that the page opened again without a
 * hash resumes where the student left off. It stores the link's hash text (url.ts), which is
 * validated again when read. Storage may be missing or refuse (private windows, sandboxed
 * frames, a full quota): then nothing is saved and nothing fails.
 */

/** The local-storage key of the saved state. */
export const STORAGE_KEY = 'spline-lab:state';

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

/** A debounced store of one text under STORAGE_KEY in `storage()` (default: local storage). */
export function openStateStorage(storage: () => Storage | null = pageLocalStorage): StateStorage {
  let waiting: string | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;

  function write(): void {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    const encoded = waiting;
    waiting = null;
    if (encoded === null) return;
    try {
      storage()?.setItem(STORAGE_KEY, encoded);
    } catch {
      // Quota exceeded or storage refused: the state still lives in the link.
    }
  }

  return {
    load() {
      try {
        return storage()?.getItem(STORAGE_KEY) ?? null;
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
