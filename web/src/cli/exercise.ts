/**
 * `npm run exercise -- --kind KIND --seed N [--count C] [--target T] [--format json|csv|latex]`
 * (`--help` or `-h` prints the kinds, the options and the formats, and exits 0): the
 * exercises of seeds N, N + 1, ..., N + C - 1 (C = 1 unless given, at most MAX_COUNT) of one kind,
 * at the instructor's interval, knot or row T if given (kinds 1 to 4; the core refuses a T that a
 * seed's curve does not have, and the command names the seed and the sentence), each with its
 * answer, the usual wrong answers the core recognises, a link that opens its curve in the editor
 * and its own spec ({"kind", "seed"}) as JSON beside the link.
 *
 * - json (the default): `{"exercises": [...]}`, each with spec, link, question, curve, target,
 *   givens, answer and usual_wrong_answers; numbers in their shortest round-trip form;
 * - csv: one line per exercise: kind, seed, question, answer (numbers separated by spaces), link, spec;
 * - latex: a printable sheet (one question per exercise, the givens to 6 significant digits), then
 *   the answer key (answers to 6 significant digits, which the grading accepts, links and specs).
 *
 * The link is the editor's URL hash (web/src/state/url.ts) with the curve's settings (points,
 * method, end and its slopes, tension, parametrization, α, knots, closed) and the exercise itself,
 * `exercise=kind,seed` (`exercise=kind,seed,,T` with a target), which opens the exercise with the
 * editor's default attempts. It leaves out
 * `v` and `check`, as a hand-written link may.
 *
 * Kinds 5 and 6 (./curve-exercise-key.ts) print the same way: "which one made this curve" its
 * choices, the right ones and the confusion each wrong one shows, with a link that is the
 * exercise alone (the curve's settings are its answer); "make it so" its goal, its tolerance and a
 * curve that meets it. The B-spline kinds (./bspline-exercise-key.ts) print their curve, u, target,
 * givens, answer and usual wrong answers, with a link that is the exercise alone.
 */
import {
  ALL_EXERCISE_KINDS,
  type AnyExerciseKind,
  type Exercise,
  type ExerciseSpec,
  type ExerciseTarget,
  GIVEN_SYMBOLS,
  type Given,
  isBSplineKind,
  isCurveKind,
  MAX_SEED,
  type SplineCore,
  SplineError,
  type Vec2,
} from '../core';
import { methodRow } from '../core/methods';
import { bsplineExercisePrinted } from './bspline-exercise-key';
import { curveExercisePrinted } from './curve-exercise-key';
import { latexText, type Printed, sheetNumber } from './exercise-printed';
import { type ChunkSink, writeJson } from './json-stream';
import type { SolveIo } from './solve';

/** Exit status: the exercises were printed. */
const EXIT_PRINTED = 0;
/** Exit status: the command line is wrong. */
const EXIT_USAGE = 2;

/** What `--help` and `-h` ask for. */
const HELP_OPTIONS = ['--help', '-h'];

/** The most exercises one run prints. */
const MAX_COUNT = 1000;

const FORMATS = ['json', 'csv', 'latex'] as const;
type Format = (typeof FORMATS)[number];

const USAGE = `usage: npm run exercise -- --kind ${ALL_EXERCISE_KINDS.join('|')} --seed N [--count C] [--target T] [--format ${FORMATS.join('|')}]`;

/** Each kind in a line of the help. */
const KIND_HELP: Readonly<Record<AnyExerciseKind, string>> = {
  coefficient: 'a Hermite coefficient a_k of one interval',
  slope: 'a finite-difference or cardinal slope m_i, or a chordal or centripetal knot u_i',
  'system-row': "one row of the system A x' = d (lower, diagonal, upper, d)",
  'thomas-step': "one value of the Thomas algorithm: w_i, c'_i, d'_i or x'_i",
  'which-curve': 'which setting (method, end condition, tension, knots) made a drawn curve',
  'make-it-so': 'move the points or set the tension until a stated goal holds',
  'basis-value': 'a B-spline basis function N_i,p(u) by the Cox-de Boor recursion',
  'de-boor-step': "one combination of de Boor's algorithm: alpha and the point d_j^r",
  'weight-effect': "a weight's effect on a NURBS: a coordinate of C(u) once w_i changes",
};

