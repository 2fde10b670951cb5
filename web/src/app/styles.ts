/**
 * The app's styles as constructable stylesheets: every .css file under web/src (one beside each
 * module that needs it), adopted by a document or a shadow root. Constructable stylesheets need
 * no <style> element, so they pass the Content-Security-Policy `style-src 'self'`.
 *
 * The first screen's sheets are in the script (FIRST_SCREEN_STYLE_TEXTS); the sheets of the views
 * loaded after the first paint (app/views.ts, lazyView) are a chunk of their own, later-styles.ts,
 * which loadLaterStyles fetches and adds once, before the first of those views is mounted.
 */

/**
 * The first screen's sheets by path, e.g. "../app/layout.css": the app, the shared pieces the
 * first screen uses, and the views of the first screen (the canvas and knot line, the controls,
 * the overlays' row, the help line). The rest, in later-styles.ts (which must name the same
 * files): presentation mode's and print's sheets (a page opened in presentation mode takes its
 * large type with the later views, right after the first paint), every other folder of views/,
 * the panels' shell (view/) and the pieces only the later views use (the system's table, the ū slider).
 */
const FIRST_SCREEN_STYLE_TEXTS = import.meta.glob<string>(
  [
    '../app/*.css',
    '!../app/presentation.css',
    '!../app/print.css',
    '../ui/*.css',
    '!../ui/system-table.css',
    '!../ui/ubar-slider.css',
    '../views/canvas/*.css',
    '../views/controls/*.css',
    '../views/overlays/*.css',
    '../views/welcome/*.css',
  ],
  { query: '?inline', import: 'default', eager: true },
);

/**
 * The sheets in a fixed order: layout.css (the palette and the grid) first, then the others by
 * path, so that the modules' own sheets may override it; the later views' sheets follow, by path,
 * once loaded. Built once: a constructed sheet can be adopted by any number of roots of this document.
 */
let sheets: readonly CSSStyleSheet[] | null = null;
/** The later views' sheets, once later-styles.ts has arrived. */
let laterSheets: readonly CSSStyleSheet[] = [];
let loadingLater: Promise<void> | null = null;

/** The sheet that comes first. */
const LAYOUT_SHEET = '../app/layout.css';

/** Constructed sheets of `texts` (by path), layout.css first, then by path. */
function sheetsOf(texts: Readonly<Record<string, string>>): readonly CSSStyleSheet[] {
  return Object.keys(texts)
    .sort((a, b) => Number(b === LAYOUT_SHEET) - Number(a === LAYOUT_SHEET) || (a < b ? -1 : a > b ? 1 : 0))
    .map((path) => {
      const sheet = new CSSStyleSheet();
      sheet.replaceSync(texts[path] ?? '');
      return sheet;
    });
}

function appSheets(): readonly CSSStyleSheet[] {
  sheets ??= sheetsOf(FIRST_SCREEN_STYLE_TEXTS);
  return [...sheets, ...laterSheets];
}

/** Adds the app's stylesheets loaded so far to `root` (once; other adopted sheets are kept). */
export function adoptStyles(root: Document | ShadowRoot): void {
  const adopted = root.adoptedStyleSheets;
  const missing = appSheets().filter((sheet) => !adopted.includes(sheet));
  if (missing.length > 0) root.adoptedStyleSheets = [...adopted, ...missing];
}

/**
 * Fetches the later views' sheets once (a failure lets a later call try again); adoptStyles then
 * adopts them too, into each root that asks again.
 */
export function loadLaterStyles(): Promise<void> {
  loadingLater ??= import('./later-styles').then(
    (module) => {
      laterSheets = sheetsOf(module.LATER_STYLE_TEXTS);
    },
    (cause: unknown) => {
      loadingLater = null;
      throw cause;
    },
  );
  return loadingLater;
}
