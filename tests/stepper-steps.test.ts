/**
 * The stepper's step builders (web/src/views/stepper/steps.ts) in Node, without a browser: for
 * every method of the course, open and closed, with uniform and chordal knots, every sub-step of
 * every stage is built, and every value it shows equals the part of the core's Solution its key
 * names (solution.slopes, solution.system.steps.pivot, ...), exactly; every slope and every
 * number the Thomas algorithm records is shown by some step; no formula shows a missing number.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { type HeldSolution, loadSplineCore, type SplineCore, type Vec2 } from '../web/src/core';
import { english } from '../web/src/messages';
import { type Solved, stepCount, ubarOf } from '../web/src/state/derivation';
import { type EditorState, PIPELINE_STEPS, toSplineInput } from '../web/src/state/state';
import { numbersOf, type Step, type StepInput, type StepValue, valuePath } from '../web/src/views/stepper/step-types';
import { buildStep } from '../web/src/views/stepper/steps';
import { type StateChange, stateWith } from './state-fixture';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** Unevenly spaced points, so that uniform and chordal knots differ. */
const POINTS: Vec2[] = [
  [-3, -1],
  [-1.5, 1.5],
  [0.5, 0.8],
  [2, 2.2],
  [3.5, -0.5],
  [5, 1],
];

/** Each method of the course: a family and its settings, open or closed. */
const METHODS: readonly (readonly [string, StateChange])[] = [
  ['finite differences', { family: 'finite-difference', closed: false }],
  ['closed finite differences', { family: 'finite-difference', closed: true }],
  ['cardinal c = 0.3', { family: 'cardinal', tension: 0.3, closed: false }],
  ['closed cardinal c = 0.3', { family: 'cardinal', tension: 0.3, closed: true }],
  ['natural', { family: 'natural', end: 'natural', closed: false }],
  ['clamped', { family: 'natural', end: 'clamped', closed: false }],
  ['not-a-knot', { family: 'natural', end: 'not-a-knot', closed: false }],
  ['not-a-knot with 3 points', { family: 'natural', end: 'not-a-knot', closed: false, points: POINTS.slice(0, 3) }],
  ['closed natural (periodic)', { family: 'natural', end: 'natural', closed: true }],
  [
    'Kochanek–Bartels with a knot of its own',
    {
      family: 'kochanek-bartels',
      tension: 0.2,
      continuity: 0.5,
      bias: -0.3,
      knotShapes: [null, { tension: 0.5, continuity: -1, bias: 0.5 }],
      closed: false,
    },
  ],
  ['closed Kochanek–Bartels', { family: 'kochanek-bartels', tension: 0.2, continuity: -0.5, bias: 0.3, closed: true }],
  ['monotone y(x)', { family: 'monotone', mode: 'function', closed: false }],
  ['Akima y(x)', { family: 'akima', mode: 'function', closed: false }],
  ['natural y(x)', { family: 'natural', end: 'natural', mode: 'function', closed: false }],
];

const PARAMETRIZATIONS = ['uniform', 'chordal'] as const;

/** ū of stage 4's evaluation (not the default 0.5, so that the state's ū is seen to be used). */
const UBAR = 0.3;

/** Two numbers of an interleaved array. */
function pair(array: Float64Array, i: number): number[] {
  return [array[2 * i] as number, array[2 * i + 1] as number];
}

