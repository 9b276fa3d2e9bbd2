/**
 * Quaternion algebra (§2.1 of Turner 2017) and the paper's forms for rotations (§2.2).
 *
 * Conventions: scalar first (`w + x i + y j + z k`), Hamilton product (`i j = k`), active rotations
 * (`v' = q v q*`), radians.
 */
import type { Quat, Vec3 } from './types';
import { length3 } from './vec3';

/** Builds the quaternion `w + x i + y j + z k`. */
export function quat(w: number, x: number, y: number, z: number): Quat {
  return { w, x, y, z };
}

/** The identity rotation `1 + 0i + 0j + 0k`. */
export const identity: Quat = Object.freeze({ w: 1, x: 0, y: 0, z: 0 });

/** `p + q`, componentwise. */
export function add(p: Quat, q: Quat): Quat {
  return { w: p.w + q.w, x: p.x + q.x, y: p.y + q.y, z: p.z + q.z };
}

/** `p - q`, componentwise. */
export function sub(p: Quat, q: Quat): Quat {
  return { w: p.w - q.w, x: p.x - q.x, y: p.y - q.y, z: p.z - q.z };
}

/** `s q` for a real scalar `s`. */
export function scale(q: Quat, s: number): Quat {
  return { w: q.w * s, x: q.x * s, y: q.y * s, z: q.z * s };
}

/** `-q`: the same rotation as `q`. */
export function negate(q: Quat): Quat {
  return { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
}

/**
 * The Hamilton product `p q` (`i² = j² = k² = ijk = -1`, so `i j = k`). Not commutative. As
 * rotations, `p q` applies `q` first, then `p`.
 */
export function multiply(p: Quat, q: Quat): Quat {
  const a = p.w;
  const b = p.x;
  const c = p.y;
  const d = p.z;
  const e = q.w;
  const f = q.x;
  const g = q.y;
  const h = q.z;
  const w = a * e - b * f - c * g - d * h;
  const x = a * f + b * e + c * h - d * g;
  const y = a * g - b * h + c * e + d * f;
  const z = a * h + b * g - c * f + d * e;
  // NaN from finite input means ∞ - ∞ (components beyond ~1e154): redo it rescaled. One sum
  // tests all four (it is NaN if any is, and only costs a rescale for a legitimately infinite one).
  const c0 = w + x + y + z;
  if (c0 !== c0) return multiplyRescaled(p, q);
  return { w, x, y, z };
}

/**
 * {@link multiply} computed as `((p/m)(q/n)) · m n`, so that intermediate products cannot overflow
 * into `∞ - ∞ = NaN`. The result may still be ±Infinity where the true value is.
 */
function multiplyRescaled(p: Quat, q: Quat): Quat {
  const m = maxAbs4(p);
  const n = maxAbs4(q);
  if (!Number.isFinite(m) || !Number.isFinite(n)) return nanQuat();
  if (m === 0 || n === 0) return { w: 0, x: 0, y: 0, z: 0 };
  const a = p.w / m;
  const b = p.x / m;
  const c = p.y / m;
  const d = p.z / m;
  const e = q.w / n;
  const f = q.x / n;
  const g = q.y / n;
  const h = q.z / n;
  const k = m * n;
  return {
    w: mulKeepZero(a * e - b * f - c * g - d * h, k),
    x: mulKeepZero(a * f + b * e + c * h - d * g, k),
    y: mulKeepZero(a * g - b * h + c * e + d * f, k),
    z: mulKeepZero(a * h + b * g - c * f + d * e, k),
  };
}

function nanQuat(): Quat {
  return { w: NaN, x: NaN, y: NaN, z: NaN };
}

/** The conjugate `q* = w - x i - y j - z k`; for a unit quaternion it is the inverse rotation. */
export function conjugate(q: Quat): Quat {
  return { w: q.w, x: -q.x, y: -q.y, z: -q.z };
}

/** `|w| + |x| + …` largest absolute component, for rescaling. */
function maxAbs4(q: Quat): number {
  return Math.max(Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));
}

/**
 * The norm `|q| = √(w² + x² + y² + z²) ≥ 0`, correct for huge (1e200) and tiny (1e-200) components,
 * where the naive sum of squares overflows or underflows.
 */
