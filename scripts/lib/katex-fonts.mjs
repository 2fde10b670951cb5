/**
 * KaTeX's stylesheet lists each font three times, `url(….woff2) format("woff2"), url(….woff)
 * format("woff"), url(….ttf) format("truetype")`: every browser that runs WebAssembly reads
 * woff2, so the two fallbacks are never fetched. `woff2FontsOnly()` is a Vite plugin that takes
 * them out of KaTeX's stylesheet, so a build carries (and a package ships) the woff2 files alone.
 * Used by scripts/build-package.mjs and scripts/build-widget.mjs.
 */

/** A fallback after woff2 in KaTeX's `src:` lists, e.g. `,url(fonts/KaTeX_Main-Bold.woff) format("woff")`. */
const FONT_FALLBACK = /,\s*url\([^)]*\.(?:woff|ttf)\)\s*format\(["'](?:woff|truetype)["']\)/g;
const KATEX_STYLESHEET = /katex(?:\.min)?\.css/;

/** KaTeX's stylesheet `code` (module `id`) without its woff and ttf fallbacks; null for any other module. */
export function withoutFontFallbacks(code, id) {
  return KATEX_STYLESHEET.test(id) ? code.replace(FONT_FALLBACK, '') : null;
}

/** The Vite plugin: applies withoutFontFallbacks before Vite reads the stylesheet's url()s. */
export function woff2FontsOnly() {
  return { name: 'spline-lab:woff2-fonts-only', enforce: 'pre', transform: withoutFontFallbacks };
}
