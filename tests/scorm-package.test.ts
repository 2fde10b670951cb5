/**
 * `npm run build:scorm`'s zip, read back with fflate (an unzip that shares nothing with our
 * writer, scripts/lib/zip.mjs): the manifest validates against the XSDs the zip carries (libxml2's
 * validator, libxml2-wasm), for SCORM 1.2 and 2004 4th edition; its identifier is the package's
 * own; its one SCO is the launch page and its file list is exactly the zip's other files but the
 * schemas; the launch page loads the bridge and carries what it shows: the settings of the link it
 * was built from (read back to that link's state), or the exercise and whether it is per student.
 * Bad command lines get one sentence and exit 1. The bridge against a SCORM runtime:
 * tests/browser/scorm.test.ts.
 */
import { execFile } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { mkdir, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { promisify } from 'node:util';
import { strFromU8, unzipSync } from 'fflate';
import { XmlDocument, XsdValidator } from 'libxml2-wasm';
import { xmlRegisterFsInputProviders } from 'libxml2-wasm/lib/nodejs.mjs';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { zipFiles } from '../scripts/lib/zip.mjs';
import { LAUNCH_DATA_ID, type LaunchData, readLaunchData, SCHEMA_FILES } from '../web/src/app/scorm-package';
import { DEFAULT_STATE } from '../web/src/state/state';
import { decodeHash, decodeSettings } from '../web/src/state/url';
import { REPO_ROOT } from './package-fixture';

const run = promisify(execFile);
const BUILD_SCRIPT = join(REPO_ROOT, 'scripts', 'build-scorm.mjs');
/** Three package builds on 2 shared cores. */
const BUILD_TIMEOUT_MS = 240_000;
/** A refusal loads the package's texts through Vite first (seconds on a busy machine). */
const REFUSAL_TIMEOUT_MS = 60_000;
const STATE_LINK = 'https://example.org/spline-lab/#points=0,0;1,2;3,1;4,3;6,2&method=cardinal&tension=0.25&parametrization=chordal';
/** A title whose letters an identifier made of it would lose. */
const TITLE = 'Übung 3: a, b, c';
/** What each version's manifest uses of its schemas: namespace and XSD. */
const SCHEMAS = {
  '1.2': [
    ['http://www.imsproject.org/xsd/imscp_rootv1p1p2', 'imscp_rootv1p1p2.xsd'],
    ['http://www.adlnet.org/xsd/adlcp_rootv1p2', 'adlcp_rootv1p2.xsd'],
  ],
  '2004': [
    ['http://www.imsglobal.org/xsd/imscp_v1p1', 'imscp_v1p1.xsd'],
    ['http://www.adlnet.org/xsd/adlcp_v1p3', 'adlcp_v1p3.xsd'],
    ['http://www.adlnet.org/xsd/adlseq_v1p3', 'adlseq_v1p3.xsd'],
    ['http://www.adlnet.org/xsd/adlnav_v1p3', 'adlnav_v1p3.xsd'],
    ['http://www.imsglobal.org/xsd/imsss', 'imsss_v1p0.xsd'],
  ],
} as const;

let workDir: string;

beforeAll(async () => {
  workDir = await mkdtemp(join(tmpdir(), 'spline-lab-scorm-test-'));
  xmlRegisterFsInputProviders();
});

afterAll(async () => {
  if (workDir !== undefined) await rm(workDir, { recursive: true, force: true });
});

/** Runs build:scorm's script with `args`; resolves to the zip's files by name. */
async function buildAndUnzip(args: string[], name: string): Promise<Record<string, Uint8Array>> {
  const out = join(workDir, name);
  await run(process.execPath, [BUILD_SCRIPT, ...args, '--out', out], { cwd: REPO_ROOT });
  return unzipSync(new Uint8Array(await readFile(out)));
}

/**
 * What libxml2 says of the manifest of `files` against the schemas the zip carries (the manifest's
 * namespaces of `version`, imported by one driver schema beside them): [] when it is valid.
 */
async function schemaErrors(files: Record<string, Uint8Array>, version: keyof typeof SCHEMAS, name: string): Promise<string[]> {
  const directory = join(workDir, name);
  for (const file of [...SCHEMA_FILES[version], 'imsmanifest.xml']) {
    const data = files[file];
    if (data === undefined) return [`the zip has no ${file}`];
    await mkdir(dirname(join(directory, file)), { recursive: true });
    await writeFile(join(directory, file), data);
  }
  const imports = SCHEMAS[version].map(([namespace, file]) => `<xs:import namespace="${namespace}" schemaLocation="${file}"/>`);
  const driver = join(directory, 'driver.xsd');
  await writeFile(driver, `<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">${imports.join('')}</xs:schema>`);
  const schema = XmlDocument.fromBuffer(await readFile(driver), { url: driver });
  const validator = XsdValidator.fromDoc(schema);
  const manifestPath = join(directory, 'imsmanifest.xml');
  const manifest = XmlDocument.fromBuffer(await readFile(manifestPath), { url: manifestPath });
  try {
    validator.validate(manifest);
    return [];
  } catch (error) {
    return [error instanceof Error ? error.message : String(error)];
  } finally {
    manifest.dispose();
    validator.dispose();
    schema.dispose();
  }
}

/** The <file href> paths of a manifest, its SCO's launch page, and its identifier. */
function manifestParts(manifest: string): {
  files: string[];
  launch: string | undefined;
  scormType: string | undefined;
  identifier: string;
} {
  const resource = /<resource\b[^>]*adlcp:scorm[tT]ype="(\w+)"[^>]*href="([^"]+)"/.exec(manifest);
  return {
    files: [...manifest.matchAll(/<file href="([^"]+)"\/>/g)].map((match) => match[1] ?? ''),
    launch: resource?.[2],
    scormType: resource?.[1],
    identifier: /<manifest identifier="([^"]+)"/.exec(manifest)?.[1] ?? '',
  };
}

