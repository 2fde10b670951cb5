/**
 * Browser tests of the app's languages: chosen by `?lang=`, `#lang=`, the browser's languages
 * and the `lang` attribute of <spline-lab>; and French everywhere. The independent truth of
 * "everywhere" is the English catalogue itself: with every panel open, on every step of the
 * stepper for every method, in the Share panel, the help and the notices a student can provoke,
 * the page shows no word of the English catalogue that the French one does not have too.
 * Screenshots in French go to tests/artifacts/french-*.png.
 */

import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, test } from 'vitest';
import { en } from '../../web/src/messages/en';
import { fr } from '../../web/src/messages/fr';
import { ALL_PANELS } from '../../web/src/state/state';
import { expectNoAxeViolations } from './axe';
import { ARTIFACTS_DIR, appState, flushApp, setAppState, withPage } from './harness';

const VIEWPORT = { width: 1400, height: 1000 };
/** The longest walk through the stepper (a guard against a loop that never ends). */
const MAX_STEPS = 200;

/**
 * The words of 4 or more letters of some messages, in lower case, placeholders left out. A
 * hyphenated name is one word ("not-a-knot", "d3-shape", "Catmull-Rom"), and so not a word of
 * letters: names of methods and libraries are the same in every language.
 */
function wordsOf(messages: Iterable<string>): Set<string> {
  const words = new Set<string>();
  for (const text of messages) {
    for (const token of text.replace(/\{[^}]*\}/g, ' ').match(/[\p{L}\d]+(?:-[\p{L}\d]+)*/gu) ?? []) {
      if (/^\p{L}{4,}$/u.test(token)) words.add(token.toLowerCase());
    }
  }
  return words;
}

/** Words only English uses: in the English catalogue and in no French message. */
const ENGLISH_ONLY = (() => {
  const french = wordsOf(Object.values(fr));
  return new Set([...wordsOf(Object.values(en))].filter((word) => !french.has(word)));
})();

/** Everything the page says: the visible text, and every label, title, placeholder and option, hidden or not. */
function pageWords(): string {
  // biome-ignore lint/performance/useDomNodeTextContent: the rendered text is what the student reads (hidden elements are read through their attributes below).
  const parts = [document.body.innerText];
  for (const node of document.querySelectorAll('*')) {
    for (const name of ['aria-label', 'aria-roledescription', 'aria-valuetext', 'title', 'placeholder', 'label']) {
      const value = node.getAttribute(name);
      if (value !== null) parts.push(value);
    }
    if (node instanceof HTMLOptionElement || node instanceof HTMLOptGroupElement) parts.push(node.label);
    // KaTeX's text for screen readers: \text{…} words of the formulas are words too.
    if (node.tagName === 'mtext') parts.push(node.textContent ?? '');
  }
  return parts.join('\n');
}

/** The English-only words the page shows now, with where the first of each is. */
async function englishOnPage(page: Page): Promise<string[]> {
  const text = (await page.evaluate(`(${pageWords.toString()})()`)) as string;
  const found = [...wordsOf([text])].filter((word) => ENGLISH_ONLY.has(word));
  return found.map((word) => {
    const at = text.toLowerCase().indexOf(word);
    return `${word}: “${text.slice(Math.max(0, at - 40), at + 40).replace(/\s+/g, ' ')}”`;
  });
}

/** The French page with every panel and the Share panel open. */
async function openEverything(page: Page): Promise<void> {
  await appState(page);
  await setAppState(page, { panels: [...ALL_PANELS], selectedPoint: 2, selectedInterval: 1 });
  await page.locator('[data-testid="share"] summary').click();
  await flushApp(page);
}

/** Walks every step of the stepper with Next, returning the English-only words seen on any step (with the step). */
async function walkStepper(page: Page): Promise<string[]> {
  await setAppState(page, { step: { stage: 1, index: 0 } });
  // A panel renders only near the viewport.
  await page.locator('[data-testid="stepper"]').scrollIntoViewIfNeeded();
  await page.locator('[data-testid="stepper"] .sl-stepper__step .katex').first().waitFor();
  const found: string[] = [];
  for (let k = 0; k < MAX_STEPS; k += 1) {
    await flushApp(page);
    const title = await page.locator('[data-testid="stepper"] .sl-stepper__title').textContent();
    for (const word of await englishOnPage(page)) found.push(`${title}: ${word}`);
    const next = page.locator('[data-testid="stepper-next"]');
    if ((await next.getAttribute('aria-disabled')) === 'true') return found;
    await next.click();
  }
  throw new Error(`the stepper did not end within ${MAX_STEPS} steps`);
}

