/**
 * The question of an exercise in the student's language, as the exercise view (views/exercise)
 * and the Share panel's preview (views/export) both show it: the target the core drew and the
 * curve in words (its shape, method, tension, knots and end slopes). Symbols are written in the
 * course's plain notation with TeX subscripts ("m_{2}", "x′_{3}"), which ui/cells.ts's
 * withSubscripts renders. Kinds 5 and 6 (core/curve-exercise.ts) have their own questions: the
 * question of what to pick (curvePromptOf) with each choice's words (choiceWords), and the goal.
 */
import type { BSplineExercise } from '../core/bspline-exercise';
import { type CurveChoice, type CurveExercise, type CurveQuestion, goalValues } from '../core/curve-exercise';
import type { ExerciseTarget, ThomasQuantity } from '../core/exercise';
import { type Message, type MessageKey, message, type Translator } from '../messages';
import { type EditorState, readsEndSlopes } from '../state/state';
import { formatNumber } from './format';
import { END_LABELS, FAMILY_LABELS, KNOTS_NAMES, methodName, PARAMETRIZATION_LABELS, PARAMETRIZATION_NAMES } from './names';

/** The Thomas values' symbols and names. */
const THOMAS_NAMES: Readonly<Record<ThomasQuantity, MessageKey>> = {
  pivot: 'exercise.thomas.pivot',
  'upper-prime': 'exercise.thomas.upper-prime',
  'rhs-prime': 'exercise.thomas.rhs-prime',
  solution: 'exercise.thomas.solution',
};

/** The question of `target` on the curve of `state`. */
export function promptOf(t: Translator, target: ExerciseTarget, state: EditorState): string {
  const curve = curveWords(t, state);
  switch (target.type) {
    case 'coefficient':
      return t('exercise.prompt.coefficient', {
        power: String(target.power),
        axis: target.axis,
        interval: target.interval,
        next: String(target.interval + 1),
        curve,
      });
    case 'slope':
      return t('exercise.prompt.slope', { axis: target.axis, knot: String(target.knot), curve });
    case 'knot':
      return t('exercise.prompt.knot', { index: String(target.index), knots: parametrizationWords(t, state) });
    case 'system-row':
      return t('exercise.prompt.systemRow', { row: target.row, axis: target.axis, curve });
    case 'thomas-step': {
      const quantity = message(THOMAS_NAMES[target.quantity], { row: String(target.row) });
      return target.axis === null
        ? t('exercise.prompt.thomas', { quantity, curve })
        : t('exercise.prompt.thomasAxis', { quantity, axis: target.axis, curve });
    }
  }
}

/** A knot exercise's parametrization: "chordal", or "centripetal (α = 0.5)". */
function parametrizationWords(t: Translator, state: EditorState): string {
  return state.curve.parametrization === 'centripetal'
    ? t('exercise.curve.centripetal', { alpha: formatNumber(state.curve.alpha) })
    : t(PARAMETRIZATION_NAMES[state.curve.parametrization]);
}

/** The curve in words: shape, method (with c), knots and, when clamped, the end slopes. */
function curveWords(t: Translator, state: EditorState): string {
  // A closed C² spline is periodic: it has no end condition.
  const method =
    state.curve.closed && state.curve.family === 'natural'
      ? t('exercise.curve.periodic')
      : methodName(t, state.curve.family, state.curve.end);
  const tension = state.curve.family === 'cardinal' ? t('exercise.curve.tension', { tension: formatNumber(state.curve.tension) }) : '';
  const knots =
    state.curve.parametrization === 'centripetal'
      ? t('exercise.curve.centripetalKnots', { alpha: formatNumber(state.curve.alpha) })
      : t(KNOTS_NAMES[state.curve.parametrization]);
  const clamped =
    readsEndSlopes(state.curve) && !state.curve.closed
      ? t('exercise.curve.endSlopes', { start: slopePair(state.curve.endSlopes[0]), end: slopePair(state.curve.endSlopes[1]) })
      : '';
  const shape = t(state.curve.closed ? 'exercise.curve.closed' : 'exercise.curve.open');
  return t('exercise.curve', { shape, method, tension, knots, clamped });
}

