import { describe, expect, it } from 'vitest';
import { fromEuler, negate, toMatrix } from '../../../src/math';
import {
  appliedOf,
  radiansText,
  rotationOf,
  schema,
  type EulerState,
} from '../../../src/lessons/euler-matrices/state';
import { readParams, writeParams } from '../../../src/ui/url-state';

const read = (query: string) => readParams(schema, new URLSearchParams(query));

describe('the euler-matrices URL state', () => {
  it('starts on the paper’s ZXZ convention with the 180° axis–angle example', () => {
    const { values, invalid } = read('');
    expect(invalid).toEqual([]);
    expect(values.seq).toBe('ZXZ');
    expect(values.alpha).toBe(180);
    expect(values.axis).toEqual({ x: 0, y: 0, z: 1 });
  });

  it('round-trips every setting through the URL', () => {
    const state: EulerState = {
      theta: -42.5,
      alpha: 270,
      axis: { x: 1, y: -2, z: 0.5 },
      seq: 'zyx',
      phi: 12.25,
      theta2: -80,
      psi: 179,
      neg: true,
      passive: true,
      step: 1,
      swap: true,
      focus: 'x',
    };
    const params = new URLSearchParams();
    writeParams(schema, state, params);
    expect(read(params.toString()).values).toEqual(state);
  });

  it('ignores a zero axis, an unknown sequence and an out-of-range angle, and keeps the rest', () => {
    const { values, invalid } = read('axis=0,0,0&seq=ABC&phi=400&psi=12');
    expect(invalid.map((p) => p.key).sort()).toEqual(['axis', 'phi', 'seq']);
    expect(values.psi).toBe(12);
    expect(values.axis).toEqual({ x: 0, y: 0, z: 1 });
  });

  it('reads the sequence’s case as scipy does: uppercase intrinsic, lowercase extrinsic', () => {
    expect(read('seq=XYZ').values.seq).toBe('XYZ');
    expect(read('seq=xyz').values.seq).toBe('xyz');
    // Mixed case names no convention: the intrinsic one, as before.
    expect(read('seq=Xyz').values.seq).toBe('XYZ');
  });

  it('applies −q without changing the rotation matrix', () => {
    const s = { ...read('phi=10&theta2=20&psi=30').values, neg: true };
    expect(appliedOf(s)).toBeQuat(negate(rotationOf(s)));
    const a = toMatrix(appliedOf(s));
    const b = toMatrix(
      fromEuler(
        [10, 20, 30].map((d) => (d * Math.PI) / 180),
        'ZXZ',
      ),
    );
    a.forEach((v, i) => expect(v).toBeCloseTo(b[i]!, 14));
  });

  it('shows radians with a proper minus sign', () => {
    expect(radiansText(-30)).toBe('\u22120.524 rad');
    expect(radiansText(0)).toBe('0.000 rad');
  });
});
