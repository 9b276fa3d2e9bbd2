/**
 * Pure data builders for the slerp lesson: the interpolated orientation of each method, the trail of
 * a body-fixed vector's tip, the markers at equal steps of t, the "angle from q0 against t" series,
 * the swept angle and the live numbers of Eq 5 and Eq 6. Numbers in, numbers out: every quaternion
 * operation comes from src/math, and nothing here knows about three.js or the DOM.
 */
import {
  angleBetweenRotations,
  conjugate,
  dot,
  fromEuler,
  lerp,
  multiply,
  negate,
  norm,
  normalize,
  rotateVector,
  slerp,
  slerpPower,
  slerpShoemake,
  toEuler,
  toPolar,
  vec3,
} from '../../math';
import type { EulerAngles, Quat, Vec3 } from '../../math';
import type { Method } from './state';

/** The body-fixed vector whose tip draws the trails: the paper's `v = [1 .5 1]`. */
export const BODY_VECTOR: Vec3 = vec3(1, 0.5, 1);

/** Samples per trail and chart line (segments = TRAIL_SAMPLES − 1). */
export const TRAIL_SAMPLES = 129;
/** Markers at t = 0, 0.1, …, 1. */
export const MARKER_COUNT = 11;

/** Euler sequence for the Euler-angle interpolation (intrinsic X-Y′-Z″, the paper's §4.1 order). */
export const EULER_SEQ = 'XYZ' as const;

/** Ω below this (rad), or within this of π, is "near-equal" or "opposite" keys for the text. */
export const SMALL_OMEGA = 1e-6;

/** The key pair after the shortest-path choice: q1 flipped to −q1 when asked and q0·q1 < 0. */
export interface EffectiveKeys {
  readonly q0: Quat;
  readonly q1: Quat;
  /** True when q1 was replaced by −q1 (the same rotation: the double cover). */
  readonly flipped: boolean;
  /** q0·q1 of the keys as given (before any flip). */
  readonly dot: number;
}

export function effectiveKeys(q0: Quat, q1: Quat, shortest: boolean): EffectiveKeys {
  const d = dot(q0, q1);
  const flipped = shortest && d < 0;
  return { q0, q1: flipped ? negate(q1) : q1, flipped, dot: d };
}

/**
 * Ω, the angle between q0 and q1 on the unit sphere of quaternions, in [0, π]: the angle of Eq 5,
 * cos Ω = q0·q1. It is the polar angle of q1 q0* (Thm 2.2.1), which src/math computes with atan2,
 * so it stays accurate near 0 and π where acos(q0·q1) loses half its digits.
 */
export function omega(q0: Quat, q1: Quat): number {
  return toPolar(multiply(q1, conjugate(q0))).angle;
}

/**
 * A precomputed interpolator for one method and one key pair, so the per-frame work is a single
 * evaluation (the Euler angles of the keys are extracted once).
 */
export interface Interpolator {
  readonly method: Method;
  /** The method's quaternion at t (raw lerp is not unit; every other method is). */
  at(t: number): Quat;
}

/**
 * Builds the interpolator of `method` between the keys.
 * - slerp: the shortest-path `slerp` when `shortest`, otherwise the literal Eq 5 (`slerpShoemake`),
 *   which takes the long arc when q0·q1 < 0.
 * - nlerp / lerp: the straight chord from q0 to q1 (after the flip when `shortest`), normalised or not.
 * - euler: the XYZ angles of q0 and q1 interpolated linearly, then `fromEuler`. The sign of the
 *   result is chosen to stay on q0's side, so the path is continuous on the sphere.
 */
export function interpolator(method: Method, q0: Quat, q1: Quat, shortest: boolean): Interpolator {
  const keys = effectiveKeys(q0, q1, shortest);
  switch (method) {
    case 'slerp':
      return { method, at: shortest ? (t) => slerp(q0, q1, t) : (t) => slerpShoemake(q0, q1, t) };
    case 'lerp':
      return { method, at: (t) => lerp(keys.q0, keys.q1, t) };
    case 'nlerp':
      return { method, at: (t) => normalizeOrHold(lerp(keys.q0, keys.q1, t), keys.q0) };
    case 'euler': {
      const e0 = toEuler(q0, EULER_SEQ);
      const e1 = toEuler(q1, EULER_SEQ);
      const start = fromEuler(e0, EULER_SEQ);
      const sign = dot(start, q0) < 0 ? -1 : 1;
      return {
        method,
        at(t) {
          const e: EulerAngles = [
            e0[0] + (e1[0] - e0[0]) * t,
            e0[1] + (e1[1] - e0[1]) * t,
            e0[2] + (e1[2] - e0[2]) * t,
          ];
          const q = fromEuler(e, EULER_SEQ);
          return sign < 0 ? negate(q) : q;
        },
      };
    }
  }
}

