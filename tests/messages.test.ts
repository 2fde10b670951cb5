/**
 * The message catalogue (web/src/messages): every language has exactly the English keys and, in
 * each message, the same placeholders; the core's errors say in English what the Rust core says;
 * French follows French typography; the translator fills placeholders, nests messages, and
 * writes numbers with the language's decimal separator in prose only.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { loadSplineCore, SplineError } from '../web/src/core';
import type { SplineErrorCode } from '../web/src/core/types';
import {
  chooseLanguage,
  english,
  isLanguageLoaded,
  LANGUAGES,
  loadCatalogue,
  loadLanguage,
  type MessageKey,
  message,
  placeholdersOf,
  proseNumber,
} from '../web/src/messages';
import { en } from '../web/src/messages/en';
import { fr } from '../web/src/messages/fr';
import { decodeHash } from '../web/src/state/url';
import { math, paragraph } from '../web/src/views/stepper/step-types';

// Every language but English is fetched on demand (a chunk of its own in the app); English is always there.
const englishAlone = LANGUAGES.filter(isLanguageLoaded);
const CATALOGUES = Object.fromEntries(await Promise.all(LANGUAGES.map(async (language) => [language, await loadCatalogue(language)])));
const french = await loadLanguage('fr');
const KEYS = Object.keys(en).sort() as MessageKey[];

describe('every language is complete', () => {
  test.each(LANGUAGES)('%s has exactly the keys of the English catalogue', (language) => {
    expect(Object.keys(CATALOGUES[language]).sort()).toEqual(KEYS);
  });

  test.each(LANGUAGES)('%s has the placeholders of the English message in every message', (language) => {
    const catalogue = CATALOGUES[language];
    const mismatched = KEYS.filter((key) => placeholdersOf(catalogue[key]).join() !== placeholdersOf(en[key]).join());
    expect(mismatched).toEqual([]);
  });

  test('no message is empty, and French is not English copied', () => {
    expect(KEYS.filter((key) => en[key].trim() === '' || fr[key].trim() === '')).toEqual([]);
    // Names, notation and symbols are the same in both; sentences never are.
    const words = (text: string): number => text.match(/\p{L}{3,}/gu)?.length ?? 0;
    const sameSentences = KEYS.filter((key) => en[key] === fr[key] && words(en[key]) > 2);
    expect(sameSentences).toEqual([]);
  });

  test('only English is loaded before a language is asked for; the others are loaded once asked', () => {
    expect(englishAlone).toEqual(['en']);
    expect(LANGUAGES.every(isLanguageLoaded)).toBe(true);
  });

  test('a key no catalogue has (only a cast can make one) is named, not a crash', () => {
    expect(french('error.no-such-code' as MessageKey)).toBe('error.no-such-code');
  });

  test('placeholders are read as names, with ^ marking a sentence start', () => {
    expect(placeholdersOf('{^subject} is {value}; {value} again')).toEqual(['subject', 'value']);
    expect(placeholdersOf('no placeholder')).toEqual([]);
  });
});

/**
 * The Rust crates' sentence of each variant, by its code ("TooFewPoints" is "too-few-points"), read
 * from the source `file` (under crates/) between `pub fn <from>` and `pub fn <to>`.
 */
function coreSentences(file: string, from: string, to: string): Map<string, string> {
  const source = readFileSync(new URL(`../crates/${file}`, import.meta.url), 'utf8');
  const start = source.indexOf(`pub fn ${from}`);
  const body = source.slice(start, source.indexOf(`pub fn ${to}`, start));
  const sentences = new Map<string, string>();
  // An arm may name several variants (`Self::A | Self::B => "..."`): each has the sentence.
  for (const match of body.matchAll(/((?:Self::\w+(?: \{ \.\. \})?\s*\|\s*)*Self::\w+(?: \{ \.\. \})?) => "([^"]+)"/g)) {
    for (const [, variant = ''] of (match[1] ?? '').matchAll(/Self::(\w+)/g)) {
      const code = variant.replace(/[A-Z]/g, (letter, offset: number) => `${offset === 0 ? '' : '-'}${letter.toLowerCase()}`);
      sentences.set(code, match[2] ?? '');
    }
  }
  return sentences;
}