/** Each format in a line of the help. */
const FORMAT_HELP: Readonly<Record<Format, string>> = {
  json: '{"exercises": [...]}, each with spec, link, question, curve, target, givens, answer and usual_wrong_answers (the default)',
  csv: 'one line per exercise: kind, seed, question, answer, link, spec',
  latex: 'a printable sheet, one question per exercise, then its answer key (6 significant digits)',
};

/** What `--help` prints: the usage, the kinds, the options and the formats. */
const HELP = [
  USAGE,
  '',
  'Prints exercises with their answers, their usual wrong answers (docs/SLIPS.md) and a link that opens each in the editor.',
  '',
  'Kinds:',
  ...ALL_EXERCISE_KINDS.map((kind) => `  ${kind.padEnd(15)}${KIND_HELP[kind]}`),
  '',
  'Options:',
  '  --kind KIND  the kind of exercise, one of the above (required)',
  `  --seed N     the first seed, a whole number from 0 to ${MAX_SEED} (required)`,
  `  --count C    how many exercises, of seeds N to N + C - 1, from 1 to ${MAX_COUNT} (default 1)`,
  "  --target T   the interval, knot or row asked, from 0, in place of each seed's (the first four kinds)",
  `  --format F   ${FORMATS.join(', ')} (default json)`,
  '  --help, -h   this text',
  '',
  "  --assignment 'ITEM;ITEM;...[;weights:W,W,...][;per-student]' [--student NAME] [--format F]",
  "               an assignment's key instead: each item (kind,seed,attempts[,target], as in a link's",
  "               exercise=) with its weight, answer and link, and the assignment's own link; --student",
  '               prints the seeds of that student of a per-student assignment',
  '',
  'Formats:',
  ...FORMATS.map((format) => `  ${format.padEnd(7)}${FORMAT_HELP[format]}`),
  '',
].join('\n');

/** The command line, read. */
interface Request {
  readonly kind: AnyExerciseKind;
  readonly seed: number;
  readonly count: number;
  /** The instructor's interval, knot or row, or null for each seed's own. */
  readonly at: number | null;
  readonly format: Format;
}

/** Runs the command with `args` (the words after `npm run exercise --`); returns the exit status. */
export async function runExercise(
  args: readonly string[],
  core: SplineCore,
  io: Pick<SolveIo, 'writeOut' | 'writeError'>,
): Promise<number> {
  if (args.some((arg) => HELP_OPTIONS.includes(arg))) {
    io.writeOut(HELP);
    return EXIT_PRINTED;
  }
  const request = readRequest(args);
  if (typeof request === 'string') {
    io.writeError(`${request}\n${USAGE}\n(--help lists the kinds, options and formats)\n`);
    return EXIT_USAGE;
  }
  const printed: Printed[] = [];
  for (let seed = request.seed; seed < request.seed + request.count; seed += 1) {
    try {
      printed.push(printable(core, request.kind, seed, request.at));
    } catch (cause) {
      if (!(cause instanceof SplineError)) throw cause;
      io.writeError(`--target ${request.at} on seed ${seed}: ${cause.message}\n`);
      return EXIT_USAGE;
    }
  }
  FORMATTERS[request.format](printed, io.writeOut);
  return EXIT_PRINTED;
}

/** The request of `args`, or the sentence that says what is wrong with them. */
function readRequest(args: readonly string[]): Request | string {
  const options = new Map<string, string>();
  for (let i = 0; i < args.length; i += 2) {
    const [name, value] = [args[i] ?? '', args[i + 1]];
    if (!['--kind', '--seed', '--count', '--target', '--format'].includes(name)) return `Unknown option ${JSON.stringify(name)}.`;
    if (value === undefined) return `${name} needs a value.`;
    if (options.has(name)) return `${name} is given twice.`;
    options.set(name, value);
  }
  const kind = options.get('--kind');
  if (kind === undefined || !(ALL_EXERCISE_KINDS as readonly string[]).includes(kind))
    return `--kind must be one of ${ALL_EXERCISE_KINDS.join(', ')}.`;
  const seed = wholeNumber(options.get('--seed'));
  if (seed === null || seed > MAX_SEED) return `--seed must be a whole number from 0 to ${MAX_SEED}.`;
  const count = options.has('--count') ? wholeNumber(options.get('--count')) : 1;
  if (count === null || count < 1 || count > MAX_COUNT) return `--count must be a whole number from 1 to ${MAX_COUNT}.`;
  if (seed + count - 1 > MAX_SEED) return `--seed plus --count must stay within ${MAX_SEED}.`;
  const at = options.has('--target') ? wholeNumber(options.get('--target')) : null;
  if (options.has('--target') && (at === null || at > MAX_SEED))
    return `--target must be a whole number (an interval, knot or row, from 0).`;
  if (at !== null && (isCurveKind(kind as AnyExerciseKind) || isBSplineKind(kind)))
    return `--target names an interval, knot or row: ${kind} has none.`;
  const format = options.get('--format') ?? 'json';
  if (!(FORMATS as readonly string[]).includes(format)) return `--format must be one of ${FORMATS.join(', ')}.`;
  return { kind: kind as AnyExerciseKind, seed, count, at, format: format as Format };
}

