/**
 * The curve's description in words, from the state, its solution and the core's description of
 * it (Frame.description): a summary, and a tree to walk along the curve (spline → each knot and
 * interval in turn → their numbers). Pure: no DOM, so it is tested in Node.
 *
 * While "which one made this curve" is open (exerciseHidesSettings) it gives every student the same
 * evidence and no verdict: what can be seen (the values, x″ and y″ from both sides of every knot
 * with their jump) but neither the method, the knots, the tension nor the continuity class of a
 * joint (C1 or C2), which would name the answer.
 */

import type { CurveDescription, DescribedAxis, Joint, Overshoot, Parametrization, Solution, Vec2 } from '../../core';
import { pairAt } from '../../core/layout';
import { type Message, type MessageKey, message, type Translator } from '../../messages';
import { exerciseHidesSettings, exerciseWithholdsNumbers } from '../../state/exercise';
import type { EditorState } from '../../state/state';
import { formatNumber } from '../../ui/format';
import { methodName } from '../../ui/names';
import type { TreeNode } from '../../ui/tree';

/** Significant digits in spoken numbers: enough to tell points apart, few enough to listen to. */
export const SPOKEN_DIGITS = 3;

/** The words for the curve: a summary sentence and the tree (its one root is the spline). */
export interface CurveText {
  readonly summary: string;
  readonly tree: TreeNode;
}

/** What the description is made from: the state with the curve that was solved, its solution and its description. */
export interface Described {
  readonly state: EditorState;
  readonly solution: Solution;
  readonly description: CurveDescription;
}

/** Names in spoken text: "P2", not "P₂", which screen readers spell out. */
export const spokenPoint = (index: number): string => `P${index}`;

/** A number as the description says it (the translator writes it for the language). */
export const spoken = (value: number): string => formatNumber(value, SPOKEN_DIGITS);

/** A point or a vector as the description says it: "(1.5, 2)". */
export const spokenPair = ([x, y]: Vec2): Message => message('format.pair', { x: spoken(x), y: spoken(y) });

/**
 * An extremum is beyond its interval's two points when it passes them by more than this fraction of
 * their size (the core's DESCRIPTION_TOLERANCE in describe.rs): rounding is not an overshoot.
 */
const BEYOND_FRACTION = 1e-9;

/** The knots in the description's sentences: "uniform", "custom knots". */
const KNOTS_WORDS: Readonly<Record<Parametrization, MessageKey>> = {
  uniform: 'description.knots.uniform',
  chordal: 'description.knots.chordal',
  centripetal: 'description.knots.centripetal',
  custom: 'description.knots.custom',
};

/** The method and the knots of `state`, as the summary, the tree and the announcements name them (not while they are an exercise's answer). */
export function methodWords(t: Translator, state: EditorState): { method: string; knots: string } {
  if (exerciseHidesSettings(state.exercise)) return { method: t('description.methodWithheld'), knots: t('description.knotsWithheld') };
  return { method: methodName(t, state.curve.family, state.curve.end), knots: t(KNOTS_WORDS[state.curve.parametrization]) };
}

/** "a", "a and b", "a, b and c". */
export function listed(t: Translator, items: readonly string[]): string {
  const last = items[items.length - 1];
  if (items.length <= 1 || last === undefined) return items[0] ?? '';
  return t('description.list', { items: items.slice(0, -1).join(', '), last });
}

/** Intervals by name: "interval 1 and interval 3". */
export function intervalNames(t: Translator, intervals: readonly number[]): string {
  return listed(
    t,
    intervals.map((interval) => t('description.intervalName', { interval })),
  );
}

