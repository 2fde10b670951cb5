/**
 * The sheets of the views loaded after the first paint (app/views.ts, lazyView), by path: a chunk
 * of their own, fetched by styles.ts's loadLaterStyles. Every folder of views/ that styles.ts's
 * first screen does not name.
 */
export const LATER_STYLE_TEXTS = import.meta.glob<string>(
  ['../views/*/*.css', '!../views/canvas/*.css', '!../views/controls/*.css', '!../views/overlays/*.css', '!../views/welcome/*.css'],
  { query: '?inline', import: 'default', eager: true },
);
