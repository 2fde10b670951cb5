/**
 * The Share panel's "Make an assignment": the instructor adds the exercise made in the Exercise
 * section above as an item (as often as they like), puts the items in order, weighs them, and
 * chooses whether each student gets their own seeds; each item shows its question as the student
 * will see it (never its answer), and the section gives the assignment's link and
 * `<spline-lab assignment="…">` snippet, and its answer key: on screen and to print, as CSV and
 * as LaTeX (the command line prints the same key with `npm run exercise -- --assignment`).
 * The draft is the section's own (state/assignment.ts's addItem, moveItem, removeItem, setWeight).
 */
import { type AnyExercise, SplineError } from '../../core';
import { MAX_SEED } from '../../core/exercise';
import { type AssignmentText, formatAssignmentText, MAX_ASSIGNMENT_ITEMS, MAX_WEIGHT, readAssignmentText } from '../../core/exercise-text';
import { addItem, moveItem, removeItem, setSharedCurve, setWeight } from '../../state/assignment';
import { setExercise, startExercise } from '../../state/exercise';
import type { ExerciseSetting } from '../../state/exercise-setting';
import { DEFAULT_STATE } from '../../state/state';
import { formatExercise } from '../../state/url';
import { element, setProperty, setText, withSubscripts } from '../../ui/cells';
import { bsplinePromptOf, choiceWords, curvePromptOf, promptOf } from '../../ui/exercise-prompt';
import { formatNumber } from '../../ui/format';
import { assignmentElementSnippet, assignmentLink } from '../../ui/share-links';
import type { ViewContext } from '../../view/frame';
import { latexNumber } from './tables';

/** The key's numbers are written to this many significant digits (the grading accepts them). */
const KEY_DIGITS = 6;

/** What the section needs of the Share panel. */
export interface AssignmentSectionHost {
  /** The exercise the Exercise section describes, or the sentence that says why it has none. */
  readonly exercise: () => ExerciseSetting | string;
  /** Copies `text` (`what` names it in the status line). */
  readonly copy: (what: string, text: string) => void;
  /** Saves `text` as the file `name` of type `type`. */
  readonly download: (text: string, name: string, type: string) => void;
}

/** One item of the key: its place, exercise, weight and answer in words and as numbers. */
interface KeyRow {
  readonly index: number;
  readonly setting: AssignmentText['items'][number];
  readonly words: string;
  /** The numbers of a value's answer, the indices of the right choices, or the tension or points of a curve that meets the goal. */
  readonly numbers: readonly number[];
}

export class AssignmentSection {
  readonly element: HTMLElement;
  readonly #context: ViewContext;
  readonly #host: AssignmentSectionHost;
  readonly #add: HTMLButtonElement;
  readonly #addNote: HTMLElement;
  readonly #items: HTMLOListElement;
  readonly #perStudent: HTMLInputElement;
  readonly #sharedCurve: HTMLInputElement;
  /** Why the draft cannot be handed out (a shared curve with a slope item, say), or empty. */
  readonly #refusal: HTMLElement;
  readonly #link: HTMLInputElement;
  readonly #snippet: HTMLTextAreaElement;
  readonly #snippetField: HTMLElement;
  readonly #outputs: HTMLElement;
  readonly #key: HTMLOListElement;
  readonly #keyNote: HTMLElement;
  #draft: AssignmentText = { items: [], perStudent: false, sharedCurve: null };
  /** The key's heading, list and buttons, withheld while an exercise is open. */
  readonly #keyParts: readonly HTMLElement[];
  #keyWithheld = false;