/** The continuity of a joint, by its order (-1: not continuous). */
const CONTINUITY: Readonly<Record<number, MessageKey>> = {
  [-1]: 'description.continuity.none',
  0: 'description.continuity.0',
  1: 'description.continuity.1',
  2: 'description.continuity.2',
};
const NO_CHILDREN: readonly TreeNode[] = [];
const leaf = (key: string, label: string): TreeNode => ({ key, label, hasChildren: false, children: () => NO_CHILDREN });
/** An item whose children are made by `make` when it is opened (once). */
function branch(key: string, label: string, make: () => readonly TreeNode[]): TreeNode {
  let made: readonly TreeNode[] | null = null;
  return {
    key,
    label,
    hasChildren: true,
    children: () => {
      made ??= make();
      return made;
    },
  };
}

/** The summary and the tree of a described curve, in the words of `t`. */
export function curveText(t: Translator, described: Described): CurveText {
  const summary = summaryOf(t, described);
  const { state, solution } = described;
  // The knots and intervals along the curve, made only when the spline is opened (a curve of
  // 10,000 points costs nothing while it is closed, as it is during a drag).
  const alongTheCurve = (): TreeNode[] => {
    const children: TreeNode[] = [];
    for (let point = 0; point < solution.pointCount; point += 1) {
      children.push(knotNode(t, described, point));
      if (point < solution.intervalCount) children.push(intervalNode(t, described, point));
    }
    return children;
  };
  const root = t('description.treeRoot', methodWords(t, state));
  return { summary, tree: branch('spline', root, alongTheCurve) };
}

/** "Natural spline, uniform: 5 points, 4 intervals, open. Overshoots in interval 1. ..." */
export function summaryOf(t: Translator, { state, solution, description }: Described): string {
  const intervals = solution.intervalCount;
  const parts = [
    t(intervals === 1 ? 'description.summary.one' : 'description.summary.other', {
      ...methodWords(t, state),
      points: solution.pointCount,
      intervals,
      shape: message(state.curve.closed ? 'description.closed' : 'description.open'),
    }),
  ];
  if (state.curve.family === 'cardinal' && !exerciseHidesSettings(state.exercise))
    parts.push(t('description.tension', { tension: spoken(state.curve.tension) }));
  const overshooting = overshootingIntervals(description);
  parts.push(
    overshooting.length > 0
      ? t('description.overshootSummary', { intervals: intervalNames(t, overshooting) })
      : t('description.noOvershoot'),
  );
  const corners = description.joints.filter((joint) => joint.continuity < 2).length;
  if (exerciseHidesSettings(state.exercise)) parts.push(t('description.secondEvidence'));
  else if (corners > 0) parts.push(t(corners === 1 ? 'description.corners.one' : 'description.corners.other', { count: corners }));
  const loops = description.crossings.length;
  if (loops > 0) {
    const key = description.moreCrossings ? 'description.loops.more' : loops === 1 ? 'description.loops.one' : 'description.loops.other';
    parts.push(t(key, { count: loops }));
  }
  const cusps = description.cusps.length;
  if (cusps > 0) parts.push(t(cusps === 1 ? 'description.cusps.one' : 'description.cusps.other', { count: cusps }));
  return parts.join(' ');
}

/** The intervals that leave the range of their two points, ascending, each once. */
export function overshootingIntervals(description: CurveDescription): number[] {
  return [...new Set(description.overshoots.map((overshoot) => overshoot.interval))].sort((a, b) => a - b);
}

