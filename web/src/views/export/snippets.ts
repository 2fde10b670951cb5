/**
 * Code that reproduces the current curve elsewhere: SciPy (the same knots and end condition, or
 * the same slopes) and d3-shape (the nearest d3 curve), each with a note on where it differs.
 * Numbers are written in their shortest round-trip form, so the code has the exact knots, points
 * and slopes.
 */

import type { BSplineCurve } from '../../core/bspline';
import { coefficientsOf } from '../../core/layout';
import { type D3Curve, methodRow } from '../../core/methods';
import type { Solution, Vec2 } from '../../core/types';
import { english, type Message, message, type Translator } from '../../messages';
import { type CurveState, methodOf } from '../../state/state';
import { formatExact } from '../../state/url';
import { formatNumber } from '../../ui/format';
import { KNOTS_NAMES, SPLINE_NAMES } from '../../ui/names';
import { describeBSpline, describeCurve } from './tables';

export interface Snippet {
  readonly language: 'python' | 'javascript';
  /** The code, with the note as a comment at its top (code and comments are in English, as the libraries are). */
  readonly code: string;
  /** Where the result differs from Spline Lab's curve (or that it does not), in English. */
  readonly note: string;
}

/** The d3 curve chosen for Spline Lab's curve, and how much of Spline Lab's curve it reproduces. */
export interface D3Choice {
  /** The d3-shape export, e.g. "curveCardinal". */
  readonly curve: D3Curve;
  /** Its parameter: curveCardinal's tension or curveCatmullRom's alpha. */
  readonly parameter: { readonly name: 'tension' | 'alpha'; readonly value: number } | null;
  /** d3 is given P_0 again at the end (a closed shape from an open curve). */
  readonly repeatFirstPoint: boolean;
  /** "all": the same Bézier segments; "interior": all but the first and last; "none": another curve. */
  readonly agreement: 'all' | 'interior' | 'none';
  /** Where it differs, sentence by sentence, as messages of the catalogue (the Share panel says them in the page's language). */
  readonly note: readonly Message[];
}

/** A note's sentences in `t`'s language, one after the other. */
export function noteText(t: Translator, note: readonly Message[]): string {
  return note.map((sentence) => t.say(sentence)).join(' ');
}

function pairsOf(interleaved: Float64Array, count: number): Vec2[] {
  return Array.from({ length: count }, (_, i) => [interleaved[2 * i] ?? Number.NaN, interleaved[2 * i + 1] ?? Number.NaN] as const);
}

/** Rows "[x, y]," indented by `indent`, inside brackets. */
function pairArray(pairs: readonly Vec2[], indent: string): string {
  return `[\n${pairs.map(([x, y]) => `${indent}[${formatExact(x)}, ${formatExact(y)}],`).join('\n')}\n]`;
}

/** Where the SciPy snippet's curve differs from Spline Lab's (the method registry's note). */
export function scipyNote(curve: CurveState): readonly Message[] {
  return [message(methodRow(methodOf(curve)).scipy.note)];
}

/**
 * SciPy: the natural family as `CubicSpline(u, points, bc_type=...)` with the same knots
 * ('natural', clamped as ((1, s_0), (1, s_1)), 'not-a-knot', 'periodic' when closed); finite
 * differences and cardinal as `CubicHermiteSpline(u, points, slopes)` with Spline Lab's slopes.
 * A closed curve repeats P_0 (and m_0) at u_n, as SciPy requires.
 */
