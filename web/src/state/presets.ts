/**
 * Data sets that show the classic effects, each with the method and parametrization that show
 * it best and the overlay that makes it visible. Applying one is a single edit (one undo step).
 */
import type { Parametrization, Vec2 } from '../core/types';
import type { MessageKey } from '../messages';
import { knotCount } from './curve-edits';
import { type CurveFamily, type EditorState, type EndCondition, NO_OVERLAYS, type Overlays } from './state';

export interface Preset {
  readonly id: string;
  /** Its name in the catalogue (web/src/messages). */
  readonly name: MessageKey;
  /** What to look at, for the student, in the catalogue. */
  readonly description: MessageKey;
  readonly points: readonly Vec2[];
  readonly closed: boolean;
  readonly family: CurveFamily;
  readonly end: EndCondition;
  readonly tension: number;
  readonly parametrization: Parametrization;
  /** The overlays that show the effect; the others are turned off. */
  readonly overlays: Partial<Overlays>;
}

export const PRESETS: readonly Preset[] = [
  {
    id: 'overshoot',
    name: 'preset.overshoot.name',
    description: 'preset.overshoot.description',
    points: [
      [-4, 0],
      [-3, 0],
      [-2, 0],
      [-1, 0],
      [0, 2],
      [1, 2],
      [2, 2],
      [3, 2],
    ],
    closed: false,
    family: 'natural',
    end: 'natural',
    tension: 0,
    parametrization: 'uniform',
    overlays: { compare: { family: 'cardinal', end: 'natural', parametrization: 'uniform' } },
  },
  {
    id: 'uneven-spacing',
    name: 'preset.uneven-spacing.name',
    description: 'preset.uneven-spacing.description',
    points: [
      [-3, -1.5],
      [-2.934, -0.876],
      [-2.741, -0.28],
      [0, 1.5],
      [2.954, -0.979],
    ],
    closed: false,
    family: 'natural',
    end: 'natural',
    tension: 0,
    parametrization: 'uniform',
    overlays: { compare: { family: 'natural', end: 'natural', parametrization: 'chordal' } },
  },
  {
    id: 'catmull-rom-cusp',
    name: 'preset.catmull-rom-cusp.name',
    description: 'preset.catmull-rom-cusp.description',
    points: [
      [-4, -1.5],
      [-1, 2],
      [-0.8, 2.05],
      [2, -1],
      [4, 1.5],
    ],
    closed: false,
    family: 'cardinal',
    end: 'natural',
    tension: 0,
    parametrization: 'uniform',
    overlays: { compare: { family: 'cardinal', end: 'natural', parametrization: 'centripetal' } },
  },
  {
    id: 'closed-shape',
    name: 'preset.closed-shape.name',
    description: 'preset.closed-shape.description',
    points: [
      [0, -2.6],
      [2.4, -0.6],
      [1.8, 1.8],
      [0, 1],
      [-1.8, 1.8],
      [-2.4, -0.6],
    ],
    closed: true,
    family: 'natural',
    end: 'natural',
    tension: 0,
    parametrization: 'chordal',
    overlays: { comb: true },
  },
  {
    id: 'local-global',
    name: 'preset.local-global.name',
    description: 'preset.local-global.description',
    points: [
      [-4, 0],
      [-3, 1],
      [-2, 0],
      [-1, 1],
      [0, 0],
      [1, 1],
      [2, 0],
      [3, 1],
      [4, 0],
    ],
    closed: false,
    family: 'cardinal',
    end: 'natural',
    tension: 0,
    parametrization: 'uniform',
    overlays: { locality: true },
  },
];

/** The state with `preset`'s points, method, parametrization and overlays (only those), as a parametric curve with no knot shapes of its own; nothing selected. */
export function applyPreset(state: EditorState, preset: Preset): EditorState {
  const count = knotCount(preset.points.length, preset.closed);
  return {
    ...state,
    curve: {
      ...state.curve,
      points: preset.points,
      closed: preset.closed,
      family: preset.family,
      end: preset.end,
      tension: preset.tension,
      parametrization: preset.parametrization,
      knots: Array.from({ length: count }, (_, k) => k),
      mode: 'curve',
      knotShapes: [],
    },
    view: { ...state.view, selectedPoint: null, selectedInterval: null, overlays: { ...NO_OVERLAYS, ...preset.overlays } },
  };
}
