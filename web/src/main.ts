import { bootStandalone } from './app/boot';

const root = document.getElementById('spline-lab');
if (root === null) throw new Error('index.html has no #spline-lab element');
void bootStandalone(root);
