/**
 * Stage 3 of the pipeline: compute the slopes (MATH.md, "Slopes").
 * - Finite differences and cardinal: one sub-step per knot, the slope formula with its numbers.
 * - The C2 family: one sub-step per row of the system (derived from its C2 or end condition), then
 *   the Thomas algorithm row by row: forward elimination (w_i, c'_i, d'_i), back substitution; for a
 *   closed curve the Sherman-Morrison parts on top (γ and A', z, the factor, the corrected slopes).
 * Every result shown is the core's number; the substitutions only put the inputs in.
 */
import type { Solution, TridiagonalSystem, Vec2 } from '../../core/types';
import { PARABOLA_POINT_COUNT } from '../../state/state';
import { isClosed, pointAt, secantSlope, slopeAt, spanAt, wrapIndex } from '../../core/curve-parts';
import { pairAt } from '../../core/layout';
import { block, math, type FormulaBlock, type Paragraph, type Step, type StepInput, type StepValue } from './step-types';
import { frac, texNumber, texOperand, texPair, type DerivationLine, type Formula } from '../../ui/tex';

/** The two coordinates every formula acts on separately. */
const COORDINATES = [
  ['x', 0],
  ['y', 1],
] as const;

type Coordinate = (typeof COORDINATES)[number][0];

/** How many of z's entries the Sherman-Morrison step lists before "…". */
const MAX_LISTED_ENTRIES = 8;

/** Finite differences and cardinal: one sub-step per knot. The C2 family: see systemPhase. */
export function slopeStepCount(solution: Solution): number {
  const system = solution.system;
  const n = solution.pointCount;
  if (system === null) return n;
  return system.cyclic ? CYCLIC_PHASE_COUNTS.reduce((sum, count) => sum + count(n), 0) : 3 * n;
}

export function buildSlopeStep(index: number, input: StepInput): Step {
  const system = input.solution.system;
  if (system === null) return input.state.family === 'cardinal' ? cardinalStep(index, input) : finiteDifferenceStep(index, input);
  const { phase, row } = systemPhase(index, input.solution.pointCount, system.cyclic);
  const solve = new SystemReader(system, input);
  switch (phase) {
    case 'row':
      return systemRowStep(row, solve);
    case 'setup':
      return shermanMorrisonSetupStep(solve);
    case 'forward':
      return forwardStep(row, solve);
    case 'back':
      return backStep(row, solve);
    case 'z':
      return correctionVectorStep(solve);
    case 'factor':
      return factorStep(solve);
    case 'correction':
      return correctedSlopeStep(row, solve);
  }
}

/** The phases of the C2 family's sub-steps, in order. */
type SystemPhase = 'row' | 'setup' | 'forward' | 'back' | 'z' | 'factor' | 'correction';

const OPEN_PHASES: readonly SystemPhase[] = ['row', 'forward', 'back'];
const CYCLIC_PHASES: readonly SystemPhase[] = ['row', 'setup', 'forward', 'back', 'z', 'factor', 'correction'];
/** How many sub-steps each cyclic phase has for n rows. */
const CYCLIC_PHASE_COUNTS: readonly ((n: number) => number)[] = [(n) => n, () => 1, (n) => n, (n) => n, () => 1, () => 1, (n) => n];

/** Sub-step `index` of the C2 family as a phase and the row it is about (back substitution runs upwards). */
function systemPhase(index: number, n: number, cyclic: boolean): { readonly phase: SystemPhase; readonly row: number } {
  const phases = cyclic ? CYCLIC_PHASES : OPEN_PHASES;
  let start = 0;
  for (const [k, phase] of phases.entries()) {
    const count = cyclic ? (CYCLIC_PHASE_COUNTS[k] ?? (() => 1))(n) : n;
    if (index < start + count) {
      const offset = index - start;
      return { phase, row: phase === 'back' ? n - 1 - offset : offset };
    }
    start += count;
  }
  return { phase: phases[phases.length - 1] ?? 'back', row: 0 };
}

/** A derivation line per coordinate: `substitute` puts coordinate c's numbers in, `results` are the core's. */
function coordinateLines(lhs: (c: Coordinate) => string, substitute: ((c: Coordinate, k: 0 | 1) => string) | null, results: Vec2): DerivationLine[] {
  return COORDINATES.map(([c, k]) => ({
    label: c,
    lhs: lhs(c),
    ...(substitute === null ? {} : { substituted: substitute(c, k) }),
    result: texNumber(results[k]),
  }));
}

/** Index labels of a curve: wrapped modulo n on a closed curve (P_{-1} is P_{n-1}). */
function indexLabel(index: number, n: number, closed: boolean): string {
  return String(closed ? wrapIndex(index, n) : index);
}

/** m_knot, rounded with the scale the points panel gives it: the larger of |x′| and |y′|. */
function slopeValue(solution: Solution, knot: number): StepValue {
  const slope = slopeAt(solution, knot);
  const scale = Math.max(Math.abs(slope[0]), Math.abs(slope[1]));
  return { key: `slopes[${knot}]`, label: `m_{${knot}}`, values: slope, scales: [scale, scale] };
}

