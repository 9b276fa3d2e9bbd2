import { describe, expect, it } from 'vitest';
import { fromEuler, negate, toMatrix } from '../../../src/math';
import {
  appliedOf,
  radiansText,
  rotationOf,
  schema,
  type EulerState,
  angleNamesOf,
  angleNamesSchema,
  positionalOf,
  withAngleNames,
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

describe('the euler-matrices link names', () => {
  const read = (query: string) => {
    const params = new URLSearchParams(query);
    return withAngleNames(
      readParams(schema, params).values,
      readParams(angleNamesSchema, params).values,
    );
  };
  const write = (s: EulerState): URLSearchParams => {
    const params = new URLSearchParams();
    writeParams(schema, positionalOf(s), params);
    writeParams(angleNamesSchema, angleNamesOf(s), params);
    return params;
  };

  it('names ZYX’s angles yaw, pitch and roll, as its sliders ψ, θ, φ do, and reads them back', () => {
    const base = read('').state;
    const s: EulerState = { ...base, seq: 'ZYX', phi: 10, theta2: 89.9, psi: -20 };
    const params = write(s);
    expect([params.get('yaw'), params.get('pitch'), params.get('roll')]).toEqual([
      '10',
      '89.9',
      '-20',
    ]);
    expect(params.has('phi') || params.has('theta2') || params.has('psi')).toBe(false);
    const back = read(params.toString());
    expect(back.state).toEqual(s);
    expect(back.note).toBeNull();
  });

  it('names the other Tait–Bryan orders’ angles alpha2, beta, gamma, and the proper orders’ phi, theta2, psi', () => {
    const base = read('').state;
    const xyz = write({ ...base, seq: 'xyz', phi: 1, theta2: 2, psi: 3 });
    expect([xyz.get('alpha2'), xyz.get('beta'), xyz.get('gamma')]).toEqual(['1', '2', '3']);
    const zxz = write({ ...base, seq: 'ZXZ', phi: 1, theta2: 2, psi: 3 });
    expect([zxz.get('phi'), zxz.get('theta2'), zxz.get('psi')]).toEqual(['1', '2', '3']);
    expect(zxz.has('yaw') || zxz.has('alpha2')).toBe(false);
  });

  it('reads an older ZYX link’s phi, theta2, psi in order, and says so', () => {
    const old = read('seq=ZYX&phi=10&theta2=80&psi=-20');
    expect([old.state.phi, old.state.theta2, old.state.psi]).toEqual([10, 80, -20]);
    expect(old.note).toMatch(/read in order, as ψ = 10°, θ = 80°, φ = −20°/);
    expect(old.note).toContain('yaw, pitch, roll');
    // A proper order's link is not old: its names have not changed.
    expect(read('seq=ZXZ&phi=10&theta2=80&psi=-20').note).toBeNull();
  });
});
