import { describe, expect, it } from 'vitest';
import {
  decimalsOf,
  displayDecimals,
  keyStep,
  parseTyped,
  stepBy,
} from '../../src/ui/slider-model';

describe('a slider’s key steps', () => {
  it('moves t on 0…1 by 0.01 a press, and by 0.001 with Shift', () => {
    expect(keyStep(0, 1, 0.001, false)).toBeCloseTo(0.01, 12);
    expect(keyStep(0, 1, 0.001, true)).toBeCloseTo(0.001, 12);
  });

  it('keeps a dial’s own step of 1° a press, with a tenth of it on Shift', () => {
    expect(keyStep(-180, 180, 1, false)).toBe(1);
    expect(keyStep(-180, 180, 1, true)).toBeCloseTo(0.1, 12);
    expect(keyStep(-5, 5, 0.1, false)).toBe(0.1);
  });

  it('adds steps without binary fractions showing: 0.1 + 0.2 is 0.3', () => {
    expect(stepBy(0.1, 0.2)).toBe(0.3);
    expect(stepBy(0.35, 0.01)).toBe(0.36);
    expect(stepBy(89, 0.1)).toBe(89.1);
  });
});

describe('a slider’s shown value', () => {
  it('uses the step’s decimals, and more for a value between steps', () => {
    expect(decimalsOf(0.001)).toBe(3);
    expect(decimalsOf(1)).toBe(0);
    expect(decimalsOf(1e-7)).toBe(7);
    expect(displayDecimals(30, 1)).toBe(0);
    expect(displayDecimals(89.9, 1)).toBe(1);
    expect(displayDecimals(56.31, 1)).toBe(2);
    expect(displayDecimals(56.3099, 1)).toBe(2);
    expect(displayDecimals(0.35, 0.001)).toBe(3);
  });
});

describe('a value typed into a slider’s field', () => {
  it('reads numbers as people type them: a proper minus, a decimal comma, the unit', () => {
    expect(parseTyped('89.9', -180, 180)).toEqual({ ok: true, value: 89.9 });
    expect(parseTyped('\u22125', -180, 180)).toEqual({ ok: true, value: -5 });
    expect(parseTyped(' 0,3 ', 0, 1)).toEqual({ ok: true, value: 0.3 });
    expect(parseTyped('45°', -180, 180, '°')).toEqual({ ok: true, value: 45 });
    expect(parseTyped('1e-3', 0, 1)).toEqual({ ok: true, value: 0.001 });
  });

  it('refuses text and out-of-range numbers with a message that names the range', () => {
    const word = parseTyped('abc', 0, 1);
    expect(word.ok).toBe(false);
    expect(!word.ok && word.message).toBe('“abc” is not a number: type a number from 0 to 1.');
    const far = parseTyped('200', -180, 180);
    expect(!far.ok && far.message).toBe(
      '200 is outside the slider: type a number from \u2212180 to 180.',
    );
    expect(parseTyped('', 0, 1).ok).toBe(false);
    expect(parseTyped('1..2', 0, 5).ok).toBe(false);
    expect(parseTyped('Infinity', 0, 5).ok).toBe(false);
    expect(parseTyped('0x1', 0, 5).ok).toBe(false);
  });
});
