/**
 * Rotations (§2.2 and §3): q v q*, the polar form, axis–angle, matrices and the batch kernel.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  applyMatrix,
  determinant,
  fromAxisAngle,
  fromMatrix,
  identity,
  length,
  multiply,
  multiplyMatrices,
  normalize,
  pure,
  quat,
  rotateVector,
  rotateVectors,
  toAxisAngle,
  toMatrix,
  toPolar,
  vec3,
  vectorPart,
  conjugate,
  type Mat3,
  type Quat,
} from '../../src/math/index';
import { anyVec3, nonZeroQuat, unitQuat, unitVec3 } from '../helpers/arbitraries';
import {
  assertAtLeast,
  assertAtMost,
  assertBelow,
  assertQuat,
  assertRotation,
  assertVec3,
} from '../helpers/quat-matchers';

const RUNS = 2000;
const matrixDistance = (a: Mat3, b: Mat3) => Math.max(...a.map((v, i) => Math.abs(v - b[i]!)));

describe('rotateVector (q v q*)', () => {
  it('equals the literal product q [0 v] q* for any quaternion', () => {
    fc.assert(
      fc.property(nonZeroQuat(), anyVec3(), (q, v) => {
        const literal = vectorPart(multiply(multiply(q, pure(v)), conjugate(q)));
        const s =
          Math.max(1, q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z) * Math.max(1, length(v));
        assertVec3(rotateVector(q, v), literal, 1e-13 * s);
      }),
      { numRuns: RUNS },
    );
  });

  it('preserves length for unit quaternions', () => {
    fc.assert(
      fc.property(unitQuat(), anyVec3(), (q, v) => {
        assertAtMost(
          Math.abs(length(rotateVector(q, v)) - length(v)),
          1e-14 * Math.max(1, length(v)),
        );
      }),
      { numRuns: RUNS },
    );
  });

  it('turns right-handedly by 2θ about u for q = cos θ + u sin θ (Thm 2.2.2)', () => {
    // 90° about +z takes +x to +y.
    expect(rotateVector(fromAxisAngle(vec3(0, 0, 1), Math.PI / 2), vec3(1, 0, 0))).toBeVec3(
      [0, 1, 0],
      1e-15,
    );
    // 90° about +y takes +z to +x.
    expect(rotateVector(fromAxisAngle(vec3(0, 1, 0), Math.PI / 2), vec3(0, 0, 1))).toBeVec3(
      [1, 0, 0],
      1e-15,
    );
  });

  it('composes: rotating by pq is rotating by q then by p, and R(pq) = R(p) R(q)', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), anyVec3(), (p, q, v) => {
        assertVec3(
          rotateVector(multiply(p, q), v),
          rotateVector(p, rotateVector(q, v)),
          1e-13 * Math.max(1, length(v)),
        );
        assertBelow(
          matrixDistance(toMatrix(multiply(p, q)), multiplyMatrices(toMatrix(p), toMatrix(q))),
          1e-14,
        );
      }),
      { numRuns: RUNS },
    );
  });

  it('batch-rotates a Float64Array exactly like rotateVector, in place or not', () => {
    fc.assert(
      fc.property(unitQuat(), fc.array(anyVec3(), { minLength: 1, maxLength: 20 }), (q, vs) => {
        const src = Float64Array.from(vs.flatMap((v) => [v.x, v.y, v.z]));
        const out = rotateVectors(q, src, new Float64Array(src.length));
        vs.forEach((v, i) => {
          assertVec3([out[3 * i]!, out[3 * i + 1]!, out[3 * i + 2]!], rotateVector(q, v), 1e-13);
        });
        const copy = src.slice();
        expect(Array.from(rotateVectors(q, copy, copy))).toEqual(Array.from(out));
      }),
      { numRuns: 500 },
    );
    expect(() => rotateVectors(identity, new Float64Array(4), new Float64Array(4))).toThrow(
      /multiple of 3/,
    );
    expect(() => rotateVectors(identity, new Float64Array(6), new Float64Array(3))).toThrow(
      RangeError,
    );
  });
});

describe('polar form (Thm 2.2.1)', () => {
  it('rebuilds q = |q| (cos θ + u sin θ) with θ in [0, π] and u unit', () => {
    fc.assert(
      fc.property(nonZeroQuat(), (q) => {
        const { norm, angle, axis } = toPolar(q);
        assertAtLeast(angle, 0);
        assertAtMost(angle, Math.PI);
        assertBelow(Math.abs(length(axis) - 1), 1e-15);
        const s = norm * Math.sin(angle);
        assertQuat(
          quat(norm * Math.cos(angle), axis.x * s, axis.y * s, axis.z * s),
          q,
          1e-14 * Math.max(1, norm),
        );
      }),
      { numRuns: RUNS },
    );
  });

  it('uses the axis (1, 0, 0) for real quaternions and the zero quaternion', () => {
    expect(toPolar(quat(-2, 0, 0, 0))).toEqual({
      norm: 2,
      angle: Math.PI,
      axis: { x: 1, y: 0, z: 0 },
    });
    expect(toPolar(quat(0, 0, 0, 0))).toEqual({ norm: 0, angle: 0, axis: { x: 1, y: 0, z: 0 } });
  });
});

describe('axis–angle', () => {
  it('normalises the axis and rejects a zero axis with a RangeError naming the fix', () => {
    expect(fromAxisAngle(vec3(0, 0, 5), 1)).toBeQuat(fromAxisAngle(vec3(0, 0, 1), 1), 0);
    expect(() => fromAxisAngle(vec3(0, 0, 0), 1)).toThrow(RangeError);
    expect(() => fromAxisAngle(vec3(0, 0, 0), 1)).toThrow(/non-zero.*vec3\(0, 0, 1\)/);
  });

  it('reads the identity as axis (1, 0, 0) and angle 0', () => {
    expect(toAxisAngle(identity)).toEqual({ axis: { x: 1, y: 0, z: 0 }, angle: 0 });
    expect(() => toAxisAngle(quat(0, 0, 0, 0))).toThrow(RangeError);
  });

  it('round-trips: toAxisAngle(fromAxisAngle(u, θ)) = (u, θ) for θ in (0, π), and (-u, 2π - θ) for θ in (π, 2π)', () => {
    fc.assert(
      fc.property(
        unitVec3(),
        fc.double({ min: 1e-6, max: 2 * Math.PI - 1e-6, noNaN: true }),
        (u, theta) => {
          const { axis, angle } = toAxisAngle(fromAxisAngle(u, theta));
          if (theta <= Math.PI) {
            assertBelow(Math.abs(angle - theta), 1e-14);
            assertVec3(axis, u, 1e-9);
          } else {
            assertBelow(Math.abs(angle - (2 * Math.PI - theta)), 1e-14);
            assertVec3(axis, [-u.x, -u.y, -u.z], 1e-9);
          }
        },
      ),
      { numRuns: RUNS },
    );
  });

  it('round-trips every rotation: fromAxisAngle(toAxisAngle(q)) ≡ q, angle in [0, π]', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const { axis, angle } = toAxisAngle(q);
        assertAtLeast(angle, 0);
        assertAtMost(angle, Math.PI);
        assertRotation(fromAxisAngle(axis, angle), q, 1e-15 * 4);
      }),
      { numRuns: RUNS },
    );
  });

  it('keeps full precision for tiny angles', () => {
    const q = fromAxisAngle(vec3(1, 2, 3), 1e-12);
    const { angle, axis } = toAxisAngle(q);
    expect(Math.abs(angle - 1e-12)).toBeLessThan(1e-27);
    expect(axis).toBeVec3(normalizeVec([1, 2, 3]), 1e-15);
  });
});

function normalizeVec(a: number[]): number[] {
  const n = Math.hypot(...a);
  return a.map((v) => v / n);
}

/** Rotation about a unit axis by an angle, as an independent Rodrigues matrix. */
function rodrigues(u: { x: number; y: number; z: number }, theta: number): Mat3 {
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  const k = 1 - c;
  const { x, y, z } = u;
  return [
    c + x * x * k,
    x * y * k - z * s,
    x * z * k + y * s,
    y * x * k + z * s,
    c + y * y * k,
    y * z * k - x * s,
    z * x * k - y * s,
    z * y * k + x * s,
    c + z * z * k,
  ];
}

