/**
 * Runs every check of Spline Lab in order, stopping at the first failure; `npm test` runs it after
 * scripts/bootstrap.mjs. Ends with one line per stage: passed, failed or not run, and its time.
 *
 *   Rust:        cargo fmt --check, clippy (native with tests, and wasm32), cargo test
 *   TypeScript:  Biome (format and lint, `biome ci`), the layer rule check (check-layers.mjs),
 *                tsc --noEmit, then the Vitest `unit` project
 *   Browser:     makes sure Chromium is there, then the Vitest `browser` project
 *
 * One stage or a few, by the id the summary shows (its name in lower case, words joined by "-"):
 *
 *   node scripts/test.mjs --list                      the stages' ids, in order
 *   node scripts/test.mjs --stage vitest-browser      only that stage (and the chromium check it needs)
 *   node scripts/test.mjs --stage tsc,vitest-unit     those stages, in the usual order
 *   node scripts/test.mjs --from tsc                  that stage and every one after it
 *
 * (`npm test -- --stage vitest-unit` does the same after the bootstrap.) docs/TESTING.md tells how
 * to run one test file, and what each stage costs.
 */
import { chromiumExists, chromiumPath, DEFAULT_CHROMIUM_PATH } from './lib/chromium.mjs';
import { MissingToolError, queryTool, reportDone, reportFailure, reportStarting, runTool, TOOL_ENV } from './lib/run.mjs';

const MS_PER_SECOND = 1000;

/**
 * @typedef {{ name: string, run: () => void, needs?: string }} Stage  `needs`: the id of a stage it cannot run without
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
  { ...command('vitest browser', 'npx', ['vitest', 'run', '--project', 'browser']), needs: 'chromium' },
];

/** A stage's id on the command line: "cargo clippy (wasm32)" is cargo-clippy-wasm32. */
function stageId(stage) {
  return stage.name
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-|-$/g, '');
}

/** Thrown for a command line this script does not take; its message says what it takes. */
class UsageError extends Error {}

const USAGE = 'usage: node scripts/test.mjs [--list | --stage ID[,ID...] | --from ID]';

/** The ids named by the values of --stage (repeatable, comma-separated), each checked. */
function namedIds(values) {
  const known = STAGES.map(stageId);
  const ids = values.flatMap((value) => value.split(',')).filter((id) => id !== '');
  for (const id of ids) {
    if (!known.includes(id)) throw new UsageError(`there is no stage "${id}": the stages are ${known.join(', ')}`);
  }
  return ids;
}

/**
 * The stages to run, from the command line `args`: all of them by default; with --stage, those
 * named and what they need; with --from, the one named and every later one. Null for --list.
 */
function selectStages(args) {
  const stageValues = [];
  let from = null;
  for (let i = 0; i < args.length; i += 1) {
    const arg = args[i];
    if (arg === '--list') return null;
    const [flag, inline] = arg.split(/=(.*)/s, 2);
    if (flag !== '--stage' && flag !== '--from') throw new UsageError(`"${arg}" is not an option. ${USAGE}`);
    const value = inline ?? args[++i];
    if (value === undefined) throw new UsageError(`${flag} needs a stage id. ${USAGE}`);
    if (flag === '--from') from = value;
    else stageValues.push(value);
  }
  if (from !== null) {
    const [id] = namedIds([from]);
    return STAGES.slice(STAGES.findIndex((stage) => stageId(stage) === id));
  }
  if (stageValues.length === 0) return STAGES;
  const wanted = new Set(namedIds(stageValues));
  for (const stage of STAGES) if (wanted.has(stageId(stage)) && stage.needs !== undefined) wanted.add(stage.needs);
  return STAGES.filter((stage) => wanted.has(stageId(stage)));
}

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

/** Runs the `selected` stages in order until one fails; returns each stage's outcome (the others are skipped). */
function runStages(selected) {
  /** @type {{ name: string, outcome: 'passed' | 'failed' | 'not run' | 'skipped', seconds?: number, reason?: string }[]} */
  const results = [];
  let failed = false;
  for (const stage of STAGES) {
    if (!selected.includes(stage)) {
      results.push({ name: stage.name, outcome: 'skipped' });
      continue;
    }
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
  const SYMBOLS = { passed: '✓', failed: '✗', 'not run': '·', skipped: ' ' };
  const width = Math.max(...results.map((result) => result.name.length));
  console.log('\n── summary ──');
  for (const result of results) {
    const time = result.seconds === undefined ? '' : `  ${result.seconds.toFixed(1)} s`;
    console.log(`${SYMBOLS[result.outcome]} ${result.name.padEnd(width)}  ${result.outcome}${time}`);
  }
  const failure = results.find((result) => result.outcome === 'failed');
  const skipped = results.some((result) => result.outcome === 'skipped');
  const passed = skipped ? 'The chosen checks passed (the others were skipped).' : 'All checks passed.';
  console.log(failure === undefined ? passed : `Stopped at "${failure.name}": ${failure.reason}`);
  return failure === undefined;
}

/** The stages' ids, one a line, with their names. */
function printStages() {
  const width = Math.max(...STAGES.map((stage) => stageId(stage).length));
  for (const stage of STAGES) console.log(`${stageId(stage).padEnd(width)}  ${stage.name}`);
}

// Tools such as cargo print their own output; this process only adds the headings and the summary.
try {
  const selected = selectStages(process.argv.slice(2));
  if (selected === null) printStages();
  else process.exitCode = printSummary(runStages(selected)) ? 0 : 1;
} catch (error) {
  if (!(error instanceof UsageError)) throw error;
  reportFailure(error.message);
  process.exitCode = 2;
}
