/**
 * The texts of a SCORM 1.2 package (scripts/build-scorm.mjs writes them into the zip beside the
 * built modules): the launch page, with one <spline-lab> for one state or one exercise and the
 * bridge (scorm.ts) that reports to the LMS, and imsmanifest.xml, which names the page as the
 * package's one SCO and lists every file.
 */
import type { EditorState } from '../state/state';
import { type DecodeResult, decodeHash, encodeSettings } from '../state/url';
import { escapeMarkup } from '../ui/markup';

/** What one package shows: a state to explore, or an exercise (the element's `exercise` attribute). */
export type ScormContent =
  | { readonly kind: 'state'; readonly title: string; readonly state: EditorState }
  | { readonly kind: 'exercise'; readonly title: string; readonly exercise: string };

/** The launch page's file, the SCO the manifest points to. */
export const LAUNCH_PAGE = 'launch.html';
/** The modules the launch page loads (built by scripts/build-scorm.mjs under these names). */
export const ELEMENT_MODULE = 'spline-lab.js';
export const BRIDGE_MODULE = 'scorm.js';
/** The page's icon (web/public/favicon.svg, which the build copies beside the modules): no browser asks for /favicon.ico. */
export const ICON_FILE = 'favicon.svg';

/** A state link (a Spline Lab URL, or only its hash "#points=…&method=…") read into a state. */
export function readStateLink(link: string): DecodeResult {
  const hashAt = link.indexOf('#');
  return decodeHash(hashAt < 0 ? link : link.slice(hashAt));
}

/** An exercise as the element's `exercise` attribute takes it ("kind,seed,attempts"), read by the link codec. */
export function readExercise(text: string): DecodeResult {
  return decodeHash(`#exercise=${text}`);
}

/** The <spline-lab> tag of `content`: the state's settings as attributes, or the exercise. */
function elementTag(content: ScormContent): string {
  const attributes: readonly (readonly [string, string])[] =
    content.kind === 'state' ? encodeSettings(content.state, ' ') : [['exercise', content.exercise]];
  return `<spline-lab${attributes.map(([name, value]) => `\n      ${name}="${escapeMarkup(value)}"`).join('')}\n    ></spline-lab>`;
}

/** The launch page: the title, the icon, the element, the element's module and the SCORM bridge. */
export function launchPage(content: ScormContent): string {
  const title = escapeMarkup(content.title);
  return `<!doctype html>
<html lang="en">
<head>
  <meta charset="utf-8">
  <meta name="viewport" content="width=device-width, initial-scale=1">
  <title>${title}</title>
  <link rel="icon" type="image/svg+xml" href="${ICON_FILE}">
  <script type="module" src="${ELEMENT_MODULE}"></script>
  <script type="module" src="${BRIDGE_MODULE}"></script>
  <style>body { margin: 1rem; font-family: system-ui, sans-serif; } h1 { font-size: 1.4rem; }</style>
</head>
<body>
  <main>
    <h1>${title}</h1>
    ${elementTag(content)}
  </main>
</body>
</html>
`;
}

/** A manifest identifier (XML NCName) made of `title`: letters, digits, "-", "_", ".". */
function identifierOf(title: string): string {
  const name = title.replace(/[^A-Za-z0-9_.-]+/g, '-').replace(/^[^A-Za-z_]+/, '');
  return `spline-lab-${name === '' ? 'package' : name}`.slice(0, 64);
}

/**
 * imsmanifest.xml of SCORM 1.2 (IMS Content Packaging 1.1.2 with ADL's adlcp extension): one
 * organization with one item, whose resource is the launch page, a SCO, listing `files` (every
 * path in the zip but the manifest). An exercise has a mastery score of 100: only a right answer
 * passes.
 */
export function scormManifest(content: ScormContent, files: readonly string[]): string {
  const title = escapeMarkup(content.title);
  const mastery = content.kind === 'exercise' ? '\n        <adlcp:masteryscore>100</adlcp:masteryscore>' : '';
  const fileList = files.map((file) => `\n      <file href="${escapeMarkup(file)}"/>`).join('');
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${identifierOf(content.title)}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="spline-lab-organization">
    <organization identifier="spline-lab-organization">
      <title>${title}</title>
      <item identifier="spline-lab-item" identifierref="spline-lab-resource">
        <title>${title}</title>${mastery}
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="spline-lab-resource" type="webcontent" adlcp:scormtype="sco" href="${LAUNCH_PAGE}">${fileList}
    </resource>
  </resources>
</manifest>
`;
}
