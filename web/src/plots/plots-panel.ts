/**
 * The continuity plots: x(u), y(u), x'(u) and x''(u) against u with the knots marked, each
 * interval drawn as its own polyline so that a jump at a knot stays visible. Under the x'' plot a
 * sentence says what the numbers show: the jumps of finite differences and cardinal curves, the
 * continuous x'' of the C2 family, and the zero end curvature of the natural spline.
 *
 * The plotted data is the panel element's `continuityData` property (per instance, for tests).
 */
import type { Frame, View, ViewContext, ViewFactory } from '../app/frame';
import type { Solution } from '../core';
import { formatNumber } from '../format/number';
import { element, setText } from '../panels/cells';
import { PanelShell } from '../panels/panel-shell';
import { subscriptDigits } from '../stepper/tex';
import { continuityData, largestSecondDerivativeJump, MAX_JOINS, secondDerivativeScale, type ContinuityData, type CurveSample } from './continuity';
import { SmallPlot, type PlotDot, type PlotMark, type PlotSeries } from './small-plot';

/** The plots panel's element, with the data it plots. */
export interface PlotsPanelElement extends HTMLElement {
  continuityData?: ContinuityData;
}

/** A jump smaller than this fraction of the largest |x''| is rounding, not a discontinuity. */
export const CONTINUITY_TOLERANCE = 1e-9;

/** One plot: its title and what it reads from a sample. */
interface PlotDefinition {
  readonly title: string;
  readonly label: string;
  readonly read: (sample: CurveSample) => number;
}

const PLOTS: readonly PlotDefinition[] = [
  { title: 'x(u)', label: 'x against u', read: (sample) => sample.value[0] },
  { title: 'y(u)', label: 'y against u', read: (sample) => sample.value[1] },
  { title: 'x′(u)', label: 'the first derivative of x in u', read: (sample) => sample.first[0] },
  { title: 'x″(u)', label: 'the second derivative of x in u', read: (sample) => sample.second[0] },
];
const SECOND_DERIVATIVE_PLOT = 3;

export const createPlotsPanel: ViewFactory = (root, context) => new PlotsPanel(root, context);

class PlotsPanel implements View {
  readonly #context: ViewContext;
  readonly #shell: PanelShell;
  readonly #plots: SmallPlot[];
  readonly #verdict: HTMLElement;
  #plottedSolution: Solution | null = null;
  #plottedSelection: number | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#context = context;
    this.#shell = new PanelShell(root, context, { name: 'plots', title: 'Continuity plots', testId: 'plots' });
    this.#plots = PLOTS.map((plot) => new SmallPlot(`${plot.label}, with the knots marked`));
    this.#verdict = element('p', 'sl-plots__verdict');
    this.#verdict.dataset.testid = 'plots-verdict';
    const figures = PLOTS.map((plot, k) => element('figure', 'sl-plots__figure', element('figcaption', null, plot.title), this.#plots[k]?.canvas ?? ''));
    this.#shell.body.append(element('p', 'sl-plots__intro', 'Each interval is drawn on its own, so a jump at a knot (dashed) shows as a gap.'), ...figures, this.#verdict);
  }

  render(frame: Frame): void {
    if (!this.#shell.update(frame)) return;
    const selected = frame.state.selectedInterval;
    if (frame.solution === this.#plottedSolution && selected === this.#plottedSelection) return;
    this.#plottedSolution = frame.solution;
    this.#plottedSelection = selected;
    const data = continuityData(this.#context.core, frame.solution);
    (this.#shell.section as PlotsPanelElement).continuityData = data;
    this.#draw(data, selected);
    setText(this.#verdict, verdict(data, frame.solution));
  }

  destroy(): void {
    for (const plot of this.#plots) plot.destroy();
    this.#shell.destroy();
  }

  #draw(data: ContinuityData, selected: number | null): void {
    const first = data.knots[0] ?? 0;
    const last = data.knots[data.knots.length - 1] ?? 1;
    // Past MAX_JOINS intervals the knots would be a grey wash: they are not marked.
    const marks: PlotMark[] = data.knots.length > MAX_JOINS + 1 ? [] : data.knots.map((u) => ({ x: u, color: 'axis', dashed: true }));
    for (const [k, definition] of PLOTS.entries()) {
      const series: PlotSeries[] = data.runs.map(({ firstInterval, lastInterval, samples }) => ({
        points: samples.flatMap((sample) => [sample.u, definition.read(sample)]),
        color: firstInterval === lastInterval && firstInterval === selected ? 'selection' : 'curve',
      }));
      // The two one-sided values at each knot, where a jump would be.
      const dots: PlotDot[] =
        k === SECOND_DERIVATIVE_PLOT
          ? data.joins.flatMap((join) => [
              { x: join.u, y: definition.read(join.left), color: 'tangent' },
              { x: join.u, y: definition.read(join.right), color: 'tangent' },
            ])
          : [];
      this.#plots[k]?.draw({ xRange: [first, last], series, marks, dots });
    }
  }
}

/** What the x'' plot shows, in one or two sentences with the numbers. */
function verdict(data: ContinuityData, solution: Solution): string {
  if (data.joins.length === 0 && solution.intervalCount > 1) return `With more than ${MAX_JOINS} intervals the plots do not compare x″ at each knot one by one.`;
  const sentences: string[] = [];
  const { jump, join } = largestSecondDerivativeJump(data, 0);
  const scale = Math.max(secondDerivativeScale(data, 0), 1);
  if (join === null) sentences.push('A single interval: one cubic, nothing to join.');
  else if (jump <= CONTINUITY_TOLERANCE * scale) sentences.push('x″ is continuous at every knot: the curve is C².');
  else sentences.push(`x″ jumps at the knots (by up to ${formatNumber(jump)}, at u${subscriptDigits(join.knot)} = ${formatNumber(join.u)}): the curve is C¹ but not C².`);
  if (data.ends !== null) {
    const start = data.ends.start.second[0];
    const end = data.ends.end.second[0];
    const zero = (value: number): boolean => Math.abs(value) <= CONTINUITY_TOLERANCE * scale;
    sentences.push(zero(start) && zero(end) ? 'x″ = 0 at both ends: the natural end condition.' : `At the ends x″ = ${formatNumber(start)} and ${formatNumber(end)}.`);
  }
  return sentences.join(' ');
}
