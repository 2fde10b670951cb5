/**
 * The exercise a link or the element's `exercise` attribute asks (state.exercise): the question,
 * the numbers the student is given (the points, and the knots, slopes or system values the core
 * names: never the answer), one field per number of the answer, Check (or Enter in a field), and
 * the core's sentence, with its hint on request. Each graded attempt is a state change
 * (state/exercise.ts's recordAnswer) and is reported to the app (ViewContext.reportResult, with the
 * shape of ExerciseResult), which keeps the progress and sends the `spline-lab:result` event.
 * An answer the core cannot read (empty, "1,5" in a row, 1e400) shows its sentence and is no attempt.
 * The feedback element carries the slip the answer shows as `data-slip` (its code, docs/SLIPS.md).
 *
 * Kind 5 ("which one made this curve") offers its choices as radio buttons (`exercise-choice`):
 * the curve's settings are hidden, and when it closes the view names the setting that made the
 * curve and those that make the same one. Kind 6 ("make it so") has no field: the student changes
 * the curve (the points or the tension) and Check grades the current curve.
 */
import {
  type AnyExercise,
  type Axis,
  answerLabels,
  type BSplineExercise,
  type BSplineGiven,
  type Exercise,
  type ExerciseSpec,
  GIVEN_SYMBOLS,
  type GivenQuantity,
  isCurveKind,
  type MakeItSoExercise,
  ROW_ENTRY_LABELS,
  readAnswer,
  type WhichCurveExercise,
} from '../../core';
import { message, type Translator } from '../../messages';
import { exerciseIsOpen, exerciseResult, recordAnswer, recordPick, showHint } from '../../state/exercise';
import type { ExerciseState } from '../../state/exercise-setting';
import type { EditorState } from '../../state/state';
import { formatExercise } from '../../state/url';
import { element, setProperty, setText, uniqueId, withSubscripts } from '../../ui/cells';
import { bsplineCurveWords, bsplinePromptOf, choiceWords, curvePromptOf, promptOf } from '../../ui/exercise-prompt';
import { formatNumber } from '../../ui/format';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';

/** Given numbers are shown to this many significant digits (the core's rule: at least 6). */
const GIVEN_DIGITS = 6;

export const createExerciseView: ViewFactory = (root, context) => new ExerciseView(root, context);

