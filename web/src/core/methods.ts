/**
 * The one registry of slope methods: a row per method of the core (crates/spline-core's `Method`),
 * with everything the front end needs to know of it. The input validation, the URL codec, the
 * controls, the names, the snippets, the matrix panel and the stepper read the row; nothing else
 * names a method. A new method is its Rust module, its row here and its words in the catalogue
 * (tests/methods.test.ts checks the rows against the wasm core and the Python widget).
 *
 * The editor groups the methods in families: the C2 spline's three end conditions (natural,
 * clamped, not-a-knot) are one family with an end condition, every other method is a family of
 * its own (d3-shape's model: one curve, one row).
 */
import type { MessageKey } from '../messages';

/** A setting of the curve a method reads besides the points and the knots. */
export type MethodParameter = 'tension' | 'continuity' | 'bias' | 'knotShapes' | 'endSlopes';

/**
 * How SciPy makes the same curve: `spline` the C2 family's CubicSpline(u, points, bc_type), `hermite`
 * CubicHermiteSpline(u, points, slopes) with Spline Lab's slopes, `ppoly` PPoly of Spline Lab's
 * cubics (one-sided slopes), `interpolator` the named class on the points (a function y(x)).
 */
export type ScipyEquivalent =
  | { readonly kind: 'spline' | 'hermite' | 'ppoly'; readonly note: MessageKey }
  | { readonly kind: 'interpolator'; readonly name: string; readonly note: MessageKey };

/** The d3-shape curves the snippets use. */
export type D3Curve =
  'curveNatural' | 'curveCardinal' | 'curveCardinalClosed' | 'curveCatmullRom' | 'curveCatmullRomClosed' | 'curveMonotoneX';

/**
 * The nearest d3-shape curve: chosen from the settings (`cardinal`: curveCardinal or, with chordal
 * or centripetal knots, curveCatmullRom; `natural`: curveNatural; `shaped`: curveCardinal when the
 * continuity and bias are 0), or one fixed curve with the note of how it differs.
 */
export type D3Equivalent =
  { readonly kind: 'cardinal' | 'natural' | 'shaped' } | { readonly kind: 'fixed'; readonly curve: D3Curve; readonly note: MessageKey };

/** One method of the core. */
export interface MethodRow {
  /**
   * Its name in links, the CLI, the reference file and SplineInput's `method`; in PascalCase, its
   * member of the wasm core's MethodCode (core/input.ts).
   */
  readonly method: string;
  /** The editor's family (the method menu). */
  readonly family: string;
  /** The C2 family's end condition; null for the other families. */
  readonly end: string | null;
  /** Whether it makes only a function y(x) (the function mode), never a parametric curve. */
  readonly functionsOnly: boolean;
  /** The settings it reads; the others leave its slopes as they are. */
  readonly parameters: readonly MethodParameter[];
  /** One slope per knot, or two (an incoming m⁻ beside the outgoing m⁺: Solution.incomingSlopes). */
  readonly slopesPerKnot: 1 | 2;
  /** Its family's names in the catalogue: the menu's label, the short name of running text, and at a sentence's start. */
  readonly names: { readonly label: MessageKey; readonly name: MessageKey; readonly title: MessageKey };
  /**
   * Its slope formula and end formula in the matrix panel, and whether the panel writes each slope
   * with the numbers put in (a formula linear in the points); null for the C2 family, whose panel
   * is its system.
   */
  readonly formulas: { readonly formula: MessageKey; readonly ends: MessageKey; readonly substituted: boolean } | null;
  /** The stepper's explanation of a method that needs no numbers in its words; null where the stepper writes its own. */
  readonly stepperProse: readonly MessageKey[] | null;
  readonly scipy: ScipyEquivalent;
  readonly d3: D3Equivalent;
  /** The stepper's phase of stage 3: its own per-knot formula, or the C2 family's system. */
  readonly stepperPhase: string;
}

