/**
 * The Euler-angles-and-matrices lesson's state (§3) and its URL schema. The scene, the controls and
 * every panel are views of one {@link EulerState}; index.ts sends every change through `update()`,
 * which writes the URL with these specs. Angles are degrees here (what the sliders and the URL show)
 * and radians everywhere past {@link rotationOf}.
 *
 * URL params (see LESSON_PARAMS in src/equations/errata.ts, which the errata page's deep links use):
 * `theta` (§3.1 R_x, R_y, R_z), `alpha` + `axis` (§3.1 axis–angle), `seq` + `phi`, `theta2`, `psi`
 * (§3.2 and the model), `neg` (apply −q), and the panels' own `eq` / `printed`.
 */
import { fromEuler, negate } from '../../math';
import type { EulerSequence, Quat, Vec3 } from '../../math';
import { boolParam, enumParam, numberParam, vec3Param } from '../../ui/url-state';

/** The sequences the selector offers: the paper's proper Euler ZXZ (§3.2), and two Tait–Bryan orders. */
export const SEQUENCES = ['ZXZ', 'XYZ', 'ZYX'] as const satisfies readonly EulerSequence[];
export type Sequence = (typeof SEQUENCES)[number];

/** The angle names the paper uses for each sequence's three angles (§3.1). */
export const ANGLE_NAMES: Readonly<Record<Sequence, readonly [string, string, string]>> = {
  ZXZ: ['φ', 'θ', 'ψ'],
  XYZ: ['α', 'β', 'γ'],
  ZYX: ['ψ', 'θ', 'φ'],
};

/** The axis each angle turns about, in order (intrinsic: about the moving axes). */
export const ANGLE_AXES: Readonly<Record<Sequence, readonly [string, string, string]>> = {
  ZXZ: ['z', 'x′', 'z″'],
  XYZ: ['x', 'y′', 'z″'],
  ZYX: ['z', 'y′', 'x″'],
};

export const SEQUENCE_LABELS: Readonly<Record<Sequence, string>> = {
  ZXZ: 'ZXZ: proper Euler (φ, θ, ψ), §3.2',
  XYZ: 'XYZ: Tait–Bryan (α, β, γ), §4.1',
  ZYX: 'ZYX: yaw, pitch, roll',
};

const angle = (value: number) => numberParam({ default: value, min: -180, max: 180, digits: 2 });

export const schema = {
  /** §3.1: the angle of R_x(θ), R_y(θ), R_z(θ), degrees. */
  theta: angle(30),
  /** §3.1 axis–angle: the angle α, degrees. */
  alpha: numberParam({ default: 180, min: -360, max: 360, digits: 2 }),
  /** §3.1 axis–angle: the axis β (normalised for the formula, kept as typed in the URL). */
  axis: vec3Param({ default: { x: 0, y: 0, z: 1 }, min: -100, max: 100, nonZero: true }),
  /** The Euler sequence of the model's three angles (scipy: uppercase = intrinsic). */
  seq: enumParam(SEQUENCES, 'ZXZ'),
  /** The model's first, second and third Euler angles, degrees (φ, θ, ψ for ZXZ). */
  phi: angle(30),
  theta2: angle(50),
  psi: angle(70),
  /** Apply −q instead of q to the model (E12: it does not move). */
  neg: boolParam(false),
};

export interface EulerState {
  readonly theta: number;
  readonly alpha: number;
  readonly axis: Vec3;
  readonly seq: Sequence;
  readonly phi: number;
  readonly theta2: number;
  readonly psi: number;
  readonly neg: boolean;
}

export const DEG = Math.PI / 180;

/** The model's three angles, radians, in sequence order. */
export function anglesOf(s: EulerState): [number, number, number] {
  return [s.phi * DEG, s.theta2 * DEG, s.psi * DEG];
}

/** The unit quaternion of the model's Euler angles (before −q is applied). */
export function rotationOf(s: EulerState): Quat {
  return fromEuler(anglesOf(s), s.seq);
}

/** The quaternion actually applied to the model: q, or −q when the switch is on. */
export function appliedOf(s: EulerState): Quat {
  const q = rotationOf(s);
  return s.neg ? negate(q) : q;
}

/** `30°` with a proper minus, for labels and descriptions. */
export function degreesText(value: number, digits = 1): string {
  const text = Number(value.toFixed(digits)).toString();
  return `${text.replace(/^-/, '\u2212')}°`;
}

/** `0.524 rad`, the radian gloss shown next to every angle in degrees. */
export function radiansText(degrees: number): string {
  const rad = degrees * DEG;
  const text = Math.abs(rad) < 5e-4 ? '0.000' : rad.toFixed(3);
  return `${text.replace(/^-/, '\u2212')} rad`;
}
