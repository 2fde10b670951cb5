/**
 * The exercise in the editor's state (web/src/state/exercise.ts and the `exercise` setting of
 * url.ts), in Node with the real core: the link's setting and its refusals; the started state is
 * the core's curve (it solves to the core's own answer); attempts, hints and the result as state
 * changes; the curve fixed while the exercise is open; and the worked step, checked against the
 * stepper's own model: the step it names shows the core's answer.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import {
  EXERCISE_KINDS,
  type ExerciseKind,
  type ExerciseSpec,
  type ExerciseTarget,
  isBSplineKind,
  isCurveKind,
  loadSplineCore,
  MAX_SEED,
  type Solution,
  type SplineCore,
  type Vec2,
} from '../web/src/core';
import { coefficientsOf, pairAt } from '../web/src/core/layout';
import { english } from '../web/src/messages';
import { movePoint } from '../web/src/state/curve-edits';
import { ubarOf } from '../web/src/state/derivation';
import {
  exerciseIsOpen,
  exerciseResult,
  keepExerciseCurve,
  recordAnswer,
  setExercise,
  showHint,
  startExercise,
  withExerciseCurve,
  workedStep,
} from '../web/src/state/exercise';
import { DEFAULT_ATTEMPTS, MAX_ATTEMPTS } from '../web/src/state/exercise-setting';
import { setContinuity, setCurveMode, setKnotShape } from '../web/src/state/family-edits';
import { selectPoint } from '../web/src/state/selection';
import { DEFAULT_STATE, type EditorState, toSplineInput } from '../web/src/state/state';
import { decodeHash, encodeHash } from '../web/src/state/url';
import { numbersOf } from '../web/src/views/stepper/step-types';
import { buildStep } from '../web/src/views/stepper/steps';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

/** Seeds of each kind that cover its targets (coefficients a0..a3, slopes and knots, every Thomas value). */
const SEEDS = Array.from({ length: 24 }, (_, i) => i * 7 + 1);

/** The state of a link to `spec` with `attempts`, started on the core's curve. */
function started(spec: ExerciseSpec, attempts = DEFAULT_ATTEMPTS): EditorState {
  return withExerciseCurve(setExercise(DEFAULT_STATE, { ...spec, attemptsAllowed: attempts }), (given) => core.anyExercise(given));
}

/** `state` after the answer `texts`, graded by the core. */
function answered(state: EditorState, texts: readonly string[]): EditorState {
  const exercise = state.exercise;
  if (exercise === null || isCurveKind(exercise.kind) || isBSplineKind(exercise.kind)) throw new Error('no exercise of a value');
  const spec = { kind: exercise.kind, seed: exercise.seed };
  const grade = core.gradeExercise(spec, texts);
  const numbers = grade.attempted ? texts.map(Number) : null;
  return recordAnswer(state, grade, numbers, core.exercise(spec).target);
}

/** The right answer's texts, written in full. */
function rightTexts(spec: ExerciseSpec): string[] {
  return core.exerciseAnswer(spec).map(String);
}

/** A wrong answer that shows no slip: the right one plus a clear error. */
function wrongTexts(spec: ExerciseSpec): string[] {
  return core.exerciseAnswer(spec).map((value) => String(value + 1.234 * (Math.abs(value) + 1)));
}

describe('the exercise setting of a link', () => {
  test('"kind,seed" takes the default attempts, "kind,seed,attempts" its own; it starts afresh', () => {
    const plain = decodeHash('#exercise=coefficient,7');
    const withAttempts = decodeHash('#exercise=thomas-step,4294967295,5');
    expect(plain.ok && plain.state.exercise).toEqual({ kind: 'coefficient', seed: 7, attemptsAllowed: DEFAULT_ATTEMPTS, progress: null });
    expect(withAttempts.ok && withAttempts.state.exercise).toEqual({
      kind: 'thomas-step',
      seed: MAX_SEED,
      attemptsAllowed: 5,
      progress: null,
    });
  });

  test.each([
    ['guess,1', /kind/i, /coefficient, slope, system-row, thomas-step/],
    ['slope', /kind,seed/, /coefficient,7,3/],
    ['slope,-1', /seed/, /0 to 4294967295/],
    ['slope,4294967296', /seed/, /0 to 4294967295/],
    ['slope,1.5', /seed/, /whole number/],
    ['slope,1,0', /attempts/, /1 to 20/],
    [`slope,1,${MAX_ATTEMPTS + 1}`, /attempts/, /1 to 20/],
    ['slope,1,2,3,4,5', /kind,seed/, /coefficient,7,3/],
    ['slope,1,2,x', /target/, /whole number counted from 0/],
    ['which-curve,1,2,0', /target/, /its answer is a curve/],
  ])('"%s" is refused with a sentence that names what is wrong', (value, names, says) => {
    const result = decodeHash(`#exercise=${value}`);
    expect(result.ok).toBe(false);
    if (!result.ok) {
      expect(result.message).toMatch(/"exercise"/);
      expect(result.message).toMatch(names);
      expect(result.message).toMatch(says);
    }
  });

  test('a started exercise writes only its setting, never its progress', () => {
    const state = answered(started({ kind: 'slope', seed: 3 }, 4), ['0.123']);
    expect(state.exercise?.progress?.attempts).toBe(1);
    const hash = encodeHash(state);
    expect(hash).toContain('&exercise=slope,3,4');
    const decoded = decodeHash(hash);
    expect(decoded.ok && decoded.state.exercise).toEqual({ kind: 'slope', seed: 3, attemptsAllowed: 4, progress: null });
  });
});

