/**
 * The curve's description in words and the sentence an edit announces, from the real core's
 * description of curves whose shape is known by hand.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { loadSplineCore, type SplineCore } from '../web/src/core';
import { english } from '../web/src/messages';
import { movePoint } from '../web/src/state/curve-edits';
import { DEFAULT_STATE, type EditorState, toSplineInput } from '../web/src/state/state';
import { curveText, type Described, summaryOf } from '../web/src/views/description/curve-text';
import { editAnnouncement } from '../web/src/views/description/edit-announcement';
import { stateWith } from './state-fixture';

let core: SplineCore;
beforeAll(async () => {
  core = await loadSplineCore();
});

function described(state: EditorState): Described {
  const solution = core.solve(toSplineInput(state.curve));
  return { state, solution, description: core.describe(solution) };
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