function knotNode(t: Translator, { state, solution, description }: Described, point: number): TreeNode {
  const position = state.curve.points[point] ?? [Number.NaN, Number.NaN];
  const u = solution.knots[point] ?? Number.NaN;
  const joint = description.joints.find((candidate) => candidate.knot === point);
  const open = !state.curve.closed;
  // The continuity class is a verdict on the method while "which one made this curve" is open.
  const verdictWithheld = exerciseHidesSettings(state.exercise);
  const where =
    joint !== undefined
      ? verdictWithheld
        ? ''
        : t('description.joint', { continuity: message(CONTINUITY[joint.continuity] ?? 'description.continuity.none') })
      : open && point === 0
        ? t('description.curveStart')
        : open && point === solution.pointCount - 1
          ? t('description.curveEnd')
          : '';
  const slope = pairAt(solution.slopes, point);
  // An open exercise may ask for a knot or a slope, or for the knots that made the curve: they wait.
  const withheld = exerciseWithholdsNumbers(state.exercise);
  const children = (): TreeNode[] => [
    leaf(`knot-${point}-position`, t('description.coordinates', { x: spoken(position[0]), y: spoken(position[1]) })),
    ...(withheld
      ? []
      : [
          leaf(`knot-${point}-u`, t('description.knotValue', { u: spoken(u) })),
          leaf(`knot-${point}-slope`, t('description.slope', { slope: spokenPair(slope) })),
        ]),
    ...(joint === undefined ? [] : jointLeaves(t, joint, verdictWithheld)),
  ];
  const named = { point: spokenPoint(point), position: spokenPair(position), joint: where };
  const label = withheld ? t('description.knotItemWithheld', named) : t('description.knotItem', { ...named, u: spoken(u) });
  return branch(`knot-${point}`, label, children);
}

/**
 * x″ and y″ at a joint: from both sides with the jump; a C² joint in one sentence, unless
 * `verdictWithheld`, where every joint reads alike (the values from both sides and the jump).
 */
function jointLeaves(t: Translator, joint: Joint, verdictWithheld: boolean): TreeNode[] {
  if (verdictWithheld) {
    return (['x', 'y'] as const).map((axis, k) =>
      leaf(
        `knot-${joint.knot}-second-${axis}`,
        t('description.secondSides', {
          axis,
          left: spoken(joint.secondLeft[k] ?? Number.NaN),
          right: spoken(joint.secondRight[k] ?? Number.NaN),
          jump: spoken(joint.secondJump[k] ?? Number.NaN),
        }),
      ),
    );
  }
  if (joint.continuity === 2) {
    const second = { x: spoken(joint.secondLeft[0]), y: spoken(joint.secondLeft[1]) };
    return [leaf(`knot-${joint.knot}-second`, t('description.smoothJoint', second))];
  }
  return (['x', 'y'] as const).map((axis, k) => {
    const left = joint.secondLeft[k] ?? Number.NaN;
    const right = joint.secondRight[k] ?? Number.NaN;
    const jump = joint.secondJump[k] ?? Number.NaN;
    const agrees = Math.abs(jump) <= 1e-9 * Math.max(Math.abs(left), Math.abs(right), 1);
    return leaf(
      `knot-${joint.knot}-second-${axis}`,
      agrees
        ? t('description.secondAgrees', { axis, value: spoken(left) })
        : t('description.secondJump', { axis, jump: spoken(jump), left: spoken(left), right: spoken(right) }),
    );
  });
}

/**
 * Where an interval's coordinate leaves the range of its two points, on each side it does: "y
 * reaches 0.783, 0.0167 below its two points, and 2.01, 0.0092 above them" (the core reports the
 * furthest side; the other is its furthest extremum on the other side, if beyond).
 */
function overshootWords(t: Translator, state: EditorState, description: CurveDescription, overshoot: Overshoot): string {
  const { interval, axis } = overshoot;
  const k = axis === 'x' ? 0 : 1;
  const ends = [state.curve.points[interval], state.curve.points[(interval + 1) % state.curve.points.length]].map(
    (point) => point?.[k] ?? Number.NaN,
  );
  const [low, high] = [Math.min(...ends), Math.max(...ends)];
  const size = BEYOND_FRACTION * Math.max(1, Math.abs(low), Math.abs(high));
  const furthest = (kind: 'maximum' | 'minimum'): { value: number; beyond: number } | null => {
    let found: { value: number; beyond: number } | null = null;
    for (const extremum of description.extrema) {
      if (extremum.interval !== interval || extremum.axis !== axis || extremum.kind !== kind) continue;
      const beyond = kind === 'maximum' ? extremum.value - high : low - extremum.value;
      if (beyond > size && (found === null || beyond > found.beyond)) found = { value: extremum.value, beyond };
    }
    return found;
  };
  const [above, below] = [furthest('maximum'), furthest('minimum')];
  if (above !== null && below !== null) {
    return t('description.overshoot.both', {
      axis,
      high: spoken(above.value),
      above: spoken(above.beyond),
      low: spoken(below.value),
      below: spoken(below.beyond),
    });
  }
  const side = above !== null ? 'above' : 'below';
  return t(`description.overshoot.${side}`, { axis, value: spoken(overshoot.value), beyond: spoken(overshoot.beyond) });
}

