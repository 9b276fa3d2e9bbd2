/**
 * parseQuaternion: what a student types in a quaternion field.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseQuaternion } from '../../src/math/index';

const value = (text: string) => {
  const r = parseQuaternion(text);
  if (!r.ok) throw new Error(`expected "${text}" to parse, got: ${r.error}`);
  return [r.value.w, r.value.x, r.value.y, r.value.z];
};
const error = (text: string) => {
  const r = parseQuaternion(text);
  if (r.ok) throw new Error(`expected "${text}" to be rejected`);
  return r.error;
};

describe('parseQuaternion', () => {
  it.each([
    ['1 + 2i - 3j + 4k', [1, 2, -3, 4]],
    ['2i', [0, 2, 0, 0]],
    ['-k', [0, 0, 0, -1]],
    ['[1, 2, 3, 4]', [1, 2, 3, 4]],
    ['1 2 3 4', [1, 2, 3, 4]],
    ['1,2,3,4', [1, 2, 3, 4]],
    ['[1 0 1 0]', [1, 0, 1, 0]],
    ['(0.5, -0.5, 0.5, -0.5)', [0.5, -0.5, 0.5, -0.5]],
    ['  0.5-0.25j+1e-3k ', [0.5, 0, -0.25, 0.001]],
    ['k - 2 + j', [-2, 0, 1, 1]],
    ['3', [3, 0, 0, 0]],
    ['2*i + .5 J', [0, 2, 0.5, 0]],
    ['\u22121 \u2212 i', [-1, -1, 0, 0]],
  ])('reads %j as %j', (text, expected) => {
    expect(value(text)).toEqual(expected);
  });

  it('explains what is wrong in words a student understands', () => {
    expect(error('2x + 3')).toBe(
      '"2x + 3" is not a quaternion: use a + bi + cj + dk (e.g. 1 + 2i - 3j + 4k) or four numbers [w, x, y, z].',
    );
    expect(error('')).toMatch(/^Enter a quaternion/);
    expect(error('[1, 2, 3]')).toMatch(/four numbers \[w, x, y, z\] are needed, but 3 were given/);
    expect(error('1 + 2i + 3i')).toMatch(/the i part appears twice/);
    expect(error('1e400')).toMatch(/too large/);
    expect(error('[1, 2, 3, 4')).toMatch(/no matching "\]"/);
    expect(error('i j')).toMatch(/is not a quaternion/);
    expect(error('NaN')).toMatch(/is not a quaternion/);
    expect(error('Infinity')).toMatch(/is not a quaternion/);
    expect(error('1 + + 2i')).toMatch(/is not a quaternion/);
    expect(error('1 2i')).toMatch(/put \+ or - between the terms/);
  });

  it('never throws and never yields NaN or Infinity, whatever is typed', () => {
    const chars = fc.constantFrom(...'0123456789+-*.,;[]() eEijkIJKx\u2212'.split(''));
    fc.assert(
      fc.property(fc.oneof(fc.string(), fc.string({ unit: chars, maxLength: 30 })), (text) => {
        const r = parseQuaternion(text);
        if (r.ok) {
          expect([r.value.w, r.value.x, r.value.y, r.value.z].every(Number.isFinite)).toBe(true);
        } else {
          expect(r.error.length).toBeGreaterThan(0);
        }
      }),
      { numRuns: 3000 },
    );
  });

  it('reads back what a + bi + cj + dk formatting writes, for any finite components', () => {
    const c = fc.double({ noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(c, c, c, c, (w, x, y, z) => {
        const term = (v: number, unit: string) =>
          `${v < 0 || Object.is(v, -0) ? '-' : '+'} ${Math.abs(v)}${unit}`;
        const text = `${w} ${term(x, 'i')} ${term(y, 'j')} ${term(z, 'k')}`;
        // (-0 and 0 are the same number here; `+ 0` folds them.)
        const expected = [w, x, y, z].map((v) => v + 0);
        expect(value(text).map((v) => v + 0)).toEqual(expected);
        expect(value(`[${w}, ${x}, ${y}, ${z}]`).map((v) => v + 0)).toEqual(expected);
      }),
      { numRuns: 1000 },
    );
  });
});
