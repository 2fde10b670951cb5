/**
 * The share and export panel: copy a link, an iframe snippet or a `<spline-lab>` snippet of the
 * current state; copy or download the slopes, coefficients or system as CSV, JSON or LaTeX; the
 * canvas as PNG (at the screen's resolution, 2× or 3×), the curve as SVG (for handouts optionally
 * with axes, point labels and tangent handles); code for SciPy or d3; with the B-spline panel in
 * use, the B-spline's tables, its curve and control polygon in the SVG and its SciPy code; make an exercise
 * (./exercise-section.ts); on the standalone page, the student's own curves, "My curves"
 * (./my-curves-section.ts). While an exercise is open the numbers and the code, which hold its
 * answer, are not offered. Texts are made when asked for, from the
 * frame last rendered (exports from its solved state, so they always match the numbers shown).
 * While the disclosure is closed a frame is only kept, not rendered: opening it renders the last.
 *
 * Where the app lives comes from the context's addresses (given by the page, the element or
 * embed.html): the page a link opens, and the directory of embed.html and spline-lab.js (none in
 * the single-file build: then only the link is offered). The PNG is the context's picture.
 */

import type { MessageKey } from '../../messages';
import { exerciseIsOpen } from '../../state/exercise';
import { element, setProperty, setText } from '../../ui/cells';
import { elementSnippet, iframeSnippet, type ShareOptions, shareLink } from '../../ui/share-links';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';
import { AssignmentSection } from './assignment-section';
import { ExerciseSection } from './exercise-section';
import { MyCurvesSection } from './my-curves-section';
import { bsplineNote, bsplineSnippet, chooseD3Curve, d3Snippet, noteText, type Snippet, scipyNote, scipySnippet } from './snippets';
import { curveSvg } from './svg';
import { BSPLINE_TABLE_IDS, type BSplineExport, exportTables, type Table, type TableId, toCsv, toJson, toLatex } from './tables';

/** How long "Copied …" stays in the status line. */
const STATUS_CLEAR_MS = 4000;
/** A blob URL is revoked this long after its download started. */
const REVOKE_DELAY_MS = 1000;

type TableFormat = 'csv' | 'json' | 'latex';
type CodeTarget = 'scipy' | 'd3' | 'scipy-bspline';

const TABLE_FORMATS: readonly (readonly [TableFormat, string, string, string])[] = [
  // format, label, file extension, MIME type
  ['csv', 'CSV', 'csv', 'text/csv'],
  ['json', 'JSON', 'json', 'application/json'],
  ['latex', 'LaTeX', 'tex', 'application/x-tex'],
];

const TABLE_LABELS: Readonly<Record<TableId, MessageKey>> = {
  slopes: 'share.table.slopes',
  coefficients: 'share.table.coefficients',
  bezier: 'share.table.bezier',
  system: 'share.table.system',
  'bspline-knots': 'share.table.bsplineKnots',
  'bspline-control': 'share.table.bsplineControl',
  'bspline-bezier': 'share.table.bsplineBezier',
  'bspline-spans': 'share.table.bsplineSpans',
};

/** What "Copied …" names for each table. */
const TABLE_COPIED: Readonly<Record<TableId, MessageKey>> = {
  slopes: 'share.copied.slopes',
  coefficients: 'share.copied.coefficients',
  bezier: 'share.copied.bezier',
  system: 'share.copied.system',
  'bspline-knots': 'share.copied.bsplineKnots',
  'bspline-control': 'share.copied.bsplineControl',
  'bspline-bezier': 'share.copied.bsplineBezier',
  'bspline-spans': 'share.copied.bsplineSpans',
};

/** The PNG's resolutions: the canvas as the screen shows it, or 2 and 3 device pixels per CSS pixel. */
const PNG_SCALES: readonly (readonly [string, MessageKey])[] = [
  ['screen', 'share.scale.screen'],
  ['2', 'share.scale.2'],
  ['3', 'share.scale.3'],
];
const SCREEN_SCALE = 'screen';

