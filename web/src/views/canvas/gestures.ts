/**
 * The pointer gestures of the canvas and the knot line, as a pure state machine: no DOM, no
 * store, no view transform. A view reads its PointerEvents into PointerInputs (positions in its
 * CSS pixels), says what a press is on (a thing to grab, or the empty space with what a tap there
 * selects), and carries out the actions the controller returns; the controller keeps the pointers
 * pressed, the gesture under way and the last tap.
 *
 * The gestures:
 * - a press on a grabbable thing grabs it; once the pointer has moved `dragThreshold` pixels
 *   (fine: mouse or pen, coarse: a finger) each move drags it, all in one undo step (one
 *   `coalesce` key per drag); the release or a cancel drops it;
 * - a press on empty space pans once it moves past the threshold (a middle-button press pans at
 *   once), and a release without a move is a tap, or a double tap when it follows a tap within
 *   `doubleTap`'s time and distance;
 * - a second pointer ends what the first did and starts a pinch, which zooms by the ratio of the
 *   fingers' distance to their distance at its start, about their midpoint; after a pinch the
 *   remaining finger does nothing until it is lifted too; a third pointer is ignored;
 * - a mouse button other than the main one (and the middle one, where panning is on) is ignored.
 */
import type { Vec2 } from '../../core/types';

/** A pointer event as the controller reads it: positions in the view's CSS pixels, time in ms. */
export interface PointerInput {
  readonly id: number;
  /** PointerEvent.pointerType: 'mouse', 'pen' or 'touch'. */
  readonly type: string;
  /** PointerEvent.button: 0 main, 1 middle. */
  readonly button: number;
  readonly position: Vec2;
  readonly time: number;
}

/** What a press is on: a thing to grab, or the empty space (with what a tap there would select). */
export type PressTarget<Grab, Tap> = { readonly grab: Grab } | { readonly tap: Tap };

/** What the view does for the controller. */
export type GestureAction<Grab, Tap> =
  /** A press grabbed `grab` (e.g. select the point). */
  | { readonly kind: 'grab'; readonly grab: Grab; readonly position: Vec2 }
  /** The grabbed thing is dragged to `position`; every drag of one gesture has the same `coalesce`. */
  | { readonly kind: 'drag'; readonly grab: Grab; readonly start: Vec2; readonly position: Vec2; readonly coalesce: string }
  /** The drag is over (`released`: the pointer was lifted, not cancelled or turned into a pinch). */
  | { readonly kind: 'drop'; readonly grab: Grab; readonly released: boolean; readonly moved: boolean }
  /** Pan the view by this many CSS pixels. */
  | { readonly kind: 'pan'; readonly dx: number; readonly dy: number }
  /** A pinch begins about `middle`. */
  | { readonly kind: 'pinch-start'; readonly middle: Vec2 }
  /** Zoom to `ratio` times the scale at the pinch's start, keeping its anchor under `middle`. */
  | { readonly kind: 'pinch'; readonly middle: Vec2; readonly ratio: number }
  | { readonly kind: 'tap'; readonly target: Tap; readonly position: Vec2 }
  | { readonly kind: 'double-tap'; readonly target: Tap; readonly position: Vec2 }
  /** No button is pressed and the pointer moved: what is under it may show as hovered. */
  | { readonly kind: 'hover'; readonly position: Vec2 };

export interface GestureOptions {
  /** Movement in CSS pixels before a press drags or pans (rather than taps). */
  readonly dragThreshold: { readonly fine: number; readonly coarse: number };
  /** Two taps at most `ms` apart in time and `px` in space are a double tap; null: no taps at all. */
  readonly doubleTap: { readonly ms: number; readonly px: number } | null;
  /** Whether a press on empty space pans (and the middle button pans), and two fingers pinch. */
  readonly panAndPinch: boolean;
  /** The prefix of the drags' coalesce keys, e.g. 'canvas-drag'. */
  readonly coalescePrefix: string;
}

/** Main mouse button and the middle one, as in PointerEvent.button. */
const MAIN_BUTTON = 0;
const MIDDLE_BUTTON = 1;
/** The smallest distance between two fingers that a pinch divides by (CSS pixels). */
const MIN_PINCH_DISTANCE_PX = 1;

