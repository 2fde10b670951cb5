/**
 * The Jupyter widget's front end (anywidget): the whole app in a notebook cell, its state in the
 * model's traits both ways (python/src/spline_lab/widget.py declares them).
 *
 *   kernel → widget   a trait changed in Python (w.method = "cardinal") is applied to the state
 *                     (state/traits.ts's applyTraits, the URL codec's validation): one undo step.
 *   widget → kernel   each frame, the traits that the state changed (a dragged point, a method
 *                     chosen in the controls) are set on the model and saved. The kernel is a
 *                     view of the frames like the panels (kernelView). The results,
 *                     `coefficients`, `slopes`, `system` and `error`, are the kernel's own: it
 *                     solves with the same Rust core whenever a curve trait changes
 *                     (python/src/spline_lab/widget.py), so they are there while cells run.
 *
 * `npm run build:widget` (scripts/build-widget.mjs) bundles this module, the wasm core included,
 * into the one ES module anywidget loads (python/src/spline_lab/static/widget.js). Like
 * `<spline-lab>`, each view of the widget has its own shadow root, store and frame loop.
 */

import type { AnyModel, RenderProps } from '@anywidget/types';
import { loadSplineCore } from '../core';
import { chooseLanguage, type Message } from '../messages';
import { DEFAULT_STATE } from '../state/state';
import { applyTraits, type CurveTraits, TRAIT_NAMES, traitsOf } from '../state/traits';
import { showNotice } from '../ui/notice';
import type { Frame, ViewFactory } from '../view/frame';
import { loadWords, missingLanguageText } from './language';
import { mountSplineLab } from './mount';
import { adoptStyles } from './styles';
import { APP_VIEWS } from './views';

/** The widget's own option, read when a view is shown: whether the help line may show (python's `welcome`). */
interface OptionTraits {
  readonly welcome: boolean;
}

const WELCOME_TRAIT = 'welcome';

/** The model's traits as this module reads and writes them. */
type WidgetModel = AnyModel<CurveTraits & OptionTraits>;

const WIDGET_CLASS = 'spline-lab';
const LANDMARK_NAME = 'Spline Lab';
/**
 * The app's height in a cell (element.css's --sl-height, 44rem for a page): a notebook's column
 * is narrower than a page, so the controls wrap onto more lines, and the canvas needs the room.
 */
const WIDGET_HEIGHT = '52rem';
/** The slot of kernelView (empty, so the layout hides it). */
const KERNEL_SLOT = 'kernel';

/** anywidget's render: mounts the app into `el` and keeps it and the model in step until the view is removed. */
async function render({ model, el }: RenderProps<CurveTraits & OptionTraits>): Promise<() => void> {
  const host = document.createElement('div');
  host.style.setProperty('--sl-height', WIDGET_HEIGHT);
  const shadow = host.attachShadow({ mode: 'open' });
  adoptStyles(shadow);
  const container = document.createElement('div');
  container.className = WIDGET_CLASS;
  container.setAttribute('role', 'region');
  container.setAttribute('aria-label', LANDMARK_NAME);
  shadow.append(container);
  el.replaceChildren(host);

  // The notebook's language is the browser's (a kernel has none to give).
  const [core, { t, missing }] = await Promise.all([loadSplineCore(), loadWords(chooseLanguage(navigator.languages))]);
  const initial = applyTraits(DEFAULT_STATE, modelTraits(model, TRAIT_NAMES));
  /** What the model last held, as JSON, by trait: what the frame compares with before it sends. */
  const sent = new Map<string, string>();
  const lab = mountSplineLab(container, {
    core,
    language: t.language,
    state: initial.ok ? initial.state : DEFAULT_STATE,
    views: [...APP_VIEWS, [KERNEL_SLOT, kernelView(model, sent)]],
    // `SplineLab(welcome=False)`: no help line in the cell (read when the view is shown).
    welcome: model.get(WELCOME_TRAIT) !== false,
  });
  if (missing !== null) showNotice(t, container, missingLanguageText(t, missing));
  const traitsRejected = (reason: Message): string => t('widget.traitsRejected', { reason });
  if (!initial.ok) showNotice(t, container, traitsRejected(initial.reason));

  const onChange = (): void => {
    const changed = TRAIT_NAMES.filter((name) => JSON.stringify(model.get(name)) !== sent.get(name));
    if (changed.length === 0) return;
    for (const name of changed) sent.set(name, JSON.stringify(model.get(name)));
    const result = applyTraits(lab.store.state, modelTraits(model, changed));
    if (result.ok) lab.store.update(() => result.state);
    else showNotice(t, container, traitsRejected(result.reason));
  };
  model.on('change', onChange);
  return () => {
    model.off('change', onChange);
    lab.destroy();
  };
}

/** The model's values of `names` (traits the model does not have are left out, keeping the state's). */
function modelTraits(model: WidgetModel, names: readonly (keyof CurveTraits)[]): Record<string, unknown> {
  const traits: Record<string, unknown> = {};
  for (const name of names) {
    const value = model.get(name);
    if (value !== undefined && value !== null) traits[name] = value;
  }
  return traits;
}

/** The kernel as one more reader of the frames: a view with nothing on screen that renders each frame's traits into the model (sendFrame). */
function kernelView(model: WidgetModel, sent: Map<string, string>): ViewFactory {
  return () => ({
    render: (frame) => sendFrame(model, frame, sent),
    destroy() {},
  });
}

/** Sets on the model every trait that differs from what it last held, and saves once if any did. */
function sendFrame(model: WidgetModel, frame: Frame, sent: Map<string, string>): void {
  const values: Record<string, unknown> = { ...traitsOf(frame.state) };
  let changed = false;
  for (const [name, value] of Object.entries(values)) {
    const json = JSON.stringify(value);
    if (sent.get(name) === json) continue;
    sent.set(name, json);
    model.set(name as keyof CurveTraits, value as never);
    changed = true;
  }
  if (changed) model.save_changes();
}

export default { render };
