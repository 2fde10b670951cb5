/**
 * The assignment a link or the element's `assignment` attribute asks (state.assignment): its items
 * in order, each with where it stands (not started, attempts left, right, out of attempts), the
 * student moving freely between them (Previous, Next, or an item of the list); the item shown is
 * the state's exercise, which the exercise view asks with its own fields and test ids. The
 * progress line (`assignment-progress`) carries data-done, data-correct and data-total. Once every
 * item is done, a summary says how each went, names the slip the last wrong answer showed (the
 * core grades it again: docs/SLIPS.md) and opens the worked step of each item not right.
 *
 * A per-student assignment first asks the student's name (their seeds are drawn from it); where
 * the view may keep preferences (ViewContext.persistent), the name is kept for the assignment, so
 * that a reload finds the same numbers.
 */
import { isBSplineKind, isCurveKind } from '../../core';
import { formatAssignmentText } from '../../core/exercise-text';
import { message, type Translator } from '../../messages';
import {
  type AssignmentState,
  assignmentResult,
  goToItem,
  type ItemStatus,
  isDone,
  itemSetting,
  itemStatuses,
  setStudent,
  showWorkedStep,
} from '../../state/assignment';
import { element, setProperty, setText, withSubscripts } from '../../ui/cells';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';

/** The prefix of the local-storage key of the name typed for a per-student assignment (the assignment's text follows). */
const STUDENT_KEY_PREFIX = 'spline-lab:assignment-student:';

export const createAssignmentView: ViewFactory = (root, context) => new AssignmentView(root, context);

