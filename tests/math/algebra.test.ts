/**
 * Quaternion algebra (§2.1): the ring laws, norms, inverses, exp/log/pow and vector helpers.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  add,
  add3,
  angleBetween,
  conjugate,
  cross,
  dot,
  dot3,
  exp,
  identity,
  inverse,
  length,
  log,
  multiply,
  norm,
  normalize,
  normalize3,
  perpendicular3,
  pow,
  pure,
  quat,
  scale,
  scale3,
  sub,
  sub3,
  vec3,
  vectorPart,
  type Quat,
} from '../../src/math/index';
import { anyQuat, anyVec3, nonZeroQuat, unitQuat } from '../helpers/arbitraries';
import { assertAtMost, assertBelow, assertQuat, assertUnit } from '../helpers/quat-matchers';

const RUNS = 2000;
const n1 = (q: Quat) => Math.max(1, Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));

describe('Hamilton product', () => {
  it('follows i² = j² = k² = ijk = -1 and ij = k, jk = i, ki = j', () => {
    const i = quat(0, 1, 0, 0);
    const j = quat(0, 0, 1, 0);
    const k = quat(0, 0, 0, 1);
    const minusOne = quat(-1, 0, 0, 0);
    expect(multiply(i, i)).toBeQuat(minusOne, 0);
    expect(multiply(j, j)).toBeQuat(minusOne, 0);
    expect(multiply(k, k)).toBeQuat(minusOne, 0);
    expect(multiply(multiply(i, j), k)).toBeQuat(minusOne, 0);
    expect(multiply(i, j)).toBeQuat(k, 0);
    expect(multiply(j, k)).toBeQuat(i, 0);
    expect(multiply(k, i)).toBeQuat(j, 0);
    expect(multiply(j, i)).toBeQuat(scale(k, -1), 0);
  });

  it('is (a1a2 - v1·v2, a1 v2 + a2 v1 + v1 × v2) for any two quaternions (the corrected Eq 4)', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, q) => {
        const v1 = vectorPart(p);
        const v2 = vectorPart(q);
        const v = add3(add3(scale3(v2, p.w), scale3(v1, q.w)), cross(v1, v2));
        const expected = quat(p.w * q.w - dot3(v1, v2), v.x, v.y, v.z);
        assertQuat(multiply(p, q), expected, 1e-12 * n1(p) * n1(q));
      }),
      { numRuns: RUNS },
    );
  });

  it('is associative: (pq)r = p(qr)', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), anyQuat(), (p, q, r) => {
        const scaleOf = n1(p) * n1(q) * n1(r);
        assertQuat(multiply(multiply(p, q), r), multiply(p, multiply(q, r)), 1e-13 * scaleOf);
      }),
      { numRuns: RUNS },
    );
  });

  it('distributes over addition on both sides', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), anyQuat(), (p, q, r) => {
        const tol = 1e-13 * n1(p) * (n1(q) + n1(r));
        assertQuat(multiply(p, add(q, r)), add(multiply(p, q), multiply(p, r)), tol);
        assertQuat(multiply(add(q, r), p), add(multiply(q, p), multiply(r, p)), tol);
      }),
      { numRuns: RUNS },
    );
  });

  it('multiplies norms: |pq| = |p||q|', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, q) => {
        const lhs = norm(multiply(p, q));
        const rhs = norm(p) * norm(q);
        assertAtMost(Math.abs(lhs - rhs), 1e-14 * Math.max(1, rhs));
      }),
      { numRuns: RUNS },
    );
  });

  it('is not commutative in general but conjugation reverses it: (pq)* = q* p*', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, q) => {
        assertQuat(
          conjugate(multiply(p, q)),
          multiply(conjugate(q), conjugate(p)),
          1e-13 * n1(p) * n1(q),
        );
      }),
      { numRuns: RUNS },
    );
    expect(multiply(quat(0, 1, 0, 0), quat(0, 0, 1, 0))).not.toBeQuat(
      multiply(quat(0, 0, 1, 0), quat(0, 1, 0, 0)),
    );
  });
});

describe('norm, normalize and inverse', () => {
  it('gives q q⁻¹ = q⁻¹ q = 1 for every non-zero quaternion', () => {
    fc.assert(
      fc.property(nonZeroQuat(), (q) => {
        assertQuat(multiply(q, inverse(q)), identity, 1e-12);
        assertQuat(multiply(inverse(q), q), identity, 1e-12);
      }),
      { numRuns: RUNS },
    );
  });

  it('makes unit quaternions in the same direction', () => {
    fc.assert(
      fc.property(nonZeroQuat(), (q) => {
        const u = normalize(q);
        assertUnit(u, 4.5e-16);
        assertQuat(u, scale(q, 1 / norm(q)), 1e-15);
      }),
      { numRuns: RUNS },
    );
  });

  it('defines the dot product as S(p q*)', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, q) => {
        assertAtMost(Math.abs(dot(p, q) - multiply(p, conjugate(q)).w), 1e-13 * n1(p) * n1(q));
      }),
      { numRuns: RUNS },
    );
  });

  it('throws a RangeError naming the fix for the zero quaternion', () => {
    const zero = quat(0, 0, 0, 0);
    expect(() => normalize(zero)).toThrow(RangeError);
    expect(() => normalize(zero)).toThrow(/zero quaternion.*pass a non-zero quaternion/);
    expect(() => inverse(zero)).toThrow(RangeError);
    expect(() => inverse(zero)).toThrow(/no inverse/);
  });

  it('computes the inverse of huge and tiny quaternions without overflow or underflow', () => {
    const big = quat(3e200, 0, 4e200, 0);
    expect(inverse(big)).toBeQuat(quat(3 / 25 / 1e200, 0, -4 / 25 / 1e200, 0), 1e-215);
    const tiny = quat(0, 3e-200, 0, -4e-200);
    const inv = inverse(tiny);
    expect(inv.x / 1e200).toBeCloseTo(-3 / 25, 14);
    expect(inv.z / 1e200).toBeCloseTo(4 / 25, 14);
    expect(norm(big)).toBeCloseTo(5e200, -186);
    expect(norm(tiny) / 1e-200).toBeCloseTo(5, 14);
  });
});

describe('exp, log and pow', () => {
  it('maps a pure θu to the rotation quaternion cos θ + u sin θ', () => {
    const q = exp(pure(vec3(0, 0, 0.3)));
    expect(q).toBeQuat(quat(Math.cos(0.3), 0, 0, Math.sin(0.3)), 1e-16);
    expect(exp(quat(0, 0, 0, 0))).toBeQuat(identity, 0);
  });

  it('inverts: exp(log q) = q for every non-zero quaternion', () => {
    fc.assert(
      fc.property(nonZeroQuat(), (q) => {
        assertQuat(exp(log(q)), q, 1e-13 * n1(q));
      }),
      { numRuns: RUNS },
    );
  });

  it('takes the principal branch, with the vector part of log q of length at most π', () => {
    fc.assert(
      fc.property(nonZeroQuat(), (q) => {
        const l = log(q);
        assertAtMost(length(vectorPart(l)), Math.PI + 1e-15);
      }),
      { numRuns: RUNS },
    );
    // -1 has no unique axis; the documented choice is i.
    expect(log(quat(-1, 0, 0, 0))).toBeQuat(quat(0, Math.PI, 0, 0), 0);
  });

  it('agrees with exp(t log q) and with repeated multiplication', () => {
    fc.assert(
      fc.property(unitQuat(), fc.double({ min: -3, max: 3, noNaN: true }), (q, t) => {
        assertQuat(pow(q, t), exp(scale(log(q), t)), 1e-13);
      }),
      { numRuns: RUNS },
    );
    const q = normalize(quat(1, 2, -3, 0.5));
    expect(pow(q, 3)).toBeQuat(multiply(q, multiply(q, q)), 1e-14);
    expect(pow(q, -1)).toBeQuat(inverse(q), 1e-15);
    expect(pow(q, 0)).toBeQuat(identity, 0);
  });

  it('handles the zero quaternion: 0^t = 0 for t > 0, 0^0 = 1, and negative powers throw', () => {
    const zero = quat(0, 0, 0, 0);
    expect(pow(zero, 2)).toBeQuat(zero, 0);
    expect(pow(zero, 0)).toBeQuat(identity, 0);
    expect(() => pow(zero, -1)).toThrow(RangeError);
    expect(() => log(zero)).toThrow(RangeError);
  });

  it('never returns NaN for finite input, even where e^w overflows', () => {
    const e = exp(quat(800, 0, 0, 0));
    expect([e.x, e.y, e.z]).toEqual([0, 0, 0]);
    expect(e.w).toBe(Infinity);
    fc.assert(
      fc.property(anyQuat(50), (q) => {
        const r = exp(q);
        expect([r.w, r.x, r.y, r.z].some(Number.isNaN)).toBe(false);
      }),
      { numRuns: RUNS },
    );
  });
});

describe('vector helpers', () => {
  it('satisfy a × b ⟂ a, b and |a × b| = |a||b| sin∠(a, b)', () => {
    fc.assert(
      fc.property(anyVec3(), anyVec3(), (a, b) => {
        const c = cross(a, b);
        const scaleOf = Math.max(1, length(a) * length(b));
        assertAtMost(Math.abs(dot3(c, a)), 1e-12 * scaleOf * Math.max(1, length(a)));
        assertAtMost(Math.abs(dot3(c, b)), 1e-12 * scaleOf * Math.max(1, length(b)));
        assertAtMost(
          Math.abs(length(c) - length(a) * length(b) * Math.sin(angleBetween(a, b))),
          1e-12 * scaleOf,
        );
      }),
      { numRuns: RUNS },
    );
  });

  it('measures tiny angles between nearly parallel vectors accurately (atan2, not acos)', () => {
    const a = vec3(1, 0, 0);
    const b = vec3(1, 1e-10, 0);
    expect(Math.abs(angleBetween(a, b) - 1e-10)).toBeLessThan(1e-25);
    expect(angleBetween(a, scale3(a, -1))).toBe(Math.PI);
  });

  it('normalises huge and tiny vectors and rejects the zero vector with a clear message', () => {
    expect(normalize3(vec3(1e200, 0, 0))).toBeVec3([1, 0, 0], 0);
    expect(normalize3(vec3(0, 3e-200, 4e-200))).toBeVec3([0, 0.6, 0.8], 1e-16);
    expect(length(vec3(3e200, 4e200, 0))).toBeCloseTo(5e200, -186);
    expect(() => normalize3(vec3(0, 0, 0))).toThrow(/zero vector has no direction/);
  });

  it('gives a unit perpendicular for any non-zero vector', () => {
    fc.assert(
      fc.property(
        anyVec3().filter((v) => length(v) > 1e-6),
        (v) => {
          const p = perpendicular3(v);
          assertBelow(Math.abs(length(p) - 1), 1e-15);
          assertBelow(Math.abs(dot3(p, v)), 1e-14 * length(v));
        },
      ),
      { numRuns: RUNS },
    );
    expect(sub3(vec3(1, 2, 3), vec3(1, 2, 3))).toBeVec3([0, 0, 0], 0);
    expect(sub(quat(1, 2, 3, 4), quat(1, 2, 3, 4))).toBeQuat([0, 0, 0, 0], 0);
  });
});
