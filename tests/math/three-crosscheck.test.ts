/**
 * Cross-check against an independent implementation, three.js's Quaternion (x, y, z, w order),
 * wherever three.js is exact (away from its small-angle slerp branch and its gimbal-lock snapping).
 */
import fc from 'fast-check';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, it } from 'vitest';
import {
  dot,
  fromAxisAngle,
  fromEuler,
  fromMatrix,
  gimbalLock,
  inverse,
  multiply,
  normalize,
  rotateVector,
  slerp,
  toEuler,
  toMatrix,
  type EulerSequence,
  type Quat,
} from '../../src/math/index';
import { angle, anyVec3, fraction, nonZeroQuat, unitQuat, unitVec3 } from '../helpers/arbitraries';
import { assertBelow, assertQuat, assertRotation, assertVec3 } from '../helpers/quat-matchers';

const RUNS = 1000;
const toThree = (q: Quat) => new Quaternion(q.x, q.y, q.z, q.w);
const fromThree = (t: Quaternion): Quat => ({ w: t.w, x: t.x, y: t.y, z: t.z });
/** three.js's Euler orders are intrinsic: they match our uppercase sequences. */
const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;

describe('cross-check with three.js Quaternion', () => {
  it('multiply agrees with multiplyQuaternions', () => {
    fc.assert(
      fc.property(nonZeroQuat(), nonZeroQuat(), (p, q) => {
        assertQuat(
          multiply(p, q),
          fromThree(new Quaternion().multiplyQuaternions(toThree(p), toThree(q))),
          1e-12,
        );
      }),
      { numRuns: RUNS },
    );
  });

  it('rotateVector agrees with Vector3.applyQuaternion', () => {
    fc.assert(
      fc.property(unitQuat(), anyVec3(), (q, v) => {
        const t = new Vector3(v.x, v.y, v.z).applyQuaternion(toThree(q));
        assertVec3(rotateVector(q, v), [t.x, t.y, t.z], 1e-13);
      }),
      { numRuns: RUNS },
    );
  });

  it('toMatrix agrees with makeRotationFromQuaternion (three.js stores column-major)', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const e = new Matrix4().makeRotationFromQuaternion(toThree(q)).elements;
        const rowMajor = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
        toMatrix(q).forEach((v, i) => assertBelow(Math.abs(v - rowMajor[i]!), 1e-15 * 4));
      }),
      { numRuns: RUNS },
    );
  });

  it('fromMatrix agrees with setFromRotationMatrix on proper rotations', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = toMatrix(q);
        const t = new Quaternion().setFromRotationMatrix(
          new Matrix4().set(
            m[0],
            m[1],
            m[2],
            0,
            m[3],
            m[4],
            m[5],
            0,
            m[6],
            m[7],
            m[8],
            0,
            0,
            0,
            0,
            1,
          ),
        );
        assertRotation(fromMatrix(m), fromThree(t), 1e-14);
      }),
      { numRuns: RUNS },
    );
  });

  it('fromAxisAngle and inverse agree with setFromAxisAngle and invert', () => {
    fc.assert(
      fc.property(unitVec3(), angle, nonZeroQuat(), (u, theta, q) => {
        assertQuat(
          fromAxisAngle(u, theta),
          fromThree(new Quaternion().setFromAxisAngle(new Vector3(u.x, u.y, u.z), theta)),
          1e-15 * 4,
        );
        const unit = normalize(q);
        assertQuat(inverse(unit), fromThree(toThree(unit).invert()), 1e-15 * 4);
      }),
      { numRuns: RUNS },
    );
  });

  it.each(ORDERS.map((o) => [o]))('fromEuler(%s) agrees with setFromEuler', (order) => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        const t = new Quaternion().setFromEuler(
          new Euler(...anglesForThree(order, [a, b, c]), order),
        );
        assertRotation(fromEuler([a, b, c], order), fromThree(t), 1e-15 * 4);
      }),
      { numRuns: 300 },
    );
  });

  it.each(ORDERS.map((o) => [o]))(
    'toEuler(%s) agrees with Euler.setFromQuaternion away from gimbal lock',
    (order) => {
      fc.assert(
        fc.property(unitQuat(), (q) => {
          fc.pre(gimbalLock(q, order) > 1e-3);
          const e = new Euler().setFromQuaternion(toThree(q), order);
          const ours = toEuler(q, order);
          for (let i = 0; i < 3; i++) {
            // -π and π are the same angle.
            const d = ours[i]! - threeAngleFor(order, e, i);
            assertBelow(Math.abs(Math.atan2(Math.sin(d), Math.cos(d))), 1e-9);
          }
        }),
        { numRuns: 300 },
      );
    },
  );

  it('slerp agrees with three.js slerp where three.js uses the true formula (a·b < 0.9995)', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fraction, (a, b, t) => {
        fc.pre(Math.abs(dot(a, b)) < 0.9995);
        assertRotation(slerp(a, b, t), fromThree(toThree(a).slerp(toThree(b), t)), 1e-13);
      }),
      { numRuns: RUNS },
    );
  });
});

/** three.js's Euler takes (x, y, z) angles whatever the order; ours follow the letters. */
function anglesForThree(order: EulerSequence, angles: number[]): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < 3; i++) out['XYZ'.indexOf(order[i]!)] = angles[i]!;
  return out;
}

function threeAngleFor(order: EulerSequence, e: Euler, i: number): number {
  const axis = order[i]!;
  return axis === 'X' ? e.x : axis === 'Y' ? e.y : e.z;
}
