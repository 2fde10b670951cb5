/**
 * The Node entry of `npm run solve` (scripts/solve.mjs imports it through Vite's module runner):
 * runSolve on the process (process-io.ts).
 */
import { runOnProcess } from './process-io';
import { runSolve } from './solve';

await runOnProcess('solve', runSolve);