describe('starting an exercise', () => {
  test.each(EXERCISE_KINDS)("the %s state is the core's curve: solving it gives the core's answer", (kind) => {
    for (const seed of SEEDS.slice(0, 8)) {
      const spec = { kind, seed };
      const state = started(spec);
      const exercise = core.exercise(spec);
      const input = toSplineInput(state.curve);
      expect(input.points).toEqual(exercise.curve.points);
      expect(input.method).toBe(exercise.curve.method);
      expect(input.parametrization).toBe(exercise.curve.parametrization);
      expect(input.closed).toBe(exercise.curve.closed);
      // Graded against the started state's own solve, the core's right answer is right.
      const answer = core.exerciseAnswer(spec);
      const solution = core.solve(input);
      expect(targetValues(exercise.target, solution)).toEqual(answer.map((value) => expect.closeTo(value, 9)));
      expect(exerciseIsOpen(state.exercise)).toBe(true);
      expect(state.view.overlays).toEqual({ comb: false, compare: null, locality: false, slopeInspector: false, arcLength: false });
    }
  });

  test('a started exercise is not started again; a state without one is unchanged', () => {
    const state = started({ kind: 'coefficient', seed: 2 });
    expect(
      withExerciseCurve(state, () => {
        throw new Error('drawn again');
      }),
    ).toBe(state);
    expect(
      withExerciseCurve(DEFAULT_STATE, () => {
        throw new Error('drawn');
      }),
    ).toBe(DEFAULT_STATE);
    expect(startExercise(DEFAULT_STATE, core.exercise({ kind: 'slope', seed: 1 }))).toBe(DEFAULT_STATE);
  });
});

describe('answers, attempts and the result', () => {
  test.each(EXERCISE_KINDS)('%s: a right answer closes the exercise as right, with the result the course page gets', (kind) => {
    for (const seed of SEEDS.slice(0, 4)) {
      const spec = { kind, seed };
      const state = answered(started(spec), rightTexts(spec));
      expect(state.exercise?.progress).toMatchObject({ attempts: 1, correct: true });
      expect(exerciseIsOpen(state.exercise)).toBe(false);
      expect(exerciseResult(state.exercise)).toEqual({
        exercise: kind,
        seed,
        correct: true,
        attempts: 1,
        answer: core.exerciseAnswer(spec),
        diagnosis: null,
      });
    }
  });

  test.each(['', '1,5 2', '1e400', 'two'])("the unreadable answer %j shows the core's sentence and is no attempt", (text) => {
    const spec = { kind: 'coefficient' as ExerciseKind, seed: 5 };
    const state = answered(started(spec, 1), [text]);
    const progress = state.exercise?.progress;
    expect(progress?.attempts).toBe(0);
    expect(progress?.grade?.attempted).toBe(false);
    expect(progress?.grade?.message).toMatch(/empty|not a number|too large/);
    expect(exerciseIsOpen(state.exercise)).toBe(true);
    expect(exerciseResult(state.exercise)).toBeNull();
  });

  test('a slip is named in the result; the hint is shown on request only after a wrong answer', () => {
    const spec = { kind: 'slope' as ExerciseKind, seed: SEEDS.find((seed) => core.exerciseSlips({ kind: 'slope', seed }).length > 0) ?? 1 };
    const [slip] = core.exerciseSlips(spec);
    if (slip === undefined) throw new Error('no slip');
    const fresh = started(spec);
    expect(showHint(fresh)).toBe(fresh);
    const slipped = answered(fresh, slip.values.map(String));
    expect(exerciseResult(slipped.exercise)?.diagnosis).toBe(slip.code);
    expect(slipped.exercise?.progress?.hintShown).toBe(false);
    const hinted = showHint(slipped);
    expect(hinted.exercise?.progress?.hintShown).toBe(true);
    expect(showHint(hinted)).toBe(hinted);
  });

  test('wrong answers count up to the attempts allowed; then the stepper opens at the worked step', () => {
    const spec = { kind: 'system-row' as ExerciseKind, seed: 9 };
    let state = started(spec, 2);
    state = answered(state, wrongTexts(spec));
    expect(state.exercise?.progress?.attempts).toBe(1);
    expect(exerciseIsOpen(state.exercise)).toBe(true);
    expect(state.view.panels).toEqual(DEFAULT_STATE.view.panels);
    state = answered(state, wrongTexts(spec));
    expect(exerciseIsOpen(state.exercise)).toBe(false);
    expect(exerciseResult(state.exercise)).toMatchObject({ correct: false, attempts: 2, diagnosis: null });
    expect(state.view.panels).toContain('stepper');
    expect(state.view.step).toEqual(workedStep(core.exercise(spec).target, state.curve.points.length, state.curve.bspline.degree));
    // Closed: further answers change nothing.
    expect(answered(state, rightTexts(spec))).toBe(state);
  });
});

