/**
 * The quaternion math module of Quaternion Lab: pure TypeScript, no DOM, no dependencies.
 *
 * Conventions everywhere: quaternions are scalar first `{ w, x, y, z }` (the paper's
 * `a + bi + cj + dk`), the product is Hamilton's (`ij = k`), rotations are active (`v' = q v q*`),
 * matrices are 3×3 row-major acting on column vectors, angles are radians, and Euler sequences
 * follow scipy (uppercase intrinsic, lowercase extrinsic).
 *
 * MATLAB-compatible helpers live in `./matlab` (imported separately).
 */
export type {
  Quat,
  Vec3,
  Mat3,
  EulerAngles,
  EulerSequence,
  TaitBryanOrder,
  ProperEulerOrder,
} from './types';

export {
  vec3,
  zero3,
  xAxis,
  yAxis,
  zAxis,
  add3,
  sub3,
  scale3,
  negate3,
  dot3,
  cross,
  length,
  lengthSquared,
  distance3,
  normalize3,
  angleBetween,
  lerp3,
  equals3,
  perpendicular3,
} from './vec3';

export {
  quat,
  identity,
  add,
  sub,
  scale,
  negate,
  multiply,
  conjugate,
  norm,
  normSquared,
  normalize,
  inverse,
  dot,
  exp,
  log,
  pow,
  pure,
  vectorPart,
  scalarPart,
  toPolar,
  fromAxisAngle,
  toAxisAngle,
  rotationAngle,
  angleBetweenRotations,
  rotateVector,
  rotateVectors,
  equalsRotation,
} from './quat';
export type { PolarForm } from './quat';

export {
  toMatrix,
  fromMatrix,
  applyMatrix,
  multiplyMatrices,
  transpose,
  determinant,
  singularValues,
  orthogonalityError,
  ORTHOGONALITY_TOLERANCE,
} from './mat3';
export type { Mat3Out } from './mat3';

export {
  fromEuler,
  toEuler,
  sequenceAxes,
  otherConvention,
  eulerJacobian,
  gimbalLock,
  EULER_SEQUENCES,
  isEulerSequence,
  isTaitBryan,
} from './euler';

export { slerp, slerpShoemake, slerpPower, lerp, nlerp } from './interp';

export { parseQuaternion } from './parse';
export type { ParseResult } from './parse';
