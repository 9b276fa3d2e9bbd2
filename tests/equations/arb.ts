/** fast-check generators for the equation tests (scene-sized numbers, as the sliders produce). */
import fc from 'fast-check';
import type { Quat, Vec3 } from '../../src/math';

const component = (m: number) =>
  fc.double({ min: -m, max: m, noNaN: true, noDefaultInfinity: true });

export const vec = (m = 5): fc.Arbitrary<Vec3> =>
  fc.tuple(component(m), component(m), component(m)).map(([x, y, z]) => ({ x, y, z }));

export const quatArb = (m = 5): fc.Arbitrary<Quat> =>
  fc
    .tuple(component(m), component(m), component(m), component(m))
    .map(([w, x, y, z]) => ({ w, x, y, z }));

export const nonZeroQuat = (m = 5): fc.Arbitrary<Quat> =>
  quatArb(m).filter((q) => Math.hypot(q.w, q.x, q.y, q.z) > 0.1);

export const unitVec = (): fc.Arbitrary<Vec3> =>
  vec(1)
    .filter((v) => Math.hypot(v.x, v.y, v.z) > 0.1)
    .map((v) => {
      const n = Math.hypot(v.x, v.y, v.z);
      return { x: v.x / n, y: v.y / n, z: v.z / n };
    });

export const unitQuatArb = (): fc.Arbitrary<Quat> =>
  quatArb(1)
    .filter((q) => Math.hypot(q.w, q.x, q.y, q.z) > 0.1)
    .map((q) => {
      const n = Math.hypot(q.w, q.x, q.y, q.z);
      return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
    });

export const angle = (): fc.Arbitrary<number> =>
  fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

export const RUNS = { numRuns: 300 };