/** The methods of the course, each walked through in French. */
const METHODS: readonly (readonly [string, Record<string, unknown>])[] = [
  ['finite differences, chordal', { family: 'finite-difference', parametrization: 'chordal', closed: false }],
  ['cardinal, centripetal', { family: 'cardinal', tension: 0.3, parametrization: 'centripetal', closed: false }],
  ['natural, uniform', { family: 'natural', end: 'natural', parametrization: 'uniform', closed: false }],
  ['clamped, custom knots', { family: 'natural', end: 'clamped', parametrization: 'custom', closed: false, knots: [0, 1, 2.5, 3, 4] }],
  ['not-a-knot', { family: 'natural', end: 'not-a-knot', parametrization: 'uniform', closed: false }],
  [
    'not-a-knot with 3 points',
    {
      family: 'natural',
      end: 'not-a-knot',
      parametrization: 'uniform',
      closed: false,
      points: [
        [0, 0],
        [1, 2],
        [3, 1],
      ],
      selectedPoint: null,
      selectedInterval: null,
    },
  ],
  ['closed natural (periodic)', { family: 'natural', end: 'natural', parametrization: 'chordal', closed: true }],
];

describe('French everywhere', () => {
  test('the search finds English: the catalogue has English-only words, and the English page shows them', async () => {
    for (const word of ['slope', 'slopes', 'interval', 'share', 'download']) expect(ENGLISH_ONLY.has(word), word).toBe(true);
    await withPage({ url: '?lang=en', viewport: VIEWPORT }, async ({ page }) => {
      await openEverything(page);
      expect((await englishOnPage(page)).length).toBeGreaterThan(50);
    });
  });

  test('every panel, the Share panel and the help speak French, with nothing for axe to find', async () => {
    await withPage({ url: '?lang=fr', viewport: VIEWPORT }, async ({ page }) => {
      await openEverything(page);
      expect(await page.evaluate(() => document.documentElement.lang)).toBe('fr');
      expect(await page.locator('#spline-lab').getAttribute('lang')).toBe('fr');
      await expect.poll(() => page.locator('[data-testid="help"]').isVisible()).toBe(true);
      expect(await englishOnPage(page)).toEqual([]);
      await expectNoAxeViolations(page, 'every panel open, in French');
      mkdirSync(ARTIFACTS_DIR, { recursive: true });
      await page.screenshot({ path: `${ARTIFACTS_DIR}french-panels.png`, fullPage: true });
      await setAppState(page, { ...METHODS[1]?.[1], step: { stage: 3, index: 2 } });
      await flushApp(page);
      await page.locator('[data-testid="stepper"]').screenshot({ path: `${ARTIFACTS_DIR}french-stepper.png` });
      await page.locator('[data-testid="share"]').screenshot({ path: `${ARTIFACTS_DIR}french-share.png` });
    });
  });

  for (const [name, settings] of METHODS) {
    test(`every step of the stepper speaks French, with nothing for axe to find: ${name}`, async () => {
      await withPage({ url: '?lang=fr', viewport: VIEWPORT }, async ({ page }) => {
        await openEverything(page);
        await setAppState(page, settings);
        const overlays = { comb: true, locality: false, slopeInspector: true, arcLength: false, compare: null };
        await setAppState(page, { overlays });
        expect(await walkStepper(page), name).toEqual([]);
      });
    });
  }

  test('the notices a student can provoke speak French: a bad link, a bad typed number, a curve that cannot be computed', async () => {
    await withPage({ url: '?lang=fr#v=1&tension=5', viewport: VIEWPORT }, async ({ page }) => {
      const notice = page.locator('[data-testid="link-error"]');
      await expect
        .poll(() => notice.textContent())
        .toBe(
          'Ce lien n’a pas pu être ouvert. La tension c vaut 5\u202f; ce doit être un nombre de 0 à 1. La courbe par défaut est affichée à la place.Fermer',
        );
      await setAppState(page, { panels: ['points'] });
      const x2 = page.getByLabel('x de P2', { exact: true });
      await x2.fill('abc');
      await x2.press('Enter');
      await expect
        .poll(() => page.locator('[data-testid="points"] .sl-panel__message').textContent())
        .toBe('«\u00a0abc\u00a0» n’est pas un nombre\u00a0: x de P2 n’a pas été changé. Tapez un nombre décimal comme -1,25 ou 3e-2.');
      // Two points on top of each other with chordal knots: the core's error, in French.
      await setAppState(page, {
        parametrization: 'chordal',
        points: [
          [0, 0],
          [1, 1],
          [1, 1],
          [2, 0],
        ],
      });
      expect(await page.locator('[data-testid="spline-error"]').textContent()).toBe(
        'Les points P1 et P2 sont confondus\u00a0: le pas entre leurs nœuds serait nul. Déplacez l’un d’eux ou prenez des nœuds uniformes. La dernière courbe valide est affichée en pointillés.',
      );
      expect(await englishOnPage(page)).toEqual([]);
      mkdirSync(ARTIFACTS_DIR, { recursive: true });
      await page.screenshot({ path: `${ARTIFACTS_DIR}french-notices.png` });
    });
  });

  test('an exercise answered wrong with its hint, the description walked open, an edit announced and the Listen section speak French', async () => {
    await withPage({ url: '#exercise=coefficient,7,3&lang=fr', viewport: VIEWPORT }, async ({ page }) => {
      await appState(page);
      const exercise = page.locator('[data-testid="exercise"]');
      await exercise.waitFor();
      expect(await exercise.locator('.sl-exercise__title').textContent()).toBe('Exercice\u00a0: Un coefficient de Hermite');
      await page.locator('[data-testid="exercise-answer"]').fill('123456');
      await page.locator('[data-testid="exercise-check"]').click();
      await expect.poll(() => page.locator('[data-testid="exercise-feedback"]').getAttribute('data-correct')).toBe('false');
      expect(await page.locator('[data-testid="exercise-feedback"]').textContent()).toMatch(/^Pas encore juste/);
      expect(await page.locator('[data-testid="exercise-attempts"]').textContent()).toBe('Essai 1 sur 3.');
      await page.locator('[data-testid="exercise-hint-button"]').click();
      await expect.poll(() => page.locator('[data-testid="exercise-hint"]').textContent()).toMatch(/^Indice\u00a0: a0 = x/);
      expect(await englishOnPage(page)).toEqual([]);
      mkdirSync(ARTIFACTS_DIR, { recursive: true });
      await exercise.screenshot({ path: `${ARTIFACTS_DIR}french-exercise.png` });
    });
    await withPage({ url: '?lang=fr', viewport: VIEWPORT }, async ({ page }) => {
      await appState(page);
      // A cardinal curve: C1 knots, and intervals that overshoot.
      await setAppState(page, { family: 'cardinal', tension: 0.2, parametrization: 'uniform', closed: false });
      const description = page.locator('.sl-description');
      await expect
        .poll(() => description.locator('.sl-description__summary').textContent())
        .toMatch(/^Spline cardinale, nœuds uniformes\u00a0: 5 points/);
      // Open every item: Right opens an item (or enters it), Down goes on to the next one.
      await page.locator('[role="treeitem"][tabindex="0"]').focus();
      for (let k = 0; k < MAX_STEPS; k += 1) {
        await page.keyboard.press('ArrowRight');
        await page.keyboard.press('ArrowDown');
      }
      expect(await description.locator('[role="treeitem"]').count()).toBeGreaterThan(30);
      expect(await englishOnPage(page)).toEqual([]);
      await description.screenshot({ path: `${ARTIFACTS_DIR}french-description.png` });
      // An edit is announced once it settles, in French.
      await setAppState(page, { tension: 0.6 });
      await expect.poll(() => page.locator('[data-testid="curve-announcement"]').textContent()).toMatch(/^tension désormais 0,6/);
      const status = page.locator('[data-testid="audio-status"]');
      await page.locator('[data-testid="audio-play"]').click();
      await expect.poll(() => status.textContent()).toBe('Lecture de la courbe\u00a0: la hauteur suit y(u).');
      await page.locator('[data-testid="audio-next"]').click();
      await expect.poll(() => status.textContent()).toBe('Lecture de l’intervalle 0, de P0 à P1\u00a0: la hauteur suit y(u).');
      expect(await englishOnPage(page)).toEqual([]);
      await page.locator('.sl-audio').screenshot({ path: `${ARTIFACTS_DIR}french-listen.png` });
    });
  });
});

