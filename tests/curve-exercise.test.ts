/**
 * Exercise kinds 5 and 6 in Node: the typed core's reading of the wasm exercises, their grades and
 * sentences; the state changes (start, a pick, a check, what an open exercise lets change); the
 * link (the settings of "which one made this curve" never in it, the round trip, old links still
 * read); and the CLI's answer key against the grading the page uses.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { runExercise } from '../web/src/cli/exercise';
import {
  choiceInput,
  loadSplineCore,
  type MakeItSoExercise,
  type SplineCore,
  SplineError,
  type SplineInput,
  type Vec2,
  type WhichCurveExercise,
} from '../web/src/core';
import { english } from '../web/src/messages';
import { movePoint } from '../web/src/state/curve-edits';
import {
  editableSetting,
  exerciseHidesSettings,
  exerciseIsOpen,
  exerciseResult,
  exerciseWithholdsNumbers,
  keepExerciseCurve,
  recordAnswer,
  recordPick,
  setExercise,
  withExerciseCurve,
} from '../web/src/state/exercise';
import { setTension } from '../web/src/state/settings';
import { DEFAULT_STATE, type EditorState, toSplineInput } from '../web/src/state/state';
import { decodeHash, encodeHash } from '../web/src/state/url';
import type { TreeNode } from '../web/src/ui/tree';
import { curveText } from '../web/src/views/description/curve-text';
import { stateWith } from './state-fixture';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

const SEEDS = Array.from({ length: 30 }, (_, i) => i * 11 + 2);

function which(seed: number): WhichCurveExercise {
  const exercise = core.curveExercise({ kind: 'which-curve', seed });
  if (exercise.kind !== 'which-curve') throw new Error('not kind 5');
  return exercise;
}

function makeItSo(seed: number): MakeItSoExercise {
  const exercise = core.curveExercise({ kind: 'make-it-so', seed });
  if (exercise.kind !== 'make-it-so') throw new Error('not kind 6');
  return exercise;
}

/** The state of a link to the exercise, started on the core's curve. */
function started(kind: 'which-curve' | 'make-it-so', seed: number, attempts = 3): EditorState {
  return withExerciseCurve(setExercise(DEFAULT_STATE, { kind, seed, attemptsAllowed: attempts }), (setting) => core.anyExercise(setting));
}

/** The largest distance between two curves at the same ū of the same interval (sampled by the core). */
function distance(a: SplineInput, b: SplineInput): number {
  const [first, second] = [core.solver().solve(a), core.solver().solve(b)];
  const [p, q] = [first.sample(8).value, second.sample(8).value];
  let largest = p.length === q.length ? 0 : Number.POSITIVE_INFINITY;
  for (let i = 0; i + 1 < p.length; i += 2)
    largest = Math.max(largest, Math.hypot((p[i] ?? 0) - (q[i] ?? 0), (p[i + 1] ?? 0) - (q[i + 1] ?? 0)));
  return largest;
}

