/**
 * `npm run bench [-- --json]`: the open natural spline (uniform knots, 2-D) through
 * n = 10^3 .. 10^6 random-walk points, in one run, by
 *   floor       a bare native 2-D Thomas sweep over the same system, recording nothing,
 *   native      the Rust core's curve-only solve (`cargo bench -p spline-core --bench natural`),
 *   wasm curve  the same core through web/src/core, read in place (what the editor does while no
 *               view shows the system), the solve alone: the Bézier points are a view's read,
 *   wasm + Bézier  the same with the Bézier points read (what the canvas adds to stroke it),
 *   wasm full   the same with the system and the Thomas steps kept,
 *   d3          d3-shape's curveNatural into a no-op path context,
 *   plain TS    a plain TypeScript system + Thomas solve + Hermite coefficients,
 * in ns per point, with the wasm memory one curve solve needs per point (measured in a fresh
 * process per size) and the gzipped size of the wasm module, each beside its target. With --json,
 * one JSON object `{ "sizes": [{ "n", "floor", "native", "wasm_curve", "wasm_bezier", "wasm_full", "d3",
 * "plain_ts", "wasm_bytes_per_point" }] }` instead of the table. Not a test: it never fails on a
 * missed target. The JavaScript half is web/src/cli/bench.ts, run by Vite's module runner.
 */
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { runnerImport } from 'vite';

const REPO_ROOT = fileURLToPath(new URL('..', import.meta.url));
const JS_BENCH = fileURLToPath(new URL('../web/src/cli/bench.ts', import.meta.url));
const WASM_OUTPUTS = ['spline_wasm.js', 'spline_wasm_bg.wasm', 'spline_later_wasm.js', 'spline_later_wasm_bg.wasm'].map(
  (name) => new URL(`../web/src/core/wasm/${name}`, import.meta.url),
);
const SIZES = [1_000, 10_000, 100_000, 1_000_000];

/** Targets: wasm curve >= 2.5x faster than d3, wasm <= 1.15x native, native <= 2.5x the floor, <= 120 B/pt. */
const MIN_D3_OVER_WASM = 2.5;
const MAX_WASM_OVER_NATIVE = 1.15;
const MAX_NATIVE_OVER_FLOOR = 2.5;
const MAX_BYTES_PER_POINT = 120;
const GZIP_LEVEL = 9;
const BYTES_PER_KB = 1024;
const MEMORY_FLAG = '--memory-of';

if (!WASM_OUTPUTS.every((output) => existsSync(output))) {
  console.error('The wasm core is not built: run `node scripts/bootstrap.mjs` first (npm start and npm test run it).');
  process.exit(1);
}

const { module: jsBench } = await runnerImport(JS_BENCH, { root: REPO_ROOT, logLevel: 'error' });
const memoryOf = process.argv.indexOf(MEMORY_FLAG);
if (memoryOf >= 0) {
  // A child of the run below: one curve solve in a module that has solved nothing else.
  console.log(JSON.stringify(await jsBench.wasmBytesPerPoint(Number(process.argv[memoryOf + 1]))));
  process.exit(0);
}
const asJson = process.argv.includes('--json');

console.error('native: cargo bench -p spline-core --bench natural');
const native = nativeTimings();

console.error('wasm, d3-shape and plain TypeScript in Node');
const rows = [];
await jsBench.measureJs(SIZES, (timings) => {
  const nativeRow = native.get(timings.n);
  rows.push({
    n: timings.n,
    floor: nativeRow?.floor ?? Number.NaN,
    native: nativeRow?.curve ?? Number.NaN,
    wasm_curve: timings.wasmCurve,
    wasm_bezier: timings.wasmBezier,
    wasm_full: timings.wasmFull,
    d3: timings.d3,
    plain_ts: timings.plain,
    wasm_bytes_per_point: bytesPerPoint(timings.n),
  });
  console.error(`  n = ${timings.n} done (${timings.runs} runs)`);
});

