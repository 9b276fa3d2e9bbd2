/**
 * Euler angles (§3 and §4.1 of Turner 2017) in scipy's convention, for all 24 sequences.
 */
import { fromAxisAngle, rotateVector } from './quat';
import type { EulerAngles, EulerSequence, Mat3, Quat, Vec3 } from './types';

/** All 24 sequences: the 12 intrinsic (uppercase) then the 12 extrinsic (lowercase). */
export const EULER_SEQUENCES: readonly EulerSequence[] = Object.freeze([
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
  'XYX',
  'XZX',
  'YXY',
  'YZY',
  'ZXZ',
  'ZYZ',
  'xyz',
  'xzy',
  'yxz',
  'yzx',
  'zxy',
  'zyx',
  'xyx',
  'xzx',
  'yxy',
  'yzy',
  'zxz',
  'zyz',
] as EulerSequence[]);

interface ParsedSequence {
  /** Axis indices 0 = x, 1 = y, 2 = z, in the order of the letters. */
  readonly axes: readonly [number, number, number];
  readonly extrinsic: boolean;
  /** True for proper Euler (first axis = last axis). */
  readonly proper: boolean;
}

const parsed = new Map<string, ParsedSequence>();
for (const seq of EULER_SEQUENCES) {
  const idx = (ch: string): number => 'xyz'.indexOf(ch.toLowerCase());
  const axes = [idx(seq[0]!), idx(seq[1]!), idx(seq[2]!)] as const;
  parsed.set(seq, { axes, extrinsic: seq === seq.toLowerCase(), proper: axes[0] === axes[2] });
}

function parseSequence(seq: string): ParsedSequence {
  const p = parsed.get(seq);
  if (p === undefined) {
    throw new RangeError(
      `"${seq}" is not an Euler sequence: use three axis letters with no axis twice in a row, all uppercase (intrinsic, e.g. "ZYX") or all lowercase (extrinsic, e.g. "zyx").`,
    );
  }
  return p;
}

/** True when `seq` is one of the 24 sequences. */
export function isEulerSequence(seq: string): seq is EulerSequence {
  return parsed.has(seq);
}

/** True for Tait–Bryan (three distinct axes), false for proper Euler. */
export function isTaitBryan(seq: EulerSequence): boolean {
  return !parseSequence(seq).proper;
}

/**
 * The unit quaternion of three Euler angles (radians) in sequence `seq` (scipy's convention).
 * Intrinsic (uppercase) `ABC` is `q = q_A(angles[0]) q_B(angles[1]) q_C(angles[2])`, rotations
 * about the moving axes; extrinsic (lowercase) `abc` is `q = q_c(angles[2]) q_b(angles[1]) q_a(angles[0])`,
 * about the fixed axes. Intrinsic `XYZ` is three.js's `Euler` order `'XYZ'`.
 * @throws RangeError for an unknown sequence.
 */
export function fromEuler(
  angles: readonly [number, number, number] | readonly number[],
  seq: EulerSequence,
): Quat {
  const a0 = angles[0] ?? 0;
  const a1 = angles[1] ?? 0;
  const a2 = angles[2] ?? 0;
  // Small dispatcher so that the common case inlines.
  return seq === 'XYZ' ? fromEulerXYZ(a0, a1, a2) : fromEulerGeneric(a0, a1, a2, seq);
}

/** Intrinsic XYZ spelled out: `q_x(a) q_y(b) q_z(c)` (three.js's default order). */
function fromEulerXYZ(a0: number, a1: number, a2: number): Quat {
  const h0 = a0 / 2;
  const h1 = a1 / 2;
  const h2 = a2 / 2;
  const c1 = Math.cos(h0);
  const s1 = Math.sin(h0);
  const c2 = Math.cos(h1);
  const s2 = Math.sin(h1);
  const c3 = Math.cos(h2);
  const s3 = Math.sin(h2);
  const c1c2 = c1 * c2;
  const s1s2 = s1 * s2;
  const s1c2 = s1 * c2;
  const c1s2 = c1 * s2;
  return {
    w: c1c2 * c3 - s1s2 * s3,
    x: s1c2 * c3 + c1s2 * s3,
    y: c1s2 * c3 - s1c2 * s3,
    z: c1c2 * s3 + s1s2 * c3,
  };
}

