/**
 * The answer key of the B-spline exercises for `npm run exercise` (./exercise.ts): the curve
 * (degree, knots, control points, weights), u, the target, the givens, the answer and the usual
 * wrong answers (docs/SLIPS.md); the link is the exercise alone, `#exercise=KIND,SEED`, since the
 * editor draws the curve again from the seed.
 */
import type { BSplineExercise, BSplineExerciseKind, BSplineGiven, BSplineTarget, SplineCore } from '../core';
import { latexText, type Printed, sheetNumber } from './exercise-printed';

/** The printed form of the B-spline exercise of `kind` and `seed`. */
export function bsplineExercisePrinted(core: SplineCore, kind: BSplineExerciseKind, seed: number): Printed {
  const exercise = core.bsplineExercise({ kind, seed });
  const link = `#exercise=${kind},${seed}`;
  const question = questionOf(exercise.target, exercise.parameter);
  const answer = core.bsplineExerciseAnswer({ kind, seed });
  const usualWrongAnswers = core.bsplineExerciseSlips({ kind, seed }).map(({ code, values }) => ({ slip: code, values }));
  const { bspline, parameter, span, target, givens } = exercise;
  const givenText = givens.length === 0 ? '' : ` Given: ${givens.map(latexGiven).join(', ')}.`;
  return {
    kind,
    seed,
    spec: { kind, seed },
    link,
    json: {
      spec: { kind, seed },
      link,
      question,
      bspline,
      parameter,
      span,
      target,
      givens,
      answer,
      usual_wrong_answers: usualWrongAnswers,
    },
    question,
    answerText: answer.join(' '),
    sheetItem: `${latexCurve(exercise)}${givenText}\\\\\n  Compute ${latexText(question)}.\\\\[1ex] Answer: \\rule{6cm}{0.4pt}`,
    keyItem: answer.map((value) => `$${sheetNumber(value)}$`).join(', '),
  };
}

/** The question in words: "N_2,3(u) at u = 1.5", "alpha_2,1 and d_2^1 of de Boor at u = 0.5". */
function questionOf(target: BSplineTarget, u: number): string {
  switch (target.type) {
    case 'basis-value':
      return `the basis function N_${target.index},p(u) at u = ${u}`;
    case 'de-boor-step':
      return `alpha_${target.index},${target.level} and the point d_${target.index}^${target.level} (x, y) of de Boor's algorithm at u = ${u}`;
    case 'weight-effect':
      return `the ${target.axis} coordinate of C(u) at u = ${u} once w_${target.index} = ${target.weight}`;
  }
}

function latexGiven(given: BSplineGiven): string {
  const axis = given.axis === null ? '' : `^{(${given.axis})}`;
  const symbol =
    given.quantity === 'knot'
      ? `u_{${given.index}}`
      : given.quantity === 'basis'
        ? `N_{${given.index},p}(u)`
        : given.quantity === 'weight'
          ? `w_{${given.index}}`
          : `d_{${given.index}}^{${given.level ?? 0}}`;
  return `$${symbol}${axis} = ${sheetNumber(given.value)}$`;
}

/** The curve in a sentence: degree, knots, control points and weights. */
function latexCurve({ bspline }: BSplineExercise): string {
  const points = bspline.control.map(([x, y], i) => `$P_{${i}} = (${x}, ${y})$`).join(', ');
  const weights = bspline.weights.every((w) => w === 1) ? '' : `, weights $(${bspline.weights.join(', ')})$`;
  return `Degree $p = ${bspline.degree}$, knots $(${bspline.knots.join(', ')})$; ${points}${weights}.`;
}
