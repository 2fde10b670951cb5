/**
 * The bindings of the second wasm module (crates/spline-later-wasm: wasm-bindgen's glue), a chunk
 * of their own in the app: imported with the module itself by loadSecondModule (index.ts), so that
 * a first visit carries neither. The exercises and the readers below the first screen call them
 * through laterBindings(), which throws the 'module-not-loaded' SplineError until both are there.
 */
import { message } from '../messages';
import { SplineError } from './error';
import type * as LaterGlue from './wasm/spline_later_wasm.js';

export type LaterBindings = typeof LaterGlue;

/** The glue, once its module is instantiated. */
let bindings: LaterBindings | null = null;

/** Imports the glue and instantiates the module from its bytes (Node) or its URL (a browser fetches it). */
export async function instantiateLaterModule(source: { readonly bytes: BufferSource } | { readonly url: URL }): Promise<void> {
  const glue = await import('./wasm/spline_later_wasm.js');
  if ('bytes' in source) glue.initSync({ module: source.bytes });
  else await glue.default({ module_or_path: source.url });
  bindings = glue;
}

/** The second module's bindings; the 'module-not-loaded' SplineError before it is instantiated. */
export function laterBindings(): LaterBindings {
  if (bindings === null) throw new SplineError('module-not-loaded', message('error.module-not-loaded'));
  return bindings;
}