function fromEulerGeneric(a0: number, a1: number, a2: number, seq: EulerSequence): Quat {
  const p = parseSequence(seq);
  // Extrinsic abc with angles (α, β, γ) is intrinsic cba with angles (γ, β, α).
  const [i, j, k] = p.axes;
  return p.extrinsic ? compose(k, a2, j, a1, i, a0) : compose(i, a0, j, a1, k, a2);
}

/** `q_i(α) q_j(β) q_k(γ)` for elementary rotations about axes i, j, k. */
function compose(i: number, a: number, j: number, b: number, k: number, c: number): Quat {
  const q: [number, number, number, number] = [0, 0, 0, 0]; // x, y, z, w
  q[3] = Math.cos(a / 2);
  q[i] = Math.sin(a / 2);
  rightMultiply(q, j, b);
  rightMultiply(q, k, c);
  return { w: q[3], x: q[0], y: q[1], z: q[2] };
}

/** q ← q (cos(θ/2) + e_axis sin(θ/2)). */
function rightMultiply(q: [number, number, number, number], axis: number, theta: number): void {
  const c = Math.cos(theta / 2);
  const s = Math.sin(theta / 2);
  const [x, y, z, w] = q;
  // (w, v)(c, s e) = (w c - s v·e, w s e + c v + s v × e)
  q[3] = w * c - s * q[axis]!;
  if (axis === 0) {
    q[0] = x * c + w * s;
    q[1] = y * c + z * s;
    q[2] = z * c - y * s;
  } else if (axis === 1) {
    q[0] = x * c - z * s;
    q[1] = y * c + w * s;
    q[2] = z * c + x * s;
  } else {
    q[0] = x * c + y * s;
    q[1] = y * c - x * s;
    q[2] = z * c + w * s;
  }
}

interface EulerCore {
  /** The middle angle before the Tait–Bryan shift, in [0, π]. */
  readonly raw: number;
  readonly halfSum: number;
  readonly halfDiff: number;
  readonly sign: number;
  readonly p: ParsedSequence;
}

function eulerCore(q: Quat, seq: EulerSequence): EulerCore {
  const p = parseSequence(seq);
  let w = q.w;
  const v = [q.x, q.y, q.z];
  // Only ratios matter below, but rescale extreme magnitudes so the squares stay finite.
  const m = Math.max(Math.abs(w), Math.abs(v[0]!), Math.abs(v[1]!), Math.abs(v[2]!));
  if (m === 0 || !Number.isFinite(m)) {
    throw new RangeError(
      'toEuler: the quaternion must be non-zero and finite to describe a rotation.',
    );
  }
  if (m > 1e100 || m < 1e-100) {
    w /= m;
    v[0]! /= m;
    v[1]! /= m;
    v[2]! /= m;
  }
  // Bernardes & Viollet (2022), as in scipy: the algorithm is stated for extrinsic sequences, so an
  // intrinsic one is read backwards.
  const [i, j, last] = p.extrinsic ? p.axes : [p.axes[2], p.axes[1], p.axes[0]];
  const k = p.proper ? 3 - i - j : last;
  const sign = ((i - j) * (j - k) * (k - i)) / 2;
  let a: number, b: number, c: number, d: number;
  if (p.proper) {
    a = w;
    b = v[i]!;
    c = v[j]!;
    d = v[k]! * sign;
  } else {
    a = w - v[j]!;
    b = v[i]! + v[k]! * sign;
    c = v[j]! + w;
    d = v[k]! * sign - v[i]!;
  }
  const raw = 2 * Math.atan2(Math.sqrt(c * c + d * d), Math.sqrt(a * a + b * b));
  return { raw, halfSum: Math.atan2(b, a), halfDiff: Math.atan2(d, c), sign, p };
}

function wrap(a: number): number {
  return a < -Math.PI ? a + 2 * Math.PI : a > Math.PI ? a - 2 * Math.PI : a;
}

/**
 * The Euler angles (radians) of the rotation `q` in sequence `seq`, so that
 * `fromEuler(toEuler(q, seq), seq) ≡ ±q`. `q` need not be unit.
 *
 * Ranges (scipy's): the middle angle lies in `[-π/2, π/2]` for Tait–Bryan sequences and `[0, π]`
 * for proper Euler; the first and third lie in `[-π, π]`.
 *
 * Uses the direct method of Bernardes & Viollet (2022), as scipy does, but with **no snapping**:
 * near gimbal lock it never forces an angle to zero, so the round trip stays within ~1e-15 of `±q`
 * at and arbitrarily near the singularity. Exactly at the lock the first and third angles are not
 * unique; the split returned is one valid choice (their sum or difference is what matters).
 * @throws RangeError for an unknown sequence or the zero quaternion.
 */