class ExerciseView implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #section: HTMLElement;
  readonly #title: HTMLElement;
  readonly #prompt: HTMLElement;
  readonly #fixedNote: HTMLElement;
  readonly #givens: HTMLElement;
  readonly #fields: HTMLElement;
  readonly #check: HTMLButtonElement;
  readonly #hintButton: HTMLButtonElement;
  readonly #feedback: HTMLElement;
  readonly #hint: HTMLElement;
  readonly #attempts: HTMLElement;
  readonly #closing: HTMLElement;
  #inputs: HTMLInputElement[] = [];
  /** The exercise drawn for the spec last shown, and that spec's key. */
  #exercise: AnyExercise | null = null;
  /** The text each sentence in the course's notation shows (so that it is rebuilt only when it changes). */
  readonly #notations = new Map<HTMLElement, string>();
  #specKey = '';

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    this.#context = context;
    const { t } = context;
    this.#title = element('h2', 'sl-exercise__title');
    this.#prompt = element('p', 'sl-exercise__prompt');
    this.#prompt.dataset.testid = 'exercise-prompt';
    this.#prompt.id = uniqueId('sl-exercise-prompt');
    this.#fixedNote = element('p', 'sl-panel__note', t('exercise.fixedCurve'));
    this.#givens = element('div', 'sl-exercise__givens');
    this.#fields = element('div', 'sl-exercise__fields');
    this.#check = element('button', null, t('exercise.check'));
    this.#check.type = 'submit';
    this.#check.dataset.testid = 'exercise-check';
    this.#hintButton = element('button', null, t('exercise.showHint'));
    this.#hintButton.type = 'button';
    this.#hintButton.dataset.testid = 'exercise-hint-button';
    this.#hintButton.addEventListener('click', () => this.#context.store.update(showHint, { history: false }));
    const form = element(
      'form',
      'sl-exercise__form',
      this.#fields,
      element('div', 'sl-toolbar', this.#check, this.#hintButton, element('span', 'sl-panel__note', t('exercise.keyboardNote'))),
    );
    form.setAttribute('aria-describedby', this.#prompt.id);
    form.addEventListener('submit', (event) => {
      event.preventDefault();
      this.#grade();
    });
    this.#feedback = element('p', 'sl-exercise__feedback');
    this.#feedback.dataset.testid = 'exercise-feedback';
    this.#feedback.setAttribute('role', 'status');
    this.#hint = element('p', 'sl-exercise__hint');
    this.#hint.dataset.testid = 'exercise-hint';
    this.#attempts = element('p', 'sl-panel__note');
    this.#attempts.dataset.testid = 'exercise-attempts';
    this.#closing = element('p', 'sl-exercise__closing');
    this.#section = element(
      'section',
      'sl-panel sl-exercise',
      this.#title,
      this.#prompt,
      this.#fixedNote,
      this.#givens,
      form,
      this.#feedback,
      this.#hint,
      this.#attempts,
      this.#closing,
    );
    this.#section.dataset.testid = 'exercise';
    this.#title.id = uniqueId('sl-exercise-title');
    this.#section.setAttribute('aria-labelledby', this.#title.id);
    this.#section.hidden = true;
    root.replaceChildren(this.#section);
  }

  render(frame: Frame): void {
    const { exercise } = frame.state;
    // An exercise not started yet (its module still on its way, or missing) shows no empty question.
    setProperty(this.#section, 'hidden', exercise === null || exercise.progress === null);
    if (exercise === null || exercise.progress === null) return;
    // The exercise's own key (an assignment's items may share a kind and seed, with other targets).
    const key = formatExercise(exercise);
    if (key !== this.#specKey) {
      this.#specKey = key;
      const drawn = this.#context.core.anyExercise(exercise);
      this.#exercise = drawn;
      this.#showQuestion(drawn, frame.state);
    }
    this.#showProgress(exercise, frame.state);
  }

  destroy(): void {
    this.#root.replaceChildren();
  }

  /** The title, the question, the givens and fresh answer fields of `exercise`. */
  #showQuestion(exercise: AnyExercise, state: EditorState): void {
    const { t } = this.#context;
    setText(this.#title, t('exercise.heading', { kind: message(`exercise.kind.${exercise.kind}`) }));
    setText(this.#check, t(exercise.kind === 'make-it-so' ? 'exercise.checkCurve' : 'exercise.check'));
    if (exercise.kind === 'which-curve' || exercise.kind === 'make-it-so') {
      this.#prompt.replaceChildren(withSubscripts(curvePromptOf(t, exercise)));
      this.#givens.replaceChildren(pointsTable(t, state));
      this.#inputs = exercise.kind === 'which-curve' ? this.#choiceInputs(exercise) : [];
      if (exercise.kind === 'make-it-so') this.#fields.replaceChildren();
      return;
    }
    if ('bspline' in exercise) {
      this.#prompt.replaceChildren(withSubscripts(bsplinePromptOf(t, exercise)));
      this.#givens.replaceChildren(pointsTable(t, state), bsplineGivenList(t, exercise));
      this.#answerFields(
        answerLabels(exercise.target).map((label) => t.say(label)),
        exercise.answerCount,
      );
      return;
    }
    this.#prompt.replaceChildren(withSubscripts(promptOf(t, exercise.target, state)));
    this.#givens.replaceChildren(pointsTable(t, state), givenList(t, exercise));
    const row = exercise.target.type === 'system-row' ? exercise.target.row : null;
    const labels = row === null ? [] : ROW_ENTRY_LABELS.map((entry) => t(entry, { row: String(row) }));
    this.#answerFields(labels, exercise.answerCount);
  }

  /** `count` answer fields, each with its label (or "your answer"). */
  #answerFields(labels: readonly string[], count: number): void {
    const { t } = this.#context;
    this.#inputs = Array.from({ length: count }, () => {
      const input = element('input', 'sl-exercise__answer');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.dataset.testid = 'exercise-answer';
      return input;
    });
    this.#fields.replaceChildren(
      ...this.#inputs.map((input, i) => {
        const label = labels[i] ?? t('exercise.yourAnswer');
        return element('label', 'sl-exercise__field', element('span', null, withSubscripts(label)), input);
      }),
    );
  }

  /** One radio button per choice of `exercise`, in a fieldset (arrow keys move between them, Enter checks). */
  #choiceInputs(exercise: WhichCurveExercise): HTMLInputElement[] {
    const { t } = this.#context;
    const name = uniqueId('sl-exercise-choice');
    const radios = exercise.choices.map((_, i) => {
      const radio = element('input', null);
      radio.type = 'radio';
      radio.name = name;
      radio.value = String(i);
      radio.dataset.testid = 'exercise-choice';
      return radio;
    });
    const labels = radios.map((radio, i) => {
      const choice = exercise.choices[i];
      const words = choice === undefined ? '' : choiceWords(t, choice, exercise.question);
      return element('label', 'sl-exercise__choice', radio, element('span', null, withSubscripts(words)));
    });
    this.#fields.replaceChildren(
      element('fieldset', 'sl-exercise__choices', element('legend', null, t('exercise.choicesLegend')), ...labels),
    );
    return radios;
  }

  /** The feedback, hint, attempts and whether the fields still take answers. */
  #showProgress(exercise: ExerciseState, state: EditorState): void {
    const progress = exercise.progress;
    if (progress === null) return;
    const { t } = this.#context;
    const open = exerciseIsOpen(exercise);
    const grade = progress.grade;
    this.#setNotation(this.#feedback, grade === null ? '' : t.say(grade.reason));
    if (grade === null || !grade.attempted) delete this.#feedback.dataset.correct;
    else this.#feedback.dataset.correct = String(grade.correct);
    // The slip's code (docs/SLIPS.md), as the result event's diagnosis carries it.
    if (grade?.slip == null) delete this.#feedback.dataset.slip;
    else this.#feedback.dataset.slip = grade.slip.code;
    const hint = grade?.hintReason ?? null;
    setProperty(this.#hintButton, 'hidden', !open || hint === null || progress.hintShown);
    this.#setNotation(this.#hint, progress.hintShown && hint !== null ? t('exercise.hint', { hint }) : '');
    setText(
      this.#attempts,
      open || progress.correct
        ? attemptsWords(t, progress.attempts, exercise.attemptsAllowed)
        : t(isCurveKind(exercise.kind) ? 'exercise.outOfAttemptsCurve' : 'exercise.outOfAttempts', { allowed: exercise.attemptsAllowed }),
    );
    setText(this.#closing, open ? '' : this.#closingWords(progress.answer, progress.correct, state));
    setText(this.#fixedNote, this.#fixedWords());
    setProperty(this.#fixedNote, 'hidden', !open);
    setProperty(this.#check, 'disabled', !open);
    for (const input of this.#inputs) setProperty(input, 'disabled', !open);
  }

  /** What the student may do while the exercise is open. */
  #fixedWords(): string {
    const { t } = this.#context;
    const exercise = this.#exercise;
    if (exercise?.kind === 'which-curve') return t('exercise.fixedSettings');
    if (exercise?.kind === 'make-it-so')
      return t(exercise.editable === 'points' ? 'exercise.editable.points' : 'exercise.editable.tension');
    return t('exercise.fixedCurve');
  }

  /** What the view says once the exercise is closed: the answer given and, for the curve kinds, the right one. */
  #closingWords(answer: readonly number[] | null, correct: boolean, state: EditorState): string {
    const { t } = this.#context;
    const exercise = this.#exercise;
    const solved = correct ? t('exercise.solved') : '';
    if (exercise?.kind === 'which-curve')
      return [...whichCurveClosing(this.#context, exercise, answer, state), solved].filter((part) => part !== '').join(' ');
    // "Make it so" withheld no panel; its feedback already says the goal is met.
    if (exercise?.kind === 'make-it-so') return correct ? '' : makeItSoSolution(this.#context, exercise);
    const given =
      answer === null
        ? ''
        : t('exercise.answered', {
            numbers: answer.map((value) => t.number(formatNumber(value, GIVEN_DIGITS))).join(t('exercise.answerSeparator')),
          });
    return [given, solved].filter((part) => part !== '').join(' ');
  }

  /** Shows `text`, in the course's notation ("m_{i-1}" with a subscript), in `target`. */
  #setNotation(target: HTMLElement, text: string): void {
    if (this.#notations.get(target) === text) return;
    this.#notations.set(target, text);
    target.replaceChildren(withSubscripts(text));
  }

  /** Grades the answer (the fields' texts, the pick, or the current curve), records it and tells the course page. */
  #grade(): void {
    const state = this.#context.store.state;
    const exercise = this.#exercise;
    if (exercise === null || !exerciseIsOpen(state.exercise)) return;
    const { store, core } = this.#context;
    let grade: ReturnType<typeof core.gradeExercise>;
    if (exercise.kind === 'which-curve') {
      const checked = this.#inputs.findIndex((input) => input.checked);
      const choice = checked < 0 ? null : checked;
      grade = core.gradeWhichCurve(exercise.seed, choice);
      store.update((current) => recordPick(current, grade, choice, choice === null ? null : (exercise.choices[choice] ?? null)), {
        history: false,
      });
    } else if (exercise.kind === 'make-it-so') {
      grade = core.checkMakeItSo(exercise, { points: state.curve.points, tension: state.curve.tension });
      const answer = exercise.editable === 'tension' ? [state.curve.tension] : state.curve.points.flat();
      store.update((current) => recordAnswer(current, grade, answer, null), { history: false });
    } else if ('bspline' in exercise) {
      const texts = this.#inputs.map((input) => input.value);
      grade = core.gradeBSplineExercise(exercise, texts);
      const read = readAnswer(texts, exercise.answerCount);
      const numbers = typeof read === 'string' ? null : read.map((number) => number.value);
      store.update((current) => recordAnswer(current, grade, numbers, exercise.target), { history: false });
    } else {
      const spec: ExerciseSpec = {
        kind: exercise.kind,
        seed: exercise.seed,
        at: exercise.at ?? null,
        sharedCurve: exercise.sharedCurve ?? null,
      };
      const texts = this.#inputs.map((input) => input.value);
      grade = core.gradeExercise(spec, texts);
      const row = exercise.target.type === 'system-row' ? exercise.target.row : null;
      const read = readAnswer(texts, exercise.answerCount, row);
      const numbers = typeof read === 'string' ? null : read.map((number) => number.value);
      store.update((current) => recordAnswer(current, grade, numbers, exercise.target), { history: false });
    }
    const result = grade.attempted ? exerciseResult(store.state.exercise) : null;
    if (result !== null) this.#context.reportResult(result);
    if (!grade.attempted || !grade.correct) this.#returnFocus(grade.entries);
  }

  /** Focus back on the first wrong field, the pick (or the first choice), or Check for a curve. */
  #returnFocus(entries: readonly boolean[]): void {
    if (this.#exercise?.kind === 'make-it-so') return;
    const checked = this.#inputs.find((input) => input.checked);
    (checked ?? this.#inputs[firstWrong(entries)])?.focus();
  }
}

/** The pick, the setting that made the curve, and the choices that make the same curve. */
function whichCurveClosing(
  context: ViewContext,
  exercise: WhichCurveExercise,
  answer: readonly number[] | null,
  state: EditorState,
): string[] {
  const { t, core } = context;
  const words = (index: number): string => {
    const choice = exercise.choices[index];
    return choice === undefined ? '' : choiceWords(t, choice, exercise.question);
  };
  const right = core.whichCurveAnswer(exercise.seed);
  const picked = answer?.[0];
  const parts = [
    picked === undefined || right.includes(picked) ? '' : t('exercise.picked', { choice: words(picked) }),
    t('exercise.madeWith', { choice: words(right[0] ?? 0) }),
  ];
  if (right.length > 1) parts.push(t('exercise.sameCurve', { choices: right.map(words).join(t('exercise.answerSeparator')) }));
  if (state.view.overlays.compare !== null) parts.push(t('exercise.compareShown'));
  return parts;
}

/** A curve that meets the goal, once the attempts are used up. */
function makeItSoSolution(context: ViewContext, exercise: MakeItSoExercise): string {
  const { t, core } = context;
  const solution = core.makeItSoAnswer(exercise.seed);
  if (exercise.editable === 'tension') return t('exercise.solution.tension', { tension: formatNumber(solution.tension) });
  const moved = solution.points.findIndex(([x, y], i) => {
    const [startX, startY] = exercise.curve.points[i] ?? [x, y];
    return x !== startX || y !== startY;
  });
  const position = solution.points[moved];
  if (position === undefined) return '';
  const pair = message('format.pair', { x: formatNumber(position[0], 3), y: formatNumber(position[1], 3) });
  return t('exercise.solution.points', { point: `P${moved}`, position: pair });
}

/** The field to return to: the first wrong number (or the first field). */
function firstWrong(entries: readonly boolean[]): number {
  return Math.max(entries.indexOf(false), 0);
}

/** "3 attempts." before the first answer, then "Attempt 1 of 3.". */
function attemptsWords(t: Translator, used: number, allowed: number): string {
  if (used > 0) return t('exercise.attempt', { used, allowed });
  return t(allowed === 1 ? 'exercise.attemptsAllowed.one' : 'exercise.attemptsAllowed.other', { allowed });
}

/** The control points as a table (i, x, y). */
function pointsTable(t: Translator, state: EditorState): HTMLElement {
  const head = element('tr', null, element('th', null, 'i'), element('th', null, 'x'), element('th', null, 'y'));
  const rows = state.curve.points.map(([x, y], i) =>
    element(
      'tr',
      null,
      element('th', null, withSubscripts(`P_{${i}}`)),
      element('td', null, t.number(formatNumber(x, GIVEN_DIGITS))),
      element('td', null, t.number(formatNumber(y, GIVEN_DIGITS))),
    ),
  );
  const table = element(
    'table',
    'sl-exercise__points',
    element('caption', null, t('exercise.pointsCaption')),
    element('thead', null, head),
    element('tbody', null, ...rows),
  );
  return table;
}

/** The core's givens: knots, slopes or system values (none for a knot, which follows from the points). */
function givenList(t: Translator, exercise: Exercise): HTMLElement {
  const items = exercise.givens.map((given) =>
    element(
      'li',
      null,
      withSubscripts(`${givenSymbol(given.quantity, given.index, given.axis)} = `),
      t.number(formatNumber(given.value, GIVEN_DIGITS)),
    ),
  );
  const list = element('ul', 'sl-exercise__given-list', ...items);
  const heading = element('h3', 'sl-exercise__given-title', t('exercise.givenTitle'));
  const block = element('div', null, heading, list);
  block.hidden = items.length === 0;
  return block;
}

/** The knot vector (and the weights) and the core's givens of a B-spline exercise: knots, de Boor points, basis values. */
function bsplineGivenList(t: Translator, exercise: BSplineExercise): HTMLElement {
  const degree = exercise.bspline.degree;
  const items = exercise.givens.map((given) =>
    element('li', null, withSubscripts(`${bsplineGivenSymbol(given, degree)} = `), t.number(formatNumber(given.value, GIVEN_DIGITS))),
  );
  const words = bsplineCurveWords(t, exercise).map((sentence) => element('p', 'sl-exercise__bspline', t.number(sentence)));
  const list = element('ul', 'sl-exercise__given-list', ...items);
  const heading = element('h3', 'sl-exercise__given-title', t('exercise.givenTitle'));
  list.hidden = items.length === 0;
  return element('div', null, heading, ...words, list);
}

/** The symbol of a B-spline given, e.g. "u_{3}", "d_{2}^{0} (x)", "N_{1,2}(u)". */
function bsplineGivenSymbol(given: BSplineGiven, degree: number): string {
  const axis = given.axis === null ? '' : ` (${given.axis})`;
  switch (given.quantity) {
    case 'knot':
      return `u_{${given.index}}`;
    case 'de-boor-point':
      return `d_{${given.index}}^{${given.level ?? 0}}${axis}`;
    case 'basis':
      return `N_{${given.index},${degree}}(u)`;
    case 'weight':
      return `w_{${given.index}}`;
  }
}

/** The symbol of a given number, e.g. "m_{2} (x)", "c′_{1}". */
function givenSymbol(quantity: GivenQuantity, index: number, axis: Axis | null): string {
  return `${GIVEN_SYMBOLS[quantity]}_{${index}}${axis === null ? '' : ` (${axis})`}`;
}
