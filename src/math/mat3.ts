/**
 * Rotation matrices (§3 of Turner 2017): 3×3, row-major, active (`v' = R v`).
 */
import type { Mat3, Quat, Vec3 } from './types';

/** A writable 9-number buffer that {@link toMatrix} can fill (e.g. `new Float64Array(9)`). */
export type Mat3Out = number[] | Float64Array | Float32Array;

/**
 * The rotation matrix of `q`, row-major and active, so that `R v = q v q*` for unit `q`. A non-unit
 * `q` is treated as the rotation `q / |q|` (the matrix is always orthogonal).
 *
 * With `out`, the 9 entries are written into it (no allocation) and `out` is returned; this is for
 * per-frame code, and equal to the allocating form entry for entry.
 * @throws RangeError for the zero quaternion.
 */
export function toMatrix(q: Quat): Mat3;
export function toMatrix<T extends Mat3Out>(q: Quat, out: T): T;
export function toMatrix(q: Quat, out?: Mat3Out): Mat3 | Mat3Out {
  const w = q.w;
  const x = q.x;
  const y = q.y;
  const z = q.z;
  const e = w * w + x * x + y * y + z * z - 1;
  // Kept small so that it inlines; anything but a unit quaternion takes the general path.
  if (!(e < 1e-9 && e > -1e-9)) return toMatrixGeneral(q, out);
  // 2 / |q|² = 2 (1 - e + e² …), and e² < 1e-18 here, so no division is needed.
  const s = 2 - 2 * e;
  const xs = x * s;
  const ys = y * s;
  const zs = z * s;
  const wx = w * xs;
  const wy = w * ys;
  const wz = w * zs;
  const xx = x * xs;
  const xy = x * ys;
  const xz = x * zs;
  const yy = y * ys;
  const yz = y * zs;
  const zz = z * zs;
  if (out === undefined) {
    return [
      1 - (yy + zz),
      xy - wz,
      xz + wy,
      xy + wz,
      1 - (xx + zz),
      yz - wx,
      xz - wy,
      yz + wx,
      1 - (xx + yy),
    ];
  }
  out[0] = 1 - (yy + zz);
  out[1] = xy - wz;
  out[2] = xz + wy;
  out[3] = xy + wz;
  out[4] = 1 - (xx + zz);
  out[5] = yz - wx;
  out[6] = xz - wy;
  out[7] = yz + wx;
  out[8] = 1 - (xx + yy);
  return out;
}

/** {@link toMatrix} for a quaternion that is not unit: divide by |q|², rescaling extreme magnitudes. */
function toMatrixGeneral(q: Quat, out?: Mat3Out): Mat3 | Mat3Out {
  let w = q.w;
  let x = q.x;
  let y = q.y;
  let z = q.z;
  let n2 = w * w + x * x + y * y + z * z;
  if (!(n2 > 1e-290 && n2 < 1e290)) {
    const m = Math.max(Math.abs(w), Math.abs(x), Math.abs(y), Math.abs(z));
    if (m === 0 || !Number.isFinite(m)) {
      throw new RangeError(
        'toMatrix: the quaternion must be non-zero and finite to describe a rotation; pass e.g. 1 + 0i + 0j + 0k.',
      );
    }
    w /= m;
    x /= m;
    y /= m;
    z /= m;
    n2 = w * w + x * x + y * y + z * z;
  }
  return fill(w, x, y, z, 2 / n2, out);
}

/** The matrix entries for `q = (w, x, y, z)` with `s = 2 / |q|²`, into `out` or a new array. */
function fill(
  w: number,
  x: number,
  y: number,
  z: number,
  s: number,
  out?: Mat3Out,
): Mat3 | Mat3Out {
  const xs = x * s;
  const ys = y * s;
  const zs = z * s;
  const wx = w * xs;
  const wy = w * ys;
  const wz = w * zs;
  const xx = x * xs;
  const xy = x * ys;
  const xz = x * zs;
  const yy = y * ys;
  const yz = y * zs;
  const zz = z * zs;
  if (out === undefined) {
    return [
      1 - (yy + zz),
      xy - wz,
      xz + wy,
      xy + wz,
      1 - (xx + zz),
      yz - wx,
      xz - wy,
      yz + wx,
      1 - (xx + yy),
    ];
  }
  out[0] = 1 - (yy + zz);
  out[1] = xy - wz;
  out[2] = xz + wy;
  out[3] = xy + wz;
  out[4] = 1 - (xx + zz);
  out[5] = yz - wx;
  out[6] = xz - wy;
  out[7] = yz + wx;
  out[8] = 1 - (xx + yy);
  return out;
}

/** `m v` for a row-major 3×3 matrix. */
export function applyMatrix(m: Mat3, v: Vec3): Vec3 {
  return {
    x: m[0] * v.x + m[1] * v.y + m[2] * v.z,
    y: m[3] * v.x + m[4] * v.y + m[5] * v.z,
    z: m[6] * v.x + m[7] * v.y + m[8] * v.z,
  };
}

