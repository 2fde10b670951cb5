/**
 * `npm run exercise -- --assignment 'coefficient,7,2;slope,12,2;weights:1,2' [--student NAME]
 * [--format json|csv|latex]`: an assignment's answer key (the text as a link's `assignment=`
 * writes it, core/exercise-text.ts). Each item is printed as one exercise is (./exercise.ts: its
 * question, answer, usual wrong answers and the link that opens it), with its place, weight and
 * attempts; the assignment's own link is `#assignment=TEXT`. A per-student assignment is printed
 * for the seeds as written, or with `--student` for that student's (perStudentSeed, as the app
 * draws them from the name typed or the LMS's learner id).
 *
 * - json (the default): `{"assignment", "link", "per_student", "student", "items": [...]}`, each
 *   item `{"item", "weight", "attempts", "seed", ...}` with the fields of one exercise's record;
 * - csv: one line per item: item, weight, attempts, kind, seed, question, answer, link, spec;
 * - latex: a printable sheet (one question per item, its weight beside it), then the key.
 */
import { type SplineCore, SplineError } from '../core';
import { formatAssignmentText, perStudentSeed, readAssignmentText } from '../core/exercise-text';
import { english } from '../messages';
import { csvField, printable } from './exercise';
import { latexText, type Printed } from './exercise-printed';
import { writeJson } from './json-stream';
import type { SolveIo } from './solve';

const EXIT_PRINTED = 0;
const EXIT_USAGE = 2;
const FORMATS = ['json', 'csv', 'latex'] as const;
const OPTIONS = ['--assignment', '--student', '--format'];
const USAGE = `usage: npm run exercise -- --assignment 'ITEM;ITEM;...[;weights:W,...][;per-student]' [--student NAME] [--format ${FORMATS.join('|')}]`;

/** One item as printed: the exercise, and its place in the assignment. */
interface PrintedItem {
  readonly item: number;
  readonly weight: number;
  readonly attempts: number;
  readonly printed: Printed;
}

/** Runs the assignment's key with `args` (the words after `npm run exercise --`); returns the exit status. */
export async function runAssignmentKey(
  args: readonly string[],
  core: SplineCore,
  io: Pick<SolveIo, 'writeOut' | 'writeError'>,
): Promise<number> {
  const options = new Map<string, string>();
  const usage = (sentence: string): number => {
    io.writeError(`${sentence}\n${USAGE}\n(--help lists the kinds, options and formats)\n`);
    return EXIT_USAGE;
  };
  for (let i = 0; i < args.length; i += 2) {
    const [name, value] = [args[i] ?? '', args[i + 1]];
    if (!OPTIONS.includes(name)) return usage(`Unknown option ${JSON.stringify(name)} with --assignment.`);
    if (value === undefined) return usage(`${name} needs a value.`);
    if (options.has(name)) return usage(`${name} is given twice.`);
    options.set(name, value);
  }
  const format = options.get('--format') ?? 'json';
  if (!(FORMATS as readonly string[]).includes(format)) return usage(`--format must be one of ${FORMATS.join(', ')}.`);
  const read = readAssignmentText(options.get('--assignment') ?? '', 'assignment');
  if (!read.ok) return usage(`--assignment could not be read. ${english.say(read.reason)}`);
  const assignment = read.value;
  const student = options.get('--student')?.trim() ?? null;
  if (student !== null && (!assignment.perStudent || student === ''))
    return usage('--student is for a per-student assignment, and names a student.');
  const items: PrintedItem[] = [];
  for (const [index, item] of assignment.items.entries()) {
    const seed = student === null ? item.seed : perStudentSeed(item.seed, student);
    try {
      items.push({
        item: index + 1,
        weight: item.weight,
        attempts: item.attemptsAllowed,
        printed: printable(core, item.kind, seed, item.at ?? null, assignment.sharedCurve),
      });
    } catch (cause) {
      if (!(cause instanceof SplineError)) throw cause;
      return usage(`Item ${index + 1} (${item.kind}, seed ${seed}): ${cause.message}`);
    }
  }
  const text = formatAssignmentText(assignment);
  const link = `#assignment=${text}`;
  if (format === 'json') {
    writeJson(
      {
        assignment: text,
        link,
        per_student: assignment.perStudent,
        student,
        items: items.map(({ item, weight, attempts, printed }) => ({ item, weight, attempts, seed: printed.seed, ...printed.json })),
      },
      io.writeOut,
    );
  } else if (format === 'csv') {
    const header = ['item', 'weight', 'attempts', 'kind', 'seed', 'question', 'answer', 'link', 'spec'];
    const rows = items.map(({ item, weight, attempts, printed }) => [
      String(item),
      String(weight),
      String(attempts),
      printed.kind,
      String(printed.seed),
      printed.question,
      printed.answerText,
      printed.link,
      JSON.stringify(printed.spec),
    ]);
    for (const row of [header, ...rows]) io.writeOut(`${row.map(csvField).join(',')}\n`);
  } else {
    io.writeOut(latexSheet(items, link, student));
  }
  return EXIT_PRINTED;
}

/** The sheet: the questions in order with their weights, then the key with each item's link and the assignment's. */
function latexSheet(items: readonly PrintedItem[], link: string, student: string | null): string {
  const total = items.reduce((sum, item) => sum + item.weight, 0);
  const questions = items.map(
    ({ item, weight, attempts, printed }) =>
      `\\item (item ${item}, weight ${weight} of ${total}, ${attempts} attempt${attempts === 1 ? '' : 's'}) ${printed.sheetItem}\n`,
  );
  const key = items.map(
    ({ item, printed }) => `\\item (item ${item}, seed ${printed.seed}) ${printed.keyItem}\\\\\n  \\texttt{${latexText(printed.link)}}\n`,
  );
  return [
    '\\documentclass{article}',
    '\\usepackage[margin=2cm]{geometry}',
    '\\usepackage[T1]{fontenc}',
    '\\begin{document}',
    `\\section*{Spline Lab assignment${student === null ? '' : `: ${latexText(student)}`}}`,
    'Write each answer to at least 3 significant digits. The score is the weighted share of the items right.',
    '\\begin{enumerate}',
    ...questions,
    '\\end{enumerate}',
    '\\newpage',
    '\\section*{Answer key}',
    `The assignment: \\texttt{${latexText(link)}}`,
    '\\begin{enumerate}',
    ...key,
    '\\end{enumerate}',
    '\\end{document}',
    '',
  ].join('\n');
}
