/**
 * The slerp lesson's state and its URL schema. The scene, the chart, the equation panels and the
 * MATLAB section are all views of one `SlerpState`; every change goes through `update()` in index.ts,
 * which writes the URL with these specs.
 */
import { fromAxisAngle, negate, norm, normalize, quat, vec3 } from '../../math';
import type { Quat } from '../../math';
import { boolParam, enumParam, intParam, numberParam } from '../../ui/url-state';
import type { ParamSpec } from '../../ui/url-state';

/** The interpolation methods the lesson compares, in the order they are listed. */
export const METHODS = ['slerp', 'nlerp', 'lerp', 'euler'] as const;
export type Method = (typeof METHODS)[number];

/** One colour per method on every screen (design/UI.md, Okabe–Ito). */
export const METHOD_COLORS: Readonly<Record<Method, string>> = {
  slerp: '#D55E00',
  nlerp: '#0072B2',
  lerp: '#777777',
  euler: '#56B4E9',
};

export const METHOD_LABELS: Readonly<Record<Method, string>> = {
  slerp: 'slerp',
  nlerp: 'nlerp',
  lerp: 'lerp (not normalised)',
  euler: 'Euler angles (XYZ)',
};

export interface SlerpState {
  /** First key orientation, unit, sign kept (the sign decides the literal forms' arc). */
  readonly q0: Quat;
  /** Second key orientation, unit, sign kept. */
  readonly q1: Quat;
  /** Interpolation parameter in [0, 1]. */
  readonly t: number;
  /** The methods whose trails, markers and chart lines are shown. */
  readonly show: readonly Method[];
  /** Shortest path: flip q1 to −q1 when q0·q1 < 0 (otherwise the literal Eq 5 / Eq 6 are used). */
  readonly shortest: boolean;
  /** Which method the moving model follows. */
  readonly follow: Method;
  /** The MATLAB listing's `iterations`, an integer from 2 to 100. */
  readonly n: number;
  /** Run the listing's loop with the active rotation `q r q*` instead of the passive `quatrotate`. */
  readonly active: boolean;
}

export const ITERATIONS_MIN = 2;
export const ITERATIONS_MAX = 100;

/** Shortest significant-digit text for a number, without a trailing ".0" or a "-0". */
export function shortNumber(value: number, digits = 8): string {
  if (Object.is(value, -0) || Math.abs(value) < 1e-15) return '0';
  const text = Number(value.toPrecision(digits)).toString();
  return text;
}

function unit(w: number, x: number, y: number, z: number): Quat {
  return normalize(quat(w, x, y, z));
}

/**
 * A key quaternion in the URL: `w,x,y,z`, four finite numbers, not all zero. It is normalised on
 * read (only the direction matters for a rotation), and its sign is kept.
 */
export function quatParam(defaultValue: Quat): ParamSpec<Quat> {
  return {
    default: defaultValue,
    expects: 'four numbers w,x,y,z, not all zero',
    parse(raw) {
      const parts = raw.split(',');
      if (parts.length !== 4) return undefined;
      const nums = parts.map((p) => (p.trim() === '' ? NaN : Number(p)));
      if (!nums.every(Number.isFinite)) return undefined;
      const [w, x, y, z] = nums as [number, number, number, number];
      const n = norm(quat(w, x, y, z));
      if (!(n > 0) || !Number.isFinite(n)) return undefined;
      // A key that is already unit is kept bit for bit, so a URL round-trips exactly.
      return Math.abs(n - 1) < 1e-15 ? quat(w, x, y, z) : unit(w, x, y, z);
    },
    // Shortest text that reads back as the same double (near-equal keys differ by 1e-9).
    format: (q) => [q.w, q.x, q.y, q.z].map((c) => (Object.is(c, -0) ? '0' : String(c))).join(','),
  };
}

/** The methods shown: a comma list of method names (`none` for an empty list), no repeats. */
export function methodsParam(defaultValue: readonly Method[]): ParamSpec<readonly Method[]> {
  return {
    default: defaultValue,
    expects: `a comma list of ${METHODS.join(', ')} (or none)`,
    parse(raw) {
      if (raw === 'none') return [];
      const parts = raw.split(',');
      if (!parts.every((p) => (METHODS as readonly string[]).includes(p))) return undefined;
      if (new Set(parts).size !== parts.length) return undefined;
      return METHODS.filter((m) => parts.includes(m));
    },
    format: (v) => (v.length === 0 ? 'none' : METHODS.filter((m) => v.includes(m)).join(',')),
  };
}

