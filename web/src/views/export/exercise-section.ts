/**
 * The Share panel's Exercise section: the instructor picks the kind, the seed (a variant per
 * student), how many attempts, and whether the method controls are locked; the section shows what
 * the student will be asked (never the answer) and copies the exercise's link and its
 * `<spline-lab exercise="…">` snippet. The target (interval, knot or row) comes with the seed,
 * as the core draws it, unless the instructor names one (kinds 1 to 4), which the core checks
 * against the seed's curve; the preview names it, or says why the core refuses it. Below the
 * preview, the usual wrong answers the exercise names (docs/SLIPS.md): each slip's value and
 * sentence for kinds 1 to 4, the confusion each wrong pick shows for "which one made this curve".
 */
import { ALL_EXERCISE_KINDS, type AnyExercise, type AnyExerciseKind, isBSplineKind, isCurveKind, MAX_SEED, SplineError } from '../../core';
import type { MessageKey } from '../../messages';
import { setExercise, startExercise } from '../../state/exercise';
import { DEFAULT_ATTEMPTS, type ExerciseSetting, MAX_ATTEMPTS } from '../../state/exercise-setting';
import { DEFAULT_STATE } from '../../state/state';
import { element, setProperty, setText, withSubscripts } from '../../ui/cells';
import { bsplinePromptOf, choiceWords, curvePromptOf, promptOf } from '../../ui/exercise-prompt';
import { formatNumber } from '../../ui/format';
import { exerciseElementSnippet, exerciseLink } from '../../ui/share-links';
import type { ViewContext } from '../../view/frame';

/** The seed the form starts with. */
const FIRST_SEED = 1;
/** A slip's value is listed to this many significant digits, as the givens are shown. */
const SLIP_DIGITS = 6;

export class ExerciseSection {
  readonly element: HTMLElement;
  readonly #context: ViewContext;
  readonly #kind: HTMLSelectElement;
  readonly #seed: HTMLInputElement;
  readonly #attempts: HTMLInputElement;
  readonly #target: HTMLInputElement;
  readonly #locked: HTMLInputElement;
  readonly #preview: HTMLElement;
  readonly #slips: HTMLElement;
  readonly #link: HTMLInputElement;
  readonly #snippet: HTMLTextAreaElement;
  readonly #snippetField: HTMLElement;
  readonly #copyElement: HTMLButtonElement;

