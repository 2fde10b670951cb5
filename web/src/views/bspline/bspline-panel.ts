/**
 * The B-spline panel (issue 27): the course's four steps for a B-spline or NURBS on the editor's
 * points as control points. 1. the degree and the knot vector (its kind, the knots themselves and
 * the continuity they leave); 2. the selected point's weight (a slider and a field) and the exact
 * conics; the basis functions N_i,p(u) with the selected point's highlighted; 3. de Boor's
 * algorithm at u, each affine combination with its numbers; 4. the Bézier spans, Boehm's
 * insertion of the knot u (the same curve on one more control point) and each cubic span's
 * Hermite a0..a3. The curve is drawn on the canvas while the panel is open
 * (views/overlays/bspline.ts). In interpolate mode the points are data points instead: the curve
 * is the cubic B-spline through them, and the bridge to the course (./bridge-section.ts) shows its
 * tridiagonal system and that it is the Hermite methods' C² spline, number for number.
 *
 * Everything comes from the frame's B-spline (frame.bspline, made by the frame loop with the
 * B-spline core, which it loads when the panel first opens); the presets are the core's.
 */
import type { BSplineCurve, BSplineEnd, DeBoorStep, Homogeneous, KnotKind } from '../../core';
import { KNOT_KINDS, MAX_BSPLINE_DEGREE, MIN_BSPLINE_DEGREE, SplineError } from '../../core';
import {
  applyBSplinePreset,
  BSPLINE_ENDS,
  parameterAt,
  setBSplineDegree,
  setBSplineInterpolate,
  setBSplineKind,
  setBSplineKnots,
  setBSplineParameter,
  setBSplineWeight,
  WEIGHT_SLIDER_RANGE,
  weightOf,
} from '../../state/bspline';
import { element, setProperty, setText, uniqueId, withSubscripts } from '../../ui/cells';
import { formatNumber } from '../../ui/format';
import { END_LABELS } from '../../ui/names';
import { type PlotSeries, SmallPlot } from '../../ui/small-plot';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';
import { PanelShell } from '../../view/panel-shell';
import { BridgeSection } from './bridge-section';

/** Samples of each basis function across the domain. */
const BASIS_SAMPLES = 160;
/** The steps of the u slider. */
const PARAMETER_STEPS = 1000;

export const createBSplinePanel: ViewFactory = (root, context) => new BSplinePanel(root, context);

/** A point as "(x, y)". */
function pointText([x, y]: readonly [number, number]): string {
  return `(${formatNumber(x)}, ${formatNumber(y)})`;
}

/** A homogeneous point as "(w x, w y, w)", or as "(x, y)" when w = 1. */
function homogeneousText(point: Homogeneous): string {
  const [x, y, w] = point;
  return w === 1 ? pointText([x, y]) : `(${formatNumber(x)}, ${formatNumber(y)}, ${formatNumber(w)})`;
}

/** One step of de Boor's algorithm with its numbers: d_j^r = (1 − α) d_(j−1)^(r−1) + α d_j^(r−1). */
function stepText(step: DeBoorStep, u: number, knots: readonly number[]): string {
  const { level, index, leftKnot, rightKnot, alpha } = step;
  const [left, right] = [knots[leftKnot] ?? Number.NaN, knots[rightKnot] ?? Number.NaN];
  return (
    `α = (${formatNumber(u)} − ${formatNumber(left)}) / (${formatNumber(right)} − ${formatNumber(left)}) = ${formatNumber(alpha)}; ` +
    `d_${index}^${level} = ${formatNumber(1 - alpha)} · ${homogeneousText(step.left)} + ${formatNumber(alpha)} · ${homogeneousText(step.right)} = ${homogeneousText(step.point)}`
  );
}

