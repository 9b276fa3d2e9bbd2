/**
 * Every entry of the scipy reference vectors (tests/fixtures/rotations.json), with the tolerances
 * of its README (see tests/fixtures/README.md).
 */
import { describe, expect, it } from 'vitest';
import reference from '../fixtures/rotations.json';
import {
  fromAxisAngle,
  fromEuler,
  fromMatrix,
  multiply,
  quat,
  rotateVector,
  slerp,
  toAxisAngle,
  toEuler,
  toMatrix,
  vec3,
  type EulerSequence,
} from '../../src/math/index';

type Q = [number, number, number, number];
type V = [number, number, number];
const q = (a: readonly number[]) => quat(a[0]!, a[1]!, a[2]!, a[3]!);
const v = (a: readonly number[]) => vec3(a[0]!, a[1]!, a[2]!);

interface Reference {
  multiply: { a: Q; b: Q; ab: Q }[];
  rotate: { q: Q; v: V; rotated: V }[];
  toMatrix: { q: Q; m: number[] }[];
  fromMatrix: { m: number[]; q: Q }[];
  axisAngle: { axis: V; angle: number; q: Q }[];
  fromEuler: { seq: string; angles: V; q: Q }[];
  toEuler: { seq: string; q: Q; angles: V }[];
  slerp: { a: Q; b: Q; t: number; rotation: Q }[];
}
const ref = reference as unknown as Reference;

describe('the scipy reference vectors', () => {
  it('cover every section the README lists, with all 24 Euler sequences', () => {
    expect(ref.multiply.length).toBe(40);
    expect(ref.slerp.length).toBe(40);
    expect(new Set(ref.fromEuler.map((c) => c.seq)).size).toBe(24);
    expect(new Set(ref.toEuler.map((c) => c.seq)).size).toBe(24);
  });

  it.each(ref.multiply.map((c, i) => [i, c] as const))(
    'multiply #%i matches the Hamilton product to 1e-12 relative',
    (_i, c) => {
      const r = multiply(q(c.a), q(c.b));
      [r.w, r.x, r.y, r.z].forEach((value, k) => {
        expect(Math.abs(value - c.ab[k]!)).toBeLessThanOrEqual(
          1e-12 * Math.max(1, Math.abs(c.ab[k]!)),
        );
      });
    },
  );

  it.each(ref.rotate.map((c, i) => [i, c] as const))(
    'rotateVector #%i matches q v q* to 1e-12',
    (_i, c) => {
      expect(rotateVector(q(c.q), v(c.v))).toBeVec3(c.rotated, 1e-12);
    },
  );

  it.each(ref.toMatrix.map((c, i) => [i, c] as const))(
    'toMatrix #%i matches the row-major active matrix to 1e-12',
    (_i, c) => {
      const m = toMatrix(q(c.q));
      m.forEach((value, k) => expect(Math.abs(value - c.m[k]!)).toBeLessThanOrEqual(1e-12));
    },
  );

  it.each(ref.fromMatrix.map((c, i) => [i, c] as const))(
    'fromMatrix #%i matches up to sign to 1e-12, with w ≥ 0',
    (_i, c) => {
      const r = fromMatrix(c.m);
      expect(r).toBeRotation(c.q, 1e-12);
      expect(r.w).toBeGreaterThanOrEqual(0);
    },
  );

  it.each(ref.axisAngle.map((c, i) => [i, c] as const))(
    'axis-angle #%i round-trips through fromAxisAngle and toAxisAngle',
    (_i, c) => {
      expect(fromAxisAngle(v(c.axis), c.angle)).toBeRotation(c.q, 1e-12);
      const back = toAxisAngle(q(c.q));
      expect(back.angle).toBeGreaterThanOrEqual(0);
      expect(back.angle).toBeLessThanOrEqual(Math.PI);
      expect(fromAxisAngle(back.axis, back.angle)).toBeRotation(c.q, 1e-12);
    },
  );

  it.each(ref.fromEuler.map((c, i) => [i, c.seq, c] as const))(
    'fromEuler #%i (%s) matches up to sign to 1e-12',
    (_i, seq, c) => {
      expect(fromEuler(c.angles, seq as EulerSequence)).toBeRotation(c.q, 1e-12);
    },
  );

  it.each(ref.toEuler.map((c, i) => [i, c.seq, c] as const))(
    "toEuler #%i (%s) gives scipy's angles to 1e-9",
    (_i, seq, c) => {
      const angles = toEuler(q(c.q), seq as EulerSequence);
      angles.forEach((a, k) => expect(Math.abs(a - c.angles[k]!)).toBeLessThanOrEqual(1e-9));
    },
  );

  it.each(ref.slerp.map((c, i) => [i, c] as const))(
    'slerp #%i matches the shortest-path rotation up to sign to 1e-12',
    (_i, c) => {
      expect(slerp(q(c.a), q(c.b), c.t)).toBeRotation(c.rotation, 1e-12);
    },
  );
});
