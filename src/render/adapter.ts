/**
 * The one place where the app's scalar-first quaternions `{ w, x, y, z }` (the paper's
 * `a + bi + cj + dk`) meet three.js's `(x, y, z, w)` order. Nothing else converts by hand.
 */
import * as THREE from 'three';

/** Structural quaternion, scalar first: `w + xi + yj + zk`. Compatible with src/math's Quat. */
export interface QuatLike {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** Structural 3-vector; `x, y, z` are the i, j, k components. */
export interface Vec3Like {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** `{ w, x, y, z }` -> THREE.Quaternion(x, y, z, w). Writes into `out` when given (no allocation). */
export function toThreeQuaternion(
  q: QuatLike,
  out: THREE.Quaternion = new THREE.Quaternion(),
): THREE.Quaternion {
  return out.set(q.x, q.y, q.z, q.w);
}

/** THREE.Quaternion -> `{ w, x, y, z }`. */
export function fromThreeQuaternion(q: THREE.Quaternion): {
  w: number;
  x: number;
  y: number;
  z: number;
} {
  return { w: q.w, x: q.x, y: q.y, z: q.z };
}

/** Vec3 -> THREE.Vector3. Writes into `out` when given. */
export function toThreeVector(
  v: Vec3Like,
  out: THREE.Vector3 = new THREE.Vector3(),
): THREE.Vector3 {
  return out.set(v.x, v.y, v.z);
}

/** THREE.Vector3 -> plain `{ x, y, z }`. */
export function fromThreeVector(v: THREE.Vector3): { x: number; y: number; z: number } {
  return { x: v.x, y: v.y, z: v.z };
}

/** A pure quaternion's vector part `xi + yj + zk` as a THREE.Vector3 (the scalar part is dropped). */
export function vectorPart(q: QuatLike, out: THREE.Vector3 = new THREE.Vector3()): THREE.Vector3 {
  return out.set(q.x, q.y, q.z);
}
