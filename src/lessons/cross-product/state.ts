/**
 * The cross-product lesson's state and its URL schema. The scene, the readout and the Eq 1–4 panels
 * are all views of one `CrossState`: two vectors q and r (the pure quaternions
 * `x1 i + y1 j + z1 k` and `x2 i + y2 j + z2 k`) and optional scalar parts, which are 0 for the
 * paper's pure quaternions and let a student see Eq 2 and Eq 4 stop holding without them.
 */
import { angleBetween, cross, dot3, length, quat, vec3 } from '../../math';
import type { Quat, Vec3 } from '../../math';
import { numberParam, vec3Param } from '../../ui/url-state';

export interface CrossState {
  /** The vector part of q: `x1 i + y1 j + z1 k`. */
  readonly q: Vec3;
  /** The vector part of r: `x2 i + y2 j + z2 k`. */
  readonly r: Vec3;
  /** Scalar part of q (0: q is pure, as §2.2 assumes). */
  readonly a1: number;
  /** Scalar part of r (0: r is pure). */
  readonly a2: number;
}

/** Slider and URL bounds for every component, so that the errata page's `q=1,2,3&r=4,5,6` fits. */
export const COMPONENT_MIN = -6;
export const COMPONENT_MAX = 6;

export const DEFAULT_Q: Vec3 = vec3(1.4, 0.4, 0.2);
export const DEFAULT_R: Vec3 = vec3(0.5, 1.2, 0.3);

export const schema = {
  q: vec3Param({ default: DEFAULT_Q, min: COMPONENT_MIN, max: COMPONENT_MAX, digits: 3 }),
  r: vec3Param({ default: DEFAULT_R, min: COMPONENT_MIN, max: COMPONENT_MAX, digits: 3 }),
  a1: numberParam({ default: 0, min: COMPONENT_MIN, max: COMPONENT_MAX, digits: 3 }),
  a2: numberParam({ default: 0, min: COMPONENT_MIN, max: COMPONENT_MAX, digits: 3 }),
};

export const DEFAULT_STATE: CrossState = { q: DEFAULT_Q, r: DEFAULT_R, a1: 0, a2: 0 };

/** q as a quaternion `a1 + x1 i + y1 j + z1 k`. */
export function quatQ(s: CrossState): Quat {
  return quat(s.a1, s.q.x, s.q.y, s.q.z);
}

/** r as a quaternion `a2 + x2 i + y2 j + z2 k`. */
export function quatR(s: CrossState): Quat {
  return quat(s.a2, s.r.x, s.r.y, s.r.z);
}

export function isPure(s: CrossState): boolean {
  return s.a1 === 0 && s.a2 === 0;
}

/** What the vectors' geometry is right now; drives the scene, the note and the readout. */
export type Geometry =
  | { readonly kind: 'zero'; readonly which: 'q' | 'r' | 'both' }
  | { readonly kind: 'parallel'; readonly phi: number }
  | { readonly kind: 'general'; readonly phi: number };

/**
 * Below this, |q × r| relative to |q||r| counts as zero: the vectors are parallel (or opposite) and
 * the unit normal u of Eq 3's geometric form does not exist. The sliders move in steps of 0.1, so
 * any truly skew pair they reach is far above it.
 */
export const PARALLEL_TOLERANCE = 1e-9;

export function geometry(s: CrossState): Geometry {
  const lq = length(s.q);
  const lr = length(s.r);
  if (lq === 0 || lr === 0) {
    return { kind: 'zero', which: lq === 0 && lr === 0 ? 'both' : lq === 0 ? 'q' : 'r' };
  }
  const phi = angleBetween(s.q, s.r);
  const c = length(cross(s.q, s.r));
  return c <= PARALLEL_TOLERANCE * lq * lr ? { kind: 'parallel', phi } : { kind: 'general', phi };
}

/** The note shown under the controls for a degenerate pair (never NaN), or null. */
export function degenerateNote(s: CrossState): string | null {
  const g = geometry(s);
  if (g.kind === 'zero') {
    if (g.which === 'both')
      return 'q and r are both the zero vector, so q × r = 0 and the angle φ is undefined. Move a slider of each to give them a direction.';
    return `${g.which} is the zero vector, so q × r = 0 and the angle φ is undefined. Move a slider of ${g.which} to give it a direction.`;
  }
  if (g.kind === 'parallel') {
    // From the direction found, not from φ: a same-direction pair whose cross product is a
    // rounding-level non-zero has φ ≈ 1e-8, not exactly 0.
    const opposite = dot3(s.q, s.r) < 0;
    return `q and r are ${opposite ? 'opposite' : 'parallel'} (φ = ${opposite ? '180°' : '0°'}), so q × r = 0: there is no plane and no perpendicular u. The product qr is then the real number −q·r.`;
  }
  return null;
}

/** Presets, each a case the text talks about. */
export interface Preset {
  readonly id: string;
  readonly label: string;
  readonly state: CrossState;
}

export const PRESETS: readonly Preset[] = [
  { id: 'default', label: 'General', state: DEFAULT_STATE },
  {
    id: 'ij',
    label: 'q = i, r = j',
    state: { q: vec3(1, 0, 0), r: vec3(0, 1, 0), a1: 0, a2: 0 },
  },
  {
    id: 'perpendicular',
    label: 'Perpendicular',
    state: { q: vec3(1, 1, 0), r: vec3(-1, 1, 1), a1: 0, a2: 0 },
  },
  {
    id: 'parallel',
    label: 'Parallel',
    // Across the default view, not along it: r = 2q, both seen side on.
    state: { q: vec3(1, -1, 0.5), r: vec3(2, -2, 1), a1: 0, a2: 0 },
  },
];