describe('numbers in French', () => {
  test('prose writes a decimal comma; formulas, the link and the exports keep the point', async () => {
    await withPage({ url: '?lang=fr', viewport: VIEWPORT, permissions: ['clipboard-read', 'clipboard-write'] }, async ({ page }) => {
      await appState(page);
      // The default curve's P2 is (0.5, 0.8).
      await setAppState(page, { panels: ['stepper', 'plots'], selectedPoint: 2, step: { stage: 2, index: 0 }, family: 'cardinal' });
      const announced = await page.locator('[data-slot="canvas"] [aria-live="polite"]').textContent();
      expect(announced).toBe('P₂ sélectionné sur 5, en x = 0,5, y = 0,8.');
      const verdict = (await page.locator('[data-testid="plots-verdict"]').textContent()) ?? '';
      expect(verdict).toMatch(/jusqu’à -?\d+,\d+/);
      expect(verdict).not.toMatch(/\d\.\d/);
      // In the stepper's formulas (KaTeX's TeX source, kept for screen readers) the point stays.
      await page.locator('[data-testid="stepper"] .katex').first().waitFor();
      const tex = await page.locator('[data-testid="stepper"] annotation').allTextContents();
      expect(tex.join(' ')).toContain('0.5');
      expect(tex.join(' ')).not.toMatch(/\d,\d/);
      // The link and the CSV keep the point.
      await page.locator('[data-testid="share"] summary').click();
      await page.locator('[data-testid="share-link"]').click();
      await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toContain('0.5,0.8');
      await page.locator('[data-testid="export-copy"]').click();
      await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toContain('0.5,0.8');
      expect(await page.locator('[data-testid="share-status"]').textContent()).toBe('Copié\u00a0: le tableau des points, nœuds et pentes.');
    });
  });
});

