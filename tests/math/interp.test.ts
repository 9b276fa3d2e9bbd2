/**
 * Interpolation (§4.2): slerp invariants, the paper's Eq 5 and Eq 6, lerp and nlerp.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  angleBetweenRotations,
  dot,
  fromAxisAngle,
  identity,
  lerp,
  multiply,
  negate,
  nlerp,
  normalize,
  quat,
  rotationAngle,
  slerp,
  slerpPower,
  slerpShoemake,
  vec3,
  conjugate,
  type Quat,
} from '../../src/math/index';
import { fraction, unitQuat } from '../helpers/arbitraries';
import {
  assertAtMost,
  assertBelow,
  assertQuat,
  assertRotation,
  assertUnit,
} from '../helpers/quat-matchers';

const RUNS = 1000;
const rotZ = (theta: number) => fromAxisAngle(vec3(0, 0, 1), theta);
/** Rotation angle measured independently of the code under test. */
const angleOf = (q: Quat) => 2 * Math.atan2(Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z), q.w);
/** An independent, textbook slerp (short arc, acos-based), for cross-checking at moderate angles. */
function textbookSlerp(a: Quat, b: Quat, t: number): Quat {
  let d = dot(a, b);
  let c = b;
  if (d < 0) {
    d = -d;
    c = negate(b);
  }
  const omega = Math.acos(Math.min(1, d));
  const s = Math.sin(omega);
  const ka = Math.sin((1 - t) * omega) / s;
  const kb = Math.sin(t * omega) / s;
  return quat(ka * a.w + kb * c.w, ka * a.x + kb * c.x, ka * a.y + kb * c.y, ka * a.z + kb * c.z);
}

describe('slerp', () => {
  it('turns slerp(identity, rotZ(θ), t) by exactly tθ (to 1e-15) with unit norm (to 4e-16), for θ from 1e-9 to π', () => {
    for (let e = -9; e <= Math.log10(Math.PI) + 1e-12; e += 0.125) {
      const theta = Math.min(Math.PI, 10 ** e);
      const b = rotZ(theta);
      for (let k = 1; k < 64; k++) {
        const t = k / 64;
        const r = slerp(identity, b, t);
        expect(Math.abs(angleOf(r) - t * theta)).toBeLessThanOrEqual(1e-15);
        expect(r).toBeUnit(4e-16);
      }
    }
  });

  it('is exact at the endpoints: slerp(a, b, 0) = a and slerp(a, b, 1) ≡ b', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (a, b) => {
        assertQuat(slerp(a, b, 0), a, 0);
        assertRotation(slerp(a, b, 1), b, 0);
      }),
      { numRuns: RUNS },
    );
  });

  it('is symmetric: slerp(a, b, t) ≡ slerp(b, a, 1 - t), so the midpoint is the same from both ends', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fraction, (a, b, t) => {
        assertRotation(slerp(a, b, 0.5), slerp(b, a, 0.5), 1e-15 * 4);
        assertRotation(slerp(a, b, t), slerp(b, a, 1 - t), 1e-14);
      }),
      { numRuns: RUNS },
    );
  });

  it('stays on the unit sphere', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fraction, (a, b, t) => {
        assertUnit(slerp(a, b, t), 4.5e-16);
      }),
      { numRuns: RUNS },
    );
  });

  it('moves at constant angular speed along the shortest arc', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fraction, (a, b, t) => {
        const total = angleBetweenRotations(a, b);
        const r = slerp(a, b, t);
        assertBelow(Math.abs(angleBetweenRotations(a, r) - t * total), 1e-13);
        assertBelow(Math.abs(angleBetweenRotations(r, b) - (1 - t) * total), 1e-13);
        assertAtMost(total, Math.PI);
      }),
      { numRuns: RUNS },
    );
  });

  it('agrees with an independent textbook slerp at moderate angles', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fraction, (a, b, t) => {
        fc.pre(Math.abs(dot(a, b)) < 0.999);
        assertRotation(slerp(a, b, t), textbookSlerp(a, b, t), 1e-12);
      }),
      { numRuns: RUNS },
    );
  });

  it('refuses a t that is not a finite number, rather than recursing for ever', () => {
    const a = fromAxisAngle({ x: 0, y: 0, z: 1 }, 0.3);
    const b = fromAxisAngle({ x: 1, y: 0, z: 0 }, 1.2);
    for (const t of [Number.NaN, Infinity, -Infinity])
      expect(() => slerp(a, b, t)).toThrow(/t must be a finite number/);
  });

  it('never returns NaN for b = a or b = -a', () => {
    fc.assert(
      fc.property(unitQuat(), fraction, (a, t) => {
        assertRotation(slerp(a, a, t), a, 1e-15 * 4);
        assertRotation(slerp(a, negate(a), t), a, 1e-15 * 4);
      }),
      { numRuns: RUNS },
    );
  });
});

