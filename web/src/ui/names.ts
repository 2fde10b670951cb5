/** Short names of the methods, parametrizations and points, for labels, menus and buttons. */
import type { Parametrization } from '../core/types';
import type { CurveFamily, EndCondition } from '../state/state';
import { subscriptDigits } from './tex';

export const FAMILY_NAMES: Readonly<Record<CurveFamily, string>> = {
  'finite-difference': 'finite differences',
  cardinal: 'cardinal',
  natural: 'C² spline',
};

/** The families at the start of a sentence: "Finite differences: ...", "Cardinal spline: ...". */
export const FAMILY_TITLES: Readonly<Record<CurveFamily, string>> = {
  'finite-difference': 'Finite differences',
  cardinal: 'Cardinal spline',
  natural: 'C² spline',
};

export const END_NAMES: Readonly<Record<EndCondition, string>> = {
  natural: 'natural',
  clamped: 'clamped',
  'not-a-knot': 'not-a-knot',
};

export const PARAMETRIZATION_NAMES: Readonly<Record<Parametrization, string>> = {
  uniform: 'uniform',
  chordal: 'chordal',
  centripetal: 'centripetal',
  custom: 'custom knots',
};

/** "natural spline", "not-a-knot spline", "cardinal", "finite differences". */
export function methodName(family: CurveFamily, end: EndCondition): string {
  return family === 'natural' ? `${END_NAMES[end]} spline` : FAMILY_NAMES[family];
}

/** "P" with the index in subscript digits: pointLabel(12) = "P₁₂". */
export function pointLabel(index: number): string {
  return `P${subscriptDigits(index)}`;
}
