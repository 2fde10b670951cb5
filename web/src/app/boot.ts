/**
 * Starts the standalone page: loads the core, adopts the styles, mounts the full app.
 * (The embedding issue adds the state from the URL hash and local storage here.)
 */
import { loadSplineCore } from '../core';
import { mountSplineLab, type SplineLab } from './mount';
import { adoptStyles } from './styles';
import { APP_VIEWS } from './views';

export async function bootStandalone(root: HTMLElement): Promise<SplineLab> {
  const core = await loadSplineCore();
  adoptStyles(document);
  return mountSplineLab(root, { core, views: APP_VIEWS });
}
