/**
 * A toolbar's menu: a <details> whose summary is styled as a button (an icon and a name) and whose
 * panel opens over what follows (menu.css). It closes when the focus leaves it (a click on the
 * canvas, a Tab past its last control) and on Escape, which gives the focus back to its summary;
 * the controls in it are ordinary form controls, so their labels and the keyboard work as outside.
 */
import { element } from './cells';

export function menu(icon: string, name: string, ...contents: HTMLElement[]): HTMLDetailsElement {
  const glyph = element('span', 'sl-menu__icon', icon);
  glyph.setAttribute('aria-hidden', 'true');
  const summary = element('summary', 'sl-menu__summary', glyph, name);
  const created = element('details', 'sl-menu', summary, element('div', 'sl-menu__panel', ...contents));
  created.addEventListener('focusout', (event) => {
    if (!(event.relatedTarget instanceof Node && created.contains(event.relatedTarget))) created.open = false;
  });
  created.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || !created.open) return;
    event.preventDefault();
    created.open = false;
    summary.focus();
  });
  return created;
}
