/**
 * The editor's state as text: the URL hash of a link, and the same settings as the attributes of
 * `<spline-lab>` and the hash of embed.html.
 *
 *   #v=1&check=1f0c3a9e&points=-3,-1;-1.5,1.5;0.5,0.8&method=natural&end=clamped&end-slopes=1,1;1,-1
 *    &tension=0&parametrization=uniform&alpha=0.5&closed=false&panels=points,matrix&step=3,2
 *
 * and, for an exercise, `exercise=kind,seed,attempts` (e.g. `exercise=coefficient,7,3`): the core
 * draws its curve from the seed when the app starts it (state/exercise.ts). A "which one made this
 * curve" exercise is written as that setting alone (and `present`): its curve's settings are its
 * answer, and the seed reproduces them.
 *
 * Why readable key=value pairs rather than base64 of a JSON array: an instructor can read a link
 * and change one setting by hand (method=cardinal), the `<spline-lab>` attributes are the same
 * names with the same value syntax, so one parser validates links, embeds and elements alike,
 * and numbers are written in JavaScript's shortest round-trip form (`String(x)`), so a link is
 * exact and about as short as JSON (base64 would add a third and hide everything).
 *
 * `v` is the format version (a hash without one is version 1, the first: every later version must
 * write it). `check` is an FNV-1a checksum of the settings after it, which the encoder always
 * writes: a link cut short anywhere, or damaged in transit, is rejected instead of opening a
 * different curve. A hand-edited link simply leaves `check` out.
 *
 * Decoding validates everything (known names, each at most once; number syntax, finiteness and
 * range; counts; enum values; indices in range) and returns either a state or one sentence that
 * says what is wrong. Callers show that sentence with textContent: nothing decoded here is markup.
 */

import { type BSplineEnd, KNOT_KINDS, MAX_BSPLINE_DEGREE, MIN_BSPLINE_DEGREE } from '../core/bspline';
import { formatAssignmentText, formatExerciseText, readAssignmentText, readExerciseText } from '../core/exercise-text';
import {
  ALPHA_SUBJECT,
  atKnotSubject,
  BIAS_SUBJECT,
  beyondLimitMessage,
  CONTINUITY_SUBJECT,
  echo,
  endSlopeSubject,
  isWithinLimit,
  KNOT_TENSION_SUBJECT,
  knotSubject,
  outsideSignedUnitRangeMessage,
  outsideUnitRangeMessage,
  pointSubject,
  SIGNED_UNIT_RANGE,
  TENSION_SUBJECT,
  UNIT_RANGE,
} from '../core/limits';
import { END_CONDITIONS, FAMILIES } from '../core/methods';
import { nearestName } from '../core/nearest-name';
import type { CurveMode, KnotShape, Parametrization, Vec2 } from '../core/types';
import { english, type Message, type MessageKey, type MessageParams, message } from '../messages';
import { assignmentOf, currentExercise } from './assignment';
import type { AssignmentState } from './assignment-setting';
import { BSPLINE_ENDS, BSPLINE_INTERPOLATE_OFF, type BSplineSettings, DEFAULT_BSPLINE, DEFAULT_BSPLINE_AT } from './bspline-settings';
import type { ExerciseState } from './exercise-setting';
import {
  ALL_PANELS,
  BSPLINE_COMPARE,
  type CurveState,
  DEFAULT_CURVE,
  DEFAULT_FORMS_UBAR,
  DEFAULT_STATE,
  type EditorState,
  isBSplineCompare,
  MAX_POINTS,
  type Overlays,
  type PanelName,
  PIPELINE_STEPS,
  sameOr,
  type ViewState,
} from './state';

/** The format this module writes. */
export const HASH_VERSION = 1;

/**
 * The longest number the encoder writes: the shortest round-trip form of a double within
 * core/limits.ts's MAX_MAGNITUDE, e.g. "-1.2345678901234567e-100" (sign, 17 digits, point, exponent).
 */
const MAX_NUMBER_LENGTH = 24;

/** Room for every setting other than the points and the knots (names, enums, separators). */
const FIXED_SETTINGS_ALLOWANCE = 2_000;

/**
 * The longest hash (and attribute value) read, in characters: enough for MAX_POINTS points and
 * MAX_POINTS + 1 custom knots at the longest number, so every state the editor can hold has a
 * link; anything longer is rejected before it is parsed. (About 750 kB, within Chromium's 2 MB URLs.)
 */
export const MAX_HASH_LENGTH =
  MAX_POINTS * (2 * MAX_NUMBER_LENGTH + 2) + (MAX_POINTS + 1) * (MAX_NUMBER_LENGTH + 1) + FIXED_SETTINGS_ALLOWANCE;

