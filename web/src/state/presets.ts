/**
 * Data sets that show the classic effects, each with the method and parametrization that show
 * it best and the overlay that makes it visible. Applying one is a single edit (one undo step).
 */
import type { Parametrization, Vec2 } from '../core/types';
import { knotCount } from './curve-edits';
import type { CurveFamily, EditorState, EndCondition, Overlays } from './state';

export interface Preset {
  readonly id: string;
  readonly name: string;
  /** What to look at, for the student. */
  readonly description: string;
  readonly points: readonly Vec2[];
  readonly closed: boolean;
  readonly family: CurveFamily;
  readonly end: EndCondition;
  readonly tension: number;
  readonly parametrization: Parametrization;
  /** The overlays that show the effect; the others are turned off. */
  readonly overlays: Partial<Overlays>;
}

/** Every overlay off: what a preset starts from. */
const NO_OVERLAYS: Overlays = { comb: false, compare: null, locality: false, slopeInspector: false, arcLength: false };

export const PRESETS: readonly Preset[] = [
  {
    id: 'overshoot',
    name: 'Overshoot at a step',
    description:
      'The C² spline must bend continuously, so it swings past the flat runs on both sides of the step and ripples away from it. The cardinal curve (dashed) overshoots less: its slopes only see the neighbours.',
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
    name: 'Uneven spacing: uniform knots fail',
    description:
      'Five points on a circle, three close together, then long gaps. With uniform knots every interval gets the same share of u, so the curve hurries through the long gaps and dawdles (even loops) in the short ones. Chordal knots (dashed) give each interval the length of its chord and stay close to the circle.',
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
    name: 'Near-coinciding points: the Catmull-Rom cusp',
    description:
      'Two points almost on top of each other. Uniform Catmull-Rom keeps its long tangents across the tiny interval and makes a cusp or a loop there; centripetal knots (dashed) shrink the tangents with the chord and the loop goes away.',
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
    name: 'A closed shape',
    description:
      'A closed curve: P₆ = P₀, and the C² system wraps around (the corner entries of the matrix, solved with Sherman-Morrison). The curvature comb shows the curvature bending smoothly all the way round.',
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
    name: 'Local or global control',
    description:
      'Drag one point: with the cardinal spline only the four intervals around it move; switch to the C² spline and every interval moves, less and less with distance. The shading shows how far each interval moved.',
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
    points: preset.points,
    closed: preset.closed,
    family: preset.family,
    end: preset.end,
    tension: preset.tension,
    parametrization: preset.parametrization,
    knots: Array.from({ length: count }, (_, k) => k),
    mode: 'curve',
    knotShapes: [],
    selectedPoint: null,
    selectedInterval: null,
    overlays: { ...NO_OVERLAYS, ...preset.overlays },
  };
}
