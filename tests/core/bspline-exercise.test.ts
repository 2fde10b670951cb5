/**
 * The B-spline exercises through the typed entry (web/src/core/bspline-exercise.ts over the second
 * wasm module): each answer against its definition computed here (Cox–de Boor's recursion, de
 * Boor's combination from the givens, the rational curve Σ N w P / Σ N w), the grades (right, a
 * slip by its formula, unreadable), the exercise text, the state that starts one and its worked
 * step, the CLI's key, and the stepper's walk of de Boor against the B-spline core's curve.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { printable } from '../../web/src/cli/exercise';
import {
  BSPLINE_EXERCISE_KINDS,
  type BSplineCore,
  type BSplineExercise,
  type BSplineExerciseKind,
  loadBSplineCore,
  loadSplineCore,
  type SplineCore,
  type Vec2,
} from '../../web/src/core';
import { readAssignmentText, readExerciseText } from '../../web/src/core/exercise-text';
import { english, loadLanguage } from '../../web/src/messages';

/** French is fetched on demand, as in the app. */
const french = await loadLanguage('fr');

import { deBoorCombinations, deBoorPhaseAt, deBoorStepIndex } from '../../web/src/state/derivation';
import { recordAnswer, setExercise, startExercise, workedStep } from '../../web/src/state/exercise';
import { DEFAULT_STATE } from '../../web/src/state/state';
import type { StepInput } from '../../web/src/views/stepper/step-types';
import { buildStep } from '../../web/src/views/stepper/steps';

const SEEDS = 40;

let core: SplineCore;
let bsplines: BSplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
  bsplines = await loadBSplineCore();
});

/** N_{i,p}(u) by the recursion (half-open spans), 0/0 taken as 0. */
function coxDeBoor(knots: readonly number[], i: number, p: number, u: number): number {
  const at = (j: number): number => knots[j] ?? Number.NaN;
  if (p === 0) return at(i) <= u && u < at(i + 1) ? 1 : 0;
  const fraction = (a: number, b: number): number => (b === 0 ? 0 : a / b);
  return (
    fraction(u - at(i), at(i + p) - at(i)) * coxDeBoor(knots, i, p - 1, u) +
    fraction(at(i + p + 1) - u, at(i + p + 1) - at(i + 1)) * coxDeBoor(knots, i + 1, p - 1, u)
  );
}

/** C(u) = Σ N_i w_i P_i / Σ N_i w_i. */
function rationalPoint(exercise: BSplineExercise, weights: readonly number[]): Vec2 {
  const { knots, degree, control } = exercise.bspline;
  let [x, y, w] = [0, 0, 0];
  control.forEach(([px, py], i) => {
    const n = coxDeBoor(knots, i, degree, exercise.parameter) * (weights[i] ?? 1);
    x += n * px;
    y += n * py;
    w += n;
  });
  return [x / w, y / w];
}

function close(actual: number, expected: number, tolerance = 1e-12): boolean {
  return Math.abs(actual - expected) <= tolerance * Math.max(1, Math.abs(expected));
}

function given(exercise: BSplineExercise, quantity: string, index: number, axis: string | null = null): number {
  const found = exercise.givens.find((g) => g.quantity === quantity && g.index === index && g.axis === axis);
  if (found === undefined) throw new Error(`no given ${quantity} ${index} ${axis}`);
  return found.value;
}