/** A whole number written in decimal digits, or null. */
function wholeNumber(text: string | undefined): number | null {
  return text !== undefined && /^\d{1,10}$/.test(text) ? Number(text) : null;
}

/** Everything printed of the exercise of `kind` and `seed` (an assignment's items too: ./assignment-key.ts). */
export function printable(
  core: SplineCore,
  kind: AnyExerciseKind,
  seed: number,
  at: number | null,
  sharedCurve: number | null = null,
): Printed {
  if (isCurveKind(kind)) return curveExercisePrinted(core, kind, seed);
  if (isBSplineKind(kind)) return bsplineExercisePrinted(core, kind, seed);
  return valueExercisePrinted(core, { kind, seed, at, sharedCurve });
}

/** An exercise of kinds 1 to 4: its question, answer and usual wrong answers. */
function valueExercisePrinted(core: SplineCore, spec: ExerciseSpec): Printed {
  const exercise = core.exercise(spec);
  const { kind, seed } = spec;
  const link = linkOf(exercise);
  const question = questionOf(exercise.target);
  const answer = core.exerciseAnswer(exercise);
  const usualWrongAnswers = core.exerciseSlips(exercise).map(({ code, values }) => ({ slip: code, values }));
  const { curve, target, givens } = exercise;
  const givenText = givens.length === 0 ? '' : ` Given: ${givens.map(latexGiven).join(', ')}.`;
  return {
    kind,
    seed,
    link,
    spec: exerciseSpecOf(exercise),
    json: { spec: exerciseSpecOf(exercise), link, question, curve, target, givens, answer, usual_wrong_answers: usualWrongAnswers },
    question,
    answerText: answer.join(' '),
    sheetItem: `${latexCurve(exercise)}${givenText}\\\\\n  Compute ${latexText(question)}.\\\\[1ex] Answer: \\rule{6cm}{0.4pt}`,
    keyItem: answer.map((value) => `$${sheetNumber(value)}$`).join(', '),
  };
}

/** The editor's URL hash for the exercise's curve (see the module comment). */
function linkOf(exercise: Exercise): string {
  const { curve } = exercise;
  const { family, end } = methodRow(curve.method ?? 'natural');
  const settings: [string, string][] = [
    ['points', pairs(curve.points)],
    ['method', family],
  ];
  if (end !== null) settings.push(['end', end]);
  if (curve.endSlopes !== undefined) settings.push(['end-slopes', pairs(curve.endSlopes)]);
  if (curve.tension !== undefined) settings.push(['tension', String(curve.tension)]);
  settings.push(['parametrization', curve.parametrization ?? 'uniform']);
  if (curve.alpha !== undefined) settings.push(['alpha', String(curve.alpha)]);
  if (curve.knots !== undefined) settings.push(['knots', Array.from(curve.knots, String).join(',')]);
  const at = exercise.at ?? null;
  const shared = exercise.sharedCurve ?? null;
  // The attempts left empty (the editor's default); a shared curve is the fifth part.
  const tail = shared !== null ? `,,${at ?? ''},${shared}` : at === null ? '' : `,,${at}`;
  settings.push(['closed', String(curve.closed ?? false)], ['exercise', `${exercise.kind},${exercise.seed}${tail}`]);
  return `#${settings.map(([name, value]) => `${name}=${value}`).join('&')}`;
}

/** The spec as printed: kind and seed, the target where the instructor named one, and the shared curve of an assignment's item. */
function exerciseSpecOf(exercise: Exercise): Printed['spec'] {
  const { kind, seed, at, sharedCurve } = exercise;
  const spec = at === undefined || at === null ? { kind, seed } : { kind, seed, at };
  return sharedCurve === undefined || sharedCurve === null ? spec : { ...spec, sharedCurve };
}

function pairs(points: readonly Vec2[]): string {
  return points.map(([x, y]) => `${x},${y}`).join(';');
}

