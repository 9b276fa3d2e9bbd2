import { describe, expect, it } from 'vitest';
import { norm } from '../../../src/math';
import type { ParamSpec } from '../../../src/ui/url-state';
import {
  DEFAULT_STATE,
  METHODS,
  PRESETS,
  fromUrl,
  methodsParam,
  quatParam,
  schema,
  toUrl,
} from '../../../src/lessons/slerp/state';

describe('slerp lesson URL schema', () => {
  it('round-trips every default through format and parse', () => {
    for (const [key, value] of Object.entries(schema)) {
      const spec = value as ParamSpec<unknown>;
      const parsed = spec.parse(spec.format(spec.default));
      expect(parsed, key).toEqual(spec.default);
    }
  });

  it('keeps a key quaternion’s sign and normalises its length', () => {
    const spec = quatParam(DEFAULT_STATE.q0);
    const q = spec.parse('-2,0,2,0')!;
    expect(q.w).toBeCloseTo(-Math.SQRT1_2, 15);
    expect(q.y).toBeCloseTo(Math.SQRT1_2, 15);
    expect(norm(q)).toBeCloseTo(1, 15);
  });

  it('reads a key of any non-zero size, however small or large, as its direction', () => {
    const spec = quatParam(DEFAULT_STATE.q0);
    for (const raw of ['1e-300,0,0,0', '0,3e-310,0,4e-310', '1e300,1e300,0,0']) {
      const q = spec.parse(raw)!;
      expect(q, raw).toBeDefined();
      expect(norm(q), raw).toBeCloseTo(1, 14);
    }
    expect(spec.parse('0,3e-310,0,4e-310')!.x).toBeCloseTo(0.6, 14);
  });

  it('rejects malformed, non-finite or zero key quaternions instead of producing NaN', () => {
    const spec = quatParam(DEFAULT_STATE.q0);
    for (const raw of [
      '',
      '1,2,3',
      '1,2,3,4,5',
      '0,0,0,0',
      'a,b,c,d',
      '1,,2,3',
      'Infinity,0,0,0',
      'NaN,1,0,0',
      '1e400,0,0,0',
    ]) {
      expect(spec.parse(raw), raw).toBeUndefined();
    }
  });

  it('keeps near-equal preset keys distinct through the URL', () => {
    const near = PRESETS.find((p) => p.id === 'near-equal')!;
    const spec = quatParam(DEFAULT_STATE.q0);
    const a = spec.parse(spec.format(near.q0))!;
    const b = spec.parse(spec.format(near.q1))!;
    expect(Math.abs(a.w - b.w) + Math.abs(a.x - b.x)).toBeGreaterThan(1e-7);
  });

  it('reads the methods shown as a comma list, none, or rejects unknown names and repeats', () => {
    const spec = methodsParam(METHODS);
    expect(spec.parse('euler,slerp')).toEqual(['slerp', 'euler']);
    expect(spec.parse('none')).toEqual([]);
    expect(spec.format([])).toBe('none');
    expect(spec.parse('slerp,slurp')).toBeUndefined();
    expect(spec.parse('slerp,slerp')).toBeUndefined();
  });

  it('limits the iteration count to whole numbers from 2 to 100 and t to [0, 1]', () => {
    expect(schema.n.parse('1')).toBeUndefined();
    expect(schema.n.parse('101')).toBeUndefined();
    expect(schema.n.parse('2.5')).toBeUndefined();
    expect(schema.n.parse('2')).toBe(2);
    expect(schema.t.parse('1.2')).toBeUndefined();
    expect(schema.t.parse('0.5')).toBe(0.5);
  });

  it('maps lesson state to URL values and back without loss', () => {
    expect(fromUrl(toUrl(DEFAULT_STATE))).toEqual(DEFAULT_STATE);
  });
});