/** The matrix product `a b` (apply `b` first). */
export function multiplyMatrices(a: Mat3, b: Mat3): Mat3 {
  const r: number[] = [];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      r.push(a[3 * i]! * b[j]! + a[3 * i + 1]! * b[3 + j]! + a[3 * i + 2]! * b[6 + j]!);
    }
  }
  return r as unknown as Mat3;
}

/** The transpose (for a rotation, its inverse). */
export function transpose(m: Mat3): Mat3 {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/** The determinant. */
export function determinant(m: ArrayLike<number>): number {
  const a = m[0]!,
    b = m[1]!,
    c = m[2]!,
    d = m[3]!,
    e = m[4]!,
    f = m[5]!,
    g = m[6]!,
    h = m[7]!,
    i = m[8]!;
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

/**
 * The singular values of `m`, largest first (all ≥ 0). The two larger come from the eigenvalues of
 * the symmetric `mᵀm` (closed form, Smith 1961); the smallest is `|det m| / (σ₁ σ₂)`, because near a
 * rank loss the smallest eigenvalue of `mᵀm` is σ₃², which rounding swamps below about 1e-8.
 */
export function singularValues(m: Mat3): [number, number, number] {
  // A = mᵀm, symmetric.
  const col = (j: number): [number, number, number] => [m[j]!, m[3 + j]!, m[6 + j]!];
  const c = [col(0), col(1), col(2)];
  const dotc = (i: number, j: number): number =>
    c[i]![0] * c[j]![0] + c[i]![1] * c[j]![1] + c[i]![2] * c[j]![2];
  const a00 = dotc(0, 0),
    a11 = dotc(1, 1),
    a22 = dotc(2, 2),
    a01 = dotc(0, 1),
    a02 = dotc(0, 2),
    a12 = dotc(1, 2);
  let l1: number, l2: number, l3: number;
  const p1 = a01 * a01 + a02 * a02 + a12 * a12;
  if (p1 === 0) {
    [l1, l2, l3] = [a00, a11, a22].sort((x, y) => y - x) as [number, number, number];
  } else {
    const q = (a00 + a11 + a22) / 3;
    const p2 = (a00 - q) ** 2 + (a11 - q) ** 2 + (a22 - q) ** 2 + 2 * p1;
    const p = Math.sqrt(p2 / 6);
    const b = [
      (a00 - q) / p,
      a01 / p,
      a02 / p,
      a01 / p,
      (a11 - q) / p,
      a12 / p,
      a02 / p,
      a12 / p,
      (a22 - q) / p,
    ];
    const r = Math.min(1, Math.max(-1, determinant(b) / 2));
    const phi = Math.acos(r) / 3;
    l1 = q + 2 * p * Math.cos(phi);
    l3 = q + 2 * p * Math.cos(phi + (2 * Math.PI) / 3);
    l2 = 3 * q - l1 - l3;
  }
  const s1 = Math.sqrt(Math.max(0, l1));
  const s2 = Math.sqrt(Math.max(0, l2));
  const s3 = s1 * s2 > 0 ? Math.abs(determinant(m)) / (s1 * s2) : Math.sqrt(Math.max(0, l3));
  return [s1, s2, Math.min(s2, s3)];
}

/**
 * How far `m` is from orthogonal: the largest entry of `|mᵀm − I|` (0 for a rotation or a
 * reflection). Typed matrices rounded to 4 decimals sit near 1e-4.
 */
export function orthogonalityError(m: Mat3 | readonly number[]): number {
  let err = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const g = m[i]! * m[j]! + m[3 + i]! * m[3 + j]! + m[6 + i]! * m[6 + j]!;
      err = Math.max(err, Math.abs(g - (i === j ? 1 : 0)));
    }
  }
  return err;
}

/**
 * How far a matrix may be from orthogonal (after removing a uniform scale) and still be accepted
 * by {@link fromMatrix}: `max |NᵀN - I|` entrywise, with `N = M / det(M)^(1/3)`.
 */
export const ORTHOGONALITY_TOLERANCE = 0.05;

/**
 * The unit quaternion (with `w ≥ 0`) of a rotation matrix (row-major, active).
 *
 * - A uniformly scaled rotation `s R` (s > 0, e.g. from an object's world matrix) gives the
 *   quaternion of `R`.
 * - A slightly non-orthogonal matrix (entrywise `|NᵀN - I| ≤ 0.05` after removing the scale, such as
 *   a rounded or drifted matrix) gives the **nearest** rotation in the Frobenius norm (its polar
 *   factor, by Higham's iteration), not whatever one formula happens to read off.
 * - Robust in every branch: it reads the quaternion off the largest of `1 + trace` and the three
 *   `1 + 2 m_ii - trace` (scipy's and Shepperd's choice), so trace near -1 and each branch switch
 *   keep full precision.
 *
 * @throws RangeError if `m` does not have 9 finite entries, or is not a rotation: `det ≤ 0`
 *   (a reflection or a singular matrix) or far from orthogonal (shear or non-uniform scale).
 */
