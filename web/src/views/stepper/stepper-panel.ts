/**
 * The stepper: the derivation of the curve on screen, one sub-step at a time, following the four
 * stages of the course's pipeline (./steps.ts). The position lives in state.view.step (a selection, not
 * an edit: no undo step), so a link opens it; each sub-step that concerns a knot, a row of the
 * system or an interval selects it, which highlights it in the canvas and the panels.
 *
 * While the B-spline panel is open and its curve is made, the stepper walks that B-spline instead
 * on the same four stages (./stage-bspline.ts): de Boor's algorithm at the panel's u, one affine
 * combination per sub-step.
 *
 * Previous / next: the buttons, or ← and → while the stepper has focus. Formulas are typeset by
 * KaTeX, loaded the first time the panel is open (ui/math-renderer.ts).
 *
 * Typesetting is the stepper's cost. When only the numbers of the step on screen change (a point
 * is dragged, a slider moves), its values are shown at once and its prose and formulas are
 * typeset again in idle time (./idle-work.ts), dimmed until then; at rest they are the core's
 * numbers again.
 */

import { SplineError } from '../../core/error';
import { bsplineOpen, parameterAt } from '../../state/bspline';
import {
  currentPosition,
  goToStep,
  nextPosition,
  previousPosition,
  type StepPosition,
  setUbar,
  stepBack,
  stepCount,
  stepForward,
  ubarOf,
} from '../../state/derivation';
import { exerciseIsOpen } from '../../state/exercise';
import { type EditorState, PIPELINE_STEPS } from '../../state/state';
import { element, setChildren, setClass, setProperty, setText } from '../../ui/cells';
import { formatComputed } from '../../ui/format';
import { MathLoader } from '../../ui/math-renderer';
import { type PlotColor, type PlotSeries, SmallPlot } from '../../ui/small-plot';
import { blockTex, texNumber } from '../../ui/tex';
import { UbarSlider } from '../../ui/ubar-slider';
import { type Frame, renderUnlessWaiting, type View, type ViewContext, type ViewFactory } from '../../view/frame';
import { PanelShell } from '../../view/panel-shell';
import { type IdleTask, type IdleWork, runWhenIdle } from './idle-work';
import { HERMITE_BASIS } from './stage-draw';
import { type BSplineWalk, numbersOf, type Paragraph, type Step, type StepInput, valuePath } from './step-types';
import { BSPLINE_STAGE_TITLES, buildStep, STAGE_TITLES } from './steps';
import { TypesetPool } from './typeset-pool';

/** Samples of each basis function in the basis plot. */
const BASIS_SAMPLES = 64;
/** The basis functions' colours h00, h10, h01, h11 in the app's palette (app/layout.css). */
const BASIS_COLORS: readonly PlotColor[] = ['curve', 'tangent', 'compare', 'selection'];
/** Typesetting a step whose numbers changed waits at most this long for idle time (ms). */
const TYPESET_IDLE_TIMEOUT_MS = 300;
/** On the prose and formulas while they wait to be typeset with the current numbers. */
const PENDING_CLASS = 'is-pending';

/** A step's prose paragraphs and formula blocks (with their captions), typeset. */
interface ArticleParts {
  readonly prose: readonly HTMLElement[];
  readonly formulas: readonly HTMLElement[];
}

/**
 * Marks a button as having nothing to do with aria-disabled rather than `disabled`, which would
 * take it out of the focus order: *Next →* pressed at the last step keeps the focus in the
 * stepper, so ← and → go on working (a click then does nothing: there is no step to go to).
 */
function setUnavailable(button: HTMLButtonElement, unavailable: boolean): void {
  const value = String(unavailable);
  if (button.getAttribute('aria-disabled') !== value) button.setAttribute('aria-disabled', value);
}

export const createStepperPanel: ViewFactory = (root, context) => new StepperPanel(root, context);