describe("the paper's literal forms: Shoemake (Eq 5) and the power form (Eq 6)", () => {
  it('agree with each other for every pair of unit quaternions, including a · b < 0', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fraction, (a, b, t) => {
        fc.pre(Math.abs(dot(a, b)) < 0.9999);
        assertQuat(slerpShoemake(a, b, t), slerpPower(a, b, t), 1e-12);
      }),
      { numRuns: RUNS },
    );
  });

  it('equal shortest-path slerp when a · b ≥ 0', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fraction, (a, b, t) => {
        const c = dot(a, b) >= 0 ? b : negate(b);
        assertQuat(slerpShoemake(a, c, t), slerp(a, c, t), 1e-12);
        assertQuat(slerpPower(a, c, t), slerp(a, c, t), 1e-12);
      }),
      { numRuns: RUNS },
    );
  });

  it('take the long arc when a · b < 0: the rotation swept is 2π minus the shortest one', () => {
    const a = identity;
    const b = negate(rotZ(Math.PI / 2)); // the same rotation as rotZ(90°), but with a · b < 0
    expect(dot(a, b)).toBeLessThan(0);
    for (const t of [0.25, 0.5, 0.75]) {
      for (const r of [slerpShoemake(a, b, t), slerpPower(a, b, t)]) {
        // On the long arc the quaternion angle grows to 2π - π/2 = 3π/2: rotation by -t·3π/2 about z.
        expect(r).toBeRotation(rotZ(-t * ((3 * Math.PI) / 2)), 1e-15 * 4);
      }
      expect(slerp(a, b, t)).toBeRotation(rotZ((t * Math.PI) / 2), 1e-15 * 4);
    }
  });

  it('stay finite and accurate as Ω → 0, and at b = -a follow the path through i a', () => {
    fc.assert(
      fc.property(
        unitQuat(),
        fraction,
        fc.double({ min: 1e-300, max: 1e-6, noNaN: true }),
        (a, t, eps) => {
          const b = normalize(multiply(a, rotZ(eps)));
          const expected = normalize(multiply(a, rotZ(t * eps)));
          assertRotation(slerpShoemake(a, b, t), expected, 1e-15 * 4);
          assertRotation(slerpPower(a, b, t), expected, 1e-15 * 4);
          assertQuat(slerpShoemake(a, a, t), a, 1e-15);
        },
      ),
      { numRuns: RUNS },
    );
    const a = normalize(quat(0.3, -0.2, 0.9, 0.1));
    const ia = multiply(quat(0, 1, 0, 0), a);
    for (const t of [0, 0.3, 0.5, 1]) {
      const expected = quat(
        Math.cos(t * Math.PI) * a.w + Math.sin(t * Math.PI) * ia.w,
        Math.cos(t * Math.PI) * a.x + Math.sin(t * Math.PI) * ia.x,
        Math.cos(t * Math.PI) * a.y + Math.sin(t * Math.PI) * ia.y,
        Math.cos(t * Math.PI) * a.z + Math.sin(t * Math.PI) * ia.z,
      );
      expect(slerpShoemake(a, negate(a), t)).toBeQuat(expected, 1e-15 * 4);
      expect(slerpPower(a, negate(a), t)).toBeQuat(expected, 1e-15 * 4);
    }
  });
});

describe('lerp and nlerp', () => {
  it('lerp is the raw (1 - t) a + t b, exact at the ends and off the unit sphere in between', () => {
    const a = identity;
    const b = rotZ(Math.PI / 2);
    expect(lerp(a, b, 0)).toBeQuat(a, 0);
    expect(lerp(a, b, 1)).toBeQuat(b, 0);
    const mid = lerp(a, b, 0.5);
    expect(mid).toBeQuat([(1 + Math.SQRT1_2) / 2, 0, 0, Math.SQRT1_2 / 2], 1e-16);
    expect(Math.hypot(mid.w, mid.x, mid.y, mid.z)).toBeLessThan(0.93);
  });

  it("nlerp is unit and follows slerp's shortest path (same midpoint), though not at constant speed", () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fraction, (a, b, t) => {
        const r = nlerp(a, b, t);
        assertUnit(r, 4.5e-16);
        assertRotation(nlerp(a, b, 0.5), slerp(a, b, 0.5), 1e-14);
        // On the same great circle: between a and the short-arc b.
        const total = angleBetweenRotations(a, b);
        expect(angleBetweenRotations(a, r) + angleBetweenRotations(r, b)).toBeCloseTo(total, 12);
      }),
      { numRuns: RUNS },
    );
    const b = rotZ(2);
    expect(Math.abs(rotationAngle(nlerp(identity, b, 0.25)) - 0.5)).toBeGreaterThan(1e-3);
    expect(nlerp(identity, negate(identity), 0.5)).toBeRotation(identity, 0);
  });
});

export { conjugate };