export function fromMatrix(m: Mat3 | readonly number[]): Quat {
  if (m.length !== 9) {
    throw new RangeError(
      `fromMatrix: expected 9 numbers (a 3×3 matrix, row-major), got ${m.length}.`,
    );
  }
  for (let i = 0; i < 9; i++) {
    if (!Number.isFinite(m[i])) {
      throw new RangeError(
        `fromMatrix: entry ${i} (row ${Math.floor(i / 3) + 1}, column ${(i % 3) + 1}) is not a finite number.`,
      );
    }
  }
  const det = determinant(m);
  if (!(det > 0)) {
    throw new RangeError(
      `fromMatrix: the determinant is ${det}, so this is not a rotation (a rotation has det = +1; det ≤ 0 means a reflection or a collapsed axis). Check the signs of one row or column.`,
    );
  }
  const k = Math.cbrt(det);
  const a = new Float64Array(9);
  for (let i = 0; i < 9; i++) a[i] = m[i]! / k;
  // Orthogonality check on the scale-free matrix N = M / det^(1/3).
  let err = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const g = a[i]! * a[j]! + a[3 + i]! * a[3 + j]! + a[6 + i]! * a[6 + j]!;
      err = Math.max(err, Math.abs(g - (i === j ? 1 : 0)));
    }
  }
  if (err > ORTHOGONALITY_TOLERANCE) {
    throw new RangeError(
      `fromMatrix: the matrix is far from a rotation (its columns are off orthonormal by ${err.toPrecision(3)} after removing uniform scale). ` +
        'Remove shear or non-uniform scale first; a rotation matrix has orthonormal columns.',
    );
  }
  if (err > 1e-15) polarFactor(a);
  return quatFromOrthogonal(a);
}

/**
 * Replaces `a` (near-orthogonal, det > 0) in place by its orthogonal polar factor, the nearest
 * rotation in the Frobenius norm, with Newton's iteration `X ← (X + X⁻ᵀ) / 2` (quadratic
 * convergence; a handful of steps from a 5% error to machine precision).
 */
function polarFactor(a: Float64Array): void {
  for (let iter = 0; iter < 50; iter++) {
    const [a0, a1, a2, a3, a4, a5, a6, a7, a8] = a as unknown as number[] as [
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
    ];
    // Cofactor matrix C; X⁻ᵀ = C / det.
    const c0 = a4 * a8 - a5 * a7;
    const c1 = a5 * a6 - a3 * a8;
    const c2 = a3 * a7 - a4 * a6;
    const c3 = a2 * a7 - a1 * a8;
    const c4 = a0 * a8 - a2 * a6;
    const c5 = a1 * a6 - a0 * a7;
    const c6 = a1 * a5 - a2 * a4;
    const c7 = a2 * a3 - a0 * a5;
    const c8 = a0 * a4 - a1 * a3;
    const d = a0 * c0 + a1 * c1 + a2 * c2;
    const c = [c0, c1, c2, c3, c4, c5, c6, c7, c8];
    let change = 0;
    for (let i = 0; i < 9; i++) {
      const next = 0.5 * (a[i]! + c[i]! / d);
      change = Math.max(change, Math.abs(next - a[i]!));
      a[i] = next;
    }
    // Quadratic convergence: once a step moves < 1e-10, this iterate is within ~1e-20 of the limit.
    if (change < 1e-10) return;
  }
}

/** Quaternion of an orthogonal matrix with det +1, normalised, w ≥ 0. */
function quatFromOrthogonal(a: Float64Array): Quat {
  const m00 = a[0]!,
    m01 = a[1]!,
    m02 = a[2]!;
  const m10 = a[3]!,
    m11 = a[4]!,
    m12 = a[5]!;
  const m20 = a[6]!,
    m21 = a[7]!,
    m22 = a[8]!;
  const tr = m00 + m11 + m22;
  let w: number, x: number, y: number, z: number;
  // Each candidate is 4× one squared component; the largest is ≥ 1, so nothing cancels badly.
  if (tr >= m00 && tr >= m11 && tr >= m22) {
    w = 1 + tr;
    x = m21 - m12;
    y = m02 - m20;
    z = m10 - m01;
  } else if (m00 >= m11 && m00 >= m22) {
    x = 1 + m00 - m11 - m22;
    y = m01 + m10;
    z = m02 + m20;
    w = m21 - m12;
  } else if (m11 >= m22) {
    y = 1 + m11 - m00 - m22;
    x = m01 + m10;
    z = m12 + m21;
    w = m02 - m20;
  } else {
    z = 1 + m22 - m00 - m11;
    x = m02 + m20;
    y = m12 + m21;
    w = m10 - m01;
  }
  const n = Math.sqrt(w * w + x * x + y * y + z * z);
  const s = w < 0 ? -1 / n : 1 / n;
  return { w: w * s, x: x * s, y: y * s, z: z * s };
}
