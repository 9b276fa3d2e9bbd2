/**
 * The correctness traps that issue 5 lists, each as a named test. Where a peer library (gl-matrix,
 * three.js) falls into the trap, the test first shows that the chosen input really triggers it.
 */
import fc from 'fast-check';
import { quat as glQuat } from 'gl-matrix';
import { Euler, Matrix4, Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import {
  add,
  angleBetweenRotations,
  conjugate,
  dot,
  exp,
  fromAxisAngle,
  fromEuler,
  fromMatrix,
  gimbalLock,
  identity,
  inverse,
  lerp,
  log,
  multiply,
  nlerp,
  norm,
  normalize,
  pow,
  quat,
  rotateVector,
  slerp,
  slerpPower,
  slerpShoemake,
  toAxisAngle,
  toEuler,
  toMatrix,
  toPolar,
  vec3,
  EULER_SEQUENCES,
  type Mat3,
  type Quat,
} from '../../src/math/index';
import { assertBelow } from '../helpers/quat-matchers';

const rotZ = (theta: number) => fromAxisAngle(vec3(0, 0, 1), theta);
const hasNaN = (...xs: number[]) => xs.some(Number.isNaN);

describe('trap: gl-matrix getAngle returns NaN', () => {
  it('angleBetweenRotations(q, q) is 0 where gl-matrix getAngle(q, q) is NaN', () => {
    const g = glQuat.create();
    glQuat.setAxisAngle(g, [0, 0, 1], 0.3);
    expect(Number.isNaN(glQuat.getAngle(g, g))).toBe(true); // the peer's bug, for this input
    const q = rotZ(0.3);
    expect(angleBetweenRotations(q, q)).toBe(0);
  });

  it('measures tiny angles between rotations to full precision and is never NaN', () => {
    // gl-matrix's acos(2 (a·b)² - 1) rounds to acos(1) = 0: the whole 1e-8 rad is lost.
    const a = rotZ(0.3);
    const b = rotZ(0.3 + 1e-8);
    const ga = [a.x, a.y, a.z, a.w] as unknown as glQuat;
    const gb = [b.x, b.y, b.z, b.w] as unknown as glQuat;
    expect(Math.abs(glQuat.getAngle(ga, gb) - 1e-8)).toBeGreaterThan(1e-9);
    expect(Math.abs(angleBetweenRotations(a, b) - 1e-8)).toBeLessThan(2e-16);
    fc.assert(
      fc.property(
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: -1e-6, max: 1e-6, noNaN: true }),
        (a, d) => {
          const r = angleBetweenRotations(rotZ(a), rotZ(a + d));
          expect(Number.isNaN(r)).toBe(false);
          assertBelow(Math.abs(r - Math.abs(d)), 1e-15);
        },
      ),
      { numRuns: 1000 },
    );
  });
});

describe('trap: three.js slerp is off by about 1e-6 (relative) at small angles', () => {
  it('slerp(identity, rotZ(0.01), 0.25) turns by exactly 0.0025, where three.js is off by ~4e-9 rad', () => {
    const b = rotZ(0.01);
    const three = new Quaternion(0, 0, 0, 1).slerp(new Quaternion(b.x, b.y, b.z, b.w), 0.25);
    const threeAngle = 2 * Math.atan2(Math.hypot(three.x, three.y, three.z), three.w);
    expect(Math.abs(threeAngle - 0.0025) / 0.0025).toBeGreaterThan(1e-6); // the peer's error
    const ours = slerp(identity, b, 0.25);
    const ourAngle = 2 * Math.atan2(Math.hypot(ours.x, ours.y, ours.z), ours.w);
    expect(Math.abs(ourAngle - 0.0025)).toBeLessThan(1e-18);
  });
});

describe('trap: normalize of huge and tiny quaternions returns zeros', () => {
  it('normalize(1e200, 0, 0, 0) is 1 where gl-matrix and three.js give zeros', () => {
    expect(
      Array.from(
        glQuat.normalize([0, 0, 0, 0] as unknown as glQuat, [1e200, 0, 0, 0] as unknown as glQuat),
      ),
    ).toEqual([0, 0, 0, 0]);
    expect(new Quaternion(1e200, 0, 0, 0).normalize().toArray()).toEqual([0, 0, 0, 0]);
    expect(normalize(quat(1e200, 0, 0, 0))).toBeQuat([1, 0, 0, 0], 0);
    expect(normalize(quat(-3e200, 4e200, 0, 0))).toBeQuat([-0.6, 0.8, 0, 0], 1e-16);
  });

  it('normalize(0, 1e-200, 0, 0) is i where gl-matrix gives zeros and three.js the identity', () => {
    expect(
      Array.from(
        glQuat.normalize([0, 0, 0, 0] as unknown as glQuat, [1e-200, 0, 0, 0] as unknown as glQuat),
      ),
    ).toEqual([0, 0, 0, 0]);
    expect(new Quaternion(1e-200, 0, 0, 0).normalize().toArray()).toEqual([0, 0, 0, 1]);
    expect(normalize(quat(0, 1e-200, 0, 0))).toBeQuat([0, 1, 0, 0], 0);
    expect(normalize(quat(0, 3e-320, 0, -4e-320))).toBeQuat([0, 0.6, 0, -0.8], 1e-3); // subnormal: 3 digits survive
    expect(normalize(quat(5e-324, 0, 0, 0))).toBeQuat([1, 0, 0, 0], 0);
  });
});