describe("the curve stays the core's while the exercise is open", () => {
  test('an edit of the curve is refused (no change, so no undo step); a selection passes', () => {
    const state = started({ kind: 'coefficient', seed: 11 });
    expect(keepExerciseCurve(state, movePoint(state, 0, [9, 9]))).toBe(state);
    const selected = selectPoint(state, 1);
    expect(keepExerciseCurve(state, selected)).toBe(selected);
    // A change of both: the selection passes, the curve stays.
    const both = selectPoint(movePoint(state, 0, [9, 9]), 1);
    const kept = keepExerciseCurve(state, both);
    expect(kept.curve.points).toBe(state.curve.points);
    expect(kept.view.selectedPoint).toBe(1);
  });

  test("the family's settings are the curve's too: the mode, continuity, bias and knot shapes stay", () => {
    const state = started({ kind: 'slope', seed: 4 });
    expect(keepExerciseCurve(state, setCurveMode(state, 'function'))).toBe(state);
    expect(keepExerciseCurve(state, setContinuity(state, 0.5))).toBe(state);
    expect(keepExerciseCurve(state, setKnotShape(state, 1, { bias: 1 }))).toBe(state);
  });

  test("starting an exercise from a function with its own knot shapes gives the core's parametric curve", () => {
    const shaped = setKnotShape(setContinuity(setCurveMode(DEFAULT_STATE, 'function'), 0.5), 1, { bias: 1 });
    const state = withExerciseCurve(setExercise(shaped, { kind: 'coefficient', seed: 11, attemptsAllowed: DEFAULT_ATTEMPTS }), (given) =>
      core.anyExercise(given),
    );
    expect([state.curve.mode, state.curve.continuity, state.curve.bias, state.curve.knotShapes]).toEqual(['curve', 0, 0, []]);
  });

  test('once the exercise is closed, or for a new exercise, edits pass', () => {
    const spec = { kind: 'coefficient' as ExerciseKind, seed: 11 };
    const done = answered(started(spec), rightTexts(spec));
    const moved = movePoint(done, 0, [9, 9]);
    expect(keepExerciseCurve(done, moved)).toBe(moved);
    const other = setExercise(started(spec), { kind: 'slope', seed: 2, attemptsAllowed: 3 });
    expect(keepExerciseCurve(started(spec), other)).toBe(other);
  });
});

describe('the worked step', () => {
  test.each(EXERCISE_KINDS)("%s: the stepper's step at workedStep shows the core's answer", (kind) => {
    for (const seed of SEEDS) {
      const spec = { kind, seed };
      const state = started(spec);
      const { target } = core.exercise(spec);
      const solution = core.solver().solve(toSplineInput(state.curve));
      const position = workedStep(target, state.curve.points.length, state.curve.bspline.degree);
      const step = buildStep(position, {
        curve: state.curve,
        solution,
        ubar: ubarOf(state.view.step),
        evaluate: (interval, ubar) => solution.evaluate(interval, ubar),
        t: english,
      });
      const shown = step.values.flatMap((value) => numbersOf(value));
      for (const value of core.exerciseAnswer(spec)) {
        expect(
          shown.some((number) => Math.abs(number - value) <= 1e-9 * Math.max(1, Math.abs(value))),
          `${kind} ${seed}: ${value} in ${step.title}`,
        ).toBe(true);
      }
    }
  });
});

/** The target's value(s) read from a solve of the started state (core/layout.ts's reading of the solution). */
function targetValues(target: ExerciseTarget, solution: Solution): number[] {
  const coordinate = (pair: Vec2, axis: 'x' | 'y' | null): number => pair[axis === 'y' ? 1 : 0];
  const system = solution.system;
  switch (target.type) {
    case 'coefficient':
      return [coordinate(coefficientsOf(solution, target.interval)[`a${target.power}` as 'a0'], target.axis)];
    case 'slope':
      return [coordinate(pairAt(solution.slopes, target.knot), target.axis)];
    case 'knot':
      return [solution.knots[target.index] ?? Number.NaN];
    case 'system-row': {
      const i = target.row;
      if (system === null) return [];
      return [
        system.lower[i] ?? Number.NaN,
        system.diagonal[i] ?? Number.NaN,
        system.upper[i] ?? Number.NaN,
        coordinate(pairAt(system.rhs, i), target.axis),
      ];
    }
    case 'thomas-step': {
      if (system === null) return [];
      const { steps } = system;
      const i = target.row;
      if (target.quantity === 'pivot') return [steps.pivot[i] ?? Number.NaN];
      if (target.quantity === 'upper-prime') return [steps.upperPrime[i] ?? Number.NaN];
      return [coordinate(pairAt(target.quantity === 'rhs-prime' ? steps.rhsPrime : steps.solution, i), target.axis)];
    }
  }
}
