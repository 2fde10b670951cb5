import type { ViewFactory } from '../app/frame';
import type { CanvasLayer } from './layer';

/** Placeholder until the editor issue lands. */
export function createCanvasView(_layers: readonly CanvasLayer[]): ViewFactory {
  return (root) => ({
    render() {
      root.textContent = '';
    },
    destroy() {
      root.replaceChildren();
    },
  });
}
