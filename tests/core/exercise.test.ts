/**
 * Exercises through wasm: every kind drawn from a seed, graded right and wrong, each slip named
 * with its sentences, bad answers as no attempt with one sentence, and the same seed giving the
 * same exercise.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import {
  EXERCISE_KINDS,
  type ExerciseSpec,
  loadSplineCore,
  readAnswer,
  type SlipCode,
  type SplineCore,
  SplineError,
} from '../../web/src/core';
import { loadLanguage } from '../../web/src/messages';

/** French is fetched on demand, as in the app. */
const french = await loadLanguage('fr');

let core: SplineCore;

beforeAll(async () => {
  core = await loadSplineCore();
});

/** Enough seeds of each kind for every slip to show up. */
const SEEDS = Array.from({ length: 120 }, (_, seed) => seed);

/** Every slip of the catalogue (docs/SLIPS.md). */
const ALL_SLIPS: readonly SlipCode[] = [
  'swapped-a2-a3',
  'difference-reversed',
  'knot-gaps-left-out',
  'swapped-a2-a3-sign-flipped',
  'tension-factor-left-out',
  'plain-average',
  'same-interval-average',
  'opposite-interval-average',
  'finite-difference-slope',
  'average-not-divided',
  'uniform-knots',
  'chordal-for-centripetal',
  'centripetal-for-chordal',
  'distance-not-rooted',
  'step-not-summed',
  'natural-end-row',
  'gaps-swapped',
  'lower-upper-swapped',
  'factor-three-left-out',
  'gaps-swapped-sign-flipped',
  'diagonal-instead-of-pivot',
  'division-left-out',
  'sign-flipped',
  'off-by-one',
];