/** Finite differences at knot k: the plain average of v_{k-1} and v_k, one-sided at open ends. */
function finiteDifferenceStep(k: number, { state, solution }: StepInput): Step {
  const n = solution.pointCount;
  const closed = isClosed(solution);
  const at = (j: number): string => indexLabel(j, n, closed);
  const p = (j: number): Vec2 => pointAt(state.points, j);
  const h = (j: number): number => spanAt(solution, j);
  const slope = slopeAt(solution, k);
  let formula: Formula;
  let prose: Paragraph;
  if (closed || (k > 0 && k < n - 1)) {
    const symbols = (c: string): string => `${frac(`${c}_{${at(k + 1)}} - ${c}_{${at(k)}}`, `2h_{${at(k)}}`)} + ${frac(`${c}_{${at(k)}} - ${c}_{${at(k - 1)}}`, `2h_{${at(k - 1)}}`)}`;
    formula = {
      lhs: `x'_{${k}}`,
      symbols: symbols('x'),
      lines: coordinateLines(
        (c) => `${c}'_{${k}}`,
        (_c, i) => `${frac(`${texNumber(p(k + 1)[i])} - ${texOperand(p(k)[i])}`, `2\\cdot ${texOperand(h(k))}`)} + ${frac(`${texNumber(p(k)[i])} - ${texOperand(p(k - 1)[i])}`, `2\\cdot ${texOperand(h(k - 1))}`)}`,
        slope,
      ),
    };
    prose = ['An inner knot: the plain average of the secant slopes ', math(`v_{${at(k - 1)}}`), ' and ', math(`v_{${at(k)}}`), ' on either side (the same formula for y).'];
  } else {
    const [a, b] = k === 0 ? [0, 1] : [n - 2, n - 1];
    formula = {
      lhs: `x'_{${k}}`,
      symbols: frac(`x_{${b}} - x_{${a}}`, `h_{${a}}`),
      lines: coordinateLines((c) => `${c}'_{${k}}`, (_c, i) => frac(`${texNumber(p(b)[i])} - ${texOperand(p(a)[i])}`, texNumber(h(a))), slope),
    };
    prose = [k === 0 ? 'The first knot has only one neighbour: the one-sided difference, the secant slope ' : 'The last knot has only one neighbour: the one-sided difference, the secant slope ', math(`v_{${a}}`), '.'];
  }
  return {
    title: `Slope at knot ${k}`,
    prose: [prose],
    blocks: [block([formula])],
    values: [slopeValue(solution, k)],
    focus: { kind: 'point', index: k },
    evaluation: null,
  };
}

/** v_j = (P_{j+1} - P_j)/h_j in symbols and with numbers (an input of the cardinal formula). */
function secantFormula(j: number, { state, solution }: StepInput): Formula {
  const n = solution.pointCount;
  const closed = isClosed(solution);
  const at = (i: number): string => indexLabel(i, n, closed);
  const secant = secantSlope(state.points, solution, j) ?? [Number.NaN, Number.NaN];
  return {
    lhs: `v_{${at(j)}}`,
    symbols: frac(`P_{${at(j + 1)}} - P_{${at(j)}}`, `h_{${at(j)}}`),
    lines: [{ substituted: frac(`${texPair(pointAt(state.points, j + 1))} - ${texPair(pointAt(state.points, j))}`, texNumber(spanAt(solution, j))), result: texPair(secant) }],
  };
}

/** Cardinal at knot k: (1-c) times the Catmull-Rom tangent, the secants weighted by the opposite interval. */
function cardinalStep(k: number, input: StepInput): Step {
  const { state, solution } = input;
  const n = solution.pointCount;
  const closed = isClosed(solution);
  const at = (j: number): string => indexLabel(j, n, closed);
  const h = (j: number): number => spanAt(solution, j);
  const slope = slopeAt(solution, k);
  const scale = texOperand(1 - state.tension);
  const secantOf = (j: number): Vec2 => secantSlope(state.points, solution, j) ?? [Number.NaN, Number.NaN];
  const prose: Paragraph[] = [];
  let secants: Formula[];
  let formula: Formula;
  if (closed || (k > 0 && k < n - 1)) {
    secants = [secantFormula(k - 1, input), secantFormula(k, input)];
    const [before, after] = [secantOf(k - 1), secantOf(k)];
    formula = {
      lhs: `x'_{${k}}`,
      symbols: `(1-c)${frac(`h_{${at(k)}} v_{${at(k - 1)}} + h_{${at(k - 1)}} v_{${at(k)}}`, `h_{${at(k - 1)}} + h_{${at(k)}}`)}`,
      lines: coordinateLines(
        (c) => `${c}'_{${k}}`,
        (_c, i) => `${scale}${frac(`${texOperand(h(k))}\\cdot ${texOperand(before[i])} + ${texOperand(h(k - 1))}\\cdot ${texOperand(after[i])}`, `${texNumber(h(k - 1))} + ${texOperand(h(k))}`)}`,
        slope,
      ),
    };
    prose.push(['An inner knot: the secant slopes on either side, each weighted by the length of the opposite interval, then scaled by ', math('1 - c'), '.']);
    if (state.parametrization === 'uniform') prose.push(['With uniform knots (all ', math('h = 1'), ') this is the notes\u2019 ', math(`(1-c)\\,${frac(`x_{${at(k + 1)}} - x_{${at(k - 1)}}`, '2')}`), '.']);
  } else {
    const j = k === 0 ? 0 : n - 2;
    secants = [secantFormula(j, input)];
    const secant = secantOf(j);
    formula = {
      lhs: `x'_{${k}}`,
      symbols: `(1-c)\\,v_{${j}}`,
      lines: coordinateLines((c) => `${c}'_{${k}}`, (_c, i) => `${scale}\\cdot ${texOperand(secant[i])}`, slope),
    };
    prose.push([k === 0 ? 'The first knot: ' : 'The last knot: ', math('1 - c'), ' times the one secant slope beside it.']);
  }
  return {
    title: `Slope at knot ${k}`,
    prose,
    blocks: [block(secants), block([formula])],
    values: [slopeValue(solution, k)],
    focus: { kind: 'point', index: k },
    evaluation: null,
  };
}