const wasmBytes = jsBench.wasmModuleBytes();
const gzipped = gzipSync(wasmBytes, { level: GZIP_LEVEL }).length;
if (asJson) {
  const rounded = rows.map((row) => Object.fromEntries(Object.entries(row).map(([key, value]) => [key, Number(value.toFixed(3))])));
  console.log(JSON.stringify({ sizes: rounded, wasm_module_bytes: wasmBytes.length, wasm_module_gzipped_bytes: gzipped }, null, 2));
} else {
  printTable(rows);
  console.log(`\nwasm module: ${wasmBytes.length} bytes, ${(gzipped / BYTES_PER_KB).toFixed(1)} KB gzipped (level ${GZIP_LEVEL})`);
}

/** The wasm memory one curve solve of n points needs, per point, from a fresh process. */
function bytesPerPoint(n) {
  const result = spawnSync(process.execPath, [fileURLToPath(import.meta.url), MEMORY_FLAG, String(n)], {
    cwd: REPO_ROOT,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  return result.status === 0 ? Number(result.stdout.trim()) : Number.NaN;
}

/** The native benchmark's floor, curve and full ns per point by n, from the JSON lines it prints. */
function nativeTimings() {
  const result = spawnSync('cargo', ['bench', '-q', '-p', 'spline-core', '--bench', 'natural'], {
    cwd: REPO_ROOT,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  if (result.status !== 0) {
    console.error(`cargo bench failed (${result.error?.message ?? `exit status ${result.status}`}): the native columns are empty`);
    return new Map();
  }
  const lines = result.stdout.split('\n').filter((line) => line.startsWith('{'));
  return new Map(lines.map((line) => JSON.parse(line)).map((row) => [row.n, row]));
}

function printTable(rows) {
  const header = [
    'n',
    'floor',
    'native',
    'wasm curve',
    'wasm + Bézier',
    'wasm full',
    'd3',
    'plain TS',
    'd3/wasm',
    'wasm/native',
    'native/floor',
    'wasm memory',
  ];
  const body = rows.map((row) => {
    const d3OverWasm = row.d3 / row.wasm_curve;
    const wasmOverNative = row.wasm_curve / row.native;
    const nativeOverFloor = row.native / row.floor;
    return [
      String(row.n),
      ...[row.floor, row.native, row.wasm_curve, row.wasm_bezier, row.wasm_full, row.d3, row.plain_ts].map((value) => value.toFixed(1)),
      `${d3OverWasm.toFixed(2)} ${mark(d3OverWasm >= MIN_D3_OVER_WASM)}`,
      `${wasmOverNative.toFixed(2)} ${mark(wasmOverNative <= MAX_WASM_OVER_NATIVE)}`,
      `${nativeOverFloor.toFixed(2)} ${mark(nativeOverFloor <= MAX_NATIVE_OVER_FLOOR)}`,
      `${row.wasm_bytes_per_point.toFixed(0)} B/pt ${mark(row.wasm_bytes_per_point <= MAX_BYTES_PER_POINT)}`,
    ];
  });
  const widths = header.map((title, column) => Math.max(title.length, ...body.map((cells) => cells[column].length)));
  const line = (cells) => cells.map((cell, column) => cell.padStart(widths[column])).join('  ');
  console.log('Open natural spline, uniform knots, random walk: ns per point (median)');
  console.log(line(header));
  for (const cells of body) console.log(line(cells));
  console.log(
    `targets: d3/wasm >= ${MIN_D3_OVER_WASM}, wasm/native <= ${MAX_WASM_OVER_NATIVE}, native/floor <= ${MAX_NATIVE_OVER_FLOOR}, wasm memory <= ${MAX_BYTES_PER_POINT} B/pt (one curve solve, fresh module)`,
  );
}

function mark(met) {
  return met ? '✓' : '✗';
}