/** The largest stepper sub-step accepted; the stepper clamps it to the steps the state has. */
export const MAX_STEP_INDEX = 10 * MAX_POINTS;

/** The settings, in the order the encoder writes them. */
export const SETTING_NAMES = [
  'points',
  'method',
  'end',
  'end-slopes',
  'tension',
  'parametrization',
  'alpha',
  'knots',
  'closed',
  'panels',
  'step',
  'selected-point',
  'selected-interval',
  'overlays',
  'compare',
  'exercise',
  'present',
  'mode',
  'continuity',
  'bias',
  'knot-shapes',
  'forms-ubar',
  'assignment',
  'bspline',
  'bspline-knots',
  'bspline-weights',
  'bspline-interpolate',
  'bspline-at',
] as const;

export type SettingName = (typeof SETTING_NAMES)[number];

/**
 * Which setting carries each field of the state's parts (the exercise is one). Adding a field to
 * CurveState or ViewState fails to compile here until the codec carries it (and the unit tests
 * check that each is written).
 */
export const SETTING_OF_FIELD: Record<keyof CurveState | keyof ViewState | 'exercise' | 'assignment', SettingName> = {
  points: 'points',
  family: 'method',
  end: 'end',
  endSlopes: 'end-slopes',
  tension: 'tension',
  parametrization: 'parametrization',
  alpha: 'alpha',
  knots: 'knots',
  closed: 'closed',
  panels: 'panels',
  step: 'step',
  selectedPoint: 'selected-point',
  selectedInterval: 'selected-interval',
  overlays: 'overlays',
  exercise: 'exercise',
  present: 'present',
  mode: 'mode',
  continuity: 'continuity',
  bias: 'bias',
  knotShapes: 'knot-shapes',
  formsUbar: 'forms-ubar',
  assignment: 'assignment',
  bspline: 'bspline',
  bsplineAt: 'bspline-at',
};

/** The overlay flags by their names in the `overlays` setting (the compare curve has its own). */
const OVERLAY_FLAGS = {
  comb: 'comb',
  locality: 'locality',
  'slope-inspector': 'slopeInspector',
  'arc-length': 'arcLength',
} as const satisfies Record<string, keyof Omit<Overlays, 'compare'>>;

type OverlayFlagName = keyof typeof OVERLAY_FLAGS;

export const CURVE_MODES: readonly CurveMode[] = ['curve', 'function'];
export const PARAMETRIZATIONS: readonly Parametrization[] = ['uniform', 'chordal', 'centripetal', 'custom'];

/** The result of decoding: a complete state, or why there is none. */
export type DecodeResult =
  | { readonly ok: true; readonly state: EditorState }
  /** `reason` is the sentence as a message of the catalogue, `message` the same in English. */
  | { readonly ok: false; readonly message: string; readonly reason: Message };

/** One setting as text, e.g. ['tension', '0.5']. */
export type Setting = readonly [name: SettingName, value: string];

/** How lists of points are separated: ";" in a URL (no escaping needed), " " in an attribute. */
export type PointSeparator = ';' | ' ';

const HASH_POINT_SEPARATOR: PointSeparator = ';';
const VERSION_KEY = 'v';
/**
 * The page's language (`#lang=fr`), read by the page (app/language.ts), not by this codec: it is
 * not part of the state, so the encoder never writes it and the check does not cover it.
 */
export const LANGUAGE_KEY = 'lang';
const CHECK_KEY = 'check';
const CHECK_DIGITS = 8;

// ---------------------------------------------------------------------------------------------
// Encoding

/**
 * The settings that reproduce `state`, in SETTING_NAMES order. Knots are written only for the
 * custom parametrization (otherwise they follow from the points), the selections and the compare
 * curve only when set, the Forms panel's ū only when moved from the middle.
 */
