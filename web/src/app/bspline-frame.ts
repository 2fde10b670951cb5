/**
 * The frame's B-spline (issue 27): while the B-spline panel is open, the frame loop makes the
 * state's B-spline with the B-spline core, which it loads the first time the panel opens (not with
 * the first visit). Until the module is there the frame has no B-spline, and the panel says so.
 */
import { type BSplineCore, loadBSplineCore, SplineError } from '../core';
import { message } from '../messages';
import { bsplineInput, bsplineOpen } from '../state/bspline';
import type { EditorState } from '../state/state';
import type { BSplineFrame } from '../view/frame';

export class BSplineSolver {
  #core: BSplineCore | null = null;
  #loading: Promise<void> | null = null;
  #failure: SplineError | null = null;

  /**
   * The B-spline of `state` while its panel is open (null when closed); the first call starts
   * loading the module and calls `loaded` once it is there (or could not be).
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
    try {
      return { core, curve: core.curve(bsplineInput(state)), error: null };
    } catch (cause) {
      if (cause instanceof SplineError) return { core, curve: null, error: cause };
      throw cause;
    }
  }
}
