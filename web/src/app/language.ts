/**
 * Which language the app speaks: what the page or the element asks for, else the browser's
 * (navigator.languages, the first one the catalogue has), else English. A language asked for that
 * the catalogue lacks is English too: the page asked for one, not for the browser's.
 *
 *   index.html?lang=fr, index.html#lang=fr&…, embed.html?lang=fr#…   the page's choice
 *   <spline-lab lang="fr">                                           the element's choice
 *
 * `?lang=` stays in the address as the student edits (and so in the links the Share panel makes
 * from the page's address); `#lang=` is read when the page opens, for a host that sets only the
 * hash of embed.html. The language is not part of the curve's state (state/url.ts leaves it out).
 */
import { chooseLanguage, english, type Language, loadLanguage, type MessageKey, type Translator } from '../messages';
import { LANGUAGE_KEY } from '../state/url';

/** The words an app speaks: its language's translator, and the language asked for whose words could not be fetched, if any. */
export interface Words {
  readonly t: Translator;
  /** The language asked for when its catalogue could not be fetched (`t` is then English), else null. */
  readonly missing: Language | null;
}

/**
 * The words of `language`: its catalogue is fetched first where it is not in the script (every
 * language but English is a chunk of its own). If it cannot be fetched the app speaks English, and
 * `missing` names the language, for missingLanguageText.
 */
export async function loadWords(language: Language): Promise<Words> {
  try {
    return { t: await loadLanguage(language), missing: null };
  } catch {
    return { t: english, missing: language };
  }
}

/** The sentence that says the words of `missing` could not be fetched, in `t`'s language. */
export function missingLanguageText(t: Translator, missing: Language): string {
  return t('language.missing', { language: t(`language.name.${missing}` satisfies MessageKey) });
}

/** The browser's languages, most wanted first. */
function browserLanguages(): readonly string[] {
  return navigator.languages.length > 0 ? navigator.languages : [navigator.language];
}

/** The language of `asked` (a `lang` attribute or parameter), or the browser's when nothing is asked. */
export function languageFor(asked: string | null): Language {
  if (asked !== null && asked.trim() !== '') return chooseLanguage([asked]);
  return chooseLanguage(browserLanguages());
}

/** The language a page's address asks for: `?lang=`, else `#lang=`, else the browser's. */
export function pageLanguage(address: Location | URL): Language {
  const hash = new URLSearchParams(address.hash.replace(/^#/, ''));
  return languageFor(new URLSearchParams(address.search).get(LANGUAGE_KEY) ?? hash.get(LANGUAGE_KEY));
}

/** Sets the document's language (`<html lang>`), so that the browser and screen readers read the page in it. */
export function setDocumentLanguage(language: Language): void {
  document.documentElement.lang = language;
}
