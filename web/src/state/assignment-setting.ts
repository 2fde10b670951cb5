/**
 * The assignment's part of the editor's state (state.ts's `assignment`), apart from its state
 * changes (./assignment.ts) so that the state and the changes need not import each other.
 */
import type { AssignmentText } from '../core/exercise-text';
import type { KeptProgress } from './exercise-setting';

export type { AssignmentItemText as AssignmentItem } from '../core/exercise-text';

/**
 * An assignment as the student works on it: the instructor's items (core/exercise-text.ts), the
 * item shown (its exercise is the state's `exercise`), the student it is for, and what is kept of
 * each item's progress (in the items' order; null: not started).
 */
export interface AssignmentState extends AssignmentText {
  /** The index of the item shown. */
  readonly current: number;
  /** A per-student assignment's student (the LMS's learner id, or the name typed); null until known. */
  readonly student: string | null;
  readonly kept: readonly (KeptProgress | null)[];
}
