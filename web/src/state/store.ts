/**
 * The editor's store: the current state, its undo and redo stacks, and the listeners.
 * Each instance of the app owns one store; nothing here is global. Every change (an update, an
 * undo, a redo) passes the one guard, so an undo can give back no more than an edit could: an open
 * exercise keeps its curve, and no undo gives an attempt back (the app's guard, app/mount.ts).
 */
import { type EditorState, sameOr } from './state';

export type Listener = (state: EditorState) => void;

/**
 * What every update, undo and redo passes through: the state an edit of `before` may give, from
 * the state `after` it asks for (e.g. state/exercise.ts's keepExerciseCurve, state/progress.ts's
 * keepProgress: no undo gives an attempt back); `before` itself is no change.
 */
export type Guard = (before: EditorState, after: EditorState) => EditorState;

/** How an update enters the history. */
export interface UpdateOptions {
  /**
   * Consecutive updates with the same key merge into one undo step (e.g. one drag, or one
   * slider movement), so that undo returns to the state before the gesture.
   */
  readonly coalesce?: string;
  /** Selection and stepper moves are not edits: they change the state but not the history. */
  readonly history?: boolean;
}

/** The most undo steps kept; older ones are dropped. */
export const MAX_UNDO_STEPS = 500;

export class Store {
  #state: EditorState;
  #undo: EditorState[] = [];
  #redo: EditorState[] = [];
  #coalesceKey: string | null = null;
  #stepCount = 0;
  readonly #listeners = new Set<Listener>();
  readonly #guard: Guard | null;

  constructor(initial: EditorState, guard: Guard | null = null) {
    this.#state = initial;
    this.#guard = guard;
  }

  get state(): EditorState {
    return this.#state;
  }

  get canUndo(): boolean {
    return this.#undo.length > 0;
  }

  get canRedo(): boolean {
    return this.#redo.length > 0;
  }

  /** How many undo steps (gestures, or single edits) have been started; merged updates do not count. */
  get stepCount(): number {
    return this.#stepCount;
  }

  /** Replaces the state with `edit(state)` (as the guard allows it) and notifies the listeners. */
  update(edit: (state: EditorState) => EditorState, options: UpdateOptions = {}): void {
    const next = this.#guarded(edit(this.#state));
    if (next === this.#state) return;
    if (options.history !== false) {
      const merge = options.coalesce !== undefined && options.coalesce === this.#coalesceKey;
      if (!merge) {
        this.#stepCount += 1;
        this.#undo.push(this.#state);
        if (this.#undo.length > MAX_UNDO_STEPS) this.#undo.shift();
      }
      this.#redo = [];
      this.#coalesceKey = options.coalesce ?? null;
    }
    this.#set(next);
  }

  /** Ends a coalesced gesture, so that the next update starts a new undo step. */
  endGesture(): void {
    this.#coalesceKey = null;
  }

  /** Goes back one undo step, as far as the guard allows it (nothing when it allows nothing). */
  undo(): void {
    this.#travel(this.#undo, this.#redo);
  }

  /** Goes forward one undone step, as far as the guard allows it. */
  redo(): void {
    this.#travel(this.#redo, this.#undo);
  }

  /** Moves from the top of `from` to the state it restores, keeping the current one on `to`. */
  #travel(from: EditorState[], to: EditorState[]): void {
    const step = from.at(-1);
    if (step === undefined) return;
    const next = this.#guarded(step);
    if (next === this.#state) return;
    from.pop();
    to.push(this.#state);
    this.#coalesceKey = null;
    this.#set(next);
  }

  /** `asked` as the guard allows it after the current state; the current state itself when it allows no change. */
  #guarded(asked: EditorState): EditorState {
    const next = this.#guard === null ? asked : this.#guard(this.#state, asked);
    return sameOr(this.#state, next);
  }

  /** Calls `listener` after every change; returns the function that unsubscribes it. */
  subscribe(listener: Listener): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  #set(state: EditorState): void {
    this.#state = state;
    for (const listener of this.#listeners) listener(state);
  }
}
