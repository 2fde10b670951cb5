/**
 * The answer key of exercise kinds 5 and 6 for `npm run exercise` (./exercise.ts):
 * - "which one made this curve": the points, the choices (each as solve() takes its settings), the
 *   right choices (every one that makes the drawn curve) and, for each wrong one, the confusion the
 *   core names; its link is the exercise alone, `#exercise=which-curve,SEED`, since the curve's
 *   settings are the answer and the core draws them again from the seed;
 * - "make it so": the curve at the start, the goal, what the student may change, the tolerance,
 *   and a curve that meets the goal (the tension, or the points with the one moved).
 */
import { type CurveExerciseKind, choiceInput, goalValues, type MakeItSoExercise, type SplineCore, type WhichCurveExercise } from '../core';
import { english, type MessageKey, message } from '../messages';
import { latexText, type Printed, sheetNumber } from './exercise-printed';

/** What each question asks, in the key's words. */
const QUESTIONS = {
  method: 'the method',
  'end-condition': 'the end condition',
  tension: 'the tension c',
  parametrization: 'the knots',
} as const satisfies Record<WhichCurveExercise['question'], string>;

/** The printed form of the curve exercise of `kind` and `seed`. */
export function curveExercisePrinted(core: SplineCore, kind: CurveExerciseKind, seed: number): Printed {
  const exercise = core.curveExercise({ kind, seed });
  return exercise.kind === 'which-curve' ? whichCurvePrinted(core, exercise) : makeItSoPrinted(core, exercise);
}

function whichCurvePrinted(core: SplineCore, exercise: WhichCurveExercise): Printed {
  const { kind, seed, curve, choices } = exercise;
  const link = `#exercise=${kind},${seed}`;
  const question = `which of the choices is ${QUESTIONS[exercise.question]} that made the curve`;
  const answer = core.whichCurveAnswer(seed);
  const usualWrongAnswers = choices.flatMap((_, choice) => {
    const slip = answer.includes(choice) ? null : (core.gradeWhichCurve(seed, choice).slip?.code ?? null);
    return answer.includes(choice) ? [] : [{ choice, slip }];
  });
  const settings = choices.map(choiceInput);
  const listed = settings.map((setting, i) => `(${i}) ${latexText(settingWords(setting))}`).join('; ');
  return {
    kind,
    seed,
    spec: { kind, seed },
    link,
    json: {
      spec: { kind, seed },
      link,
      question,
      points: curve.points,
      closed: curve.closed,
      choices: settings,
      answer,
      usual_wrong_answers: usualWrongAnswers,
    },
    question,
    answerText: answer.join(' '),
    sheetItem: `Open \\texttt{${latexText(link)}}. ${latexPoints(curve.points)}. Which is ${QUESTIONS[exercise.question]}? ${listed}.\\\\[1ex] Answer: \\rule{3cm}{0.4pt}`,
    keyItem: answer.map((choice) => `(${choice})`).join(', '),
  };
}

function makeItSoPrinted(core: SplineCore, exercise: MakeItSoExercise): Printed {
  const { kind, seed, curve, goal, editable, tolerance } = exercise;
  const link = `#exercise=${kind},${seed}`;
  const question = english.say(message(`exercise.prompt.goal.${goal.type}` as MessageKey, { ...goalValues(goal), tolerance }));
  const solution = core.makeItSoAnswer(seed);
  const moved = solution.points.flatMap((point, i) => {
    const start = curve.points[i];
    return start !== undefined && (start[0] !== point[0] || start[1] !== point[1]) ? [{ point: i, to: point }] : [];
  });
  const answerText =
    editable === 'tension'
      ? `c=${sheetNumber(solution.tension)}`
      : moved.map(({ point, to }) => `P${point}=(${to.map(sheetNumber).join(',')})`).join(' ');
  return {
    kind,
    seed,
    spec: { kind, seed },
    link,
    json: { spec: { kind, seed }, link, question, curve, goal, editable, tolerance, answer: solution },
    question,
    answerText,
    sheetItem: `Open \\texttt{${latexText(link)}}. ${latexPoints(curve.points)}. ${latexText(question)}`,
    keyItem: latexText(answerText),
  };
}

/** A choice's settings in the key's words: "cardinal, tension 0.5, chordal". */
function settingWords(setting: ReturnType<typeof choiceInput>): string {
  const parts: string[] = [setting.method ?? 'natural'];
  if (setting.tension !== undefined) parts.push(`tension ${setting.tension}`);
  if (setting.endSlopes !== undefined) parts.push(`end slopes ${setting.endSlopes.map(([x, y]) => `(${x}, ${y})`).join(' and ')}`);
  parts.push(setting.parametrization === 'centripetal' ? `centripetal (alpha ${setting.alpha})` : (setting.parametrization ?? 'uniform'));
  return parts.join(', ');
}

function latexPoints(points: readonly (readonly [number, number])[]): string {
  return points.map(([x, y], i) => `$P_{${i}} = (${x}, ${y})$`).join(', ');
}
