/**
 * Presentation mode on the app's root: while state.view.present is on, the root carries
 * `data-present` (presentation.css: large type, thick lines, high contrast, the canvas large) and
 * is asked to go full screen (the Fullscreen API) when the student has just clicked or pressed a
 * key: full screen needs that gesture, so a link that opens in presentation mode keeps it in the
 * window and asks nothing (a browser would refuse, and warn). Leaving full screen (Escape, or the
 * browser's own control) leaves presentation mode.
 */
import { setPresenting } from '../state/settings';
import type { Store } from '../state/store';

export interface Presentation {
  /** Follows the state's `present` (called after each frame). */
  follow(present: boolean): void;
  destroy(): void;
}

/** Presentation mode for the app mounted in `root`, whose state lives in `store`. */
export function presentation(root: HTMLElement, store: Store): Presentation {
  let presenting = false;
  const onFullscreenChange = (): void => {
    if (document.fullscreenElement !== root && presenting) store.update((state) => setPresenting(state, false));
  };
  document.addEventListener('fullscreenchange', onFullscreenChange);
  return {
    follow(present) {
      if (present === presenting) return;
      presenting = present;
      root.toggleAttribute('data-present', present);
      if (present && document.fullscreenElement !== root && document.fullscreenEnabled && hasGesture()) {
        root.requestFullscreen().catch(() => undefined);
      } else if (!present && document.fullscreenElement === root) {
        void document.exitFullscreen();
      }
    },
    destroy() {
      document.removeEventListener('fullscreenchange', onFullscreenChange);
      root.removeAttribute('data-present');
    },
  };
}

/** Whether the page has the transient activation of a click or key press, which full screen needs (true where the browser cannot tell). */
function hasGesture(): boolean {
  return navigator.userActivation?.isActive ?? true;
}
