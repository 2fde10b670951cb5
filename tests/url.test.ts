/**
 * The URL-hash codec (web/src/state/url.ts): exact round trips of random states, and rejection
 * with a message of every malformed, hostile, oversized, truncated or future hash.
 */
import { describe, expect, test } from 'vitest';
import { seededRandom } from '../web/src/cli/random-walk';
import { KNOT_KINDS } from '../web/src/core/bspline';
import { EXERCISE_KINDS, MAX_SEED } from '../web/src/core/exercise';
import { MAX_MAGNITUDE } from '../web/src/core/limits';
import { END_CONDITIONS, FAMILIES } from '../web/src/core/methods';
import { BSPLINE_ENDS } from '../web/src/state/bspline-settings';
import { MAX_ATTEMPTS } from '../web/src/state/exercise-setting';
import {
  ALL_PANELS,
  BSPLINE_COMPARE,
  DEFAULT_STATE,
  type EditorState,
  MAX_POINTS,
  type PanelName,
  PIPELINE_STEPS,
} from '../web/src/state/state';
import {
  type DecodeResult,
  decodeHash,
  decodeSettings,
  encodeHash,
  encodeSettings,
  MAX_HASH_LENGTH,
  PARAMETRIZATIONS,
  SETTING_NAMES,
  SETTING_OF_FIELD,
} from '../web/src/state/url';
import { stateWith } from './state-fixture';

/** Numbers that stress a decimal round trip: awkward fractions, tiny and huge magnitudes, -0. */
const AWKWARD_NUMBERS = [0.1 + 0.2, 1 / 3, -2 / 3, 5e-324, -1e-300, MAX_MAGNITUDE, -MAX_MAGNITUDE, -0, 123456789.12345679, 1e-7];

function randomState(random: () => number): EditorState {
  const pick = <T>(values: readonly T[]): T => values[Math.floor(random() * values.length)] as T;
  const coordinate = (): number => (random() < 0.2 ? pick(AWKWARD_NUMBERS) : (random() - 0.5) * 10 ** Math.floor(random() * 8));
  const unit = (): number => (random() < 0.2 ? pick([0, 1, 0.5, 1 / 3]) : random());
  const pointCount = Math.floor(random() * 40);
  const closed = random() < 0.5;
  const parametrization = pick(PARAMETRIZATIONS);
  const knotCount = closed ? pointCount + 1 : pointCount;
  const intervalCount = closed ? pointCount : Math.max(pointCount - 1, 0);
  let knot = (random() - 0.5) * 100;
  const knots = Array.from({ length: knotCount }, (_, i) => {
    if (parametrization !== 'custom') return i;
    knot += random() * 3;
    return knot;
  });
  const panels = ALL_PANELS.filter(() => random() < 0.5);
  const ubar = random() < 0.5 ? { ubar: unit() } : {};
  const shapeCount = random() < 0.5 ? Math.floor(random() * pointCount) : 0;
  return stateWith({
    points: Array.from({ length: pointCount }, () => [coordinate(), coordinate()] as const),
    closed,
    family: pick(FAMILIES),
    tension: unit(),
    continuity: 2 * unit() - 1,
    bias: 2 * unit() - 1,
    // Null, or no entry at the end: the knots without their own shape.
    knotShapes: Array.from({ length: shapeCount }, (_, i) =>
      i < shapeCount - 1 && random() < 0.5 ? null : { tension: unit(), continuity: 2 * unit() - 1, bias: 2 * unit() - 1 },
    ),
    mode: random() < 0.5 ? 'curve' : 'function',
    end: pick(END_CONDITIONS),
    endSlopes: [
      [coordinate(), coordinate()],
      [coordinate(), coordinate()],
    ],
    parametrization,
    alpha: unit(),
    knots,
    selectedPoint: pointCount > 0 && random() < 0.5 ? Math.floor(random() * pointCount) : null,
    selectedInterval: intervalCount > 0 && random() < 0.5 ? Math.floor(random() * intervalCount) : null,
    panels: random() < 0.5 ? panels : [...panels].reverse(),
    step: { stage: 1 + Math.floor(random() * PIPELINE_STEPS), index: Math.floor(random() * 50), ...ubar },
    overlays: {
      comb: random() < 0.5,
      locality: random() < 0.5,
      slopeInspector: random() < 0.5,
      arcLength: random() < 0.5,
      compare: pick([
        null,
        BSPLINE_COMPARE,
        { family: pick(FAMILIES), end: pick(END_CONDITIONS), parametrization: pick(PARAMETRIZATIONS) },
      ]),
    },
    exercise:
      random() < 0.5
        ? {
            kind: pick(EXERCISE_KINDS),
            seed: pick([0, MAX_SEED, Math.floor(random() * MAX_SEED)]),
            attemptsAllowed: 1 + Math.floor(random() * MAX_ATTEMPTS),
            progress: null,
          }
        : null,
    present: random() < 0.5,
    formsUbar: random() < 0.5 ? unit() : DEFAULT_STATE.view.formsUbar,
    bspline: {
      degree: 1 + Math.floor(random() * 5),
      kind: pick(KNOT_KINDS),
      knots: Array.from({ length: Math.floor(random() * 12) }, (_, i) => i + pick([0, 0.5, 1 / 3])),
      weights: Array.from({ length: Math.floor(random() * pointCount) }, () => pick([1, 0.5, Math.SQRT1_2, 2 + unit()])),
      interpolate: pick([null, ...BSPLINE_ENDS]),
    },
    bsplineAt: random() < 0.5 ? unit() : DEFAULT_STATE.view.bsplineAt,
  });
}