export function scipySnippet(curve: CurveState, solution: Solution): Snippet {
  const n = solution.pointCount;
  const points = curve.points.slice(0, n);
  const slopes = pairsOf(solution.slopes, n);
  const first = points[0];
  const closedPoints = curve.closed && first !== undefined ? [...points, first] : points;
  const { scipy } = methodRow(methodOf(curve));
  let construct: string;
  let imports: string;
  const slopeLines: string[] = [];
  if (scipy.kind === 'interpolator') {
    imports = `from scipy.interpolate import ${scipy.name}`;
    construct = `spline = ${scipy.name}(u, points)`;
  } else if (scipy.kind === 'ppoly') {
    imports = 'from scipy.interpolate import PPoly';
    slopeLines.push(
      '# The cubics Spline Lab computed: c[k][i] multiplies (u - u_i)**(3 - k) on interval i.',
      `c = np.array(${ppolyArray(solution)})`,
    );
    construct = 'spline = PPoly(c, u)';
  } else if (scipy.kind === 'spline') {
    imports = 'from scipy.interpolate import CubicSpline';
    const [start, end] = curve.endSlopes;
    const bcType = curve.closed
      ? '"periodic"'
      : curve.end === 'clamped'
        ? `((1, [${formatExact(start[0])}, ${formatExact(start[1])}]), (1, [${formatExact(end[0])}, ${formatExact(end[1])}]))`
        : `"${curve.end}"`;
    construct = `spline = CubicSpline(u, points, bc_type=${bcType})`;
  } else {
    imports = 'from scipy.interpolate import CubicHermiteSpline';
    const firstSlope = slopes[0];
    const closedSlopes = curve.closed && firstSlope !== undefined ? [...slopes, firstSlope] : slopes;
    slopeLines.push(
      `# The slopes m_i = dP/du that Spline Lab computed (${curve.family === 'cardinal' ? 'cardinal' : 'finite differences'}).`,
      `slopes = np.array(${pairArray(closedSlopes, '    ')})`,
    );
    construct = 'spline = CubicHermiteSpline(u, points, slopes)';
  }
  const note = noteText(english, scipyNote(curve));
  const code = [
    `# Spline Lab: ${describeCurve(curve)}`,
    `# ${note}`,
    'import numpy as np',
    imports,
    '',
    `# The knots u_i (${curve.parametrization})${curve.closed ? ', up to u_n where the curve is back at P_0' : ''}.`,
    `u = np.array([${Array.from(solution.knots, formatExact).join(', ')}])`,
    `points = np.array(${pairArray(closedPoints, '    ')})`,
    ...slopeLines,
    construct,
    '# spline(t) is P(t) for t in [u[0], u[-1]]; spline(t, 1) is dP/du and spline(t, 2) is d2P/du2.',
    '',
  ].join('\n');
  return { language: 'python', code, note };
}

/**
 * The core's cubics as SciPy's PPoly coefficients, shape (4, intervals, 2): c[k][i] multiplies
 * (u - u_i)^(3-k), so c[k][i] = a_{3-k} / h_i^(3-k) of interval i (ū = (u - u_i)/h_i).
 */
function ppolyArray(solution: Solution): string {
  const rows = [3, 2, 1, 0].map((power) => {
    const intervals = Array.from({ length: solution.intervalCount }, (_, i) => {
      const h = (solution.knots[i + 1] ?? Number.NaN) - (solution.knots[i] ?? Number.NaN);
      const { a0, a1, a2, a3 } = coefficientsOf(solution, i);
      const [x, y] = [a0, a1, a2, a3][power] as Vec2;
      return `[${formatExact(x / h ** power)}, ${formatExact(y / h ** power)}]`;
    });
    return `    [${intervals.join(', ')}],`;
  });
  return `[\n${rows.join('\n')}\n]`;
}

/** The d3 exponent α of a parametrization with knot steps |P_{i+1} - P_i|^α. */
function knotExponent(curve: CurveState): number | null {
  if (curve.parametrization === 'chordal') return 1;
  if (curve.parametrization === 'centripetal') return curve.alpha;
  return null;
}