export function norm(q: Quat): number {
  const s = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (s > 1e-290 && s < 1e290) return Math.sqrt(s);
  const m = maxAbs4(q);
  if (m === 0 || !Number.isFinite(m)) return m;
  const w = q.w / m;
  const x = q.x / m;
  const y = q.y / m;
  const z = q.z / m;
  return m * Math.sqrt(w * w + x * x + y * y + z * z);
}

/** The squared norm `w² + x² + y² + z²` (overflows beyond ~1e154; use {@link norm} there). */
export function normSquared(q: Quat): number {
  return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}

/** The 4D dot product `p · q = S(p q*)`; for unit quaternions it is `cos Ω` of the arc between them. */
export function dot(p: Quat, q: Quat): number {
  const d = p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
  if (d === d) return d;
  // ∞ - ∞ from huge finite components: rescale.
  const m = maxAbs4(p);
  const n = maxAbs4(q);
  if (!Number.isFinite(m) || !Number.isFinite(n)) return NaN;
  const k = m * n;
  const s =
    (p.w / m) * (q.w / n) + (p.x / m) * (q.x / n) + (p.y / m) * (q.y / n) + (p.z / m) * (q.z / n);
  return mulKeepZero(s, k);
}

function zeroError(fn: string): RangeError {
  return new RangeError(
    `${fn}: the zero quaternion 0 + 0i + 0j + 0k has no ${fn === 'inverse' ? 'inverse' : 'direction'}; ` +
      'pass a non-zero quaternion such as 1 + 0i + 0j + 0k.',
  );
}

function finiteError(fn: string): RangeError {
  return new RangeError(
    `${fn}: the quaternion has an infinite or NaN component; pass finite numbers.`,
  );
}

function normalizeExtreme(q: Quat, fn: string): Quat {
  const m = maxAbs4(q);
  if (m === 0) throw zeroError(fn);
  if (!Number.isFinite(m)) throw finiteError(fn);
  // Rescale by the largest component first, so the squares neither overflow nor underflow.
  const w = q.w / m;
  const x = q.x / m;
  const y = q.y / m;
  const z = q.z / m;
  const n = Math.sqrt(w * w + x * x + y * y + z * z);
  return { w: w / n, x: x / n, y: y / n, z: z / n };
}

/**
 * The unit quaternion `q / |q|`. Correct for any finite non-zero magnitude, including 1e200 and
 * 1e-200 (where gl-matrix and three.js return zeros).
 * @throws RangeError for the zero quaternion or non-finite components.
 */
export function normalize(q: Quat): Quat {
  const s = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (s > 1e-290 && s < 1e290) {
    const n = Math.sqrt(s);
    return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
  }
  return normalizeExtreme(q, 'normalize');
}

/**
 * The multiplicative inverse `q⁻¹ = q* / |q|²`, so `q q⁻¹ = q⁻¹ q = 1`. Correct for huge and tiny
 * magnitudes (the result may overflow to ±Infinity only when `1/|q|` itself exceeds ~1.8e308).
 * @throws RangeError for the zero quaternion or non-finite components.
 */
export function inverse(q: Quat): Quat {
  const s = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (s > 1e-290 && s < 1e290) {
    return { w: q.w / s, x: -q.x / s, y: -q.y / s, z: -q.z / s };
  }
  const m = maxAbs4(q);
  if (m === 0) throw zeroError('inverse');
  if (!Number.isFinite(m)) throw finiteError('inverse');
  const w = q.w / m;
  const x = q.x / m;
  const y = q.y / m;
  const z = q.z / m;
  // q⁻¹ = (q/m)* / (|q/m|² m): divide in two steps so neither factor overflows.
  const k = w * w + x * x + y * y + z * z;
  return { w: w / k / m, x: -x / k / m, y: -y / k / m, z: -z / k / m };
}

/** Multiplies by `f` but keeps exact zeros, so `Infinity · 0` never becomes NaN. */
function mulKeepZero(v: number, f: number): number {
  return v === 0 ? 0 : v * f;
}

/**
 * The quaternion exponential `e^q = e^w (cos|v| + (v/|v|) sin|v|)`, with `v` the vector part.
 * For a pure `q = θu` (unit `u`) it is the rotation quaternion `cos θ + u sin θ`.
 */