describe('choosing the language', () => {
  test('the browser language by default; a language the catalogue lacks is English; #lang= works too', async () => {
    const heading = (page: Page): Promise<string | null> => page.locator('[data-testid="points"] .sl-panel__toggle').textContent();
    await withPage({ locale: 'fr-CA', viewport: VIEWPORT }, async ({ page }) => {
      await appState(page);
      expect(await heading(page)).toBe('Points et nœuds');
    });
    await withPage({ locale: 'de-DE', viewport: VIEWPORT }, async ({ page }) => {
      await appState(page);
      expect(await heading(page)).toBe('Points and knots');
      expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
    });
    await withPage({ url: '#lang=fr&points=0,0;1,1;2,0', locale: 'en-US', viewport: VIEWPORT }, async ({ page }) => {
      expect((await appState(page)).curve.points).toEqual([
        [0, 0],
        [1, 1],
        [2, 0],
      ]);
      expect(await heading(page)).toBe('Points et nœuds');
      expect(await page.locator('[data-testid="link-error"]').count()).toBe(0);
    });
    await withPage({ url: 'embed.html?lang=fr', locale: 'en-US', viewport: VIEWPORT }, async ({ page }) => {
      await appState(page);
      expect(await heading(page)).toBe('Points et nœuds');
    });
  });

  test('<spline-lab lang> speaks its language, on its container too, and changing it re-renders in the new one', async () => {
    await withPage({ url: 'test-pages/two-elements.html', locale: 'en-US', viewport: { width: 1280, height: 1400 } }, async ({ page }) => {
      const first = page.locator('#first');
      await first.getByLabel('x of P1', { exact: true }).waitFor();
      await first.getByLabel('x of P1', { exact: true }).fill('1.5');
      await first.getByLabel('x of P1', { exact: true }).press('Enter');
      await page.evaluate(() => document.getElementById('first')?.setAttribute('lang', 'fr'));
      await first.getByLabel('x de P1', { exact: true }).waitFor();
      expect(await first.locator('.spline-lab').getAttribute('lang')).toBe('fr');
      expect(await first.getByRole('button', { name: 'Annuler', exact: true }).count()).toBe(1);
      // The curve is kept across the change, and the other element keeps its own language.
      expect(await first.getByLabel('x de P1', { exact: true }).inputValue()).toBe('1.5');
      expect(await page.locator('#second').getByLabel('x of P1', { exact: true }).count()).toBe(1);
      await page.evaluate(() => document.getElementById('first')?.removeAttribute('lang'));
      await first.getByLabel('x of P1', { exact: true }).waitFor();
      expect(await first.locator('.spline-lab').getAttribute('lang')).toBe('en');
    });
  });
});
