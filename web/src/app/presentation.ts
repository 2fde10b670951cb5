/**
 * Presentation mode on the app's root: while state.view.present is on, the root carries
 * `data-present` (presentation.css: large type, thick lines, high contrast, the canvas large) and
 * is asked to go full screen (the Fullscreen API) when the student turned it on by a click or a
 * key press in the app (the Present button) since the last frame: full screen needs that gesture,
 * and it must be theirs, so a link, an attribute or a script that opens in presentation mode keeps
 * it in the window and asks nothing, even while the page has a transient activation from
 * elsewhere (a click on the page before the app was there, a test driver's script). Leaving
 * full screen (Escape, or the browser's own control) leaves presentation mode.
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
  /** Whether the student clicked or pressed a key in the app since the last frame. */
  let gestureInApp = false;
  const onGesture = (event: Event): void => {
    if (event.isTrusted) gestureInApp = true;
  };
  for (const type of GESTURES) root.addEventListener(type, onGesture, true);
  const onFullscreenChange = (): void => {
    if (document.fullscreenElement !== root && presenting) store.update((state) => setPresenting(state, false));
  };
  document.addEventListener('fullscreenchange', onFullscreenChange);
  return {
    follow(present) {
      const asked = gestureInApp;
      gestureInApp = false;
      if (present === presenting) return;
      presenting = present;
      root.toggleAttribute('data-present', present);
      if (present && asked && document.fullscreenElement !== root && document.fullscreenEnabled && hasGesture()) {
        root.requestFullscreen().catch(() => undefined);
      } else if (!present && document.fullscreenElement === root) {
        void document.exitFullscreen();
      }
    },
    destroy() {
      document.removeEventListener('fullscreenchange', onFullscreenChange);
      for (const type of GESTURES) root.removeEventListener(type, onGesture, true);
      root.removeAttribute('data-present');
    },
  };
}

/** The events of a student's gesture (a button pressed by keyboard also fires a click). */
const GESTURES = ['click', 'keydown'] as const;

/** Whether the page has the transient activation of a click or key press, which full screen needs (true where the browser cannot tell). */
function hasGesture(): boolean {
  return navigator.userActivation?.isActive ?? true;
}
