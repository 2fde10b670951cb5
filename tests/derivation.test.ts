/**
 * The stepper's position in the derivation (web/src/state/derivation.ts): the sub-steps each stage
 * has (MATH.md's pipeline: 1; points and one per interval; the slopes' phases; two per interval),
 * the phase and row of each sub-step of stage 3, and the state changes that step through them.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { loadSplineCore, type SplineCore } from '../web/src/core';
import {
  clampPosition,
  currentPosition,
  DEFAULT_UBAR,
  evaluationTarget,
  goToStep,
  type Solved,
  setUbar,
  slopePhaseAt,
  stepBack,
  stepCount,
  stepForward,
  ubarOf,
} from '../web/src/state/derivation';
import { DEFAULT_STATE, type EditorState, PIPELINE_STEPS, toSplineInput, type ViewState } from '../web/src/state/state';
import { type StateChange, stateWith } from './state-fixture';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** The default five points, with `overrides`, solved. */
function solved(overrides: StateChange = {}): Solved & { readonly state: EditorState } {
  const state: EditorState = stateWith({ panels: ['stepper'], ...overrides });
  return { state, curve: state.curve, solution: core.solve(toSplineInput(state.curve)) };
}

const N = DEFAULT_STATE.curve.points.length;

describe('the sub-steps of each stage', () => {
  test('open and closed, local and C2: 1; 1 + intervals; the slopes; 2 per interval', () => {
    const counts = (curve: Solved): number[] => [1, 2, 3, 4].map((stage) => stepCount(stage, curve));
    expect(counts(solved({ family: 'finite-difference' }))).toEqual([1, N, N, 2 * (N - 1)]);
    expect(counts(solved({ family: 'cardinal', closed: true }))).toEqual([1, N + 1, N, 2 * N]);
    expect(counts(solved({ family: 'natural', end: 'clamped' }))).toEqual([1, N, 3 * N, 2 * (N - 1)]);
    expect(counts(solved({ family: 'natural', closed: true }))).toEqual([1, N + 1, 4 * N + 3, 2 * N]);
  });

  test('stage 3 of an open C2 curve: the rows, forward elimination, back substitution upwards', () => {
    const curve = solved({ family: 'natural' });
    expect(slopePhaseAt(0, curve)).toEqual({ phase: 'row', row: 0 });
    expect(slopePhaseAt(N - 1, curve)).toEqual({ phase: 'row', row: N - 1 });
    expect(slopePhaseAt(N, curve)).toEqual({ phase: 'forward', row: 0 });
    expect(slopePhaseAt(2 * N, curve)).toEqual({ phase: 'back', row: N - 1 });
    expect(slopePhaseAt(3 * N - 1, curve)).toEqual({ phase: 'back', row: 0 });
    expect(() => slopePhaseAt(3 * N, curve)).toThrow(RangeError);
  });

  test('stage 3 of a closed C2 curve: Sherman-Morrison around the Thomas algorithm', () => {
    const curve = solved({ family: 'natural', closed: true });
    const phases = Array.from({ length: stepCount(3, curve) }, (_, index) => slopePhaseAt(index, curve).phase);
    const runs = phases.filter((phase, k) => phase !== phases[k - 1]);
    expect(runs).toEqual(['row', 'sherman-morrison', 'forward', 'back', 'correction-vector', 'factor', 'corrected-slope']);
    expect(slopePhaseAt(N, curve)).toEqual({ phase: 'sherman-morrison', row: null });
    expect(slopePhaseAt(4 * N + 2, curve)).toEqual({ phase: 'corrected-slope', row: N - 1 });
  });

  test('the local methods: one slope per knot', () => {
    expect(slopePhaseAt(2, solved({ family: 'finite-difference' }))).toEqual({ phase: 'finite-difference', row: 2 });
    expect(slopePhaseAt(2, solved({ family: 'cardinal' }))).toEqual({ phase: 'cardinal', row: 2 });
  });
});

describe('the position', () => {
  test('is clamped to the stages and the sub-steps the curve has', () => {
    const curve = solved();
    expect(clampPosition({ stage: 9, index: 99 }, curve)).toEqual({ stage: PIPELINE_STEPS, index: 2 * (N - 1) - 1 });
    expect(clampPosition({ stage: Number.NaN, index: -3 }, curve)).toEqual({ stage: 1, index: 0 });
    expect(clampPosition({ stage: 2.6, index: 1.4 }, curve)).toEqual({ stage: 3, index: 1 });
  });

  test('in stage 4 follows the selected interval, in the same part', () => {
    const curve = solved();
    const state: EditorState = stateWith({ step: { stage: 4, index: 1 }, selectedInterval: 2 }, curve.state);
    expect(currentPosition(state, curve)).toEqual({ stage: 4, index: 5 });
    expect(currentPosition(stateWith({ selectedInterval: N - 1 }, state), curve)).toEqual({ stage: 4, index: 1 });
  });
});

