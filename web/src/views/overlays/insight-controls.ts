/**
 * The insight controls under the canvas, one row: the toggles of the teaching overlays (curvature
 * comb, locality, slope inspector, arc length) in one menu (ui/menu.ts), the compare menu (a second curve with another parametrization or
 * method), the presets, and the slope inspector's numbers written out. Toggles are view settings
 * (no undo step); a preset is an edit (one undo step). In an exercise (context.locked) the presets,
 * which change the method, and the compare menu, which shows the curve of another method, are
 * disabled and hidden.
 */

import { METHOD_ROWS } from '../../core/methods';
import type { Parametrization, Vec2 } from '../../core/types';
import type { MessageKey, Translator } from '../../messages';
import { exerciseIsOpen } from '../../state/exercise';
import { applyPreset, PRESETS, type Preset } from '../../state/presets';
import { setOverlays } from '../../state/settings';
import {
  BSPLINE_COMPARE,
  type CurveFamily,
  type CurveState,
  type EditorState,
  type EndCondition,
  isBSplineCompare,
  type Overlays,
} from '../../state/state';
import { element, setProperty, setText } from '../../ui/cells';
import { errorSentence } from '../../ui/error-text';
import { formatNumber } from '../../ui/format';
import { menu } from '../../ui/menu';
import { FAMILY_NAMES, KNOTS_NAMES, methodName, PARAMETRIZATION_NAMES } from '../../ui/names';
import { overlayPalette } from '../../ui/palette';
import { subscriptDigits } from '../../ui/tex';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';
import { comparedLabel } from './compare';
import { compareSlopes } from './slope-comparison';
import { INSPECTED_SLOPES } from './slope-inspector';

type Toggle = 'comb' | 'locality' | 'slopeInspector' | 'arcLength';

const TOGGLES: readonly (readonly [Toggle, MessageKey, MessageKey])[] = [
  ['comb', 'insight.comb', 'insight.combHint'],
  ['locality', 'insight.locality', 'insight.localityHint'],
  ['slopeInspector', 'insight.slopeInspector', 'insight.slopeInspectorHint'],
  ['arcLength', 'insight.arcLength', 'insight.arcLengthHint'],
];

/** The overlays menu's icon (decoration beside its name). */
const OVERLAYS_ICON = '◎';
const NO_COMPARE = 'none';
const PRESET_PROMPT = '';

/** The compare menu's value for a second curve. */
function compareValue(compare: Overlays['compare']): string {
  if (compare === null) return NO_COMPARE;
  return isBSplineCompare(compare) ? compare.curve : `${compare.family}|${compare.end}|${compare.parametrization}`;
}

function parseCompareValue(value: string): Overlays['compare'] {
  if (value === NO_COMPARE) return null;
  if (value === BSPLINE_COMPARE.curve) return BSPLINE_COMPARE;
  const [family, end, parametrization] = value.split('|') as [CurveFamily, EndCondition, Parametrization];
  return { family, end, parametrization };
}

/**
 * The menu entries for a state: the other parametrizations (same method), then the other methods
 * (same knots), then the approximating uniform cubic B-spline.
 */
function compareOptions(
  t: Translator,
  state: EditorState,
): { readonly group: string; readonly options: readonly (readonly [string, string])[] }[] {
  const parametrizations: Parametrization[] = ['uniform', 'chordal', 'centripetal'];
  // Every method of the registry; those of a function y(x) only in function mode (where the knots
  // are the x values, so there are no other knots to compare).
  const methods: (readonly [CurveFamily, EndCondition])[] = METHOD_ROWS.filter(
    (row) => !row.functionsOnly || state.curve.mode === 'function',
  ).map((row) => [row.family, row.end ?? state.curve.end] as const);
  return [
    ...(state.curve.mode === 'function'
      ? []
      : [
          {
            group: t('insight.sameMethod', { method: methodName(t, state.curve.family, state.curve.end) }),
            options: parametrizations
              .filter((p) => p !== state.curve.parametrization)
              .map(
                (parametrization) =>
                  [
                    compareValue({ family: state.curve.family, end: state.curve.end, parametrization }),
                    t(KNOTS_NAMES[parametrization]),
                  ] as const,
              ),
          },
        ]),
    {
      group: t('insight.sameKnots', { knots: t(PARAMETRIZATION_NAMES[state.curve.parametrization]) }),
      options: methods
        .filter(([family, end]) => family !== state.curve.family || (family === 'natural' && end !== state.curve.end))
        .map(
          ([family, end]) =>
            [
              compareValue({ family, end, parametrization: state.curve.parametrization }),
              family === 'natural' ? methodName(t, family, end) : t(FAMILY_NAMES[family]),
            ] as const,
        ),
    },
    { group: t('insight.otherCurve'), options: [[compareValue(BSPLINE_COMPARE), t('compare.bspline')]] },
  ];
}

