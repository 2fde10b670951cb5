/**
 * The app's title and, on the same line, the first visit's help: what a double click does and how
 * the keyboard reaches the points (the canvas's legend says what the handles are). The help can be
 * dismissed, and is not shown where the host turned it off (context.welcome); where the app
 * may keep preferences (context.persistent) the dismissal is remembered in local storage, and a
 * storage that cannot be read or written (private modes, blocked storage) is silently ignored:
 * the help line then just shows again next time.
 */

import { element } from '../../ui/cells';
import type { View, ViewContext, ViewFactory } from '../../view/frame';

/** The local-storage key of the dismissal. */
export const HELP_DISMISSED_KEY = 'spline-lab:help-dismissed';
const DISMISSED = '1';

const TITLE = 'Spline Lab';

export const createWelcome: ViewFactory = (root, context) => new Welcome(root, context);

class Welcome implements View {
  readonly #root: HTMLElement;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    const { t } = context;
    const title = element('h1', 'sl-welcome__title', TITLE, element('span', 'sl-welcome__subtitle', ` — ${t('welcome.subtitle')}`));
    const header = element('header', 'sl-welcome', title);
    if (context.welcome && !(context.persistent && wasDismissed())) {
      const dismiss = element('button', 'sl-welcome__dismiss', t('welcome.dismiss'));
      dismiss.type = 'button';
      dismiss.setAttribute('aria-label', t('welcome.dismissLabel'));
      const help = element('p', 'sl-welcome__help', element('span', null, t('welcome.help')), dismiss);
      help.dataset.testid = 'help';
      dismiss.addEventListener('click', () => {
        help.remove();
        if (context.persistent) rememberDismissal();
      });
      header.append(help);
    }
    root.replaceChildren(header);
  }

  /** Nothing here depends on the curve. */
  render(): void {}

  destroy(): void {
    this.#root.replaceChildren();
  }
}

function wasDismissed(): boolean {
  try {
    return localStorage.getItem(HELP_DISMISSED_KEY) === DISMISSED;
  } catch {
    return false;
  }
}

function rememberDismissal(): void {
  try {
    localStorage.setItem(HELP_DISMISSED_KEY, DISMISSED);
  } catch {
    // Storage refused (private mode, quota, blocked): the help line shows again next time.
  }
}
