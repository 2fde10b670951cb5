/**
 * Every word the spline family of issue 15 shows (Kochanek–Bartels, the function mode with the
 * monotone and Akima cubics): labels, sentences and the small functions that put numbers in.
 * One module, so that the message catalogue can take them over in one move.
 */
export const FAMILY_MESSAGES = {
  modeLabel: 'Mode',
  knotShapeLegend: 'Kochanek–Bartels',
  tensionLabel: 'Tension t',
  continuityLabel: 'Continuity c',
  biasLabel: 'Bias b',
  cardinalPreset: 'Cardinal (c = b = 0)',
  catmullRomPreset: 'Catmull-Rom (t = c = b = 0)',
  /** The points table's columns of Kochanek–Bartels. */
  columns: { tension: 't', continuity: 'c', bias: 'b' },
  knotShapeColumnTitle: (subject: string) => `${subject} at knot u_i (editable: a value typed here is the knot's own)`,
  incomingSlopeColumn: 'm⁻',
  incomingSlopeTitle: 'm⁻_i: the slope the interval before P_i ends with (differs from m_i = m⁺_i where c_i ≠ 0)',
  knotShapeInput: (what: string, index: number) => `${what} at knot u${index}`,
  /** The canvas's flag where a function's interval leaves the range of its two data values. */
  overshootFlag: 'overshoot',

  formulaPanelDefaults: (t: string, c: string, b: string) => `, here t = ${t}, c = ${c}, b = ${b} where a knot has no values of its own`,
  /** The formulas panel's symbols, in its notation (for withSubscripts). */
  formulaPanel: {
    'kochanek-bartels': [
      'm⁺_i = (1 − t)((1 + b)(1 + c) h_i v_{i−1} + (1 − b)(1 − c) h_{i−1} v_i)/(h_{i−1} + h_i) starts interval i; m⁻_i, with (1 − c) and (1 + c) exchanged, ends interval i − 1 (in the points table);',
      'at the ends: (1 − t) v_0 and (1 − t) v_{n−2}.',
    ],
    monotone: [
      'y′_i = 0 where v_{i−1} and v_i differ in sign or one is 0, else (w_1 + w_2)/(w_1/v_{i−1} + w_2/v_i) with w_1 = 2h_i + h_{i−1}, w_2 = h_i + 2h_{i−1};',
      'at the ends the three-point estimate, limited so that the curve does not overshoot (as SciPy’s PchipInterpolator); x′_i = 1.',
    ],
    akima: [
      'y′_i = (|v_{i+1} − v_i| v_{i−1} + |v_{i−1} − v_{i−2}| v_i)/(|v_{i+1} − v_i| + |v_{i−1} − v_{i−2}|), the mean of v_{i−2} and v_{i+1} where both weights are 0;',
      'beyond the ends the secants continue along straight lines (as SciPy’s Akima1DInterpolator); x′_i = 1.',
    ],
  },

  /** The knot line in function mode. */
  functionKnotLine: 'the x values of the points (function mode y(x))',

  /** The continuity plots' speed plot. */
  speedTitle: '|P′(u)|, the speed',
  speedLabel: 'the speed |P′(u)|',

  /** The overlay of points at equal arc length and at equal u. */
  arcLengthToggle: 'Arc length',
  arcLengthHint: 'Where a point moving at constant speed is at equal times (rings), beside one moving at constant u (dots)',
  arcLengthLegend: (length: string) => `rings: constant speed, dots: constant u; length ${length}`,

  // The exports.
  functionKnots: 'knots u_i = x_i (function y(x))',
  scipyNotes: {
    monotone: "The same curve: SciPy's PchipInterpolator on the same x (the knots) and points.",
    akima: 'The same curve: SciPy\'s Akima1DInterpolator (its default method, "akima") on the same x (the knots) and points.',
    'kochanek-bartels':
      'The same curve, but SciPy has no Kochanek–Bartels method: PPoly holds the cubics Spline Lab computed, so moving a point in Python does not update them.',
  },
  scipyPPolyComment: '# The cubics Spline Lab computed: c[k][i] multiplies (u - u_i)**(3 - k) on interval i.',
  d3Notes: {
    monotone:
      "d3's curveMonotoneX is monotone too, but takes its slopes from Steffen's method rather than Fritsch–Carlson's, and its ends differ: the curves are close, not the same.",
    akima: 'd3 has no Akima curve; curveMonotoneX is the nearest one that does not overshoot, and differs where the data bend.',
    'kochanek-bartels':
      'd3 has no Kochanek–Bartels curve: curveCardinal with the same tension is the one with continuity and bias 0 on uniform knots, so the curve differs.',
    cardinalShaped:
      "Continuity and bias are 0 on uniform knots: this is the cardinal spline, and d3's curveCardinal with the same tension is the same curve inside.",
  },
  /** The slopes table's incoming slope columns. */
  incomingColumns: { x: "x'^-_i", y: "y'^-_i" },

  // Stage 1 of the stepper: what each method does.
  kochanekBartelsProse: (tension: string, continuity: string, bias: string) =>
    [
      `Kochanek–Bartels spline with tension t = ${tension}, continuity c = ${continuity} and bias b = ${bias} (knots can have their own values, in the points table).`,
      'Each knot has two slopes: m⁻ ends the interval before it and m⁺ starts the interval after it; they are equal unless c ≠ 0, which puts a corner in the curve.',
      'With c = b = 0 it is the cardinal spline with tension t; with t = c = b = 0 the Catmull-Rom spline.',
    ] as const,
  monotoneProse: [
    'Monotone cubic (PCHIP, Fritsch–Carlson): the curve is the function y(x) and never overshoots the data.',
    'Where the data turn (two secants of different sign, or a flat one) the slope is 0; otherwise it is a weighted harmonic mean of the two secants.',
  ] as const,
  akimaProse: [
    'Akima spline: the curve is the function y(x); each slope comes from the four nearest secant slopes, weighted by how much they change on either side.',
    'Three points on a line keep the slope of that line, so a straight run of data stays straight next to a bend.',
  ] as const,
  functionModeProse:
    'Function mode: the points go from left to right and their x are the knots, u_i = x_i, so the curve is the graph of y(x).',

  // Stage 3 of the stepper.
  slopeTitle: (k: number) => `Slopes at knot ${k}`,
  kochanekBartelsInner: (own: boolean) =>
    `An inner knot: the two secant slopes, weighted by the opposite interval as for the cardinal spline, each scaled by its own factor of tension, continuity and bias${own ? ' (this knot has its own values)' : ''}.`,
  kochanekBartelsEnd: (first: boolean) =>
    `${first ? 'The first' : 'The last'} knot has one neighbour: (1 - t) times the one secant slope beside it; continuity and bias have nothing to act on.`,
  kochanekBartelsCorner: 'c ≠ 0, so m⁻ and m⁺ differ: the curve has a corner at this knot.',
  monotoneTurn:
    'The secant slopes on either side differ in sign or one is 0: the data turn here, so the slope is 0 and the curve does not overshoot.',
  monotoneMean:
    'The secant slopes on either side have the same sign: their weighted harmonic mean, which is never larger than three times the smaller one.',
  monotoneEnd: (first: boolean) =>
    `${first ? 'The first' : 'The last'} knot: the three-point estimate from the two nearest secants, set to 0 if it has the wrong sign, and limited to 3 times the end secant where the data turn.`,
  akimaKnot:
    'The weights are how much the secant slopes change on the far sides: a slope sits closer to the secant on the side where the data are straighter.',
  akimaFlat:
    'The secant slopes do not change on either far side, so both weights are 0: the slope is the mean of the two outer secants instead (as SciPy does).',
  akimaEnd: 'Beyond the ends the secant slopes are continued along straight lines: v₋₁ = 2v₀ - v₁, and so on.',
} as const;
