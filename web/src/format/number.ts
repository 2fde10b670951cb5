/** Number formatting for every panel, plot label and export (the wasm module formats nothing). */

/** Significant digits shown in panels by default. */
export const DISPLAY_DIGITS = 4;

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
  return trimZeros(value.toPrecision(digits));
}

function trimZeros(text: string): string {
  return text.includes('.') ? text.replace(/\.?0+$/, '') : text;
}