type Gesture<Grab, Tap> =
  | {
      readonly kind: 'grab';
      readonly pointer: number;
      readonly grab: Grab;
      readonly start: Vec2;
      moved: boolean;
      readonly coalesce: string;
    }
  | { readonly kind: 'pan'; readonly pointer: number; readonly start: Vec2; last: Vec2; moved: boolean; readonly tap: Tap | null }
  | { readonly kind: 'pinch'; readonly distance: number };

/**
 * What the controller is doing, for the view's cursor and for what it draws while a gesture lasts:
 * nothing; a press on a grab not yet moved, or its drag; a press on empty space not yet moved, or
 * its pan; a pinch.
 */
export type GestureState = 'idle' | 'grabbed' | 'dragging' | 'pressed' | 'panning' | 'pinching';

/** "fine" for a mouse or pen, "coarse" for a finger. */
export function precision(pointerType: string): 'fine' | 'coarse' {
  return pointerType === 'touch' ? 'coarse' : 'fine';
}

/** The pointer gestures of one view (see the module comment). */
export class GestureController<Grab, Tap> {
  readonly #options: GestureOptions;
  readonly #pointers = new Map<number, Vec2>();
  #gesture: Gesture<Grab, Tap> | null = null;
  #count = 0;
  #lastTap: { readonly at: number; readonly position: Vec2 } | null = null;

  constructor(options: GestureOptions) {
    this.#options = options;
  }

  get state(): GestureState {
    const gesture = this.#gesture;
    if (gesture === null) return 'idle';
    if (gesture.kind === 'pinch') return 'pinching';
    if (gesture.kind === 'grab') return gesture.moved ? 'dragging' : 'grabbed';
    return gesture.moved ? 'panning' : 'pressed';
  }

  /** What is grabbed while a press on a grab lasts (moved or not); null otherwise. */
  get grab(): Grab | null {
    return this.#gesture?.kind === 'grab' ? this.#gesture.grab : null;
  }

