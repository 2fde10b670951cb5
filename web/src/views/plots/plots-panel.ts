/**
 * The continuity plots: x(u), y(u), x'(u) and x''(u) against u with the knots marked, each
 * interval drawn as its own polyline so that a jump at a knot stays visible. Under the x'' plot a
 * sentence says what the numbers show: the jumps of finite differences and cardinal curves, the
 * continuous x'' of the C2 family, and the zero end curvature of the natural spline.
 *
 * The plotted data is the panel element's `continuityData` property (per instance, for tests).
 */

import type { Solution } from '../../core';
import type { MessageKey, Translator } from '../../messages';
import { element, setText } from '../../ui/cells';
import { formatNumber } from '../../ui/format';
import { type PlotDot, type PlotMark, type PlotSeries, SmallPlot } from '../../ui/small-plot';
import { subscriptDigits } from '../../ui/tex';
import { type Frame, renderUnlessWaiting, type View, type ViewContext, type ViewFactory } from '../../view/frame';
import { PanelShell } from '../../view/panel-shell';
import {
  type ContinuityData,
  type CurveSample,
  continuityData,
  largestSecondDerivativeJump,
  MAX_JOINS,
  secondDerivativeScale,
} from './continuity';

/** The plots panel's element, with the data it plots. */
export interface PlotsPanelElement extends HTMLElement {
  continuityData?: ContinuityData;
}

/** A jump smaller than this fraction of the largest |x''| is rounding, not a discontinuity. */
export const CONTINUITY_TOLERANCE = 1e-9;

/** x or y: the coordinate whose derivatives are plotted. */
type Coordinate = 0 | 1;
const COORDINATE_NAMES = ['x', 'y'] as const;

/** One plot: its title and what it reads from a sample, for the coordinate of the derivative plots. */
interface PlotDefinition {
  readonly title: (c: Coordinate) => string;
  readonly label: MessageKey;
  readonly read: (sample: CurveSample, c: Coordinate) => number;
}

const PLOTS: readonly PlotDefinition[] = [
  { title: () => 'x(u)', label: 'plots.x', read: (sample) => sample.value[0] },
  { title: () => 'y(u)', label: 'plots.y', read: (sample) => sample.value[1] },
  { title: (c) => `${COORDINATE_NAMES[c]}′(u)`, label: 'plots.first', read: (sample, c) => sample.first[c] },
  { title: (c) => `${COORDINATE_NAMES[c]}″(u)`, label: 'plots.second', read: (sample, c) => sample.second[c] },
  // The speed |P′(u)| = √(x′² + y′²) of the core's derivative: continuous wherever P′ is, 0 at a cusp.
  { title: () => '|P′(u)|', label: 'plots.speed', read: (sample) => Math.hypot(sample.first[0], sample.first[1]) },
];
const SECOND_DERIVATIVE_PLOT = 3;

export const createPlotsPanel: ViewFactory = (root, context) => new PlotsPanel(root, context);

class PlotsPanel implements View {
  readonly #context: ViewContext;
  readonly #shell: PanelShell;
  readonly #plots: SmallPlot[];
  readonly #verdict: HTMLElement;
  readonly #captions: HTMLElement[];
  #frame: Frame | null = null;
  /** Whose derivatives are plotted (a view setting of this panel, not part of the state). */
  #coordinate: Coordinate = 0;
  #plotted: { readonly solution: Solution; readonly selection: number | null; readonly coordinate: Coordinate } | null = null;
  /** Per plot, the (u, value) pairs of all its lines end to end, reused from frame to frame. */
  readonly #pairs: Float64Array[] = PLOTS.map(() => new Float64Array(0));

