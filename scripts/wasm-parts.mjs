/**
 * `node scripts/wasm-parts.mjs FILE.wasm [--top N] [--json]`: what each part of a wasm module
 * weighs, as `twiggy top` tells it: the size of each section, and of each function body in the
 * code section under its name (from the `name` custom section, demangled roughly: Rust's hash
 * suffix dropped), grouped by crate (the first path segment of the name), raw bytes. A module
 * without a name section (wasm-bindgen keeps it unless told not to; wasm-opt drops it) lists
 * functions by index only.
 *
 * Reads the binary format directly (https://webassembly.github.io/spec/core/binary/): the
 * sections are id, size (LEB128), body; the code section is a vector of (size, body); the name
 * section's subsection 1 maps function indices to names. Imported functions have the first indices.
 */
import { readFileSync } from 'node:fs';

const SECTION_NAMES = [
  'custom',
  'type',
  'import',
  'function',
  'table',
  'memory',
  'global',
  'export',
  'start',
  'element',
  'code',
  'data',
  'data count',
];
const CODE_SECTION = 10;
const IMPORT_SECTION = 2;
const CUSTOM_SECTION = 0;
const FUNCTION_NAMES_SUBSECTION = 1;
const IMPORT_KIND_FUNCTION = 0;

/** A cursor over `bytes` reading the format's unsigned LEB128 numbers and names. */
class Reader {
  constructor(bytes, offset = 0) {
    this.bytes = bytes;
    this.offset = offset;
  }
  u32() {
    let result = 0;
    let shift = 0;
    for (;;) {
      const byte = this.bytes[this.offset++];
      result += (byte & 0x7f) * 2 ** shift;
      if ((byte & 0x80) === 0) return result;
      shift += 7;
    }
  }
  name() {
    const length = this.u32();
    const text = new TextDecoder().decode(this.bytes.subarray(this.offset, this.offset + length));
    this.offset += length;
    return text;
  }
}

/** Skips one import's descriptor and tells whether it imports a function. */
function skipImport(reader) {
  reader.name();
  reader.name();
  const kind = reader.bytes[reader.offset++];
  if (kind === IMPORT_KIND_FUNCTION) reader.u32();
  else if (kind === 1) {
    reader.offset += 1; // table: reftype, then limits
    const flags = reader.bytes[reader.offset++];
    reader.u32();
    if (flags & 1) reader.u32();
  } else if (kind === 2) {
    const flags = reader.bytes[reader.offset++];
    reader.u32();
    if (flags & 1) reader.u32();
  } else reader.offset += 2; // global: valtype, mutability
  return kind === IMPORT_KIND_FUNCTION;
}

/** The module's sections and its functions' body sizes by name. */
export function wasmParts(bytes) {
  const reader = new Reader(bytes, 8);
  const sections = [];
  const bodies = [];
  const names = new Map();
  let importedFunctions = 0;
  while (reader.offset < bytes.length) {
    const id = bytes[reader.offset++];
    const size = reader.u32();
    const start = reader.offset;
    let label = SECTION_NAMES[id] ?? `section ${id}`;
    if (id === CUSTOM_SECTION) {
      const custom = new Reader(bytes, start);
      const name = custom.name();
      label = `custom "${name}"`;
      if (name === 'name') {
        while (custom.offset < start + size) {
          const subsection = bytes[custom.offset++];
          const length = custom.u32();
          const end = custom.offset + length;
          if (subsection === FUNCTION_NAMES_SUBSECTION) {
            const count = custom.u32();
            for (let k = 0; k < count; k += 1) names.set(custom.u32(), custom.name());
          }
          custom.offset = end;
        }
      }
    } else if (id === IMPORT_SECTION) {
      const imports = new Reader(bytes, start);
      const count = imports.u32();
      for (let k = 0; k < count; k += 1) if (skipImport(imports)) importedFunctions += 1;
    } else if (id === CODE_SECTION) {
      const code = new Reader(bytes, start);
      const count = code.u32();
      for (let k = 0; k < count; k += 1) {
        const bodyStart = code.offset;
        const bodySize = code.u32();
        code.offset += bodySize;
        bodies.push(code.offset - bodyStart);
      }
    }
    sections.push({ label, size });
    reader.offset = start + size;
  }
  const functions = bodies.map((size, k) => {
    const index = importedFunctions + k;
    return { name: names.get(index)?.replace(/::h[0-9a-f]{16}$/, '') ?? `func[${index}]`, size };
  });
  return { sections, functions };
}

/** The crate a function's (demangled) name belongs to: `spline_core::x::y` is spline_core; `<a::B as c::D>::e` is a. */
function crateOf(name) {
  const match = /^<?&?(?:mut )?([A-Za-z_][A-Za-z0-9_]*)::/.exec(name);
  return match?.[1] ?? '(exports and glue)';
}

function main() {
  const args = process.argv.slice(2);
  const file = args.find((arg) => !arg.startsWith('--'));
  if (file === undefined) {
    console.error('usage: node scripts/wasm-parts.mjs FILE.wasm [--top N] [--json]');
    process.exit(1);
  }
  const topAt = args.indexOf('--top');
  const top = topAt >= 0 ? Number(args[topAt + 1]) : 25;
  const { sections, functions } = wasmParts(readFileSync(file));
  const byCrate = new Map();
  for (const { name, size } of functions) byCrate.set(crateOf(name), (byCrate.get(crateOf(name)) ?? 0) + size);
  const largest = [...functions].sort((a, b) => b.size - a.size).slice(0, top);
  if (args.includes('--json')) {
    console.log(JSON.stringify({ sections, crates: Object.fromEntries(byCrate), largest }, null, 2));
    return;
  }
  const total = bytes(sections.reduce((sum, { size }) => sum + size, 0));
  console.log(`${file}: ${total}`);
  console.log('Sections:');
  for (const { label, size } of sections) console.log(`  ${bytes(size)}  ${label}`);
  console.log('Function bodies by crate:');
  for (const [crate, size] of [...byCrate].sort((a, b) => b[1] - a[1])) console.log(`  ${bytes(size)}  ${crate}`);
  console.log(`The ${top} largest functions:`);
  for (const { name, size } of largest) console.log(`  ${bytes(size)}  ${name}`);
}

function bytes(count) {
  return `${String(count).padStart(7)} B`;
}

main();
