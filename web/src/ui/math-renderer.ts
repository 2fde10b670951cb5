/**
 * Typesetting with KaTeX, loaded on first use (a dynamic import), so that a visit that never opens
 * the stepper or the Forms panel does not download it; each of those views keeps a MathLoader.
 * KaTeX's stylesheet is bundled by Vite (its fonts become files next to the app, their URLs
 * relative to the module) and adopted as a constructable stylesheet, which the CSP's style-src
 * 'self' allows.
 *
 * On the standalone page the whole sheet goes to the document. Inside a <spline-lab> element's
 * shadow root the sheet goes to the shadow root, and only its @font-face rules to the document:
 * fonts declared in a shadow root are not used, and the KaTeX_* font names style nothing of the
 * host page.
 */
import type katexModule from 'katex';

type Katex = typeof katexModule;

/** Renders TeX (built by ./tex.ts from our templates) into an element. */
interface MathRenderer {
  render(element: HTMLElement, tex: string, display: boolean): void;
}

interface LoadedKatex {
  readonly katex: Katex;
  /** All of KaTeX's CSS. */
  readonly sheet: CSSStyleSheet;
  /** Only its @font-face rules. */
  readonly fonts: CSSStyleSheet;
}

/** KaTeX and its stylesheets, loaded once per page (they hold no state of any app instance). */
let loading: Promise<LoadedKatex> | null = null;

function loadKatex(): Promise<LoadedKatex> {
  loading ??= Promise.all([import('katex'), import('katex/dist/katex.min.css?inline')]).then(
    ([katex, css]) => {
      const sheet = new CSSStyleSheet();
      sheet.replaceSync(css.default);
      const fonts = new CSSStyleSheet();
      const fontFaces = [...sheet.cssRules].filter((rule) => rule instanceof CSSFontFaceRule).map((rule) => rule.cssText);
      fonts.replaceSync(fontFaces.join('\n'));
      return { katex: katex.default, sheet, fonts };
    },
    (cause: unknown) => {
      loading = null; // let a later call try again
      throw cause;
    },
  );
  return loading;
}

/** Adds `sheet` to the adopted stylesheets of `root` unless it is there already. */
function adopt(root: Document | ShadowRoot, sheet: CSSStyleSheet): void {
  if (!root.adoptedStyleSheets.includes(sheet)) root.adoptedStyleSheets = [...root.adoptedStyleSheets, sheet];
}

/**
 * Loads KaTeX (once) and makes its styles apply where `element` lives; resolves to a renderer.
 * Errors in a formula are shown in place (throwOnError false), never thrown.
 */
async function loadMathRenderer(element: HTMLElement): Promise<MathRenderer> {
  const { katex, sheet, fonts } = await loadKatex();
  const root = element.getRootNode();
  if (root instanceof ShadowRoot) {
    adopt(root, sheet);
    adopt(element.ownerDocument, fonts);
  } else {
    adopt(element.ownerDocument, sheet);
  }
  return {
    render(target, tex, display) {
      katex.render(tex, target, { displayMode: display, throwOnError: false, output: 'htmlAndMathml' });
    },
  };
}

/** Where a view's KaTeX is: not asked for yet, on its way, there, or not loadable. */
export type MathState = 'idle' | 'loading' | 'ready' | 'failed';

/** What a formula shows until KaTeX is there (never raw TeX). */
const LOADING_TEXT = '…';

/**
 * KaTeX for one view, loaded the first time the view asks for it (`load`): until it is there, and
 * when it cannot be loaded, `typeset` shows a placeholder.
 */
export class MathLoader {
  #state: MathState = 'idle';
  #renderer: MathRenderer | null = null;

  get state(): MathState {
    return this.#state;
  }

  /**
   * Loads KaTeX where `element` lives, the first time it is called: `ready` runs once it is there
   * (for the view to typeset again), `failed` with the error's message when it cannot be loaded.
   */
  load(element: HTMLElement, ready: () => void, failed: (reason: string) => void): void {
    if (this.#state !== 'idle') return;
    this.#state = 'loading';
    loadMathRenderer(element).then(
      (renderer) => {
        this.#renderer = renderer;
        this.#state = 'ready';
        ready();
      },
      (cause: unknown) => {
        this.#state = 'failed';
        failed(cause instanceof Error ? cause.message : String(cause));
      },
    );
  }

  /** Typesets `tex` into `target`, or shows the placeholder while KaTeX is not there. */
  typeset(target: HTMLElement, tex: string, display: boolean): void {
    if (this.#renderer === null) {
      target.textContent = LOADING_TEXT;
      target.classList.add('is-loading');
    } else {
      target.classList.remove('is-loading');
      this.#renderer.render(target, tex, display);
    }
  }
}
