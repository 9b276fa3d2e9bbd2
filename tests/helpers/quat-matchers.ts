/**
 * Tolerance-aware matchers for the math module. Quaternions are compared **up to sign** (q ≡ -q,
 * the same rotation), as the reference README prescribes: `min(‖p - q‖, ‖p + q‖) < tol`.
 */
import type { Quat, Vec3 } from '../../src/math/index';

/** Anything that describes a quaternion: `{ w, x, y, z }` or `[w, x, y, z]`. */
export type QuatLike = Quat | readonly number[];
/** Anything that describes a vector: `{ x, y, z }` or `[x, y, z]`. */
export type Vec3Like = Vec3 | readonly number[];

export function asQuat(q: QuatLike): Quat {
  if (Array.isArray(q)) {
    const a = q as readonly number[];
    return { w: a[0]!, x: a[1]!, y: a[2]!, z: a[3]! };
  }
  return q as Quat;
}

export function asVec3(v: Vec3Like): Vec3 {
  if (Array.isArray(v)) {
    const a = v as readonly number[];
    return { x: a[0]!, y: a[1]!, z: a[2]! };
  }
  return v as Vec3;
}

const fmt = (q: Quat): string => `(${q.w}, ${q.x}, ${q.y}, ${q.z})`;

/** `min(‖p - q‖, ‖p + q‖)`: the distance between two quaternions as rotations. */
export function rotationDistance(p: QuatLike, q: QuatLike): number {
  const a = asQuat(p);
  const b = asQuat(q);
  const minus = Math.sqrt(
    (a.w - b.w) ** 2 + (a.x - b.x) ** 2 + (a.y - b.y) ** 2 + (a.z - b.z) ** 2,
  );
  const plus = Math.sqrt((a.w + b.w) ** 2 + (a.x + b.x) ** 2 + (a.y + b.y) ** 2 + (a.z + b.z) ** 2);
  return Math.min(minus, plus);
}

/** Largest componentwise difference `max |p_i - q_i|` (no sign freedom). */
export function quatDifference(p: QuatLike, q: QuatLike): number {
  const a = asQuat(p);
  const b = asQuat(q);
  return Math.max(
    Math.abs(a.w - b.w),
    Math.abs(a.x - b.x),
    Math.abs(a.y - b.y),
    Math.abs(a.z - b.z),
  );
}

interface MatcherResult {
  pass: boolean;
  message: () => string;
}

function isFiniteQuat(q: unknown): q is Quat {
  if (typeof q !== 'object' || q === null) return false;
  const r = q as Record<string, unknown>;
  return ['w', 'x', 'y', 'z'].every((k) => typeof r[k] === 'number' && Number.isFinite(r[k]));
}