  constructor(context: ViewContext, host: AssignmentSectionHost) {
    this.#context = context;
    this.#host = host;
    const { t } = context;
    this.#add = button(t('shareAssignment.add'), 'share-assignment-add', () => this.#addExercise());
    this.#addNote = element('p', 'sl-panel__note');
    this.#addNote.setAttribute('role', 'status');
    this.#items = element('ol', 'sl-share__assignment-items');
    this.#items.dataset.testid = 'share-assignment-items';
    this.#perStudent = element('input', null);
    this.#perStudent.type = 'checkbox';
    this.#perStudent.dataset.testid = 'share-assignment-per-student';
    this.#perStudent.addEventListener('input', () => this.#change({ ...this.#draft, perStudent: this.#perStudent.checked }));
    this.#sharedCurve = element('input', null);
    this.#sharedCurve.type = 'number';
    this.#sharedCurve.min = '0';
    this.#sharedCurve.max = String(MAX_SEED);
    this.#sharedCurve.step = '1';
    this.#sharedCurve.dataset.testid = 'share-assignment-curve';
    this.#sharedCurve.addEventListener('input', () => {
      const text = this.#sharedCurve.value.trim();
      const seed = /^\d{1,10}$/.test(text) && Number(text) <= MAX_SEED ? Number(text) : null;
      this.#change(setSharedCurve(this.#draft, seed));
    });
    this.#refusal = element('p', 'sl-panel__note');
    this.#refusal.dataset.testid = 'share-assignment-refusal';
    this.#refusal.setAttribute('role', 'status');
    this.#link = element('input', 'sl-share__output');
    this.#link.readOnly = true;
    this.#link.dataset.testid = 'share-assignment-link';
    this.#snippet = element('textarea', 'sl-share__output');
    this.#snippet.readOnly = true;
    this.#snippet.rows = 3;
    this.#snippet.dataset.testid = 'share-assignment-element';
    for (const output of [this.#link, this.#snippet]) output.addEventListener('focus', () => output.select());
    this.#snippetField = element('label', 'sl-share__field', t('shareAssignment.element'), this.#snippet);
    this.#key = element('ol', 'sl-share__assignment-key');
    this.#key.dataset.testid = 'share-assignment-key';
    this.#keyNote = element('p', 'sl-panel__note', t('shareAssignment.keyPerStudent'));
    const copyLink = button(t('shareAssignment.copyLink'), 'share-assignment-copy-link', () =>
      host.copy(t('share.copied.link'), this.#link.value),
    );
    const copyElement = button(t('shareAssignment.copyElement'), 'share-assignment-copy-element', () =>
      host.copy(t('share.copied.element'), this.#snippet.value),
    );
    const print = button(t('shareAssignment.print'), 'share-assignment-print', () => this.#print());
    const csv = button(t('shareAssignment.csv'), 'share-assignment-csv', () =>
      host.download(keyCsv(this.#keyRows(), this.#link.value), 'spline-lab-assignment-key.csv', 'text/csv'),
    );
    const latex = button(t('shareAssignment.latex'), 'share-assignment-latex', () =>
      host.download(keyLatex(this.#keyRows(), this.#link.value), 'spline-lab-assignment-key.tex', 'application/x-tex'),
    );
    const keyTitle = element('h4', 'sl-share__title', t('shareAssignment.keyTitle'));
    const keyButtons = element('div', 'sl-toolbar', print, csv, latex);
    const keyGroup = element('div', null, keyTitle, this.#keyNote, this.#key, keyButtons);
    this.#keyParts = [keyGroup];
    this.#outputs = element(
      'div',
      null,
      element('label', 'sl-share__field', t('shareAssignment.link'), this.#link),
      this.#snippetField,
      element('div', 'sl-toolbar', copyLink, copyElement),
      keyGroup,
    );
    this.element = element(
      'div',
      'sl-share__group',
      element('h3', 'sl-share__title', t('shareAssignment.title')),
      element('p', 'sl-panel__note', t('shareAssignment.intro')),
      element('div', 'sl-toolbar', this.#add),
      this.#addNote,
      this.#items,
      element('label', 'sl-share__check', this.#perStudent, t('shareAssignment.perStudent')),
      element('label', 'sl-share__field', t('shareAssignment.sharedCurve'), this.#sharedCurve),
      element('p', 'sl-panel__note', t('shareAssignment.sharedCurveNote')),
      this.#refusal,
      this.#outputs,
    );
    this.element.dataset.testid = 'share-assignment';
    this.#show();
  }

  /** Hides the answer key (while an exercise is open: its answer could be read there), or shows it again. */
  withholdKey(withheld: boolean): void {
    if (withheld === this.#keyWithheld) return;
    this.#keyWithheld = withheld;
    for (const part of this.#keyParts) setProperty(part, 'hidden', withheld);
  }

  /** Adds the Exercise section's exercise, or says why it cannot. */
  #addExercise(): void {
    const { t } = this.#context;
    const setting = this.#host.exercise();
    if (typeof setting === 'string') {
      setText(this.#addNote, setting);
      return;
    }
    if (this.#draft.items.length >= MAX_ASSIGNMENT_ITEMS) {
      setText(this.#addNote, t('shareAssignment.full', { max: MAX_ASSIGNMENT_ITEMS }));
      return;
    }
    setText(this.#addNote, '');
    this.#change(addItem(this.#draft, setting));
  }

  #change(draft: AssignmentText): void {
    this.#draft = draft;
    this.#show();
  }

  /** The items with their questions and controls, the link, the snippet and the key. */
  #show(): void {
    const { t, addresses } = this.#context;
    const draft = this.#draft;
    const empty = draft.items.length === 0;
    // The draft as a link reads it: what the link refuses, the section says and hands out nothing.
    const read = empty ? null : readAssignmentText(formatAssignmentText(draft), 'assignment');
    const refused = read !== null && !read.ok ? read.reason : null;
    setText(this.#refusal, refused === null ? '' : t.say(refused));
    setProperty(this.#outputs, 'hidden', empty || refused !== null);
    if (empty) {
      this.#items.replaceChildren(element('li', 'sl-panel__note', t('shareAssignment.empty')));
      return;
    }
    this.#items.replaceChildren(...draft.items.map((item, i) => this.#itemRow(item, i)));
    if (refused !== null) return;
    this.#link.value = assignmentLink(new URL(addresses.page, document.baseURI), draft, { locked: false });
    const app = addresses.appDirectory;
    setProperty(this.#snippetField, 'hidden', app === null);
    this.#snippet.value = app === null ? '' : assignmentElementSnippet(new URL(app, document.baseURI), draft, { locked: false });
    setProperty(this.#keyNote, 'hidden', !draft.perStudent);
    this.#key.replaceChildren(
      ...this.#keyRows().map((row) => {
        const entry = element('li', null, withSubscripts(t('shareAssignment.keyItem', { index: row.index, answer: row.words })));
        entry.dataset.testid = 'share-assignment-key-item';
        return entry;
      }),
    );
  }

  /** Item `index`: its question as the student sees it, its weight, and Move up, Move down, Remove. */
  #itemRow(item: AssignmentText['items'][number], index: number): HTMLElement {
    const { t } = this.#context;
    const weight = element('input', null);
    weight.type = 'number';
    weight.min = '1';
    weight.max = String(MAX_WEIGHT);
    weight.step = '1';
    weight.value = String(item.weight);
    weight.dataset.testid = 'share-assignment-weight';
    weight.setAttribute('aria-label', t('shareAssignment.weight', { index: index + 1 }));
    weight.addEventListener('change', () => this.#change(setWeight(this.#draft, index, Number(weight.value))));
    const up = button(t('shareAssignment.up'), 'share-assignment-up', () => this.#change(moveItem(this.#draft, index, -1)));
    const down = button(t('shareAssignment.down'), 'share-assignment-down', () => this.#change(moveItem(this.#draft, index, 1)));
    const remove = button(t('shareAssignment.remove'), 'share-assignment-remove', () => this.#change(removeItem(this.#draft, index)));
    up.disabled = index === 0;
    down.disabled = index === this.#draft.items.length - 1;
    const prompt = element(
      'p',
      'sl-share__assignment-prompt',
      withSubscripts(t('shareAssignment.itemPreview', { index: index + 1, prompt: this.#prompt(item) })),
    );
    const row = element('li', 'sl-share__assignment-item', prompt, element('div', 'sl-toolbar', weight, up, down, remove));
    row.dataset.testid = 'share-assignment-item';
    row.dataset.exercise = formatExercise(item);
    return row;
  }

  /** The question of `setting` as the student will see it, or the core's sentence for a target the seed's curve lacks. */
  #prompt(item: ExerciseSetting): string {
    const setting = this.#draft.sharedCurve === null ? item : { ...item, sharedCurve: this.#draft.sharedCurve };
    const { t } = this.#context;
    const exercise = this.#drawn(setting);
    if (typeof exercise === 'string') return exercise;
    if (exercise.kind === 'which-curve' || exercise.kind === 'make-it-so') return curvePromptOf(t, exercise);
    if ('bspline' in exercise) return bsplinePromptOf(t, exercise);
    return promptOf(t, exercise.target, startExercise(setExercise(DEFAULT_STATE, setting), exercise));
  }

  /** The exercise the core draws for `setting`, or its refusal in words. */
  #drawn(setting: ExerciseSetting): AnyExercise | string {
    try {
      return this.#context.core.anyExercise(setting);
    } catch (cause) {
      if (!(cause instanceof SplineError) || cause.reason === null) throw cause;
      return this.#context.t.say(cause.reason);
    }
  }

  /** Each item's answer, in words and numbers. */
  #keyRows(): KeyRow[] {
    const { t, core } = this.#context;
    const { sharedCurve } = this.#draft;
    return this.#draft.items.map((setting, i) => {
      const exercise = this.#drawn(sharedCurve === null ? setting : { ...setting, sharedCurve });
      const row = { index: i + 1, setting };
      if (typeof exercise === 'string') return { ...row, words: exercise, numbers: [] };
      if (exercise.kind === 'which-curve') {
        const right = core.whichCurveAnswer(exercise.seed);
        const choices = right.map((index) => {
          const choice = exercise.choices[index];
          return choice === undefined ? '' : choiceWords(t, choice, exercise.question);
        });
        return { ...row, words: t('shareAssignment.pick', { choices: choices.join(t('exercise.answerSeparator')) }), numbers: right };
      }
      if (exercise.kind === 'make-it-so') {
        const solution = core.makeItSoAnswer(exercise.seed);
        const numbers = exercise.editable === 'tension' ? [solution.tension] : solution.points.flat();
        const text = exercise.editable === 'tension' ? `c = ${t.number(formatNumber(solution.tension))}` : numbersText(t, numbers);
        return { ...row, words: t('shareAssignment.goal', { solution: text }), numbers };
      }
      const numbers = 'bspline' in exercise ? core.bsplineExerciseAnswer(exercise) : core.exerciseAnswer(exercise);
      return { ...row, words: numbersText(t, numbers), numbers };
    });
  }

  /** Opens the key alone in a window of its own and prints it. */
  #print(): void {
    const { t } = this.#context;
    const opened = window.open('', '_blank');
    if (opened === null) return;
    const body = opened.document.body;
    const heading = opened.document.createElement('h1');
    heading.textContent = t('shareAssignment.keyTitle');
    const list = opened.document.createElement('ol');
    for (const row of this.#keyRows()) {
      const entry = opened.document.createElement('li');
      entry.textContent = `${this.#prompt(row.setting)} — ${row.words}`;
      list.append(entry);
    }
    const link = opened.document.createElement('p');
    link.textContent = this.#link.value;
    body.replaceChildren(heading, list, link);
    opened.document.title = t('shareAssignment.keyTitle');
    opened.print();
  }
}

/** Numbers as the key shows them: KEY_DIGITS significant digits, in the language's prose. */
function numbersText(t: ViewContext['t'], numbers: readonly number[]): string {
  return numbers.map((value) => t.number(formatNumber(value, KEY_DIGITS))).join(t('exercise.answerSeparator'));
}

/** One line per item: item, weight, attempts, kind, seed, target, answer (numbers separated by spaces), and the assignment's link. */
function keyCsv(rows: readonly KeyRow[], link: string): string {
  const field = (text: string): string => (/[",\n]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text);
  const lines = [
    ['item', 'weight', 'attempts', 'kind', 'seed', 'target', 'answer', 'assignment'],
    ...rows.map(({ index, setting, numbers }) => [
      String(index),
      String(setting.weight),
      String(setting.attemptsAllowed),
      setting.kind,
      String(setting.seed),
      setting.at === undefined || setting.at === null ? '' : String(setting.at),
      numbers.map(String).join(' '),
      link,
    ]),
  ];
  return lines.map((line) => `${line.map(field).join(',')}\n`).join('');
}

/** The key as a LaTeX document: one item per exercise with its weight and answer, and the link. */
function keyLatex(rows: readonly KeyRow[], link: string): string {
  const text = (value: string): string =>
    value.replace(/[\\#$%&_{}~^]/g, (character) => (character === '\\' ? '\\textbackslash{}' : `\\${character}`));
  const items = rows.map(
    ({ setting, numbers }) =>
      `\\item ${text(setting.kind)}, seed ${setting.seed}, weight ${setting.weight}: ${numbers.map((value) => `$${latexNumber(value)}$`).join(', ')}`,
  );
  return [
    '\\documentclass{article}',
    '\\usepackage[T1]{fontenc}',
    '\\begin{document}',
    '\\section*{Spline Lab assignment: answer key}',
    '\\begin{enumerate}',
    ...items,
    '\\end{enumerate}',
    `\\texttt{${text(link)}}`,
    '\\end{document}',
    '',
  ].join('\n');
}

function button(label: string, testId: string, action: () => void): HTMLButtonElement {
  const created = element('button', null, label);
  created.type = 'button';
  created.dataset.testid = testId;
  created.addEventListener('click', action);
  return created;
}