describe('which one made this curve', () => {
  test("the started state draws the core's curve, and each pick is right exactly when its curve is that curve", () => {
    for (const seed of SEEDS) {
      const exercise = which(seed);
      const state = started('which-curve', seed);
      const right = core.whichCurveAnswer(seed);
      expect(right.length).toBeGreaterThan(0);
      expect(right.length).toBeLessThan(exercise.choices.length);
      for (const [i, choice] of exercise.choices.entries()) {
        const apart = distance(toSplineInput(state.curve), {
          points: exercise.curve.points,
          closed: exercise.curve.closed,
          ...choiceInput(choice),
        });
        const grade = core.gradeWhichCurve(seed, i);
        expect(grade.attempted).toBe(true);
        // Same curve (to rounding) or visibly another one: never in between.
        expect(apart < 1e-9 || apart > 0.04).toBe(true);
        expect(grade.correct, `seed ${seed} choice ${i}`).toBe(apart < 1e-9);
        expect(right.includes(i)).toBe(grade.correct);
        if (!grade.correct && grade.slip !== null) {
          expect(grade.message).toBe(grade.slip.message);
          expect(english.say(grade.slip.reason)).toBe(grade.slip.message);
        }
      }
    }
  });

  test('no pick is no attempt; a pick that is not a choice is refused by the core with a sentence', () => {
    const none = core.gradeWhichCurve(3, null);
    expect(none).toMatchObject({ attempted: false, correct: false, message: 'Pick one of the choices first.' });
    expect(() => core.gradeWhichCurve(3, 9)).toThrow(SplineError);
    expect(() => core.curveExercise({ kind: 'which-curve', seed: -1 })).toThrow(/seed/);
  });

  test('a wrong pick counts; the last wrong one closes the exercise and the canvas compares it with the curve', () => {
    const seed = SEEDS.find((candidate) => {
      const exercise = which(candidate);
      return exercise.question !== 'tension' && core.whichCurveAnswer(candidate).length < exercise.choices.length;
    });
    if (seed === undefined) throw new Error('no seed with a comparable pick');
    const exercise = which(seed);
    const wrong = exercise.choices.findIndex((_, i) => !core.whichCurveAnswer(seed).includes(i));
    let state = started('which-curve', seed, 2);
    expect(exerciseHidesSettings(state.exercise)).toBe(true);
    expect(exerciseWithholdsNumbers(state.exercise)).toBe(true);
    state = recordPick(state, core.gradeWhichCurve(seed, null), null, null);
    expect(state.exercise?.progress?.attempts).toBe(0);
    for (let attempt = 1; attempt <= 2; attempt += 1) {
      // As the store applies it: through keepExerciseCurve.
      const before = state;
      state = keepExerciseCurve(before, recordPick(before, core.gradeWhichCurve(seed, wrong), wrong, exercise.choices[wrong] ?? null));
      expect(state.exercise?.progress?.attempts).toBe(attempt);
    }
    expect(exerciseIsOpen(state.exercise)).toBe(false);
    expect(exerciseHidesSettings(state.exercise)).toBe(false);
    const picked = exercise.choices[wrong];
    const compare = state.view.overlays.compare;
    expect(compare).not.toBeNull();
    expect(compare).toMatchObject({ parametrization: picked?.parametrization });
    expect(exerciseResult(state.exercise)).toEqual({
      exercise: 'which-curve',
      seed,
      correct: false,
      attempts: 2,
      answer: [wrong],
      diagnosis: core.gradeWhichCurve(seed, wrong).slip?.code ?? null,
    });
  });

  test('its link is the exercise alone: no setting of the curve, and it opens the same curve', () => {
    for (const seed of SEEDS.slice(0, 10)) {
      const state = started('which-curve', seed, 4);
      const hash = encodeHash(state);
      expect(hash).toMatch(new RegExp(`^#v=1&check=[0-9a-f]{8}&exercise=which-curve,${seed},4$`));
      const decoded = decodeHash(hash);
      if (!decoded.ok) throw new Error(decoded.message);
      const reopened = withExerciseCurve(decoded.state, (setting) => core.anyExercise(setting));
      expect(toSplineInput(reopened.curve)).toEqual(toSplineInput(state.curve));
    }
    // The links of kinds 1 to 4 are read as before.
    const old = decodeHash('#exercise=coefficient,7,3');
    expect(old.ok && old.state.exercise).toEqual({ kind: 'coefficient', seed: 7, attemptsAllowed: 3, progress: null });
  });

  test("the description says the curve's shape but neither its method, its knots, its tension nor its slopes", () => {
    for (const seed of SEEDS.slice(0, 8)) {
      const state = started('which-curve', seed);
      const solution = core.solver().solve(toSplineInput(state.curve));
      const { summary, tree } = curveText(english, { state, solution, description: solution.describe() });
      const words = (node: TreeNode): string[] => [node.label, ...node.children().flatMap(words)];
      const text = [summary, ...words(tree)].join('\n');
      expect(text).toContain('A curve whose method is the exercise, knots not shown');
      expect(text).not.toMatch(/u = |slope|spline,|chordal|centripetal|uniform|Tension/i);
    }
  });

  test('while it is open no edit changes the curve', () => {
    const state = started('which-curve', 5);
    expect(keepExerciseCurve(state, setTension(state, 0.9))).toBe(state);
    expect(keepExerciseCurve(state, movePoint(state, 0, [9, 9]))).toBe(state);
    expect(editableSetting(state.exercise)).toBeNull();
  });
});

