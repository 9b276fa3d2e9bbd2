/**
 * The rotation-proof lesson's state and URL schema. One `ProofState` drives the scene, the readout
 * and the panels: the half-angle θ and the axis u of `r = cos θ + u sin θ`, a vector q (the pure
 * quaternion that R turns), and which case of the proof of Thm 2.2.2 the figure follows, and the
 * scale λ of the panel on λr (erratum P7), which leaves the figure's unit r alone.
 */
import {
  add3,
  conjugate,
  cross,
  dot3,
  length,
  multiply,
  normalize3,
  perpendicular3,
  pure,
  quat,
  scale3,
  sub3,
  vec3,
  vectorPart,
} from '../../math';
import type { Quat, Vec3 } from '../../math';
import {
  boolParam,
  enumParam,
  intParam,
  numberParam,
  quatParam,
  vec3Param,
  type ParamSpec,
} from '../../ui/url-state';

export const CASES = ['1', '2', '3'] as const;
export type ProofCase = (typeof CASES)[number];

export interface ProofState {
  /** θ in degrees, in [0, 180]: r = cos θ + u sin θ turns vectors by 2θ. */
  readonly theta: number;
  /** The rotation axis, a unit vector (the URL may carry any non-zero vector; it is normalised). */
  readonly u: Vec3;
  /** The vector that R turns in case 3 (cases 1 and 2 derive theirs from it and u). */
  readonly q: Vec3;
  readonly case: ProofCase;
  /** The line of the case's proof on show, from 1 (see ./steps). */
  readonly step: number;
  /** r replaced by −r: the double cover. The image R q is the same. */
  readonly neg: boolean;
  /** u given the scalar part {@link ProofState.s}, so that it is no longer pure (|u| stays 1). */
  readonly nonPure: boolean;
  /** The scalar part of u while {@link ProofState.nonPure} is on, in [−0.9, 0.9]. */
  readonly s: number;
  /** Any quaternion, typed, for Thm 2.2.1's polar form. Never zero. */
  readonly p: Quat;
  /**
   * The real λ of the panel on λr (erratum P7): λ times the r above (−r with the double-cover
   * switch, so λ = −1 undoes it). Only that panel scales; the figure and the other panels keep the
   * unit r. Never 0, and within [−{@link LAMBDA_MAX}, {@link LAMBDA_MAX}] at least
   * {@link LAMBDA_MIN} from 0 (see {@link lambdaProblem}).
   */
  readonly lambda: number;
}

/** θ modulo 360° in [0, 360): r(θ + 360°) = r(θ) exactly, so nothing is lost. */
export function wrapDegrees(deg: number): number {
  const w = ((deg % 360) + 360) % 360;
  return w === 360 ? 0 : w;
}

/**
 * The turn R makes, 2θ, in degrees in [0, 360]: wrapped like any angle, except that a whole
 * turn stays 360°. At θ = 180° the vector goes all the way round, as the prose says; "0°" would
 * read as no turn at all.
 */
export function turnOf(thetaDeg: number): number {
  const w = wrapDegrees(2 * thetaDeg);
  return w === 0 && wrapDegrees(thetaDeg) !== 0 ? 360 : w;
}

/**
 * A turn measured from the vectors, in degrees, shown the way `turnOf` shows 2θ: a measurement a
 * rounding error from a whole turn (0° or 360°) takes the value 2θ says.
 */
export function measuredTurnDegrees(turnRad: number, thetaDeg: number): number {
  const deg = (turnRad * 180) / Math.PI;
  return Math.min(deg, 360 - deg) < 1e-6 ? (turnOf(thetaDeg) > 180 ? 360 : 0) : deg;
}

/**
 * θ in degrees: any number from −360 to 360 in the URL, read modulo 360° into [0, 360). A θ above
 * 180° is then read as −r at θ − 180° (see {@link fromLink}): the same quaternion.
 */
const thetaParam: ParamSpec<number> = {
  default: 30,
  expects: 'an angle in degrees from −360 to 360',
  parse(raw) {
    const text = raw.trim().replace(/\u2212/g, '-');
    if (!/^[+-]?(\d+\.?\d*|\.\d+)$/.test(text)) return undefined;
    const v = Number(text);
    return Number.isFinite(v) && v >= -360 && v <= 360 ? wrapDegrees(v) : undefined;
  },
  format: (v) => String(Math.round(v * 100) / 100),
};

/** The axis u: any non-zero vector, normalised on read (Thm 2.2.2 needs a pure *unit* quaternion). */
const axisParam: ParamSpec<Vec3> = (() => {
  const raw = vec3Param({
    default: vec3(0, 0, 1),
    min: -1000,
    max: 1000,
    nonZero: true,
  });
  return {
    default: normalize3(vec3(0.2, 0.3, 1)),
    expects: raw.expects,
    parse(text) {
      const v = raw.parse(text);
      return v ? normalize3(v) : undefined;
    },
    format: raw.format,
  };
})();

export const Q_MIN = -3;
export const Q_MAX = 3;

export const S_MAX = 0.9;

