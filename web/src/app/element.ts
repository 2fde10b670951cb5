/**
 * `<spline-lab>`: the whole app as a custom element, for course pages.
 *
 *   <script type="module" src="https://example.org/spline-lab/spline-lab.js"></script>
 *   <spline-lab points="0,0 1,2 3,1 4,3" method="cardinal" tension="0.5" panels="points,coefficients"></spline-lab>
 *
 * The attributes are the settings of a link (url.ts's SETTING_NAMES), with points separated by
 * spaces, plus `locked`, which fixes method, parametrization and closed for an exercise,
 * `welcome="false"`, which hides the help line, and `lang`; `panels=""` leaves out the side column
 * (the canvas alone, for a slide). `exercise="kind,seed,attempts"` asks an exercise
 * (state/exercise.ts), whose results leave the element as `spline-lab:result` events. Attributes that cannot be read are named in a
 * notice and the default curve is shown. Changing an attribute later applies it to the current
 * state (removing one resets the element to what its attributes say).
 *
 * The page's API (packaging/npm/README.md documents it for course authors):
 *   element.state             the curve's settings (SplineLabSettings: the Jupyter widget's
 *                             traits, state/traits.ts), or null before the core has loaded and
 *                             while an exercise is open (its settings can be its answer)
 *   element.state = {...}     applies some of them, validated as a link's settings are; a value
 *                             refused throws an Error with the sentence, and the curve is unchanged
 *   'spline-lab:change'       a CustomEvent<SplineLabChange> once an edit has settled (no pointer
 *                             pressed and no change for CHANGE_SETTLE_MS: a drag sends one), when the settings differ
 *                             from those last sent or set by the page; none while an exercise is open
 *   'spline-lab:result'       a CustomEvent<ExerciseResult> after each graded attempt
 *   'spline-lab:assignment'   with `assignment="coefficient,7,2;slope,12,2"` (state/assignment.ts), a
 *                             CustomEvent<AssignmentResult> after each graded attempt of an item:
 *                             every item's result and the weighted score
 *
 * Each element has its own shadow root (the app's stylesheets adopted there, so that neither the
 * page's styles nor ours cross it), its own store and frame loop, and is destroyed when it
 * leaves the document: several on one page are independent. It keeps its state when it leaves:
 * inserted again, it mounts a new app, with one frame loop again, around the state it had, plus
 * the attributes changed meanwhile. It also keeps it in session storage, per page and element
 * (state/storage.ts: the page's path and the element's id or index), whenever an edit settles
 * and when it leaves: a static site's instant navigation (MkDocs Material's) replaces the page's
 * content and, coming back, makes a new element, which starts from the kept state if its
 * attributes are those it was kept with. Each is a region landmark named "Spline Lab", numbered in document order
 * when the page has more than one, so that a screen reader's list of landmarks tells them apart.
 */

import { loadSplineCore, type SplineCore } from '../core';
import { english, isLanguageLoaded, type Language, type Translator, translatorFor } from '../messages';
import type { AssignmentResult } from '../state/assignment';
import { type ElementStorage, elementStorageKey, keptElementState, keptHashFor, openElementStorage } from '../state/element-storage';
import { type ExerciseResult, exerciseIsOpen } from '../state/exercise';
import { DEFAULT_STATE, type EditorState } from '../state/state';
import { applyTraits, type CurveTraits, traitsOf } from '../state/traits';
import { type DecodeResult, decodeHash, decodeSettings, encodeHash, SETTING_NAMES } from '../state/url';
import { showNotice } from '../ui/notice';
import { ELEMENT_SCRIPT, WELCOME_PARAMETER, welcomeAllowed } from '../ui/share-links';
import { languageFor, loadWords, missingLanguageText } from './language';
import { mountSplineLab, type SplineLab } from './mount';
import { adoptStyles } from './styles';
import { hooksInstalled } from './test-hook';
import { APP_VIEWS } from './views';

export type { AssignmentResult } from '../state/assignment';
export type { ExerciseResult } from '../state/exercise';