describe('the answers are the definitions', () => {
  it.each(BSPLINE_EXERCISE_KINDS)('%s, seeds 0 to 39', (kind) => {
    for (let seed = 0; seed < SEEDS; seed += 1) {
      const exercise = core.bsplineExercise({ kind, seed });
      const answer = core.bsplineExerciseAnswer({ kind, seed });
      const { knots, degree } = exercise.bspline;
      const { target, parameter: u } = exercise;
      expect(answer).toHaveLength(exercise.answerCount);
      expect(knots[exercise.span]).toBeLessThanOrEqual(u);
      expect(u).toBeLessThan(knots[exercise.span + 1] ?? Number.NaN);
      if (target.type === 'basis-value') {
        expect(close(answer[0] ?? Number.NaN, coxDeBoor(knots, target.index, degree, u))).toBe(true);
      } else if (target.type === 'de-boor-step') {
        const { index: j, level: r } = target;
        const uj = given(exercise, 'knot', j);
        const right = given(exercise, 'knot', j + degree + 1 - r);
        expect([uj, right]).toEqual([knots[j], knots[j + degree + 1 - r]]);
        const alpha = (u - uj) / (right - uj);
        const point = (['x', 'y'] as const).map(
          (axis) => (1 - alpha) * given(exercise, 'de-boor-point', j - 1, axis) + alpha * given(exercise, 'de-boor-point', j, axis),
        );
        expect(close(answer[0] ?? Number.NaN, alpha)).toBe(true);
        expect(close(answer[1] ?? Number.NaN, point[0] ?? Number.NaN)).toBe(true);
        expect(close(answer[2] ?? Number.NaN, point[1] ?? Number.NaN)).toBe(true);
      } else {
        const weights = exercise.bspline.weights.map((w, i) => (i === target.index ? target.weight : w));
        const point = rationalPoint(exercise, weights);
        expect(close(answer[0] ?? Number.NaN, point[target.axis === 'x' ? 0 : 1])).toBe(true);
        // The same point as the B-spline core's curve with the new weight.
        const curve = bsplines.curve({ degree, kind: 'custom', knots, control: exercise.bspline.control, weights });
        const [value] = curve.points([u]);
        expect(close(answer[0] ?? Number.NaN, value?.value[target.axis === 'x' ? 0 : 1] ?? Number.NaN)).toBe(true);
      }
    }
  });
});

describe('grading', () => {
  it('takes the right answer to its digits, names a slip by its value, and refuses what cannot be read', () => {
    const spec = { kind: 'de-boor-step' as const, seed: 3 };
    const right = core.bsplineExerciseAnswer(spec);
    expect(
      core.gradeBSplineExercise(
        spec,
        right.map((value) => value.toPrecision(4)),
      ).correct,
    ).toBe(true);
    // A decimal comma in a field of its own.
    const comma = right.map((value) => value.toPrecision(5).replace('.', ','));
    expect(core.gradeBSplineExercise(spec, comma).correct).toBe(true);
    // A seed whose α is not 1/2 (there 1 − α = α, and the slip is no slip).
    const complemented = Array.from({ length: SEEDS }, (_, seed) => ({ kind: 'de-boor-step' as const, seed })).find((candidate) =>
      core.bsplineExerciseSlips(candidate).some((slip) => slip.code === 'alpha-complement'),
    );
    if (complemented === undefined) throw new Error('some de Boor step has α ≠ 1/2');
    const slip = core.bsplineExerciseSlips(complemented).find((candidate) => candidate.code === 'alpha-complement');
    const grade = core.gradeBSplineExercise(complemented, slip?.values ?? []);
    expect(grade).toMatchObject({ attempted: true, correct: false, slip: { code: 'alpha-complement' } });
    expect(grade.message).toBe(english.say(grade.reason));
    expect(french.say(grade.reason)).toContain('1 - α');
    const wrongPoint = [right[0] ?? 0, (right[1] ?? 0) + 1, right[2] ?? 0];
    const partly = core.gradeBSplineExercise(spec, wrongPoint);
    expect(partly.entries).toEqual([true, false, true]);
    expect(partly.message).toContain('x of d');
    const unread = core.gradeBSplineExercise(spec, ['1', '', '2']);
    expect(unread.attempted).toBe(false);
    expect(core.gradeBSplineExercise({ kind: 'basis-value', seed: 1 }, ['1', '2']).attempted).toBe(false);
  });

  it('names each slip of every kind somewhere, and its sentence in both languages', () => {
    const seen = new Set<string>();
    for (const kind of BSPLINE_EXERCISE_KINDS)
      for (let seed = 0; seed < SEEDS; seed += 1)
        for (const { code, values } of core.bsplineExerciseSlips({ kind, seed })) {
          const grade = core.gradeBSplineExercise({ kind, seed }, values);
          expect(grade.slip?.code).toBe(code);
          expect(french.say(grade.reason)).not.toBe(english.say(grade.reason));
          seen.add(code);
        }
    expect([...seen].sort()).toEqual(
      [
        'degree-below',
        'left-term-only',
        'right-term-only',
        'neighbour-basis',
        'alpha-complement',
        'points-swapped',
        'level-left-out',
        'denominator-left-out',
        'weight-unchanged',
        'neighbour-weight',
      ].sort(),
    );
  });
});

