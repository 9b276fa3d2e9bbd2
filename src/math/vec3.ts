/**
 * Vectors of R³: constructors and the helpers the lessons need. All functions are pure and return
 * new objects.
 */
import type { Vec3 } from './types';

/** Builds the vector `(x, y, z)`. */
export function vec3(x: number, y: number, z: number): Vec3 {
  return { x, y, z };
}

/** The zero vector `(0, 0, 0)`. */
export const zero3: Vec3 = Object.freeze({ x: 0, y: 0, z: 0 });
/** Unit vector along +x. */
export const xAxis: Vec3 = Object.freeze({ x: 1, y: 0, z: 0 });
/** Unit vector along +y. */
export const yAxis: Vec3 = Object.freeze({ x: 0, y: 1, z: 0 });
/** Unit vector along +z. */
export const zAxis: Vec3 = Object.freeze({ x: 0, y: 0, z: 1 });

/** `a + b`. */
export function add3(a: Vec3, b: Vec3): Vec3 {
  return { x: a.x + b.x, y: a.y + b.y, z: a.z + b.z };
}

/** `a - b`. */
export function sub3(a: Vec3, b: Vec3): Vec3 {
  return { x: a.x - b.x, y: a.y - b.y, z: a.z - b.z };
}

/** `s a` for a scalar `s`. */
export function scale3(a: Vec3, s: number): Vec3 {
  return { x: a.x * s, y: a.y * s, z: a.z * s };
}

/** `-a`. */
export function negate3(a: Vec3): Vec3 {
  return { x: -a.x, y: -a.y, z: -a.z };
}

/** The dot product `a · b`. */
export function dot3(a: Vec3, b: Vec3): number {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

/** The right-handed cross product `a × b` (so `x × y = z`). */
export function cross(a: Vec3, b: Vec3): Vec3 {
  return {
    x: a.y * b.z - a.z * b.y,
    y: a.z * b.x - a.x * b.z,
    z: a.x * b.y - a.y * b.x,
  };
}

/** Largest absolute component; used to rescale before squaring. */
function maxAbs3(x: number, y: number, z: number): number {
  return Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
}

/**
 * Euclidean length of `(x, y, z)`, correct for huge and tiny components (no overflow to Infinity,
 * no underflow to 0) without the cost of `Math.hypot` on ordinary input.
 * @internal
 */
export function length3(x: number, y: number, z: number): number {
  const s = x * x + y * y + z * z;
  // Squares of components beyond ~1e±150 overflow or lose everything to underflow: rescale first.
  if (s > 1e-290 && s < 1e290) return Math.sqrt(s);
  const m = maxAbs3(x, y, z);
  if (m === 0 || !Number.isFinite(m)) return m;
  const a = x / m;
  const b = y / m;
  const c = z / m;
  return m * Math.sqrt(a * a + b * b + c * c);
}

/** Euclidean length `|a| ≥ 0`, robust to huge and tiny components. */
export function length(a: Vec3): number {
  return length3(a.x, a.y, a.z);
}

/** Squared length `a · a` (may overflow for components beyond ~1e154). */
export function lengthSquared(a: Vec3): number {
  return a.x * a.x + a.y * a.y + a.z * a.z;
}

/** Distance `|a - b|`. */
export function distance3(a: Vec3, b: Vec3): number {
  return length3(a.x - b.x, a.y - b.y, a.z - b.z);
}

/**
 * The unit vector `a / |a|`, correct for huge and tiny magnitudes.
 * @throws RangeError for the zero vector (it has no direction) or a non-finite vector.
 */
export function normalize3(a: Vec3): Vec3 {
  const n = length3(a.x, a.y, a.z);
  if (n === 0) {
    throw new RangeError(
      'normalize3: the zero vector has no direction; pass a non-zero vector such as vec3(0, 0, 1).',
    );
  }
  if (!Number.isFinite(n)) {
    throw new RangeError(
      'normalize3: the vector has an infinite or NaN component; pass finite numbers.',
    );
  }
  // Divide the rescaled vector when the magnitude is extreme, so 1e200 and 1e-200 both work.
  const m = maxAbs3(a.x, a.y, a.z);
  if (m > 1e150 || m < 1e-150) {
    const x = a.x / m;
    const y = a.y / m;
    const z = a.z / m;
    const k = Math.sqrt(x * x + y * y + z * z);
    return { x: x / k, y: y / k, z: z / k };
  }
  return { x: a.x / n, y: a.y / n, z: a.z / n };
}

/**
 * The unsigned angle between `a` and `b`, in radians, in `[0, π]`. Uses `atan2(|a×b|, a·b)`, which
 * stays accurate for nearly parallel and nearly opposite vectors (unlike `acos`). Returns 0 if
 * either vector is zero.
 */
export function angleBetween(a: Vec3, b: Vec3): number {
  const c = cross(a, b);
  return Math.atan2(length3(c.x, c.y, c.z), dot3(a, b));
}

/** Linear interpolation `(1 - t) a + t b`; exact at `t = 0` and `t = 1`. */
export function lerp3(a: Vec3, b: Vec3, t: number): Vec3 {
  const s = 1 - t;
  return { x: s * a.x + t * b.x, y: s * a.y + t * b.y, z: s * a.z + t * b.z };
}

/** True when every component of `a` and `b` differs by at most `tol` (default 1e-12). */
export function equals3(a: Vec3, b: Vec3, tol = 1e-12): boolean {
  return Math.abs(a.x - b.x) <= tol && Math.abs(a.y - b.y) <= tol && Math.abs(a.z - b.z) <= tol;
}

/**
 * A unit vector perpendicular to `a` (any one; deterministic). Useful for degenerate cases such as
 * parallel vectors in a cross product.
 * @throws RangeError for the zero vector.
 */
export function perpendicular3(a: Vec3): Vec3 {
  const ax = Math.abs(a.x);
  const ay = Math.abs(a.y);
  const az = Math.abs(a.z);
  // Cross with the basis axis least aligned with a, so the result is never tiny.
  const b = ax <= ay && ax <= az ? xAxis : ay <= az ? yAxis : zAxis;
  return normalize3(cross(a, b));
}
