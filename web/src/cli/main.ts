/**
 * The Node entry of `npm run solve` (scripts/solve.mjs runs it, bundled: scripts/lib/run-cli.mjs):
 * runSolve on the process (process-io.ts).
 */
import { runOnProcess } from './process-io';
import { runSolve } from './solve';

await runOnProcess('solve', runSolve);
