/**
 * The student's own curves: the library's changes (web/src/state/curve-library.ts) and its storage
 * (web/src/state/storage.ts): a refused write keeps what was stored, a text this version cannot
 * read is never overwritten, and two writers that change different curves keep both changes; two
 * tabs' keepers (app/my-curves.ts) that save one curve at once keep both versions.
 */
import { expect, test } from 'vitest';
import { CurveKeeper } from '../web/src/app/my-curves';
import { english } from '../web/src/messages';
import {
  type CurveLibrary,
  EMPTY_LIBRARY,
  lastCurve,
  MAX_CURVE_NAME_LENGTH,
  newCurveId,
  parseLibrary,
  serializeLibrary,
  withCurveRenamed,
  withCurveSaved,
  withLastCurve,
  withoutCurve,
} from '../web/src/state/curve-library';
import { elementStorageKey, keptElementState, keptHashFor, openElementStorage } from '../web/src/state/element-storage';
import { DEFAULT_STATE, type EditorState, editCurve } from '../web/src/state/state';
import { LIBRARY_KEY, openCurveStorage } from '../web/src/state/storage';
import { encodeHash } from '../web/src/state/url';

/** A Storage over a Map, counting writes. */
function memoryStorage(): Storage & { writes: number } {
  const items = new Map<string, string>();
  return {
    writes: 0,
    get length() {
      return items.size;
    },
    clear: () => items.clear(),
    getItem: (key) => items.get(key) ?? null,
    key: (index) => [...items.keys()][index] ?? null,
    removeItem: (key) => void items.delete(key),
    setItem(key, value) {
      this.writes++;
      items.set(key, value);
    },
  };
}

const TWO: CurveLibrary = withCurveSaved(
  withCurveSaved(EMPTY_LIBRARY, 'a', 'Curve 1', '#points=0,0;1,1', 1000),
  'b',
  'Curve 2',
  '#points=0,0;2,2',
  2000,
);

test('a saved curve goes first and becomes the last worked on; saving again keeps its name', () => {
  expect(TWO.curves.map((curve) => curve.id)).toEqual(['b', 'a']);
  expect(TWO.last).toBe('b');
  const again = withCurveSaved(TWO, 'a', 'ignored', '#points=5,5;6,6', 3000);
  expect(again.curves.map((curve) => [curve.id, curve.name, curve.hash, curve.savedAt])).toEqual([
    ['a', 'Curve 1', '#points=5,5;6,6', 3000],
    ['b', 'Curve 2', '#points=0,0;2,2', 2000],
  ]);
  expect(lastCurve(again)?.id).toBe('a');
});

test('open, rename and delete: the last worked on follows, an empty or unchanged name changes nothing', () => {
  expect(withLastCurve(TWO, 'a').last).toBe('a');
  expect(withLastCurve(TWO, 'missing')).toBe(TWO);
  expect(withCurveRenamed(TWO, 'a', '  Homework 3 ').curves[1]?.name).toBe('Homework 3');
  expect(withCurveRenamed(TWO, 'a', '   ')).toBe(TWO);
  expect(withCurveRenamed(TWO, 'a', 'x'.repeat(200)).curves[1]?.name).toHaveLength(MAX_CURVE_NAME_LENGTH);
  const without = withoutCurve(TWO, 'b');
  expect(without.curves.map((curve) => curve.id)).toEqual(['a']);
  expect(without.last).toBe('a');
  expect(withoutCurve(without, 'a')).toEqual(EMPTY_LIBRARY);
  expect(withoutCurve(TWO, 'missing')).toBe(TWO);
});

test('ids are never reused, even within one millisecond', () => {
  const first = newCurveId(EMPTY_LIBRARY, 5);
  const library = withCurveSaved(EMPTY_LIBRARY, first, 'Curve 1', '#', 5);
  const second = newCurveId(library, 5);
  expect(second).not.toBe(first);
});

test('the stored text reads back; damaged or later versions read as no library', () => {
  expect(parseLibrary(serializeLibrary(TWO))).toEqual(TWO);
  expect(parseLibrary(null)).toEqual(EMPTY_LIBRARY);
  for (const text of ['{', '[]', '{"v":2,"curves":[]}', '{"v":1}']) expect(parseLibrary(text), text).toBeNull();
  // A damaged entry is dropped, the others kept; a last that names no curve is none.
  const partly = parseLibrary('{"v":1,"last":"zz","curves":[{"id":"a","name":"A","savedAt":1,"hash":"#"},{"id":3}]}');
  expect(partly).toEqual({ curves: [{ id: 'a', name: 'A', savedAt: 1, hash: '#' }], last: null });
});

