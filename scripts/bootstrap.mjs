/**
 * Sets up a clone of Spline Lab and builds the wasm core; `npm start` and `npm test` run it first.
 *
 * Each step checks before it acts, so a second run takes seconds:
 *   1. npm packages      `npm ci` when node_modules is missing or older than package-lock.json
 *   2. Rust target       `rustup target add wasm32-unknown-unknown` when not installed
 *   3. wasm-bindgen CLI  `cargo install wasm-bindgen-cli --version X`, X = the wasm-bindgen crate's
 *                        version in Cargo.lock (the CLI and the crate must match exactly)
 *   4. wasm modules      for each module (MODULES: the first screen's `spline-wasm`; fetched after
 *                        the first frame, `spline-later-wasm` (the exercises and the readers below
 *                        the first screen); the B-spline mode's `spline-bspline-wasm`, loaded on
 *                        first use): `cargo build --release --target wasm32-unknown-unknown -p
 *                        CRATE`, `wasm-bindgen --target web` into web/src/core/wasm/, then
 *                        `wasm-opt` (npm `binaryen`) at WASM_OPT_LEVEL, when the output is older
 *                        than any file under crates/ or Cargo.toml / Cargo.lock
 *
 * Prints one line per step; on failure, names the step and the missing tool, and exits 1.
 */
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  MissingToolError,
  newestModification,
  oldestModification,
  queryTool,
  REPO_ROOT,
  reportDone,
  reportFailure,
  reportStarting,
  runTool,
} from './lib/run.mjs';

const WASM_TARGET = 'wasm32-unknown-unknown';
const WASM_CRATE = 'spline-wasm';
/**
 * The wasm modules web/src/core loads, by crate: the first screen's (the solve)
 * (crates/spline-wasm), the second, fetched after the first frame (crates/spline-later-wasm), and the
 * B-spline mode's, fetched on first use. Each is written as NAME.js, NAME.d.ts, NAME_bg.wasm,
 * NAME being what cargo names the crate's artifact (hyphens become underscores).
 */
const MODULES = [WASM_CRATE, 'spline-later-wasm', 'spline-bspline-wasm'].map((crate) => ({ crate, name: crate.replaceAll('-', '_') }));
const WASM_OUT_DIR = join(REPO_ROOT, 'web', 'src', 'core', 'wasm');
/**
 * wasm-opt's level. Measured on the first screen's module (docs/MEASUREMENTS.md): -O3 and -Oz give
 * the same size within 0.3 % gzipped (31.4 against 31.3 kB; 54.7 against 54.5 before the split),
 * so the faster is kept. The producers and target_features sections, which no browser reads, go.
 */
const WASM_OPT_LEVEL = '-O3';
const WASM_OPT = join(REPO_ROOT, 'node_modules', '.bin', process.platform === 'win32' ? 'wasm-opt.cmd' : 'wasm-opt');
/** The files wasm-bindgen writes that web/src/core loads; all must be newer than the sources. */
const WASM_OUTPUTS = MODULES.flatMap(({ name }) => [`${name}.js`, `${name}.d.ts`, `${name}_bg.wasm`]).map((file) =>
  join(WASM_OUT_DIR, file),
);
/** Everything a change to which must rebuild the wasm. */
const RUST_SOURCES = ['crates', 'Cargo.toml', 'Cargo.lock'].map((name) => join(REPO_ROOT, name));

const RUSTUP_HINT = 'install Rust with rustup (https://rustup.rs), then run this again';
const CARGO_HINT = RUSTUP_HINT;

/** 1. npm packages: `npm ci` unless node_modules is at least as new as package-lock.json. */
function ensureNpmPackages() {
  const lockFile = join(REPO_ROOT, 'package-lock.json');
  // npm writes node_modules/.package-lock.json at the end of every install.
  const installRecord = join(REPO_ROOT, 'node_modules', '.package-lock.json');
  const installedAt = oldestModification([installRecord]);
  const lockedAt = oldestModification([lockFile]);
  if (lockedAt === null) throw new Error('package-lock.json is missing: it is committed with the repository');
  if (installedAt !== null && (installedAt >= lockedAt || installMatchesLock(lockFile, installRecord))) {
    reportDone('npm packages installed');
    return;
  }
  reportStarting(
    installedAt === null ? 'installing npm packages (npm ci)' : 'package-lock.json changed: reinstalling npm packages (npm ci)',
  );
  runTool('npm', ['ci', '--no-audit', '--no-fund'], { installHint: 'install Node.js 20 or later (https://nodejs.org)' });
  reportDone('npm packages installed');
}

/**
 * True when node_modules holds exactly the locked versions although its record is older than
 * package-lock.json (e.g. `npm install` rewrote the lock file after node_modules): spares a
 * needless `npm ci`, which would first delete node_modules. Optional packages (other
 * platforms' binaries) may be absent.
 */
