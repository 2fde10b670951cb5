/**
 * `npm run solve -- FILE` (or `-` for standard input): solves one case in the format of
 * tests/fixtures/reference-splines.json, or `{"cases": [...]}` of them, and prints the knots,
 * slopes, coefficients and (for the C2 family) the system and the digits its error bound trusts,
 * as JSON in the reference file's shapes.
 *
 * A case: `points` ([x, y] pairs), `closed`, `parametrization` (a name; "custom", or omitted
 * with `knots` given, takes the knots as the parametrization), `method`, `tension`, `alpha`,
 * `end_slopes` (clamped), `mode` ("function": y(x), knots = x; for "monotone" and "akima"), and for
 * "kochanek-bartels" `tension`, `continuity` and `bias`, each one number for every knot or a list
 * of one per point; `null` is the same as leaving a field out. A one-sided method's solution adds
 * `incoming_slopes` (m_i⁻) beside `slopes` (m_i⁺); `"length": true` adds `lengths`, the arc
 * length of each interval and of the curve (`{"intervals": [...], "total"}`); `"bspline": true` adds
 * `bspline`, the uniform cubic B-spline on the same points (`closed` too), as the Bézier points of
 * each segment (`{"segments": [[B0, B1, B2, B3], ...]}`: n - 3 open, n closed). A NURBS case,
 * `{"nurbs": {"degree", "knots", "control", "weights"}, "at": [...]}`, prints `values` and
 * `derivatives` (cli/nurbs.ts). Every field is validated as
 * on the page, with the same sentences (web/src/core/limits.ts), also a field the method ignores;
 * an unknown field is refused with the nearest known name ("tenson": did you mean "tension"?), as
 * links are; a reference file's results beside the input (`slopes`, `coefficients`, ...) are ignored.
 *
 * In the many-case form a bad case prints `{"error": {"code", "message"}}` in its place and every
 * other case is still solved; a bad single case prints its one-line message on stderr and exits 1.
 * Nothing prints a stack trace. The output is written as it is made (json-stream.ts), so a
 * solution of any size fits in memory.
 */

import {
  type ArcLengths,
  accuracyWarning,
  type BSplineCore,
  copySolution,
  loadBSplineCore,
  type Solution,
  type SplineCore,
  SplineError,
  type SplineInput,
} from '../core';
import { COORDINATES, NUMBERS_PER_INTERVAL, PAIRS_PER_INTERVAL, pairAt } from '../core/layout';
import { echo } from '../core/limits';
import { METHOD_ROWS } from '../core/methods';
import { nearestName } from '../core/nearest-name';
import { english, message } from '../messages';
import { LazyArray, writeJson } from './json-stream';
import { hasNurbsCase, isNurbsCase, solvedNurbs } from './nurbs';

/** Where the command reads and writes; `main.ts` wires it to the process. */
export interface SolveIo {
  readFile(path: string): Promise<string>;
  readStdin(): Promise<string>;
  /** Called with the output a chunk at a time, in order. */
  writeOut(text: string): void;
  writeError(text: string): void;
}

/** Exit status: solved (in the many-case form, even when some cases were not). */
const EXIT_SOLVED = 0;
/** Exit status: the input could not be read or parsed, or the single case could not be solved. */
const EXIT_FAILED = 1;
/** Exit status: the command line is wrong. */
const EXIT_USAGE = 2;

/** The argument that reads the case from standard input. */
const STDIN_ARGUMENT = '-';
const USAGE = 'usage: npm run solve -- FILE   (FILE is a case or {"cases": [...]} as JSON; - reads standard input)';
/** The error code of a failure that is not the input's fault (a bug of Spline Lab's). */
const INTERNAL_ERROR = 'internal-error';

/** A case that could not be solved, as printed in the many-case form. */
interface FailedCase {
  readonly name?: string;
  readonly error: { readonly code: string; readonly message: string };
}

/** Runs the command with `args` (the words after `npm run solve --`); returns the exit status. */
export async function runSolve(args: readonly string[], core: SplineCore, io: SolveIo): Promise<number> {
  const [source, ...extra] = args;
  if (source === undefined || extra.length > 0) {
    io.writeError(`${USAGE}\n`);
    return EXIT_USAGE;
  }
  const label = source === STDIN_ARGUMENT ? 'standard input' : source;
  let text: string;
  try {
    text = source === STDIN_ARGUMENT ? await io.readStdin() : await io.readFile(source);
  } catch (cause) {
    io.writeError(`Cannot read ${label}: ${messageOf(cause)}\n`);
    return EXIT_FAILED;
  }
  let document: unknown;
  try {
    document = JSON.parse(text);
  } catch (cause) {
    io.writeError(`${label} is not valid JSON: ${messageOf(cause)}\n`);
    return EXIT_FAILED;
  }
  // The B-spline core is a module of its own, loaded only for a NURBS case.
  const bsplines = hasNurbsCase(document) ? await loadBSplineCore() : null;
  if (isRecord(document) && Array.isArray(document.cases)) {
    const cases: unknown[] = document.cases;
    // Each case is solved as it is written, so only one solution is held at a time.
    writeJson({ cases: new LazyArray(cases.length, (index) => solveOrReport(cases[index], core, bsplines)) }, io.writeOut);
    return EXIT_SOLVED;
  }
  let solved: object;
  try {
    solved = solvedCase(document, core, bsplines);
  } catch (cause) {
    io.writeError(`${failureOf(cause).message}\n`);
    return EXIT_FAILED;
  }
  writeJson(solved, io.writeOut);
  return EXIT_SOLVED;
}