describe('make it so', () => {
  test('the start is off by more than the tolerance and says how far; the answer key meets the goal', () => {
    for (const seed of SEEDS) {
      const exercise = makeItSo(seed);
      const tension = exercise.curve.tension ?? 0;
      const start = core.checkMakeItSo(exercise, { points: exercise.curve.points, tension });
      expect(start).toMatchObject({ attempted: true, correct: false });
      const off = Number(/(?:passes|is|goes|by) ([0-9.]+)/.exec(start.message)?.[1]);
      expect(off, start.message).toBeGreaterThan(exercise.tolerance);
      expect(start.hint).not.toBeNull();
      const key = core.makeItSoAnswer(seed);
      expect(core.checkMakeItSo(exercise, key), `seed ${seed}`).toMatchObject({ attempted: true, correct: true, hint: null });
    }
  });

  test('the tension goal lets the tension change and nothing else; the point goal moves points but keeps their number', () => {
    const tensionSeed = SEEDS.find((seed) => makeItSo(seed).editable === 'tension');
    const pointSeed = SEEDS.find((seed) => makeItSo(seed).editable === 'points');
    if (tensionSeed === undefined || pointSeed === undefined) throw new Error('seeds of both goals');
    const byTension = started('make-it-so', tensionSeed);
    expect(editableSetting(byTension.exercise)).toBe('tension');
    expect(exerciseWithholdsNumbers(byTension.exercise)).toBe(false);
    expect(keepExerciseCurve(byTension, setTension(byTension, 0.4)).curve.tension).toBe(0.4);
    expect(keepExerciseCurve(byTension, movePoint(byTension, 1, [9, 9]))).toBe(byTension);
    const byPoints = started('make-it-so', pointSeed);
    const moved = keepExerciseCurve(byPoints, movePoint(byPoints, 1, [0.5, 0.25]));
    expect(moved.curve.points[1]).toEqual([0.5, 0.25]);
    const added = stateWith({ points: [...byPoints.curve.points, [7, 7] as Vec2] }, byPoints);
    expect(keepExerciseCurve(byPoints, added)).toBe(byPoints);
    expect(keepExerciseCurve(byPoints, setTension(byPoints, 0.4))).toBe(byPoints);
  });

  test('a check of the key closes it right, and the course page gets the setting the student made', () => {
    const seed = SEEDS.find((candidate) => makeItSo(candidate).editable === 'tension') ?? 0;
    const exercise = makeItSo(seed);
    const key = core.makeItSoAnswer(seed);
    let state = started('make-it-so', seed);
    state = keepExerciseCurve(state, setTension(state, key.tension));
    const grade = core.checkMakeItSo(exercise, { points: state.curve.points, tension: state.curve.tension });
    state = recordAnswer(state, grade, [state.curve.tension], null);
    expect(exerciseIsOpen(state.exercise)).toBe(false);
    expect(exerciseResult(state.exercise)).toEqual({
      exercise: 'make-it-so',
      seed,
      correct: true,
      attempts: 1,
      answer: [key.tension],
      diagnosis: null,
    });
  });

  test('a curve with another number of points is no attempt, with the core sentence', () => {
    const seed = SEEDS.find((candidate) => makeItSo(candidate).editable === 'points') ?? 0;
    const exercise = makeItSo(seed);
    const grade = core.checkMakeItSo(exercise, { points: exercise.curve.points.slice(1), tension: 0 });
    expect(grade.attempted).toBe(false);
    expect(grade.message).toBe(`This exercise keeps its 5 points: move them, but do not add or delete any (the curve has 4).`);
  });
});

