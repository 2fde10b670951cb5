/**
 * The editor's state as the Jupyter widget's traitlets (python/src/spline_lab/widget.py): the
 * settings of a link and of `<spline-lab>`'s attributes (url.ts), as JSON values instead of text,
 * under Python's names (`end_slopes` for the setting `end-slopes`).
 *
 *   points=[[0, 0], [1, 2], [3, 1]]  method="cardinal"  tension=0.5  closed=False  panels=["points"]
 *
 * A trait set in the kernel reaches the state through the URL codec's decodeSettings, so a widget,
 * a link and an element validate alike and reject a value with the same sentence.
 */

import type { BSplineEnd, KnotKind } from '../core/bspline';
import type { CurveMode, Parametrization, Vec2 } from '../core/types';
import { english, type Message, message } from '../messages';
import { BSPLINE_INTERPOLATE_OFF } from './bspline-settings';
import type { CurveFamily, EditorState, EndCondition, PanelName } from './state';
import { type DecodeResult, decodeSettings, formatExact, SETTING_NAMES, type SettingName } from './url';

/** The traits that carry the state, in both directions. */
export interface CurveTraits {
  readonly points: readonly Vec2[];
  readonly method: CurveFamily;
  readonly end: EndCondition;
  readonly end_slopes: readonly [Vec2, Vec2];
  readonly tension: number;
  readonly parametrization: Parametrization;
  readonly alpha: number;
  readonly knots: readonly number[];
  readonly closed: boolean;
  readonly panels: readonly PanelName[];
  readonly mode: CurveMode;
  readonly continuity: number;
  readonly bias: number;
  /** Kochanek–Bartels: [i, t, c, b] of each knot i that has values of its own. */
  readonly knot_shapes: readonly (readonly [number, number, number, number])[];
  /** The B-spline panel's degree p and the kind of its knot vector. */
  readonly bspline: readonly [number, KnotKind];
  /** The B-spline's knots of the 'custom' kind (empty for a kind that makes its own). */
  readonly bspline_knots: readonly number[];
  /** The B-spline's weight w_i of each point (beyond the list: 1). */
  readonly bspline_weights: readonly number[];
  /** "off" (the points are control points), or the end condition of the cubic B-spline through them. */
  readonly bspline_interpolate: BSplineEnd | typeof BSPLINE_INTERPOLATE_OFF;
}

export type TraitName = keyof CurveTraits;

/**
 * The view's settings (and the exercise and the presentation mode, which a notebook does not use),
 * which a link carries but the traits leave to each view of the widget.
 */
const VIEW_SETTINGS = [
  'step',
  'selected-point',
  'selected-interval',
  'overlays',
  'compare',
  'exercise',
  'present',
  'forms-ubar',
  'assignment',
  'bspline-at',
] as const satisfies readonly SettingName[];

type CurveSetting = Exclude<SettingName, (typeof VIEW_SETTINGS)[number]>;

/** The curve's settings, which the traits carry, in the codec's order. A trait's name is its setting's with "_" for "-". */
const CURVE_SETTINGS = SETTING_NAMES.filter((name): name is CurveSetting => !(VIEW_SETTINGS as readonly string[]).includes(name));

function traitName(setting: CurveSetting): TraitName {
  return setting.replaceAll('-', '_') as TraitName;
}

/** Each trait's setting in the URL codec. */
const SETTING_OF_TRAIT: ReadonlyMap<string, CurveSetting> = new Map(CURVE_SETTINGS.map((setting) => [traitName(setting), setting]));

/** The state's traits, in the order Python declares them (the codec's). */
export const TRAIT_NAMES: readonly TraitName[] = CURVE_SETTINGS.map(traitName);

/**
 * The traits of `state`: what the kernel reads after a drag or a change in the widget. `knots` are
 * the custom knots, and empty for a parametrization that computes its own (as links leave them out).
 */
export function traitsOf(state: EditorState): CurveTraits {
  return {
    points: state.curve.points,
    method: state.curve.family,
    end: state.curve.end,
    end_slopes: state.curve.endSlopes,
    tension: state.curve.tension,
    parametrization: state.curve.parametrization,
    alpha: state.curve.alpha,
    knots: state.curve.parametrization === 'custom' ? state.curve.knots : [],
    closed: state.curve.closed,
    panels: state.view.panels,
    mode: state.curve.mode,
    continuity: state.curve.continuity,
    bias: state.curve.bias,
    knot_shapes: state.curve.knotShapes.flatMap((shape, knot) =>
      shape === null ? [] : [[knot, shape.tension, shape.continuity, shape.bias] as const],
    ),
    bspline: [state.curve.bspline.degree, state.curve.bspline.kind],
    bspline_knots: state.curve.bspline.knots,
    bspline_weights: state.curve.bspline.weights,
    bspline_interpolate: state.curve.bspline.interpolate ?? BSPLINE_INTERPOLATE_OFF,
  };
}

/**
 * `state` with the given traits (JSON values from the kernel) applied, each validated as its
 * setting: a number, a boolean or a name as it is; a list of numbers or names joined by ",";
 * a list of pairs as "x,y" joined by " " (the attribute syntax). Traits not given keep `state`'s
 * values, and so do empty `knots` (traitsOf's knots of a computed parametrization); an unknown
 * trait or a value of another kind is named in the result's message.
 */
export function applyTraits(state: EditorState, traits: Readonly<Record<string, unknown>>): DecodeResult {
  const settings: [SettingName, string][] = [];
  for (const [name, value] of Object.entries(traits)) {
    const setting = SETTING_OF_TRAIT.get(name);
    if (setting === undefined)
      return refused(message('traits.unknown', { name: message('format.quoted', { text: name }), known: TRAIT_NAMES.join(', ') }));
    if (name === 'knots' && Array.isArray(value) && value.length === 0) continue;
    const text = settingText(value);
    if (text === null)
      return refused(
        message('traits.badValue', { name: message('format.quoted', { text: name }), value: JSON.stringify(value) ?? String(value) }),
      );
    settings.push([setting, text]);
  }
  return decodeSettings(settings, state);
}

/** A refusal with its message, in English (the kernel's) and as a message the widget says. */
function refused(reason: Message): DecodeResult {
  return { ok: false, message: english.say(reason), reason };
}

/** A JSON value as setting text (see applyTraits), or null for a value no setting takes. */
function settingText(value: unknown): string | null {
  if (typeof value === 'number') return formatExact(value);
  if (typeof value === 'boolean' || typeof value === 'string') return String(value);
  if (!Array.isArray(value)) return null;
  if (value.every((item) => typeof item === 'number' || typeof item === 'string')) {
    return value.map((item) => (typeof item === 'number' ? formatExact(item) : item)).join(',');
  }
  if (value.every((item) => Array.isArray(item) && item.every((coordinate) => typeof coordinate === 'number'))) {
    return value.map((pair: number[]) => pair.map(formatExact).join(',')).join(' ');
  }
  return null;
}