export function encodeSettings(state: EditorState, pointSeparator: PointSeparator = HASH_POINT_SEPARATOR): Setting[] {
  // "Which one made this curve": the settings are the answer. The seed reproduces the curve.
  if (state.exercise?.kind === 'which-curve') return exerciseOnly(state.exercise, state.view.present);
  // An assignment: its items draw their own curves; the one shown follows from the progress kept.
  if (state.assignment !== null) return assignmentOnly(state.assignment, state.view.present);
  const settings: Setting[] = [
    ['points', formatPairs(state.curve.points, pointSeparator)],
    ['method', state.curve.family],
    ['end', state.curve.end],
    ['end-slopes', formatPairs(state.curve.endSlopes, pointSeparator)],
    ['tension', formatExact(state.curve.tension)],
    ['parametrization', state.curve.parametrization],
    ['alpha', formatExact(state.curve.alpha)],
  ];
  if (state.curve.parametrization === 'custom') settings.push(['knots', state.curve.knots.map(formatExact).join(',')]);
  settings.push(['closed', String(state.curve.closed)], ['panels', state.view.panels.join(',')], ['step', formatStep(state.view.step)]);
  if (state.view.selectedPoint !== null) settings.push(['selected-point', String(state.view.selectedPoint)]);
  if (state.view.selectedInterval !== null) settings.push(['selected-interval', String(state.view.selectedInterval)]);
  const flags = (Object.keys(OVERLAY_FLAGS) as OverlayFlagName[]).filter((name) => state.view.overlays[OVERLAY_FLAGS[name]]);
  settings.push(['overlays', flags.join(',')]);
  const { compare } = state.view.overlays;
  if (compare !== null) settings.push(['compare', formatCompare(compare)]);
  if (state.exercise !== null) settings.push(['exercise', formatExercise(state.exercise)]);
  if (state.view.present) settings.push(['present', 'true']);
  // The family of issue 15, written only where it differs from the defaults, so that the links of
  // the course's three methods stay as they were.
  if (state.curve.mode !== DEFAULT_CURVE.mode) settings.push(['mode', state.curve.mode]);
  if (state.curve.continuity !== DEFAULT_CURVE.continuity) settings.push(['continuity', formatExact(state.curve.continuity)]);
  if (state.curve.bias !== DEFAULT_CURVE.bias) settings.push(['bias', formatExact(state.curve.bias)]);
  const shapes = formatKnotShapes(state.curve.knotShapes, pointSeparator);
  if (shapes !== '') settings.push(['knot-shapes', shapes]);
  if (state.view.formsUbar !== DEFAULT_FORMS_UBAR) settings.push(['forms-ubar', formatExact(state.view.formsUbar)]);
  settings.push(...bsplineSettings(state.curve.bspline));
  if (state.view.bsplineAt !== DEFAULT_BSPLINE_AT) settings.push(['bspline-at', formatExact(state.view.bsplineAt)]);
  return settings;
}

/**
 * The B-spline's settings, only where they differ from the defaults: "bspline=degree,kind",
 * and the custom knots and the weights, where there are any, as lists of numbers; interpolate
 * mode as "bspline-interpolate=natural" (or clamped, not-a-knot; "off", the default, is not written).
 */
function bsplineSettings(settings: BSplineSettings): Setting[] {
  const written: Setting[] = [];
  const { degree, kind } = settings;
  if (degree !== DEFAULT_BSPLINE.degree || kind !== DEFAULT_BSPLINE.kind) written.push(['bspline', `${degree},${kind}`]);
  if (settings.knots.length > 0) written.push(['bspline-knots', settings.knots.map(formatExact).join(',')]);
  if (settings.weights.length > 0) written.push(['bspline-weights', settings.weights.map(formatExact).join(',')]);
  if (settings.interpolate !== null) written.push(['bspline-interpolate', settings.interpolate]);
  return written;
}

/** The settings of a state whose exercise draws its own curve and must not name its settings: the exercise (and presentation mode). */
function exerciseOnly(exercise: ExerciseState, present: boolean): Setting[] {
  const settings: Setting[] = [['exercise', formatExercise(exercise)]];
  if (present) settings.push(['present', 'true']);
  return settings;
}

/** The settings of a state with an assignment: the assignment (and presentation mode); never the student's progress or name. */
function assignmentOnly(assignment: AssignmentState, present: boolean): Setting[] {
  const settings: Setting[] = [['assignment', formatAssignmentText(assignment)]];
  if (present) settings.push(['present', 'true']);
  return settings;
}

/** The knots' own shapes as "i,t,c,b" for each knot that has one, e.g. "1,0.5,0,0;3,0,-1,0.25". */
function formatKnotShapes(shapes: CurveState['knotShapes'], separator: PointSeparator): string {
  return shapes
    .flatMap((shape, knot) => (shape === null ? [] : [[knot, shape.tension, shape.continuity, shape.bias].map(formatExact).join(',')]))
    .join(separator);
}

/** The hash of a link to `state`: "#v=1&check=...&points=...". */
export function encodeHash(state: EditorState): string {
  const body = encodeSettings(state)
    .map(([name, value]) => `${name}=${value}`)
    .join('&');
  return `#${VERSION_KEY}=${HASH_VERSION}&${CHECK_KEY}=${checksum(body)}&${body}`;
}

