/**
 * A view whose code is a chunk of its own, fetched after the first frame is painted (a dynamic
 * import, which Vite splits off): what a first visit does not need to draw its first curve, the
 * panels below the first screen and the views behind a heading or a menu.
 *
 * Its sheets come with the later views' (styles.ts, loadLaterStyles). Until its chunk has arrived, its slot says so ("Loading the stepper…", `lazy.loading`); once it
 * has, the real view is mounted into the slot and renders the latest frame at once (and, if it
 * shows the system, asks for a frame that solves with it). If the chunk cannot be fetched, the
 * slot says what is missing (`lazy.missing`) and the rest of the editor goes on: a lazy view
 * holds nothing of the state, so no work of the student's is lost. A view that shows only for
 * some states (an exercise's question, an assignment) says nothing while its state does not ask
 * for it (`shownWhen`).
 */
import type { MessageKey } from '../messages';
import type { EditorState } from '../state/state';
import { element, setText } from '../ui/cells';
import { type Frame, renderUnlessWaiting, type View, type ViewContext, type ViewFactory } from '../view/frame';
import { adoptStyles, loadLaterStyles } from './styles';

/** The test hook (data-testid) of a lazy view's slot text while it loads or after it failed. */
export const LAZY_PLACEHOLDER_TEST_ID = 'lazy-view';

export interface LazyViewOptions {
  /** The view's factory, from its module imported dynamically (a chunk of its own). */
  readonly load: () => Promise<ViewFactory>;
  /** The view's name in a sentence, for the slot's "Loading {part}…" and "{part} could not be loaded". */
  readonly part: MessageKey;
  /** Whether the view shows anything for `state` (default: always), so that its slot speaks of it only then. */
  readonly shownWhen?: (state: EditorState) => boolean;
}

/**
 * The factory of a lazily loaded view: its slot holds a placeholder until the chunk arrives; the
 * chunk is fetched in the task after the first paint (a task queued from an animation frame runs
 * after that frame's paint).
 */
export function lazyView(options: LazyViewOptions): ViewFactory {
  return (root, context) => new LazyView(root, context, options);
}

class LazyView implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #options: LazyViewOptions;
  /** The placeholder's text while loading or after failing; null once the view is mounted. */
  #placeholder: HTMLElement | null;
  #view: View | null = null;
  #failed = false;
  #destroyed = false;
  #latest: Frame | null = null;
  readonly loaded: Promise<void>;
  #settle: () => void = () => undefined;

  constructor(root: HTMLElement, context: ViewContext, options: LazyViewOptions) {
    this.#root = root;
    this.#context = context;
    this.#options = options;
    this.#placeholder = element('p', 'sl-lazy');
    this.#placeholder.setAttribute('role', 'status');
    this.#placeholder.dataset.testid = LAZY_PLACEHOLDER_TEST_ID;
    this.#placeholder.hidden = true;
    root.replaceChildren(this.#placeholder);
    this.loaded = new Promise((resolve) => {
      this.#settle = resolve;
    });
    requestAnimationFrame(() => setTimeout(() => this.#load()));
  }

  render(frame: Frame): void {
    this.#latest = frame;
    if (this.#view !== null) {
      this.#view.render(frame);
      return;
    }
    this.#showPlaceholder(frame.state);
  }

  needsSystem(state: EditorState): boolean {
    return this.#view?.needsSystem?.(state) ?? false;
  }

  destroy(): void {
    this.#destroyed = true;
    this.#settle();
    this.#view?.destroy();
    this.#view = null;
  }

  #load(): void {
    if (this.#destroyed) return;
    const loading = Promise.all([this.#options.load(), loadLaterStyles()]);
    loading
      .then(
        ([factory]) => {
          if (this.#destroyed) return;
          // The later views' sheets, into the document or the shadow root the view is in.
          const where = this.#root.getRootNode();
          if (where instanceof Document || where instanceof ShadowRoot) adoptStyles(where);
          this.#placeholder = null;
          const view = factory(this.#root, this.#context);
          this.#view = view;
          const latest = this.#latest;
          // The latest frame was solved while this view asked for nothing: a view that shows the
          // system now (the matrix panel, the stepper) waits for the frame that solves with it
          // (solveAgain) rather than render a frame without it.
          const lacksSystem = latest !== null && view.needsSystem?.(latest.state) === true && latest.solution.system === null;
          if (latest !== null && !lacksSystem) renderUnlessWaiting(() => view.render(latest));
          if (view.needsSystem !== undefined) this.#context.solveAgain();
        },
        () => {
          if (this.#destroyed) return;
          this.#failed = true;
          if (this.#latest !== null) this.#showPlaceholder(this.#latest.state);
        },
      )
      .finally(() => this.#settle());
  }

  /** The placeholder's sentence for `state`: loading, or missing, or nothing where the view would show nothing. */
  #showPlaceholder(state: EditorState): void {
    const placeholder = this.#placeholder;
    if (placeholder === null) return;
    const shown = this.#options.shownWhen?.(state) ?? true;
    placeholder.hidden = !shown;
    if (!shown) return;
    const { t } = this.#context;
    const part = t(this.#options.part);
    placeholder.classList.toggle('is-missing', this.#failed);
    // A failure is said at once (an alert); the loading sentence is a polite status.
    placeholder.setAttribute('role', this.#failed ? 'alert' : 'status');
    setText(placeholder, this.#failed ? t('lazy.missing', { part }) : t('lazy.loading', { part }));
  }
}