function slopePair([x, y]: readonly [number, number]): Message {
  return message('format.pair', { x: formatNumber(x), y: formatNumber(y) });
}

/** The question of a B-spline exercise: the value asked at u, on the curve of its degree. */
export function bsplinePromptOf(t: Translator, exercise: BSplineExercise): string {
  const { target, bspline, parameter, span } = exercise;
  const common = { degree: String(bspline.degree), u: formatNumber(parameter), index: String(target.index) };
  switch (target.type) {
    case 'basis-value':
      return t('exercise.prompt.basisValue', common);
    case 'de-boor-step':
      return t('exercise.prompt.deBoorStep', {
        ...common,
        span,
        level: String(target.level),
        previous: String(target.index - 1),
        below: String(target.level - 1),
      });
    case 'weight-effect':
      return t('exercise.prompt.weightEffect', { ...common, weight: formatNumber(target.weight), axis: target.axis });
  }
}

/** The knot vector (and, where they are not all 1 or the question is about one, the weights) of a B-spline exercise, in sentences. */
export function bsplineCurveWords(t: Translator, exercise: BSplineExercise): string[] {
  const list = (values: readonly number[]): string =>
    values.map((value) => t.number(formatNumber(value))).join(t('exercise.answerSeparator'));
  const { knots, weights } = exercise.bspline;
  const words = [t('exercise.bspline.knots', { knots: list(knots) })];
  if (exercise.kind === 'weight-effect' || weights.some((w) => w !== 1))
    words.push(t('exercise.bspline.weights', { weights: list(weights) }));
  return words;
}

/**
 * The question of a curve exercise: what to pick on which curve (its shape and the settings that
 * are not the question: the knots of a method question, the method of a knots question), or the
 * goal of "make it so" with its target and tolerance.
 */
export function curvePromptOf(t: Translator, exercise: CurveExercise): string {
  if (exercise.kind === 'make-it-so') {
    const tolerance = formatNumber(exercise.tolerance);
    return t(`exercise.prompt.goal.${exercise.goal.type}` as MessageKey, { ...goalValues(exercise.goal), tolerance });
  }
  const { curve, question } = exercise;
  const shape = t(curve.closed ? 'exercise.curve.closed' : 'exercise.curve.open');
  const knots = t(KNOTS_NAMES[curve.parametrization ?? 'uniform']);
  const method = curve.method === 'natural' ? t('names.spline.natural') : t('exercise.choice.catmullRom');
  return t(`exercise.prompt.which.${question}` as MessageKey, { shape, knots, method });
}

/** The words of one choice, as the question offers it: a method, an end condition, a tension or knots. */
export function choiceWords(t: Translator, choice: CurveChoice, question: CurveQuestion): string {
  const tension = formatNumber(choice.tension ?? 0);
  switch (question) {
    case 'tension':
      return t('exercise.choice.tension', { tension });
    case 'parametrization':
      return choice.parametrization === 'centripetal'
        ? t('exercise.choice.centripetal', { alpha: formatNumber(choice.alpha ?? 0) })
        : t(PARAMETRIZATION_LABELS[choice.parametrization]);
    default:
      break;
  }
  switch (choice.method) {
    case 'cardinal':
      return choice.tension === 0 ? t('exercise.choice.catmullRom') : t('exercise.choice.cardinal', { tension });
    case 'clamped': {
      const [start, end] = choice.endSlopes ?? [
        [0, 0],
        [0, 0],
      ];
      return t('exercise.choice.clamped', { start: slopePair(start), end: slopePair(end) });
    }
    case 'natural':
      return t(question === 'method' ? FAMILY_LABELS.natural : END_LABELS.natural);
    case 'not-a-knot':
      return t(END_LABELS['not-a-knot']);
    default:
      // Finite differences (and the methods no question offers).
      return t(FAMILY_LABELS[choice.method]);
  }
}