class AssignmentView implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #section: HTMLElement;
  readonly #progress: HTMLElement;
  readonly #studentForm: HTMLFormElement;
  readonly #studentInput: HTMLInputElement;
  readonly #studentNote: HTMLElement;
  readonly #list: HTMLOListElement;
  readonly #previous: HTMLButtonElement;
  readonly #next: HTMLButtonElement;
  readonly #position: HTMLElement;
  readonly #navigation: HTMLElement;
  readonly #summary: HTMLElement;
  /** The assignment last shown (its items, progress and the item shown). */
  #shown: AssignmentState | null = null;
  #askedStoredName = '';

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    this.#context = context;
    const { t } = context;
    this.#progress = element('p', 'sl-assignment__progress');
    this.#progress.dataset.testid = 'assignment-progress';
    this.#progress.setAttribute('role', 'status');
    this.#studentInput = element('input', null);
    this.#studentInput.type = 'text';
    this.#studentInput.autocomplete = 'name';
    this.#studentInput.dataset.testid = 'assignment-student';
    const start = element('button', null, t('assignment.studentStart'));
    start.type = 'submit';
    start.dataset.testid = 'assignment-student-start';
    this.#studentForm = element(
      'form',
      'sl-assignment__student',
      element('p', 'sl-panel__note', t('assignment.studentPrompt')),
      element('label', 'sl-assignment__field', t('assignment.studentLabel'), this.#studentInput),
      element('div', 'sl-toolbar', start),
    );
    this.#studentForm.addEventListener('submit', (event) => {
      event.preventDefault();
      this.#name(this.#studentInput.value);
    });
    this.#studentNote = element('p', 'sl-panel__note');
    this.#list = element('ol', 'sl-assignment__items');
    this.#list.setAttribute('aria-label', t('assignment.listLabel'));
    this.#previous = this.#button(t('assignment.previous'), 'assignment-previous', -1);
    this.#next = this.#button(t('assignment.next'), 'assignment-next', 1);
    this.#position = element('span', 'sl-panel__note');
    this.#navigation = element('div', 'sl-toolbar', this.#previous, this.#position, this.#next);
    this.#summary = element('div', 'sl-assignment__summary');
    this.#summary.dataset.testid = 'assignment-summary';
    this.#section = element(
      'section',
      'sl-panel sl-assignment',
      element('h2', 'sl-assignment__title', t('assignment.heading')),
      this.#progress,
      this.#studentForm,
      this.#studentNote,
      this.#list,
      this.#navigation,
      this.#summary,
    );
    this.#section.dataset.testid = 'assignment';
    this.#section.hidden = true;
    root.replaceChildren(this.#section);
  }

  render(frame: Frame): void {
    const { assignment } = frame.state;
    setProperty(this.#section, 'hidden', assignment === null);
    if (assignment === null || assignment === this.#shown) return;
    this.#shown = assignment;
    const waiting = assignment.perStudent && assignment.student === null;
    if (waiting) this.#recallName(assignment);
    setProperty(this.#studentForm, 'hidden', !waiting);
    setProperty(this.#studentNote, 'hidden', assignment.student === null);
    setText(this.#studentNote, assignment.student === null ? '' : this.#context.t('assignment.studentIs', { student: assignment.student }));
    for (const part of [this.#list, this.#navigation]) setProperty(part, 'hidden', waiting);
    this.#showProgress(assignment);
    if (waiting) {
      setProperty(this.#summary, 'hidden', true);
      return;
    }
    this.#showItems(assignment);
    this.#showSummary(assignment);
  }

  destroy(): void {
    this.#root.replaceChildren();
  }

  /** A button that moves `step` items on. */
  #button(label: string, testId: string, step: number): HTMLButtonElement {
    const button = element('button', null, label);
    button.type = 'button';
    button.dataset.testid = testId;
    button.addEventListener('click', () =>
      this.#context.store.update((state) => goToItem(state, (state.assignment?.current ?? 0) + step), { history: false }),
    );
    return button;
  }

  /** The progress line: done, right, of how many, and the score. */
  #showProgress(assignment: AssignmentState): void {
    const result = assignmentResult(assignment);
    const { dataset } = this.#progress;
    dataset.done = String(result.done);
    dataset.correct = String(result.correct);
    dataset.total = String(result.total);
    dataset.score = String(result.score);
    setText(
      this.#progress,
      this.#context.t('assignment.progress', {
        done: result.done,
        total: result.total,
        correct: result.correct,
        score: percent(result.score),
      }),
    );
  }

  /** The items in order, the one shown marked, and Previous and Next. */
  #showItems(assignment: AssignmentState): void {
    const { t } = this.#context;
    const statuses = itemStatuses(assignment);
    const weighted = assignment.items.some((item) => item.weight !== 1);
    const entries = assignment.items.map((item, i) => {
      const status = statuses[i] ?? 'not-started';
      const params = {
        index: i + 1,
        kind: message(`exercise.kind.${item.kind}`),
        weight: item.weight,
        status: statusWords(t, status, item.attemptsAllowed - (assignment.kept[i]?.attempts ?? 0)),
      };
      const button = element('button', 'sl-assignment__item', t(weighted ? 'assignment.itemWeighted' : 'assignment.item', params));
      button.type = 'button';
      button.dataset.testid = 'assignment-item';
      button.dataset.status = status;
      if (i === assignment.current) button.setAttribute('aria-current', 'step');
      button.addEventListener('click', () => this.#context.store.update((state) => goToItem(state, i), { history: false }));
      return element('li', null, button);
    });
    this.#list.replaceChildren(...entries);
    setText(this.#position, t('assignment.shown', { index: assignment.current + 1, total: assignment.items.length }));
    setProperty(this.#previous, 'disabled', assignment.current === 0);
    setProperty(this.#next, 'disabled', assignment.current >= assignment.items.length - 1);
  }

  /** Once every item is done: how each went, the slip its last wrong answer showed, and its worked step. */
  #showSummary(assignment: AssignmentState): void {
    const { t, core } = this.#context;
    const statuses = itemStatuses(assignment);
    const finished = statuses.every(isDone);
    setProperty(this.#summary, 'hidden', !finished);
    if (!finished) {
      this.#summary.replaceChildren();
      return;
    }
    const result = assignmentResult(assignment);
    const rows = assignment.items.map((item, i) => {
      const kept = assignment.kept[i] ?? null;
      const setting = itemSetting(assignment, i);
      const right = kept?.correct === true;
      const outcome = right
        ? message('assignment.summaryRight', { attempts: kept?.attempts ?? 0, allowed: item.attemptsAllowed })
        : message('assignment.summaryOut', { allowed: item.attemptsAllowed });
      const parts: (HTMLElement | string)[] = [
        t('assignment.summaryItem', { index: i + 1, kind: message(`exercise.kind.${item.kind}`), outcome }),
      ];
      const row = element('li', null);
      row.dataset.status = statuses[i] ?? 'not-started';
      const answer = kept?.answers.at(-1);
      if (!right && setting !== null && !isCurveKind(setting.kind) && answer !== undefined) {
        const { kind, seed } = setting;
        const spec = { kind, seed, at: setting.at ?? null, sharedCurve: setting.sharedCurve ?? null };
        const slip = isBSplineKind(kind)
          ? core.gradeBSplineExercise({ kind, seed }, answer).slip
          : core.gradeExercise({ ...spec, kind }, answer).slip;
        if (slip !== null) {
          const said = element('span', 'sl-assignment__slip', withSubscripts(` ${t('assignment.summarySlip', { slip: slip.reason })}`));
          row.dataset.slip = slip.code;
          parts.push(said);
        }
        const exercise = isBSplineKind(kind) ? core.bsplineExercise({ kind, seed }) : core.exercise({ ...spec, kind });
        const [pointCount, degree] =
          'bspline' in exercise ? [exercise.bspline.control.length, exercise.bspline.degree] : [exercise.curve.points.length, undefined];
        const button = element('button', null, t('assignment.workedStep'));
        button.type = 'button';
        button.dataset.testid = 'assignment-worked-step';
        button.addEventListener('click', () =>
          this.#context.store.update((state) => showWorkedStep(state, i, exercise.target, pointCount, degree), {
            history: false,
          }),
        );
        parts.push(' ', button);
      }
      row.append(...parts);
      return row;
    });
    this.#summary.replaceChildren(
      element('h3', 'sl-assignment__summary-title', t('assignment.summaryTitle')),
      element('p', null, t('assignment.finished', { correct: result.correct, total: result.total, score: percent(result.score) })),
      element('ul', 'sl-assignment__summary-items', ...rows),
    );
  }

  /** Starts the per-student assignment for `name`, and keeps the name for it where the view may. */
  #name(name: string): void {
    const assignment = this.#context.store.state.assignment;
    if (assignment === null || name.trim() === '') return;
    if (this.#context.persistent) {
      try {
        globalThis.localStorage?.setItem(STUDENT_KEY_PREFIX + formatAssignmentText(assignment), name.trim());
      } catch {
        // Storage refused: the student types the name again next time.
      }
    }
    this.#context.store.update((state) => setStudent(state, name), { history: false });
  }

  /** The name kept for `assignment`, given once (a reload of a per-student assignment). */
  #recallName(assignment: AssignmentState): void {
    const text = formatAssignmentText(assignment);
    if (!this.#context.persistent || this.#askedStoredName === text) return;
    this.#askedStoredName = text;
    let name: string | null = null;
    try {
      name = globalThis.localStorage?.getItem(STUDENT_KEY_PREFIX + text) ?? null;
    } catch {
      name = null;
    }
    if (name !== null && name.trim() !== '') {
      const kept = name;
      // After this frame: a render must not update the store it renders.
      queueMicrotask(() => this.#context.store.update((state) => setStudent(state, kept), { history: false }));
    }
  }
}

/** The score as a whole percentage, e.g. 0.6667 as 67. */
function percent(score: number): number {
  return Math.round(score * 100);
}

/** Where an item stands, in words; `left` attempts are left of an open one. */
function statusWords(t: Translator, status: ItemStatus, left: number): string {
  if (status === 'open') return t(left === 1 ? 'assignment.status.open.one' : 'assignment.status.open.other', { left });
  return t(`assignment.status.${status}`);
}