export const quatMatchers = {
  /** `expect(q).toBeRotation(expected, tol = 1e-12)`: same rotation, up to sign. */
  toBeRotation(received: QuatLike, expected: QuatLike, tol = 1e-12): MatcherResult {
    const r = asQuat(received);
    const e = asQuat(expected);
    if (!isFiniteQuat(r)) {
      return {
        pass: false,
        message: () =>
          `expected a quaternion with finite w, x, y, z, got ${JSON.stringify(received)}`,
      };
    }
    const d = rotationDistance(r, e);
    return {
      pass: d <= tol,
      message: () =>
        `expected ${fmt(r)} ${d <= tol ? 'not ' : ''}to be the rotation ${fmt(e)} (up to sign) within ${tol}; distance ${d}`,
    };
  },
  /** `expect(q).toBeQuat(expected, tol = 1e-12)`: componentwise, no sign freedom. */
  toBeQuat(received: QuatLike, expected: QuatLike, tol = 1e-12): MatcherResult {
    const r = asQuat(received);
    const e = asQuat(expected);
    if (!isFiniteQuat(r)) {
      return {
        pass: false,
        message: () =>
          `expected a quaternion with finite w, x, y, z, got ${JSON.stringify(received)}`,
      };
    }
    const d = quatDifference(r, e);
    return {
      pass: d <= tol,
      message: () =>
        `expected ${fmt(r)} ${d <= tol ? 'not ' : ''}to equal ${fmt(e)} componentwise within ${tol}; max difference ${d}`,
    };
  },
  /** `expect(v).toBeVec3(expected, tol = 1e-12)`: componentwise. */
  toBeVec3(received: Vec3Like, expected: Vec3Like, tol = 1e-12): MatcherResult {
    const r = asVec3(received);
    const e = asVec3(expected);
    const d = Math.max(Math.abs(r.x - e.x), Math.abs(r.y - e.y), Math.abs(r.z - e.z));
    const ok = Number.isFinite(d) && d <= tol;
    return {
      pass: ok,
      message: () =>
        `expected (${r.x}, ${r.y}, ${r.z}) ${ok ? 'not ' : ''}to equal (${e.x}, ${e.y}, ${e.z}) within ${tol}; max difference ${d}`,
    };
  },
  /** `expect(q).toBeUnit(tol = 4e-16)`: `| |q| - 1 | ≤ tol`, measured as √(w² + x² + y² + z²). */
  toBeUnit(received: QuatLike, tol = 4e-16): MatcherResult {
    const q = asQuat(received);
    const n = Math.sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    const d = Math.abs(n - 1);
    const ok = Number.isFinite(d) && d <= tol;
    return {
      pass: ok,
      message: () =>
        `expected ${fmt(q)} ${ok ? 'not ' : ''}to have unit norm within ${tol}; |q| - 1 = ${n - 1}`,
    };
  },
};

interface QuatMatchers<R = unknown> {
  toBeRotation(expected: QuatLike, tol?: number): R;
  toBeQuat(expected: QuatLike, tol?: number): R;
  toBeVec3(expected: Vec3Like, tol?: number): R;
  toBeUnit(tol?: number): R;
}

declare module 'vitest' {
  // eslint-disable-next-line @typescript-eslint/no-explicit-any, @typescript-eslint/no-empty-object-type
  interface Matchers<T = any> extends QuatMatchers<T> {}
}

/**
 * Plain assertion functions with the same semantics as the matchers, for the inner loop of property
 * tests: thousands of cases run much faster without building an `expect` chain per check, and
 * fast-check still reports the shrunk counterexample with this message.
 */
function fail(message: string): never {
  throw new Error(message);
}

export function assertRotation(received: QuatLike, expected: QuatLike, tol = 1e-12): void {
  const r = quatMatchers.toBeRotation(received, expected, tol);
  if (!r.pass) fail(r.message());
}

export function assertQuat(received: QuatLike, expected: QuatLike, tol = 1e-12): void {
  const r = quatMatchers.toBeQuat(received, expected, tol);
  if (!r.pass) fail(r.message());
}

export function assertVec3(received: Vec3Like, expected: Vec3Like, tol = 1e-12): void {
  const r = quatMatchers.toBeVec3(received, expected, tol);
  if (!r.pass) fail(r.message());
}

export function assertUnit(received: QuatLike, tol = 4e-16): void {
  const r = quatMatchers.toBeUnit(received, tol);
  if (!r.pass) fail(r.message());
}

/** `actual ≤ bound` (and not NaN). */
export function assertAtMost(actual: number, bound: number, what = 'value'): void {
  if (!(actual <= bound)) fail(`expected ${what} ${actual} to be at most ${bound}`);
}

/** `actual < bound` (and not NaN). */
export function assertBelow(actual: number, bound: number, what = 'value'): void {
  if (!(actual < bound)) fail(`expected ${what} ${actual} to be below ${bound}`);
}

/** `actual ≥ bound` (and not NaN). */
export function assertAtLeast(actual: number, bound: number, what = 'value'): void {
  if (!(actual >= bound)) fail(`expected ${what} ${actual} to be at least ${bound}`);
}

/** `condition` holds. */
export function assertTrue(condition: boolean, what: string): void {
  if (!condition) fail(`expected ${what}`);
}