class StepperPanel implements View {
  readonly #context: ViewContext;
  readonly #shell: PanelShell;
  readonly #tabs: HTMLButtonElement[];
  readonly #position: HTMLElement;
  readonly #previous: HTMLButtonElement;
  readonly #next: HTMLButtonElement;
  readonly #announcer: HTMLElement;
  readonly #title: HTMLElement;
  readonly #prose: HTMLElement;
  readonly #formulas: HTMLElement;
  readonly #values: HTMLElement;
  readonly #evaluation: HTMLElement;
  readonly #slider: UbarSlider;
  readonly #basisPlot: SmallPlot;
  readonly #basisLegend: HTMLElement;
  readonly #math = new MathLoader();
  #frame: Frame | null = null;
  readonly #article: HTMLElement;
  /** Says that the stepper walks the B-spline panel's curve. */
  readonly #walkNote: HTMLElement;
  /** What the article shows now, to skip rebuilding it when nothing in it changed. */
  #shownKey = '';
  /** The position and math state the article was last built for. */
  #shownPlace = '';
  /** The prose and formulas being typeset in idle time, if any. */
  #typesetting: IdleTask | null = null;
  /** What the basis legend shows now. */
  #legendKey = '';
  readonly #articleMath = new TypesetPool();
  readonly #valueMath = new TypesetPool();
  readonly #legendMath = new TypesetPool();
  #destroyed = false;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#context = context;
    this.#shell = new PanelShell(root, context, {
      name: 'stepper',
      title: context.t('stepper.title'),
      testId: 'stepper',
      render: (frame) => this.render(frame),
    });
    const section = this.#shell.section;
    const { t } = context;

    this.#tabs = STAGE_TITLES.map((title, k) => {
      const tab = element('button', 'sl-stepper__stage', `${k + 1} ${t(title)}`);
      tab.type = 'button';
      tab.dataset.stage = String(k + 1);
      tab.addEventListener('click', () => this.#go({ stage: k + 1, index: 0 }));
      return tab;
    });
    const stages = element('nav', 'sl-stepper__stages', ...this.#tabs);
    stages.setAttribute('aria-label', t('stepper.stagesLabel'));

    this.#previous = element('button', 'sl-stepper__previous', t('stepper.previous'));
    this.#previous.type = 'button';
    this.#previous.dataset.testid = 'stepper-previous';
    this.#previous.addEventListener('click', () => this.#move(-1));
    this.#next = element('button', 'sl-stepper__next', t('stepper.next'));
    this.#next.type = 'button';
    this.#next.dataset.testid = 'stepper-next';
    this.#next.addEventListener('click', () => this.#move(1));
    this.#position = element('span', 'sl-stepper__position');
    this.#position.dataset.testid = 'stepper-position';
    const navigation = element('div', 'sl-stepper__navigation', this.#previous, this.#position, this.#next);

    this.#announcer = element('p', 'sl-visually-hidden');
    this.#announcer.setAttribute('aria-live', 'polite');
    this.#title = element('h3', 'sl-stepper__title');
    // Hidden until the first step is shown (a panel renders once it is near the viewport): no empty heading.
    this.#title.hidden = true;
    this.#prose = element('div', 'sl-stepper__prose');
    this.#formulas = element('div', 'sl-stepper__formulas');
    this.#values = element('dl', 'sl-stepper__values');
    this.#values.dataset.testid = 'stepper-values';

    this.#slider = new UbarSlider(t('stepper.ubarLabel'), 'stepper-ubar', (ubar) => this.#setUbar(ubar));
    this.#basisPlot = new SmallPlot(t('stepper.basisPlotLabel'));
    this.#basisLegend = element('ul', 'sl-stepper__legend');
    this.#evaluation = element('div', 'sl-stepper__evaluation', this.#slider.element, this.#basisPlot.canvas, this.#basisLegend);
    this.#evaluation.hidden = true;

    const article = element('article', 'sl-stepper__step', this.#title, this.#prose, this.#evaluation, this.#formulas, this.#values);
    article.tabIndex = 0;
    article.setAttribute('aria-label', t('stepper.articleLabel'));
    this.#article = article;
    this.#walkNote = element('p', 'sl-panel__note', t('stepper.bspline.note'));
    this.#walkNote.dataset.testid = 'stepper-bspline-note';
    this.#walkNote.hidden = true;
    this.#shell.body.append(this.#walkNote, stages, navigation, this.#announcer, article);
    section.addEventListener('keydown', (event) => this.#onKey(event));
  }

  /** The steps of the C2 family show the system's rows and the Thomas records. */
  needsSystem(state: EditorState): boolean {
    return state.view.panels.includes('stepper');
  }

  render(frame: Frame): void {
    const previous = this.#frame;
    this.#frame = frame;
    const shown = this.#shell.update(frame);
    // The exercise's attempts just ran out, and it opened the stepper at the worked step (recordAnswer): bring it into view,
    // once the panels above it, no longer withheld, have rendered and been laid out (the next frame).
    if (previous !== null && closedOnWorkedStep(previous.state, frame.state)) {
      requestAnimationFrame(() => this.#shell.section.scrollIntoView({ block: 'start' }));
    }
    if (!shown) return;
    this.#loadMath();
    const input = this.#input(frame);
    const position = currentPosition(frame.state, input);
    const step = buildStep(position, input);
    this.#renderNavigation(position, input);
    this.#renderStep(position, step, input.bspline != null);
    this.#renderEvaluation(step);
  }

  destroy(): void {
    this.#destroyed = true;
    this.#typesetting?.cancel();
    this.#basisPlot.destroy();
    this.#shell.destroy();
  }

  /**
   * The numbers come from the solved state; ū from the current one. While the B-spline panel is
   * in use (open, its curve made), the stepper walks that B-spline instead, de Boor at its u.
   */
  #input(frame: Frame): StepInput {
    const solution = frame.solution;
    const walk = bsplineWalk(frame);
    return {
      t: this.#context.t,
      curve: frame.solvedCurve,
      solution,
      ubar: ubarOf(frame.state.view.step),
      evaluate: (interval, ubar) => solution.evaluate(interval, ubar),
      bspline: walk,
      deBoor: walk === null ? null : { degree: walk.curve.degree },
    };
  }

  /** One sub-step on or back, from the store's state (a key repeat may be ahead of the last frame). */
  #move(direction: 1 | -1): void {
    const frame = this.#frame;
    if (frame === null) return;
    const input = this.#input(frame);
    this.#context.store.update((state) => (direction > 0 ? stepForward(state, input) : stepBack(state, input)), { history: false });
  }

  /** Moves to `position` and selects what its step is about (no undo step). */
  #go(position: StepPosition): void {
    const frame = this.#frame;
    if (frame === null) return;
    const input = this.#input(frame);
    this.#context.store.update((state) => goToStep(state, position, input), { history: false });
  }

  #setUbar(ubar: number): void {
    this.#context.store.update((state) => setUbar(state, ubar), { history: false });
  }

  #onKey(event: KeyboardEvent): void {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    if (event.key !== 'ArrowLeft' && event.key !== 'ArrowRight') return;
    const target = event.target;
    // The ū slider and any text field use the arrow keys themselves.
    if (target instanceof HTMLInputElement || target instanceof HTMLSelectElement || target instanceof HTMLTextAreaElement) return;
    event.preventDefault();
    this.#move(event.key === 'ArrowRight' ? 1 : -1);
  }

  #loadMath(): void {
    this.#math.load(
      this.#shell.section,
      () => {
        this.#shownKey = '';
        this.#legendKey = '';
        this.#cancelTypesetting();
        this.#articleMath.clear();
        this.#valueMath.clear();
        this.#legendMath.clear();
        const latest = this.#frame;
        if (!this.#destroyed && latest !== null) renderUnlessWaiting(() => this.render(latest));
      },
      (reason) => {
        this.#shownKey = '';
        this.#cancelTypesetting();
        setText(this.#formulas, this.#context.t('stepper.mathFailed', { reason }));
      },
    );
  }

  #renderNavigation(position: StepPosition, input: StepInput): void {
    const walking = input.bspline != null;
    setProperty(this.#walkNote, 'hidden', !walking);
    const titles = walking ? BSPLINE_STAGE_TITLES : STAGE_TITLES;
    for (const [k, tab] of this.#tabs.entries()) {
      const title = titles[k];
      if (title !== undefined) setText(tab, `${k + 1} ${this.#context.t(title)}`);
      const current = k + 1 === position.stage;
      if (tab.classList.contains('is-current') === current) continue;
      tab.classList.toggle('is-current', current);
      if (current) tab.setAttribute('aria-current', 'step');
      else tab.removeAttribute('aria-current');
    }
    const count = stepCount(position.stage, input);
    setText(
      this.#position,
      this.#context.t('stepper.position', { stage: position.stage, stages: PIPELINE_STEPS, index: position.index + 1, count }),
    );
    setUnavailable(this.#previous, previousPosition(position, input) === null);
    setUnavailable(this.#next, nextPosition(position, input) === null);
  }

  /** `walking`: the step is the B-spline walk's (its stages have their own names). */
  #renderStep(position: StepPosition, step: Step, walking: boolean): void {
    const texts = step.blocks.map((block) => blockTex(block.formulas));
    const key = JSON.stringify([
      position,
      walking,
      this.#math.state,
      step.title,
      step.prose,
      step.blocks.map((block) => block.caption),
      texts,
      step.values,
    ]);
    if (key === this.#shownKey) return;
    this.#shownKey = key;
    const place = JSON.stringify([position, this.#math.state, walking]);
    const onlyNumbersChanged = place === this.#shownPlace;
    this.#shownPlace = place;
    const section = this.#shell.section;
    section.dataset.stage = String(position.stage);
    section.dataset.index = String(position.index);
    const stageTitle = (walking ? BSPLINE_STAGE_TITLES : STAGE_TITLES)[position.stage - 1];
    const heading = this.#context.t('stepper.heading', {
      stage: position.stage,
      stageTitle: stageTitle === undefined ? '' : this.#context.t(stageTitle),
      title: step.title,
    });
    setText(this.#title, heading);
    this.#title.hidden = false;
    setText(this.#announcer, heading);
    this.#renderValues(step);
    this.#cancelTypesetting();
    const parts = this.#typesetArticle(step, texts);
    if (onlyNumbersChanged && this.#math.state === 'ready') {
      this.#showPending(true);
      this.#typesetting = runWhenIdle(this.#showWhenTypeset(parts), TYPESET_IDLE_TIMEOUT_MS, () => {
        this.#typesetting = null;
      });
      return;
    }
    let next = parts.next();
    while (next.done !== true) next = parts.next();
    this.#showArticle(next.value);
  }

  /**
   * The prose and formulas of `step` typeset, from the article's pool where the TeX is unchanged:
   * one piece (paragraph or formula block) per generator step.
   */
  *#typesetArticle(step: Step, texts: readonly string[]): IdleWork<ArticleParts> {
    const pool = this.#articleMath;
    const prose: HTMLElement[] = [];
    for (const paragraph of step.prose) {
      prose.push(this.#paragraph(paragraph, pool));
      yield;
    }
    const formulas: HTMLElement[] = [];
    if (this.#math.state !== 'failed') {
      for (const [k, block] of step.blocks.entries()) {
        if (block.caption !== undefined) formulas.push(this.#paragraph(block.caption, pool));
        const formula = this.#typeset(pool, 'div', 'sl-stepper__formula', texts[k] ?? '', true);
        // A formula wider than the column scrolls sideways: focusable, so that the arrow keys scroll it.
        formula.tabIndex = 0;
        formulas.push(formula);
        yield;
      }
    }
    return { prose, formulas };
  }

  /**
   * `parts` typeset, then shown, then styled and laid out, each a piece of idle work: the layout
   * is done while the browser is idle rather than when the next frame (or the next pointer
   * event's hit test) needs it.
   */
  *#showWhenTypeset(parts: IdleWork<ArticleParts>): IdleWork<void> {
    this.#showArticle(yield* parts);
    yield;
    void this.#article.offsetHeight;
  }

  #showArticle({ prose, formulas }: ArticleParts): void {
    setChildren(this.#prose, prose);
    if (this.#math.state !== 'failed') setChildren(this.#formulas, formulas);
    this.#articleMath.commit();
    this.#showPending(false);
  }

  /** Stops typesetting a step in idle time (what it took goes back to the pool). */
  #cancelTypesetting(): void {
    if (this.#typesetting === null) return;
    this.#typesetting.cancel();
    this.#typesetting = null;
    this.#articleMath.abandon();
  }

  /** Dims the prose and formulas (and tells assistive technology) while they wait for idle time. */
  #showPending(pending: boolean): void {
    if (this.#formulas.classList.contains(PENDING_CLASS) === pending) return;
    setClass(this.#prose, PENDING_CLASS, pending);
    setClass(this.#formulas, PENDING_CLASS, pending);
    if (pending) this.#article.setAttribute('aria-busy', 'true');
    else this.#article.removeAttribute('aria-busy');
  }

  /**
   * The step's values: the numbers as the core computed them, labels typeset. An entry with the
   * same key and label as one shown is kept, with its numbers updated.
   */
  #renderValues(step: Step): void {
    const pool = this.#valueMath;
    const entries = step.values.map((value) => {
      const key = valuePath(value);
      const entry = pool.take(`value|${key}|${value.label}`, () => {
        const term = element('dt', null, this.#typeset(pool, 'span', null, value.label, false));
        const created = element('div', 'sl-stepper__value', term, element('dd', null));
        created.dataset.key = key;
        return created;
      });
      const values = numbersOf(value);
      // Prose, in the language's numbers: "1,5" and "(1,5 ; 2)" in French (the formulas keep the point).
      const { t } = this.#context;
      const numbers = values.map((v, k) => t.number(formatComputed(v, value.scales?.[k] ?? 0)));
      const [x = '', y = ''] = numbers;
      const shown = numbers.length === 1 ? x : t('format.pair', { x, y });
      const description = entry.lastElementChild;
      if (description !== null) setText(description, shown);
      const exact = values.map(String).join(' ');
      if (entry.dataset.values !== exact) entry.dataset.values = exact;
      return entry;
    });
    setChildren(this.#values, entries);
    pool.commit();
  }

  /** A paragraph of prose with its math typeset (the last rebuild's element when it is the same). */
  #paragraph(paragraph: Paragraph, pool: TypesetPool): HTMLElement {
    return pool.take(`p|${JSON.stringify(paragraph)}`, () =>
      element(
        'p',
        null,
        ...paragraph.map((part) => (typeof part === 'string' ? part : this.#typeset(pool, 'span', 'sl-stepper__math', part.tex, false))),
      ),
    );
  }

  /**
   * An element of `tag` showing `tex` typeset (from `pool` if the last rebuild had it), or a
   * placeholder until KaTeX is there (never raw TeX).
   */
  #typeset(pool: TypesetPool, tag: 'div' | 'span', className: string | null, tex: string, display: boolean): HTMLElement {
    return pool.take(`${tag}|${className ?? ''}|${display}|${tex}`, () => {
      const target = element(tag, className);
      this.#math.typeset(target, tex, display);
      return target;
    });
  }

  /**
   * Stage 4: the ū slider, the basis functions at ū and their plot. They depend on ū and the
   * interval's indices only, so they are redrawn when those change (reading the colours and the
   * plot's width forces a style and layout pass, which a drag must not pay every frame).
   */
  #renderEvaluation(step: Step): void {
    const evaluation = step.evaluation;
    setProperty(this.#evaluation, 'hidden', evaluation === null);
    if (evaluation === null) return;
    const ubar = evaluation.ubar;
    const legendKey = JSON.stringify([ubar, evaluation.interval, evaluation.next, this.#math.state]);
    if (this.#legendKey === legendKey) return;
    this.#legendKey = legendKey;
    this.#slider.show(ubar, this.#context.t);
    const color = (k: number): PlotColor => BASIS_COLORS[k] ?? 'curve';
    const series: PlotSeries[] = HERMITE_BASIS.map((basis, k) => {
      const points: number[] = [];
      for (let s = 0; s <= BASIS_SAMPLES; s += 1) points.push(s / BASIS_SAMPLES, basis.at(s / BASIS_SAMPLES));
      return { points, color: color(k) };
    });
    this.#basisPlot.draw({
      xRange: [0, 1],
      series,
      marks: [{ x: ubar, color: 'label', dashed: true }],
      dots: HERMITE_BASIS.map((basis, k) => ({ x: ubar, y: basis.at(ubar), color: color(k) })),
    });
    const palette = this.#basisPlot.palette;
    this.#basisLegend.replaceChildren(
      ...HERMITE_BASIS.map((basis, k) => {
        const swatch = element('span', 'sl-stepper__swatch');
        swatch.style.backgroundColor = palette[color(k)];
        const h = `h_{${basis.subscript}}`;
        const tex = `${h}(\\bar u) = ${basis.tex},\\quad ${h}(${texNumber(ubar)}) = ${texNumber(basis.at(ubar))}\\ \\text{${this.#context.t('stepper.weighs')}}\\ ${basis.weighs(evaluation.interval, evaluation.next)}`;
        return element('li', null, swatch, this.#typeset(this.#legendMath, 'span', null, tex, false));
      }),
    );
    this.#legendMath.commit();
  }
}

/**
 * The B-spline the stepper walks: the frame's, while the B-spline panel is open and its curve is
 * made (null otherwise, or where de Boor cannot run at u), de Boor's construction at the panel's u.
 */
function bsplineWalk(frame: Frame): BSplineWalk | null {
  const curve = frame.bspline?.curve ?? null;
  if (curve === null || !bsplineOpen(frame.state)) return null;
  const parameter = parameterAt(curve.domain, frame.state.view.bsplineAt);
  try {
    return { curve, parameter, construction: curve.deBoor(parameter), selected: frame.state.view.selectedPoint };
  } catch (cause) {
    if (cause instanceof SplineError) return null;
    throw cause;
  }
}

/** Whether the exercise of `before` closed in `after` without a right answer, with the stepper open (its worked step). */
function closedOnWorkedStep(before: EditorState, after: EditorState): boolean {
  const exercise = after.exercise;
  return (
    exercise !== null &&
    exerciseIsOpen(before.exercise) &&
    !exerciseIsOpen(exercise) &&
    exercise.progress?.correct !== true &&
    after.view.panels.includes('stepper')
  );
}
