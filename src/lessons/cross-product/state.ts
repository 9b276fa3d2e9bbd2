/**
 * The cross-product lesson's state and its URL schema. The scene, the readout and the Eq 1–4 panels
 * are all views of one `CrossState`: two vectors q and r (the pure quaternions
 * `x1 i + y1 j + z1 k` and `x2 i + y2 j + z2 k`) and optional scalar parts, which are 0 for the
 * paper's pure quaternions and let a student see Eq 2 and Eq 4 stop holding without them.
 */
import { angleBetween, cross, dot3, length, quat, scale3, sub3, vec3 } from '../../math';
import type { Quat, Vec3 } from '../../math';
import { boolParam, numberParam, vec3Param } from '../../ui/url-state';

export interface CrossState {
  /** The vector part of q: `x1 i + y1 j + z1 k`. */
  readonly q: Vec3;
  /** The vector part of r: `x2 i + y2 j + z2 k`. */
  readonly r: Vec3;
  /** Scalar part of q (0: q is pure, as §2.2 assumes). */
  readonly a1: number;
  /** Scalar part of r (0: r is pure). */
  readonly a2: number;
  /** The figure shows r × q, curling from r to q, instead of q × r (the panels stay q, r). */
  readonly flip: boolean;
}

/** Slider and URL bounds for every component, so that the errata page's `q=1,2,3&r=4,5,6` fits. */
export const COMPONENT_MIN = -6;
export const COMPONENT_MAX = 6;

export const DEFAULT_Q: Vec3 = vec3(1.4, 0.4, 0.2);
export const DEFAULT_R: Vec3 = vec3(0.5, 1.2, 0.3);

export const schema = {
  q: vec3Param({ default: DEFAULT_Q, min: COMPONENT_MIN, max: COMPONENT_MAX }),
  r: vec3Param({ default: DEFAULT_R, min: COMPONENT_MIN, max: COMPONENT_MAX }),
  a1: numberParam({ default: 0, min: COMPONENT_MIN, max: COMPONENT_MAX }),
  a2: numberParam({ default: 0, min: COMPONENT_MIN, max: COMPONENT_MAX }),
  flip: boolParam(false),
};

export const DEFAULT_STATE: CrossState = { q: DEFAULT_Q, r: DEFAULT_R, a1: 0, a2: 0, flip: false };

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

/** r by its length and its direction from q: the angle φ between them and a turn ψ about q. */
export interface PolarR {
  readonly length: number;
  /** Degrees in [0, 180]: the angle between q and r. */
  readonly phi: number;
  /** Degrees in (−180, 180]: the turn about q, 0 towards k (towards j when q is along k). */
  readonly psi: number;
}

/** The frame about q that φ and ψ are measured in: q̂, and e₁, e₂ across it. Null for q = 0. */
function frameAbout(q: Vec3): { qh: Vec3; e1: Vec3; e2: Vec3 } | null {
  const l = length(q);
  if (l === 0) return null;
  const qh = scale3(q, 1 / l);
  // Towards k, as far as q allows; along k, towards j instead (k has no part across q there).
  const up = Math.abs(qh.z) > 0.999 ? vec3(0, 1, 0) : vec3(0, 0, 1);
  const across = sub3(up, scale3(qh, dot3(up, qh)));
  const e1 = scale3(across, 1 / length(across));
  return { qh, e1, e2: cross(qh, e1) };
}

/** r in polar form about q, or null when q = 0 (no direction to measure from). */
export function polarOf(s: CrossState): PolarR | null {
  const frame = frameAbout(s.q);
  if (!frame) return null;
  const len = length(s.r);
  if (len === 0) return { length: 0, phi: 0, psi: 0 };
  const along = dot3(s.r, frame.qh);
  const a = dot3(s.r, frame.e1);
  const b = dot3(s.r, frame.e2);
  const deg = 180 / Math.PI;
  return {
    length: len,
    phi: Math.atan2(Math.hypot(a, b), along) * deg,
    psi: Math.hypot(a, b) < 1e-12 * len ? 0 : Math.atan2(b, a) * deg,
  };
}

/**
 * The r of a polar form about q, each component rounded to the link's 3 decimals, so that the
 * state is exactly what a copied link reopens. Null when q = 0.
 */
export function fromPolar(q: Vec3, polar: PolarR): Vec3 | null {
  const frame = frameAbout(q);
  if (!frame) return null;
  const rad = Math.PI / 180;
  const [sp, cp] = [Math.sin(polar.phi * rad), Math.cos(polar.phi * rad)];
  const [ss, cs] = [Math.sin(polar.psi * rad), Math.cos(polar.psi * rad)];
  const round = (x: number): number => Math.round(x * 1000) / 1000 || 0;
  const at = (i: 'x' | 'y' | 'z'): number =>
    round(polar.length * (cp * frame.qh[i] + sp * (cs * frame.e1[i] + ss * frame.e2[i])));
  return vec3(at('x'), at('y'), at('z'));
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
    state: { q: vec3(1, 0, 0), r: vec3(0, 1, 0), a1: 0, a2: 0, flip: false },
  },
  {
    id: 'perpendicular',
    label: 'Perpendicular',
    state: { q: vec3(1, 1, 0), r: vec3(-1, 1, 1), a1: 0, a2: 0, flip: false },
  },
  {
    id: 'parallel',
    label: 'Parallel',
    // Across the default view, not along it: r = 2q, both seen side on.
    state: { q: vec3(1, -1, 0.5), r: vec3(2, -2, 1), a1: 0, a2: 0, flip: false },
  },
];
