/** The saved state (web/src/state/storage.ts): debounced saves, and no failure without storage. */
import { afterEach, beforeEach, expect, test, vi } from 'vitest';
import { elementStorageKey, keptElementState, keptHashFor, openStateStorage, SAVE_DELAY_MS, STORAGE_KEY } from '../web/src/state/storage';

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

beforeEach(() => {
  vi.useFakeTimers();
});
afterEach(() => {
  vi.useRealTimers();
});

test('a burst of saves writes once, the last, after the delay', () => {
  const storage = memoryStorage();
  const saved = openStateStorage(() => storage);
  expect(saved.load()).toBeNull();
  for (let i = 0; i < 30; i++) {
    saved.save(`#v=1&tension=${i / 100}`);
    vi.advanceTimersByTime(SAVE_DELAY_MS / 4);
  }
  expect(storage.writes).toBe(0);
  vi.advanceTimersByTime(SAVE_DELAY_MS);
  expect(storage.writes).toBe(1);
  expect(storage.getItem(STORAGE_KEY)).toBe('#v=1&tension=0.29');
  expect(saved.load()).toBe('#v=1&tension=0.29');
});

test('flush writes a waiting save at once; dispose drops it', () => {
  const storage = memoryStorage();
  const saved = openStateStorage(() => storage);
  saved.save('a');
  saved.flush();
  expect(storage.getItem(STORAGE_KEY)).toBe('a');
  saved.save('b');
  saved.dispose();
  vi.advanceTimersByTime(10 * SAVE_DELAY_MS);
  expect(storage.getItem(STORAGE_KEY)).toBe('a');
});

test('missing, blocked or full storage neither throws nor loads anything', () => {
  const blocked = (): Storage => {
    throw new DOMException('The operation is insecure.', 'SecurityError');
  };
  const full = memoryStorage();
  full.setItem = () => {
    throw new DOMException('quota', 'QuotaExceededError');
  };
  full.getItem = () => {
    throw new DOMException('The operation is insecure.', 'SecurityError');
  };
  for (const storage of [() => null, blocked, () => full]) {
    const saved = openStateStorage(storage);
    expect(saved.load()).toBeNull();
    saved.save('#v=1');
    expect(() => vi.advanceTimersByTime(SAVE_DELAY_MS)).not.toThrow();
    expect(() => saved.flush()).not.toThrow();
  }
  // Node has no localStorage: the default is unavailable storage, not an error.
  const page = openStateStorage();
  expect(page.load()).toBeNull();
  page.save('#v=1');
  page.flush();
});

test("an element's kept state is read back only for the attributes it was kept with", () => {
  const storage = memoryStorage();
  const key = elementStorageKey('/course/natural/', 'lab');
  const kept = openStateStorage(() => storage, key);
  const attributes = JSON.stringify([['points', '0,0 1,2 3,1']]);
  kept.save(keptElementState(attributes, '#points=0,0;1,5;3,1'));
  kept.flush();
  expect(storage.getItem(key)).not.toBeNull();
  expect(storage.getItem(STORAGE_KEY)).toBeNull();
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
