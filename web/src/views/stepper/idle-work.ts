/**
 * Work done a piece at a time in the browser's idle time (requestIdleCallback), between animation
 * frames rather than in them: the stepper typesets a step whose numbers changed during a drag
 * this way. Each piece is one step of a generator; pieces start while the idle period lasts (so
 * the last one may overrun it by its own length), and all that is left runs at once when the
 * work has waited `timeout` milliseconds. Without requestIdleCallback (Safari) the work runs
 * whole in a task after the frame.
 */

/** A generator whose steps are the pieces of the work and whose return value is its result. */
export type IdleWork<T> = Generator<void, T, void>;

/** Work under way: cancel() stops it (the rest of the generator never runs, `done` is not called). */
export interface IdleTask {
  cancel(): void;
}

/** Runs `work` in idle time and calls `done` with its result. */
export function runWhenIdle<T>(work: IdleWork<T>, timeout: number, done: (result: T) => void): IdleTask {
  let handle: number | null = null;
  const step = (deadline: IdleDeadline | null): void => {
    handle = null;
    let next = work.next();
    while (!next.done && (deadline === null || deadline.didTimeout || deadline.timeRemaining() > 0)) next = work.next();
    if (next.done) done(next.value);
    else handle = schedule(step, timeout);
  };
  handle = schedule(step, timeout);
  return {
    cancel() {
      if (handle !== null) unschedule(handle);
      handle = null;
    },
  };
}

/** The next idle period (null: no idle callbacks here, so a task after the frame, with no deadline). */
function schedule(callback: (deadline: IdleDeadline | null) => void, timeout: number): number {
  if (typeof requestIdleCallback === 'function') return requestIdleCallback(callback, { timeout });
  return window.setTimeout(() => callback(null), 0);
}

function unschedule(handle: number): void {
  if (typeof cancelIdleCallback === 'function') cancelIdleCallback(handle);
  else window.clearTimeout(handle);
}
