/**
 * Every page of the project links an icon, so that no browser asks for /favicon.ico (a 404 on
 * most hosts): the app's pages, the dev server's test pages, the examples for course authors and
 * the SCORM package's launch page; and the icon they link is a file of the build (web/public).
 */
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test } from 'vitest';
import { ICON_FILE, launchPage } from '../web/src/app/scorm-package';
import { DEFAULT_STATE } from '../web/src/state/state';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const ICON_LINK = /<link rel="icon" type="image\/svg\+xml" href="[^"]*favicon\.svg"/;

const pages = [
  'web/index.html',
  'web/embed.html',
  ...readdirSync(join(ROOT, 'web/test-pages'))
    .filter((name) => name.endsWith('.html'))
    .map((name) => `web/test-pages/${name}`),
  ...readdirSync(join(ROOT, 'docs/examples'))
    .filter((name) => name.endsWith('.html'))
    .map((name) => `docs/examples/${name}`),
];

test.each(pages)('%s links the icon', (page) => {
  expect(readFileSync(join(ROOT, page), 'utf8')).toMatch(ICON_LINK);
});

test('the SCORM launch page links the icon, which the build copies beside it', () => {
  const options = { version: '1.2', identifier: 'spline-lab-pages-test', perStudent: false } as const;
  for (const content of [
    { ...options, kind: 'state', title: 'A state', state: DEFAULT_STATE } as const,
    { ...options, kind: 'exercise', title: 'An exercise', exercise: 'coefficient,7,3' } as const,
  ]) {
    expect(launchPage(content)).toContain(`<link rel="icon" type="image/svg+xml" href="${ICON_FILE}">`);
  }
  expect(existsSync(join(ROOT, 'web/public', ICON_FILE))).toBe(true);
});
