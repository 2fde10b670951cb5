/**
 * The standalone page (index.html): boots one Spline Lab into #spline-lab. The mounted app is
 * also the element's `splineLab` property, a per-instance hook for the browser tests and the UI
 * benchmark (never a global).
 */
import { bootStandalone } from './boot';

const root = document.getElementById('spline-lab');
if (root === null) throw new Error('index.html has no #spline-lab element');
void bootStandalone(root).then((lab) => {
  Object.defineProperty(root, 'splineLab', { value: lab, configurable: true });
});