/**
 * Reads the system and its recorded steps by the Thomas algorithm's names: row i is
 * a_i m_{i-1} + b_i m_i + c_i m_{i+1} = d_i. For a cyclic system the algorithm runs on A'
 * (no corners, b'_0 = b_0 - γ, b'_{n-1} = b_{n-1} - a_0 c_{n-1}/γ).
 */
class SystemReader {
  readonly n: number;
  readonly cyclic: boolean;
  readonly system: TridiagonalSystem;
  readonly input: StepInput;

  constructor(system: TridiagonalSystem, input: StepInput) {
    this.system = system;
    this.input = input;
    this.n = system.diagonal.length;
    this.cyclic = system.cyclic;
  }

  a(i: number): number {
    return this.system.lower[i] ?? Number.NaN;
  }
  b(i: number): number {
    return this.system.diagonal[i] ?? Number.NaN;
  }
  c(i: number): number {
    return this.system.upper[i] ?? Number.NaN;
  }
  d(i: number): Vec2 {
    return pairAt(this.system.rhs, i);
  }
  /** γ of Sherman-Morrison (cyclic only). */
  get gamma(): number {
    return this.system.steps.cyclic?.gamma ?? Number.NaN;
  }
  /** The entries of the matrix the Thomas algorithm runs on: A itself (open) or A' (cyclic). */
  bandA(i: number): number {
    return i === 0 ? 0 : this.a(i);
  }
  bandB(i: number): number {
    if (!this.cyclic) return this.b(i);
    if (i === 0) return this.b(0) - this.gamma;
    if (i === this.n - 1) return this.b(i) - (this.a(0) * this.c(this.n - 1)) / this.gamma;
    return this.b(i);
  }
  bandC(i: number): number {
    return i === this.n - 1 ? 0 : this.c(i);
  }
  w(i: number): number {
    return this.system.steps.pivot[i] ?? Number.NaN;
  }
  cPrime(i: number): number {
    return this.system.steps.upperPrime[i] ?? Number.NaN;
  }
  dPrime(i: number): Vec2 {
    return pairAt(this.system.steps.rhsPrime, i);
  }
  /** The back substitution's result: the slopes (open) or ŷ, the solution of A' ŷ = d (cyclic). */
  x(i: number): Vec2 {
    return pairAt(this.system.steps.solution, i);
  }
  /** The symbol of the back substitution's unknown: m_i (open) or \hat m_i (cyclic). */
  xSymbol(i: number | string, c?: Coordinate): string {
    const base = c === undefined ? 'm' : `${c}'`;
    return this.cyclic ? `\\hat{${base}}_{${i}}` : `${base}_{${i}}`;
  }
}

/** The row's derivation: which condition it comes from, in symbols. */
interface RowDerivation {
  readonly title: string;
  readonly prose: Paragraph[];
  /** The condition and the row it becomes, in symbols. */
  readonly condition: Formula[];
  /** Each coefficient: its formula in h with the numbers put in (results are the core's). */
  readonly coefficients: Formula[];
  /** d_i for x and y. */
  readonly rhs: Formula;
  /** The secant slopes the right-hand side uses, if any. */
  readonly secants?: Formula[];
}