  /** Whether a press of `input` is one the controller takes (the view then captures the pointer); decided before asking what is under it. */
  accepts(input: PointerInput): boolean {
    if (input.type !== 'mouse') return true;
    return input.button === MAIN_BUTTON || (this.#options.panAndPinch && input.button === MIDDLE_BUTTON);
  }

  /** Whether a press of `input` now would start a gesture of one pointer (no gesture is under way, no other pointer down). */
  startsGesture(input: PointerInput): boolean {
    return this.accepts(input) && this.#gesture === null && this.#pointers.size === 0 && !this.#middlePan(input);
  }

  /** A pointer is pressed on `target` (which the view found under it; null when it did not look: a second finger, the middle button). */
  press(input: PointerInput, target: PressTarget<Grab, Tap> | null): GestureAction<Grab, Tap>[] {
    if (!this.accepts(input)) return [];
    this.#pointers.set(input.id, input.position);
    if (this.#pointers.size === 2 && this.#options.panAndPinch) return this.#startPinch();
    if (this.#pointers.size > 1 || this.#gesture !== null) return [];
    const { position } = input;
    if (this.#middlePan(input)) {
      this.#gesture = { kind: 'pan', pointer: input.id, start: position, last: position, moved: true, tap: null };
      return [];
    }
    if (target === null) return [];
    if ('grab' in target) {
      const coalesce = `${this.#options.coalescePrefix}-${++this.#count}`;
      this.#gesture = { kind: 'grab', pointer: input.id, grab: target.grab, start: position, moved: false, coalesce };
      return [{ kind: 'grab', grab: target.grab, position }];
    }
    if (this.#options.panAndPinch || this.#options.doubleTap !== null) {
      this.#gesture = { kind: 'pan', pointer: input.id, start: position, last: position, moved: false, tap: target.tap };
    }
    return [];
  }

  /** A pointer moved (pressed or not). */
  move(input: PointerInput): GestureAction<Grab, Tap>[] {
    const { position } = input;
    if (this.#pointers.has(input.id)) this.#pointers.set(input.id, position);
    const gesture = this.#gesture;
    if (gesture === null) return this.#pointers.size === 0 ? [{ kind: 'hover', position }] : [];
    if (gesture.kind === 'pinch') return this.#pinch(gesture);
    if (input.id !== gesture.pointer) return [];
    if (!gesture.moved) {
      const threshold = this.#options.dragThreshold[precision(input.type)];
      if (Math.hypot(position[0] - gesture.start[0], position[1] - gesture.start[1]) < threshold) return [];
      gesture.moved = true;
    }
    if (gesture.kind === 'grab') {
      return [{ kind: 'drag', grab: gesture.grab, start: gesture.start, position, coalesce: gesture.coalesce }];
    }
    if (!this.#options.panAndPinch) return [];
    const [dx, dy] = [position[0] - gesture.last[0], position[1] - gesture.last[1]];
    gesture.last = position;
    return [{ kind: 'pan', dx, dy }];
  }

  /** A pointer was lifted. */
  release(input: PointerInput): GestureAction<Grab, Tap>[] {
    if (!this.#pointers.has(input.id)) return [];
    const gesture = this.#gesture;
    this.#endPointer(input.id);
    if (gesture === null || gesture.kind === 'pinch' || gesture.pointer !== input.id) return [];
    if (gesture.kind === 'grab') return [{ kind: 'drop', grab: gesture.grab, released: true, moved: gesture.moved }];
    if (gesture.moved || gesture.tap === null) return [];
    const doubleTap = this.#options.doubleTap;
    const { position } = input;
    const last = this.#lastTap;
    const isDouble =
      doubleTap !== null &&
      last !== null &&
      input.time - last.at <= doubleTap.ms &&
      Math.hypot(position[0] - last.position[0], position[1] - last.position[1]) <= doubleTap.px;
    this.#lastTap = isDouble ? null : { at: input.time, position };
    return [{ kind: isDouble ? 'double-tap' : 'tap', target: gesture.tap, position }];
  }

  /** A pointer was cancelled (the browser took it, e.g. for a scroll): a drag ends, nothing is tapped. */
  cancel(input: PointerInput): GestureAction<Grab, Tap>[] {
    if (!this.#pointers.has(input.id)) return [];
    const gesture = this.#gesture;
    this.#endPointer(input.id);
    return gesture?.kind === 'grab' && gesture.pointer === input.id
      ? [{ kind: 'drop', grab: gesture.grab, released: false, moved: gesture.moved }]
      : [];
  }

  #middlePan(input: PointerInput): boolean {
    return this.#options.panAndPinch && input.type === 'mouse' && input.button === MIDDLE_BUTTON;
  }

  #endPointer(id: number): void {
    this.#pointers.delete(id);
    const gesture = this.#gesture;
    // A gesture of one pointer ends with it; after a pinch, the remaining finger does nothing until it is lifted too.
    if (gesture === null) return;
    if (gesture.kind === 'pinch' ? this.#pointers.size === 0 : gesture.pointer === id) this.#gesture = null;
  }

  #fingers(): { readonly distance: number; readonly middle: Vec2 } {
    const [a, b] = [...this.#pointers.values()] as [Vec2, Vec2];
    return {
      distance: Math.max(Math.hypot(a[0] - b[0], a[1] - b[1]), MIN_PINCH_DISTANCE_PX),
      middle: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2],
    };
  }

  #startPinch(): GestureAction<Grab, Tap>[] {
    const gesture = this.#gesture;
    const actions: GestureAction<Grab, Tap>[] = [];
    if (gesture?.kind === 'grab') actions.push({ kind: 'drop', grab: gesture.grab, released: false, moved: gesture.moved });
    const { distance, middle } = this.#fingers();
    this.#gesture = { kind: 'pinch', distance };
    actions.push({ kind: 'pinch-start', middle });
    return actions;
  }

  #pinch(gesture: { readonly distance: number }): GestureAction<Grab, Tap>[] {
    if (this.#pointers.size < 2) return [];
    const { distance, middle } = this.#fingers();
    return [{ kind: 'pinch', middle, ratio: distance / gesture.distance }];
  }
}