export const createInsightControls: ViewFactory = (root, context) => new InsightControls(root, context);

class InsightControls implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #checks = new Map<Toggle, HTMLInputElement>();
  readonly #compare: HTMLSelectElement;
  readonly #compareNote: HTMLElement;
  readonly #presets: HTMLSelectElement;
  readonly #presetNote: HTMLElement;
  readonly #inspector: HTMLElement;
  #compareMenuKey = '';
  #inspectorKey = '';
  /** The preset applied last and the points it set: its description shows until they change. */
  #applied: { readonly preset: Preset; readonly points: CurveState['points'] } | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    this.#context = context;
    const { t } = context;
    const toggles = TOGGLES.map(([key, label, hint]) => {
      const input = element('input', null);
      input.type = 'checkbox';
      input.dataset.testid = `overlay-${key}`;
      input.addEventListener('change', () => this.#setOverlay({ [key]: input.checked }));
      this.#checks.set(key, input);
      const control = element('label', 'sl-insight__toggle', input, ` ${t(label)}`);
      control.title = t(hint);
      return control;
    });

    this.#compare = element('select', null);
    this.#compare.dataset.testid = 'overlay-compare';
    this.#compare.addEventListener('change', () => this.#setOverlay({ compare: parseCompareValue(this.#compare.value) }));
    const compare = element('label', 'sl-insight__control', `${t('insight.compareWith')} `, this.#compare);
    this.#compareNote = element('span', 'sl-insight__note');
    this.#compareNote.setAttribute('role', 'status');
    compare.hidden = context.locked;
    this.#compare.disabled = context.locked;

    this.#presets = element('select', null);
    this.#presets.dataset.testid = 'presets';
    this.#presets.append(
      new Option(t('insight.choosePreset'), PRESET_PROMPT),
      ...PRESETS.map((preset) => new Option(t(preset.name), preset.id)),
    );
    this.#presets.addEventListener('change', () => this.#applyPreset(this.#presets.value));
    // The menu's prompt ("Choose a classic case…") says what it is: its name is for screen readers only.
    const presetControl = element(
      'label',
      'sl-insight__control sl-insight__presets',
      element('span', 'sl-visually-hidden', t('insight.presets')),
      this.#presets,
    );
    presetControl.hidden = context.locked;
    this.#presets.disabled = context.locked;
    this.#presetNote = element('p', 'sl-insight__preset-note');
    this.#presetNote.hidden = true;

    this.#inspector = element('div', 'sl-insight__inspector');
    this.#inspector.dataset.testid = 'slope-inspector';
    // Its lines scroll in a few rows of their own on a wide layout: focusable, so that the keyboard scrolls them.
    this.#inspector.tabIndex = 0;
    this.#inspector.hidden = true;

    const overlays = menu(OVERLAYS_ICON, t('insight.overlays'), ...toggles);
    overlays.dataset.testid = 'overlays-menu';
    const bar = element('div', 'sl-insight__bar', overlays, compare, this.#compareNote, presetControl);
    const section = element('section', 'sl-insight', bar, this.#presetNote, this.#inspector);
    section.setAttribute('aria-label', t('insight.label'));
    section.dataset.testid = 'insight';
    root.replaceChildren(section);
  }

  render(frame: Frame): void {
    const { state } = frame;
    // The slope inspector and compare would show an open exercise's slopes or method.
    const withheld = exerciseIsOpen(state.exercise);
    this.#root.hidden = withheld;
    if (withheld) return;
    for (const [key, input] of this.#checks) input.checked = state.view.overlays[key];
    this.#renderCompare(frame);
    this.#renderPresetNote(state);
    this.#renderInspector(frame);
  }

  destroy(): void {
    this.#root.replaceChildren();
  }

  #setOverlay(change: Partial<Overlays>): void {
    this.#context.store.update((state) => setOverlays(state, change), { history: false });
  }

  #applyPreset(id: string): void {
    const preset = PRESETS.find((candidate) => candidate.id === id);
    this.#presets.value = PRESET_PROMPT;
    if (preset === undefined) return;
    this.#applied = { preset, points: preset.points };
    this.#context.store.update((state) => applyPreset(state, preset));
  }

  #renderCompare(frame: Frame): void {
    const { state } = frame;
    const { t } = this.#context;
    const groups = compareOptions(t, state);
    const current = compareValue(state.view.overlays.compare);
    const menuKey = JSON.stringify([groups, current]);
    if (menuKey !== this.#compareMenuKey) {
      this.#compareMenuKey = menuKey;
      const listed = groups.some(({ options }) => options.some(([value]) => value === current));
      const extra = state.view.overlays.compare !== null && !listed ? [new Option(comparedLabel(t, state), current)] : [];
      this.#compare.replaceChildren(
        new Option(t('insight.compareNothing'), NO_COMPARE),
        ...extra,
        ...groups.map(({ group, options }) => {
          const optgroup = element('optgroup', null);
          optgroup.label = group;
          optgroup.append(...options.map(([value, label]) => new Option(label, value)));
          return optgroup;
        }),
      );
      this.#compare.value = current;
    }
    const curve = frame.compare;
    setText(
      this.#compareNote,
      curve === null || curve.error === null ? '' : t('insight.compareError', { reason: errorSentence(t, curve.error) }),
    );
  }

  #renderPresetNote(state: EditorState): void {
    const applied = this.#applied;
    const showing = applied !== null && applied.points === state.curve.points;
    setProperty(this.#presetNote, 'hidden', !showing);
    const { t } = this.#context;
    setText(
      this.#presetNote,
      showing ? t('insight.presetNote', { name: t(applied.preset.name), description: t(applied.preset.description) }) : '',
    );
  }

  /** The slope inspector's numbers at the selected knot, with the colours of its arrows. */
  #renderInspector(frame: Frame): void {
    const { state } = frame;
    const knot = state.view.selectedPoint;
    const on = state.view.overlays.slopeInspector;
    setProperty(this.#inspector, 'hidden', !on);
    if (!on) return;
    const comparison = knot === null ? null : compareSlopes(frame.solvedCurve.points, frame.solution, knot);
    const key = JSON.stringify([knot, comparison, frame.solvedCurve.family, frame.solvedCurve.end]);
    if (key === this.#inspectorKey) return;
    this.#inspectorKey = key;
    const { t } = this.#context;
    if (knot === null || comparison === null) {
      this.#inspector.replaceChildren(element('p', null, t('insight.selectPoint')));
      return;
    }
    const point = (index: number): string => `P${subscriptDigits(index)}`;
    const n = frame.solution.pointCount;
    const wrap = (index: number): number => ((index % n) + n) % n;
    const pair = (value: Vec2): string => t('format.pair', { x: formatNumber(value[0]), y: formatNumber(value[1]) });
    const lines: (string | Node)[][] = [];
    const secants: string[] = [];
    if (comparison.before !== null)
      secants.push(
        `v${subscriptDigits(wrap(knot - 1))} = (${point(knot)} − ${point(wrap(knot - 1))}) / h${subscriptDigits(wrap(knot - 1))} = ${pair(comparison.before)}`,
      );
    if (comparison.after !== null)
      secants.push(
        `v${subscriptDigits(knot)} = (${point(wrap(knot + 1))} − ${point(knot)}) / h${subscriptDigits(knot)} = ${pair(comparison.after)}`,
      );
    lines.push([
      secants.length > 1
        ? t('insight.secants', { first: secants[0] ?? '', second: secants[1] ?? '' })
        : t('insight.secant', { secant: secants[0] ?? '' }),
    ]);
    const palette = overlayPalette(this.#root);
    const explanations: Readonly<Record<(typeof INSPECTED_SLOPES)[number]['key'], string>> = {
      average: t('insight.average'),
      catmullRom: t('insight.catmullRom'),
      chord: t('insight.chord', {
        chord: `(${point(wrap(knot + 1))} − ${point(wrap(knot - 1))}) / (h${subscriptDigits(wrap(knot - 1))} + h${subscriptDigits(knot)})`,
      }),
      slope: t('insight.thisCurve', {
        method: methodName(t, frame.solvedCurve.family, frame.solvedCurve.end),
        slope: `m${subscriptDigits(knot)}`,
      }),
    };
    for (const { key: name, color } of INSPECTED_SLOPES) {
      const value = comparison[name];
      if (value === null) continue;
      const swatch = element('span', 'sl-insight__swatch');
      swatch.style.backgroundColor = palette[color];
      lines.push([swatch, `${explanations[name]} = ${pair(value)}`]);
    }
    const summary =
      comparison.average === null
        ? t('insight.endPoint', { point: point(knot) })
        : comparison.spanBefore === comparison.spanAfter
          ? t('insight.sameLength')
          : t('insight.differentLength');
    this.#inspector.replaceChildren(
      element('p', 'sl-insight__inspector-title', t('insight.slopesAt', { point: point(knot) })),
      element('ul', null, ...lines.map((line) => element('li', null, ...line))),
      element('p', null, summary),
    );
  }
}