/** A number in its shortest round-trip form (parsing it gives back the same double); -0 keeps its sign. */
export function formatExact(value: number): string {
  return Object.is(value, -0) ? '-0' : String(value);
}

function formatPairs(pairs: readonly Vec2[], separator: PointSeparator): string {
  return pairs.map(([x, y]) => `${formatExact(x)},${formatExact(y)}`).join(separator);
}

/** Compare's curve as "family,end,parametrization", or "uniform-b-spline". */
function formatCompare(compare: NonNullable<Overlays['compare']>): string {
  return isBSplineCompare(compare) ? compare.curve : [compare.family, compare.end, compare.parametrization].join(',');
}

/**
 * An exercise as "kind,seed,attempts", e.g. "coefficient,7,3", and ",target" after them when the
 * instructor names one, e.g. "system-row,12,4,2" (what it asks and how often; never its progress).
 */
export function formatExercise(exercise: Pick<ExerciseState, 'kind' | 'seed' | 'attemptsAllowed' | 'at'>): string {
  return formatExerciseText(exercise);
}

function formatStep(step: ViewState['step']): string {
  const parts = [String(step.stage), String(step.index)];
  if (step.ubar !== undefined) parts.push(formatExact(step.ubar));
  return parts.join(',');
}

/**
 * 32-bit FNV-1a of the UTF-16 code units of `text`, as 8 hex digits:
 * h_0 = 2166136261, h_{k+1} = (h_k XOR c_k) * 16777619 mod 2^32.
 */
function checksum(text: string): string {
  let hash = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    hash ^= text.charCodeAt(i);
    hash = Math.imul(hash, 0x01000193) >>> 0;
  }
  return hash.toString(16).padStart(CHECK_DIGITS, '0');
}

// ---------------------------------------------------------------------------------------------
// Decoding

/** Reads a link's hash ("#..." or without the "#") into a state built on DEFAULT_STATE. */
export function decodeHash(hash: string): DecodeResult {
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  if (text.length > MAX_HASH_LENGTH) {
    return fail('url.tooLong', { length: text.length, max: MAX_HASH_LENGTH });
  }
  const entries = new Map<string, string>();
  const order: string[] = [];
  for (const part of text.split('&')) {
    if (part === '') continue;
    const equals = part.indexOf('=');
    if (equals < 0) return fail('url.notNameValue', { part: quote(part) });
    const rawName = part.slice(0, equals);
    const rawValue = part.slice(equals + 1);
    let name: string;
    let value: string;
    try {
      name = decodeURIComponent(rawName);
      value = decodeURIComponent(rawValue);
    } catch {
      return fail('url.brokenEscape', { part: quote(part) });
    }
    if (entries.has(name)) return fail('url.linkSettingTwice', { name: quote(name) });
    entries.set(name, value);
    order.push(name);
  }
  const version = entries.get(VERSION_KEY);
  if (version !== undefined) {
    if (!/^\d{1,9}$/.test(version) || Number(version) < 1) return fail('url.unknownVersion', { version: quote(version) });
    if (Number(version) > HASH_VERSION) {
      return fail('url.newerVersion', { version: String(Number(version)), known: String(HASH_VERSION) });
    }
  }
  const settings = order
    .filter((name) => name !== VERSION_KEY && name !== CHECK_KEY && name !== LANGUAGE_KEY)
    .map((name): readonly [string, string] => [name, entries.get(name) ?? '']);
  const expected = entries.get(CHECK_KEY);
  if (expected !== undefined && checksum(settings.map(([name, value]) => `${name}=${value}`).join('&')) !== expected.toLowerCase()) {
    return fail('url.checkMismatch');
  }
  return decodeSettings(settings, DEFAULT_STATE);
}

/**
 * Applies `settings` (name, text) to `base`: every named setting is validated and replaces its
 * field; settings not named keep `base`'s values, except that knots of a non-custom
 * parametrization follow the point count and selections beyond the points are cleared.
 */
export function decodeSettings(settings: Iterable<readonly [string, string]>, base: EditorState): DecodeResult {
  const given = new Map<SettingName, string>();
  for (const [name, value] of settings) {
    if (!isSettingName(name)) {
      const nearest = nearestName(name, SETTING_NAMES);
      return nearest === null
        ? fail('url.unknownSetting', { name: quote(name), known: SETTING_NAMES.join(', ') })
        : fail('url.unknownSettingNear', { name: quote(name), nearest });
    }
    if (given.has(name)) return fail('url.settingTwice', { name: quote(name) });
    if (value.length > MAX_HASH_LENGTH)
      return fail('url.settingTooLong', { name: quote(name), length: value.length, max: MAX_HASH_LENGTH });
    given.set(name, value);
  }
  try {
    return { ok: true, state: applySettings(given, base) };
  } catch (error) {
    if (error instanceof SettingError) return { ok: false, message: error.message, reason: error.reason };
    throw error;
  }
}

