/**
 * What every view renders from: one state, the one solve made from it, and the hover target.
 * Views never solve, never read each other, and change the state only through the store.
 */
import type { SplineCore, SplineError, Solution } from '../core';
import type { EditorState } from '../state/state';
import type { Store } from '../state/store';

/** A knot (control point) or an interval, hovered or selected in any view. */
export type Target = { readonly kind: 'point'; readonly index: number } | { readonly kind: 'interval'; readonly index: number };

export interface Frame {
  readonly state: EditorState;
  /**
   * The solution of `state`, or the last valid one when `error` is set (`stale` is then true), or,
   * when no state has been solved yet, NO_CURVE: no points, no numbers.
   */
  readonly solution: Solution;
  /** The state that `solution` was computed from (equals `state` unless `stale`). */
  readonly solvedState: EditorState;
  readonly stale: boolean;
  /** False while no state has been solved yet: `solution` is then NO_CURVE, the last valid curve of nothing. */
  readonly hasValidCurve: boolean;
  /** Why `state` could not be solved, if it could not. */
  readonly error: SplineError | null;
  /** What the pointer is over in any view (transient, not part of the state). */
  readonly hover: Target | null;
}

/** What a view is given when it is mounted. */
export interface ViewContext {
  readonly store: Store;
  readonly core: SplineCore;
  /** An exercise: the method, parametrization and closed controls are fixed and hidden. */
  readonly locked: boolean;
  /** Whether views may keep small preferences in local storage (embed.html keeps nothing there). */
  readonly persistent: boolean;
  /** Sets (or clears) the hover target shared by all views; causes a re-render, not a solve. */
  setHover(target: Target | null): void;
}

/** A mounted view: it renders frames into its element until destroyed. */
export interface View {
  render(frame: Frame): void;
  destroy(): void;
}

/** Mounts a view into `root`; the view owns `root`'s content and nothing else. */
export type ViewFactory = (root: HTMLElement, context: ViewContext) => View;