/** The launch page's data for its bridge. */
function launchDataOf(files: Record<string, Uint8Array>): LaunchData | null {
  const page = strFromU8(files['launch.html'] ?? new Uint8Array());
  const script = new RegExp(`<script type="application/json" id="${LAUNCH_DATA_ID}">([^<]*)</script>`).exec(page);
  return readLaunchData(script?.[1]);
}

/** An XML NCName made of letters, digits, "-" and "." after a letter (what a manifest's identifiers need). */
const NC_NAME = /^[A-Za-z_][A-Za-z0-9_.-]*$/;

describe('build:scorm', () => {
  const identifiers: string[] = [];

  test(
    "a state (SCORM 1.2): the manifest validates and lists every file; the launch page shows the link's state",
    async () => {
      const files = await buildAndUnzip(['--state', STATE_LINK, '--title', TITLE], 'state.zip');
      expect(await schemaErrors(files, '1.2', 'state')).toEqual([]);
      const manifest = strFromU8(files['imsmanifest.xml'] ?? new Uint8Array());
      expect(manifest).toContain('<schemaversion>1.2</schemaversion>');
      expect(manifest).toContain(`<title>${TITLE}</title>`);
      const { files: listed, launch, scormType, identifier } = manifestParts(manifest);
      identifiers.push(identifier);
      expect({ launch, scormType }).toEqual({ launch: 'launch.html', scormType: 'sco' });
      const schemas: readonly string[] = SCHEMA_FILES['1.2'];
      expect(listed.sort()).toEqual(
        Object.keys(files)
          .filter((name) => name !== 'imsmanifest.xml' && !schemas.includes(name))
          .sort(),
      );
      expect(listed).toEqual(expect.arrayContaining(['launch.html', 'index.html', 'embed.html', 'spline-lab.js', 'scorm.js']));
      expect(listed.some((name) => name.endsWith('.wasm'))).toBe(true);

      const page = strFromU8(files['launch.html'] ?? new Uint8Array());
      expect(page).toContain('<script type="module" src="scorm.js"></script>');
      expect(page).toContain(`<title>${TITLE}</title>`);
      const data = launchDataOf(files);
      expect(data).toMatchObject({ version: '1.2', perStudent: false, exercise: null });
      const shown = decodeSettings(data?.settings ?? [], DEFAULT_STATE);
      const linked = decodeHash(STATE_LINK.slice(STATE_LINK.indexOf('#')));
      expect(shown.ok && linked.ok).toBe(true);
      if (shown.ok && linked.ok) expect(shown.state).toEqual(linked.state);
    },
    BUILD_TIMEOUT_MS,
  );

  test(
    'an exercise for SCORM 2004 4th edition, per student: the manifest validates against its XSDs; the page carries the exercise',
    async () => {
      const files = await buildAndUnzip(
        ['--exercise', 'slope,3,2', '--scorm', '2004', '--per-student', '--title', TITLE],
        'exercise-2004.zip',
      );
      expect(await schemaErrors(files, '2004', 'exercise-2004')).toEqual([]);
      const manifest = strFromU8(files['imsmanifest.xml'] ?? new Uint8Array());
      expect(manifest).toContain('<schemaversion>2004 4th Edition</schemaversion>');
      const { launch, scormType, identifier } = manifestParts(manifest);
      identifiers.push(identifier);
      expect({ launch, scormType }).toEqual({ launch: 'launch.html', scormType: 'sco' });
      expect(launchDataOf(files)).toEqual({
        version: '2004',
        perStudent: true,
        exercise: 'slope,3,2',
        settings: [],
        assignment: null,
        mastery: null,
      });
    },
    BUILD_TIMEOUT_MS,
  );

  test(
    'an exercise for SCORM 1.2: only a full score masters it; every package has its own identifier, whatever its title',
    async () => {
      const files = await buildAndUnzip(['--exercise', 'coefficient,7,3', '--title', TITLE], 'exercise.zip');
      expect(await schemaErrors(files, '1.2', 'exercise')).toEqual([]);
      const manifest = strFromU8(files['imsmanifest.xml'] ?? new Uint8Array());
      expect(manifest).toContain('<adlcp:masteryscore>100</adlcp:masteryscore>');
      expect(launchDataOf(files)).toEqual({
        version: '1.2',
        perStudent: false,
        exercise: 'coefficient,7,3',
        settings: [],
        assignment: null,
        mastery: null,
      });
      identifiers.push(manifestParts(manifest).identifier);
      expect(new Set(identifiers).size).toBe(3);
      for (const identifier of identifiers) expect(identifier).toMatch(NC_NAME);
    },
    BUILD_TIMEOUT_MS,
  );

  test.each([
    [['--state', '#points=0,0;1,x'], 'The --state link could not be read. The setting "points" has "x" where a number belongs.'],
    [[], 'Give one of --state (a link or its hash), --exercise or --assignment.'],
    [
      ['--state', '#points=0,0;1,1', '--exercise', 'coefficient:7'],
      'Give one of --state (a link or its hash), --exercise or --assignment.',
    ],
    [
      ['--assignment', 'coefficient,7,2;slope,x'],
      'The --assignment could not be read. The setting "assignment" (item 2) has the seed "x"; a seed is a whole number from 0 to 4294967295.',
    ],
    [['--assignment', 'coefficient,7,2', '--mastery', '101'], '--mastery is a whole percentage from 0 to 100, not "101".'],
    [['--exercise', 'coefficient,7,2', '--mastery', '80'], '--mastery is for an --assignment package.'],
    [
      ['--exercise', 'coefficient,x,3'],
      'The --exercise could not be read. The setting "exercise" has the seed "x"; a seed is a whole number from 0 to 4294967295.',
    ],
    [['--exercise', 'coefficient,7,3', '--scorm', '2004.4'], '--scorm is 1.2 or 2004, not "2004.4".'],
    [['--state', '#points=0,0;1,1', '--per-student'], '--per-student is for an --exercise or --assignment package.'],
    [['--colour', 'red'], '"--colour" is not an option of build:scorm.'],
    [['--state'], '--state needs a value.'],
  ])(
    '%j is refused with one sentence',
    async (args, sentence) => {
      const failure = await run(process.execPath, [BUILD_SCRIPT, ...args], { cwd: REPO_ROOT }).then(
        () => null,
        (error: { code: number; stderr: string }) => error,
      );
      expect(failure?.code).toBe(1);
      expect(failure?.stderr.split('\n')[0]).toBe(`build:scorm failed: ${sentence}`);
    },
    REFUSAL_TIMEOUT_MS,
  );
});

