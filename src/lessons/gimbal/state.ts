/**
 * The gimbal lesson's state (§4.1) and its URL schema: the three ring angles of a gimbal whose
 * outer ring turns about x (α), middle ring about the outer ring's y′ (β) and inner ring about the
 * middle ring's z″ (γ). That is intrinsic X-Y′-Z″, scipy "XYZ": R = R_x(α) R_y(β) R_z(γ) (E10).
 *
 * URL params (LESSON_PARAMS in src/equations/errata.ts): `alpha`, `beta`, `gamma` in degrees,
 * `fly` (quaternion mode), and the panels' own `eq` / `printed`.
 */
import { LOCK_MARGIN_DEG } from '../../equations';
import {
  eulerJacobian,
  fromAxisAngle,
  fromEuler,
  gimbalLock,
  rotateVector,
  singularValues,
  toEuler,
} from '../../math';
import type { EulerAngles, Quat, Vec3 } from '../../math';
import { boolParam, numberParam } from '../../ui/url-state';

const angle = (value: number) => numberParam({ default: value, min: -180, max: 180, digits: 2 });

export const schema = {
  /** Outer ring, about x (roll), degrees. */
  alpha: angle(20),
  /** Middle ring, about y′ (pitch), degrees; ±90° is gimbal lock. */
  beta: angle(30),
  /** Inner ring, about z″ (yaw), degrees. */
  gamma: angle(40),
  /** Quaternion mode: fly by body-frame increments; the rings follow the angles read back. */
  fly: boolParam(false),
};

export interface GimbalState {
  readonly alpha: number;
  readonly beta: number;
  readonly gamma: number;
  /** Quaternion mode (absent: off). */
  readonly fly?: boolean;
}

export const DEG = Math.PI / 180;
export const SEQ = 'XYZ' as const;

/** The ring angles in radians, (α, β, γ). */
export function anglesOf(s: GimbalState): [number, number, number] {
  return [s.alpha * DEG, s.beta * DEG, s.gamma * DEG];
}

/** The orientation of the model in the middle: `fromEuler([α, β, γ], 'XYZ')`. */
export function orientationOf(s: GimbalState): Quat {
  return fromEuler(anglesOf(s), SEQ);
}

/** Distance from gimbal lock, degrees in [0, 90]: 0 means the inner and outer axes are aligned. */
export function lockDistance(s: GimbalState): number {
  return gimbalLock(orientationOf(s), SEQ) / DEG;
}

/**
 * Below this distance from lock (degrees) the lesson calls the gimbal locked: the status, the
 * panels and the degrees-of-freedom meter all use this one margin (src/equations/euler.ts).
 */
export const LOCKED_BELOW = LOCK_MARGIN_DEG;
/** Below this (degrees) it warns that the gimbal is close to lock. */
export const NEAR_BELOW = 15;

/** `(a + 180) mod 360 − 180`, in (−180, 180]. */
export function wrapDegrees(a: number): number {
  const w = ((((a + 180) % 360) + 360) % 360) - 180;
  return w === -180 ? 180 : w;
}

function distance(a: readonly number[], b: readonly number[]): number {
  let s = 0;
  for (let i = 0; i < 3; i++) s += Math.abs(wrapDegrees((a[i] ?? 0) - (b[i] ?? 0)));
  return s;
}

/**
 * The ring angles (degrees) that give orientation `q` and are closest to `previous`: what the
 * gimbal's motors must do to follow `q`. Each orientation has two angle sets, (α, β, γ) and
 * (α + 180°, 180° − β, γ + 180°); at lock only α + γ is fixed, and α is kept where it was.
 */
export function followAngles(
  q: Quat,
  previous: readonly [number, number, number],
): [number, number, number] {
  const raw: EulerAngles = toEuler(q, SEQ);
  const [a, b, g] = raw.map((r) => r / DEG) as [number, number, number];
  if (Math.abs(Math.abs(b) - 90) < 1e-7) {
    // Exactly locked: α and γ turn about one axis, so only their sum (β = 90°) or difference
    // (β = −90°) is fixed. (The tolerance is rounding's, not the lesson's lock margin: within the
    // margin the angles are still determined, only badly.)
    const keep = previous[0];
    const sign = b > 0 ? 1 : -1;
    const combo = b > 0 ? a + g : g - a;
    return [keep, b, wrapDegrees(combo - sign * keep)];
  }
  const one: [number, number, number] = [wrapDegrees(a), b, wrapDegrees(g)];
  const two: [number, number, number] = [
    wrapDegrees(a + 180),
    wrapDegrees(180 - b),
    wrapDegrees(g + 180),
  ];
  return distance(one, previous) <= distance(two, previous) ? one : two;
}

/**
 * The world direction no ring can turn about at lock: perpendicular to the outer axle (x) and the
 * middle axle (R_x(α) y), i.e. R_x(α) z. At β = ±90° the inner axle is along x as well.
 */
export function lostAxisOf(s: GimbalState): Vec3 {
  return rotateVector(fromAxisAngle({ x: 1, y: 0, z: 0 }, s.alpha * DEG), { x: 0, y: 0, z: 1 });
}

/**
 * The degrees of freedom the three rings give at `s`: the rank of the map from the three angle
 * rates to the airplane's angular velocity (its 3×3 Jacobian, from the math module), counted
 * from its smallest singular value. That value is √2 sin(d/2) at a distance d from lock, so the
 * rank drops to 2 exactly where the status says locked. `smallest` is shown beside it.
 */
export function freedomOf(s: GimbalState): { rank: 2 | 3; smallest: number } {
  const smallest = singularValues(eulerJacobian(anglesOf(s), SEQ))[2];
  const threshold = Math.SQRT2 * Math.sin((LOCKED_BELOW * DEG) / 2);
  return { rank: smallest < threshold ? 2 : 3, smallest };
}
