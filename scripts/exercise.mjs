/**
 * `npm run exercise -- --kind coefficient --seed 7 [--count 30] [--format json|csv|latex]`: exercises
 * with their answers, links and specs, as an answer key or a printable sheet. The command itself is
 * TypeScript (web/src/cli/exercise.ts), run by scripts/lib/run-cli.mjs.
 */
import { runCli } from './lib/run-cli.mjs';

await runCli('web/src/cli/exercise-main.ts');