/** The paper's MATLAB keys: p = [1 0 0 0] and q = [1 0 1 0] (normalised: +90° about +y). */
export const PAPER_P: Quat = unit(1, 0, 0, 0);
export const PAPER_Q: Quat = unit(1, 0, 1, 0);

/**
 * Default keys: a generic pair where the four methods visibly part ways. q0 is 30° about x and q1
 * is 150° about (0.3, 1, 0.4), so neither is a single-axis turn from the other and the Euler-angle
 * path is clearly not a great circle.
 */
export const DEFAULT_Q0: Quat = fromAxisAngle(vec3(1, 0, 0), Math.PI / 6);
export const DEFAULT_Q1: Quat = fromAxisAngle(vec3(0.3, 1, 0.4), (150 * Math.PI) / 180);

export const schema = {
  q0: quatParam(DEFAULT_Q0),
  q1: quatParam(DEFAULT_Q1),
  t: numberParam({ default: 0.35, min: 0, max: 1 }),
  show: methodsParam(METHODS),
  short: boolParam(true),
  follow: enumParam(METHODS, 'slerp'),
  n: intParam({ default: ITERATIONS_MAX, min: ITERATIONS_MIN, max: ITERATIONS_MAX }),
  active: boolParam(false),
};

export type UrlValues = {
  q0: Quat;
  q1: Quat;
  t: number;
  show: readonly Method[];
  short: boolean;
  follow: Method;
  n: number;
  active: boolean;
};

export function fromUrl(v: UrlValues): SlerpState {
  return {
    q0: v.q0,
    q1: v.q1,
    t: v.t,
    show: v.show,
    shortest: v.short,
    follow: v.follow,
    n: v.n,
    active: v.active,
  };
}

export function toUrl(s: SlerpState): UrlValues {
  return {
    q0: s.q0,
    q1: s.q1,
    t: s.t,
    show: s.show,
    short: s.shortest,
    follow: s.follow,
    n: s.n,
    active: s.active,
  };
}

export const DEFAULT_STATE: SlerpState = fromUrl({
  q0: schema.q0.default,
  q1: schema.q1.default,
  t: schema.t.default,
  show: schema.show.default,
  short: schema.short.default,
  follow: schema.follow.default,
  n: schema.n.default,
  active: schema.active.default,
});

export interface Preset {
  readonly id: string;
  readonly label: string;
  /** One sentence on what the preset shows. */
  readonly note: string;
  readonly q0: Quat;
  readonly q1: Quat;
}

export const PRESETS: readonly Preset[] = [
  {
    id: 'general',
    label: 'Four paths',
    note: 'A generic pair of keys: slerp and nlerp share a great circle, Euler angles wander off it.',
    q0: DEFAULT_Q0,
    q1: DEFAULT_Q1,
  },
  {
    id: 'paper',
    label: '90° about y (the paper)',
    note: 'The paper’s q = [1 0 1 0]: one turn about one axis, so every method follows the same circle, at different speeds.',
    q0: PAPER_P,
    q1: PAPER_Q,
  },
  {
    id: 'long-arc',
    label: 'Long arc (q₀·q₁ < 0)',
    note: 'q₁ is 250° about y, the same rotation as −q₁ = 110° about −y. The literal Eq 5 and Eq 6 sweep the long way round.',
    q0: PAPER_P,
    q1: fromAxisAngle(vec3(0, 1, 0), (250 * Math.PI) / 180),
  },
  {
    id: 'near-equal',
    label: 'Near-equal keys',
    note: 'q₁ is 0.0001° from q₀: Ω ≈ 9 × 10⁻⁷ rad, where sin Ω in Eq 5 is almost 0.',
    q0: DEFAULT_Q0,
    q1: fromAxisAngle(vec3(1, 0, 0), Math.PI / 6 + (1e-4 * Math.PI) / 180),
  },
  {
    id: 'opposite',
    label: 'Opposite keys (q₁ = −q₀)',
    note: 'q₁ = −q₀: the same orientation, but antipodal on the sphere of quaternions, so Ω = π and sin Ω = 0.',
    q0: DEFAULT_Q0,
    q1: negate(DEFAULT_Q0),
  },
];