/**
 * One case solved and printable: its name, its solution, and its arc lengths and B-spline when it
 * asks for them; a NURBS case's points and derivatives (cli/nurbs.ts).
 */
function solvedCase(entry: unknown, core: SplineCore, bsplines: BSplineCore | null): object {
  if (isNurbsCase(entry) && bsplines !== null) return solvedNurbs(entry, bsplines);
  const input = toSplineInput(entry);
  const bspline = asksFor(entry, 'bspline') ? { bspline: bsplineSegments(core.bspline(input)) } : {};
  return { ...nameOf(entry), ...solvedWithLengths(input, core, asksFor(entry, 'length')), ...bspline };
}

/** The printable solution of `input` (one solve), with the arc lengths its held result gives when they are asked for. */
function solvedWithLengths(input: SplineInput, core: SplineCore, withLengths: boolean): object {
  const solver = core.solver();
  try {
    const held = solver.solve(input);
    return printable(copySolution(held), withLengths ? held.lengths() : null);
  } finally {
    solver.release();
  }
}

/** One case of the many-case form: its solution, or its error in its place. */
function solveOrReport(entry: unknown, core: SplineCore, bsplines: BSplineCore | null): object {
  try {
    return solvedCase(entry, core, bsplines);
  } catch (cause) {
    return { ...nameOf(entry), error: failureOf(cause) } satisfies FailedCase;
  }
}

/** The code and one-line message of anything a solve threw: a SplineError's, or an internal error's. */
function failureOf(cause: unknown): FailedCase['error'] {
  if (cause instanceof SplineError) return { code: cause.code, message: cause.message };
  return { code: INTERNAL_ERROR, message: `Spline Lab failed on this case (${messageOf(cause)}); please report it.` };
}

/** The first line of an error's message, never its stack. */
function messageOf(cause: unknown): string {
  const message = cause instanceof Error ? cause.message : typeof cause === 'string' ? cause : 'unknown error';
  return message.split('\n', 1)[0] ?? '';
}

/** The fields a case gives the solve, and the additions it may ask for. */
const CASE_INPUT_FIELDS = [
  'name',
  'points',
  'closed',
  'parametrization',
  'method',
  'tension',
  'alpha',
  'knots',
  'end_slopes',
  'mode',
  'continuity',
  'bias',
  'length',
  'bspline',
] as const;

/** The results a reference file's case carries beside its input (tests/fixtures): accepted and ignored. */
const CASE_RESULT_FIELDS = ['slopes', 'incoming_slopes', 'coefficients', 'system', 'trusted_digits', 'warning', 'lengths'] as const;

const CASE_FIELDS: readonly string[] = [...CASE_INPUT_FIELDS, ...CASE_RESULT_FIELDS];

/** Kochanek–Bartels's parameters, which a case may give as one number or as a list of one per point. */
const PER_KNOT_FIELDS = ['tension', 'continuity', 'bias'] as const;

/**
 * A case of the reference file as the core's input, which validates every field's value (its
 * expected knots are ignored unless custom). Here: every field is a known one (an unknown one is
 * named, with the nearest known name), the name is a text, and a per-knot list is given only for
 * Kochanek–Bartels, with one value per point.
 */
function toSplineInput(entry: unknown): SplineInput {
  if (!isRecord(entry)) throw new SplineError('invalid-input', message('cli.caseNotObject'));
  for (const field of Object.keys(entry)) if (!CASE_FIELDS.includes(field)) throw unknownField(field);
  const { points, knots } = entry;
  if (!Array.isArray(points)) throw new SplineError('invalid-input', message('cli.caseNeedsPoints'));
  if (entry.name != null && typeof entry.name !== 'string') throw new SplineError('invalid-input', message('cli.nameNotText'));
  const parametrization = entry.parametrization ?? (knots == null || entry.mode === 'function' ? undefined : 'custom');
  const perKnot = knotShapesOf(entry, points.length);
  // The core's input checks the types of what it is given; the casts only name the fields.
  return {
    points: points as SplineInput['points'],
    closed: (entry.closed ?? undefined) as SplineInput['closed'],
    parametrization: parametrization as SplineInput['parametrization'],
    alpha: entry.alpha as SplineInput['alpha'],
    knots: knots as SplineInput['knots'],
    method: (entry.method ?? undefined) as SplineInput['method'],
    tension: entry.tension as SplineInput['tension'],
    endSlopes: entry.end_slopes as SplineInput['endSlopes'],
    mode: (entry.mode ?? undefined) as SplineInput['mode'],
    continuity: entry.continuity as SplineInput['continuity'],
    bias: entry.bias as SplineInput['bias'],
    ...perKnot,
  };
}