export function toEuler(q: Quat, seq: EulerSequence): EulerAngles {
  const { raw, halfSum, halfDiff, sign, p } = eulerCore(q, seq);
  const angles: EulerAngles = [0, raw, 0];
  const first = p.extrinsic ? 0 : 2;
  const third = p.extrinsic ? 2 : 0;
  angles[first] = wrap(halfSum - halfDiff);
  angles[third] = wrap(halfSum + halfDiff);
  if (!p.proper) {
    angles[third] = angles[third] * sign;
    angles[1] = raw - Math.PI / 2;
  }
  return angles;
}

/**
 * How close `q` is to gimbal lock in sequence `seq`: the angular distance (radians, in `[0, π/2]`)
 * of its middle Euler angle from the nearest singular value (±π/2 for Tait–Bryan, 0 or π for proper
 * Euler). 0 means locked: the first and third axes are aligned and one degree of freedom is lost.
 */
export function gimbalLock(q: Quat, seq: EulerSequence): number {
  const { raw } = eulerCore(q, seq);
  return Math.min(raw, Math.PI - raw);
}

/** The three axes of `seq` as unit vectors in the order of its letters, and its kind. */
export function sequenceAxes(seq: EulerSequence): {
  readonly axes: readonly [Vec3, Vec3, Vec3];
  readonly extrinsic: boolean;
  readonly proper: boolean;
} {
  const p = parseSequence(seq);
  const unit = (i: number): Vec3 => ({
    x: i === 0 ? 1 : 0,
    y: i === 1 ? 1 : 0,
    z: i === 2 ? 1 : 0,
  });
  return {
    axes: [unit(p.axes[0]), unit(p.axes[1]), unit(p.axes[2])],
    extrinsic: p.extrinsic,
    proper: p.proper,
  };
}

/**
 * The same rotation in the other convention: intrinsic `ABC` at angles `(a, b, c)` is extrinsic
 * `cba` at `(c, b, a)`, and back. Exact: the angles are only reordered.
 */
export function otherConvention(
  seq: EulerSequence,
  angles: readonly [number, number, number] | readonly number[],
): { seq: EulerSequence; angles: EulerAngles } {
  const p = parseSequence(seq);
  const reversed = `${seq[2]}${seq[1]}${seq[0]}`;
  const other = (p.extrinsic ? reversed.toUpperCase() : reversed.toLowerCase()) as EulerSequence;
  return { seq: other, angles: [angles[2] ?? 0, angles[1] ?? 0, angles[0] ?? 0] };
}

/**
 * The map from the rates of the three Euler angles to the angular velocity it causes, at `angles`
 * (radians) in `seq`, as a row-major 3×3 matrix: column k is the angular velocity (world frame,
 * radians per radian) of a unit rate of angle k alone, that is the axis angle k turns about at
 * this orientation.
 *
 * Intrinsic `ABC`: the columns are `e_A`, `R_A(a) e_B` and `R_A(a) R_B(b) e_C`. Extrinsic `abc`
 * (`R = R_c R_b R_a`): `R_c(c) R_b(b) e_a`, `R_c(c) e_b` and `e_c`. Its rank is 3 away from gimbal
 * lock and 2 at it, where two columns become parallel: one direction of turning is lost.
 */
export function eulerJacobian(
  angles: readonly [number, number, number] | readonly number[],
  seq: EulerSequence,
): Mat3 {
  const { axes, extrinsic } = sequenceAxes(seq);
  const [a0, a1, a2] = [angles[0] ?? 0, angles[1] ?? 0, angles[2] ?? 0];
  let c0: Vec3, c1: Vec3, c2: Vec3;
  if (extrinsic) {
    const outer = fromAxisAngle(axes[2], a2);
    c2 = axes[2];
    c1 = rotateVector(outer, axes[1]);
    c0 = rotateVector(outer, rotateVector(fromAxisAngle(axes[1], a1), axes[0]));
  } else {
    const first = fromAxisAngle(axes[0], a0);
    c0 = axes[0];
    c1 = rotateVector(first, axes[1]);
    c2 = rotateVector(first, rotateVector(fromAxisAngle(axes[1], a1), axes[2]));
  }
  return [c0.x, c1.x, c2.x, c0.y, c1.y, c2.y, c0.z, c1.z, c2.z];
}
