/**
 * The Node entry of `npm run exercise` (scripts/exercise.mjs imports it through Vite's module
 * runner): runExercise on the process (process-io.ts).
 */
import { runExercise } from './exercise';
import { runOnProcess } from './process-io';

await runOnProcess('exercise', runExercise);
