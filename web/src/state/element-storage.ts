/**
 * Each `<spline-lab>` element's state in session storage, per page and element, so that a static
 * site's instant navigation (the page's content replaced, the element made anew when the student
 * comes back) does not lose the student's edits. It stores the link's hash text (url.ts), which
 * is validated again when read, with the attributes it was kept for. Storage may be missing or
 * refuse (private windows, sandboxed frames, a full quota): then nothing is kept and nothing fails.
 */

/** The start of an element's session-storage key (elementStorageKey). */
const ELEMENT_KEY_PREFIX = 'spline-lab:element:';

/** One element's kept text: read it, or write it (at once: the element writes when an edit settles and when it leaves). */
export interface ElementStorage {
  /** The kept text, or null when there is none or storage is unavailable. */
  load(): string | null;
  /** Keeps `text`, or does nothing where storage refuses. */
  save(text: string): void;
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

/** The text under `key` in `storage()` (default: the page's session storage). */
export function openElementStorage(key: string, storage: () => Storage | null = pageSessionStorage): ElementStorage {
  return {
    load() {
      try {
        return storage()?.getItem(key) ?? null;
      } catch {
        return null;
      }
    },
    save(text) {
      try {
        storage()?.setItem(key, text);
      } catch {
        // Quota exceeded or storage refused: the element's state is lost only when it leaves the page.
      }
    },
  };
}
