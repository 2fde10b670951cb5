/**
 * The curve's description in words and the sentence an edit announces, from the real core's
 * description of curves whose shape is known by hand.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { loadSplineCore, type SplineCore } from '../web/src/core';
import { english } from '../web/src/messages';
import { movePoint } from '../web/src/state/curve-edits';
import { setExercise, startExercise } from '../web/src/state/exercise';
import { type CurveState, DEFAULT_STATE, type EditorState, toSplineInput } from '../web/src/state/state';
import { curveText, type Described, summaryOf } from '../web/src/views/description/curve-text';
import { editAnnouncement } from '../web/src/views/description/edit-announcement';
import { stateWith } from './state-fixture';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

function described(state: EditorState): Described {
  const solution = core.solver().solve(toSplineInput(state.curve));
  return { state, solution, description: solution.describe() };
}

/** Three points on a line, x = 0, 1, 2 and y = 0, 0, 0: a straight natural spline, x = u. */
const LINE: EditorState = stateWith({
  points: [
    [0, 0],
    [1, 0],
    [2, 0],
  ],
});

/**
 * Cardinal, tension 1/2, uniform, through x = 0, 1, 3, 4: at P1, x'' is -2 from the left and
 * 15/2 from the right (tests/describe.rs computes them by hand), a jump of -9.5.
 */
const CARDINAL: EditorState = stateWith({
  family: 'cardinal',
  tension: 0.5,
  points: [
    [0, 0],
    [1, 2],
    [3, 1],
    [4, 3],
  ],
});

describe('the curve in words', () => {
  it('names the method, the knots and the counts, and that a straight line overshoots nowhere', () => {
    const text = curveText(english, described(LINE));
    expect(text.summary).toBe('Natural spline, uniform: 3 points, 2 intervals, open. No interval overshoots its two points.');
    expect(text.tree.label).toBe('Natural spline, uniform: its knots and intervals');
    const labels = text.tree.children().map((node) => node.label);
    expect(labels).toEqual([
      'P0 at (0, 0), u = 0; the curve starts here',
      'Interval 0, P0 to P1: x rises; y stays constant',
      'P1 at (1, 0), u = 1; C2',
      'Interval 1, P1 to P2: x rises; y stays constant',
      'P2 at (2, 0), u = 2; the curve ends here',
    ]);
  });

  it("gives a cardinal spline's jump in x'' at its knot, from the left and from the right", () => {
    const text = curveText(english, described(CARDINAL));
    expect(text.summary).toContain('Cardinal, uniform: 4 points, 3 intervals, open. Tension 0.5.');
    expect(text.summary).toContain('2 knots are only C1');
    const knot = text.tree.children().find((node) => node.key === 'knot-1');
    expect(knot?.label).toBe('P1 at (1, 2), u = 1; C1');
    expect(knot?.children().map((node) => node.label)).toContain('x″ jumps by -9.5: -2 from the left, 7.5 from the right');
  });

  it('finds the overshoot of the default curve and says where it lies', () => {
    const state = described(DEFAULT_STATE);
    expect(summaryOf(english, state)).toMatch(/Overshoots in interval/);
    const overshoot = state.description.overshoots[0];
    if (overshoot === undefined) throw new Error('the default curve overshoots');
    const interval = curveText(english, state)
      .tree.children()
      .find((node) => node.key === `interval-${overshoot.interval}`);
    expect(interval?.label).toContain(`overshoots in ${overshoot.axis}`);
    expect(interval?.children().some((node) => node.label.startsWith(`overshoots: ${overshoot.axis} reaches`))).toBe(true);
  });
});

describe('what an edit announces', () => {
  it('names the moved point and the interval that now overshoots', () => {
    // Lifting the middle point of the line bends both intervals; P1 is the top, so no
    // interval overshoots. Dropping P2 below P1 then makes interval 0 rise above its points.
    const before = described(LINE);
    const after = described(movePoint(LINE, 2, [2, -3]));
    expect(editAnnouncement(english, before, after)).toMatch(/^P2 moved to \(2, -3\); interval 0 now overshoots\.$/);
    expect(editAnnouncement(english, after, before)).toBe('P2 moved to (2, 0); interval 0 no longer overshoots.');
  });

  it('says nothing when only the selection changed, and names a new method', () => {
    const before = described(LINE);
    expect(editAnnouncement(english, before, described(stateWith({ selectedPoint: 1 }, LINE)))).toBeNull();
    expect(editAnnouncement(english, before, described(stateWith({ family: 'finite-difference' }, LINE)))).toBe(
      'now finite differences, uniform.',
    );
  });
});

