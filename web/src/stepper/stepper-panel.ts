import type { ViewFactory } from '../app/frame';

/** Placeholder until its issue lands. */
export const createStepperPanel: ViewFactory = (root) => ({
  render() {
    root.textContent = '';
  },
  destroy() {
    root.replaceChildren();
  },
});