/** The error for a field no case has, with the nearest known name when one is near. */
function unknownField(field: string): SplineError {
  const name = message('format.quoted', { text: JSON.stringify(echo(field)).slice(1, -1) });
  const nearest = nearestName(field, CASE_FIELDS);
  return new SplineError(
    'invalid-input',
    nearest === null
      ? message('cli.unknownField', { name, known: CASE_INPUT_FIELDS.join(', ') })
      : message('cli.unknownFieldNear', { name, nearest }),
  );
}

/**
 * The Kochanek–Bartels parameters of a case given as lists (one per point) as the core's
 * knotShapes; numbers stay defaults. A list for another method, or of another length than the
 * points', is refused (a shorter one would give its missing knots the default silently).
 */
function knotShapesOf(entry: Record<string, unknown>, pointCount: number): Partial<SplineInput> {
  const lists = PER_KNOT_FIELDS.filter((field) => Array.isArray(entry[field]));
  const [first] = lists;
  if (first === undefined) return {};
  if (!METHOD_ROWS.some((row) => row.method === entry.method && (row.parameters as readonly string[]).includes('knotShapes'))) {
    throw new SplineError('invalid-input', message('cli.perKnotListNotKochanekBartels', { name: `"${first}"` }));
  }
  for (const field of lists) {
    const got = (entry[field] as unknown[]).length;
    if (got !== pointCount)
      throw new SplineError('invalid-input', message('cli.perKnotCount', { name: `"${field}"`, got, count: pointCount }));
  }
  const knotShapes = Array.from({ length: pointCount }, (_, knot) =>
    Object.fromEntries(lists.map((field) => [field, (entry[field] as unknown[])[knot] ?? Number.NaN])),
  );
  const defaults = Object.fromEntries(PER_KNOT_FIELDS.filter((field) => !lists.includes(field)).map((field) => [field, entry[field]]));
  return { tension: undefined, continuity: undefined, bias: undefined, ...defaults, knotShapes } as Partial<SplineInput>;
}

/**
 * Whether a case asks for an addition: `"length": true` (its arc lengths) or `"bspline": true` (the
 * uniform B-spline on its points); anything else but absent or null is refused.
 */
function asksFor(entry: unknown, addition: 'length' | 'bspline'): boolean {
  const value = isRecord(entry) ? (entry[addition] ?? false) : false;
  if (typeof value !== 'boolean') throw new SplineError('invalid-input', message('cli.additionNotBoolean', { name: `"${addition}"` }));
  return value;
}

/** The uniform B-spline's segments, each as its Bézier points B0..B3 (the 1/3, 2/3 rule), made as they are written. */
function bsplineSegments(bspline: Solution): { segments: LazyArray } {
  return {
    segments: new LazyArray(bspline.intervalCount, (segment) =>
      [0, 1, 2, 3].map((k) => pairAt(bspline.bezier, PAIRS_PER_INTERVAL * segment + k)),
    ),
  };
}

/** The solution in the reference file's shapes, made as it is written; with its arc lengths when given. */
function printable(solution: Solution, lengths: ArcLengths | null) {
  const pairs = (numbers: Float64Array): LazyArray =>
    new LazyArray(numbers.length / COORDINATES, (index) => [numbers[COORDINATES * index], numbers[COORDINATES * index + 1]]);
  const { coefficients, system } = solution;
  const warning = accuracyWarning(solution);
  return {
    knots: solution.knots,
    slopes: pairs(solution.slopes),
    ...(solution.incomingSlopes === null ? {} : { incoming_slopes: pairs(solution.incomingSlopes) }),
    coefficients: new LazyArray(solution.intervalCount, (interval) =>
      pairs(coefficients.subarray(NUMBERS_PER_INTERVAL * interval, NUMBERS_PER_INTERVAL * (interval + 1))),
    ),
    ...(system === null
      ? {}
      : {
          system: { lower: system.lower, diagonal: system.diagonal, upper: system.upper, rhs: pairs(system.rhs), cyclic: system.cyclic },
          trusted_digits: solution.trustedDigits,
        }),
    ...(warning === null ? {} : { warning: english.say(warning) }),
    ...(lengths === null ? {} : { lengths }),
  };
}

function nameOf(entry: unknown): { name?: string } {
  return isRecord(entry) && typeof entry.name === 'string' ? { name: entry.name } : {};
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}
