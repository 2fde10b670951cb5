/**
 * What an edit did to the curve, in one sentence for a polite live region: the point that moved,
 * was added or removed, or the new method, and what changed in the curve's shape (an interval
 * that now overshoots or no longer does, a loop that appears or goes). Pure, tested in Node.
 */
import type { Translator } from '../../messages';
import { exerciseHidesSettings } from '../../state/exercise';
import type { EditorState } from '../../state/state';
import { type Described, intervalNames, methodWords, overshootingIntervals, spoken, spokenPair, spokenPoint } from './curve-text';

/** The sentence for the change from `before` to `after` in the words of `t`, or null when nothing a listener needs changed. */
export function editAnnouncement(t: Translator, before: Described, after: Described): string | null {
  const parts = [pointChange(t, before.state, after.state) ?? settingsChange(t, before.state, after.state)];
  const wasOver = overshootingIntervals(before.description);
  const isOver = overshootingIntervals(after.description);
  const started = isOver.filter((interval) => !wasOver.includes(interval));
  const stopped = wasOver.filter((interval) => !isOver.includes(interval));
  if (started.length > 0) {
    const key = started.length === 1 ? 'description.nowOvershoots.one' : 'description.nowOvershoots.other';
    parts.push(t(key, { intervals: intervalNames(t, started) }));
  }
  if (stopped.length > 0) {
    const key = stopped.length === 1 ? 'description.noLongerOvershoots.one' : 'description.noLongerOvershoots.other';
    parts.push(t(key, { intervals: intervalNames(t, stopped) }));
  }
  const crossedBefore = before.description.crossings.length > 0;
  const crossesNow = after.description.crossings.length > 0;
  if (crossesNow && !crossedBefore) parts.push(t('description.nowCrosses'));
  if (crossedBefore && !crossesNow) parts.push(t('description.noLongerCrosses'));
  const said = parts.filter((part): part is string => part !== null);
  return said.length === 0 ? null : `${said.join(t('description.separator'))}.`;
}

/** "P2 moved to (1.5, 0.8)", "P3 added at ...", "a point removed, 4 left", or null if the points are the same. */
function pointChange(t: Translator, before: EditorState, after: EditorState): string | null {
  const [old, now] = [before.curve.points, after.curve.points];
  if (old === now) return null;
  const same = (a: readonly number[] | undefined, b: readonly number[] | undefined): boolean =>
    a !== undefined && b !== undefined && a[0] === b[0] && a[1] === b[1];
  if (now.length === old.length) {
    const moved = now.flatMap((point, index) => (same(point, old[index]) ? [] : [index]));
    if (moved.length === 0) return null;
    const [index] = moved;
    const point = index === undefined ? undefined : now[index];
    return moved.length === 1 && index !== undefined && point !== undefined
      ? t('description.moved', { point: spokenPoint(index), position: spokenPair(point) })
      : t('description.reshaped');
  }
  if (now.length === old.length + 1) {
    const index = now.findIndex((point, i) => !same(point, old[i]));
    const point = now[index];
    return point === undefined
      ? t('description.reshaped')
      : t('description.added', { point: spokenPoint(index), position: spokenPair(point) });
  }
  if (now.length >= old.length) return t('description.reshaped');
  const removed = old.length - now.length;
  return t(removed === 1 ? 'description.removed.one' : 'description.removed.other', { removed, left: now.length });
}

/** What a change of the method, the knots, the tension or closing says, or null if none changed. */
function settingsChange(t: Translator, before: EditorState, after: EditorState): string | null {
  const [was, now] = [before.curve, after.curve];
  if (was.family !== now.family || was.end !== now.end || was.parametrization !== now.parametrization) {
    return t('description.nowMethod', methodWords(t, after));
  }
  // While the settings are the exercise's answer, the tension is not said either.
  if (before.curve.tension !== after.curve.tension && !exerciseHidesSettings(after.exercise))
    return t('description.nowTension', { tension: spoken(after.curve.tension) });
  if (before.curve.closed !== after.curve.closed) return t(after.curve.closed ? 'description.nowClosed' : 'description.nowOpen');
  const reshaping = ['alpha', 'knots', 'endSlopes'] as const;
  return reshaping.some((key) => before.curve[key] !== after.curve[key]) ? t('description.reshaped') : null;
}
