/**
 * The app's styles as constructable stylesheets: every .css file under web/src (one beside each
 * module that needs it), adopted by a document or a shadow root. Constructable stylesheets need
 * no <style> element, so they pass the Content-Security-Policy `style-src 'self'`.
 */

/** Each stylesheet's text by its path, e.g. "../app/layout.css" or "../canvas/canvas.css". */
const STYLE_TEXTS = import.meta.glob<string>('../**/*.css', { query: '?inline', import: 'default', eager: true });

/**
 * The sheets in a fixed order: by path, so that ../app/layout.css (the palette and the grid)
 * comes before the modules' own sheets, which may override it. Built once: a constructed sheet can be
 * adopted by any number of roots of this document.
 */
let sheets: readonly CSSStyleSheet[] | null = null;

function appSheets(): readonly CSSStyleSheet[] {
  sheets ??= Object.keys(STYLE_TEXTS)
    .sort()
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
