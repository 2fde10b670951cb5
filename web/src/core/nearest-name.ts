/**
 * The known name nearest to a misspelt one, for the "did you mean …?" of every entry that refuses
 * an unknown name (a link's setting, a field of `npm run solve`'s case): "tenson" → "tension".
 */

/** The most edits a suggestion may be away, at most a third of the name's length (rounded up). */
const MAX_EDITS = 3;

/**
 * The name of `known` nearest to `name` in edit distance (Levenshtein: one insertion, deletion or
 * substitution of a character each; letter case and "-" against "_" are no edit), when it is at
 * most min(MAX_EDITS, ⌈|name| / 3⌉) edits away; null when none is that near. Ties go to the first
 * in `known`.
 */
export function nearestName(name: string, known: readonly string[]): string | null {
  const wanted = normalized(name);
  const limit = Math.min(MAX_EDITS, Math.ceil(wanted.length / 3));
  let best: string | null = null;
  let bestDistance = limit + 1;
  for (const candidate of known) {
    const distance = editDistance(wanted, normalized(candidate), bestDistance);
    if (distance < bestDistance) {
      best = candidate;
      bestDistance = distance;
    }
  }
  return best;
}

function normalized(name: string): string {
  return name.toLowerCase().replaceAll('_', '-');
}

/** The Levenshtein distance of `a` and `b`, or `cap` when it is at least `cap` (rows of the classic table, stopped early). */
function editDistance(a: string, b: string, cap: number): number {
  if (Math.abs(a.length - b.length) >= cap) return cap;
  let previous = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i += 1) {
    const row = [i];
    let smallest = i;
    for (let j = 1; j <= b.length; j += 1) {
      const substitution = (previous[j - 1] ?? 0) + (a[i - 1] === b[j - 1] ? 0 : 1);
      const value = Math.min((previous[j] ?? 0) + 1, (row[j - 1] ?? 0) + 1, substitution);
      row.push(value);
      smallest = Math.min(smallest, value);
    }
    if (smallest >= cap) return cap;
    previous = row;
  }
  return Math.min(previous[b.length] ?? cap, cap);
}
