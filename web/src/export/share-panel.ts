import type { ViewFactory } from '../app/frame';

/** Placeholder until its issue lands. */
export const createSharePanel: ViewFactory = (root) => ({
  render() {
    root.textContent = '';
  },
  destroy() {
    root.replaceChildren();
  },
});