/** What the Solution (or the core's evaluation, or the state) has at `value`'s key: the independent reference. */
function expected(value: StepValue, step: Step, state: EditorState, solution: HeldSolution): number[] {
  const i = value.index ?? Number.NaN;
  const system = solution.system;
  const cyclic = system?.steps.cyclic ?? null;
  const need = <T>(part: T | null | undefined): T => {
    if (part === null || part === undefined) throw new Error(`${valuePath(value)}: the solution has no such part`);
    return part;
  };
  switch (value.key) {
    case 'pointCount':
      return [solution.pointCount];
    case 'intervalCount':
      return [solution.intervalCount];
    case 'tension':
      return [state.curve.tension];
    case 'knots':
      return [solution.knots[i] as number];
    case 'h':
      return [(solution.knots[i + 1] as number) - (solution.knots[i] as number)];
    case 'slopes':
      return pair(solution.slopes, i);
    case 'incomingSlopes':
      return pair(need(solution.incomingSlopes), i);
    case 'coefficients': {
      const k = Number((value.coefficient ?? 'a0').slice(1));
      return [solution.coefficients[8 * i + 2 * k] as number, solution.coefficients[8 * i + 2 * k + 1] as number];
    }
    case 'evaluate.value': {
      const evaluation = need(step.evaluation);
      return [...solution.evaluate(evaluation.interval, evaluation.ubar).value];
    }
    case 'system.lower':
      return [need(system).lower[i] as number];
    case 'system.diagonal':
      return [need(system).diagonal[i] as number];
    case 'system.upper':
      return [need(system).upper[i] as number];
    case 'system.rhs':
      return pair(need(system).rhs, i);
    case 'system.steps.pivot':
      return [need(system).steps.pivot[i] as number];
    case 'system.steps.upperPrime':
      return [need(system).steps.upperPrime[i] as number];
    case 'system.steps.rhsPrime':
      return pair(need(system).steps.rhsPrime, i);
    case 'system.steps.solution':
      return pair(need(system).steps.solution, i);
    case 'system.steps.cyclic.gamma':
      return [need(cyclic).gamma];
    case 'system.steps.cyclic.z':
      return [need(cyclic).z[i] as number];
    case 'system.steps.cyclic.factor':
      return [...need(cyclic).factor];
    case 'system.steps.cyclic.solution':
      return pair(need(cyclic).solution, i);
    default:
      // The B-spline walk's values are the B-spline core's (tests/bspline-stepper.test.ts).
      throw new Error(`${valuePath(value)} is not a value of the Hermite pipeline`);
  }
}

/** Every sub-step of every stage, built for `state` as the stepper builds it. */
function allSteps(state: EditorState, solution: HeldSolution): Step[] {
  const solved: Solved = { curve: state.curve, solution };
  const input: StepInput = {
    ...solved,
    t: english,
    ubar: ubarOf(state.view.step),
    evaluate: (interval, ubar) => solution.evaluate(interval, ubar),
  };
  const steps: Step[] = [];
  for (let stage = 1; stage <= PIPELINE_STEPS; stage += 1) {
    for (let index = 0; index < stepCount(stage, solved); index += 1) steps.push(buildStep({ stage, index }, input));
  }
  return steps;
}

describe('every value a step shows is the Solution’s at its key', () => {
  for (const [name, overrides] of METHODS) {
    for (const parametrization of PARAMETRIZATIONS) {
      test(`${name}, ${parametrization}`, () => {
        const points = overrides.points ?? POINTS;
        const closed = overrides.closed === true;
        const state: EditorState = stateWith({
          points,
          knots: [],
          ...overrides,
          parametrization,
          step: { stage: 1, index: 0, ubar: UBAR },
        });
        const solution = core.solver().solve(toSplineInput(state.curve));
        const n = points.length;
        const steps = allSteps(state, solution);
        const shown = new Set<string>();
        for (const step of steps) {
          expect(step.values.length, `${step.title}: values`).toBeGreaterThan(0);
          for (const value of step.values) {
            expect(numbersOf(value), `${step.title}: ${valuePath(value)}`).toEqual(expected(value, step, state, solution));
            shown.add(valuePath(value));
          }
          const tex = JSON.stringify([step.prose, step.blocks]);
          expect(tex, `${step.title}: a missing number`).not.toMatch(/NaN|undefined|Infinity|—/);
          if (step.evaluation !== null) expect(step.evaluation.ubar).toBe(UBAR);
        }
        const rows = Array.from({ length: n }, (_, i) => i);
        const system = solution.system;
        // Every slope is shown: by its formula (local methods) or as the solution of the system.
        const slopeKey = system === null ? 'slopes' : closed ? 'system.steps.cyclic.solution' : 'system.steps.solution';
        for (const i of rows) expect(shown, `slope ${i}`).toContain(`${slopeKey}[${i}]`);
        if (system !== null) {
          for (const key of [
            'system.lower',
            'system.diagonal',
            'system.upper',
            'system.rhs',
            'system.steps.pivot',
            'system.steps.upperPrime',
            'system.steps.rhsPrime',
            'system.steps.solution',
          ]) {
            for (const i of rows) expect(shown, `${key}[${i}]`).toContain(`${key}[${i}]`);
          }
          if (closed)
            for (const key of ['system.steps.cyclic.gamma', 'system.steps.cyclic.factor', 'system.steps.cyclic.z[0]'])
              expect(shown).toContain(key);
        }
        for (let interval = 0; interval < solution.intervalCount; interval += 1) expect(shown).toContain(`coefficients[${interval}].a3`);
        expect(shown).toContain('evaluate.value');
      });
    }
  }
});