class BSplinePanel implements View {
  readonly #context: ViewContext;
  readonly #shell: PanelShell;
  readonly #status: HTMLElement;
  readonly #content: HTMLElement;
  /** What the points are to the curve: control points, or data points it passes through. */
  readonly #intro: HTMLElement;
  readonly #mode: HTMLSelectElement;
  readonly #end: HTMLSelectElement;
  readonly #interpolateNote: HTMLElement;
  readonly #bridge: BridgeSection;
  readonly #degree: HTMLSelectElement;
  readonly #kind: HTMLSelectElement;
  readonly #knots: HTMLInputElement;
  readonly #knotsHelp: HTMLElement;
  readonly #knotsNote: HTMLElement;
  readonly #continuity: HTMLElement;
  readonly #weightLabel: HTMLLabelElement;
  readonly #weightSlider: HTMLInputElement;
  readonly #weightField: HTMLInputElement;
  readonly #weightNote: HTMLElement;
  /** The weight's label, slider and field, hidden in interpolate mode (every weight is 1 there). */
  readonly #weightRow: HTMLElement;
  readonly #plot: SmallPlot;
  readonly #parameter: HTMLInputElement;
  readonly #span: HTMLElement;
  readonly #insert: HTMLButtonElement;
  readonly #insertNote: HTMLElement;
  readonly #rational: HTMLElement;
  readonly #steps: HTMLOListElement;
  readonly #point: HTMLElement;
  readonly #bezier: HTMLElement;
  readonly #hermiteText: HTMLElement;
  readonly #hermite: HTMLTableSectionElement;
  readonly #table: HTMLTableElement;
  #frame: Frame | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#context = context;
    const { t, store } = context;
    this.#shell = new PanelShell(root, context, {
      name: 'bspline',
      title: t('bspline.title'),
      testId: 'bspline',
      render: (frame) => this.render(frame),
    });
    const labelled = (text: string, control: HTMLElement): HTMLLabelElement => {
      control.id = uniqueId('sl-bspline');
      const label = element('label', 'sl-bspline__label', text);
      label.htmlFor = control.id;
      return label;
    };
    this.#status = element('p', 'sl-panel__message');
    this.#status.setAttribute('role', 'status');

    this.#mode = element('select', 'sl-bspline__mode');
    this.#mode.dataset.testid = 'bspline-mode';
    this.#mode.append(new Option(t('bspline.mode.control'), 'control'), new Option(t('bspline.mode.interpolate'), 'interpolate'));
    this.#end = element('select', 'sl-bspline__end');
    this.#end.dataset.testid = 'bspline-end';
    for (const end of BSPLINE_ENDS) this.#end.append(new Option(t(END_LABELS[end]), end));
    const setMode = (): void => {
      const end = this.#mode.value === 'interpolate' ? (this.#end.value as BSplineEnd) : null;
      store.update((state) => setBSplineInterpolate(state, end));
    };
    this.#mode.addEventListener('change', setMode);
    this.#end.addEventListener('change', setMode);
    this.#interpolateNote = element('p', 'sl-bspline__help', t('bspline.interpolateSettings'));
    this.#bridge = new BridgeSection(context, () => {
      const curve = this.#frame?.bspline?.curve ?? null;
      if (curve !== null) store.update((state) => applyBSplinePreset(state, curve));
    });

    this.#degree = element('select', 'sl-bspline__degree');
    this.#degree.dataset.testid = 'bspline-degree';
    for (let p = MIN_BSPLINE_DEGREE; p <= MAX_BSPLINE_DEGREE; p += 1) this.#degree.append(new Option(String(p), String(p)));
    this.#degree.addEventListener('change', () => store.update((state) => setBSplineDegree(state, Number(this.#degree.value))));
    this.#kind = element('select', 'sl-bspline__kind');
    this.#kind.dataset.testid = 'bspline-kind';
    for (const kind of KNOT_KINDS) this.#kind.append(new Option(t(`bspline.kind.${kind}`), kind));
    this.#kind.addEventListener('change', () => {
      const kind = this.#kind.value as KnotKind;
      const knots = this.#frame?.bspline?.curve?.knots ?? [];
      store.update((state) => setBSplineKind(state, kind, knots));
    });
    this.#knots = element('input', 'sl-bspline__knots');
    this.#knots.type = 'text';
    this.#knots.dataset.testid = 'bspline-knots';
    this.#knots.addEventListener('change', () => this.#applyKnots());
    this.#knotsHelp = element('p', 'sl-bspline__help');
    this.#knotsNote = element('p', 'sl-panel__message');
    this.#knotsNote.setAttribute('role', 'alert');
    this.#knotsNote.hidden = true;
    this.#continuity = element('p', 'sl-bspline__continuity');

    this.#weightSlider = element('input', 'sl-bspline__weight-slider');
    this.#weightSlider.type = 'range';
    this.#weightSlider.min = String(WEIGHT_SLIDER_RANGE.min);
    this.#weightSlider.max = String(WEIGHT_SLIDER_RANGE.max);
    this.#weightSlider.step = '0.01';
    this.#weightSlider.dataset.testid = 'bspline-weight-slider';
    this.#weightSlider.addEventListener('input', () => this.#setWeight(Number(this.#weightSlider.value), false));
    this.#weightSlider.addEventListener('change', () => this.#setWeight(Number(this.#weightSlider.value), true));
    this.#weightField = element('input', 'sl-bspline__weight-field');
    this.#weightField.type = 'number';
    this.#weightField.step = 'any';
    this.#weightField.min = '0';
    this.#weightField.dataset.testid = 'bspline-weight';
    this.#weightField.addEventListener('change', () => this.#setWeight(Number(this.#weightField.value), true));
    this.#weightLabel = labelled('', this.#weightField);
    this.#weightLabel.id = uniqueId('sl-bspline-weight');
    this.#weightSlider.setAttribute('aria-labelledby', this.#weightLabel.id);
    this.#weightNote = element('p', 'sl-bspline__help');
    this.#weightRow = element('div', 'sl-bspline__row', this.#weightLabel, this.#weightSlider, this.#weightField);
    const preset = (key: 'circle' | 'ellipse', radii: readonly [number, number]): HTMLButtonElement => {
      const button = element('button', 'sl-bspline__preset', t(`bspline.preset.${key}`));
      button.type = 'button';
      button.dataset.testid = `bspline-${key}`;
      button.addEventListener('click', () => {
        const core = this.#frame?.bspline?.core;
        if (core === null || core === undefined) return;
        const curve = core.ellipse([0, 0], radii);
        store.update((state) => applyBSplinePreset(state, curve));
      });
      return button;
    };

    this.#plot = new SmallPlot(t('bspline.basis'));
    this.#parameter = element('input', 'sl-bspline__parameter');
    this.#parameter.type = 'range';
    this.#parameter.min = '0';
    this.#parameter.max = String(PARAMETER_STEPS);
    this.#parameter.dataset.testid = 'bspline-parameter';
    this.#parameter.addEventListener('input', () =>
      store.update((state) => setBSplineParameter(state, Number(this.#parameter.value) / PARAMETER_STEPS), { history: false }),
    );
    this.#insert = element('button', 'sl-bspline__insert', t('bspline.insert'));
    this.#insert.type = 'button';
    this.#insert.dataset.testid = 'bspline-insert';
    this.#insert.addEventListener('click', () => this.#insertKnot());
    this.#insertNote = element('p', 'sl-panel__message');
    this.#insertNote.setAttribute('role', 'alert');
    this.#insertNote.hidden = true;
    this.#span = element('p', 'sl-bspline__span');
    this.#rational = element('p', 'sl-bspline__help', t('bspline.rationalSteps'));
    this.#steps = element('ol', 'sl-bspline__steps');
    this.#steps.dataset.testid = 'bspline-steps';
    this.#point = element('p', 'sl-bspline__point');
    this.#point.dataset.testid = 'bspline-point';
    this.#bezier = element('p', null);
    this.#hermiteText = element('p', null);
    this.#hermite = element('tbody', null);
    const head = element(
      'thead',
      null,
      element('tr', null, ...[t('bspline.spanColumn'), 'h', 'a0', 'a1', 'a2', 'a3'].map((text) => element('th', null, text))),
    );
    this.#table = element('table', 'sl-bspline__hermite', head, this.#hermite);
    this.#table.dataset.testid = 'bspline-hermite';

    const section = (heading: string, ...children: Node[]): HTMLElement =>
      element('section', 'sl-bspline__section', element('h3', 'sl-bspline__heading', heading), ...children);
    this.#content = element(
      'div',
      'sl-bspline',
      element(
        'div',
        'sl-bspline__row',
        labelled(t('bspline.mode'), this.#mode),
        this.#mode,
        labelled(t('bspline.end'), this.#end),
        this.#end,
      ),
      this.#bridge.element,
      section(
        t('bspline.step.instantiate'),
        element(
          'div',
          'sl-bspline__row',
          labelled(t('bspline.degree'), this.#degree),
          this.#degree,
          labelled(t('bspline.kind'), this.#kind),
          this.#kind,
        ),
        element('div', 'sl-bspline__row', labelled(t('bspline.knots'), this.#knots), this.#knots),
        this.#knotsNote,
        this.#knotsHelp,
        this.#interpolateNote,
        this.#continuity,
      ),
      section(
        t('bspline.step.control'),
        this.#weightRow,
        this.#weightNote,
        element('p', 'sl-bspline__help', withSubscripts(t('bspline.homogeneous'))),
        element('p', 'sl-bspline__row', t('bspline.presets'), preset('circle', [1, 1]), preset('ellipse', [2, 1])),
        element('p', 'sl-bspline__help', withSubscripts(t('bspline.basis'))),
        this.#plot.canvas,
      ),
      section(
        t('bspline.step.evaluate'),
        element('div', 'sl-bspline__row', labelled(t('bspline.parameter'), this.#parameter), this.#parameter),
        this.#span,
        this.#rational,
        this.#steps,
        this.#point,
      ),
      section(
        t('bspline.step.draw'),
        this.#bezier,
        element('p', 'sl-bspline__row', this.#insert),
        this.#insertNote,
        this.#hermiteText,
        this.#table,
      ),
    );
    this.#intro = element('p', 'sl-bspline__intro', t('bspline.intro'));
    this.#shell.body.append(this.#intro, this.#status, this.#content);
  }

  render(frame: Frame): void {
    this.#frame = frame;
    if (!this.#shell.update(frame)) return;
    const { t } = this.#context;
    const bspline = frame.bspline;
    const settings = frame.state.curve.bspline;
    const interpolating = settings.interpolate !== null;
    setProperty(this.#mode, 'value', interpolating ? 'interpolate' : 'control');
    setText(this.#intro, t(interpolating ? 'bspline.introInterpolate' : 'bspline.intro'));
    setProperty(this.#end, 'disabled', !interpolating);
    if (settings.interpolate !== null) setProperty(this.#end, 'value', settings.interpolate);
    // Interpolation makes its own cubic with its own knots and weights 1: the settings wait.
    setProperty(this.#degree, 'value', String(interpolating ? 3 : settings.degree));
    setProperty(this.#kind, 'value', interpolating ? 'custom' : settings.kind);
    for (const control of [this.#degree, this.#kind, this.#knots]) setProperty(control, 'disabled', interpolating);
    setProperty(this.#knotsHelp, 'hidden', interpolating);
    setProperty(this.#interpolateNote, 'hidden', !interpolating);
    setProperty(this.#weightRow, 'hidden', interpolating);
    this.#bridge.render(frame);
    const curve = bspline?.curve ?? null;
    const error = bspline?.error ?? null;
    const loading = bspline === null || (bspline.core === null && error === null);
    const status = loading ? t('bspline.loading') : error === null ? '' : error.reason === null ? error.message : t.say(error.reason);
    setText(this.#status, status);
    this.#status.hidden = status === '';
    setProperty(this.#content, 'hidden', bspline === null || bspline.core === null);
    if (document.activeElement !== this.#knots) {
      const knots = settings.kind === 'custom' && !interpolating ? settings.knots : (curve?.knots ?? []);
      setProperty(this.#knots, 'value', knots.map((u) => formatNumber(u)).join(' '));
    }
    const controlCount = frame.state.curve.points.length + (settings.kind === 'periodic' ? settings.degree : 0);
    setText(this.#knotsHelp, t('bspline.knotsHelp', { count: controlCount + settings.degree + 1 }));
    this.#renderWeight(frame);
    if (curve === null) {
      this.#steps.replaceChildren();
      setText(this.#point, '');
      return;
    }
    this.#renderContinuity(curve);
    this.#renderBasis(curve, frame.state.view.selectedPoint);
    this.#renderDeBoor(curve, frame.state.view.bsplineAt);
    this.#renderSpans(curve);
  }

  destroy(): void {
    this.#plot.destroy();
    this.#shell.destroy();
  }

  #applyKnots(): void {
    const { t } = this.#context;
    const parts = this.#knots.value
      .trim()
      .split(/[\s,;]+/)
      .filter((part) => part !== '');
    const bad = parts.find((part) => !Number.isFinite(Number(part.replace(',', '.'))));
    this.#knotsNote.hidden = bad === undefined;
    if (bad !== undefined) {
      setText(this.#knotsNote, t('bspline.knotsUnreadable', { value: bad }));
      return;
    }
    const knots = parts.map(Number);
    this.#context.store.update((state) => setBSplineKnots(state, knots));
  }

  /** Boehm's insertion of the knot u where de Boor's construction is: the same curve on one more control point. */
  #insertKnot(): void {
    const frame = this.#frame;
    const curve = frame?.bspline?.curve ?? null;
    if (frame === null || curve === null) return;
    let inserted: BSplineCurve;
    try {
      inserted = curve.insertKnot(parameterAt(curve.domain, frame.state.view.bsplineAt)).curve;
    } catch (cause) {
      if (!(cause instanceof SplineError) || cause.reason === null) throw cause;
      this.#insertNote.hidden = false;
      setText(this.#insertNote, this.#context.t.say(cause.reason));
      return;
    }
    this.#insertNote.hidden = true;
    this.#context.store.update((state) => applyBSplinePreset(state, inserted));
  }

  #setWeight(weight: number, keep: boolean): void {
    const index = this.#frame?.state.view.selectedPoint ?? null;
    if (index === null) return;
    const refused = !(Number.isFinite(weight) && weight > 0);
    setText(this.#weightNote, refused ? this.#context.t('bspline.weightRefused') : '');
    if (refused) return;
    this.#context.store.update((state) => setBSplineWeight(state, index, weight), { history: keep });
  }

  #renderWeight(frame: Frame): void {
    const { t } = this.#context;
    const index = frame.state.view.selectedPoint;
    const selected = index !== null && index < frame.state.curve.points.length && frame.state.curve.bspline.interpolate === null;
    setProperty(this.#weightSlider, 'disabled', !selected);
    setProperty(this.#weightField, 'disabled', !selected);
    setText(this.#weightLabel, selected ? t('bspline.weight', { index }) : t('bspline.selectPoint'));
    if (!selected) return;
    const weight = weightOf(frame.state.curve.bspline, index);
    if (document.activeElement !== this.#weightSlider) setProperty(this.#weightSlider, 'value', String(weight));
    if (document.activeElement !== this.#weightField) setProperty(this.#weightField, 'value', String(weight));
  }

  /** The inner knots with their multiplicity k and the continuity C^(p−k) they leave. */
  #renderContinuity(curve: BSplineCurve): void {
    const { t } = this.#context;
    const [start, end] = curve.domain;
    const inner = curve.knots.filter((u) => u > start && u < end);
    const distinct = inner.filter((u, i) => inner.indexOf(u) === i);
    const list = distinct
      .map((u) => {
        const copies = inner.filter((v) => v === u).length;
        return `u = ${formatNumber(u)} ×${copies}: C${curve.degree - copies}`;
      })
      .join(', ');
    setText(this.#continuity, distinct.length === 0 ? t('bspline.continuityNone') : t('bspline.continuity', { list }));
  }

  #renderBasis(curve: BSplineCurve, selected: number | null): void {
    const [start, end] = curve.domain;
    const at = Array.from({ length: BASIS_SAMPLES + 1 }, (_, k) =>
      k === BASIS_SAMPLES ? end : start + ((end - start) * k) / BASIS_SAMPLES,
    );
    const rows = curve.basis(at);
    const count = curve.control.length;
    // A periodic curve's wrapped points are P_0 .. P_{p-1} again: their basis functions are the selected point's too.
    const points = this.#frame?.state.curve.points.length ?? count;
    const series: PlotSeries[] = Array.from({ length: count }, (_, i) => ({
      points: at.flatMap((u, k) => [u, rows[k]?.[i] ?? 0]),
      color: selected !== null && i % points === selected ? 'selection' : 'tangent',
    }));
    series.sort((a, b) => Number(a.color === 'selection') - Number(b.color === 'selection'));
    const u = parameterAt(curve.domain, this.#frame?.state.view.bsplineAt ?? 0);
    this.#plot.draw({ xRange: [start, end], yRange: [0, 1], series, marks: [{ x: u, color: 'curve', dashed: true }], dots: [] });
  }

  #renderDeBoor(curve: BSplineCurve, at: number): void {
    const { t } = this.#context;
    const u = parameterAt(curve.domain, at);
    if (document.activeElement !== this.#parameter) setProperty(this.#parameter, 'value', String(Math.round(at * PARAMETER_STEPS)));
    const construction = curve.deBoor(u);
    const { span } = construction;
    setText(
      this.#span,
      t('bspline.span', { u: formatNumber(u), span, next: span + 1, first: span - curve.degree, count: construction.steps.length }),
    );
    this.#rational.hidden = !curve.rational;
    const items = construction.steps.map((step) => {
      const item = element('li', null, stepText(step, u, curve.knots));
      item.dataset.level = String(step.level);
      return item;
    });
    this.#steps.replaceChildren(...items);
    setText(this.#point, `C(${formatNumber(u)}) = ${pointText(construction.point)}`);
    this.#point.dataset.values = construction.point.join(',');
  }

  #renderSpans(curve: BSplineCurve): void {
    const { t } = this.#context;
    const spans = curve.bezierSpans();
    setText(this.#bezier, t('bspline.bezier', { count: spans.length }));
    const hermite = curve.hermiteSpans();
    setText(this.#hermiteText, t(hermite === null ? 'bspline.hermiteNone' : 'bspline.hermite'));
    const rows = (hermite ?? []).map((span, k) => {
      const row = element(
        'tr',
        null,
        element('td', null, String(k)),
        element('td', null, formatNumber(span.h)),
        ...span.a.map((a) => element('td', null, pointText(a))),
      );
      row.dataset.values = [span.h, ...span.a.flat()].join(',');
      return row;
    });
    this.#hermite.replaceChildren(...rows);
    this.#table.hidden = hermite === null;
  }
}
