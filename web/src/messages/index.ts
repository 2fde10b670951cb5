/**
 * The message catalogue: every word the user reads, one file per language (en.ts, fr.ts), and
 * the translator that fills a message's placeholders. This is the lowest layer: core, state, ui,
 * the views and the app all take their words from here; it imports nothing of web/src but its
 * languages.
 *
 * A message is a template with named placeholders, `{name}`, and `{^name}` for a value that
 * begins a sentence (its first letter in capitals, unless it is a coordinate's name such as
 * "x of P3", which keeps its case). A value is a string (shown as is, except that a string that
 * is a number, such as ui/format.ts writes, is written for the language: 1.5 in English, 1,5 in
 * French), a number (written for the language) or another message (translated first).
 *
 * Numbers are written for the language only where they are prose: a formula (KaTeX), an export
 * (CSV, JSON, TeX, SVG) or a link keeps the point, because it never goes through a translator.
 */
import { type Catalogue, en } from './en';

/** The name of every message; en.ts is the reference every other language matches. */
export type MessageKey = keyof typeof en;

export type { Catalogue };

/**
 * The languages of the catalogue, by their BCP 47 primary subtag, each with how its file is
 * loaded. English is part of every script (it is the reference, and the English of errors'
 * `.message`); every other language is a chunk of its own, fetched only by a page that speaks it
 * (loadLanguage), so that a first visit carries one language.
 */
const CATALOGUE_LOADERS = {
  en: () => Promise.resolve(en),
  fr: () => import('./fr').then((module) => module.fr),
} as const satisfies Record<string, () => Promise<Catalogue>>;

export type Language = keyof typeof CATALOGUE_LOADERS;

/** The languages there are, in the order the README lists them. */
export const LANGUAGES = Object.keys(CATALOGUE_LOADERS) as readonly Language[];

/** The catalogues loaded so far (English from the start). */
const loaded: Partial<Record<Language, Catalogue>> = { en };
/** The loads under way or done, so that a language is fetched once (a failed one may be tried again). */
const loading: Partial<Record<Language, Promise<Catalogue>>> = {};

/** The catalogue of `language`, fetched once; rejects when its file cannot be fetched. */
export function loadCatalogue(language: Language): Promise<Catalogue> {
  const done = loaded[language];
  if (done !== undefined) return Promise.resolve(done);
  const pending =
    loading[language] ??
    CATALOGUE_LOADERS[language]().then(
      (catalogue) => {
        loaded[language] = catalogue;
        return catalogue;
      },
      (cause: unknown) => {
        delete loading[language];
        throw cause;
      },
    );
  loading[language] = pending;
  return pending;
}

/** The translator of `language`, its catalogue fetched first if it has not been (see translatorFor). */
export async function loadLanguage(language: Language): Promise<Translator> {
  await loadCatalogue(language);
  return translatorFor(language);
}

/** Whether the catalogue of `language` is loaded (translatorFor may be called for it). */
export function isLanguageLoaded(language: Language): boolean {
  return loaded[language] !== undefined;
}

/** The loaded catalogue of `language`; throws a programming error when it is not loaded. */
function loadedCatalogue(language: Language): Catalogue {
  const catalogue = loaded[language];
  if (catalogue === undefined) throw new Error(`The catalogue "${language}" is not loaded: await loadLanguage("${language}") first`);
  return catalogue;
}

/** The language when none asked for is in the catalogue. */
export const DEFAULT_LANGUAGE: Language = 'en';

/** A placeholder's value: text, a number (written for the language, as is a string that is one), or a message translated first. */
export type MessageValue = string | number | Message;

export type MessageParams = Readonly<Record<string, MessageValue>>;

/** A message to translate later: its key and the values of its placeholders. */
export interface Message {
  readonly key: MessageKey;
  readonly params?: MessageParams;
}

/** The message `key` with `params`, to be translated by whoever shows it. */
export function message(key: MessageKey, params?: MessageParams): Message {
  return params === undefined ? { key } : { key, params };
}

/** Turns messages into the words of one language. */
export interface Translator {
  /** The message `key` with its placeholders filled from `params`. */
  (key: MessageKey, params?: MessageParams): string;
  readonly language: Language;
  /** A message built elsewhere (an error's, a decoder's), translated. */
  say(message: Message): string;
  /**
   * A number already written with a point ("1.5", "-2.5e-7", from ui/format.ts) as prose of the
   * language: "1,5" in French. Only for running text and labels, never for formulas or exports.
   */
  number(written: string | number): string;
}

/** A placeholder: `{name}`, or `{^name}` for a value that begins a sentence. */
const PLACEHOLDER = /\{(\^?)([A-Za-z][A-Za-z0-9]*)\}/g;

/** The placeholder names of a template, sorted (a capital mark `^` is not part of the name). */
export function placeholdersOf(template: string): string[] {
  return [...new Set([...template.matchAll(PLACEHOLDER)].map((match) => match[2] ?? ''))].sort();
}

/**
 * `written` (a number in JavaScript's or ui/format.ts's form, with a point) as `language` writes
 * it in prose: the decimal point becomes the language's separator ("-1.25e-3" → "-1,25e-3" in
 * French). Anything that is not a number is returned unchanged.
 */
export function proseNumber(written: string | number, language: Language): string {
  const text = String(written);
  if (!/^[+\-−]?\d*\.?\d+(?:[eE][+-]?\d+)?$/.test(text)) return text;
  return text.replace('.', loadedCatalogue(language)['number.decimalSeparator']);
}

/**
 * `text` with its first letter in capitals, except where it begins with a coordinate's name
 * ("x of P3", "y′ de P2"), which keeps its case.
 */
export function capitalize(text: string): string {
  return /^[xy]′? /.test(text) ? text : text.charAt(0).toUpperCase() + text.slice(1);
}

/**
 * The translator of `language`, whose catalogue must be loaded (English always is; any other
 * language once loadLanguage or loadCatalogue has resolved): a programming error otherwise.
 */
export function translatorFor(language: Language): Translator {
  const catalogue = loadedCatalogue(language);
  const valueText = (value: MessageValue): string => (typeof value === 'object' ? say(value) : proseNumber(value, language));
  const fill = (template: string, params: MessageParams | undefined): string =>
    template.replace(PLACEHOLDER, (placeholder, capital: string, name: string) => {
      const value = params?.[name];
      if (value === undefined) return placeholder;
      const text = valueText(value);
      return capital === '' ? text : capitalize(text);
    });
  // A key no catalogue has can only come from a cast (`error.${code}`): say it in English, or name it, rather than fail.
  const translate = (key: MessageKey, params?: MessageParams): string => fill(catalogue[key] ?? en[key] ?? key, params);
  const say = (message: Message): string => translate(message.key, message.params);
  return Object.assign(translate, {
    language,
    say,
    number: (written: string | number) => proseNumber(written, language),
  });
}

/** The English translator: the CLI's words, and the `.message` of errors. */
export const english: Translator = translatorFor('en');

/**
 * The first of `wanted` (language tags such as "fr-CA", "fr", "de"; the element's `lang`, a
 * `?lang=`, navigator.languages) whose primary subtag has a catalogue, else English.
 */
export function chooseLanguage(wanted: readonly (string | null | undefined)[]): Language {
  for (const tag of wanted) {
    const primary = tag?.trim().toLowerCase().split(/[-_]/)[0];
    if (primary !== undefined && Object.hasOwn(CATALOGUE_LOADERS, primary)) return primary as Language;
  }
  return DEFAULT_LANGUAGE;
}
