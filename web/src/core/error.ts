/**
 * SplineError: why solve() could not compute a spline, as a sentence for students.
 * The core sends a template and the numbers for its placeholders; the sentence is built here,
 * so that the wasm module formats nothing.
 */
import type { SplineErrorCode } from './types';
import type { SolveError as WasmSolveError } from './wasm/spline_wasm.js';

/** The values of a core template's placeholders `{index}`, `{next}`, `{needed}` and `{got}`. */
export interface TemplateValues {
  readonly index?: number | undefined;
  readonly next?: number | undefined;
  readonly needed?: number | undefined;
  readonly got?: number | undefined;
}

/** A placeholder in a core template, e.g. `{needed}`. */
const PLACEHOLDER = /\{(index|next|needed|got)\}/g;
/** A placeholder naming a point in a core template: `P{index}` or `P{next}`. */
const POINT_PLACEHOLDER = /P\{(index|next)\}/g;

/** Thrown by solve() for bad input: `code` is stable, `message` a sentence for students. */
export class SplineError extends Error {
  override readonly name = 'SplineError';
  readonly code: SplineErrorCode;
  /** The offending point, knot or end slope, where there is one. */
  readonly index: number | null;
  /** The point indices the message names (e.g. [3, 4] for coincident points P3 and P4). */
  readonly points: readonly number[];

  constructor(code: SplineErrorCode, message: string, index: number | null = null, points: readonly number[] = []) {
    super(message);
    this.code = code;
    this.index = index;
    this.points = points;
  }

  /**
   * The error for a core `template` such as "Points P{index} and P{next} coincide, ...": each
   * placeholder is replaced by its value, and the points the sentence names are the values of
   * its `P{index}` and `P{next}` placeholders.
   */
  static fromTemplate(code: SplineErrorCode, template: string, values: TemplateValues): SplineError {
    const valueNamed = (name: string): number | undefined => values[name as keyof TemplateValues];
    const message = template.replace(PLACEHOLDER, (placeholder, name: string) => {
      const value = valueNamed(name);
      return value === undefined ? placeholder : String(value);
    });
    const points = [...template.matchAll(POINT_PLACEHOLDER)]
      .map((match) => valueNamed(match[1] ?? ''))
      .filter((value): value is number => value !== undefined);
    return new SplineError(code, message, values.index ?? null, points);
  }
}

/** The core's error thrown by a wasm call, as a SplineError with its sentence filled in; frees the wasm object. */
export function fromWasmError(error: WasmSolveError): SplineError {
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