function decodedState(result: DecodeResult): EditorState {
  if (!result.ok) throw new Error(`expected a state, got the message: ${result.message}`);
  return result.state;
}

function rejection(result: DecodeResult): string {
  if (result.ok) throw new Error('expected the hash to be rejected, but it decoded');
  expect(result.message.length).toBeGreaterThan(10);
  return result.message;
}

/** A hand-made hash without a check, from settings. */
function hashOf(settings: Record<string, string>): string {
  return `#v=1&${Object.entries(settings)
    .map(([name, value]) => `${name}=${value}`)
    .join('&')}`;
}

describe('round trips', () => {
  test('the default state', () => {
    expect(decodedState(decodeHash(encodeHash(DEFAULT_STATE)))).toEqual(DEFAULT_STATE);
  });

  test('500 random states come back exactly, -0 and 5e-324 included', () => {
    const random = seededRandom(20261214);
    for (let i = 0; i < 500; i++) {
      const state = randomState(random);
      const back = decodedState(decodeHash(encodeHash(state)));
      expect(back).toEqual(state);
      for (const [j, [x, y]] of state.curve.points.entries()) {
        expect(Object.is(back.curve.points[j]?.[0], x) && Object.is(back.curve.points[j]?.[1], y)).toBe(true);
      }
    }
  });

  test('the hash needs no %-escaping, so it survives being pasted as it is', () => {
    const random = seededRandom(7);
    for (let i = 0; i < 50; i++) {
      const hash = encodeHash(randomState(random));
      expect(hash).toMatch(/^#[A-Za-z0-9.,;=&+-]*$/);
    }
  });

  test('every field of the state is written when it is set', () => {
    const state: EditorState = stateWith({
      parametrization: 'custom',
      selectedPoint: 1,
      selectedInterval: 2,
      overlays: { ...DEFAULT_STATE.view.overlays, compare: { family: 'cardinal', end: 'natural', parametrization: 'chordal' } },
      exercise: { kind: 'slope', seed: 3, attemptsAllowed: 2, progress: null },
      present: true,
      mode: 'function',
      continuity: 0.5,
      bias: -0.25,
      knotShapes: [null, { tension: 0, continuity: -1, bias: 1 }],
      formsUbar: 0.25,
      bspline: { degree: 2, kind: 'custom', knots: [0, 0, 0, 1, 1, 1], weights: [1, 0.5, 1], interpolate: 'not-a-knot' },
      bsplineAt: 0.25,
    });
    const written = new Set(encodeSettings(state).map(([name]) => name));
    const fields = [...Object.keys(state.curve), ...Object.keys(state.view), 'exercise'] as (keyof typeof SETTING_OF_FIELD)[];
    for (const field of fields) expect(written).toContain(SETTING_OF_FIELD[field]);
  });

  test('a state of MAX_POINTS points with custom knots, at the longest numbers, fits in a link', () => {
    const longest = -1.2345678901234567e-100;
    const state: EditorState = stateWith({
      closed: true,
      points: Array.from({ length: MAX_POINTS }, () => [longest, longest] as const),
      parametrization: 'custom',
      knots: Array.from({ length: MAX_POINTS + 1 }, () => longest),
      selectedPoint: null,
      selectedInterval: null,
    });
    const hash = encodeHash(state);
    expect(hash.length).toBeLessThanOrEqual(MAX_HASH_LENGTH);
    expect(decodedState(decodeHash(hash))).toEqual(state);
  });
});

describe('hand-written settings', () => {
  test("the B-spline panel's settings: degree and kind, knots, weights and de Boor's u; a bad one named", () => {
    const state = decodedState(
      decodeHash(hashOf({ bspline: '2,custom', 'bspline-knots': '0,0,0,1,2,2,2', 'bspline-weights': '1,0.5,2', 'bspline-at': '0.25' })),
    );
    expect(state.curve.bspline).toEqual({
      degree: 2,
      kind: 'custom',
      knots: [0, 0, 0, 1, 2, 2, 2],
      weights: [1, 0.5, 2],
      interpolate: null,
    });
    expect(state.view.bsplineAt).toBe(0.25);
    expect(decodedState(decodeHash(hashOf({ bspline: '4' }))).curve.bspline.kind).toBe('clamped');
    expect(rejection(decodeHash(hashOf({ 'bspline-weights': '1,0,1' })))).toBe(
      'The setting "bspline-weights" needs weights greater than 0 (one is "0").',
    );
    expect(rejection(decodeHash(hashOf({ bspline: '6,clamped' })))).toContain('"bspline" must be one of 1, 2, 3, 4, 5');
    rejection(decodeHash(hashOf({ bspline: '3,closed' })));
    rejection(decodeHash(hashOf({ 'bspline-at': '2' })));
  });

  test('interpolate mode: an end condition, or "off" (the default, which a link leaves out)', () => {
    for (const end of BSPLINE_ENDS) {
      const state = decodedState(decodeHash(hashOf({ 'bspline-interpolate': end })));
      expect(state.curve.bspline.interpolate).toBe(end);
      expect(encodeSettings(state)).toContainEqual(['bspline-interpolate', end]);
    }
    const off = decodedState(decodeHash(hashOf({ 'bspline-interpolate': 'off' })));
    expect(off.curve.bspline).toBe(DEFAULT_STATE.curve.bspline);
    expect(encodeSettings(off).map(([name]) => name)).not.toContain('bspline-interpolate');
    // An element's attribute takes the same words.
    expect(decodedState(decodeSettings([['bspline-interpolate', 'not-a-knot']], DEFAULT_STATE)).curve.bspline.interpolate).toBe(
      'not-a-knot',
    );
    expect(rejection(decodeHash(hashOf({ 'bspline-interpolate': 'periodic' })))).toContain(
      '"bspline-interpolate" must be one of off, natural, clamped, not-a-knot',
    );
  });

  test('a hash without a version or check is version 1, over the defaults', () => {
    const state = decodedState(decodeHash('#points=0,0;1,2;3,1&method=cardinal&tension=0.5'));
    expect(state).toEqual(
      stateWith({
        points: [
          [0, 0],
          [1, 2],
          [3, 1],
        ],
        family: 'cardinal',
        tension: 0.5,
        knots: [0, 1, 2],
      }),
    );
  });

  test('points may be separated by spaces, as in an attribute, also %-escaped', () => {
    expect(decodedState(decodeHash('#points=0,0%201,2%20%203,1')).curve.points).toEqual([
      [0, 0],
      [1, 2],
      [3, 1],
    ]);
    const attributes = decodeSettings(
      [
        ['points', ' 0,0  1,2\n3,1 '],
        ['closed', ''],
      ],
      DEFAULT_STATE,
    );
    expect(decodedState(attributes).curve).toMatchObject({
      points: [
        [0, 0],
        [1, 2],
        [3, 1],
      ],
      closed: true,
      knots: [0, 1, 2, 3],
    });
  });

  test('the attribute form of the settings decodes to the same state', () => {
    const random = seededRandom(99);
    for (let i = 0; i < 50; i++) {
      const state = randomState(random);
      expect(decodedState(decodeSettings(encodeSettings(state, ' '), DEFAULT_STATE))).toEqual(state);
    }
  });

  test('settings applied to a base keep the rest, follow the point count and clear stale selections', () => {
    const base: EditorState = stateWith({ selectedPoint: 4, selectedInterval: 3, tension: 0.25 });
    const state = decodedState(decodeSettings([['points', '0,0 1,1 2,0']], base));
    expect(state).toMatchObject({ curve: { tension: 0.25, knots: [0, 1, 2] }, view: { selectedPoint: null, selectedInterval: null } });
  });

  test('custom knots must match the point count', () => {
    expect(rejection(decodeHash(hashOf({ points: '0,0;1,1;2,0', parametrization: 'custom' })))).toContain('needs 3 values');
    expect(rejection(decodeHash(hashOf({ points: '0,0;1,1', knots: '0,1,2' })))).toContain('knots');
    expect(
      decodedState(decodeHash(hashOf({ points: '0,0;1,1', closed: 'true', parametrization: 'custom', knots: '0,1,3' }))).curve.knots,
    ).toEqual([0, 1, 3]);
  });
});

describe('rejected hashes', () => {
  const payloads = [
    '<script>alert(1)</script>',
    '"><img src=x onerror=alert(1)>',
    'javascript:alert(document.cookie)',
    '</textarea><svg onload=alert(1)>',
    '${alert(1)}',
    '{{constructor.constructor("alert(1)")()}}',
  ];

  test.each(payloads)('script injection %s in every setting, as name and as value', (payload) => {
    const escaped = encodeURIComponent(payload);
    for (const name of SETTING_NAMES) {
      rejection(decodeHash(hashOf({ [name]: escaped })));
      rejection(decodeHash(hashOf({ [name]: payload })));
    }
    rejection(decodeHash(`#${escaped}=1`));
    rejection(decodeHash(`#v=${escaped}`));
  });

  test('the message quotes at most a short piece of a bad value', () => {
    const message = rejection(decodeHash(hashOf({ method: `<script>${'x'.repeat(1000)}</script>` })));
    expect(message.length).toBeLessThan(200);
  });

  test('NaN, infinities, huge numbers and non-decimal forms are refused as coordinates, knots, tensions and slopes', () => {
    for (const text of [
      'NaN',
      'Infinity',
      '-Infinity',
      '1e400',
      '-1e309',
      '1e10',
      '9'.repeat(400),
      '0x10',
      '1_000',
      '',
      ' ',
      '1,5',
      '--1',
      '1e',
      '.',
    ]) {
      rejection(decodeHash(hashOf({ points: `0,0;1,${text};2,0` })));
      rejection(decodeHash(hashOf({ points: '0,0;1,1;2,0', parametrization: 'custom', knots: `0,1,${text}` })));
      rejection(decodeHash(hashOf({ tension: text })));
      rejection(decodeHash(hashOf({ 'end-slopes': `1,${text};1,1` })));
    }
  });

  test('tension and alpha outside [0, 1], stages outside 1..4 and selections beyond the points', () => {
    rejection(decodeHash(hashOf({ tension: '1.5' })));
    rejection(decodeHash(hashOf({ alpha: '-0.1' })));
    rejection(decodeHash(hashOf({ step: '0' })));
    rejection(decodeHash(hashOf({ step: `${PIPELINE_STEPS + 1},0` })));
    rejection(decodeHash(hashOf({ step: '2,-1' })));
    rejection(decodeHash(hashOf({ step: '2,1,1.5' })));
    rejection(decodeHash(hashOf({ 'selected-point': '5' })));
    rejection(decodeHash(hashOf({ 'selected-interval': '4' })));
    rejection(decodeHash(hashOf({ 'selected-point': '1.5' })));
    expect(decodedState(decodeHash(hashOf({ closed: 'true', 'selected-interval': '4' }))).view.selectedInterval).toBe(4);
  });

  test('unknown names and enum values, repeats, and broken escapes', () => {
    rejection(decodeHash(hashOf({ method: 'bezier' })));
    rejection(decodeHash(hashOf({ end: 'periodic' })));
    rejection(decodeHash(hashOf({ parametrization: 'Uniform' })));
    rejection(decodeHash(hashOf({ panels: 'points,points' })));
    rejection(decodeHash(hashOf({ panels: 'points,secrets' })));
    rejection(decodeHash(hashOf({ overlays: 'comb,fire' })));
    rejection(decodeHash(hashOf({ compare: 'natural,natural' })));
    rejection(decodeHash(hashOf({ closed: 'maybe' })));
    rejection(decodeHash(hashOf({ colour: 'red' })));
    rejection(decodeHash('#v=1&tension=0.5&tension=0.6'));
    rejection(decodeHash('#v=1&points=0,0%2'));
    rejection(decodeHash('#v=1&points=0,0;1'));
    rejection(decodeHash('#v=1&end-slopes=1,1'));
  });

  test('more points than the editor takes', () => {
    const pointsOf = (count: number): string => Array.from({ length: count }, (_, i) => `${i},0`).join(';');
    expect(decodedState(decodeHash(hashOf({ points: pointsOf(MAX_POINTS) }))).curve.points).toHaveLength(MAX_POINTS);
    expect(rejection(decodeHash(hashOf({ points: pointsOf(MAX_POINTS + 1) })))).toContain(String(MAX_POINTS));
  });

  test('hashes of hundreds of kilobytes', () => {
    rejection(decodeHash(`#${'a'.repeat(300_000)}`));
    rejection(decodeHash(`#v=1&points=${'1'.repeat(300_000)}`));
    rejection(decodeHash(`#v=1&${'&'.repeat(300_000)}tension=x`));
    expect(rejection(decodeHash(`#v=1&points=${'1,1;'.repeat(MAX_HASH_LENGTH / 4)}`))).toContain('too long');
    expect(rejection(decodeSettings([['points', ' '.repeat(MAX_HASH_LENGTH + 1)]], DEFAULT_STATE))).toContain('too long');
  });

  test('every truncation of a link is rejected (or is the empty link, the defaults)', () => {
    const random = seededRandom(3);
    const state = {
      ...randomState(random),
      points: [
        [0.5, -1],
        [2, 3],
        [4, 1],
        [5.25, 0],
      ] as const,
      parametrization: 'custom' as const,
      closed: false,
      knots: [0, 1.5, 2, 3],
    };
    const hash = encodeHash(state);
    for (let length = 1; length < hash.length; length++) {
      const prefix = hash.slice(0, length);
      const result = decodeHash(prefix);
      if (result.ok) {
        expect(['#', '#v=1', '#v=1&']).toContain(prefix);
        expect(result.state).toEqual(DEFAULT_STATE);
      }
    }
  });

  test('a link changed after it was made fails its check; without the check it is read', () => {
    const hash = encodeHash(DEFAULT_STATE).replace('tension=0', 'tension=1');
    expect(rejection(decodeHash(hash))).toContain('check');
    expect(decodedState(decodeHash(hash.replace(/check=[0-9a-f]+&/, ''))).curve.tension).toBe(1);
  });

  test('a newer or unknown format version', () => {
    expect(rejection(decodeHash('#v=2&points=0,0;1,1'))).toContain('made by a newer Spline Lab');
    expect(rejection(decodeHash('#v=999999999'))).toContain('made by a newer Spline Lab');
    for (const version of ['0', 'abc', '1.5', '-1', '', '1e3', '9999999999']) {
      expect(rejection(decodeHash(`#v=${version}&points=0,0;1,1`))).not.toContain('newer');
    }
  });

  test('random garbage never throws', () => {
    const random = seededRandom(11);
    const alphabet = 'v=1&;,.-e%#<>"\'0123456789abcdefghijklmnopqrstuvwxyz points method tension check';
    for (let i = 0; i < 2000; i++) {
      const length = Math.floor(random() * 80);
      const text = Array.from({ length }, () => alphabet[Math.floor(random() * alphabet.length)]).join('');
      const result = decodeHash(text);
      expect(typeof result.ok).toBe('boolean');
    }
  });
});

test('the panel list keeps its order', () => {
  const panels: PanelName[] = ['matrix', 'points'];
  expect(decodedState(decodeHash(encodeHash(stateWith({ panels })))).view.panels).toEqual(panels);
  expect(decodedState(decodeHash(hashOf({ panels: '' }))).view.panels).toEqual([]);
});
