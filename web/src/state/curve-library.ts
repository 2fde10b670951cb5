/**
 * The student's own curves ("My curves"): each a name, the time it was last saved and its state as
 * a link's hash text (url.ts, validated again when opened), and which of them the student last
 * worked on. Plain data and pure changes; state/storage.ts keeps it in local storage, and
 * app/my-curves.ts decides when the page saves to it (only what the student edited is kept: a
 * link, an exercise, an element attribute or another window never writes here).
 *
 * Stored as JSON: `{"v": 1, "last": "c…" | null, "curves": [{"id", "name", "savedAt", "hash"}]}`.
 * A text that is not that (damaged, or from a later version) reads as no library (`null`), so
 * that the caller can refuse to overwrite it.
 */

/** The format this module writes. */
export const LIBRARY_VERSION = 1;

/** The longest name a curve keeps (a longer one typed in is cut). */
export const MAX_CURVE_NAME_LENGTH = 80;

export interface SavedCurve {
  /** Unique within the library, never reused. */
  readonly id: string;
  readonly name: string;
  /** When it was last saved, in milliseconds since 1970 (Date.now()). */
  readonly savedAt: number;
  /** The state as a link's hash ("#v=1&check=…&points=…"). */
  readonly hash: string;
}

export interface CurveLibrary {
  /** The curves, the most recently saved first. */
  readonly curves: readonly SavedCurve[];
  /** The curve the student last saved or opened: the one a plain visit opens. */
  readonly last: string | null;
}

export const EMPTY_LIBRARY: CurveLibrary = { curves: [], last: null };

/** The library in `text` (null text: none yet, the empty library); null when the text is not a library this version reads. */
export function parseLibrary(text: string | null): CurveLibrary | null {
  if (text === null) return EMPTY_LIBRARY;
  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch {
    return null;
  }
  if (!isRecord(parsed) || parsed.v !== LIBRARY_VERSION || !Array.isArray(parsed.curves)) return null;
  const curves = parsed.curves.filter(isSavedCurve);
  const last = typeof parsed.last === 'string' && curves.some((curve) => curve.id === parsed.last) ? parsed.last : null;
  return { curves: [...curves].sort((a, b) => b.savedAt - a.savedAt), last };
}

/** The text parseLibrary reads back. */
export function serializeLibrary(library: CurveLibrary): string {
  return JSON.stringify({ v: LIBRARY_VERSION, last: library.last, curves: library.curves });
}

/** The curve `id`, or null. */
export function curveById(library: CurveLibrary, id: string | null): SavedCurve | null {
  return id === null ? null : (library.curves.find((curve) => curve.id === id) ?? null);
}

/** The curve a plain visit opens: the last one worked on, else the most recently saved. */
export function lastCurve(library: CurveLibrary): SavedCurve | null {
  return curveById(library, library.last) ?? library.curves[0] ?? null;
}

/**
 * `library` with curve `id` saved as `hash` at `savedAt` (a new curve named `name` when there is
 * no `id` yet; an existing one keeps its name), first in the list and the last worked on.
 */
export function withCurveSaved(library: CurveLibrary, id: string, name: string, hash: string, savedAt: number): CurveLibrary {
  const existing = curveById(library, id);
  const saved: SavedCurve = { id, name: existing?.name ?? name, savedAt, hash };
  return { curves: [saved, ...library.curves.filter((curve) => curve.id !== id)], last: id };
}

/** `library` with curve `id` the last worked on (what a plain visit opens). */
export function withLastCurve(library: CurveLibrary, id: string): CurveLibrary {
  return curveById(library, id) === null || library.last === id ? library : { ...library, last: id };
}

/** `library` with curve `id` named `name` (trimmed, at most MAX_CURVE_NAME_LENGTH; an empty name changes nothing). */
export function withCurveRenamed(library: CurveLibrary, id: string, name: string): CurveLibrary {
  const trimmed = name.trim().slice(0, MAX_CURVE_NAME_LENGTH);
  const existing = curveById(library, id);
  if (existing === null || trimmed === '' || trimmed === existing.name) return library;
  return { ...library, curves: library.curves.map((curve) => (curve.id === id ? { ...curve, name: trimmed } : curve)) };
}

/** `library` without curve `id` (the last worked on becomes the next most recent). */
export function withoutCurve(library: CurveLibrary, id: string): CurveLibrary {
  const curves = library.curves.filter((curve) => curve.id !== id);
  if (curves.length === library.curves.length) return library;
  return { curves, last: library.last === id ? (curves[0]?.id ?? null) : library.last };
}

/** An id no curve of `library` has: "c" and the time in base 36, with a counter on a collision. */
export function newCurveId(library: CurveLibrary, now: number): string {
  const base = `c${now.toString(36)}`;
  let id = base;
  for (let k = 2; curveById(library, id) !== null; k += 1) id = `${base}-${k}`;
  return id;
}

/** The number in a new curve's default name ("Curve 3"): one more than the count of curves kept. */
export function nextCurveNumber(library: CurveLibrary): number {
  return library.curves.length + 1;
}

function isSavedCurve(value: unknown): value is SavedCurve {
  return (
    isRecord(value) &&
    typeof value.id === 'string' &&
    typeof value.name === 'string' &&
    typeof value.hash === 'string' &&
    typeof value.savedAt === 'number' &&
    Number.isFinite(value.savedAt)
  );
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}
