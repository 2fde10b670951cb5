/**
 * The one set of limits every way into Spline Lab shares (typing, dragging, links, element
 * attributes, storage, the CLI), and the one sentence for each value refused. The typed entry
 * checks them before every solve (input.ts); the URL codec and the number fields check them as a
 * value enters, with the same sentences; drags and keys are clamped to them.
 */
import { type Message, message } from '../messages';

/**
 * The largest magnitude of a coordinate, slope or knot: far beyond any drawing, small enough that
 * squares and sums over the most points stay finite in the core, and written exactly in a link.
 */
export const MAX_MAGNITUDE = 1e9;

/** The range of the cardinal tension c and of the centripetal exponent α. */
export const UNIT_RANGE = { min: 0, max: 1 } as const;

/** The range of Kochanek–Bartels's continuity c and bias b. */
export const SIGNED_UNIT_RANGE = { min: -1, max: 1 } as const;

/** The longest part of a bad value echoed back in a message, so that a 10 MB name is not. */
export const MAX_ECHO_LENGTH = 24;

/** `value` within ±MAX_MAGNITUDE: where a drag or a key would carry a point, slope or knot further, it stops at the limit. */
export function clampToLimit(value: number): number {
  return Math.min(Math.max(value, -MAX_MAGNITUDE), MAX_MAGNITUDE);
}

/** Whether `value` is a finite number within ±MAX_MAGNITUDE. */
export function isWithinLimit(value: number): boolean {
  return Number.isFinite(value) && Math.abs(value) <= MAX_MAGNITUDE;
}

/**
 * The sentence for a number beyond ±MAX_MAGNITUDE, e.g. "x of P3 is 10000000000, beyond ±1e9: Spline
 * Lab takes coordinates, slopes and knots from -1e9 to 1e9." `subject` names the value ("x of P3",
 * "knot u2", "y′ of the clamped end slope s₁"); `value` is shown as typed, or in JavaScript's shortest form.
 */
export function beyondLimitMessage(subject: Message, value: number | string): Message {
  return message('limits.beyond', { subject, value: echo(String(value)) });
}

/** The sentence for a value that is not a finite number where one belongs, e.g. "Knot u2 is not a finite number." */
export function notFiniteMessage(subject: Message): Message {
  return message('limits.notFinite', { subject });
}

/** The sentence for a tension or α outside [0, 1]: "The tension c is 5; it must be a number from 0 to 1." */
export function outsideUnitRangeMessage(subject: Message, value: number | string): Message {
  return message('limits.outsideUnitRange', { subject, value: echo(String(value)), min: UNIT_RANGE.min, max: UNIT_RANGE.max });
}

/** The sentence for a continuity or bias outside [-1, 1]: "The continuity c is 2; it must be a number from -1 to 1." */
export function outsideSignedUnitRangeMessage(subject: Message, value: number | string): Message {
  return message('limits.outsideUnitRange', {
    subject,
    value: echo(String(value)),
    min: SIGNED_UNIT_RANGE.min,
    max: SIGNED_UNIT_RANGE.max,
  });
}

/** What the sentences call Kochanek–Bartels's tension (t, beside the continuity c), continuity and bias. */
export const KNOT_TENSION_SUBJECT = message('limits.subject.knotTension');
export const CONTINUITY_SUBJECT = message('limits.subject.continuity');
export const BIAS_SUBJECT = message('limits.subject.bias');

/** `subject` ("the bias b") at knot `index`: "the bias b at knot u2". */
export function atKnotSubject(subject: Message, index: number): Message {
  return message('limits.subject.atKnot', { subject, index: String(index) });
}

/** What the sentences call the cardinal tension and the centripetal exponent. */
export const TENSION_SUBJECT = message('limits.subject.tension');
export const ALPHA_SUBJECT = message('limits.subject.alpha');

/** The subject of coordinate `axis` of point `index`: "x of P3". */
export function pointSubject(index: number, axis: 0 | 1): Message {
  return message(axis === 0 ? 'limits.subject.pointX' : 'limits.subject.pointY', { index: String(index) });
}

/** The subject of custom knot `index`: "knot u2". */
export function knotSubject(index: number): Message {
  return message('limits.subject.knot', { index: String(index) });
}

/** The subject of coordinate `axis` of clamped end slope `end` (0 at the start, 1 at the end): "y′ of the clamped end slope s₁". */
export function endSlopeSubject(end: number, axis: 0 | 1): Message {
  return message(axis === 0 ? 'limits.subject.endSlopeX' : 'limits.subject.endSlopeY', { end: end === 0 ? '₀' : '₁' });
}

/** `text` cut to MAX_ECHO_LENGTH characters (with "…"), for quoting user input back. */
export function echo(text: string): string {
  return text.length > MAX_ECHO_LENGTH ? `${text.slice(0, MAX_ECHO_LENGTH)}…` : text;
}
