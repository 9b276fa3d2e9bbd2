/**
 * Residuals and check results. A check compares two sides that were evaluated *independently*
 * (one side with the math module, the other from the equation's own formula), so it can fail.
 */
import type { Mat3, Quat, Vec3 } from '../math';
import type { Check } from './types';

/**
 * Default tolerance. Panel numbers are of order 1 and every side is a handful of float operations,
 * so a correct identity leaves a residual of order 1e-16; misprints miss by order 1.
 */
export const TOLERANCE = 1e-9;

/** A check from a residual: holds when `residual ≤ tolerance · max(1, scale)`. NaN counts as failing. */
export function checkResidual(residual: number, scale = 1, tolerance = TOLERANCE): Check {
  const tol = tolerance * Math.max(1, Number.isFinite(scale) ? scale : 1);
  const holds = Number.isFinite(residual) && residual <= tol;
  return {
    status: holds ? 'holds' : 'fails',
    residual: Number.isFinite(residual) ? residual : Infinity,
    tolerance: tol,
  };
}

/** The equation does not apply to these numbers (a precondition fails). */
export function notApplicable(reason: string): Check {
  return { status: 'undefined', residual: Number.NaN, tolerance: TOLERANCE, reason };
}

/** The worse of several checks: any `fails` wins, then `undefined`, with the largest residual. */
export function worst(...checks: readonly Check[]): Check {
  let out: Check | undefined;
  for (const c of checks) {
    if (!out) out = c;
    else if (rank(c) > rank(out) || (rank(c) === rank(out) && c.residual > out.residual)) out = c;
  }
  return out ?? checkResidual(0);
}

function rank(c: Check): number {
  return c.status === 'fails' ? 2 : c.status === 'undefined' ? 1 : 0;
}

export function quatDistance(a: Quat, b: Quat): number {
  return Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
}

/** Distance between rotations given as quaternions, up to sign (q and −q are the same rotation). */
export function rotationDistance(a: Quat, b: Quat): number {
  return Math.min(quatDistance(a, b), Math.hypot(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z));
}

export function vecDistance(a: Vec3, b: Vec3): number {
  return Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);
}

/** Frobenius norm of a − b. */
export function matDistance(a: Mat3 | readonly number[], b: Mat3 | readonly number[]): number {
  let s = 0;
  for (let i = 0; i < 9; i++) {
    const d = (a[i] ?? Number.NaN) - (b[i] ?? Number.NaN);
    s += d * d;
  }
  return Math.sqrt(s);
}

export function quatScale(...qs: readonly Quat[]): number {
  let m = 0;
  for (const q of qs) m = Math.max(m, Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));
  return m;
}

export function vecScale(...vs: readonly Vec3[]): number {
  let m = 0;
  for (const v of vs) m = Math.max(m, Math.abs(v.x), Math.abs(v.y), Math.abs(v.z));
  return m;
}
