/**
 * The Forms panel: for the selected interval (the first while none is), the cubic's Hermite form
 * G_H = (P_i, P_{i+1}, m_i, m_{i+1}), its power form a0..a3 and its Bézier form B0..B3, with the
 * basis matrices between them, first in symbols and then with the student's numbers
 * (a = M_H(h_i) G_H, B = M_HB(h_i) G_H, a = M_B B); a slider for the ū of de Casteljau's
 * construction, which the canvas draws while the panel is open (views/overlays/de-casteljau.ts),
 * with its levels' numbers; and the uniform cubic B-spline's piece beside the interval with its
 * Bézier conversion (the 1/3, 2/3 rule).
 *
 * Everything comes from the core through the frame's solution (solution.forms, solution.deCasteljau,
 * core.bsplineSegmentBezier: readings of a solution, never a solve). KaTeX typesets the formulas
 * with MathML beside them, which screen readers read; each formula carries its exact numbers in
 * data-values.
 */

import { bsplineSegmentBeside, bsplineSegmentPoints, type FourPoints, MIN_BSPLINE_POINTS_OPEN, type Vec2 } from '../../core';
import { formsInterval, setFormsUbar } from '../../state/forms';
import { selectInterval } from '../../state/selection';
import { element, setProperty, setText, uniqueId, withSubscripts } from '../../ui/cells';
import { MathLoader } from '../../ui/math-renderer';
import { UbarSlider } from '../../ui/ubar-slider';
import { type Frame, renderUnlessWaiting, type View, type ViewContext, type ViewFactory } from '../../view/frame';
import { PanelShell } from '../../view/panel-shell';
import {
  bezierToPowerTex,
  bsplineBezierTex,
  bsplineNumbersTex,
  deCasteljauLevelsTex,
  deCasteljauRuleTex,
  hermiteTex,
  hermiteToBezierNumbersTex,
  hermiteToBezierSymbolsTex,
  hermiteToPowerNumbersTex,
  hermiteToPowerSymbolsTex,
  intervalLengthTex,
} from './forms-tex';

/** The formulas of the panel, in document order. */
const FORMULAS = [
  'hermite',
  'length',
  'hermiteToPower',
  'power',
  'hermiteToBezier',
  'bezier',
  'bezierToPower',
  'casteljauRule',
  'casteljauLevels',
  'bsplineSymbols',
  'bsplineNumbers',
] as const;

type FormulaName = (typeof FORMULAS)[number];

/** A typeset formula: its element, the TeX it shows and whether that was typeset. */
interface Formula {
  readonly element: HTMLElement;
  tex: string;
  typeset: boolean;
}

export const createFormsPanel: ViewFactory = (root, context) => new FormsPanel(root, context);