/** Row i of the system, derived from its condition (C2, natural end, clamped end or not-a-knot). */
function systemRowStep(i: number, reader: SystemReader): Step {
  const derivation = rowDerivation(i, reader);
  const n = reader.n;
  const m = (j: number): string => `x'_{${indexLabel(j, n, reader.cyclic)}}`;
  const terms: string[] = [];
  if (reader.a(i) !== 0 || (reader.cyclic && i === 0)) terms.push(`${texNumber(reader.a(i))}\\,${m(i - 1)}`);
  terms.push(`${texOperand(reader.b(i))}\\,${m(i)}`);
  if (reader.c(i) !== 0 || (reader.cyclic && i === n - 1)) terms.push(`${texOperand(reader.c(i))}\\,${m(i + 1)}`);
  const assembled: Formula = {
    lhs: terms.join(' + '),
    symbols: `d_{${i}}`,
    lines: [{ label: 'x', result: texNumber(reader.d(i)[0]) }, { label: 'y', lhs: terms.join(' + ').replaceAll("x'", "y'"), result: texNumber(reader.d(i)[1]) }],
  };
  return {
    title: derivation.title,
    prose: derivation.prose,
    blocks: [
      block(derivation.condition),
      block(derivation.coefficients, ['The coefficients of the row:']),
      ...(derivation.secants === undefined ? [] : [block(derivation.secants, ['The secant slopes it uses:'])]),
      block([derivation.rhs], ['Its right-hand side, for x and for y:']),
      block([assembled], ['Row ', math(String(i)), ' of the system, as it enters the matrix panel:']),
    ],
    values: [
      { key: `system.lower[${i}]`, label: `a_{${i}}`, values: [reader.a(i)] },
      { key: `system.diagonal[${i}]`, label: `b_{${i}}`, values: [reader.b(i)] },
      { key: `system.upper[${i}]`, label: `c_{${i}}`, values: [reader.c(i)] },
      { key: `system.rhs[${i}]`, label: `d_{${i}}`, values: reader.d(i) },
    ],
    focus: { kind: 'point', index: i },
    evaluation: null,
  };
}

function rowDerivation(i: number, reader: SystemReader): RowDerivation {
  const { state } = reader.input;
  const n = reader.n;
  if (reader.cyclic || (i > 0 && i < n - 1)) return interiorRow(i, reader);
  if (state.end === 'clamped') return clampedRow(i, reader);
  if (state.end === 'not-a-knot') return n === PARABOLA_POINT_COUNT ? parabolaRow(i, reader) : notAKnotRow(i, reader);
  return naturalEndRow(i, reader);
}

/** Shorthands for a derivation: labels with wrap-around, points, spans and coefficient formulas. */
function rowTools(reader: SystemReader) {
  const { state, solution } = reader.input;
  const n = reader.n;
  const at = (j: number): string => indexLabel(j, n, reader.cyclic);
  const h = (j: number): number => spanAt(solution, j);
  const p = (j: number): Vec2 => pointAt(state.points, j);
  const coefficient = (lhs: string, symbols: string, substituted: string | null, result: number): Formula => ({
    lhs,
    symbols,
    lines: [{ ...(substituted === null ? {} : { substituted }), result: texNumber(result) }],
  });
  return { at, h, p, coefficient };
}

/** An interior (or periodic) row: C2 at u_i, x''_[i-1](1) = x''_[i](0). */
function interiorRow(i: number, reader: SystemReader): RowDerivation {
  const { at, h, p, coefficient } = rowTools(reader);
  const [l, r] = [at(i - 1), at(i)];
  const next = at(i + 1);
  const lhs = `h_{${r}} x'_{${l}} + 2(h_{${l}} + h_{${r}})\\,x'_{${r}} + h_{${l}} x'_{${next}}`;
  const rhsSymbols = (c: string): string => `3${frac(`h_{${r}}`, `h_{${l}}`)}(${c}_{${r}} - ${c}_{${l}}) + 3${frac(`h_{${l}}`, `h_{${r}}`)}(${c}_{${next}} - ${c}_{${r}})`;
  const prose: Paragraph[] = [['Row ', math(String(i)), ' says that the curve bends continuously through ', math(`P_{${r}}`), ': the second derivative at the end of interval ', math(l), ' equals the one at the start of interval ', math(r), '. Put the Hermite coefficients in and multiply by ', math(`h_{${l}} h_{${r}}/2`), ':']];
  if (reader.cyclic && i === 0) prose.push(['The curve is closed, so the interval before ', math('P_0'), ' is interval ', math(l), ': ', math(`a_0`), ' multiplies ', math(`x'_{${l}}`), ', the corner entry at the top right of the matrix.']);
  if (reader.cyclic && i === reader.n - 1) prose.push(['The curve is closed, so ', math(`x'_{${next}}`), ' is ', math("x'_0"), ': ', math(`c_{${i}}`), ' is the corner entry at the bottom left of the matrix.']);
  return {
    title: `Row ${i}: C² at knot ${r}`,
    prose,
    condition: [
      { lhs: `x''_{[${l}]}(1)`, symbols: `x''_{[${r}]}(0)`, lines: [] },
      { lhs, symbols: rhsSymbols('x'), lines: [] },
    ],
    coefficients: [
      coefficient(`a_{${i}}`, `h_{${r}}`, null, reader.a(i)),
      coefficient(`b_{${i}}`, `2(h_{${l}} + h_{${r}})`, `2(${texNumber(h(i - 1))} + ${texOperand(h(i))})`, reader.b(i)),
      coefficient(`c_{${i}}`, `h_{${l}}`, null, reader.c(i)),
    ],
    rhs: {
      lhs: `d_{${i}}`,
      symbols: rhsSymbols('x'),
      lines: coordinateLines(
        () => `d_{${i}}`,
        (_c, k) => `3\\cdot${frac(texNumber(h(i)), texNumber(h(i - 1)))}(${texNumber(p(i)[k])} - ${texOperand(p(i - 1)[k])}) + 3\\cdot${frac(texNumber(h(i - 1)), texNumber(h(i)))}(${texNumber(p(i + 1)[k])} - ${texOperand(p(i)[k])})`,
        reader.d(i),
      ),
    },
  };
}