describe("the instructor's target", () => {
  test('a link names it after the attempts (or after an empty place for them); it round-trips', () => {
    const named = decodeHash('#exercise=system-row,12,4,2');
    expect(named.ok && named.state.exercise).toEqual({ kind: 'system-row', seed: 12, attemptsAllowed: 4, at: 2, progress: null });
    const defaulted = decodeHash('#exercise=slope,3,,1');
    expect(defaulted.ok && defaulted.state.exercise).toEqual({ kind: 'slope', seed: 3, attemptsAllowed: 3, at: 1, progress: null });
    if (!named.ok) throw new Error(named.message);
    const state = withExerciseCurve(named.state, (setting) => core.anyExercise(setting));
    expect(state.view.selectedPoint).toBe(2);
    expect(encodeHash(state)).toContain('&exercise=system-row,12,4,2');
  });

  test("the started exercise asks the seed's value at the named index; one the curve lacks gives way to the seed's own", () => {
    const seedsOwn = core.exercise({ kind: 'coefficient', seed: 7 });
    const named = core.exercise({ kind: 'coefficient', seed: 7, at: 1 });
    expect(named.curve).toEqual(seedsOwn.curve);
    expect(named.target).toEqual({ ...seedsOwn.target, interval: 1 });
    expect(() => core.exercise({ kind: 'coefficient', seed: 7, at: 40 })).toThrow(/number 40, but this curve has only/);
    const beyond = decodeHash('#exercise=coefficient,7,3,40');
    if (!beyond.ok) throw new Error(beyond.message);
    const started = withExerciseCurve(beyond.state, (setting) => core.anyExercise(setting));
    expect(started.exercise?.at).toBeNull();
    expect(started.curve.points).toEqual(seedsOwn.curve.points);
  });

  test("--target: the key's answer at the named row is right in the page's grading; a row the curve lacks is refused", async () => {
    let out = '';
    let error = '';
    const io = {
      writeOut: (text: string) => {
        out += text;
      },
      writeError: (text: string) => {
        error += text;
      },
    };
    expect(await runExercise(['--kind', 'system-row', '--seed', '12', '--count', '3', '--target', '1'], core, io)).toBe(0);
    const { exercises } = JSON.parse(out) as {
      exercises: { spec: { kind: 'system-row'; seed: number; at: number }; link: string; answer: number[] }[];
    };
    for (const printed of exercises) {
      expect(printed.spec.at).toBe(1);
      expect(printed.link).toContain(`exercise=system-row,${printed.spec.seed},,1`);
      expect(core.gradeExercise(printed.spec, printed.answer.map(String)).correct).toBe(true);
    }
    expect(await runExercise(['--kind', 'system-row', '--seed', '12', '--target', '9'], core, io)).toBe(2);
    expect(error).toContain('--target 9 on seed 12: The exercise asks for number 9');
  });
});

describe('the answer key of npm run exercise', () => {
  async function key(kind: string, seed: number, count: number): Promise<{ exercises: Record<string, unknown>[] }> {
    let out = '';
    const status = await runExercise(['--kind', kind, '--seed', String(seed), '--count', String(count)], core, {
      writeOut: (text) => {
        out += text;
      },
      writeError: () => {},
    });
    expect(status).toBe(0);
    return JSON.parse(out) as { exercises: Record<string, unknown>[] };
  }

  test("kind 5: the key's right choices are right in the page's grading, and each wrong one names its slip", async () => {
    const { exercises } = await key('which-curve', 20, 12);
    for (const printed of exercises) {
      const { seed } = printed.spec as { seed: number };
      expect(printed.link).toBe(`#exercise=which-curve,${seed}`);
      for (const choice of printed.answer as number[]) expect(core.gradeWhichCurve(seed, choice).correct).toBe(true);
      for (const wrong of printed.usual_wrong_answers as { choice: number; slip: string | null }[]) {
        const grade = core.gradeWhichCurve(seed, wrong.choice);
        expect(grade.correct).toBe(false);
        expect(grade.slip?.code ?? null).toBe(wrong.slip);
      }
    }
  });

  test("kind 6: the key's curve meets the goal in the page's grading", async () => {
    const { exercises } = await key('make-it-so', 20, 12);
    for (const printed of exercises) {
      const { seed } = printed.spec as { seed: number };
      const answer = printed.answer as { points: Vec2[]; tension: number };
      expect(core.checkMakeItSo(makeItSo(seed), answer).correct).toBe(true);
    }
  });
});
