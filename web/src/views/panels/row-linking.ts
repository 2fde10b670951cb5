/**
 * Linking between panels, canvas and stepper: a row stands for a knot (point) or an interval.
 * Hovering a row sets the shared hover target; clicking it, focusing an input in it, or the
 * arrow keys on the focused table select it (a selection is not an edit: no undo step).
 * A row is highlighted when it is the hover target or the selection; rows of the other kind that
 * touch it (interval i joins knots i and i + 1) are marked as related.
 */

import { select, selectedIndex } from '../../state/selection';
import { setClass } from '../../ui/cells';
import type { Frame, Target, ViewContext } from '../../view/frame';

export type RowKind = Target['kind'];

/** Whether knot `point` is an end of interval `interval` (P_n = P_0 on a closed curve). */
export function touches(point: number, interval: number, pointCount: number, closed: boolean): boolean {
  return point === interval || point === interval + 1 || (closed && point === 0 && interval === pointCount - 1);
}

/** How a row of `kind` and `index` is highlighted in `frame`. */
export interface RowHighlight {
  readonly hovered: boolean;
  readonly selected: boolean;
  readonly related: boolean;
}

/** A row that stands for nothing (the closing row P_n = P_0 of a closed curve): never highlighted. */
export const NO_HIGHLIGHT: RowHighlight = { hovered: false, selected: false, related: false };

export function rowHighlight(frame: Frame, kind: RowKind, index: number): RowHighlight {
  const { hover, state } = frame;
  const hovered = hover !== null && hover.kind === kind && hover.index === index;
  const selected = selectedIndex(state, kind) === index;
  let related = false;
  if (hover !== null && hover.kind !== kind) {
    const n = state.curve.points.length;
    related = kind === 'point' ? touches(index, hover.index, n, state.curve.closed) : touches(hover.index, index, n, state.curve.closed);
  }
  return { hovered, selected, related };
}

/** Applies a highlight to a row element: classes for the styles, aria-current for the selection. */
export function applyHighlight(row: HTMLElement, highlight: RowHighlight): void {
  setClass(row, 'is-hovered', highlight.hovered);
  setClass(row, 'is-related', highlight.related);
  if (row.classList.contains('is-selected') !== highlight.selected) {
    row.classList.toggle('is-selected', highlight.selected);
    if (highlight.selected) row.setAttribute('aria-current', 'true');
    else row.removeAttribute('aria-current');
  }
}

export interface RowLinkingOptions {
  /** The scroll container holding rows with `data-row`; it takes focus for the arrow keys. */
  readonly container: HTMLElement;
  readonly context: ViewContext;
  readonly kind: RowKind;
  /** The number of selectable rows now. */
  readonly rowCount: () => number;
}

/** Attaches the hover, click, focus and arrow-key linking; returns the function that detaches it. */
export function linkRows(options: RowLinkingOptions): () => void {
  const { container, context, kind } = options;
  const selectRow = (index: number): void => context.store.update((state) => select(state, kind, index), { history: false });

  const onPointerOver = (event: PointerEvent): void => {
    const index = rowIndexOf(event.target, container);
    if (index !== null) context.setHover({ kind, index });
  };
  const onPointerLeave = (): void => context.setHover(null);
  const onClick = (event: MouseEvent): void => {
    const index = rowIndexOf(event.target, container);
    if (index !== null) selectRow(index);
  };
  const onFocusIn = (event: FocusEvent): void => {
    if (event.target === container) return;
    const index = rowIndexOf(event.target, container);
    if (index !== null) selectRow(index);
  };
  const onKeyDown = (event: KeyboardEvent): void => {
    if (event.target !== container) return;
    const count = options.rowCount();
    if (count === 0) return;
    const current = selectedIndex(context.store.state, kind);
    const next = nextIndex(event.key, current, count);
    if (next === null) return;
    event.preventDefault();
    selectRow(next);
  };

  container.addEventListener('pointerover', onPointerOver);
  container.addEventListener('pointerleave', onPointerLeave);
  container.addEventListener('click', onClick);
  container.addEventListener('focusin', onFocusIn);
  container.addEventListener('keydown', onKeyDown);
  return () => {
    container.removeEventListener('pointerover', onPointerOver);
    container.removeEventListener('pointerleave', onPointerLeave);
    container.removeEventListener('click', onClick);
    container.removeEventListener('focusin', onFocusIn);
    container.removeEventListener('keydown', onKeyDown);
  };
}

/** The row a key moves the selection to, or null if the key does not move it. */
function nextIndex(key: string, current: number | null, count: number): number | null {
  const last = count - 1;
  switch (key) {
    case 'ArrowDown':
      return current === null ? 0 : Math.min(current + 1, last);
    case 'ArrowUp':
      return current === null ? last : Math.max(current - 1, 0);
    case 'Home':
      return 0;
    case 'End':
      return last;
    default:
      return null;
  }
}

/** The `data-row` index of the row containing `target`, if it is inside `container`. */
function rowIndexOf(target: EventTarget | null, container: HTMLElement): number | null {
  if (!(target instanceof Element)) return null;
  const row = target.closest<HTMLElement>('[data-row]');
  if (row === null || !container.contains(row)) return null;
  const index = Number(row.dataset.row);
  return Number.isInteger(index) ? index : null;
}