/** A validation failure inside applySettings, turned into a DecodeResult by decodeSettings. */
class SettingError extends Error {
  readonly reason: Message;

  constructor(reason: Message) {
    super(english.say(reason));
    this.reason = reason;
  }
}

/** A SettingError with the catalogue's message `key` about setting `name`. */
function settingError(key: MessageKey, name: SettingName, params: MessageParams = {}): SettingError {
  return new SettingError(message(key, { name: message('format.quoted', { text: name }), ...params }));
}

/**
 * `base` with the settings `given` applied; a part none of whose fields changes is `base`'s own
 * object (so that a link or an attribute that changes only the view costs no solve).
 */
function applySettings(given: ReadonlyMap<SettingName, string>, base: EditorState): EditorState {
  const read = <T>(name: SettingName, parse: (text: string, name: SettingName) => T, fallback: T): T => {
    const text = given.get(name);
    return text === undefined ? fallback : parse(text, name);
  };
  const was = base.curve;
  const points = read('points', parsePoints, was.points);
  const closed = read('closed', parseBoolean, was.closed);
  const parametrization = read('parametrization', (text, name) => parseEnum(text, name, PARAMETRIZATIONS), was.parametrization);
  const knotCount = closed ? points.length + 1 : points.length;
  const intervalCount = closed ? points.length : Math.max(points.length - 1, 0);

  let knots = read('knots', parseNumberList, was.knots);
  if (knots.length !== knotCount) {
    if (given.has('knots') || parametrization === 'custom') {
      const shape = message(closed ? 'url.shape.closed' : 'url.shape.open', { count: points.length });
      throw settingError('url.knotCount', 'knots', { needed: knotCount, shape, got: knots.length });
    }
    knots = Array.from({ length: knotCount }, (_, i) => i);
  }
  const curve: CurveState = {
    points,
    closed,
    family: read('method', (text, name) => parseEnum(text, name, FAMILIES), was.family),
    tension: read('tension', (text, name) => parseUnitInterval(text, name, TENSION_SUBJECT), was.tension),
    end: read('end', (text, name) => parseEnum(text, name, END_CONDITIONS), was.end),
    endSlopes: read('end-slopes', parseEndSlopes, was.endSlopes),
    parametrization,
    alpha: read('alpha', (text, name) => parseUnitInterval(text, name, ALPHA_SUBJECT), was.alpha),
    knots,
    mode: read('mode', (text, name) => parseEnum(text, name, CURVE_MODES), was.mode),
    continuity: read('continuity', (text, name) => parseSignedUnitInterval(text, name, CONTINUITY_SUBJECT), was.continuity),
    bias: read('bias', (text, name) => parseSignedUnitInterval(text, name, BIAS_SUBJECT), was.bias),
    knotShapes: read('knot-shapes', (text, name) => parseKnotShapes(text, name, points.length), was.knotShapes),
    bspline: sameOr(was.bspline, {
      ...read('bspline', parseBSpline, { degree: was.bspline.degree, kind: was.bspline.kind }),
      knots: read('bspline-knots', parseNumberList, was.bspline.knots),
      weights: read('bspline-weights', parseWeights, was.bspline.weights),
      interpolate: read('bspline-interpolate', parseBSplineInterpolate, was.bspline.interpolate),
    }),
  };

  const view = base.view;
  const compareText = given.get('compare');
  const flags = read('overlays', parseOverlayFlags, null);
  const overlays: Overlays = {
    comb: flags === null ? view.overlays.comb : flags.has('comb'),
    locality: flags === null ? view.overlays.locality : flags.has('locality'),
    slopeInspector: flags === null ? view.overlays.slopeInspector : flags.has('slope-inspector'),
    arcLength: flags === null ? view.overlays.arcLength : flags.has('arc-length'),
    compare: compareText === undefined ? view.overlays.compare : parseCompare(compareText),
  };
  const nextView: ViewState = {
    selectedPoint: readSelection(given, 'selected-point', view.selectedPoint, points.length),
    selectedInterval: readSelection(given, 'selected-interval', view.selectedInterval, intervalCount),
    panels: read('panels', parsePanels, view.panels),
    step: read('step', parseStep, view.step),
    overlays: sameOr(view.overlays, overlays),
    present: read('present', parseBoolean, view.present),
    formsUbar: read('forms-ubar', (text, name) => parseUnitInterval(text, name), view.formsUbar),
    bsplineAt: read('bspline-at', (text, name) => parseUnitInterval(text, name), view.bsplineAt),
  };

  return sameOr(base, {
    curve: sameOr(was, curve),
    view: sameOr(view, nextView),
    ...exerciseAndAssignment(given, base),
  });
}

