/**
 * Reading a number a student typed: decimal notation with an optional exponent ("-1.5", ".5",
 * "2e-3"); a typographic minus (−) and a single decimal comma ("1,5") are accepted too.
 * Anything else, an empty field, or a value too large for a double is refused with a reason.
 */

export type ParsedNumber =
  | { readonly ok: true; readonly value: number }
  | { readonly ok: false; readonly reason: 'empty' | 'not-a-number' | 'too-large' };

const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

export function parseNumber(text: string): ParsedNumber {
  let normalized = text.trim().replace(/\u2212/g, '-');
  if (normalized === '') return { ok: false, reason: 'empty' };
  if (!normalized.includes('.') && normalized.split(',').length === 2) normalized = normalized.replace(',', '.');
  if (!DECIMAL.test(normalized)) return { ok: false, reason: 'not-a-number' };
  const value = Number(normalized);
  if (!Number.isFinite(value)) return { ok: false, reason: 'too-large' };
  return { ok: true, value };
}

/** Why `text` was refused, as a sentence about the field `what` (e.g. "x of P3"). */
export function refusalMessage(text: string, what: string, reason: 'empty' | 'not-a-number' | 'too-large'): string {
  switch (reason) {
    case 'empty':
      return `${what} needs a number, so it was not changed.`;
    case 'not-a-number':
      return `“${text.trim()}” is not a number, so ${what} was not changed. Type a decimal number such as -1.25 or 3e-2.`;
    case 'too-large':
      return `${text.trim()} is too large, so ${what} was not changed.`;
  }
}
