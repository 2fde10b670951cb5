/**
 * `npm run solve -- FILE` (or `-` for standard input): the spline core from the command line.
 * The command itself is TypeScript (web/src/cli/solve.ts), run by scripts/lib/run-cli.mjs.
 */
import { runCli } from './lib/run-cli.mjs';

await runCli('web/src/cli/main.ts');