  /** `copy(what, text)`: the Share panel's copy, with its status line and fallback. */
  constructor(context: ViewContext, copy: (what: string, text: string) => void) {
    this.#context = context;
    const { t } = context;
    this.#kind = element('select', null);
    this.#kind.dataset.testid = 'share-exercise-kind';
    for (const kind of ALL_EXERCISE_KINDS) {
      const option = element('option', null, t(`exercise.kind.${kind}`));
      option.value = kind;
      this.#kind.append(option);
    }
    this.#seed = numberField('share-exercise-seed', 0, MAX_SEED, FIRST_SEED);
    this.#attempts = numberField('share-exercise-attempts', 1, MAX_ATTEMPTS, DEFAULT_ATTEMPTS);
    this.#target = numberField('share-exercise-target', 0, MAX_SEED, null);
    this.#locked = element('input', null);
    this.#locked.type = 'checkbox';
    this.#locked.dataset.testid = 'share-exercise-locked';
    this.#preview = element('p', 'sl-panel__note');
    this.#preview.dataset.testid = 'share-exercise-preview';
    this.#preview.setAttribute('role', 'status');
    this.#slips = element('ul', 'sl-share__slips');
    this.#slips.dataset.testid = 'share-exercise-slips';
    this.#slips.setAttribute('aria-label', t('shareExercise.slipsTitle'));
    this.#link = element('input', 'sl-share__output');
    this.#link.readOnly = true;
    this.#link.dataset.testid = 'share-exercise-link';
    this.#snippet = element('textarea', 'sl-share__output');
    this.#snippet.readOnly = true;
    this.#snippet.rows = 3;
    this.#snippet.dataset.testid = 'share-exercise-element';
    for (const output of [this.#link, this.#snippet]) output.addEventListener('focus', () => output.select());
    const copyLink = button(t('shareExercise.copyLink'), 'share-exercise-copy-link', () => copy(t('share.copied.link'), this.#link.value));
    this.#copyElement = button(t('shareExercise.copyElement'), 'share-exercise-copy-element', () =>
      copy(t('share.copied.element'), this.#snippet.value),
    );
    this.#snippetField = element('label', 'sl-share__field', t('shareExercise.element'), this.#snippet);
    this.element = element(
      'div',
      'sl-share__group',
      element('h3', 'sl-share__title', t('shareExercise.title')),
      element('p', 'sl-panel__note', t('shareExercise.intro')),
      element('label', 'sl-share__field', t('shareExercise.kind'), this.#kind),
      element('label', 'sl-share__field', t('shareExercise.seed'), this.#seed),
      element('p', 'sl-panel__note', t('shareExercise.seedNote')),
      element('label', 'sl-share__field', t('shareExercise.attempts'), this.#attempts),
      element('label', 'sl-share__field', t('shareExercise.target'), this.#target),
      element('p', 'sl-panel__note', t('shareExercise.targetNote')),
      element('label', 'sl-share__check', this.#locked, ` ${t('shareExercise.locked')}`),
      this.#preview,
      this.#slips,
      element('label', 'sl-share__field', t('shareExercise.link'), this.#link),
      this.#snippetField,
      element('div', 'sl-toolbar', copyLink, this.#copyElement),
    );
    this.element.dataset.testid = 'share-exercise';
    for (const control of [this.#kind, this.#seed, this.#attempts, this.#target, this.#locked])
      control.addEventListener('input', () => this.update());
    this.update();
  }

  /** The preview, the link and the snippet for the form's values (or the sentence that says which value is wrong). */
  update(): void {
    setProperty(this.#target, 'disabled', !takesTarget(this.#kind.value as AnyExerciseKind));
    const setting = this.#setting();
    const valid = typeof setting !== 'string';
    if (!valid) {
      this.#refuse(setting);
      return;
    }
    setProperty(this.#snippet, 'disabled', false);
    setProperty(this.#copyElement, 'disabled', false);
    let exercise: ReturnType<ViewContext['core']['anyExercise']>;
    try {
      exercise = this.#context.core.anyExercise(setting);
    } catch (cause) {
      if (!(cause instanceof SplineError) || cause.reason === null) throw cause;
      this.#refuse(this.#context.t.say(cause.reason));
      return;
    }
    setProperty(this.#link, 'disabled', false);
    const state = startExercise(setExercise(DEFAULT_STATE, setting), exercise);
    const { t } = this.#context;
    const prompt =
      exercise.kind === 'which-curve' || exercise.kind === 'make-it-so'
        ? curvePromptOf(t, exercise)
        : 'bspline' in exercise
          ? bsplinePromptOf(t, exercise)
          : promptOf(t, exercise.target, state);
    this.#preview.replaceChildren(withSubscripts(t('shareExercise.preview', { prompt })));
    this.#showSlips(exercise);
    const { addresses } = this.#context;
    const options = { locked: this.#locked.checked };
    this.#link.value = exerciseLink(new URL(addresses.page, document.baseURI), setting, options);
    const app = addresses.appDirectory;
    setProperty(this.#snippetField, 'hidden', app === null);
    setProperty(this.#copyElement, 'hidden', app === null);
    this.#snippet.value = app === null ? '' : exerciseElementSnippet(new URL(app, document.baseURI), setting, options);
  }

  /** The usual wrong answers of `exercise`, each with its code, as the instructor's list (docs/SLIPS.md). */
  #showSlips(exercise: AnyExercise): void {
    const { t, core } = this.#context;
    const item = (text: string, code: string | null): HTMLElement => {
      const entry = element('li', null, withSubscripts(text));
      if (code !== null) entry.dataset.slip = code;
      return entry;
    };
    const heading = element('li', 'sl-share__slips-title', t('shareExercise.slipsTitle'));
    let items: HTMLElement[];
    if (exercise.kind === 'make-it-so') items = [item(t('shareExercise.noSlips'), null)];
    else if (exercise.kind === 'which-curve') {
      const right = core.whichCurveAnswer(exercise.seed);
      items = exercise.choices.flatMap((choice, index) => {
        if (right.includes(index)) return [];
        const { slip } = core.gradeWhichCurve(exercise.seed, index);
        const sentence = slip === null ? t('exercise.notThisCurve') : t.say(slip.reason);
        const words = choiceWords(t, choice, exercise.question);
        return [item(t('shareExercise.curveSlip', { choice: words, sentence, code: slip?.code ?? '—' }), slip?.code ?? null)];
      });
    } else {
      const slips = 'bspline' in exercise ? core.bsplineExerciseSlips(exercise) : core.exerciseSlips(exercise);
      items = slips.map(({ code, values }) => {
        const numbers = values.map((value) => t.number(formatNumber(value, SLIP_DIGITS))).join(t('exercise.answerSeparator'));
        const sentence = t(`exercise.slip.${code}` as MessageKey);
        return item(t('shareExercise.slip', { values: numbers, sentence, code }), code);
      });
    }
    this.#slips.replaceChildren(heading, ...items);
    setProperty(this.#slips, 'hidden', false);
  }

  /** No link or snippet, and `why` in the preview. */
  #refuse(why: string): void {
    setProperty(this.#slips, 'hidden', true);
    for (const output of [this.#link, this.#snippet, this.#copyElement]) setProperty(output, 'disabled', true);
    setText(this.#preview, why);
    this.#link.value = '';
    this.#snippet.value = '';
  }

  /** The form's exercise, or why it has none (what "Make an assignment" adds). */
  setting(): ExerciseSetting | string {
    return this.#setting();
  }

  /** The form's exercise, or why it has none. */
  #setting(): ExerciseSetting | string {
    const seed = wholeNumber(this.#seed.value, 0, MAX_SEED);
    if (seed === null) return this.#context.t('exercise.badSeed', { max: String(MAX_SEED) });
    const attemptsAllowed = wholeNumber(this.#attempts.value, 1, MAX_ATTEMPTS);
    if (attemptsAllowed === null) return this.#context.t('shareExercise.badAttempts', { max: MAX_ATTEMPTS });
    const kind = this.#kind.value as AnyExerciseKind;
    if (!takesTarget(kind) || this.#target.value.trim() === '') return { kind, seed, attemptsAllowed };
    const at = wholeNumber(this.#target.value, 0, MAX_SEED);
    if (at === null) return this.#context.t('exercise.badTarget', { max: String(MAX_SEED) });
    return { kind, seed, attemptsAllowed, at };
  }
}

/** `text` as a whole number from `min` to `max`, or null. */
function wholeNumber(text: string, min: number, max: number): number | null {
  const trimmed = text.trim();
  if (!/^\d{1,10}$/.test(trimmed)) return null;
  const value = Number(trimmed);
  return value >= min && value <= max ? value : null;
}

/** A whole-number field from `min` to `max`, starting at `value` (empty for null). */
function numberField(testId: string, min: number, max: number, value: number | null): HTMLInputElement {
  const input = element('input', null);
  input.type = 'number';
  input.min = String(min);
  input.max = String(max);
  input.step = '1';
  input.value = value === null ? '' : String(value);
  input.dataset.testid = testId;
  return input;
}

function button(label: string, testId: string, action: () => void): HTMLButtonElement {
  const created = element('button', null, label);
  created.type = 'button';
  created.dataset.testid = testId;
  created.addEventListener('click', action);
  return created;
}

/** Whether an exercise of `kind` takes the instructor's target (the kinds that ask for a value of a Hermite curve). */
function takesTarget(kind: AnyExerciseKind): boolean {
  return !isCurveKind(kind) && !isBSplineKind(kind);
}
