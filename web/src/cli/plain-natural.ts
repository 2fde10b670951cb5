/**
 * A plain TypeScript natural spline, written from MATH.md independently of the Rust core: the
 * tests check the core's system and Thomas steps against it, and the benchmark
 * (scripts/bench.mjs) times it beside the wasm core. Points, slopes and right-hand sides are
 * interleaved (x0, y0, x1, y1, ...); both coordinates are solved in one sweep.
 */

/** Rows lower_i m_{i-1} + diagonal_i m_i + upper_i m_{i+1} = rhs_i (rhs interleaved). */
export interface PlainSystem {
  readonly lower: Float64Array;
  readonly diagonal: Float64Array;
  readonly upper: Float64Array;
  readonly rhs: Float64Array;
}

/** What the Thomas algorithm computes, row by row (rhsPrime and solution interleaved). */
interface PlainSteps {
  readonly pivot: Float64Array;
  readonly upperPrime: Float64Array;
  readonly rhsPrime: Float64Array;
  readonly solution: Float64Array;
}

/**
 * The natural spline's system in the course's scaling (MATH.md, general knots), n >= 2:
 *   row 0:   2h_0 m_0 + h_0 m_1 = 3(P_1 - P_0)
 *   row i:   h_i m_{i-1} + 2(h_i + h_{i-1}) m_i + h_{i-1} m_{i+1} = 3(h_i/h_{i-1})(P_i - P_{i-1}) + 3(h_{i-1}/h_i)(P_{i+1} - P_i)
 *   row n-1: h_{n-2} m_{n-2} + 2h_{n-2} m_{n-1} = 3(P_{n-1} - P_{n-2})
 */
export function naturalSystem(points: Float64Array, knots: Float64Array): PlainSystem {
  const n = knots.length;
  const lower = new Float64Array(n);
  const diagonal = new Float64Array(n);
  const upper = new Float64Array(n);
  const rhs = new Float64Array(2 * n);
  const step = (i: number): number => (knots[i + 1] as number) - (knots[i] as number);
  const delta = (i: number, coordinate: number): number =>
    (points[2 * i + 2 + coordinate] as number) - (points[2 * i + coordinate] as number);
  const h0 = step(0);
  diagonal[0] = 2 * h0;
  upper[0] = h0;
  rhs[0] = 3 * delta(0, 0);
  rhs[1] = 3 * delta(0, 1);
  for (let i = 1; i < n - 1; i += 1) {
    const [before, after] = [step(i - 1), step(i)];
    lower[i] = after;
    diagonal[i] = 2 * (after + before);
    upper[i] = before;
    for (let coordinate = 0; coordinate < 2; coordinate += 1) {
      rhs[2 * i + coordinate] = 3 * (after / before) * delta(i - 1, coordinate) + 3 * (before / after) * delta(i, coordinate);
    }
  }
  const last = step(n - 2);
  lower[n - 1] = last;
  diagonal[n - 1] = 2 * last;
  rhs[2 * n - 2] = 3 * delta(n - 2, 0);
  rhs[2 * n - 1] = 3 * delta(n - 2, 1);
  return { lower, diagonal, upper, rhs };
}

/**
 * The Thomas algorithm without pivoting. Forward, i = 0..n-1: w_i = b_i - a_i c'_{i-1},
 * c'_i = c_i / w_i, d'_i = (d_i - a_i d'_{i-1}) / w_i (c'_{-1} = d'_{-1} = 0).
 * Back, i = n-1..0: x_i = d'_i - c'_i x_{i+1} (x_n = 0).
 */
export function thomas(system: PlainSystem): PlainSteps {
  const { lower, diagonal, upper, rhs } = system;
  const n = diagonal.length;
  const pivot = new Float64Array(n);
  const upperPrime = new Float64Array(n);
  const rhsPrime = new Float64Array(2 * n);
  const solution = new Float64Array(2 * n);
  let [previousUpper, previousX, previousY] = [0, 0, 0];
  for (let i = 0; i < n; i += 1) {
    const a = lower[i] as number;
    const w = (diagonal[i] as number) - a * previousUpper;
    pivot[i] = w;
    previousUpper = upperPrime[i] = (upper[i] as number) / w;
    previousX = rhsPrime[2 * i] = ((rhs[2 * i] as number) - a * previousX) / w;
    previousY = rhsPrime[2 * i + 1] = ((rhs[2 * i + 1] as number) - a * previousY) / w;
  }
  let [nextX, nextY] = [0, 0];
  for (let i = n - 1; i >= 0; i -= 1) {
    const c = upperPrime[i] as number;
    nextX = solution[2 * i] = (rhsPrime[2 * i] as number) - c * nextX;
    nextY = solution[2 * i + 1] = (rhsPrime[2 * i + 1] as number) - c * nextY;
  }
  return { pivot, upperPrime, rhsPrime, solution };
}

/**
 * Per interval a0x, a0y, .., a3x, a3y (MATH.md): a0 = P_i, a1 = m_i h_i,
 * a2 = 3(P_{i+1} - P_i) - 2 m_i h_i - m_{i+1} h_i, a3 = 2(P_i - P_{i+1}) + m_i h_i + m_{i+1} h_i.
 */
export function hermiteCoefficients(points: Float64Array, slopes: Float64Array, knots: Float64Array): Float64Array {
  const intervals = knots.length - 1;
  const coefficients = new Float64Array(8 * intervals);
  for (let i = 0; i < intervals; i += 1) {
    const h = (knots[i + 1] as number) - (knots[i] as number);
    for (let coordinate = 0; coordinate < 2; coordinate += 1) {
      const start = points[2 * i + coordinate] as number;
      const delta = (points[2 * i + 2 + coordinate] as number) - start;
      const startTangent = (slopes[2 * i + coordinate] as number) * h;
      const endTangent = (slopes[2 * i + 2 + coordinate] as number) * h;
      coefficients[8 * i + coordinate] = start;
      coefficients[8 * i + 2 + coordinate] = startTangent;
      coefficients[8 * i + 4 + coordinate] = 3 * delta - 2 * startTangent - endTangent;
      coefficients[8 * i + 6 + coordinate] = -2 * delta + startTangent + endTangent;
    }
  }
  return coefficients;
}

/** u_i = i for `count` points. */
export function uniformKnots(count: number): Float64Array {
  return Float64Array.from({ length: count }, (_, index) => index);
}
