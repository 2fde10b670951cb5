/**
 * The views of the full app, by slot, in document order. Each module owns its slot's content.
 * The panels share the region "side": one column that the layout scrolls beside the canvas.
 */

import type { ViewFactory } from '../view/frame';
import { createAssignmentView } from '../views/assignment/assignment-view';
import { createAudioView } from '../views/audio/audio-view';
import { createBSplinePanel } from '../views/bspline/bspline-panel';
import { createCanvasView } from '../views/canvas/canvas-view';
import { createKnotLine } from '../views/canvas/knot-line';
import { createControls } from '../views/controls/controls';
import { createDescriptionView } from '../views/description/description-view';
import { createExerciseView } from '../views/exercise/exercise-view';
import { createSharePanel } from '../views/export/share-panel';
import { createFormsPanel } from '../views/forms/forms-panel';
import { overlayLayers } from '../views/overlays';
import { createInsightControls } from '../views/overlays/insight-controls';
import { createCoefficientsPanel } from '../views/panels/coefficients-panel';
import { createMatrixPanel } from '../views/panels/matrix-panel';
import { createPointsPanel } from '../views/panels/points-panel';
import { createPlotsPanel } from '../views/plots/plots-panel';
import { createStepperPanel } from '../views/stepper/stepper-panel';
import { createWelcome } from '../views/welcome/welcome';

/** The region of the panels beside the canvas. */
const SIDE = 'side';

export const APP_VIEWS: readonly (readonly [slot: string, factory: ViewFactory, region?: string])[] = [
  ['welcome', createWelcome],
  ['controls', createControls],
  ['canvas', createCanvasView(overlayLayers)],
  ['knot-line', createKnotLine],
  ['insight', createInsightControls],
  ['assignment', createAssignmentView, SIDE],
  ['exercise', createExerciseView, SIDE],
  ['points', createPointsPanel, SIDE],
  ['coefficients', createCoefficientsPanel, SIDE],
  ['matrix', createMatrixPanel, SIDE],
  ['stepper', createStepperPanel, SIDE],
  ['plots', createPlotsPanel, SIDE],
  ['forms', createFormsPanel, SIDE],
  ['bspline', createBSplinePanel, SIDE],
  ['share', createSharePanel, SIDE],
  // Last in the column, so that the panels keep their places; the canvas names the description
  // (aria-describedby), so a screen reader hears it wherever it is.
  ['description', createDescriptionView, SIDE],
  ['audio', createAudioView, SIDE],
];