/** The largest |λ| (the slider's ends). */
export const LAMBDA_MAX = 3;
/**
 * The smallest |λ| other than 0 itself: below it λ²|q| falls under the noise that prints as 0, so
 * the r* sandwich would show a 0 that is not one.
 */
export const LAMBDA_MIN = 0.01;

/**
 * Why λ cannot scale r, as a sentence for the field (without its "still using …"), or null when
 * it can: 0 has no inverse, so (0r) q (0r)⁻¹ is not defined; the URL refuses the same values.
 */
export function lambdaProblem(lambda: number): string | null {
  if (!Number.isFinite(lambda)) return `λ must be a number from −${LAMBDA_MAX} to ${LAMBDA_MAX}.`;
  if (lambda === 0)
    return 'λ = 0 is not allowed: 0·r = 0 has no inverse, so (λr) q (λr)⁻¹ is not defined.';
  if (Math.abs(lambda) < LAMBDA_MIN)
    return `Keep λ at least ${LAMBDA_MIN} away from 0: smaller, λ²|q| prints as 0.`;
  if (Math.abs(lambda) > LAMBDA_MAX) return `Keep λ between −${LAMBDA_MAX} and ${LAMBDA_MAX}.`;
  return null;
}

/** λ: a number in [−3, 3] other than 0, written exactly (`String(x)`), as numberParam does. */
const lambdaParam: ParamSpec<number> = (() => {
  const raw = numberParam({ default: 1, min: -LAMBDA_MAX, max: LAMBDA_MAX });
  return {
    default: 1,
    expects: `a number from −${LAMBDA_MAX} to ${LAMBDA_MAX} other than 0 (at least ${LAMBDA_MIN} from 0)`,
    parse(text) {
      const v = raw.parse(text);
      return v !== undefined && lambdaProblem(v) === null ? v : undefined;
    },
    format: raw.format,
  };
})();

export const schema = {
  theta: thetaParam,
  u: axisParam,
  q: vec3Param({ default: vec3(0.3, -1.1, 0.6), min: Q_MIN, max: Q_MAX }),
  case: enumParam(CASES, '3'),
  step: intParam({ default: 1, min: 1, max: 9 }),
  neg: boolParam(false),
  nonpure: boolParam(false),
  s: numberParam({ default: 0.3, min: -S_MAX, max: S_MAX }),
  p: quatParam({ default: quat(1, 1, 1, 1), nonZero: true }),
  lambda: lambdaParam,
};

/** The URL's values as the lesson's state (the URL names the non-pure switch `nonpure`). */
export function fromParams(v: {
  theta: number;
  u: Vec3;
  q: Vec3;
  case: ProofCase;
  step: number;
  neg: boolean;
  nonpure: boolean;
  s: number;
  p: Quat;
  lambda: number;
}): ProofState {
  return {
    theta: v.theta,
    u: v.u,
    q: v.q,
    case: v.case,
    step: v.step,
    neg: v.neg,
    nonPure: v.nonpure,
    s: v.s,
    p: v.p,
    lambda: v.lambda,
  };
}

export function toParams(s: ProofState) {
  return {
    theta: s.theta,
    u: s.u,
    q: s.q,
    case: s.case,
    step: s.step,
    neg: s.neg,
    nonpure: s.nonPure,
    s: s.s,
    p: s.p,
    lambda: s.lambda,
  };
}

export const DEFAULT_STATE: ProofState = fromParams({
  theta: schema.theta.default,
  u: schema.u.default,
  q: schema.q.default,
  case: '3',
  step: 1,
  neg: false,
  nonpure: false,
  s: schema.s.default,
  p: schema.p.default,
  lambda: schema.lambda.default,
});

/**
 * A state read from a link, made one the controls can show: θ above 180° becomes −r at θ − 180°
 * (cos(θ − 180°) = −cos θ, so it is the same quaternion r), and the step is kept within its
 * case. Returns what was changed, for a note at the θ slider.
 */
export function fromLink(s: ProofState): { state: ProofState; note: string | null } {
  let state = s;
  let note: string | null = null;
  if (state.theta > 180) {
    const theta = state.theta - 180;
    note = `The link's θ = ${round2(state.theta)}° is above 180°: it is read as −r with θ = ${round2(theta)}°, the same quaternion (cos(θ − 180°) = −cos θ), and the same rotation.`;
    state = { ...state, theta, neg: !state.neg };
  }
  const steps = STEP_COUNTS[state.case];
  if (state.step > steps) {
    const past = `The link's step=${state.step} is past the last line of case ${state.case}'s proof: showing line ${steps} of ${steps}.`;
    note = note ? `${note} ${past}` : past;
    state = { ...state, step: steps };
  }
  return { state, note };
}

const round2 = (v: number): number => Math.round(v * 100) / 100;

/** How many lines each case's proof has (./steps builds them). */
export const STEP_COUNTS: Record<ProofCase, number> = { '1': 3, '2': 6, '3': 4 };

export const rad = (deg: number): number => (deg * Math.PI) / 180;

