/**
 * `npm run solve -- FILE` (or `-` for standard input): solves one case in the format of
 * tests/fixtures/reference-splines.json, or `{"cases": [...]}` of them, and prints the knots,
 * slopes, coefficients and (for the C2 family) the system as JSON, in the reference file's shapes.
 *
 * A case: `points` ([x, y] pairs), `closed`, `parametrization` (a name; "custom", or omitted
 * with `knots` given, takes the knots as the parametrization), `method`, `tension`, `alpha`,
 * `end_slopes` (clamped). In the many-case form a bad case prints `{"error": {"code", "message"}}`
 * in its place and the others are still solved; a bad single case is an error (exit status 1).
 */
import { SplineError, type Method, type Parametrization, type SplineCore, type SplineInput, type Solution, type Vec2 } from '../core';
import { toPairs } from '../core/interleaved';

/** Where the command reads and writes; `main.ts` wires it to the process. */
export interface SolveIo {
  readFile(path: string): Promise<string>;
  readStdin(): Promise<string>;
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
/** Hermite coefficients per interval and coordinate: a0, a1, a2, a3. */
const COEFFICIENTS_PER_INTERVAL = 4;
/** Indentation of the printed JSON. */
const JSON_INDENT = 2;

/** One case as printed: the reference file's shapes (pairs, and coefficients[i] = [a0, a1, a2, a3]). */
interface SolvedCase {
  readonly name?: string;
  readonly knots: number[];
  readonly slopes: Vec2[];
  readonly coefficients: Vec2[][];
  readonly system?: { lower: number[]; diagonal: number[]; upper: number[]; rhs: Vec2[]; cyclic: boolean };
}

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
    io.writeError(`Cannot read ${label}: ${cause instanceof Error ? cause.message : String(cause)}\n`);
    return EXIT_FAILED;
  }
  let document: unknown;
  try {
    document = JSON.parse(text);
  } catch (cause) {
    io.writeError(`${label} is not valid JSON: ${cause instanceof Error ? cause.message : String(cause)}\n`);
    return EXIT_FAILED;
  }
  if (isRecord(document) && Array.isArray(document.cases)) {
    const cases = document.cases.map((entry: unknown) => solveOrReport(entry, core));
    io.writeOut(`${toJson({ cases })}\n`);
    return EXIT_SOLVED;
  }
  try {
    io.writeOut(`${toJson(solveCase(document, core))}\n`);
    return EXIT_SOLVED;
  } catch (cause) {
    if (!(cause instanceof SplineError)) throw cause;
    io.writeError(`${cause.message}\n`);
    return EXIT_FAILED;
  }
}

/** Solves one case of the file; throws a SplineError if it cannot. */
function solveCase(entry: unknown, core: SplineCore): SolvedCase {
  const solution = core.solve(toSplineInput(entry));
  return { ...nameOf(entry), ...printable(solution) };
}

function solveOrReport(entry: unknown, core: SplineCore): SolvedCase | FailedCase {
  try {
    return solveCase(entry, core);
  } catch (cause) {
    if (!(cause instanceof SplineError)) throw cause;
    return { ...nameOf(entry), error: { code: cause.code, message: cause.message } };
  }
}

/** A case of the reference file as the core's input (its expected knots are ignored unless custom). */
function toSplineInput(entry: unknown): SplineInput {
  if (!isRecord(entry)) throw new SplineError('invalid-input', 'A case must be a JSON object with "points" and "method".');
  const { points, closed, method, tension, alpha, knots } = entry;
  const parametrization = entry.parametrization ?? (knots === undefined ? undefined : 'custom');
  if (!Array.isArray(points)) throw new SplineError('invalid-input', 'A case needs "points", a list of [x, y] pairs.');
  if (knots !== undefined && !Array.isArray(knots)) throw new SplineError('invalid-input', '"knots" must be a list of numbers.');
  return {
    points: points as Vec2[],
    closed: closed as boolean | undefined,
    parametrization: parametrization as Parametrization | undefined,
    alpha: alpha as number | undefined,
    knots: knots as number[] | undefined,
    method: method as Method | undefined,
    tension: tension as number | undefined,
    endSlopes: entry.end_slopes as [Vec2, Vec2] | undefined,
  };
}

/** The solution in the reference file's shapes. */
function printable(solution: Solution): Omit<SolvedCase, 'name'> {
  const coefficientPairs = toPairs(solution.coefficients);
  const coefficients = Array.from({ length: solution.intervalCount }, (_, interval) =>
    coefficientPairs.slice(COEFFICIENTS_PER_INTERVAL * interval, COEFFICIENTS_PER_INTERVAL * (interval + 1)),
  );
  const { system } = solution;
  return {
    knots: Array.from(solution.knots),
    slopes: toPairs(solution.slopes),
    coefficients,
    ...(system === null
      ? {}
      : {
          system: {
            lower: Array.from(system.lower),
            diagonal: Array.from(system.diagonal),
            upper: Array.from(system.upper),
            rhs: toPairs(system.rhs),
            cyclic: system.cyclic,
          },
        }),
  };
}

function nameOf(entry: unknown): { name?: string } {
  return isRecord(entry) && typeof entry.name === 'string' ? { name: entry.name } : {};
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** An array of numbers (or other plain values) spread over lines by JSON.stringify. */
const MULTILINE_FLAT_ARRAY = /\[\n\s*([^[\]{}"]*?)\n\s*\]/g;

/** Indented JSON with each innermost array of numbers on one line: `[x, y]`, `[0, 1, 2]`. */
function toJson(value: unknown): string {
  return JSON.stringify(value, null, JSON_INDENT).replace(MULTILINE_FLAT_ARRAY, (_, items: string) => `[${items.split(/,\s*/).join(', ')}]`);
}
