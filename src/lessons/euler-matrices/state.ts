/**
 * The Euler-angles-and-matrices lesson's state (§3) and its URL schema. The scene, the controls and
 * every panel are views of one {@link EulerState}; index.ts sends every change through `update()`,
 * which writes the URL with these specs. Angles are degrees here (what the sliders and the URL show)
 * and radians everywhere past {@link rotationOf}.
 *
 * URL params (see LESSON_PARAMS in src/equations/errata.ts, which the errata page's deep links use):
 * `theta` + `focus` (§3.1 R_x, R_y, R_z and the one the figure shows), `alpha` + `axis` (§3.1
 * axis–angle), `seq` + `phi`, `theta2`, `psi` (§3.2 and the model; `seq` uppercase is intrinsic,
 * lowercase extrinsic, as in scipy), `passive`, `step` (turns made), `swap` (first two turns
 * swapped), `neg` (apply −q), and the panels' own `eq` / `printed`.
 */
import { fromAxisAngle, fromEuler, multiply, negate, sequenceAxes } from '../../math';
import type { EulerSequence, Quat, Vec3 } from '../../math';
import {
  boolParam,
  enumParam,
  intParam,
  numberParam,
  presentNumberParam,
  vec3Param,
} from '../../ui/url-state';

/**
 * The 12 orders the selector offers, as intrinsic sequences: the paper's proper Euler ZXZ (§3.2)
 * and Tait–Bryan XYZ (§4.1) first, then the aircraft's ZYX, the other Tait–Bryan orders and the
 * other proper Euler orders. The intrinsic/extrinsic switch writes each in lowercase (scipy).
 */
export const ORDERS = [
  'ZXZ',
  'XYZ',
  'ZYX',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'XYX',
  'XZX',
  'YXY',
  'YZY',
  'ZYZ',
] as const satisfies readonly EulerSequence[];
export type Order = (typeof ORDERS)[number];

/** Every sequence the lesson takes: the 12 orders, intrinsic (uppercase) or extrinsic (lowercase). */
export const SEQUENCES = [
  ...ORDERS,
  ...ORDERS.map((o) => o.toLowerCase() as Lowercase<Order>),
] as const satisfies readonly EulerSequence[];
export type Sequence = Order | Lowercase<Order>;

/** The order of a sequence (its letters, uppercase). */
export const orderOf = (seq: Sequence): Order => seq.toUpperCase() as Order;
/** True for a lowercase (extrinsic, fixed-axes) sequence. */
export const isExtrinsic = (seq: Sequence): boolean => seq !== seq.toUpperCase();
/** The sequence of `order` in the chosen convention. */
export const withConvention = (order: Order, extrinsic: boolean): Sequence =>
  extrinsic ? (order.toLowerCase() as Sequence) : order;

const isProper = (order: Order): boolean => order[0] === order[2];

/**
 * The angle names the paper uses (§3.1, §4.1): proper Euler (φ, θ, ψ), Tait–Bryan (α, β, γ), and
 * the aircraft's ZYX as yaw ψ, pitch θ, roll φ.
 */
export function angleNames(seq: Sequence): readonly [string, string, string] {
  const order = orderOf(seq);
  if (order === 'ZYX') return ['ψ', 'θ', 'φ'];
  return isProper(order) ? ['φ', 'θ', 'ψ'] : ['α', 'β', 'γ'];
}

/**
 * The axis each angle turns about, in order: intrinsic turns are about the moving axes (z, x′,
 * z″), extrinsic ones about the fixed world axes (z, x, z).
 */
export function angleAxes(seq: Sequence): readonly [string, string, string] {
  const [a, b, c] = orderOf(seq).toLowerCase() as unknown as [string, string, string];
  return isExtrinsic(seq) ? [`fixed ${a}`, `fixed ${b}`, `fixed ${c}`] : [a, `${b}′`, `${c}″`];
}

