/**
 * The controls above the canvas: the method (finite differences, cardinal with its tension and
 * the Catmull-Rom and zigzag presets, natural spline with its end condition), the
 * parametrization (uniform, chordal, centripetal with α, custom), open or closed, and undo, redo
 * and delete; the curve mode (a curve P(u) or a function y(x)) and Kochanek–Bartels's tension,
 * continuity and bias with its cardinal and Catmull-Rom presets. Each is a labelled form element; every change goes through the store.
 *
 * One compact toolbar: the method, the knots and closed in the row; the mode and each method's
 * parameters (tension and its presets, Kochanek–Bartels's sliders, the end condition, α) in one
 * menu beside the method (ui/menu.ts); undo,
 * redo, delete and present as icons with their names, the names shown where the row has room
 * (controls.css). In an
 * exercise (context.locked) every control that changes the curve's method is disabled and hidden:
 * the method, the tension with its presets, the end condition, the parametrization with α, and closed.
 * While an exercise is open (state/exercise.ts) those controls and delete, undo and redo are
 * disabled: the curve is the one the core drew for it. "Which one made this curve" hides them and
 * leaves their values unwritten (they are its answer); "make it so" leaves the tension enabled,
 * and shown even when locked, when its goal is reached by the tension: then the tension stands in
 * the toolbar's row beside the Settings menu, not in it, so the setting asked is in sight and
 * reached by Tab.
 */

import { type CurveFamily, END_CONDITIONS, FAMILIES, familyRow } from '../../core/methods';
import type { MessageKey, Translator } from '../../messages';
import { setClosed, useCustomKnots } from '../../state/curve-edits';
import { editableSetting, exerciseHidesSettings, exerciseIsOpen } from '../../state/exercise';
import { setBias, setContinuity, setCurveMode } from '../../state/family-edits';
import { deletePoint } from '../../state/point-edits';
import { setAlpha, setEndCondition, setFamily, setParametrization, setPresenting, setTension } from '../../state/settings';
import type { EditorState } from '../../state/state';
import { CURVE_MODES, PARAMETRIZATIONS } from '../../state/url';
import { element, setText } from '../../ui/cells';
import { formatNumber } from '../../ui/format';
import { menu } from '../../ui/menu';
import { END_LABELS, FAMILY_LABELS, MODE_LABELS, PARAMETRIZATION_LABELS, pointLabel } from '../../ui/names';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';

/** Each menu's choices in the order of the URL codec's lists, with their labels. */
const FAMILY_CHOICES = FAMILIES.map((family) => [family, FAMILY_LABELS[family]] as const);
const END_CHOICES = END_CONDITIONS.map((end) => [end, END_LABELS[end]] as const);
const PARAMETRIZATION_CHOICES = PARAMETRIZATIONS.map(
  (parametrization) => [parametrization, PARAMETRIZATION_LABELS[parametrization]] as const,
);
const MODE_CHOICES = CURVE_MODES.map((mode) => [mode, MODE_LABELS[mode]] as const);

/** The tension presets of the course: c = 0 is Catmull-Rom, c = 1 gives zero slopes (the zigzag). */
const CATMULL_ROM_TENSION = 0;
const ZIGZAG_TENSION = 1;
/** Slider steps of the tension c and the centripetal exponent α, both in [0, 1]. */
const TENSION_STEP = 0.01;
const ALPHA_STEP = 0.05;

/** Coalesce keys: one slider movement is one undo step. */
const TENSION_GESTURE = 'controls-tension';
const ALPHA_GESTURE = 'controls-alpha';
const CONTINUITY_GESTURE = 'controls-continuity';
const BIAS_GESTURE = 'controls-bias';

/** The toolbar's icons: text glyphs (no image to load), decoration beside each button's name. */
const UNDO_ICON = '↶';
const REDO_ICON = '↷';
const DELETE_ICON = '✕';
const PRESENT_ICON = '▶';
const SETTINGS_ICON = '⚙';