const CODE_TARGETS: readonly (readonly [CodeTarget, string, string])[] = [
  ['scipy', 'SciPy', 'py'],
  ['d3', 'd3-shape', 'js'],
  ['scipy-bspline', 'SciPy BSpline', 'py'],
];

export const createSharePanel: ViewFactory = (root, context) => new SharePanel(root, context);

class SharePanel implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #details: HTMLDetailsElement;
  #frame: Frame | null = null;
  readonly #locked: HTMLInputElement;
  readonly #tableSelect: HTMLSelectElement;
  readonly #systemOption: HTMLOptionElement;
  /** The B-spline's tables and code, offered while the B-spline panel is in use. */
  readonly #bsplineOptions: readonly HTMLOptionElement[];
  readonly #formatSelect: HTMLSelectElement;
  readonly #pngScale: HTMLSelectElement;
  readonly #svgDetails: HTMLInputElement;
  readonly #codeSelect: HTMLSelectElement;
  readonly #codeNote: HTMLElement;
  readonly #staleNote: HTMLElement;
  readonly #status: HTMLElement;
  readonly #fallback: HTMLTextAreaElement;
  readonly #fallbackLabel: HTMLElement;
  readonly #embedButtons: HTMLElement;
  readonly #exerciseSection: ExerciseSection;
  readonly #assignmentSection: AssignmentSection;
  readonly #myCurves: MyCurvesSection | null;
  /** The groups that show the curve's numbers: withheld while an exercise is open. */
  readonly #numberGroups: readonly HTMLElement[];
  #statusTimer: ReturnType<typeof setTimeout> | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    this.#context = context;

    this.#locked = element('input', null);
    this.#locked.type = 'checkbox';
    this.#locked.checked = context.locked;
    // An exercise shares exercises only: its links, like its snippets, keep the lock.
    this.#locked.disabled = context.locked;
    this.#locked.dataset.testid = 'share-locked';
    const { t } = context;
    const copyLink = this.#button(t('share.copyLink'), 'share-link', () => this.#copy(t('share.copied.link'), this.#link()));
    const copyIframe = this.#button(t('share.copyIframe'), 'share-iframe', () =>
      this.#copyWithApp(t('share.copied.iframe'), iframeSnippet),
    );
    const copyElement = this.#button(t('share.copyElement'), 'share-element', () =>
      this.#copyWithApp(t('share.copied.element'), elementSnippet),
    );
    this.#embedButtons = element('span', 'sl-share__embed', copyIframe, copyElement);
    const share = element(
      'div',
      'sl-share__group',
      element('h3', 'sl-share__title', t('share.shareTitle')),
      element('div', 'sl-toolbar', copyLink, this.#embedButtons),
      element('label', 'sl-share__check', this.#locked, ` ${t('share.asExercise')}`),
    );

    this.#tableSelect = element('select', null);
    this.#tableSelect.setAttribute('aria-label', t('share.tableLabel'));
    this.#tableSelect.dataset.testid = 'export-table';
    for (const id of Object.keys(TABLE_LABELS) as TableId[]) this.#tableSelect.append(option(id, t(TABLE_LABELS[id])));
    const optionOf = (select: HTMLSelectElement, value: string): HTMLOptionElement =>
      [...select.options].find((candidate) => candidate.value === value) as HTMLOptionElement;
    this.#systemOption = optionOf(this.#tableSelect, 'system');
    this.#formatSelect = element('select', null);
    this.#formatSelect.setAttribute('aria-label', t('share.formatLabel'));
    this.#formatSelect.dataset.testid = 'export-format';
    for (const [format, label] of TABLE_FORMATS) this.#formatSelect.append(option(format, label));
    const numbers = element(
      'div',
      'sl-share__group',
      element('h3', 'sl-share__title', t('share.numbersTitle')),
      element(
        'div',
        'sl-toolbar',
        this.#tableSelect,
        this.#formatSelect,
        this.#button(t('share.copy'), 'export-copy', () =>
          this.#withTable((table, format) => this.#copy(t(TABLE_COPIED[table.id]), tableText(table, format))),
        ),
        this.#button(t('share.download'), 'export-download', () =>
          this.#withTable((table, format) => {
            const [, , extension, type] = TABLE_FORMATS.find(([candidate]) => candidate === format) ??
              TABLE_FORMATS[0] ?? ['csv', 'CSV', 'csv', 'text/csv'];
            download(new Blob([tableText(table, format)], { type }), `spline-lab-${table.id}.${extension}`);
          }),
        ),
      ),
    );

    this.#pngScale = element('select', null);
    this.#pngScale.setAttribute('aria-label', t('share.pngResolution'));
    this.#pngScale.dataset.testid = 'export-png-scale';
    for (const [scale, label] of PNG_SCALES) this.#pngScale.append(option(scale, t(label)));
    this.#svgDetails = element('input', null);
    this.#svgDetails.type = 'checkbox';
    this.#svgDetails.dataset.testid = 'export-svg-details';
    const picture = element(
      'div',
      'sl-share__group',
      element('h3', 'sl-share__title', t('share.pictureTitle')),
      element(
        'div',
        'sl-toolbar',
        this.#pngScale,
        this.#button(t('share.downloadPng'), 'export-png', () => this.#downloadPng()),
      ),
      element(
        'div',
        'sl-toolbar',
        this.#button(t('share.downloadSvg'), 'export-svg', () => this.#downloadSvg()),
        element('label', 'sl-share__check', this.#svgDetails, ` ${t('share.svgDetails')}`),
      ),
    );

    this.#codeSelect = element('select', null);
    this.#codeSelect.setAttribute('aria-label', t('share.libraryLabel'));
    this.#codeSelect.dataset.testid = 'export-code-target';
    for (const [target, label] of CODE_TARGETS) this.#codeSelect.append(option(target, label));
    this.#bsplineOptions = [...BSPLINE_TABLE_IDS.map((id) => optionOf(this.#tableSelect, id)), optionOf(this.#codeSelect, 'scipy-bspline')];
    this.#codeSelect.addEventListener('change', () => this.#showCodeNote());
    this.#codeNote = element('p', 'sl-panel__note');
    this.#codeNote.dataset.testid = 'export-code-note';
    const code = element(
      'div',
      'sl-share__group',
      element('h3', 'sl-share__title', t('share.codeTitle')),
      element(
        'div',
        'sl-toolbar',
        this.#codeSelect,
        this.#button(t('share.copyCode'), 'export-code-copy', () =>
          this.#withSnippet((snippet) => this.#copy(t('share.copied.code'), snippet.code)),
        ),
        this.#button(t('share.downloadCode'), 'export-code-download', () =>
          this.#withSnippet((snippet, extension) => download(new Blob([snippet.code], { type: 'text/plain' }), `spline-lab.${extension}`)),
        ),
      ),
      this.#codeNote,
    );

    this.#staleNote = element('p', 'sl-panel__stale', t('share.staleNote'));
    this.#staleNote.hidden = true;
    this.#status = element('p', 'sl-panel__note');
    this.#status.setAttribute('role', 'status');
    this.#status.dataset.testid = 'share-status';
    this.#fallback = element('textarea', 'sl-share__fallback');
    this.#fallback.readOnly = true;
    this.#fallback.rows = 4;
    this.#fallback.dataset.testid = 'share-fallback';
    this.#fallback.addEventListener('focus', () => this.#fallback.select());
    this.#fallbackLabel = element('label', 'sl-share__fallback-label', t('share.copyFallback'), this.#fallback);
    this.#fallbackLabel.hidden = true;

    this.#exerciseSection = new ExerciseSection(context, (what, text) => this.#copy(what, text));
    this.#assignmentSection = new AssignmentSection(context, {
      exercise: () => this.#exerciseSection.setting(),
      copy: (what, text) => this.#copy(what, text),
      download: (text, name, type) => download(new Blob([text], { type }), name),
    });
    this.#myCurves = context.myCurves === null ? null : new MyCurvesSection(context, context.myCurves);
    this.#numberGroups = [numbers, code];

    const summary = element('summary', 'sl-panel__heading sl-share__summary', t('share.title'));
    this.#details = element(
      'details',
      'sl-panel sl-share',
      summary,
      element(
        'div',
        'sl-panel__body',
        this.#staleNote,
        ...(this.#myCurves === null ? [] : [this.#myCurves.element]),
        share,
        this.#exerciseSection.element,
        this.#assignmentSection.element,
        numbers,
        picture,
        code,
        this.#status,
        this.#fallbackLabel,
      ),
    );
    this.#details.dataset.testid = 'share';
    // Open, the panel exports the system too: the next frame solves with it.
    this.#details.addEventListener('toggle', () => this.#context.solveAgain());
    root.replaceChildren(this.#details);
  }

  /** While open, the tables it exports include the system and the Thomas records. */
  needsSystem(): boolean {
    return this.#details.open;
  }

  render(frame: Frame): void {
    this.#frame = frame;
    if (!this.#details.open) return;
    const hasSystem = frame.solution.system !== null;
    if (this.#systemOption.disabled === hasSystem) {
      this.#systemOption.disabled = !hasSystem;
      if (!hasSystem && this.#tableSelect.value === 'system') this.#tableSelect.value = 'coefficients';
    }
    const bspline = this.#bspline();
    const spans = bspline !== null && bspline.curve.degree === 3 && !bspline.curve.rational;
    for (const candidate of this.#bsplineOptions) {
      const offered = candidate.value === 'bspline-spans' ? spans : bspline !== null;
      setProperty(candidate, 'disabled', !offered);
      setProperty(candidate, 'hidden', bspline === null);
      const select = candidate.parentElement as HTMLSelectElement | null;
      if (!offered && select !== null && select.value === candidate.value) select.selectedIndex = 0;
    }
    setProperty(this.#staleNote, 'hidden', !frame.stale);
    setText(this.#staleNote, this.#context.t(frame.hasValidCurve ? 'share.staleNote' : 'share.noCurveNote'));
    setProperty(this.#embedButtons, 'hidden', this.#context.addresses.appDirectory === null);
    const withheld = exerciseIsOpen(frame.state.exercise);
    this.#myCurves?.render(frame);
    for (const group of this.#numberGroups) setProperty(group, 'hidden', withheld);
    // The answer key too: an open exercise could be added to an assignment to read its answer.
    this.#assignmentSection.withholdKey(withheld);
    if (!withheld) this.#showCodeNote();
  }

  destroy(): void {
    if (this.#statusTimer !== null) clearTimeout(this.#statusTimer);
    this.#myCurves?.destroy();
    this.#root.replaceChildren();
  }

  #button(label: string, testId: string, action: () => void): HTMLButtonElement {
    const button = element('button', null, label);
    button.type = 'button';
    button.dataset.testid = testId;
    button.addEventListener('click', action);
    return button;
  }

  #link(): string {
    const frame = this.#frame;
    if (frame === null) return '';
    const page = this.#context.addresses.page;
    return shareLink(new URL(page, document.baseURI), frame.state, { locked: this.#locked.checked });
  }

  #copyWithApp(what: string, snippet: (app: URL, state: Frame['state'], options: ShareOptions) => string): void {
    const app = this.#context.addresses.appDirectory;
    if (this.#frame === null || app === null) return;
    this.#copy(what, snippet(new URL(app, document.baseURI), this.#frame.state, { locked: this.#locked.checked }));
  }

  /** The B-spline panel's curve while it is in use (never while an exercise is open, which hides it from the canvas too). */
  #bspline(): BSplineExport | null {
    const frame = this.#frame;
    const curve = frame?.bspline?.curve ?? null;
    if (frame === null || curve === null || exerciseIsOpen(frame.state.exercise)) return null;
    return { state: frame.state.curve, curve };
  }

  #withTable(action: (table: Table, format: TableFormat) => void): void {
    const frame = this.#frame;
    if (frame === null) return;
    const tables = exportTables(frame.solvedCurve, frame.solution, this.#bspline());
    const table = tables.find((candidate) => candidate.id === this.#tableSelect.value);
    if (table !== undefined) action(table, this.#formatSelect.value as TableFormat);
  }

  #snippet(): { snippet: Snippet; extension: string } | null {
    const frame = this.#frame;
    if (frame === null) return null;
    const target = CODE_TARGETS.find(([candidate]) => candidate === this.#codeSelect.value) ?? CODE_TARGETS[0];
    if (target === undefined) return null;
    if (target[0] === 'scipy-bspline') {
      const bspline = this.#bspline();
      if (bspline === null) return null;
      const parameters = frame.bspline?.bridge?.interpolation.parameters ?? null;
      return { snippet: bsplineSnippet(bspline.curve, bspline.state, parameters), extension: target[2] };
    }
    const make = target[0] === 'scipy' ? scipySnippet : d3Snippet;
    return { snippet: make(frame.solvedCurve, frame.solution), extension: target[2] };
  }

  #withSnippet(action: (snippet: Snippet, extension: string) => void): void {
    const made = this.#snippet();
    if (made !== null) action(made.snippet, made.extension);
  }

  /** The note of the chosen library on the current curve (without making the code). */
  #showCodeNote(): void {
    const frame = this.#frame;
    if (frame === null) return;
    const state = frame.solvedCurve;
    const bspline = this.#bspline();
    const target = this.#codeSelect.value as CodeTarget;
    const note =
      target === 'd3'
        ? chooseD3Curve(state).note
        : target === 'scipy-bspline' && bspline !== null
          ? bsplineNote(bspline.curve, bspline.state)
          : scipyNote(state);
    setText(this.#codeNote, noteText(this.#context.t, note));
  }

  #copy(what: string, text: string): void {
    const clipboard = navigator.clipboard as Clipboard | undefined;
    this.#fallbackLabel.hidden = true;
    if (clipboard === undefined) {
      this.#showFallback(text);
      return;
    }
    clipboard.writeText(text).then(
      () => this.#say(this.#context.t('share.copied', { what })),
      () => this.#showFallback(text),
    );
  }

  /** Without clipboard access: the text in a read-only field, selected, to copy by hand. */
  #showFallback(text: string): void {
    this.#fallback.value = text;
    this.#fallbackLabel.hidden = false;
    this.#fallback.focus();
    this.#fallback.select();
    this.#say('');
  }

  #say(message: string): void {
    setText(this.#status, message);
    if (this.#statusTimer !== null) clearTimeout(this.#statusTimer);
    this.#statusTimer = message === '' ? null : setTimeout(() => setText(this.#status, ''), STATUS_CLEAR_MS);
  }

  #downloadPng(): void {
    const scale = this.#pngScale.value;
    const image = this.#context.picture.render(scale === SCREEN_SCALE ? null : Number(scale));
    if (image === null) {
      this.#say(this.#context.t('share.noCanvas'));
      return;
    }
    image.toBlob((blob) => {
      if (blob === null) this.#say(this.#context.t('share.pngFailed'));
      else download(blob, 'spline-lab-curve.png');
    }, 'image/png');
  }

  #downloadSvg(): void {
    const frame = this.#frame;
    if (frame === null) return;
    const { solvedCurve, solution } = frame;
    const svg = curveSvg(solvedCurve.points.slice(0, solution.pointCount), solution, solvedCurve.closed, 'Spline Lab curve', {
      details: this.#svgDetails.checked,
      bspline: this.#bspline()?.curve ?? null,
    });
    download(new Blob([svg], { type: 'image/svg+xml' }), 'spline-lab-curve.svg');
  }
}

function option(value: string, label: string): HTMLOptionElement {
  const created = element('option', null, label);
  created.value = value;
  return created;
}

function tableText(table: Table, format: TableFormat): string {
  if (format === 'csv') return toCsv(table);
  if (format === 'json') return toJson(table);
  return toLatex(table);
}

/** Saves `blob` as `name` through a temporary link (no markup, no navigation). */
function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const link = document.createElement('a');
  link.href = url;
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(url), REVOKE_DELAY_MS);
}
