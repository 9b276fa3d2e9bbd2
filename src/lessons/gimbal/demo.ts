/**
 * "Turn about the lost axis": the airplane turns 30° each way about the axis that the locked
 * rings cannot reach, as a quaternion would turn it, and the rings follow as well as they can.
 * Near lock, following a small turn takes a huge swing of the outer and inner rings.
 */
import { fromAxisAngle, multiply } from '../../math';
import type { Quat, Vec3 } from '../../math';
import type { Stage } from '../../render/stage';
import { DEG, followAngles, lostAxisOf, orderOf, orientationOf, type GimbalState } from './state';

/** One turn there and back every 4 s, 30° each way. */
const DEMO_PERIOD = 4;
const DEMO_AMPLITUDE = 30 * DEG;
/**
 * How fast a ring's motor turns, degrees per second. Near lock, following the airplane asks α and
 * γ to change faster than that (at lock, by 90° at once): the rings then swing at this speed and
 * lag behind, which is what the jump means for a real gimbal.
 */
export const RING_SPEED = 240;

export interface LostAxisDemo {
  start(from: GimbalState): void;
  /** Stops a running demo; false if none was running. */
  stop(): boolean;
  readonly running: boolean;
  /** How far the outer (α) and inner (γ) rings have swung so far, in degrees. */
  readonly swing: { readonly alpha: number; readonly gamma: number };
  /** How far the rings still are from the angles that would follow the airplane, degrees. */
  readonly lag: number;
}

/** Under reduced motion: the turn in 15° steps, one every half second, once there and back. */
const STILL_STEPS = [15, 30, 15, 0, -15, -30, -15, 0].map((d) => d * DEG);

/**
 * `step` receives each frame's ring angles and the axis the airplane turns about. With
 * `reducedMotion` the turn goes in still steps and ends after one cycle, calling `ended`.
 */
export function createLostAxisDemo(
  stage: Stage,
  step: (angles: GimbalState, axis: Vec3) => void,
  options: { readonly reducedMotion?: boolean; readonly ended?: () => void } = {},
): LostAxisDemo {
  let stop: (() => void) | null = null;
  let swing = { alpha: 0, gamma: 0 };
  let lag = 0;
  return {
    start(from) {
      stop?.();
      const q0: Quat = orientationOf(from);
      const n = lostAxisOf(from);
      let t = 0;
      let prev: [number, number, number] = [from.alpha, from.beta, from.gamma];
      let lo = { alpha: from.alpha, gamma: from.gamma };
      let hi = { ...lo };
      swing = { alpha: 0, gamma: 0 };
      let held = 0;
      let index = -1;
      lag = 0;
      stop = stage.animate((dt) => {
        t += dt;
        let phi: number;
        if (options.reducedMotion) {
          held += dt;
          if (index >= 0 && held < 0.5) return true;
          held = 0;
          index += 1;
          if (index >= STILL_STEPS.length) {
            stop = null;
            options.ended?.();
            return false;
          }
          phi = STILL_STEPS[index]!;
        } else {
          phi = DEMO_AMPLITUDE * Math.sin((2 * Math.PI * t) / DEMO_PERIOD);
        }
        const wanted = followAngles(multiply(fromAxisAngle(n, phi), q0), prev, orderOf(from));
        // Unwrap so the swing counts the rings' real travel, not a jump at ±180°.
        const unwrap = (a: number, b: number) => b + ((((a - b + 180) % 360) + 360) % 360) - 180;
        // Each ring turns towards its angle at most RING_SPEED: a jump shows as a fast swing, and
        // the rings (and the airplane they carry) lag behind the turn asked for. Still steps
        // (reduced motion) go at once.
        const limit = options.reducedMotion ? Infinity : RING_SPEED * dt;
        const toward = (want: number, was: number): number => {
          const target = unwrap(want, was);
          return was + Math.max(-limit, Math.min(limit, target - was));
        };
        const alpha = toward(wanted[0], prev[0]);
        const beta = toward(wanted[1], prev[1]);
        const gamma = toward(wanted[2], prev[2]);
        lag = Math.max(
          Math.abs(unwrap(wanted[0], alpha) - alpha),
          Math.abs(unwrap(wanted[2], gamma) - gamma),
        );
        const next: [number, number, number] = [alpha, beta, gamma];
        lo = { alpha: Math.min(lo.alpha, alpha), gamma: Math.min(lo.gamma, gamma) };
        hi = { alpha: Math.max(hi.alpha, alpha), gamma: Math.max(hi.gamma, gamma) };
        swing = { alpha: hi.alpha - lo.alpha, gamma: hi.gamma - lo.gamma };
        prev = [alpha, beta, gamma];
        const wrap = (a: number) => ((((a + 180) % 360) + 360) % 360) - 180;
        step({ ...from, alpha: wrap(next[0]), beta: next[1], gamma: wrap(next[2]) }, n);
        return true;
      });
    },
    stop() {
      if (!stop) return false;
      stop();
      stop = null;
      return true;
    },
    get running() {
      return stop !== null;
    },
    get swing() {
      return swing;
    },
    get lag() {
      return lag;
    },
  };
}
