/**
 * The views of the full app, by slot, in document order. Each module owns its slot's content.
 * The panels share the region "side": one column that the layout scrolls beside the canvas.
 */
import { createCanvasView } from '../canvas/canvas-view';
import { createKnotLine } from '../canvas/knot-line';
import { createControls } from '../controls/controls';
import { createSharePanel } from '../export/share-panel';
import { overlayLayers } from '../overlays';
import { createInsightControls } from '../overlays/insight-controls';
import { createCoefficientsPanel } from '../panels/coefficients-panel';
import { createMatrixPanel } from '../panels/matrix-panel';
import { createPointsPanel } from '../panels/points-panel';
import { createPlotsPanel } from '../plots/plots-panel';
import { createStepperPanel } from '../stepper/stepper-panel';
import { createWelcome } from '../welcome/welcome';
import type { ViewFactory } from './frame';

/** The region of the panels beside the canvas. */
const SIDE = 'side';

export const APP_VIEWS: readonly (readonly [slot: string, factory: ViewFactory, region?: string])[] = [
  ['welcome', createWelcome],
  ['controls', createControls],
  ['canvas', createCanvasView(overlayLayers)],
  ['knot-line', createKnotLine],
  ['insight', createInsightControls],
  ['points', createPointsPanel, SIDE],
  ['coefficients', createCoefficientsPanel, SIDE],
  ['matrix', createMatrixPanel, SIDE],
  ['stepper', createStepperPanel, SIDE],
  ['plots', createPlotsPanel, SIDE],
  ['share', createSharePanel, SIDE],
];
