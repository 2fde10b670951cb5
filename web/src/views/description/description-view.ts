/**
 * The curve's description for a screen reader (and anyone who wants it in words): a summary, and
 * a tree the arrow keys walk along the curve (spline → knot, interval, knot, ... → their numbers).
 * The canvas names this element in its aria-describedby (context.curveDescriptionId). A polite
 * live region says what each edit did once the edit settles: after a drag or a run of key
 * repeats, not during it (the announcement waits until no new curve came for SETTLE_MS).
 *
 * The words come from the core's description of the frame's solution (solution.describe, which reads
 * the solution and solves nothing). Describing a long curve takes time (crossings are searched
 * between intervals), so the first curve is described at once and every later one once it has
 * settled, like the announcement: a drag costs no description per frame. The view keeps a copy of
 * what it described, since a frame's solution lives only until the next frame's solve.
 */
import { copySolution, type Solution } from '../../core';
import { element, setProperty } from '../../ui/cells';
import { KeyboardTree } from '../../ui/tree';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';
import { bsplineText } from './bspline-text';
import { curveText, type Described } from './curve-text';
import { editAnnouncement } from './edit-announcement';

/** How long (ms) the curve must stay the same before an edit is announced. */
export const SETTLE_MS = 700;

export const createDescriptionView: ViewFactory = (root, context) => new DescriptionView(root, context);

class DescriptionView implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #summary: HTMLElement;
  readonly #note: HTMLElement;
  /** What the B-spline panel's curve is, while the panel is open. */
  readonly #bspline: HTMLElement;
  #describedBSpline: Frame['bspline'] | undefined;
  readonly #tree: KeyboardTree;
  readonly #announcer: HTMLElement;
  /** The curve last announced (or first shown): the next announcement says what changed since. */
  #announced: Described | null = null;
  #settling: ReturnType<typeof setTimeout> | null = null;
  /** The latest frame, and the solution last seen (described now or once it settles). */
  #frame: Frame | null = null;
  #seen: Solution | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    this.#context = context;
    const { t } = context;
    this.#tree = new KeyboardTree(t('description.treeLabel'));
    this.#summary = element('p', 'sl-description__summary');
    this.#note = element('p', 'sl-description__note', t('description.stale'));
    this.#note.hidden = true;
    this.#bspline = element('p', 'sl-description__bspline');
    this.#bspline.dataset.testid = 'bspline-description';
    this.#bspline.hidden = true;
    const keys = element('p', 'sl-description__keys', t('description.keysHint'));
    const description = element('div', 'sl-description__text', this.#summary, this.#note, this.#bspline, this.#tree.element);
    description.id = context.curveDescriptionId;
    description.dataset.testid = 'curve-description';
    this.#announcer = element('div', 'sl-visually-hidden');
    this.#announcer.setAttribute('aria-live', 'polite');
    this.#announcer.dataset.testid = 'curve-announcement';
    const heading = element('h2', 'sl-panel__heading', t('description.heading'));
    // The panels' look (panel-shell.css), without their toggle: the description is always there.
    root.replaceChildren(element('section', 'sl-panel sl-description', heading, description, keys, this.#announcer));
  }

  render(frame: Frame): void {
    setProperty(this.#note, 'hidden', !(frame.stale && frame.hasValidCurve));
    this.#frame = frame;
    if (frame.bspline !== this.#describedBSpline) {
      this.#describedBSpline = frame.bspline;
      const text = bsplineText(this.#context.t, frame.state, frame.bspline);
      this.#bspline.textContent = text;
      this.#bspline.hidden = text === '';
    }
    if (frame.solution === this.#seen) return;
    this.#seen = frame.solution;
    if (this.#settling !== null) clearTimeout(this.#settling);
    this.#settling = null;
    if (this.#announced === null) this.#describe();
    else this.#settling = setTimeout(() => this.#describe(), SETTLE_MS);
  }

  /** Describes the latest frame's curve, and says what changed since the last announcement. */
  #describe(): void {
    this.#settling = null;
    const frame = this.#frame;
    if (frame === null) return;
    if (!frame.hasValidCurve) {
      this.#summary.textContent = this.#context.t('description.noCurve');
      this.#tree.update([]);
      return;
    }
    const described: Described = {
      state: { ...frame.state, curve: frame.solvedCurve },
      solution: copySolution(frame.solution),
      description: frame.solution.describe(),
    };
    const text = curveText(this.#context.t, described);
    this.#summary.textContent = text.summary;
    this.#tree.update([text.tree]);
    const before = this.#announced;
    this.#announced = described;
    if (before === null) return;
    const sentence = editAnnouncement(this.#context.t, before, described);
    if (sentence !== null) this.#announcer.textContent = sentence;
  }

  destroy(): void {
    if (this.#settling !== null) clearTimeout(this.#settling);
    this.#root.replaceChildren();
  }
}