test('a change reads what is stored now: two writers of different curves keep both', () => {
  const shared = memoryStorage();
  const tabA = openCurveStorage(() => shared);
  const tabB = openCurveStorage(() => shared);
  expect(tabA.change((library) => withCurveSaved(library, 'a', 'A', '#1', 1))).toBe('saved');
  expect(tabB.change((library) => withCurveSaved(library, 'b', 'B', '#2', 2))).toBe('saved');
  expect(tabA.read().curves.map((curve) => curve.id)).toEqual(['b', 'a']);
  expect(tabA.change((library) => library)).toBe('unchanged');
  expect(shared.writes).toBe(2);
});

test('a refused write keeps what was stored; a text of a later version is never overwritten', () => {
  const full = memoryStorage();
  full.setItem(LIBRARY_KEY, serializeLibrary(TWO));
  const before = full.getItem(LIBRARY_KEY);
  full.setItem = () => {
    throw new DOMException('quota', 'QuotaExceededError');
  };
  const storage = openCurveStorage(() => full);
  expect(storage.change((library) => withCurveSaved(library, 'c', 'C', '#3', 3))).toBe('refused');
  expect(full.getItem(LIBRARY_KEY)).toBe(before);
  expect(storage.read()).toEqual(TWO);

  const later = memoryStorage();
  later.setItem(LIBRARY_KEY, '{"v":2,"curves":"elsewhere"}');
  expect(openCurveStorage(() => later).change((library) => withCurveSaved(library, 'c', 'C', '#3', 3))).toBe('refused');
  expect(later.getItem(LIBRARY_KEY)).toBe('{"v":2,"curves":"elsewhere"}');
});

test('missing or blocked storage neither throws nor reads anything', () => {
  const blocked = (): Storage => {
    throw new DOMException('The operation is insecure.', 'SecurityError');
  };
  for (const source of [() => null, blocked]) {
    const storage = openCurveStorage(source);
    expect(storage.read()).toEqual(EMPTY_LIBRARY);
    expect(storage.readLegacy()).toBeNull();
    expect(storage.change((library) => withCurveSaved(library, 'a', 'A', '#', 1))).toBe('refused');
  }
  // Node has no localStorage: the default is unavailable storage, not an error.
  expect(openCurveStorage().read()).toEqual(EMPTY_LIBRARY);
});

test("an element's kept state is read back only for the attributes it was kept with", () => {
  const storage = memoryStorage();
  const key = elementStorageKey('/course/natural/', 'lab');
  const kept = openElementStorage(key, () => storage);
  const attributes = JSON.stringify([['points', '0,0 1,2 3,1']]);
  kept.save(keptElementState(attributes, '#points=0,0;1,5;3,1'));
  expect(storage.getItem(key)).not.toBeNull();
  expect(storage.getItem(LIBRARY_KEY)).toBeNull();
  expect(keptHashFor(kept.load(), attributes)).toBe('#points=0,0;1,5;3,1');
  // The author changed the element's attributes since: the new ones win.
  expect(keptHashFor(kept.load(), JSON.stringify([['points', '0,0 1,2 3,2']]))).toBeNull();
  // Each page and each element has its own key.
  expect(elementStorageKey('/course/natural/', '0')).not.toBe(key);
  expect(elementStorageKey('/course/cardinal/', 'lab')).not.toBe(key);
  for (const text of [null, '', 'not json', '42', 'null', '{"attributes": 1, "hash": "#x"}', JSON.stringify({ attributes, hash: 5 })]) {
    expect(keptHashFor(text, attributes), String(text)).toBeNull();
  }
});

test('two tabs that save one curve within the save delay keep both versions: the one saved first as "… (other tab)"', () => {
  const shared = memoryStorage();
  openCurveStorage(() => shared).change((library) => withCurveSaved(library, 'a', 'Curve 1', encodeHash(DEFAULT_STATE), 1000));
  // Two tabs on the same kept curve (app/my-curves.ts's keeper, driven by frames as the page does).
  const tabs = [0, 1].map(
    () =>
      new CurveKeeper(
        openCurveStorage(() => shared),
        english,
        () => undefined,
      ),
  );
  const moved = (state: EditorState, index: number, y: number): EditorState =>
    editCurve(state, { points: state.curve.points.map((point, i) => (i === index ? ([point[0], y] as const) : point)) });
  const [tabA, tabB] = tabs as [CurveKeeper, CurveKeeper];
  const [startA, startB] = [tabA.start('').state, tabB.start('').state];
  expect(startA).toEqual(DEFAULT_STATE);
  tabA.onFrame(startA);
  tabB.onFrame(startB);
  const [editA, editB] = [moved(startA, 0, -2), moved(startB, 1, 3)];
  tabA.onFrame(editA);
  tabB.onFrame(editB);
  // A saves first; B saves before it has taken A's save in: neither edit is lost.
  tabA.flush();
  tabB.flush();
  const { curves } = openCurveStorage(() => shared).read();
  expect(curves.map((curve) => [curve.name, curve.hash])).toEqual([
    ['Curve 1', encodeHash(editB)],
    ['Curve 1 (other tab)', encodeHash(editA)],
  ]);
});
