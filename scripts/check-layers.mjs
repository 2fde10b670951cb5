/**
 * The rule check of the front end's layers (docs/ARCHITECTURE.md), run by `npm test`: every
 * import in web/src goes down the layers or stays within its own part, and no module imports
 * itself through a loop.
 *
 *   messages  the message catalogue, one file a language  imports nothing else of web/src
 *   core   the typed entry to the wasm core            messages
 *   state  editor state, store, URL codec, edits       messages, core
 *   ui     shared DOM pieces, names, formats           messages, core, state
 *   view   the contract a view receives                messages, core, state, ui
 *   views  canvas, controls, panels, stepper, ...      messages, core, state, ui, view, and its own folder only
 *   app    mount, boot, element, embed                 everything
 *   cli    the command line                            messages, core
 *
 * A relative import is resolved as TypeScript's bundler resolution does (the path itself, then
 * `.ts`, `/index.ts`, and `.js` standing for `.ts`); one that names no file breaks the rule too,
 * since the check cannot place it. The one exception is the wasm-bindgen output (core/wasm/),
 * which scripts/bootstrap.mjs writes and which may not be built yet. Package imports are tsc's.
 *
 * Prints each broken rule with the importing file and the import, and exits 1 if there is one.
 * Imports are read from the source text (static `import … from`, `export … from`, side-effect
 * `import '…'` and `import('…')`), which is all web/src uses.
 *
 *   node scripts/check-layers.mjs            checks web/src
 *   node scripts/check-layers.mjs DIR        checks DIR laid out as web/src (tests/layers.test.ts)
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, normalize, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const SOURCE_ROOT = process.argv[2] === undefined ? fileURLToPath(new URL('../web/src/', import.meta.url)) : resolve(process.argv[2]);
/** The folder, relative to the source root, that scripts/bootstrap.mjs fills with wasm-bindgen's output. */
const GENERATED_DIR = join('core', 'wasm');

/** Each layer and the layers it may import, besides itself. */
const ALLOWED = {
  messages: [],
  core: ['messages'],
  state: ['messages', 'core'],
  ui: ['messages', 'core', 'state'],
  view: ['messages', 'core', 'state', 'ui'],
  views: ['messages', 'core', 'state', 'ui', 'view'],
  app: ['messages', 'core', 'state', 'ui', 'view', 'views'],
  cli: ['messages', 'core'],
};

/** Every import specifier in `text`. */
const IMPORT_PATTERN =
  /(?:^|[\s;])(?:import|export)\s+(?:type\s+)?(?:[^'";]*?\sfrom\s+)?['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g;

/** Files under `directory` that are TypeScript sources (the wasm-bindgen output is left out). */
function sourceFiles(directory) {
  return readdirSync(directory).flatMap((name) => {
    const path = join(directory, name);
    if (statSync(path).isDirectory()) return name === 'wasm' ? [] : sourceFiles(path);
    return path.endsWith('.ts') ? [path] : [];
  });
}

/** The layer of a file (relative to web/src) and, for the views, its part: "views/canvas". */
function placeOf(file) {
  const [layer, part] = file.split(sep);
  return { layer, part: layer === 'views' ? `views/${part}` : layer };
}

/**
 * The file a relative import names: a path under the source root, or null when it names no file.
 * Candidates in TypeScript's order: the path, `.ts` added, `/index.ts`, and `x.js` read as `x.ts`.
 * An import into the generated wasm folder resolves by its path alone (see GENERATED_DIR).
 */
function resolveImport(fromFile, specifier) {
  const base = normalize(join(dirname(fromFile), specifier.split('?')[0]));
  if (relative(SOURCE_ROOT, base).startsWith(`${GENERATED_DIR}${sep}`)) return base;
  const candidates = [base, `${base}.ts`, join(base, 'index.ts'), base.replace(/\.js$/, '.ts')];
  return candidates.find((candidate) => existsSync(candidate) && statSync(candidate).isFile()) ?? null;
}

/** Whether an import is a path (resolved and checked here) rather than a package (left to tsc). */
function isPathImport(specifier) {
  return specifier.startsWith('.');
}

function importsOf(file) {
  const text = readFileSync(file, 'utf8');
  return [...text.matchAll(IMPORT_PATTERN)].map((match) => match[1] ?? match[2]).filter((specifier) => specifier !== undefined);
}

const files = sourceFiles(SOURCE_ROOT);
const graph = new Map(files.map((file) => [file, []]));
const problems = [];

for (const file of files) {
  const from = placeOf(relative(SOURCE_ROOT, file));
  if (!(from.layer in ALLOWED)) {
    problems.push(`${relative(SOURCE_ROOT, file)} is in no layer (put it under ${Object.keys(ALLOWED).join(', ')})`);
    continue;
  }
  for (const specifier of importsOf(file).filter(isPathImport)) {
    const target = resolveImport(file, specifier);
    if (target === null) {
      problems.push(`${relative(SOURCE_ROOT, file)} imports ${specifier}, which names no file: the check cannot place it in a layer`);
      continue;
    }
    if (relative(SOURCE_ROOT, target).split(sep)[0] === '..') {
      problems.push(`${relative(SOURCE_ROOT, file)} imports ${specifier}, which is outside the source tree: no layer may import it`);
      continue;
    }
    if (graph.has(target)) graph.get(file)?.push(target);
    const to = placeOf(relative(SOURCE_ROOT, target));
    const sameLayer = to.layer === from.layer;
    const allowed = sameLayer ? from.layer !== 'views' || to.part === from.part : ALLOWED[from.layer].includes(to.layer);
    if (!allowed) {
      const why = sameLayer
        ? 'a view imports another view'
        : `${from.layer} may import only ${[from.layer, ...ALLOWED[from.layer]].join(', ')}`;
      problems.push(`${relative(SOURCE_ROOT, file)} imports ${specifier} (${to.part}): ${why}`);
    }
  }
}

/** Every loop of imports, found by Tarjan's strongly connected components. */
function loops() {
  let counter = 0;
  const index = new Map();
  const low = new Map();
  const stack = [];
  const onStack = new Set();
  const found = [];
  const visit = (node) => {
    index.set(node, counter);
    low.set(node, counter);
    counter += 1;
    stack.push(node);
    onStack.add(node);
    for (const next of graph.get(node) ?? []) {
      if (!index.has(next)) {
        visit(next);
        low.set(node, Math.min(low.get(node), low.get(next)));
      } else if (onStack.has(next)) {
        low.set(node, Math.min(low.get(node), index.get(next)));
      }
    }
    if (low.get(node) === index.get(node)) {
      const component = [];
      let member;
      do {
        member = stack.pop();
        onStack.delete(member);
        component.push(member);
      } while (member !== node);
      const selfLoop = component.length === 1 && (graph.get(node) ?? []).includes(node);
      if (component.length > 1 || selfLoop) found.push(component);
    }
  };
  for (const node of graph.keys()) if (!index.has(node)) visit(node);
  return found;
}

for (const component of loops()) {
  problems.push(`a loop of imports: ${component.map((file) => relative(SOURCE_ROOT, file)).join(' → ')}`);
}

if (problems.length > 0) {
  console.error(`The layers are broken in ${problems.length} place${problems.length === 1 ? '' : 's'} (see docs/ARCHITECTURE.md):`);
  for (const problem of problems) console.error(`  ${problem}`);
  process.exitCode = 1;
} else {
  console.log(`Layers kept: ${files.length} modules, every import downwards or within its part, no loop.`);
}
