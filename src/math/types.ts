/**
 * Shared types of the quaternion module. Everything in `src/math` is plain numbers in, plain
 * numbers out: no classes, no mutation, no DOM.
 */

/**
 * A quaternion `w + x i + y j + z k`, scalar first, the paper's `a + b i + c j + d k`.
 * Values are immutable; every function returns a new object. A rotation is a unit quaternion,
 * and `q` and `-q` are the same rotation.
 */
export interface Quat {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** A vector of R³ (or the vector part of a quaternion). Immutable. */
export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/**
 * A 3×3 matrix as 9 numbers, **row-major** (`m[3 * row + col]`), acting **actively** on column
 * vectors: `v' = R v`.
 */
export type Mat3 = readonly [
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

/** Three Euler angles in radians; `angles[i]` belongs to letter `i` of the {@link EulerSequence}. */
export type EulerAngles = [number, number, number];

/** The six Tait–Bryan axis orders (three distinct axes). */
export type TaitBryanOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';
/** The six proper Euler axis orders (first axis repeated last). */
export type ProperEulerOrder = 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';

/**
 * An Euler axis sequence in scipy's convention: **uppercase is intrinsic** (each rotation about the
 * body's rotated axes, `R = R₁ R₂ R₃`), **lowercase is extrinsic** (about the fixed axes,
 * `R = R₃ R₂ R₁`). 12 orders × intrinsic/extrinsic = 24 sequences.
 */
export type EulerSequence =
  TaitBryanOrder | ProperEulerOrder | Lowercase<TaitBryanOrder> | Lowercase<ProperEulerOrder>;
