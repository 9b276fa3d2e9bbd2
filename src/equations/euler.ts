/**
 * Gimbal lock as both Euler lessons state it (§3.2, §4.1): one margin, and what it means for the
 * three angles.
 */
import { gimbalLock, type EulerSequence, type Quat } from '../math';

/**
 * Within this many degrees of the singular middle angle (±90° Tait–Bryan, 0° or 180° proper Euler)
 * the lessons call the gimbal locked: the status lines, the panels, the degrees-of-freedom meter
 * and the typed conversion all use this one margin.
 */
export const LOCK_MARGIN_DEG = 0.5;

/** True when `q` is within {@link LOCK_MARGIN_DEG} of gimbal lock in `seq`. */
export function isLocked(q: Quat, seq: EulerSequence): boolean {
  return (gimbalLock(q, seq) * 180) / Math.PI < LOCK_MARGIN_DEG;
}

/**
 * Which angles lose their meaning at the lock, for names `[first, middle, third]`: only the sum
 * (or the difference) of the first and third is fixed, so the split between them is arbitrary.
 */
export function lockedAnglesText(names: readonly [string, string, string]): string {
  const [a, b, c] = names;
  return `${b} is at gimbal lock (within ${LOCK_MARGIN_DEG}°), so ${a} and ${c} turn about the same axis: only their sum or difference is fixed, and ${c} could be anything.`;
}