/** The C2 family's name keys, which its three end conditions share. */
const C2_NAMES = { label: 'names.familyLabel.natural', name: 'names.family.natural', title: 'names.familyTitle.natural' } as const;

/**
 * The row of the C2 family's method for the end condition `end` (which names the method), with
 * the `parameters` that end reads: the three share their names, their system in the stepper and
 * their SciPy and d3 equivalents.
 */
function c2Row<const End extends 'natural' | 'clamped' | 'not-a-knot', const Parameters extends readonly MethodParameter[]>(
  end: End,
  parameters: Parameters,
) {
  return {
    method: end,
    family: 'natural',
    end,
    functionsOnly: false,
    parameters,
    slopesPerKnot: 1,
    names: C2_NAMES,
    formulas: null,
    stepperProse: null,
    scipy: { kind: 'spline', note: 'snippets.scipy.same' },
    d3: { kind: 'natural' },
    stepperPhase: 'system',
  } as const;
}

/** Every method, in the method menu's order (the C2 family by its end conditions). */
export const METHOD_ROWS = [
  {
    method: 'finite-difference',
    family: 'finite-difference',
    end: null,
    functionsOnly: false,
    parameters: [],
    slopesPerKnot: 1,
    names: {
      label: 'names.familyLabel.finite-difference',
      name: 'names.family.finite-difference',
      title: 'names.familyTitle.finite-difference',
    },
    formulas: { formula: 'formulas.finiteDifference', ends: 'formulas.finiteDifferenceEnds', substituted: true },
    stepperProse: null,
    scipy: { kind: 'hermite', note: 'snippets.scipy.finiteDifference' },
    d3: { kind: 'cardinal' },
    stepperPhase: 'finite-difference',
  },
  {
    method: 'cardinal',
    family: 'cardinal',
    end: null,
    functionsOnly: false,
    parameters: ['tension'],
    slopesPerKnot: 1,
    names: { label: 'names.familyLabel.cardinal', name: 'names.family.cardinal', title: 'names.familyTitle.cardinal' },
    formulas: { formula: 'formulas.cardinal', ends: 'formulas.cardinalEnds', substituted: true },
    stepperProse: null,
    scipy: { kind: 'hermite', note: 'snippets.scipy.cardinal' },
    d3: { kind: 'cardinal' },
    stepperPhase: 'cardinal',
  },
  c2Row('natural', []),
  c2Row('clamped', ['endSlopes']),
  c2Row('not-a-knot', []),
  {
    method: 'kochanek-bartels',
    family: 'kochanek-bartels',
    end: null,
    functionsOnly: false,
    parameters: ['tension', 'continuity', 'bias', 'knotShapes'],
    slopesPerKnot: 2,
    names: {
      label: 'names.familyLabel.kochanek-bartels',
      name: 'names.family.kochanek-bartels',
      title: 'names.familyTitle.kochanek-bartels',
    },
    formulas: { formula: 'formulas.kochanekBartels', ends: 'formulas.kochanekBartelsEnds', substituted: true },
    stepperProse: null,
    scipy: { kind: 'ppoly', note: 'snippets.scipy.kochanek-bartels' },
    d3: { kind: 'shaped' },
    stepperPhase: 'kochanek-bartels',
  },
  {
    method: 'monotone',
    family: 'monotone',
    end: null,
    functionsOnly: true,
    parameters: [],
    slopesPerKnot: 1,
    names: { label: 'names.familyLabel.monotone', name: 'names.family.monotone', title: 'names.familyTitle.monotone' },
    formulas: { formula: 'formulas.monotone', ends: 'formulas.monotoneEnds', substituted: false },
    stepperProse: ['stepper.method.monotone', 'stepper.method.monotoneSlopes'],
    scipy: { kind: 'interpolator', name: 'PchipInterpolator', note: 'snippets.scipy.monotone' },
    d3: { kind: 'fixed', curve: 'curveMonotoneX', note: 'snippets.d3.monotone' },
    stepperPhase: 'monotone',
  },
  {
    method: 'akima',
    family: 'akima',
    end: null,
    functionsOnly: true,
    parameters: [],
    slopesPerKnot: 1,
    names: { label: 'names.familyLabel.akima', name: 'names.family.akima', title: 'names.familyTitle.akima' },
    formulas: { formula: 'formulas.akima', ends: 'formulas.akimaEnds', substituted: false },
    stepperProse: ['stepper.method.akima', 'stepper.method.akimaLines'],
    scipy: { kind: 'interpolator', name: 'Akima1DInterpolator', note: 'snippets.scipy.akima' },
    d3: { kind: 'fixed', curve: 'curveMonotoneX', note: 'snippets.d3.akima' },
    stepperPhase: 'akima',
  },
] as const satisfies readonly MethodRow[];

