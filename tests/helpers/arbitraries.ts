/**
 * fast-check generators shared by the math property tests.
 */
import fc from 'fast-check';
import type { Quat, Vec3 } from '../../src/math/index';

const unitInterval = fc.double({ min: -1, max: 1, noNaN: true, noDefaultInfinity: true });

/** Any quaternion with components in [-m, m] (default 10). */
export function anyQuat(m = 10): fc.Arbitrary<Quat> {
  const c = fc.double({ min: -m, max: m, noNaN: true, noDefaultInfinity: true });
  return fc.tuple(c, c, c, c).map(([w, x, y, z]) => ({ w, x, y, z }));
}

/** A non-zero quaternion (norm at least 1e-3) with components in [-10, 10]. */
export function nonZeroQuat(): fc.Arbitrary<Quat> {
  return anyQuat().filter((q) => Math.hypot(q.w, q.x, q.y, q.z) > 1e-3);
}

/** A unit quaternion (a rotation), roughly uniform over the 3-sphere. */
export function unitQuat(): fc.Arbitrary<Quat> {
  return fc
    .tuple(unitInterval, unitInterval, unitInterval, unitInterval)
    .filter(([w, x, y, z]) => {
      const n = Math.hypot(w, x, y, z);
      return n > 0.1 && n <= 1;
    })
    .map(([w, x, y, z]) => {
      const n = Math.sqrt(w * w + x * x + y * y + z * z);
      return { w: w / n, x: x / n, y: y / n, z: z / n };
    });
}

/** A vector with components in [-m, m] (default 10). */
export function anyVec3(m = 10): fc.Arbitrary<Vec3> {
  const c = fc.double({ min: -m, max: m, noNaN: true, noDefaultInfinity: true });
  return fc.tuple(c, c, c).map(([x, y, z]) => ({ x, y, z }));
}

/** A unit vector. */
export function unitVec3(): fc.Arbitrary<Vec3> {
  return fc
    .tuple(unitInterval, unitInterval, unitInterval)
    .filter(([x, y, z]) => {
      const n = Math.hypot(x, y, z);
      return n > 0.1 && n <= 1;
    })
    .map(([x, y, z]) => {
      const n = Math.sqrt(x * x + y * y + z * z);
      return { x: x / n, y: y / n, z: z / n };
    });
}

/** An angle in [-π, π]. */
export const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

/** Interpolation parameter in [0, 1]. */
export const fraction = fc.double({ min: 0, max: 1, noNaN: true });
