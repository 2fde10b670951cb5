/** Types for chromium.mjs. */
export declare const DEFAULT_CHROMIUM_PATH: string;
export declare const CHROMIUM_FLAGS: readonly string[];
export declare function chromiumPath(): string;
export declare function chromiumExists(): boolean;
