import type { ViewFactory } from '../app/frame';

/** Placeholder until its issue lands. */
export const createControls: ViewFactory = (root) => ({
  render() {
    root.textContent = '';
  },
  destroy() {
    root.replaceChildren();
  },
});
