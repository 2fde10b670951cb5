/**
 * `<spline-lab>`: the whole app as a custom element, for course pages.
 *
 *   <script type="module" src="https://example.org/spline-lab/spline-lab.js"></script>
 *   <spline-lab points="0,0 1,2 3,1 4,3" method="cardinal" tension="0.5" panels="points,coefficients"></spline-lab>
 *
 * The attributes are the settings of a link (url.ts: points, method, end, end-slopes, tension,
 * parametrization, alpha, knots, closed, panels, step, selected-point, selected-interval,
 * overlays, compare, exercise), with points separated by spaces, plus `locked`, which fixes
 * method, parametrization and closed for an exercise. `exercise="kind,seed,attempts"` asks an
 * exercise (state/exercise.ts), whose results leave the element as `spline-lab:result` events. Attributes that cannot be read are named in a
 * notice and the default curve is shown. Changing an attribute later applies it to the current
 * state (removing one resets the element to what its attributes say).
 *
 * Each element has its own shadow root (the app's stylesheets adopted there, so that neither the
 * page's styles nor ours cross it), its own store and frame loop, and is destroyed when it
 * leaves the document: several on one page are independent. It keeps its state when it leaves:
 * inserted again (a static site's instant navigation moves it out of the page and back), it
 * mounts a new app, with one frame loop again, around the state it had, plus the attributes
 * changed meanwhile. Each is a region landmark named "Spline Lab", numbered in document order
 * when the page has more than one, so that a screen reader's list of landmarks tells them apart.
 */

import { loadSplineCore, type SplineCore } from '../core';
import { type Translator, translatorFor } from '../messages';
import type { ExerciseResult } from '../state/exercise';
import { DEFAULT_STATE, type EditorState } from '../state/state';
import { type DecodeResult, decodeSettings, SETTING_NAMES } from '../state/url';
import { showNotice } from '../ui/notice';
import { ELEMENT_SCRIPT } from '../ui/share-links';
import { languageFor } from './language';
import { mountSplineLab, type SplineLab } from './mount';
import { adoptStyles } from './styles';
import { APP_VIEWS } from './views';

export type { ExerciseResult } from '../state/exercise';

export const ELEMENT_NAME = 'spline-lab';
const LOCKED_ATTRIBUTE = 'locked';
/** The language of the element's words (app/language.ts); the browser's when absent. */
const LANGUAGE_ATTRIBUTE = 'lang';
const LANDMARK_NAME = 'Spline Lab';

/**
 * The app's directory (index.html, embed.html beside spline-lab.js), or null where there is none.
 * The package's spline-lab.js lies beside the app's pages, so when this module is that file (a CDN
 * path, a copy of the package or of dist/), its directory is the app's; bundled into a course
 * site (Vite, esbuild, Rollup) the module is part of one of the site's own chunks, beside which
 * there is no app, and the Share panel offers no iframe or element snippet. Under the dev server
 * this module is web/src/app/element.ts, two levels below web/.
 *
 * The module's URL is passed as a value: bundlers rewrite `new URL('literal', import.meta.url)`
 * as an asset's address (Vite turned './' into the package's entry inlined as a data: URL, against
 * which nothing resolves, and the element never mounted).
 */
function appDirectoryOf(moduleUrl: string, development: boolean): URL | null {
  try {
    if (development) return new URL('../../', moduleUrl);
    const module = new URL(moduleUrl);
    return module.pathname.endsWith(`/${ELEMENT_SCRIPT}`) ? new URL('.', module) : null;
  } catch {
    return null; // a module URL that is no base (data:, blob:)
  }
}

const APP_DIRECTORY = appDirectoryOf(import.meta.url, import.meta.env.DEV);

/**
 * A key typed into one of the app's form fields, or one the app handled (it prevented the
 * default), goes no further than the element. The host page sees only the element as the key's
 * target (its shadow root hides the field), so its own shortcuts could not tell that a field has
 * the focus: reveal.js would change the slide on an arrow key in a number field.
 */
function keepKeysInside(event: Event): void {
  const target = event.composedPath()[0];
  const inField = target instanceof HTMLInputElement || target instanceof HTMLSelectElement || target instanceof HTMLTextAreaElement;
  if (inField || event.defaultPrevented) event.stopPropagation();
}

export class SplineLabElement extends HTMLElement {
  static readonly observedAttributes: readonly string[] = [...SETTING_NAMES, LOCKED_ATTRIBUTE, LANGUAGE_ATTRIBUTE];

  readonly #container: HTMLElement;
  #lab: SplineLab | null = null;
  #core: SplineCore | null = null;
  /** Counts connections, so that a mount that finishes after a disconnect is dropped. */
  #connection = 0;
  /** Attributes changed since the state last took them (applied together in a microtask). */
  readonly #changed = new Set<string>();
  /** The state the element had when it left the document (null before it first mounted). */
  #kept: EditorState | null = null;