/**
 * The curve's settings, as `element.state` reads and sets them and `spline-lab:change` sends them:
 * the names of the Jupyter widget's traits (`end_slopes`, `knot_shapes`), values as JSON.
 */
export type SplineLabSettings = CurveTraits;

/** The detail of `spline-lab:change`. */
export interface SplineLabChange {
  readonly settings: SplineLabSettings;
}

/** The event sent once an edit has settled. */
export const CHANGE_EVENT_TYPE = 'spline-lab:change';
/** How long the state must stay unchanged, with no pointer pressed in the element, before an edit counts as settled. */
export const CHANGE_SETTLE_MS = 250;

export const ELEMENT_NAME = 'spline-lab';
const LOCKED_ATTRIBUTE = 'locked';
/** The language of the element's words (app/language.ts); the browser's when absent. */
const LANGUAGE_ATTRIBUTE = 'lang';
/** `welcome="false"`: no help line (ui/share-links.ts's welcomeAllowed), e.g. on a course page. */
const WELCOME_ATTRIBUTE = WELCOME_PARAMETER;
/** The panels' attribute, whose empty value also leaves out the side column. */
const PANELS_ATTRIBUTE = 'panels';
const NO_SIDE_COLUMN = 'none';
/** The attributes fixed when the app is mounted: changing one mounts it again around its state. */
const MOUNT_ATTRIBUTES: readonly string[] = [LOCKED_ATTRIBUTE, LANGUAGE_ATTRIBUTE, WELCOME_ATTRIBUTE];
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

