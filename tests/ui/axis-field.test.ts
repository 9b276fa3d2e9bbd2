import { describe, expect, it } from 'vitest';
import { parseAxis } from '../../src/ui/axis-field';

describe('the axis field', () => {
  it('accepts commas, spaces and brackets', () => {
    expect(parseAxis('0, 0, 1')).toEqual({ ok: true, value: { x: 0, y: 0, z: 1 } });
    expect(parseAxis('(1 2 3)')).toEqual({ ok: true, value: { x: 1, y: 2, z: 3 } });
    expect(parseAxis('\u22121, 0, 0')).toEqual({ ok: true, value: { x: -1, y: 0, z: 0 } });
  });

  it('names the fix for a zero vector, a wrong count and a non-number', () => {
    const zero = parseAxis('0,0,0');
    expect(zero.ok).toBe(false);
    expect(!zero.ok && zero.error).toContain('no direction');
    const two = parseAxis('1, 2');
    expect(!two.ok && two.error).toContain('three components');
    const word = parseAxis('1, a, 2');
    expect(!word.ok && word.error).toContain('“a” is not a number');
    // A lone word is not "one component": it is not a number.
    const lone = parseAxis('abc');
    expect(!lone.ok && lone.error).toContain('“abc” is not a number');
  });

  it('calls a number too large for a double too large, not "not a number"', () => {
    const huge = parseAxis('1e400, 0, 0');
    expect(!huge.ok && huge.error).toBe(
      '“1e400” is too large. Keep each component between −100 and 100 (only the direction matters).',
    );
    const big = parseAxis('101, 0, 0');
    expect(!big.ok && big.error).toContain('between −100 and 100');
  });

  it('refuses an axis too small to survive the link’s 4 decimals, and keeps one that does', () => {
    const tiny = parseAxis('1e-300, 0, 0');
    expect(!tiny.ok && tiny.error).toContain('at least 0.0001');
    expect(parseAxis('0.0001, 0, 0')).toEqual({ ok: true, value: { x: 0.0001, y: 0, z: 0 } });
  });
});
