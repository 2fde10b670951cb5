/**
 * The views of the full app, by slot, in document order. Each module owns its slot's content.
 * The panels share the region "side": one column that the layout scrolls beside the canvas.
 *
 * A first visit carries only what draws the first screen: the help line, the controls, the canvas
 * with its overlays and knot line, and the overlays' menu. Every other view is a chunk of its own
 * (lazyView), fetched right after the first paint: the side column's panels (beside the canvas, or
 * below it as tabs on a phone), the Share panel, the description, the audio, an exercise's question.
 */

import { exerciseWithholdsNumbers } from '../state/exercise';
import type { EditorState } from '../state/state';
import type { ViewFactory } from '../view/frame';
import { createCanvasView } from '../views/canvas/canvas-view';
import { createKnotLine } from '../views/canvas/knot-line';
import { createControls } from '../views/controls/controls';
import { overlayLayers } from '../views/overlays';
import { createInsightControls } from '../views/overlays/insight-controls';
import { createWelcome } from '../views/welcome/welcome';
import { lazyView } from './lazy-view';

/** The region of the panels beside the canvas. */
const SIDE = 'side';

/** Whether the side panels show for `state`: an open exercise withholds them (view/panel-shell.ts), and their slots say nothing then. */
const panelShown = (state: EditorState): boolean => !exerciseWithholdsNumbers(state.exercise);

export const APP_VIEWS: readonly (readonly [slot: string, factory: ViewFactory, region?: string])[] = [
  ['welcome', createWelcome],
  ['controls', createControls],
  ['canvas', createCanvasView(overlayLayers)],
  ['knot-line', createKnotLine],
  ['insight', createInsightControls],
  [
    'assignment',
    lazyView({
      load: () => import('../views/assignment/assignment-view').then((module) => module.createAssignmentView),
      part: 'lazy.part.assignment',
      shownWhen: (state) => state.assignment !== null,
    }),
    SIDE,
  ],
  [
    'exercise',
    lazyView({
      load: () => import('../views/exercise/exercise-view').then((module) => module.createExerciseView),
      part: 'lazy.part.exercise',
      shownWhen: (state) => state.exercise !== null,
    }),
    SIDE,
  ],
  [
    'points',
    lazyView({
      load: () => import('../views/panels/points-panel').then((module) => module.createPointsPanel),
      part: 'lazy.part.points',
      shownWhen: panelShown,
    }),
    SIDE,
  ],
  [
    'coefficients',
    lazyView({
      load: () => import('../views/panels/coefficients-panel').then((module) => module.createCoefficientsPanel),
      part: 'lazy.part.coefficients',
      shownWhen: panelShown,
    }),
    SIDE,
  ],
  [
    'matrix',
    lazyView({
      load: () => import('../views/panels/matrix-panel').then((module) => module.createMatrixPanel),
      part: 'lazy.part.matrix',
      shownWhen: panelShown,
    }),
    SIDE,
  ],
  [
    'stepper',
    lazyView({
      load: () => import('../views/stepper/stepper-panel').then((module) => module.createStepperPanel),
      part: 'lazy.part.stepper',
      shownWhen: panelShown,
    }),
    SIDE,
  ],
  [
    'plots',
    lazyView({
      load: () => import('../views/plots/plots-panel').then((module) => module.createPlotsPanel),
      part: 'lazy.part.plots',
      shownWhen: panelShown,
    }),
    SIDE,
  ],
  [
    'forms',
    lazyView({
      load: () => import('../views/forms/forms-panel').then((module) => module.createFormsPanel),
      part: 'lazy.part.forms',
      shownWhen: panelShown,
    }),
    SIDE,
  ],
  [
    'bspline',
    lazyView({
      load: () => import('../views/bspline/bspline-panel').then((module) => module.createBSplinePanel),
      part: 'lazy.part.bspline',
      shownWhen: panelShown,
    }),
    SIDE,
  ],
  [
    'share',
    lazyView({ load: () => import('../views/export/share-panel').then((module) => module.createSharePanel), part: 'lazy.part.share' }),
    SIDE,
  ],
  // Last in the column, so that the panels keep their places; the canvas names the description
  // (aria-describedby), so a screen reader hears it wherever it is.
  [
    'description',
    lazyView({
      load: () => import('../views/description/description-view').then((module) => module.createDescriptionView),
      part: 'lazy.part.description',
    }),
    SIDE,
  ],
  [
    'audio',
    lazyView({ load: () => import('../views/audio/audio-view').then((module) => module.createAudioView), part: 'lazy.part.audio' }),
    SIDE,
  ],
];
