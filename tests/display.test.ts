/**
 * The pure helpers behind what issue 9's new users saw: the one rounding rule for displayed
 * numbers (web/src/ui/format.ts), the matrix layouts of the system panel
 * (web/src/ui/system-table.ts) and the placement of canvas labels
 * (web/src/ui/label-boxes.ts).
 */
import { describe, expect, test } from 'vitest';
import { formatComputed, formatNumber, ROUNDING_NOISE, withoutRoundingNoise } from '../web/src/ui/format';
import { boxesOverlap, keepInside, type LabelBox, placeLabel, stackedPlaces } from '../web/src/ui/label-boxes';
import {
  BAND_COLUMNS,
  bandColumnIndex,
  columnsKey,
  DENSE_MATRIX_LIMIT,
  matrixColumns,
  narrowerLayout,
  widestLayout,
} from '../web/src/ui/system-table';

describe('formatNumber', () => {
  test('numbers in [1e-4, 1e6) are written without an exponent, however many digits they have', () => {
    expect(formatNumber(10000)).toBe('10000');
    expect(formatNumber(12345)).toBe('12350');
    expect(formatNumber(999999)).toBe('1000000');
    expect(formatNumber(14000, 3)).toBe('14000');
    expect(formatNumber(1e6)).toBe('1e+6');
    expect(formatNumber(0.00012346)).toBe('0.0001235');
    expect(formatNumber(-45.9236)).toBe('-45.92');
  });
});

describe('rounding noise', () => {
  test('a value within a few ulps of 0, relative to its scale, is 0; anything larger is kept', () => {
    expect(withoutRoundingNoise(5.551e-17, 1.5)).toBe(0);
    expect(withoutRoundingNoise(-4.4e-16, 3)).toBe(0);
    expect(withoutRoundingNoise(1e-9, 1)).toBe(1e-9);
    // Scale 0: nothing is noise (a value computed from nothing, or shown as given).
    expect(withoutRoundingNoise(1e-300, 0)).toBe(1e-300);
    // Small numbers at their own scale are not noise.
    expect(withoutRoundingNoise(3e-14, 4e-14)).toBe(3e-14);
    expect(withoutRoundingNoise(ROUNDING_NOISE * 10, 10)).toBe(0);
  });

  test('formatComputed is formatNumber of the value without its noise', () => {
    expect(formatComputed(5.551e-17, 2)).toBe('0');
    expect(formatComputed(-1.23856, 2)).toBe(formatNumber(-1.23856));
    expect(formatComputed(-1.23856, 2)).toBe('-1.239');
    expect(formatComputed(Number.NaN, 1)).toBe('—');
  });
});

describe('the system’s layouts', () => {
  test('small matrices start whole, large ones windowed; each narrows towards the band', () => {
    expect(widestLayout(DENSE_MATRIX_LIMIT)).toBe('whole');
    expect(widestLayout(DENSE_MATRIX_LIMIT + 1)).toBe('window');
    expect(narrowerLayout('whole')).toBe('window');
    expect(narrowerLayout('window')).toBe('band');
    expect(narrowerLayout('band')).toBe('band');
  });

  test('a window of a small matrix can be asked for explicitly', () => {
    const shown = matrixColumns(8, false, { first: 3, last: 5 }, false).map((column) => (column.kind === 'gap' ? '…' : column.index));
    expect(shown).toEqual(['…', 2, 3, 4, 5, '…']);
  });

  test('band column i−1, i, i+1 of row i: its column of A, wrapped for a cyclic matrix, none outside an open one', () => {
    expect(BAND_COLUMNS.map((column) => (column.kind === 'diagonal' ? column.offset : null))).toEqual([-1, 0, 1]);
    expect(columnsKey(BAND_COLUMNS)).toBe('d-1,d0,d1');
    expect([-1, 0, 1].map((offset) => bandColumnIndex(5, false, 0, offset as -1 | 0 | 1))).toEqual([null, 0, 1]);
    expect([-1, 0, 1].map((offset) => bandColumnIndex(5, false, 4, offset as -1 | 0 | 1))).toEqual([3, 4, null]);
    expect([-1, 0, 1].map((offset) => bandColumnIndex(5, true, 0, offset as -1 | 0 | 1))).toEqual([4, 0, 1]);
    expect([-1, 0, 1].map((offset) => bandColumnIndex(5, true, 4, offset as -1 | 0 | 1))).toEqual([3, 4, 0]);
    expect(bandColumnIndex(200, false, 100, -1)).toBe(99);
  });
});

describe('label boxes', () => {
  const box = (left: number, top: number, width = 40, height = 14): LabelBox => ({ left, top, width, height });

  test('boxes that share interior points overlap; boxes that touch do not', () => {
    expect(boxesOverlap(box(0, 0), box(39, 13))).toBe(true);
    expect(boxesOverlap(box(0, 0), box(40, 0))).toBe(false);
    expect(boxesOverlap(box(0, 0), box(0, 14))).toBe(false);
  });

  test('a box is moved the least distance into the canvas; one larger than the canvas keeps its start at 0', () => {
    expect(keepInside(box(-5, 3), 100, 50)).toEqual(box(0, 3));
    expect(keepInside(box(80, 45), 100, 50)).toEqual(box(60, 36));
    expect(keepInside(box(10, 10, 300), 100, 50)).toEqual(box(0, 10, 300));
    const inside = box(10, 10);
    expect(keepInside(inside, 100, 50)).toBe(inside);
  });

  test('stacked places: the wanted one, then a step down, up, two down, two up', () => {
    expect(stackedPlaces(box(0, 50), 14, 2).map((place) => place.top)).toEqual([50, 64, 36, 78, 22]);
  });

  test('a label takes the first free place inside the canvas, or none', () => {
    const taken: LabelBox[] = [];
    // u0's label at the left end, then u39's label wanted over it: it is left out.
    expect(placeLabel([box(0, 20, 60)], taken, 100, 40)).toEqual(box(0, 20, 60));
    expect(placeLabel([box(30, 20, 60)], taken, 100, 40)).toBeNull();
    // Four labels wanted at one point all find a place, each off the others.
    const arrows: LabelBox[] = [];
    for (let k = 0; k < 4; k++) expect(placeLabel(stackedPlaces(box(50, 100), 14, 4), arrows, 400, 300)).not.toBeNull();
    for (const [k, a] of arrows.entries()) for (const b of arrows.slice(k + 1)) expect(boxesOverlap(a, b)).toBe(false);
  });
});
