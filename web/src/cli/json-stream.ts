/**
 * JSON written as it is made, in chunks, so that a result of any size is printed in bounded memory
 * (a single string of a 2×10⁶-point solution would pass V8's longest string). The layout is the
 * CLI's: indented by two spaces, with each array of plain values on one line (`[x, y]`,
 * `[0, 1, 2]`), and each LazyArray spread over lines, one item per line.
 */

/** An array whose items are made only when they are written: `count` items, item i is `itemAt(i)`. */
export class LazyArray {
  constructor(
    readonly count: number,
    readonly itemAt: (index: number) => unknown,
  ) {}
}

/** Receives the text in order, a chunk at a time. */
export type ChunkSink = (chunk: string) => void;

/** A chunk is handed on once it holds about this many characters. */
const CHUNK_LENGTH = 1 << 16;
/** Spaces per level of indentation. */
const INDENT = '  ';

/** Writes `value` (plain JSON values, typed arrays of numbers and LazyArrays) to `sink`, then a newline. */
export function writeJson(value: unknown, sink: ChunkSink): void {
  const writer = new ChunkWriter(sink);
  writeValue(value, 0, writer);
  writer.append('\n');
  writer.flush();
}

/** Collects text and hands it on in chunks of about CHUNK_LENGTH characters. */
class ChunkWriter {
  readonly #sink: ChunkSink;
  #parts: string[] = [];
  #length = 0;

  constructor(sink: ChunkSink) {
    this.#sink = sink;
  }

  append(text: string): void {
    this.#parts.push(text);
    this.#length += text.length;
    if (this.#length >= CHUNK_LENGTH) this.flush();
  }

  flush(): void {
    if (this.#length === 0) return;
    this.#sink(this.#parts.join(''));
    this.#parts = [];
    this.#length = 0;
  }
}

function writeValue(value: unknown, depth: number, writer: ChunkWriter): void {
  if (value instanceof LazyArray) {
    writeLines(value.count, value.itemAt, depth, writer);
  } else if (ArrayBuffer.isView(value) && !(value instanceof DataView)) {
    writeInline(value as unknown as ArrayLike<unknown>, writer);
  } else if (Array.isArray(value)) {
    if (value.every(isPlain)) writeInline(value, writer);
    else writeLines(value.length, (index) => value[index], depth, writer);
  } else if (typeof value === 'object' && value !== null) {
    const entries = Object.entries(value).filter(([, entry]) => entry !== undefined);
    if (entries.length === 0) {
      writer.append('{}');
      return;
    }
    const inner = INDENT.repeat(depth + 1);
    writer.append('{\n');
    entries.forEach(([key, entry], index) => {
      writer.append(`${inner}${JSON.stringify(key)}: `);
      writeValue(entry, depth + 1, writer);
      writer.append(index + 1 < entries.length ? ',\n' : '\n');
    });
    writer.append(`${INDENT.repeat(depth)}}`);
  } else {
    writer.append(JSON.stringify(value) ?? 'null');
  }
}

/** `[a, b, c]` on one line. */
function writeInline(values: ArrayLike<unknown>, writer: ChunkWriter): void {
  writer.append('[');
  for (let index = 0; index < values.length; index += 1) {
    writer.append(index === 0 ? JSON.stringify(values[index]) : `, ${JSON.stringify(values[index])}`);
  }
  writer.append(']');
}

/** An array with one item per line, indented one level deeper than `depth`. */
function writeLines(count: number, itemAt: (index: number) => unknown, depth: number, writer: ChunkWriter): void {
  if (count === 0) {
    writer.append('[]');
    return;
  }
  const inner = INDENT.repeat(depth + 1);
  writer.append('[\n');
  for (let index = 0; index < count; index += 1) {
    writer.append(inner);
    writeValue(itemAt(index), depth + 1, writer);
    writer.append(index + 1 < count ? ',\n' : '\n');
  }
  writer.append(`${INDENT.repeat(depth)}]`);
}

function isPlain(value: unknown): boolean {
  return value === null || typeof value !== 'object';
}
