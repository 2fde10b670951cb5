/**
 * Random inputs for the property tests and the benchmark (scripts/bench.mjs): a seeded source,
 * so that every run sees the same points, and random walks of points.
 */
/**
 * A seeded pseudo-random source (mulberry32: a 32-bit state advanced by the Weyl constant
 * 0x6d2b79f5 and mixed by two multiply-xorshift rounds), uniform in [0, 1).
 */
export function seededRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let mixed = state;
    mixed = Math.imul(mixed ^ (mixed >>> 15), mixed | 1);
    mixed ^= mixed + Math.imul(mixed ^ (mixed >>> 7), mixed | 61);
    return ((mixed ^ (mixed >>> 14)) >>> 0) / 2 ** 32;
  };
}

/**
 * `count` points of a random walk from the origin with steps uniform in [-scale, scale]², interleaved
 * (x0, y0, x1, y1, ...); almost surely no two consecutive points coincide.
 */
export function randomWalk(random: () => number, count: number, scale = 1): Float64Array {
  const interleaved = new Float64Array(2 * count);
  let [x, y] = [0, 0];
  for (let index = 0; index < count; index += 1) {
    x += scale * (2 * random() - 1);
    y += scale * (2 * random() - 1);
    interleaved[2 * index] = x;
    interleaved[2 * index + 1] = y;
  }
  return interleaved;
}
