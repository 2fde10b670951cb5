/**
 * What every side panel shares: a <section> with a heading that opens and closes it (the panel
 * is open when its name is in state.view.panels), and the note shown while the numbers are stale.
 * On a narrow layout the headings are tabs (app/layout.css): pressing one shows that panel alone.
 *
 * A panel renders a frame only while it is open and on screen or near it: closed, or scrolled
 * far out of view (an IntersectionObserver watches its heading and its body), it keeps nothing but the latest frame, which
 * it renders when it is opened or comes near the viewport again. So a drag costs only what the
 * student can see.
 */

import { exerciseWithholdsNumbers } from '../state/exercise';
import { selectPanelTab, togglePanel } from '../state/selection';
import type { PanelName } from '../state/state';
import { element, setText, uniqueId } from '../ui/cells';
import type { Frame, ViewContext } from './frame';
import { renderUnlessWaiting } from './frame';

export interface PanelShellOptions {
  readonly name: PanelName;
  readonly title: string;
  /** A stable test hook on the section (data-testid). */
  readonly testId?: string;
  /** The panel's render: called with the latest frame when the panel comes near the viewport again. */
  readonly render: (frame: Frame) => void;
}

/**
 * How far outside the viewport, and outside the view of the column that scrolls the panels, a
 * panel still counts as near it: it is rendered before it scrolls into view.
 */
const NEAR_VIEWPORT_MARGIN = '200px';

/** The custom property that names the panels' layout, and its value for tabs. */
const PANELS_LAYOUT_PROPERTY = '--sl-panels';
const TABS_LAYOUT = 'tabs';

export class PanelShell {
  readonly section: HTMLElement;
  /** The panel's content, hidden while the panel is closed. */
  readonly body: HTMLElement;
  readonly #toggle: HTMLButtonElement;
  readonly #staleNote: HTMLElement;
  readonly #root: HTMLElement;
  readonly #name: PanelName;
  readonly #context: ViewContext;
  #open: boolean | null = null;
  #stale: string | null = null;
  /** Whether the section is on screen or near it (true until the first observation). */
  #near = true;
  readonly #nearObserver: IntersectionObserver;
  /** The latest frame given to update(). */
  #latest: Frame | null = null;

  constructor(root: HTMLElement, context: ViewContext, options: PanelShellOptions) {
    this.#root = root;
    this.#name = options.name;
    this.#context = context;
    this.#toggle = element('button', 'sl-panel__toggle', options.title);
    this.#toggle.type = 'button';
    this.#toggle.id = uniqueId(`sl-${options.name}-heading`);
    this.#toggle.addEventListener('click', () => {
      const name = this.#name;
      const edit = this.#asTabs() ? selectPanelTab : togglePanel;
      context.store.update((state) => edit(state, name), { history: false });
    });
    this.#staleNote = element('p', 'sl-panel__stale');
    this.#staleNote.setAttribute('role', 'status');
    this.#staleNote.hidden = true;
    this.body = element('div', 'sl-panel__body', this.#staleNote);
    this.section = element(
      'section',
      `sl-panel sl-tabbed sl-panel--${options.name}`,
      element('h2', 'sl-panel__heading', this.#toggle),
      this.body,
    );
    this.section.setAttribute('aria-labelledby', this.#toggle.id);
    if (options.testId !== undefined) this.section.dataset.testid = options.testId;
    root.replaceChildren(this.section);
    // The heading and the body, not the section: on the narrow layout the section is `display:
    // contents` (its heading a tab, its body below the row of tabs), a box that never intersects.
    const heading = this.#toggle.parentElement as HTMLElement;
    const nearParts = new Set<Element>();
    this.#nearObserver = new IntersectionObserver(
      (entries) => {
        for (const entry of entries) {
          if (entry.isIntersecting) nearParts.add(entry.target);
          else nearParts.delete(entry.target);
        }
        const near = nearParts.size > 0;
        const cameNear = near && !this.#near;
        this.#near = near;
        const latest = this.#latest;
        if (cameNear && latest !== null) renderUnlessWaiting(() => options.render(latest));
      },
      { rootMargin: NEAR_VIEWPORT_MARGIN, scrollMargin: NEAR_VIEWPORT_MARGIN },
    );
    this.#nearObserver.observe(heading);
    this.#nearObserver.observe(this.body);
  }

  /**
   * Shows or hides the body and the stale note for `frame`; returns whether the panel should
   * render it: it is open, and on screen or near it.
   */
  update(frame: Frame): boolean {
    this.#latest = frame;
    // An open exercise withholds every panel: each shows knots, slopes, coefficients or the system
    // ("make it so" has no number to give away: its panels stay).
    const withheld = exerciseWithholdsNumbers(frame.state.exercise);
    this.section.hidden = withheld;
    const open = !withheld && frame.state.view.panels.includes(this.#name);
    if (open !== this.#open) {
      this.#open = open;
      this.body.hidden = !open;
      this.#toggle.setAttribute('aria-expanded', String(open));
      this.section.classList.toggle('is-collapsed', !open);
    }
    // While the state cannot be solved: the panel shows the last valid curve's numbers, or none yet.
    const note = !frame.stale ? '' : this.#context.t(frame.hasValidCurve ? 'panel.staleNote' : 'panel.noCurveNote');
    if (note !== this.#stale) {
      this.#stale = note;
      this.#staleNote.hidden = !frame.stale;
      setText(this.#staleNote, note);
      this.section.classList.toggle('is-stale', frame.stale);
    }
    return open && this.#near;
  }

  /**
   * Whether the layout shows the panels as tabs, one at a time (app/layout.css sets --sl-panels to
   * "tabs" on the narrow layout's side region): read when the heading is pressed, so it follows
   * the layout the student sees.
   */
  #asTabs(): boolean {
    return getComputedStyle(this.section).getPropertyValue(PANELS_LAYOUT_PROPERTY).trim() === TABS_LAYOUT;
  }

  /** Renames the panel (its heading), e.g. when what it shows changes with the method. */
  setTitle(title: string): void {
    setText(this.#toggle, title);
  }

  destroy(): void {
    this.#nearObserver.disconnect();
    this.#root.replaceChildren();
  }
}