/** The B-spline's degrees as the setting names them. */
const BSPLINE_DEGREES = Array.from({ length: MAX_BSPLINE_DEGREE - MIN_BSPLINE_DEGREE + 1 }, (_, i) => String(MIN_BSPLINE_DEGREE + i));

/** "degree,kind", e.g. "3,clamped" (the kind may be left out). */
function parseBSpline(text: string, name: SettingName): Pick<BSplineSettings, 'degree' | 'kind'> {
  const [degreeText = '', kindText = DEFAULT_BSPLINE.kind, ...rest] = text.split(',');
  if (rest.length > 0) throw settingError('url.notOneOf', name, { known: 'degree,kind', value: quote(text) });
  return { degree: Number(parseEnum(degreeText, name, BSPLINE_DEGREES)), kind: parseEnum(kindText, name, KNOT_KINDS) };
}

/** The names of bspline-interpolate: the points as control points, or the end condition of the interpolating cubic. */
const BSPLINE_INTERPOLATE_NAMES = [BSPLINE_INTERPOLATE_OFF, ...BSPLINE_ENDS] as const;

/** "off" (the points are control points), or interpolate mode's end condition. */
function parseBSplineInterpolate(text: string, name: SettingName): BSplineEnd | null {
  const value = parseEnum(text, name, BSPLINE_INTERPOLATE_NAMES);
  return value === BSPLINE_INTERPOLATE_OFF ? null : value;
}

/** The weights, each a number greater than 0. */
function parseWeights(text: string, name: SettingName): number[] {
  const weights = parseNumberList(text, name);
  const bad = weights.find((w) => !(w > 0));
  if (bad !== undefined) throw settingError('url.weightNotPositive', name, { value: quote(String(bad)) });
  return weights;
}

/** A number from -1 to 1: a continuity or bias, which `subject` names for the shared sentence. */
function parseSignedUnitInterval(text: string, name: SettingName, subject: Message): number {
  const value = parseNumber(text, name);
  if (value < SIGNED_UNIT_RANGE.min || value > SIGNED_UNIT_RANGE.max) throw new SettingError(outsideSignedUnitRangeMessage(subject, text));
  return value;
}

/** "i,t,c,b" entries separated by ";" or white space, each knot i below `pointCount` at most once. */
function parseKnotShapes(text: string, name: SettingName, pointCount: number): (KnotShape | null)[] {
  const trimmed = text.trim();
  const shapes: (KnotShape | null)[] = [];
  if (trimmed === '') return shapes;
  for (const entry of trimmed.split(/[\s;]+/)) {
    const match = /^(\d{1,9}),([^,]*),([^,]*),([^,]*)$/.exec(entry);
    if (match === null) throw settingError('url.knotShapeShape', name, { value: quote(entry) });
    const knot = Number(match[1]);
    if (knot >= pointCount) throw settingError('url.knotShapeRange', name, { knot: String(knot), count: pointCount });
    if (shapes[knot] != null) throw settingError('url.knotShapeTwice', name, { knot: String(knot) });
    while (shapes.length < knot) shapes.push(null);
    shapes[knot] = {
      tension: parseUnitInterval(match[2] ?? '', name, atKnotSubject(KNOT_TENSION_SUBJECT, knot)),
      continuity: parseSignedUnitInterval(match[3] ?? '', name, atKnotSubject(CONTINUITY_SUBJECT, knot)),
      bias: parseSignedUnitInterval(match[4] ?? '', name, atKnotSubject(BIAS_SUBJECT, knot)),
    };
  }
  return shapes;
}

function isSettingName(name: string): name is SettingName {
  return (SETTING_NAMES as readonly string[]).includes(name);
}

/** A decimal number: optional sign, digits with an optional point, optional exponent. */
const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
const INDEX = /^\d{1,9}$/;

/**
 * A finite number written in decimal ("1e400", "NaN", "0x1" are refused) and, where it is one of
 * the values every entry limits (`subject` names it: "x of P3", "knot u2"), within ±MAX_MAGNITUDE,
 * refused with the sentence of core/limits.ts.
 */