/** The selector's label of each order. */
export function orderLabel(order: Order): string {
  if (order === 'ZXZ') return 'ZXZ: proper Euler (φ, θ, ψ), §3.2';
  if (order === 'XYZ') return 'XYZ: Tait–Bryan (α, β, γ), §4.1';
  if (order === 'ZYX') return 'ZYX: Tait–Bryan, yaw, pitch, roll';
  return `${order}: ${isProper(order) ? 'proper Euler' : 'Tait–Bryan'}`;
}

/**
 * Which one-axis matrix of §3.1 the figure shows as a ghost, or none (until θ is first moved: the
 * ghost belongs to §3.1 and would crowd the model at the start).
 */
export const FOCUS = ['x', 'y', 'z', 'none'] as const;
export type Focus = (typeof FOCUS)[number];

/** How many of the three turns the figure has made (3: the whole rotation). */
export const STEP_MAX = 3;

const angle = (value: number) => numberParam({ default: value, min: -180, max: 180 });

export const schema = {
  /** §3.1: the angle of R_x(θ), R_y(θ), R_z(θ), degrees. */
  theta: angle(30),
  /** §3.1 axis–angle: the angle α, degrees. */
  alpha: numberParam({ default: 180, min: -360, max: 360 }),
  /** §3.1 axis–angle: the axis β (normalised for the formula, kept as typed in the URL). */
  axis: vec3Param({ default: { x: 0, y: 0, z: 1 }, min: -100, max: 100, nonZero: true }),
  /** The Euler sequence of the model's three angles (scipy: uppercase intrinsic, lowercase extrinsic). */
  seq: enumParam(SEQUENCES, 'ZXZ'),
  /** The model's first, second and third Euler angles, degrees (φ, θ, ψ for ZXZ). */
  phi: angle(30),
  theta2: angle(50),
  psi: angle(70),
  /** Apply −q instead of q to the model (E12: it does not move). */
  neg: boolParam(false),
  /** Passive: the frame turns and the airplane stays; the matrices are transposed (§3.2). */
  passive: boolParam(false),
  /** How many of the three turns are made, 0 to 3 (3: the whole rotation). */
  step: intParam({ default: STEP_MAX, min: 0, max: STEP_MAX }),
  /** Also show the rotation with its first two turns swapped: order matters. */
  swap: boolParam(false),
  /** §3.1: the one-axis matrix whose turn by θ the figure shows as a ghost. */
  focus: enumParam(FOCUS, 'none'),
};

/**
 * The model's angles under the names the sequence shows them by, so that a link reads as the
 * sliders do: φ, θ, ψ (`phi`, `theta2`, `psi`, in {@link schema}) for the proper Euler orders;
 * yaw ψ, pitch θ, roll φ (`yaw`, `pitch`, `roll`) for ZYX, as in the gimbal lesson; α, β, γ
 * (`alpha2`, `beta`, `gamma`) for the other Tait–Bryan orders. (`theta2` and `alpha2` because
 * §3.1's own θ and α are `theta` and `alpha`.) A name that is absent reads as NaN.
 */
const named = () => presentNumberParam(-180, 180);
export const angleNamesSchema = {
  yaw: named(),
  pitch: named(),
  roll: named(),
  alpha2: named(),
  beta: named(),
  gamma: named(),
};
type AngleNames = { -readonly [K in keyof typeof angleNamesSchema]: number };

/** The link names of `seq`'s three angles, in order, or null for the proper orders' phi/theta2/psi. */
export function linkNamesOf(
  seq: Sequence,
): readonly [keyof AngleNames, keyof AngleNames, keyof AngleNames] | null {
  const order = orderOf(seq);
  if (isProper(order)) return null;
  return order === 'ZYX' ? ['yaw', 'pitch', 'roll'] : ['alpha2', 'beta', 'gamma'];
}

/** The named angles to write for `s`: its sequence's names; the others stay absent. */
export function angleNamesOf(s: EulerState): AngleNames {
  const out: AngleNames = { yaw: NaN, pitch: NaN, roll: NaN, alpha2: NaN, beta: NaN, gamma: NaN };
  const names = linkNamesOf(s.seq);
  if (names) [out[names[0]], out[names[1]], out[names[2]]] = [s.phi, s.theta2, s.psi];
  return out;
}

