/**
 * SplineError: why solve() could not compute a spline, as a sentence for students.
 * The core sends a code, its template and the numbers for the template's placeholders; the
 * sentence is the catalogue's message for the code (web/src/messages), so that the wasm module
 * formats nothing and the page can say it in the student's language.
 */
import { english, type Message, type MessageKey, message } from '../messages';
import type { SplineErrorCode } from './types';

/** The values of a core template's placeholders `{index}`, `{next}`, `{needed}` and `{got}`. */
export interface TemplateValues {
  readonly index?: number | undefined;
  readonly next?: number | undefined;
  readonly needed?: number | undefined;
  readonly got?: number | undefined;
}

/** A placeholder naming a point in a core template: `P{index}` or `P{next}`. */
const POINT_PLACEHOLDER = /P\{(index|next)\}/g;

/**
 * Thrown by solve() for bad input: `code` is stable, `reason` the sentence for students as a
 * message of the catalogue (the page shows it in the student's language), `message` that
 * sentence in English (the CLI prints it).
 */
export class SplineError extends Error {
  override readonly name = 'SplineError';
  readonly code: SplineErrorCode;
  /** The offending point, knot or end slope, where there is one. */
  readonly index: number | null;
  /** The point indices the message names (e.g. [3, 4] for coincident points P3 and P4). */
  readonly points: readonly number[];
  /** The sentence as a message of the catalogue; null for the CLI's own errors, which are English only. */
  readonly reason: Message | null;

  constructor(code: SplineErrorCode, reason: Message | string, index: number | null = null, points: readonly number[] = []) {
    super(typeof reason === 'string' ? reason : english.say(reason));
    this.reason = typeof reason === 'string' ? null : reason;
    this.code = code;
    this.index = index;
    this.points = points;
  }

  /**
   * The error for a core `template` such as "Points P{index} and P{next} coincide, ...": its
   * sentence is the catalogue's message `error.<code>` with the template's values, and the points
   * it names are the values of the template's `P{index}` and `P{next}` placeholders. The English
   * of `error.<code>` is the core's template (tests/messages.test.ts checks it).
   */
  static fromTemplate(code: SplineErrorCode, template: string, values: TemplateValues): SplineError {
    const valueNamed = (name: string): number | undefined => values[name as keyof TemplateValues];
    const points = [...template.matchAll(POINT_PLACEHOLDER)]
      .map((match) => valueNamed(match[1] ?? ''))
      .filter((value): value is number => value !== undefined);
    const params = Object.fromEntries(Object.entries(values).filter(([, value]) => value !== undefined)) as Record<string, number>;
    return new SplineError(code, message(`error.${code}` as MessageKey, params), values.index ?? null, points);
  }
}

/**
 * Whether `cause` is what a reader of the second wasm module (SplineCore.loadSecondModule) throws
 * before the module has arrived, or when it could not be fetched.
 */
export function needsSecondModule(cause: unknown): boolean {
  return cause instanceof SplineError && cause.code === 'module-not-loaded';
}

/**
 * An error a wasm module throws (spline_wasm's SolveError, spline_bspline_wasm's BSplineWasmError):
 * the core's code, its template and the values of its placeholders.
 * @internal
 */
export interface WasmError {
  code(): string;
  template(): string;
  index(): number | undefined;
  next(): number | undefined;
  needed(): number | undefined;
  got(): number | undefined;
  free(): void;
}

/**
 * The core's error thrown by a wasm call, as a SplineError with its sentence filled in; frees the wasm object.
 * @internal the core's own reader, not in the package's declarations
 */
export function fromWasmError(error: WasmError): SplineError {
  try {
    return SplineError.fromTemplate(error.code() as SplineErrorCode, error.template(), {
      index: error.index(),
      next: error.next(),
      needed: error.needed(),
      got: error.got(),
    });
  } finally {
    error.free();
  }
}