function parseNumber(text: string, name: SettingName, subject: Message | null = null): number {
  if (!DECIMAL.test(text)) throw settingError('url.notANumber', name, { value: quote(text) });
  const value = Number(text);
  if (!Number.isFinite(value)) throw settingError('url.numberTooLarge', name, { value: quote(text) });
  if (subject !== null && !isWithinLimit(value)) throw new SettingError(beyondLimitMessage(subject, text));
  return value;
}

/** A number from 0 to 1: the tension, α (`subject` names it for the shared sentence) or ū. */
function parseUnitInterval(text: string, name: SettingName, subject: Message | null = null): number {
  const value = parseNumber(text, name);
  if (value < UNIT_RANGE.min || value > UNIT_RANGE.max) {
    throw subject === null
      ? settingError('url.notUnit', name, { value: quote(text) })
      : new SettingError(outsideUnitRangeMessage(subject, text));
  }
  return value;
}

/** "x,y", the `index`th pair of a list, whose coordinates `subjectOf(index, axis)` names. */
function parsePair(text: string, name: SettingName, index: number, subjectOf: (index: number, axis: 0 | 1) => Message): Vec2 {
  const parts = text.split(',');
  if (parts.length !== 2) throw settingError('url.notAPair', name, { value: quote(text) });
  return [parseNumber(parts[0] ?? '', name, subjectOf(index, 0)), parseNumber(parts[1] ?? '', name, subjectOf(index, 1))];
}

/** Pairs "x,y" separated by ";" or white space; "" is no pairs. */
function parsePairList(text: string, name: SettingName, subjectOf: (index: number, axis: 0 | 1) => Message): Vec2[] {
  const trimmed = text.trim();
  return trimmed === '' ? [] : trimmed.split(/[\s;]+/).map((pair, index) => parsePair(pair, name, index, subjectOf));
}

function parsePoints(text: string, name: SettingName): Vec2[] {
  const trimmed = text.trim();
  // Count first, so that a list far too long is refused before its numbers are parsed.
  const count = trimmed === '' ? 0 : trimmed.split(/[\s;]+/).length;
  if (count > MAX_POINTS) throw settingError('url.tooManyPoints', name, { count, max: MAX_POINTS });
  return parsePairList(trimmed, name, pointSubject);
}

function parseEndSlopes(text: string, name: SettingName): readonly [Vec2, Vec2] {
  const pairs = parsePairList(text, name, endSlopeSubject);
  const [start, end] = pairs;
  if (pairs.length !== 2 || start === undefined || end === undefined) {
    throw settingError('url.endSlopeCount', name, { got: pairs.length });
  }
  return [start, end];
}

/** Numbers separated by commas, ";" or white space; "" is none. */
function parseNumberList(text: string, name: SettingName): number[] {
  const trimmed = text.trim();
  if (trimmed === '') return [];
  const parts = trimmed.split(/[\s,;]+/);
  if (parts.length > MAX_POINTS + 1) throw settingError('url.tooManyValues', name, { count: parts.length, max: MAX_POINTS + 1 });
  return parts.map((part, index) => parseNumber(part, name, knotSubject(index)));
}

/** "true", "1" or "" (an attribute present without a value) are true; "false" and "0" false. */
function parseBoolean(text: string, name: SettingName): boolean {
  const normalized = text.trim().toLowerCase();
  if (normalized === '' || normalized === 'true' || normalized === '1') return true;
  if (normalized === 'false' || normalized === '0') return false;
  throw settingError('url.notBoolean', name, { value: quote(text) });
}

function parseEnum<T extends string>(text: string, name: SettingName, values: readonly T[]): T {
  const value = values.find((candidate) => candidate === text.trim());
  if (value === undefined) throw settingError('url.notOneOf', name, { known: values.join(', '), value: quote(text) });
  return value;
}

/** Distinct names from `values`, separated by commas or white space; "" is none. */
function parseNameSet<T extends string>(text: string, name: SettingName, values: readonly T[]): T[] {
  const trimmed = text.trim();
  if (trimmed === '') return [];
  const names = trimmed.split(/[\s,]+/).map((part) => parseEnum(part, name, values));
  const repeated = names.find((value, i) => names.indexOf(value) !== i);
  if (repeated !== undefined) throw settingError('url.namedTwice', name, { value: quote(repeated) });
  return names;
}

function parsePanels(text: string, name: SettingName): PanelName[] {
  return parseNameSet(text, name, ALL_PANELS);
}

function parseOverlayFlags(text: string, name: SettingName): Set<OverlayFlagName> {
  return new Set(parseNameSet(text, name, Object.keys(OVERLAY_FLAGS) as OverlayFlagName[]));
}

