/**
 * The Node entry of `npm run exercise` (scripts/exercise.mjs runs it, bundled:
 * scripts/lib/run-cli.mjs): runExercise on the process (process-io.ts), or with `--assignment` an assignment's key
 * (assignment-key.ts).
 */
import { runAssignmentKey } from './assignment-key';
import { runExercise } from './exercise';
import { runOnProcess } from './process-io';

await runOnProcess('exercise', (args, core, io) =>
  args.includes('--assignment') && !args.some((arg) => arg === '--help' || arg === '-h')
    ? runAssignmentKey(args, core, io)
    : runExercise(args, core, io),
);