/**
 * The u of r = cos θ + u sin θ as a quaternion: pure, or, with the non-pure switch, s + √(1 − s²) û,
 * still of length 1 but with u² ≠ −1.
 */
export function uQuat(s: ProofState): Quat {
  if (!s.nonPure || s.s === 0) return pure(s.u);
  const k = Math.sqrt(1 - s.s * s.s);
  return quat(s.s, s.u.x * k, s.u.y * k, s.u.z * k);
}

/** r = cos θ + u sin θ, built as the paper writes it, or −r with the double-cover switch. */
export function rotor(s: ProofState): Quat {
  const t = rad(s.theta);
  const c = Math.cos(t);
  const sin = Math.sin(t);
  const u = uQuat(s);
  const sign = s.neg ? -1 : 1;
  return quat(sign * (c + u.w * sin), sign * u.x * sin, sign * u.y * sin, sign * u.z * sin);
}

/** R q = r q r*, the math module's products, as a vector. */
export function applyR(r: Quat, v: Vec3): Vec3 {
  return vectorPart(multiply(multiply(r, pure(v)), conjugate(r)));
}

/** q split along and across u: q = q∥ + q⊥ with q∥ = (q·u)u. */
export function decompose(q: Vec3, u: Vec3): { parallel: Vec3; perpendicular: Vec3 } {
  const parallel = scale3(u, dot3(q, u));
  return { parallel, perpendicular: sub3(q, parallel) };
}

/** Below this length, q has no perpendicular part to speak of (it lies along u). */
export const ALONG_AXIS = 1e-9;

/**
 * The vector each case of the proof looks at: case 1 takes q = u, case 2 takes the part of q
 * perpendicular to u (or, when q lies along u, a perpendicular vector of the same length), case 3
 * takes q itself.
 */
export function caseVector(s: ProofState): { vector: Vec3; substituted: boolean } {
  if (s.case === '1') return { vector: s.u, substituted: false };
  if (s.case === '2') {
    const { perpendicular } = decompose(s.q, s.u);
    if (length(perpendicular) > ALONG_AXIS) return { vector: perpendicular, substituted: false };
    const size = length(s.q) > ALONG_AXIS ? length(s.q) : 1;
    return { vector: scale3(perpendicular3(s.u), size), substituted: true };
  }
  return { vector: s.q, substituted: false };
}

/** The note under the case selector for what the figure is showing. */
/** Every sentence {@link caseNote} can say, so that the box can be as tall as the longest. */
export const CASE_NOTES = {
  one: 'Case 1: q = u. The figure uses u itself; R leaves it where it is.',
  twoAlong:
    'Case 2: q ⟂ u. Your q lies along u, so it has no perpendicular part: the figure uses a vector of the same length perpendicular to u instead.',
  two: 'Case 2: q ⟂ u. The figure uses the part of your q perpendicular to u; R turns it by 2θ in the plane across u.',
  threeZero: 'Case 3: q = 0, and R maps 0 to 0. Move a q slider to see it turn.',
  three:
    'Case 3: any q. It is the sum q∥ + q⊥ of a part along u (case 1: fixed) and a part across u (case 2: turned by 2θ).',
} as const;

export function caseNote(s: ProofState): string {
  const { substituted } = caseVector(s);
  if (s.case === '1') return CASE_NOTES.one;
  if (s.case === '2') return substituted ? CASE_NOTES.twoAlong : CASE_NOTES.two;
  return length(s.q) === 0 ? CASE_NOTES.threeZero : CASE_NOTES.three;
}

/** Rodrigues' rotation of v by `angle` about the unit axis u: independent of quaternions. */
export function rodrigues(u: Vec3, v: Vec3, angle: number): Vec3 {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  return add3(add3(scale3(v, c), scale3(cross(u, v), s)), scale3(u, (1 - c) * dot3(u, v)));
}

/** Axis direction as azimuth and elevation in degrees (for the two axis sliders). */
export function axisAngles(u: Vec3): { azimuth: number; elevation: number } {
  const elevation = (Math.asin(Math.max(-1, Math.min(1, u.z))) * 180) / Math.PI;
  const azimuth = Math.hypot(u.x, u.y) < 1e-12 ? 0 : (Math.atan2(u.y, u.x) * 180) / Math.PI;
  return { azimuth, elevation };
}

export function axisFromAngles(azimuthDeg: number, elevationDeg: number): Vec3 {
  const a = rad(azimuthDeg);
  const e = rad(elevationDeg);
  return vec3(Math.cos(e) * Math.cos(a), Math.cos(e) * Math.sin(a), Math.sin(e));
}

export interface AxisPreset {
  readonly id: string;
  readonly label: string;
  readonly u: Vec3;
}

export const AXIS_PRESETS: readonly AxisPreset[] = [
  { id: 'i', label: 'u = i', u: vec3(1, 0, 0) },
  { id: 'j', label: 'u = j', u: vec3(0, 1, 0) },
  { id: 'k', label: 'u = k', u: vec3(0, 0, 1) },
  { id: 'tilted', label: 'Tilted', u: schema.u.default },
];
