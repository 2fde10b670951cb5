/**
 * The sheets of the views loaded after the first paint (app/views.ts, lazyView), by path: a chunk
 * of their own, fetched by styles.ts's loadLaterStyles. Every sheet that styles.ts's first screen
 * does not name: presentation mode's and print's, the panels' shell, the pieces only the later views use, and every folder of
 * views/ but the first screen's.
 */
export const LATER_STYLE_TEXTS = import.meta.glob<string>(
  [
    '../app/presentation.css',
    '../app/print.css',
    '../view/*.css',
    '../ui/system-table.css',
    '../ui/ubar-slider.css',
    '../views/*/*.css',
    '!../views/canvas/*.css',
    '!../views/controls/*.css',
    '!../views/overlays/*.css',
    '!../views/welcome/*.css',
  ],
  { query: '?inline', import: 'default', eager: true },
);
