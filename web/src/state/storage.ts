/**
 * The student's own curves (curve-library.ts) in local storage, under one key, so that a write is
 * all or nothing: a write the browser refuses (a full quota, storage blocked in a private window
 * or a sandboxed frame) leaves the text stored before exactly as it was. Every change reads the
 * library as stored now, applies itself and writes, so that two tabs that change different curves
 * never undo each other's change. Nothing here throws.
 */
import { type CurveLibrary, EMPTY_LIBRARY, parseLibrary, serializeLibrary } from './curve-library';

/** The local-storage key of the student's curves. */
export const LIBRARY_KEY = 'spline-lab:curves';

/** The key where earlier versions kept one state's hash text: read once into the library, never written. */
export const LEGACY_STATE_KEY = 'spline-lab:state';

/**
 * What a change did: written; nothing to write; or refused, by the browser (full, blocked), or
 * because the stored text is not a library this version can read (a later version's), which is
 * left as it is.
 */
export type SaveOutcome = 'saved' | 'unchanged' | 'refused';

export interface CurveStorage {
  /** The library as stored now (the empty one when there is none, or it cannot be read). */
  read(): CurveLibrary;
  /** The state an earlier version saved under LEGACY_STATE_KEY, or null. */
  readLegacy(): string | null;
  /** Applies `edit` to the library as stored now and writes the result. */
  change(edit: (library: CurveLibrary) => CurveLibrary): SaveOutcome;
}

/** The page's local storage, or null where reading it throws (e.g. storage blocked in a frame). */
function pageLocalStorage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}

/** The student's curves in `storage()` (default: the page's local storage). */
export function openCurveStorage(storage: () => Storage | null = pageLocalStorage): CurveStorage {
  /** The stored text under `key`, undefined when storage cannot be read at all. */
  const readText = (key: string): string | null | undefined => {
    try {
      const available = storage();
      return available === null ? undefined : available.getItem(key);
    } catch {
      return undefined;
    }
  };
  return {
    read() {
      const text = readText(LIBRARY_KEY);
      return text === undefined ? EMPTY_LIBRARY : (parseLibrary(text) ?? EMPTY_LIBRARY);
    },
    readLegacy() {
      return readText(LEGACY_STATE_KEY) ?? null;
    },
    change(edit) {
      const text = readText(LIBRARY_KEY);
      if (text === undefined) return 'refused';
      const library = parseLibrary(text);
      if (library === null) return 'refused';
      const changed = edit(library);
      if (changed === library) return 'unchanged';
      try {
        storage()?.setItem(LIBRARY_KEY, serializeLibrary(changed));
        return 'saved';
      } catch {
        return 'refused';
      }
    },
  };
}
