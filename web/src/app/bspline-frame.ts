/**
 * The frame's B-spline (issue 27): while the B-spline panel is open, the frame loop makes the
 * state's B-spline with the B-spline core, which it loads the first time the panel opens (not with
 * the first visit). Until the module is there the frame has no B-spline, and the panel says so.
 *
 * In interpolate mode (the bridge to the course) the curve is the cubic B-spline through the
 * points, and beside it the curve core solves the Hermite methods' C² spline of the same points,
 * knots and end condition (one more solve, only in that mode and only for a new curve), so that
 * the panel shows the two interval by interval.
 */
import { type BSplineCore, type BSplineEnd, largestSpanDifference, loadBSplineCore, type SplineCore, SplineError } from '../core';
import { coefficientsOf } from '../core/layout';
import { message } from '../messages';
import { bridgeHermiteCurve, bsplineInput, bsplineInterpolationInput, bsplineOpen } from '../state/bspline';
import { type CurveState, type EditorState, toSplineInput } from '../state/state';
import type { BSplineBridge, BSplineFrame } from '../view/frame';

export class BSplineSolver {
  /** The curve core, which solves interpolate mode's Hermite spline. */
  readonly #splines: Pick<SplineCore, 'solve'>;
  #core: BSplineCore | null = null;
  #loading: Promise<void> | null = null;
  #failure: SplineError | null = null;
  /** The last frame's B-spline and the curve it was made from (null: none made yet). */
  #made: { readonly curve: CurveState; readonly core: BSplineCore; readonly frame: BSplineFrame } | null = null;

  constructor(splines: Pick<SplineCore, 'solve'>) {
    this.#splines = splines;
  }

  /**
   * The B-spline of `state`'s curve while its panel is open (null when closed), made again only
   * for a new curve; the first call starts loading the module and calls `loaded` once it is there
   * (or could not be).
   */
  solve(state: EditorState, loaded: () => void): BSplineFrame | null {
    if (!bsplineOpen(state)) return null;
    const core = this.#core;
    if (core === null) {
      this.#loading ??= loadBSplineCore().then(
        (ready) => {
          this.#core = ready;
          loaded();
        },
        () => {
          this.#loading = null;
          this.#failure = new SplineError('invalid-input', message('bspline.unavailable'));
          loaded();
        },
      );
      return { core: null, curve: null, error: this.#failure, bridge: null };
    }
    const made = this.#made;
    if (made !== null && made.curve === state.curve && made.core === core) return made.frame;
    let frame: BSplineFrame;
    try {
      const end = state.curve.bspline.interpolate;
      if (end === null) {
        frame = { core, curve: core.curve(bsplineInput(state.curve)), error: null, bridge: null };
      } else {
        const bridge = this.#bridge(core, state.curve, end);
        frame = { core, curve: bridge.interpolation.curve, error: null, bridge };
      }
    } catch (cause) {
      if (!(cause instanceof SplineError)) throw cause;
      frame = { core, curve: null, error: cause, bridge: null };
    }
    this.#made = { curve: state.curve, core, frame };
    return frame;
  }

  /** The interpolating cubic B-spline of `curve`'s points and the Hermite spline it equals; a closed curve is refused. */
  #bridge(core: BSplineCore, curve: CurveState, end: BSplineEnd): BSplineBridge {
    if (curve.closed) throw new SplineError('invalid-input', message('bspline.bridge.closed'));
    const interpolation = core.interpolate(bsplineInterpolationInput(curve, end));
    const solution = this.#splines.solve(toSplineInput(bridgeHermiteCurve(curve, end)));
    const hermite = Array.from({ length: solution.intervalCount }, (_, i) => {
      const { a0, a1, a2, a3 } = coefficientsOf(solution, i);
      return [a0, a1, a2, a3] as const;
    });
    const spans = interpolation.intervalSpans();
    return { end, interpolation, spans, hermite, largestDifference: largestSpanDifference(spans, hermite) };
  }
}