/** The state's params for {@link schema}: a Tait–Bryan order's angles go under their own names. */
export function positionalOf(s: EulerState): EulerState {
  if (!linkNamesOf(s.seq)) return s;
  const d = schema;
  return { ...s, phi: d.phi.default, theta2: d.theta2.default, psi: d.psi.default };
}

/**
 * The state a link gives, and how it was read when that needs saying. The angles come from the
 * sequence's own names; a link written before they existed gives them as `phi`, `theta2`, `psi`
 * in order (first, second, third), and is read so, with a note.
 */
export function withAngleNames(
  positional: EulerState,
  names: AngleNames,
): { state: EulerState; note: string | null } {
  const keys = linkNamesOf(positional.seq);
  if (!keys) return { state: positional, note: null };
  const given = keys.map((k) => names[k]);
  if (given.some((v) => Number.isFinite(v))) {
    const [a, b, c] = given.map((v, i) =>
      Number.isFinite(v) ? v : [positional.phi, positional.theta2, positional.psi][i]!,
    ) as [number, number, number];
    return { state: { ...positional, phi: a, theta2: b, psi: c }, note: null };
  }
  const d = schema;
  const old =
    positional.phi !== d.phi.default ||
    positional.theta2 !== d.theta2.default ||
    positional.psi !== d.psi.default;
  const [n1, n2, n3] = angleNames(positional.seq);
  const deg = (v: number): string => `${v}°`.replace(/^-/, '\u2212');
  return {
    state: positional,
    note: old
      ? `This link gives the ${orderOf(positional.seq)} angles as phi, theta2, psi, the names older links used for every order; they were read in order, as ${n1} = ${deg(positional.phi)}, ${n2} = ${deg(positional.theta2)}, ${n3} = ${deg(positional.psi)}. Links now name them ${keys.join(', ')}.`
      : null,
  };
}

export interface EulerState {
  readonly theta: number;
  readonly alpha: number;
  readonly axis: Vec3;
  readonly seq: Sequence;
  readonly phi: number;
  readonly theta2: number;
  readonly psi: number;
  readonly neg: boolean;
  readonly passive: boolean;
  readonly step: number;
  readonly swap: boolean;
  readonly focus: Focus;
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

/** The three one-axis turns in the order they are made: each one's unit axis (world letters) and angle, radians. */
export function turnsOf(s: EulerState): { axis: Vec3; angle: number }[] {
  const { axes } = sequenceAxes(s.seq);
  const angles = anglesOf(s);
  return [0, 1, 2].map((i) => ({ axis: axes[i]!, angle: angles[i]! }));
}

/**
 * The rotation after `made` of the three turns (0 to 3; a fraction is part of the next turn, for
 * playback). Intrinsic `ABC` turns about the moving axes, so each later turn multiplies on the
 * right, `q_A(a) q_B(b) q_C(c)`; extrinsic `abc` turns about the fixed axes, on the left,
 * `q_c(c) q_b(b) q_a(a)`.
 */
export function partialRotation(s: EulerState, made: number): Quat {
  const turns = turnsOf(s).map((t, i) =>
    fromAxisAngle(t.axis, t.angle * Math.min(1, Math.max(0, made - i))),
  );
  const [q0, q1, q2] = turns as [Quat, Quat, Quat];
  return s.seq === orderOf(s.seq) ? multiply(multiply(q0, q1), q2) : multiply(multiply(q2, q1), q0);
}

/** The rotation with the first two turns made in the other order: what swapping them changes. */
export function swappedRotation(s: EulerState): Quat {
  const [t0, t1, t2] = turnsOf(s).map((t) => fromAxisAngle(t.axis, t.angle)) as [Quat, Quat, Quat];
  return s.seq === orderOf(s.seq) ? multiply(multiply(t1, t0), t2) : multiply(multiply(t2, t0), t1);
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
