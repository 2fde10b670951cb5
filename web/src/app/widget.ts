/**
 * The Jupyter widget's front end (anywidget): the whole app in a notebook cell, its state in the
 * model's traits both ways (python/src/spline_lab/widget.py declares them).
 *
 *   kernel → widget   a trait changed in Python (w.method = "cardinal") is applied to the state
 *                     (state/traits.ts's applyTraits, the URL codec's validation): one undo step.
 *   widget → kernel   each frame, the traits that the state changed (a dragged point, a method
 *                     chosen in the controls) and the frame's results are set on the model and
 *                     saved: `coefficients`, `slopes`, `system` and `error` (read-only in Python).
 *                     The kernel is a view of the frames like the panels (kernelView).
 *
 * `npm run build:widget` (scripts/build-widget.mjs) bundles this module, the wasm core included,
 * into the one ES module anywidget loads (python/src/spline_lab/static/widget.js). Like
 * `<spline-lab>`, each view of the widget has its own shadow root, store and frame loop.
 */

import type { AnyModel, RenderProps } from '@anywidget/types';
import { loadSplineCore, type Vec2 } from '../core';
import { coefficientsOf, toPairs } from '../core/layout';
import { chooseLanguage, type Message, translatorFor } from '../messages';
import { DEFAULT_STATE } from '../state/state';
import { applyTraits, type CurveTraits, TRAIT_NAMES, traitsOf } from '../state/traits';
import { showNotice } from '../ui/notice';
import type { Frame, ViewFactory } from '../view/frame';
import { mountSplineLab } from './mount';
import { adoptStyles } from './styles';
import { APP_VIEWS } from './views';

/** The results the widget sends to the kernel after each frame (read-only traits in Python). */
interface ResultTraits {
  /** Per interval [a0, a1, a2, a3], each [x, y]: P(ū) = a0 + a1 ū + a2 ū² + a3 ū³. */
  readonly coefficients: readonly (readonly Vec2[])[];
  /** m_i = dP/du at each knot, [x, y]. */
  readonly slopes: readonly Vec2[];
  /** The C² family's tridiagonal system A m = d (row i: lower_i m_{i-1} + diagonal_i m_i + upper_i m_{i+1} = rhs_i), or null. */
  readonly system: {
    readonly lower: readonly number[];
    readonly diagonal: readonly number[];
    readonly upper: readonly number[];
    readonly rhs: readonly Vec2[];
    readonly cyclic: boolean;
  } | null;
  /** Why the state cannot be solved ("" when it can); the results are then the last valid curve's. */
  readonly error: string;
}

/** The widget's own option, read when a view is shown: whether the help line may show (python's `welcome`). */
interface OptionTraits {
  readonly welcome: boolean;
}

const WELCOME_TRAIT = 'welcome';

/** The model's traits as this module reads and writes them. */
type WidgetModel = AnyModel<CurveTraits & ResultTraits & OptionTraits>;

const WIDGET_CLASS = 'spline-lab';
const LANDMARK_NAME = 'Spline Lab';
/**
 * The app's height in a cell (element.css's --sl-height, 44rem for a page): a notebook's column
 * is narrower than a page, so the controls wrap onto more lines, and the canvas needs the room.
 */
const WIDGET_HEIGHT = '52rem';
/** The slot of kernelView (empty, so the layout hides it). */
const KERNEL_SLOT = 'kernel';

/** The frame's results as plain JSON for the kernel. */
function resultTraits(frame: Frame): ResultTraits {
  const { solution } = frame;
  const { system } = solution;
  return {
    coefficients: Array.from({ length: solution.intervalCount }, (_, interval) => {
      const { a0, a1, a2, a3 } = coefficientsOf(solution, interval);
      return [a0, a1, a2, a3];
    }),
    slopes: toPairs(solution.slopes),
    system:
      system === null
        ? null
        : {
            lower: Array.from(system.lower),
            diagonal: Array.from(system.diagonal),
            upper: Array.from(system.upper),
            rhs: toPairs(system.rhs),
            cyclic: system.cyclic,
          },
    error: frame.error?.message ?? '',
  };
}

/** anywidget's render: mounts the app into `el` and keeps it and the model in step until the view is removed. */
async function render({ model, el }: RenderProps<CurveTraits & ResultTraits & OptionTraits>): Promise<() => void> {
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

  const core = await loadSplineCore();
  const initial = applyTraits(DEFAULT_STATE, modelTraits(model, TRAIT_NAMES));
  /** What the model last held, as JSON, by trait: what the frame compares with before it sends. */
  const sent = new Map<string, string>();
  const lab = mountSplineLab(container, {
    core,
    language: chooseLanguage(navigator.languages),
    state: initial.ok ? initial.state : DEFAULT_STATE,
    views: [...APP_VIEWS, [KERNEL_SLOT, kernelView(model, sent)]],
    // `SplineLab(welcome=False)`: no help line in the cell (read when the view is shown).
    welcome: model.get(WELCOME_TRAIT) !== false,
  });
  // The notebook's language is the browser's (a kernel has none to give).
  const t = translatorFor(chooseLanguage(navigator.languages));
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

/**
 * The kernel as one more reader of the frames: a view with nothing on screen that renders each
 * frame into the model (sendFrame), and always asks for the system, which `w.system` holds.
 */
function kernelView(model: WidgetModel, sent: Map<string, string>): ViewFactory {
  return () => ({
    render: (frame) => sendFrame(model, frame, sent),
    destroy() {},
    needsSystem: () => true,
  });
}

/** Sets on the model every trait that differs from what it last held, and saves once if any did. */
function sendFrame(model: WidgetModel, frame: Frame, sent: Map<string, string>): void {
  const values: Record<string, unknown> = { ...traitsOf(frame.state), ...resultTraits(frame) };
  let changed = false;
  for (const [name, value] of Object.entries(values)) {
    const json = JSON.stringify(value);
    if (sent.get(name) === json) continue;
    sent.set(name, json);
    model.set(name as keyof (CurveTraits & ResultTraits), value as never);
    changed = true;
  }
  if (changed) model.save_changes();
}

export default { render };
