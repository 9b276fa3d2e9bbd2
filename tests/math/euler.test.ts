/**
 * Euler angles (§3, §4.1) for all 24 sequences, including at and near gimbal lock.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_SEQUENCES,
  fromAxisAngle,
  fromEuler,
  gimbalLock,
  identity,
  isTaitBryan,
  multiply,
  toEuler,
  vec3,
  type EulerSequence,
  type Quat,
} from '../../src/math/index';
import { angle, unitQuat } from '../helpers/arbitraries';
import { assertAtLeast, assertAtMost, assertBelow, assertRotation } from '../helpers/quat-matchers';

const axisOf = (ch: string) =>
  vec3(
    ch.toLowerCase() === 'x' ? 1 : 0,
    ch.toLowerCase() === 'y' ? 1 : 0,
    ch.toLowerCase() === 'z' ? 1 : 0,
  );

/** Independent composition straight from the definition (scipy's convention). */
function compose(angles: readonly number[], seq: EulerSequence): Quat {
  const r = [0, 1, 2].map((i) => fromAxisAngle(axisOf(seq[i]!), angles[i]!));
  const intrinsic = seq === seq.toUpperCase();
  return intrinsic
    ? multiply(multiply(r[0]!, r[1]!), r[2]!)
    : multiply(multiply(r[2]!, r[1]!), r[0]!);
}

const RUNS_PER_SEQ = 250;
const lockValues = (seq: EulerSequence) =>
  isTaitBryan(seq) ? [-Math.PI / 2, Math.PI / 2] : [0, Math.PI];

describe('Euler sequences', () => {
  it('lists all 24 sequences: 12 intrinsic (uppercase) and 12 extrinsic (lowercase)', () => {
    expect(EULER_SEQUENCES.length).toBe(24);
    expect(new Set(EULER_SEQUENCES).size).toBe(24);
    expect(EULER_SEQUENCES.filter((s) => s === s.toUpperCase()).length).toBe(12);
  });

  it('rejects an unknown sequence with a message naming the fix', () => {
    expect(() => fromEuler([0, 0, 0], 'XXY' as EulerSequence)).toThrow(
      /not an Euler sequence.*"ZYX"/,
    );
    expect(() => toEuler(identity, 'Zyx' as EulerSequence)).toThrow(RangeError);
  });
});

describe.each(EULER_SEQUENCES.map((s) => [s]))('sequence %s', (seq) => {
  it("fromEuler matches the product of elementary rotations in scipy's order", () => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        assertRotation(fromEuler([a, b, c], seq), compose([a, b, c], seq), 1e-15 * 4);
      }),
      { numRuns: RUNS_PER_SEQ },
    );
  });

  it("toEuler round-trips every rotation and stays in scipy's ranges", () => {
    const [lo, hi] = isTaitBryan(seq) ? [-Math.PI / 2, Math.PI / 2] : [0, Math.PI];
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const e = toEuler(q, seq);
        assertAtLeast(e[1], lo);
        assertAtMost(e[1], hi);
        assertAtMost(Math.abs(e[0]), Math.PI);
        assertAtMost(Math.abs(e[2]), Math.PI);
        assertRotation(fromEuler(e, seq), q, 1e-12);
      }),
      { numRuns: RUNS_PER_SEQ },
    );
  });

  it('round-trips to 1e-12 exactly at gimbal lock and within 1e-9 of it, with no snapping', () => {
    const offset = fc.oneof(fc.constant(0), fc.double({ min: -1e-9, max: 1e-9, noNaN: true }));
    fc.assert(
      fc.property(angle, angle, fc.constantFrom(...lockValues(seq)), offset, (a, c, lock, d) => {
        const q = fromEuler([a, lock + d, c], seq);
        const e = toEuler(q, seq);
        assertRotation(fromEuler(e, seq), q, 1e-12);
        assertAtMost(gimbalLock(q, seq), Math.abs(d) + 1e-15 * 8);
      }),
      { numRuns: RUNS_PER_SEQ },
    );
  });

  it('gives back the angles themselves away from gimbal lock', () => {
    const [lo, hi] = isTaitBryan(seq) ? [-Math.PI / 2, Math.PI / 2] : [0, Math.PI];
    const middle = fc.double({ min: lo + 0.01, max: hi - 0.01, noNaN: true });
    const outer = fc.double({ min: -Math.PI + 1e-6, max: Math.PI - 1e-6, noNaN: true });
    fc.assert(
      fc.property(outer, middle, outer, (a, b, c) => {
        const e = toEuler(fromEuler([a, b, c], seq), seq);
        assertBelow(Math.abs(e[0] - a), 1e-9);
        assertBelow(Math.abs(e[1] - b), 1e-9);
        assertBelow(Math.abs(e[2] - c), 1e-9);
      }),
      { numRuns: RUNS_PER_SEQ },
    );
  });
});

describe('gimbalLock', () => {
  it('is the angular distance of the middle angle from its singular value', () => {
    expect(gimbalLock(fromEuler([0.3, 0.2, -0.1], 'XYZ'), 'XYZ')).toBeCloseTo(
      Math.PI / 2 - 0.2,
      14,
    );
    expect(gimbalLock(fromEuler([0.3, -1.5, -0.1], 'zyx'), 'zyx')).toBeCloseTo(
      Math.PI / 2 - 1.5,
      14,
    );
    expect(gimbalLock(fromEuler([0.3, 0.2, -0.1], 'ZXZ'), 'ZXZ')).toBeCloseTo(0.2, 14);
    expect(gimbalLock(fromEuler([0.3, 3, -0.1], 'ZXZ'), 'ZXZ')).toBeCloseTo(Math.PI - 3, 14);
    expect(gimbalLock(identity, 'ZXZ')).toBe(0);
    expect(gimbalLock(identity, 'XYZ')).toBeCloseTo(Math.PI / 2, 15);
  });

  it("is 0 for the paper's [1 0 1 0] in ZYX: 90° about y is exactly the lock", () => {
    const q = fromAxisAngle(vec3(0, 1, 0), Math.PI / 2);
    expect(gimbalLock(q, 'ZYX')).toBeLessThan(1e-15);
    expect(toEuler(q, 'ZYX')).toEqual([0, Math.PI / 2, 0]);
  });
});