class FormsPanel implements View {
  readonly #context: ViewContext;
  readonly #shell: PanelShell;
  readonly #intervalInput: HTMLInputElement;
  readonly #intervalRange: HTMLElement;
  readonly #slider: UbarSlider;
  readonly #bsplineText: HTMLElement;
  readonly #bspline: HTMLElement;
  readonly #content: HTMLElement;
  readonly #formulas: Readonly<Record<FormulaName, Formula>>;
  /** Why the formulas cannot be typeset, when KaTeX could not be loaded. */
  readonly #mathNote: HTMLElement;
  readonly #math = new MathLoader();
  #frame: Frame | null = null;
  #destroyed = false;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#context = context;
    const { t } = context;
    this.#shell = new PanelShell(root, context, {
      name: 'forms',
      title: t('forms.title'),
      testId: 'forms',
      render: (frame) => this.render(frame),
    });
    const formulas = FORMULAS.map((name): [FormulaName, Formula] => {
      const shown = element('div', 'sl-forms__formula');
      shown.dataset.formula = name;
      return [name, { element: shown, tex: '', typeset: false }];
    });
    this.#formulas = Object.fromEntries(formulas) as Record<FormulaName, Formula>;
    const formula = (name: FormulaName): HTMLElement => this.#formulas[name].element;
    this.#mathNote = element('p', 'sl-panel__message');
    this.#mathNote.setAttribute('role', 'status');
    this.#mathNote.hidden = true;
    this.#intervalInput = element('input', 'sl-forms__interval');
    this.#intervalInput.type = 'number';
    this.#intervalInput.min = '0';
    this.#intervalInput.step = '1';
    this.#intervalInput.id = uniqueId('sl-forms-interval');
    this.#intervalInput.dataset.testid = 'forms-interval';
    this.#intervalInput.addEventListener('change', () => this.#selectInterval(Number(this.#intervalInput.value)));
    const intervalLabel = element('label', null, t('forms.intervalLabel'));
    intervalLabel.htmlFor = this.#intervalInput.id;
    this.#intervalRange = element('span', 'sl-forms__range');
    this.#slider = new UbarSlider(t('forms.ubarLabel'), 'forms-ubar', (ubar) =>
      context.store.update((state) => setFormsUbar(state, ubar), { history: false }),
    );
    this.#bsplineText = element('p', null);
    this.#bspline = element('div', null, formula('bsplineSymbols'), formula('bsplineNumbers'));
    const section = (heading: string, ...children: Node[]): HTMLElement =>
      element('section', 'sl-forms__section', element('h3', 'sl-forms__heading', heading), ...children);
    const prose = (text: string): HTMLElement => element('p', null, withSubscripts(text));
    this.#content = element(
      'div',
      'sl-forms',
      element('p', 'sl-forms__intro', withSubscripts(t('forms.intro'))),
      this.#mathNote,
      element('div', 'sl-forms__choice', intervalLabel, this.#intervalInput, this.#intervalRange),
      section(t('forms.hermiteHeading'), prose(t('forms.hermiteText')), formula('hermite'), formula('length')),
      section(t('forms.powerHeading'), prose(t('forms.powerText')), formula('hermiteToPower'), formula('power')),
      section(
        t('forms.bezierHeading'),
        prose(t('forms.bezierText')),
        formula('hermiteToBezier'),
        formula('bezier'),
        prose(t('forms.bezierToPowerText')),
        formula('bezierToPower'),
      ),
      section(
        t('forms.casteljauHeading'),
        prose(t('forms.casteljauText')),
        this.#slider.element,
        formula('casteljauRule'),
        formula('casteljauLevels'),
      ),
      section(t('forms.bsplineHeading'), this.#bsplineText, this.#bspline),
    );
    // One scroll region for every wide matrix, reachable with the keyboard.
    this.#content.tabIndex = 0;
    this.#content.setAttribute('role', 'group');
    this.#content.setAttribute('aria-label', t('forms.contentLabel'));
    this.#shell.body.append(this.#content);
  }

  render(frame: Frame): void {
    this.#frame = frame;
    if (!this.#shell.update(frame)) return;
    this.#loadMath();
    const { solution, solvedCurve } = frame;
    const interval = formsInterval(frame.state, solution.intervalCount);
    setProperty(this.#content, 'hidden', interval === null);
    if (interval === null) return;
    const { t } = this.#context;
    const next = interval + 1 < solution.pointCount ? interval + 1 : 0;
    setProperty(this.#intervalInput, 'max', String(solution.intervalCount - 1));
    if (this.#intervalInput.value !== String(interval) && document.activeElement !== this.#intervalInput)
      this.#intervalInput.value = String(interval);
    this.#setProse(this.#intervalRange, t('forms.intervalRange', { from: interval, to: next }));

    const forms = solution.forms(interval);
    const oneSided = solution.incomingSlopes !== null;
    const { start, end, startSlope, endSlope } = forms.hermite;
    this.#show('hermite', hermiteTex(forms, next, oneSided), [...start, ...end, ...startSlope, ...endSlope]);
    this.#show('length', intervalLengthTex(forms), [forms.h]);
    this.#show('hermiteToPower', hermiteToPowerSymbolsTex(interval, next, oneSided), []);
    this.#show('power', hermiteToPowerNumbersTex(forms), [...forms.hermiteToPower.flat(), ...forms.power.flat()]);
    this.#show('hermiteToBezier', hermiteToBezierSymbolsTex(interval, next, oneSided), []);
    this.#show('bezier', hermiteToBezierNumbersTex(forms), [...forms.hermiteToBezier.flat(), ...forms.bezier.flat()]);
    this.#show('bezierToPower', bezierToPowerTex(forms), forms.bezierToPower.flat());

    const ubar = frame.state.view.formsUbar;
    this.#slider.show(ubar, t);
    const construction = solution.deCasteljau(interval, ubar);
    this.#show('casteljauRule', deCasteljauRuleTex(ubar), [ubar]);
    this.#show('casteljauLevels', deCasteljauLevelsTex(construction), [
      ...construction.first.flat(),
      ...construction.second.flat(),
      ...construction.point,
    ]);

    this.#renderBSpline(solvedCurve.points, solvedCurve.closed, interval);
  }

  destroy(): void {
    this.#destroyed = true;
    this.#shell.destroy();
  }

  /** The B-spline's piece beside `interval`, or why an open one has none. */
  #renderBSpline(points: readonly Vec2[], closed: boolean, interval: number): void {
    const { t, core } = this.#context;
    const segment = bsplineSegmentBeside(points.length, closed, interval);
    setProperty(this.#bspline, 'hidden', segment === null);
    if (segment === null) {
      this.#setProse(
        this.#bsplineText,
        points.length < MIN_BSPLINE_POINTS_OPEN
          ? t('forms.bsplineFewPoints', { count: points.length })
          : t('forms.bsplineNone', { last: points.length - MIN_BSPLINE_POINTS_OPEN + 1 }),
      );
      return;
    }
    const control: FourPoints = bsplineSegmentPoints(points, segment);
    const conversion = core.bsplineSegmentBezier(control);
    const last = (segment + 3) % points.length;
    this.#setProse(this.#bsplineText, t('forms.bsplineText', { interval, first: segment, last }));
    this.#show('bsplineSymbols', bsplineBezierTex(conversion, segment, points.length), conversion.toBezier.flat());
    this.#show('bsplineNumbers', bsplineNumbersTex(conversion), [...control.flat(), ...conversion.bezier.flat()]);
  }

  /** Shows `text` (the course's notation, P_{i} for subscripts) in `target`, unless it shows it already. */
  #setProse(target: HTMLElement, text: string): void {
    if (target.dataset.text === text) return;
    target.dataset.text = text;
    target.replaceChildren(withSubscripts(text));
  }

  /** Shows `tex` in formula `name` (typeset again only when it changed), its exact numbers in data-values. */
  #show(name: FormulaName, tex: string, values: readonly number[]): void {
    const formula = this.#formulas[name];
    const exact = values.map(String).join(' ');
    if (formula.element.dataset.values !== exact) formula.element.dataset.values = exact;
    const typeset = this.#math.state === 'ready';
    if (formula.tex === tex && formula.typeset === typeset) return;
    formula.tex = tex;
    formula.typeset = typeset;
    this.#math.typeset(formula.element, tex, true);
  }

  /** Selects interval `index`; a number that is no interval of the curve gives the field back its interval. */
  #selectInterval(index: number): void {
    const frame = this.#frame;
    const count = frame?.solution.intervalCount ?? 0;
    if (Number.isInteger(index) && index >= 0 && index < count) {
      this.#context.store.update((state) => selectInterval(state, index), { history: false });
      return;
    }
    const shown = frame === null ? null : formsInterval(frame.state, count);
    this.#intervalInput.value = shown === null ? '' : String(shown);
  }

  #loadMath(): void {
    this.#math.load(
      this.#shell.section,
      () => {
        const latest = this.#frame;
        if (!this.#destroyed && latest !== null) renderUnlessWaiting(() => this.render(latest));
      },
      (reason) => {
        this.#mathNote.hidden = false;
        setText(this.#mathNote, this.#context.t('stepper.mathFailed', { reason }));
      },
    );
  }
}
