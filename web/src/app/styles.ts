/**
 * The app's styles as constructable stylesheets: every .css file under web/src (one beside each
 * module that needs it), adopted by a document or a shadow root. Constructable stylesheets need
 * no <style> element, so they pass the Content-Security-Policy `style-src 'self'`.
 */

/** Each stylesheet's text by its path, e.g. "../app/layout.css" or "../views/canvas/canvas.css". */
const STYLE_TEXTS = import.meta.glob<string>('../**/*.css', { query: '?inline', import: 'default', eager: true });

/**
 * The sheets in a fixed order: layout.css (the palette and the grid) first, then the others by
 * path, so that the modules' own sheets may override it. Built once: a constructed sheet can be
 * adopted by any number of roots of this document.
 */
let sheets: readonly CSSStyleSheet[] | null = null;

/** The sheet that comes first. */
const LAYOUT_SHEET = '../app/layout.css';

function appSheets(): readonly CSSStyleSheet[] {
  sheets ??= Object.keys(STYLE_TEXTS)
    .sort((a, b) => Number(b === LAYOUT_SHEET) - Number(a === LAYOUT_SHEET) || (a < b ? -1 : a > b ? 1 : 0))
    .map((path) => {
      const sheet = new CSSStyleSheet();
      sheet.replaceSync(STYLE_TEXTS[path] ?? '');
      return sheet;
    });
  return sheets;
}

/** Adds the app's stylesheets to `root` (once; other adopted sheets are kept). */
export function adoptStyles(root: Document | ShadowRoot): void {
  const adopted = root.adoptedStyleSheets;
  const missing = appSheets().filter((sheet) => !adopted.includes(sheet));
  if (missing.length > 0) root.adoptedStyleSheets = [...adopted, ...missing];
}
