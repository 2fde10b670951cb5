/**
 * The Share panel's "My curves" section: the student's own curves (the context's MyCurves, kept by
 * the standalone page; the section is absent elsewhere), each with its name (edited in place),
 * when it was last saved, and Open and Delete; the curve shown is marked, and a curve that is not
 * kept yet (a link's, an exercise's) says how it becomes one. While an exercise is open no other
 * curve can be opened (its curve is fixed until it is answered).
 *
 * The rows are keyed by the curve's id and updated in place, so that a name being typed keeps its
 * field and its focus when another tab saves.
 */

import { exerciseIsOpen } from '../../state/exercise';
import { element, setAttribute, setChildren, setProperty, setText } from '../../ui/cells';
import type { Frame, MyCurves, ViewContext } from '../../view/frame';

interface CurveRow {
  readonly item: HTMLLIElement;
  readonly name: HTMLInputElement;
  readonly savedAt: HTMLTimeElement;
  readonly open: HTMLButtonElement;
  readonly remove: HTMLButtonElement;
}

export class MyCurvesSection {
  readonly element: HTMLElement;
  readonly #curves: MyCurves;
  readonly #context: ViewContext;
  readonly #list: HTMLUListElement;
  readonly #shown: HTMLElement;
  readonly #rows = new Map<string, CurveRow>();
  readonly #unsubscribe: () => void;
  readonly #dates: Intl.DateTimeFormat;
  #exerciseOpen = false;

  constructor(context: ViewContext, curves: MyCurves) {
    this.#context = context;
    this.#curves = curves;
    const { t } = context;
    this.#dates = new Intl.DateTimeFormat(t.language, { dateStyle: 'medium', timeStyle: 'short' });
    this.#list = element('ul', 'sl-curves');
    this.#list.dataset.testid = 'my-curves-list';
    this.#shown = element('p', 'sl-panel__note');
    this.#shown.dataset.testid = 'my-curves-shown';
    this.element = element('div', 'sl-share__group', element('h3', 'sl-share__title', t('curves.title')), this.#shown, this.#list);
    this.element.dataset.testid = 'my-curves';
    this.#unsubscribe = curves.subscribe(() => this.#update());
    this.#update();
  }

  render(frame: Frame): void {
    const open = exerciseIsOpen(frame.state.exercise);
    if (open === this.#exerciseOpen) return;
    this.#exerciseOpen = open;
    this.#update();
  }

  destroy(): void {
    this.#unsubscribe();
  }

  #update(): void {
    const { t } = this.#context;
    const { library, currentId } = this.#curves;
    const current = library.curves.find((curve) => curve.id === currentId);
    setText(
      this.#shown,
      current !== undefined
        ? t('curves.editing', { name: current.name })
        : t(library.curves.length === 0 ? 'curves.none' : 'curves.notKept'),
    );
    const rows = library.curves.map((curve) => {
      const row = this.#rows.get(curve.id) ?? this.#row(curve.id);
      this.#rows.set(curve.id, row);
      if (row.name !== row.name.ownerDocument.activeElement) setProperty(row.name, 'value', curve.name);
      setAttribute(row.name, 'aria-label', t('curves.nameLabel', { name: curve.name }));
      const saved = new Date(curve.savedAt);
      setText(row.savedAt, this.#dates.format(saved));
      setAttribute(row.savedAt, 'datetime', saved.toISOString());
      setAttribute(row.open, 'aria-label', t('curves.openLabel', { name: curve.name }));
      setAttribute(row.remove, 'aria-label', t('curves.deleteLabel', { name: curve.name }));
      const isCurrent = curve.id === currentId;
      if (isCurrent) setAttribute(row.item, 'aria-current', 'true');
      else row.item.removeAttribute('aria-current');
      setProperty(row.open, 'disabled', isCurrent || this.#exerciseOpen);
      return row.item;
    });
    const ids = new Set(library.curves.map((curve) => curve.id));
    for (const id of [...this.#rows.keys()]) if (!ids.has(id)) this.#rows.delete(id);
    setChildren(this.#list, rows);
  }

  #row(id: string): CurveRow {
    const { t } = this.#context;
    const name = element('input', 'sl-curves__name');
    name.type = 'text';
    name.dataset.testid = 'my-curve-name';
    name.addEventListener('change', () => this.#curves.rename(id, name.value));
    const savedAt = element('time', 'sl-curves__date');
    const open = element('button', null, t('curves.open'));
    open.type = 'button';
    open.dataset.testid = 'my-curve-open';
    open.addEventListener('click', () => this.#curves.open(id));
    const remove = element('button', null, t('curves.delete'));
    remove.type = 'button';
    remove.dataset.testid = 'my-curve-delete';
    remove.addEventListener('click', () => {
      const curve = this.#curves.library.curves.find((candidate) => candidate.id === id);
      if (curve !== undefined && window.confirm(t('curves.confirmDelete', { name: curve.name }))) this.#curves.remove(id);
    });
    const item = element('li', 'sl-curves__item', name, savedAt, open, remove);
    item.dataset.curveId = id;
    return { item, name, savedAt, open, remove };
  }
}