describe('the exercise text, the state and the worked step', () => {
  it('reads the B-spline kinds and refuses a target for them', () => {
    expect(readExerciseText('weight-effect,12,2', 'exercise')).toEqual({
      ok: true,
      value: { kind: 'weight-effect', seed: 12, attemptsAllowed: 2 },
    });
    const refused = readExerciseText('basis-value,12,2,1', 'exercise');
    expect(refused.ok).toBe(false);
    if (!refused.ok) expect(english.say(refused.reason)).toContain('draws its own from the seed');
  });

  it("is an assignment's item like any other, but not on a shared curve", () => {
    const read = readAssignmentText('basis-value,3,2;de-boor-step,4,1;coefficient,7,2;weights:1,2,1', 'assignment');
    expect(read.ok && read.value.items.map((item) => [item.kind, item.seed, item.attemptsAllowed, item.weight])).toEqual([
      ['basis-value', 3, 2, 1],
      ['de-boor-step', 4, 1, 2],
      ['coefficient', 7, 2, 1],
    ]);
    expect(readAssignmentText('weight-effect,3,2;curve:7', 'assignment').ok).toBe(false);
  });

  it('starts on the core curve with the B-spline panel at u, and closes on the worked de Boor step', () => {
    const spec = { kind: 'de-boor-step' as const, seed: 5 };
    const exercise = core.bsplineExercise(spec);
    const state = startExercise(setExercise(DEFAULT_STATE, { ...spec, attemptsAllowed: 1 }), exercise);
    expect(state.curve.points).toEqual(exercise.bspline.control);
    expect(state.curve.bspline).toMatchObject({
      degree: exercise.bspline.degree,
      kind: 'custom',
      knots: exercise.bspline.knots,
      weights: exercise.bspline.weights,
    });
    expect(state.view.panels).toContain('bspline');
    const [start = 0, end = 1] = [exercise.bspline.knots[exercise.bspline.degree], exercise.bspline.knots[exercise.bspline.control.length]];
    expect(close(start + (end - start) * state.view.bsplineAt, exercise.parameter)).toBe(true);
    const wrong = core.gradeBSplineExercise(spec, ['0', '0', '0']);
    const closed = recordAnswer(state, wrong, [0, 0, 0], exercise.target);
    expect(closed.view.panels).toContain('stepper');
    expect(closed.view.step).toEqual(workedStep(exercise.target, exercise.bspline.control.length, exercise.bspline.degree));
    // That step is the combination asked, as the stepper builds it on the B-spline core's curve.
    const step = walkStep(exercise, closed.view.step);
    const alpha = step.values.find((value) => value.key === 'bspline.alpha');
    const point = step.values.find((value) => value.key === 'bspline.point');
    const answer = core.bsplineExerciseAnswer(spec);
    expect(alpha).toMatchObject({ index: exercise.target.index, value: answer[0] });
    expect(point?.value).toEqual([answer[1], answer[2]]);
  });
});

/** The stepper's sub-step at `position` of the walk of `exercise`'s curve at its u. */
function walkStep(exercise: BSplineExercise, position: { stage: number; index: number }, selected: number | null = null) {
  const { degree, knots, control, weights } = exercise.bspline;
  const curve = bsplines.curve({ degree, kind: 'custom', knots, control, weights });
  const construction = curve.deBoor(exercise.parameter);
  const solution = core.solve({ points: control });
  const input: StepInput = {
    t: english,
    curve: DEFAULT_STATE.curve,
    solution,
    ubar: 0.5,
    evaluate: () => {
      throw new Error('the walk evaluates no Hermite interval');
    },
    bspline: { curve, parameter: exercise.parameter, construction, selected },
    deBoor: { degree },
  };
  return buildStep(position, input);
}