describe('stepping (state changes)', () => {
  for (const [name, overrides] of [
    ['open natural', { family: 'natural' }],
    ['closed natural', { family: 'natural', closed: true }],
    ['cardinal', { family: 'cardinal' }],
  ] as const) {
    test(`${name}: forwards visits every sub-step once, in order, and back retraces them`, () => {
      const curve = solved(overrides);
      const total = [1, 2, 3, 4].reduce((sum, stage) => sum + stepCount(stage, curve), 0);
      let state: EditorState = stateWith({ step: { stage: 1, index: 0 } }, curve.state);
      const forward = [state.view.step];
      for (let next = stepForward(state, curve); next !== state; next = stepForward(state, curve)) {
        state = next;
        forward.push(state.view.step);
      }
      expect(forward).toHaveLength(total);
      expect(new Set(forward.map((p) => `${p.stage},${p.index}`)).size).toBe(total);
      expect(forward.at(-1)).toEqual({ stage: 4, index: stepCount(4, curve) - 1 });
      const backward = [state.view.step];
      for (let previous = stepBack(state, curve); previous !== state; previous = stepBack(state, curve)) {
        state = previous;
        backward.push(state.view.step);
      }
      expect(backward).toEqual([...forward].reverse());
    });
  }

  test('going to a sub-step selects what it is about, and keeps ū', () => {
    const curve = solved({ family: 'natural', closed: true });
    const start: EditorState = stateWith(
      { step: { stage: 1, index: 0, ubar: 0.25 }, selectedPoint: null, selectedInterval: null },
      curve.state,
    );
    const forward = goToStep(start, { stage: 3, index: N + 1 + 3 }, curve);
    expect(forward.view.step).toEqual({ stage: 3, index: N + 4, ubar: 0.25 });
    expect(forward.view.selectedPoint).toBe(3);
    const back = goToStep(start, { stage: 3, index: 2 * N + 1 }, curve);
    expect(back.view.selectedPoint).toBe(N - 1);
    // A single sub-step (γ and A') is about no row: the selection stays.
    expect(goToStep(forward, { stage: 3, index: N }, curve).view.selectedPoint).toBe(3);
    expect(goToStep(start, { stage: 2, index: 2 }, curve).view.selectedInterval).toBe(1);
    expect(goToStep(start, { stage: 4, index: 7 }, curve).view.selectedInterval).toBe(3);
    expect(goToStep(start, { stage: 1, index: 0 }, curve)).toMatchObject({ view: { selectedPoint: null, selectedInterval: null } });
    // Out of range: clamped.
    expect(goToStep(stateWith({ step: { stage: 1, index: 0 } }, start), { stage: 7, index: 99 }, curve).view.step).toEqual({
      stage: 4,
      index: 2 * N - 1,
    });
  });

  test('ū: set when finite, read clamped to [0, 1]', () => {
    const state = stateWith({ step: { stage: 4, index: 1 } });
    expect(setUbar(state, 0.7).view.step).toEqual({ stage: 4, index: 1, ubar: 0.7 });
    expect(setUbar(state, Number.NaN)).toBe(state);
    expect(ubarOf({ stage: 4, index: 1 })).toBe(DEFAULT_UBAR);
    expect(ubarOf({ stage: 4, index: 1, ubar: 1.5 })).toBe(1);
    expect(ubarOf({ stage: 4, index: 1, ubar: -2 })).toBe(0);
  });
});

describe('the evaluated point', () => {
  test('only on stage 4’s evaluation sub-step, with the stepper open', () => {
    const curve = solved();
    const at = (step: ViewState['step'], panels: ViewState['panels'] = ['stepper']) =>
      evaluationTarget(stateWith({ step, panels }, curve.state), curve);
    expect(at({ stage: 4, index: 3, ubar: 0.2 })).toEqual({ interval: 1, ubar: 0.2 });
    expect(at({ stage: 4, index: 2, ubar: 0.2 })).toBeNull();
    expect(at({ stage: 3, index: 3 })).toBeNull();
    expect(at({ stage: 4, index: 3 }, ['points'])).toBeNull();
    expect(at({ stage: 4, index: 99 })).toEqual({ interval: N - 2, ubar: DEFAULT_UBAR });
  });
});