  constructor() {
    super();
    const shadow = this.attachShadow({ mode: 'open' });
    adoptStyles(shadow);
    this.#container = document.createElement('div');
    this.#container.className = 'spline-lab';
    this.#container.setAttribute('role', 'region');
    shadow.append(this.#container);
    shadow.addEventListener('keydown', keepKeysInside);
  }

  /**
   * The element's mounted app (null until the core has loaded, and after disconnection).
   * @internal the app's own state and frames, for the repository's tests: not in the package's declarations
   */
  get lab(): SplineLab | null {
    return this.#lab;
  }

  connectedCallback(): void {
    const connection = ++this.#connection;
    this.#nameLandmarks();
    loadSplineCore().then(
      (core) => {
        if (connection !== this.#connection || !this.isConnected) return;
        if (this.#kept !== null) {
          this.#mount(this.#kept, core);
          if (this.#changed.size > 0) this.#applyChanges();
          return;
        }
        const result = this.#decodeAll();
        const t = this.#translator();
        if (!result.ok) showNotice(t, this.#container, t('element.attributesRejected', { reason: result.reason }));
        this.#mount(result.ok ? result.state : DEFAULT_STATE, core);
      },
      (cause: unknown) => {
        if (connection !== this.#connection) return;
        const reason = cause instanceof Error ? cause.message : String(cause);
        const t = this.#translator();
        showNotice(t, this.#container, t('element.coreDidNotLoad', { reason }));
      },
    );
  }

  /** Names every connected element's landmark by its place in the document (renumbering the others too). */
  #nameLandmarks(): void {
    const elements = [...document.querySelectorAll(ELEMENT_NAME)].filter((candidate) => candidate instanceof SplineLabElement);
    elements.forEach((candidate, index) => {
      const name = elements.length === 1 ? LANDMARK_NAME : `${LANDMARK_NAME} ${index + 1}`;
      candidate.#container.setAttribute('aria-label', name);
    });
  }

  disconnectedCallback(): void {
    this.#connection++;
    if (this.#lab !== null) this.#kept = this.#lab.store.state;
    this.#lab?.destroy();
    this.#lab = null;
  }

  attributeChangedCallback(name: string, previous: string | null, value: string | null): void {
    if (previous === value) return;
    // Out of the document, the change waits for the next mount (connectedCallback applies it).
    if (this.#lab === null) {
      if (this.#kept !== null) this.#changed.add(name);
      return;
    }
    if (this.#changed.size === 0) queueMicrotask(() => this.#applyChanges());
    this.#changed.add(name);
  }

  #mount(state: EditorState, core: SplineCore): void {
    this.#core = core;
    const addresses = { page: APP_DIRECTORY?.href ?? document.baseURI, appDirectory: APP_DIRECTORY?.href ?? null };
    this.#lab = mountSplineLab(this.#container, {
      core,
      state,
      views: APP_VIEWS,
      locked: this.hasAttribute(LOCKED_ATTRIBUTE),
      addresses,
      language: this.#translator().language,
    });
  }

  /** The words of the element's language: its `lang` attribute's, else the browser's. */
  #translator(): Translator {
    return translatorFor(languageFor(this.getAttribute(LANGUAGE_ATTRIBUTE)));
  }

  /** The state the attributes describe, on the default state. */
  #decodeAll(): DecodeResult {
    return decodeSettings(this.#settings(SETTING_NAMES), DEFAULT_STATE);
  }

  /** The present attributes among `names`, as settings. */
  #settings(names: Iterable<string>): [string, string][] {
    const settings: [string, string][] = [];
    for (const name of names) {
      const value = this.getAttribute(name);
      if (value !== null) settings.push([name, value]);
    }
    return settings;
  }

  #applyChanges(): void {
    const lab = this.#lab;
    const core = this.#core;
    if (lab === null || core === null) return; // kept for the next mount
    const changed = [...this.#changed];
    this.#changed.clear();
    let state = lab.store.state;
    const settings = changed.filter((name) => name !== LOCKED_ATTRIBUTE && name !== LANGUAGE_ATTRIBUTE);
    if (settings.length > 0) {
      const removed = settings.some((name) => !this.hasAttribute(name));
      const result = removed ? this.#decodeAll() : decodeSettings(this.#settings(settings), state);
      if (result.ok) state = result.state;
      else {
        const t = this.#translator();
        showNotice(t, this.#container, t('element.newAttributesRejected', { reason: result.reason }));
      }
    }
    if (changed.includes(LOCKED_ATTRIBUTE) || changed.includes(LANGUAGE_ATTRIBUTE)) {
      // `locked` and `lang` are fixed when the app is mounted: mount it again around the state.
      lab.destroy();
      this.#mount(state, core);
    } else if (state !== lab.store.state) {
      lab.store.update(() => state);
    }
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'spline-lab': SplineLabElement;
  }
  /** The element's events, so that `addEventListener('spline-lab:result', (event) => event.detail…)` is typed. */
  interface HTMLElementEventMap {
    'spline-lab:result': CustomEvent<ExerciseResult>;
  }
}

if (customElements.get(ELEMENT_NAME) === undefined) customElements.define(ELEMENT_NAME, SplineLabElement);