/** Column-major Matrix4 for three.js from a row-major Mat3. */
function threeMatrix(m: readonly number[]): Matrix4 {
  return new Matrix4().set(
    m[0]!,
    m[1]!,
    m[2]!,
    0,
    m[3]!,
    m[4]!,
    m[5]!,
    0,
    m[6]!,
    m[7]!,
    m[8]!,
    0,
    0,
    0,
    0,
    1,
  );
}

describe('trap: scaled and slightly non-orthogonal matrices give wrong quaternions', () => {
  const q = normalize(quat(0.3, -0.5, 0.2, 0.7));
  const R = toMatrix(q);

  it('a uniformly scaled rotation 2R gives the quaternion of R, where three.js and gl-matrix do not', () => {
    const scaled = R.map((v) => 2 * v);
    const t = new Quaternion().setFromRotationMatrix(threeMatrix(scaled));
    expect(quat(t.w, t.x, t.y, t.z)).not.toBeRotation(q, 0.1); // the peer's error
    const g = glQuat.fromMat3(glQuat.create(), [
      scaled[0],
      scaled[3],
      scaled[6],
      scaled[1],
      scaled[4],
      scaled[7],
      scaled[2],
      scaled[5],
      scaled[8],
    ] as never);
    expect(quat(g[3]!, g[0]!, g[1]!, g[2]!)).not.toBeRotation(q, 0.1);
    expect(fromMatrix(scaled)).toBeRotation(q, 1e-15 * 4);
    expect(fromMatrix(R.map((v) => 1e-3 * v))).toBeRotation(q, 1e-15 * 4);
  });

  it('a slightly non-orthogonal R (I + εS) gives the nearest rotation R itself, not a skewed one', () => {
    // R (I + εS) with S symmetric has polar factor exactly R: the nearest rotation is R.
    const eps = 1e-3;
    const S = [0.3, -0.7, 0.2, -0.7, 0.5, 0.9, 0.2, 0.9, -0.4];
    const P = S.map((s, i) => (i % 4 === 0 ? 1 : 0) + eps * s);
    const M: number[] = [];
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 3; j++)
        M.push(R[3 * i]! * P[j]! + R[3 * i + 1]! * P[3 + j]! + R[3 * i + 2]! * P[6 + j]!);
    const t = new Quaternion().setFromRotationMatrix(threeMatrix(M));
    expect(quat(t.w, t.x, t.y, t.z)).not.toBeRotation(q, 1e-5); // the peer reads off a skewed rotation
    expect(fromMatrix(M)).toBeRotation(q, 1e-12);
  });

  it('rejects reflections, singular matrices, shear and non-uniform scale with a RangeError', () => {
    expect(() => fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, -1])).toThrow(
      /determinant is -1.*not a rotation/,
    );
    expect(() => fromMatrix([0, 0, 0, 0, 0, 0, 0, 0, 0])).toThrow(RangeError);
    expect(() => fromMatrix([1, 0.5, 0, 0, 1, 0, 0, 0, 1])).toThrow(/far from a rotation/);
    expect(() => fromMatrix([1, 0, 0, 0, 2, 0, 0, 0, 1])).toThrow(/non-uniform scale/);
    expect(() => fromMatrix([1, 0, 0, 0, 1, 0, 0, 0] as unknown as Mat3)).toThrow(/9 numbers/);
    expect(() => fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, NaN])).toThrow(/not a finite number/);
  });
});