/** "family,end,parametrization" of the second curve, or "uniform-b-spline". */
function parseCompare(text: string): Overlays['compare'] {
  const name: SettingName = 'compare';
  if (text.trim() === BSPLINE_COMPARE.curve) return BSPLINE_COMPARE;
  const parts = text.trim().split(',');
  if (parts.length !== 3) throw settingError('url.compareShape', name, { value: quote(text) });
  const [family = '', end = '', parametrization = ''] = parts;
  return {
    family: parseEnum(family, name, FAMILIES),
    end: parseEnum(end, name, END_CONDITIONS),
    parametrization: parseEnum(parametrization, name, PARAMETRIZATIONS),
  };
}

/**
 * "kind,seed", "kind,seed,attempts" or "kind,seed,attempts,target" (core/exercise-text.ts's
 * readExerciseText): the core checks a target against the seed's curve when it starts. The
 * exercise starts afresh: its progress is not part of a link.
 */
function parseExercise(text: string, name: SettingName): ExerciseState {
  const read = readExerciseText(text, message('format.quoted', { text: name }));
  if (!read.ok) throw new SettingError(read.reason);
  return { ...read.value, progress: null };
}

/**
 * An assignment (core/exercise-text.ts's readAssignmentText: items as exercises separated by ";",
 * and the optional "weights:…" and "per-student"), opened on its first item; its progress is not
 * part of a link (the app finds it where it was kept).
 */
function parseAssignment(text: string, name: SettingName): AssignmentState {
  const read = readAssignmentText(text, name);
  if (!read.ok) throw new SettingError(read.reason);
  return assignmentOf(read.value);
}

/**
 * The exercise and the assignment `given` names: an assignment opens on its first item (its
 * exercise); a link names one or the other, never both.
 */
function exerciseAndAssignment(given: ReadonlyMap<SettingName, string>, base: EditorState): Pick<EditorState, 'exercise' | 'assignment'> {
  const assignmentText = given.get('assignment');
  const exerciseText = given.get('exercise');
  if (assignmentText === undefined) {
    const exercise = exerciseText === undefined ? base.exercise : parseExercise(exerciseText, 'exercise');
    return { exercise, assignment: exerciseText === undefined ? base.assignment : null };
  }
  if (exerciseText !== undefined)
    throw new SettingError(message('url.assignmentAndExercise', { assignment: quote('assignment'), exercise: quote('exercise') }));
  const assignment = parseAssignment(assignmentText, 'assignment');
  return { assignment, exercise: currentExercise(assignment) };
}

/** "stage", "stage,index" or "stage,index,ū": stage 1..PIPELINE_STEPS, index 0.., ū in [0, 1]. */
function parseStep(text: string, name: SettingName): ViewState['step'] {
  const parts = text.trim().split(',');
  const [stageText = '', indexText = '0', ubarText] = parts;
  if (parts.length > 3 || !INDEX.test(stageText) || !INDEX.test(indexText)) {
    throw settingError('url.stepShape', name, { value: quote(text) });
  }
  const stage = Number(stageText);
  const index = Number(indexText);
  if (stage < 1 || stage > PIPELINE_STEPS)
    throw settingError('url.stageRange', name, { stage: String(stage), last: String(PIPELINE_STEPS) });
  if (index > MAX_STEP_INDEX) throw settingError('url.subStepRange', name, { index: String(index), max: String(MAX_STEP_INDEX) });
  return ubarText === undefined ? { stage, index } : { stage, index, ubar: parseUnitInterval(ubarText, name) };
}

/** A selection given by `name` (a point or interval index below `count`), else `base`'s if still in range. */
function readSelection(given: ReadonlyMap<SettingName, string>, name: SettingName, base: number | null, count: number): number | null {
  const text = given.get(name);
  if (text === undefined) return base !== null && base < count ? base : null;
  const trimmed = text.trim();
  if (!INDEX.test(trimmed)) throw settingError('url.notWhole', name, { value: quote(text) });
  const index = Number(trimmed);
  if (index >= count)
    throw settingError('url.selectionRange', name, { index: String(index), count: String(count), last: String(count - 1) });
  return index;
}

/**
 * `text` cut short (core/limits.ts's echo), its control characters escaped as in JSON, in the
 * language's quotation marks (`format.quoted`); shown with textContent, never as markup.
 */
function quote(text: string): Message {
  return message('format.quoted', { text: JSON.stringify(echo(text)).slice(1, -1) });
}

function fail(key: MessageKey, params?: MessageParams): DecodeResult {
  const reason = message(key, params);
  return { ok: false, message: english.say(reason), reason };
}
