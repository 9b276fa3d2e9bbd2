/**
 * A typed rotation for the model: a rotation matrix (9 numbers, row by row) or a quaternion (4
 * numbers, w first, or `a + bi + cj + dk`), turned into the angles of the chosen sequence. Every
 * refusal says what is wrong and how to fix it; nothing reaches the lesson that is not a rotation.
 */
import { isLocked, lockedAnglesText } from '../../equations';
import {
  determinant,
  fromMatrix,
  normalize,
  orthogonalityError,
  parseQuaternion,
  quat,
  toEuler,
  type Quat,
} from '../../math';
import { DEG, angleNames, type Sequence } from './state';

/** A matrix this far from orthogonal (max |RᵀR − I|) is refused: 4 typed decimals sit near 1e-4. */
export const TYPED_ORTHOGONALITY = 2e-3;

export type TypedRotation =
  | { readonly ok: true; readonly q: Quat; readonly kind: 'matrix' | 'quaternion' }
  | { readonly ok: false; readonly message: string };

const fixed = (v: number, digits = 3): string => v.toFixed(digits).replace(/^-/, '\u2212');

/** Reads a matrix or a quaternion from what the student typed. */
export function parseRotation(text: string): TypedRotation {
  const trimmed = text.trim();
  if (trimmed === '')
    return {
      ok: false,
      message: 'Type 9 numbers (a rotation matrix, row by row) or 4 (a quaternion w, x, y, z).',
    };
  if (/[ijk]/i.test(trimmed)) {
    const parsed = parseQuaternion(trimmed);
    if (!parsed.ok) return { ok: false, message: parsed.error };
    return quaternionOf(parsed.value);
  }
  const tokens = trimmed
    .replace(/[[\]();]/g, ' ')
    .split(/[\s,]+/)
    .filter(Boolean);
  const values = tokens.map((t) => Number(t.replace('\u2212', '-')));
  const bad = tokens.findIndex((_, i) => !Number.isFinite(values[i]));
  if (bad >= 0)
    return {
      ok: false,
      message: `“${tokens[bad]}” is not a number: use digits, a point for decimals, and commas or spaces between the numbers.`,
    };
  if (values.length === 4)
    return quaternionOf(quat(values[0]!, values[1]!, values[2]!, values[3]!));
  if (values.length !== 9)
    return {
      ok: false,
      message: `This has ${values.length} number${values.length === 1 ? '' : 's'}: type 9 (a rotation matrix, row by row) or 4 (a quaternion w, x, y, z).`,
    };
  // Orthogonality first: a mirror is orthogonal with det R = −1, while a matrix that is not
  // orthogonal at all needs its entries fixed, whatever the sign of its determinant.
  const det = determinant(values);
  const error = orthogonalityError(values);
  if (error > TYPED_ORTHOGONALITY || det === 0)
    return {
      ok: false,
      message: `RᵀR differs from I by up to ${fixed(error, 4)}: the rows of a rotation matrix are unit length and at right angles. Check the entries, or type them to more decimals.`,
    };
  if (det < 0)
    return {
      ok: false,
      message: `det R = ${fixed(det)}: this matrix mirrors space, so it is not a rotation (a rotation has det R = +1). Change the sign of one row.`,
    };
  return { ok: true, q: fromMatrix(values), kind: 'matrix' };
}

function quaternionOf(q: Quat): TypedRotation {
  if (q.w === 0 && q.x === 0 && q.y === 0 && q.z === 0)
    return { ok: false, message: 'q = 0 is no rotation: type a quaternion that is not zero.' };
  return { ok: true, q: normalize(q), kind: 'quaternion' };
}

/**
 * The angles (degrees, to 2 decimals as the link keeps them) of `q` in `seq`, and at gimbal lock a
 * note that says which angle is arbitrary.
 */
export function anglesFromRotation(
  q: Quat,
  seq: Sequence,
): { angles: [number, number, number]; note: string | null } {
  const angles = toEuler(q, seq).map((a) => Number((a / DEG).toFixed(2)) || 0) as [
    number,
    number,
    number,
  ];
  return { angles, note: isLocked(q, seq) ? lockedAnglesText(angleNames(seq)) : null };
}