describe('trap: Euler extraction snaps near gimbal lock', () => {
  it('XYZ 1e-5 from lock: three.js snaps z to 0 and misses by ~1e-6, ours round-trips to 1e-15', () => {
    const q = fromEuler([0.4, Math.PI / 2 - 1e-5, 0.3], 'XYZ');
    const e = new Euler().setFromQuaternion(new Quaternion(q.x, q.y, q.z, q.w), 'XYZ');
    expect(e.z).toBe(0); // snapped
    const back = new Quaternion().setFromEuler(e);
    expect(quat(back.w, back.x, back.y, back.z)).not.toBeRotation(q, 1e-7);
    const ours = toEuler(q, 'XYZ');
    expect(ours[0]).toBeCloseTo(0.4, 9);
    expect(ours[2]).toBeCloseTo(0.3, 9);
    expect(fromEuler(ours, 'XYZ')).toBeRotation(q, 1e-15 * 4);
  });

  it('round-trips within 1e-9 of lock for all 24 sequences, never forcing an angle to zero', () => {
    for (const seq of EULER_SEQUENCES) {
      const proper = seq[0]!.toLowerCase() === seq[2]!.toLowerCase();
      // Approach each singular value from inside scipy's range for the middle angle.
      const locks: [number, number][] = proper
        ? [
            [0, 1],
            [Math.PI, -1],
          ]
        : [
            [Math.PI / 2, -1],
            [-Math.PI / 2, 1],
          ];
      for (const [lock, side] of locks) {
        for (const d of [0, 1e-12, 1e-10, 1e-9, 1e-7]) {
          const q = fromEuler([0.4, lock + side * d, 0.3], seq);
          const e = toEuler(q, seq);
          expect(fromEuler(e, seq)).toBeRotation(q, 1e-12);
          expect(Math.abs(gimbalLock(q, seq) - d)).toBeLessThan(1e-14);
          if (d >= 1e-7) {
            // Not snapped: both outer angles come back (to the conditioning ~1e-16 / d).
            expect(e[0]).toBeCloseTo(0.4, 6);
            expect(e[2]).toBeCloseTo(0.3, 6);
          }
        }
      }
    }
  });
});

describe('trap: NaN from finite input', () => {
  const big = fc.double({ min: -1e300, max: 1e300, noNaN: true, noDefaultInfinity: true });
  const anyFinite = fc.oneof(
    big,
    fc.double({ min: -1e-300, max: 1e-300, noNaN: true }),
    fc.double({ min: -10, max: 10, noNaN: true }),
  );
  const q4 = fc
    .tuple(anyFinite, anyFinite, anyFinite, anyFinite)
    .map(([w, x, y, z]) => quat(w, x, y, z));
  const nonZero = q4.filter((q) => q.w !== 0 || q.x !== 0 || q.y !== 0 || q.z !== 0);
  const v3 = fc.tuple(anyFinite, anyFinite, anyFinite).map(([x, y, z]) => vec3(x, y, z));
  const t = fc.double({ min: 0, max: 1, noNaN: true });
  const finiteQ = (q: Quat) => !hasNaN(q.w, q.x, q.y, q.z);

  it('never happens in the algebra, even with components from 1e-300 to 1e300', () => {
    fc.assert(
      fc.property(q4, nonZero, fc.double({ min: -3, max: 3, noNaN: true }), (p, q, s) => {
        expect(finiteQ(multiply(p, q))).toBe(true);
        expect(finiteQ(add(p, q))).toBe(true);
        expect(Number.isNaN(dot(p, q))).toBe(false);
        expect(Number.isNaN(norm(p))).toBe(false);
        expect(finiteQ(conjugate(p))).toBe(true);
        expect(finiteQ(normalize(q))).toBe(true);
        expect(finiteQ(inverse(q))).toBe(true);
        expect(finiteQ(exp(p))).toBe(true);
        expect(finiteQ(log(q))).toBe(true);
        expect(finiteQ(pow(q, s))).toBe(true);
        const polar = toPolar(p);
        expect(hasNaN(polar.norm, polar.angle, polar.axis.x, polar.axis.y, polar.axis.z)).toBe(
          false,
        );
      }),
      { numRuns: 2000 },
    );
  });

  it('never happens in rotations, conversions or interpolation', () => {
    fc.assert(
      fc.property(nonZero, nonZero, v3, t, (p, q, v, s) => {
        const r = rotateVector(q, v);
        expect(hasNaN(r.x, r.y, r.z)).toBe(false);
        expect(hasNaN(...toMatrix(q))).toBe(false);
        const aa = toAxisAngle(q);
        expect(hasNaN(aa.angle, aa.axis.x, aa.axis.y, aa.axis.z)).toBe(false);
        for (const seq of ['XYZ', 'zxz'] as const) {
          expect(hasNaN(...toEuler(q, seq))).toBe(false);
          expect(Number.isNaN(gimbalLock(q, seq))).toBe(false);
        }
        expect(finiteQ(fromEuler([v.x, v.y, v.z], 'ZYX'))).toBe(true);
        expect(finiteQ(slerp(p, q, s))).toBe(true);
        expect(finiteQ(slerpShoemake(p, q, s))).toBe(true);
        expect(finiteQ(slerpPower(p, q, s))).toBe(true);
        expect(finiteQ(nlerp(p, q, s))).toBe(true);
        expect(finiteQ(lerp(p, q, s))).toBe(true);
      }),
      { numRuns: 2000 },
    );
  });
});
