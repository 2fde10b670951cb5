/**
 * The colours of the canvas and its overlays, read from the app's CSS custom properties
 * (app/layout.css), and a watch on the colour scheme so that a view that keeps its palette can
 * read it again.
 */

/** The colours of the canvas, read from the app's CSS custom properties (app/layout.css). */
export interface Palette {
  readonly background: string;
  readonly grid: string;
  readonly axis: string;
  readonly label: string;
  readonly curve: string;
  readonly point: string;
  readonly tangent: string;
  readonly selection: string;
  readonly hover: string;
  readonly error: string;
}

/** Each palette colour's custom property, and the colour used when the property is not set. */
const PALETTE_PROPERTIES: Readonly<Record<keyof Palette, readonly [property: string, fallback: string]>> = {
  background: ['--sl-bg', '#ffffff'],
  grid: ['--sl-grid', '#eceef2'],
  axis: ['--sl-axis', '#b4bac4'],
  label: ['--sl-muted', '#5a606b'],
  curve: ['--sl-curve', '#0072b2'],
  point: ['--sl-point', '#1b1d21'],
  tangent: ['--sl-tangent', '#009e73'],
  selection: ['--sl-selection', '#cc79a7'],
  hover: ['--sl-hover', '#56b4e9'],
  error: ['--sl-error', '#d55e00'],
};

/** app/layout.css switches the palette on this media query. */
const DARK_SCHEME_QUERY = '(prefers-color-scheme: dark)';

/**
 * Calls `onChange` when the colour scheme (light or dark) changes, so that a view that keeps its
 * palette can read it again; returns the function that stops watching.
 */
export function watchColourScheme(onChange: () => void): () => void {
  const query = matchMedia(DARK_SCHEME_QUERY);
  query.addEventListener('change', onChange);
  return () => query.removeEventListener('change', onChange);
}

export function readPalette(element: Element): Palette {
  const style = getComputedStyle(element);
  const entries = Object.entries(PALETTE_PROPERTIES).map(([name, [property, fallback]]) => {
    const value = style.getPropertyValue(property).trim();
    return [name, value === '' ? fallback : value];
  });
  return Object.fromEntries(entries) as unknown as Palette;
}

export interface OverlayPalette extends Palette {
  /** The second curve of "compare". */
  readonly compare: string;
}

const COMPARE_PROPERTY = '--sl-compare';
const COMPARE_FALLBACK = '#e69f00';

/** The overlay colours, read from the custom properties that apply to `element` (the canvas). */
export function overlayPalette(element: Element): OverlayPalette {
  const compare = getComputedStyle(element).getPropertyValue(COMPARE_PROPERTY).trim();
  return { ...readPalette(element), compare: compare === '' ? COMPARE_FALLBACK : compare };
}