/** Thomas values by the names the course gives them. */
const THOMAS_NAMES = { pivot: 'w', 'upper-prime': "c'", 'rhs-prime': "d'", solution: "x'" } as const;

/** The question in words: "a2 of y on interval 1", "row 3 of the system (lower, diagonal, upper, d) for x". */
function questionOf(target: ExerciseTarget): string {
  switch (target.type) {
    case 'coefficient':
      return `a${target.power} of ${target.axis} on interval ${target.interval}`;
    case 'slope':
      return `the slope m_${target.knot} of ${target.axis}`;
    case 'knot':
      return `the knot u_${target.index}`;
    case 'system-row':
      return `row ${target.row} of the system (lower, diagonal, upper, d) for ${target.axis}`;
    case 'thomas-step':
      return `${THOMAS_NAMES[target.quantity]}_${target.row} of the Thomas algorithm${target.axis === null ? '' : ` for ${target.axis}`}`;
  }
}

/** Each format's writer of the printed exercises. */
const FORMATTERS: Readonly<Record<Format, (printed: readonly Printed[], write: ChunkSink) => void>> = {
  json: (printed, write) => writeJson({ exercises: printed.map(({ json }) => json) }, write),
  csv: (printed, write) => {
    for (const row of [['kind', 'seed', 'question', 'answer', 'link', 'spec'], ...printed.map(csvRow)])
      write(`${row.map(csvField).join(',')}\n`);
  },
  latex: (printed, write) => write(latexSheet(printed)),
};

function csvRow({ kind, seed, spec, link, question, answerText }: Printed): string[] {
  return [kind, String(seed), question, answerText, link, JSON.stringify(spec)];
}

/** A CSV field, quoted (with doubled quotes) when it holds a comma, a quote or a line break. */
export function csvField(field: string): string {
  return /[",\n]/.test(field) ? `"${field.replaceAll('"', '""')}"` : field;
}

function latexGiven(given: Given): string {
  const axis = given.axis === null ? '' : `^{(${given.axis})}`;
  return `$${GIVEN_SYMBOLS[given.quantity].replace('′', "'")}_{${given.index}}${axis} = ${sheetNumber(given.value)}$`;
}

/** The curve in a sentence: points, closed or open, knots, method. */
function latexCurve(exercise: Exercise): string {
  const { curve } = exercise;
  const points = curve.points.map(([x, y], i) => `$P_{${i}} = (${x}, ${y})$`).join(', ');
  const knots =
    curve.parametrization === 'centripetal' ? `centripetal knots ($\\alpha = ${curve.alpha}$)` : `${curve.parametrization} knots`;
  const method =
    curve.method === 'cardinal'
      ? `cardinal slopes ($c = ${curve.tension}$)`
      : curve.method === 'clamped'
        ? clampedText(curve.endSlopes)
        : `${curve.method} slopes`;
  return `${points}; ${curve.closed === true ? 'closed' : 'open'} curve, ${knots}, ${method}.`;
}

function clampedText(endSlopes: readonly [Vec2, Vec2] | undefined): string {
  const [start, end] = endSlopes ?? [
    [Number.NaN, Number.NaN],
    [Number.NaN, Number.NaN],
  ];
  return `clamped ends ($s_0 = (${start[0]}, ${start[1]})$, $s_1 = (${end[0]}, ${end[1]})$)`;
}

function latexSheet(printed: readonly Printed[]): string {
  const kind = printed[0]?.kind ?? '';
  const questions = printed.map(({ seed, sheetItem }) => `\\item (seed ${seed}) ${sheetItem}\n`);
  const key = printed.map(({ seed, spec: opened, keyItem, link }) => {
    const spec = JSON.stringify(opened);
    return `\\item (seed ${seed}) ${keyItem}\\\\\n  \\texttt{${latexText(link)}}\\\\ \\texttt{${latexText(spec)}}\n`;
  });
  return [
    '\\documentclass{article}',
    '\\usepackage[margin=2cm]{geometry}',
    '\\usepackage[T1]{fontenc}',
    '\\begin{document}',
    `\\section*{Spline Lab exercises: ${latexText(kind)}}`,
    'Write each answer to at least 3 significant digits.',
    '\\begin{enumerate}',
    ...questions,
    '\\end{enumerate}',
    '\\newpage',
    '\\section*{Answer key}',
    '\\begin{enumerate}',
    ...key,
    '\\end{enumerate}',
    '\\end{document}',
    '',
  ].join('\n');
}