export function exp(q: Quat): Quat {
  const t = length3(q.x, q.y, q.z);
  const ew = Math.exp(q.w);
  // sin t / t has full relative accuracy for every t > 0; only t = 0 needs the limit 1.
  const f = t === 0 ? ew : (ew * Math.sin(t)) / t;
  return {
    w: ew * Math.cos(t),
    x: mulKeepZero(q.x, f),
    y: mulKeepZero(q.y, f),
    z: mulKeepZero(q.z, f),
  };
}

/**
 * The principal logarithm `ln q = ln|q| + u θ`, where `q = |q|(cos θ + u sin θ)` and `θ ∈ [0, π]`
 * (see {@link toPolar}). For a negative real `q` (θ = π, axis undefined) it picks `u = i`.
 * For a unit quaternion the scalar part is 0 and `log q = u θ`, half the rotation vector.
 * @throws RangeError for the zero quaternion (ln 0 is -∞).
 */
export function log(q: Quat): Quat {
  const n = norm(q);
  if (n === 0) throw zeroError('log');
  if (!Number.isFinite(n)) throw finiteError('log');
  const r = length3(q.x, q.y, q.z);
  const lnN = Math.log(n);
  if (r === 0) {
    return q.w >= 0 ? { w: lnN, x: 0, y: 0, z: 0 } : { w: lnN, x: Math.PI, y: 0, z: 0 };
  }
  // atan2 keeps θ exact to the last bit for small angles, where acos(w/|q|) loses half the digits.
  const theta = Math.atan2(r, q.w);
  // θ / r overflows when r is subnormal, so scale the unit axis instead.
  const u = unitOf(q.x, q.y, q.z, r);
  return { w: lnN, x: u.x * theta, y: u.y * theta, z: u.z * theta };
}

/**
 * The real power `q^t = |q|^t (cos tθ + u sin tθ)` on the principal branch (θ ∈ [0, π], as in
 * {@link log}); equals `exp(t log q)`. For a unit quaternion it is the rotation about the same axis
 * by `t` times the angle. `0^t` is 0 for `t > 0` and 1 for `t = 0`.
 * @throws RangeError for the zero quaternion with `t < 0`.
 */
export function pow(q: Quat, t: number): Quat {
  const r = length3(q.x, q.y, q.z);
  const n = norm(q);
  if (n === 0) {
    if (t > 0) return { w: 0, x: 0, y: 0, z: 0 };
    if (t === 0) return { w: 1, x: 0, y: 0, z: 0 };
    throw new RangeError(
      'pow: the zero quaternion has no negative powers; use a non-zero quaternion or t ≥ 0.',
    );
  }
  const nt = n === 1 ? 1 : Math.pow(n, t);
  if (r === 0) {
    if (q.w > 0) return { w: nt, x: 0, y: 0, z: 0 };
    // Negative real: θ = π about the conventional axis i (the same choice as log).
    return { w: nt * Math.cos(t * Math.PI), x: nt * Math.sin(t * Math.PI), y: 0, z: 0 };
  }
  const theta = Math.atan2(r, q.w);
  const u = unitOf(q.x, q.y, q.z, r);
  // Keep exact zeros when |q|^t overflows, so ∞ · 0 never becomes NaN.
  const s = mulKeepZero(Math.sin(t * theta), nt);
  return {
    w: mulKeepZero(Math.cos(t * theta), nt),
    x: mulKeepZero(u.x, s),
    y: mulKeepZero(u.y, s),
    z: mulKeepZero(u.z, s),
  };
}

/** The pure quaternion `0 + v_x i + v_y j + v_z k` (the paper's embedding of a vector). */
export function pure(v: Vec3): Quat {
  return { w: 0, x: v.x, y: v.y, z: v.z };
}

/** The vector part `(x, y, z)` of `q` (the paper's `V(q)`). */
export function vectorPart(q: Quat): Vec3 {
  return { x: q.x, y: q.y, z: q.z };
}

/** The scalar part `w` of `q` (the paper's `S(q)`). */
export function scalarPart(q: Quat): number {
  return q.w;
}

/** The polar form of Thm 2.2.1. */
export interface PolarForm {
  /** `|q| ≥ 0`. */
  readonly norm: number;
  /** `θ ∈ [0, π]`. */
  readonly angle: number;
  /** Unit vector `u`; `(1, 0, 0)` by convention when `q` is real (θ = 0 or π) or zero. */
  readonly axis: Vec3;
}

