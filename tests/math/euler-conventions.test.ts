/**
 * Conventions and the rank of the Euler map (§3, §4.1): intrinsic ⇄ extrinsic against the scipy
 * fixtures, the Jacobian against a finite difference, and its rank against the lock distance.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_SEQUENCES,
  conjugate,
  eulerJacobian,
  fromEuler,
  gimbalLock,
  multiply,
  orthogonalityError,
  otherConvention,
  sequenceAxes,
  singularValues,
  toAxisAngle,
  toMatrix,
  type EulerSequence,
  type Mat3,
} from '../../src/math/index';
import reference from '../fixtures/rotations.json';
import { angle } from '../helpers/arbitraries';
import { assertAtMost, assertRotation } from '../helpers/quat-matchers';

const asQuat = ([w, x, y, z]: readonly number[]) => ({ w: w!, x: x!, y: y!, z: z! });

describe('otherConvention', () => {
  it('gives, for every scipy reference entry, the same rotation in the other convention', () => {
    for (const entry of reference.fromEuler) {
      const seq = entry.seq as EulerSequence;
      const other = otherConvention(seq, entry.angles);
      expect(other.seq).not.toBe(seq);
      assertRotation(fromEuler(other.angles, other.seq), asQuat(entry.q), 1e-12);
    }
  });

  it('turns intrinsic XYZ(α, β, γ) into extrinsic zyx(γ, β, α), and back', () => {
    expect(otherConvention('XYZ', [1, 2, 3])).toEqual({ seq: 'zyx', angles: [3, 2, 1] });
    expect(otherConvention('zyx', [3, 2, 1])).toEqual({ seq: 'XYZ', angles: [1, 2, 3] });
    expect(otherConvention('ZXZ', [1, 2, 3]).seq).toBe('zxz');
  });
});

describe('sequenceAxes', () => {
  it('reads the axes in letter order and the kind from the case', () => {
    const s = sequenceAxes('zyx');
    expect(s.axes.map((a) => [a.x, a.y, a.z])).toEqual([
      [0, 0, 1],
      [0, 1, 0],
      [1, 0, 0],
    ]);
    expect(s.extrinsic).toBe(true);
    expect(s.proper).toBe(false);
    expect(sequenceAxes('ZXZ').proper).toBe(true);
  });
});

/** The world-frame angular velocity of a unit rate of angle k, by a central difference of q. */
function numericColumn(angles: number[], seq: EulerSequence, k: number): number[] {
  const h = 1e-6;
  const plus = [...angles];
  const minus = [...angles];
  plus[k]! += h;
  minus[k]! -= h;
  const step = multiply(fromEuler(plus, seq), conjugate(fromEuler(minus, seq)));
  const { axis, angle: turned } = toAxisAngle(step);
  return [axis.x, axis.y, axis.z].map((c) => (c * turned) / (2 * h));
}

describe('eulerJacobian', () => {
  it('matches a finite difference of fromEuler, column by column, for all 24 sequences', () => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        for (const seq of EULER_SEQUENCES) {
          const angles = [a, b, c];
          const j = eulerJacobian(angles, seq);
          for (let k = 0; k < 3; k++) {
            const num = numericColumn(angles, seq, k);
            for (let r = 0; r < 3; r++) assertAtMost(Math.abs(j[r * 3 + k]! - num[r]!), 1e-6);
          }
        }
      }),
      { numRuns: 60 },
    );
  });

  it('has rank 3 away from gimbal lock and 2 at it, for both signs of pitch', () => {
    for (const seq of ['XYZ', 'ZYX', 'xyz', 'zyx'] as EulerSequence[]) {
      expect(singularValues(eulerJacobian([0.3, 0.2, -0.4], seq))[2]).toBeGreaterThan(0.5);
      for (const pitch of [Math.PI / 2, -Math.PI / 2]) {
        const sv = singularValues(eulerJacobian([0.3, pitch, -0.4], seq));
        expect(sv[1]).toBeGreaterThan(0.9);
        expect(sv[2]).toBeLessThan(1e-12);
      }
    }
  });

  it('has rank 2 for proper Euler at θ = 0 and θ = π', () => {
    for (const seq of ['ZXZ', 'zxz', 'XYX'] as EulerSequence[])
      for (const theta of [0, Math.PI]) {
        const sv = singularValues(eulerJacobian([0.7, theta, 0.2], seq));
        expect(sv[1]).toBeGreaterThan(0.9);
        expect(sv[2]).toBeLessThan(1e-12);
      }
  });

  it('loses rank exactly as the lock distance says: σ_min = √2 sin(d / 2), for all 24 sequences', () => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        for (const seq of EULER_SEQUENCES) {
          const d = gimbalLock(fromEuler([a, b, c], seq), seq);
          const sMin = singularValues(eulerJacobian([a, b, c], seq))[2];
          assertAtMost(Math.abs(sMin - Math.SQRT2 * Math.sin(d / 2)), 1e-9);
        }
      }),
      { numRuns: 40 },
    );
  });
});

describe('singularValues', () => {
  it('gives 1, 1, 1 for any rotation matrix', () => {
    const sv = singularValues(toMatrix(fromEuler([0.4, -1.1, 2.5], 'ZXZ')));
    for (const s of sv) assertAtMost(Math.abs(s - 1), 1e-14);
  });

  it('sorts the values of a scaled, turned matrix and keeps the sign out', () => {
    const r = toMatrix(fromEuler([0.4, -1.1, 2.5], 'XYZ'));
    const d = [3, -2, 0.5];
    // m = R · diag(d)
    const m = r.map((v, i) => v * d[i % 3]!) as unknown as Mat3;
    const sv = singularValues(m);
    expect(sv[0]).toBeCloseTo(3, 12);
    expect(sv[1]).toBeCloseTo(2, 12);
    expect(sv[2]).toBeCloseTo(0.5, 12);
  });

  it('finds a tiny smallest value that σ² would lose to rounding', () => {
    const eps = 1e-10;
    const sv = singularValues([1, 0, 0, 0, 1, 0, 0, 0, eps]);
    expect(sv[2] / eps).toBeCloseTo(1, 6);
  });
});

describe('orthogonalityError', () => {
  it('is zero for a rotation or a reflection, and measures how far a scaled matrix is off', () => {
    assertAtMost(orthogonalityError(toMatrix(fromEuler([1, 2, 3], 'XYZ'))), 1e-15);
    expect(orthogonalityError([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBe(0);
    expect(orthogonalityError([2, 0, 0, 0, 2, 0, 0, 0, 2])).toBe(3);
  });
});