describe("the stepper's walk of de Boor", () => {
  it.each(['de-boor-step', 'weight-effect'] as BSplineExerciseKind[])('%s curves: every step against the definitions', (kind) => {
    for (let seed = 0; seed < 10; seed += 1) {
      const exercise = core.bsplineExercise({ kind, seed });
      const { degree: p, knots, control, weights } = exercise.bspline;
      const u = exercise.parameter;
      const count = deBoorCombinations(p) + 2;
      expect(deBoorPhaseAt(count - 1, p)).toEqual({ phase: 'result' });
      expect(deBoorStepIndex(p, p + 1, 0)).toBe(count - 1);
      // Stage 1: the Cox–de Boor table's N_{i,p}(u) of the selected point.
      const selected = exercise.span;
      const first = walkStep(exercise, { stage: 1, index: 0 }, selected).values.find((value) => value.key === 'bspline.basis');
      expect(close(Number(first?.value), coxDeBoor(knots, selected, p, u))).toBe(true);
      // Stage 2: the homogeneous points of the span.
      const start = walkStep(exercise, { stage: 2, index: 0 });
      for (const value of start.values.filter((v) => v.key === 'bspline.start')) {
        const j = value.index ?? -1;
        const w = weights[j] ?? Number.NaN;
        expect(value.value).toEqual([(control[j]?.[0] ?? 0) * w, (control[j]?.[1] ?? 0) * w]);
      }
      // Stage 3: each combination is (1 − α) d_{j−1} + α d_j with α from the knots.
      for (let index = 1; index < count - 1; index += 1) {
        const phase = deBoorPhaseAt(index, p);
        if (phase.phase !== 'combination') throw new Error(`step ${index} is a combination`);
        const step = walkStep(exercise, { stage: 3, index });
        const read = (key: string) => step.values.find((value) => value.key === key);
        const j = read('bspline.alpha')?.index ?? -1;
        const r = phase.level;
        expect(j).toBe(exercise.span - p + r + phase.offset);
        const alpha = (u - (knots[j] ?? 0)) / ((knots[j + p + 1 - r] ?? 0) - (knots[j] ?? 0));
        expect(close(Number(read('bspline.alpha')?.value), alpha)).toBe(true);
        const [left, right, point] = ['bspline.left', 'bspline.right', 'bspline.point'].map((key) => read(key)?.value as Vec2);
        for (const k of [0, 1] as const)
          expect(close(point?.[k] ?? Number.NaN, (1 - alpha) * (left?.[k] ?? 0) + alpha * (right?.[k] ?? 0))).toBe(true);
      }
      // The result: C(u) as Σ N w P / Σ N w, and, rational, the division by W.
      const result = walkStep(exercise, { stage: 3, index: count - 1 });
      const value = result.values.find((v) => v.key === 'bspline.value')?.value as Vec2;
      const expected = rationalPoint(exercise, weights);
      expect(close(value[0], expected[0]) && close(value[1], expected[1])).toBe(true);
      if (weights.some((w) => w !== 1)) {
        const [x, y] = (result.values.find((v) => v.key === 'bspline.homogeneousValue')?.value ?? [Number.NaN, Number.NaN]) as Vec2;
        const w = Number(result.values.find((v) => v.key === 'bspline.weightValue')?.value);
        expect(close(x / w, value[0]) && close(y / w, value[1])).toBe(true);
        expect(result.prose.flat().join(' ')).toContain('dividing its coordinates by its weight W');
      }
    }
  });
});

describe('the CLI', () => {
  it("prints each B-spline kind's question, answer, usual wrong answers and link", () => {
    for (const kind of BSPLINE_EXERCISE_KINDS) {
      const printed = printable(core, kind, 7, null);
      expect(printed.link).toBe(`#exercise=${kind},7`);
      expect(printed.answerText).toBe(core.bsplineExerciseAnswer({ kind, seed: 7 }).join(' '));
      expect(printed.json).toMatchObject({ spec: { kind, seed: 7 }, answer: core.bsplineExerciseAnswer({ kind, seed: 7 }) });
      expect(printed.sheetItem).toContain('Degree $p =');
    }
  });
});