/**
 * The polar form of Thm 2.2.1: `q = |q| (cos θ + u sin θ)` with `θ ∈ [0, π]` and `u` a unit vector.
 * Note θ is the **half** rotation angle when `q` is used as a rotation (`q v q*` turns by 2θ).
 * When the vector part is zero the axis is undefined and `(1, 0, 0)` is returned; the zero
 * quaternion gives `{ norm: 0, angle: 0, axis: (1, 0, 0) }`.
 */
export function toPolar(q: Quat): PolarForm {
  const n = norm(q);
  const r = length3(q.x, q.y, q.z);
  if (r === 0) {
    return { norm: n, angle: q.w < 0 ? Math.PI : 0, axis: { x: 1, y: 0, z: 0 } };
  }
  return {
    norm: n,
    angle: Math.atan2(r, q.w),
    axis: unitOf(q.x, q.y, q.z, r),
  };
}

/** `(x, y, z) / r` where `r` is its length, rescaling when `r` is extreme. */
function unitOf(x: number, y: number, z: number, r: number): Vec3 {
  if (r > 1e-150 && r < 1e150) return { x: x / r, y: y / r, z: z / r };
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  const a = x / m;
  const b = y / m;
  const c = z / m;
  const k = Math.sqrt(a * a + b * b + c * c);
  return { x: a / k, y: b / k, z: c / k };
}

/**
 * The rotation quaternion `cos(θ/2) + u sin(θ/2)` for a right-handed rotation by `angle` θ
 * (radians, any real) about `axis`. The axis need not be unit: it is normalised.
 * @throws RangeError if the axis is zero (or not finite).
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  const r = length3(axis.x, axis.y, axis.z);
  if (r === 0 || !Number.isFinite(r)) {
    throw new RangeError(
      'fromAxisAngle: the axis must be a non-zero, finite vector (it is normalised for you); pass e.g. vec3(0, 0, 1).',
    );
  }
  const u = unitOf(axis.x, axis.y, axis.z, r);
  const h = angle / 2;
  const s = Math.sin(h);
  return { w: Math.cos(h), x: u.x * s, y: u.y * s, z: u.z * s };
}

/**
 * The axis and angle of the rotation `q` (which need not be unit: only its direction matters).
 * `angle ∈ [0, π]` in radians and `axis` is unit, chosen so that `fromAxisAngle(axis, angle) ≡ ±q`.
 * The identity (and any real `q`) gives `axis (1, 0, 0)`, `angle 0`. Accurate for tiny angles
 * (uses `atan2`, not `acos`).
 * @throws RangeError for the zero quaternion.
 */
export function toAxisAngle(q: Quat): { axis: Vec3; angle: number } {
  const r = length3(q.x, q.y, q.z);
  if (r === 0) {
    if (q.w === 0) throw zeroError('toAxisAngle');
    return { axis: { x: 1, y: 0, z: 0 }, angle: 0 };
  }
  if (!Number.isFinite(r) || !Number.isFinite(q.w)) throw finiteError('toAxisAngle');
  const angle = 2 * Math.atan2(r, Math.abs(q.w));
  // q and -q are the same rotation: flip to w ≥ 0 so the angle stays in [0, π].
  const u = unitOf(q.x, q.y, q.z, r);
  return q.w < 0 ? { axis: { x: -u.x, y: -u.y, z: -u.z }, angle } : { axis: u, angle };
}

/**
 * The rotation angle of `q` as a rotation, `2 atan2(|v|, |w|) ∈ [0, π]` radians (so `q ≡ -q`).
 */
export function rotationAngle(q: Quat): number {
  return 2 * Math.atan2(length3(q.x, q.y, q.z), Math.abs(q.w));
}

/**
 * The angle in `[0, π]` of the rotation that takes `a` to `b` (the geodesic distance between two
 * orientations), `rotationAngle(b a⁻¹)`. Accurate for nearly equal rotations.
 */
export function angleBetweenRotations(a: Quat, b: Quat): number {
  return rotationAngle(multiply(b, conjugate(a)));
}