/**
 * nlerp's normalisation, except where the chord passes through 0 (only for q1 = −q0 without the
 * shortest-path flip, at t = ½): there the direction is undefined, and q0 is held.
 */
function normalizeOrHold(q: Quat, fallback: Quat): Quat {
  return norm(q) > 1e-12 ? normalize(q) : fallback;
}

/**
 * The angle turned from q0 to the unit q, in radians, in [0, 2π]: twice the polar angle of q q0*.
 * It follows the sign of q along a continuous path, so a long arc reads past π (a turn of more
 * than 180°), as the model visibly turns.
 */
export function angleFromQ0(q0: Quat, q: Quat): number {
  return 2 * toPolar(multiply(q, conjugate(q0))).angle;
}

/** Everything the scene, chart and text need for one method, rebuilt only when the keys change. */
export interface MethodPath {
  readonly method: Method;
  /** Tip of `q v q*` at t = i/(TRAIL_SAMPLES−1), xyz interleaved (length 3·TRAIL_SAMPLES). */
  readonly trail: Float64Array;
  /** Tips at t = 0, 0.1, …, 1, xyz interleaved (length 3·MARKER_COUNT). */
  readonly markers: Float64Array;
  /** t of each sample, in [0, 1]. */
  readonly ts: Float64Array;
  /**
   * Angle turned from q0 (degrees, [0, 360]) at each sample, along the orientation path lifted
   * continuously to the unit sphere: the chart line. Past 180° means the path went more than half
   * way round.
   */
  readonly angleDeg: Float64Array;
  /** |q(t)| at each sample (1 except for raw lerp). */
  readonly norms: Float64Array;
  /** Total angle the orientation turns along the path, in degrees (the sum of the steps). */
  readonly sweptDeg: number;
  /** The largest and smallest angular step between neighbouring samples (degrees per Δt). */
  readonly maxSpeed: number;
  readonly minSpeed: number;
  /** Smallest |q(t)| on the path and the t where it occurs. */
  readonly minNorm: number;
  readonly minNormT: number;
}

const RAD = 180 / Math.PI;

export function buildPath(
  method: Method,
  q0: Quat,
  q1: Quat,
  shortest: boolean,
  v: Vec3 = BODY_VECTOR,
  samples: number = TRAIL_SAMPLES,
  markerCount: number = MARKER_COUNT,
): MethodPath {
  const f = interpolator(method, q0, q1, shortest);
  const trail = new Float64Array(3 * samples);
  const ts = new Float64Array(samples);
  const angleDeg = new Float64Array(samples);
  const norms = new Float64Array(samples);
  let swept = 0;
  let maxSpeed = 0;
  let minSpeed = Infinity;
  let minNorm = Infinity;
  let minNormT = 0;
  let prev: Quat | undefined;
  for (let i = 0; i < samples; i++) {
    const t = i / (samples - 1);
    const q = f.at(t);
    const tip = rotateVector(q, v);
    trail[3 * i] = tip.x;
    trail[3 * i + 1] = tip.y;
    trail[3 * i + 2] = tip.z;
    ts[i] = t;
    const n = norm(q);
    norms[i] = n;
    if (n < minNorm) {
      minNorm = n;
      minNormT = t;
    }
    // The orientation path, lifted continuously to the sphere (each sample on the side of the
    // previous one): q and −q are one orientation, and a chord through 0 must not read as a turn.
    const u = n > 1e-12 ? normalize(q) : (prev ?? q0);
    const unitQ = dot(u, prev ?? q0) < 0 ? negate(u) : u;
    angleDeg[i] = angleFromQ0(q0, unitQ) * RAD;
    if (prev) {
      const step = angleBetweenRotations(prev, unitQ) * RAD;
      swept += step;
      const speed = step * (samples - 1);
      if (speed > maxSpeed) maxSpeed = speed;
      if (speed < minSpeed) minSpeed = speed;
    }
    prev = unitQ;
  }
  const markers = new Float64Array(3 * markerCount);
  for (let k = 0; k < markerCount; k++) {
    const tip = rotateVector(f.at(k / (markerCount - 1)), v);
    markers[3 * k] = tip.x;
    markers[3 * k + 1] = tip.y;
    markers[3 * k + 2] = tip.z;
  }
  return {
    method,
    trail,
    markers,
    ts,
    angleDeg,
    norms,
    sweptDeg: swept,
    maxSpeed,
    minSpeed: Number.isFinite(minSpeed) ? minSpeed : 0,
    minNorm,
    minNormT,
  };
}

