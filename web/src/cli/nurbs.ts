/**
 * A NURBS case of `npm run solve` (issue 27): `{"nurbs": {"degree": 3, "knots": [...],
 * "control": [[x, y], ...], "weights": [...]}, "at": [u, ...]}` prints `values`, the points at those
 * parameters, and `derivatives`, the first derivative dC/du there. Weights may be left out (all
 * 1). The B-spline core checks the curve with its sentences: a knot vector that decreases, of the
 * wrong length for the control points and degree, or a weight that is not positive.
 */
import { type BSplineCore, SplineError, type Vec2 } from '../core';
import { message } from '../messages';

/** The fields of a NURBS case, and of its curve. */
const NURBS_CASE_FIELDS = ['name', 'nurbs', 'at'];
const NURBS_FIELDS = ['degree', 'knots', 'control', 'weights'];

/** Whether a case of the command is a NURBS case. */
export function isNurbsCase(entry: unknown): entry is Record<string, unknown> {
  return isRecord(entry) && 'nurbs' in entry;
}

/** Whether a document (one case or `{"cases": [...]}`) has a NURBS case: the B-spline core is loaded only then. */
export function hasNurbsCase(document: unknown): boolean {
  return isRecord(document) && Array.isArray(document.cases) ? document.cases.some(isNurbsCase) : isNurbsCase(document);
}

/** The case's values and first derivatives at its parameters. */
export function solvedNurbs(entry: Record<string, unknown>, bsplines: BSplineCore): object {
  unknownFields(entry, NURBS_CASE_FIELDS);
  const nurbs = entry.nurbs;
  if (!isRecord(nurbs)) throw refused(message('cli.nurbsNotObject'));
  unknownFields(nurbs, NURBS_FIELDS);
  const { degree } = nurbs;
  if (typeof degree !== 'number' || !Number.isInteger(degree)) throw refused(message('cli.nurbsDegree'));
  const weights = nurbs.weights == null ? undefined : numbers(nurbs.weights, 'weights');
  const curve = bsplines.curve({ degree, kind: 'custom', knots: numbers(nurbs.knots, 'knots'), control: pairs(nurbs.control), weights });
  const points = curve.points(numbers(entry.at, 'at'));
  return {
    ...(typeof entry.name === 'string' ? { name: entry.name } : {}),
    values: points.map((point) => point.value),
    derivatives: points.map((point) => point.first),
  };
}

function refused(reason: ReturnType<typeof message>): SplineError {
  return new SplineError('invalid-input', reason);
}

function unknownFields(record: Record<string, unknown>, known: readonly string[]): void {
  const field = Object.keys(record).find((name) => !known.includes(name));
  if (field !== undefined) throw refused(message('cli.unknownField', { name: JSON.stringify(field), known: known.join(', ') }));
}

function numbers(value: unknown, name: string): number[] {
  if (!Array.isArray(value) || !value.every((item) => typeof item === 'number')) {
    throw refused(message('cli.nurbsNumbers', { name: JSON.stringify(name) }));
  }
  return value;
}

function pairs(value: unknown): Vec2[] {
  const isPair = (item: unknown): item is Vec2 =>
    Array.isArray(item) && item.length === 2 && item.every((coordinate) => typeof coordinate === 'number');
  if (!Array.isArray(value) || !value.every(isPair)) throw refused(message('cli.nurbsControl'));
  return value;
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}