describe('exercises', () => {
  it('draws every kind with its target, givens and answer count, never the answer among the prompt', () => {
    const targets = new Set<string>();
    for (const kind of EXERCISE_KINDS) {
      for (const seed of SEEDS.slice(0, 40)) {
        const exercise = core.exercise({ kind, seed });
        expect(exercise.kind).toBe(kind);
        expect(exercise.seed).toBe(seed);
        targets.add(exercise.target.type);
        expect(exercise.answerCount).toBe(exercise.target.type === 'system-row' ? 4 : 1);
        expect(core.exerciseAnswer(exercise)).toHaveLength(exercise.answerCount);
        expect(exercise.curve.points.length).toBeGreaterThanOrEqual(4);
        expect(() => core.solve(exercise.curve)).not.toThrow();
        const { target } = exercise;
        if (target.type === 'thomas-step' && target.quantity === 'solution') {
          expect(exercise.givens.some((given) => given.quantity === 'solution' && given.index === target.row)).toBe(false);
        }
      }
    }
    expect([...targets].sort()).toEqual(['coefficient', 'knot', 'slope', 'system-row', 'thomas-step']);
  });

  it('grades the right answer right and a far one wrong in every kind, with a hint for the wrong one', () => {
    for (const kind of EXERCISE_KINDS) {
      for (const seed of SEEDS.slice(0, 20)) {
        const spec = { kind, seed };
        const answer = core.exerciseAnswer(spec);
        const right = core.gradeExercise(spec, answer.map(String));
        expect(right, `${kind} ${seed}`).toMatchObject({ attempted: true, correct: true, slip: null, message: 'Right.', hint: null });
        const wrong = core.gradeExercise(
          spec,
          answer.map((value) => 1000 + 7 * value),
        );
        expect(wrong).toMatchObject({ attempted: true, correct: false, slip: null });
        expect(wrong.message).toMatch(/^Not right yet/);
        expect(wrong.hint).toMatch(/=/);
      }
    }
  });

  it('names every slip with its sentence and hint', () => {
    const named = new Set<SlipCode>();
    for (const kind of EXERCISE_KINDS) {
      for (const seed of SEEDS) {
        const spec = { kind, seed };
        for (const { code, values } of core.exerciseSlips(spec)) {
          // No two slips listed give one value, so each listed value is graded as its own slip.
          const grade = core.gradeExercise(spec, values);
          expect(grade.slip?.code, `${kind} ${seed}`).toBe(code);
          if (named.has(code) || grade.slip === null) continue;
          expect(grade.correct).toBe(false);
          expect(grade.message).toBe(grade.slip.message);
          expect(grade.hint).toBe(grade.slip.hint);
          expect(grade.slip.message.length).toBeGreaterThan(20);
          named.add(code);
        }
      }
    }
    expect([...named].sort()).toEqual([...ALL_SLIPS].sort());
  });

  it('grades to the digits shown: at least three, rounded or cut off, with a decimal comma in a field', () => {
    // Slope exercise 7: m_1 of x on a closed uniform cardinal curve, c = 0.5: 0.675.
    const spec: ExerciseSpec = { kind: 'slope', seed: 7 };
    expect(core.exerciseAnswer(spec)).toEqual([0.675]);
    const correct = (answer: string): boolean => core.gradeExercise(spec, answer).correct;
    for (const answer of ['0.675', ' 0.675 ', '0,675', '0.6750', '6.75e-1', '+0.675']) expect(correct(answer), answer).toBe(true);
    for (const answer of ['0.68', '0.67', '0.7', '0.676', '-0.675']) expect(correct(answer), answer).toBe(false);
    expect(core.gradeExercise(spec, '-0.675').slip?.code).toBe('sign-flipped');
    expect(core.gradeExercise(spec, '−0.675').slip?.code).toBe('sign-flipped');
  });

  it('reads a row as four fields or one text, and says which entries are off', () => {
    // System-row exercise 7: row 1 of x with h_0 = 2, h_1 = 1.5: [1.5, 7, 2 | -22.675].
    const spec: ExerciseSpec = { kind: 'system-row', seed: 7 };
    expect(core.exerciseAnswer(spec)).toEqual([1.5, 7, 2, -22.675]);
    for (const answer of ['1.5 7 2 -22.675', '1.5, 7, 2, -22.675', '1.5; 7; 2; -22.675', ['1,5', '7', '2', '-22,675']]) {
      expect(core.gradeExercise(spec, answer).correct, String(answer)).toBe(true);
    }
    const grade = core.gradeExercise(spec, '1.5 8 2 -22.675');
    expect(grade).toMatchObject({
      correct: false,
      entries: [true, false, true, true],
      slip: null,
      message: 'Not right yet: diagonal_{1} is off.',
    });
    // The numbers are named as the fields read them (lower₁, diagonal₁), in the student's language.
    const many = core.gradeExercise(spec, '1.5 8 3 -22');
    expect(many.message).toBe('Not right yet: diagonal_{1}, upper_{1} and d_{1} are off.');
    expect(french.say(many.reason)).toBe('Pas encore juste\u00a0: diagonale_{1}, supérieur_{1} et d_{1} sont faux.');
    expect(core.gradeExercise(spec, '1 4 1 -21.6').slip?.code).toBe('knot-gaps-left-out');
    // h_0 = 2 and h_1 = 1.5 swapped, in either form of d_1 (docs/SLIPS.md).
    expect(core.gradeExercise(spec, '2 7 1.5 -22.325').slip?.code).toBe('gaps-swapped');
    expect(core.gradeExercise(spec, '2 7 1.5 -21.6').slip?.code).toBe('gaps-swapped');
  });

  it('counts a bad answer as no attempt, with one sentence', () => {
    const one: ExerciseSpec = { kind: 'coefficient', seed: 7 };
    const row: ExerciseSpec = { kind: 'system-row', seed: 7 };
    const cases: [ExerciseSpec, Parameters<SplineCore['gradeExercise']>[1], RegExp][] = [
      [one, '', /^Your answer is empty: type a number\.$/],
      [one, '   ', /is empty/],
      [one, 'abc', /^Your answer, "abc", is not a number: write it like 2\.5/],
      [one, '1.2.3', /is not a number/],
      [one, '1,2,3', /is not a number/],
      [one, '1e400', /^Your answer, 1e400, is too large to be a number\.$/],
      [one, '1e-400', /too small to tell from 0/],
      [one, [Number.NaN], /is not a finite number/],
      [one, ['1', '2'], /^This answer is one number; 2 were given\.$/],
      [row, '1 2 3', /^This answer needs 4 numbers \(lower_\{1\}, diagonal_\{1\}, upper_\{1\} and d_\{1\}\); 3 were given\.$/],
      [row, '', /needs 4 numbers.*0 were given/],
      [row, ['1', '', '1', '2'], /^diagonal_\{1\} is empty/],
      [row, '1 4 1 1,5', /needs 4 numbers.*5 were given/],
    ];
    for (const [spec, answer, message] of cases) {
      const grade = core.gradeExercise(spec, answer);
      expect(grade, JSON.stringify(answer)).toMatchObject({ attempted: false, correct: false, entries: [], slip: null, hint: null });
      expect(grade.message).toMatch(message);
    }
  });

  it('counts significant digits as written', () => {
    const digits = (text: string): number => {
      const read = readAnswer(text, 1);
      if (typeof read === 'string') throw new Error(read);
      return read[0]?.digits ?? -1;
    };
    expect([digits('2.50'), digits('0.050'), digits('200'), digits('-1.25e3'), digits('0'), digits('3,14159')]).toEqual([3, 2, 3, 3, 0, 6]);
    const numbers = readAnswer([1.5e21], 1);
    expect(numbers).toEqual([{ value: 1.5e21, digits: 2 }]);
    expect(readAnswer([-0.675], 1)).toEqual([{ value: -0.675, digits: 3 }]);
  });

  it('gives the same exercise for the same seed, run after run', () => {
    const exercise = core.exercise({ kind: 'coefficient', seed: 7 });
    expect(exercise.curve).toEqual({
      points: [
        [1, -2],
        [-2, -0.7],
        [3.7, 3],
        [0, -2],
      ],
      closed: true,
      parametrization: 'centripetal',
      alpha: 0.5,
      method: 'not-a-knot',
    });
    expect(exercise.target).toEqual({ type: 'coefficient', interval: 0, power: 1, axis: 'x' });
    for (const kind of EXERCISE_KINDS) {
      expect(core.exercise({ kind, seed: 4_000_000_000 })).toEqual(core.exercise({ kind, seed: 4_000_000_000 }));
      expect(core.exercise({ kind, seed: 1 })).not.toEqual(core.exercise({ kind, seed: 2 }));
    }
  });

  it('refuses an unknown kind or a seed that is not a whole number from 0 to 2³² - 1', () => {
    for (const spec of [
      { kind: 'spline', seed: 1 },
      { kind: 'slope', seed: -1 },
      { kind: 'slope', seed: 1.5 },
      { kind: 'slope', seed: 2 ** 32 },
    ]) {
      expect(() => core.exercise(spec as ExerciseSpec)).toThrow(SplineError);
    }
  });
});