/** The settings of `state` as JSON, for comparing what was reported with what is. */
function reportedSettings(state: EditorState): string {
  return JSON.stringify(traitsOf(state));
}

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
  static readonly observedAttributes: readonly string[] = [...SETTING_NAMES, ...MOUNT_ATTRIBUTES];

  readonly #container: HTMLElement;
  #lab: SplineLab | null = null;
  #core: SplineCore | null = null;
  /** Counts connections, so that a mount that finishes after a disconnect is dropped. */
  #connection = 0;
  /** Attributes changed since the state last took them (applied together in a microtask). */
  readonly #changed = new Set<string>();
  /** The state the element had when it left the document, or that the page set before it mounted (else null). */
  #kept: EditorState | null = null;
  /** The settings last sent in a change event or set by the page, as JSON: what a settled edit is compared with. */
  #reported = '';
  /** The timer of the edit's settling (null when none is waiting). */
  #settling: ReturnType<typeof setTimeout> | null = null;
  #unsubscribe: (() => void) | null = null;
  /** Whether a pointer is pressed inside the element (a drag): an edit settles only after it is released. */
  #pressing = false;
  /** Where the state is kept for this page and element (opened when the element mounts). */
  #storage: ElementStorage | null = null;
  /** The attributes the kept state belongs to, as text. */
  #keptAttributes = '';

  constructor() {
    super();
    const shadow = this.attachShadow({ mode: 'open' });
    adoptStyles(shadow);
    this.#container = document.createElement('div');
    this.#container.className = 'spline-lab';
    this.#container.setAttribute('role', 'region');
    shadow.append(this.#container);
    shadow.addEventListener('keydown', keepKeysInside);
    shadow.addEventListener('pointerdown', () => {
      this.#pressing = true;
    });
    for (const released of ['pointerup', 'pointercancel'] as const) {
      shadow.addEventListener(released, () => {
        this.#pressing = false;
        this.#settleLater();
      });
    }
  }

  /**
   * The element's mounted app (null until the core has loaded, and after disconnection). While an
   * exercise is in it, null too: its state and solution hold the answer key and the hidden
   * settings (the dev server's and the tests' builds keep it, test-hook.ts).
   * @internal the app's own state and frames, for the repository's tests: not in the package's declarations
   */
  get lab(): SplineLab | null {
    if (this.#lab === null || (this.#lab.store.state.exercise !== null && !hooksInstalled())) return null;
    return this.#lab;
  }

  /**
   * The curve's settings, or null before the core has loaded and while an exercise is open.
   * Setting it applies the settings given (the others keep their values), validated as a link's:
   * a value refused throws an Error whose message names it, and nothing changes.
   */
  get state(): SplineLabSettings | null {
    const state = this.#lab?.store.state ?? null;
    return state === null || exerciseIsOpen(state.exercise) ? null : traitsOf(state);
  }

  set state(settings: Partial<SplineLabSettings>) {
    const t = this.#translator();
    const current = this.#lab?.store.state ?? this.#kept ?? this.#attributeState();
    if (exerciseIsOpen(current.exercise)) throw new Error(t('element.settingsDuringExercise'));
    const result = applyTraits(current, settings);
    if (!result.ok) throw new Error(t('element.settingsRejected', { reason: result.reason }));
    if (this.#lab === null) {
      this.#kept = result.state; // mounted with it
      return;
    }
    this.#lab.store.update(() => result.state);
    this.#reported = reportedSettings(this.#lab.store.state);
  }

  connectedCallback(): void {
    const connection = ++this.#connection;
    this.#nameLandmarks();
    // The element's language is fetched beside the core when it is not English (the only one in the script).
    Promise.all([loadSplineCore(), loadWords(this.#language())]).then(
      ([core, { missing }]) => {
        if (connection !== this.#connection || !this.isConnected) return;
        if (this.#kept !== null) {
          this.#openStorage();
          this.#mount(this.#kept, core);
          if (this.#changed.size > 0) this.#applyChanges();
        } else this.#mount(this.#storedState() ?? this.#attributeState(true), core);
        this.#sayIfMissing(missing);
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
    if (this.#lab !== null) {
      this.#kept = this.#lab.store.state;
      this.#keep(this.#kept);
    }
    this.#unmount();
  }

  /** The state kept in this page's and element's storage for the element's attributes, if any is and it reads as a link would. */
  #storedState(): EditorState | null {
    const hash = keptHashFor(this.#openStorage().load(), this.#keptAttributes);
    if (hash === null) return null;
    const kept = decodeHash(hash);
    return kept.ok ? kept.state : null;
  }

  /** This page's and element's storage, opened the first time, keyed by where the element is then, with the attributes it has then. */
  #openStorage(): ElementStorage {
    if (this.#storage === null) {
      const elements = [...document.querySelectorAll(ELEMENT_NAME)];
      const place = this.id !== '' ? this.id : String(elements.indexOf(this));
      this.#storage = openElementStorage(elementStorageKey(location.pathname, place));
      this.#keptAttributes = JSON.stringify(this.#settings(SETTING_NAMES));
    }
    return this.#storage;
  }

  /** Keeps `state` in this page's and element's storage (when an edit settles, and when the element leaves). */
  #keep(state: EditorState): void {
    this.#storage?.save(keptElementState(this.#keptAttributes, encodeHash(state)));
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
    this.#showSideColumn();
    const addresses = { page: APP_DIRECTORY?.href ?? document.baseURI, appDirectory: APP_DIRECTORY?.href ?? null };
    const lab = mountSplineLab(this.#container, {
      core,
      state,
      views: APP_VIEWS,
      locked: this.hasAttribute(LOCKED_ATTRIBUTE),
      welcome: welcomeAllowed(this.getAttribute(WELCOME_ATTRIBUTE)),
      addresses,
      language: this.#translator().language,
    });
    this.#lab = lab;
    this.#reported = reportedSettings(lab.store.state);
    this.#unsubscribe = lab.store.subscribe(() => this.#settleLater());
  }

  /** (Re)starts the wait after which the edit has settled. */
  #settleLater(): void {
    if (this.#lab === null) return;
    if (this.#settling !== null) clearTimeout(this.#settling);
    this.#settling = setTimeout(() => this.#settled(), CHANGE_SETTLE_MS);
  }

  /** Takes the app down (its frame loop, its views, a settling edit's timer). */
  #unmount(): void {
    if (this.#settling !== null) clearTimeout(this.#settling);
    this.#settling = null;
    this.#unsubscribe?.();
    this.#unsubscribe = null;
    this.#lab?.destroy();
    this.#lab = null;
  }

  /** An edit has settled: sends `spline-lab:change` if the settings differ from those last reported, unless an exercise is open. */
  #settled(): void {
    this.#settling = null;
    if (this.#pressing) return; // the release starts the wait again
    const state = this.#lab?.store.state;
    if (state === undefined) return;
    this.#keep(state);
    if (exerciseIsOpen(state.exercise)) return;
    const reported = reportedSettings(state);
    if (reported === this.#reported) return;
    this.#reported = reported;
    const detail: SplineLabChange = { settings: traitsOf(state) };
    this.dispatchEvent(new CustomEvent(CHANGE_EVENT_TYPE, { detail, bubbles: true, composed: true }));
  }

  /**
   * `panels=""` (the attribute given, and empty) asks for the canvas alone, as on a slide: the app
   * is laid out without its side column (app/layout.css, data-side="none"). A student who closes
   * every panel of an element without it keeps the column and its headings.
   */
  #showSideColumn(): void {
    const none = this.getAttribute(PANELS_ATTRIBUTE)?.trim() === '';
    if (none) this.#container.dataset.side = NO_SIDE_COLUMN;
    else delete this.#container.dataset.side;
  }

  /** The element's language: its `lang` attribute's, else the browser's (app/language.ts). */
  #language(): Language {
    return languageFor(this.getAttribute(LANGUAGE_ATTRIBUTE));
  }

  /** The words of the element's language, or English while (or when) its catalogue cannot be had. */
  #translator(): Translator {
    const language = this.#language();
    return isLanguageLoaded(language) ? translatorFor(language) : english;
  }

  /** Says in a notice that the words of `missing` (when not null) could not be fetched. */
  #sayIfMissing(missing: Language | null): void {
    if (missing === null) return;
    const t = this.#translator();
    showNotice(t, this.#container, missingLanguageText(t, missing));
  }

  /** The state the attributes describe; the default state if they cannot be read (named in a notice when `notify`). */
  #attributeState(notify = false): EditorState {
    const result = this.#decodeAll();
    if (result.ok) return result.state;
    const t = this.#translator();
    if (notify) showNotice(t, this.#container, t('element.attributesRejected', { reason: result.reason }));
    return DEFAULT_STATE;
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
    const settings = changed.filter((name) => !MOUNT_ATTRIBUTES.includes(name));
    if (settings.length > 0) {
      const removed = settings.some((name) => !this.hasAttribute(name));
      const result = removed ? this.#decodeAll() : decodeSettings(this.#settings(settings), state);
      if (result.ok) state = result.state;
      else {
        const t = this.#translator();
        showNotice(t, this.#container, t('element.newAttributesRejected', { reason: result.reason }));
      }
    }
    if (changed.includes(PANELS_ATTRIBUTE)) this.#showSideColumn();
    if (changed.some((name) => MOUNT_ATTRIBUTES.includes(name))) {
      // `locked`, `lang` and `welcome` are fixed when the app is mounted: mount it again around the
      // state, once a new language's words have been fetched (the app goes on in the old one meanwhile).
      if (state !== lab.store.state) lab.store.update(() => state);
      const connection = this.#connection;
      void loadWords(this.#language()).then(({ missing }) => {
        const current = this.#lab;
        if (connection !== this.#connection || current === null) return;
        const kept = current.store.state;
        this.#unmount();
        this.#mount(kept, core);
        this.#sayIfMissing(missing);
      });
    } else if (state !== lab.store.state) {
      lab.store.update(() => state);
      this.#reported = reportedSettings(lab.store.state);
    }
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'spline-lab': SplineLabElement;
  }
  /** The element's events, so that `addEventListener('spline-lab:result', (event) => event.detail…)` is typed. */
  interface HTMLElementEventMap {
    'spline-lab:change': CustomEvent<SplineLabChange>;
    'spline-lab:result': CustomEvent<ExerciseResult>;
    'spline-lab:assignment': CustomEvent<AssignmentResult>;
  }
}

if (customElements.get(ELEMENT_NAME) === undefined) customElements.define(ELEMENT_NAME, SplineLabElement);