/** Row 0 or n-1 of the natural end condition: x'' = 0 at the end. */
function naturalEndRow(i: number, reader: SystemReader): RowDerivation {
  const { h, p, coefficient } = rowTools(reader);
  const first = i === 0;
  const j = first ? 0 : i - 1;
  const [a, b] = [j, j + 1];
  const rhsSymbols = (c: string): string => `3(${c}_{${b}} - ${c}_{${a}})`;
  const lhs = first ? `2h_{0} x'_{0} + h_{0} x'_{1}` : `h_{${j}} x'_{${j}} + 2h_{${j}} x'_{${i}}`;
  const coefficients = first
    ? [coefficient('b_{0}', '2h_{0}', `2\\cdot ${texOperand(h(0))}`, reader.b(0)), coefficient('c_{0}', 'h_{0}', null, reader.c(0))]
    : [coefficient(`a_{${i}}`, `h_{${j}}`, null, reader.a(i)), coefficient(`b_{${i}}`, `2h_{${j}}`, `2\\cdot ${texOperand(h(j))}`, reader.b(i))];
  return {
    title: `Row ${i}: natural end, x″ = 0 at knot ${i}`,
    prose: [['The natural end condition: no curvature at ', math(`P_{${i}}`), ', so ', math(`x''_{[${j}]}(${first ? 0 : 1}) = 0`), '. With the Hermite coefficients and times ', math(`h_{${j}}/2`), ' it becomes:']],
    condition: [
      { lhs: `x''_{[${j}]}(${first ? 0 : 1})`, symbols: '0', lines: [] },
      { lhs, symbols: rhsSymbols('x'), lines: [] },
    ],
    coefficients,
    rhs: {
      lhs: `d_{${i}}`,
      symbols: rhsSymbols('x'),
      lines: coordinateLines(() => `d_{${i}}`, (_c, k) => `3(${texNumber(p(b)[k])} - ${texOperand(p(a)[k])})`, reader.d(i)),
    },
  };
}

/** Row 0 or n-1 of a clamped end: m = s, the given end slope. */
function clampedRow(i: number, reader: SystemReader): RowDerivation {
  const { coefficient } = rowTools(reader);
  const first = i === 0;
  const s = first ? 's_0' : 's_1';
  const given = reader.input.state.endSlopes[first ? 0 : 1];
  return {
    title: `Row ${i}: clamped end, the slope at knot ${i} is given`,
    prose: [['A clamped end: the slope at ', math(`P_{${i}}`), ' is not computed but given, ', math(`${s} = ${texPair(given)}`), '. The row is simply ', math(`x'_{${i}} = ${s}`), '.']],
    condition: [{ lhs: `x'_{${i}}`, symbols: s, lines: [] }],
    coefficients: [coefficient(`b_{${i}}`, '1', null, reader.b(i))],
    rhs: { lhs: `d_{${i}}`, symbols: s, lines: coordinateLines(() => `d_{${i}}`, null, reader.d(i)) },
  };
}