/** The nearest d3-shape curve to Spline Lab's, and where it differs. */
export function chooseD3Curve(curve: CurveState): D3Choice {
  const { closed } = curve;
  const endsNote = closed ? [] : [message('snippets.d3.ends')];
  const knots = message(KNOTS_NAMES[curve.parametrization]);
  const inner: D3Choice['agreement'] = closed ? 'all' : 'interior';
  const cardinal = (tension: number, agreement: D3Choice['agreement'], note: readonly Message[]): D3Choice => ({
    curve: closed ? 'curveCardinalClosed' : 'curveCardinal',
    parameter: { name: 'tension', value: tension },
    repeatFirstPoint: false,
    agreement,
    note,
  });
  const catmullRom = (alpha: number, agreement: D3Choice['agreement'], note: readonly Message[]): D3Choice => ({
    curve: closed ? 'curveCatmullRomClosed' : 'curveCatmullRom',
    parameter: { name: 'alpha', value: alpha },
    repeatFirstPoint: false,
    agreement,
    note,
  });
  const exponent = knotExponent(curve);

  const { d3 } = methodRow(methodOf(curve));
  if (d3.kind === 'fixed') {
    return { curve: d3.curve, parameter: null, repeatFirstPoint: false, agreement: 'none', note: [message(d3.note)] };
  }
  if (d3.kind === 'shaped') {
    const cardinalShaped =
      curve.continuity === 0 &&
      curve.bias === 0 &&
      curve.knotShapes.every((shape) => shape === null || (shape.continuity === 0 && shape.bias === 0 && shape.tension === curve.tension));
    return cardinalShaped && curve.parametrization === 'uniform'
      ? cardinal(curve.tension, inner, [message('snippets.d3.cardinalShaped'), ...endsNote])
      : cardinal(curve.tension, 'none', [message('snippets.d3.kochanek-bartels')]);
  }

  if (d3.kind === 'natural') {
    const differences: Message[] = [];
    if (closed) differences.push(message('snippets.d3.noPeriodic'));
    else if (curve.end !== 'natural') differences.push(message('snippets.d3.onlyNatural', { spline: message(SPLINE_NAMES[curve.end]) }));
    if (curve.parametrization !== 'uniform') differences.push(message('snippets.d3.naturalUniformOnly', { knots }));
    return {
      curve: 'curveNatural',
      parameter: null,
      repeatFirstPoint: closed,
      agreement: differences.length === 0 ? 'all' : 'none',
      note: differences.length === 0 ? [message('snippets.d3.sameNatural')] : differences,
    };
  }

  if (curve.family === 'cardinal') {
    const c = curve.tension;
    if (curve.parametrization === 'uniform') {
      return cardinal(c, inner, [message('snippets.d3.sameTension'), ...endsNote]);
    }
    if (c === 0 && exponent !== null) {
      return catmullRom(exponent, inner, [
        message('snippets.d3.sameSteps', { steps: `|P_{i+1} - P_i|^${formatNumber(exponent)}` }),
        ...endsNote,
      ]);
    }
    return cardinal(c, 'none', [message(c === 0 ? 'snippets.d3.noCardinal' : 'snippets.d3.noCardinalTension', { knots })]);
  }

  // Finite differences.
  if (curve.parametrization === 'uniform') {
    return cardinal(0, inner, [message('snippets.d3.uniformFiniteDifference'), ...endsNote]);
  }
  if (exponent !== null) {
    return catmullRom(exponent, 'none', [message('snippets.d3.noFiniteDifference', { knots })]);
  }
  return cardinal(0, 'none', [message('snippets.d3.noCustom')]);
}