/**
 * The template of each error variant of the Rust core (crates/spline-core/src/error.rs) and of the
 * exercises (crates/spline-exercises/src/error.rs) and of the B-splines (crates/spline-bspline/src/error.rs).
 */
function coreTemplates(): Map<SplineErrorCode, string> {
  return new Map([
    ...coreSentences('spline-core/src/error.rs', 'template', 'index'),
    ...coreSentences('spline-exercises/src/error.rs', 'template', 'index'),
    ...coreSentences('spline-bspline/src/error.rs', 'template', 'index'),
  ]) as Map<SplineErrorCode, string>;
}

describe('the core errors', () => {
  test('the English of every core error is the Rust core template', () => {
    const templates = coreTemplates();
    expect(templates.size).toBeGreaterThanOrEqual(16);
    for (const [code, template] of templates) expect(en[`error.${code}` as MessageKey]).toBe(template);
  });

  test('the English of every slip the core recognises in an exercise, and of its hint, is the Rust core sentence', () => {
    const templates = coreSentences('spline-exercises/src/exercise.rs', 'template', 'hint');
    const hints = coreSentences('spline-exercises/src/exercise.rs', 'hint', 'new');
    expect(templates.size).toBe(24);
    expect(hints.size).toBe(24);
    for (const [code, template] of templates) expect(en[`exercise.slip.${code}` as MessageKey]).toBe(template);
    for (const [code, hint] of hints) expect(en[`exercise.slipHint.${code}` as MessageKey]).toBe(hint);
  });

  test('the English of every slip the core names in a B-spline exercise, and of its hint, is the Rust core sentence', () => {
    const templates = coreSentences('spline-exercises/src/bspline.rs', 'template', 'hint');
    const hints = coreSentences('spline-exercises/src/bspline.rs', 'hint', 'new');
    expect(templates.size).toBe(10);
    expect(hints.size).toBe(10);
    for (const [code, template] of templates) expect(en[`exercise.slip.${code}` as MessageKey]).toBe(template);
    for (const [code, hint] of hints) expect(en[`exercise.slipHint.${code}` as MessageKey]).toBe(hint);
  });

  test('the English of every confusion the core names in a "which one made this curve" pick, and of its hint, is the Rust core sentence', () => {
    const templates = coreSentences('spline-exercises/src/which_curve.rs', 'template', 'hint');
    const hints = coreSentences('spline-exercises/src/which_curve.rs', 'hint', 'between');
    expect(templates.size).toBe(10);
    expect(hints.size).toBe(10);
    for (const [code, template] of templates) expect(en[`exercise.slip.${code}` as MessageKey]).toBe(template);
    for (const [code, hint] of hints) expect(en[`exercise.slipHint.${code}` as MessageKey]).toBe(hint);
  });

  test('an error of the core says its sentence in English on .message and in French through its reason', async () => {
    const core = await loadSplineCore();
    let caught: unknown = null;
    try {
      core.solve({
        points: [
          [0, 0],
          [1, 1],
          [1, 1],
          [2, 0],
        ],
        method: 'natural',
        parametrization: 'chordal',
      });
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(SplineError);
    const error = caught as SplineError;
    expect(error.message).toBe(
      'Points P1 and P2 coincide, so the knot step between them would be zero. Move one of them or use uniform knots.',
    );
    expect(error.points).toEqual([1, 2]);
    expect(error.reason === null ? null : french.say(error.reason)).toBe(
      'Les points P1 et P2 sont confondus\u00a0: le pas entre leurs nœuds serait nul. Déplacez l’un d’eux ou prenez des nœuds uniformes.',
    );
  });

  test('a link refused says why in English and, through its reason, in French', () => {
    const result = decodeHash('#tension=5');
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.message).toBe('The tension c is 5; it must be a number from 0 to 1.');
    expect(french.say(result.reason)).toBe('La tension c vaut 5\u202f; ce doit être un nombre de 0 à 1.');
    const unknown = decodeHash('#colour=red');
    expect(unknown.ok ? '' : french.say(unknown.reason)).toMatch(
      /^Spline Lab n’a pas de réglage «\u00a0colour\u00a0» \(réglages connus\u00a0: points, /,
    );
  });

  test('the page language in a hash is not a setting of the state, and the check does not cover it', () => {
    expect(decodeHash('#lang=fr&tension=0.5').ok).toBe(true);
  });
});

describe('French typography', () => {
  const frenchMessages = KEYS.map((key) => [key, fr[key]] as const);

  test('a no-break space before a colon, a narrow one before ; ? and !, and no space missing before them', () => {
    const wrong = frenchMessages.filter(([, text]) => /[^\u00a0\s]:(\s|$)| :|[^\u202f\s][;?!](\s|$)| [;?!]/.test(text));
    expect(wrong).toEqual([]);
  });

  test('the typographic apostrophe and guillemets with no-break spaces', () => {
    expect(frenchMessages.filter(([, text]) => /[A-Za-zé]'[A-Za-zéèêàâîôûœ]/.test(text))).toEqual([]);
    expect(frenchMessages.filter(([, text]) => /«[^\u00a0]|[^\u00a0]»/.test(text))).toEqual([]);
  });

  test('the course words of a French mathematics teacher', () => {
    expect(fr['names.spline.natural']).toBe('spline naturelle');
    expect(fr['knotLine.title']).toBe('Nœuds u');
    expect(fr['names.parametrizationLabel.chordal']).toBe('Chordale');
    expect(fr['names.parametrizationLabel.centripetal']).toBe('Centripète');
    expect(fr['limits.subject.tension']).toBe('la tension c');
    expect(fr['matrix.tableLabel']).toMatch(/^Système tridiagonal/);
    expect(fr['stepper.cyclic.setup']).toContain('algorithme de Thomas');
    expect(fr['stepper.method.cardinal']).toContain('pentes');
  });
});

describe('numbers in prose', () => {
  test('French writes a decimal comma, English a point; anything that is not a number is left alone', () => {
    expect(proseNumber('1.5', 'fr')).toBe('1,5');
    expect(proseNumber('-2.5e-7', 'fr')).toBe('-2,5e-7');
    expect(proseNumber(0.25, 'fr')).toBe('0,25');
    expect(proseNumber(1200, 'fr')).toBe('1200');
    expect(proseNumber('1.5', 'en')).toBe('1.5');
    for (const text of ['1.2.3', 'P1', '"1.5"', 'x = 1.5', '—', '']) expect(proseNumber(text, 'fr')).toBe(text);
  });

  test('a message writes its numbers for its language', () => {
    const params = { name: 'x', start: '1.5', end: '-0.25' };
    expect(english('plots.ends', params)).toBe('At the ends x″ = 1.5 and -0.25.');
    expect(french('plots.ends', params)).toBe('Aux extrémités, x″ = 1,5 et -0,25.');
    expect(french('format.pair', { x: '0.5', y: '2' })).toBe('(0,5\u202f; 2)');
    expect(french.number('3.25')).toBe('3,25');
  });

  test('nested messages are translated, and a sentence-start placeholder takes a capital except for a coordinate', () => {
    const knot = message('limits.subject.knot', { index: '2' });
    expect(french('limits.notFinite', { subject: knot })).toBe('Le nœud u2 n’est pas un nombre fini.');
    expect(english('limits.notFinite', { subject: knot })).toBe('Knot u2 is not a finite number.');
    const x = message('limits.subject.pointX', { index: '3' });
    expect(french('limits.notFinite', { subject: x })).toBe('x de P3 n’est pas un nombre fini.');
  });

  test('a stepper paragraph keeps its math as math and its words in the language', () => {
    const parts = paragraph(french, 'stepper.cyclic.corrected', {
      point: math('P_{2}'),
      solution: math('\\hat m_{2}'),
      factor: math('f'),
      z: math('z_{2}'),
    });
    expect(parts).toEqual([
      'La pente de la courbe fermée en ',
      { tex: 'P_{2}' },
      '\u00a0: ',
      { tex: '\\hat m_{2}' },
      ' moins ',
      { tex: 'f' },
      ' fois ',
      { tex: 'z_{2}' },
      '.',
    ]);
  });
});

describe('choosing the language', () => {
  test('the first wanted language the catalogue has, by its primary subtag; else English', () => {
    expect(chooseLanguage(['fr-CA'])).toBe('fr');
    expect(chooseLanguage(['FR'])).toBe('fr');
    expect(chooseLanguage(['de-DE', 'fr', 'en'])).toBe('fr');
    expect(chooseLanguage(['de'])).toBe('en');
    expect(chooseLanguage([])).toBe('en');
    expect(chooseLanguage([null, undefined, ''])).toBe('en');
  });
});

describe('French: none of the English wordings of issue 23 remain', () => {
  const values = KEYS.map((key) => [key, fr[key]] as const);

  test('no straight quotes: a quoted text is in guillemets', async () => {
    expect(values.filter(([, text]) => text.includes('"'))).toEqual([]);
    const core = await loadSplineCore();
    const grade = core.gradeExercise({ kind: 'coefficient', seed: 7 }, 'abc');
    expect(french.say(grade.reason)).toBe(
      'Votre réponse, «\u00a0abc\u00a0», n’est pas un nombre\u00a0: écrivez-le comme 2,5, -0,75 ou 1,2e3.',
    );
    expect(english.say(grade.reason)).toBe('Your answer, "abc", is not a number: write it like 2.5, -0.75 or 1.2e3.');
  });

  test('a number too large for a feminine label agrees: « ce nombre est trop grand »', async () => {
    const core = await loadSplineCore();
    const said = french.say(core.gradeExercise({ kind: 'coefficient', seed: 7 }, '1e400').reason);
    expect(said).toBe('Votre réponse, 1e400\u00a0: ce nombre est trop grand pour être représenté.');
    expect(values.filter(([, text]) => /\{label\}[^.]*trop grand/.test(text) && !text.includes('ce nombre'))).toEqual([]);
  });

  test('the canvas has one name, « zone de tracé », and Home and End are « Début, Fin » everywhere', () => {
    expect(values.filter(([, text]) => /canevas/i.test(text))).toEqual([]);
    expect(values.filter(([, text]) => /Origine/.test(text))).toEqual([]);
    const keys = values.filter(([, text]) => /Fin\u00a0: premier, dernier/.test(text)).map(([, text]) => text);
    expect(keys.length).toBeGreaterThanOrEqual(2);
    for (const text of keys) expect(text).toContain('Début, Fin\u00a0: premier, dernier');
  });

  test('not-a-knot is translated (« sans nœud »), and explained where it is chosen', () => {
    // The English name may stand only as a gloss in parentheses after the French one.
    expect(values.filter(([, text]) => /not-a-knot/i.test(text.replace(/sans nœud \(not-a-knot\)/gi, '')))).toEqual([]);
    expect(fr['names.endLabel.not-a-knot']).toMatch(/^Sans nœud \(x‴ continue/);
  });

  test('numbers in prose have the decimal comma, in the stepper readouts and the exercise feedback', () => {
    expect(french('format.pair', { x: french.number('1.5'), y: french.number('-0.25') })).toBe('(1,5\u202f; -0,25)');
    expect(french('exercise.answered', { numbers: french.number('2.45') })).toContain('2,45');
  });
});