  constructor(root: HTMLElement, context: ViewContext) {
    this.#context = context;
    this.#shell = new PanelShell(root, context, {
      name: 'plots',
      title: context.t('plots.title'),
      testId: 'plots',
      render: (frame) => this.render(frame),
    });
    const { t } = context;
    this.#plots = PLOTS.map((plot) => new SmallPlot(t('plots.plotLabel', { plot: t(plot.label) })));
    this.#verdict = element('p', 'sl-plots__verdict');
    this.#verdict.dataset.testid = 'plots-verdict';
    this.#captions = PLOTS.map((plot) => element('figcaption', null, plot.title(this.#coordinate)));
    const figures = PLOTS.map((_, k) => element('figure', 'sl-plots__figure', this.#captions[k] ?? '', this.#plots[k]?.canvas ?? ''));
    const chooser = element('select', null, ...COORDINATE_NAMES.map((name) => new Option(name, name)));
    chooser.dataset.testid = 'plots-coordinate';
    chooser.addEventListener('change', () => {
      this.#coordinate = chooser.value === COORDINATE_NAMES[1] ? 1 : 0;
      const latest = this.#frame;
      if (latest !== null) renderUnlessWaiting(() => this.render(latest));
    });
    const chooserLabel = element('label', 'sl-plots__chooser', `${t('plots.derivativesOf')} `, chooser);
    this.#shell.body.append(element('p', 'sl-plots__intro', t('plots.intro')), chooserLabel, ...figures, this.#verdict);
  }

  render(frame: Frame): void {
    this.#frame = frame;
    if (!this.#shell.update(frame)) return;
    const selection = frame.state.view.selectedInterval;
    const coordinate = this.#coordinate;
    const plotted = this.#plotted;
    if (plotted !== null && plotted.solution === frame.solution && plotted.selection === selection && plotted.coordinate === coordinate)
      return;
    const element = this.#shell.section as PlotsPanelElement;
    const data =
      plotted?.solution === frame.solution && element.continuityData !== undefined
        ? element.continuityData
        : continuityData(frame.solution);
    this.#plotted = { solution: frame.solution, selection, coordinate };
    element.continuityData = data;
    for (const [k, caption] of this.#captions.entries()) setText(caption, PLOTS[k]?.title(coordinate) ?? '');
    this.#draw(data, selection, coordinate);
    setText(this.#verdict, verdict(this.#context.t, data, frame.solution, coordinate));
  }

  destroy(): void {
    for (const plot of this.#plots) plot.destroy();
    this.#shell.destroy();
  }

  #draw(data: ContinuityData, selected: number | null, coordinate: Coordinate): void {
    const first = data.knots[0] ?? 0;
    const last = data.knots[data.knots.length - 1] ?? 1;
    // Past MAX_JOINS intervals the knots would be a grey wash: they are not marked.
    const marks: PlotMark[] = data.knots.length > MAX_JOINS + 1 ? [] : data.knots.map((u) => ({ x: u, color: 'axis', dashed: true }));
    const sampleCount = data.runs.reduce((count, run) => count + run.samples.length, 0);
    for (const [k, definition] of PLOTS.entries()) {
      let pairs = this.#pairs[k] ?? new Float64Array(0);
      if (pairs.length < 2 * sampleCount) pairs = this.#pairs[k] = new Float64Array(2 * sampleCount);
      let end = 0;
      const series: PlotSeries[] = data.runs.map(({ firstInterval, lastInterval, samples }) => {
        const start = end;
        for (const sample of samples) {
          pairs[end++] = sample.u;
          pairs[end++] = definition.read(sample, coordinate);
        }
        return {
          points: pairs.subarray(start, end),
          color: firstInterval === lastInterval && firstInterval === selected ? 'selection' : 'curve',
        };
      });
      // The two one-sided values at each knot, where a jump would be.
      const dots: PlotDot[] =
        k === SECOND_DERIVATIVE_PLOT
          ? data.joins.flatMap((join) => [
              { x: join.u, y: definition.read(join.left, coordinate), color: 'tangent' },
              { x: join.u, y: definition.read(join.right, coordinate), color: 'tangent' },
            ])
          : [];
      this.#plots[k]?.draw({ xRange: [first, last], series, marks, dots });
    }
  }
}

/** What the second-derivative plot shows, in one or two sentences with the numbers. */
function verdict(t: Translator, data: ContinuityData, solution: Solution, coordinate: Coordinate): string {
  const name = COORDINATE_NAMES[coordinate];
  if (data.joins.length === 0 && solution.intervalCount > 1) return t('plots.tooManyJoins', { max: MAX_JOINS, name });
  const sentences: string[] = [];
  const { jump, join } = largestSecondDerivativeJump(data, coordinate);
  const scale = Math.max(secondDerivativeScale(data, coordinate), 1);
  if (join === null) sentences.push(t('plots.singleInterval'));
  else if (jump <= CONTINUITY_TOLERANCE * scale) sentences.push(t('plots.continuous', { name }));
  else
    sentences.push(t('plots.jumps', { name, jump: formatNumber(jump), knot: `u${subscriptDigits(join.knot)}`, u: formatNumber(join.u) }));
  if (data.ends !== null) {
    const start = data.ends.start.second[coordinate];
    const end = data.ends.end.second[coordinate];
    const zero = (value: number): boolean => Math.abs(value) <= CONTINUITY_TOLERANCE * scale;
    sentences.push(
      zero(start) && zero(end)
        ? t('plots.naturalEnds', { name })
        : t('plots.ends', { name, start: formatNumber(start), end: formatNumber(end) }),
    );
  }
  return sentences.join(' ');
}
