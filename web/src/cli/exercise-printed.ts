/**
 * One exercise as `npm run exercise` prints it (./exercise.ts), whatever its kind, and the
 * sheet's number and text helpers that every kind's printer shares.
 */
import type { AnyExerciseKind } from '../core';

/** Significant digits of the numbers on the printed sheet and in its key. */
const SHEET_DIGITS = 6;

/** One exercise as printed, in each format. */
export interface Printed {
  readonly kind: AnyExerciseKind;
  readonly seed: number;
  /** What opens it again: kind and seed, and the instructor's target where one was named. */
  readonly spec: { readonly kind: AnyExerciseKind; readonly seed: number; readonly at?: number; readonly sharedCurve?: number };
  readonly link: string;
  /** Its record in the JSON output. */
  readonly json: object;
  /** The question and the answer of its CSV line. */
  readonly question: string;
  readonly answerText: string;
  /** Its item on the LaTeX sheet (the question) and in the sheet's key (the answer). */
  readonly sheetItem: string;
  readonly keyItem: string;
}

/** A number on the sheet: SHEET_DIGITS significant digits, without trailing zeros. */
export function sheetNumber(value: number): string {
  return String(Number(value.toPrecision(SHEET_DIGITS)));
}

/** Characters LaTeX reads as commands, escaped for running text. */
export function latexText(text: string): string {
  return text.replace(/[\\#$%&_{}~^]/g, (character) =>
    character === '\\' ? '\\textbackslash{}' : character === '~' || character === '^' ? `\\${character}{}` : `\\${character}`,
  );
}