/** Row 0 or n-1 of not-a-knot (n >= 4): x''' continuous at u_1 (or u_{n-2}), m_2 (or m_{n-3}) eliminated. */
function notAKnotRow(i: number, reader: SystemReader): RowDerivation {
  const { h, coefficient } = rowTools(reader);
  const { state, solution } = reader.input;
  const first = i === 0;
  // Outer interval (at the end) and inner interval (next to it), as in the core.
  const [outer, inner] = first ? [0, 1] : [i - 1, i - 2];
  const [ho, hi] = [h(outer), h(inner)];
  const vOuter = secantSlope(state.points, solution, outer) ?? [Number.NaN, Number.NaN];
  const vInner = secantSlope(state.points, solution, inner) ?? [Number.NaN, Number.NaN];
  const joint = first ? 1 : i - 1;
  const span = `h_{${outer}} + h_{${inner}}`;
  const rhsSymbols = `${frac(`(h_{${outer}} + 2(${span}))\\,h_{${inner}} v_{${outer}} + h_{${outer}}^2 v_{${inner}}`, span)}`;
  const lhs = first ? `h_{1} x'_{0} + (h_{0} + h_{1})\\,x'_{1}` : `(${span})\\,x'_{${i - 1}} + h_{${inner}} x'_{${i}}`;
  const outerCoefficient = coefficient(`b_{${i}}`, `h_{${inner}}`, null, reader.b(i));
  const innerCoefficient = first
    ? coefficient('c_{0}', span, `${texNumber(ho)} + ${texOperand(hi)}`, reader.c(0))
    : coefficient(`a_{${i}}`, span, `${texNumber(ho)} + ${texOperand(hi)}`, reader.a(i));
  return {
    title: `Row ${i}: not-a-knot at knot ${joint}`,
    prose: [
      ['Not-a-knot: the third derivative is continuous at ', math(`u_{${joint}}`), ', so intervals ', math(String(Math.min(outer, inner))), ' and ', math(String(Math.max(outer, inner))), ' are one cubic. Eliminating ', math(`x'_{${first ? 2 : i - 2}}`), ' with the C² row ', math(String(joint)), ' keeps the system tridiagonal (this row is not diagonally dominant):'],
    ],
    condition: [
      { lhs: `x'''_{[${Math.min(outer, inner)}]}(1)`, symbols: `x'''_{[${Math.max(outer, inner)}]}(0)`, lines: [] },
      { lhs, symbols: rhsSymbols, lines: [] },
    ],
    coefficients: first ? [outerCoefficient, innerCoefficient] : [innerCoefficient, outerCoefficient],
    secants: [secantFormula(Math.min(outer, inner), reader.input), secantFormula(Math.max(outer, inner), reader.input)],
    rhs: {
      lhs: `d_{${i}}`,
      symbols: rhsSymbols,
      lines: coordinateLines(
        () => `d_{${i}}`,
        (_c, k) => frac(`(${texNumber(ho)} + 2(${texNumber(ho)} + ${texOperand(hi)}))\\cdot ${texOperand(hi)}\\cdot ${texOperand(vOuter[k])} + ${texOperand(ho)}^2\\cdot ${texOperand(vInner[k])}`, `${texNumber(ho)} + ${texOperand(hi)}`),
        reader.d(i),
      ),
    },
  };
}

/** Not-a-knot with 3 points: the interpolating parabola, whose mean end slope on each interval is its secant. */
function parabolaRow(i: number, reader: SystemReader): RowDerivation {
  const { coefficient } = rowTools(reader);
  const { state, solution } = reader.input;
  const j = i === 0 ? 0 : 1;
  const secant = secantSlope(state.points, solution, j) ?? [Number.NaN, Number.NaN];
  return {
    title: `Row ${i}: not-a-knot with 3 points (the parabola)`,
    prose: [['With 3 points both not-a-knot conditions ask for one cubic through all of them: the interpolating parabola. Its slope is linear in ', math('u'), ', so on interval ', math(String(j)), ' the mean of the two end slopes is the secant slope:']],
    condition: [{ lhs: `x'_{${j}} + x'_{${j + 1}}`, symbols: `2 v_{${j}}`, lines: [] }],
    coefficients: [coefficient(`b_{${i}}`, '1', null, reader.b(i)), i === 0 ? coefficient('c_{0}', '1', null, reader.c(0)) : coefficient(`a_{${i}}`, '1', null, reader.a(i))],
    secants: [secantFormula(j, reader.input)],
    rhs: { lhs: `d_{${i}}`, symbols: `2 v_{${j}}`, lines: coordinateLines(() => `d_{${i}}`, (_c, k) => `2\\cdot ${texOperand(secant[k])}`, reader.d(i)) },
  };
}

/** The step that turns the cyclic system into A' plus a rank-one term (Sherman-Morrison). */
function shermanMorrisonSetupStep(reader: SystemReader): Step {
  const n = reader.n;
  const last = n - 1;
  return {
    title: 'Sherman-Morrison: removing the corners',
    prose: [
      ['The matrix of a closed curve has two corner entries, ', math(`a_0`), ' and ', math(`c_{${last}}`), ', so it is not tridiagonal. Write it as a tridiagonal ', math("A'"), ' plus a rank-one term, ', math("A = A' + u\\,v^{\\mathsf T}"), ', solve two tridiagonal systems with the Thomas algorithm, and combine them.'],
    ],
    blocks: [
      block([{ lhs: '\\gamma', symbols: '-b_0', lines: [{ substituted: `-${texOperand(reader.b(0))}`, result: texNumber(reader.gamma) }] }]),
      block([
        { lhs: 'u', symbols: `(\\gamma, 0, \\dots, 0, c_{${last}})`, lines: [{ result: `(${texNumber(reader.gamma)}, 0, \\dots, 0, ${texNumber(reader.c(last))})` }] },
        { lhs: 'v', symbols: `(1, 0, \\dots, 0, a_0/\\gamma)`, lines: [{ result: `(1, 0, \\dots, 0, ${texNumber(reader.a(0) / reader.gamma)})` }] },
      ]),
      block(
        [
        { lhs: "b'_0", symbols: 'b_0 - \\gamma', lines: [{ substituted: `${texNumber(reader.b(0))} - ${texOperand(reader.gamma)}`, result: texNumber(reader.bandB(0)) }] },
        {
          lhs: `b'_{${last}}`,
          symbols: `b_{${last}} - ${frac(`a_0 c_{${last}}`, '\\gamma')}`,
          lines: [{ substituted: `${texNumber(reader.b(last))} - ${frac(`${texOperand(reader.a(0))}\\cdot ${texOperand(reader.c(last))}`, texNumber(reader.gamma))}`, result: texNumber(reader.bandB(last)) }],
        },
        ],
        [math("A'"), ' is ', math('A'), ' without its corners and with two diagonal entries changed, so that ', math("A' + u\\,v^{\\mathsf T}"), ' gives ', math('A'), ' back:'],
      ),
    ],
    values: [{ key: 'system.steps.cyclic.gamma', label: '\\gamma', values: [reader.gamma] }],
    focus: null,
    evaluation: null,
  };
}

