/**
 * Table cells that write to the DOM only when what they show changes, so that re-rendering a
 * frame in which little moved costs little. New text goes into the element's existing text node
 * (Text.data) rather than replacing it (textContent): the browser then only lays the text out
 * again, without removing and creating a node, its style and its layout object.
 */
import { formatComputed } from './format';

/** A cell (a <td> unless given another element) showing one number, exact value in `data-value`. */
export class NumberCell<E extends HTMLElement = HTMLTableCellElement> {
  readonly element: E;
  /** The value shown; undefined before the first set. */
  #value: number | null | undefined;
  #scale = 0;

  constructor(element: E = document.createElement('td') as HTMLElement as E) {
    this.element = element;
    element.classList.add('sl-number');
  }

  /**
   * Shows `value` as formatComputed rounds it with the `scale` of the numbers it was computed from
   * (rounding noise about an exact 0 is shown as 0), with its full-precision decimal form in
   * data-value (String(value) round-trips exactly). null shows an empty cell without data-value.
   */
  set(value: number | null, scale = 0): void {
    if (Object.is(value, this.#value) && scale === this.#scale) return;
    this.#value = value;
    this.#scale = scale;
    if (value === null) {
      setText(this.element, '');
      delete this.element.dataset.value;
    } else {
      setText(this.element, formatComputed(value, scale));
      this.element.dataset.value = Number.isFinite(value) ? String(value) : '';
    }
  }

  /** Shows `text` instead of a number (the next set writes its number again). */
  showText(text: string): void {
    this.#value = undefined;
    delete this.element.dataset.value;
    setText(this.element, text);
  }
}

/** The largest |values[start + k·stride]| for k < count (0 for none): the scale of a group of numbers. */
export function largestMagnitude(values: ArrayLike<number>, start: number, stride: number, count: number): number {
  let largest = 0;
  for (let k = 0; k < count; k++) largest = Math.max(largest, Math.abs(values[start + k * stride] ?? 0));
  return largest;
}

/**
 * Makes `text` the text of `element` unless it already is (reads the DOM, never lays out). An
 * element whose only child is a text node keeps that node, with new data; any other content is
 * replaced by one text node (`text` empty: none).
 */
export function setText(element: Node, text: string): void {
  if (element.textContent === text) return;
  const only = element.firstChild;
  if (only instanceof Text && only.nextSibling === null && text !== '') only.data = text;
  else element.textContent = text;
}

/**
 * Sets a property of `element` that reflects an attribute (hidden, disabled, title, ...) unless it
 * already has `value`: writing the same value again still changes the attribute, which the
 * browser then checks against the style sheets.
 */
export function setProperty<E extends HTMLElement, K extends keyof E>(element: E, name: K, value: E[K]): void {
  if (element[name] !== value) element[name] = value;
}

/** Sets an attribute only when its value changes: every frame renders, and a write invalidates style even when equal. */
export function setAttribute(target: Element, name: string, value: string): void {
  if (target.getAttribute(name) !== value) target.setAttribute(name, value);
}

/** Toggles `name` on `element` when its state differs from `on`. */
export function setClass(element: Element, name: string, on: boolean): void {
  if (element.classList.contains(name) !== on) element.classList.toggle(name, on);
}

/**
 * Makes `nodes` the children of `parent`, in order, leaving in place every node that already is
 * (replaceChildren would take each one out and put it back, which makes the browser style and lay
 * it out again): children not in `nodes` are removed, then the missing nodes are inserted.
 */
export function setChildren(parent: Node, nodes: readonly Node[]): void {
  const kept = new Set(nodes);
  for (let child = parent.firstChild; child !== null; ) {
    const next = child.nextSibling;
    if (!kept.has(child)) parent.removeChild(child);
    child = next;
  }
  let at = parent.firstChild;
  for (const node of nodes) {
    if (at === node) at = at.nextSibling;
    else parent.insertBefore(node, at);
  }
}

/** Creates an element with a class and children (text or nodes). */
export function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string | null,
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const created = document.createElement(tag);
  if (className !== null) created.className = className;
  created.append(...children);
  return created;
}

/** A symbol with a subscript, e.g. subscripted('x′', 'i') for x′ with subscript i. */
export function subscripted(base: string, subscript: string): DocumentFragment {
  const fragment = document.createDocumentFragment();
  fragment.append(base, element('sub', null, subscript));
  return fragment;
}

/** Ids made by uniqueId so far; ids only need to differ, also between two apps on one page. */
let idCount = 0;

/** A document-unique id for aria references (aria-describedby and the like). */
export function uniqueId(prefix: string): string {
  idCount += 1;
  return `${prefix}-${idCount}`;
}

/**
 * Text in the course's plain notation with subscripts written as in TeX, "x_{i+1} − x_i", turned
 * into text nodes and <sub> elements, and braced superscripts, "d_{j}^{r}", into <sup> elements
 * (never parsed as markup).
 */
export function withSubscripts(text: string): DocumentFragment {
  const fragment = document.createDocumentFragment();
  const pattern = /_(\{[^}]*\}|.)|\^(\{[^}]*\})/gu;
  let start = 0;
  for (const match of text.matchAll(pattern)) {
    if (match.index > start) fragment.append(text.slice(start, match.index));
    const superscript = match[2];
    const script = superscript ?? match[1] ?? '';
    const body = script.startsWith('{') ? script.slice(1, -1) : script;
    fragment.append(element(superscript === undefined ? 'sub' : 'sup', null, body));
    start = match.index + match[0].length;
  }
  if (start < text.length) fragment.append(text.slice(start));
  return fragment;
}