describe('while "which one made this curve" is open', () => {
  /** The open which-curve exercise of `seed`, on the curve of choice `choice` (the drawn one when null). */
  function whichCurveState(seed: number, choice: number | null): EditorState {
    const exercise = core.curveExercise({ kind: 'which-curve', seed });
    if (exercise.kind !== 'which-curve') throw new Error('kind 5');
    const started = startExercise(setExercise(DEFAULT_STATE, { kind: 'which-curve', seed, attemptsAllowed: 3 }), exercise);
    const picked = choice === null ? null : exercise.choices[choice];
    return picked == null ? started : stateWith({ ...familyOf(picked.method), tension: picked.tension ?? started.curve.tension }, started);
  }
  function familyOf(method: string): Pick<CurveState, 'family' | 'end'> {
    return method === 'natural' ? { family: 'natural', end: 'natural' } : { family: method as CurveState['family'], end: 'natural' };
  }
  /** Every label of the description, the summary first. */
  function words(state: EditorState): string[] {
    const text = curveText(english, described(state));
    const nodes = text.tree.children();
    return [text.summary, text.tree.label, ...nodes.flatMap((node) => [node.label, ...node.children().map((leaf) => leaf.label)])];
  }

  it('gives the values and x″ from both sides of every knot, and neither the continuity class nor the method', () => {
    // which-curve 3: cardinal c = 0.5 drawn, on uniform knots; its choices include natural (C²).
    for (const choice of [null, 3]) {
      const all = words(whichCurveState(3, choice)).join('\n');
      expect(all).not.toMatch(/\bC[12]\b|only C1|Cardinal|Natural|natural|cardinal|Tension/);
      expect(all).toContain('Each knot gives x″ and y″ from both sides.');
      expect(all).toMatch(/x″ = -?[\d.]+ from the left and -?[\d.]+ from the right: a jump of -?[\d.]+/);
    }
    // What a knot says reads alike whatever made the curve (a local method or a C² spline): only the numbers differ.
    const knotWords = (state: EditorState): string[] =>
      curveText(english, described(state))
        .tree.children()
        .filter((node) => node.key.startsWith('knot-'))
        .flatMap((node) => [node.label, ...node.children().map((leaf) => leaf.label)])
        .map((label) => label.replace(/-?\d+(\.\d+)?(e-?\d+)?/g, '#'));
    expect(knotWords(whichCurveState(3, 3))).toEqual(knotWords(whichCurveState(3, null)));
  });
});

describe('an overshoot on both sides', () => {
  it('names both sides: how low and how high the coordinate goes beyond its two points', () => {
    // Catmull-Rom through y = 1, 0, 0.1, -1 (uniform): on interval 1, y leaves [0, 0.1] below and above.
    const state: EditorState = stateWith({
      family: 'cardinal',
      tension: 0,
      points: [
        [0, 1],
        [1, 0],
        [2, 0.1],
        [3, -1],
      ],
    });
    // y(ū) = Hermite of y_1 = 0, y_2 = 0.1, m_1 = (0.1 - 1)/2, m_2 = (-1 - 0)/2, h = 1, sampled finely.
    const [y1, y2, m1, m2] = [0, 0.1, -0.45, -0.5];
    const y = (s: number): number =>
      (2 * s ** 3 - 3 * s ** 2 + 1) * y1 + (s ** 3 - 2 * s ** 2 + s) * m1 + (-2 * s ** 3 + 3 * s ** 2) * y2 + (s ** 3 - s ** 2) * m2;
    const samples = Array.from({ length: 100_001 }, (_, k) => y(k / 100_000));
    const [low, high] = [Math.min(...samples), Math.max(...samples)];
    const interval = curveText(english, described(state))
      .tree.children()
      .find((node) => node.key === 'interval-1');
    const sentence = interval?.children().find((node) => node.key.startsWith('interval-1-overshoot')) ?? null;
    const spoken = (value: number): string => String(Number(value.toPrecision(3)));
    expect(sentence?.label).toBe(
      `overshoots: y reaches ${spoken(low)}, ${spoken(0 - low)} below its two points, and ${spoken(high)}, ${spoken(high - 0.1)} above them`,
    );
  });
});