/** Kochanek–Bartels's continuity and bias run from -1 to 1. */
const SIGNED_MIN = -1;

export const createControls: ViewFactory = (root, context) => new Controls(root, context);

class Controls implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #family: HTMLSelectElement;
  readonly #tensionGroup: HTMLElement;
  readonly #tension: HTMLInputElement;
  readonly #tensionValue: HTMLOutputElement;
  readonly #endGroup: HTMLElement;
  readonly #end: HTMLSelectElement;
  readonly #parametrization: HTMLSelectElement;
  readonly #alphaGroup: HTMLElement;
  readonly #alpha: HTMLInputElement;
  readonly #alphaValue: HTMLOutputElement;
  readonly #closed: HTMLInputElement;
  readonly #mode: HTMLSelectElement;
  readonly #functionHidden: readonly HTMLElement[];
  /** The method and mode groups, hidden while the settings are an exercise's answer. */
  readonly #settingGroups: readonly HTMLElement[];
  readonly #shapeGroup: HTMLElement;
  readonly #shapeSliders: readonly (readonly [HTMLInputElement, HTMLOutputElement, (state: EditorState) => number])[];
  /** The menu of the mode and the method's parameters, and the groups it holds (it is hidden when all of them are). */
  readonly #settings: HTMLDetailsElement;
  readonly #settingsGroups: readonly HTMLElement[];
  /** The menu's panel, and the toolbar's row, where the tension stands while an exercise asks for it. */
  readonly #settingsPanel: HTMLElement;
  readonly #form: HTMLFormElement;
  readonly #undo: HTMLButtonElement;
  /** Presentation mode on and off (state.view.present). */
  readonly #present: ActionButton;
  readonly #redo: HTMLButtonElement;
  readonly #delete: ActionButton;
  /** The knots of the last frame, from which "custom" starts. */
  #computedKnots: Float64Array | null = null;
  /** What the last render showed (controlsShown): a frame that changes none of it, as a drag's, writes nothing. */
  #shown: readonly unknown[] = [];

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    this.#context = context;

    const { t } = context;
    this.#family = select(t, FAMILY_CHOICES, (family) => this.#edit((state) => setFamily(state, family)));
    const familyGroup = group('sl-control sl-control--method', labelled(t('controls.method'), this.#family));

    this.#tension = range(TENSION_STEP);
    this.#tension.addEventListener('input', () => {
      const tension = this.#tension.valueAsNumber;
      this.#edit((state) => setTension(state, tension), TENSION_GESTURE);
    });
    this.#tension.addEventListener('change', () => context.store.endGesture());
    this.#tensionValue = element('output', 'sl-control__value');
    this.#tensionGroup = group(
      'sl-control sl-control--tension',
      labelled(t('controls.tension'), this.#tension, this.#tensionValue),
      presetButton(t('controls.catmullRom'), () => this.#edit((state) => setTension(state, CATMULL_ROM_TENSION))),
      presetButton(t('controls.zigzag'), () => this.#edit((state) => setTension(state, ZIGZAG_TENSION))),
    );

    this.#end = select(t, END_CHOICES, (end) => this.#edit((state) => setEndCondition(state, end)));
    this.#endGroup = group('sl-control', labelled(t('controls.end'), this.#end));

    this.#parametrization = select(t, PARAMETRIZATION_CHOICES, (parametrization) =>
      this.#edit((state) =>
        parametrization === 'custom' ? useCustomKnots(state, this.#computedKnots) : setParametrization(state, parametrization),
      ),
    );
    const parametrizationGroup = group('sl-control', labelled(t('controls.knots'), this.#parametrization));

    this.#alpha = range(ALPHA_STEP);
    this.#alpha.addEventListener('input', () => {
      const alpha = this.#alpha.valueAsNumber;
      this.#edit((state) => setAlpha(state, alpha), ALPHA_GESTURE);
    });
    this.#alpha.addEventListener('change', () => context.store.endGesture());
    this.#alphaValue = element('output', 'sl-control__value');
    this.#alphaGroup = group('sl-control', labelled(t('controls.alpha'), this.#alpha, this.#alphaValue));

    this.#closed = document.createElement('input');
    this.#closed.type = 'checkbox';
    this.#closed.addEventListener('change', () => {
      const closed = this.#closed.checked;
      this.#edit((state) => setClosed(state, closed));
    });
    const closedGroup = group('sl-control sl-control--check', element('label', null, this.#closed, t('controls.closed')));

    this.#mode = select(t, MODE_CHOICES, (mode) => this.#edit((state) => setCurveMode(state, mode)));
    const modeGroup = group('sl-control', labelled(t('controls.mode'), this.#mode));
    this.#functionHidden = [parametrizationGroup, closedGroup];
    this.#settingGroups = [familyGroup, modeGroup];

    const slider = (
      label: string,
      min: number,
      gesture: string,
      set: (state: EditorState, value: number) => EditorState,
      get: (state: EditorState) => number,
    ) => {
      const input = range(TENSION_STEP, min);
      input.addEventListener('input', () => {
        const value = input.valueAsNumber;
        this.#edit((state) => set(state, value), gesture);
      });
      input.addEventListener('change', () => context.store.endGesture());
      const output = element('output', 'sl-control__value');
      return { label: labelled(label, input, output), slider: [input, output, get] as const };
    };
    const shapeTension = slider(t('controls.shapeTension'), 0, TENSION_GESTURE, setTension, (state) => state.curve.tension);
    const continuity = slider(t('controls.continuity'), SIGNED_MIN, CONTINUITY_GESTURE, setContinuity, (state) => state.curve.continuity);
    const bias = slider(t('controls.bias'), SIGNED_MIN, BIAS_GESTURE, setBias, (state) => state.curve.bias);
    this.#shapeSliders = [shapeTension.slider, continuity.slider, bias.slider];
    this.#shapeGroup = group(
      'sl-control sl-control--tension',
      shapeTension.label,
      continuity.label,
      bias.label,
      presetButton(t('controls.cardinalPreset'), () => this.#edit((state) => setBias(setContinuity(state, 0), 0))),
      presetButton(t('controls.catmullRomPreset'), () =>
        this.#edit((state) => setBias(setContinuity(setTension(state, CATMULL_ROM_TENSION), 0), 0)),
      ),
    );

    this.#undo = actionButton(UNDO_ICON, t('controls.undo'), t('controls.undoHint'), () => context.store.undo()).button;
    this.#redo = actionButton(REDO_ICON, t('controls.redo'), t('controls.redoHint'), () => context.store.redo()).button;
    this.#delete = actionButton(DELETE_ICON, t('controls.deletePoint'), t('controls.deleteHint'), () => {
      const selected = context.store.state.view.selectedPoint;
      if (selected !== null) this.#edit((state) => deletePoint(state, selected));
    });
    this.#present = actionButton(PRESENT_ICON, t('controls.present'), t('controls.presentHint'), () => {
      const present = !context.store.state.view.present;
      context.store.update((state) => setPresenting(state, present), { history: false });
    });
    this.#present.button.dataset.testid = 'present';
    const actions = group('sl-control sl-control--actions', this.#undo, this.#redo, this.#delete.button, this.#present.button);

    if (context.locked) {
      for (const fixed of [
        familyGroup,
        this.#tensionGroup,
        this.#endGroup,
        parametrizationGroup,
        this.#alphaGroup,
        closedGroup,
        modeGroup,
        this.#shapeGroup,
      ]) {
        fixed.hidden = true;
        for (const control of fixed.querySelectorAll<HTMLInputElement | HTMLSelectElement | HTMLButtonElement>('select, input, button'))
          control.disabled = true;
      }
    }
    this.#settingsGroups = [modeGroup, this.#tensionGroup, this.#shapeGroup, this.#endGroup, this.#alphaGroup];
    this.#settings = menu(SETTINGS_ICON, t('controls.settings'), ...this.#settingsGroups);
    this.#settings.dataset.testid = 'controls-settings';
    this.#settingsPanel = this.#tensionGroup.parentElement as HTMLElement;
    this.#form = element('form', 'sl-controls', familyGroup, this.#settings, parametrizationGroup, closedGroup, actions);
    this.#form.setAttribute('aria-label', t('controls.label'));
    this.#form.addEventListener('submit', (event) => event.preventDefault());
    root.replaceChildren(this.#form);
  }

  render(frame: Frame): void {
    const { state } = frame;
    const locked = this.#context.locked;
    const store = this.#context.store;
    // The last valid curve's knots, when the current state cannot be solved (useCustomKnots checks their count).
    this.#computedKnots = frame.solution.knots;
    const selected =
      state.view.selectedPoint !== null && state.view.selectedPoint < state.curve.points.length ? state.view.selectedPoint : null;
    const shown = controlsShown(state, selected, store.canUndo, store.canRedo);
    if (shown.length === this.#shown.length && shown.every((value, k) => value === this.#shown[k])) return;
    this.#shown = shown;
    // "Which one made this curve": the settings are the answer; they are neither shown nor written.
    const hidden = exerciseHidesSettings(state.exercise);
    const editable = editableSetting(state.exercise);
    const open = !locked && !hidden;
    for (const settingGroup of this.#settingGroups) show(settingGroup, open);

    if (!hidden) {
      setValue(this.#family, state.curve.family);
      setValue(this.#end, state.curve.end);
      setValue(this.#parametrization, state.curve.parametrization);
      setValue(this.#tension, String(state.curve.tension));
      setText(this.#tensionValue, this.#context.t.number(formatNumber(state.curve.tension)));
      setValue(this.#alpha, String(state.curve.alpha));
      setText(this.#alphaValue, this.#context.t.number(formatNumber(state.curve.alpha)));
      if (this.#closed.checked !== state.curve.closed) this.#closed.checked = state.curve.closed;
      setValue(this.#mode, state.curve.mode);
      for (const [input, output, get] of this.#shapeSliders) {
        setValue(input, String(get(state)));
        setText(output, this.#context.t.number(formatNumber(get(state))));
      }
    }

    // The tension an exercise asks for stands in the row, in sight and in the Tab order; else it is in the menu.
    const asked = editable === 'tension';
    if (asked !== (this.#tensionGroup.parentElement === this.#form)) {
      if (asked) this.#settings.after(this.#tensionGroup);
      else this.#settingsPanel.insertBefore(this.#tensionGroup, this.#shapeGroup);
    }
    show(this.#tensionGroup, asked || (open && state.curve.family === 'cardinal'));
    show(this.#endGroup, open && state.curve.family === 'natural' && !state.curve.closed);
    const asFunction = state.curve.mode === 'function';
    show(this.#alphaGroup, open && state.curve.parametrization === 'centripetal' && !asFunction);
    for (const functionHidden of this.#functionHidden) show(functionHidden, open && !asFunction);
    for (const option of this.#family.options) {
      const offered = asFunction || !familyRow(option.value as CurveFamily).functionsOnly;
      if (option.hidden === offered) option.hidden = !offered;
    }
    show(this.#shapeGroup, open && state.curve.family === 'kochanek-bartels');
    show(
      this.#settings,
      this.#settingsGroups.some((settingsGroup) => settingsGroup.parentElement === this.#settingsPanel && !settingsGroup.hidden),
    );

    const fixed = exerciseIsOpen(state.exercise);
    for (const control of [this.#family, this.#end, this.#parametrization, this.#alpha, this.#closed, this.#mode])
      setDisabled(control, locked || fixed);
    // The tension's slider and presets, and Kochanek–Bartels's sliders and presets.
    for (const control of this.#tensionGroup.querySelectorAll<HTMLInputElement | HTMLButtonElement>('input, button'))
      setDisabled(control, editable !== 'tension' && (locked || fixed));
    for (const control of this.#shapeGroup.querySelectorAll<HTMLInputElement | HTMLButtonElement>('input, button'))
      setDisabled(control, locked || fixed);
    setDisabled(this.#undo, fixed || !store.canUndo);
    setDisabled(this.#redo, fixed || !store.canRedo);
    setDisabled(this.#delete.button, fixed || selected === null);
    setText(
      this.#delete.name,
      selected === null ? this.#context.t('controls.deletePoint') : this.#context.t('controls.deleteThis', { point: pointLabel(selected) }),
    );
    const { t } = this.#context;
    setText(this.#present.name, t(state.view.present ? 'controls.leavePresentation' : 'controls.present'));
    const title = t(state.view.present ? 'controls.leaveHint' : 'controls.presentHint');
    if (this.#present.button.title !== title) this.#present.button.title = title;
  }

  destroy(): void {
    this.#root.replaceChildren();
  }

  #edit(edit: (state: EditorState) => EditorState, coalesce?: string): void {
    this.#context.store.update(edit, coalesce === undefined ? {} : { coalesce });
  }
}

/**
 * Everything of a frame that the controls show: the state's settings, undo and redo, the selected
 * point (the delete button names it) and the presentation mode; not the points, which a drag moves.
 */
function controlsShown(state: EditorState, selected: number | null, canUndo: boolean, canRedo: boolean): readonly unknown[] {
  return [
    state.curve.family,
    state.curve.end,
    state.curve.parametrization,
    state.curve.tension,
    state.curve.alpha,
    state.curve.closed,
    state.curve.mode,
    state.curve.continuity,
    state.curve.bias,
    state.exercise,
    state.view.present,
    selected,
    canUndo,
    canRedo,
  ];
}

function select<T extends string>(
  t: Translator,
  options: readonly (readonly [T, MessageKey])[],
  onChange: (value: T) => void,
): HTMLSelectElement {
  const created = document.createElement('select');
  for (const [value, text] of options) {
    const option = element('option', null, t(text));
    option.value = value;
    created.append(option);
  }
  created.addEventListener('change', () => onChange(created.value as T));
  return created;
}

function range(step: number, min = 0): HTMLInputElement {
  const created = document.createElement('input');
  created.type = 'range';
  created.min = String(min);
  created.max = '1';
  created.step = String(step);
  return created;
}

/** A <label> holding its text and its control (so no id is needed), and an optional <output>. */
function labelled(text: string, control: HTMLElement, output?: HTMLOutputElement): HTMLElement {
  const label = element('label', 'sl-control__label', element('span', 'sl-control__name', text), control);
  if (output !== undefined) label.append(output);
  return label;
}

function group(className: string, ...children: HTMLElement[]): HTMLElement {
  return element('div', className, ...children);
}

function presetButton(text: string, onClick: () => void): HTMLButtonElement {
  const created = element('button', 'sl-control__preset', text);
  created.type = 'button';
  created.addEventListener('click', onClick);
  return created;
}

/** A toolbar button: its icon (decoration) and its name, which is its accessible name even where the layout hides it. */
interface ActionButton {
  readonly button: HTMLButtonElement;
  readonly name: HTMLElement;
}

function actionButton(icon: string, text: string, title: string, onClick: () => void): ActionButton {
  const glyph = element('span', 'sl-control__icon', icon);
  glyph.setAttribute('aria-hidden', 'true');
  const name = element('span', 'sl-control__action-name', text);
  const button = element('button', 'sl-control__action', glyph, name);
  button.type = 'button';
  button.title = title;
  button.addEventListener('click', onClick);
  return { button, name };
}

function setValue(control: HTMLInputElement | HTMLSelectElement, value: string): void {
  if (control.value !== value) control.value = value;
}

/** Writes `disabled` only when it changes (every frame renders the controls). */
function setDisabled(control: HTMLButtonElement | HTMLInputElement | HTMLSelectElement, disabled: boolean): void {
  if (control.disabled !== disabled) control.disabled = disabled;
}

function show(target: HTMLElement, visible: boolean): void {
  if (target.hidden === visible) target.hidden = !visible;
}