/** Forward elimination at row i: w_i, c'_i, d'_i (on A' for a closed curve). */
function forwardStep(i: number, reader: SystemReader): Step {
  const matrix = reader.cyclic ? "A'" : 'A';
  const b = reader.cyclic && (i === 0 || i === reader.n - 1) ? `b'_{${i}}` : `b_{${i}}`;
  const blocks: FormulaBlock[] = [];
  if (i === 0) {
    blocks.push(block([
      { lhs: 'w_0', symbols: b, lines: [{ result: texNumber(reader.w(0)) }] },
      { lhs: "c'_0", symbols: frac('c_0', 'w_0'), lines: [{ substituted: frac(texNumber(reader.bandC(0)), texNumber(reader.w(0))), result: texNumber(reader.cPrime(0)) }] },
    ]));
    blocks.push(block([{ lhs: "d'_0", symbols: frac('d_0', 'w_0'), lines: coordinateLines(() => "d'_0", (_c, k) => frac(texNumber(reader.d(0)[k]), texNumber(reader.w(0))), reader.dPrime(0)) }]));
  } else {
    const cSymbol = i === reader.n - 1 ? (reader.cyclic ? '0' : `c_{${i}}`) : `c_{${i}}`;
    blocks.push(block([
      { lhs: `w_{${i}}`, symbols: `${b} - a_{${i}} c'_{${i - 1}}`, lines: [{ substituted: `${texNumber(reader.bandB(i))} - ${texOperand(reader.bandA(i))}\\cdot ${texOperand(reader.cPrime(i - 1))}`, result: texNumber(reader.w(i)) }] },
      { lhs: `c'_{${i}}`, symbols: frac(cSymbol, `w_{${i}}`), lines: [{ substituted: frac(texNumber(reader.bandC(i)), texNumber(reader.w(i))), result: texNumber(reader.cPrime(i)) }] },
    ]));
    blocks.push(block([
      {
        lhs: `d'_{${i}}`,
        symbols: frac(`d_{${i}} - a_{${i}} d'_{${i - 1}}`, `w_{${i}}`),
        lines: coordinateLines(() => `d'_{${i}}`, (_c, k) => frac(`${texNumber(reader.d(i)[k])} - ${texOperand(reader.bandA(i))}\\cdot ${texOperand(reader.dPrime(i - 1)[k])}`, texNumber(reader.w(i))), reader.dPrime(i)),
      },
    ]));
  }
  const prose: Paragraph[] = [
    i === 0
      ? ['Forward elimination starts at the top row of ', math(matrix), ': divide it by its pivot ', math('w_0'), ' so that its diagonal entry becomes 1.']
      : ['Forward elimination, row ', math(String(i)), ': subtract ', math(`a_{${i}}`), ' times the row above (already divided by its pivot) to clear the sub-diagonal entry, then divide by the new pivot ', math(`w_{${i}}`), '.'],
  ];
  if (i === reader.n - 1) prose.push(['The last row has no entry right of the diagonal in the band, so ', math(`c'_{${i}} = 0`), '.']);
  return {
    title: `Forward elimination, row ${i}`,
    prose,
    blocks,
    values: [
      { key: `system.steps.pivot[${i}]`, label: `w_{${i}}`, values: [reader.w(i)] },
      { key: `system.steps.upperPrime[${i}]`, label: `c'_{${i}}`, values: [reader.cPrime(i)] },
      { key: `system.steps.rhsPrime[${i}]`, label: `d'_{${i}}`, values: reader.dPrime(i) },
    ],
    focus: { kind: 'point', index: i },
    evaluation: null,
  };
}

