/**
 * The standalone page (index.html): boots one Spline Lab into #spline-lab. Under the dev server
 * (and in the tests' builds) the mounted app is also the element's `splineLab` property, the
 * browser tests' and the UI benchmark's hook (test-hook.ts); the production build has none.
 */
import { bootStandalone } from './boot';
import { exposeForTests } from './test-hook';

const root = document.getElementById('spline-lab');
if (root === null) throw new Error('index.html has no #spline-lab element');
void bootStandalone(root).then((lab) => exposeForTests(root, lab));