/** The chart's data: one polyline per method plus a y range that fits them all. */
export interface ChartData {
  readonly series: readonly { method: Method; points: readonly (readonly [number, number])[] }[];
  /** Top of the y axis in degrees: at least every value, a multiple of the grid step. */
  readonly yMaxDeg: number;
  /** Grid step in degrees: 45° up to a top of 180°, 90° above. */
  readonly stepDeg: number;
}

export function buildChart(paths: readonly MethodPath[]): ChartData {
  let max = 0;
  const series = paths.map((p) => {
    const points: [number, number][] = [];
    for (let i = 0; i < p.ts.length; i++) {
      const y = p.angleDeg[i]!;
      if (y > max) max = y;
      points.push([p.ts[i]!, y]);
    }
    return { method: p.method, points };
  });
  const stepDeg = max > 180 + 1e-9 ? 90 : 45;
  const yMaxDeg = Math.max(45, Math.ceil((max - 1e-9) / stepDeg) * stepDeg);
  return { series, yMaxDeg, stepDeg };
}

/** Live numbers for the Eq 5 / Eq 6 panels at the current t (with the keys as given, no flip). */
export interface LiteralForms {
  /** q0·q1 of the keys as given, and Ω ∈ [0, π] with cos Ω = q0·q1. */
  readonly dot: number;
  readonly omega: number;
  readonly sinOmega: number;
  /**
   * Eq 5's weights sin((1−t)Ω)/sin Ω and sin(tΩ)/sin Ω; their limits 1−t and t at Ω = 0; null for
   * opposite keys (Ω = π), where both are 0/0 and every great circle through q0 and −q0 will do.
   */
  readonly weights: readonly [number, number] | null;
  /** Eq 5 (`slerpShoemake`) and Eq 6 (`slerpPower`) at t. */
  readonly eq5: Quat;
  readonly eq6: Quat;
  /** max |component| of eq5 − eq6. */
  readonly residual: number;
  /** The turn the literal forms make from q0 to q1 (2Ω, degrees) and the other way (360° − 2Ω). */
  readonly literalTurnDeg: number;
  readonly otherTurnDeg: number;
  /** Which regime the keys are in, for the text. */
  readonly regime: 'normal' | 'near-equal' | 'opposite';
}

export function literalForms(q0: Quat, q1: Quat, t: number): LiteralForms {
  const d = dot(q0, q1);
  const om = omega(q0, q1);
  const s = Math.sin(om);
  const regime =
    om < SMALL_OMEGA ? 'near-equal' : Math.PI - om < SMALL_OMEGA ? 'opposite' : 'normal';
  // For 0 < Ω the quotients are accurate even when Ω is tiny (sin x ≈ x to full relative precision);
  // only Ω = 0 itself needs the limit.
  const weights: readonly [number, number] | null =
    om === 0
      ? [1 - t, t]
      : regime === 'opposite'
        ? null
        : [Math.sin((1 - t) * om) / s, Math.sin(t * om) / s];
  const eq5 = slerpShoemake(q0, q1, t);
  const eq6 = slerpPower(q0, q1, t);
  const residual = Math.max(
    Math.abs(eq5.w - eq6.w),
    Math.abs(eq5.x - eq6.x),
    Math.abs(eq5.y - eq6.y),
    Math.abs(eq5.z - eq6.z),
  );
  return {
    dot: d,
    omega: om,
    sinOmega: s,
    weights,
    eq5,
    eq6,
    residual,
    literalTurnDeg: 2 * om * RAD,
    otherTurnDeg: 360 - 2 * om * RAD,
    regime,
  };
}