/** d3-shape: `line().curve(...)` with the nearest d3 curve (see chooseD3Curve). */
export function d3Snippet(curve: CurveState, solution: Solution): Snippet {
  const choice = chooseD3Curve(curve);
  const points = curve.points.slice(0, solution.pointCount);
  const first = points[0];
  const given = choice.repeatFirstPoint && first !== undefined ? [...points, first] : points;
  const d3Curve =
    choice.parameter === null ? choice.curve : `${choice.curve}.${choice.parameter.name}(${formatExact(choice.parameter.value)})`;
  const note = noteText(english, choice.note);
  const code = [
    `// Spline Lab: ${describeCurve(curve)}`,
    `// ${note}`,
    `import { line, ${choice.curve} } from 'd3-shape';`,
    '',
    '// d3 draws in the coordinates it is given: SVG and canvas have y down, so map the points through your scales first.',
    `const points = ${pairArray(given, '  ')};`,
    `const path = line().curve(${d3Curve})(points); // an SVG path "M...C..."`,
    '',
  ].join('\n');
  return { language: 'javascript', code, note };
}

/** Where SciPy's BSpline differs from the B-spline panel's curve (nowhere), sentence by sentence. */
export function bsplineNote(curve: BSplineCurve, state: CurveState): readonly Message[] {
  const note = [message(curve.rational ? 'snippets.bspline.rational' : 'snippets.bspline.same')];
  const end = state.bspline.interpolate;
  if (end !== null) note.push(message('snippets.bspline.interpolate', { spline: message(SPLINE_NAMES[end]) }));
  return note;
}

/**
 * SciPy: the B-spline panel's curve as `BSpline(t, c, k)` with its knot vector, control points
 * and degree (a periodic curve's wrapped control points written out); a rational curve as the
 * ratio of the B-splines of the homogeneous points (w x, w y) and of the weights w. In interpolate
 * mode (`parameters`: the points' knots u_i, null otherwise), also `make_interp_spline` through
 * the points with the same knots and end condition, which gives the same knot vector and control
 * points.
 */
export function bsplineSnippet(curve: BSplineCurve, state: CurveState, parameters: readonly number[] | null): Snippet {
  const note = noteText(english, bsplineNote(curve, state));
  const end = state.bspline.interpolate;
  const lines = [
    `# Spline Lab: ${describeBSpline(state, curve)}`,
    `# ${note}`,
    'import numpy as np',
    `from scipy.interpolate import BSpline${end === null ? '' : ', make_interp_spline'}`,
    '',
    `k = ${curve.degree}`,
    `t = np.array([${curve.knots.map(formatExact).join(', ')}])`,
    `control = np.array(${pairArray(curve.control, '    ')})`,
  ];
  if (curve.rational) {
    lines.push(
      `w = np.array([${curve.weights.map(formatExact).join(', ')}])`,
      '# Homogeneous coordinates: the B-spline of (w x, w y), divided by the B-spline of w.',
      'numerator = BSpline(t, control * w[:, None], k)',
      'denominator = BSpline(t, w, k)',
      '',
      'def curve(u):',
      '    return numerator(u) / np.asarray(denominator(u))[..., None]',
    );
  } else {
    lines.push('curve = BSpline(t, control, k)');
  }
  lines.push(`# curve(u) is C(u) for u in [t[k], t[-k-1]] = [${formatExact(curve.domain[0])}, ${formatExact(curve.domain[1])}].`);
  if (end !== null && parameters !== null) {
    const [start, finish] = state.endSlopes;
    const bcType =
      end === 'natural'
        ? '"natural"'
        : end === 'clamped'
          ? `([(1, [${formatExact(start[0])}, ${formatExact(start[1])}])], [(1, [${formatExact(finish[0])}, ${formatExact(finish[1])}])])`
          : 'None';
    lines.push(
      '',
      `# The same curve through the points: the knots u_i and the ${end} end condition${end === 'not-a-knot' ? ' (SciPy: bc_type=None)' : ''}.`,
      `u = np.array([${parameters.map(formatExact).join(', ')}])`,
      `points = np.array(${pairArray(state.points, '    ')})`,
      `through = make_interp_spline(u, points, k=3, bc_type=${bcType})`,
      '# through.t equals t and through.c equals control.',
    );
  }
  lines.push('');
  return { language: 'python', code: lines.join('\n'), note };
}
