/**
 * TeX for the stepper's formulas, built only from our own templates and numbers formatted by
 * formatNumber: no string a user typed ever reaches the math renderer unescaped.
 */
import type { Vec2 } from '../core/types';
import { formatComputed } from './format';

/** What formatNumber shows for a non-finite value. */
const NOT_A_NUMBER_TEXT = '—';

/** TeX's special characters in text mode, and how each is written literally. */
const TEXT_ESCAPES: Readonly<Record<string, string>> = {
  '\\': '\\textbackslash{}',
  '{': '\\{',
  '}': '\\}',
  $: '\\$',
  '&': '\\&',
  '#': '\\#',
  '^': '\\textasciicircum{}',
  _: '\\_',
  '%': '\\%',
  '~': '\\textasciitilde{}',
};

/** `text` as TeX text mode (\text{...}), every special character escaped. */
export function texText(text: string): string {
  return `\\text{${text.replace(/[\\{}$&#^_%~]/g, (character) => TEXT_ESCAPES[character] ?? '')}}`;
}

/**
 * A number as TeX, rounded as every panel rounds it (formatComputed, with the `scale` of the
 * numbers it was computed from); 1.2e-5 becomes 1.2·10^{-5}; non-finite a dash.
 */
export function texNumber(value: number, scale = 0): string {
  const text = formatComputed(value, scale);
  if (text === NOT_A_NUMBER_TEXT) return texText(NOT_A_NUMBER_TEXT);
  const [mantissa, exponent] = text.split('e');
  return exponent === undefined ? text : `${mantissa}\\cdot 10^{${Number(exponent)}}`;
}

/** A number substituted after an operator or as a factor (negative in parentheses); `scale` as in texNumber. */
export function texOperand(value: number, scale = 0): string {
  const text = texNumber(value, scale);
  return text.startsWith('-') ? `\\left(${text}\\right)` : text;
}

/** A point or vector as a row pair (x, y); `scale` as in texNumber. */
export function texPair(value: Vec2, scale = 0): string {
  return `\\left(${texNumber(value[0], scale)},\\ ${texNumber(value[1], scale)}\\right)`;
}

/** A matrix in brackets, row by row, from entries already written in TeX. */
export function bmatrix(rows: readonly (readonly string[])[]): string {
  return `\\begin{bmatrix}${rows.map((row) => row.join(' & ')).join(' \\\\ ')}\\end{bmatrix}`;
}

/** A subscripted symbol such as x_{i+1}; the subscript is our own index text. */
export function sub(symbol: string, index: string | number): string {
  return `${symbol}_{${index}}`;
}

/** An index with an offset as TeX: (3, -1) -> "2"; ('i', -1) -> "i-1". */
export function indexText(index: number | string, offset = 0): string {
  if (typeof index === 'number') return String(index + offset);
  if (offset === 0) return index;
  return offset > 0 ? `${index}+${offset}` : `${index}-${-offset}`;
}

/** \frac{numerator}{denominator}. */
export function frac(numerator: string, denominator: string): string {
  return `\\frac{${numerator}}{${denominator}}`;
}

/** One line of a derivation: an optional label (e.g. "x"), then "lhs = substituted = result". */
export interface DerivationLine {
  /** Which coordinate or quantity the line is for, shown on the left (plain text). */
  readonly label?: string;
  /** Left-hand side; the formula's own when absent. */
  readonly lhs?: string;
  /** The symbols with numbers put in; absent when the result needs no substitution. */
  readonly substituted?: string;
  /** The evaluated result: the core's number, formatted. */
  readonly result: string;
}

/**
 * A formula of the course: first in symbols (lhs = symbols), then, line by line, with the
 * numbers substituted and evaluated.
 */
export interface Formula {
  readonly lhs: string;
  readonly symbols: string;
  readonly lines: readonly DerivationLine[];
}

/**
 * About how many characters of typeset math fit on one row of the side column; longer rows are
 * broken (see blockTex).
 */
const MAX_ROW_CHARACTERS = 46;

/** TeX commands that typeset as nothing or as spacing. */
const INVISIBLE_COMMANDS = /\\(?:left|right|begin\{aligned\}|end\{aligned\}|,|;|!|text|mathsf|mathbf|hat|bar)(?![a-zA-Z])/g;
/** Binary operators and relations: a glyph and the space around it. */
const SPACED_OPERATORS = /\\cdot|\\quad|[=+-]/g;

/**
 * A rough width of `tex` in characters as typeset: a command counts as one glyph, an operator as
 * two (with its spacing), a \frac as its wider part (numerator and denominator are stacked).
 */
export function typesetWidth(tex: string): number {
  const start = tex.indexOf('\\frac{');
  if (start >= 0) {
    const numerator = bracedGroup(tex, start + '\\frac'.length);
    const denominator = numerator === null ? null : bracedGroup(tex, numerator.end);
    if (numerator !== null && denominator !== null) {
      return (
        typesetWidth(tex.slice(0, start)) +
        Math.max(typesetWidth(numerator.text), typesetWidth(denominator.text)) +
        typesetWidth(tex.slice(denominator.end))
      );
    }
  }
  return tex
    .replace(INVISIBLE_COMMANDS, '')
    .replace(SPACED_OPERATORS, 'oo')
    .replace(/\\[a-zA-Z]+/g, 'o')
    .replace(/[{}^_\s&]/g, '').length;
}