describe('the zip writer', () => {
  test('fflate reads back text (deflated), random bytes (stored), an empty file and UTF-8 names', () => {
    const text = new TextEncoder().encode('P(ū) = a0 + a1 ū + a2 ū² + a3 ū³\n'.repeat(200));
    const noise = new Uint8Array(randomBytes(4096));
    const zip = zipFiles([
      { name: 'formulas/hermite.txt', data: text },
      { name: 'noise.bin', data: noise },
      { name: 'empty', data: new Uint8Array() },
      { name: 'Kurven/über.txt', data: text.subarray(0, 10) },
    ]);
    expect(zip.length).toBeLessThan(text.length + noise.length); // the text was compressed
    const files = unzipSync(new Uint8Array(zip));
    expect(Object.keys(files)).toEqual(['formulas/hermite.txt', 'noise.bin', 'empty', 'Kurven/über.txt']);
    expect(files['formulas/hermite.txt']).toEqual(text);
    expect(files['noise.bin']).toEqual(noise);
    expect(files.empty).toEqual(new Uint8Array());
    expect(files['Kurven/über.txt']).toEqual(text.subarray(0, 10));
  });

  test('refuses a path that leaves the archive', () => {
    expect(() => zipFiles([{ name: '../escape.txt', data: new Uint8Array(1) }])).toThrow(
      '"../escape.txt" is not a relative path with "/" separators',
    );
  });
});
