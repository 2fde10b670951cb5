/**
 * The B-spline panel's curve in words, for the description (issue 27): what the B-spline is (its
 * degree, knot vector, whether it is rational, and whether the points are its control points or
 * data points it passes through, with the end condition and the Hermite spline it then equals).
 * Empty while the panel is closed or its module is loading, and while an exercise withholds the
 * numbers (the knot vector holds the knots u_i).
 */
import type { Translator } from '../../messages';
import { exerciseWithholdsNumbers } from '../../state/exercise';
import type { EditorState } from '../../state/state';
import { formatNumber, numberList } from '../../ui/format';
import { SPLINE_NAMES } from '../../ui/names';
import type { BSplineFrame } from '../../view/frame';

export function bsplineText(t: Translator, state: EditorState, frame: BSplineFrame | null): string {
  if (frame === null || exerciseWithholdsNumbers(state.exercise)) return '';
  const { curve } = state;
  if (frame.error !== null)
    return t('description.bspline.error', { reason: frame.error.reason === null ? frame.error.message : t.say(frame.error.reason) });
  const bspline = frame.curve;
  if (bspline === null) return '';
  const knots = numberList(bspline.knots, (u) => t.number(formatNumber(u)));
  const count = curve.points.length;
  const end = curve.bspline.interpolate;
  if (end !== null) {
    return t('description.bspline.interpolate', { count, controls: bspline.control.length, knots, spline: t(SPLINE_NAMES[end]) });
  }
  return t('description.bspline.control', {
    rational: t(bspline.rational ? 'description.bspline.rational' : 'description.bspline.polynomial'),
    degree: bspline.degree,
    count,
    kind: t(`description.bspline.kind.${curve.bspline.kind}`),
    knots,
  });
}