function intervalNode(t: Translator, { state, solution, description }: Described, interval: number): TreeNode {
  const end = (interval + 1) % solution.pointCount;
  const ofInterval = <T extends { readonly interval: number }>(items: readonly T[]): T[] =>
    items.filter((item) => item.interval === interval);
  const pieces = ofInterval(description.pieces);
  const trendOf = (axis: DescribedAxis): string => {
    const [first, ...later] = pieces.filter((piece) => piece.axis === axis).map((piece) => piece.trend);
    return first === undefined
      ? ''
      : later.reduce(
          (sentence, next) => t('description.andThen', { first: sentence, next: message(`description.then.${next}`) }),
          t(`description.trend.${first}`, { axis }),
        );
  };
  const overshoots = ofInterval(description.overshoots);
  const crossings = description.crossings.filter((crossing) => crossing.first === interval || crossing.second === interval);
  const shape = [trendOf('x'), trendOf('y')];
  if (overshoots.length > 0) {
    shape.push(
      t('description.overshootsShort', {
        axes: listed(
          t,
          overshoots.map((overshoot) => overshoot.axis),
        ),
      }),
    );
  }
  const children = (): TreeNode[] => [
    ...pieces.map((piece, k) =>
      leaf(
        `interval-${interval}-piece-${k}`,
        t(`description.piece.${piece.trend}`, { axis: piece.axis, from: spoken(piece.from), to: spoken(piece.to) }),
      ),
    ),
    ...ofInterval(description.extrema).map((extremum, k) =>
      leaf(
        `interval-${interval}-extremum-${k}`,
        t(`description.${extremum.kind}`, { axis: extremum.axis, value: spoken(extremum.value), ubar: spoken(extremum.ubar) }),
      ),
    ),
    ...ofInterval(description.inflections).map((inflection, k) =>
      leaf(
        `interval-${interval}-inflection-${k}`,
        t('description.inflection', { axis: inflection.axis, value: spoken(inflection.value), ubar: spoken(inflection.ubar) }),
      ),
    ),
    ...overshoots.map((overshoot, k) => leaf(`interval-${interval}-overshoot-${k}`, overshootWords(t, state, description, overshoot))),
    ...ofInterval(description.cusps).map((cusp, k) =>
      leaf(`interval-${interval}-cusp-${k}`, t('description.cusp', { ubar: spoken(cusp.ubar), position: spokenPair(cusp.point) })),
    ),
    ...crossings.map((crossing, k) => {
      const onFirst = crossing.first === interval;
      const where = { ubar: spoken(onFirst ? crossing.firstUbar : crossing.secondUbar), position: spokenPair(crossing.point) };
      const label =
        crossing.first === crossing.second
          ? t('description.crossingItself', where)
          : t('description.crossing', {
              other: message('description.intervalName', { interval: onFirst ? crossing.second : crossing.first }),
              ...where,
            });
      return leaf(`interval-${interval}-crossing-${k}`, label);
    }),
  ];
  const label = t('description.intervalItem', {
    interval,
    from: spokenPoint(interval),
    to: spokenPoint(end),
    shape: shape.join(t('description.separator')),
  });
  return branch(`interval-${interval}`, label, children);
}