/** The balanced {...} group starting at `open`, its text and the index after it. */
function bracedGroup(tex: string, open: number): { readonly text: string; readonly end: number } | null {
  if (tex[open] !== '{') return null;
  let depth = 0;
  for (let k = open; k < tex.length; k += 1) {
    if (tex[k] === '{') depth += 1;
    else if (tex[k] === '}') {
      depth -= 1;
      if (depth === 0) return { text: tex.slice(open + 1, k), end: k + 1 };
    }
  }
  return null;
}

/**
 * `tex` cut before each " + " and " - " outside braces and parentheses (the templates write
 * binary operators with spaces around them), e.g. "a + b(c - d)" -> ["a", "+ b(c - d)"].
 */
function termsOf(tex: string): string[] {
  const terms: string[] = [];
  let depth = 0;
  let from = 0;
  for (let k = 0; k < tex.length; k += 1) {
    const character = tex[k];
    if (character === '{' || character === '(') depth += 1;
    else if (character === '}' || character === ')') depth -= 1;
    else if (depth === 0 && k > from && (tex.startsWith(' + ', k) || tex.startsWith(' - ', k))) {
      terms.push(tex.slice(from, k));
      from = k + 1;
    }
  }
  terms.push(tex.slice(from));
  return terms;
}

/** `part` on as few rows as fit in `budget` characters, broken between its terms. */
function wrapTerms(part: string, budget: number): string[] {
  const rows: string[] = [];
  let row = '';
  for (const term of termsOf(part)) {
    if (row !== '' && typesetWidth(`${row} ${term}`) > budget) {
      rows.push(row);
      row = term;
    } else row = row === '' ? term : `${row} ${term}`;
  }
  rows.push(row);
  return rows;
}

/**
 * "head &= a = b = ..." on one row if it fits in `budget` (the room right of the aligned "="),
 * else one row per part, each broken between its terms where it is still too wide.
 */
function chainRows(head: string, chain: readonly string[], budget: number): string[] {
  // "b = 1 = 1" says nothing twice: a part equal to the one before it is left out.
  const parts = chain.filter((part, k) => k === 0 || part !== chain[k - 1]);
  if (typesetWidth(parts.join(' = ')) <= budget) return [`${head} &= ${parts.join(' = ')}`];
  const rows: string[] = [];
  for (const [k, part] of parts.entries()) {
    for (const [r, piece] of wrapTerms(part, budget).entries()) {
      const lead = r === 0 ? (k === 0 ? `${head} &= ` : '&= ') : '&\\quad ';
      rows.push(`${lead}${piece}`);
    }
  }
  return rows;
}

/** The left-hand sides of a formula's rows (empty for a row that continues the one above). */
function headsOf(formula: Formula): string[] {
  const plain = (line: DerivationLine): boolean => line.label === undefined && line.lhs === undefined;
  return [
    formula.lhs,
    ...formula.lines
      .filter((line) => !plain(line))
      .map((line) => `${line.label === undefined ? '' : `${texText(`${line.label}:`)}\\quad `}${line.lhs ?? formula.lhs}`),
  ];
}

/**
 * A formula's rows of an aligned block: the symbols first, then the numbers put in, then the
 * result. A formula with one plain line reads as one chain (lhs = symbols = numbers = result);
 * a labelled line (x:, y:) repeats its left-hand side after the label.
 */
function formulaRows(formula: Formula, budget: number): string[] {
  const [only] = formula.lines;
  const plain = (line: DerivationLine): boolean => line.label === undefined && line.lhs === undefined;
  const steps = (line: DerivationLine): string[] => (line.substituted === undefined ? [line.result] : [line.substituted, line.result]);
  if (formula.lines.length === 1 && only !== undefined && plain(only))
    return chainRows(formula.lhs, [formula.symbols, ...steps(only)], budget);
  const rows = chainRows(formula.lhs, [formula.symbols], budget);
  for (const line of formula.lines) {
    const label = line.label === undefined ? '' : `${texText(`${line.label}:`)}\\quad `;
    const head = plain(line) ? '' : `${label}${line.lhs ?? formula.lhs}`;
    rows.push(...chainRows(head, steps(line), budget));
  }
  return rows;
}

/** The narrowest room right of the "=" that a row is given before it is broken. */
const MIN_ROW_BUDGET = 16;

/**
 * The TeX of a block of formulas: one display, aligned on the "=" after each left-hand side.
 * Rows wider than the side column are broken: a chain puts each part on its own row, a long sum
 * continues on the next row.
 */
export function blockTex(formulas: readonly Formula[]): string {
  const lhsWidth = Math.max(0, ...formulas.flatMap(headsOf).map(typesetWidth));
  const budget = Math.max(MIN_ROW_BUDGET, MAX_ROW_CHARACTERS - lhsWidth);
  return `\\begin{aligned}${formulas.flatMap((formula) => formulaRows(formula, budget)).join(' \\\\ ')}\\end{aligned}`;
}

/** Unicode subscript digits for plain-text titles: 12 -> "₁₂". */
const SUBSCRIPT_DIGITS = '₀₁₂₃₄₅₆₇₈₉';

export function subscriptDigits(value: number): string {
  return String(value).replace(/[0-9]/g, (digit) => SUBSCRIPT_DIGITS[Number(digit)] ?? digit);
}
