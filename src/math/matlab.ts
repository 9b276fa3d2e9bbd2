/**
 * MATLAB functions used by the paper's §4.2.1 listing, reproduced with MathWorks' documented
 * semantics. Quaternions are `[w, x, y, z]` arrays (scalar first, as in the Aerospace Toolbox);
 * vectors are `[x, y, z]`.
 *
 * Conventions to keep in mind (see ERRATA.md, "The MATLAB example"):
 * - Aerospace Toolbox (`quatnormalize`, `quatmultiply`, `quatconj`, `quatinv`, `quatrotate`,
 *   `quatinterp`, `quat2dcm`) uses **passive** (frame) rotations: `quatrotate(q, r)` is
 *   `q⁻¹ [0 r] q`, and `quat2dcm(q)` is the transpose of the active rotation matrix.
 * - `quat2eul` is from the Robotics/Navigation Toolbox, which treats the same quaternion as an
 *   **active** (point) rotation with intrinsic angles; its ZYX angles of `q` are those of
 *   `R = Rz Ry Rx = toMatrix(q)`.
 */
import type { Quat, EulerSequence } from './types';
import { conjugate, inverse, multiply, normalize, quat, rotateVector } from './quat';
import { toMatrix } from './mat3';
import { toEuler } from './euler';
import { slerpPower, lerp } from './interp';

/** A quaternion as MATLAB writes it: `[w, x, y, z]`. */
export type QuatArray = readonly [number, number, number, number] | readonly number[];
/** A 3-vector `[x, y, z]`. */
export type Vec3Array = readonly [number, number, number] | readonly number[];

function toQuat(q: QuatArray, fn: string): Quat {
  if (q.length !== 4 || !q.every((v) => Number.isFinite(v))) {
    throw new RangeError(
      `${fn}: expected a quaternion [w x y z] of 4 finite numbers, got [${q.join(' ')}].`,
    );
  }
  return quat(q[0]!, q[1]!, q[2]!, q[3]!);
}

function toArray(q: Quat): [number, number, number, number] {
  return [q.w, q.x, q.y, q.z];
}

/** `quatnormalize(q)`: `q / |q|`. Example: `quatnormalize([1 0 1 0]) = [0.7071 0 0.7071 0]`. */
export function quatnormalize(q: QuatArray): [number, number, number, number] {
  return toArray(normalize(toQuat(q, 'quatnormalize')));
}

/**
 * `quatmultiply(q, r)`: the Hamilton product `q r` (Aerospace Toolbox, scalar first). With one
 * argument it is `q q`. Example: `quatmultiply([1 0 1 0], [1 0.5 0.5 0.75]) = [0.5 1.25 1.5 0.25]`.
 */
export function quatmultiply(q: QuatArray, r?: QuatArray): [number, number, number, number] {
  const a = toQuat(q, 'quatmultiply');
  return toArray(multiply(a, r === undefined ? a : toQuat(r, 'quatmultiply')));
}

/** `quatconj(q)`: `[w -x -y -z]`. */
export function quatconj(q: QuatArray): [number, number, number, number] {
  return toArray(conjugate(toQuat(q, 'quatconj')));
}

/** `quatinv(q)`: `q* / |q|²`. Example: `quatinv([1 0 1 0]) = [0.5 0 -0.5 0]`. */
export function quatinv(q: QuatArray): [number, number, number, number] {
  return toArray(inverse(toQuat(q, 'quatinv')));
}

/**
 * `quatrotate(q, r)`: the **passive** rotation of the vector `r` by `q`, i.e. the coordinates of `r`
 * in a frame turned by `q`: `n = q⁻¹ [0 r] q` (equivalently `quat2dcm(q) * r`). `q` is normalised
 * first, as MATLAB does. This turns the vector by **minus** the angle of `q` in the active sense.
 * Example (MathWorks): `quatrotate([1 0 1 0], [1 1 1]) = [-1 1 1]`.
 */
export function quatrotate(q: QuatArray, r: Vec3Array): [number, number, number] {
  if (r.length !== 3 || !r.every((v) => Number.isFinite(v))) {
    throw new RangeError(
      `quatrotate: expected a vector [x y z] of 3 finite numbers, got [${r.join(' ')}].`,
    );
  }
  const v = rotateVector(conjugate(normalize(toQuat(q, 'quatrotate'))), {
    x: r[0]!,
    y: r[1]!,
    z: r[2]!,
  });
  return [v.x, v.y, v.z];
}

/** The methods of {@link quatinterp}. */
export type QuatInterpMethod = 'slerp' | 'lerp' | 'nlerp';

/**
 * `quatinterp(p, q, f, method)`: interpolation between normalised quaternions `p` and `q` at
 * fraction `f ∈ [0, 1]` (Aerospace Toolbox):
 * - `'slerp'`: `p (p⁻¹ q)^f`, with no sign flip (so it takes the long arc when `p · q < 0`);
 * - `'lerp'`: `p (1 - f) + q f`, not normalised;
 * - `'nlerp'`: the lerp, normalised.
 * Example (MathWorks): `quatinterp([.7071 0 .7071 0], [-.7071 0 .7071 0], 0.5, 'slerp') = [0 0 1 0]`.
 */
