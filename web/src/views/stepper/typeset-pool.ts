/**
 * Typeset elements of the last rebuild (formulas, and the paragraphs and entries that hold them),
 * kept for the next one: typesetting is the stepper's main cost, and while a point is dragged
 * most formulas of a step (its symbols, its prose) do not change. A rebuild takes each element it
 * needs from the pool by its key (the TeX and how it is set), or makes a new one; what it did not
 * take is dropped when it ends.
 */
export class TypesetPool {
  #previous = new Map<string, HTMLElement[]>();
  #current = new Map<string, HTMLElement[]>();

  /** An element showing `key` (the TeX and how it is set): one of the last rebuild's, or `create()`. */
  take(key: string, create: () => HTMLElement): HTMLElement {
    const element = this.#previous.get(key)?.pop() ?? create();
    const taken = this.#current.get(key);
    if (taken === undefined) this.#current.set(key, [element]);
    else taken.push(element);
    return element;
  }

  /** Ends a rebuild: its elements are the pool of the next one. */
  commit(): void {
    this.#previous = this.#current;
    this.#current = new Map();
  }

  /** Gives back what a rebuild took, unshown (a rebuild given up for a newer one). */
  abandon(): void {
    for (const [key, elements] of this.#current) {
      const kept = this.#previous.get(key);
      if (kept === undefined) this.#previous.set(key, elements);
      else kept.push(...elements);
    }
    this.#current = new Map();
  }

  /** Forgets every element (e.g. placeholders, once the real renderer is there). */
  clear(): void {
    this.#previous = new Map();
    this.#current = new Map();
  }
}