/**
 * The product `q v q*` (the paper's rotation of a vector, §2.2), returned as a vector. For a unit
 * `q` it is the right-handed rotation by `2θ` about `u` (Thm 2.2.2). For a non-unit `q` it is
 * computed literally, so it also scales by `|q|²`; normalise first for a pure rotation.
 */
export function rotateVector(q: Quat, v: Vec3): Vec3 {
  const w = q.w;
  const x = q.x;
  const y = q.y;
  const z = q.z;
  const vx = v.x;
  const vy = v.y;
  const vz = v.z;
  // q v q* = (w² - u·u) v + 2 (u·v) u + 2 w (u × v), exact for any q.
  const s = w * w - (x * x + y * y + z * z);
  const d = 2 * (x * vx + y * vy + z * vz);
  const c = 2 * w;
  const rx = s * vx + d * x + c * (y * vz - z * vy);
  const ry = s * vy + d * y + c * (z * vx - x * vz);
  const rz = s * vz + d * z + c * (x * vy - y * vx);
  const c0 = rx + ry + rz;
  if (c0 !== c0) return rotateRescaled(q, v);
  return { x: rx, y: ry, z: rz };
}

/** {@link rotateVector} for components so large that `∞ - ∞` appeared: rotate rescaled, then scale. */
function rotateRescaled(q: Quat, v: Vec3): Vec3 {
  const m = maxAbs4(q);
  const n = Math.max(Math.abs(v.x), Math.abs(v.y), Math.abs(v.z));
  if (!Number.isFinite(m) || !Number.isFinite(n)) return { x: NaN, y: NaN, z: NaN };
  if (m === 0 || n === 0) return { x: 0, y: 0, z: 0 };
  const r = rotateVector(
    { w: q.w / m, x: q.x / m, y: q.y / m, z: q.z / m },
    { x: v.x / n, y: v.y / n, z: v.z / n },
  );
  const k = m * m * n;
  return { x: mulKeepZero(r.x, k), y: mulKeepZero(r.y, k), z: mulKeepZero(r.z, k) };
}

/**
 * Batch form of {@link rotateVector}: rotates every `(x, y, z)` triple of `src` by `q v q*` into
 * `out` and returns `out`. `out` may be `src` (in place). Allocates nothing.
 * @throws RangeError if `src.length` is not a multiple of 3 or `out` is shorter than `src`.
 */
export function rotateVectors(q: Quat, src: Float64Array, out: Float64Array): Float64Array {
  const n = src.length;
  // The throw lives in its own function: inline, it slowed the loop below by half.
  if (n % 3 !== 0 || out.length < n) badBatch(n, out.length);
  const w = q.w;
  const x = q.x;
  const y = q.y;
  const z = q.z;
  const ww = w * w;
  const xx = x * x;
  const yy = y * y;
  const zz = z * z;
  const xy = 2 * x * y;
  const xz = 2 * x * z;
  const yz = 2 * y * z;
  const wx = 2 * w * x;
  const wy = 2 * w * y;
  const wz = 2 * w * z;
  const m00 = ww + xx - yy - zz;
  const m01 = xy - wz;
  const m02 = xz + wy;
  const m10 = xy + wz;
  const m11 = ww - xx + yy - zz;
  const m12 = yz - wx;
  const m20 = xz - wy;
  const m21 = yz + wx;
  const m22 = ww - xx - yy + zz;
  for (let i = 0; i < n; i += 3) {
    const vx = src[i]!;
    const vy = src[i + 1]!;
    const vz = src[i + 2]!;
    out[i] = m00 * vx + m01 * vy + m02 * vz;
    out[i + 1] = m10 * vx + m11 * vy + m12 * vz;
    out[i + 2] = m20 * vx + m21 * vy + m22 * vz;
  }
  return out;
}

function badBatch(n: number, outLength: number): never {
  throw new RangeError(
    `rotateVectors: src holds xyz triples, so its length must be a multiple of 3 (got ${n}), and out must be at least as long (got ${outLength}).`,
  );
}

/**
 * True when `a` and `b` are the same rotation within `tol`: `min(|a - b|, |a + b|) ≤ tol`.
 */
export function equalsRotation(a: Quat, b: Quat, tol = 1e-12): boolean {
  const m = Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
  const p = Math.hypot(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
  return Math.min(m, p) <= tol;
}
