/**
 * Typesetting with KaTeX, loaded on first use (a dynamic import), so that a visit that never opens
 * the stepper does not download it. KaTeX's stylesheet is bundled by Vite (its fonts become
 * files next to the app) and adopted as a constructable stylesheet, which the CSP's
 * style-src 'self' allows: into the document (fonts declared in a shadow root are ignored) and
 * into the shadow root the stepper lives in, if any.
 */
import type katexModule from 'katex';

type Katex = typeof katexModule;

/** Renders TeX (built by ./tex.ts from our templates) into an element. */
export interface MathRenderer {
  render(element: HTMLElement, tex: string, display: boolean): void;
}

/** KaTeX and its stylesheet, loaded once per page (they hold no state of any app instance). */
let loading: Promise<{ readonly katex: Katex; readonly sheet: CSSStyleSheet }> | null = null;

function loadKatex(): Promise<{ readonly katex: Katex; readonly sheet: CSSStyleSheet }> {
  loading ??= Promise.all([import('katex'), import('katex/dist/katex.min.css?inline')]).then(([katex, css]) => {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(css.default);
    return { katex: katex.default, sheet };
  });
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
export async function loadMathRenderer(element: HTMLElement): Promise<MathRenderer> {
  const { katex, sheet } = await loadKatex();
  const root = element.getRootNode();
  adopt(element.ownerDocument, sheet);
  if (root instanceof ShadowRoot) adopt(root, sheet);
  return {
    render(target, tex, display) {
      katex.render(tex, target, { displayMode: display, throwOnError: false, output: 'htmlAndMathml' });
    },
  };
}
