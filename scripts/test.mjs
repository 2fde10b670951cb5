/**
 * Runs every check of Spline Lab in order, stopping at the first failure; `npm test` runs it after
 * scripts/bootstrap.mjs. Ends with one line per stage: passed, failed or not run, and its time.
 *
 *   Rust:        cargo fmt --check, clippy (native with tests, and wasm32), cargo test
 *   TypeScript:  Biome (format and lint, `biome ci`), the layer rule check (check-layers.mjs),
 *                tsc --noEmit, then the Vitest `unit` project
 *   Browser:     makes sure Chromium is there, then the Vitest `browser` project
 */
import { chromiumExists, chromiumPath, DEFAULT_CHROMIUM_PATH } from './lib/chromium.mjs';
import { MissingToolError, queryTool, reportDone, reportFailure, reportStarting, runTool, TOOL_ENV } from './lib/run.mjs';

const MS_PER_SECOND = 1000;

/**
 * @typedef {{ name: string, run: () => void }} Stage
 * @type {readonly Stage[]}
 */
const STAGES = [
  command('cargo fmt', 'cargo', ['fmt', '--all', '--check']),
  command('cargo clippy', 'cargo', ['clippy', '--workspace', '--all-targets', '--', '-D', 'warnings']),
  command('cargo clippy (wasm32)', 'cargo', [
    'clippy',
    '--workspace',
    '--exclude',
    'spline-python',
    '--target',
    'wasm32-unknown-unknown',
    '--',
    '-D',
    'warnings',
  ]),
  command('cargo test', 'cargo', ['test', '--workspace']),
  command('biome', 'npx', ['biome', 'ci', '.']),
  command('layers', 'node', ['scripts/check-layers.mjs']),
  command('tsc', 'npx', ['tsc', '--noEmit', '-p', '.']),
  command('vitest unit', 'npx', ['vitest', 'run', '--project', 'unit']),
  { name: 'chromium', run: ensureChromium },
  command('vitest browser', 'npx', ['vitest', 'run', '--project', 'browser']),
];

/** A stage that runs one tool with its output shown. */
function command(name, tool, args) {
  return { name, run: () => runTool(tool, args) };
}

/**
 * Makes sure the Chromium the browser tests launch exists: $CHROMIUM_PATH if set, else
 * /usr/bin/chromium, installing Debian's package when we are root and have apt-get.
 */
function ensureChromium() {
  const path = chromiumPath();
  if (chromiumExists()) {
    reportDone(`Chromium present (${path}): ${queryTool(path, ['--version']) ?? 'version unknown'}`);
    return;
  }
  if (process.env.CHROMIUM_PATH) {
    throw new MissingToolError(`CHROMIUM_PATH is ${path}, which does not exist: point it at a Chromium or Chrome executable`);
  }
  const isRoot = process.getuid?.() === 0;
  const hasAptGet = queryTool('apt-get', ['--version']) !== null;
  if (!isRoot || !hasAptGet) {
    throw new MissingToolError(
      `Chromium is missing at ${DEFAULT_CHROMIUM_PATH}: install it (Debian/Ubuntu: sudo apt-get install chromium) or set CHROMIUM_PATH to a Chromium or Chrome executable`,
    );
  }
  reportStarting('Chromium missing: running apt-get update once, then apt-get install -y chromium');
  const aptEnv = { ...TOOL_ENV, DEBIAN_FRONTEND: 'noninteractive' };
  runTool('apt-get', ['update'], { env: aptEnv });
  runTool('apt-get', ['install', '-y', 'chromium'], { env: aptEnv });
  if (!chromiumExists()) throw new MissingToolError(`apt-get installed chromium, but ${DEFAULT_CHROMIUM_PATH} still does not exist`);
  reportDone(`Chromium installed (${DEFAULT_CHROMIUM_PATH})`);
}

/** Runs the stages in order until one fails; returns each stage's outcome. */
function runStages() {
  /** @type {{ name: string, outcome: 'passed' | 'failed' | 'not run', seconds?: number, reason?: string }[]} */
  const results = [];
  let failed = false;
  for (const stage of STAGES) {
    if (failed) {
      results.push({ name: stage.name, outcome: 'not run' });
      continue;
    }
    console.log(`\n── ${stage.name} ──`);
    const started = Date.now();
    try {
      stage.run();
      results.push({ name: stage.name, outcome: 'passed', seconds: (Date.now() - started) / MS_PER_SECOND });
    } catch (error) {
      failed = true;
      const reason = error instanceof Error ? error.message : String(error);
      reportFailure(reason);
      results.push({ name: stage.name, outcome: 'failed', seconds: (Date.now() - started) / MS_PER_SECOND, reason });
    }
  }
  return results;
}

/** "✓ cargo test  passed  12.3 s", one line per stage. */
function printSummary(results) {
  const SYMBOLS = { passed: '✓', failed: '✗', 'not run': '·' };
  const width = Math.max(...results.map((result) => result.name.length));
  console.log('\n── summary ──');
  for (const result of results) {
    const time = result.seconds === undefined ? '' : `  ${result.seconds.toFixed(1)} s`;
    console.log(`${SYMBOLS[result.outcome]} ${result.name.padEnd(width)}  ${result.outcome}${time}`);
  }
  const failure = results.find((result) => result.outcome === 'failed');
  console.log(failure === undefined ? 'All checks passed.' : `Stopped at "${failure.name}": ${failure.reason}`);
  return failure === undefined;
}

// Tools such as cargo print their own output; this process only adds the headings and the summary.
const allPassed = printSummary(runStages());
process.exitCode = allPassed ? 0 : 1;