export function quatinterp(
  p: QuatArray,
  q: QuatArray,
  f: number,
  method: QuatInterpMethod = 'slerp',
): [number, number, number, number] {
  const a = toQuat(p, 'quatinterp');
  const b = toQuat(q, 'quatinterp');
  if (!Number.isFinite(f))
    throw new RangeError('quatinterp: the fraction f must be a finite number in [0, 1].');
  switch (method) {
    case 'slerp':
      // p (p⁻¹ q)^f equals (q p⁻¹)^f p, the paper's Eq 6.
      return toArray(slerpPower(a, b, f));
    case 'lerp':
      return toArray(lerp(a, b, f));
    case 'nlerp':
      return toArray(normalize(lerp(a, b, f)));
    default:
      throw new RangeError(
        `quatinterp: unknown method "${String(method)}"; use 'slerp', 'lerp' or 'nlerp'.`,
      );
  }
}

/**
 * `quat2dcm(q)`: the direction cosine matrix, a **passive** transformation (inertial to body axes):
 * the transpose of the active rotation matrix. Returned as rows `[[r11 r12 r13], …]`. `q` is
 * normalised. Example (MathWorks): `quat2dcm([1 0 1 0]) = [0 0 -1; 0 1 0; 1 0 0]`.
 */
export function quat2dcm(
  q: QuatArray,
): [[number, number, number], [number, number, number], [number, number, number]] {
  const m = toMatrix(toQuat(q, 'quat2dcm'));
  return [
    [m[0], m[3], m[6]],
    [m[1], m[4], m[7]],
    [m[2], m[5], m[8]],
  ];
}

/** The sequences `quat2eul` accepts (Navigation Toolbox): the 12 intrinsic orders. */
export type Quat2EulSequence = Extract<EulerSequence, Uppercase<EulerSequence>>;

/**
 * `quat2eul(q, sequence = 'ZYX')` (Robotics/Navigation Toolbox): intrinsic Euler angles in radians,
 * `[angle about letter 1, letter 2, letter 3]`, of the rotation `q` (normalised first). Same as
 * {@link toEuler} with the uppercase sequence: the middle angle lies in `[-π/2, π/2]` (Tait–Bryan)
 * or `[0, π]` (proper Euler). Examples (MathWorks): `quat2eul([0.7071 0.7071 0 0]) = [0 0 1.5708]`;
 * `quat2eul([1 0 1 0]) = [0 π/2 0]`, exactly the ZYX gimbal lock.
 */
export function quat2eul(
  q: QuatArray,
  sequence: Quat2EulSequence = 'ZYX',
): [number, number, number] {
  if (sequence !== sequence.toUpperCase()) {
    throw new RangeError(`quat2eul: sequence "${sequence}" must be uppercase, such as 'ZYX'.`);
  }
  return toEuler(normalize(toQuat(q, 'quat2eul')), sequence);
}

/** What {@link replayPaperListing} returns. */
export interface PaperListingReplay {
  /** `quat2eul(q)` for `q = [1 0 1 0]`, ZYX, radians: `[0, π/2, 0]`. */
  readonly eul: [number, number, number];
  /** The rotated vector before the loop and after each iteration (`iterations + 1` entries). */
  readonly vectors: number[][];
  /** The last vector. */
  readonly final: number[];
  /** The step quaternion `qi`. */
  readonly step: [number, number, number, number];
}

/**
 * Replays the paper's §4.2.1 listing:
 * ```matlab
 * v = [1 .5 1]; p = [1 0 0 0]; q = [1 0 1 0];
 * pn = quatnormalize(p); qn = quatnormalize(q);
 * qi = quatinterp(pn, qn, 1/iterations, 'slerp');
 * r = quatrotate(p, v);
 * for i = 1:iterations, r = quatrotate(qi, r); end
 * eul = quat2eul(q)
 * ```
 * With MATLAB's passive `quatrotate` each step turns the vector by `-90°/iterations` about +y, so
 * it ends at `[-1 .5 1]`. `{ active: true }` uses the active rotation `qi r qi*` instead (the
 * paper's intent), ending at `[1 .5 -1]`. Every vector keeps `y = 0.5`.
 * @throws RangeError unless `iterations` is a positive integer.
 */
export function replayPaperListing(
  iterations: number,
  options: { active?: boolean } = {},
): PaperListingReplay {
  if (!Number.isInteger(iterations) || iterations < 1) {
    throw new RangeError(
      `replayPaperListing: iterations must be a positive whole number, got ${iterations}.`,
    );
  }
  const v = [1, 0.5, 1] as const;
  const p = [1, 0, 0, 0] as const;
  const q = [1, 0, 1, 0] as const;
  const pn = quatnormalize(p);
  const qn = quatnormalize(q);
  const qi = quatinterp(pn, qn, 1 / iterations, 'slerp');
  const turn = options.active
    ? (r: readonly number[]): number[] => {
        const o = rotateVector(normalize(quat(qi[0], qi[1], qi[2], qi[3])), {
          x: r[0]!,
          y: r[1]!,
          z: r[2]!,
        });
        return [o.x, o.y, o.z];
      }
    : (r: readonly number[]): number[] => quatrotate(qi, r);
  let r: number[] = options.active ? [...v] : quatrotate(p, v);
  const vectors: number[][] = [r];
  for (let i = 0; i < iterations; i++) {
    r = turn(r);
    vectors.push(r);
  }
  return { eul: quat2eul(q), vectors, final: r, step: qi };
}