type Row = (typeof METHOD_ROWS)[number];

/** How the slopes are computed: a method's name. */
export type Method = Row['method'];

/**
 * The editor's families: the course's three (finite differences, cardinal, the C2 spline) and
 * those of issue 15: Kochanek–Bartels, and for a function y(x) the monotone cubic and Akima's.
 */
export type CurveFamily = Row['family'];

/** End condition of the C2 (natural-family) spline on an open curve. */
export type EndCondition = NonNullable<Row['end']>;

/** The stepper's phases of stage 3 that a method has of its own: one sub-step per knot, its formula. */
export type LocalPhase = Exclude<Row['stepperPhase'], 'system'>;

/** The families whose slopes are explicit formulas (the matrix panel shows them instead of a system). */
export type FormulaFamily = Exclude<Row, { readonly formulas: null }>['family'];

/** The local methods' stepper phases, in the registry's order. */
export const LOCAL_PHASES: readonly LocalPhase[] = METHOD_ROWS.flatMap((row) => (row.stepperPhase === 'system' ? [] : [row.stepperPhase]));

/** Every method's name, in the registry's order. */
export const METHODS: readonly Method[] = METHOD_ROWS.map((row) => row.method);

/** Every family, once each, in the method menu's order. */
export const FAMILIES: readonly CurveFamily[] = [...new Set(METHOD_ROWS.map((row) => row.family))];

/** The C2 family's end conditions, in the menu's order. */
export const END_CONDITIONS: readonly EndCondition[] = METHOD_ROWS.flatMap((row) => (row.end === null ? [] : [row.end]));

/** The row of method `method`. */
export function methodRow(method: Method): MethodRow {
  return METHOD_ROWS.find((row) => row.method === method) as MethodRow;
}

/** The first row of family `family` (for what a family's methods share: names, functions only, parameters but the end slopes). */
export function familyRow(family: CurveFamily): MethodRow {
  return METHOD_ROWS.find((row) => row.family === family) as MethodRow;
}

/** The method of a family and, for the C2 family, its end condition. */
export function methodOfFamily(family: CurveFamily, end: EndCondition): Method {
  const row = METHOD_ROWS.find((candidate) => candidate.family === family && (candidate.end === null || candidate.end === end));
  return (row ?? METHOD_ROWS[0]).method;
}

/** The editor's family and end condition of method `method` (methodOfFamily backwards); `end` stays for a method without one. */
export function familyOfMethod(method: Method, end: EndCondition): { readonly family: CurveFamily; readonly end: EndCondition } {
  const row = methodRow(method);
  return { family: row.family as CurveFamily, end: (row.end ?? end) as EndCondition };
}

/** `pick` of each family's first row, by family. */
export function byFamily<T>(pick: (row: MethodRow) => T): Readonly<Record<CurveFamily, T>> {
  return Object.fromEntries(FAMILIES.map((family) => [family, pick(familyRow(family))])) as Record<CurveFamily, T>;
}
