/**
 * The frame's B-spline (issue 27): while the B-spline panel is open, the frame loop makes the
 * state's B-spline with the B-spline core, which it loads the first time the panel opens (not with
 * the first visit). Until the module is there the frame has no B-spline, and the panel says so.
 */
import { type BSplineCore, loadBSplineCore, SplineError } from '../core';
import { message } from '../messages';
import { bsplineInput, bsplineOpen } from '../state/bspline';
import type { CurveState, EditorState } from '../state/state';
import type { BSplineFrame } from '../view/frame';

export class BSplineSolver {
  #core: BSplineCore | null = null;
  #loading: Promise<void> | null = null;
  #failure: SplineError | null = null;
  /** The last frame's B-spline and the curve it was made from (null: none made yet). */
  #made: { readonly curve: CurveState; readonly core: BSplineCore; readonly frame: BSplineFrame } | null = null;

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
      return { core: null, curve: null, error: this.#failure };
    }
    const made = this.#made;
    if (made !== null && made.curve === state.curve && made.core === core) return made.frame;
    let frame: BSplineFrame;
    try {
      frame = { core, curve: core.curve(bsplineInput(state.curve)), error: null };
    } catch (cause) {
      if (!(cause instanceof SplineError)) throw cause;
      frame = { core, curve: null, error: cause };
    }
    this.#made = { curve: state.curve, core, frame };
    return frame;
  }
}
