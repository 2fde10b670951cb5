/** Placeholder: the editor issue collects every web/src/**/*.css here as constructable stylesheets. */
export function adoptStyles(_root: Document | ShadowRoot): void {}
