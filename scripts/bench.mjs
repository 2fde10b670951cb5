/**
 * `npm run bench`: the open natural spline (uniform knots, 2-D, slopes and coefficients) through
 * n = 10^3 .. 10^6 random-walk points, by
 *   native  the Rust core itself (`cargo bench -p spline-core --bench natural`, JSON lines),
 *   wasm    the same core through web/src/core's solve() (copies across the boundary included);
 *           "wasm, all read" also reads the Bézier points and the system, which solve() leaves
 *           to be computed when first read,
 *   d3      d3-shape's curveNatural into a no-op path context,
 *   plain   a plain TypeScript system + Thomas solve + Hermite coefficients,
 * and prints ns per point, the ratios wasm/native and d3/wasm, the wasm memory growth per point and
 * the gzipped size of the wasm module, each beside its target. Not a test: it prints, it never fails
 * on a missed target. The JavaScript half is web/src/cli/bench.ts, run by Vite's module runner.
 */
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { runnerImport } from 'vite';

const REPO_ROOT = fileURLToPath(new URL('..', import.meta.url));
const JS_BENCH = fileURLToPath(new URL('../web/src/cli/bench.ts', import.meta.url));
const WASM_OUTPUTS = ['spline_wasm.js', 'spline_wasm_bg.wasm'].map((name) => new URL(`../web/src/core/wasm/${name}`, import.meta.url));
const SIZES = [1_000, 10_000, 100_000, 1_000_000];

/** Targets of the issue: wasm within 1.25x of native, at least 1.7x faster than d3, <= 25 KB gzipped. */
const MAX_WASM_OVER_NATIVE = 1.25;
const MIN_D3_OVER_WASM = 1.7;
const MAX_GZIPPED_BYTES = 25 * 1024;
const GZIP_LEVEL = 9;
const BYTES_PER_KB = 1024;

if (!WASM_OUTPUTS.every((output) => existsSync(output))) {
  console.error('The wasm core is not built: run `node scripts/bootstrap.mjs` first (npm start and npm test run it).');
  process.exit(1);
}

console.error('native: cargo bench -p spline-core --bench natural');
const native = nativeTimings();

console.error('wasm, d3-shape and plain TypeScript in Node');
const { module: jsBench } = await runnerImport(JS_BENCH, { root: REPO_ROOT, logLevel: 'error' });
const rows = [];
await jsBench.measureJs(SIZES, (timings) => {
  rows.push({ ...timings, native: native.get(timings.n) ?? Number.NaN });
  console.error(`  n = ${timings.n} done (${timings.runs} runs)`);
});

printTable(rows);
const wasmBytes = jsBench.wasmModuleBytes();
const gzipped = gzipSync(wasmBytes, { level: GZIP_LEVEL }).length;
console.log(
  `\nwasm module: ${wasmBytes.length} bytes, ${(gzipped / BYTES_PER_KB).toFixed(1)} KB gzipped (level ${GZIP_LEVEL}; target <= ${MAX_GZIPPED_BYTES / BYTES_PER_KB} KB) ${mark(gzipped <= MAX_GZIPPED_BYTES)}`,
);

/** ns per point of the native core by n, from the JSON lines the cargo benchmark prints. */
function nativeTimings() {
  const result = spawnSync('cargo', ['bench', '-q', '-p', 'spline-core', '--bench', 'natural'], {
    cwd: REPO_ROOT,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  if (result.status !== 0) {
    console.error(`cargo bench failed (${result.error?.message ?? `exit status ${result.status}`}): the native column is empty`);
    return new Map();
  }
  const lines = result.stdout.split('\n').filter((line) => line.startsWith('{'));
  return new Map(lines.map((line) => JSON.parse(line)).map(({ n, ns_per_point }) => [n, ns_per_point]));
}

function printTable(rows) {
  const header = ['n', 'native', 'wasm', 'wasm, all read', 'd3', 'plain TS', 'wasm/native', 'd3/wasm', 'wasm memory'];
  const body = rows.map((row) => {
    const wasmOverNative = row.wasm / row.native;
    const d3OverWasm = row.d3 / row.wasm;
    return [
      String(row.n),
      row.native.toFixed(1),
      row.wasm.toFixed(1),
      row.wasmEverything.toFixed(1),
      row.d3.toFixed(1),
      row.plain.toFixed(1),
      `${wasmOverNative.toFixed(2)} ${mark(wasmOverNative <= MAX_WASM_OVER_NATIVE)}`,
      `${d3OverWasm.toFixed(2)} ${mark(d3OverWasm >= MIN_D3_OVER_WASM)}`,
      `${row.wasmMemoryBytesPerPoint.toFixed(0)} B/pt`,
    ];
  });
  const widths = header.map((title, column) => Math.max(title.length, ...body.map((cells) => cells[column].length)));
  const line = (cells) => cells.map((cell, column) => cell.padStart(widths[column])).join('  ');
  console.log('Open natural spline, uniform knots, random walk: ns per point (median)');
  console.log(line(header));
  for (const cells of body) console.log(line(cells));
  console.log(
    `targets: wasm/native <= ${MAX_WASM_OVER_NATIVE}, d3/wasm >= ${MIN_D3_OVER_WASM}; wasm memory: growth since load per point (linear in n if constant)`,
  );
}

function mark(met) {
  return met ? '✓' : '✗';
}