/** Back substitution at row i (from the bottom up): x_i = d'_i - c'_i x_{i+1}. */
function backStep(i: number, reader: SystemReader): Step {
  const last = i === reader.n - 1;
  const x = (j: number | string, c?: Coordinate): string => reader.xSymbol(j, c);
  const result = reader.x(i);
  const formula: Formula = last
    ? { lhs: x(i), symbols: `d'_{${i}}`, lines: coordinateLines((c) => x(i, c), null, result) }
    : {
        lhs: x(i),
        symbols: `d'_{${i}} - c'_{${i}}\\,${x(i + 1)}`,
        lines: coordinateLines((c) => x(i, c), (_c, k) => `${texNumber(reader.dPrime(i)[k])} - ${texOperand(reader.cPrime(i))}\\cdot ${texOperand(reader.x(i + 1)[k])}`, result),
      };
  const prose: Paragraph[] = [
    last
      ? ['Back substitution starts at the bottom: after elimination the last row reads ', math(`${x(i)} = d'_{${i}}`), '.']
      : ['Back substitution, row ', math(String(i)), ': the row now reads ', math(`${x(i)} + c'_{${i}} ${x(i + 1)} = d'_{${i}}`), ', and ', math(x(i + 1)), ' is known from the row below.'],
  ];
  if (!reader.cyclic && i === 0) prose.push(['That is the last unknown: every slope ', math('m_i'), ' is known, in ', math('O(n)'), ' operations and memory.']);
  if (reader.cyclic) prose.push(['For the closed curve this solves ', math("A'\\hat{m} = d"), '; the corners are put back in the last steps.']);
  return {
    title: `Back substitution, row ${i}`,
    prose,
    blocks: [block([formula])],
    values: [{ key: `system.steps.solution[${i}]`, label: x(i), values: result }],
    focus: { kind: 'point', index: i },
    evaluation: null,
  };
}

/** z, the solution of A' z = u (cyclic), with the same pivots. */
function correctionVectorStep(reader: SystemReader): Step {
  const z = reader.system.steps.cyclic?.z ?? new Float64Array();
  const listed = Array.from(z.slice(0, MAX_LISTED_ENTRIES), (value) => texNumber(value));
  if (z.length > MAX_LISTED_ENTRIES) listed.push('\\dots');
  return {
    title: "Sherman-Morrison: solving A′z = u",
    prose: [["The same elimination (the pivots ", math('w_i'), ' and ', math("c'_i"), ' do not change) applied to the right-hand side ', math('u'), ' gives ', math('z'), ':']],
    blocks: [block([{ lhs: "A' z", symbols: 'u', lines: [{ lhs: 'z', result: `(${listed.join(',\\ ')})` }] }])],
    values: Array.from(z.slice(0, MAX_LISTED_ENTRIES), (value, i) => ({ key: `system.steps.cyclic.z[${i}]`, label: `z_{${i}}`, values: [value] })),
    focus: null,
    evaluation: null,
  };
}

/** The Sherman-Morrison factor (v·ŷ)/(1 + v·z), per coordinate. */
function factorStep(reader: SystemReader): Step {
  const cyclic = reader.system.steps.cyclic;
  const z = cyclic?.z ?? new Float64Array();
  const last = reader.n - 1;
  const ratio = reader.a(0) / reader.gamma;
  const factor = cyclic?.factor ?? [Number.NaN, Number.NaN];
  const x = (j: number, c?: Coordinate): string => reader.xSymbol(j, c);
  return {
    title: 'Sherman-Morrison: the correction factor',
    prose: [['How much of ', math('z'), ' to take away from ', math('\\hat m'), ' so that the corner entries are satisfied as well:']],
    blocks: [
      block([
        {
          lhs: 'f',
          symbols: `${frac('v\\cdot\\hat m', '1 + v\\cdot z')} = ${frac(`${x(0)} + \\frac{a_0}{\\gamma}${x(last)}`, `1 + z_0 + \\frac{a_0}{\\gamma} z_{${last}}`)}`,
          lines: coordinateLines(
            (c) => `f_${c}`,
            (_c, k) => frac(`${texNumber(reader.x(0)[k])} + ${texOperand(ratio)}\\cdot ${texOperand(reader.x(last)[k])}`, `1 + ${texOperand(z[0] ?? Number.NaN)} + ${texOperand(ratio)}\\cdot ${texOperand(z[last] ?? Number.NaN)}`),
            factor,
          ),
        },
      ]),
    ],
    values: [{ key: 'system.steps.cyclic.factor', label: 'f', values: factor }],
    focus: null,
    evaluation: null,
  };
}

/** The corrected slope m_i = ŷ_i - f z_i of a closed curve. */
function correctedSlopeStep(i: number, reader: SystemReader): Step {
  const cyclic = reader.system.steps.cyclic;
  const z = cyclic?.z[i] ?? Number.NaN;
  const factor = cyclic?.factor ?? [Number.NaN, Number.NaN];
  const slope = cyclic === null || cyclic === undefined ? [Number.NaN, Number.NaN] as const : pairAt(cyclic.solution, i);
  return {
    title: `Corrected slope at knot ${i}`,
    prose: [['The slope of the closed curve at ', math(`P_{${i}}`), ': ', math(reader.xSymbol(i)), ' minus ', math('f'), ' times ', math(`z_{${i}}`), '.']],
    blocks: [block([{ lhs: `m_{${i}}`, symbols: `${reader.xSymbol(i)} - f\\,z_{${i}}`, lines: coordinateLines((c) => `${c}'_{${i}}`, (_c, k) => `${texNumber(reader.x(i)[k])} - ${texOperand(factor[k])}\\cdot ${texOperand(z)}`, slope) }])],
    values: [{ key: `system.steps.cyclic.solution[${i}]`, label: `m_{${i}}`, values: slope }],
    focus: { kind: 'point', index: i },
    evaluation: null,
  };
}

