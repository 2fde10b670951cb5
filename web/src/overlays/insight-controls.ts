import type { ViewFactory } from '../app/frame';

/** Placeholder until the derivation issue lands: overlay toggles, compare and presets. */
export const createInsightControls: ViewFactory = (root) => ({
  render() {
    root.textContent = '';
  },
  destroy() {
    root.replaceChildren();
  },
});
