/**
 * The one table of names of the methods, parametrizations and points: the controls' menu labels,
 * and the short names running text and the overlays' labels use, as keys of the message
 * catalogue (web/src/messages), which gives each its words in each language.
 */
import { byFamily } from '../core/methods';
import type { CurveMode, Parametrization } from '../core/types';
import type { MessageKey, Translator } from '../messages';
import type { CurveFamily, EndCondition } from '../state/state';
import { subscriptDigits } from './tex';

/** The method menu's labels, from the method registry. */
export const FAMILY_LABELS: Readonly<Record<CurveFamily, MessageKey>> = byFamily((row) => row.names.label);

/** The mode menu's labels. */
export const MODE_LABELS: Readonly<Record<CurveMode, MessageKey>> = {
  curve: 'names.modeLabel.curve',
  function: 'names.modeLabel.function',
};

/** The end-condition menu's labels. */
export const END_LABELS: Readonly<Record<EndCondition, MessageKey>> = {
  natural: 'names.endLabel.natural',
  clamped: 'names.endLabel.clamped',
  'not-a-knot': 'names.endLabel.not-a-knot',
};

/** The knots menu's labels. */
export const PARAMETRIZATION_LABELS: Readonly<Record<Parametrization, MessageKey>> = {
  uniform: 'names.parametrizationLabel.uniform',
  chordal: 'names.parametrizationLabel.chordal',
  centripetal: 'names.parametrizationLabel.centripetal',
  custom: 'names.parametrizationLabel.custom',
};

/** Short names in running text, from the method registry. */
export const FAMILY_NAMES: Readonly<Record<CurveFamily, MessageKey>> = byFamily((row) => row.names.name);

/** The families at the start of a sentence: "Finite differences: ...", "Cardinal spline: ...", from the method registry. */
export const FAMILY_TITLES: Readonly<Record<CurveFamily, MessageKey>> = byFamily((row) => row.names.title);

/** The C² splines by their end condition, in running text: "natural spline", "not-a-knot spline". */
export const SPLINE_NAMES: Readonly<Record<EndCondition, MessageKey>> = {
  natural: 'names.spline.natural',
  clamped: 'names.spline.clamped',
  'not-a-knot': 'names.spline.not-a-knot',
};

export const PARAMETRIZATION_NAMES: Readonly<Record<Parametrization, MessageKey>> = {
  uniform: 'names.parametrization.uniform',
  chordal: 'names.parametrization.chordal',
  centripetal: 'names.parametrization.centripetal',
  custom: 'names.parametrization.custom',
};

/** The knots of a parametrization, in running text: "chordal knots". */
export const KNOTS_NAMES: Readonly<Record<Parametrization, MessageKey>> = {
  uniform: 'names.knots.uniform',
  chordal: 'names.knots.chordal',
  centripetal: 'names.knots.centripetal',
  custom: 'names.knots.custom',
};

/** "natural spline", "not-a-knot spline", "cardinal", "finite differences". */
export function methodName(t: Translator, family: CurveFamily, end: EndCondition): string {
  return t(family === 'natural' ? SPLINE_NAMES[end] : FAMILY_NAMES[family]);
}

/** "P" with the index in subscript digits: pointLabel(12) = "P₁₂". */
export function pointLabel(index: number): string {
  return `P${subscriptDigits(index)}`;
}
