/** Number formatting for every panel, plot label and export (the wasm module formats nothing). */

/** Significant digits shown in panels by default. */
export const DISPLAY_DIGITS = 4;

/**
 * Relative size below which a computed value is rounding noise: the result of a few double
 * operations on numbers of size s that should cancel is off by a few s·2^-52 (about s·1e-16).
 */
export const ROUNDING_NOISE = 1e-12;

/**
 * A finite number with `digits` significant digits, without trailing zeros, in exponent form
 * outside [1e-4, 1e6); "-0" is shown as "0". Non-finite values are shown as "—", never "NaN".
 */
export function formatNumber(value: number, digits: number = DISPLAY_DIGITS): string {
  if (!Number.isFinite(value)) return '—';
  if (value === 0) return '0';
  const magnitude = Math.abs(value);
  if (magnitude >= 1e6 || magnitude < 1e-4) {
    const [mantissa, exponent] = value.toExponential(digits - 1).split('e');
    return `${trimZeros(mantissa ?? '')}e${exponent}`;
  }
  // toPrecision writes 12345 to 4 digits as "1.235e+4": inside [1e-4, 1e6) it is 12350.
  const rounded = value.toPrecision(digits);
  return rounded.includes('e') ? String(Number(rounded)) : trimZeros(rounded);
}

/**
 * `value`, or 0 when |value| <= scale·ROUNDING_NOISE: a value computed from numbers of size
 * `scale` (e.g. a row's or an interval's largest entry) that is that close to 0 is an exact 0
 * blurred by rounding (a2 = 5.6e-17 where the natural end condition makes it 0). Scale 0 keeps
 * every value.
 */
export function withoutRoundingNoise(value: number, scale: number): number {
  return Math.abs(value) <= scale * ROUNDING_NOISE ? 0 : value;
}

/** A computed number as displayed everywhere: formatNumber of withoutRoundingNoise(value, scale). */
export function formatComputed(value: number, scale: number): string {
  return formatNumber(withoutRoundingNoise(value, scale));
}

function trimZeros(text: string): string {
  return text.includes('.') ? text.replace(/\.?0+$/, '') : text;
}

/** A list of numbers in running text shows at most this many, the first and the last half of them. */
export const LISTED_NUMBERS = 16;

/**
 * Numbers separated by spaces (a knot vector), each as `write` writes it; a longer list than
 * LISTED_NUMBERS keeps its first and last LISTED_NUMBERS / 2 with "…" between them.
 */
export function numberList(values: readonly number[], write: (value: number) => string = (value) => formatNumber(value)): string {
  const half = LISTED_NUMBERS / 2;
  const shown =
    values.length <= LISTED_NUMBERS ? values.map(write) : [...values.slice(0, half).map(write), '…', ...values.slice(-half).map(write)];
  return shown.join(' ');
}
