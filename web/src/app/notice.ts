/**
 * A dismissible notice above the app, for a link or attributes that could not be read. Its text
 * is set with textContent: a hostile link's words are shown, never parsed as markup.
 */
import { element } from '../panels/cells';

/** The test hook of the notice. */
export const NOTICE_TEST_ID = 'link-error';

/** The notice for a link that could not be read when the page opened. */
export function linkRejectedMessage(reason: string): string {
  return `This link could not be opened. ${reason} The default curve is shown instead.`;
}

/** The notice for a link navigated to later, which leaves the curve as it was. */
export function linkUnreadMessage(reason: string): string {
  return `This link could not be opened. ${reason} The curve is unchanged.`;
}

/** Shows `message` before `anchor` (replacing an earlier notice there); returns the notice. */
export function showNotice(anchor: Element, message: string): HTMLElement {
  const previous = anchor.previousElementSibling;
  if (previous instanceof HTMLElement && previous.dataset.testid === NOTICE_TEST_ID) previous.remove();
  const dismiss = element('button', 'sl-notice__dismiss', 'Dismiss');
  dismiss.type = 'button';
  const notice = element('div', 'sl-notice', element('p', 'sl-notice__text', message), dismiss);
  notice.setAttribute('role', 'alert');
  notice.dataset.testid = NOTICE_TEST_ID;
  dismiss.addEventListener('click', () => notice.remove());
  anchor.before(notice);
  return notice;
}