function installMatchesLock(lockFile, installRecord) {
  const locked = JSON.parse(readFileSync(lockFile, 'utf8')).packages ?? {};
  const installed = JSON.parse(readFileSync(installRecord, 'utf8')).packages ?? {};
  const ROOT_PACKAGE = '';
  const lockedPresent = Object.entries(locked).every(
    ([path, entry]) =>
      path === ROOT_PACKAGE || entry.optional === true || entry.devOptional === true || installed[path]?.version === entry.version,
  );
  const noneUnlocked = Object.entries(installed).every(([path, entry]) => locked[path]?.version === entry.version);
  return lockedPresent && noneUnlocked;
}

/** 2. The wasm32-unknown-unknown standard library for rustc. */
function ensureWasmTarget() {
  const installed = queryTool('rustup', ['target', 'list', '--installed']);
  if (installed === null) throw new MissingToolError(`rustup is not installed (needed to add the ${WASM_TARGET} target): ${RUSTUP_HINT}`);
  if (installed.split('\n').some((line) => line.trim() === WASM_TARGET)) {
    reportDone(`Rust target ${WASM_TARGET} present`);
    return;
  }
  reportStarting(`adding Rust target ${WASM_TARGET}`);
  runTool('rustup', ['target', 'add', WASM_TARGET], { installHint: RUSTUP_HINT });
  reportDone(`Rust target ${WASM_TARGET} added`);
}

/**
 * The version of the `wasm-bindgen` crate recorded in Cargo.lock (cargo writes the lock file
 * first if it is missing).
 */
function lockedWasmBindgenVersion() {
  const lockPath = join(REPO_ROOT, 'Cargo.lock');
  if (!existsSync(lockPath)) runTool('cargo', ['metadata', '--format-version', '1', '--quiet'], { installHint: CARGO_HINT });
  const lock = readFileSync(lockPath, 'utf8');
  // Cargo.lock lists packages as [[package]] tables: name = "..." followed by version = "...".
  const entry = /\[\[package\]\]\s*\nname = "wasm-bindgen"\s*\nversion = "([^"]+)"/.exec(lock);
  if (entry === null || entry[1] === undefined)
    throw new Error(`Cargo.lock has no wasm-bindgen package: does crates/${WASM_CRATE} depend on wasm-bindgen?`);
  return entry[1];
}

/** 3. The wasm-bindgen CLI of exactly the crate's version. */
function ensureWasmBindgenCli(version) {
  const reported = queryTool('wasm-bindgen', ['--version']);
  if (reported === `wasm-bindgen ${version}`) {
    reportDone(`wasm-bindgen ${version} present`);
    return;
  }
  reportStarting(
    reported === null
      ? `installing wasm-bindgen-cli ${version} (cargo install, a few minutes)`
      : `found ${reported}, but Cargo.lock needs ${version}: installing wasm-bindgen-cli ${version}`,
  );
  runTool('cargo', ['install', 'wasm-bindgen-cli', '--version', version], { installHint: CARGO_HINT });
  const installed = queryTool('wasm-bindgen', ['--version']);
  if (installed !== `wasm-bindgen ${version}`) {
    throw new Error(
      `after cargo install, \`wasm-bindgen --version\` reports ${installed ?? 'nothing'}: is another wasm-bindgen ahead of ~/.cargo/bin on PATH?`,
    );
  }
  reportDone(`wasm-bindgen ${version} installed`);
}

/** 4. The wasm modules and their JavaScript glue in web/src/core/wasm/, unless newer than every source. */
function buildWasmModules() {
  const builtAt = oldestModification(WASM_OUTPUTS);
  if (builtAt !== null && builtAt > newestModification(RUST_SOURCES)) {
    reportDone('wasm modules up to date (web/src/core/wasm)');
    return;
  }
  for (const { crate, name } of MODULES) {
    reportStarting(`building the wasm module ${name} (cargo build --release -p ${crate}, wasm-opt ${WASM_OPT_LEVEL})`);
    runTool('cargo', ['build', '--release', '--target', WASM_TARGET, '-p', crate], { installHint: CARGO_HINT });
    const artifact = join(REPO_ROOT, 'target', WASM_TARGET, 'release', `${name}.wasm`);
    runTool('wasm-bindgen', ['--target', 'web', '--out-dir', WASM_OUT_DIR, '--out-name', name, artifact]);
    const module = join(WASM_OUT_DIR, `${name}_bg.wasm`);
    // wasm-opt reads the module's target_features section for the features it may use.
    runTool(WASM_OPT, [WASM_OPT_LEVEL, '--strip-producers', '--strip-target-features', module, '-o', module], {
      installHint: 'run `npm ci`: wasm-opt comes with the binaryen package',
    });
  }
  reportDone('wasm modules built (web/src/core/wasm)');
}

/** Fails early, with a sentence, when the wasm crate the build needs is not in the tree. */
function requireWasmCrate() {
  if (!existsSync(join(REPO_ROOT, 'crates', WASM_CRATE, 'Cargo.toml'))) {
    throw new Error(`crates/${WASM_CRATE}/Cargo.toml is missing, so there is no wasm core to build`);
  }
}

try {
  ensureNpmPackages();
  ensureWasmTarget();
  requireWasmCrate();
  ensureWasmBindgenCli(lockedWasmBindgenVersion());
  buildWasmModules();
} catch (error) {
  reportFailure(`bootstrap: ${error instanceof Error ? error.message : String(error)}`);
  process.exit(1);
}