describe('matrices', () => {
  it("are row-major, active and equal to Rodrigues' formula", () => {
    fc.assert(
      fc.property(
        unitVec3(),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        (u, theta) => {
          assertBelow(
            matrixDistance(toMatrix(fromAxisAngle(u, theta)), rodrigues(u, theta)),
            1e-15 * 8,
          );
        },
      ),
      { numRuns: RUNS },
    );
    expect(toMatrix(fromAxisAngle(vec3(0, 0, 1), Math.PI / 2)).map((v) => Math.round(v))).toEqual([
      0, -1, 0, 1, 0, 0, 0, 0, 1,
    ]);
  });

  it('apply to vectors exactly as rotateVector does, with det +1', () => {
    fc.assert(
      fc.property(unitQuat(), anyVec3(), (q, v) => {
        assertVec3(applyMatrix(toMatrix(q), v), rotateVector(q, v), 1e-13);
        assertBelow(Math.abs(determinant(toMatrix(q)) - 1), 1e-14);
      }),
      { numRuns: RUNS },
    );
  });

  it('treat a non-unit quaternion as its direction and reject the zero quaternion', () => {
    fc.assert(
      fc.property(nonZeroQuat(), (q) => {
        assertBelow(matrixDistance(toMatrix(q), toMatrix(normalize(q))), 1e-15 * 8);
      }),
      { numRuns: RUNS },
    );
    expect(() => toMatrix(quat(0, 0, 0, 0))).toThrow(RangeError);
    expect(
      matrixDistance(toMatrix(quat(1e200, 0, 1e200, 0)), toMatrix(quat(1, 0, 1, 0))),
    ).toBeLessThan(1e-15);
  });

  it('round-trip: fromMatrix(toMatrix(q)) ≡ q for every rotation', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        assertRotation(fromMatrix(toMatrix(q)), q, 1e-15 * 4);
      }),
      { numRuns: RUNS },
    );
  });

  it('round-trip near a half turn (trace near -1), where naive formulas divide by ~0', () => {
    fc.assert(
      fc.property(unitVec3(), fc.double({ min: -1e-3, max: 1e-3, noNaN: true }), (u, eps) => {
        const q = fromAxisAngle(u, Math.PI + eps);
        assertRotation(fromMatrix(toMatrix(q)), q, 1e-15 * 4);
      }),
      { numRuns: RUNS },
    );
    expect(fromMatrix([1, 0, 0, 0, -1, 0, 0, 0, -1])).toBeRotation([0, 1, 0, 0], 0);
    expect(fromMatrix([-1, 0, 0, 0, 1, 0, 0, 0, -1])).toBeRotation([0, 0, 1, 0], 0);
    expect(fromMatrix([-1, 0, 0, 0, -1, 0, 0, 0, 1])).toBeRotation([0, 0, 0, 1], 0);
  });

  it('round-trip near each branch switch (trace ≈ a diagonal entry, or two diagonal entries equal)', () => {
    // Axes near (1,1,1)/√3 make all three diagonal entries equal; angles near 2π/3 and π/2 put the
    // trace level with them. Perturb around those points.
    const small = fc.double({ min: -1e-7, max: 1e-7, noNaN: true });
    fc.assert(
      fc.property(
        small,
        small,
        small,
        fc.constantFrom(Math.PI / 2, (2 * Math.PI) / 3, Math.PI),
        (a, b, c, theta) => {
          const q = fromAxisAngle(vec3(1 + a, 1 + b, 1 + c), theta + a);
          assertRotation(fromMatrix(toMatrix(q)), q, 1e-15 * 4);
          const q2 = fromAxisAngle(vec3(1 + a, 1 + b, c), theta + b);
          assertRotation(fromMatrix(toMatrix(q2)), q2, 1e-15 * 4);
        },
      ),
      { numRuns: RUNS },
    );
  });
});

export type { Quat };
